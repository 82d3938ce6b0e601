//! The only module that knows plotters-canvas: turns a [`Scene`] into drawing calls.
//!
//! It returns the [`Viewport`] it drew with, so that pointer events map back to millimetres.

use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

use crate::scene::{ERROR_FLOOR_MM, ERROR_PLOT_BUCKETS, ErrorPlot, Layout, Scene, Viewport};

/// Okabe–Ito colours (distinguishable with colour-blindness): proximal, intermediate, distal.
const LINK_COLOURS: [RGBColor; 3] = [RGBColor(0, 114, 178), RGBColor(213, 94, 0), RGBColor(0, 158, 115)];
const WALL: RGBColor = RGBColor(120, 120, 120);
const TOUCH: RGBColor = RGBColor(0, 158, 115);
const TARGET: RGBColor = RGBColor(204, 121, 167);
const PATH: RGBColor = RGBColor(230, 159, 0);
const REACH: RGBColor = RGBColor(86, 180, 233);
/// How many of the latest iterates get a dot and a number on the canvas.
const MARKED_ITERATES: usize = 200;
/// The manipulability ellipse at the tip.
pub const ELLIPSE: RGBColor = RGBColor(128, 60, 160);
/// The error-vs-iteration line (e2e tests look for this colour).
pub const ERROR_LINE: RGBColor = RGBColor(0, 114, 178);
/// The marker of the iteration shown on the error plot (e2e tests look for this colour).
pub const ERROR_MARKER: RGBColor = RGBColor(213, 94, 0);

/// Sizes the canvas backing store to its CSS box times the device pixel ratio (sharp on
/// high-DPI screens) and returns the layout to draw with.
pub fn fit_canvas(canvas: &HtmlCanvasElement) -> Layout {
    let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).unwrap_or(1.0).max(1.0);
    let css_w = f64::from(canvas.client_width().max(320));
    let css_h = f64::from(canvas.client_height().max(240));
    let (w, h) = ((css_w * dpr).round(), (css_h * dpr).round());
    if f64::from(canvas.width()) != w || f64::from(canvas.height()) != h {
        canvas.set_width(w as u32);
        canvas.set_height(h as u32);
    }
    Layout { width: w, height: h, dpr }
}

