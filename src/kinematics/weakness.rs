//! The report's weakness, measured: how often its solver, from its own start (−π/6, 0),
//! fails on targets that are perfectly reachable.
//!
//! The start has θP = 0: the finger is straight, a singular pose, and θP = 0 is also the
//! upper PIP limit. Whenever the first Newton step asks θP to extend, the clamp puts it back
//! to 0, the Jacobian there only lets θM swing the straight finger, and the run is stuck on
//! the circle of radius 78 mm: "stuck: singular pose held at a joint limit".

use nalgebra::Point2;

use super::chain::{Chain, Finger, Model, Variables};
use super::diagnosis::Diagnosis;
use super::dls::DlsOptions;
use super::error::InputError;
use super::rng::SplitMix64;
use super::solver::{REPORT_START, REPORT_TOLERANCE, ReportOptions, Status};

/// A reachable target: the tip of uniformly random variables inside the limits.
/// Returns the variables drawn and the tip they give.
pub fn random_reachable_target(chain: &Chain, rng: &mut SplitMix64) -> (Variables, Point2<f64>) {
    let mut u = Variables::zeros();
    for (i, l) in chain.variable_limits().iter().enumerate() {
        u[i] = rng.uniform(l.min, l.max);
    }
    (u, chain.tip(&chain.joint_angles(&u)))
}

/// The chains of the seeded workload: every finger of the catalogue with each model it has
/// (the thumb has the free model only), named like "index coupled".
pub fn workload_chains() -> Vec<(String, Chain)> {
    let mut out = Vec::new();
    for finger in Finger::ALL {
        for model in [Model::Free, Model::REPORT_COUPLED] {
            if let Ok(chain) = Chain::finger(finger, model) {
                out.push((format!("{} {}", finger.name(), model.name()), chain));
            }
        }
    }
    out
}

/// The seeded workload shared by the tests, the benchmarks and the CLI: `n` reachable
/// targets, each the tip of uniformly random variables inside the limits (drawn in turn by
/// [`random_reachable_target`] from one [`SplitMix64`] seeded with `seed`), with the
/// variables that give it. The same `seed` gives the same targets natively and in wasm.
pub fn reachable_targets(chain: &Chain, n: usize, seed: u64) -> Vec<(Variables, Point2<f64>)> {
    let mut rng = SplitMix64::new(seed);
    (0..n).map(|_| random_reachable_target(chain, &mut rng)).collect()
}

/// The solvers of the benchmark workload (see [`solve_checked`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WorkloadSolver {
    /// The report's Newton/pseudo-inverse solver with clamp, from the report's start.
    Report,
    /// The robust damped least-squares solver, from the report's start.
    Robust,
    /// The closed form (the free 3-joint finger with the drawn pose's tip angle).
    Closed,
}

impl WorkloadSolver {
    /// All three, in the order of the benchmark table.
    pub const ALL: [WorkloadSolver; 3] = [Self::Report, Self::Robust, Self::Closed];

    /// The name in tables and JSON: "report", "robust", "closed".
    pub fn name(self) -> &'static str {
        match self {
            Self::Report => "report",
            Self::Robust => "robust",
            Self::Closed => "closed",
        }
    }
}

/// Solves one workload target (`u` the drawn variables, `target` their tip) and checks the
/// answer independently of the solver's own status: a success is a pose whose joints are
/// inside their limits and whose tip, by forward kinematics, is within 0.01 mm of the target.
/// Returns the success and the iterations the solver took (the closed form: 0).
///
/// The iterative solvers start from the report's start (−π/6, 0); the closed form of the free
/// 3-joint finger is given the tip angle φ = θM + θP + θD of the drawn pose.
pub fn solve_checked(
    chain: &Chain,
    solver: WorkloadSolver,
    u: &Variables,
    target: Point2<f64>,
) -> Result<(bool, u64), InputError> {
    let hit = |q: &super::chain::JointAngles| {
        chain.within_limits(q, 0.0) && (chain.tip(q) - target).norm() < REPORT_TOLERANCE
    };
    match solver {
        WorkloadSolver::Report => {
            let run = chain.solve_report(&REPORT_START, target, &ReportOptions::default())?;
            Ok((run.status == Status::Converged && hit(&run.q), run.iterations))
        }
        WorkloadSolver::Robust => {
            let run = chain.solve_dls(&REPORT_START, target, &DlsOptions::default())?;
            Ok((run.status == Status::Converged && hit(&run.q), run.iterations))
        }
        WorkloadSolver::Closed => {
            let tip_angle = (chain.dof() == 3).then(|| u.x + u.y + u.z);
            let form = chain.solve_closed(target, tip_angle)?;
            Ok((form.solutions.iter().any(|s| hit(&s.q)), 0))
        }
    }
}

/// How the report's solver fared on a batch of reachable targets, counted by outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WeaknessTally {
    /// Targets tried.
    pub targets: usize,
    /// Runs that converged within the report's tolerance.
    pub converged: usize,
    /// Failures stuck at a singular pose held by a joint limit (θP = 0, the straight finger).
    pub stuck_singular: usize,
    /// Failures with joints held at limits, not singular.
    pub held_at_limit: usize,
    /// Failures still moving (or still closing in) at the iteration cap.
    pub not_settled: usize,
    /// Any other diagnosis (none is expected: the targets are reachable).
    pub other: usize,
}

impl WeaknessTally {
    /// Runs that did not converge.
    pub fn failed(&self) -> usize {
        self.targets - self.converged
    }

    /// The share of failed runs, 0…1.
    pub fn failed_share(&self) -> f64 {
        if self.targets == 0 { 0.0 } else { self.failed() as f64 / self.targets as f64 }
    }

    /// The share of runs stuck at the singular pose, 0…1.
    pub fn stuck_share(&self) -> f64 {
        if self.targets == 0 { 0.0 } else { self.stuck_singular as f64 / self.targets as f64 }
    }
}

/// Draws `n` reachable targets (the tips of uniformly random variables inside the limits,
/// seeded [`SplitMix64`]), runs the report's solver on each from the report's start
/// (−π/6, 0) with its default options, and counts the outcomes by diagnosis.
///
/// Not converging is counted, never an error; `Err` only for invalid input.
pub fn report_weakness(chain: &Chain, n: usize, seed: u64) -> Result<WeaknessTally, InputError> {
    let mut rng = SplitMix64::new(seed);
    let mut tally = WeaknessTally { targets: n, ..WeaknessTally::default() };
    let options = ReportOptions::default();
    for _ in 0..n {
        let (_, target) = random_reachable_target(chain, &mut rng);
        let run = chain.solve_report(&REPORT_START, target, &options)?;
        match (run.status, &run.diagnosis) {
            (Status::Converged, _) => tally.converged += 1,
            (_, Some(Diagnosis::StuckSingular { .. })) => tally.stuck_singular += 1,
            (_, Some(Diagnosis::HeldAtLimit { .. })) => tally.held_at_limit += 1,
            (
                _,
                Some(Diagnosis::NotSettled { .. } | Diagnosis::CappedClosingIn { .. } | Diagnosis::CappedBeforeStep),
            ) => tally.not_settled += 1,
            _ => tally.other += 1,
        }
    }
    Ok(tally)
}
