//! The resumable report solver ([`ReportRun`]) against an independent re-implementation of the
//! report's loop written here, for every chunk size, and its bounded trace on long runs.
//!
//! Runs natively and under `wasm-pack test --node`: the page runs `ReportRun` as wasm.

use std::f64::consts::PI;

use finger_ik::kinematics::{
    Chain, Finger, Iterate, Model, REPORT_START, ReportOptions, ReportRun, Solution, Status, TRACE_HEAD, TRACE_TAIL,
    Variables, pseudo_inverse,
};
use nalgebra::Point2;
use wasm_bindgen_test::wasm_bindgen_test;

fn index_coupled() -> Chain {
    Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("the catalogue index finger is valid")
}

/// The report's appendix loop, pass by pass, with no shortcut and no trace cap: every iterate
/// up to the one it stops at, and whether it stopped as converged.
fn reference_loop(
    chain: &Chain,
    start: Variables,
    target: Point2<f64>,
    options: &ReportOptions,
) -> (Vec<Iterate>, bool) {
    let mut u = start;
    let mut trace = Vec::new();
    for i in 0..options.max_iterations {
        u = chain.clamp(&u);
        let q = chain.joint_angles(&u);
        let tip = chain.tip(&q);
        let error = target - tip;
        trace.push(Iterate { variables: u, q, tip, error });
        if i + 1 >= options.max_iterations {
            return (trace, false);
        }
        if error.norm() < options.tolerance {
            return (trace, true);
        }
        u += pseudo_inverse(&chain.jacobian(&u)) * error;
    }
    (trace, false)
}

fn run_in_chunks(
    chain: &Chain,
    start: Variables,
    target: Point2<f64>,
    options: &ReportOptions,
    chunk: u64,
) -> Solution {
    let mut run = ReportRun::new(chain, &start, target, options).expect("valid input");
    let mut calls = 0u64;
    loop {
        calls += 1;
        if let Some(solution) = run.advance(chunk) {
            // A run of n passes needs about n / chunk calls, never many more.
            assert!(calls <= options.max_iterations / chunk + 2, "{calls} calls of {chunk}");
            assert!(run.advance(chunk).is_none(), "a spent run yields nothing more");
            return solution;
        }
        assert!(run.passes() <= options.max_iterations);
    }
}

/// Every chunk size gives exactly what one call gives, and that matches the reference loop.
#[wasm_bindgen_test(unsupported = test)]
fn chunked_runs_equal_the_whole_run_and_the_reference_loop() {
    let chain = index_coupled();
    let options = ReportOptions { tolerance: 0.01, max_iterations: 400 };
    let starts = [REPORT_START, Variables::new(-PI / 6.0, -PI / 4.0, 0.0)];
    let mut converged = 0;
    let mut capped = 0;
    for start in starts {
        for x in (-40..=90).step_by(26) {
            for y in (-90..=60).step_by(30) {
                let target = Point2::new(f64::from(x), f64::from(y));
                let whole = chain.solve_report(&start, target, &options).expect("valid");
                for chunk in [1, 7, 399, 10_000] {
                    assert_eq!(
                        run_in_chunks(&chain, start, target, &options, chunk),
                        whole,
                        "chunk {chunk} at {target}"
                    );
                }
                let (reference, ok) = reference_loop(&chain, start, target, &options);
                let last = reference.last().expect("at least one pass");
                assert_eq!(whole.variables, last.variables, "final pose at {target}");
                assert_eq!(whole.status == Status::Converged, ok);
                match whole.repeats_from {
                    // The fixed-point and cycle shortcuts: the rest of the reference repeats the
                    // trace from entry r on, round and round.
                    Some(r) => {
                        let period = whole.trace.len() - r;
                        assert_eq!(&reference[..whole.trace.len()], &whole.trace[..]);
                        for (i, it) in reference.iter().enumerate().skip(r) {
                            assert_eq!(it, &whole.trace[r + (i - r) % period], "pass {i} at {target}");
                        }
                    }
                    None => assert_eq!(reference, whole.trace, "trace at {target}"),
                }
                if ok { converged += 1 } else { capped += 1 }
            }
        }
    }
    assert!(converged > 10 && capped > 5, "both outcomes exercised: {converged} converged, {capped} capped");
}

/// A run that never settles, (−30, −85) from the report's start (it wanders without repeating
/// a pass, until it stagnates after about 1.1·10⁶ passes), keeps its first and last iterates.
#[wasm_bindgen_test(unsupported = test)]
fn a_long_run_keeps_the_head_and_tail_of_its_trace() {
    let chain = index_coupled();
    let target = Point2::new(-30.0, -85.0);
    let cap = (TRACE_HEAD + TRACE_TAIL) as u64 + 2_345;
    let options = ReportOptions { tolerance: 0.01, max_iterations: cap };
    let solution = run_in_chunks(&chain, REPORT_START, target, &options, 1_000);
    let (reference, ok) = reference_loop(&chain, REPORT_START, target, &options);
    assert!(!ok && reference.len() as u64 == cap);
    assert_eq!((solution.status, solution.iterations, solution.repeats_from), (Status::IterationLimit, cap, None));
    assert_eq!(solution.trace.len(), TRACE_HEAD + TRACE_TAIL);
    let gap = solution.trace_gap.expect("passes were left out");
    assert_eq!((gap.after, gap.passes), (TRACE_HEAD - 1, 2_345));
    assert_eq!(&solution.trace[..TRACE_HEAD], &reference[..TRACE_HEAD]);
    assert_eq!(&solution.trace[TRACE_HEAD..], &reference[reference.len() - TRACE_TAIL..]);
    assert_eq!(solution.variables, reference[reference.len() - 1].variables);
}

/// A snapshot mid-run is the run so far: its pose is the reference's at that pass.
#[wasm_bindgen_test(unsupported = test)]
fn a_snapshot_is_the_run_so_far() {
    let chain = index_coupled();
    let target = Point2::new(-30.0, -85.0);
    let options = ReportOptions { tolerance: 0.01, max_iterations: 1_000_000_000 };
    let mut run = ReportRun::new(&chain, &REPORT_START, target, &options).expect("valid");
    assert!(run.snapshot().is_none(), "nothing computed yet");
    assert!(run.advance(500).is_none());
    assert_eq!(run.passes(), 500);
    let snap = run.snapshot().expect("500 passes");
    let (reference, _) =
        reference_loop(&chain, REPORT_START, target, &ReportOptions { max_iterations: 501, ..options });
    assert_eq!(snap.trace, reference[..500]);
    assert_eq!((snap.status, snap.iterations), (Status::IterationLimit, 500));
    assert!(snap.diagnosis.is_some());
}

/// Bad input is refused by `new` exactly as by `solve_report`.
#[wasm_bindgen_test(unsupported = test)]
fn a_run_refuses_what_the_solver_refuses() {
    let chain = index_coupled();
    let bad = ReportOptions { tolerance: 0.0, max_iterations: 10 };
    let a = ReportRun::new(&chain, &REPORT_START, Point2::new(1.0, 1.0), &bad).map(|_| ()).map_err(|e| e.to_string());
    let b = chain.solve_report(&REPORT_START, Point2::new(1.0, 1.0), &bad).map(|_| ()).map_err(|e| e.to_string());
    assert!(a.is_err());
    assert_eq!(a, b);
    assert!(ReportRun::new(&chain, &REPORT_START, Point2::new(f64::NAN, 1.0), &ReportOptions::default()).is_err());
}
