//! Closed-form inverse kinematics: every pose that puts the tip exactly on a target.
//!
//! This is the exact reference the iterative solvers are checked against. Three cases:
//!
//! - **Coupled 2-DOF finger** (θD = k·θP). Rotating the whole finger by θM does not change the
//!   tip's distance from M, so the tip is R(θM)·w(θP) with the *sub-chain*
//!   w(θP) = (L1, 0) + L2·e(θP) + L3·e((1+k)·θP), e(a) = (cos a, sin a). A target p is reached
//!   exactly when |w(θP)| = |p| (a 1-D equation in θP over its limit interval), and then
//!   θM = atan2(p) − atan2(w(θP)) (wrapped into the MCP limit).
//! - **Free 3-DOF finger with a chosen tip angle** φ = θM + θP + θD (the direction of the
//!   distal phalanx). The DIP joint (the "wrist" of the two-link sub-problem) must sit at
//!   D = p − L3·e(φ); M–P–D is a two-link arm solved by the law of cosines (two branches,
//!   PIP flexed one way or the other); then θD = φ − θM − θP.
//! - **Two-joint thumb** (MCP, IP): the two-link law of cosines directly.
//!
//! Every solution inside the joint limits is returned (sorted by θP, then θM, without
//! duplicates). When there is none, [`Unreachable`] says why.
//!
//! ## Why the 1-D root search of the coupled model misses no root
//!
//! Let g(θP) = |w(θP)|² = L1² + L2² + L3² + 2L1L2·cos θP + 2L1L3·cos((1+k)θP) + 2L2L3·cos(kθP).
//! Its second derivative is bounded by G2 = 2L1L2 + 2L1L3·(1+k)² + 2L2L3·k². So on a cell of
//! width h with midpoint m, |g′(θ) − g′(m)| ≤ G2·h/2: if |g′(m)| > G2·h/2, g′ has no zero in the
//! cell and g is strictly monotone there. The cells are bisected until each either passes this
//! test or is narrower than 10⁻¹⁰ rad (a cell around a critical point of g). On a monotone
//! cell the equation g = |p|² has at most one root, bracketed exactly when g − |p|² changes
//! sign between the cell's ends, then polished by bisection to 10⁻¹⁵ rad. Inside a critical
//! cell |g′| ≤ G2·h, so g varies by at most G2·h² (about 10⁻¹⁹ in units of the longest
//! phalanx, where the computation is done): a sign change there is bisected like any other,
//! and without one a root can only be a tangency (the target on an extreme circle), accepted
//! when |g − |p|²| is within rounding; so is a root at an end of the θP limit. Rounding noise
//! near a tangency can split one root into several 10⁻⁸ rad apart; neighbouring roots with g
//! within rounding of |p|² between them are merged.
//!
//! The cost is a few hundred evaluations of g′ per critical point (about 35 halvings from the
//! θP range down to 10⁻¹⁰ rad, a few cells each), so a solve takes microseconds.

use std::f64::consts::{PI, TAU};
use std::fmt;

use nalgebra::{Point2, Vector2};

use super::chain::{Chain, JointAngles, JointLimit, MAX_JOINTS, Model, Variables, joint_names};
use super::error::{InputError, deg};

/// Cells narrower than this (rad) are not split further by the root search.
const CRITICAL_CELL: f64 = 1e-10;
/// The root search gives up splitting beyond this many cells (a guard, see `monotone_cells`).
const MAX_CELLS: usize = 100_000;
/// Bisection stops when the bracket is narrower than this (rad).
const POLISH_WIDTH: f64 = 1e-15;
/// Two solutions closer than this in every joint (rad) are the same solution.
const SAME_SOLUTION: f64 = 1e-9;
/// An angle this close (rad) outside a limit is rounding, and is put onto the limit.
const LIMIT_ROUNDING: f64 = 1e-12;
/// At most this many 2π-equivalent angles of one joint are returned (limits wider than 2π).
const MAX_TURNS: usize = 4;

