//! Honest failure of the report's solver: its runs that do not converge say why, and its
//! weakness (stuck on the straight-finger singularity held by the PIP limit) is measured.
//!
//! Expected values: the report's run (2) ends at the lower limits of MCP and PIP (the report
//! prints that pose); for the weakness, "stuck at θP = 0" is recognised here from the final
//! pose itself (θP on its limit 0, tip on the straight finger's circle of 78 mm), independently
//! of the library's classifier, and the robust solver shows each such target is reachable.

use std::f64::consts::PI;
use wasm_bindgen_test::wasm_bindgen_test;

use finger_ik::kinematics::{
    Chain, Diagnosis, DlsOptions, Finger, HeldJoint, LimitSide, Model, REPORT_START, ReportOptions, SplitMix64, Status,
    Variables, report_weakness,
};
use nalgebra::Point2;

fn index_coupled() -> Chain {
    Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("the catalogue index finger is valid")
}

/// Run (2), from (−π/6, −π/4) to (7, −6): held with MCP and PIP at their lower limits.
#[wasm_bindgen_test(unsupported = test)]
fn run_2_is_held_at_the_mcp_and_pip_lower_limits() {
    let chain = index_coupled();
    let run = chain
        .solve_report(&Variables::new(-PI / 6.0, -PI / 4.0, 0.0), Point2::new(7.0, -6.0), &ReportOptions::default())
        .expect("valid input");
    assert_eq!(run.status.name(), "iteration_limit");
    let expected = vec![
        HeldJoint { joint: "MCP", side: LimitSide::Lower, angle: -PI / 3.0 },
        HeldJoint { joint: "PIP", side: LimitSide::Lower, angle: -2.0 * PI / 3.0 },
    ];
    let diagnosis = run.diagnosis.expect("a failed run says why");
    assert_eq!(diagnosis, Diagnosis::HeldAtLimit { joints: expected });
    assert_eq!(diagnosis.name(), "held_at_limit");
    assert!(
        diagnosis.message().contains("MCP at its lower limit -60.0°, PIP at its lower limit -120.0°"),
        "{diagnosis}"
    );
}

/// Run (1) converges: no diagnosis.
#[wasm_bindgen_test(unsupported = test)]
fn run_1_converged_has_no_diagnosis() {
    let chain = index_coupled();
    let run = chain.solve_report(&REPORT_START, Point2::new(12.0, -18.0), &ReportOptions::default()).expect("valid");
    assert_eq!(run.status, Status::Converged);
    assert_eq!(run.diagnosis, None);
}

/// A target beyond the straight finger: the report's solver says outside reach, not "stuck".
#[wasm_bindgen_test(unsupported = test)]
fn report_solver_beyond_reach_says_outside_reach() {
    let chain = index_coupled();
    let run = chain.solve_report(&REPORT_START, Point2::new(95.0, 0.0), &ReportOptions::default()).expect("valid");
    assert_eq!(run.status, Status::IterationLimit);
    let d = run.diagnosis.expect("says why");
    assert!(matches!(d, Diagnosis::OutsideReach { r_max, .. } if (r_max - 78.0).abs() < 1e-9), "{d:?}");
}

/// Regression: rounding left θP a few ulps below its limit 0 (−6e-17), the next step pushed
/// it out again, so the run never repeated exactly and was diagnosed "not settled". It is
/// stuck at the singular straight finger held by the PIP limit, and must say so.
#[wasm_bindgen_test(unsupported = test)]
fn report_diagnosis_counts_a_joint_a_few_ulps_inside_its_limit_as_held() {
    let chain = index_coupled();
    let target = Point2::new(53.155179942558426, 16.36619526871982);
    let run = chain.solve_report(&REPORT_START, target, &ReportOptions::default()).expect("valid");
    assert_eq!(run.status, Status::IterationLimit);
    assert!(run.variables.y.abs() < 1e-12 && run.variables.y != 0.0, "θP = {}", run.variables.y);
    let d = run.diagnosis.expect("says why");
    assert_eq!(d.name(), "stuck_singular", "{d}");
}

