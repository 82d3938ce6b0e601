//! The joint-space panel's canvas: the limit box, the inside-wall shading, the wall curve, the
//! singular set, the tolerance set (ringed: it is tiny), the numbered iterates and the pose.

use plotters::prelude::*;
use web_sys::HtmlCanvasElement;

use super::{blank_area, rgb};
use crate::scene::JointSpaceView;
use crate::view::{Layout, ViewBox, Viewport};

/// The ring drawn around each tolerance spot (CSS px): the spot itself is far smaller.
const TOLERANCE_RING_PX: f64 = 9.0;

/// Draws `view` on `canvas` (sized beforehand to `layout`); returns the mapping degrees ↔
/// device px of the plot rectangle.
pub fn draw_joint_space(canvas: &HtmlCanvasElement, layout: Layout, view: &JointSpaceView) -> Result<Viewport, String> {
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let c = &view.colours;
    let root = blank_area(canvas, rgb(c.background))?;
    let font = ("sans-serif", 14.0 * dpr).into_font().color(&rgb(c.text));
    let [[x0, x1], [y0, y1]] = view.ranges;
    let mut chart = ChartBuilder::on(&root)
        .margin(px(10.0))
        .margin_right(px(16.0))
        .x_label_area_size(px(44.0))
        .y_label_area_size(px(56.0))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    let degrees = |v: &f64| format!("{v:.0}").replace('-', "−");
    chart
        .configure_mesh()
        .x_desc(view.titles[0].as_str())
        .y_desc(view.titles[1].as_str())
        .x_label_formatter(&degrees)
        .y_label_formatter(&degrees)
        .max_light_lines(1)
        .label_style(font.clone())
        .axis_desc_style(font.clone())
        .light_line_style(rgb(c.grid[0]))
        .bold_line_style(rgb(c.grid[1]))
        .draw()
        .map_err(err)?;
    let area = chart.plotting_area().get_pixel_range();
    let viewport = Viewport {
        view: ViewBox { x_min: x0, x_max: x1, y_min: y0, y_max: y1 },
        left: f64::from(area.0.start),
        top: f64::from(area.1.start),
        width: f64::from(area.0.end - area.0.start),
        height: f64::from(area.1.end - area.1.start),
    };
    let inside = rgb(c.inside).mix(0.22);
    chart
        .draw_series(view.inside.iter().map(|r| Rectangle::new([(r[0], r[2]), (r[1], r[3])], inside.filled())))
        .map_err(err)?;
    let wall = rgb(c.wall).stroke_width(px(2.5));
    chart
        .draw_series(view.wall_curve.iter().map(|[p, q]| PathElement::new(vec![(p[0], p[1]), (q[0], q[1])], wall)))
        .map_err(err)?;
    let [bx0, bx1, by0, by1] = view.limit_box;
    chart
        .draw_series(std::iter::once(Rectangle::new([(bx0, by0), (bx1, by1)], rgb(c.limit_box).stroke_width(px(2.5)))))
        .map_err(err)?;
    // Dashed over the box: the straight finger's line θP = 0 is the box's top edge.
    let singular = rgb(c.singular).stroke_width(px(3.5));
    for &a in &view.singular.a_lines {
        chart.draw_series(DashedLineSeries::new([(a, by0), (a, by1)], px(9.0), px(5.0), singular)).map_err(err)?;
    }
    for &b in &view.singular.b_lines {
        chart.draw_series(DashedLineSeries::new([(bx0, b), (bx1, b)], px(9.0), px(5.0), singular)).map_err(err)?;
    }
    chart
        .draw_series(view.singular.points.iter().map(|p| Circle::new((p[0], p[1]), px(6.0), rgb(c.singular).filled())))
        .map_err(err)?;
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
    chart.draw_series(LineSeries::new(path.clone(), rgb(c.path).stroke_width(px(2.5)))).map_err(err)?;
    chart
        .draw_series(view.stops.iter().map(|s| Circle::new((s.at[0], s.at[1]), px(4.0), rgb(c.path).filled())))
        .map_err(err)?;
    // The numbers: beside their stop, skipped where they would sit on one already written.
    let number_font = ("sans-serif", 14.0 * dpr).into_font().color(&rgb(c.numbers));
    let mut placed: Vec<[f64; 2]> = Vec::new();
    for stop in view.stops.iter().rev() {
        let [x, y] = viewport.to_pixel(stop.at);
        let at = [x + 7.0 * dpr, y - 18.0 * dpr];
        if placed.iter().any(|p| (p[0] - at[0]).abs() < 22.0 * dpr && (p[1] - at[1]).abs() < 14.0 * dpr) {
            continue;
        }
        placed.push(at);
        root.draw(&Text::new(stop.label(), (at[0] as i32, at[1] as i32), number_font.clone())).map_err(err)?;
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
