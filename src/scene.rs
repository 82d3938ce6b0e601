//! What to draw, as plain data, and the world (mm) ↔ pixel mapping.
//!
//! Pure: the page builds a [`Scene`] from the kinematics and hands it to the renderer, so what
//! is drawn is tested natively; only `render` knows plotters.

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
        // Show the whole reach of the finger, which bends towards +x (flexion is negative),
        // and the wall below it.
        let reach = chain.total_length() * 1.08;
        let view = ViewBox { x_min: -0.55 * reach, x_max: 1.1 * reach, y_min: -reach, y_max: 0.95 * reach };
        Scene {
            joints: labelled(chain, q),
            ghosts,
            wall_y,
            target,
            tip_path,
            workspace: Vec::new(),
            touch: Vec::new(),
            view,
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
        (72.0 * self.dpr).round()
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
}
