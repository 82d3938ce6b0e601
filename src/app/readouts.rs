//! What the solver did, in words and numbers: status line, tip, joint angles, residual, and the
//! joints of the pose shown that are inside the wall.

use leptos::prelude::*;

use crate::kinematics::angle_symbols;
use crate::scene::inside_wall_readout;
use crate::state::AppState;

/// The status line and the notice of the last refused input: what must stay in view under the
/// canvas (the page's layout keeps them there).
#[component]
pub fn StatusLine(state: RwSignal<AppState>) -> impl IntoView {
    // What screen readers hear: the status line of the solve's final pose, once it has settled
    // (the visible line names the joints inside the wall for each replayed iteration). It holds
    // still while the target is dragged and says only "solving…" while a long solve counts its
    // passes, so a drag or a replay does not flood the reader (the iteration counter is not live
    // either).
    let announced = Memo::new(move |previous: Option<&String>| {
        state.with(|s| match previous {
            Some(p) if s.dragging() => p.clone(),
            _ if s.pending().is_some() => "solving…".to_string(),
            _ => s.announcement(),
        })
    });
    view! {
        <p class="status" data-testid="status" aria-hidden="true">
            {move || state.with(|s| s.status_line())}
        </p>
        <p class="visually-hidden" data-testid="status-live" role="status" aria-live="polite" aria-atomic="true">
            {move || announced.get()}
        </p>
        <p class="notice" data-testid="notice" role="alert">
            {move || state.with(|s| s.notice().map(|n| format!("{}: {}", n.input, n.message)))}
        </p>
    }
}

/// The numbers of the pose shown: target, tip, joint angles, the joints inside the wall and the
/// distance to the target.
#[component]
pub fn Readouts(state: RwSignal<AppState>) -> impl IntoView {
    let tip = move || state.with(|s| s.chain().tip(&s.chain().joint_angles(&s.pose())));
    view! {
        <dl class="readouts">
            <dt>"target"</dt>
            <dd data-testid="target">
                {move || state.with(|s| format!("x = {:.3} mm, y = {:.3} mm", s.target()[0], s.target()[1]))}
            </dd>
            <dt>"tip"</dt>
            <dd data-testid="tip">
                "x = "
                <span data-testid="tip-x">{move || format!("{:.3}", tip().x)}</span>
                " mm, y = "
                <span data-testid="tip-y">{move || format!("{:.3}", tip().y)}</span>
                " mm"
            </dd>
            <dt>"joint angles"</dt>
            <dd
                data-testid="angles"
                title=move || {
                    state.with(|s| {
                        let q = s.chain().joint_angles(&s.pose());
                        angle_symbols(s.chain().joint_count())
                            .iter()
                            .zip(q.iter())
                            .map(|(n, a)| format!("{n} = {a:.6} rad"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                }
            >
                {move || {
                    state.with(|s| {
                        let q = s.chain().joint_angles(&s.pose());
                        angle_symbols(s.chain().joint_count())
                            .iter()
                            .zip(q.iter())
                            .map(|(n, a)| format!("{n} = {:.2}°", a.to_degrees()))
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                }}
            </dd>
            <dt>"inside the wall"</dt>
            // Empty when the pose is clean (the style sheet then shows "no joint").
            <dd class="inside-wall" data-testid="inside-wall">{move || state.with(inside_wall_readout)}</dd>
            <dt>"distance to target"</dt>
            <dd data-testid="residual">
                {move || {
                    state.with(|s| {
                        let tip = s.chain().tip(&s.chain().joint_angles(&s.pose()));
                        format!("{:.4} mm", ((tip.x - s.target()[0]).powi(2) + (tip.y - s.target()[1]).powi(2)).sqrt())
                    })
                }}
            </dd>
        </dl>
    }
}