/// Draws the scene and returns the world ↔ pixel mapping used.
pub fn draw(canvas: &HtmlCanvasElement, scene: &Scene) -> Result<Viewport, String> {
    let layout = fit_canvas(canvas);
    let viewport = layout.viewport(&scene.view);
    let view = viewport.view;
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();

    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let label_font = ("sans-serif", 15.0 * dpr).into_font();
    let mut chart = ChartBuilder::on(&root)
        .margin(layout.margin() as u32)
        .margin_right(layout.margin_right() as u32)
        .x_label_area_size(layout.x_label_area() as u32)
        .y_label_area_size(layout.y_label_area() as u32)
        .build_cartesian_2d(view.x_min..view.x_max, view.y_min..view.y_max)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x (mm)")
        .y_desc("y (mm)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(label_font.clone())
        .axis_desc_style(label_font)
        .max_light_lines(1)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(err)?;

    // The reachable workspace of the tip (overlay).
    for boundary in &scene.workspace {
        let pts: Vec<(f64, f64)> = boundary.iter().map(|p| (p[0], p[1])).collect();
        chart.draw_series(std::iter::once(Polygon::new(pts.clone(), REACH.mix(0.12).filled()))).map_err(err)?;
        let mut closed = pts;
        if let Some(&first) = closed.first() {
            closed.push(first);
        }
        chart.draw_series(LineSeries::new(closed, REACH.stroke_width(px(1.5)))).map_err(err)?;
    }

    // The wall O = {y ≤ h}: shaded below its edge line; the part the tip can touch in green.
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(view.x_min, view.y_min), (view.x_max, scene.wall_y)],
            WALL.mix(0.25).filled(),
        )))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new([(view.x_min, scene.wall_y), (view.x_max, scene.wall_y)], WALL.stroke_width(px(2.0))))
        .map_err(err)?;
    for t in &scene.touch {
        chart
            .draw_series(LineSeries::new([(t[0], scene.wall_y), (t[1], scene.wall_y)], TOUCH.stroke_width(px(5.0))))
            .map_err(err)?;
    }
    let wall_font = ("sans-serif", 15.0 * dpr).into_font().color(&RGBColor(70, 70, 70));
    chart
        .draw_series(std::iter::once(Text::new(
            format!("wall O: y ≤ {} mm", scene.wall_y),
            (view.x_min + 0.02 * (view.x_max - view.x_min), scene.wall_y - 0.05 * (view.y_max - view.y_min)),
            wall_font,
        )))
        .map_err(err)?;

    // Ghost poses of earlier iterations, as in the report's figures 9–14.
    for ghost in &scene.ghosts {
        let pts: Vec<(f64, f64)> = ghost.iter().map(|p| (p[0], p[1])).collect();
        chart.draw_series(LineSeries::new(pts, RGBColor(120, 130, 150).mix(0.35).stroke_width(px(3.0)))).map_err(err)?;
    }

    // The tip path of the iterations, numbered as in the report's figure 15.
    let path: Vec<(f64, f64)> = scene.tip_path.iter().map(|p| (p[0], p[1])).collect();
    // Long runs (10 000 passes) would cost a segment, a dot and a label each (stroking thousands
    // of overlapping segments takes Chromium ~0.2 s): draw and mark only the latest ones.
    let marked = path.len().saturating_sub(MARKED_ITERATES);
    chart.draw_series(LineSeries::new(path[marked..].iter().copied(), PATH.stroke_width(px(2.0)))).map_err(err)?;
    chart.draw_series(path[marked..].iter().map(|&p| Circle::new(p, px(3.5), PATH.filled()))).map_err(err)?;
    let number_font = ("sans-serif", 13.0 * dpr).into_font().color(&RGBColor(150, 90, 0));
    let offset = 0.012 * (view.x_max - view.x_min);
    let mut labelled: Vec<(f64, f64)> = Vec::new();
    for (i, &p) in path.iter().enumerate().skip(marked) {
        // Like the report's figure 15, skip labels that would overprint an earlier one (a run
        // that cycles revisits the same points).
        let far = labelled.iter().all(|q| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt() > 2.5 * offset);
        if far {
            chart
                .draw_series(std::iter::once(Text::new(i.to_string(), (p.0 + offset, p.1 + offset), number_font.clone())))
                .map_err(err)?;
            labelled.push(p);
        }
    }

    // The manipulability ellipse: where the tip goes for small joint changes, at the tip.
    // Its label only where there is room (the Jacobian panel explains it on small screens too).
    if let Some(e) = &scene.ellipse {
        let outline: Vec<(f64, f64)> = e.outline(72).iter().map(|p| (p[0], p[1])).collect();
        chart.draw_series(std::iter::once(Polygon::new(outline.clone(), ELLIPSE.mix(0.10).filled()))).map_err(err)?;
        chart.draw_series(LineSeries::new(outline, ELLIPSE.stroke_width(px(2.0)))).map_err(err)?;
        let [a, _] = e.semi_axes;
        let roomy = viewport.width / dpr > 480.0;
        let tip_font = ("sans-serif", 13.0 * dpr).into_font().color(&ELLIPSE);
        chart
            .draw_series(roomy.then(|| Text::new(
                "manipulability ellipse".to_string(),
                (e.centre[0] - 6.0 * offset, e.centre[1] - a[0].hypot(a[1]) - 2.0 * offset),
                tip_font,
            )))
            .map_err(err)?;
    }

    if let Some(t) = scene.target {
        chart
            .draw_series(std::iter::once(Cross::new((t[0], t[1]), px(9.0), TARGET.stroke_width(px(3.0)))))
            .map_err(err)?;
    }

    // The palm behind the MCP joint: the metacarpal the proximal phalanx hinges on (a hint, not
    // part of the model: M is fixed).
    // Sized by the proximal phalanx (M to the next joint), so it does not change with the pose.
    let palm = 0.6 * scene.joints.get(1).map_or(40.0, |p| p.at[0].hypot(p.at[1]));
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(-palm, 0.18 * palm), (0.0, -0.18 * palm)],
            RGBColor(222, 205, 190).filled(),
        )))
        .map_err(err)?;
    let palm_font = ("sans-serif", 13.0 * dpr).into_font().color(&RGBColor(120, 95, 75));
    chart
        .draw_series(std::iter::once(Text::new("palm", (-0.95 * palm, 0.14 * palm), palm_font)))
        .map_err(err)?;

    // The finger: one coloured segment per phalanx, joints as dots, labelled M, P, D, E.
    for (i, pair) in scene.joints.windows(2).enumerate() {
        let colour = LINK_COLOURS[i % LINK_COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                [(pair[0].at[0], pair[0].at[1]), (pair[1].at[0], pair[1].at[1])],
                colour.stroke_width(px(7.0)),
            ))
            .map_err(err)?;
    }
    chart.draw_series(scene.joints.iter().map(|j| Circle::new((j.at[0], j.at[1]), px(6.0), BLACK.filled()))).map_err(err)?;
    let joint_font = ("sans-serif", 20.0 * dpr).into_font().color(&BLACK);
    chart
        .draw_series(scene.joints.iter().map(|j| {
            Text::new(j.label.to_string(), (j.at[0] + offset, j.at[1] + 1.5 * offset), joint_font.clone())
        }))
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(viewport)
}

