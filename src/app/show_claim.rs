//! "Show this" on a claim of the lesson card (its scene set and its construction drawn on the
//! canvas), and the card's note when the scene is no longer the one its claims describe, with
//! the button that restores it.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState, Lesson};

/// The button on one claim: sets the claim's scene and draws its construction.
#[component]
pub fn ShowClaimButton(state: RwSignal<AppState>, id: &'static str) -> impl IntoView {
    let shown = Memo::new(move |_| state.with(|s| s.claim_shown() == Some(id)));
    view! {
        <button
            class="show-claim"
            data-testid="show-claim"
            aria-pressed=move || shown.get().to_string()
            title="set up the scene of this claim and draw its construction on the canvas"
            on:click=move |_| dispatch(state, Action::ShowClaim(id.to_string()))
        >
            "show this"
        </button>
    }
}

/// The card's note when the scene has changed under it: what differs, and one click (undoable)
/// back to the lesson's scene. Nothing while the scene is the lesson's.
#[component]
pub fn StaleNote(state: RwSignal<AppState>, lesson: Lesson) -> impl IntoView {
    let differs = Memo::new(move |_| state.with(|s| s.stale(lesson)));
    move || {
        let differs = differs.get();
        (!differs.is_empty()).then(|| {
            view! {
                <p class="lesson-stale" data-testid="lesson-stale" role="status">
                    "This card describes the report's scene, not this one: " {differs.join("; ")} ". "
                    <button data-testid="lesson-restore" on:click=move |_| dispatch(state, Action::OpenLesson(lesson))>
                        "restore the report's scene"
                    </button>
                </p>
            }
        })
    }
}
