//! The finger canvas's gestures as a small pure state machine: pointer, wheel and key events
//! (positions in CSS px from the canvas's content box, the time in ms) go in, and the
//! [`Action`]s they mean and the few things the page must do ([`Effect`]s) come out.
//!
//! A press drags the target (picked up where it is when pressed on it, put on the wall line
//! when pressed on that); Shift, the middle button or a lone finger left after a pinch pans;
//! two fingers pinch-zoom; a touch held still shows the orientation fan; the mouse hovering
//! shows it too, at most once per frame.

use crate::state::Action;
use crate::view::Viewport;

/// How close to the wall line (CSS px) a press snaps the target onto it.
pub const WALL_SNAP_PX: f64 = 8.0;
/// How close to the target (CSS px) a press picks it up (then it moves with the pointer).
pub const TARGET_GRAB_PX: f64 = 12.0;
/// Arrow-key nudge of the target (mm); with Shift ten times as much.
pub const NUDGE_MM: f64 = 0.5;
/// A touch held this long (ms) without moving shows the orientation fan.
pub const LONG_PRESS_MS: f64 = 500.0;
/// Moving a press further than this (CSS px) is a drag, not a long press.
pub const LONG_PRESS_SLOP_PX: f64 = 6.0;
/// The hovered point must move this far (CSS px) before the fan is computed again.
pub const HOVER_STEP_PX: f64 = 1.0;

/// The canvas as the last frame drew it, and the state's parts a press needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    /// The world (mm) ↔ device pixel mapping drawn with.
    pub viewport: Viewport,
    /// Device pixels per CSS pixel.
    pub dpr: f64,
    /// The state's target (mm).
    pub target: [f64; 2],
    /// The state's wall line y = h (mm).
    pub wall_y: f64,
}

impl Surface {
    /// The point in mm under a position in CSS px.
    pub fn world(&self, css: [f64; 2]) -> [f64; 2] {
        self.viewport.to_world([css[0] * self.dpr, css[1] * self.dpr])
    }

    /// The position in CSS px of a point in mm.
    fn css(&self, p: [f64; 2]) -> [f64; 2] {
        let [x, y] = self.viewport.to_pixel(p);
        [x / self.dpr, y / self.dpr]
    }

    /// Where a press at `css` (the point `p` in mm) puts the target: a press on the target picks
    /// it up where it is, one on the wall line puts it there (at the pointer's x), anywhere else
    /// under the pointer.
    fn pressed_target(&self, css: [f64; 2], p: [f64; 2]) -> [f64; 2] {
        if distance(self.css(self.target), css) <= TARGET_GRAB_PX {
            self.target
        } else if (self.css([p[0], self.wall_y])[1] - css[1]).abs() <= WALL_SNAP_PX {
            [p[0], self.wall_y]
        } else {
            p
        }
    }
}

/// What the pointers on the canvas are doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gesture {
    /// Nothing pressed (the mouse may hover).
    Idle,
    /// Dragging the target: it goes where the pointer goes, `offset` (mm) away from it (the
    /// target picked up where it was, or put on the wall line by the press); a solid wall keeps
    /// it out of the object, so below the wall line it slides along it.
    Drag {
        /// Target minus pointer (mm).
        offset: [f64; 2],
        /// Where the press was (CSS px).
        from: [f64; 2],
    },
    /// Shift+drag, the middle button or a lone finger left after a pinch: moving the view.
    Pan {
        /// The pointer's last position (CSS px).
        last: [f64; 2],
    },
    /// Two fingers: zoom by the change of their distance, pan by the move of their midpoint.
    Pinch {
        /// The fingers' distance (CSS px, at least 1).
        distance: f64,
        /// Their midpoint (CSS px).
        middle: [f64; 2],
    },
}

/// A pointer pressed on the canvas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Press {
    /// The pointer's id.
    pub id: i32,
    /// Where (CSS px).
    pub at: [f64; 2],
    /// The button (0 the main one, 1 the middle one).
    pub button: i16,
    /// Whether Shift is held.
    pub shift: bool,
    /// Whether the pointer is a mouse (a touch or a pen may long-press).
    pub mouse: bool,
    /// When (ms, on the clock that [`Gestures::long_press`] is given).
    pub time_ms: f64,
}

