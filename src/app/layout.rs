//! Page layout helpers: the one-tap jump to the lessons (on a phone they sit far below the
//! canvas) and a watch on an element's CSS box, so the canvas refits whenever the layout
//! resizes it, not only when the window does (a notice appearing under it, browser zoom); and
//! a notice shown beside the control it is about.

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

use crate::state::{AppState, NoticeControl};

/// A button near the top that brings the lesson list into view and focuses its first lesson.
/// The style sheet shows it only where the lessons are out of sight (one column, the phone).
#[component]
pub fn LessonsJump() -> impl IntoView {
    let jump = move |_| {
        let Some(nav) = document().get_element_by_id("lessons") else { return };
        nav.scroll_into_view();
        if let Some(first) =
            nav.query_selector("button").ok().flatten().and_then(|b| b.dyn_into::<web_sys::HtmlElement>().ok())
        {
            let _ = first.focus();
        }
    };
    view! {
        <button class="lessons-jump" data-testid="lessons-jump" aria-controls="lessons" on:click=jump>
            "lessons ↓"
        </button>
    }
}

/// Calls `on_change` whenever the CSS box of `element` changes size (and once at the start).
/// The observer lives as long as the page: the element it watches (the finger canvas) is never
/// unmounted, so its callback is kept for good.
pub fn watch_size(element: &web_sys::Element, on_change: impl Fn() + 'static) {
    let callback = Closure::<dyn FnMut(js_sys::Array, web_sys::ResizeObserver)>::new(move |_, _| on_change());
    if let Ok(observer) = web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()) {
        observer.observe(element);
        callback.forget();
    }
}

/// The current notice, beside `control` when it is that control's (empty otherwise, and then
/// the style sheet hides it). The status area shows the same notice with its input's name.
pub fn notice_here(state: RwSignal<AppState>, control: NoticeControl) -> impl IntoView {
    let message =
        move || state.with(|s| s.notice().filter(|_| s.notice_control() == Some(control)).map(|n| n.message.clone()));
    view! { <p class="notice notice-here" data-testid="notice-here">{message}</p> }
}
