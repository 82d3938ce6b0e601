//! What to draw, as plain data, and the world (mm) ↔ pixel mapping.
//!
//! Pure: the page builds a [`Scene`] from the kinematics and hands it to the renderer, so what
//! is drawn is tested natively; only `render` knows plotters.

use crate::kinematics::{Chain, JointAngles, Solution, joint_names};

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
    /// The wall edge y = h; the object is y ≤ h (mm).
    pub wall_y: f64,
    /// The IK target, if any (mm).
    pub target: Option<[f64; 2]>,
    /// The fingertip at each iteration of the current solve (mm).
    pub tip_path: Vec<[f64; 2]>,
    /// The region of the plane shown.
    pub view: ViewBox,
}

impl Scene {
    /// The finger at `q`, with the wall, the target and the tip path of `solution`.
    pub fn new(chain: &Chain, q: &JointAngles, wall_y: f64, target: Option<[f64; 2]>, solution: Option<&Solution>) -> Scene {
        let pose = chain.pose(q);
        let n = chain.joint_count();
        let labels: &[&str] = if n == 2 { &["M", "I", "E"] } else { &["M", "P", "D", "E"] };
        debug_assert_eq!(joint_names(n).len() + 1, labels.len());
        let joints = pose
            .points
            .iter()
            .zip(labels)
            .map(|(p, &label)| Joint { label, at: [p.x, p.y] })
            .collect();
        let tip_path = solution.map(|s| s.trace.iter().map(|it| [it.tip.x, it.tip.y]).collect()).unwrap_or_default();
        // Show the whole reach of the finger around M, and the wall below it.
        let reach = chain.total_length() * 1.08;
        let view = ViewBox { x_min: -reach, x_max: reach, y_min: -reach, y_max: reach * 0.6 };
        Scene { joints, wall_y, target, tip_path, view }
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
