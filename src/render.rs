//! The only module that knows plotters-canvas: turns a [`Scene`] into drawing calls.

use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

use crate::scene::Scene;

/// CSS size of the canvas, in CSS pixels.
const CSS_WIDTH: f64 = 880.0;
const CSS_HEIGHT: f64 = 600.0;

const LINK_COLOURS: [RGBColor; 3] = [RGBColor(0, 114, 178), RGBColor(213, 94, 0), RGBColor(0, 158, 115)];
const WALL: RGBColor = RGBColor(120, 120, 120);
const TARGET: RGBColor = RGBColor(204, 121, 167);
const PATH: RGBColor = RGBColor(230, 159, 0);

/// Draws the scene, sized for the screen's device pixel ratio so it stays sharp.
pub fn draw(canvas: &HtmlCanvasElement, scene: &Scene) -> Result<(), String> {
    let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).unwrap_or(1.0).max(1.0);
    canvas.set_width((CSS_WIDTH * dpr).round() as u32);
    canvas.set_height((CSS_HEIGHT * dpr).round() as u32);
    let style = canvas.style();
    style.set_property("width", &format!("{CSS_WIDTH}px")).map_err(|_| "canvas style")?;
    style.set_property("height", &format!("{CSS_HEIGHT}px")).map_err(|_| "canvas style")?;

    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;

    let px = |v: f64| (v * dpr).round() as u32;
    let (margin, x_label, y_label) = (px(14.0), px(48.0), px(72.0));
    let plot_w = f64::from(root.dim_in_pixel().0.saturating_sub(margin + px(28.0) + y_label));
    let plot_h = f64::from(root.dim_in_pixel().1.saturating_sub(2 * margin + x_label));
    let view = scene.view.fit_aspect(plot_w, plot_h);

    let label_font = ("sans-serif", 15.0 * dpr).into_font();
    let mut chart = ChartBuilder::on(&root)
        .margin(margin)
        .margin_right(px(28.0))
        .x_label_area_size(x_label)
        .y_label_area_size(y_label)
        .build_cartesian_2d(view.x_min..view.x_max, view.y_min..view.y_max)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("x (mm)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .y_desc("y (mm)")
        .label_style(label_font.clone())
        .axis_desc_style(label_font.clone())
        .max_light_lines(1)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(|e| e.to_string())?;

    // The wall O = {y ≤ h}: shaded below its edge line.
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(view.x_min, view.y_min), (view.x_max, scene.wall_y)],
            WALL.mix(0.25).filled(),
        )))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(LineSeries::new(
            [(view.x_min, scene.wall_y), (view.x_max, scene.wall_y)],
            WALL.stroke_width(px(2.0)),
        ))
        .map_err(|e| e.to_string())?;

    let wall_font = ("sans-serif", 15.0 * dpr).into_font().color(&RGBColor(70, 70, 70));
    chart
        .draw_series(std::iter::once(Text::new(
            format!("wall O: y ≤ {} mm", scene.wall_y),
            (view.x_min + 0.02 * (view.x_max - view.x_min), scene.wall_y - 0.05 * (view.y_max - view.y_min)),
            wall_font,
        )))
        .map_err(|e| e.to_string())?;

    // The tip path of the iterations, numbered as in the report's figure 15.
    let path: Vec<(f64, f64)> = scene.tip_path.iter().map(|p| (p[0], p[1])).collect();
    chart
        .draw_series(LineSeries::new(path.iter().copied(), PATH.stroke_width(px(2.0))))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(path.iter().map(|&p| Circle::new(p, px(3.5), PATH.filled())))
        .map_err(|e| e.to_string())?;
    let number_font = ("sans-serif", 13.0 * dpr).into_font().color(&RGBColor(150, 90, 0));
    chart
        .draw_series(
            path.iter()
                .enumerate()
                .map(|(i, &p)| Text::new(i.to_string(), (p.0 + 1.2, p.1 + 1.2), number_font.clone())),
        )
        .map_err(|e| e.to_string())?;

    if let Some(t) = scene.target {
        chart
            .draw_series(std::iter::once(Cross::new((t[0], t[1]), px(7.0), TARGET.stroke_width(px(3.0)))))
            .map_err(|e| e.to_string())?;
    }

    // The finger: one coloured segment per phalanx, joints as dots, labelled M, P, D, E.
    for (i, pair) in scene.joints.windows(2).enumerate() {
        let colour = LINK_COLOURS[i % LINK_COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                [(pair[0].at[0], pair[0].at[1]), (pair[1].at[0], pair[1].at[1])],
                colour.stroke_width(px(7.0)),
            ))
            .map_err(|e| e.to_string())?;
    }
    chart
        .draw_series(scene.joints.iter().map(|j| Circle::new((j.at[0], j.at[1]), px(6.0), BLACK.filled())))
        .map_err(|e| e.to_string())?;
    let joint_font = ("sans-serif", 20.0 * dpr).into_font().color(&BLACK);
    chart
        .draw_series(
            scene.joints.iter().map(|j| Text::new(j.label.to_string(), (j.at[0] + 2.0, j.at[1] + 2.5), joint_font.clone())),
        )
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}
