//! Playback of the iterations: step back, play/pause, step forward, a scrubber (with where the
//! passes start to repeat), "jump to where it gets stuck", and the speed: a logarithmic slider
//! and "auto".

use leptos::prelude::*;

use super::dispatch;
use super::toggle::toggle;
use crate::state::{Action, AppState, SPEED_SLIDER_STEPS, rate_words, slider_of_speed, speed_of_slider};

#[component]
pub fn Playback(state: RwSignal<AppState>) -> impl IntoView {
    let last = Memo::new(move |_| state.with(|s| s.trace_len().saturating_sub(1)));
    let playing = Memo::new(move |_| state.with(|s| s.playing()));
    let rate = Memo::new(move |_| state.with(AppState::playback_rate));
    // Where the run gets stuck, or why it does not (a scan of the trace: once per solve).
    let stuck = Memo::new(move |_| state.with(AppState::stuck_from));
    let note = Memo::new(move |_| state.with(AppState::scrubber_note));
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
                aria-describedby="repeat-note"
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
            // What the scrubber's range leaves out: the passes that repeat (empty, and hidden by
            // the stylesheet, when the trace has every pass).
            <span class="repeat-note" id="repeat-note" data-testid="repeat-note">
                {move || note.get().unwrap_or_default()}
            </span>
            <button
                data-testid="jump-to-stuck"
                aria-label="jump to where it gets stuck"
                // Not `disabled`: a click on a run that does not get stuck says why (a notice),
                // and the tooltip shows either way.
                aria-disabled=move || if stuck.get().is_err() { "true" } else { "false" }
                title=move || match stuck.get() {
                    Ok(pass) => format!("show pass {pass}, where the run stops getting nearer to the target"),
                    Err(why) => format!("nothing to jump to: {why}"),
                }
                on:click=move |_| dispatch(state, Action::JumpToStuck)
            >
                "⤓ stuck"
            </button>
            // (The output's unit names the slider, which keeps the row on one line on a projector.)
            <label class="speed">
                <input
                    type="range"
                    min="0"
                    max=SPEED_SLIDER_STEPS
                    step="1"
                    data-testid="speed"
                    aria-label="iterations per second (logarithmic)"
                    aria-valuetext=move || rate_words(rate.get())
                    prop:value=move || slider_of_speed(rate.get()).round().to_string()
                    on:input=move |ev| {
                        if let Ok(v) = event_target_value(&ev).parse::<f64>() {
                            dispatch(state, Action::SetSpeed(speed_of_slider(v)));
                        }
                    }
                />
                <output data-testid="speed-rate" data-rate=move || rate.get().to_string()>{move || rate_words(rate.get())}</output>
            </label>
            {toggle(
                state,
                "speed-auto",
                AppState::auto_speed,
                Action::SetAutoSpeed,
                "speed-auto",
                Some("play any run in about ten seconds: its passes ÷ 10 s, between 0.5 and 200 iterations per second"),
                "auto".into_any(),
            )}
        </div>
    }
}
