//! The forces at the wall on the finger canvas: the friction cone, the force polygon, the
//! contact force arrow, the strongest press with its value, the force ellipse (dashed) and a
//! torque bar at each joint, all from [`Forces`] (the scene places and scales them).

use plotters::prelude::*;

use super::{Chart, clipped_runs, draw_outlined, rgb};
use crate::scene::{Forces, Palette};
use crate::view::ViewBox;

/// The length of a torque bar at its limit (CSS px).
const BAR_PX: f64 = 44.0;

/// Draws `forces` on `chart`; `px` turns CSS px into device px, `mm_per_px` CSS px into mm.
pub(super) fn draw_forces(
    chart: &mut Chart,
    view: &ViewBox,
    forces: &Forces,
    palette: &Palette,
    dpr: f64,
    mm_per_px: f64,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let px = |v: f64| (v * dpr).round() as u32;
    let colour = rgb(palette.force);
    let tip = forces.tip;
    let line = |chart: &mut Chart, pts: &[[f64; 2]], style: ShapeStyle| -> Result<(), String> {
        for run in clipped_runs(view, pts) {
            chart.draw_series(LineSeries::new(run, style)).map_err(|e| e.to_string())?;
        }
        Ok(())
    };
    // The friction cone: its two edges from the tip into the wall, dashed.
    for edge in forces.cone {
        for run in clipped_runs(view, &[tip, edge]) {
            chart
                .draw_series(DashedLineSeries::new(run, px(5.0), px(4.0), colour.mix(0.8).stroke_width(px(1.5))))
                .map_err(err)?;
        }
    }
    // The polygon of holdable forces, faint, at the tip.
    if let Some(polygon) = &forces.polygon {
        draw_outlined(chart, view, polygon, colour.mix(0.07), colour.mix(0.7).stroke_width(px(1.5)))?;
    }
    // The force ellipse, dashed: the forces a torque of norm τ holds, dual of the manipulability one.
    if let [Some(a), Some(b)] = forces.ellipse {
        let outline: Vec<[f64; 2]> = (0..=72)
            .map(|i| {
                let t = std::f64::consts::TAU * f64::from(i) / 72.0;
                [tip[0] + a[0] * t.cos() + b[0] * t.sin(), tip[1] + a[1] * t.cos() + b[1] * t.sin()]
            })
            .collect();
        let e = rgb(palette.force_ellipse);
        for run in clipped_runs(view, &outline) {
            chart.draw_series(DashedLineSeries::new(run, px(6.0), px(4.0), e.stroke_width(px(2.0)))).map_err(err)?;
        }
    }
    // The contact force: an arrow from the tip, its head two strokes at ±25°.
    let end = forces.arrow_end();
    let (dx, dy) = (end[0] - tip[0], end[1] - tip[1]);
    let len = dx.hypot(dy);
    let bold = colour.stroke_width(px(3.0));
    line(chart, &[tip, end], bold)?;
    if len > 0.0 {
        let head = 9.0 * mm_per_px;
        for turn in [25f64.to_radians(), -25f64.to_radians()] {
            let (c, s) = (turn.cos(), turn.sin());
            let back = [-(dx * c - dy * s) / len * head, -(dx * s + dy * c) / len * head];
            line(chart, &[end, [end[0] + back[0], end[1] + back[1]]], bold)?;
        }
    }
    let font = ("sans-serif", 13.0 * dpr).into_font().color(&colour);
    if view.contains(end) {
        let text = format!("{:.1} N", -forces.force[1]);
        let at = (end[0] + 6.0 * mm_per_px, end[1]);
        chart.draw_series(std::iter::once(Text::new(text, at, font.clone()))).map_err(err)?;
    }
    // The strongest press: a ring where it ends, with its value.
    if let Some(p) = forces.press_point.filter(|p| view.contains(*p)) {
        chart
            .draw_series(std::iter::once(Circle::new((p[0], p[1]), px(5.0), colour.stroke_width(px(2.0)))))
            .map_err(err)?;
        if let crate::kinematics::PressOutcome::Strongest { normal_n, .. } = forces.press {
            let at = (p[0] + 7.0 * mm_per_px, p[1] - 4.0 * mm_per_px);
            let text = format!("strongest press {normal_n:.1} N");
            chart.draw_series(std::iter::once(Text::new(text, at, font.clone()))).map_err(err)?;
        }
    }
    // A bar above each joint: its outline the limit, its fill the share of it the torque uses.
    let small = ("sans-serif", 11.0 * dpr).into_font().color(&colour);
    for bar in &forces.bars {
        let (x, y) = (bar.at[0] - 0.5 * BAR_PX * mm_per_px, bar.at[1] + 14.0 * mm_per_px);
        let (w, h) = (BAR_PX * mm_per_px, 5.0 * mm_per_px);
        if !(view.contains([x, y]) && view.contains([x + w, y + h])) {
            continue;
        }
        let filled = w * bar.share().min(1.0);
        let over = bar.share() > 1.0;
        let fill = if over { rgb(palette.inside) } else { colour };
        chart
            .draw_series(std::iter::once(Rectangle::new([(x, y), (x + filled, y + h)], fill.filled())))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Rectangle::new([(x, y), (x + w, y + h)], colour.stroke_width(px(1.0)))))
            .map_err(err)?;
        let text = format!("{} {:.0}%", bar.name, 100.0 * bar.share());
        chart
            .draw_series(std::iter::once(Text::new(text, (x, y + h + 12.0 * mm_per_px), small.clone())))
            .map_err(err)?;
    }
    Ok(())
}