/// One exact inverse-kinematics solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactPose {
    /// The model's variables (coupled: (θM, θP, 0)).
    pub variables: Variables,
    /// The joint angles, every one inside its limit.
    pub q: JointAngles,
    /// The fingertip by forward kinematics (mm).
    pub tip: Point2<f64>,
    /// The distal phalanx direction φ = θM + θP + θD (rad).
    pub tip_angle: f64,
    /// Distance from the tip to the target (mm); rounding only, about 10⁻¹² mm.
    pub residual: f64,
}

/// Why the closed form found no pose inside the joint limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Unreachable {
    /// The target is farther from M than the finger reaches (the outer radius r_max, with the
    /// joint limits of the joints beyond the MCP).
    BeyondReach {
        /// |p|, the target's distance from M (mm).
        distance: f64,
        /// The largest reachable distance from M (mm).
        r_max: f64,
        /// The joint whose limit sets r_max (the finger could reach farther if it turned
        /// further), or None when r_max is the finger's own extreme (e.g. fully straight).
        set_by: Option<&'static str>,
    },
    /// The target is closer to M than the finger can curl (the inner radius r_min, with the
    /// joint limits of the joints beyond the MCP).
    InsideInnerRadius {
        /// |p| (mm).
        distance: f64,
        /// The smallest reachable distance from M (mm).
        r_min: f64,
        /// The joint whose limit sets r_min (the finger could curl closer if it flexed
        /// further), or None when r_min is the finger's own extreme (fully folded).
        set_by: Option<&'static str>,
    },
    /// The target is at a reachable distance, but every pose that reaches it turns a joint
    /// past its limit. Named here: the worst joint of the pose that breaks its limits least.
    JointLimit {
        /// The joint, e.g. "MCP".
        joint: &'static str,
        /// The angle it would need (rad), the representative nearest its limit.
        angle: f64,
        /// Its limit.
        limit: JointLimit,
        /// How far outside the limit the angle is (rad, > 0).
        excess: f64,
        /// How many poses (ignoring limits) reach the target.
        candidates: usize,
    },
    /// With the chosen tip angle the DIP joint must sit at `wrist`, which the proximal and
    /// intermediate phalanges cannot reach (its distance from M is outside [inner, outer]).
    WristOutOfReach {
        /// Where the DIP joint would have to be, D = p − L3·e(φ) (mm).
        wrist: Point2<f64>,
        /// |D| (mm).
        distance: f64,
        /// |L1 − L2| (mm).
        inner: f64,
        /// L1 + L2 (mm).
        outer: f64,
    },
}

impl Unreachable {
    /// The machine-readable name used in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            Self::BeyondReach { .. } => "beyond_reach",
            Self::InsideInnerRadius { .. } => "inside_inner_radius",
            Self::JointLimit { .. } => "joint_limit",
            Self::WristOutOfReach { .. } => "wrist_out_of_reach",
        }
    }
}

impl fmt::Display for Unreachable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BeyondReach { distance, r_max, set_by } => {
                write!(
                    f,
                    "beyond the reach: the target is {distance:.4} mm from M, the finger reaches at most {r_max:.4} mm"
                )?;
                match set_by {
                    Some(joint) => write!(f, " (held there by the {joint} limit)"),
                    None => Ok(()),
                }
            }
            Self::InsideInnerRadius { distance, r_min, set_by } => {
                write!(
                    f,
                    "inside the inner radius: the target is {distance:.4} mm from M, the finger cannot curl \
                     closer than {r_min:.4} mm"
                )?;
                match set_by {
                    Some(joint) => write!(f, " (held there by the {joint} limit)"),
                    None => Ok(()),
                }
            }
            Self::JointLimit { joint, angle, limit, excess, candidates } => write!(
                f,
                "held by a joint limit: every pose reaching the target ({candidates} without limits) breaks \
                 a limit; the closest needs {joint} = {}, outside its limit [{}, {}] by {}",
                deg(*angle),
                deg(limit.min),
                deg(limit.max),
                deg(*excess)
            ),
            Self::WristOutOfReach { wrist, distance, inner, outer } => write!(
                f,
                "with this tip angle the DIP joint would have to be at ({:.4}, {:.4}) mm, {distance:.4} mm from M, \
                 outside the two-link reach [{inner:.4}, {outer:.4}] mm of the proximal and intermediate phalanges",
                wrist.x, wrist.y
            ),
        }
    }
}

