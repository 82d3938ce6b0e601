//! What to draw, as plain data, and the world (mm) ↔ pixel mapping.
//!
//! Pure: the page builds a [`Scene`] from the kinematics and hands it to the renderer, so what
//! is drawn is tested natively; only `render` knows plotters.

use nalgebra::Point2;

use crate::analysis::orientation::reachable_orientations;
use crate::kinematics::{Chain, JointAngles, Solution, joint_names};
use crate::state::AppState;

/// A rectangle of the plane in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewBox {
    /// Left edge (mm).
    pub x_min: f64,
    /// Right edge (mm).
    pub x_max: f64,
    /// Bottom edge (mm).
    pub y_min: f64,
    /// Top edge (mm).
    pub y_max: f64,
}

impl ViewBox {
    /// The finger's whole reach around M, and the wall below it (the default view).
    pub fn fit_reach(chain: &Chain) -> ViewBox {
        let reach = chain.total_length() * 1.08;
        ViewBox { x_min: -reach, x_max: reach, y_min: -reach, y_max: reach * 0.95 }
    }

    /// Whether `p` lies in the box (edges included).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        (self.x_min..=self.x_max).contains(&p[0]) && (self.y_min..=self.y_max).contains(&p[1])
    }

    /// The part of the segment a–b inside the box (Liang–Barsky), or `None` if it misses it.
    /// The renderer needs this: plotters pins points outside the plot onto its edge, which
    /// would bend every line that leaves a zoomed-in view.
    pub fn clip_segment(&self, a: [f64; 2], b: [f64; 2]) -> Option<[[f64; 2]; 2]> {
        let d = [b[0] - a[0], b[1] - a[1]];
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for (p, q) in [
            (-d[0], a[0] - self.x_min),
            (d[0], self.x_max - a[0]),
            (-d[1], a[1] - self.y_min),
            (d[1], self.y_max - a[1]),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return None;
        }
        let at = |t: f64| [(a[0] + t * d[0]).clamp(self.x_min, self.x_max), (a[1] + t * d[1]).clamp(self.y_min, self.y_max)];
        Some([if t0 == 0.0 { a } else { at(t0) }, if t1 == 1.0 { b } else { at(t1) }])
    }

    /// The part of a polygon inside the box (Sutherland–Hodgman against its four edges).
    pub fn clip_polygon(&self, polygon: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = polygon.to_vec();
        let edges: [(usize, f64, bool); 4] = [(0, self.x_min, true), (0, self.x_max, false), (1, self.y_min, true), (1, self.y_max, false)];
        for (axis, limit, keep_above) in edges {
            let inside = |p: &[f64; 2]| if keep_above { p[axis] >= limit } else { p[axis] <= limit };
            let input = std::mem::take(&mut out);
            for (i, cur) in input.iter().enumerate() {
                let prev = input[(i + input.len() - 1) % input.len()];
                let cross = |a: [f64; 2], b: [f64; 2]| {
                    let t = (limit - a[axis]) / (b[axis] - a[axis]);
                    let mut p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                    p[axis] = limit;
                    p
                };
                match (inside(&prev), inside(cur)) {
                    (true, true) => out.push(*cur),
                    (true, false) => out.push(cross(prev, *cur)),
                    (false, true) => {
                        out.push(cross(prev, *cur));
                        out.push(*cur);
                    }
                    (false, false) => {}
                }
            }
        }
        out
    }

    /// The box scaled by 1/`factor` about `centre` (which therefore keeps its place on screen),
    /// the factor first limited so that the shorter side stays ≥ `min_side` and the longer
    /// side ≤ `max_side` (mm). A non-finite or non-positive factor leaves the box as it is.
    pub fn zoomed(&self, centre: [f64; 2], factor: f64, min_side: f64, max_side: f64) -> ViewBox {
        let (w, h) = (self.x_max - self.x_min, self.y_max - self.y_min);
        if !(factor.is_finite() && factor > 0.0 && w > 0.0 && h > 0.0) {
            return *self;
        }
        // The side lengths after zooming would be w/f, h/f: keep them in [min_side, max_side].
        let f = factor.min(w.min(h) / min_side).max(w.max(h) / max_side);
        // A box already outside the bounds may only move towards them.
        let f = if f > 1.0 && factor < 1.0 || f < 1.0 && factor > 1.0 { 1.0 } else { f };
        let scale = |v: f64, c: f64| c + (v - c) / f;
        ViewBox {
            x_min: scale(self.x_min, centre[0]),
            x_max: scale(self.x_max, centre[0]),
            y_min: scale(self.y_min, centre[1]),
            y_max: scale(self.y_max, centre[1]),
        }
    }

    /// The box grown about its centre so that its aspect ratio equals `width_px / height_px`,
    /// keeping millimetres square on screen.
    pub fn fit_aspect(&self, width_px: f64, height_px: f64) -> ViewBox {
        let (w, h) = (self.x_max - self.x_min, self.y_max - self.y_min);
        let target = width_px / height_px;
        let (cx, cy) = ((self.x_min + self.x_max) / 2.0, (self.y_min + self.y_max) / 2.0);
        let (w, h) = if w / h < target { (h * target, h) } else { (w, w / target) };
        ViewBox { x_min: cx - w / 2.0, x_max: cx + w / 2.0, y_min: cy - h / 2.0, y_max: cy + h / 2.0 }
    }
}