/// The weakness over seeded reachable targets: every failure whose final θP sits on the PIP
/// limit 0 with the tip on the 78 mm circle is diagnosed "stuck: singular pose held at a joint
/// limit", the robust solver reaches every one of those targets, and the tally adds up.
#[wasm_bindgen_test(unsupported = test)]
fn the_report_solver_fails_on_reachable_targets_stuck_at_the_straight_finger() {
    let chain = index_coupled();
    let n = 60;
    let tally = report_weakness(&chain, n, 1).expect("valid");
    assert_eq!(tally.targets, n);
    assert_eq!(tally.converged + tally.stuck_singular + tally.held_at_limit + tally.not_settled + tally.other, n);
    // The same targets, drawn here: θM then θP uniform in the limit box, seed 1.
    let mut rng = SplitMix64::new(1);
    let (mut failed, mut stuck_at_zero) = (0, 0);
    for _ in 0..n {
        let u = Variables::new(rng.uniform(-PI / 3.0, PI / 3.0), rng.uniform(-2.0 * PI / 3.0, 0.0), 0.0);
        let target = chain.tip(&chain.joint_angles(&u));
        let run = chain.solve_report(&REPORT_START, target, &ReportOptions::default()).expect("valid");
        if run.status == Status::Converged {
            continue;
        }
        failed += 1;
        let d = run.diagnosis.clone().expect("a failed run says why");
        let straight = (run.tip.coords.norm() - 78.0).abs() < 1e-6;
        if run.variables.y.abs() < 1e-9 && straight {
            stuck_at_zero += 1;
            assert!(
                matches!(d, Diagnosis::StuckSingular { joint: HeldJoint { joint: "PIP", side: LimitSide::Upper, .. } }),
                "target {target}: {d:?}"
            );
            assert!(d.message().contains("stuck: singular pose held at a joint limit"), "{d}");
        } else {
            assert_ne!(d.name(), "stuck_singular", "target {target}: θP = {} is not at its limit", run.variables.y);
        }
        let robust = chain.solve_dls(&REPORT_START, target, &DlsOptions::default()).expect("valid");
        assert_eq!(robust.status, Status::Converged, "target {target} is reachable");
    }
    assert_eq!(failed, tally.failed());
    assert_eq!(stuck_at_zero, tally.stuck_singular);
    // The weakness is real: a large share of these reachable targets is lost.
    assert!(tally.stuck_share() > 0.2, "{tally:?}");
}

/// The report's run (1) from (−π/6, 0) to (12, −18) with the iteration cap `cap`.
fn run_1_capped(cap: u64) -> finger_ik::kinematics::Solution {
    let options = ReportOptions { max_iterations: cap, ..ReportOptions::default() };
    index_coupled().solve_report(&REPORT_START, Point2::new(12.0, -18.0), &options).expect("valid")
}

/// Bug (issue 16): capped at 3, run (1) was diagnosed "held at a joint limit … the tip gets no
/// closer", although uncapped it converges at pass 5 (the report). Its capped trace shows the
/// tip still closing in, and the diagnosis says so.
#[wasm_bindgen_test(unsupported = test)]
fn run_1_capped_at_3_is_still_closing_in_not_held() {
    assert_eq!((run_1_capped(10_000).status, run_1_capped(10_000).iterations), (Status::Converged, 5));
    let run = run_1_capped(3);
    assert_eq!((run.status, run.trace.len()), (Status::IterationLimit, 3));
    let d = run.diagnosis.clone().expect("a failed run says why");
    // The distances of its passes, from forward kinematics here: each nearer than the last.
    let target = Point2::new(12.0, -18.0);
    let chain = index_coupled();
    let distance: Vec<f64> =
        run.trace.iter().map(|it| (target - chain.tip(&chain.joint_angles(&it.variables))).norm()).collect();
    assert!(distance[2] < distance[1] && distance[1] < distance[0], "{distance:?}");
    match &d {
        Diagnosis::CappedClosingIn { passes, before, last } => {
            assert_eq!(*passes, 3);
            assert!((before - distance[1]).abs() < 1e-9 && (last - distance[2]).abs() < 1e-9, "{d:?}");
        }
        other => panic!("capped at 3, run (1) is closing in, not {other:?}"),
    }
    assert_eq!(d.name(), "capped_closing_in");
    let words = d.message();
    assert!(words.starts_with("stopped at the cap after 3 passes, still closing in"), "{words}");
    assert!(!words.contains("held") && !words.contains("stuck"), "{words}");
    // Every cap before run (1) converges: still closing in (each of its passes is nearer).
    for cap in 2..=5 {
        assert_eq!(run_1_capped(cap).diagnosis.map(|d| d.name()), Some("capped_closing_in"), "cap {cap}");
    }
    // A cap of 1 leaves the start pose only: nothing to tell from.
    assert_eq!(run_1_capped(1).diagnosis, Some(Diagnosis::CappedBeforeStep));
}

/// Run (2) capped at 20, before its fixed point: its trace shows the tip going away from the
/// target pass after pass, PIP on its lower limit, so the stall diagnosis stands.
#[wasm_bindgen_test(unsupported = test)]
fn run_2_capped_before_its_fixed_point_is_still_held() {
    let chain = index_coupled();
    let options = ReportOptions { max_iterations: 20, ..ReportOptions::default() };
    let run = chain
        .solve_report(&Variables::new(-PI / 6.0, -PI / 4.0, 0.0), Point2::new(7.0, -6.0), &options)
        .expect("valid");
    assert_eq!((run.status, run.repeats_from), (Status::IterationLimit, None));
    let target = Point2::new(7.0, -6.0);
    let distance = |i: usize| (target - chain.tip(&chain.joint_angles(&run.trace[i].variables))).norm();
    let last = run.trace.len() - 1;
    assert!(distance(last) > distance(last - 1), "the last pass is farther than the one before");
    assert_eq!(run.variables.y, -2.0 * PI / 3.0, "PIP on its lower limit −120°");
    let d = run.diagnosis.expect("says why");
    assert!(matches!(&d, Diagnosis::HeldAtLimit { joints } if joints.iter().any(|j| j.joint == "PIP")), "{d:?}");
}
