//! The orientation fan: the directions of the distal phalanx with which the tip reaches a point.

use nalgebra::Point2;

use crate::analysis::orientation::reachable_orientations;
use crate::kinematics::Chain;

/// The directions of the distal phalanx with which the tip reaches one point, as a fan of
/// segments ending at that point (none, and a label saying why, at a point it cannot reach).
#[derive(Debug, Clone, PartialEq)]
pub struct Fan {
    /// The point (mm).
    pub at: [f64; 2],
    /// The reachable distal angles φ: intervals, degenerate [φ, φ] for isolated poses (rad).
    pub ranges: Vec<[f64; 2]>,
    /// Distal phalanges, DIP (or IP) joint first and the tip at `at` last (mm).
    pub segments: Vec<[[f64; 2]; 2]>,
    /// The text drawn beside the point, e.g. "φ ∈ [−80°, −20°]".
    pub label: String,
}

/// What a hovered point the tip cannot reach says, and why, in short lines (the canvas draws
/// one under the other; distances from M in mm, with the workspace's radii of
/// [`Chain::radial_reach`]): "not reachable here: 95.0 mm from M, beyond
/// r_max = 78.0 mm", "… inside r_min = 18.8 mm", or, between the radii, that no pose within
/// the joint limits puts the tip there. `None` at a point the tip reaches (or not finite).
pub fn unreachable_note(chain: &Chain, p: [f64; 2]) -> Option<String> {
    let o = reachable_orientations(chain, Point2::new(p[0], p[1])).ok()?;
    if !o.ranges.is_empty() {
        return None;
    }
    let reach = chain.radial_reach();
    let r = p[0].hypot(p[1]);
    let why = if r > reach.r_max {
        format!("{r:.1} mm from M,\nbeyond r_max = {:.1} mm", reach.r_max)
    } else if r < reach.r_min {
        format!("{r:.1} mm from M,\ninside r_min = {:.1} mm", reach.r_min)
    } else {
        format!(
            "{r:.1} mm from M, between\nr_min = {:.1} mm and\nr_max = {:.1} mm, outside\nthe joint limits",
            reach.r_min, reach.r_max
        )
    };
    Some(format!("not reachable here:\n{why}"))
}

/// The largest gap between two drawn directions of a fan (rad): 3°.
const FAN_STEP: f64 = std::f64::consts::PI / 60.0;

impl Fan {
    /// The fan at `p` for `chain`, or `None` when the tip cannot reach `p` (or `p` is not finite).
    pub fn at(chain: &Chain, p: [f64; 2]) -> Option<Fan> {
        let o = reachable_orientations(chain, Point2::new(p[0], p[1])).ok()?;
        if o.ranges.is_empty() {
            return None;
        }
        let l3 = chain.lengths().last().copied()?;
        let mut segments = Vec::new();
        for &[a, b] in &o.ranges {
            let n = ((b - a) / FAN_STEP).ceil().clamp(0.0, 120.0) as usize;
            for i in 0..=n {
                let phi = if n == 0 { a } else { a + (b - a) * i as f64 / n as f64 };
                segments.push([[p[0] - l3 * phi.cos(), p[1] - l3 * phi.sin()], p]);
            }
        }
        let deg = |v: f64| format!("{:.0}°", v.to_degrees()).replace('-', "−");
        let label = if o.ranges.iter().all(|r| r[0] == r[1]) {
            format!("φ = {}", o.ranges.iter().map(|r| deg(r[0])).collect::<Vec<_>>().join(", "))
        } else {
            let parts: Vec<String> = o
                .ranges
                .iter()
                .map(|r| if r[0] == r[1] { deg(r[0]) } else { format!("[{}, {}]", deg(r[0]), deg(r[1])) })
                .collect();
            format!("φ ∈ {}", parts.join(" ∪ "))
        };
        Some(Fan { at: p, ranges: o.ranges, segments, label })
    }

