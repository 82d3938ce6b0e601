//! Share and export: the scene in the page's URL and in the browser's storage (restored on
//! load), a "copy link" button, the scene as a JSON file (saved and opened again), the canvas
//! as a PNG picture and the iteration trace as CSV or JSON.
//!
//! The texts are made by the pure [`crate::share`] and [`crate::export`] modules; this file
//! only moves them between the state and the browser (URL, localStorage, clipboard, files).

use std::time::Duration;

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use super::dispatch;
use super::download::download_text;
use crate::export;

use crate::state::{Action, AppState, Notice, SharedScene};

/// Where the last scene is kept in the browser. Written once, here: the page's `<body>` carries
/// it as `data-scene-key`, where www/main.js's "reset scene" reads it to clear the scene.
pub const SCENE_KEY: &str = "finger-ik.scene";
/// What "copy link" says on a page opened from a file (file://), whose link names a file on this disk.
const LOCAL_LINK: &str = "This link works only on this computer: the page is opened from a file (file://), so the link \
     names a file on this disk, which no one else has. To share the scene, save the scene file and send it; \
     \"open scene…\" opens it in any copy of the page.";
/// How long the scene must stay unchanged before the URL and the storage follow it.
const SAVE_DELAY: Duration = Duration::from_millis(250);

fn storage() -> Option<web_sys::Storage> {
    window().local_storage().ok().flatten()
}

/// What was read when the page opened, and what was wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Restored {
    /// "link" or "saved scene", or "scene file" after an import.
    pub source: &'static str,
    /// The fields that could not be read (each fell back to its default).
    pub notices: Vec<Notice>,
    /// The name of a scene file that was not opened (the scene on the page is kept as it was).
    pub kept: Option<String>,
}

/// Loads the scene of the page's link, or else the one kept in the browser, into the state.
pub fn restore(state: RwSignal<AppState>) -> Option<Restored> {
    if let Some(body) = document().body() {
        let _ = body.set_attribute("data-scene-key", SCENE_KEY);
    }
    let search = window().location().search().unwrap_or_default();
    let query = search.strip_prefix('?').unwrap_or(&search).to_string();
    let (source, text) = if !query.is_empty() {
        ("link", query)
    } else {
        let saved = storage().and_then(|s| s.get_item(SCENE_KEY).ok().flatten())?;
        ("saved scene", saved)
    };
    let (mut scene, mut notices) = SharedScene::from_query(&text);
    // Presentation mode comes from a link only: the scene kept in the browser opens on the page.
    scene.present &= source == "link";
    dispatch(state, Action::LoadShared(scene));
    if let Some(refused) = state.with_untracked(|s| s.notice().cloned()) {
        notices.push(refused);
    }
    dispatch(state, Action::StartHistory);
    Some(Restored { source, notices, kept: None })
}

/// Keeps the URL and the browser's storage in step with the scene, a moment after it last
/// changed (not during a drag). Nothing is written until the scene first changes after the
/// page opened: a malformed link does not replace the last good scene kept in the browser, and
/// opening the page does not rewrite its address.
pub fn keep_in_step(state: RwSignal<AppState>) {
    let query = Memo::new(move |_| state.with(|s| (!s.dragging()).then(|| s.shared().to_query())));
    let held = StoredValue::new(Some(query.get_untracked()));
    Effect::new(move |_| {
        let Some(text) = query.get() else { return };
        if let Some(first) = held.get_value() {
            if first.as_deref() == Some(text.as_str()) {
                return;
            }
            held.set_value(None);
        }
        if let Ok(handle) = set_timeout_with_handle(
            move || {
                if super::PANICKED.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                if let Some(s) = storage() {
                    let _ = s.set_item(SCENE_KEY, &text);
                }
                if let Ok(history) = window().history() {
                    let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&format!("?{text}")));
                }
            },
            SAVE_DELAY,
        ) {
            on_cleanup(move || handle.clear());
        }
    });
}

/// The problems of the link or file that was read, above the canvas, until dismissed.
#[component]
pub fn ReadNotices(restored: RwSignal<Option<Restored>>) -> impl IntoView {
    move || {
        let r = restored.get().filter(|r| !r.notices.is_empty())?;
        Some(view! {
            <div class="read-notices" role="alert" data-testid="read-notices">
                <p>
                    {match &r.kept {
                        Some(name) => format!(
                            "The {} could not be read, so “{name}” was not opened: your scene is kept as it was.",
                            r.source
                        ),
                        None => format!(
                            "The {} could not be read in full; these fields use the report's defaults instead:",
                            r.source
                        ),
                    }}
                </p>
                <ul>
                    {r.notices.into_iter().map(|n| view! { <li>{n.message}</li> }).collect_view()}
                </ul>
                <button data-testid="read-notices-close" aria-label="OK, dismiss these messages" on:click=move |_| restored.set(None)>
                    "OK"
                </button>
            </div>
        })
    }
}

/// The page's address without its query and fragment, with `query` as the new query.
fn link_with(query: &str) -> String {
    let href = window().location().href().unwrap_or_default();
    let base = href.split(['?', '#']).next().unwrap_or_default();
    format!("{base}?{query}")
}

