//! The canvas: draws the scene of the state, and feeds its pointer, wheel and keyboard events to
//! the [`Gestures`] machine, dispatching the actions it returns (drag the target, pan, zoom,
//! pinch, hover for the orientation fan).

use std::time::Duration;

use leptos::ev;
use leptos::html::Canvas;
use leptos::prelude::*;
use web_sys::{KeyboardEvent, PointerEvent, WheelEvent};

use super::dispatch;
use super::present::{PRESENT_SCALE, dark_scheme, mark_body};
use super::toggle::toggle;
use super::zoom::ZoomButtons;
use crate::analysis::workspace::Region;
use crate::gesture::{self, Gestures, Press, Surface, key_action, wheel_zoom};
use crate::kinematics::Chain;
use crate::render;
use crate::scene::{Construction, Fan, Look, Scene, solid_wall_description};
use crate::state::{Action, AppState};
use crate::view::{Layout, Viewport};

/// A clean workspace whose last trace took longer than this (ms) is traced after the changes
/// stop, not in the frame: a limit slider dragged on the free finger (a trace of ~0.1 s) would
/// otherwise stall every step of the drag.
const CLEAN_TRACE_INLINE_MS: f64 = 12.0;
/// How long after the last change of the chain or the wall a slow clean trace starts (ms).
const CLEAN_TRACE_DELAY: Duration = Duration::from_millis(150);

