//! Inverse kinematics: the report's iterative Newton step with the Jacobian's pseudo-inverse.
//!
//! Not converging is an outcome ([`Status`]), never an error; `Err` only means the input
//! could not be computed with (a NaN target, a zero tolerance, the wrong number of angles).

use std::collections::VecDeque;

use nalgebra::{Matrix2x3, Matrix3x2, Point2, SVD, Vector2};

use super::chain::{Chain, JointAngles, Variables};
use super::diagnosis::Diagnosis;
use super::error::{InputError, OptionsError, validate_target};

/// The report's convergence tolerance: 0.01 mm.
pub const REPORT_TOLERANCE: f64 = 0.01;
/// The report's iteration cap: 10 000.
pub const REPORT_MAX_ITERATIONS: u64 = 10_000;
/// The report's initial guess for its IK runs: θM = −π/6, θP = 0 (θD = 0).
pub const REPORT_START: Variables = Variables::new(-std::f64::consts::PI / 6.0, 0.0, 0.0);
/// The report's wall: the object O = {y ≤ −18 mm}, whose edge is the line y = −18.
pub const REPORT_WALL_Y: f64 = -18.0;

/// Options of the report's solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReportOptions {
    /// Stop as converged when the tip is closer than this to the target (mm). Smaller is
    /// more precise and needs more iterations. Default 0.01 mm, as in the report.
    pub tolerance: f64,
    /// Stop as "iteration limit" at this many passes. Default 10 000, as in the report.
    pub max_iterations: u64,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self { tolerance: REPORT_TOLERANCE, max_iterations: REPORT_MAX_ITERATIONS }
    }
}

impl ReportOptions {
    /// Checks the options: a finite positive tolerance and at least one iteration.
    pub fn validate(&self) -> Result<(), OptionsError> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(OptionsError::Tolerance { value: self.tolerance });
        }
        if self.max_iterations == 0 {
            return Err(OptionsError::MaxIterations { value: 0 });
        }
        Ok(())
    }
}

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The tip came within the tolerance of the target.
    Converged,
    /// The iteration cap was reached first (the report's "solution not found").
    IterationLimit,
    /// The robust solver's verdict (never the report's): every start settled with the tip
    /// farther than the tolerance, so the target is out of reach and the tip is the nearest
    /// reachable point found.
    OutOfReach,
    /// The report's solver stopped before its cap (a huge cap never hangs): for
    /// [`STAGNATION_PASSES`] passes the tip came no nearer to the target than it had been
    /// (by more than [`STAGNATION_GAIN`] of its best distance),
    /// and the loop had not settled into a fixed point or a short cycle either.
    Stagnated,
}

impl Status {
    /// The machine-readable name used in JSON: "converged", "iteration_limit", "out_of_reach".
    pub fn name(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::IterationLimit => "iteration_limit",
            Self::OutOfReach => "out_of_reach",
            Self::Stagnated => "stagnated",
        }
    }
}

/// One pass of the loop: the (clamped) pose, where its tip is, and how far from the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iterate {
    /// The model's variables at this pass, after clamping to the limits.
    pub variables: Variables,
    /// The joint angles (θD derived in the coupled model).
    pub q: JointAngles,
    /// The fingertip (mm).
    pub tip: Point2<f64>,
    /// target − tip (mm).
    pub error: Vector2<f64>,
}

/// The outcome of a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Why it stopped.
    pub status: Status,
    /// As the report counts: the pass at which it converged (= steps taken), or the cap.
    pub iterations: u64,
    /// The final variables.
    pub variables: Variables,
    /// The final joint angles.
    pub q: JointAngles,
    /// The final tip (mm).
    pub tip: Point2<f64>,
    /// The final distance to the target (mm).
    pub residual: f64,
    /// Every pass, from the start pose on. When a pass reproduces the previous one exactly
    /// (a fixed point: every moving joint held at its limit), the loop cannot change any
    /// more; the trace then ends there and [`repeats_from`](Self::repeats_from) says which
    /// entry every later pass repeats, up to [`iterations`](Self::iterations). Likewise when
    /// a pass reproduces one a few passes back (a cycle): the trace ends after one turn of
    /// the cycle, and the final pose is the cycle's pose at the cap.
    pub trace: Vec<Iterate>,
    /// The trace entry from which all remaining passes repeat the rest of the trace exactly
    /// (cyclically), if the loop reached a fixed point (the last entry) or a cycle.
    pub repeats_from: Option<usize>,
    /// Why the tip did not reach the target; `None` when converged.
    pub diagnosis: Option<Diagnosis>,
    /// Passes left out of the trace to bound its memory: a run longer than
    /// [`TRACE_HEAD`] + [`TRACE_TAIL`] passes keeps its first [`TRACE_HEAD`] and its last
    /// [`TRACE_TAIL`] iterates. `None` when every pass is in the trace.
    pub trace_gap: Option<TraceGap>,
}

