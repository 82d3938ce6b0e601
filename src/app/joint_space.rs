//! The joint-space panel: its switch, the plane's choice (the free model's slices), the canvas
//! of the (θM, θP) plane with its sets and the solver's iterates, and the legend. Hovering
//! (when nothing is solved) or dragging on it poses the finger there.

use leptos::ev::PointerEvent;
use leptos::html::Canvas;
use leptos::prelude::*;

use super::dispatch;
use super::present::dark_scheme;
use super::toggle::toggle;
use crate::analysis::joint_space::{GRID, JointPlane, TOLERANCE_GRID, WallSets, singular_set, tolerance_set};
use crate::kinematics::Chain;
use crate::render;
use crate::scene::{JointSpaceView, Look};
use crate::state::{Action, AppState, joint_space_axes};
use crate::view::{Layout, Viewport};

/// What the grid sets depend on: the chain, the plane's axes, the held variable's value, the
/// wall (and, for the tolerance set, the target and the tolerance).
#[derive(Debug, Clone, PartialEq)]
struct Key {
    chain: Chain,
    plane: JointPlane,
    wall_y: f64,
}

fn key_of(s: &AppState) -> Option<Key> {
    let chain = s.chain().clone();
    let mut plane = JointPlane::of(&chain, s.joint_space_axes(), &s.pose())?;
    // Only the held variable matters: the axes' own values are replaced at every point.
    plane.held[plane.axes[0]] = 0.0;
    plane.held[plane.axes[1]] = 0.0;
    Some(Key { chain, plane, wall_y: s.wall_y() })
}

/// The switch that opens the panel (under the canvas, beside the workspace's switches).
pub fn joint_space_toggle(state: RwSignal<AppState>) -> impl IntoView {
    toggle(
        state,
        "joint-space-toggle",
        |s| s.joint_space().shown,
        Action::ShowJointSpace,
        "toggle joint-space-toggle",
        Some("the plane of the joint angles: limits, singular set, wall, tolerance and the solver's iterates"),
        " joint space".into_any(),
    )
}

/// The panel, beside the canvas while it is open.
#[component]
pub fn JointSpace(state: RwSignal<AppState>) -> impl IntoView {
    let shown = Memo::new(move |_| state.with(|s| s.joint_space().shown));
    view! {
        <Show when=move || shown.get()>
            <JointSpaceCanvas state/>
        </Show>
    }
}

