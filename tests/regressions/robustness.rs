//! Regression tests of the bugs the robustness harness (tests/robustness.rs) found, one each.
//! Expected values come from an independent re-implementation of the report's loop written
//! here, or from the rule the fix enforces.

use finger_ik::analysis::orientation::region_with_tip_angle;
use finger_ik::analysis::wall::contact_curves;
use finger_ik::kinematics::{
    Chain, ChainSpec, DlsOptions, Finger, Model, REPORT_START, ReportOptions, STAGNATION_PASSES, Status, Variables,
    pseudo_inverse,
};
use finger_ik::state::{Action, AppState};
use nalgebra::Point2;
use wasm_bindgen_test::wasm_bindgen_test;

/// The report's loop pass by pass, with no shortcut: the final variables and whether it converged.
fn reference_loop(chain: &Chain, start: Variables, target: Point2<f64>, cap: u64) -> (Variables, bool) {
    let mut u = start;
    for i in 0..cap {
        u = chain.clamp(&u);
        let error = target - chain.tip(&chain.joint_angles(&u));
        if i + 1 >= cap {
            return (u, false);
        }
        if error.norm() < 0.01 {
            return (u, true);
        }
        u += pseudo_inverse(&chain.jacobian(&u)) * error;
    }
    (u, false)
}

/// Bug: with a cap of 10⁹ the report's run to (90, −30) went round a cycle of passes (not a
/// fixed point) 10⁹ times. Now the cycle is found after a few passes, and the result is the
/// whole loop's: the same final pose as the reference loop at the same cap.
#[wasm_bindgen_test(unsupported = test)]
fn a_cycling_report_run_ends_at_once_with_the_whole_loops_result() {
    let chain = Chain::report_index();
    let target = Point2::new(90.0, -30.0);
    let huge =
        chain.solve_report(&REPORT_START, target, &ReportOptions { tolerance: 0.01, max_iterations: 1_000_000_000 });
    let huge = huge.expect("valid input");
    let from = huge.repeats_from.expect("a cycle");
    let period = huge.trace.len() - from;
    assert!(period >= 2, "a cycle, not a fixed point: period {period}");
    assert!(huge.trace.len() < 10_000, "found after {} passes", huge.trace.len());
    assert_eq!((huge.status, huge.iterations), (Status::IterationLimit, 1_000_000_000));
    // The page says so.
    // (The target lies inside the object: the solid wall, which would stop it on the wall line, is off.)
    let mut state = AppState::default();
    state.apply(Action::SetSolidWall(false));
    state.apply(Action::SetMaxIterations(1_000_000_000));
    state.apply(Action::SetTarget([90.0, -30.0]));
    assert!(state.pending().is_none(), "the cycle ends the run in its first frame");
    // The status ends with the joints inside the wall, after the cycle.
    let line = state.status_line();
    assert!(line.contains(&format!("(the passes go round a cycle of {period} from iteration {from}); ")), "{line}");
    for cap in [20_011, 20_012, 20_013] {
        let options = ReportOptions { tolerance: 0.01, max_iterations: cap };
        let run = chain.solve_report(&REPORT_START, target, &options).expect("valid input");
        let (u, converged) = reference_loop(&chain, REPORT_START, target, cap);
        assert_eq!((run.variables, run.status == Status::Converged), (u, converged), "cap {cap}");
    }
}