/// The finger on its canvas.
#[component]
pub fn FingerCanvas(state: RwSignal<AppState>, on_drawn: impl Fn() + 'static) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let viewport = StoredValue::new(None::<Viewport>);
    let (draw_error, set_draw_error) = signal(None::<String>);
    let gestures = StoredValue::new(Gestures::new());
    // The pending long-press wake-up.
    let wake = StoredValue::new(None::<TimeoutHandle>);
    // The orientation fan at the state's hovered point, for the chain it was computed on.
    let fan_cache = StoredValue::new(None::<(Chain, [f64; 2], Option<Fan>)>);
    let fan_of = move |s: &AppState| -> Option<Fan> {
        let at = s.hover()?;
        let cached = fan_cache.with_value(|c| {
            c.as_ref().filter(|(chain, p, _)| *p == at && chain == s.chain()).map(|(_, _, fan)| fan.clone())
        });
        cached.unwrap_or_else(|| {
            let fan = Fan::hovered(s.chain(), at);
            fan_cache.set_value(Some((s.chain().clone(), at, fan.clone())));
            fan
        })
    };

    // The construction of the claim shown, computed once per claim (the workspace's take a
    // few milliseconds), never on a drag's frames.
    let construction = Memo::new(move |_| state.with(|s| s.claim_shown()).and_then(Construction::of_claim));

    // Redraw when the window resizes (the renderer sizes the backing store from the CSS box).
    let (resized, set_resized) = signal(0_u32);
    let resize = window_event_listener(ev::resize, move |_| set_resized.update(|n| *n = n.wrapping_add(1)));
    on_cleanup(move || resize.remove());
    // And when the layout changes the canvas's box without a window resize.
    canvas.on_load(move |element| {
        super::layout::watch_size(&element, move || set_resized.update(|n| *n = n.wrapping_add(1)))
    });
    // How many frames were drawn: `data-frame` on the canvas, for the frame-time benchmark.
    let frames = StoredValue::new(0u64);
    // The canvas's size, measured when not dragging: reading the CSS box forces a layout of the
    // page, which would cost every drag move a few milliseconds.
    let layout = StoredValue::new(None::<Layout>);
    // The viewer's dark scheme, which the palette follows outside presentation mode.
    let dark = dark_scheme();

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
        let traced =
            state.with_untracked(|s| (s.clean().chain().clone(), s.clean().wall_y(), s.clean().region().clone()));
        clean_cost_ms.set_value(js_sys::Date::now() - start);
        clean_traced.set_value(Some(traced));
    };

    Effect::new(move |_| {
        resized.track();
        clean_ready.track();
        let fresh = |s: &AppState| {
            clean_traced.with_value(|c| {
                c.as_ref().is_some_and(|(chain, h, _)| chain == s.clean().chain() && *h == s.clean().wall_y())
            })
        };
        if state.with(|s| s.show_clean() && !fresh(s)) {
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
                Scene::of_state_with_clean(s, s.show_workspace(), region)
            })
        });
        scene.fan = state.with(fan_of);
        scene.construction = construction.get();
        // Presentation mode: the body's class first (the canvas's box changes with it), then
        // every size of the drawing 1.75× (a larger dpr to draw with; pointers map through
        // the screen's own, kept in `layout`).
        let presenting = state.with(AppState::presenting);
        mark_body(presenting);
        let look = Look::of(presenting, dark.get());
        if let Some(element) = canvas.get() {
            let size = match layout.get_value() {
                Some(cached) if state.with_untracked(|s| s.dragging()) => cached,
                _ => render::fit_canvas(&element),
            };
            layout.set_value(Some(size));
            // A new plot size redraws through the state: the fit view is drawn for the plot.
            let plot = size.plot_css();
            if state.with_untracked(|s| s.plot_css()) != Some(plot) {
                dispatch(state, Action::PlotResized(plot));
                return;
            }
            let scale = if presenting { PRESENT_SCALE } else { 1.0 };
            let drawn = Layout { dpr: size.dpr * scale, ..size };
            let _ = element.set_attribute("data-look", &format!("{look:?}").to_lowercase());
            match render::draw(&element, &scene, drawn, look.palette()) {
                Ok((vp, tip_letter)) => {
                    // Where the tip's letter E is centred (device px), for the tests.
                    if let Some(e) = tip_letter {
                        let [x, y] = vp.to_pixel(e);
                        let _ = element.set_attribute("data-tip-label", &format!("{x},{y}"));
                    }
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

    // The canvas as last drawn, with the state's target and wall line: what a gesture maps through.
    let surface = move || -> Option<Surface> {
        let (viewport, dpr) = (viewport.get_value()?, layout.get_value()?.dpr);
        state.with_untracked(|s| Some(Surface { viewport, dpr, target: s.target(), wall_y: s.wall_y() }))
    };
    let hovering = move || state.with_untracked(|s| s.hover().is_some());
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
    // Does what the gesture machine asks: dispatches its actions, books its wake-ups and frames.
    fn run(
        state: RwSignal<AppState>,
        gestures: StoredValue<Gestures>,
        wake: StoredValue<Option<TimeoutHandle>>,
        surface: impl Fn() -> Option<Surface> + Copy + 'static,
        effects: Vec<gesture::Effect>,
        ev: Option<&PointerEvent>,
    ) {
        for effect in effects {
            match effect {
                gesture::Effect::Dispatch(action) => dispatch(state, action),
                gesture::Effect::PreventDefault => {
                    if let Some(ev) = ev {
                        ev.prevent_default();
                    }
                }
                gesture::Effect::WakeAfter(ms) => {
                    let woken = move || {
                        wake.set_value(None);
                        let effects = gestures
                            .try_update_value(|g| g.long_press(js_sys::Date::now(), surface().as_ref()))
                            .unwrap_or_default();
                        run(state, gestures, wake, surface, effects, None);
                    };
                    if let Ok(handle) = set_timeout_with_handle(woken, Duration::from_secs_f64(ms.max(0.0) / 1000.0)) {
                        wake.set_value(Some(handle));
                    }
                }
                gesture::Effect::CancelWake => {
                    if let Some(handle) = wake.get_value() {
                        handle.clear();
                        wake.set_value(None);
                    }
                }
                gesture::Effect::BookFrame => request_animation_frame(move || {
                    let effects = gestures.try_update_value(|g| g.hover_frame(surface().as_ref())).unwrap_or_default();
                    run(state, gestures, wake, surface, effects, None);
                }),
            }
        }
    }
    let feed = move |effects: Vec<gesture::Effect>, ev: Option<&PointerEvent>| {
        run(state, gestures, wake, surface, effects, ev)
    };

    let on_down = move |ev: PointerEvent| {
        measure_origin();
        if let Some(element) = canvas.get_untracked() {
            let _ = element.set_pointer_capture(ev.pointer_id());
            let _ = element.focus();
        }
        let press = Press {
            id: ev.pointer_id(),
            at: css_of(&ev),
            button: ev.button(),
            shift: ev.shift_key(),
            mouse: ev.pointer_type() == "mouse",
            time_ms: js_sys::Date::now(),
        };
        let (at, hovering) = (surface(), hovering());
        let effects = gestures.try_update_value(|g| g.down(press, at.as_ref(), hovering)).unwrap_or_default();
        feed(effects, Some(&ev));
    };
    let on_move = move |ev: PointerEvent| {
        let (at, mouse, at_world) = (css_of(&ev), ev.pointer_type() == "mouse", surface());
        let effects = gestures
            .try_update_value(|g| g.moved(ev.pointer_id(), at, ev.buttons(), mouse, at_world.as_ref()))
            .unwrap_or_default();
        feed(effects, Some(&ev));
    };
    let on_up = move |ev: PointerEvent| {
        let effects = gestures.try_update_value(|g| g.up(ev.pointer_id())).unwrap_or_default();
        feed(effects, Some(&ev));
    };
    let on_leave = move |ev: PointerEvent| {
        let (mouse, hovering) = (ev.pointer_type() == "mouse", hovering());
        let effects = gestures.try_update_value(|g| g.left(mouse, hovering)).unwrap_or_default();
        feed(effects, Some(&ev));
    };
    let on_wheel = move |ev: WheelEvent| {
        ev.prevent_default();
        if let Some(s) = surface() {
            let at = [f64::from(ev.offset_x()), f64::from(ev.offset_y())];
            dispatch(state, wheel_zoom(ev.delta_y(), ev.delta_mode(), at, &s));
        }
    };
    let on_key = move |ev: KeyboardEvent| {
        let (target, centre) = state.with_untracked(|s| (s.target(), s.view().centre()));
        if let Some(action) = key_action(ev.key().as_str(), ev.shift_key(), target, centre) {
            ev.prevent_default();
            dispatch(state, action);
        }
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
            // What the hovered point shows in words: its fan's directions, or why the tip cannot reach it.
            <p class="visually-hidden" data-testid="hover-note" aria-live="polite">
                {move || state.with(|s| fan_of(s).map(|f| f.label.replace('\n', " ")).unwrap_or_default())}
            </p>
            <p id="canvas-description" class="visually-hidden" data-testid="canvas-description">
                {move || state.with(|s| format!("{} {}", s.scene_description(), solid_wall_description(s)))}
            </p>
            <ZoomButtons state/>
            {toggle(
                state,
                "workspace-toggle",
                AppState::show_workspace,
                Action::ShowWorkspace,
                "toggle",
                None,
                " reachable workspace".into_any(),
            )}
            {toggle(
                state,
                "show-clean",
                AppState::show_clean,
                Action::ShowClean,
                "toggle",
                Some("where the tip can go with no joint inside the wall"),
                " clean workspace".into_any(),
            )}
            {super::joint_space::joint_space_toggle(state)}
            <p class="error" data-testid="draw-error">{move || draw_error.get()}</p>
        </div>
    }
}
