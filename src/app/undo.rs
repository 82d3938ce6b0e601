//! Undo and redo: two buttons that say what they take back or bring back ("undo reset"), the
//! keys Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y, and the notice of a lesson or the wall sequence that
//! switched the finger or model, with one button back to the scene before it.

use leptos::ev;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::KeyboardEvent;

use super::dispatch;
use crate::state::{Action, AppState};

/// What a key with Ctrl (or ⌘) does: undo, redo, or nothing of ours.
fn history_key(key: &str, shift: bool) -> Option<Action> {
    match key {
        "z" | "Z" if shift => Some(Action::Redo),
        "z" | "Z" => Some(Action::Undo),
        "y" | "Y" if !shift => Some(Action::Redo),
        _ => None,
    }
}

/// Whether the key goes to a field that undoes its own typing (text and number fields).
fn types_text(target: Option<web_sys::EventTarget>) -> bool {
    let Some(element) = target.and_then(|t| t.dyn_into::<web_sys::HtmlElement>().ok()) else { return false };
    if element.is_content_editable() || element.tag_name().eq_ignore_ascii_case("textarea") {
        return true;
    }
    element
        .dyn_into::<web_sys::HtmlInputElement>()
        .is_ok_and(|input| !matches!(input.type_().as_str(), "range" | "checkbox" | "radio" | "button" | "file"))
}

/// Listens for Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y on the window while the app is mounted.
fn install_keys(state: RwSignal<AppState>) {
    let handle = window_event_listener(ev::keydown, move |ev: KeyboardEvent| {
        if ev.default_prevented() || !(ev.ctrl_key() || ev.meta_key()) || ev.alt_key() || types_text(ev.target()) {
            return;
        }
        if let Some(action) = history_key(&ev.key(), ev.shift_key()) {
            ev.prevent_default();
            dispatch(state, action);
        }
    });
    on_cleanup(move || handle.remove());
}

/// The undo and redo buttons, each naming its step, disabled with nothing to do.
#[component]
pub fn UndoRedo(state: RwSignal<AppState>) -> impl IntoView {
    install_keys(state);
    let undo = Memo::new(move |_| state.with(|s| s.undo_step()));
    let redo = Memo::new(move |_| state.with(|s| s.redo_step()));
    let label = |verb: &str, step: Option<&str>| step.map_or(verb.to_string(), |what| format!("{verb} {what}"));
    view! {
        <div class="history-buttons" role="group" aria-label="undo and redo">
            <button
                data-testid="undo"
                title="Ctrl+Z"
                prop:disabled=move || undo.get().is_none()
                on:click=move |_| dispatch(state, Action::Undo)
            >
                {move || format!("↶ {}", label("undo", undo.get()))}
            </button>
            <button
                data-testid="redo"
                title="Ctrl+Shift+Z or Ctrl+Y"
                prop:disabled=move || redo.get().is_none()
                on:click=move |_| dispatch(state, Action::Redo)
            >
                {move || format!("{} ↷", label("redo", redo.get()))}
            </button>
        </div>
    }
}

/// "switched to the index finger, coupled model, for the wall sequence", with a button that
/// brings the scene before it back; shown until the next step. The paragraph stays in the page
/// (hidden when there is nothing to say), so screen readers hear it when the text comes.
#[component]
pub fn SwitchNotice(state: RwSignal<AppState>) -> impl IntoView {
    let switched = Memo::new(move |_| state.with(|s| s.switched().map(str::to_string)));
    view! {
        <p class="switch-notice" data-testid="switch-notice" role="status" prop:hidden=move || switched.get().is_none()>
            <span>{move || switched.get().unwrap_or_default()}</span>
            <button data-testid="switch-back" on:click=move |_| dispatch(state, Action::BackToScene)>
                "back to your scene"
            </button>
        </p>
    }
}