/// The outcome of a closed-form solve: all solutions, or why there is none.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedForm {
    /// Every pose inside the joint limits whose tip is the target, sorted by θP, then θM.
    pub solutions: Vec<ExactPose>,
    /// Why there is no solution; `Some` exactly when `solutions` is empty.
    pub reason: Option<Unreachable>,
}

impl ClosedForm {
    /// The solution nearest to `q` in joint space (largest joint difference), if any.
    pub fn nearest(&self, q: &JointAngles) -> Option<&ExactPose> {
        self.solutions.iter().min_by(|a, b| joint_jump(&a.q, q).total_cmp(&joint_jump(&b.q, q)))
    }
}

/// The largest absolute difference between two sets of joint angles (rad).
pub fn joint_jump(a: &JointAngles, b: &JointAngles) -> f64 {
    (a - b).amax()
}

fn e(angle: f64) -> Vector2<f64> {
    let (s, c) = angle.sin_cos();
    Vector2::new(c, s)
}

/// Up to [`MAX_TURNS`] angles of one joint (its 2π-equivalent representatives inside the
/// limit), held inline so that offering a candidate allocates nothing.
#[derive(Clone, Copy)]
struct Representatives {
    angles: [f64; MAX_TURNS],
    len: usize,
}

impl Representatives {
    const NONE: Self = Self { angles: [0.0; MAX_TURNS], len: 0 };

    fn one(angle: f64) -> Self {
        let mut r = Self::NONE;
        r.push(angle);
        r
    }

    fn push(&mut self, angle: f64) {
        if let Some(slot) = self.angles.get_mut(self.len) {
            *slot = angle;
            self.len += 1;
        }
    }

    fn as_slice(&self) -> &[f64] {
        &self.angles[..self.len]
    }
}

/// The representatives a + 2πn of an angle inside a limit, or how far the nearest one is outside.
fn wrap_into(angle: f64, limit: &JointLimit) -> Result<Representatives, f64> {
    let lo = limit.min - LIMIT_ROUNDING;
    let hi = limit.max + LIMIT_ROUNDING;
    let first = ((lo - angle) / TAU).ceil();
    let mut out = Representatives::NONE;
    let mut n = first;
    while out.len < MAX_TURNS {
        let a = angle + n * TAU;
        if a > hi {
            break;
        }
        out.push(limit.clamp(a));
        n += 1.0;
    }
    if out.len == 0 {
        // Below min by (min − a) mod 2π going up, or above max by (a − max) mod 2π going down.
        let up = (limit.min - angle).rem_euclid(TAU);
        let down = (angle - limit.max).rem_euclid(TAU);
        Err(up.min(down))
    } else {
        Ok(out)
    }
}

/// The representative of `angle` nearest to its limit interval, with its excess (0 when inside).
fn nearest_representative(angle: f64, limit: &JointLimit) -> (f64, f64) {
    let up = (limit.min - angle).rem_euclid(TAU);
    let down = (angle - limit.max).rem_euclid(TAU);
    if up <= down { (limit.min - up, up) } else { (limit.max + down, down) }
}

/// Collects poses inside the limits and remembers the pose that breaks them least.
struct Collector<'a> {
    chain: &'a Chain,
    target: Point2<f64>,
    solutions: Vec<ExactPose>,
    candidates: usize,
    least_broken: Option<(f64, usize, f64)>,
}

impl<'a> Collector<'a> {
    fn new(chain: &'a Chain, target: Point2<f64>) -> Self {
        Self { chain, target, solutions: Vec::new(), candidates: 0, least_broken: None }
    }