    /// What the canvas shows at a hovered point `p`: the fan where the tip reaches it, else the
    /// point with [`unreachable_note`] as its label (no directions); `None` when `p` is not finite.
    pub fn hovered(chain: &Chain, p: [f64; 2]) -> Option<Fan> {
        Fan::at(chain, p).or_else(|| {
            unreachable_note(chain, p).map(|label| Fan { at: p, ranges: Vec::new(), segments: Vec::new(), label })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};

    #[test]
    fn a_fan_ends_at_its_point_with_the_distal_length_inside_the_ranges() {
        for (finger, model) in [
            (Finger::Index, Model::Free),
            (Finger::Index, Model::REPORT_COUPLED),
            (Finger::Thumb, Model::Free),
            (Finger::Little, Model::Free),
        ] {
            let chain = crate::kinematics::Chain::finger(finger, model).expect("catalogue");
            let l3 = chain.lengths().last().copied().expect("links");
            // A point the finger reaches: the tip of one of its own poses, whose φ must be in the fan.
            let q = chain.joint_angles(&chain.clamp(&crate::kinematics::Variables::new(-0.4, -0.7, -0.5)));
            let pose = chain.pose(&q);
            let tip = chain.tip(&q);
            let p = [tip.x, tip.y];
            let fan = Fan::at(&chain, p).expect("a reachable point has a fan");
            assert!(!fan.segments.is_empty());
            let inside = |phi: f64| {
                fan.ranges.iter().any(|r| {
                    (0..3).any(|k| {
                        let f = phi + (k as f64 - 1.0) * std::f64::consts::TAU;
                        f >= r[0] - 1e-7 && f <= r[1] + 1e-7
                    })
                })
            };
            assert!(inside(pose.tip_angle), "{finger:?} {model:?}: φ = {} not in {:?}", pose.tip_angle, fan.ranges);
            for [d, e] in &fan.segments {
                assert_eq!(*e, p);
                let (dx, dy) = (e[0] - d[0], e[1] - d[1]);
                assert!(((dx * dx + dy * dy).sqrt() - l3).abs() < 1e-9);
                assert!(inside(dy.atan2(dx)), "{finger:?}: segment angle {} outside {:?}", dy.atan2(dx), fan.ranges);
            }
            let expect = if fan.ranges.iter().all(|r| r[0] == r[1]) { "φ = " } else { "φ ∈ [" };
            assert!(fan.label.starts_with(expect) && fan.label.trim_end_matches(']').ends_with('°'), "{}", fan.label);
            // Far outside the reach, and at a non-finite point, there is no fan.
            assert_eq!(Fan::at(&chain, [2.0 * chain.total_length(), 0.0]), None);
            assert_eq!(Fan::at(&chain, [f64::NAN, 0.0]), None);
            assert_eq!(Fan::hovered(&chain, [f64::NAN, 0.0]), None);
            assert_eq!(Fan::hovered(&chain, p).as_ref(), Some(&fan), "a reachable point: its fan");
        }
    }

    /// A hovered point the tip cannot reach says so, and why, with the numbers: beyond r_max, or
    /// inside r_min. The radii here are computed by hand for the free index finger with the
    /// report's limits (MCP ±60°, PIP and DIP [−120°, 0]): r_max = L1 + L2 + L3 (all straight),
    /// r_min the least |L1 + L2·e^(iθP) + L3·e^(i(θP + θD))| over a 0.1° grid of PIP and DIP.
    #[test]
    fn an_unreachable_point_says_not_reachable_here_beyond_r_max_or_inside_r_min() {
        let chain = crate::kinematics::Chain::finger(Finger::Index, Model::Free).expect("catalogue");
        let [l1, l2, l3] = [39.8, 22.4, 15.8];
        let r_max: f64 = l1 + l2 + l3;
        let mut r_min = f64::INFINITY;
        for i in 0..=1200 {
            for k in 0..=1200 {
                let (p, d) = ((-0.1 * f64::from(i)).to_radians(), (-0.1 * f64::from(k)).to_radians());
                r_min = r_min.min((l1 + l2 * p.cos() + l3 * (p + d).cos()).hypot(l2 * p.sin() + l3 * (p + d).sin()));
            }
        }
        let beyond = [60.0, 60.0];
        let r = 60.0 * std::f64::consts::SQRT_2;
        let text = unreachable_note(&chain, beyond).expect("beyond the reach");
        assert_eq!(text, format!("not reachable here:\n{r:.1} mm from M,\nbeyond r_max = {r_max:.1} mm"));
        assert_eq!(text, "not reachable here:\n84.9 mm from M,\nbeyond r_max = 78.0 mm");
        let inside = [5.0, -3.0];
        let text = unreachable_note(&chain, inside).expect("inside the hole");
        assert_eq!(text, format!("not reachable here:\n{:.1} mm from M,\ninside r_min = {r_min:.1} mm", 34f64.sqrt()));
        // Between the radii but behind the palm (MCP at most ±60°): neither radius, the limits.
        let behind = [-40.0, 0.0];
        let text = unreachable_note(&chain, behind).expect("behind the palm");
        let between = format!(
            "not reachable here:\n40.0 mm from M, between\nr_min = {r_min:.1} mm and\nr_max = {r_max:.1} mm, outside\nthe joint limits"
        );
        assert!(text.starts_with(&between), "{text}");
        // What the canvas shows: the point and the note, no directions; a reachable point has none.
        let hovered = Fan::hovered(&chain, beyond).expect("a finite point");
        assert!(hovered.segments.is_empty() && hovered.ranges.is_empty());
        assert!(hovered.label.ends_with("beyond r_max = 78.0 mm"));
        assert_eq!(unreachable_note(&chain, [40.0, -20.0]), None);
    }
}
