//! The page's keyboard shortcuts: one keydown listener on the window that plays, steps, zooms,
//! enters and leaves presentation mode (p, Esc) and opens the help overlay. It leaves alone keys
//! typed into fields, keys a focused button uses (Space, Enter) and the keys the focused canvas
//! handles itself (arrows nudge the target), and follows the viewer's `prefers-reduced-motion`
//! setting into the state.

use leptos::ev;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;
use web_sys::KeyboardEvent;

use super::dispatch;
use super::zoom::{ZOOM_STEP, zoom_about_centre};
use crate::state::{Action, AppState};

/// What a key does on the page.
enum Shortcut {
    Act(Action),
    Zoom(f64),
    PlayPause,
    First,
    Last,
    Help,
    /// Enter or leave presentation mode.
    Present,
    /// Leave presentation mode (Esc); nothing outside it.
    LeavePresentation,
}

fn shortcut(key: &str, on_button: bool) -> Option<Shortcut> {
    Some(match key {
        " " | "Spacebar" if !on_button => Shortcut::PlayPause,
        "ArrowLeft" => Shortcut::Act(Action::StepBack),
        "ArrowRight" => Shortcut::Act(Action::StepForward),
        "Home" => Shortcut::First,
        "End" => Shortcut::Last,
        "+" | "=" => Shortcut::Zoom(ZOOM_STEP),
        "-" | "−" => Shortcut::Zoom(1.0 / ZOOM_STEP),
        "0" => Shortcut::Act(Action::FitView),
        "?" => Shortcut::Help,
        "p" | "P" => Shortcut::Present,
        "Escape" | "Esc" => Shortcut::LeavePresentation,
        _ => return None,
    })
}

/// Listens for the shortcuts on the window while the app is mounted.
pub(crate) fn install(state: RwSignal<AppState>, help_open: RwSignal<bool>) {
    let handle = window_event_listener(ev::keydown, move |ev: KeyboardEvent| {
        // The open dialog has the keyboard (Esc closes it); the canvas's own keys are done;
        // browser and system shortcuts keep their modifiers.
        if help_open.get_untracked() || ev.default_prevented() || ev.ctrl_key() || ev.meta_key() || ev.alt_key() {
            return;
        }
        // Only on the page itself, the canvas and buttons: never in inputs, selects, text areas,
        // scroll boxes or anything else that uses keys of its own.
        let tag =
            ev.target().and_then(|t| t.dyn_into::<web_sys::Element>().ok()).map(|e| e.tag_name().to_ascii_lowercase());
        let on_button = match tag.as_deref() {
            None | Some("body" | "html" | "canvas") => false,
            Some("button") => true,
            Some(_) => return,
        };
        let Some(action) = shortcut(&ev.key(), on_button) else { return };
        let presenting = state.with_untracked(AppState::presenting);
        if matches!(action, Shortcut::LeavePresentation) && !presenting {
            return;
        }
        if ev.repeat() && matches!(action, Shortcut::PlayPause | Shortcut::Help) {
            return ev.prevent_default();
        }
        ev.prevent_default();
        match action {
            Shortcut::Act(action) => dispatch(state, action),
            Shortcut::Zoom(factor) => zoom_about_centre(state, factor),
            Shortcut::PlayPause => {
                dispatch(state, if state.with_untracked(|s| s.playing()) { Action::Pause } else { Action::Play });
            }
            Shortcut::First => {
                dispatch(state, Action::Pause);
                dispatch(state, Action::ShowIteration(0));
            }
            Shortcut::Last => {
                dispatch(state, Action::Pause);
                dispatch(state, Action::ShowIteration(usize::MAX));
            }
            Shortcut::Help => help_open.set(true),
            Shortcut::Present => dispatch(state, Action::Present(!presenting)),
            Shortcut::LeavePresentation => dispatch(state, Action::Present(false)),
        }
    });
    on_cleanup(move || handle.remove());
}

/// Sets [`AppState::reduced_motion`] from `prefers-reduced-motion: reduce` now and whenever the
/// viewer changes the setting (the listener lives as long as the page: the app is mounted once).
pub(crate) fn follow_reduced_motion(state: RwSignal<AppState>) {
    let Ok(Some(query)) = window().match_media("(prefers-reduced-motion: reduce)") else { return };
    dispatch(state, Action::SetReducedMotion(query.matches()));
    let watched = query.clone();
    let on_change = Closure::<dyn Fn()>::new(move || dispatch(state, Action::SetReducedMotion(watched.matches())));
    if query.add_event_listener_with_callback("change", on_change.as_ref().unchecked_ref()).is_ok() {
        on_change.forget();
    }
}
