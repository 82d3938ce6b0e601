//! The zoom buttons over the canvas: zoom in, zoom out (about the centre of the view) and fit.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState};

/// How much one click of "+" or "−" zooms.
pub(crate) const ZOOM_STEP: f64 = 2.0;

/// Zooms by `factor` about the centre of the view (the buttons and the + / − keys).
pub(crate) fn zoom_about_centre(state: RwSignal<AppState>, factor: f64) {
    let centre = state.with_untracked(|s| s.view().centre());
    dispatch(state, Action::ZoomAt { centre, factor });
}

/// "+", "−" and "fit", each a 44 px touch target.
#[component]
pub fn ZoomButtons(state: RwSignal<AppState>) -> impl IntoView {
    let zoom = move |factor: f64| zoom_about_centre(state, factor);
    view! {
        <div class="zoom" role="group" aria-label="Zoom">
            <button data-testid="zoom-in" aria-label="zoom in" title="zoom in (or use the wheel)" on:click=move |_| zoom(ZOOM_STEP)>
                "+"
            </button>
            <button data-testid="zoom-out" aria-label="zoom out" title="zoom out" on:click=move |_| zoom(1.0 / ZOOM_STEP)>
                "−"
            </button>
            <button data-testid="zoom-fit" aria-label="fit the finger's reach" title="fit the finger's reach to the canvas" on:click=move |_| dispatch(state, Action::FitView)>
                "fit"
            </button>
        </div>
    }
}