    /// Offers a geometric solution (ignoring limits) given by its raw joint angles.
    ///
    /// `turns[j]` says whether joint j may be moved by whole turns (±2π) to fit its limit:
    /// true for independent joints, false for θP and θD of the coupled model, where θD = k·θP
    /// ties the two and a turn of θP is not a turn of θD.
    fn offer(&mut self, raw: [f64; 3], turns: [bool; 3]) {
        self.candidates += 1;
        let n = self.chain.joint_count();
        let limits = self.chain.limits();
        let mut choices = [Representatives::NONE; MAX_JOINTS];
        let mut worst: Option<(f64, usize, f64)> = None;
        for (j, limit) in limits.iter().enumerate() {
            let fitted = if turns[j] {
                wrap_into(raw[j], limit)
            } else if limit.contains(raw[j], LIMIT_ROUNDING) {
                Ok(Representatives::one(limit.clamp(raw[j])))
            } else {
                Err((limit.min - raw[j]).max(raw[j] - limit.max))
            };
            match fitted {
                Ok(list) => choices[j] = list,
                Err(excess) => {
                    if worst.is_none_or(|w| excess > w.0) {
                        let angle = if turns[j] { nearest_representative(raw[j], limit).0 } else { raw[j] };
                        worst = Some((excess, j, angle));
                    }
                }
            }
        }
        if let Some(w) = worst {
            if self.least_broken.is_none_or(|b| w.0 < b.0) {
                self.least_broken = Some(w);
            }
            return;
        }
        // Every combination of in-limit representatives (one, unless a limit spans over 2π).
        let mut index = [0usize; MAX_JOINTS];
        loop {
            let mut q = JointAngles::zeros();
            for j in 0..n {
                q[j] = choices[j].as_slice().get(index[j]).copied().unwrap_or(0.0);
            }
            self.push(q);
            let mut j = 0;
            loop {
                if j == n {
                    return;
                }
                index[j] += 1;
                if index[j] < choices[j].len {
                    break;
                }
                index[j] = 0;
                j += 1;
            }
        }
    }

    fn push(&mut self, q: JointAngles) {
        let variables = match self.chain.model() {
            Model::Free => q,
            Model::Coupled { .. } => Variables::new(q.x, q.y, 0.0),
        };
        let pose = self.chain.pose(&q);
        let tip = pose.tip();
        self.solutions.push(ExactPose {
            variables,
            q,
            tip,
            tip_angle: pose.tip_angle,
            residual: (tip.x - self.target.x).hypot(tip.y - self.target.y),
        });
    }

    fn finish(mut self, otherwise: Unreachable) -> ClosedForm {
        self.solutions
            .sort_by(|a, b| a.q.y.total_cmp(&b.q.y).then(a.q.x.total_cmp(&b.q.x)).then(a.q.z.total_cmp(&b.q.z)));
        self.solutions.dedup_by(|a, b| joint_jump(&a.q, &b.q) < SAME_SOLUTION);
        if !self.solutions.is_empty() {
            return ClosedForm { solutions: self.solutions, reason: None };
        }
        let reason = match self.least_broken {
            Some((excess, j, angle)) => Unreachable::JointLimit {
                joint: joint_names(self.chain.joint_count())[j],
                angle,
                limit: self.chain.limits()[j],
                excess,
                candidates: self.candidates,
            },
            None => otherwise,
        };
        ClosedForm { solutions: Vec::new(), reason: Some(reason) }
    }
}

/// The coupled model's sub-chain and its squared length g(θP) = |w(θP)|².
struct SubChain {
    l: [f64; 3],
    k: f64,
}

impl SubChain {
    fn w(&self, tp: f64) -> Vector2<f64> {
        Vector2::new(self.l[0], 0.0) + self.l[1] * e(tp) + self.l[2] * e((1.0 + self.k) * tp)
    }

    fn g(&self, tp: f64) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        l1 * l1
            + l2 * l2
            + l3 * l3
            + 2.0 * l1 * l2 * tp.cos()
            + 2.0 * l1 * l3 * ((1.0 + k) * tp).cos()
            + 2.0 * l2 * l3 * (k * tp).cos()
    }

    fn dg(&self, tp: f64) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        -2.0 * l1 * l2 * tp.sin()
            - 2.0 * l1 * l3 * (1.0 + k) * ((1.0 + k) * tp).sin()
            - 2.0 * l2 * l3 * k * (k * tp).sin()
    }

    /// The bound on |g″| that makes the monotonicity test rigorous.
    fn second_derivative_bound(&self) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        2.0 * l1 * l2 + 2.0 * l1 * l3 * (1.0 + k) * (1.0 + k) + 2.0 * l2 * l3 * k * k
    }

    /// Splits [a, b] into cells on which g is monotone (`true`) or tiny critical cells (`false`).
    fn monotone_cells(&self, a: f64, b: f64) -> Vec<(f64, f64, bool)> {
        let bound = self.second_derivative_bound();
        let mut out = Vec::new();
        let mut stack = vec![(a, b)];
        while let Some((l, r)) = stack.pop() {
            let h = r - l;
            let m = 0.5 * (l + r);
            if out.len() > MAX_CELLS {
                // Never reached for a physical chain (a few hundred cells); kept so that no
                // input can make the search run away. Leftover cells are treated as critical.
                out.push((l, r, false));
            } else if self.dg(m).abs() > 0.5 * bound * h + 1e-12 * bound {
                out.push((l, r, true));
            } else if h <= CRITICAL_CELL {
                out.push((l, r, false));
            } else {
                // Right half first, so that cells come off the stack left to right.
                stack.push((m, r));
                stack.push((l, m));
            }
        }
        out
    }
}

