//! Playback of the iterations: step back, play/pause, step forward, a scrubber and the speed.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState, SPEED_RANGE};

#[component]
pub fn Playback(state: RwSignal<AppState>) -> impl IntoView {
    let last = Memo::new(move |_| state.with(|s| s.trace_len().saturating_sub(1)));
    let playing = Memo::new(move |_| state.with(|s| s.playing()));
    view! {
        <div class="playback" role="group" aria-label="Iterations">
            <button data-testid="step-back" aria-label="step back to the previous iteration" on:click=move |_| dispatch(state, Action::StepBack)>
                "◀ step"
            </button>
            <button
                data-testid="play"
                aria-label=move || if playing.get() { "pause" } else { "play the iterations" }
                on:click=move |_| dispatch(state, if playing.get_untracked() { Action::Pause } else { Action::Play })
            >
                {move || if playing.get() { "❚❚ pause" } else { "▶ play" }}
            </button>
            <button data-testid="step-forward" aria-label="step forward to the next iteration" on:click=move |_| dispatch(state, Action::StepForward)>
                "step ▶"
            </button>
            <input
                type="range"
                min="0"
                step="1"
                data-testid="scrubber"
                aria-label="iteration shown"
                max=move || last.get().to_string()
                prop:value=move || state.with(|s| s.shown().to_string())
                on:input=move |ev| {
                    if let Ok(n) = event_target_value(&ev).parse::<usize>() {
                        dispatch(state, Action::ShowIteration(n));
                    }
                }
            />
            <span class="counter" data-testid="iteration">
                {move || state.with(|s| format!("iteration {} of {}", s.shown(), s.trace_len().saturating_sub(1)))}
            </span>
            <label class="speed">
                "speed "
                <input
                    type="range"
                    min=SPEED_RANGE.0
                    max=SPEED_RANGE.1
                    step="0.5"
                    data-testid="speed"
                    aria-label="iterations per second"
                    prop:value=move || state.with(|s| s.speed().to_string())
                    on:input=move |ev| {
                        if let Ok(v) = event_target_value(&ev).parse::<f64>() {
                            dispatch(state, Action::SetSpeed(v));
                        }
                    }
                />
                <output>{move || state.with(|s| format!("{} it/s", s.speed()))}</output>
            </label>
        </div>
    }
}
