//! Tests of playback and of what the status says about it: the logarithmic speed slider, auto,
//! the clock's plan, where run (2) repeats and gets stuck, a capped run (1), and the start
//! menu's words, natively and under `wasm-pack test --node`.
#![cfg(test)]

use std::f64::consts::PI;

use super::*;
use crate::kinematics::{Chain, Status, pseudo_inverse};
use wasm_bindgen_test::wasm_bindgen_test;

/// The state after the run (2) lesson: the report's target (7, −6), not found after 10 000.
fn run_two() -> AppState {
    let mut s = AppState::default();
    s.apply(Action::OpenLesson(Lesson::RunTwo));
    s
}

/// The first pass of the report's loop, written out here, from which every pass is the same
/// pose: pass p's clamped variables equal pass p + 1's. Independent of the solver's shortcut.
fn first_repeated_pass(chain: &Chain, start: Variables, target: [f64; 2]) -> Option<usize> {
    let mut u = start;
    let mut previous: Option<Variables> = None;
    for pass in 0..10_000 {
        u = chain.clamp(&u);
        if previous == Some(u) {
            return Some(pass - 1);
        }
        let tip = chain.tip(&chain.joint_angles(&u));
        let e = nalgebra::Vector2::new(target[0] - tip.x, target[1] - tip.y);
        if e.norm() < 0.01 {
            return None;
        }
        previous = Some(u);
        u += pseudo_inverse(&chain.jacobian(&u)) * e;
    }
    None
}

#[wasm_bindgen_test(unsupported = test)]
fn the_speed_slider_is_logarithmic_and_round_trips() {
    let (slow, fast) = SPEED_RANGE;
    assert_eq!((slow, fast), (0.5, 200.0), "the range the issue asks for");
    let steps = SPEED_SLIDER_STEPS;
    assert!((speed_of_slider(0.0) - slow).abs() < 1e-12);
    assert!((speed_of_slider(f64::from(steps)) - fast).abs() < 1e-9);
    // The middle of a logarithmic scale is the geometric mean: √(0.5 · 200) = 10 it/s.
    assert!((speed_of_slider(f64::from(steps) / 2.0) - 10.0).abs() < 1e-9, "{}", speed_of_slider(50.0));
    // Equal moves, equal factors: each step multiplies the speed by 400^(1/100).
    let factor = 400f64.powf(1.0 / f64::from(steps));
    for p in 0..steps {
        let (a, b) = (speed_of_slider(f64::from(p)), speed_of_slider(f64::from(p + 1)));
        assert!((b / a - factor).abs() < 1e-9, "step {p}: {a} → {b}");
        assert!((slider_of_speed(a) - f64::from(p)).abs() < 1e-9, "position {p} round trip");
    }
    for rate in [0.5, 1.0, 2.0, 29.8, 60.0, 200.0] {
        assert!((speed_of_slider(slider_of_speed(rate)) - rate).abs() < 1e-9 * rate, "rate {rate} round trip");
    }
    // Out of range and not a number: clamped, never outside the range.
    assert_eq!(speed_of_slider(-5.0), slow);
    assert_eq!(speed_of_slider(f64::NAN), slow);
    assert!((speed_of_slider(1e9) - fast).abs() < 1e-9);
    assert_eq!(slider_of_speed(1e9), f64::from(steps));
    // The state takes every speed the slider gives, and turns auto off.
    let mut s = AppState::default();
    s.apply(Action::SetAutoSpeed(true));
    s.apply(Action::SetSpeed(speed_of_slider(100.0)));
    assert_eq!((s.notice(), s.auto_speed(), s.playback_rate()), (None, false, speed_of_slider(100.0)));
}