/// Bisection of a bracketed sign change of `f` on [l, r] down to [`POLISH_WIDTH`], given
/// `fl` = f(l) and `fr` = f(r).
fn bisect_bracket(f: impl Fn(f64) -> f64, mut l: f64, mut r: f64, mut fl: f64, fr: f64) -> f64 {
    if fl == 0.0 {
        return l;
    }
    if fr == 0.0 {
        return r;
    }
    for _ in 0..200 {
        if r - l <= POLISH_WIDTH {
            break;
        }
        let m = 0.5 * (l + r);
        if m <= l || m >= r {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fl < 0.0) {
            l = m;
            fl = fm;
        } else {
            r = m;
        }
    }
    0.5 * (l + r)
}

impl Chain {
    /// All exact solutions for `target` in closed form, or why there is none.
    ///
    /// `tip_angle` is the distal phalanx direction φ = θM + θP + θD; it is required for the
    /// free 3-joint finger (which otherwise has a whole curve of solutions) and not allowed for
    /// the coupled model and the thumb (whose tip angle follows from the target).
    ///
    /// The report's target (12, −18), coupled index finger: the pose its solver found is one
    /// of the exact solutions.
    /// ```
    /// use finger_ik::kinematics::{Chain, Finger, Model};
    /// use nalgebra::Point2;
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let exact = index.solve_closed(Point2::new(12.0, -18.0), None).unwrap();
    /// assert!(exact.solutions.iter().any(|s| (s.q.x + 0.1439013).abs() < 1e-3 && (s.q.y + 2.03578803).abs() < 1e-3));
    /// ```
    pub fn solve_closed(&self, target: Point2<f64>, tip_angle: Option<f64>) -> Result<ClosedForm, InputError> {
        super::solver::validate_target(target)?;
        match (self.model(), self.joint_count(), tip_angle) {
            (Model::Coupled { ratio }, _, None) => Ok(self.closed_coupled(target, ratio)),
            (Model::Free, 2, None) => Ok(self.closed_two_link(target)),
            (Model::Free, 3, Some(phi)) if phi.is_finite() => Ok(self.closed_with_tip_angle(target, phi)),
            (Model::Free, 3, Some(phi)) => Err(InputError::TipAngleNotFinite { value: phi }),
            (Model::Free, _, None) => Err(InputError::TipAngleRequired),
            (model, joints, Some(_)) => Err(InputError::TipAngleNotApplicable { model: model.name(), joints }),
        }
    }

