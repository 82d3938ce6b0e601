//! The error of each iteration on a log scale, on its own canvas, with the shown one marked.

use leptos::html::Canvas;
use leptos::prelude::*;

use crate::render;
use crate::scene::{ERROR_FLOOR_MM, ErrorPlot};
use crate::state::AppState;

#[component]
pub fn ErrorPlotCanvas(state: RwSignal<AppState>) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    // While the target is dragged the plot keeps its last drawing; it follows on release.
    let plot = Memo::new(move |previous: Option<&ErrorPlot>| {
        state.with(|s| match previous {
            Some(p) if s.dragging() => p.clone(),
            _ => ErrorPlot::of_state(s),
        })
    });
    let (draw_error, set_draw_error) = signal(None::<String>);
    let (size, set_size) = signal(0u32);
    let _resize = window_event_listener(leptos::ev::resize, move |_| set_size.update(|n| *n = n.wrapping_add(1)));
    Effect::new(move |_| {
        size.track();
        if let Some(element) = canvas.get() {
            plot.with(|p| match render::draw_error_plot(&element, p) {
                Ok(area) => {
                    // The plot rectangle (device px), for tests and tools.
                    let _ = element
                        .set_attribute("data-plot-area", &format!("{},{},{},{}", area[0], area[1], area[2], area[3]));
                    set_draw_error.set(None);
                }
                Err(e) => set_draw_error.set(Some(format!("drawing the error plot failed: {e}"))),
            });
        }
    });
    view! {
        <section class="panel error-panel" aria-label="Error against iteration">
            <h2>"Distance to the target"</h2>
            <canvas
                node_ref=canvas
                class="error-plot"
                data-testid="error-plot"
                role="img"
                aria-label=move || plot.with(|p| format!(
                    "|error| in mm against iteration on a log scale, {} iterations, tolerance {} mm",
                    p.points.len(), p.tolerance
                ))
            ></canvas>
            <p class="note" data-testid="error-floor">
                {move || plot.with(|p| (p.clamped > 0).then(|| format!(
                    "{} exact hit(s) (error 0) are drawn at the floor {ERROR_FLOOR_MM:.0e} mm of the log axis.", p.clamped
                )))}
            </p>
            <p class="error" data-testid="error-plot-error">{move || draw_error.get()}</p>
        </section>
    }
}
