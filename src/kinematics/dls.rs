//! A robust inverse-kinematics solver: damped least squares (Levenberg–Marquardt) with the
//! joint limits inside the step, adaptive damping and deterministic restarts.
//!
//! Each step minimises |target − tip(u + δ)|² to first order plus a damping term λ|δ|²:
//! (JᵀJ + λI)·δ = Jᵀe, solved as δ = Jᵀ(JJᵀ + λI)⁻¹e (a 2×2 system). The damping keeps the
//! step short where the Jacobian loses rank (the straight finger), which is exactly where the
//! report's plain Newton step fails.
//!
//! Joint limits: a variable that sits on a limit while the step would push it further out is
//! fixed there (it joins the *active set*) and the step is solved again for the free ones; a
//! free variable that would overshoot is put on its limit (projection). So a joint at a limit
//! stays free to move back inside, unlike the report's clamp, which re-applies every pass.
//!
//! Damping follows Nielsen (1999): the gain ratio ρ = actual / predicted decrease of the
//! squared error decides; a good step (ρ > 0) is taken and λ shrinks by max(1/3, 1 − (2ρ − 1)³),
//! a bad one is refused and λ grows by a factor that doubles each refusal.
//!
//! A start on a singular pose (the report's straight start) is first moved 20 % of the way
//! towards the centre of the limit box: there the distance has a saddle, and the gradient can
//! vanish although the target is far. Its first steps are damped more (τ ≥ 2e-2), since
//! close to the singularity the Gauss–Newton step is far too long.
//!
//! A run that stops improving (tiny step, λ overflow, or its per-start cap) ends; the solver
//! then restarts from the next pose of a fixed list (the centre of the limit box, its corners
//! pulled 10 % inside, then poses drawn by a seeded [`SplitMix64`]), so the same input always
//! gives the same answer. If no start reaches the target within the tolerance, the best end
//! pose is the nearest reachable point found, and a [`Diagnosis`] says why the target is out
//! of reach.
//!
//! The nearest pose of an unreachable target is finally polished by projected Newton steps
//! on the full Hessian (the curvature term that Gauss–Newton drops).
//!
//! The inner loop works on fixed-size nalgebra types, with its small products written out,
//! and allocates nothing (the trace is recorded only when asked).

use nalgebra::{Cholesky, Matrix2x3, Matrix3, Point2, Vector2, Vector3};

use super::chain::{Chain, Model, Variables};
use super::diagnosis::{Diagnosis, SINGULAR_RATIO, singular_ratio};
use super::error::{InputError, OptionsError, validate_target};
use super::rng::SplitMix64;
use super::solver::{Iterate, Solution, Status};

/// Options of [`Chain::solve_dls`]. Every field has a default (see [`Default`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DlsOptions {
    /// Converged when the tip is closer than this to the target (mm). Default 0.01 mm, as the
    /// report. Smaller asks for more precision and costs about one more step per factor 100.
    pub tolerance: f64,
    /// Total step budget over all starts. Default 10 000. When it runs out first the status is
    /// [`Status::IterationLimit`]; a huge value never hangs, since every start also ends on
    /// stagnation or at [`max_iterations_per_start`](Self::max_iterations_per_start).
    pub max_iterations: u64,
    /// Steps one start may take before the solver restarts from the next. Default 100; fewer
    /// restarts sooner (faster on unreachable targets, less precise nearest points on folds).
    pub max_iterations_per_start: u64,
    /// How many starts follow the given one when it stagnates, in this order: the centre of
    /// the limit box, its 2ⁿ corners (n = dof, each 10 % of the way in), then seeded random
    /// poses. Default 16. More make the nearest point of an unreachable target more surely
    /// the global one, and cost time only on targets that the first starts cannot reach.
    pub restarts: u32,
    /// Seed of the restart poses after the first (the centre of the limit box). Default 1.
    pub seed: u64,
    /// τ of the initial damping λ₀ = τ·max diag(JᵀJ). Default 1e-3 (nearly a Gauss–Newton
    /// step); larger starts with shorter, gradient-like steps. A start nudged off a singular
    /// pose (see the [module](self) notes) uses at least 2e-2, since there the Gauss–Newton
    /// step is far too long.
    pub initial_damping: f64,
    /// A start stagnates when its step in joint space is shorter than this (rad). Default
    /// 1e-12; larger stops earlier with a less precise nearest point.
    pub min_step: f64,
    /// Record every accepted iterate of every start in [`Solution::trace`]. Default false,
    /// which keeps the solve free of allocation.
    pub record_trace: bool,
}