    /// (a) The coupled model: roots of |w(θP)| = |p| over the θP limits, then θM.
    fn closed_coupled(&self, target: Point2<f64>, k: f64) -> ClosedForm {
        // Work in units of the longest phalanx, so that no square overflows or underflows
        // (the margin 10⁻¹² · G2 in the monotonicity test then covers the rounding of g′).
        let l = self.lengths();
        let unit = l.iter().fold(0.0_f64, |a, &b| a.max(b));
        let sub = SubChain { l: [l[0] / unit, l[1] / unit, l[2] / unit], k };
        let tp_limit = self.variable_limits()[1];
        let distance = target.x.hypot(target.y);
        let r = distance / unit;
        let r2 = r * r;
        let reach: f64 = sub.l.iter().sum();
        let tangency = 1e-13 * reach * reach;
        let f = |tp: f64| sub.g(tp) - r2;
        let mut roots: Vec<f64> = Vec::new();
        // The extremes of g over the θP limit, and where: the inner and outer radii.
        let (mut g_min, mut g_max) = ((f64::INFINITY, 0.0), (f64::NEG_INFINITY, 0.0));
        let mut note = |tp: f64, g: f64| {
            if g < g_min.0 {
                g_min = (g, tp);
            }
            if g > g_max.0 {
                g_max = (g, tp);
            }
        };
        // Each root lies in exactly one cell where the sign of g − |p|² changes (a zero
        // counts as positive); a tangency (no sign change) can only sit in a critical cell or
        // at an end of the θP limit, where it is accepted within rounding.
        // The cells tile the θP limit left to right: g at a cell's left end is usually g at
        // the previous cell's right end, evaluated once.
        let mut previous_end = (f64::NAN, 0.0);
        for (a, b, monotone) in sub.monotone_cells(tp_limit.min, tp_limit.max) {
            let ga = if a == previous_end.0 { previous_end.1 } else { sub.g(a) };
            let gb = sub.g(b);
            previous_end = (b, gb);
            let (fa, fb) = (ga - r2, gb - r2);
            note(a, ga);
            note(b, gb);
            if (fa < 0.0) != (fb < 0.0) {
                roots.push(bisect_bracket(f, a, b, fa, fb));
            } else if !monotone {
                let m = 0.5 * (a + b);
                let gm = sub.g(m);
                note(m, gm);
                if (gm - r2).abs() <= tangency {
                    roots.push(m);
                }
            }
        }
        for end in [tp_limit.min, tp_limit.max] {
            if f(end).abs() <= tangency {
                roots.push(end);
            }
        }
        roots.sort_by(f64::total_cmp);
        // Near a tangency rounding noise can split one root into several, a few 10⁻⁸ rad
        // apart: two neighbouring roots with g − |p|² within rounding between them are one.
        roots.dedup_by(|later, kept| {
            (*later - *kept).abs() < SAME_SOLUTION || f(0.5 * (*later + *kept)).abs() <= tangency
        });
        let mut collector = Collector::new(self, target);
        let direction = target.y.atan2(target.x);
        for tp in roots {
            let tp = tp_limit.clamp(tp);
            let w = sub.w(tp);
            // At p = 0 with w = 0 every θM works; MCP's angle nearest 0 stands for them all.
            let theta_m = if distance == 0.0 && w.x == 0.0 && w.y == 0.0 { 0.0 } else { direction - w.y.atan2(w.x) };
            collector.offer([theta_m, tp, k * tp], [true, false, false]);
        }
        let (r_min, r_max) = (unit * g_min.0.max(0.0).sqrt(), unit * g_max.0.max(0.0).sqrt());
        // An extreme at an end of the θP interval where g still changes is held by the limit
        // of that end: the PIP's own, or the DIP's divided by k (when that is narrower).
        let pip = self.limits()[1];
        let set_by = |tp: f64| {
            let at_end = tp == tp_limit.min || tp == tp_limit.max;
            let slope = sub.dg(tp).abs() > 1e-9 * sub.second_derivative_bound();
            let pip_end = tp == pip.min || tp == pip.max;
            (at_end && slope).then_some(if pip_end { "PIP" } else { "DIP" })
        };
        let otherwise = if distance > r_max {
            Unreachable::BeyondReach { distance, r_max, set_by: set_by(g_max.1) }
        } else {
            Unreachable::InsideInnerRadius { distance, r_min, set_by: set_by(g_min.1) }
        };
        collector.finish(otherwise)
    }

