//! Share and export: the canvas as a PNG picture, the iteration trace as CSV or JSON.
//!
//! The files are made by the pure [`crate::export`] module; this component only turns text
//! into a download (a Blob behind an object URL, clicked through a temporary link).

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use crate::export;
use crate::state::AppState;

/// Downloads `text` as a file named `name` of type `mime`.
fn download_text(name: &str, mime: &str, text: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options).map_err(|_| "the browser refused to make the file")?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| "the browser refused a link to the file")?;
    let clicked = click_link(name, &url);
    // The download reads the Blob after this returns: free it a little later.
    set_timeout(
        move || {
            let _ = web_sys::Url::revoke_object_url(&url);
        },
        std::time::Duration::from_secs(30),
    );
    clicked
}

/// Clicks a temporary `<a download>` to `href`.
fn click_link(name: &str, href: &str) -> Result<(), String> {
    let document = document();
    let link = document
        .create_element("a")
        .ok()
        .and_then(|e| e.dyn_into::<web_sys::HtmlAnchorElement>().ok())
        .ok_or("the page could not make a download link")?;
    link.set_href(href);
    link.set_download(name);
    link.click();
    Ok(())
}

/// The chain canvas as a PNG file.
fn download_png(name: &str) -> Result<(), String> {
    let canvas = document()
        .query_selector("[data-testid=canvas]")
        .ok()
        .flatten()
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or("no canvas to save")?;
    let url = canvas.to_data_url_with_type("image/png").map_err(|_| "the browser refused to encode the canvas")?;
    click_link(name, &url)
}

#[component]
pub fn Share(state: RwSignal<AppState>) -> impl IntoView {
    let (message, set_message) = signal(None::<String>);
    let solved = Memo::new(move |_| state.with(|s| s.solution.as_ref().is_some_and(|x| !x.trace.is_empty())));
    let report = move |result: Result<(), String>, what: &str| {
        set_message.set(match result {
            Ok(()) => Some(format!("saved {what}")),
            Err(e) => Some(format!("could not save {what}: {e}")),
        });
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
            <legend>"Save"</legend>
            <div class="share-row">
                <button
                    data-testid="export-png"
                    aria-label="save the canvas as a PNG picture"
                    on:click=move |_| {
                        let name = state.with_untracked(|s| export::file_name(s, "canvas", "png"));
                        report(download_png(&name), &name);
                    }
                >
                    "picture (PNG)"
                </button>
                <button
                    data-testid="export-csv"
                    aria-label="save the iteration trace as CSV"
                    prop:disabled=move || !solved.get()
                    on:click=move |_| trace(true)
                >
                    "trace (CSV)"
                </button>
                <button
                    data-testid="export-json"
                    aria-label="save the iteration trace as JSON"
                    prop:disabled=move || !solved.get()
                    on:click=move |_| trace(false)
                >
                    "trace (JSON)"
                </button>
            </div>
            <p class="note" data-testid="share-message" role="status">{move || message.get()}</p>
        </fieldset>
    }
}