/// Reads a scene file the user picked and loads it, all or nothing: a file that is not a whole
/// scene leaves the scene as it was, and its problems go to `restored`.
fn open_scene_file(state: RwSignal<AppState>, restored: RwSignal<Option<Restored>>, input: web_sys::HtmlInputElement) {
    let Some(file) = input.files().and_then(|files| files.get(0)) else { return };
    // The same file can be chosen again later.
    input.set_value("");
    let name = file.name();
    let kept = move |notices: Vec<Notice>| {
        restored.set(Some(Restored { source: "scene file", notices, kept: Some(name.clone()) }));
    };
    if file.size() > crate::share::MAX_SHARED_LEN as f64 {
        return kept(vec![Notice {
            refused: true,
            input: "scene file".into(),
            message: format!(
                "scene file: {} bytes is more than a scene file can be ({} bytes; choose a file saved by \"scene (JSON)\")",
                file.size(),
                crate::share::MAX_SHARED_LEN
            ),
        }]);
    }
    let text = file.text();
    leptos::task::spawn_local(async move {
        let text = wasm_bindgen_futures::JsFuture::from(text).await.ok().and_then(|t| t.as_string());
        let read = text.ok_or_else(|| {
            vec![Notice {
                input: "scene file".into(),
                message: "scene file: the browser could not read it (choose the file again)".into(),
                refused: true,
            }]
        });
        match read.and_then(|text| SharedScene::open_file(&text)) {
            Ok(scene) => {
                dispatch(state, Action::LoadShared(scene));
                let refused = state.with_untracked(|s| s.notice().cloned());
                match refused {
                    Some(notice) if notice.refused => kept(vec![notice]),
                    _ => restored.set(None),
                }
            }
            Err(notices) => kept(notices),
        }
    });
}

#[component]
pub fn Share(state: RwSignal<AppState>, restored: RwSignal<Option<Restored>>) -> impl IntoView {
    let (message, set_message) = signal(None::<String>);
    let (link, set_link) = signal(None::<String>);
    let copy_link = move |_| {
        let href = link_with(&state.with_untracked(|s| s.shared().to_query()));
        set_link.set(Some(href.clone()));
        // A file:// link names a file on this disk: nothing to copy for anyone else.
        if window().location().protocol().is_ok_and(|p| p == "file:") {
            set_message.set(Some(LOCAL_LINK.into()));
            return;
        }
        let promise = window().navigator().clipboard().write_text(&href);
        leptos::task::spawn_local(async move {
            set_message.set(Some(match wasm_bindgen_futures::JsFuture::from(promise).await {
                Ok(_) => "link copied: opening it shows this very scene".into(),
                Err(_) => "the browser did not allow copying: select the link below and copy it".into(),
            }));
        });
    };
    let solved = Memo::new(move |_| state.with(|s| s.solution().is_some_and(|x| !x.trace.is_empty())));
    let report = move |result: Result<(), String>, what: &str| {
        set_message.set(match result {
            Ok(()) => Some(format!("saved {what}")),
            Err(e) => Some(format!("could not save {what}: {e}")),
        });
    };
    let save_scene = move || {
        let (name, text) = state.with_untracked(|s| (export::file_name(s, "scene", "json"), s.shared().to_json()));
        report(download_text(&name, "application/json", &text), &name);
    };
    let trace = move |csv: bool| {
        let (name, text) = state.with_untracked(|s| {
            if csv {
                (export::file_name(s, "trace", "csv"), export::trace_csv(s))
            } else {
                (export::file_name(s, "trace", "json"), export::trace_json(s))
            }
        });
        let result = match text {
            Some(text) => download_text(&name, if csv { "text/csv" } else { "application/json" }, &text),
            None => Err("nothing is solved: drag the target first".into()),
        };
        report(result, &name);
    };
    view! {
        <fieldset class="share">
            <legend>"Share and save"</legend>
            <div class="share-row">
                <button data-testid="copy-link" aria-label="copy link to this scene" on:click=copy_link>
                    "copy link"
                </button>
                <button
                    data-testid="export-scene"
                    aria-label="scene (JSON): save the scene as a file"
                    on:click=move |_| save_scene()
                >
                    "scene (JSON)"
                </button>
                <label class="file-button">
                    "open scene…"
                    <input
                        type="file"
                        accept=".json,application/json"
                        data-testid="import-scene"
                        aria-label="open scene… from a file"
                        on:change=move |ev| {
                            if let Some(input) = ev.target().and_then(|t| t.dyn_into::<web_sys::HtmlInputElement>().ok()) {
                                open_scene_file(state, restored, input);
                            }
                        }
                    />
                </label>
                <button
                    data-testid="reset-scene"
                    aria-label="reset to the report's scene"
                    on:click=move |_| {
                        restored.set(None);
                        dispatch(state, Action::Reset);
                    }
                >
                    "reset"
                </button>
            </div>
            <Show when=move || link.get().is_some()>
                <label class="link-box">
                    "link "
                    <input type="text" readonly data-testid="share-link" prop:value=move || link.get().unwrap_or_default()/>
                </label>
            </Show>
            <super::exports::Exports state message=set_message/>
            <div class="share-row">
                <button
                    data-testid="export-csv"
                    aria-label="trace (CSV): save the iterations"
                    prop:disabled=move || !solved.get()
                    on:click=move |_| trace(true)
                >
                    "trace (CSV)"
                </button>
                <button
                    data-testid="export-json"
                    aria-label="trace (JSON): save the iterations"
                    prop:disabled=move || !solved.get()
                    on:click=move |_| trace(false)
                >
                    "trace (JSON)"
                </button>
            </div>
            <p class="note" data-testid="share-message" role="status">
                {move || message.get()}
                <Show when=move || message.get().as_deref() == Some(LOCAL_LINK)>
                    " "
                    <button
                        data-testid="share-save-scene"
                        aria-label="save the scene file to send instead of the link"
                        on:click=move |_| save_scene()
                    >
                        "save the scene file"
                    </button>
                </Show>
            </p>
        </fieldset>
    }
}