/// A report run that for this many passes comes no nearer to its target than its best so far
/// (by [`STAGNATION_GAIN`] of that distance) stops as [`Status::Stagnated`] (100 × the report's cap, so the report's runs never do).
pub const STAGNATION_PASSES: u64 = 1_000_000;

/// How much nearer than its best distance so far a report run must get for the pass to count
/// as progress in the stagnation rule: this fraction of that distance, and at least this
/// fraction of the tolerance. 1 %: a run stagnates when 10⁶ passes do not take 1 % off its best.
pub const STAGNATION_GAIN: f64 = 0.01;

/// The longest cycle of passes a report run detects (and then stops, as at a fixed point).
const MAX_CYCLE: u64 = TRACE_TAIL as u64;

/// The first this many iterates of a run are always kept in its trace (the report's cap).
pub const TRACE_HEAD: usize = 10_000;
/// The last this many iterates of a run are kept in its trace after a gap.
pub const TRACE_TAIL: usize = 1_000;

/// Where a long run's trace leaves passes out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TraceGap {
    /// The passes after trace entry `after` (= [`TRACE_HEAD`] − 1) and before the next entry
    /// were computed but not recorded.
    pub after: usize,
    /// How many passes were left out.
    pub passes: u64,
}

/// The Moore–Penrose pseudo-inverse J⁺ by nalgebra's SVD, with NumPy's default cut-off
/// (singular values at most 1e-15 × the largest are dropped), as the report's `np.linalg.pinv`.
pub fn pseudo_inverse(jacobian: &Matrix2x3<f64>) -> Matrix3x2<f64> {
    // nalgebra's SVD panics on NaN singular values: a Jacobian that overflowed (a coupling
    // ratio near f64::MAX) has no pseudo-inverse here, and the step is zero.
    if !jacobian.iter().all(|v| v.is_finite()) {
        return Matrix3x2::zeros();
    }
    let svd = SVD::new(*jacobian, true, true);
    let cutoff = 1e-15 * svd.singular_values.max();
    svd.pseudo_inverse(cutoff).unwrap_or_else(|_| Matrix3x2::zeros())
}

impl Chain {
    /// One pass of the report's loop at `u` (already clamped): tip and error.
    fn iterate(&self, u: Variables, target: Point2<f64>) -> Iterate {
        let q = self.joint_angles(&u);
        let tip = self.tip(&q);
        Iterate { variables: u, q, tip, error: target - tip }
    }

    /// The report's solver, exactly as its appendix code runs. Each pass:
    /// clamp the variables to their limits; compute the error target − FK(u); stop as
    /// [`Status::IterationLimit`] when the pass index reaches `max_iterations − 1`; stop as
    /// [`Status::Converged`] when |error| < tolerance; otherwise step u += J⁺(u)·error.
    ///
    /// Run (1) of the report, coupled index finger, from (−π/6, 0) to (12, −18):
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, ReportOptions, Status, Variables};
    /// use nalgebra::Point2;
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let start = Variables::new(-std::f64::consts::PI / 6.0, 0.0, 0.0);
    /// let run = index.solve_report(&start, Point2::new(12.0, -18.0), &ReportOptions::default()).unwrap();
    /// assert_eq!((run.status, run.iterations), (Status::Converged, 5));
    /// assert!((run.variables.x + 0.1439013).abs() < 1e-6 && (run.variables.y + 2.03578803).abs() < 1e-6);
    /// ```
    #[doc(alias = "ikine")]
    pub fn solve_report(
        &self,
        start: &Variables,
        target: Point2<f64>,
        options: &ReportOptions,
    ) -> Result<Solution, InputError> {
        let mut run = ReportRun::new(self, start, target, options)?;
        loop {
            if let Some(solution) = run.advance(u64::MAX) {
                return Ok(solution);
            }
        }
    }

    fn finish(
        &self,
        status: Status,
        iterations: u64,
        last: Iterate,
        (trace, trace_gap): (Vec<Iterate>, Option<TraceGap>),
        repeats_from: Option<usize>,
        target: Point2<f64>,
    ) -> Solution {
        let diagnosis = (status != Status::Converged).then(|| {
            let last_step = match (repeats_from, trace.len().checked_sub(2).and_then(|i| trace.get(i))) {
                (None, Some(before)) => (last.variables - before.variables).norm(),
                _ => 0.0,
            };
            // A cap that came while the loop still moved is judged by the trace it left; a
            // fixed point, a cycle and a stagnated run by their final pose.
            let capped = (status == Status::IterationLimit && repeats_from.is_none())
                .then(|| {
                    let distances: Vec<f64> = trace.iter().map(|it| it.error.x.hypot(it.error.y)).collect();
                    self.diagnose_capped(&last.variables, &distances, target, last_step)
                })
                .flatten();
            capped.unwrap_or_else(|| self.diagnose_report(&last.variables, target, last_step))
        });
        Solution {
            status,
            iterations,
            variables: last.variables,
            q: last.q,
            tip: last.tip,
            // hypot: |error| of a target 1e300 mm away overflows when squared.
            residual: last.error.x.hypot(last.error.y),
            trace,
            repeats_from,
            diagnosis,
            trace_gap,
        }
    }
}

