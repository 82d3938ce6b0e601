//! The joint-space panel's canvas: a backdrop drawn once per chain, plane, wall and look (the
//! axes, the inside-wall shading, the wall curve, the limit box, the singular set), copied onto
//! the panel each frame under what moves (the tolerance set, ringed: it is tiny; the numbered
//! iterates; the pose shown).

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

use super::{blank_area, context_of, rgb};
use crate::scene::{JointBackdrop, JointSpaceView};
use crate::view::{Layout, ViewBox, Viewport};

/// The ring drawn around each tolerance spot (CSS px): the spot itself is far smaller.
const TOLERANCE_RING_PX: f64 = 9.0;

type JointChart<'a> = ChartContext<'a, CanvasBackend, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The backdrop as last drawn: its offscreen canvas, what it shows, at which size, and the
/// mapping it was drawn with.
pub struct Backdrop {
    canvas: HtmlCanvasElement,
    drawn: Option<(JointBackdrop, [u32; 2], Viewport)>,
}

impl Backdrop {
    /// An empty backdrop (an offscreen canvas of the page's document).
    pub fn new() -> Result<Backdrop, String> {
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.create_element("canvas").ok())
            .and_then(|e| e.dyn_into::<HtmlCanvasElement>().ok())
            .ok_or("no offscreen canvas")?;
        Ok(Backdrop { canvas, drawn: None })
    }
}

fn chart<'a>(
    root: &'a DrawingArea<CanvasBackend, Shift>,
    dpr: f64,
    b: &JointBackdrop,
) -> Result<JointChart<'a>, String> {
    let px = |v: f64| (v * dpr).round() as u32;
    let [[x0, x1], [y0, y1]] = b.ranges;
    ChartBuilder::on(root)
        .margin(px(10.0))
        .margin_right(px(16.0))
        .x_label_area_size(px(44.0))
        .y_label_area_size(px(56.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())
}

/// Draws the backdrop `b` on `canvas` (sized to `layout`); returns the mapping deg ↔ device px.
fn draw_backdrop(canvas: &HtmlCanvasElement, layout: Layout, b: &JointBackdrop) -> Result<Viewport, String> {
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let c = &b.colours;
    let root = blank_area(canvas, rgb(c.background))?;
    let font = ("sans-serif", 14.0 * dpr).into_font().color(&rgb(c.text));
    let mut chart = chart(&root, dpr, b)?;
    let degrees = |v: &f64| format!("{v:.0}").replace('-', "−");
    // About one number per 36 CSS px of axis, at least 4: a small panel's "−60 −40 … 60" must not run together.
    let per_axis = |side_px: f64| ((side_px / dpr - 72.0) / 36.0).clamp(4.0, 10.0) as usize;
    chart
        .configure_mesh()
        .x_labels(per_axis(layout.width))
        .y_labels(per_axis(layout.height))
        .x_desc(b.titles[0].as_str())
        .y_desc(b.titles[1].as_str())
        .x_label_formatter(&degrees)
        .y_label_formatter(&degrees)
        .max_light_lines(1)
        .label_style(font.clone())
        .axis_desc_style(font)
        .light_line_style(rgb(c.grid[0]))
        .bold_line_style(rgb(c.grid[1]))
        .draw()
        .map_err(err)?;
    let area = chart.plotting_area().get_pixel_range();
    let [[x0, x1], [y0, y1]] = b.ranges;
    let viewport = Viewport {
        view: ViewBox { x_min: x0, x_max: x1, y_min: y0, y_max: y1 },
        left: f64::from(area.0.start),
        top: f64::from(area.1.start),
        width: f64::from(area.0.end - area.0.start),
        height: f64::from(area.1.end - area.1.start),
    };
    let inside = rgb(c.inside).mix(0.22);
    chart
        .draw_series(b.inside.iter().map(|r| Rectangle::new([(r[0], r[2]), (r[1], r[3])], inside.filled())))
        .map_err(err)?;
    let wall = rgb(c.wall).stroke_width(px(2.5));
    chart
        .draw_series(b.wall_curve.iter().map(|[p, q]| PathElement::new(vec![(p[0], p[1]), (q[0], q[1])], wall)))
        .map_err(err)?;
    let [bx0, bx1, by0, by1] = b.limit_box;
    chart
        .draw_series(std::iter::once(Rectangle::new([(bx0, by0), (bx1, by1)], rgb(c.limit_box).stroke_width(px(2.5)))))
        .map_err(err)?;
    // Dashed over the box: the straight finger's line θP = 0 is the box's top edge.
    let singular = rgb(c.singular).stroke_width(px(3.5));
    for &a in &b.singular.a_lines {
        chart.draw_series(DashedLineSeries::new([(a, by0), (a, by1)], px(9.0), px(5.0), singular)).map_err(err)?;
    }
    for &v in &b.singular.b_lines {
        chart.draw_series(DashedLineSeries::new([(bx0, v), (bx1, v)], px(9.0), px(5.0), singular)).map_err(err)?;
    }
    chart
        .draw_series(b.singular.points.iter().map(|p| Circle::new((p[0], p[1]), px(6.0), rgb(c.singular).filled())))
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(viewport)
}