/// Bug: a finite target 10³⁰⁰ mm away gave residual = ∞ (the squared norm overflowed); the
/// residual is now a hypot, and targets beyond 10¹⁵⁰ mm are refused.
#[wasm_bindgen_test(unsupported = test)]
fn a_far_finite_target_gives_a_finite_residual() {
    let chain = Chain::report_index();
    let options = ReportOptions { tolerance: 0.01, max_iterations: 3 };
    let run = chain.solve_report(&REPORT_START, Point2::new(0.0, 1e150), &options).expect("valid input");
    assert!(run.residual.is_finite() && (run.residual / 1e150 - 1.0).abs() < 1e-12, "{}", run.residual);
    assert!(run.trace.iter().all(|it| it.q.iter().all(|v| v.is_finite())));
    // Bug (found at nightly size): at (f64::MAX, f64::MAX) even hypot overflows: such a target
    // is refused, by every solver and by the page.
    let far = Point2::new(f64::MAX, f64::MAX);
    let refused = "target (1.7976931348623157e308, 1.7976931348623157e308): it must lie within 1e150 mm of M, or its distance overflows (e.g. 12,-18 on the report's wall)";
    assert_eq!(
        chain.solve_report(&REPORT_START, far, &options).map(|_| ()).map_err(|e| e.to_string()),
        Err(refused.to_string())
    );
    assert!(chain.solve_dls(&REPORT_START, far, &DlsOptions::default()).is_err());
    assert!(chain.solve_closed(far, None).is_err());
    let mut state = AppState::default();
    state.apply(Action::SetTarget([1e200, 0.0]));
    assert_eq!(state.notice().map(|n| n.input.clone()), Some("target".to_string()));
}

/// Bug: region_with_tip_angle(1e300) panicked (its count of turns overflowed i64).
#[wasm_bindgen_test(unsupported = test)]
fn a_huge_tip_angle_is_one_direction() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    let region = region_with_tip_angle(&chain, 1e300).expect("finite angle");
    assert_eq!(region.tip_angle, 1e300);
    // Reduced to one turn: the same region as the reduced angle.
    let reduced = region_with_tip_angle(&chain, 1e300f64.rem_euclid(std::f64::consts::TAU)).expect("finite");
    assert_eq!(region.region, reduced.region);
}

/// Bug: contact_curves(…, usize::MAX) tried to draw 2⁶⁴ − 1 curves; DLS with u32::MAX
/// restarts and a cap of 10⁹ could run 10⁹ steps. Both are refused now.
#[wasm_bindgen_test(unsupported = test)]
fn huge_counts_are_refused() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    assert!(contact_curves(&chain, -18.0, usize::MAX).is_err());
    assert!(contact_curves(&chain, -18.0, 1000).is_ok());
    let options = DlsOptions { restarts: u32::MAX, max_iterations: 1_000_000_000, ..DlsOptions::default() };
    assert!(chain.solve_dls(&REPORT_START, Point2::new(200.0, 0.0), &options).is_err());
    let options = DlsOptions { restarts: 1000, max_iterations: 1_000_000_000, ..DlsOptions::default() };
    let run = chain.solve_dls(&REPORT_START, Point2::new(200.0, 0.0), &options).expect("valid");
    assert!(run.iterations <= 1001 * options.max_iterations_per_start);
}

/// Bug: dragging the target to NaN was refused but still stopped the playback and started a drag.
#[wasm_bindgen_test(unsupported = test)]
fn a_refused_drag_changes_nothing() {
    let mut state = AppState::default();
    state.apply(Action::Play);
    assert!(state.playing());
    let before = state.clone();
    state.apply(Action::DragTarget([f64::NAN, 0.0]));
    assert!(state.notice().is_some());
    assert_eq!(state.without_notice(), before);
}

/// A run that wanders without repeating a pass, (−30, −85) from the report's start, stops as
/// stagnated STAGNATION_PASSES passes after its nearest approach (release only: about 1.1·10⁶ passes).
#[cfg_attr(debug_assertions, ignore = "1.1·10⁶ passes: run with --release")]
#[test]
fn a_wandering_run_stagnates() {
    let chain = Chain::report_index();
    let options = ReportOptions { tolerance: 0.01, max_iterations: 1_000_000_000 };
    let run = chain.solve_report(&REPORT_START, Point2::new(-30.0, -85.0), &options).expect("valid input");
    assert_eq!(run.status, Status::Stagnated);
    assert!(run.repeats_from.is_none());
    assert!(run.iterations > STAGNATION_PASSES && run.iterations < 3 * STAGNATION_PASSES, "{}", run.iterations);
    let gap = run.trace_gap.expect("a long run");
    assert_eq!(run.trace.len() as u64 + gap.passes, run.iterations);
}

