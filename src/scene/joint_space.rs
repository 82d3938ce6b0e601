//! The joint-space panel as plain data, in degrees: the limit box, the singular set, the wall
//! curve, the inside-wall poses, the tolerance set, the solver's iterates up to the one shown,
//! the pose shown, the axes' words and the legend, each in a palette colour.
//!
//! The sets come from [`crate::analysis::joint_space`]; the ones sampled on a grid
//! ([`WallSets`], the tolerance spots) are handed in, so that the page computes them once per
//! chain, plane and wall (and target) and a drag along the path only rebuilds this view.

use crate::analysis::joint_space::{JointPlane, SingularSet, ToleranceSpot, WallSets};
use crate::kinematics::{Chain, JointLimit, Model};
use crate::state::AppState;

use super::palette::{Palette, Rgb};

/// The margin around the limit box, as a share of its width and height.
pub const BOX_MARGIN: f64 = 0.08;
/// At most this many iteration numbers along the path (the first ones, the last, and the
/// places the path stays put).
pub const PATH_NUMBERS: usize = 12;

fn deg(p: [f64; 2]) -> [f64; 2] {
    [p[0].to_degrees(), p[1].to_degrees()]
}

/// One stop of the iterates' path: where (deg), and the iterations that sit there in a row.
#[derive(Debug, Clone, PartialEq)]
pub struct PathStop {
    /// The point (deg).
    pub at: [f64; 2],
    /// The first and last iteration at this point.
    pub iterations: [usize; 2],
}

impl PathStop {
    /// The stop's number: "7", or "3–10" when the iterate stays put.
    pub fn label(&self) -> String {
        match self.iterations {
            [a, b] if a == b => a.to_string(),
            [a, b] => format!("{a}–{b}"),
        }
    }
}

/// A legend line: its colour and words.
#[derive(Debug, Clone, PartialEq)]
pub struct JointLegend {
    /// The mark's colour.
    pub colour: Rgb,
    /// What it is.
    pub text: String,
}

/// What the joint-space panel draws that does not move with the pose, the path or the target
/// (deg): drawn once into a backdrop, and again only when the chain, plane, wall or look change.
#[derive(Debug, Clone, PartialEq)]
pub struct JointBackdrop {
    /// The horizontal and vertical ranges shown (deg): the limit box and a margin.
    pub ranges: [[f64; 2]; 2],
    /// The limit box [a0, a1, b0, b1] (deg).
    pub limit_box: [f64; 4],
    /// The axes' titles, e.g. "θM (°)".
    pub titles: [String; 2],
    /// The singular set's vertical lines, horizontal lines and points (deg).
    pub singular: SingularSet,
    /// The wall curve's segments (deg).
    pub wall_curve: Vec<[[f64; 2]; 2]>,
    /// The inside-wall rectangles [a0, a1, b0, b1] (deg).
    pub inside: Vec<[f64; 4]>,
    /// The colours.
    pub colours: JointColours,
}

/// Everything the joint-space panel draws, in degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpaceView {
    /// What does not move with the pose.
    pub backdrop: JointBackdrop,
    /// The singular set in words (for the legend and the canvas's description).
    pub singular_words: String,
    /// The tolerance spots: centre and outline (deg).
    pub tolerance: Vec<(Vec<[f64; 2]>, [f64; 2])>,
    /// The tolerance set's label: "tip within 0.01 mm of the target" or why it is empty.
    pub tolerance_words: String,
    /// The iterates up to the one shown (deg), iteration 0 first; empty without a solve.
    pub path: Vec<[f64; 2]>,
    /// The numbered stops along the path.
    pub stops: Vec<PathStop>,
    /// The pose shown (deg).
    pub pose: [f64; 2],
    /// What the plane is: the coupling, or which joint is held at what.
    pub note: String,
    /// The legend, in drawing order.
    pub legend: Vec<JointLegend>,
}

/// The panel's colours, each one of the canvas palette's marks (so the palette's ΔE tests
/// cover them): every mark here a different one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointColours {
    /// The background.
    pub background: Rgb,
    /// The axes' words.
    pub text: Rgb,
    /// The grid.
    pub grid: [Rgb; 2],
    /// The limit box (the joints' ink).
    pub limit_box: Rgb,
    /// The singular set (the orientation fan's colour).
    pub singular: Rgb,
    /// The wall curve (the wall line's).
    pub wall: Rgb,
    /// The inside-wall shading (the inside mark's, faded).
    pub inside: Rgb,
    /// The tolerance set (the target's).
    pub tolerance: Rgb,
    /// The iterates' path (the tip path's).
    pub path: Rgb,
    /// Its numbers.
    pub numbers: Rgb,
    /// The pose shown (the middle phalanx's).
    pub pose: Rgb,
}

