//! The view operations: zoom about a point and pan, kept within the finger's widest view.

use crate::view::ViewBox;

use super::AppState;

/// The narrowest side of the view (mm): the canvas shows 0.01–0.02 mm across, deep enough to see
/// the report's 0.01 mm back-and-forth on the wall (its figure 27) and the 0.0054 mm residual of run (1).
pub const MIN_VIEW_MM: f64 = 0.01;

/// The widest view, in multiples of the finger's reach (its total length).
pub const MAX_VIEW_REACHES: f64 = 4.0;

impl AppState {
    /// How far from M the view's centre may go (mm): half the widest view of the finger.
    pub(super) fn view_centre_bound(&self) -> f64 {
        0.5 * MAX_VIEW_REACHES * self.chain.total_length()
    }

    /// Zooms the view as drawn by `factor` about `about`, its sides kept between the narrowest view and
    /// the finger's widest, and its centre within the widest view.
    pub(super) fn zoom_view(&mut self, about: [f64; 2], factor: f64) {
        self.view = self.view().zoomed(about, factor, MIN_VIEW_MM, MAX_VIEW_REACHES * self.chain.total_length());
        self.pan_by([0.0, 0.0]);
    }

    /// Moves the view as drawn by `by` mm, keeping its centre within the widest view of the finger, so
    /// it cannot get lost.
    pub(super) fn pan_by(&mut self, by: [f64; 2]) {
        let bound = self.view_centre_bound();
        let v = self.view();
        let c = v.centre();
        let dx = (c[0] + by[0]).clamp(-bound, bound) - c[0];
        let dy = (c[1] + by[1]).clamp(-bound, bound) - c[1];
        self.view = ViewBox { x_min: v.x_min + dx, x_max: v.x_max + dx, y_min: v.y_min + dy, y_max: v.y_max + dy };
    }
}

/// The slack of a shared view: a link or scene file may carry sides from this fraction of the
/// narrowest view to this multiple of the widest, so that every view the page writes reads back
/// whatever its rounding; zooming then keeps it between the two.
pub const SHARED_VIEW_SLACK: [f64; 2] = [0.5, 1.25];

/// The rule for a view read from a link or a scene file, for a finger of total length `reach`
/// (mm): finite sides, min before max, each side within [`SHARED_VIEW_SLACK`] of the zoom's range.
pub fn check_shared_view(view: &ViewBox, reach: f64) -> Result<(), String> {
    let (w, h) = (view.x_max - view.x_min, view.y_max - view.y_min);
    let [narrow, wide] = SHARED_VIEW_SLACK;
    let widest = MAX_VIEW_REACHES * reach * wide;
    if w.is_finite() && h.is_finite() && w.min(h) >= MIN_VIEW_MM * narrow && w.max(h) <= widest {
        Ok(())
    } else {
        Err(format!("each side must be from {} mm to {widest:.0} mm long, min before max", MIN_VIEW_MM * narrow))
    }
}
