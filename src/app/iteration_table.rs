//! The table of the iterations: pass, joint angles, tip and error, following the scrubber.

use leptos::html::Div;
use leptos::prelude::*;

use crate::kinematics::angle_symbols;
use crate::scene::{TABLE_HALF_WINDOW, TableWindow};
use crate::state::AppState;

/// An error in mm, readable from 10 mm down to 1e-12 mm.
pub(crate) fn format_error(e: f64) -> String {
    if e == 0.0 {
        "0".into()
    } else if e >= 1e-3 {
        format!("{e:.4}")
    } else {
        format!("{e:.2e}")
    }
}

#[component]
pub fn IterationTable(state: RwSignal<AppState>) -> impl IntoView {
    // While the target is dragged the table keeps its rows; it follows on release.
    let window = Memo::new(move |previous: Option<&TableWindow>| {
        state.with(|s| match previous {
            Some(w) if s.dragging() => w.clone(),
            _ => TableWindow::of_state(s, TABLE_HALF_WINDOW),
        })
    });
    let symbols = Memo::new(move |_| state.with(|s| angle_symbols(s.chain().joint_count())));
    let scroller = NodeRef::<Div>::new();

    // Keep the highlighted row in view inside the table's own scroll box (not the page).
    Effect::new(move |_| {
        let shown = window.with(|w| w.shown);
        if let Some(scroll_box) = scroller.get() {
            let selector = format!("[data-testid=\"iteration-row-{shown}\"]");
            if let Ok(Some(row)) = scroll_box.query_selector(&selector)
                && let Ok(row) = wasm_bindgen::JsCast::dyn_into::<web_sys::HtmlElement>(row)
            {
                let top = row.offset_top() - (scroll_box.client_height() - row.offset_height()) / 2;
                scroll_box.set_scroll_top(top.max(0));
            }
        }
    });

    view! {
        <section class="panel iteration-table" data-testid="iteration-table" aria-label="Iterations of the solve">
            <h2>"Iterations"</h2>
            <p class="note" data-testid="iteration-window">
                {move || {
                    window.with(|w| {
                        if w.total == 0 {
                            "no solve yet: drag the target".to_string()
                        } else {
                            format!("rows {}–{} of {} (angles in degrees; hover for radians)", w.first, w.last, w.total)
                        }
                    })
                }}
            </p>
            <div
                class="table-scroll"
                node_ref=scroller
                tabindex="0"
                role="region"
                aria-label="iteration rows (scrolls with the arrow keys)"
                data-testid="iteration-rows"
            >
                <table>
                    <thead>
                        <tr>
                            <th scope="col">"pass"</th>
                            {move || symbols.get().iter().map(|s| view! { <th scope="col">{format!("{s} (°)")}</th> }).collect_view()}
                            <th scope="col">"tip x (mm)"</th>
                            <th scope="col">"tip y (mm)"</th>
                            <th scope="col">"|error| (mm)"</th>
                        </tr>
                    </thead>
                    <tbody>
                        {move || {
                            let joints = symbols.get().len();
                            window.with(|w| {
                                w.rows
                                    .iter()
                                    .map(|row| {
                                        let current = row.pass == w.shown;
                                        let angles = row.q.iter().take(joints).map(|a| {
                                            view! { <td title=format!("{a:.6} rad")>{format!("{:.2}", a.to_degrees())}</td> }
                                        }).collect_view();
                                        view! {
                                            <tr
                                                data-testid=format!("iteration-row-{}", row.pass)
                                                class:shown=current
                                                aria-current=if current { "true" } else { "false" }
                                            >
                                                <th scope="row">{row.pass}</th>
                                                {angles}
                                                <td>{format!("{:.3}", row.tip[0])}</td>
                                                <td>{format!("{:.3}", row.tip[1])}</td>
                                                <td>{format_error(row.error)}</td>
                                            </tr>
                                        }
                                    })
                                    .collect_view()
                            })
                        }}
                    </tbody>
                </table>
            </div>
        </section>
    }
}
