//! Runs beyond a single drag: the Cancel button of a long solve, the one-click re-solve with
//! the solver that reaches a target the report's solver failed on, the report's wall sequence
//! as a one-click run, and the trace's tips as JSON for readers and tests.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState, SolverChoice, WallMode};

#[component]
pub fn Runs(state: RwSignal<AppState>) -> impl IntoView {
    let solving = Memo::new(move |_| state.with(|s| s.pending().is_some()));
    let mode = RwSignal::new(WallMode::Waypoints);
    // The JSON is rebuilt only when the trace changes, not on every animation tick.
    let trace_key = Memo::new(move |_| {
        state.with(|s| {
            let trace = s.solution().map(|x| (x.trace.len(), x.iterations, x.tip.x.to_bits(), x.tip.y.to_bits()));
            (trace, s.solid_wall(), s.wall_y().to_bits(), s.solid_outcome().map(|o| o.verdict.name()))
        })
    });
    // The solver the status line offers after the report's solver failed on a reachable target.
    let rescue = Memo::new(move |_| state.with(|s| s.rescue().map(|r| r.solver)));
    let rescue_label = move || {
        let name = match rescue.get() {
            Some(SolverChoice::Closed) => "the closed form",
            Some(SolverChoice::Report) => "the report's solver",
            _ => "the robust solver",
        };
        format!("↻ re-solve with {name}")
    };
    let trace_json = move || {
        let _changed = trace_key.get();
        state.with_untracked(crate::export::tips_json)
    };
    view! {
        <div class="runs" role="group" aria-label="Runs">
            <Show when=move || solving.get()>
                <button data-testid="cancel" aria-label="cancel the solve" on:click=move |_| dispatch(state, Action::Cancel)>
                    "✕ cancel"
                </button>
            </Show>
            <Show when=move || rescue.get().is_some()>
                <button
                    data-testid="resolve-with"
                    aria-label=rescue_label
                    on:click=move |_| {
                        if let Some(solver) = rescue.get_untracked() {
                            dispatch(state, Action::ResolveWith(solver));
                        }
                    }
                >
                    {rescue_label}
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
