//! `cargo bench --bench solvers`: the performance table of Finger IK, then criterion's means.
//!
//! The table: each solver (the report's, the robust damped least squares, the closed form)
//! on the seeded workload of 1000 reachable targets per finger and model
//! ([`reachable_targets`], seed 1), with the success rate, the mean iterations and the median
//! and p99 time per solve; the report's own IK runs; forward kinematics, the Jacobian and the
//! exact workspace per finger and model; the robust solver with the wall solid against without,
//! and the clean workspace's trace.
//!
//! A solve's time is taken per target: the same target is solved `REPEATS` times in a row
//! under one clock reading and the time divided by `REPEATS` (a solve over 20 µs, the report's
//! solver at its iteration cap, is timed singly); the whole sweep is done `PASSES`
//! times and the fastest pass of each target kept (the machine is shared and noisy; a slower
//! pass is someone else's work). Median and p99 are over the 1000 targets.
//!
//! Arguments after `--`:
//! - `--table-only`: print the table and skip criterion;
//! - `--json FILE`: also write the solver table as JSON (for the wasm/native ratio of
//!   `www/bench/node-solvers.mjs`);
//! - `--targets FILE`: only write the free index finger's workload as JSON (`[[x, y], …]`,
//!   the format of `finger ik --targets-file`) with its chain beside it, and time the robust
//!   solver on exactly those targets (used by `.ci/bench-compare`);
//! - `--profile SOLVER MODEL`: run one solver once over the index finger's workload, untimed
//!   (for `valgrind --tool=callgrind`);
//! - `--filter NAME`: run only the criterion benchmarks whose name contains NAME;
//! - `--solid-only`: print only the solid-wall table.

// Native only (criterion is a native dev-dependency); for wasm32 the benchmark is an empty
// program, so that `cargo clippy --all-targets --target wasm32-unknown-unknown` builds.
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;
use finger_ik::analysis::solid::{CleanWorkspace, solve_dls_solid};
use finger_ik::analysis::workspace::Workspace;
use finger_ik::kinematics::{
    Chain, DlsOptions, Finger, Model, REPORT_START, ReportOptions, Variables, WorkloadSolver, reachable_targets,
    solve_checked, workload_chains,
};
use nalgebra::Point2;

/// Targets per finger and model.
const TARGETS: usize = 1000;
/// The workload's seed.
const SEED: u64 = 1;
/// Solves of one target under one clock reading.
const REPEATS: u32 = 8;
/// Sweeps over the targets; the fastest of each target counts.
const PASSES: usize = 3;

/// Median and p99 of a list of times (ns), sorting it.
fn median_p99(times: &mut [f64]) -> (f64, f64) {
    times.sort_by(f64::total_cmp);
    let at = |q: f64| times[((times.len() - 1) as f64 * q).round() as usize];
    (at(0.5), at(0.99))
}

/// The time (ns) of `f`, run `REPEATS` times under one clock reading, per run (a run slower
/// than 20 µs is timed once: the clock's resolution is then no concern).
fn per_run(mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    f();
    let once = t.elapsed().as_nanos() as f64;
    if once > 20_000.0 {
        return once;
    }
    let t = Instant::now();
    for _ in 0..REPEATS {
        f();
    }
    t.elapsed().as_nanos() as f64 / f64::from(REPEATS)
}

/// One row of the solver table.
struct Row {
    successes: usize,
    iterations: u64,
    median_ns: f64,
    p99_ns: f64,
}

/// Runs `solver` on one target as [`solve_checked`] does, without the check (what is timed).
#[inline(never)]
fn solve_only(chain: &Chain, solver: WorkloadSolver, u: &Variables, target: Point2<f64>) {
    match solver {
        WorkloadSolver::Report => drop(black_box(chain.solve_report(&REPORT_START, target, &ReportOptions::default()))),
        WorkloadSolver::Robust => drop(black_box(chain.solve_dls(&REPORT_START, target, &DlsOptions::default()))),
        WorkloadSolver::Closed => {
            let tip_angle = (chain.dof() == 3).then(|| u.x + u.y + u.z);
            drop(black_box(chain.solve_closed(target, tip_angle)));
        }
    }
}

