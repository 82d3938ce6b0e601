//! The construction of the claim shown ("show this"), drawn over the finger in the palette's
//! construction colour: poses as thin dashed lines, circles, discs at points, ranges on the wall with
//! their ends labelled, segments, arcs, and every label on a box of the canvas's colour.

use plotters::prelude::*;

use super::{Chart, clipped_runs, css, rgb, text_width};
use crate::scene::{Construction, Label, Mark, Palette};
use crate::view::Viewport;

/// How many segments a full circle is drawn with.
const CIRCLE_STEPS: usize = 360;

/// Label text size (CSS px).
const LABEL_PX: f64 = 14.0;

/// A label on a box, beside its point (device px from the point: 8 CSS px right, or left).
fn boxed(
    context: &web_sys::CanvasRenderingContext2d,
    label: &Label,
    viewport: &Viewport,
    dpr: f64,
    colour: RGBColor,
    background: RGBColor,
) {
    if !viewport.view.contains(label.at) {
        return;
    }
    let size = LABEL_PX * dpr;
    context.set_font(&format!("{size}px sans-serif"));
    let width = text_width(context, &label.text, size);
    context.set_font(&format!("{size}px sans-serif"));
    let [px, py] = viewport.to_pixel(label.at);
    let pad = 0.2 * size;
    // Kept whole inside the plot: a label cut at the edge would read as another number
    // ("8.76 mm" for r_min = 18.76 mm).
    // On its side of the point; one that would run off the plot's left edge (over the axis'
    // numbers, which cover it) goes right of its point instead.
    let lo = viewport.left + pad;
    let x = if label.left { px - 8.0 * dpr - width } else { px + 8.0 * dpr };
    let x = if x < lo { (px + 8.0 * dpr).max(lo) } else { x };
    let y = py - 0.6 * size;
    context.set_fill_style_str(&css(background, 0.85));
    context.fill_rect(x - pad, y - pad, width + 2.0 * pad, 1.2 * size + 2.0 * pad);
    context.set_fill_style_str(&css(colour, 1.0));
    context.set_text_baseline("top");
    context.set_text_align("left");
    let _ = context.fill_text(&label.text, x, y + 0.05 * size);
}

/// Draws `construction` on the chart (world mm) and its labels on the context (device px).
pub(super) fn draw_construction(
    chart: &mut Chart,
    context: &web_sys::CanvasRenderingContext2d,
    construction: &Construction,
    viewport: &Viewport,
    dpr: f64,
    palette: &Palette,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let view = viewport.view;
    let px = |v: f64| (v * dpr).round() as u32;
    let colour = rgb(palette.construction);
    let mm = viewport.mm_per_css_px(dpr);
    let mut labels: Vec<Label> = Vec::new();
    let line = |chart: &mut Chart, pts: &[[f64; 2]], dashed: bool, width: f64| -> Result<(), String> {
        for run in clipped_runs(&view, pts) {
            if dashed {
                chart
                    .draw_series(DashedLineSeries::new(run, px(6.0), px(4.0), colour.stroke_width(px(width))))
                    .map_err(err)?;
            } else {
                chart.draw_series(LineSeries::new(run, colour.stroke_width(px(width)))).map_err(err)?;
            }
        }
        Ok(())
    };
    let ring = |chart: &mut Chart, at: [f64; 2], r: f64| -> Result<(), String> {
        if view.contains(at) {
            chart
                .draw_series(std::iter::once(Circle::new((at[0], at[1]), px(r), colour.stroke_width(px(2.5)))))
                .map_err(err)?;
        }
        Ok(())
    };
    for mark in &construction.marks {
        match mark {
            Mark::Pose { joints, label } => {
                line(chart, joints, true, 2.5)?;
                for j in joints {
                    ring(chart, *j, 4.0)?;
                }
                labels.extend(label.clone());
            }
            Mark::Circle { centre, r, dashed, label } => {
                let pts: Vec<[f64; 2]> = (0..=CIRCLE_STEPS)
                    .map(|i| {
                        let a = std::f64::consts::TAU * i as f64 / CIRCLE_STEPS as f64;
                        [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
                    })
                    .collect();
                line(chart, &pts, *dashed, 2.5)?;
                labels.extend(label.clone());
            }
            Mark::Point { at, label } => {
                // A disc over whatever is there (the finger's tip, the target): the point itself.
                if view.contains(*at) {
                    chart
                        .draw_series(std::iter::once(Circle::new((at[0], at[1]), px(6.0), colour.filled())))
                        .map_err(err)?;
                }
                labels.extend(label.clone());
            }
            Mark::Range { x, y, row, name } => {
                // Bars below the wall's bars and their labels: 48 CSS px, 34 more per row; each end a
                // tick from the wall line to its bar, its label beside the bar, outside the range.
                let bar_y = y - (48.0 + 34.0 * f64::from(*row)) * mm;
                line(chart, &[[x[0], bar_y], [x[1], bar_y]], *row > 0, 4.0)?;
                for end in x {
                    line(chart, &[[*end, *y], [*end, bar_y]], false, 2.0)?;
                }
                labels.push(Label { text: format!("x = {} mm", num(x[0])), at: [x[0], bar_y], left: true });
                labels.push(Label { text: format!("x = {} mm: {name}", num(x[1])), at: [x[1], bar_y], left: false });
            }
            Mark::Segment { from, to, dashed, arrow, label } => {
                line(chart, &[*from, *to], *dashed, 2.5)?;
                if *arrow {
                    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
                    let len = dx.hypot(dy);
                    if len > 0.0 {
                        let head = (12.0 * mm).min(0.5 * len);
                        let (ux, uy) = (dx / len, dy / len);
                        for turn in [0.45_f64, -0.45] {
                            let (c, s) = (turn.cos(), turn.sin());
                            let back = [to[0] - head * (ux * c - uy * s), to[1] - head * (uy * c + ux * s)];
                            line(chart, &[*to, back], false, 2.5)?;
                        }
                    }
                }
                labels.extend(label.clone());
            }
            Mark::Arc { centre, r, angles, label } => {
                let steps = 90;
                let pts: Vec<[f64; 2]> = (0..=steps)
                    .map(|i| {
                        let a = angles[0] + (angles[1] - angles[0]) * i as f64 / f64::from(steps);
                        [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
                    })
                    .collect();
                line(chart, &pts, false, 3.0)?;
                labels.extend(label.clone());
            }
        }
    }
    for label in &labels {
        boxed(context, label, viewport, dpr, colour, rgb(palette.label_box));
    }
    Ok(())
}

/// A length on a range's end, with a real minus sign.
fn num(v: f64) -> String {
    format!("{v:.2}").replace('-', "−")
}
