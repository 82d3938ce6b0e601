//! A switch: a checkbox that shows one flag of the state and dispatches the action that sets it.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState};

/// A labelled checkbox: `checked` reads the flag from the state, `action` is what a change
/// dispatches; `class` is the label's class, `title` its tooltip, `text` what it says.
pub fn toggle(
    state: RwSignal<AppState>,
    testid: &'static str,
    checked: fn(&AppState) -> bool,
    action: fn(bool) -> Action,
    class: &'static str,
    title: Option<&'static str>,
    text: AnyView,
) -> impl IntoView {
    view! {
        <label class=class title=title>
            <input
                type="checkbox"
                data-testid=testid
                prop:checked=move || state.with(checked)
                on:change=move |ev| dispatch(state, action(event_target_checked(&ev)))
            />
            {text}
        </label>
    }
}