#[component]
fn JointSpaceCanvas(state: RwSignal<AppState>) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let dark = dark_scheme();
    let key = Memo::new(move |_| state.with(key_of));
    // Cached: a drag along the path changes the pose only, so none of these is recomputed.
    let walls =
        Memo::new(move |_| key.with(|k| k.as_ref().map(|k| WallSets::compute(&k.chain, &k.plane, k.wall_y, GRID))));
    let singular = Memo::new(move |_| key.with(|k| k.as_ref().map(|k| singular_set(&k.chain, &k.plane))));
    let aim = Memo::new(move |_| state.with(|s| (s.target(), s.options().tolerance)));
    let tolerance = Memo::new(move |_| {
        let (target, tol) = aim.get();
        key.with(|k| {
            k.as_ref().map(|k| tolerance_set(&k.chain, &k.plane, target, tol, TOLERANCE_GRID)).unwrap_or_default()
        })
    });
    let view = Memo::new(move |_| {
        let look = Look::of(state.with(AppState::presenting), dark.get());
        let (walls, singular) = (walls.get()?, singular.get()?);
        tolerance.with(|tol| {
            state.with(|s| {
                let plane = JointPlane::of(s.chain(), s.joint_space_axes(), &s.pose())?;
                Some(JointSpaceView::of_state(s, &plane, singular, &walls, tol, look.palette()))
            })
        })
    });
    // The mapping, and the canvas's device px per CSS px (its backing store over its box).
    let viewport = StoredValue::new(None::<(Viewport, f64)>);
    let frames = StoredValue::new(0u64);
    // The backdrop (what does not move with the pose), drawn offscreen once per chain, plane, wall and look.
    let backdrop = StoredValue::new_local(None::<render::Backdrop>);
    let layout = StoredValue::new(None::<(Layout, u32)>);
    let (size, set_size) = signal(0u32);
    let _resize = window_event_listener(leptos::ev::resize, move |_| set_size.update(|n| *n = n.wrapping_add(1)));
    let (draw_error, set_draw_error) = signal(None::<String>);
    Effect::new(move |_| {
        size.track();
        let Some(element) = canvas.get() else { return };
        // The canvas's box is read on open and on resize only: reading it forces a layout of the
        // page, which every frame of a drag would pay for.
        let resized = size.get_untracked();
        let fitted = match layout.get_value() {
            Some((l, at)) if at == resized || state.with_untracked(AppState::dragging) => l,
            _ => render::fit_panel(&element),
        };
        layout.set_value(Some((fitted, resized)));
        view.with(|v| {
            let Some(v) = v else { return };
            if backdrop.with_value(Option::is_none) {
                match render::Backdrop::new() {
                    Ok(b) => backdrop.set_value(Some(b)),
                    Err(e) => return set_draw_error.set(Some(format!("drawing the joint space failed: {e}"))),
                }
            }
            let result = backdrop
                .try_update_value(|b| b.as_mut().map(|b| render::draw_joint_space(&element, fitted, v, b)))
                .flatten()
                .unwrap_or_else(|| Err("no backdrop".to_string()));
            match result {
                Ok(vp) => {
                    let b = vp.view;
                    let _ = element.set_attribute(
                        "data-viewport",
                        &format!(
                            "{},{},{},{},{},{},{},{}",
                            b.x_min, b.x_max, b.y_min, b.y_max, vp.left, vp.top, vp.width, vp.height
                        ),
                    );
                    let per_css = f64::from(element.width()) / f64::from(element.client_width().max(1));
                    viewport.set_value(Some((
                        vp,
                        if state.with_untracked(AppState::dragging) {
                            viewport.get_value().map_or(fitted.dpr, |v| v.1)
                        } else {
                            per_css
                        },
                    )));
                    // How many frames were drawn, for the frame-time benchmark.
                    frames.update_value(|n| *n += 1);
                    let _ = element.set_attribute("data-frame", &frames.get_value().to_string());
                    set_draw_error.set(None);
                }
                Err(e) => set_draw_error.set(Some(format!("drawing the joint space failed: {e}"))),
            }
        });
    });
    let stroke = StoredValue::new(0u32);
    let pressed = StoredValue::new(false);
    let pose_at = move |ev: &PointerEvent| {
        let Some((vp, dpr)) = viewport.get_value() else { return };
        let Some(element) = canvas.get_untracked() else { return };
        // From the client point and the canvas's box (offsetX is whole pixels here, the box not).
        let r = element.get_bounding_client_rect();
        let css = [
            f64::from(ev.client_x()) - r.left() - f64::from(element.client_left()),
            f64::from(ev.client_y()) - r.top() - f64::from(element.client_top()),
        ];
        let deg = vp.to_world([css[0] * dpr, css[1] * dpr]);
        let pose = state.with_untracked(|s| {
            JointPlane::of(s.chain(), s.joint_space_axes(), &s.pose())
                .map(|p| p.variables(deg[0].to_radians(), deg[1].to_radians()))
        });
        if let Some(u) = pose {
            dispatch(state, Action::SetPose { pose: [u.x, u.y, u.z], stroke: stroke.get_value() });
        }
    };
    let on_down = move |ev: PointerEvent| {
        if let Some(element) = canvas.get_untracked() {
            let _ = element.set_pointer_capture(ev.pointer_id());
        }
        stroke.update_value(|n| *n = n.wrapping_add(1));
        pressed.set_value(true);
        pose_at(&ev);
    };
    // A hover poses the finger only when nothing is solved: passing over the panel must not
    // throw away the run whose iterates it shows (a press does, and undo brings the run back).
    let on_move = move |ev: PointerEvent| {
        if pressed.get_value() || state.with_untracked(AppState::is_posed) {
            pose_at(&ev);
        }
    };
    // A press is one step; the hover after it another.
    let on_up = move |_: PointerEvent| {
        pressed.set_value(false);
        stroke.update_value(|n| *n = n.wrapping_add(1));
    };
    let on_enter = move |_: PointerEvent| stroke.update_value(|n| *n = n.wrapping_add(1));
    let axes_choices = Memo::new(move |_| {
        state.with(|s| {
            let symbols = s.chain().variable_symbols();
            joint_space_axes(s.chain().dof())
                .into_iter()
                .map(|[a, b]| (format!("{a}{b}"), format!("{}, {}", symbols[a], symbols[b])))
                .collect::<Vec<_>>()
        })
    });
    let chosen = Memo::new(move |_| state.with(|s| s.joint_space_axes()).map(|a| a.to_string()).concat());
    view! {
        <section class="panel joint-space-panel" aria-label="Joint space">
            <h2>"Joint space"</h2>
            <Show when=move || axes_choices.with(|c| c.len() > 1)>
                <label class="joint-axes">
                    "plane "
                    <select
                        data-testid="joint-space-axes"
                        prop:value=move || chosen.get()
                        on:change=move |ev| {
                            let text = event_target_value(&ev);
                            let digits: Vec<usize> = text.chars().filter_map(|c| c.to_digit(10)).map(|d| d as usize).collect();
                            if let [a, b] = digits[..] {
                                dispatch(state, Action::SetJointSpaceAxes([a, b]));
                            }
                        }
                    >
                        {move || axes_choices.get().into_iter().map(|(value, text)| view! {
                            <option value=value.clone() selected=move || chosen.get() == value>{text}</option>
                        }).collect_view()}
                    </select>
                </label>
            </Show>
            <p class="note" data-testid="joint-space-note">{move || view.with(|v| v.as_ref().map(|v| v.note.clone()))}</p>
            <canvas
                node_ref=canvas
                class="joint-space-canvas"
                data-testid="joint-space"
                role="img"
                aria-label=move || view.with(|v| v.as_ref().map(|v| format!(
                    "The joint angles' plane, {} across and {} up: the limit box, {}, the curve where the tip is on the wall, the poses with a joint inside the wall shaded, {}, and {} stop(s) of the solver's iterates. Press or drag to pose the finger.",
                    v.backdrop.titles[0], v.backdrop.titles[1], v.singular_words, v.tolerance_words, v.stops.len()
                )))
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=on_up
                on:pointercancel=on_up
                on:pointerenter=on_enter
            ></canvas>
            <ul class="joint-legend" data-testid="joint-space-legend">
                {move || view.with(|v| v.as_ref().map(|v| v.legend.iter().map(|l| {
                    let colour = format!("rgb({},{},{})", l.colour[0], l.colour[1], l.colour[2]);
                    view! { <li><span class="swatch" style:background-color=colour></span>{l.text.clone()}</li> }
                }).collect_view()))}
            </ul>
            <p class="error" data-testid="joint-space-error">{move || draw_error.get()}</p>
        </section>
    }
}