impl Default for DlsOptions {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            max_iterations: 10_000,
            max_iterations_per_start: 100,
            restarts: 16,
            seed: 1,
            initial_damping: 1e-3,
            min_step: 1e-12,
            record_trace: false,
        }
    }
}

impl DlsOptions {
    /// Checks the options: finite positive tolerance and damping, non-zero caps, finite
    /// non-negative minimum step.
    pub fn validate(&self) -> Result<(), OptionsError> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(OptionsError::Tolerance { value: self.tolerance });
        }
        if self.max_iterations == 0 {
            return Err(OptionsError::MaxIterations { value: 0 });
        }
        if self.max_iterations_per_start == 0 {
            return Err(OptionsError::SolverOption {
                option: "max_iterations_per_start",
                value: 0.0,
                rule: "each start needs at least 1 step (default 100)",
            });
        }
        if self.restarts > MAX_RESTARTS {
            return Err(OptionsError::SolverOption {
                option: "restarts",
                value: f64::from(self.restarts),
                rule: "at most 1000 restarts, each a whole run of up to max_iterations_per_start steps (default 16)",
            });
        }
        if !(self.initial_damping.is_finite() && self.initial_damping > 0.0) {
            return Err(OptionsError::SolverOption {
                option: "initial_damping",
                value: self.initial_damping,
                rule: "the damping factor τ must be a finite number above 0 (default 1e-3)",
            });
        }
        if !(self.min_step.is_finite() && self.min_step >= 0.0) {
            return Err(OptionsError::SolverOption {
                option: "min_step",
                value: self.min_step,
                rule: "the stagnation step must be a finite angle of at least 0 rad (default 1e-12)",
            });
        }
        Ok(())
    }
}

/// The most restarts [`DlsOptions::restarts`] may ask for, so that a huge count cannot hang a solve.
pub const MAX_RESTARTS: u32 = 1_000;

/// A start whose Jacobian has σ_min/σ_max below this counts as singular and is nudged.
const SINGULAR_NUDGE_RATIO: f64 = 1e-3;
/// The fraction of the way towards the centre of the limit box a singular start is moved.
/// A fifth of the way bends the straight finger enough that the first steps are not spent
/// crawling out of the singularity (on the seeded workload from the report's straight start,
/// 0.05 took about 1.5 more steps per solve; 0.15 to 0.5 do about equally well).
const SINGULAR_NUDGE: f64 = 0.2;
/// The least τ of the initial damping of a start nudged off a singular pose. Near the
/// singularity the Jacobian's small singular value makes the Gauss–Newton step far too long,
/// and with τ = 1e-3 the first steps are refused and λ grown step by step; starting at 2e-2
/// saves those refusals (a start away from singularities keeps `initial_damping`, for which
/// the nearly Gauss–Newton 1e-3 converges fastest).
const SINGULAR_START_DAMPING: f64 = 2e-2;

/// How far in from a corner of the limit box the corner starts sit (fraction of the way to the centre).
const CORNER_INSET: f64 = 0.1;

/// Newton steps of the nearest-point polish.
const POLISH_STEPS: usize = 30;
/// Step of the gradient differences that give the polish's Hessian (rad).
const POLISH_DIFFERENCE: f64 = 1e-6;
/// Halvings of a polish step that does not lower the error before the polish ends.
const POLISH_HALVINGS: usize = 20;

/// λ beyond this (relative to the scale of JᵀJ) means no step helps any more: stagnation.
const LAMBDA_OVERFLOW: f64 = 1e16;
/// Accepted steps that lower the squared error by less than this fraction count as stalling.
const STALL_FRACTION: f64 = 1e-13;
/// This many stalling steps in a row end a start.
const STALL_STEPS: u32 = 8;

/// The best end pose over the starts so far.
#[derive(Clone, Copy)]
struct Best {
    u: Variables,
    tip: Point2<f64>,
    cost: f64,
    last_step: f64,
}