/// The report's solver as a resumable run: [`Chain::solve_report`] is
/// `ReportRun::new` followed by [`advance`](Self::advance) until it returns the solution, so a
/// page can spread a run of 10⁹ passes over many animation frames and stop it in between.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportRun {
    chain: Chain,
    target: Point2<f64>,
    options: ReportOptions,
    /// The variables of the next pass, before clamping.
    u: Variables,
    /// The index of the next pass (0 = the start pose).
    iteration: u64,
    head: Vec<Iterate>,
    tail: VecDeque<Iterate>,
    omitted: u64,
    /// Brent's cycle detection: the variables of a saved pass and its index.
    checkpoint: Option<(Variables, u64)>,
    /// The pass after which the checkpoint moves on (it doubles each time).
    checkpoint_span: u64,
    /// The smallest distance to the target so far (mm) and the pass that reached it.
    best: (f64, u64),
}

impl ReportRun {
    /// Checks the input as [`Chain::solve_report`] does and prepares the run at pass 0.
    pub fn new(
        chain: &Chain,
        start: &Variables,
        target: Point2<f64>,
        options: &ReportOptions,
    ) -> Result<Self, InputError> {
        options.validate()?;
        validate_target(target)?;
        chain.variables_from(&start.as_slice()[..chain.dof()], "start pose")?;
        Ok(Self {
            chain: chain.clone(),
            target,
            options: *options,
            u: *start,
            iteration: 0,
            head: Vec::new(),
            tail: VecDeque::new(),
            omitted: 0,
            checkpoint: None,
            checkpoint_span: 1,
            best: (f64::MAX, 0),
        })
    }

    /// How many passes have been computed so far.
    pub fn passes(&self) -> u64 {
        self.iteration
    }

    /// The options of this run (its iteration cap and tolerance).
    pub fn options(&self) -> &ReportOptions {
        &self.options
    }

    /// The target of this run (mm).
    pub fn target(&self) -> Point2<f64> {
        self.target
    }

    /// The most recent iterate, if a pass has been computed.
    pub fn last(&self) -> Option<&Iterate> {
        self.tail.back().or_else(|| self.head.last())
    }

    fn record(&mut self, now: Iterate) {
        if self.head.len() < TRACE_HEAD {
            self.head.push(now);
        } else {
            if self.tail.len() == TRACE_TAIL {
                self.tail.pop_front();
                self.omitted += 1;
            }
            self.tail.push_back(now);
        }
    }

    fn take_trace(&mut self) -> (Vec<Iterate>, Option<TraceGap>) {
        let gap =
            (self.omitted > 0).then(|| TraceGap { after: self.head.len().saturating_sub(1), passes: self.omitted });
        let mut trace = std::mem::take(&mut self.head);
        trace.extend(self.tail.drain(..));
        (trace, gap)
    }

    fn end(&mut self, status: Status, iterations: u64, last: Iterate, repeats: bool) -> Solution {
        let trace = self.take_trace();
        let repeats_from = repeats.then(|| trace.0.len() - 1);
        self.chain.finish(status, iterations, last, trace, repeats_from, self.target)
    }