    /// The two-link law of cosines: the joint-2 angles (both branches) that put a link of
    /// length `l2` at distance `d` from the base, after a link of length `l1`, aimed at `at`.
    fn two_link(l1: f64, l2: f64, at: Vector2<f64>) -> Option<impl Iterator<Item = [f64; 2]>> {
        let d = at.x.hypot(at.y);
        // A distance within rounding of the full stretch or the full fold is on it.
        let rounding = 1e-12 * (l1 + l2);
        if d > l1 + l2 + rounding || d < (l1 - l2).abs() - rounding {
            return None;
        }
        // In units of the longer link, so that no square overflows.
        let unit = l1.max(l2);
        let (a, b, r) = (l1 / unit, l2 / unit, d / unit);
        let c = ((r * r - a * a - b * b) / (2.0 * a * b)).clamp(-1.0, 1.0);
        // Within rounding of the full stretch or fold the two branches are one: acos would
        // turn a rounding error of 10⁻¹⁶ in c into a spurious pair of angles ±10⁻⁸ apart.
        let c = if 1.0 - c.abs() <= 8.0 * f64::EPSILON { c.signum() } else { c };
        let bend = c.acos();
        let direction = at.y.atan2(at.x);
        // At the full stretch (bend 0) or fold (bend π = −π) there is one branch, not two.
        let branches = if c.abs() == 1.0 { 1 } else { 2 };
        Some([bend, -bend].into_iter().take(branches).map(move |t2| {
            let t1 = direction - (l2 * t2.sin()).atan2(l1 + l2 * t2.cos());
            [t1, t2]
        }))
    }

    /// (b) The free 3-joint finger with the distal phalanx at angle φ.
    fn closed_with_tip_angle(&self, target: Point2<f64>, phi: f64) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2, l3) = (l[0], l[1], l[2]);
        let mut collector = Collector::new(self, target);
        // Only φ modulo 2π matters; reducing it first keeps θD = φ − θM − θP exact in floating
        // point however many turns φ was given with.
        let phi = {
            let reduced = phi.rem_euclid(TAU);
            if reduced > PI { reduced - TAU } else { reduced }
        };
        let wrist = target.coords - l3 * e(phi);
        let distance = target.x.hypot(target.y);
        let otherwise = if distance > self.total_length() {
            Unreachable::BeyondReach { distance, r_max: self.total_length(), set_by: None }
        } else {
            Unreachable::WristOutOfReach {
                wrist: Point2::from(wrist),
                distance: wrist.x.hypot(wrist.y),
                inner: (l1 - l2).abs(),
                outer: l1 + l2,
            }
        };
        if let Some(branches) = Self::two_link(l1, l2, wrist) {
            for [tm, tp] in branches {
                collector.offer([tm, tp, phi - tm - tp], [true; 3]);
            }
        }
        collector.finish(otherwise)
    }

    /// (c) The two-joint thumb: the law of cosines.
    fn closed_two_link(&self, target: Point2<f64>) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2) = (l[0], l[1]);
        let mut collector = Collector::new(self, target);
        if let Some(branches) = Self::two_link(l1, l2, target.coords) {
            for [tm, ti] in branches {
                collector.offer([tm, ti, 0.0], [true; 3]);
            }
        }
        // The reach with the IP limit: r(θI)² = L1² + L2² + 2·L1·L2·cos θI over the limit.
        let ip = self.limits()[1];
        let contains = |a: f64| ((ip.min - a) / TAU).ceil() * TAU + a <= ip.max;
        let cos_max = if contains(0.0) { 1.0 } else { ip.min.cos().max(ip.max.cos()) };
        let cos_min = if contains(PI) { -1.0 } else { ip.min.cos().min(ip.max.cos()) };
        let unit = l1.max(l2);
        let (a, b) = (l1 / unit, l2 / unit);
        let reach = |c: f64| unit * (a * a + b * b + 2.0 * a * b * c).max(0.0).sqrt();
        let distance = target.x.hypot(target.y);
        let (r_min, r_max) = (reach(cos_min), reach(cos_max));
        let held = |interior: bool| (!interior).then_some("IP");
        let otherwise = if distance > r_max {
            Unreachable::BeyondReach { distance, r_max, set_by: held(contains(0.0)) }
        } else {
            Unreachable::InsideInnerRadius { distance, r_min, set_by: held(contains(PI)) }
        };
        let mut form = collector.finish(otherwise);
        // A branch whose IP angle breaks its limit means the distance is outside the reach of
        // the IP limit: say so in terms of radii, which is what a student can see.
        if let Some(Unreachable::JointLimit { joint: "IP", .. }) = form.reason
            && !(r_min..=r_max).contains(&distance)
        {
            form.reason = Some(otherwise);
        }
        form
    }
}
