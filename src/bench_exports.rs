//! Benchmark entry points for the wasm build under Node (`www/bench/node-solvers.mjs`): the
//! seeded solver workload of `cargo bench --bench solvers`, compiled to wasm.
//!
//! Only in `wasm-pack build --target nodejs -- --features bench-exports`; the page never has
//! them. The JavaScript side times the calls; nothing here reads a clock.

use std::cell::RefCell;

use nalgebra::Point2;
use wasm_bindgen::prelude::*;

use crate::analysis::workspace::Workspace;
use crate::kinematics::{
    Chain, DlsOptions, Finger, Model, REPORT_START, ReportOptions, Variables, WorkloadSolver, reachable_targets,
    solve_checked,
};

/// A chain and its seeded targets (each with the variables that reach it).
type Workload = (Chain, Vec<(Variables, Point2<f64>)>);

thread_local! {
    /// The prepared workload (see [`bench_prepare`]).
    static WORKLOAD: RefCell<Option<Workload>> = const { RefCell::new(None) };
}

fn chain_of(finger: &str, model: &str) -> Option<Chain> {
    let finger = Finger::from_name(finger)?;
    let model = match model {
        "free" => Model::Free,
        "coupled" => Model::REPORT_COUPLED,
        _ => return None,
    };
    Chain::finger(finger, model).ok()
}

fn solver_of(code: u32) -> Option<WorkloadSolver> {
    WorkloadSolver::ALL.get(code as usize).copied()
}

/// Prepares the workload of a finger ("index" … "thumb") and model ("free", "coupled"): `n`
/// seeded reachable targets. False when there is no such chain (the coupled thumb).
#[wasm_bindgen]
pub fn bench_prepare(finger: &str, model: &str, n: usize, seed: u64) -> bool {
    let Some(chain) = chain_of(finger, model) else { return false };
    let targets = reachable_targets(&chain, n, seed);
    WORKLOAD.with(|w| *w.borrow_mut() = Some((chain, targets)));
    true
}

/// Solves prepared target `i` `repeats` times with solver `code` (0 report, 1 robust, 2 closed),
/// as `cargo bench` times it (the last one with its check). Returns whether the last solve succeeded (checked by FK and limits).
#[wasm_bindgen]
pub fn bench_solve(code: u32, i: usize, repeats: u32) -> bool {
    WORKLOAD.with(|w| {
        let w = w.borrow();
        let (Some((chain, targets)), Some(solver)) = (w.as_ref(), solver_of(code)) else { return false };
        let Some((u, target)) = targets.get(i) else { return false };
        for _ in 1..repeats {
            // What the native benchmark times: the solve alone, without the check.
            let _ = match solver {
                WorkloadSolver::Report => chain.solve_report(&REPORT_START, *target, &ReportOptions::default()).is_ok(),
                WorkloadSolver::Robust => chain.solve_dls(&REPORT_START, *target, &DlsOptions::default()).is_ok(),
                WorkloadSolver::Closed => {
                    chain.solve_closed(*target, (chain.dof() == 3).then(|| u.x + u.y + u.z)).is_ok()
                }
            };
        }
        solve_checked(chain, solver, u, *target).is_ok_and(|(ok, _)| ok)
    })
}

/// The exact workspace of a finger and model; returns its area (mm², NaN for no such chain).
#[wasm_bindgen]
pub fn bench_workspace(finger: &str, model: &str) -> f64 {
    chain_of(finger, model).map_or(f64::NAN, |chain| Workspace::of(&chain).area())
}
