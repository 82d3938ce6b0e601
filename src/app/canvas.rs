//! The canvas: draws the scene of the state, and turns pointer, wheel and keyboard input into
//! actions (drag the target, pan, zoom, pinch), and hovering into the orientation fan.

use std::time::Duration;

use leptos::ev;
use leptos::html::Canvas;
use leptos::prelude::*;
use web_sys::{KeyboardEvent, PointerEvent, WheelEvent};

use super::dispatch;
use super::zoom::ZoomButtons;
use crate::analysis::workspace::Region;
use crate::kinematics::Chain;
use crate::render;
use crate::scene::{Fan, Scene, solid_wall_description};
use crate::state::{Action, AppState};
use crate::view::{Layout, Viewport};

/// How close to the wall line (CSS px) a press snaps the target onto it.
const WALL_SNAP_PX: f64 = 8.0;
/// How close to the target (CSS px) a press picks it up (then it moves with the pointer).
const TARGET_GRAB_PX: f64 = 12.0;
/// Arrow-key nudge of the target (mm); with Shift ten times as much.
const NUDGE_MM: f64 = 0.5;
/// A touch held this long without moving shows the orientation fan.
const LONG_PRESS: Duration = Duration::from_millis(500);
/// Moving a press further than this (CSS px) is a drag, not a long press.
const LONG_PRESS_SLOP_PX: f64 = 6.0;
/// The hovered point must move this far (CSS px) before the fan is computed again.
const HOVER_STEP_PX: f64 = 1.0;
/// A clean workspace whose last trace took longer than this (ms) is traced after the changes
/// stop, not in the frame: a limit slider dragged on the free finger (a trace of ~0.1 s) would
/// otherwise stall every step of the drag.
const CLEAN_TRACE_INLINE_MS: f64 = 12.0;
/// How long after the last change of the chain or the wall a slow clean trace starts (ms).
const CLEAN_TRACE_DELAY: Duration = Duration::from_millis(150);