/// A labelled point of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// "M", "P", "D" or "E" (the thumb: "M", "I", "E").
    pub label: &'static str,
    /// Position in mm.
    pub at: [f64; 2],
}

/// Everything the canvas shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The finger, palm (M) first, tip (E) last.
    pub joints: Vec<Joint>,
    /// Earlier iterations' poses (joint positions, palm first), drawn faded.
    pub ghosts: Vec<Vec<[f64; 2]>>,
    /// The wall edge y = h; the object is y ≤ h (mm).
    pub wall_y: f64,
    /// The IK target, if any (mm).
    pub target: Option<[f64; 2]>,
    /// The fingertip at each iteration up to the one shown, numbered from 0 (mm).
    pub tip_path: Vec<[f64; 2]>,
    /// The reachable workspace's boundary loops, when the overlay is on (mm).
    pub workspace: Vec<Vec<[f64; 2]>>,
    /// The x-intervals of the wall line the tip can touch (mm).
    pub touch: Vec<[f64; 2]>,
    /// The region of the plane shown.
    pub view: ViewBox,
    /// The orientations of the distal phalanx at a hovered point of the workspace, if any.
    pub fan: Option<Fan>,
}

/// The directions of the distal phalanx with which the tip reaches one point, as a fan of
/// segments ending at that point.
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
            let parts: Vec<String> =
                o.ranges.iter().map(|r| if r[0] == r[1] { deg(r[0]) } else { format!("[{}, {}]", deg(r[0]), deg(r[1])) }).collect();
            format!("φ ∈ {}", parts.join(" ∪ "))
        };
        Some(Fan { at: p, ranges: o.ranges, segments, label })
    }
}

/// How many decimals the axis labels need for ticks `step` mm apart (steps are 1, 2 or 5 × 10ᵏ):
/// none for steps of 1 mm or more, k for a step of 10⁻ᵏ … 9·10⁻ᵏ; at most 9.
pub fn label_decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    // A little slack so 0.001 (stored as 0.00099999…) still counts as 10⁻³.
    (-(step.log10() + 1e-9)).ceil().clamp(0.0, 9.0) as usize
}

/// One axis label: `value` with `decimals` decimals, "0" rather than "-0", a true minus sign.
pub fn tick_label(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    let zero = text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.');
    if zero { text.trim_start_matches('-').to_string() } else { text.replace('-', "−") }
}

/// How many earlier poses are drawn as ghosts at most (the report's figures 9–14 show six).
pub const MAX_GHOSTS: usize = 8;

fn labelled(chain: &Chain, q: &JointAngles) -> Vec<Joint> {
    let labels: &[&str] = if chain.joint_count() == 2 { &["M", "I", "E"] } else { &["M", "P", "D", "E"] };
    debug_assert_eq!(joint_names(chain.joint_count()).len() + 1, labels.len());
    chain.pose(q).points.iter().zip(labels).map(|(p, &label)| Joint { label, at: [p.x, p.y] }).collect()
}

impl Scene {
    /// The finger at `q`, with the wall, the target and the tip path of `solution`.
    pub fn new(chain: &Chain, q: &JointAngles, wall_y: f64, target: Option<[f64; 2]>, solution: Option<&Solution>) -> Scene {
        let shown = solution.map_or(0, |s| s.trace.len().saturating_sub(1));
        Scene::at_iteration(chain, q, wall_y, target, solution, shown)
    }

