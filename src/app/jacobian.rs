//! The Jacobian at the pose shown: J, det J or the manipulability, the singular values, and a
//! warning near a singular pose.

use leptos::prelude::*;

use crate::scene::{ELLIPSE_SCALE_RAD, JacobianPanel, NEAR_SINGULAR_RATIO};
use crate::state::AppState;

#[component]
pub fn Jacobian(state: RwSignal<AppState>) -> impl IntoView {
    let panel = Memo::new(move |_| state.with(|s| JacobianPanel::at(s.chain(), &s.pose())));
    let symbols = Memo::new(move |_| state.with(|s| s.chain().variable_symbols()));
    view! {
        <section class="panel jacobian" data-testid="jacobian" aria-label="Jacobian at the pose shown">
            <h2>"Jacobian J = ∂(x, y)/∂u at the pose shown"</h2>
            <table class="matrix" data-testid="jacobian-matrix">
                <thead>
                    <tr>
                        <td></td>
                        {move || symbols.get().iter().map(|s| view! { <th scope="col">{format!("∂/∂{s}")}</th> }).collect_view()}
                    </tr>
                </thead>
                <tbody>
                    {move || panel.with(|p| {
                        ["x", "y"].iter().zip(&p.rows).map(|(name, row)| view! {
                            <tr>
                                <th scope="row">{*name}</th>
                                {row.iter().map(|v| view! { <td>{format!("{v:.3}")}</td> }).collect_view()}
                            </tr>
                        }).collect_view()
                    })}
                </tbody>
            </table>
            <p class="note">"entries in mm per rad (mm)"</p>
            <dl class="readouts">
                {move || panel.with(|p| match p.det {
                    Some(det) => view! {
                        <dt>"det J"</dt>
                        <dd data-testid="jacobian-det">{format!("{det:.3} mm²")}</dd>
                    }.into_any(),
                    None => view! {
                        <dt>"manipulability w = √det(J Jᵀ)"</dt>
                        <dd data-testid="jacobian-manipulability">{format!("{:.3} mm²", p.manipulability)}</dd>
                    }.into_any(),
                })}
                <dt>"singular values σ₁, σ₂"</dt>
                <dd data-testid="jacobian-singular-values">
                    {move || panel.with(|p| format!(
                        "{:.3} mm, {:.3} mm (σ₂/σ₁ = {:.3})",
                        p.singular_values[0],
                        p.singular_values[1],
                        if p.singular_values[0] > 0.0 { p.singular_values[1] / p.singular_values[0] } else { 0.0 }
                    ))}
                </dd>
            </dl>
            <p class="warning" data-testid="singular-warning">
                {move || panel.with(|p| p.near_singular.then(|| format!(
                    "⚠ near a singular pose: the phalanges are almost in line — the Newton step is unreliable (σ₂/σ₁ < {NEAR_SINGULAR_RATIO})"
                )))}
            </p>
            <p class="note">
                {format!("The ochre ellipse at the tip on the canvas is where the tip goes for joint changes ‖Δu‖ ≤ {ELLIPSE_SCALE_RAD} rad: semi-axes σᵢ·{ELLIPSE_SCALE_RAD} rad along J's left singular vectors.")}
            </p>
        </section>
    }
}