/// What the pointers on the canvas are doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Gesture {
    /// Nothing pressed (the mouse may hover).
    Idle,
    /// Dragging the target: it goes where the pointer goes, `offset` (mm) away from it (the
    /// target picked up where it was, or put on the wall line by the press); a solid wall keeps
    /// it out of the object, so below the wall line it slides along it.
    Drag { offset: [f64; 2], from: [f64; 2] },
    /// Shift+drag, the middle button or a lone finger left after a pinch: moving the view.
    Pan { last: [f64; 2] },
    /// Two fingers: zoom by the change of their distance, pan by the move of their midpoint.
    Pinch { distance: f64, middle: [f64; 2] },
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The finger on its canvas.
#[component]
pub fn FingerCanvas(state: RwSignal<AppState>, on_drawn: impl Fn() + 'static) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let viewport = StoredValue::new(None::<Viewport>);
    let (draw_error, set_draw_error) = signal(None::<String>);
    let gesture = StoredValue::new(Gesture::Idle);
    // The pointers pressed on the canvas: id and position (CSS px from the canvas's padding edge).
    let pointers = StoredValue::new(Vec::<(i32, [f64; 2])>::new());
    // The orientation fan at the hovered (or long-pressed) point.
    let fan = RwSignal::new(None::<(Chain, Fan)>);
    let long_press = StoredValue::new(None::<TimeoutHandle>);
    // Hover: the last position the fan was computed for, the newest one, and whether a frame is booked.
    let hover_done = StoredValue::new(None::<[f64; 2]>);
    let hover_next = StoredValue::new(None::<[f64; 2]>);
    let hover_booked = StoredValue::new(false);

    // Redraw when the window resizes (the renderer sizes the backing store from the CSS box).
    let (resized, set_resized) = signal(0_u32);
    let resize = window_event_listener(ev::resize, move |_| set_resized.update(|n| *n = n.wrapping_add(1)));
    on_cleanup(move || resize.remove());
    // How many frames were drawn: `data-frame` on the canvas, for the frame-time benchmark.
    let frames = StoredValue::new(0u64);
    // The canvas's size, measured when not dragging: reading the CSS box forces a layout of the
    // page, which would cost every drag move a few milliseconds.
    let layout = StoredValue::new(None::<Layout>);

    // The clean workspace's boundary, traced off the drawing path: the chain and wall line it was
    // traced for, and the region. A cheap trace (the coupled finger, ~2 ms) is done in the frame
    // that needs it; one that took longer than CLEAN_TRACE_INLINE_MS is deferred until the
    // changes stop, and the overlay is left out until it is ready.
    let clean_traced = StoredValue::new(None::<(Chain, f64, Region)>);
    let clean_cost_ms = StoredValue::new(0.0_f64);
    let clean_booked = StoredValue::new(None::<TimeoutHandle>);
    let (clean_ready, set_clean_ready) = signal(0_u32);
    let trace_clean = move || {
        let start = js_sys::Date::now();
        let traced = state.with_untracked(|s| (s.clean.chain().clone(), s.clean.wall_y(), s.clean.region().clone()));
        clean_cost_ms.set_value(js_sys::Date::now() - start);
        clean_traced.set_value(Some(traced));
    };

    Effect::new(move |_| {
        resized.track();
        clean_ready.track();
        let fresh = |s: &AppState| {
            clean_traced.with_value(|c| {
                c.as_ref().is_some_and(|(chain, h, _)| chain == s.clean.chain() && *h == s.clean.wall_y())
            })
        };
        if state.with(|s| s.show_clean && !fresh(s)) {
            if let Some(handle) = clean_booked.get_value() {
                handle.clear();
                clean_booked.set_value(None);
            }
            if clean_cost_ms.get_value() <= CLEAN_TRACE_INLINE_MS {
                trace_clean();
            } else if let Ok(handle) = set_timeout_with_handle(
                move || {
                    clean_booked.set_value(None);
                    trace_clean();
                    set_clean_ready.update(|n| *n = n.wrapping_add(1));
                },
                CLEAN_TRACE_DELAY,
            ) {
                clean_booked.set_value(Some(handle));
            }
        }
        let mut scene = state.with(|s| {
            clean_traced.with_value(|c| {
                let region = c.as_ref().filter(|_| fresh(s)).map(|(_, _, r)| r);
                Scene::of_state_with_clean(s, s.show_workspace, region)
            })
        });
        // A fan belongs to the chain it was computed for: not drawn once the finger, model or limits change.
        scene.fan =
            fan.with(|f| f.as_ref().filter(|(chain, _)| state.with(|s| s.chain == *chain)).map(|(_, fan)| fan.clone()));
        if let Some(element) = canvas.get() {
            let size = match layout.get_value() {
                Some(cached) if state.with_untracked(|s| s.dragging) => cached,
                _ => render::fit_canvas(&element),
            };
            layout.set_value(Some(size));
            match render::draw(&element, &scene, size) {
                Ok(vp) => {
                    // The mapping, for tests and tools: view box (mm) then plot rectangle (device px).
                    let v = vp.view;
                    let _ = element.set_attribute(
                        "data-viewport",
                        &format!(
                            "{},{},{},{},{},{},{},{}",
                            v.x_min, v.x_max, v.y_min, v.y_max, vp.left, vp.top, vp.width, vp.height
                        ),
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

    // Device pixels per CSS pixel of the canvas.
    let dpr = move || -> Option<f64> { layout.get_value().map(|l| l.dpr) };
    // The point in mm under a position in CSS px.
    let world_of = move |css: [f64; 2]| -> Option<[f64; 2]> {
        let (vp, dpr) = (viewport.get_value()?, dpr()?);
        Some(vp.to_world([css[0] * dpr, css[1] * dpr]))
    };
    // Where the canvas's content box starts, in client px: measured when a pointer enters or
    // presses (reading `offsetX` on every move would force a layout of the page each time).
    let origin = StoredValue::new(None::<[f64; 2]>);
    let measure_origin = move || {
        if let Some(element) = canvas.get_untracked() {
            let r = element.get_bounding_client_rect();
            origin.set_value(Some([
                r.left() + f64::from(element.client_left()),
                r.top() + f64::from(element.client_top()),
            ]));
        }
    };
    let css_of = move |ev: &PointerEvent| match origin.get_value() {
        Some([x, y]) => [f64::from(ev.client_x()) - x, f64::from(ev.client_y()) - y],
        None => [f64::from(ev.offset_x()), f64::from(ev.offset_y())],
    };
    // Whether a position in CSS px is on the wall line.
    let on_wall_line = move |css: [f64; 2], p: [f64; 2]| -> bool {
        let (Some(vp), Some(dpr)) = (viewport.get_value(), dpr()) else { return false };
        let wall_y = state.with_untracked(|s| s.wall_y);
        (vp.to_pixel([p[0], wall_y])[1] / dpr - css[1]).abs() <= WALL_SNAP_PX
    };
    // Whether a position in CSS px is on the target.
    let on_target = move |css: [f64; 2]| -> bool {
        let (Some(vp), Some(dpr)) = (viewport.get_value(), dpr()) else { return false };
        let at = vp.to_pixel(state.with_untracked(|s| s.target));
        distance([at[0] / dpr, at[1] / dpr], css) <= TARGET_GRAB_PX
    };
    // Where a press puts the target: a press on the target picks it up where it is, one on the
    // wall line puts it there (at the pointer's x), anywhere else under the pointer.
    let pressed_target = move |css: [f64; 2], p: [f64; 2]| -> [f64; 2] {
        if on_target(css) {
            state.with_untracked(|s| s.target)
        } else if on_wall_line(css, p) {
            [p[0], state.with_untracked(|s| s.wall_y)]
        } else {
            p
        }
    };
    let cancel_long_press = move || {
        if let Some(handle) = long_press.get_value() {
            handle.clear();
            long_press.set_value(None);
        }
    };
    let show_fan_at = move |css: [f64; 2]| {
        let at = world_of(css);
        let new = at.and_then(|p| state.with_untracked(|s| Fan::at(&s.chain, p).map(|f| (s.chain.clone(), f))));
        if fan.with_untracked(|f| *f != new) {
            fan.set(new);
        }
    };
    // Hover: compute the fan at most once per frame, and only when the pointer moved ≥ 1 px.
    let hover = move |css: [f64; 2]| {
        if hover_done.get_value().is_some_and(|done| distance(done, css) < HOVER_STEP_PX) {
            return;
        }
        hover_next.set_value(Some(css));
        if !hover_booked.get_value() {
            hover_booked.set_value(true);
            request_animation_frame(move || {
                hover_booked.set_value(false);
                if let Some(css) = hover_next.get_value() {
                    hover_done.set_value(Some(css));
                    show_fan_at(css);
                }
            });
        }
    };
    let stop_hover = move || {
        hover_next.set_value(None);
        hover_done.set_value(None);
        if fan.with_untracked(Option::is_some) {
            fan.set(None);
        }
    };
    let pinch_of = move || -> Option<Gesture> {
        pointers.with_value(|ps| match ps.as_slice() {
            [(_, a), (_, b), ..] => Some(Gesture::Pinch {
                distance: distance(*a, *b).max(1.0),
                middle: [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            }),
            _ => None,
        })
    };

    let on_down = move |ev: PointerEvent| {
        measure_origin();
        let css = css_of(&ev);
        pointers.update_value(|ps| {
            ps.retain(|(id, _)| *id != ev.pointer_id());
            ps.push((ev.pointer_id(), css));
        });
        if let Some(element) = canvas.get_untracked() {
            let _ = element.set_pointer_capture(ev.pointer_id());
            let _ = element.focus();
        }
        cancel_long_press();
        stop_hover();
        if let Some(pinch) = pinch_of() {
            gesture.set_value(pinch);
            return;
        }
        if ev.button() == 1 || ev.shift_key() {
            ev.prevent_default();
            gesture.set_value(Gesture::Pan { last: css });
            return;
        }
        if let Some(p) = world_of(css) {
            let target = pressed_target(css, p);
            gesture.set_value(Gesture::Drag { offset: [target[0] - p[0], target[1] - p[1]], from: css });
            // A drag (the panels and the live status line wait for the release).
            dispatch(state, Action::DragTarget(target));
            if ev.pointer_type() != "mouse"
                && let Ok(handle) = set_timeout_with_handle(
                    move || {
                        long_press.set_value(None);
                        show_fan_at(css);
                    },
                    LONG_PRESS,
                )
            {
                long_press.set_value(Some(handle));
            }
        }
    };
    let on_move = move |ev: PointerEvent| {
        let css = css_of(&ev);
        pointers.update_value(|ps| {
            if let Some(entry) = ps.iter_mut().find(|(id, _)| *id == ev.pointer_id()) {
                entry.1 = css;
            }
        });
        match gesture.get_value() {
            Gesture::Idle => {
                if ev.buttons() == 0 && ev.pointer_type() == "mouse" {
                    hover(css);
                }
            }
            Gesture::Drag { offset, from } => {
                if distance(from, css) > LONG_PRESS_SLOP_PX {
                    cancel_long_press();
                }
                if let Some(p) = world_of(css) {
                    dispatch(state, Action::DragTarget([p[0] + offset[0], p[1] + offset[1]]));
                }
            }
            Gesture::Pan { last } => {
                if let (Some(a), Some(b)) = (world_of(last), world_of(css)) {
                    dispatch(state, Action::Pan { by: [a[0] - b[0], a[1] - b[1]] });
                }
                gesture.set_value(Gesture::Pan { last: css });
            }
            Gesture::Pinch { distance: d0, middle: m0 } => {
                let Some(Gesture::Pinch { distance: d1, middle: m1 }) = pinch_of() else { return };
                if let (Some(a), Some(b)) = (world_of(m0), world_of(m1)) {
                    // First bring the point under the old midpoint under the new one, then zoom about it.
                    dispatch(state, Action::Pan { by: [a[0] - b[0], a[1] - b[1]] });
                    dispatch(state, Action::ZoomAt { centre: a, factor: d1 / d0 });
                }
                gesture.set_value(Gesture::Pinch { distance: d1, middle: m1 });
            }
        }
    };
    let on_up = move |ev: PointerEvent| {
        pointers.update_value(|ps| ps.retain(|(id, _)| *id != ev.pointer_id()));
        cancel_long_press();
        let left = pointers.with_value(|ps| ps.first().map(|(_, at)| *at));
        match gesture.get_value() {
            Gesture::Drag { .. } => {
                gesture.set_value(Gesture::Idle);
                dispatch(state, Action::ReleaseTarget);
            }
            // One finger lifted from a pinch: the other pans the view.
            Gesture::Pinch { .. } => gesture.set_value(left.map_or(Gesture::Idle, |last| Gesture::Pan { last })),
            Gesture::Pan { .. } => {
                if left.is_none() {
                    gesture.set_value(Gesture::Idle);
                }
            }
            Gesture::Idle => {}
        }
    };
    let on_leave = move |ev: PointerEvent| {
        if ev.pointer_type() == "mouse" && gesture.get_value() == Gesture::Idle {
            stop_hover();
        }
    };
    let on_wheel = move |ev: WheelEvent| {
        ev.prevent_default();
        // Lines and pages count as 16 and 400 px; 100 px of wheel zoom by about e^0.15 ≈ 1.16.
        let unit = match ev.delta_mode() {
            1 => 16.0,
            2 => 400.0,
            _ => 1.0,
        };
        let factor = (-ev.delta_y() * unit * 0.0015).clamp(-1.0, 1.0).exp();
        if let Some(p) = world_of([f64::from(ev.offset_x()), f64::from(ev.offset_y())]) {
            dispatch(state, Action::ZoomAt { centre: p, factor });
        }
    };
    let on_key = move |ev: KeyboardEvent| {
        let step = if ev.shift_key() { 10.0 * NUDGE_MM } else { NUDGE_MM };
        let [x, y] = state.with_untracked(|s| s.target);
        let centre = state.with_untracked(|s| s.view.centre());
        let view_action = match ev.key().as_str() {
            "+" | "=" => Some(Action::ZoomAt { centre, factor: 2.0 }),
            "-" => Some(Action::ZoomAt { centre, factor: 0.5 }),
            "0" => Some(Action::FitView),
            _ => None,
        };
        if let Some(action) = view_action {
            ev.prevent_default();
            return dispatch(state, action);
        }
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
                aria-describedby="canvas-description"
                aria-label="The finger and its target. Drag the target, click the wall line to place it there, or use the arrow keys (Shift for 5 mm). Wheel, pinch or the + and − keys to zoom, 0 to fit; Shift+drag, the middle button or two fingers to pan. Hover (or long-press) a point to see the directions of the distal phalanx that reach it."
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=on_up
                on:pointercancel=on_up
                on:pointerleave=on_leave
                on:pointerenter=move |_| measure_origin()
                on:wheel=on_wheel
                on:keydown=on_key
            ></canvas>
            <p id="canvas-description" class="visually-hidden" data-testid="canvas-description">
                {move || state.with(|s| format!("{} {}", s.scene_description(), solid_wall_description(s)))}
            </p>
            <ZoomButtons state/>
            <label class="toggle">
                <input
                    type="checkbox"
                    data-testid="workspace-toggle"
                    prop:checked=move || state.with(|s| s.show_workspace)
                    on:change=move |ev| dispatch(state, Action::ShowWorkspace(event_target_checked(&ev)))
                />
                " show the reachable workspace"
            </label>
            <label class="toggle" title="where the tip can go with no joint inside the wall">
                <input
                    type="checkbox"
                    data-testid="show-clean"
                    prop:checked=move || state.with(|s| s.show_clean)
                    on:change=move |ev| dispatch(state, Action::ShowClean(event_target_checked(&ev)))
                />
                " show the clean workspace"
            </label>
            <p class="error" data-testid="draw-error">{move || draw_error.get()}</p>
        </div>
    }
}
