//! Runs beyond a single drag: the Cancel button of a long solve, the report's wall sequence
//! as a one-click run, and the trace's tips as JSON for readers and tests.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState, WallMode};

#[component]
pub fn Runs(state: RwSignal<AppState>) -> impl IntoView {
    let solving = Memo::new(move |_| state.with(|s| s.pending.is_some()));
    let mode = RwSignal::new(WallMode::Waypoints);
    // The JSON is rebuilt only when the trace changes, not on every animation tick.
    let trace_key = Memo::new(move |_| {
        state.with(|s| s.solution.as_ref().map(|x| (x.trace.len(), x.iterations, x.tip.x.to_bits(), x.tip.y.to_bits())))
    });
    let trace_json = move || {
        let _changed = trace_key.get();
        state.with_untracked(|s| s.trace_json())
    };
    view! {
        <div class="runs" role="group" aria-label="Runs">
            <Show when=move || solving.get()>
                <button data-testid="cancel" aria-label="cancel the solve" on:click=move |_| dispatch(state, Action::Cancel)>
                    "✕ cancel"
                </button>
            </Show>
            <label>
                "wall sequence "
                <select
                    data-testid="wall-sequence-mode"
                    aria-label="wall sequence mode"
                    prop:value=move || mode.get().name()
                    on:change=move |ev| {
                        if let Some(m) = WallMode::from_name(&event_target_value(&ev)) {
                            mode.set(m);
                        }
                    }
                >
                    {[WallMode::Waypoints, WallMode::Cartesian]
                        .into_iter()
                        .map(|m| view! { <option value=m.name()>{m.label()}</option> })
                        .collect_view()}
                </select>
            </label>
            <button
                data-testid="wall-sequence"
                aria-label="wall 12 → 18 mm: run the report's wall sequence on y = −18 mm"
                on:click=move |_| dispatch(state, Action::RunWallSequence(mode.get_untracked()))
            >
                "▶ wall 12 → 18 mm"
            </button>
            <script type="application/json" data-testid="trace-json" prop:textContent=trace_json></script>
        </div>
    }
}