/// Draws `view` on `canvas` (sized beforehand to `layout`): the backdrop (redrawn into
/// `backdrop` only when it changed), then what moves. Returns the mapping deg ↔ device px.
pub fn draw_joint_space(
    canvas: &HtmlCanvasElement,
    layout: Layout,
    view: &JointSpaceView,
    backdrop: &mut Backdrop,
) -> Result<Viewport, String> {
    let size = [layout.width as u32, layout.height as u32];
    let viewport = match &backdrop.drawn {
        Some((b, at, vp)) if *b == view.backdrop && *at == size => *vp,
        _ => {
            backdrop.canvas.set_width(size[0]);
            backdrop.canvas.set_height(size[1]);
            let vp = draw_backdrop(&backdrop.canvas, layout, &view.backdrop)?;
            backdrop.drawn = Some((view.backdrop.clone(), size, vp));
            vp
        }
    };
    let context = context_of(canvas)?;
    context.set_global_alpha(1.0);
    context.draw_image_with_html_canvas_element(&backdrop.canvas, 0.0, 0.0).map_err(|e| format!("{e:?}"))?;
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let c = &view.backdrop.colours;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    let mut chart = chart(&root, dpr, &view.backdrop)?;
    let tolerance = rgb(c.tolerance);
    for (outline, centre) in &view.tolerance {
        let pts: Vec<(f64, f64)> = outline.iter().map(|p| (p[0], p[1])).collect();
        chart.draw_series(std::iter::once(Polygon::new(pts, tolerance.filled()))).map_err(err)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                (centre[0], centre[1]),
                px(TOLERANCE_RING_PX),
                tolerance.stroke_width(px(2.5)),
            )))
            .map_err(err)?;
        let [x, y] = viewport.to_pixel(*centre);
        root.draw(&Text::new(
            "within tolerance",
            ((x + 12.0 * dpr) as i32, (y + 4.0 * dpr) as i32),
            ("sans-serif", 13.0 * dpr).into_font().color(&tolerance),
        ))
        .map_err(err)?;
    }
    let path: Vec<(f64, f64)> = view.path.iter().map(|p| (p[0], p[1])).collect();
    chart.draw_series(LineSeries::new(path, rgb(c.path).stroke_width(px(2.5)))).map_err(err)?;
    chart
        .draw_series(view.stops.iter().map(|s| Circle::new((s.at[0], s.at[1]), px(4.0), rgb(c.path).filled())))
        .map_err(err)?;
    // The numbers: above their stop, skipped where they would overlap one already written
    // (the last stop first: where the run ends matters most).
    let size_px = 14.0 * dpr;
    let number_font = ("sans-serif", size_px).into_font().color(&rgb(c.numbers));
    let mut placed: Vec<[f64; 3]> = Vec::new();
    for stop in view.stops.iter().rev() {
        let label = stop.label();
        let width = 0.6 * size_px * label.chars().count() as f64;
        let [x, y] = viewport.to_pixel(stop.at);
        let at = [x + 5.0 * dpr, y - 20.0 * dpr];
        let overlaps = placed.iter().any(|p| {
            at[0] < p[0] + p[2] + 4.0 * dpr && p[0] < at[0] + width + 4.0 * dpr && (p[1] - at[1]).abs() < size_px
        });
        if overlaps {
            continue;
        }
        placed.push([at[0], at[1], width]);
        root.draw(&Text::new(label, (at[0] as i32, at[1] as i32), number_font.clone())).map_err(err)?;
    }
    chart
        .draw_series([
            // A ring, so that the iterate under it (the path's end) still shows.
            Circle::new((view.pose[0], view.pose[1]), px(9.0), rgb(c.pose).stroke_width(px(3.5))),
            Circle::new((view.pose[0], view.pose[1]), px(11.0), rgb(c.background).stroke_width(px(1.0))),
        ])
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(viewport)
}
