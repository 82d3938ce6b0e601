//! The report's three IK runs, reproduced exactly (index finger, coupled model θD = 2/3·θP).
//!
//! Expected values are the report's printed ones. Runs natively and under `wasm-pack test --node`.

// The report prints −π/3 as −1.04719755; the literal is its number, not an approximation of ours.
#![allow(clippy::approx_constant)]

use std::f64::consts::PI;

use finger_ik::kinematics::{Chain, Finger, Model, ReportOptions, Solution, Status, Variables, pseudo_inverse};
use nalgebra::Point2;
use wasm_bindgen_test::wasm_bindgen_test;

fn index_coupled() -> Chain {
    Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("the catalogue index finger is valid")
}

fn solve(chain: &Chain, start: Variables, target: [f64; 2]) -> Solution {
    chain.solve_report(&start, Point2::new(target[0], target[1]), &ReportOptions::default()).expect("valid input")
}

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!((got - want).abs() <= tol, "{what}: got {got}, want {want} (±{tol})");
}

/// Run (1): from (−π/6, 0) to (12, −18), "the solution was found after 5 iterations".
#[wasm_bindgen_test(unsupported = test)]
fn run_1_converges_after_5_iterations() {
    let chain = index_coupled();
    let run = solve(&chain, Variables::new(-PI / 6.0, 0.0, 0.0), [12.0, -18.0]);
    assert_eq!(run.status, Status::Converged);
    assert_eq!(run.iterations, 5);
    assert_close(run.variables.x, -0.1439013, 1e-6, "θM");
    assert_close(run.variables.y, -2.03578803, 1e-6, "θP");
    assert_close(run.tip.x, 11.9951411, 1e-6, "tip x");
    assert_close(run.tip.y, -17.99765616, 1e-6, "tip y");
    // The trace holds the start and the five steps; the report's first step is by hand:
    // at the start the tip is at (67.54, −39) and the error is (−55.54, 21).
    assert_eq!(run.trace.len(), 6);
    assert_close(run.trace[0].tip.x, 67.54, 0.01, "start tip x");
    assert_close(run.trace[0].tip.y, -39.0, 1e-9, "start tip y");
    assert_close(run.trace[0].error.x, -55.54, 0.01, "start error x");
    assert_close(run.trace[0].error.y, 21.0, 1e-9, "start error y");
    assert!(run.residual < 0.01);
    // θD is derived: 2/3 of θP.
    assert_close(run.q.z, 2.0 / 3.0 * run.q.y, 1e-15, "θD = 2/3 θP");
}

/// Run (2): from (−π/6, −π/4) to (7, −6): "not found" after 10 000 iterations, held at the
/// corner θM = −π/3, θP = −2π/3 of the joint limits.
#[wasm_bindgen_test(unsupported = test)]
fn run_2_stops_at_the_iteration_limit() {
    let chain = index_coupled();
    let run = solve(&chain, Variables::new(-PI / 6.0, -PI / 4.0, 0.0), [7.0, -6.0]);
    assert_eq!(run.status, Status::IterationLimit);
    assert_eq!(run.iterations, 10_000);
    assert_close(run.variables.x, -1.04719755, 1e-6, "θM");
    assert_close(run.variables.y, -2.0943951, 1e-6, "θP");
    assert_close(run.tip.x, -5.24364121, 1e-6, "tip x");
    assert_close(run.tip.y, -18.90784857, 1e-6, "tip y");
    // Both variables sit exactly on their lower limits, so every later pass repeats the last.
    let repeat = run.repeats_from.expect("the loop reaches a fixed point");
    assert_eq!(repeat, run.trace.len() - 1);
    assert_eq!(run.trace[repeat].variables, run.variables);
    assert_eq!(run.variables.x, -PI / 3.0);
    assert_eq!(run.variables.y, -2.0 * PI / 3.0);
}

/// The fixed-point shortcut changes nothing: a literal transcription of the report's Python
/// loop, all 10 000 passes, ends in the same pose, bit for bit.
#[wasm_bindgen_test(unsupported = test)]
fn run_2_fixed_point_shortcut_matches_the_literal_loop() {
    let chain = index_coupled();
    let target = Point2::new(7.0, -6.0);
    let solved = solve(&chain, Variables::new(-PI / 6.0, -PI / 4.0, 0.0), [7.0, -6.0]);
    let mut u = Variables::new(-PI / 6.0, -PI / 4.0, 0.0);
    let mut passes = 0;
    for iteration in 0..10_000 {
        passes += 1;
        u = chain.clamp(&u);
        let error = target - chain.tip(&chain.joint_angles(&u));
        if iteration >= 10_000 - 1 || error.norm() < 0.01 {
            break;
        }
        u += pseudo_inverse(&chain.jacobian(&u)) * error;
    }
    assert_eq!(passes, 10_000);
    assert_eq!(u, solved.variables);
    assert_eq!(chain.tip(&chain.joint_angles(&u)), solved.tip);
}

/// Run (3): warm-started waypoints (13, −18) … (18, −18) from run (1)'s printed result.
#[wasm_bindgen_test(unsupported = test)]
fn run_3_waypoints_all_converge_warm_started() {
    let chain = index_coupled();
    let mut start = Variables::new(-0.1439013, -2.03578803, 0.0);
    for x in 13..=18 {
        let target = [f64::from(x), -18.0];
        let run = solve(&chain, start, target);
        assert_eq!(run.status, Status::Converged, "target {target:?}");
        assert!(run.residual < 0.01, "target {target:?}: residual {}", run.residual);
        // Every intermediate iterate is in the trace, first the warm start itself.
        assert_eq!(run.trace[0].variables, chain.clamp(&start));
        assert_eq!(run.trace.len() as u64, run.iterations + 1);
        assert_eq!(run.trace.last().map(|it| it.tip), Some(run.tip));
        start = run.variables;
    }
}
