//! The forces at the wall: the toggle, the pressing-force and friction sliders, the strongest
//! press and the joint torques in words (the canvas draws them from the scene).

use leptos::prelude::*;

use super::dispatch;
use super::toggle::toggle;
use crate::kinematics::DEFAULT_MAX_TORQUE_NMM;
use crate::scene::Forces;
use crate::state::{Action, AppState, FRICTION_RANGE, ForcesAction, PRESS_RANGE_N};

#[component]
pub fn ForcesPanel(state: RwSignal<AppState>) -> impl IntoView {
    let shown = Memo::new(move |_| state.with(|s| s.forces().shown));
    let forces = Memo::new(move |_| state.with(Forces::of_state));
    view! {
        <section class="panel forces" data-testid="forces" aria-label="forces at the wall">
            {toggle(
                state,
                "forces-toggle",
                |s| s.forces().shown,
                |on| Action::Forces(ForcesAction::Show(on)),
                "toggle",
                Some("τ = Jᵀ·F: the joint torques of a press on the wall, and the strongest press"),
                " show the forces at the wall".into_any(),
            )}
            <div class="forces-body" class:hidden=move || !shown.get()>
                {slider(state, Range { testid: "press-force", aria: "pressing force in N", range: PRESS_RANGE_N, step: "1" },
                    |s| format!("pressing force {:.0} N", s.forces().press_n), |s| s.forces().press_n,
                    |n| Action::Forces(ForcesAction::SetPress(n)))}
                {slider(state, Range { testid: "friction", aria: "friction coefficient μ", range: FRICTION_RANGE, step: "0.05" },
                    |s| format!("friction μ = {:.2}", s.forces().friction), |s| s.forces().friction,
                    |mu| Action::Forces(ForcesAction::SetFriction(mu)))}
                <dl class="readouts">
                    <dt>"strongest press"</dt>
                    <dd data-testid="max-press">
                        {move || forces.with(|f| match f {
                            Some(f) => f.press_text(),
                            None => "the tip is not on the wall (within the solver's tolerance)".to_string(),
                        })}
                    </dd>
                    <dt>"joint torques τ = Jᵀ·F"</dt>
                    <dd data-testid="joint-torques">
                        {move || forces.with(|f| f.as_ref().map(Forces::torques_text).unwrap_or_default())}
                    </dd>
                </dl>
                <p class="note">
                    {format!(
                        "Torque limits: {DEFAULT_MAX_TORQUE_NMM} N·mm at every joint, equal round numbers, not a measurement \
                         (no source we could check gives all three). Forces drawn at the tip: the contact force (arrow), \
                         the friction cone (dashed), every force the joints can hold (the polygon), the strongest press (ring) \
                         and the force ellipse (dashed), the forces a torque of {DEFAULT_MAX_TORQUE_NMM} N·mm holds."
                    )}
                </p>
            </div>
        </section>
    }
}

/// A labelled range input over `range` that shows `value` and dispatches `action` with what is set.
/// A slider's hooks and range: its `data-testid`, its aria label, its (min, max) and its step.
struct Range {
    testid: &'static str,
    aria: &'static str,
    range: (f64, f64),
    step: &'static str,
}

fn slider(
    state: RwSignal<AppState>,
    Range { testid, aria, range, step }: Range,
    label: fn(&AppState) -> String,
    value: fn(&AppState) -> f64,
    action: fn(f64) -> Action,
) -> impl IntoView {
    view! {
        <label class="slider">
            <span>{move || state.with(label)}</span>
            <input
                type="range"
                min=range.0
                max=range.1
                step=step
                aria-label=aria
                data-testid=testid
                prop:value=move || state.with(value).to_string()
                on:input=move |ev| {
                    if let Ok(v) = event_target_value(&ev).trim().parse::<f64>() {
                        dispatch(state, action(v));
                    }
                }
            />
        </label>
    }
}
