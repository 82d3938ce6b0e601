//! The success budget of CI: on the benchmark's seeded workload (1000 reachable targets per
//! finger and model, `reachable_targets(chain, 1000, 1)`), the closed form and the robust
//! solver reach every target. The report's solver is known to fail from its fixed start
//! (the straight finger); for it the report's own runs must give the report's results.
//!
//! A success is checked here, not taken from the solver's status: forward kinematics of the
//! returned joint angles lies within 0.01 mm of the target and every joint is inside its limit.
//! Times are measured by `cargo bench --bench solvers`, never asserted.
//!
//! Runs natively and under `wasm-pack test --node` (the page's solvers are wasm).

use std::f64::consts::PI;

use finger_ik::kinematics::{
    Chain, DlsOptions, Finger, JointAngles, Model, REPORT_START, ReportOptions, Status, Variables, WorkloadSolver,
    reachable_targets, solve_checked, workload_chains,
};
use nalgebra::Point2;
use wasm_bindgen_test::wasm_bindgen_test;

const TARGETS: usize = 1000;
const SEED: u64 = 1;

/// The tip of `q` is within 0.01 mm of `target` and every joint is inside its limit.
fn reaches(chain: &Chain, q: &JointAngles, target: Point2<f64>) -> bool {
    let limits_hold = chain.limits().iter().enumerate().all(|(j, l)| l.min <= q[j] && q[j] <= l.max);
    limits_hold && (chain.tip(q) - target).norm() < 0.01
}

#[wasm_bindgen_test(unsupported = test)]
fn the_workload_is_nine_chains_of_distinct_reachable_targets() {
    let chains = workload_chains();
    assert_eq!(chains.len(), 9, "4 fingers × 2 models + the free thumb");
    for (name, chain) in &chains {
        let targets = reachable_targets(chain, TARGETS, SEED);
        assert_eq!(targets.len(), TARGETS);
        assert_eq!(targets, reachable_targets(chain, TARGETS, SEED), "{name}: the same seed gives the same targets");
        for (u, target) in &targets {
            // Each target is the tip of its drawn variables, which lie inside the limits.
            assert!(reaches(chain, &chain.joint_angles(u), *target), "{name}: {target:?}");
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_robust_solver_reaches_every_seeded_target() {
    for (name, chain) in workload_chains() {
        let mut failures = Vec::new();
        for (_, target) in reachable_targets(&chain, TARGETS, SEED) {
            let run = chain.solve_dls(&REPORT_START, target, &DlsOptions::default()).expect("valid input");
            if !(run.status == Status::Converged && reaches(&chain, &run.q, target)) {
                failures.push(target);
            }
        }
        assert!(failures.is_empty(), "{name}: robust solver missed {} of {TARGETS}: {failures:?}", failures.len());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_closed_form_reaches_every_seeded_target() {
    for (name, chain) in workload_chains() {
        let mut failures = Vec::new();
        for (u, target) in reachable_targets(&chain, TARGETS, SEED) {
            let tip_angle = (chain.dof() == 3).then(|| u.x + u.y + u.z);
            let form = chain.solve_closed(target, tip_angle).expect("valid input");
            if !form.solutions.iter().any(|s| reaches(&chain, &s.q, target)) {
                failures.push(target);
            }
        }
        assert!(failures.is_empty(), "{name}: closed form missed {} of {TARGETS}: {failures:?}", failures.len());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn solve_checked_agrees_with_the_independent_check() {
    // The benchmark's own check (solve_checked) counts what this file counts, on one chain.
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("catalogue finger");
    for (u, target) in reachable_targets(&chain, 25, SEED) {
        let run = chain.solve_report(&REPORT_START, target, &ReportOptions::default()).expect("valid input");
        let want = run.status == Status::Converged && reaches(&chain, &run.q, target);
        let (got, iterations) = solve_checked(&chain, WorkloadSolver::Report, &u, target).expect("valid input");
        assert_eq!((got, iterations), (want, run.iterations), "{target:?}");
        for solver in [WorkloadSolver::Robust, WorkloadSolver::Closed] {
            assert!(solve_checked(&chain, solver, &u, target).expect("valid input").0, "{target:?}");
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_report_solver_gives_the_reports_results_on_its_own_runs() {
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("catalogue finger");
    let options = ReportOptions::default();
    // Run (1): "the solution was found after 5 iterations", θM = −0.1439013, θP = −2.03578803.
    let run = chain.solve_report(&REPORT_START, Point2::new(12.0, -18.0), &options).expect("valid input");
    assert_eq!((run.status, run.iterations), (Status::Converged, 5));
    assert!((run.variables.x + 0.1439013).abs() < 1e-6 && (run.variables.y + 2.03578803).abs() < 1e-6);
    // Run (2): "not found" after 10 000 iterations, held at the limit corner (−π/3, −2π/3).
    let start = Variables::new(-PI / 6.0, -PI / 4.0, 0.0);
    let run = chain.solve_report(&start, Point2::new(7.0, -6.0), &options).expect("valid input");
    assert_eq!((run.status, run.iterations), (Status::IterationLimit, 10_000));
    assert_eq!((run.variables.x, run.variables.y), (-PI / 3.0, -2.0 * PI / 3.0));
}