    /// Like [`new`](Self::new), showing the solve up to iteration `shown`: the tip path so far
    /// and the poses of the iterations before it as ghosts.
    pub fn at_iteration(
        chain: &Chain,
        q: &JointAngles,
        wall_y: f64,
        target: Option<[f64; 2]>,
        solution: Option<&Solution>,
        shown: usize,
    ) -> Scene {
        let trace = solution.map_or(&[][..], |s| &s.trace[..(shown + 1).min(s.trace.len())]);
        let tip_path = trace.iter().map(|it| [it.tip.x, it.tip.y]).collect();
        let earlier = &trace[..trace.len().saturating_sub(1)];
        let ghosts = earlier[earlier.len().saturating_sub(MAX_GHOSTS)..]
            .iter()
            .map(|it| labelled(chain, &it.q).into_iter().map(|j| j.at).collect())
            .collect();
        // Show the whole reach of the finger around M, and the wall below it.
        let view = ViewBox::fit_reach(chain);
        Scene {
            joints: labelled(chain, q),
            ghosts,
            wall_y,
            target,
            tip_path,
            workspace: Vec::new(),
            touch: Vec::new(),
            view,
            fan: None,
        }
    }

    /// The scene of an application state (the workspace overlay when `overlay` is set).
    pub fn of_state(state: &AppState, overlay: bool) -> Scene {
        let q = state.chain.joint_angles(&state.pose);
        let mut scene = Scene::at_iteration(
            &state.chain,
            &q,
            state.wall_y,
            Some(state.target),
            state.solution.as_ref(),
            state.shown,
        );
        if overlay {
            scene.workspace.clone_from(&state.workspace);
        }
        scene.touch.clone_from(&state.touch);
        scene.view = state.view;
        scene
    }
}

/// Where the plot sits on a canvas of a given size: margins for the axis labels, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// Canvas width (device px).
    pub width: f64,
    /// Canvas height (device px).
    pub height: f64,
    /// Device pixels per CSS pixel.
    pub dpr: f64,
}

impl Layout {
    /// Margin around the chart (device px).
    pub fn margin(&self) -> f64 {
        (14.0 * self.dpr).round()
    }

    /// Extra right margin so the last x label fits (device px).
    pub fn margin_right(&self) -> f64 {
        (28.0 * self.dpr).round()
    }

    /// Height of the x-axis label area (device px).
    pub fn x_label_area(&self) -> f64 {
        (48.0 * self.dpr).round()
    }

    /// Width of the y-axis label area (device px).
    pub fn y_label_area(&self) -> f64 {
        // Room for labels like "−18.005" beside the axis title.
        (84.0 * self.dpr).round()
    }

    /// The viewport of `view` on this canvas, its box grown to keep millimetres square.
    pub fn viewport(&self, view: &ViewBox) -> Viewport {
        let left = self.margin() + self.y_label_area();
        let top = self.margin();
        let width = (self.width - left - self.margin_right()).max(1.0);
        let height = (self.height - top - self.margin() - self.x_label_area()).max(1.0);
        Viewport { view: view.fit_aspect(width, height), left, top, width, height }
    }
}

/// Maps mm to canvas pixels and back, for a view drawn into a pixel rectangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    /// The region shown.
    pub view: ViewBox,
    /// Left of the plotting area (px).
    pub left: f64,
    /// Top of the plotting area (px).
    pub top: f64,
    /// Width of the plotting area (px).
    pub width: f64,
    /// Height of the plotting area (px).
    pub height: f64,
}

impl Viewport {
    /// The pixel of a point in mm (y grows downwards on screen).
    pub fn to_pixel(&self, p: [f64; 2]) -> [f64; 2] {
        let v = &self.view;
        [
            self.left + (p[0] - v.x_min) / (v.x_max - v.x_min) * self.width,
            self.top + (v.y_max - p[1]) / (v.y_max - v.y_min) * self.height,
        ]
    }