/// What the page must do for an event, besides what it always does.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Apply this action to the state.
    Dispatch(Action),
    /// Stop the browser's default for the event (the middle button's scrolling).
    PreventDefault,
    /// Call [`Gestures::long_press`] in this many ms.
    WakeAfter(f64),
    /// Forget the pending wake-up.
    CancelWake,
    /// Call [`Gestures::hover_frame`] at the next animation frame (one booking per frame).
    BookFrame,
}

/// The gesture state machine of one canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct Gestures {
    gesture: Gesture,
    /// The pointers pressed on the canvas: id and position (CSS px).
    pointers: Vec<(i32, [f64; 2])>,
    /// A pending long press: where (CSS px) and when it is due (ms).
    long_press: Option<([f64; 2], f64)>,
    /// The last hover position the fan was shown for, the newest one, and whether a frame is booked.
    hover_done: Option<[f64; 2]>,
    hover_next: Option<[f64; 2]>,
    hover_booked: bool,
}

impl Default for Gestures {
    fn default() -> Self {
        Gestures::new()
    }
}

/// The distance of two positions.
fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The shift of the view (mm) that brings the point under `from` under `to` (CSS px).
fn pan_by(surface: &Surface, from: [f64; 2], to: [f64; 2]) -> Action {
    let (a, b) = (surface.world(from), surface.world(to));
    Action::Pan { by: [a[0] - b[0], a[1] - b[1]] }
}

impl Gestures {
    /// Nothing pressed, nothing hovered.
    pub fn new() -> Gestures {
        Gestures {
            gesture: Gesture::Idle,
            pointers: Vec::new(),
            long_press: None,
            hover_done: None,
            hover_next: None,
            hover_booked: false,
        }
    }

    /// What the pointers are doing.
    pub fn gesture(&self) -> Gesture {
        self.gesture
    }