/// Solves the workload of `chain` with `solver`: successes, iterations and per-solve times.
fn measure(chain: &Chain, solver: WorkloadSolver, targets: &[(Variables, Point2<f64>)]) -> Row {
    let mut successes = 0;
    let mut iterations = 0;
    for (u, target) in targets {
        let (ok, n) = solve_checked(chain, solver, u, *target).expect("workload targets are valid input");
        successes += usize::from(ok);
        iterations += n;
    }
    let mut best = vec![f64::INFINITY; targets.len()];
    for _ in 0..PASSES {
        for (slot, (u, target)) in best.iter_mut().zip(targets) {
            let t = per_run(|| solve_only(chain, solver, black_box(u), black_box(*target)));
            *slot = slot.min(t);
        }
    }
    let (median_ns, p99_ns) = median_p99(&mut best);
    Row { successes, iterations, median_ns, p99_ns }
}

/// Times (ns) in µs with three decimals.
fn us(ns: f64) -> String {
    format!("{:.3}", ns / 1000.0)
}

/// Prints the solver table; returns it as JSON, `{"index free": {"robust": {"median_ns": …}}}`.
fn solver_table() -> String {
    println!("## solvers: {TARGETS} seeded reachable targets per finger and model (seed {SEED})");
    println!("success = joints inside their limits and tip within 0.01 mm of the target, checked by FK");
    println!();
    println!("| chain | solver | success | mean iterations | median µs | p99 µs |");
    println!("|---|---|---|---|---|---|");
    let mut json = Vec::new();
    for (name, chain) in workload_chains() {
        let targets = reachable_targets(&chain, TARGETS, SEED);
        let mut per_solver = Vec::new();
        for solver in WorkloadSolver::ALL {
            let row = measure(&chain, solver, &targets);
            per_solver.push(format!(
                "\"{}\": {{\"median_ns\": {:.1}, \"p99_ns\": {:.1}, \"successes\": {}}}",
                solver.name(),
                row.median_ns,
                row.p99_ns,
                row.successes
            ));
            println!(
                "| {name} | {} | {:.1} % | {:.2} | {} | {} |",
                solver.name(),
                100.0 * row.successes as f64 / TARGETS as f64,
                row.iterations as f64 / TARGETS as f64,
                us(row.median_ns),
                us(row.p99_ns)
            );
        }
        json.push(format!("\"{name}\": {{{}}}", per_solver.join(", ")));
    }
    println!();
    format!("{{{}}}\n", json.join(", "))
}

/// The report's own IK runs (tests/kinematics/report_solver/runs.rs), the report's solver.
fn report_runs_table() {
    use std::f64::consts::PI;
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("the catalogue index finger is valid");
    let mut runs: Vec<(String, Variables, Point2<f64>)> = vec![
        ("run 1: (−π/6, 0) → (12, −18)".into(), REPORT_START, Point2::new(12.0, -18.0)),
        ("run 2: (−π/6, −π/4) → (7, −6)".into(), Variables::new(-PI / 6.0, -PI / 4.0, 0.0), Point2::new(7.0, -6.0)),
    ];
    let options = ReportOptions::default();
    let mut start = Variables::new(-0.1439013, -2.03578803, 0.0);
    for x in 13..=18 {
        let target = Point2::new(f64::from(x), -18.0);
        runs.push((format!("run 3: waypoint ({x}, −18), warm"), start, target));
        if let Ok(s) = chain.solve_report(&start, target, &options) {
            start = s.variables;
        }
    }
    println!("## the report's solver on the report's own runs (index finger, coupled)");
    println!();
    println!("| run | status | iterations | median µs |");
    println!("|---|---|---|---|");
    for (name, start, target) in &runs {
        let Ok(solution) = chain.solve_report(start, *target, &options) else { continue };
        let mut times: Vec<f64> = (0..200)
            .map(|_| per_run(|| drop(black_box(chain.solve_report(black_box(start), *target, &options)))))
            .collect();
        let (median, _) = median_p99(&mut times);
        println!("| {name} | {} | {} | {} |", solution.status.name(), solution.iterations, us(median));
    }
    println!();
}