    /// The point in mm under a pixel.
    pub fn to_world(&self, px: [f64; 2]) -> [f64; 2] {
        let v = &self.view;
        [
            v.x_min + (px[0] - self.left) / self.width * (v.x_max - v.x_min),
            v.y_max - (px[1] - self.top) / self.height * (v.y_max - v.y_min),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};

    #[test]
    fn pixel_and_world_are_inverse_maps() {
        let vp = Viewport {
            view: ViewBox { x_min: -80.0, x_max: 90.0, y_min: -70.0, y_max: 40.0 },
            left: 72.0,
            top: 14.0,
            width: 700.0,
            height: 452.9,
        };
        for p in [[0.0, 0.0], [12.0, -18.0], [-80.0, 40.0], [90.0, -70.0]] {
            let back = vp.to_world(vp.to_pixel(p));
            assert!((back[0] - p[0]).abs() < 1e-12 && (back[1] - p[1]).abs() < 1e-12, "{p:?} → {back:?}");
        }
        // y grows downwards on screen: the top edge of the view is the top pixel row.
        assert_eq!(vp.to_pixel([-80.0, 40.0]), [72.0, 14.0]);
    }

    #[test]
    fn the_layout_keeps_millimetres_square() {
        let layout = Layout { width: 1760.0, height: 1200.0, dpr: 2.0 };
        let vp = layout.viewport(&ViewBox { x_min: -80.0, x_max: 80.0, y_min: -80.0, y_max: 60.0 });
        let mm_x = vp.width / (vp.view.x_max - vp.view.x_min);
        let mm_y = vp.height / (vp.view.y_max - vp.view.y_min);
        assert!((mm_x - mm_y).abs() < 1e-9, "{mm_x} px/mm vs {mm_y} px/mm");
        assert!(vp.left + vp.width <= layout.width && vp.top + vp.height <= layout.height);
    }

    #[test]
    fn ghosts_and_the_tip_path_follow_the_iteration_shown() {
        let state = AppState::default();
        let solution = state.solution.as_ref().expect("solved");
        let q = state.chain.joint_angles(&solution.trace[3].variables);
        let scene = Scene::at_iteration(&state.chain, &q, -18.0, None, Some(solution), 3);
        assert_eq!(scene.tip_path.len(), 4, "iterations 0..=3");
        assert_eq!(scene.ghosts.len(), 3, "the poses before the one shown");
        assert_eq!(scene.ghosts[0].len(), 4, "M, P, D, E");
        let tip0 = solution.trace[0].tip;
        assert_eq!(scene.ghosts[0][3], [tip0.x, tip0.y]);
        let overlay = Scene::of_state(&state, true);
        assert!(!overlay.workspace.is_empty() && !overlay.touch.is_empty());
        assert!(Scene::of_state(&state, false).workspace.is_empty());
    }

    #[test]
    fn fitting_the_aspect_keeps_the_centre_and_contains_the_box() {
        let b = ViewBox { x_min: -10.0, x_max: 30.0, y_min: -5.0, y_max: 5.0 };
        for (w, h) in [(800.0, 600.0), (300.0, 900.0), (400.0, 100.0)] {
            let f = b.fit_aspect(w, h);
            assert!(((f.x_max - f.x_min) / (f.y_max - f.y_min) - w / h).abs() < 1e-12);
            assert!(f.x_min <= b.x_min && f.x_max >= b.x_max && f.y_min <= b.y_min && f.y_max >= b.y_max);
            assert!(((f.x_min + f.x_max) - (b.x_min + b.x_max)).abs() < 1e-12);
        }
    }

    #[test]
    fn the_scene_labels_every_joint_and_ends_at_the_tip() {
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            let q = crate::kinematics::JointAngles::new(-0.3, -0.4, -0.2);
            let scene = Scene::new(&chain, &q, -18.0, None, None);
            assert_eq!(scene.joints.len(), chain.joint_count() + 1);
            assert_eq!(scene.joints.first().map(|j| j.label), Some("M"));
            assert_eq!(scene.joints.last().map(|j| j.label), Some("E"));
            let tip = chain.tip(&chain.joint_angles(&q));
            assert_eq!(scene.joints.last().map(|j| j.at), Some([tip.x, tip.y]));
        }
    }