/// Jᵀ·v for a 2×3 Jacobian, written out (it is the hot loop's most frequent product).
#[inline(always)]
fn transpose_times(jac: &Matrix2x3<f64>, v: &Vector2<f64>) -> Vector3<f64> {
    Vector3::new(
        jac[(0, 0)] * v.x + jac[(1, 0)] * v.y,
        jac[(0, 1)] * v.x + jac[(1, 1)] * v.y,
        jac[(0, 2)] * v.x + jac[(1, 2)] * v.y,
    )
}

/// Solves (J·Jᵀ + λI)·y = e for the 2×2 symmetric positive definite system, written out
/// (Cramer's rule); `None` when it is numerically singular.
#[inline(always)]
fn solve_damped_2x2(jac: &Matrix2x3<f64>, lambda: f64, e: &Vector2<f64>) -> Option<Vector2<f64>> {
    let (r0, r1) = (jac.row(0), jac.row(1));
    let a = r0.dot(&r0) + lambda;
    let b = r0.dot(&r1);
    let c = r1.dot(&r1) + lambda;
    let det = a * c - b * b;
    if !(det > 0.0 && det.is_finite()) {
        return None;
    }
    Some(Vector2::new(c * e.x - b * e.y, a * e.y - b * e.x) / det)
}

impl Chain {
    /// The tip and the Jacobian at `u` in one pass (they share the sines and cosines).
    #[inline(always)]
    fn tip_and_jacobian(&self, u: &Variables) -> (Point2<f64>, Matrix2x3<f64>) {
        let q = self.joint_angles(u);
        let lengths = self.padded_lengths();
        // Each link's absolute angle φ, and its perpendicular scaled by its length: how the
        // tip moves as that link turns. (Written out for two or three links: a thumb has no
        // third link, and its padded length 0 gives zeros.)
        let phi0 = q.x;
        let phi1 = phi0 + q.y;
        let (s0, c0) = phi0.sin_cos();
        let (s1, c1) = phi1.sin_cos();
        let (mut x, mut y) = (lengths[0] * c0, lengths[0] * s0);
        x += lengths[1] * c1;
        y += lengths[1] * s1;
        let mut px = [-lengths[0] * s0, -lengths[1] * s1, 0.0];
        let mut py = [lengths[0] * c0, lengths[1] * c1, 0.0];
        if self.joint_count() == 3 {
            let (s2, c2) = (phi1 + q.z).sin_cos();
            x += lengths[2] * c2;
            y += lengths[2] * s2;
            px[2] = -lengths[2] * s2;
            py[2] = lengths[2] * c2;
        }
        // Turning joint j moves every link from j on: column j sums their perpendiculars.
        let (c2x, c2y) = (px[2], py[2]);
        let (c1x, c1y) = (px[1] + c2x, py[1] + c2y);
        let (c0x, c0y) = (px[0] + c1x, py[0] + c1y);
        let jac = match self.model() {
            Model::Free => Matrix2x3::new(c0x, c1x, c2x, c0y, c1y, c2y),
            Model::Coupled { ratio } => Matrix2x3::new(c0x, c1x + ratio * c2x, 0.0, c0y, c1y + ratio * c2y, 0.0),
        };
        (Point2::new(x, y), jac)
    }

    /// Whether the variables `u` put every link in line with the first (each joint after the
    /// first at exactly 0): the straight finger, where all Jacobian columns are parallel.
    #[inline(always)]
    fn is_straight(&self, u: &Variables) -> bool {
        let q = self.joint_angles(u);
        q.iter().take(self.joint_count()).skip(1).all(|&a| a == 0.0)
    }

    /// The centre of the variables' limit box (a start pose away from every limit).
    pub fn limit_centre(&self) -> Variables {
        let mut u = Variables::zeros();
        for (i, l) in self.variable_limits().iter().enumerate() {
            u[i] = 0.5 * (l.min + l.max);
        }
        u
    }