/// Draws the error-vs-iteration plot (log y axis) with the tolerance line and the marker of the
/// iteration shown; returns the plot rectangle in device px (left, top, width, height).
pub fn draw_error_plot(canvas: &HtmlCanvasElement, plot: &ErrorPlot) -> Result<[f64; 4], String> {
    let layout = fit_canvas(canvas);
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let font = ("sans-serif", 13.0 * dpr).into_font();
    let [x0, x1] = plot.x_range;
    let [y0, y1] = plot.y_range;
    let mut chart = ChartBuilder::on(&root)
        .margin(px(10.0))
        .margin_right(px(18.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(64.0))
        .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc("|error| (mm), log scale")
        .x_labels(8)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .max_light_lines(2)
        .label_style(font.clone())
        .axis_desc_style(font.clone())
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()
        .map_err(err)?;
    let tol_colour = RGBColor(90, 90, 90);
    chart
        .draw_series(DashedLineSeries::new(
            [(x0, plot.tolerance), (x1, plot.tolerance)],
            px(6.0),
            px(4.0),
            tol_colour.stroke_width(px(1.0)),
        ))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Text::new(
            format!("tolerance {} mm", plot.tolerance),
            (x0 + 0.45 * (x1 - x0), plot.tolerance * 2.8),
            font.clone().color(&tol_colour),
        )))
        .map_err(err)?;
    let pts: Vec<(f64, f64)> = plot.points.iter().map(|p| (p[0], p[1])).collect();
    let line: Vec<(f64, f64)> = plot.decimated(ERROR_PLOT_BUCKETS).iter().map(|p| (p[0], p[1])).collect();
    chart.draw_series(LineSeries::new(line, ERROR_LINE.stroke_width(px(2.0)))).map_err(err)?;
    if pts.len() <= 200 {
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, px(3.0), ERROR_LINE.filled()))).map_err(err)?;
    }
    if let Some(&p) = plot.shown.and_then(|i| pts.get(i)) {
        chart.draw_series(std::iter::once(Circle::new(p, px(7.0), ERROR_MARKER.filled()))).map_err(err)?;
    }
    if plot.clamped > 0 {
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{} exact hit(s) drawn at {ERROR_FLOOR_MM:.0e} mm", plot.clamped),
                (x0 + 0.02 * (x1 - x0), y0 * 3.0),
                font.color(&tol_colour),
            )))
            .map_err(err)?;
    }
    let area = chart.plotting_area().get_pixel_range();
    root.present().map_err(err)?;
    Ok([f64::from(area.0.start), f64::from(area.1.start), f64::from(area.0.end - area.0.start), f64::from(area.1.end - area.1.start)])
}