    /// The pinch of the first two pointers, if two are pressed.
    fn pinch(&self) -> Option<Gesture> {
        match self.pointers.as_slice() {
            [(_, a), (_, b), ..] => Some(Gesture::Pinch {
                distance: distance(*a, *b).max(1.0),
                middle: [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            }),
            _ => None,
        }
    }

    /// Forgets a pending long press.
    fn cancel_long_press(&mut self, out: &mut Vec<Effect>) {
        if self.long_press.take().is_some() {
            out.push(Effect::CancelWake);
        }
    }

    /// Stops hovering: the fan goes (when the state shows one, `hovering`).
    fn stop_hover(&mut self, hovering: bool, out: &mut Vec<Effect>) {
        self.hover_next = None;
        self.hover_done = None;
        if hovering {
            out.push(Effect::Dispatch(Action::Hover(None)));
        }
    }

    /// A pointer pressed; `surface` is None before the first frame is drawn; `hovering`: the
    /// state shows a hovered point.
    pub fn down(&mut self, press: Press, surface: Option<&Surface>, hovering: bool) -> Vec<Effect> {
        let mut out = Vec::new();
        self.pointers.retain(|(id, _)| *id != press.id);
        self.pointers.push((press.id, press.at));
        self.cancel_long_press(&mut out);
        self.stop_hover(hovering, &mut out);
        if let Some(pinch) = self.pinch() {
            self.gesture = pinch;
            return out;
        }
        if press.button == 1 || press.shift {
            out.push(Effect::PreventDefault);
            self.gesture = Gesture::Pan { last: press.at };
            return out;
        }
        if let Some(surface) = surface {
            let p = surface.world(press.at);
            let target = surface.pressed_target(press.at, p);
            self.gesture = Gesture::Drag { offset: [target[0] - p[0], target[1] - p[1]], from: press.at };
            // A drag (the panels and the live status line wait for the release).
            out.push(Effect::Dispatch(Action::DragTarget(target)));
            if !press.mouse {
                self.long_press = Some((press.at, press.time_ms + LONG_PRESS_MS));
                out.push(Effect::WakeAfter(LONG_PRESS_MS));
            }
        }
        out
    }

    /// The wake-up asked for by [`Effect::WakeAfter`], at `now_ms`: a press held that long shows
    /// the fan where it was pressed (a wake-up that comes early asks again for the rest).
    pub fn long_press(&mut self, now_ms: f64, surface: Option<&Surface>) -> Vec<Effect> {
        let Some((at, due)) = self.long_press else { return Vec::new() };
        if now_ms < due {
            return vec![Effect::WakeAfter(due - now_ms)];
        }
        self.long_press = None;
        vec![Effect::Dispatch(Action::Hover(surface.map(|s| s.world(at))))]
    }

    /// A pointer moved to `at` (CSS px); `buttons` it holds (0: none), whether it is a mouse.
    pub fn moved(
        &mut self,
        id: i32,
        at: [f64; 2],
        buttons: u16,
        mouse: bool,
        surface: Option<&Surface>,
    ) -> Vec<Effect> {
        let mut out = Vec::new();
        if let Some(entry) = self.pointers.iter_mut().find(|(i, _)| *i == id) {
            entry.1 = at;
        }
        match self.gesture {
            Gesture::Idle => {
                if buttons == 0 && mouse {
                    self.hover(at, &mut out);
                }
            }
            Gesture::Drag { offset, from } => {
                if distance(from, at) > LONG_PRESS_SLOP_PX {
                    self.cancel_long_press(&mut out);
                }
                if let Some(s) = surface {
                    let p = s.world(at);
                    out.push(Effect::Dispatch(Action::DragTarget([p[0] + offset[0], p[1] + offset[1]])));
                }
            }
            Gesture::Pan { last } => {
                if let Some(s) = surface {
                    out.push(Effect::Dispatch(pan_by(s, last, at)));
                }
                self.gesture = Gesture::Pan { last: at };
            }
            Gesture::Pinch { distance: d0, middle: m0 } => {
                let Some(Gesture::Pinch { distance: d1, middle: m1 }) = self.pinch() else { return out };
                if let Some(s) = surface {
                    // First bring the point under the old midpoint under the new one, then zoom about it.
                    out.push(Effect::Dispatch(pan_by(s, m0, m1)));
                    out.push(Effect::Dispatch(Action::ZoomAt { centre: s.world(m0), factor: d1 / d0 }));
                }
                self.gesture = Gesture::Pinch { distance: d1, middle: m1 };
            }
        }
        out
    }

    /// The mouse hovers at `at`: book a frame to show the fan there, unless it moved less than
    /// [`HOVER_STEP_PX`] since the last one shown.
    fn hover(&mut self, at: [f64; 2], out: &mut Vec<Effect>) {
        if self.hover_done.is_some_and(|done| distance(done, at) < HOVER_STEP_PX) {
            return;
        }
        self.hover_next = Some(at);
        if !self.hover_booked {
            self.hover_booked = true;
            out.push(Effect::BookFrame);
        }
    }

    /// The frame booked by [`Effect::BookFrame`]: the fan at the newest hover position.
    pub fn hover_frame(&mut self, surface: Option<&Surface>) -> Vec<Effect> {
        self.hover_booked = false;
        let Some(at) = self.hover_next else { return Vec::new() };
        self.hover_done = Some(at);
        vec![Effect::Dispatch(Action::Hover(surface.map(|s| s.world(at))))]
    }

    /// A pointer lifted (or cancelled).
    pub fn up(&mut self, id: i32) -> Vec<Effect> {
        let mut out = Vec::new();
        self.pointers.retain(|(i, _)| *i != id);
        self.cancel_long_press(&mut out);
        let left = self.pointers.first().map(|(_, at)| *at);
        match self.gesture {
            Gesture::Drag { .. } => {
                self.gesture = Gesture::Idle;
                out.push(Effect::Dispatch(Action::ReleaseTarget));
            }
            // One finger lifted from a pinch: the other pans the view.
            Gesture::Pinch { .. } => self.gesture = left.map_or(Gesture::Idle, |last| Gesture::Pan { last }),
            Gesture::Pan { .. } => {
                if left.is_none() {
                    self.gesture = Gesture::Idle;
                }
            }
            Gesture::Idle => {}
        }
        out
    }

    /// The pointer left the canvas: a mouse that was only hovering stops.
    pub fn left(&mut self, mouse: bool, hovering: bool) -> Vec<Effect> {
        let mut out = Vec::new();
        if mouse && self.gesture == Gesture::Idle {
            self.stop_hover(hovering, &mut out);
        }
        out
    }
}

/// The zoom of a wheel turn of `delta_y` in `delta_mode` (0 pixels, 1 lines, 2 pages) about the
/// point under `at` (CSS px): lines and pages count as 16 and 400 px, and 100 px of wheel zoom
/// by about e^0.15 ≈ 1.16.
pub fn wheel_zoom(delta_y: f64, delta_mode: u32, at: [f64; 2], surface: &Surface) -> Action {
    let unit = match delta_mode {
        1 => 16.0,
        2 => 400.0,
        _ => 1.0,
    };
    let factor = (-delta_y * unit * 0.0015).clamp(-1.0, 1.0).exp();
    Action::ZoomAt { centre: surface.world(at), factor }
}

/// The action of a key pressed on the canvas, if it has one: + (or =) and − zoom about the
/// view's centre, 0 fits the view, the arrows nudge the target by [`NUDGE_MM`] (ten times that
/// with Shift).
pub fn key_action(key: &str, shift: bool, target: [f64; 2], view_centre: [f64; 2]) -> Option<Action> {
    let step = if shift { 10.0 * NUDGE_MM } else { NUDGE_MM };
    let [x, y] = target;
    match key {
        "+" | "=" => Some(Action::ZoomAt { centre: view_centre, factor: 2.0 }),
        "-" => Some(Action::ZoomAt { centre: view_centre, factor: 0.5 }),
        "0" => Some(Action::FitView),
        "ArrowLeft" => Some(Action::SetTarget([x - step, y])),
        "ArrowRight" => Some(Action::SetTarget([x + step, y])),
        "ArrowUp" => Some(Action::SetTarget([x, y + step])),
        "ArrowDown" => Some(Action::SetTarget([x, y - step])),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::AppState;
    use crate::view::Layout;

    /// The default scene on an 800 × 550 CSS px canvas at 2 device px per CSS px.
    fn surface() -> Surface {
        let state = AppState::default();
        let viewport = Layout { width: 1600.0, height: 1100.0, dpr: 2.0 }.viewport(&state.view());
        Surface { viewport, dpr: 2.0, target: state.target(), wall_y: state.wall_y() }
    }

    fn press(id: i32, at: [f64; 2]) -> Press {
        Press { id, at, button: 0, shift: false, mouse: true, time_ms: 1000.0 }
    }

    fn touch(id: i32, at: [f64; 2], time_ms: f64) -> Press {
        Press { mouse: false, time_ms, ..press(id, at) }
    }

    fn close(a: [f64; 2], b: [f64; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9
    }

    fn dispatched(effects: &[Effect]) -> Vec<Action> {
        effects
            .iter()
            .filter_map(|e| match e {
                Effect::Dispatch(a) => Some(a.clone()),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn pressing_the_target_picks_it_up_and_the_drag_keeps_the_offset_until_the_release() {
        let s = surface();
        let on_target = s.css(s.target);
        let pressed = [on_target[0] + 5.0, on_target[1] - 4.0];
        let mut g = Gestures::new();
        assert_eq!(dispatched(&g.down(press(1, pressed), Some(&s), false)), [Action::DragTarget(s.target)]);
        let Gesture::Drag { offset, from } = g.gesture() else { panic!("{:?}", g.gesture()) };
        assert_eq!(from, pressed);
        let moved = [pressed[0] + 30.0, pressed[1] + 10.0];
        let Some(Action::DragTarget(t)) = dispatched(&g.moved(1, moved, 1, true, Some(&s))).pop() else { panic!() };
        let p = s.world(moved);
        assert!(close(t, [p[0] + offset[0], p[1] + offset[1]]), "{t:?}");
        assert_eq!(dispatched(&g.up(1)), [Action::ReleaseTarget]);
        assert_eq!(g.gesture(), Gesture::Idle);
        // Before the first frame there is nothing to map through: no drag.
        let mut fresh = Gestures::new();
        assert!(fresh.down(press(1, pressed), None, false).is_empty());
    }

    #[test]
    fn a_press_on_the_wall_line_puts_the_target_on_it_and_elsewhere_under_the_pointer() {
        let s = surface();
        let line = s.css([40.0, s.wall_y]);
        for (dy, on_line) in [(0.0, true), (7.5, true), (-7.5, true), (8.5, false), (20.0, false)] {
            let at = [line[0], line[1] + dy];
            let mut g = Gestures::new();
            let p = s.world(at);
            let expected = if on_line { [p[0], s.wall_y] } else { p };
            assert_eq!(dispatched(&g.down(press(1, at), Some(&s), false)), [Action::DragTarget(expected)], "{dy} px");
        }
        // The target grabs within 12 px.
        let t = s.css(s.target);
        for (dx, grabs) in [(11.9, true), (12.5, false)] {
            let at = [t[0] + dx, t[1]];
            let Some(Action::DragTarget(p)) = dispatched(&Gestures::new().down(press(1, at), Some(&s), false)).pop()
            else {
                panic!()
            };
            assert_eq!(p == s.target, grabs, "{dx} px from the target");
        }
    }

    #[test]
    fn shift_or_the_middle_button_pans_by_the_pointers_move_in_mm() {
        let s = surface();
        for p in [Press { shift: true, ..press(1, [300.0, 200.0]) }, Press { button: 1, ..press(1, [300.0, 200.0]) }] {
            let mut g = Gestures::new();
            assert_eq!(g.down(p, Some(&s), false), [Effect::PreventDefault]);
            assert_eq!(g.gesture(), Gesture::Pan { last: [300.0, 200.0] });
            let Some(Action::Pan { by }) = dispatched(&g.moved(1, [340.0, 170.0], 1, true, Some(&s))).pop() else {
                panic!()
            };
            let (a, b) = (s.world([300.0, 200.0]), s.world([340.0, 170.0]));
            assert!(close(by, [a[0] - b[0], a[1] - b[1]]), "{by:?}");
            assert_eq!(g.gesture(), Gesture::Pan { last: [340.0, 170.0] });
            assert!(g.up(1).is_empty());
            assert_eq!(g.gesture(), Gesture::Idle);
        }
    }

    #[test]
    fn two_fingers_pinch_about_their_midpoint_and_the_one_left_pans() {
        let s = surface();
        let mut g = Gestures::new();
        g.down(touch(1, [300.0, 200.0], 0.0), Some(&s), false);
        let second = g.down(touch(2, [340.0, 200.0], 10.0), Some(&s), false);
        assert_eq!(second, [Effect::CancelWake], "the first finger's long press is off");
        assert_eq!(g.gesture(), Gesture::Pinch { distance: 40.0, middle: [320.0, 200.0] });
        let actions = dispatched(&g.moved(2, [380.0, 200.0], 1, false, Some(&s)));
        let (a, b) = (s.world([320.0, 200.0]), s.world([340.0, 200.0]));
        assert_eq!(actions.len(), 2, "{actions:?}");
        let Action::Pan { by } = actions[0] else { panic!() };
        assert!(close(by, [a[0] - b[0], a[1] - b[1]]));
        assert_eq!(actions[1], Action::ZoomAt { centre: a, factor: 2.0 });
        assert_eq!(g.gesture(), Gesture::Pinch { distance: 80.0, middle: [340.0, 200.0] });
        g.up(2);
        assert_eq!(g.gesture(), Gesture::Pan { last: [300.0, 200.0] });
        g.up(1);
        assert_eq!(g.gesture(), Gesture::Idle);
    }

    #[test]
    fn a_touch_held_500_ms_shows_the_fan_where_it_was_pressed_unless_it_moved() {
        let s = surface();
        let at = s.css([40.0, -30.0]);
        let mut g = Gestures::new();
        let effects = g.down(touch(1, at, 1000.0), Some(&s), false);
        assert_eq!(effects.last(), Some(&Effect::WakeAfter(LONG_PRESS_MS)));
        // A wake-up a millisecond early asks again for the rest.
        assert_eq!(g.long_press(1499.0, Some(&s)), [Effect::WakeAfter(1.0)]);
        assert_eq!(dispatched(&g.long_press(1500.0, Some(&s))), [Action::Hover(Some(s.world(at)))]);
        assert!(g.long_press(1600.0, Some(&s)).is_empty(), "once");
        // Moved further than the slop: a drag, no fan.
        let mut g = Gestures::new();
        g.down(touch(1, at, 0.0), Some(&s), false);
        assert!(!g.moved(1, [at[0] + 3.0, at[1] + 3.0], 1, false, Some(&s)).contains(&Effect::CancelWake));
        assert!(g.moved(1, [at[0] + 7.0, at[1]], 1, false, Some(&s)).contains(&Effect::CancelWake));
        assert!(g.long_press(600.0, Some(&s)).is_empty());
        // Lifted before: no fan. A mouse never long-presses.
        let mut g = Gestures::new();
        g.down(touch(1, at, 0.0), Some(&s), false);
        assert!(g.up(1).contains(&Effect::CancelWake));
        assert!(g.long_press(600.0, Some(&s)).is_empty());
        assert!(!Gestures::new().down(press(1, at), Some(&s), false).iter().any(|e| matches!(e, Effect::WakeAfter(_))));
    }

    #[test]
    fn hovering_books_one_frame_shows_the_newest_point_and_ignores_sub_pixel_moves() {
        let s = surface();
        let mut g = Gestures::new();
        assert_eq!(g.moved(0, [100.0, 100.0], 0, true, Some(&s)), [Effect::BookFrame]);
        assert!(g.moved(0, [104.0, 100.0], 0, true, Some(&s)).is_empty(), "the frame is booked already");
        assert_eq!(dispatched(&g.hover_frame(Some(&s))), [Action::Hover(Some(s.world([104.0, 100.0])))]);
        assert!(g.moved(0, [104.5, 100.5], 0, true, Some(&s)).is_empty(), "under a pixel from the last shown");
        assert_eq!(g.moved(0, [105.2, 100.0], 0, true, Some(&s)), [Effect::BookFrame]);
        // A mouse with a button held, or a touch, does not hover.
        let mut g = Gestures::new();
        assert!(g.moved(0, [100.0, 100.0], 1, true, Some(&s)).is_empty());
        assert!(g.moved(0, [100.0, 100.0], 0, false, Some(&s)).is_empty());
        // Leaving, or pressing, drops the hovered point; leaving in a drag does not.
        let mut g = Gestures::new();
        assert_eq!(dispatched(&g.left(true, true)), [Action::Hover(None)]);
        assert!(g.left(true, false).is_empty(), "nothing hovered, nothing to drop");
        let effects = g.down(press(1, [100.0, 100.0]), Some(&s), true);
        assert_eq!(dispatched(&effects)[0], Action::Hover(None));
        assert!(g.left(true, true).is_empty(), "dragging");
    }

    #[test]
    fn the_wheel_zooms_about_the_pointer_and_keys_zoom_fit_and_nudge() {
        let s = surface();
        let at = [250.0, 120.0];
        let Action::ZoomAt { centre, factor } = wheel_zoom(-100.0, 0, at, &s) else { panic!() };
        assert_eq!(centre, s.world(at));
        assert!((factor - 0.15_f64.exp()).abs() < 1e-12);
        assert_eq!(wheel_zoom(-1.0, 1, at, &s), wheel_zoom(-16.0, 0, at, &s), "a line is 16 px");
        assert_eq!(wheel_zoom(1e6, 2, at, &s), Action::ZoomAt { centre, factor: (-1.0_f64).exp() }, "clamped");
        let (t, c) = ([12.0, -18.0], [5.0, 5.0]);
        assert_eq!(key_action("ArrowLeft", false, t, c), Some(Action::SetTarget([11.5, -18.0])));
        assert_eq!(key_action("ArrowUp", true, t, c), Some(Action::SetTarget([12.0, -13.0])));
        assert_eq!(key_action("ArrowDown", false, t, c), Some(Action::SetTarget([12.0, -18.5])));
        assert_eq!(key_action("ArrowRight", true, t, c), Some(Action::SetTarget([17.0, -18.0])));
        assert_eq!(key_action("=", false, t, c), Some(Action::ZoomAt { centre: c, factor: 2.0 }));
        assert_eq!(key_action("-", false, t, c), Some(Action::ZoomAt { centre: c, factor: 0.5 }));
        assert_eq!(key_action("0", false, t, c), Some(Action::FitView));
        assert_eq!(key_action("a", false, t, c), None);
    }

    #[test]
    fn the_hovered_point_lives_in_the_state_keeps_the_notice_and_goes_with_the_chain() {
        let mut state = AppState::default();
        state.apply(Action::SetTolerance(-1.0));
        let notice = state.notice().cloned();
        assert!(notice.is_some());
        state.apply(Action::Hover(Some([40.0, -30.0])));
        assert_eq!(state.hover(), Some([40.0, -30.0]));
        assert_eq!(state.notice(), notice.as_ref(), "hovering keeps the notice");
        state.apply(Action::SelectModel(crate::state::ModelKind::Free));
        assert_eq!(state.hover(), None, "the fan belongs to the chain it was hovered on");
        state.apply(Action::Hover(Some([1.0, 2.0])));
        state.apply(Action::Hover(None));
        assert_eq!(state.hover(), None);
    }
}