impl JointColours {
    /// The panel's colours in `palette`.
    pub fn of(palette: &Palette) -> JointColours {
        JointColours {
            background: palette.background,
            text: palette.text,
            grid: palette.grid,
            limit_box: palette.ink,
            singular: palette.fan,
            wall: palette.wall,
            inside: palette.inside,
            tolerance: palette.target,
            path: palette.path,
            numbers: palette.path_numbers,
            pose: palette.links[1],
        }
    }

    /// The marks, by name, for the test that no two are alike.
    pub fn marks(&self) -> [(&'static str, Rgb); 8] {
        [
            ("limit box", self.limit_box),
            ("singular set", self.singular),
            ("wall curve", self.wall),
            ("inside the wall", self.inside),
            ("tolerance set", self.tolerance),
            ("iterates", self.path),
            ("iteration numbers", self.numbers),
            ("pose shown", self.pose),
        ]
    }
}

/// The iterates' stops: runs of equal points joined, at most [`PATH_NUMBERS`] kept (the first
/// ones, the stays, and always the last).
pub fn path_stops(path: &[[f64; 2]]) -> Vec<PathStop> {
    let mut stops: Vec<PathStop> = Vec::new();
    for (i, p) in path.iter().enumerate() {
        match stops.last_mut() {
            Some(s) if (s.at[0] - p[0]).abs() < 1e-9 && (s.at[1] - p[1]).abs() < 1e-9 => s.iterations[1] = i,
            _ => stops.push(PathStop { at: *p, iterations: [i, i] }),
        }
    }
    if stops.len() > PATH_NUMBERS {
        let last = stops.len() - 1;
        let keep = |i: usize, s: &PathStop| i < PATH_NUMBERS - 1 || i == last || s.iterations[0] != s.iterations[1];
        let kept: Vec<PathStop> =
            stops.iter().enumerate().filter(|(i, s)| keep(*i, s)).map(|(_, s)| s.clone()).collect();
        stops = kept;
    }
    stops
}

fn limit_words(limit: &JointLimit) -> String {
    format!("[{:.0}°, {:.0}°]", limit.min.to_degrees(), limit.max.to_degrees())
}

/// The singular set in words.
fn singular_words(chain: &Chain, plane: &JointPlane, set: &SingularSet) -> String {
    let symbols = chain.variable_symbols();
    let list = |values: &[f64]| values.iter().map(|v| format!("{:.1}°", v.to_degrees())).collect::<Vec<_>>().join(", ");
    if set.is_empty() {
        return match plane.held_axis(chain) {
            Some(h) => format!(
                "singular: none in this slice ({} = {:.1}° bends the finger)",
                symbols[h],
                plane.held[h].to_degrees()
            ),
            None => "singular: none in the limits".to_string(),
        };
    }
    let mut parts = Vec::new();
    if !set.a_lines.is_empty() {
        parts.push(format!("{} = {}", symbols[plane.axes[0]], list(&set.a_lines)));
    }
    if !set.b_lines.is_empty() {
        parts.push(format!("{} = {}", symbols[plane.axes[1]], list(&set.b_lines)));
    }
    if !set.points.is_empty() {
        parts.push(format!("{} point(s): phalanges in line", set.points.len()));
    }
    let what = match chain.model() {
        Model::Coupled { .. } => "det J = 0",
        Model::Free => "manipulability 0",
    };
    format!("singular ({what}): {}", parts.join("; "))
}

impl JointSpaceView {
    /// The view of the state's chain in `plane`, with the grid sets computed for it.
    pub fn of_state(
        s: &AppState,
        plane: &JointPlane,
        singular: SingularSet,
        walls: &WallSets,
        tolerance: &[ToleranceSpot],
        palette: &Palette,
    ) -> JointSpaceView {
        let chain = s.chain();
        let colours = JointColours::of(palette);
        let symbols = chain.variable_symbols();
        let [la, lb] = plane.limits;
        let limit_box = [la.min, la.max, lb.min, lb.max].map(f64::to_degrees);
        let pad = |lo: f64, hi: f64| {
            let m = ((hi - lo) * BOX_MARGIN).max(2.0);
            [lo - m, hi + m]
        };
        let ranges = [pad(limit_box[0], limit_box[1]), pad(limit_box[2], limit_box[3])];
        let path: Vec<[f64; 2]> = s
            .solution()
            .map(|sol| sol.trace.iter().take(s.shown() + 1).map(|it| deg(plane.point(&it.variables))).collect())
            .unwrap_or_default();
        let note = match (chain.model(), plane.held_axis(chain)) {
            (Model::Coupled { ratio }, _) => {
                format!("coupled model: θD = {ratio:.3}·θP, so (θM, θP) is the whole joint space")
            }
            (Model::Free, Some(h)) => format!(
                "a slice of the free model: {} held at {:.1}°, the pose shown's (limit {})",
                symbols[h],
                plane.held[h].to_degrees(),
                limit_words(&chain.variable_limits()[h])
            ),
            (Model::Free, None) => "the free model's whole joint space".to_string(),
        };
        let options = s.options();
        let tolerance_words = if tolerance.is_empty() {
            format!("no pose in the box puts the tip within {} mm of the target", options.tolerance)
        } else {
            format!("tip within {} mm of the target ({} spot(s), ringed)", options.tolerance, tolerance.len())
        };
        let words = singular_words(chain, plane, &singular);
        let legend = vec![
            JointLegend { colour: colours.limit_box, text: "joint-limit box".to_string() },
            JointLegend { colour: colours.singular, text: words.clone() },
            JointLegend { colour: colours.wall, text: format!("tip on the wall (tip y = {} mm)", s.wall_y()) },
            JointLegend { colour: colours.inside, text: "a joint inside the wall (P, D or E below it)".to_string() },
            JointLegend { colour: colours.tolerance, text: tolerance_words.clone() },
            JointLegend { colour: colours.path, text: "solver's iterates, numbered, up to the one shown".to_string() },
            JointLegend { colour: colours.pose, text: "pose shown".to_string() },
        ];
        let to_deg = |set: &SingularSet| SingularSet {
            a_lines: set.a_lines.iter().map(|v| v.to_degrees()).collect(),
            b_lines: set.b_lines.iter().map(|v| v.to_degrees()).collect(),
            points: set.points.iter().map(|&p| deg(p)).collect(),
        };
        let mut stops = path_stops(&path);
        // A run whose last pass repeats for ever: its last stop holds every pass up to the cap.
        if let (Some(sol), Some(last)) = (s.solution(), stops.last_mut())
            && sol.repeats_from.is_some()
            && s.shown() + 1 >= sol.trace.len()
        {
            last.iterations[1] = last.iterations[1].max(sol.iterations.saturating_sub(1) as usize);
        }
        JointSpaceView {
            backdrop: JointBackdrop {
                ranges,
                limit_box,
                titles: [format!("{} (°)", symbols[plane.axes[0]]), format!("{} (°)", symbols[plane.axes[1]])],
                singular: to_deg(&singular),
                wall_curve: walls.wall_curve.iter().map(|[p, q]| [deg(*p), deg(*q)]).collect(),
                inside: walls.inside.iter().map(|r| r.map(f64::to_degrees)).collect(),
                colours,
            },
            singular_words: words,
            tolerance: tolerance.iter().map(|t| (t.outline.iter().map(|&p| deg(p)).collect(), deg(t.centre))).collect(),
            tolerance_words,
            stops,
            path,
            pose: deg(plane.point(&s.pose())),
            note,
            legend,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{DARK, DEFAULT, PRESENTATION};

    #[test]
    fn every_joint_space_mark_is_a_different_mark_of_the_tested_palette() {
        for palette in [&DEFAULT, &PRESENTATION, &DARK] {
            let colours = JointColours::of(palette);
            let canvas: Vec<Rgb> = palette.marks().iter().map(|m| m.1).collect();
            let marks = colours.marks();
            for (i, (name, c)) in marks.iter().enumerate() {
                assert!(canvas.contains(c), "{name} is not one of the canvas's tested marks");
                for (other, d) in &marks[i + 1..] {
                    assert_ne!(c, d, "{name} and {other} share a colour");
                }
            }
        }
    }

    #[test]
    fn a_path_that_stays_put_is_one_numbered_stop() {
        let path = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [2.0, 2.0], [2.0, 2.0]];
        let stops = path_stops(&path);
        assert_eq!(stops.len(), 3);
        assert_eq!(stops[2].label(), "2–4");
        assert_eq!(stops[0].label(), "0");
    }

    #[test]
    fn a_long_path_keeps_its_first_numbers_and_its_last() {
        let path: Vec<[f64; 2]> = (0..40).map(|i| [f64::from(i), 0.0]).collect();
        let stops = path_stops(&path);
        assert_eq!(stops.len(), PATH_NUMBERS);
        assert_eq!(stops.last().map(PathStop::label), Some("39".to_string()));
    }
}
