//! The help overlay: a modal dialog listing the keyboard shortcuts, the canvas's gestures and
//! what the canvas draws (in shapes and words, not colour alone). Opened by its button in the
//! header or the ? key; Esc or its Close button closes it and gives the focus back.

use leptos::html::Dialog;
use leptos::prelude::*;
use wasm_bindgen::JsCast;

/// The page's keys (handled by the window listener in `shortcuts.rs`).
const KEYS: [(&str, &str); 9] = [
    ("Space", "play or pause the iterations"),
    ("← / →", "previous / next iteration"),
    ("Home / End", "first / last iteration"),
    ("+ / −", "zoom in / out about the centre of the view"),
    ("0", "fit the finger's reach to the canvas (at least 4 px per mm)"),
    ("p", "enter or leave presentation mode (the canvas fills the window, larger and in high contrast)"),
    ("?", "open this help"),
    ("Esc", "close this help; leave presentation mode"),
    ("Tab / Shift+Tab", "next / previous control (the focus ring shows where you are)"),
];

/// The keys of the focused canvas.
const CANVAS_KEYS: [(&str, &str); 2] =
    [("← ↑ → ↓", "nudge the target by 0.5 mm (the solver follows)"), ("Shift + arrows", "nudge the target by 5 mm")];

/// The pointer and touch gestures on the canvas.
const GESTURES: [(&str, &str); 5] = [
    (
        "drag the target",
        "solve for each new target; the iterations replay on release. A solid wall stops the target on the wall line: drag on into the object and it slides along the wall",
    ),
    ("click the wall line", "put the target exactly on the wall"),
    ("wheel or pinch", "zoom about the pointer"),
    ("Shift+drag, middle button or two fingers", "pan the view"),
    ("hover or long-press", "the directions of the distal phalanx with which the tip reaches that point"),
];

/// What the canvas draws, told by shape and label as well as by colour.
const LEGEND: [(&str, &str); 8] = [
    (
        "three thick segments between dots labelled M, P, D, E",
        "the phalanges (blue, vermillion, green) and their joints",
    ),
    ("× cross", "the target (pink)"),
    ("numbered dots on a line", "the tip after each iteration (orange)"),
    ("faint grey fingers", "the poses of the earlier iterations"),
    ("shaded band under the line labelled “wall O”", "the wall"),
    ("thick bar on the wall line", "where the tip can touch the wall (green; also in the canvas's text description)"),
    ("outlined, lightly filled region", "the reachable workspace of the tip (sky blue; the checkbox hides it)"),
    ("ellipse around the tip", "the manipulability ellipse (ochre; see the Jacobian panel)"),
];

fn rows(entries: &'static [(&'static str, &'static str)], keys: bool) -> impl IntoView {
    entries
        .iter()
        .map(|(what, does)| {
            let what = if keys { view! { <kbd>{*what}</kbd> }.into_any() } else { view! { {*what} }.into_any() };
            view! {
                <tr>
                    <th scope="row">{what}</th>
                    <td>{*does}</td>
                </tr>
            }
        })
        .collect_view()
}

/// The "Keyboard shortcuts (?)" button and its dialog; `open` is shared with the ? key.
#[component]
pub fn Help(open: RwSignal<bool>) -> impl IntoView {
    let dialog = NodeRef::<Dialog>::new();
    let close_button = NodeRef::<leptos::html::Button>::new();
    // Where the focus was when the dialog opened: it goes back there on close.
    let opener = StoredValue::new_local(None::<web_sys::HtmlElement>);

    Effect::new(move |_| {
        let want = open.get();
        let Some(d) = dialog.get() else { return };
        if want && !d.open() {
            opener.set_value(document().active_element().and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok()));
            if d.show_modal().is_ok()
                && let Some(b) = close_button.get_untracked()
            {
                let _ = b.focus();
            }
        } else if !want && d.open() {
            d.close();
        }
    });
    // Esc (the dialog's own cancel) and the Close button both end in the dialog's close event.
    let on_close = move |_| {
        open.set(false);
        if let Some(e) = opener.get_value().filter(|e| e.is_connected()) {
            let _ = e.focus();
        }
        opener.set_value(None);
    };

    view! {
        <button
            class="help-button"
            data-testid="help-open"
            aria-haspopup="dialog"
            aria-keyshortcuts="?"
            on:click=move |_| open.set(true)
        >
            "Keyboard shortcuts (?)"
        </button>
        <dialog node_ref=dialog class="help" data-testid="help" aria-labelledby="help-title" on:close=on_close>
            <div class="help-head">
                <h2 id="help-title">"Keyboard shortcuts and gestures"</h2>
                <button node_ref=close_button data-testid="help-close" on:click=move |_| open.set(false)>
                    "Close (Esc)"
                </button>
            </div>
            <table>
                <caption>"Keys anywhere on the page (not while typing in a field)"</caption>
                <tbody>{rows(&KEYS, true)}</tbody>
            </table>
            <table>
                <caption>"Keys on the canvas (Tab to it first)"</caption>
                <tbody>{rows(&CANVAS_KEYS, true)}</tbody>
            </table>
            <table>
                <caption>"Gestures on the canvas"</caption>
                <tbody>{rows(&GESTURES, false)}</tbody>
            </table>
            <table>
                <caption>"What the canvas shows"</caption>
                <tbody>{rows(&LEGEND, false)}</tbody>
            </table>
        </dialog>
    }
}
