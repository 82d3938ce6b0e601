//! The canvas: draws the scene of the state, and turns pointer and keyboard input into actions.

use leptos::html::Canvas;
use leptos::prelude::*;
use web_sys::{KeyboardEvent, PointerEvent};

use super::dispatch;
use crate::render;
use crate::scene::{Scene, Viewport};
use crate::state::{Action, AppState};

/// How close to the wall line (CSS px) a press snaps the target onto it.
const WALL_SNAP_PX: f64 = 8.0;
/// Arrow-key nudge of the target (mm); with Shift ten times as much.
const NUDGE_MM: f64 = 0.5;

/// The finger on its canvas.
#[component]
pub fn FingerCanvas(state: RwSignal<AppState>, on_drawn: impl Fn() + 'static) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let viewport = StoredValue::new(None::<Viewport>);
    let (overlay, set_overlay) = signal(true);
    let (draw_error, set_draw_error) = signal(None::<String>);
    // Whether the current drag started on the wall line (then it slides along it).
    let dragging = StoredValue::new(None::<bool>);
    // How many frames were drawn: `data-frame` on the canvas, for the frame-time benchmark.
    let frames = StoredValue::new(0u64);

    Effect::new(move |_| {
        let scene = state.with(|s| Scene::of_state(s, overlay.get()));
        if let Some(element) = canvas.get() {
            match render::draw(&element, &scene) {
                Ok(vp) => {
                    // The mapping, for tests and tools: view box (mm) then plot rectangle (device px).
                    let v = vp.view;
                    let _ = element.set_attribute(
                        "data-viewport",
                        &format!("{},{},{},{},{},{},{},{}", v.x_min, v.x_max, v.y_min, v.y_max, vp.left, vp.top, vp.width, vp.height),
                    );
                    viewport.set_value(Some(vp));
                    frames.update_value(|n| *n += 1);
                    let _ = element.set_attribute("data-frame", &frames.get_value().to_string());
                    set_draw_error.set(None);
                    on_drawn();
                }
                Err(e) => set_draw_error.set(Some(format!("drawing failed: {e}"))),
            }
        }
    });

    // The point in mm under a pointer event, and whether it is on the wall line.
    let world_at = move |ev: &PointerEvent| -> Option<([f64; 2], bool)> {
        let vp = viewport.get_value()?;
        let element = canvas.get_untracked()?;
        let dpr = f64::from(element.width()) / f64::from(element.client_width().max(1));
        let p = vp.to_world([f64::from(ev.offset_x()) * dpr, f64::from(ev.offset_y()) * dpr]);
        let wall_y = state.with_untracked(|s| s.wall_y);
        let wall_px = vp.to_pixel([p[0], wall_y])[1] / dpr;
        Some((p, (wall_px - f64::from(ev.offset_y())).abs() <= WALL_SNAP_PX))
    };
    let on_down = move |ev: PointerEvent| {
        if let Some((p, on_wall)) = world_at(&ev) {
            if let Some(element) = canvas.get_untracked() {
                let _ = element.set_pointer_capture(ev.pointer_id());
                let _ = element.focus();
            }
            dragging.set_value(Some(on_wall));
            dispatch(state, if on_wall { Action::SnapTargetToWall(p[0]) } else { Action::DragTarget(p) });
        }
    };
    let on_move = move |ev: PointerEvent| {
        if let (Some(on_wall), Some((p, _))) = (dragging.get_value(), world_at(&ev)) {
            dispatch(state, if on_wall { Action::SnapTargetToWall(p[0]) } else { Action::DragTarget(p) });
        }
    };
    let on_up = move |_ev: PointerEvent| {
        if dragging.get_value().is_some() {
            dragging.set_value(None);
            dispatch(state, Action::ReleaseTarget);
        }
    };
    let on_key = move |ev: KeyboardEvent| {
        let step = if ev.shift_key() { 10.0 * NUDGE_MM } else { NUDGE_MM };
        let [x, y] = state.with_untracked(|s| s.target);
        let target = match ev.key().as_str() {
            "ArrowLeft" => [x - step, y],
            "ArrowRight" => [x + step, y],
            "ArrowUp" => [x, y + step],
            "ArrowDown" => [x, y - step],
            _ => return,
        };
        ev.prevent_default();
        dispatch(state, Action::SetTarget(target));
    };

    view! {
        <div class="canvas-box">
            <canvas
                node_ref=canvas
                data-testid="canvas"
                tabindex="0"
                aria-label="The finger and its target. Drag the target, click the wall line to place it there, or use the arrow keys (Shift for 5 mm)."
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=on_up
                on:pointercancel=on_up
                on:keydown=on_key
            ></canvas>
            <label class="toggle">
                <input
                    type="checkbox"
                    data-testid="workspace-toggle"
                    prop:checked=move || overlay.get()
                    on:change=move |ev| set_overlay.set(event_target_checked(&ev))
                />
                " show the reachable workspace"
            </label>
            <p class="error" data-testid="draw-error">{move || draw_error.get()}</p>
        </div>
    }
}