/// Bug: with a large coupling ratio (k = 10⁶, typed into the page) the wall analysis sampled the
/// whole PIP range at the pace of θD = k·θP (10⁵ samples per root search; 16 s in debug per
/// rebuild). Now it samples only the θP that keep θD inside its limit. The touch interval is
/// checked against dense sampling written here: for each θP, θM turns the tip on its circle
/// about M, and the crossings of y = −18 inside the MCP limit give the x that the tip touches.
#[wasm_bindgen_test(unsupported = test)]
fn a_huge_coupling_ratio_is_analysed_on_its_narrow_range() {
    use finger_ik::analysis::wall::touch_intervals;
    // (Ratios above 100 are refused since: the largest accepted one is checked.)
    let k = finger_ik::kinematics::MAX_COUPLING_RATIO;
    let chain = Chain::finger(Finger::Index, Model::Coupled { ratio: k }).expect("valid");
    let touch = touch_intervals(&chain, -18.0).expect("finite wall");
    let pip = chain.variable_limits()[1];
    let mcp = chain.limits()[0];
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=4000 {
        let tp = pip.min + (pip.max - pip.min) * f64::from(i) / 4000.0;
        let tip = chain.tip(&chain.joint_angles(&Variables::new(0.0, tp, 0.0)));
        let (r, beta) = (tip.coords.norm(), tip.y.atan2(tip.x));
        if r < 18.0 {
            continue;
        }
        let s = (-18.0 / r).asin();
        for turn in [s - beta, std::f64::consts::PI - s - beta] {
            for m in [turn - std::f64::consts::TAU, turn, turn + std::f64::consts::TAU] {
                if mcp.contains(m, 0.0) {
                    let x = r * (beta + m).cos();
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
            }
        }
    }
    assert_eq!(touch.len(), 1, "{touch:?}");
    assert!((touch[0][0] - lo).abs() < 0.05 && (touch[0][1] - hi).abs() < 1e-6, "{touch:?} vs sampled [{lo}, {hi}]");
}

/// A coupling ratio near f64::MAX overflowed the Jacobian, and nalgebra's SVD panicked on its
/// NaN singular values (found by the AppState entry at nightly size): the pseudo-inverse of a
/// non-finite Jacobian is now zero. Then a ratio of 10³⁰⁰ after a wall sequence froze the page:
/// the robust solver's nearest-point polish raised its damping ×10 until it passed 10⁶·scale,
/// and with an infinite scale it never did. Now ChainSpec::build refuses |k| > 100 (no finger
/// comes near), the polish tries a counted 17 dampings, and the scene is kept.
#[test]
fn an_overflowing_coupling_ratio_is_refused_and_the_scene_kept() {
    use finger_ik::state::{SolverChoice, WallMode};
    for k in [f64::MAX, 1e300, -1e300, 100.000_000_1] {
        let mut s = AppState::default();
        for a in [
            Action::SetCoupling(0.368),
            Action::RunWallSequence(WallMode::Cartesian),
            Action::SelectSolver(SolverChoice::Robust),
        ] {
            s.apply(a);
        }
        let before = (s.coupling(), s.pose(), s.target(), s.chain().clone());
        s.apply(Action::SetCoupling(k));
        let notice = s.notice().map(|n| n.message.clone()).unwrap_or_default();
        assert!(notice.contains("coupling ratio k") && notice.contains("from −100 to 100"), "k = {k}: {notice}");
        assert_eq!((s.coupling(), s.pose(), s.target(), s.chain().clone()), before, "k = {k} changed the scene");
    }
    // The bound itself is accepted, and the robust solver ends there as everywhere.
    let lengths = Finger::Index.phalanx_lengths().to_vec();
    let spec = ChainSpec { lengths, limits: Finger::Index.default_limits(), model: Model::Coupled { ratio: 100.0 } };
    let chain = spec.build().expect("k = 100 is the bound");
    let s = chain.solve_dls(&REPORT_START, Point2::new(50.0, -20.0), &DlsOptions::default()).expect("valid input");
    assert!(s.residual.is_finite());
    let j = nalgebra::Matrix2x3::new(f64::INFINITY, 1.0, 0.0, f64::NAN, 2.0, 0.0);
    assert_eq!(pseudo_inverse(&j), nalgebra::Matrix3x2::zeros());
}

/// Bug (found by the AppState entry): a joint limit of 10¹⁵ rad was accepted, and the wall
/// analysis of every rebuild sampled that range for minutes. Limits now stay within a full
/// turn (±2π); beyond it the page says so and keeps its scene, and a limit of exactly ±2π,
/// the widest one, is analysed at once.
#[wasm_bindgen_test(unsupported = test)]
fn a_limit_beyond_a_full_turn_is_refused_and_the_widest_is_analysed() {
    use finger_ik::analysis::wall::touch_intervals;
    use finger_ik::kinematics::{JointLimit, MAX_LIMIT_RAD};
    use finger_ik::state::Bound;
    let mut s = AppState::default();
    let before = s.clone();
    s.apply(Action::SetLimit { joint: 0, bound: Bound::Max, value: 1e15 });
    let notice = s.notice().map(|n| (n.input.clone(), n.message.clone())).unwrap_or_default();
    assert_eq!(notice.0, "MCP max");
    assert!(notice.1.contains("beyond ±360°"), "{}", notice.1);
    assert_eq!(s.without_notice(), before);
    let widest = vec![JointLimit { min: -MAX_LIMIT_RAD, max: MAX_LIMIT_RAD }; 3];
    for model in [Model::Free, Model::REPORT_COUPLED] {
        let spec = ChainSpec { lengths: Finger::Index.phalanx_lengths().to_vec(), limits: widest.clone(), model };
        let chain = spec.build().expect("±2π is the widest limit");
        // With every joint free a full turn, the tip touches the wall y = −18 on the whole
        // chord of the reach circle r_max = L1 + L2 + L3 inside it, and around M in between.
        let touch = touch_intervals(&chain, -18.0).expect("finite wall");
        let r = chain.total_length();
        let half_chord = (r * r - 18.0 * 18.0).sqrt();
        let (lo, hi) = (touch.first().map(|t| t[0]), touch.last().map(|t| t[1]));
        assert!(
            lo.is_some_and(|x| (x + half_chord).abs() < 1e-6) && hi.is_some_and(|x| (x - half_chord).abs() < 1e-6),
            "{touch:?} vs ±{half_chord}"
        );
    }
    let bad = ChainSpec {
        lengths: Finger::Index.phalanx_lengths().to_vec(),
        limits: vec![JointLimit { min: -7.0, max: 0.0 }; 3],
        model: Model::Free,
    };
    assert!(bad.build().is_err());
}

/// Bugs found at the nightly size, one each: (1) on the thumb (free model) SetCoupling(NaN)
/// was kept in the state, since the free chain ignores k; (2) a Cartesian slide with a joint-jump
/// bound near f64::MAX tried the tip angle φ ± 3·bound = ±∞ and leaked "tip angle φ = NaN".
#[wasm_bindgen_test(unsupported = test)]
fn a_nan_ratio_on_the_thumb_and_a_huge_jump_bound_are_handled() {
    use finger_ik::kinematics::{CartesianOptions, slide_cartesian};
    let mut s = AppState::default();
    s.apply(Action::SelectFinger(Finger::Thumb));
    let before = s.clone();
    s.apply(Action::SetCoupling(f64::NAN));
    assert_eq!(s.notice().map(|n| n.input.as_str()), Some("coupling ratio k"));
    assert_eq!(s.without_notice(), before);
    // The free index finger slides 1 mm along the wall under its tip: with no bound worth the
    // name every step succeeds, and stays on the wall like with the default bound.
    let chain = Chain::finger(Finger::Index, Model::Free).expect("catalogue");
    let start = Variables::new(-0.3, -0.8, -0.6);
    let tip = chain.tip(&chain.joint_angles(&start));
    let targets = [Point2::new(tip.x + 1.0, tip.y)];
    let mut options = CartesianOptions::with_step(tip.y, 0.1);
    options.max_joint_jump = f64::MAX;
    let run = slide_cartesian(&chain, &start, &targets, &options).expect("valid input");
    assert!(run.failure.is_none(), "{:?}", run.failure);
    assert!(run.steps.iter().all(|st| (chain.tip(&st.q).y - tip.y).abs() < 1e-9));
}

/// Bug (nightly size): a chain with phalanges of 5·10⁵ mm had a workspace of negative area: the
/// tracing's tolerances are millimetres. Lengths are now 1 … 500 mm, and at the ends of that range
/// the area is right: with MCP and PIP turning a full turn and the DIP held at d, the workspace
/// is the annulus about M of radii a ± ρ, ρ = |b + c·e^{id}|, area 4π·a·ρ.
#[wasm_bindgen_test(unsupported = test)]
fn phalanx_lengths_are_bounded_and_right_at_the_bounds() {
    use finger_ik::analysis::workspace::Workspace;
    use finger_ik::kinematics::JointLimit;
    let huge = ChainSpec {
        lengths: vec![542_601.08, 582_680.66, 51_900.0],
        limits: Finger::Index.default_limits(),
        model: Model::Free,
    };
    assert!(huge.build().is_err());
    let d = -0.7f64;
    let turn = JointLimit { min: -std::f64::consts::PI, max: std::f64::consts::PI };
    for (a, b, c) in [(500.0, 1.0, 1.0), (1.0, 500.0, 500.0), (500.0, 500.0, 1.0), (1.0, 1.0, 1.0), (500.0, 1.0, 500.0)]
    {
        let spec = ChainSpec {
            lengths: vec![a, b, c],
            limits: vec![turn, turn, JointLimit { min: d, max: d }],
            model: Model::Free,
        };
        let chain = spec.build().expect("lengths at the bounds");
        let rho = (b + c * d.cos()).hypot(c * d.sin());
        let exact = 4.0 * std::f64::consts::PI * a * rho;
        let area = Workspace::of(&chain).area();
        assert!((area - exact).abs() / exact < 1e-3, "({a}, {b}, {c}): {area} vs {exact}");
    }
}

/// Bug (the nightly-size harness, 4000 cases): choosing the free finger while the closed form
/// was the solver switched to the robust solver and said so in a notice, and the harness read
/// every notice as a refusal that must leave the state as it was. The notice now says whether the
/// input was refused: this one was taken (the model is free) and tells of the solver's change.
#[wasm_bindgen_test(unsupported = test)]
fn a_model_change_that_moves_the_solver_is_a_taken_input_not_a_refusal() {
    use finger_ik::state::{ModelKind, SolverChoice};
    let mut s = AppState::default();
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    assert_eq!(s.solver(), SolverChoice::Closed, "the default scene is coupled: the closed form applies");
    s.apply(Action::SelectModel(ModelKind::Free));
    assert_eq!((s.model(), s.solver()), (ModelKind::Free, SolverChoice::Robust));
    let notice = s.notice().cloned().expect("the change is told");
    assert!(!notice.refused && notice.input == "solver", "{notice:?}");
    // Choosing the closed form on the free finger is refused, and nothing changes.
    let before = s.clone();
    s.apply(Action::SelectSolver(SolverChoice::Closed));
    let refusal = s.notice().cloned().expect("refused");
    assert!(refusal.refused, "{refusal:?}");
    assert_eq!(s.without_notice(), before.without_notice());
}