    #[test]
    fn label_decimals_follow_the_tick_spacing() {
        for (step, decimals) in
            [(20.0, 0), (10.0, 0), (5.0, 0), (1.0, 0), (0.5, 1), (0.2, 1), (0.1, 1), (0.05, 2), (0.01, 2), (0.005, 3), (0.002, 3), (0.001, 3), (1e-4, 4)]
        {
            assert_eq!(label_decimals(step), decimals, "step {step}");
            // Neighbouring ticks at that spacing print differently (the labels stay distinct).
            let a = tick_label(12.0, decimals);
            let b = tick_label(12.0 + step, decimals);
            assert_ne!(a, b, "step {step}");
            // And the printed value is the tick to better than a tenth of the spacing.
            let parsed: f64 = b.replace('−', "-").parse().expect("a number");
            assert!((parsed - (12.0 + step)).abs() < 0.1 * step, "{b} for {}", 12.0 + step);
        }
        assert_eq!(label_decimals(f64::NAN), 0);
        assert_eq!(label_decimals(0.0), 0);
        assert_eq!(tick_label(12.005, 3), "12.005");
        assert_eq!(tick_label(-18.0, 3), "−18.000");
        assert_eq!(tick_label(-1e-17, 3), "0.000");
        assert_eq!(tick_label(-0.2, 0), "0");
    }

    #[test]
    fn the_view_is_the_states_and_zooming_keeps_picking_exact() {
        let mut state = AppState::default();
        state.apply(crate::state::Action::ZoomAt { centre: [15.0, -18.0], factor: 5000.0 });
        let scene = Scene::of_state(&state, false);
        assert_eq!(scene.view, state.view);
        let vp = Layout { width: 1760.0, height: 1210.0, dpr: 2.0 }.viewport(&scene.view);
        assert!(vp.view.x_max - vp.view.x_min < 0.1, "{:?}", vp.view);
        // At this zoom one device pixel is well under a micron, and picking is still exact.
        for p in [[15.0, -18.0], [15.004, -18.003], [14.999, -17.9995]] {
            let back = vp.to_world(vp.to_pixel(p));
            assert!((back[0] - p[0]).abs() < 1e-11 && (back[1] - p[1]).abs() < 1e-11, "{p:?} → {back:?}");
        }
        let px = vp.to_pixel([15.001, -18.0])[0] - vp.to_pixel([15.0, -18.0])[0];
        assert!(px > 10.0, "0.001 mm is {px} px");
    }

    #[test]
    fn a_fan_ends_at_its_point_with_the_distal_length_inside_the_ranges() {
        for (finger, model) in
            [(Finger::Index, Model::Free), (Finger::Index, Model::REPORT_COUPLED), (Finger::Thumb, Model::Free), (Finger::Little, Model::Free)]
        {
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
        }
    }

    #[test]
    fn clipping_keeps_the_part_inside_the_view_on_the_same_line() {
        let b = ViewBox { x_min: 0.0, x_max: 10.0, y_min: 0.0, y_max: 5.0 };
        assert_eq!(b.clip_segment([1.0, 1.0], [2.0, 3.0]), Some([[1.0, 1.0], [2.0, 3.0]]), "inside: untouched");
        assert_eq!(b.clip_segment([-5.0, 1.0], [-1.0, 3.0]), None, "left of the box");
        assert_eq!(b.clip_segment([-10.0, 2.5], [20.0, 2.5]), Some([[0.0, 2.5], [10.0, 2.5]]));
        // A diagonal through the box: the clipped ends lie on the edges and on the original line.
        let (a, c) = ([-4.0, -2.0], [16.0, 8.0]);
        let [p, q] = b.clip_segment(a, c).expect("crosses");
        for r in [p, q] {
            let cross = (c[0] - a[0]) * (r[1] - a[1]) - (c[1] - a[1]) * (r[0] - a[0]);
            assert!(cross.abs() < 1e-9 && b.contains(r), "{r:?}");
        }
        assert_eq!((p, q), ([0.0, 0.0], [10.0, 5.0]));
        // A square around the box clips to the box; one inside is kept.
        let around = b.clip_polygon(&[[-1.0, -1.0], [11.0, -1.0], [11.0, 6.0], [-1.0, 6.0]]);
        let area = |pts: &[[f64; 2]]| {
            0.5 * (0..pts.len()).map(|i| {
                let (u, v) = (pts[i], pts[(i + 1) % pts.len()]);
                u[0] * v[1] - v[0] * u[1]
            }).sum::<f64>()
        };
        assert!((area(&around) - 50.0).abs() < 1e-9, "{around:?}");
        let small = [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]];
        assert_eq!(b.clip_polygon(&small), small.to_vec());
        assert!(b.clip_polygon(&[[20.0, 20.0], [21.0, 20.0], [21.0, 21.0]]).is_empty());
    }
}