    /// A start `u` (inside the limits) as the robust solver takes it: a singular start (the
    /// straight finger) is a saddle of the distance where the gradient can vanish although the
    /// target is far, so it is moved [`SINGULAR_NUDGE`] of the way towards `centre`. Returns the
    /// pose, its tip and Jacobian, and whether it was moved. A start with every link in line
    /// (all joints but the first at 0) is singular without computing its Jacobian; any other
    /// start is judged by its Jacobian. (Once per start: not worth inlining.)
    #[inline(never)]
    fn nudge_off_singular(&self, u: Variables, centre: &Variables) -> (Variables, Point2<f64>, Matrix2x3<f64>, bool) {
        let straight = self.is_straight(&u);
        let (tip, jac) = if straight { (Point2::origin(), Matrix2x3::zeros()) } else { self.tip_and_jacobian(&u) };
        if straight || singular_ratio(&jac) < SINGULAR_NUDGE_RATIO {
            let moved = u + SINGULAR_NUDGE * (centre - u);
            let (tip, jac) = self.tip_and_jacobian(&moved);
            (moved, tip, jac, true)
        } else {
            (u, tip, jac, false)
        }
    }

    /// The pose the robust solver's first run really starts from when asked to start at
    /// `start`: clamped into the limits and, when singular (the report's straight start),
    /// moved a fifth of the way towards the centre of the limit box (see the [module](self)
    /// notes). It is the first pose of [`Chain::solve_dls`]'s trace, and what a page says the
    /// robust solver starts from.
    ///
    /// The report's start (−30°, 0°) on its coupled index finger becomes (−24°, −12°), θD = −8°:
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, Variables};
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let u = index.dls_start(&Variables::new(-30f64.to_radians(), 0.0, 0.0));
    /// let q = index.joint_angles(&u);
    /// assert!((q.x.to_degrees() + 24.0).abs() < 1e-9 && (q.y.to_degrees() + 12.0).abs() < 1e-9);
    /// assert!((q.z.to_degrees() + 8.0).abs() < 1e-9);
    /// ```
    pub fn dls_start(&self, start: &Variables) -> Variables {
        self.nudge_off_singular(self.clamp(start), &self.limit_centre()).0
    }

    /// Robust inverse kinematics by damped least squares with the limits inside the step,
    /// adaptive damping and deterministic restarts (see the [module](self) notes).
    ///
    /// Converged means |target − tip| < tolerance with every joint inside its limits. Otherwise
    /// the status is [`Status::OutOfReach`] (or [`Status::IterationLimit`] when the budget ran
    /// out), the tip is the nearest reachable point found and the diagnosis says why.
    ///
    /// From the report's start (−π/6, 0), where its own solver is stuck on the straight-finger
    /// singularity for this target, and to a target 95 mm away:
    /// ```
    /// use finger_ik_kinematics::{Chain, Diagnosis, DlsOptions, Finger, Model, Status, Variables};
    /// use nalgebra::Point2;
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let start = Variables::new(-std::f64::consts::PI / 6.0, 0.0, 0.0);
    /// let run = index.solve_dls(&start, Point2::new(12.0, -18.0), &DlsOptions::default()).unwrap();
    /// assert_eq!(run.status, Status::Converged);
    /// assert!(run.residual < 0.01 && index.within_limits(&run.q, 0.0));
    /// let far = index.solve_dls(&start, Point2::new(95.0, 0.0), &DlsOptions::default()).unwrap();
    /// assert_eq!(far.status, Status::OutOfReach);
    /// assert!((far.tip.x - 78.0).abs() < 1e-6 && far.tip.y.abs() < 1e-6);
    /// assert!(matches!(far.diagnosis, Some(Diagnosis::OutsideReach { .. })));
    /// ```
    pub fn solve_dls(
        &self,
        start: &Variables,
        target: Point2<f64>,
        options: &DlsOptions,
    ) -> Result<Solution, InputError> {
        options.validate()?;
        validate_target(target)?;
        let n = self.dof();
        let start = self.variables_from(start.as_slice().get(..n).unwrap_or(&[]), "start pose")?;
        let mut lo = Vector3::zeros();
        let mut hi = Vector3::zeros();
        for (i, l) in self.variable_limits().iter().enumerate() {
            lo[i] = l.min;
            hi[i] = l.max;
        }
        let tol2 = options.tolerance * options.tolerance;
        let mut rng = SplitMix64::new(options.seed);
        let mut trace = Vec::new();
        let mut total: u64 = 0;
        let mut best: Option<Best> = None;
        let mut budget_spent = false;
        let centre = self.limit_centre();
        let corners = 1u32 << n;
        'starts: for attempt in 0..=options.restarts {
            let mut u = match attempt {
                0 => self.clamp(&start),
                1 => centre,
                // The corners of the limit box, 10 % of the way in: far points of an
                // unreachable target's nearest-point search often lie on limits.
                k if k < 2 + corners => {
                    let mut u = Variables::zeros();
                    for i in 0..n {
                        let corner = if (k - 2) >> i & 1 == 0 { lo[i] } else { hi[i] };
                        u[i] = corner + CORNER_INSET * (centre[i] - corner);
                    }
                    u
                }
                _ => {
                    let mut u = Variables::zeros();
                    for i in 0..n {
                        u[i] = rng.uniform(lo[i], hi[i]);
                    }
                    u
                }
            };
            let (nudged, mut tip, mut jac, singular) = self.nudge_off_singular(u, &centre);
            u = nudged;
            let tau =
                if singular { options.initial_damping.max(SINGULAR_START_DAMPING) } else { options.initial_damping };
            let mut e = target - tip;
            let mut cost = e.norm_squared();
            if options.record_trace {
                trace.push(Iterate { variables: u, q: self.joint_angles(&u), tip, error: e });
            }
            let mut lambda = -1.0;
            let mut nu = 2.0;
            let mut stalls = 0;
            let mut last_step = 0.0;
            let mut steps: u64 = 0;
            loop {
                if cost < tol2 {
                    let q = self.joint_angles(&u);
                    return Ok(Solution {
                        status: Status::Converged,
                        iterations: total,
                        variables: u,
                        q,
                        tip,
                        residual: cost.sqrt(),
                        trace,
                        repeats_from: None,
                        diagnosis: None,
                        trace_gap: None,
                    });
                }
                if total >= options.max_iterations {
                    budget_spent = true;
                }
                if budget_spent || steps >= options.max_iterations_per_start {
                    break;
                }
                total += 1;
                steps += 1;
                let jte = transpose_times(&jac, &e);
                // The scale of JᵀJ: its largest diagonal entry, the longest column squared.
                // (The loops run over all three slots: a slot beyond the model's variables has
                // a zero Jacobian column and the zero-width limit [0, 0], so it never moves.)
                let mut scale = f64::MIN_POSITIVE;
                for i in 0..3 {
                    scale = scale.max(jac[(0, i)] * jac[(0, i)] + jac[(1, i)] * jac[(1, i)]);
                }
                if lambda < 0.0 {
                    lambda = tau * scale;
                }
                // The active set: variables on a limit that the descent direction Jᵀe pushes outward.
                let mut fixed = [false; 3];
                let mut any_fixed = false;
                for i in 0..3 {
                    fixed[i] = (u[i] <= lo[i] && jte[i] < 0.0) || (u[i] >= hi[i] && jte[i] > 0.0);
                    any_fixed |= fixed[i];
                }
                let mut delta = Vector3::zeros();
                let mut solved = false;
                for _ in 0..3 {
                    // The free variables' Jacobian J_f (fixed columns zeroed). The damped step
                    // (J_fᵀJ_f + λI)⁻¹J_fᵀe equals J_fᵀ(J_fJ_fᵀ + λI)⁻¹e, a 2×2 solve however
                    // many joints move, and leaves the fixed variables exactly where they are.
                    let mut jf = jac;
                    if any_fixed {
                        for (i, &f) in fixed.iter().enumerate() {
                            if f {
                                jf.fill_column(i, 0.0);
                            }
                        }
                    }
                    let Some(y) = solve_damped_2x2(&jf, lambda, &e) else {
                        break;
                    };
                    delta = transpose_times(&jf, &y);
                    solved = true;
                    // A free variable on a limit whose step leaves the box joins the active set.
                    let mut grew = false;
                    for i in 0..3 {
                        if !fixed[i] && ((u[i] <= lo[i] && delta[i] < 0.0) || (u[i] >= hi[i] && delta[i] > 0.0)) {
                            fixed[i] = true;
                            grew = true;
                        }
                    }
                    any_fixed |= grew;
                    if !grew {
                        break;
                    }
                }
                let finite = delta.x.is_finite() && delta.y.is_finite() && delta.z.is_finite();
                if !solved || !finite {
                    break;
                }
                // Project onto the limit box: an overshooting variable stops on its limit.
                let mut trial = u;
                let mut step = Vector3::zeros();
                let (mut step2, mut u2) = (0.0, 0.0);
                for i in 0..3 {
                    trial[i] = (u[i] + delta[i]).clamp(lo[i], hi[i]);
                    step[i] = trial[i] - u[i];
                    step2 += step[i] * step[i];
                    u2 += u[i] * u[i];
                }
                let step_norm = step2.sqrt();
                if step_norm <= options.min_step * (1.0 + u2.sqrt()) {
                    break;
                }
                let (t_tip, t_jac) = self.tip_and_jacobian(&trial);
                let t_e = Vector2::new(target.x - t_tip.x, target.y - t_tip.y);
                let t_cost = t_e.x * t_e.x + t_e.y * t_e.y;
                let jd = Vector2::new(
                    jac[(0, 0)] * step.x + jac[(0, 1)] * step.y + jac[(0, 2)] * step.z,
                    jac[(1, 0)] * step.x + jac[(1, 1)] * step.y + jac[(1, 2)] * step.z,
                );
                let predicted = 2.0 * (e.x * jd.x + e.y * jd.y) - (jd.x * jd.x + jd.y * jd.y);
                let actual = cost - t_cost;
                if predicted > 0.0 && actual > 0.0 {
                    let rho = actual / predicted;
                    lambda *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                    nu = 2.0;
                    stalls = if actual < STALL_FRACTION * cost { stalls + 1 } else { 0 };
                    u = trial;
                    tip = t_tip;
                    jac = t_jac;
                    e = t_e;
                    cost = t_cost;
                    last_step = step_norm;
                    if options.record_trace {
                        trace.push(Iterate { variables: u, q: self.joint_angles(&u), tip, error: e });
                    }
                    if stalls >= STALL_STEPS {
                        break;
                    }
                } else {
                    lambda *= nu;
                    nu *= 2.0;
                    if lambda > LAMBDA_OVERFLOW * scale {
                        break;
                    }
                }
            }
            if best.is_none_or(|b| cost < b.cost) {
                best = Some(Best { u, tip, cost, last_step });
            }
            if budget_spent {
                break 'starts;
            }
        }
        // A chain of two variables (the coupled model, the thumb) has at most a few exact poses
        // per target, known in closed form. Under narrow limits the search can end in a
        // constrained local minimum of the distance (a variable held at a limit where the
        // distance |M→tip| turns back, found by tests/kinematics/dls/properties.rs in about 1 % of its
        // runs); when the target is reachable, the exact pose nearest the start is the answer.
        if n == 2
            && !budget_spent
            && let Ok(form) = self.solve_closed(target, None)
            && let Some(exact) = form.nearest(&self.joint_angles(&self.clamp(&start)))
            && (target - exact.tip).norm_squared() < tol2
        {
            let exact = *exact;
            if options.record_trace {
                trace.push(Iterate {
                    variables: exact.variables,
                    q: exact.q,
                    tip: exact.tip,
                    error: target - exact.tip,
                });
            }
            return Ok(Solution {
                status: Status::Converged,
                iterations: total,
                variables: exact.variables,
                q: exact.q,
                tip: exact.tip,
                residual: (target - exact.tip).norm(),
                trace,
                repeats_from: None,
                diagnosis: None,
                trace_gap: None,
            });
        }
        let mut best = best.unwrap_or(Best {
            u: start,
            tip: self.tip(&self.joint_angles(&start)),
            cost: f64::INFINITY,
            last_step: 0.0,
        });
        if !budget_spent && best.cost.is_finite() {
            let (u, tip, cost) = self.polish_nearest(best.u, target, &lo, &hi);
            if cost <= best.cost {
                best = Best { u, tip, cost, last_step: best.last_step };
            }
        }
        let status = if budget_spent { Status::IterationLimit } else { Status::OutOfReach };
        let diagnosis = self.diagnose_nearest(&best.u, target, status, best.last_step);
        Ok(Solution {
            status,
            iterations: total,
            variables: best.u,
            q: self.joint_angles(&best.u),
            tip: best.tip,
            residual: (target - best.tip).x.hypot((target - best.tip).y),
            trace,
            repeats_from: None,
            diagnosis: Some(diagnosis),
            trace_gap: None,
        })
    }

    /// Polishes the nearest pose of an unreachable target by projected Newton steps on the
    /// full Hessian of ½|e|² (JᵀJ plus the residual's curvature term, from differences of
    /// the exact gradient −Jᵀe). Gauss–Newton alone ignores that curvature term and crawls
    /// where the boundary of the reachable set curves almost like a circle about the target,
    /// leaving the nearest point hundredths of a millimetre off.
    fn polish_nearest(
        &self,
        mut u: Variables,
        target: Point2<f64>,
        lo: &Vector3<f64>,
        hi: &Vector3<f64>,
    ) -> (Variables, Point2<f64>, f64) {
        let n = self.dof();
        let gradient = |u: &Variables| -> (Point2<f64>, Vector3<f64>, f64) {
            let (tip, jac) = self.tip_and_jacobian(u);
            let e = target - tip;
            (tip, -(jac.transpose() * e), e.norm_squared())
        };
        let (mut tip, mut g, mut cost) = gradient(&u);
        for _ in 0..POLISH_STEPS {
            // Variables held at a limit by the descent direction −g stay fixed.
            let mut fixed = [true; 3];
            for i in 0..n {
                fixed[i] = (u[i] <= lo[i] && g[i] > 0.0) || (u[i] >= hi[i] && g[i] < 0.0);
            }
            let mut hessian = Matrix3::identity();
            for j in 0..n {
                if fixed[j] {
                    continue;
                }
                let h = POLISH_DIFFERENCE * if u[j] + POLISH_DIFFERENCE > hi[j] { -1.0 } else { 1.0 };
                let mut w = u;
                w[j] += h;
                let column = (gradient(&w).1 - g) / h;
                for i in 0..n {
                    hessian[(i, j)] = if fixed[i] { 0.0 } else { column[i] };
                }
            }
            let hessian = 0.5 * (hessian + hessian.transpose());
            let mut rhs = -g;
            for i in 0..3 {
                if fixed[i] {
                    rhs[i] = 0.0;
                }
            }
            // Newton where the Hessian is positive definite, else a damped step.
            let scale = hessian.diagonal().amax().max(f64::MIN_POSITIVE);
            // At most 17 tries: no damping, then 10⁻⁹·scale up to 10⁶·scale. (Counted, not
            // compared: with an infinite scale the comparison never ended the loop.)
            let mut damping = 0.0;
            let mut delta = None;
            for _ in 0..17 {
                if let Some(chol) = Cholesky::new(hessian + Matrix3::identity() * damping) {
                    delta = Some(chol.solve(&rhs));
                    break;
                }
                damping = if damping == 0.0 { 1e-9 * scale } else { damping * 10.0 };
            }
            let Some(mut delta) = delta else { break };
            let mut improved = false;
            for _ in 0..POLISH_HALVINGS {
                let mut trial = u + delta;
                for i in 0..n {
                    trial[i] = trial[i].clamp(lo[i], hi[i]);
                }
                let (t_tip, t_g, t_cost) = gradient(&trial);
                if t_cost < cost {
                    improved = (trial - u).norm() > 1e-15;
                    (u, tip, g, cost) = (trial, t_tip, t_g, t_cost);
                    break;
                }
                delta *= 0.5;
            }
            if !improved {
                break;
            }
        }
        (u, tip, cost)
    }

    /// Why the robust solver's best pose `u` is not on `target`: outside r_max, inside r_min,
    /// held at limits beside the limit boundary, on a fold, or (budget spent) not settled.
    fn diagnose_nearest(&self, u: &Variables, target: Point2<f64>, status: Status, last_step: f64) -> Diagnosis {
        if let Some(radial) = self.radial_diagnosis(target) {
            return radial;
        }
        if status == Status::IterationLimit {
            return Diagnosis::NotSettled { last_step };
        }
        let held = self.held_joints(u, 1e-12);
        if !held.is_empty() {
            return Diagnosis::HeldAtLimit { joints: held };
        }
        if singular_ratio(&self.jacobian(u)) < SINGULAR_RATIO.sqrt() {
            return Diagnosis::SingularFold;
        }
        Diagnosis::NotSettled { last_step }
    }
}
