//! The fit view drawn for the plot's size ([`Action::PlotResized`], `ViewBox::fit_on`): at least
//! 4 CSS px per mm on a plot too small to draw the whole reach that large, so that browser zoom,
//! which shrinks the plot in CSS px, enlarges the drawing on the screen. Zoom and pan start from
//! the view as drawn; the fit view follows the finger; a resize is no step and keeps the notice.

use finger_ik::kinematics::Finger;
use finger_ik::state::{Action, AppState, Bound};
use finger_ik::view::ViewBox;
use wasm_bindgen_test::wasm_bindgen_test;

/// The index finger's reach box, written out: total length 39.8 + 22.4 + 15.8 = 78 mm, 8 % more,
/// 0.55 of it behind M, 1.1 in front, 1 below and 0.95 above.
fn index_reach() -> ViewBox {
    let r = 78.0 * 1.08;
    ViewBox { x_min: -0.55 * r, x_max: 1.1 * r, y_min: -r, y_max: 0.95 * r }
}

/// CSS px per mm that `view` is drawn at on a plot of `plot` CSS px (grown to the plot's aspect).
fn scale(view: &ViewBox, plot: [f64; 2]) -> f64 {
    (plot[0] / (view.x_max - view.x_min)).min(plot[1] / (view.y_max - view.y_min))
}

fn resized(plot: [f64; 2]) -> AppState {
    let mut s = AppState::default();
    s.apply(Action::PlotResized(plot));
    s
}

#[test]
#[wasm_bindgen_test]
fn a_plot_too_small_for_the_whole_reach_at_4_px_per_mm_draws_less_of_it_at_that_scale() {
    let reach = index_reach();
    // 1280×720 beside the playback column: the whole reach would be 3.28 px/mm.
    let plot = [482.0, 538.0];
    assert!(scale(&reach, plot) < 3.3);
    let shown = resized(plot).view();
    assert!((scale(&shown, plot) - 4.0).abs() < 1e-9, "{shown:?}");
    // About the reach's centre, inside it, keeping most of it.
    let c = |v: &ViewBox| [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
    assert!((c(&shown)[0] - c(&reach)[0]).abs() < 1e-9 && (c(&shown)[1] - c(&reach)[1]).abs() < 1e-9);
    assert!(shown.y_min > reach.y_min && shown.y_max < reach.y_max);
    assert!((shown.y_max - shown.y_min) / (reach.y_max - reach.y_min) > 0.8);
    // A plot that draws the whole reach at 4 px/mm or more shows all of it (1920×1080: 805×898).
    let large = resized([805.0, 898.0]).view();
    assert_eq!(large, reach);
    assert!(scale(&large, [805.0, 898.0]) > 5.4);
    // A small plot keeps at least 60 % of the reach per side: 853×480 CSS px is a 428×300 plot.
    let small = resized([428.0, 300.0]).view();
    let kept = (small.y_max - small.y_min) / (reach.y_max - reach.y_min);
    assert!((kept - 0.6).abs() < 1e-9, "{kept}");
    // A phone's plot (under 400 CSS px wide) shows the whole reach, however small.
    assert_eq!(resized([244.0, 420.0]).view(), reach);
}

/// Zoom in numbers: a screen at 150 % browser zoom gives the page 2/3 of its CSS px, and the plot
/// what the page's layout leaves of them (measured on the page in Chromium: www/e2e/layout.test.js
/// checks the same on the page itself). Drawn in screen px per mm, 1.5× the CSS px per mm zoomed.
#[test]
#[wasm_bindgen_test]
fn zoom_at_150_percent_draws_the_fit_view_larger_on_the_screen() {
    // (screen, its plot at 100 %, its plot at 150 %), CSS px.
    let screens = [
        ("1280×720", [482.0, 538.0], [428.0, 300.0]),
        ("1366×768", [537.0, 586.0], [468.0, 332.0]),
        ("1920×1080", [805.0, 898.0], [482.0, 538.0]),
    ];
    for (screen, plain_plot, zoomed_plot) in screens {
        let plain = scale(&resized(plain_plot).view(), plain_plot);
        let zoomed = 1.5 * scale(&resized(zoomed_plot).view(), zoomed_plot);
        assert!(zoomed > plain * 1.05, "{screen}: {zoomed} screen px/mm at 150 %, {plain} at 100 %");
        // Without the floor, the whole reach fitted to the zoomed plot is drawn smaller.
        let whole = 1.5 * scale(&index_reach(), zoomed_plot);
        assert!(whole < plain, "{screen}: the whole reach would be {whole} px/mm, {plain} at 100 %");
    }
}

#[test]
#[wasm_bindgen_test]
fn zoom_and_pan_start_from_the_view_as_drawn() {
    let plot = [482.0, 538.0];
    let mut s = resized(plot);
    let drawn = s.view();
    let centre = [(drawn.x_min + drawn.x_max) / 2.0, (drawn.y_min + drawn.y_max) / 2.0];
    s.apply(Action::ZoomAt { centre, factor: 1.25 });
    let zoomed = s.view();
    // 1.25× the drawn scale, not 1.25× the whole reach's (which would be smaller than drawn).
    assert!((scale(&zoomed, plot) - 1.25 * 4.0).abs() < 1e-9, "{zoomed:?}");
    // A resize no longer changes a view the user chose.
    s.apply(Action::PlotResized([805.0, 898.0]));
    assert_eq!(s.view(), zoomed);
    // Fit brings the fit view back, drawn for the plot of the moment.
    s.apply(Action::FitView);
    assert_eq!(s.view(), index_reach());
    s.apply(Action::PlotResized(plot));
    assert!((scale(&s.view(), plot) - 4.0).abs() < 1e-9);
}

#[test]
#[wasm_bindgen_test]
fn the_fit_view_follows_the_finger_and_a_resize_is_no_step() {
    let mut s = AppState::default();
    // A refused input's notice stays through a resize, which is nothing to undo.
    s.apply(Action::SetTarget([20.0, -30.0]));
    s.apply(Action::SetLimit { joint: 1, bound: Bound::Min, value: 3.0 });
    let notice = s.notice().cloned();
    assert!(notice.is_some(), "PIP min above its max is refused");
    let depth = s.undo_depth();
    s.apply(Action::PlotResized([805.0, 898.0]));
    assert_eq!(s.notice().cloned(), notice);
    assert_eq!((s.undo_depth(), s.undo_step()), (depth, Some("target")), "the resize is no step to undo");
    // The thumb (31.6 + 21.7 = 53.3 mm): the fit view becomes the thumb's reach.
    s.apply(Action::SelectFinger(Finger::Thumb));
    let r = 53.3 * 1.08;
    let v = s.view();
    for (got, want) in [(v.x_min, -0.55 * r), (v.x_max, 1.1 * r), (v.y_min, -r), (v.y_max, 0.95 * r)] {
        assert!((got - want).abs() < 1e-9, "{v:?}");
    }
}