#[wasm_bindgen_test(unsupported = test)]
fn auto_plays_any_run_in_about_ten_seconds() {
    // The robust replay of 298 passes: 29.8 it/s. Five passes would be 0.5 it/s, the
    // slowest; a million would be 10⁵ it/s, clamped to the fastest.
    assert!((auto_rate(298) - 29.8).abs() < 1e-12);
    assert_eq!(auto_rate(5), 0.5);
    assert_eq!(auto_rate(2), 0.5);
    assert_eq!(auto_rate(1_000_000), 200.0);
    // The robust solver on run (2)'s unreachable target: restart after restart, a long replay.
    let mut s = run_two();
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    s.apply(Action::SetAutoSpeed(true));
    let passes = s.trace_len() - 1;
    assert!(passes > 100, "the robust solver's replay of run (2) is long: {passes} passes");
    assert!((s.playback_rate() - passes as f64 / 10.0).abs() < 1e-12, "{}", s.playback_rate());
    // Played by the clock's plan, the replay takes 10 s of ticks.
    s.apply(Action::Play);
    let (per_tick, period) = tick_plan(s.playback_rate());
    let mut seconds = 0.0;
    while s.playing() {
        s.apply(Action::TickBy(per_tick));
        seconds += period;
    }
    assert_eq!(s.shown(), passes);
    assert!((seconds - 10.0).abs() <= period, "{seconds} s");
    // The slider's speed again once auto is off.
    s.apply(Action::SetAutoSpeed(false));
    assert_eq!(s.playback_rate(), 2.0);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_clock_plan_keeps_the_rate_and_the_frame() {
    for rate in [0.5, 2.0, 29.8, 60.0, 61.0, 119.0, 200.0] {
        let (n, period) = tick_plan(rate);
        assert!((n as f64 / period - rate).abs() < 1e-9 * rate, "{rate}: {n} per {period} s");
        assert!(n == 1 || period >= 0.5 * MIN_TICK_SECONDS, "{rate}: no faster than the screen needs");
    }
    assert_eq!(tick_plan(2.0), (1, 0.5));
    assert_eq!(tick_plan(200.0).0, 3);
    assert_eq!(tick_plan(f64::NAN), (1, 2.0));
}

#[wasm_bindgen_test(unsupported = test)]
fn run_2_says_from_which_pass_it_repeats_and_jumps_there() {
    let mut s = run_two();
    let from = first_repeated_pass(&s.chain, s.solved_from, [7.0, -6.0]).expect("run (2) reaches a fixed point");
    assert_eq!(from, 43, "the issue's scrubber: of 43");
    let line = s.status_line();
    assert!(line.starts_with("not found after 10 000 iterations — held at a joint limit"), "{line}");
    assert!(line.contains("; from pass 43 on, every pass repeats the same pose"), "{line}");
    assert_eq!(
        s.scrubber_note().as_deref(),
        Some("passes 0–43 shown of 10 000; from pass 43 on, every pass repeats the same pose (passes 43–9 999)")
    );
    assert_eq!(s.stuck_from(), Ok(43));
    s.apply(Action::ShowIteration(3));
    s.apply(Action::Play);
    s.apply(Action::JumpToStuck);
    assert_eq!((s.shown(), s.playing(), s.notice()), (43, false, None));
    assert_eq!(s.pose(), s.solution().expect("solved").variables);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_capped_run_1_is_still_closing_in_not_held() {
    // Uncapped, run (1) converges at pass 5 (the report).
    let mut s = AppState::default();
    assert_eq!(s.solution().map(|x| (x.status, x.iterations)), Some((Status::Converged, 5)));
    s.apply(Action::SetMaxIterations(3));
    let line = s.status_line();
    assert!(
        line.starts_with("not found after 3 iterations — stopped at the cap after 3 passes, still closing in"),
        "{line}"
    );
    assert!(!line.contains("held") && !line.contains("stuck"), "{line}");
    assert_eq!(s.scrubber_note(), None, "nothing repeats");
    // Nothing to jump to: the click says why and changes nothing else.
    let before = s.clone();
    s.apply(Action::JumpToStuck);
    let notice = s.notice().expect("says why").clone();
    assert!(notice.refused && notice.message.contains("still closing in"), "{notice:?}");
    assert_eq!(s.without_notice(), before);
}

#[wasm_bindgen_test(unsupported = test)]
fn only_runs_that_stall_have_a_place_to_jump_to() {
    let s = AppState::default();
    assert!(s.stuck_from().is_err_and(|why| why.contains("converged")));
    // The report's solver stuck on the straight finger at a fixed point: stuck from its pose.
    let mut s = AppState::default();
    s.apply(Action::SetTarget([50.0, -10.0]));
    let fixed = s.solution().expect("solved").repeats_from.expect("a fixed point");
    assert_eq!(s.stuck_from(), Ok(fixed));
    // Out of reach at (−30, −85), the report's solver never repeats a pass (src/state/tests.rs)
    // and runs to its cap: the stall begins where it stops getting nearer, before the end.
    s.apply(Action::SetSolidWall(false));
    s.apply(Action::SetTarget([-30.0, -85.0]));
    let solution = s.solution().expect("solved").clone();
    assert_eq!((solution.status, solution.repeats_from), (Status::IterationLimit, None));
    let from = s.stuck_from().expect("it gets stuck");
    assert!(from < solution.trace.len() - 1);
    // From there on no pass comes nearer than 1 % of its distance (computed here).
    let d = |i: usize| solution.trace[i].error.norm();
    assert!((from..solution.trace.len()).all(|i| d(i) >= 0.99 * d(from)), "pass {from}");
    // …and the pass before it is farther than some later one by more than that.
    if from > 0 {
        assert!((from..solution.trace.len()).any(|i| d(i) < 0.99 * d(from - 1)), "pass {from} is the first");
    }
    let mut robust = AppState::default();
    robust.apply(Action::SelectSolver(SolverChoice::Robust));
    assert!(robust.stuck_from().is_err());
}

#[wasm_bindgen_test(unsupported = test)]
fn the_start_menu_names_the_start_each_solver_really_uses() {
    let mut s = AppState::default();
    // The report's solver starts at the report's guess (−π/6, 0).
    assert_eq!(s.start_label(StartPose::ReportGuess), "report's (−30°, 0°)");
    assert_eq!(s.solution().expect("solved").trace[0].variables, Variables::new(-PI / 6.0, 0.0, 0.0));
    // The robust solver moves the straight finger a fifth of the way to the centre of the
    // limit box: θM −30° + (0° − −30°)/5 = −24°, θP 0° + (−60° − 0°)/5 = −12°, θD = ⅔·θP = −8°.
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    assert_eq!(s.start_label(StartPose::ReportGuess), "(−24°, −12°, −8°): the report's moved off the singularity");
    let first = s.solution().expect("solved").trace[0].q;
    let want = [-24.0, -12.0, -8.0];
    for (i, w) in want.iter().enumerate() {
        assert!((first[i].to_degrees() - w).abs() < 1e-9, "joint {i}: {}° against {w}°", first[i].to_degrees());
    }
    assert_eq!(s.first_pose(StartPose::ReportGuess), Some(s.solution().expect("solved").trace[0].variables));
    // A bent current pose is no singularity: the robust solver starts there.
    assert_eq!(s.start_label(StartPose::Current), "current pose");
    // The closed form takes no start.
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    assert_eq!(s.start_label(StartPose::ReportGuess), "report's (unused: the closed form solves exactly)");
}
