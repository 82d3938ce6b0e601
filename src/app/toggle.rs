//! A switch: a checkbox that shows one flag of the state and dispatches the action that sets it.

use leptos::prelude::*;

use super::dispatch;
use crate::state::{Action, AppState};

/// A labelled checkbox: `checked` reads the flag from the state, `action` is what a change
/// dispatches; `class` is added to the label's `toggle` class, `title` is its tooltip.
#[component]
pub fn Toggle(
    state: RwSignal<AppState>,
    testid: &'static str,
    checked: fn(&AppState) -> bool,
    action: fn(bool) -> Action,
    #[prop(optional)] class: Option<&'static str>,
    #[prop(optional)] title: Option<&'static str>,
    children: Children,
) -> impl IntoView {
    let class = class.map_or_else(|| "toggle".to_string(), |c| format!("toggle {c}"));
    view! {
        <label class=class title=title>
            <input
                type="checkbox"
                data-testid=testid
                prop:checked=move || state.with(checked)
                on:change=move |ev| dispatch(state, action(event_target_checked(&ev)))
            />
            {children()}
        </label>
    }
}
