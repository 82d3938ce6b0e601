//! The view: the box of the plane shown (mm), where it sits on the canvas, clipping to it and the
//! world (mm) ↔ pixel mapping that drawing and picking share.
//!
//! Pure, and below `state`, which keeps the current [`ViewBox`].

use crate::kinematics::Chain;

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
        // The finger bends towards +x (flexion is negative): more room on that side.
        let reach = chain.total_length() * 1.08;
        ViewBox { x_min: -0.55 * reach, x_max: 1.1 * reach, y_min: -reach, y_max: 0.95 * reach }
    }

    /// The finger's whole reach however small the plot: the fit view grown by 1 %, so that no
    /// plot crops it ([`ViewBox::fit_on`] crops only the fit view itself).
    pub fn whole_reach(chain: &Chain) -> ViewBox {
        let f = ViewBox::fit_reach(chain);
        f.zoomed(f.centre(), 1.0 / 1.01, 0.0, f64::INFINITY)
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
        let at =
            |t: f64| [(a[0] + t * d[0]).clamp(self.x_min, self.x_max), (a[1] + t * d[1]).clamp(self.y_min, self.y_max)];
        Some([if t0 == 0.0 { a } else { at(t0) }, if t1 == 1.0 { b } else { at(t1) }])
    }

    /// The part of a polygon inside the box (Sutherland–Hodgman against its four edges).
    pub fn clip_polygon(&self, polygon: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = polygon.to_vec();
        let edges: [(usize, f64, bool); 4] =
            [(0, self.x_min, true), (0, self.x_max, false), (1, self.y_min, true), (1, self.y_max, false)];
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

    /// The middle of the box (mm).
    pub fn centre(&self) -> [f64; 2] {
        [(self.x_min + self.x_max) / 2.0, (self.y_min + self.y_max) / 2.0]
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

    /// The box a fit view (the finger's whole reach) is drawn with on a plot of `plot_css` CSS
    /// px: the box itself (the viewport grows it to the plot's aspect) when that draws at least
    /// [`FIT_MIN_PX_PER_MM`] or the plot is a phone's (narrower than [`FIT_MIN_PLOT_WIDTH`]);
    /// otherwise the aspect-grown box shrunk about its centre to that scale, keeping at least
    /// [`FIT_MIN_SHOWN`] of it per side. A browser zoomed to 150 % gives the page a window two
    /// thirds as large in CSS px: the whole reach fitted to it would be drawn *smaller* on the
    /// screen (the page's text and buttons take 1.5× the screen), so the fit view shows a little
    /// less of the reach instead, and zoom enlarges the drawing as it enlarges the text.
    pub fn fit_on(&self, plot_css: [f64; 2]) -> ViewBox {
        let [w, h] = plot_css;
        if !(w.is_finite() && h.is_finite() && w >= FIT_MIN_PLOT_WIDTH && h > 0.0) {
            return *self;
        }
        let grown = self.fit_aspect(w, h);
        let scale = w / (grown.x_max - grown.x_min);
        if scale >= FIT_MIN_PX_PER_MM || !scale.is_finite() {
            return *self;
        }
        let kept = (scale / FIT_MIN_PX_PER_MM).max(FIT_MIN_SHOWN);
        grown.zoomed(grown.centre(), 1.0 / kept, 0.0, f64::INFINITY)
    }

    /// The box grown about its centre so that its aspect ratio equals `width_px / height_px`,
    /// keeping millimetres square on screen.
    pub fn fit_aspect(&self, width_px: f64, height_px: f64) -> ViewBox {
        let (w, h) = (self.x_max - self.x_min, self.y_max - self.y_min);
        let target = width_px / height_px;
        let [cx, cy] = self.centre();
        let (w, h) = if w / h < target { (h * target, h) } else { (w, w / target) };
        ViewBox { x_min: cx - w / 2.0, x_max: cx + w / 2.0, y_min: cy - h / 2.0, y_max: cy + h / 2.0 }
    }
}

/// The least scale of the fit view (CSS px per mm, see [`ViewBox::fit_on`]): a 78 mm index
/// finger at least 312 CSS px long. 1280×720 draws its whole reach at 3.3 px/mm, 1920×1080 at
/// 5.5: the first shows 82 % of the reach's height, the second all of it.
pub const FIT_MIN_PX_PER_MM: f64 = 4.0;

/// The least part of the reach the fit view keeps per side, however small the plot.
pub const FIT_MIN_SHOWN: f64 = 0.6;

/// Plots narrower than this (CSS px), a phone's, show the whole reach: there a pinch zooms.
pub const FIT_MIN_PLOT_WIDTH: f64 = 400.0;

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

    /// The plot's size in CSS px (the canvas less the axes' margins), for [`ViewBox::fit_on`].
    pub fn plot_css(&self) -> [f64; 2] {
        let vp = self.viewport(&ViewBox { x_min: 0.0, x_max: 1.0, y_min: 0.0, y_max: 1.0 });
        [vp.width / self.dpr, vp.height / self.dpr]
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

    /// Millimetres per CSS pixel across the plot, on a canvas of `dpr` device pixels per CSS
    /// pixel: text and marks have a size in pixels whatever the zoom, and this turns it into mm.
    pub fn mm_per_css_px(&self, dpr: f64) -> f64 {
        (self.view.x_max - self.view.x_min) / (self.width / dpr).max(1.0)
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
    fn the_fit_view_for_a_plot_never_grows_and_ignores_a_plot_of_no_size() {
        let b = ViewBox { x_min: -40.0, x_max: 90.0, y_min: -80.0, y_max: 80.0 };
        for plot in [[f64::NAN, 300.0], [500.0, 0.0], [f64::INFINITY, 500.0], [399.0, 900.0]] {
            assert_eq!(b.fit_on(plot), b, "{plot:?}");
        }
        for plot in [[400.0, 250.0], [450.0, 500.0], [700.0, 500.0], [2000.0, 2000.0]] {
            let f = b.fit_on(plot);
            let grown = b.fit_aspect(plot[0], plot[1]);
            assert!(f.x_min >= grown.x_min - 1e-9 && f.x_max <= grown.x_max + 1e-9, "{plot:?}: {f:?}");
            let kept = (f.x_max - f.x_min) / (grown.x_max - grown.x_min);
            assert!((FIT_MIN_SHOWN - 1e-12..=1.0 + 1e-12).contains(&kept), "{plot:?}: {kept}");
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
            0.5 * (0..pts.len())
                .map(|i| {
                    let (u, v) = (pts[i], pts[(i + 1) % pts.len()]);
                    u[0] * v[1] - v[0] * u[1]
                })
                .sum::<f64>()
        };
        assert!((area(&around) - 50.0).abs() < 1e-9, "{around:?}");
        let small = [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]];
        assert_eq!(b.clip_polygon(&small), small.to_vec());
        assert!(b.clip_polygon(&[[20.0, 20.0], [21.0, 20.0], [21.0, 21.0]]).is_empty());
    }
}