/// The solid wall's cost: the robust solver with and without the wall solid, on the workload's
/// targets that a clean pose reaches (the same job: a clean answer on the target) and on all of
/// them (the rest are blocked, inside the wall or out of reach, and end at the nearest clean
/// point); and the clean workspace's trace, once per chain (the page does it on each change of
/// finger, limits or wall).
fn solid_wall_table() {
    let h = finger_ik::kinematics::REPORT_WALL_Y;
    println!("## the solid wall (y = {h} mm): robust solver with and without it, and the clean workspace");
    println!();
    println!("| chain | targets | robust median µs | solid median µs | ratio | solid p99 µs | clean workspace ms |");
    println!("|---|---|---|---|---|---|---|");
    for (name, chain) in workload_chains() {
        let targets = reachable_targets(&chain, TARGETS, SEED);
        let Ok(clean) = CleanWorkspace::new(&chain, h) else { continue };
        let mut trace: Vec<f64> = (0..3)
            .map(|_| {
                let fresh = CleanWorkspace::new(&chain, h).expect("the wall line is valid");
                let t = Instant::now();
                black_box(fresh.region());
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        let (trace_ms, _) = median_p99(&mut trace);
        black_box(clean.region());
        let clean_targets: Vec<(Variables, Point2<f64>)> =
            targets.iter().copied().filter(|(_, t)| clean.contains(*t)).collect();
        let dls = DlsOptions::default();
        for (label, set) in [("clean-reachable", &clean_targets), ("all", &targets)] {
            let time = |solid: bool| {
                let mut best = vec![f64::INFINITY; set.len()];
                for _ in 0..PASSES {
                    for (slot, (_, target)) in best.iter_mut().zip(set.iter()) {
                        let t = per_run(|| {
                            if solid {
                                drop(black_box(solve_dls_solid(&clean, &REPORT_START, black_box(*target), &dls)));
                            } else {
                                drop(black_box(chain.solve_dls(&REPORT_START, black_box(*target), &dls)));
                            }
                        });
                        *slot = slot.min(t);
                    }
                }
                median_p99(&mut best)
            };
            let (plain, _) = time(false);
            let (solid, solid_p99) = time(true);
            println!(
                "| {name} | {label} ({}) | {} | {} | {:.2} | {} | {trace_ms:.2} |",
                set.len(),
                us(plain),
                us(solid),
                solid / plain,
                us(solid_p99)
            );
        }
    }
    println!();
}

/// FK, Jacobian and the exact workspace per finger and model.
fn kinematics_table() {
    println!("## forward kinematics, Jacobian and the exact workspace");
    println!();
    println!("| chain | FK ns | Jacobian ns | workspace ms |");
    println!("|---|---|---|---|");
    for (name, chain) in workload_chains() {
        let poses: Vec<Variables> = reachable_targets(&chain, 256, SEED).into_iter().map(|(u, _)| u).collect();
        let sweep = |f: &dyn Fn(&Variables)| {
            let mut times: Vec<f64> = (0..50)
                .map(|_| {
                    let t = Instant::now();
                    for u in &poses {
                        f(black_box(u));
                    }
                    t.elapsed().as_nanos() as f64 / poses.len() as f64
                })
                .collect();
            median_p99(&mut times).0
        };
        let fk = sweep(&|u| {
            black_box(chain.tip(&chain.joint_angles(u)));
        });
        let jac = sweep(&|u| {
            black_box(chain.jacobian(u));
        });
        let mut ws: Vec<f64> = (0..5)
            .map(|_| {
                let t = Instant::now();
                black_box(Workspace::of(black_box(&chain)));
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        let (ws, _) = median_p99(&mut ws);
        println!("| {name} | {fk:.1} | {jac:.1} | {ws:.2} |");
    }
    println!();
}

/// Writes the free index finger's workload to `path` (`[[x, y], …]` in mm, the format of
/// `finger ik --targets-file`) and its chain to `path` + ".chain.json" (lengths, limits and the
/// start, for the other libraries), then times the robust solver on exactly those targets.
fn compare_targets(path: &str) {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("the catalogue index finger is valid");
    let targets = reachable_targets(&chain, TARGETS, SEED);
    let list: Vec<String> = targets.iter().map(|(_, p)| format!("[{:?}, {:?}]", p.x, p.y)).collect();
    std::fs::write(path, format!("[{}]\n", list.join(", "))).expect("the targets file is writable");
    let limits: Vec<String> = chain.limits().iter().map(|l| format!("[{:?}, {:?}]", l.min, l.max)).collect();
    let chain_json = format!(
        "{{\"lengths\": {:?}, \"limits\": [{}], \"start\": [{:?}, {:?}, {:?}], \"tolerance_mm\": 0.01}}\n",
        chain.lengths(),
        limits.join(", "),
        REPORT_START.x,
        REPORT_START.y,
        REPORT_START.z
    );
    std::fs::write(format!("{path}.chain.json"), chain_json).expect("the chain file is writable");
    let row = measure(&chain, WorkloadSolver::Robust, &targets);
    println!(
        "finger-ik robust (index free, {TARGETS} targets in {path}): success {:.1} %, median {} µs, p99 {} µs",
        100.0 * row.successes as f64 / TARGETS as f64,
        us(row.median_ns),
        us(row.p99_ns)
    );
    println!("COMPARE_MEDIAN_US {}", row.median_ns / 1000.0);
    println!("COMPARE_SUCCESS {}", row.successes);
}

/// Runs one solver over the index finger's workload, untimed: a fixed load for
/// `valgrind --tool=callgrind` (instruction counts are repeatable on a noisy machine).
fn profile(solver: &str, model: &str) {
    let model = if model == "free" { Model::Free } else { Model::REPORT_COUPLED };
    let chain = Chain::finger(Finger::Index, model).expect("the catalogue index finger is valid");
    let Some(solver) = WorkloadSolver::ALL.into_iter().find(|s| s.name() == solver) else {
        eprintln!("--profile report|robust|closed [free|coupled]");
        return;
    };
    for (u, target) in reachable_targets(&chain, TARGETS, SEED) {
        solve_only(&chain, solver, &u, target);
    }
}

fn criterion_benches(c: &mut Criterion) {
    let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("the catalogue index finger is valid");
    let free = Chain::finger(Finger::Index, Model::Free).expect("the catalogue index finger is valid");
    let u = Variables::new(-0.3, -1.0, -0.6);
    c.bench_function("fk index coupled", |b| b.iter(|| index.tip(&index.joint_angles(black_box(&u)))));
    c.bench_function("jacobian index coupled", |b| b.iter(|| index.jacobian(black_box(&u))));
    for (name, chain) in [("coupled", &index), ("free", &free)] {
        let targets = reachable_targets(chain, TARGETS, SEED);
        for solver in WorkloadSolver::ALL {
            let mut i = 0;
            c.bench_function(&format!("{} index {name} (cycling 1000 targets)", solver.name()), |b| {
                b.iter(|| {
                    let (u, t) = &targets[i % targets.len()];
                    i += 1;
                    solve_only(chain, solver, black_box(u), black_box(*t))
                })
            });
        }
    }
    let options = ReportOptions::default();
    c.bench_function("report run 1", |b| {
        b.iter(|| index.solve_report(&REPORT_START, black_box(Point2::new(12.0, -18.0)), &options).ok())
    });
    let dls = DlsOptions::default();
    c.bench_function("robust run 1", |b| {
        b.iter(|| index.solve_dls(&REPORT_START, black_box(Point2::new(12.0, -18.0)), &dls).ok())
    });
    c.bench_function("workspace index coupled", |b| b.iter(|| Workspace::of(black_box(&index))));
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(i) = args.iter().position(|a| a == "--targets") {
        match args.get(i + 1) {
            Some(path) => compare_targets(path),
            None => eprintln!("--targets needs a file name"),
        }
        return;
    }
    if let Some(i) = args.iter().position(|a| a == "--profile") {
        profile(args.get(i + 1).map_or("robust", String::as_str), args.get(i + 2).map_or("coupled", String::as_str));
        return;
    }
    // `cargo bench` passes --bench; `cargo test --benches` does not: then just check it runs.
    if !args.iter().any(|a| a == "--bench") {
        println!("solvers bench: not benchmarking (run `cargo bench --bench solvers`)");
        return;
    }
    if args.iter().any(|a| a == "--solid-only") {
        solid_wall_table();
        return;
    }
    let json = solver_table();
    if let Some(path) = args.iter().position(|a| a == "--json").and_then(|i| args.get(i + 1)) {
        std::fs::write(path, json).expect("the JSON file is writable");
    }
    report_runs_table();
    kinematics_table();
    solid_wall_table();
    if args.iter().any(|a| a == "--table-only") {
        return;
    }
    let filter = args.iter().position(|a| a == "--filter").and_then(|i| args.get(i + 1));
    let mut c = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    if let Some(f) = filter {
        c = c.with_filter(f.clone());
    }
    criterion_benches(&mut c);
    c.final_summary();
}