    /// The recorded iterate of pass `pass`, if it is still in the trace.
    fn recorded(&self, pass: u64) -> Option<&Iterate> {
        let head = self.head.len() as u64;
        if pass < head {
            return self.head.get(usize::try_from(pass).ok()?);
        }
        let first_tail = self.iteration.checked_sub(self.tail.len() as u64)?;
        self.tail.get(usize::try_from(pass.checked_sub(first_tail)?).ok()?)
    }

    /// Ends a run whose pass `self.iteration` reproduces pass `from` exactly: every later pass
    /// repeats passes `from … self.iteration − 1` in turn, so the pose at the cap is known.
    fn end_in_cycle(&mut self, from: u64) -> Option<Solution> {
        let period = self.iteration - from;
        let cap = self.options.max_iterations;
        let at_cap = *self.recorded(from + (cap - 1 - from) % period)?;
        let first_tail = self.iteration - self.tail.len() as u64;
        let index = if from < self.head.len() as u64 { from } else { self.head.len() as u64 + (from - first_tail) };
        let trace = self.take_trace();
        self.iteration = cap;
        let repeats_from = usize::try_from(index).ok();
        Some(self.chain.finish(Status::IterationLimit, cap, at_cap, trace, repeats_from, self.target))
    }

    /// Computes up to `passes` more passes; returns the solution when the run ends within
    /// them, `None` when it needs more. Once it has returned a solution, the run is spent:
    /// later calls return `None`.
    pub fn advance(&mut self, passes: u64) -> Option<Solution> {
        for _ in 0..passes {
            if self.iteration >= self.options.max_iterations {
                return None;
            }
            let u = self.chain.clamp(&self.u);
            if let Some(previous) = self.last()
                && previous.variables == u
            {
                // This pass is the previous one again, so every later pass is too:
                // the loop can only end at the iteration cap, with this very pose.
                let last = *previous;
                let cap = self.options.max_iterations;
                self.iteration = cap;
                return Some(self.end(Status::IterationLimit, cap, last, true));
            }
            if let Some((saved, from)) = self.checkpoint
                && saved == u
                && self.iteration - from <= MAX_CYCLE
                && let Some(solution) = self.end_in_cycle(from)
            {
                // A cycle: this pass repeats the checkpoint's, so the run goes round for ever.
                return Some(solution);
            }
            let now = self.chain.iterate(u, self.target);
            self.record(now);
            if self.iteration + 1 >= self.options.max_iterations {
                let cap = self.options.max_iterations;
                self.iteration = cap;
                return Some(self.end(Status::IterationLimit, cap, now, false));
            }
            if now.error.norm() < self.options.tolerance {
                let done = self.iteration;
                self.iteration = self.options.max_iterations;
                return Some(self.end(Status::Converged, done, now, false));
            }
            let distance = now.error.x.hypot(now.error.y);
            // Only a real gain counts as getting nearer: STAGNATION_GAIN of the best distance so
            // far (or of the tolerance, if more). A chaotic orbit keeps beating its best by crumbs.
            let gain = (STAGNATION_GAIN * self.best.0).max(STAGNATION_GAIN * self.options.tolerance);
            if distance < self.best.0 - gain {
                self.best = (distance, self.iteration);
            } else if self.iteration - self.best.1 >= STAGNATION_PASSES {
                let done = self.iteration + 1;
                self.iteration = self.options.max_iterations;
                return Some(self.end(Status::Stagnated, done, now, false));
            }
            if self.checkpoint.is_none_or(|(_, from)| self.iteration - from >= self.checkpoint_span) {
                self.checkpoint = Some((u, self.iteration));
                self.checkpoint_span = self.checkpoint_span.saturating_mul(2);
            }
            self.u = u + pseudo_inverse(&self.chain.jacobian(&u)) * now.error;
            self.iteration += 1;
        }
        None
    }

    /// The run so far as a solution, for a run stopped before its end (e.g. cancelled):
    /// status [`Status::IterationLimit`] with `iterations` = the passes computed, the last
    /// iterate as the pose, and its diagnosis. `None` before the first pass.
    pub fn snapshot(&self) -> Option<Solution> {
        let last = *self.last()?;
        let mut copy = self.clone();
        let trace = copy.take_trace();
        Some(self.chain.finish(Status::IterationLimit, self.iteration, last, trace, None, self.target))
    }
}
