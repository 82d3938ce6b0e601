//! The reducer's tests: each action from the report's scene, natively and under `wasm-pack test --node`.
#![cfg(test)]

use nalgebra::Point2;

use super::*;
use crate::kinematics::Status;
// Each test runs natively and under `wasm-pack test --node`, where the page runs the reducer.
use wasm_bindgen_test::wasm_bindgen_test;

/// The default scene with the solid wall off: the lab as it was before the wall was solid
/// (targets below the wall line, poses through it, every one flagged).
fn solid_off() -> AppState {
    let mut s = AppState::default();
    s.apply(Action::SetSolidWall(false));
    s
}

#[wasm_bindgen_test(unsupported = test)]
fn the_default_scene_is_the_reports_run_1() {
    let s = AppState::default();
    let solution = s.solution.as_ref().expect("solved");
    assert_eq!((solution.status, solution.iterations), (Status::Converged, 5));
    assert_eq!(s.shown, 5);
    assert_eq!(s.pose, solution.variables);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_reversed_limit_is_refused_and_nothing_is_lost() {
    let mut s = AppState::default();
    let before = s.clone();
    s.apply(Action::SetLimit { joint: 1, bound: Bound::Min, value: 0.5 });
    let notice = s.notice.clone().expect("a notice");
    assert_eq!(notice.input, "PIP min");
    assert!(notice.message.contains("min above max (swap them?)"), "{}", notice.message);
    s.notice = None;
    assert_eq!(s, before);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_nan_target_is_refused_and_the_old_target_kept() {
    let mut s = AppState::default();
    s.apply(Action::SetTarget([f64::NAN, 1.0]));
    assert_eq!(s.target, [12.0, REPORT_WALL_Y]);
    assert_eq!(s.notice.map(|n| n.input), Some("target".to_string()));
}

#[wasm_bindgen_test(unsupported = test)]
fn snapping_puts_the_target_exactly_on_the_wall() {
    let mut s = AppState::default();
    s.apply(Action::SnapTargetToWall(15.0));
    assert_eq!(s.target, [15.0, REPORT_WALL_Y]);
    assert!(s.solution.as_ref().is_some_and(|x| x.status == Status::Converged));
}

#[wasm_bindgen_test(unsupported = test)]
fn a_zero_tolerance_is_refused_and_a_valid_cap_adopted() {
    let mut s = AppState::default();
    s.apply(Action::SetTolerance(0.0));
    assert_eq!(s.notice.as_ref().map(|n| n.input.as_str()), Some("tolerance"));
    assert_eq!(s.options.tolerance, REPORT_TOLERANCE);
    s.apply(Action::SetMaxIterations(3));
    assert_eq!((s.notice.is_none(), s.options.max_iterations), (true, 3));
    assert!(s.solution.as_ref().is_some_and(|x| x.status == crate::kinematics::Status::IterationLimit));
}

#[wasm_bindgen_test(unsupported = test)]
fn playing_steps_through_the_trace_and_stops_at_the_end() {
    let mut s = AppState::default();
    let n = s.trace_len();
    assert_eq!(n, 6);
    s.apply(Action::Play);
    assert!(s.playing);
    assert_eq!(s.shown, 0, "play from the last iteration restarts");
    for k in 1..n {
        s.apply(Action::Tick);
        assert_eq!(s.shown, k);
    }
    assert!(!s.playing, "stops on the last iteration");
    s.apply(Action::Tick);
    assert_eq!(s.shown, n - 1);
    s.apply(Action::StepBack);
    assert_eq!(s.shown, n - 2);
    s.apply(Action::StepForward);
    s.apply(Action::StepForward);
    assert_eq!(s.shown, n - 1);
}

#[wasm_bindgen_test(unsupported = test)]
fn dragging_shows_the_converged_pose_and_release_replays() {
    let mut s = AppState::default();
    s.apply(Action::DragTarget([20.0, -30.0]));
    let last = s.trace_len() - 1;
    assert_eq!(s.shown, last);
    assert!(!s.playing);
    assert!(s.dragging);
    s.apply(Action::ReleaseTarget);
    assert_eq!((s.shown, s.playing, s.dragging), (0, true, false));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_robust_solver_reaches_what_the_report_cannot() {
    let mut s = AppState::default();
    // From the straight finger the report's solver is stuck at θP = 0 for this target.
    s.apply(Action::SetTarget([50.0, -10.0]));
    assert!(s.status_line().contains("stuck: singular pose held at a joint limit"), "{}", s.status_line());
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    assert!(s.status_line().starts_with("converged"), "{}", s.status_line());
    s.apply(Action::SetTarget([95.0, 0.0]));
    assert!(
        s.status_line().starts_with("unreachable — no pose within the joint limits reaches (95.00, 0.00) mm"),
        "{}",
        s.status_line()
    );
    s.apply(Action::SetSolidWall(false));
    assert!(s.status_line().starts_with("unreachable — nearest reachable point shown"), "{}", s.status_line());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_speed_outside_its_range_is_refused() {
    let mut s = AppState::default();
    s.apply(Action::SetSpeed(f64::NAN));
    assert_eq!((s.speed, s.notice.map(|n| n.input)), (2.0, Some("speed".to_string())));
}

#[wasm_bindgen_test(unsupported = test)]
fn choosing_the_thumb_switches_to_the_free_model() {
    let mut s = AppState::default();
    s.apply(Action::SelectFinger(Finger::Thumb));
    assert_eq!((s.model, s.chain.joint_count()), (ModelKind::Free, 2));
    assert!(s.notice.is_none());
}

#[wasm_bindgen_test(unsupported = test)]
fn scrubbing_shows_an_iteration_and_is_clamped_to_the_trace() {
    let mut s = AppState::default();
    s.apply(Action::ShowIteration(2));
    let trace = s.solution.clone().expect("solved").trace;
    assert_eq!((s.shown, s.pose), (2, trace[2].variables));
    s.apply(Action::ShowIteration(1_000_000));
    assert_eq!(s.shown, trace.len() - 1);
}

#[wasm_bindgen_test(unsupported = test)]
fn joint_angles_are_kept_inside_their_limits() {
    let mut s = AppState::default();
    s.apply(Action::SetJointAngle { joint: 1, value: 1.0 });
    assert_eq!(s.pose.y, 0.0, "PIP max is 0");
    s.apply(Action::SetJointAngle { joint: 7, value: 0.0 });
    assert!(s.notice.is_some());
}

/// The report's run far from its reach, (−30, −85) from its start, never settles (it
/// wanders without repeating a pass, until it stagnates after about 1.1·10⁶ passes, unlike the
/// run to (90, −30), which falls into a short cycle that is detected at once); with a cap of
/// 10⁹ it becomes a pending run that the frames advance and Cancel stops.
fn a_long_run() -> AppState {
    let mut s = solid_off();
    s.apply(Action::SetMaxIterations(1_000_000_000));
    s.apply(Action::SetTarget([-30.0, -85.0]));
    s
}

#[wasm_bindgen_test(unsupported = test)]
fn a_long_solve_is_pending_and_advanced_frame_by_frame() {
    let mut s = a_long_run();
    let run = s.pending.clone().expect("too long for one frame");
    assert_eq!(run.passes(), PASSES_PER_FRAME);
    assert!(s.solution.is_none());
    assert!(s.status_line().starts_with("solving… 10 000 of 1 000 000 000 passes"), "{}", s.status_line());
    s.apply(Action::Advance { passes: 2_500 });
    assert!(s.status_line().starts_with("solving… 12 500 of 1 000 000 000 passes"), "{}", s.status_line());
    // The pose shown is the run's latest iterate, the same as a plain solve capped there.
    let capped = s.chain.solve_report(
        &REPORT_START,
        Point2::new(-30.0, -85.0),
        &ReportOptions { max_iterations: 12_500, ..s.options },
    );
    assert_eq!(Some(s.pose), capped.map(|c| c.variables).ok());
    s.apply(Action::Cancel);
    assert!(s.pending.is_none());
    let line = s.status_line();
    assert!(line.starts_with("cancelled after 12 500 of 1 000 000 000 passes — "), "{line}");
    let solution = s.solution.clone().expect("the run so far is kept");
    assert_eq!((solution.iterations, solution.trace.len()), (12_500, 11_000));
    assert!(line.contains("(trace: the first 10 000 and last 1 000 passes)"), "{line}");
    assert_eq!(s.pose, solution.variables);
    assert_eq!(s.shown, solution.trace.len() - 1);
    // A new solve replaces the headline.
    s.apply(Action::SetTarget([12.0, -18.0]));
    assert!(s.status_line().starts_with("converged after 5 iterations"), "{}", s.status_line());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_pending_run_ends_on_its_own_and_a_new_target_replaces_it() {
    let mut s = solid_off();
    s.apply(Action::SetMaxIterations(25_000));
    s.apply(Action::SetTarget([-30.0, -85.0]));
    assert!(s.pending.is_some());
    s.apply(Action::Advance { passes: PASSES_PER_FRAME });
    s.apply(Action::Advance { passes: PASSES_PER_FRAME });
    assert!(s.pending.is_none());
    let solution = s.solution.clone().expect("finished");
    assert_eq!((solution.status, solution.iterations), (Status::IterationLimit, 25_000));
    assert!(s.status_line().contains("(trace: the first 10 000 and last 1 000 passes)"), "{}", s.status_line());
    s.apply(Action::SetTarget([-30.0, -85.0]));
    assert!(s.pending.is_some());
    s.apply(Action::DragTarget([12.0, -18.0]));
    assert!(s.pending.is_none(), "a short solve finishes in the same frame");
    assert_eq!(s.solution.as_ref().map(|x| x.iterations), Some(5));
    // Advance and Cancel without a pending run change nothing.
    let before = s.clone();
    s.apply(Action::Advance { passes: 10 });
    s.apply(Action::Cancel);
    assert_eq!(s, before);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_scene_description_reads_the_pose_target_and_status() {
    let mut s = solid_off();
    s.apply(Action::SetTarget([20.0, -30.0]));
    s.apply(Action::ShowIteration(1));
    let text = s.scene_description();
    // The tip of iteration 1, from the trace itself (not from the pose the state keeps).
    let tip = s.solution.as_ref().and_then(|x| x.trace.get(1)).map(|it| it.tip).expect("a trace");
    for part in [
        "index finger, coupled model θD = 0.6667·θP".to_string(),
        format!("Tip at x = {:.3} mm, y = {:.3} mm", tip.x, tip.y),
        "target at x = 20.000 mm, y = -30.000 mm".to_string(),
        format!("iteration 1 of {}", s.trace_len() - 1),
        format!("Status: {}.", s.status_with(None)),
    ] {
        assert!(text.contains(&part), "{part:?} missing from {text:?}");
    }
    // Every touch interval of the wall is given in words (not only as a green bar).
    assert!(!s.touch.is_empty());
    for t in &s.touch {
        assert!(text.contains(&format!("x = {:.1} to {:.1} mm", t[0], t[1])), "{text}");
    }
    s.apply(Action::SelectFinger(Finger::Thumb));
    assert!(s.scene_description().starts_with("thumb finger, free model; joint angles θM = "));
}

#[wasm_bindgen_test(unsupported = test)]
fn reduced_motion_shows_the_final_iteration_instead_of_replaying() {
    // A drag release: with motion the replay starts at iteration 0; reduced, the last one stays.
    let mut moving = solid_off();
    moving.apply(Action::DragTarget([20.0, -30.0]));
    let last = moving.trace_len() - 1;
    assert!(last > 1, "the solve takes several iterations");
    let mut still = moving.clone();
    moving.apply(Action::ReleaseTarget);
    assert_eq!((moving.shown, moving.playing), (0, true));
    still.apply(Action::SetReducedMotion(true));
    still.apply(Action::ReleaseTarget);
    assert_eq!((still.shown, still.playing, still.dragging), (last, false, false));
    assert_eq!(
        still.pose,
        still.solution.as_ref().map(|x| x.variables).unwrap_or_default(),
        "posed at the final iteration"
    );
    // Play still plays on request, from the first iteration, to the end.
    still.apply(Action::Play);
    assert_eq!((still.shown, still.playing), (0, true));
    for _ in 0..last {
        still.apply(Action::Tick);
    }
    assert_eq!((still.shown, still.playing), (last, false));

    // A long solve finished after the release: no replay either.
    let mut s = solid_off();
    s.apply(Action::SetReducedMotion(true));
    s.apply(Action::DragTarget([-30.0, -85.0]));
    s.apply(Action::ReleaseTarget);
    assert!(s.replay_when_solved);
    s.apply(Action::Advance { passes: s.passes_per_frame() });
    assert!(s.pending.is_none());
    assert_eq!((s.shown, s.playing), (s.trace_len() - 1, false));
    let mut whole = solid_off();
    whole.apply(Action::SetTarget([-30.0, -85.0]));
    assert_eq!(s.solution, whole.solution, "the same run as in one go");

    // Turning reduced motion on stops a replay; Reset keeps the viewer's preference.
    let mut p = AppState::default();
    p.apply(Action::Play);
    assert!(p.playing);
    p.apply(Action::SetReducedMotion(true));
    assert!(!p.playing);
    p.apply(Action::Reset);
    assert!(p.reduced_motion);
    p.apply(Action::SetReducedMotion(false));
    assert!(!p.reduced_motion);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_failing_solve_while_dragging_is_spread_over_frames_and_replays_after_release() {
    // (−30, −85) is out of reach and the report's solver never repeats a pass there: it runs
    // to its cap of 10 000 passes.
    let mut whole = solid_off();
    whole.apply(Action::SetTarget([-30.0, -85.0]));
    let expected = whole.solution.clone().expect("one frame is enough when not dragging");
    assert_eq!(expected.iterations, REPORT_MAX_ITERATIONS);

    let mut s = solid_off();
    s.apply(Action::DragTarget([-30.0, -85.0]));
    assert_eq!(s.passes_per_frame(), DRAG_PASSES_PER_FRAME);
    assert_eq!(s.pending.as_ref().map(ReportRun::passes), Some(DRAG_PASSES_PER_FRAME));
    assert!(s.status_line().starts_with("solving… 1 000 of 10 000 passes"), "{}", s.status_line());
    s.apply(Action::ReleaseTarget);
    assert_eq!(s.passes_per_frame(), PASSES_PER_FRAME);
    assert!(!s.playing, "nothing to replay yet");
    s.apply(Action::Advance { passes: s.passes_per_frame() });
    // The same run as in one go, and it replays from its first iteration.
    assert!(s.pending.is_none());
    assert_eq!(s.solution.as_ref(), Some(&expected));
    assert_eq!((s.shown, s.playing), (0, true));
    // A new drag forgets the replay of a run it replaced.
    s.apply(Action::DragTarget([-30.0, -85.0]));
    s.apply(Action::ReleaseTarget);
    s.apply(Action::DragTarget([12.0, -18.0]));
    assert!(!s.replay_when_solved);
}

#[wasm_bindgen_test(unsupported = test)]
fn unreadable_text_only_sets_the_notice() {
    let mut s = AppState::default();
    let before = s.clone();
    let e = crate::syntax::parse_count("abc", "max iterations").expect_err("not a count");
    s.apply(Action::Unreadable(e));
    let notice = s.notice.clone().expect("a notice");
    assert_eq!(notice.input, "max iterations");
    assert_eq!(notice.message, "max iterations \"abc\": is not a whole number (digits only, like 10000)");
    assert_eq!(AppState { notice: None, ..s }, before);
}

#[wasm_bindgen_test(unsupported = test)]
fn counts_are_grouped_by_threes() {
    assert_eq!(grouped(0), "0");
    assert_eq!(grouped(999), "999");
    assert_eq!(grouped(1_000), "1 000");
    assert_eq!(grouped(123_456), "123 456");
    assert_eq!(grouped(1_000_000_000), "1 000 000 000");
}

/// The largest |y + 18| over the trace's tips, computed here from the trace itself.
fn wall_departure(s: &AppState) -> (f64, usize) {
    let trace = &s.solution.as_ref().expect("a trace").trace;
    trace
        .iter()
        .enumerate()
        .map(|(i, it)| ((it.tip.y - REPORT_WALL_Y).abs(), i))
        .fold((-1.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

#[wasm_bindgen_test(unsupported = test)]
fn the_wall_sequence_by_waypoints_leaves_the_wall() {
    let mut s = AppState::default();
    s.apply(Action::SelectFinger(Finger::Little));
    s.apply(Action::RunWallSequence(WallMode::Waypoints));
    assert_eq!((s.finger, s.model, s.chain.clone()), (Finger::Index, ModelKind::Coupled, Chain::report_index()));
    let solution = s.solution.clone().expect("a trace");
    // Six solves from the report's pose, each warm-started from the previous result: the
    // trace starts at that pose and ends on the wall at x = 18 within the report's tolerance.
    assert_eq!(solution.trace[0].variables, WALL_SEQUENCE_START);
    let end = solution.trace.last().expect("entries").tip;
    assert!((end - Point2::new(18.0, -18.0)).norm() < REPORT_TOLERANCE);
    let (far, at) = wall_departure(&s);
    assert!(far > 0.02 && far < 0.05, "the first Newton step lifts the tip ~0.03 mm: {far}");
    assert_eq!(at, 1, "the first step of the first solve");
    let line = s.status_line();
    assert!(line.contains(&format!("largest departure from the wall {far:.6} mm at waypoint 0, iterate 1")), "{line}");
    assert_eq!(s.shown, solution.trace.len() - 1);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_wall_sequence_by_sliding_stays_on_the_wall() {
    let mut s = AppState::default();
    s.apply(Action::RunWallSequence(WallMode::Cartesian));
    let solution = s.solution.clone().expect("a trace");
    // The start tip's foot on the wall (x ≈ 12), then 11 steps to x = 13 and 10 per mm to 18.
    assert_eq!(solution.trace.len(), 62);
    let (far, _) = wall_departure(&s);
    assert!(far < 1e-9, "{far}");
    for pair in solution.trace.windows(2) {
        let dx = pair[1].tip.x - pair[0].tip.x;
        assert!(dx > 0.09 && dx <= 0.1 + 1e-9, "steps of at most 0.1 mm along x: {dx}");
    }
    let line = s.status_line();
    assert!(line.contains(&format!("stays within {far:.1e} mm of the wall")), "{line}");
    assert!((solution.tip - Point2::new(18.0, -18.0)).norm() < 1e-9);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_closed_form_gives_an_exact_pose_or_the_reason() {
    let mut s = solid_off();
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    let solution = s.solution.clone().expect("exact");
    assert_eq!(solution.trace.len(), 1);
    // The tip of the pose, recomputed here by forward kinematics, is the target.
    let tip = s.chain.tip(&s.chain.joint_angles(&s.pose));
    assert!((tip - Point2::new(12.0, -18.0)).norm() < 1e-9);
    // Nearest the current pose, which was the report's solution for this target.
    // (that one is within the report's 0.01 mm, so its angles agree to about 10⁻³ rad).
    assert!((s.pose.x + 0.1439013).abs() < 1e-3 && (s.pose.y + 2.03578803).abs() < 1e-3, "{:?}", s.pose);
    assert!(s.status_line().starts_with("closed form: the exact pose nearest"), "{}", s.status_line());
    s.apply(Action::SetTarget([95.0, 0.0]));
    assert!(s.solution.is_none());
    assert!(
        s.status_line().starts_with("closed form: no pose reaches the target — beyond the reach"),
        "{}",
        s.status_line()
    );
    // The free finger: the option is refused, with the reason.
    s.apply(Action::SelectSolver(SolverChoice::Report));
    s.apply(Action::SelectModel(ModelKind::Free));
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    assert_eq!(s.solver, SolverChoice::Report);
    assert!(s.notice.as_ref().is_some_and(|n| n.message.starts_with("the free finger needs a tip angle")));
    // From the closed form to the free finger: the robust solver goes on, with a notice.
    s.apply(Action::SelectModel(ModelKind::Coupled));
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    assert_eq!(s.solver, SolverChoice::Closed);
    s.apply(Action::SelectModel(ModelKind::Free));
    assert_eq!(s.solver, SolverChoice::Robust);
    assert!(
        s.notice
            .as_ref()
            .is_some_and(|n| n.input == "solver" && n.message.contains("the robust solver is used instead"))
    );
    assert_eq!(SharedScene::from_query(&s.shared().to_query()).1, vec![], "its link reads back without a notice");
    // The thumb (free, two joints) has a closed form.
    s.apply(Action::SelectFinger(Finger::Thumb));
    s.apply(Action::SetTarget([40.0, -20.0]));
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    let tip = s.chain.tip(&s.chain.joint_angles(&s.pose));
    assert!((tip - Point2::new(40.0, -20.0)).norm() < 1e-9, "{tip}");
}

#[wasm_bindgen_test(unsupported = test)]
#[cfg(not(target_arch = "wasm32"))] // serde_json is a native-only dependency
fn the_trace_json_lists_the_tips() {
    let s = AppState::default();
    let json: serde_json::Value = serde_json::from_str(&crate::export::tips_json(&s)).expect("valid JSON");
    let trace = &s.solution.as_ref().expect("solved").trace;
    assert_eq!(json["length"], 6);
    assert_eq!(json["tips"][5][0].as_f64(), Some(trace[5].tip.x));
    assert_eq!(json["tips"][5][1].as_f64(), Some(trace[5].tip.y));
}

/// The report's index finger (39.8, 22.4, 15.8 mm) by eq. (1), written out here: P, D and E
/// for joint angles (θM, θP, θD).
fn index_points(q: [f64; 3]) -> [[f64; 2]; 3] {
    let (l1, l2, l3) = (39.8, 22.4, 15.8);
    let (a, b, c) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
    let p = [l1 * a.cos(), l1 * a.sin()];
    let d = [p[0] + l2 * b.cos(), p[1] + l2 * b.sin()];
    [p, d, [d[0] + l3 * c.cos(), d[1] + l3 * c.sin()]]
}

/// P, D and E of the pose shown, by [`index_points`] (coupled: θD = 2/3 θP).
fn shown_points(s: &AppState) -> [[f64; 2]; 3] {
    index_points([s.pose.x, s.pose.y, 2.0 / 3.0 * s.pose.y])
}

fn is_clean_here(points: &[[f64; 2]; 3]) -> bool {
    points.iter().all(|p| p[1] >= REPORT_WALL_Y - 1e-9)
}

#[wasm_bindgen_test(unsupported = test)]
fn a_target_moved_into_the_object_stops_on_its_surface_unless_the_wall_is_off() {
    let mut s = AppState::default();
    assert!(s.solid_wall, "on by default");
    s.apply(Action::DragTarget([29.0, -49.0]));
    assert_eq!(s.target, [29.0, REPORT_WALL_Y], "stopped on the wall line");
    // Dragging on inside the object slides it along the wall; lifting it off is a plain drag.
    s.apply(Action::DragTarget([35.0, -60.0]));
    assert_eq!(s.target, [35.0, REPORT_WALL_Y]);
    s.apply(Action::DragTarget([35.0, -10.0]));
    assert_eq!(s.target, [35.0, -10.0]);
    s.apply(Action::ReleaseTarget);
    // The arrow keys too: a nudge down from the wall stays on it.
    s.apply(Action::SnapTargetToWall(40.0));
    s.apply(Action::SetTarget([40.0, REPORT_WALL_Y - 0.5]));
    assert_eq!(s.target, [40.0, REPORT_WALL_Y]);
    // The robust solver puts the tip there, on the wall line, with no joint in the object.
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    let points = shown_points(&s);
    assert!(
        (points[2][0] - 40.0).hypot(points[2][1] + 18.0) < REPORT_TOLERANCE && is_clean_here(&points),
        "{points:?}"
    );
    // Off: as before, the target goes into the object.
    s.apply(Action::SetSolidWall(false));
    s.apply(Action::DragTarget([29.0, -49.0]));
    assert_eq!(s.target, [29.0, -49.0]);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_robust_solver_and_the_closed_form_return_clean_poses_with_the_wall_solid() {
    for solver in [SolverChoice::Robust, SolverChoice::Closed] {
        let mut s = AppState::default();
        s.apply(Action::SelectSolver(solver));
        // Targets that clean poses reach (eq. (1) here), and one on the wall line.
        let mut targets = vec![[40.0, -18.0]];
        for (m, p) in [(0.1, -0.3), (0.3, -0.9), (0.4, -1.2), (0.9, -2.0)] {
            let points = index_points([m, p, 2.0 / 3.0 * p]);
            assert!(is_clean_here(&points));
            targets.push(points[2]);
        }
        for target in targets {
            s.apply(Action::SetTarget(target));
            let points = shown_points(&s);
            let e = points[2];
            assert!((e[0] - target[0]).hypot(e[1] - target[1]) < REPORT_TOLERANCE, "{solver:?} {target:?}: tip {e:?}");
            assert!(is_clean_here(&points), "{solver:?} {target:?}: {points:?}");
            assert!(s.inside_wall().is_empty());
            assert!(!s.status_line().contains("inside the wall"), "{}", s.status_line());
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_closed_form_with_the_solid_wall_moves_continuously_along_a_drag() {
    let mut s = AppState::default();
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    s.apply(Action::SetTarget([30.0, -5.0]));
    let mut last = s.pose;
    for i in 1..=40 {
        s.apply(Action::DragTarget([30.0 + 0.5 * f64::from(i), -5.0 - 0.3 * f64::from(i)]));
        assert!(is_clean_here(&shown_points(&s)), "step {i}");
        let jump = (s.pose - last).amax();
        assert!(jump < 0.05, "step {i}: the pose jumped by {jump} rad");
        last = s.pose;
    }
}

/// The clean tip nearest `target` by brute force: the coupled index finger's limit box on a
/// grid, every pose with P, D and E on or above the wall line.
fn brute_nearest_clean(target: [f64; 2]) -> (f64, [f64; 2]) {
    let n = 1200;
    let (m0, m1) = (-std::f64::consts::FRAC_PI_3, std::f64::consts::FRAC_PI_3);
    let (p0, p1) = (-2.0 * std::f64::consts::FRAC_PI_3, 0.0);
    let mut best = (f64::INFINITY, [0.0, 0.0]);
    for i in 0..=n {
        let m = m0 + (m1 - m0) * f64::from(i) / f64::from(n);
        for j in 0..=n {
            let p = p0 + (p1 - p0) * f64::from(j) / f64::from(n);
            let points = index_points([m, p, 2.0 / 3.0 * p]);
            if is_clean_here(&points) {
                let e = points[2];
                let d = (e[0] - target[0]).hypot(e[1] - target[1]);
                if d < best.0 {
                    best = (d, e);
                }
            }
        }
    }
    best
}

#[wasm_bindgen_test(unsupported = test)]
fn a_target_every_pose_of_which_enters_the_wall_is_blocked_and_the_tip_goes_to_the_nearest_clean_point() {
    let mut s = AppState::default();
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    s.apply(Action::SetTarget([12.0, -18.0]));
    let line = s.status_line();
    assert!(
        line.starts_with("blocked by the wall: every pose that reaches (12.00, -18.00) mm puts D inside the object"),
        "{line}"
    );
    let points = shown_points(&s);
    assert!(is_clean_here(&points), "{points:?}");
    let (best, at) = brute_nearest_clean([12.0, -18.0]);
    let e = points[2];
    let d = (e[0] - 12.0).hypot(e[1] + 18.0);
    // No clean tip is nearer than the one shown; the grid's spacing (≈ 0.1 mm at the tip) bounds the gap.
    assert!(d <= best + 1e-6 && d > best - 0.15, "shown {e:?} at {d} mm; brute force {at:?} at {best} mm");
    assert!(
        line.contains(&format!("nearest clean reachable point ({:.2}, {:.2}) mm, {d:.2} mm away", e[0], e[1])),
        "{line}"
    );
    // The closed form says the same.
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    let line = s.status_line();
    assert!(
        line.starts_with("closed form: blocked by the wall: every pose that reaches (12.00, -18.00) mm puts D inside"),
        "{line}"
    );
    assert!(is_clean_here(&shown_points(&s)));
    // Out of reach and inside the object: said so, and the nearest clean point given.
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    s.apply(Action::SetTarget([95.0, 0.0]));
    assert!(s.status_line().starts_with("unreachable — no pose within the joint limits reaches (95.00, 0.00) mm; the tip is at the nearest clean reachable point"));
    s.apply(Action::SetSolidWall(false));
    s.apply(Action::SetTarget([29.0, -49.0]));
    s.apply(Action::SetSolidWall(true));
    assert_eq!(s.target, [29.0, -49.0], "the setting keeps the target; the solve says where it is");
    let line = s.status_line();
    assert!(line.starts_with("the target (29.00, -49.00) mm is inside the object (below the wall line y = -18 mm); the tip is at the nearest clean reachable point"), "{line}");
    assert!(is_clean_here(&shown_points(&s)));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_status_line_says_which_joints_are_inside_the_wall_for_any_pose_shown() {
    // Forward kinematics: the finger straight down at θM = −60°.
    let mut s = AppState::default();
    s.apply(Action::SetJointAngle { joint: 0, value: -std::f64::consts::FRAC_PI_3 });
    s.apply(Action::SetJointAngle { joint: 1, value: 0.0 });
    let [p, d, e] = index_points([-std::f64::consts::FRAC_PI_3, 0.0, 0.0]);
    let expected =
        format!("P is {:.1} mm, D {:.1} mm and E {:.1} mm inside the wall", -18.0 - p[1], -18.0 - d[1], -18.0 - e[1]);
    assert!(s.status_line().ends_with(&expected), "{} vs {expected}", s.status_line());
    // The screen reader's description (the state's, then the canvas's wall sentence) names
    // each joint once, with its depth.
    let described = format!("{} {}", s.scene_description(), crate::scene::solid_wall_description(&s));
    for (joint, y) in [("P", p[1]), ("D", d[1]), ("E", e[1])] {
        let phrase = format!("{joint} is {:.1} mm inside the wall", -18.0 - y);
        assert_eq!(described.matches(&phrase).count(), 1, "{phrase:?} in {described:?}");
    }
    // Run (1): the report's pose puts D inside, and the status says the report's solver ignores the wall.
    let s = AppState::default();
    let [_, d, e] = shown_points(&s);
    assert!(e[1] > -18.0 && d[1] < -18.0, "{d:?} {e:?}");
    let expected = format!("; D is {:.1} mm inside the wall", -18.0 - d[1]);
    assert!(s.status_line().ends_with(&expected), "{}", s.status_line());
    // Every iteration of a replay: the one shown, here the report's start pose (−30°, 0).
    let mut s = AppState::default();
    s.apply(Action::ShowIteration(0));
    let [p, d, e] = index_points([-std::f64::consts::FRAC_PI_6, 0.0, 0.0]);
    let expected =
        format!("P is {:.1} mm, D {:.1} mm and E {:.1} mm inside the wall", -18.0 - p[1], -18.0 - d[1], -18.0 - e[1]);
    assert!(s.status_line().contains(&expected), "{} vs {expected}", s.status_line());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_failure_of_the_reports_solver_on_a_reachable_target_offers_the_solver_that_reaches_it() {
    for solid in [true, false] {
        let mut s = AppState::default();
        s.apply(Action::SetSolidWall(solid));
        // From the straight finger the report's solver is stuck at θP = 0 for this target.
        s.apply(Action::SetTarget([50.0, -10.0]));
        let line = s.status_line();
        assert!(line.contains("stuck: singular pose"), "{line}");
        let cleanly = if solid { " with no joint inside the wall" } else { "" };
        assert!(
            line.ends_with(&format!(
                "the target is reachable: the robust solver reaches it{cleanly}, and so does the closed form"
            )),
            "{line}"
        );
        let rescue = s.rescue.clone().expect("offered");
        assert_eq!(
            (rescue.solver, rescue.reaching.clone()),
            (SolverChoice::Robust, vec![SolverChoice::Robust, SolverChoice::Closed])
        );
        let (limits, target, finger) = (s.limits.clone(), s.target, s.finger);
        s.apply(Action::ResolveWith(rescue.solver));
        assert_eq!(
            (s.solver, s.limits.clone(), s.target, s.finger),
            (SolverChoice::Robust, limits, target, finger),
            "the scene is kept"
        );
        let points = shown_points(&s);
        assert!((points[2][0] - 50.0).hypot(points[2][1] + 10.0) < REPORT_TOLERANCE, "{points:?}");
        assert!(s.status_line().starts_with("converged"), "{}", s.status_line());
        assert!(s.rescue.is_none(), "nothing more to offer");
    }
    // The closed form is offered where the robust solver cannot help, and never for an
    // unreachable target.
    let mut s = AppState::default();
    s.apply(Action::SetTarget([95.0, 0.0]));
    assert_eq!(s.solution.as_ref().map(|x| x.status == Status::Converged), Some(false));
    assert!(s.rescue.is_none() && !s.status_line().contains("reachable:"), "{}", s.status_line());
    // While dragging nothing is searched; the release finds it.
    let mut s = AppState::default();
    s.apply(Action::DragTarget([50.0, -10.0]));
    assert!(s.rescue.is_none());
    s.apply(Action::ReleaseTarget);
    assert!(s.rescue.is_some());
}

#[wasm_bindgen_test(unsupported = test)]
fn turning_the_solid_wall_off_and_on_solves_the_scene_again_from_where_it_started() {
    let mut s = AppState::default();
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    let on = s.clone();
    assert!(s.status_line().starts_with("blocked by the wall"));
    s.apply(Action::SetSolidWall(false));
    let points = shown_points(&s);
    assert!(
        (points[2][0] - 12.0).hypot(points[2][1] + 18.0) < REPORT_TOLERANCE && !is_clean_here(&points),
        "{points:?}"
    );
    assert!(s.status_line().starts_with("converged") && s.status_line().contains("D is"), "{}", s.status_line());
    s.apply(Action::SetSolidWall(true));
    assert_eq!((&s.solution, s.pose, s.status_line()), (&on.solution, on.pose, on.status_line()));
    // A posed finger stays as it is.
    s.apply(Action::SetJointAngle { joint: 0, value: -0.2 });
    let posed = s.clone();
    s.apply(Action::SetSolidWall(false));
    assert_eq!((s.pose, s.solution.clone()), (posed.pose, None));
}

#[wasm_bindgen_test(unsupported = test)]
#[cfg(not(target_arch = "wasm32"))] // serde_json is a native-only dependency
fn the_trace_json_lists_the_joints_inside_the_wall_for_each_entry() {
    let s = AppState::default();
    let json: serde_json::Value = serde_json::from_str(&crate::export::tips_json(&s)).expect("valid JSON");
    let trace = &s.solution.as_ref().expect("solved").trace;
    let inside = json["inside_wall"].as_array().expect("a list");
    assert_eq!(inside.len(), trace.len());
    for (entry, it) in inside.iter().zip(trace) {
        let [p, d, e] = index_points([it.q.x, it.q.y, it.q.z]);
        let expected: Vec<(&str, f64)> = [("P", p), ("D", d), ("E", e)]
            .into_iter()
            .filter(|(_, at)| at[1] < -18.0 - 1e-9)
            .map(|(j, at)| (j, -18.0 - at[1]))
            .collect();
        let got: Vec<(&str, f64)> = entry
            .as_array()
            .expect("a list")
            .iter()
            .map(|x| (x["joint"].as_str().unwrap_or("?"), x["depth_mm"].as_f64().unwrap_or(f64::NAN)))
            .collect();
        assert_eq!(got.len(), expected.len(), "{got:?} vs {expected:?}");
        for (g, x) in got.iter().zip(&expected) {
            assert!(g.0 == x.0 && (g.1 - x.1).abs() < 1e-9, "{got:?} vs {expected:?}");
        }
    }
    assert_eq!(inside[0].as_array().map(Vec::len), Some(3), "the report's start pose (−30°, 0) has P, D and E inside");
    assert_eq!(inside[5][0]["joint"], "D", "run (1)'s pose has D inside");
    assert_eq!((json["solid_wall"].as_bool(), json["verdict"].is_null()), (Some(true), true));
    let mut s = AppState::default();
    s.apply(Action::SelectSolver(SolverChoice::Robust));
    let json: serde_json::Value = serde_json::from_str(&crate::export::tips_json(&s)).expect("valid JSON");
    assert_eq!(json["verdict"], "blocked_by_wall");
    assert!(
        json["inside_wall"].as_array().and_then(|v| v.last()).and_then(|v| v.as_array()).is_some_and(Vec::is_empty)
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn the_wall_sequence_says_how_much_of_its_path_a_clean_pose_can_do() {
    let mut s = AppState::default();
    s.apply(Action::RunWallSequence(WallMode::Waypoints));
    let start = s.clean_touch.first().map(|t| t[0]).expect("the tip touches the wall cleanly somewhere");
    assert!(start > 17.0 && start < 18.0, "{start}");
    let from = s.solution.as_ref().and_then(|x| x.trace.first()).map(|it| it.tip.x).expect("a trace");
    let line = s.status_line();
    let expected = format!(
        "Cleanly, the tip touches y = -18 mm only for x = {start:.2} to {:.2} mm, so {:.2} of the path's {:.2} mm (x = {from:.2} to {start:.2} mm) is impossible without a joint inside the object",
        s.clean_touch[0][1],
        start - from,
        18.0 - from
    );
    assert!(line.contains(&expected), "{line}\n{expected}");
    // And how deep the run goes, from its poses (eq. (1) written out here).
    let deepest_d = s
        .solution
        .as_ref()
        .expect("a trace")
        .trace
        .iter()
        .map(|it| -18.0 - index_points([it.q.x, it.q.y, it.q.z])[1][1])
        .fold(f64::MIN, f64::max);
    assert!(line.contains(&format!("along the run D reaches {deepest_d:.1} mm inside the wall")), "{line}");
}

/// The pixel of a world point on a typical canvas for a state's view.
fn pixel_of(s: &AppState, p: [f64; 2]) -> [f64; 2] {
    crate::view::Layout { width: 1600.0, height: 1100.0, dpr: 2.0 }.viewport(&s.view).to_pixel(p)
}

#[wasm_bindgen_test(unsupported = test)]
fn zooming_about_a_point_keeps_it_under_the_cursor() {
    let mut s = AppState::default();
    let centre = [15.0, -18.0];
    let before = pixel_of(&s, centre);
    let width = s.view.x_max - s.view.x_min;
    for _ in 0..6 {
        s.apply(Action::ZoomAt { centre, factor: 3.0 });
        let after = pixel_of(&s, centre);
        assert!((after[0] - before[0]).abs() < 1e-6 && (after[1] - before[1]).abs() < 1e-6, "{before:?} → {after:?}");
    }
    // Another point moves away from the centre by the total zoom (3⁶, or up to the clamp).
    let w = s.view.x_max - s.view.x_min;
    assert!((width / w - 729.0).abs() < 1e-6, "{}", width / w);
    // Zooming out again by the same factors restores the view (up to rounding).
    let first = AppState::default().view;
    for _ in 0..6 {
        s.apply(Action::ZoomAt { centre, factor: 1.0 / 3.0 });
    }
    assert!((s.view.x_min - first.x_min).abs() < 1e-9 && (s.view.y_max - first.y_max).abs() < 1e-9, "{:?}", s.view);
}

/// Found by the robustness harness: a zoom about (0, f64::MAX) by a tiny factor made the
/// view −∞ tall. The point is clamped into the widest view, the view stays finite and its
/// centre within it, as a pan keeps it.
#[wasm_bindgen_test(unsupported = test)]
fn a_zoom_about_a_far_point_keeps_the_view_finite_and_near() {
    let bound = 0.5 * MAX_VIEW_REACHES * AppState::default().chain.total_length();
    for (centre, factor) in [([0.0, f64::MAX], 1.86e-308), ([f64::MIN, 1e300], 1e308), ([1e6, -1e6], 0.5)] {
        let mut s = AppState::default();
        s.apply(Action::ZoomAt { centre, factor });
        let v = s.view;
        assert!([v.x_min, v.x_max, v.y_min, v.y_max].iter().all(|c| c.is_finite()), "{v:?}");
        assert!(v.x_min < v.x_max && v.y_min < v.y_max, "{v:?}");
        let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
        assert!(c[0].abs() <= bound * (1.0 + 1e-12) && c[1].abs() <= bound * (1.0 + 1e-12), "{c:?} beyond {bound}");
    }
}

/// Zoomed out to the index finger's widest view, then the thumb: the view shrinks into the
/// thumb's bounds (every rebuild keeps the view within the new finger's widest), so its link
/// reads back without a notice (a case tests/state/share.rs's round trips found).
#[wasm_bindgen_test(unsupported = test)]
fn a_shorter_finger_shrinks_a_wide_view_into_its_bounds() {
    let mut s = AppState::default();
    s.apply(Action::ZoomAt { centre: [0.0, 0.0], factor: 0.2 });
    s.apply(Action::SelectFinger(Finger::Thumb));
    let widest = MAX_VIEW_REACHES * s.chain.total_length();
    let v = s.view;
    assert!(
        v.x_max - v.x_min <= widest * (1.0 + 1e-12) && v.y_max - v.y_min <= widest * (1.0 + 1e-12),
        "{v:?} vs {widest}"
    );
    assert_eq!(SharedScene::from_query(&s.shared().to_query()).1, vec![]);
}

#[wasm_bindgen_test(unsupported = test)]
fn zoom_is_clamped_between_ten_microns_and_four_reaches() {
    let mut s = AppState::default();
    for _ in 0..40 {
        s.apply(Action::ZoomAt { centre: [12.0, -18.0], factor: 2.0 });
    }
    let v = s.view;
    let short = (v.x_max - v.x_min).min(v.y_max - v.y_min);
    assert!((short - MIN_VIEW_MM).abs() < 1e-12, "{short}");
    assert!(v.x_min < 12.0 && 12.0 < v.x_max && v.y_min < -18.0 && -18.0 < v.y_max);
    for _ in 0..80 {
        s.apply(Action::ZoomAt { centre: [12.0, -18.0], factor: 0.5 });
    }
    let v = s.view;
    let long = (v.x_max - v.x_min).max(v.y_max - v.y_min);
    assert!((long - 4.0 * s.chain.total_length()).abs() < 1e-9, "{long}");
    assert!(s.notice.is_none());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_nan_zoom_or_pan_is_refused_and_the_view_kept() {
    let mut s = AppState::default();
    let view = s.view;
    for action in [
        Action::ZoomAt { centre: [f64::NAN, 0.0], factor: 2.0 },
        Action::ZoomAt { centre: [0.0, 0.0], factor: f64::NAN },
        Action::ZoomAt { centre: [0.0, 0.0], factor: 0.0 },
        Action::ZoomAt { centre: [0.0, 0.0], factor: f64::INFINITY },
        Action::Pan { by: [f64::NAN, 1.0] },
    ] {
        s.apply(action.clone());
        assert_eq!(s.view, view, "{action:?}");
        assert!(s.notice.is_some(), "{action:?}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn panning_moves_the_view_by_the_given_millimetres_and_fit_restores_it() {
    let mut s = AppState::default();
    let v0 = s.view;
    s.apply(Action::ZoomAt { centre: [0.0, 0.0], factor: 10.0 });
    s.apply(Action::Pan { by: [2.5, -1.0] });
    let v = s.view;
    assert!((v.x_min - (v0.x_min / 10.0 + 2.5)).abs() < 1e-12 && (v.y_max - (v0.y_max / 10.0 - 1.0)).abs() < 1e-12);
    // The picture moves the other way: a point 2.5 mm right of the old centre is now at the centre
    // (zooming about M by 10 brought the centre to a tenth of its distance from M).
    let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
    let c0 = (v0.x_min + v0.x_max) / 2.0;
    assert!((c[0] - (c0 / 10.0 + 2.5)).abs() < 1e-12);
    // Panning far away stops with the centre within the widest view.
    s.apply(Action::Pan { by: [1e6, 0.0] });
    let c = (s.view.x_min + s.view.x_max) / 2.0;
    assert!((c - 2.0 * s.chain.total_length()).abs() < 1e-9, "{c}");
    s.apply(Action::FitView);
    assert_eq!(s.view, v0);
    s.apply(Action::SelectFinger(Finger::Little));
    s.apply(Action::FitView);
    assert_eq!(s.view, ViewBox::fit_reach(&s.chain));
    assert!(s.view.x_max < v0.x_max, "the little finger is shorter");
}
