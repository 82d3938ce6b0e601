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
//! sign between the cell's ends. Inside a critical
//! cell |g′| ≤ G2·h, so g varies by at most G2·h² (about 10⁻¹⁹ in units of the longest
//! phalanx, where the computation is done): a sign change there is bisected like any other,
//! and without one a root can only be a tangency (the target on an extreme circle), accepted
//! when |g − |p|²| is within rounding; so is a root at an end of the θP limit. Rounding noise
//! near a tangency can split one root into several 10⁻⁸ rad apart; neighbouring roots with g
//! within rounding of |p|² between them are merged.
//!
//! ## What is prepared once per chain, and what a solve costs
//!
//! None of that split depends on the target. So [`ChainSpec::build`](super::ChainSpec::build)
//! does it once (a few microseconds) and keeps a `ReachProfile` in the chain: the monotone
//! pieces of g (adjacent monotone cells merged) and the critical cells, with g, g′ and g″ at
//! about twenty nodes along the pieces, and the inner and outer radii. A solve then only
//! looks for the pieces whose ends straddle |p|², finds the two nodes between which the sign
//! changes, takes the root of the quintic Hermite interpolant through them as a first guess
//! (within about 10⁻⁹ rad) and polishes it by Newton's method kept inside the bracket, to
//! 10⁻¹⁶ rad (one evaluation of g, two sine-cosine pairs, for most targets). Then θM is one
//! atan2. The whole solve takes about 0.2 µs. A chain whose g turns too often to fit the
//! profile (θP limits of many turns) is solved the original way, splitting at every solve,
//! with the roots polished by bisection to 10⁻¹⁵ rad.
//!
//! The two-link cases are the law of cosines, one atan2 per branch whose middle joint fits its
//! limit, and forward kinematics from the directions the construction already has.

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

/// |(x, y)|: the plain square root where the squares neither overflow nor underflow
/// (every distance here up to 10¹⁵⁰ mm), `hypot` otherwise.
fn length(x: f64, y: f64) -> f64 {
    let r = (x * x + y * y).sqrt();
    if r > 1e-140 && r < 1e150 { r } else { x.hypot(y) }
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
        // Room for both elbow branches, allocated once.
        Self { chain, target, solutions: Vec::with_capacity(2), candidates: 0, least_broken: None }
    }

    /// The poses of `offer_all(collector, only_fitting)`: first only the branches whose angles
    /// can fit their limits; when they give no pose, every branch in order, so that the reason
    /// names the least broken.
    fn fitting_first(chain: &'a Chain, target: Point2<f64>, offer_all: impl Fn(&mut Self, bool)) -> Self {
        let mut collector = Self::new(chain, target);
        offer_all(&mut collector, true);
        if collector.solutions.is_empty() {
            collector = Self::new(chain, target);
            offer_all(&mut collector, false);
        }
        collector
    }

    /// Offers a geometric solution (ignoring limits) given by its raw joint angles.
    ///
    /// `turns[j]` says whether joint j may be moved by whole turns (±2π) to fit its limit:
    /// true for independent joints, false for θP and θD of the coupled model, where θD = k·θP
    /// ties the two and a turn of θP is not a turn of θD.
    fn offer(&mut self, raw: [f64; 3], turns: [bool; 3]) {
        let chain = self.chain;
        self.offer_with_tip(raw, turns, |q| chain.tip(q));
    }

    /// [`offer`](Self::offer) with the fingertip of the fitted joint angles computed by
    /// `tip` (forward kinematics; the coupled model reuses the sub-chain it already has).
    fn offer_with_tip(&mut self, raw: [f64; 3], turns: [bool; 3], tip: impl Fn(&JointAngles) -> Point2<f64>) {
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
        if choices[..n].iter().all(|c| c.len == 1) {
            let mut q = JointAngles::zeros();
            for (j, c) in choices[..n].iter().enumerate() {
                q[j] = c.angles[0];
            }
            self.push(q, tip(&q));
            return;
        }
        let mut index = [0usize; MAX_JOINTS];
        loop {
            let mut q = JointAngles::zeros();
            for j in 0..n {
                q[j] = choices[j].as_slice().get(index[j]).copied().unwrap_or(0.0);
            }
            self.push(q, tip(&q));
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

    /// Records a pose inside the limits with its fingertip `tip` by forward kinematics.
    fn push(&mut self, q: JointAngles, tip: Point2<f64>) {
        let variables = match self.chain.model() {
            Model::Free => q,
            Model::Coupled { .. } => Variables::new(q.x, q.y, 0.0),
        };
        // The distal direction φ = θM + θP + θD, summed as `Chain::pose` sums it.
        let tip_angle = self.chain.lengths().iter().zip(q.iter()).fold(0.0, |phi, (_, &a)| phi + a);
        self.solutions.push(ExactPose {
            variables,
            q,
            tip,
            tip_angle,
            residual: length(tip.x - self.target.x, tip.y - self.target.y),
        });
    }

    /// The solutions found, or (computed only then) `otherwise` as the reason there are none.
    fn finish(mut self, otherwise: impl FnOnce() -> Unreachable) -> ClosedForm {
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
            None => otherwise(),
        };
        ClosedForm { solutions: Vec::new(), reason: Some(reason) }
    }
}

/// The coupled model's sub-chain and its squared length g(θP) = |w(θP)|², in units of the
/// longest phalanx.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SubChain {
    l: [f64; 3],
    k: f64,
}

/// The sub-chain at one θP: the cosines and sines of θP, kθP and (1+k)θP (the directions of
/// the intermediate and distal phalanges relative to the proximal one), g and g′.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SubPose {
    tp: f64,
    cos: f64,
    sin: f64,
    cos_k: f64,
    sin_k: f64,
    cos_distal: f64,
    sin_distal: f64,
    g: f64,
    dg: f64,
    d2g: f64,
}

/// A Newton correction below this (rad) is exact to apply to cosines and sines: for
/// |s| < 2⁻²⁷, cos s rounds to 1 and sin s to s in double precision, so turning by s is the
/// rotation (1, s) without any approximation.
const EXACT_TURN: f64 = 1.0 / 134_217_728.0;
/// The accuracy (rad) a root of g = |p|² is polished to, as the bisection's [`POLISH_WIDTH`].
const ROOT_ACCURACY: f64 = 1e-16;
/// At most this many Newton or bisection steps per root (a guard; 2 are usual).
const MAX_NEWTON_STEPS: usize = 200;

/// The extremes of g = |w(θP)|² seen over the θP limit, and where: the inner and outer radii.
#[derive(Debug, Clone, Copy)]
struct GExtremes {
    /// (g, θP) of the smallest g seen.
    min: (f64, f64),
    /// (g, θP) of the largest g seen.
    max: (f64, f64),
}

impl GExtremes {
    /// Nothing seen yet.
    const NONE: GExtremes = GExtremes { min: (f64::INFINITY, 0.0), max: (f64::NEG_INFINITY, 0.0) };

    /// Takes g at θP = `tp` into account.
    fn note(&mut self, tp: f64, g: f64) {
        if g < self.min.0 {
            self.min = (g, tp);
        }
        if g > self.max.0 {
            self.max = (g, tp);
        }
    }
}

impl SubChain {
    /// The sub-chain of a coupled chain with lengths `l`, and the unit (the longest phalanx).
    fn of(l: &[f64], k: f64) -> (SubChain, f64) {
        // Work in units of the longest phalanx, so that no square overflows or underflows
        // (the margin 10⁻¹² · G2 in the monotonicity test then covers the rounding of g′).
        let unit = l.iter().fold(0.0_f64, |a, &b| a.max(b));
        let at = |i: usize| l.get(i).map_or(0.0, |&x| x / unit);
        (SubChain { l: [at(0), at(1), at(2)], k }, unit)
    }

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

    /// The sub-chain at θP: two sine-cosine pairs (θP and kθP); the distal phalanx's
    /// direction (1+k)θP follows by the angle-sum formulas.
    fn at(&self, tp: f64) -> SubPose {
        let (sin, cos) = tp.sin_cos();
        let (sin_k, cos_k) = (self.k * tp).sin_cos();
        self.complete(tp, cos, sin, cos_k, sin_k)
    }

    fn complete(&self, tp: f64, cos: f64, sin: f64, cos_k: f64, sin_k: f64) -> SubPose {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        let cos_distal = cos * cos_k - sin * sin_k;
        let sin_distal = sin * cos_k + cos * sin_k;
        let g = l1 * l1 + l2 * l2 + l3 * l3 + 2.0 * l1 * l2 * cos + 2.0 * l1 * l3 * cos_distal + 2.0 * l2 * l3 * cos_k;
        let dg = -2.0 * l1 * l2 * sin - 2.0 * l1 * l3 * (1.0 + k) * sin_distal - 2.0 * l2 * l3 * k * sin_k;
        let d2g =
            -2.0 * l1 * l2 * cos - 2.0 * l1 * l3 * (1.0 + k) * (1.0 + k) * cos_distal - 2.0 * l2 * l3 * k * k * cos_k;
        SubPose { tp, cos, sin, cos_k, sin_k, cos_distal, sin_distal, g, dg, d2g }
    }

    /// The sub-chain at `pose.tp − s` for a correction |s|·max(1, |k|) ≤ [`EXACT_TURN`]:
    /// the phalanx directions turned by −s and −k·s, which is exact (see [`EXACT_TURN`]).
    fn turned(&self, pose: &SubPose, s: f64) -> SubPose {
        let ks = self.k * s;
        let (cos, sin) = (pose.cos + s * pose.sin, pose.sin - s * pose.cos);
        let (cos_k, sin_k) = (pose.cos_k + ks * pose.sin_k, pose.sin_k - ks * pose.cos_k);
        self.complete(pose.tp - s, cos, sin, cos_k, sin_k)
    }

    /// The sub-chain's tip w(θP) from a prepared pose.
    fn tip(&self, pose: &SubPose) -> Vector2<f64> {
        let [l1, l2, l3] = self.l;
        Vector2::new(l1 + l2 * pose.cos + l3 * pose.cos_distal, l2 * pose.sin + l3 * pose.sin_distal)
    }

    /// Which limit holds an extreme of g found at θP = `tp`: at an end of the θP interval
    /// `tp_limit` where g still changes, the limit of that end, the PIP's own (`pip`) or the
    /// DIP's divided by k (when that is narrower); `None` inside the interval or where g is flat.
    fn extreme_held_by(&self, tp: f64, tp_limit: JointLimit, pip: JointLimit) -> Option<&'static str> {
        let at_end = tp == tp_limit.min || tp == tp_limit.max;
        let slope = self.dg(tp).abs() > 1e-9 * self.second_derivative_bound();
        let pip_end = tp == pip.min || tp == pip.max;
        (at_end && slope).then_some(if pip_end { "PIP" } else { "DIP" })
    }

    /// The bound on |g″| that makes the monotonicity test rigorous.
    fn second_derivative_bound(&self) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        2.0 * l1 * l2 + 2.0 * l1 * l3 * (1.0 + k) * (1.0 + k) + 2.0 * l2 * l3 * k * k
    }

    /// Splits [a, b] into cells on which g is monotone (`true`) or tiny critical cells (`false`).
    fn monotone_cells(&self, a: f64, b: f64) -> Vec<(f64, f64, bool)> {
        let mut out = Vec::new();
        self.split_into_cells(a, b, |l, r, monotone| {
            out.push((l, r, monotone));
            true
        });
        out
    }

    /// Hands the cells of [`monotone_cells`](Self::monotone_cells) to `cell`, left to right,
    /// until it returns false.
    fn split_into_cells(&self, a: f64, b: f64, mut cell: impl FnMut(f64, f64, bool) -> bool) {
        let bound = self.second_derivative_bound();
        let mut count = 0usize;
        let mut stack = vec![(a, b)];
        while let Some((l, r)) = stack.pop() {
            let h = r - l;
            let m = 0.5 * (l + r);
            let go_on = if count > MAX_CELLS {
                // Never reached for a physical chain (a few hundred cells); kept so that no
                // input can make the search run away. Leftover cells are treated as critical.
                cell(l, r, false)
            } else if self.dg(m).abs() > 0.5 * bound * h + 1e-12 * bound {
                cell(l, r, true)
            } else if h <= CRITICAL_CELL || m <= l || m >= r {
                // Also a cell that floating point cannot halve any more (|θP| beyond 10⁶ rad,
                // where one ulp exceeds the critical width): without this it would split forever.
                cell(l, r, false)
            } else {
                // Right half first, so that cells come off the stack left to right.
                stack.push((m, r));
                stack.push((l, m));
                continue;
            };
            count += 1;
            if !go_on {
                return;
            }
        }
    }

    /// The root of g = `r2` between two nodes of a monotone piece where g − r2 changes sign.
    ///
    /// The first guess solves the quintic Hermite interpolant of g through the two nodes
    /// (their g, g′ and g″; a few polynomial Newton steps, no trigonometry): its error in g is
    /// at most max|g⁽⁶⁾|·h⁶/46080 for nodes h apart, about 10⁻⁹ for h = 0.1 rad. Then
    /// Newton's method on g itself, kept inside the shrinking bracket (a step that would leave
    /// it is replaced by a bisection). It stops when the next correction s is so small that
    /// the point after it is exact to [`ROOT_ACCURACY`] (Newton's error after a step s is at
    /// most ½·max|g″|·s²/|g′|) and applying it is exact ([`EXACT_TURN`]): usually after one
    /// evaluation of g, two near a turning point of g.
    fn root_between(&self, a: &Node, b: &Node, r2: f64, bound: f64) -> SubPose {
        let (fa, fb) = (a.g - r2, b.g - r2);
        if fa == 0.0 {
            return self.at(a.tp);
        }
        if fb == 0.0 {
            return self.at(b.tp);
        }
        // The quintic p(t) = g(a + t·h) − r2 to order h⁶, in powers of t ∈ [0, 1].
        let h = b.tp - a.tp;
        let (d0, d1) = (h * a.dg, h * b.dg);
        let (s0, s1) = (h * h * a.d2g, h * h * b.d2g);
        let (c0, c1, c2) = (fa, d0, 0.5 * s0);
        let c3 = 10.0 * (fb - fa) - 6.0 * d0 - 4.0 * d1 - 1.5 * s0 + 0.5 * s1;
        let c4 = 15.0 * (fa - fb) + 8.0 * d0 + 7.0 * d1 + 1.5 * s0 - s1;
        let c5 = 6.0 * (fb - fa) - 3.0 * d0 - 3.0 * d1 - 0.5 * s0 + 0.5 * s1;
        let mut t = fa / (fa - fb);
        for _ in 0..8 {
            let p = ((((c5 * t + c4) * t + c3) * t + c2) * t + c1) * t + c0;
            let dp = (((5.0 * c5 * t + 4.0 * c4) * t + 3.0 * c3) * t + 2.0 * c2) * t + c1;
            let next = (t - p / dp).clamp(0.0, 1.0);
            if !next.is_finite() {
                break;
            }
            // Newton's next error is about 0.2·Δt² here: 10⁻¹³ in t, 10⁻¹⁴ rad.
            let done = (next - t).abs() <= 1e-6;
            t = next;
            if done {
                break;
            }
        }
        let (mut lo, mut hi, mut f_lo) = (a.tp, b.tp, fa);
        let mut pose = self.at((a.tp + t * h).clamp(lo, hi));
        for _ in 0..MAX_NEWTON_STEPS {
            let f = pose.g - r2;
            if f == 0.0 {
                return pose;
            }
            if (f < 0.0) == (f_lo < 0.0) {
                (lo, f_lo) = (pose.tp, f);
            } else {
                hi = pose.tp;
            }
            let s = f / pose.dg;
            let next = pose.tp - s;
            let inside = next >= lo && next <= hi;
            if inside
                && s.abs() * self.k.abs().max(1.0) <= EXACT_TURN
                && 0.5 * bound * s * s <= ROOT_ACCURACY * pose.dg.abs()
            {
                return self.turned(&pose, s);
            }
            if hi - lo <= POLISH_WIDTH {
                return pose;
            }
            let next = if inside && next != pose.tp { next } else { 0.5 * (lo + hi) };
            pose = self.at(next);
        }
        pose
    }
}

/// Most pieces (monotone stretches of g and tiny critical cells) a reach profile holds.
const PROFILE_PIECES: usize = 8;
/// Most nodes (θP with g and g′) a reach profile holds.
const PROFILE_NODES: usize = 24;

/// One sample of the squared reach: θP, g(θP), g′(θP) and g″(θP).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Node {
    tp: f64,
    g: f64,
    dg: f64,
    d2g: f64,
}

/// A stretch of θP between two nodes: either g is strictly monotone on it (then every node
/// in between is a sample for the first guesses), or it is a critical cell narrower than
/// [`CRITICAL_CELL`] around a turning point of g (then `mid_g` is g at its midpoint).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Piece {
    first: u8,
    last: u8,
    critical: bool,
    mid_g: f64,
}

/// The coupled finger's squared reach g(θP) = |w(θP)|² over the θP limit, prepared once per
/// chain: where g turns (the split of [`SubChain::monotone_cells`], adjacent monotone cells
/// merged), samples of g and g′ along each monotone piece, and the inner and outer radii.
///
/// None of it depends on the target, so a solve only looks up the pieces whose ends straddle
/// |p|², and polishes one root in each.
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct ReachProfile {
    sub: SubChain,
    unit: f64,
    nodes: [Node; PROFILE_NODES],
    node_count: u8,
    pieces: [Piece; PROFILE_PIECES],
    piece_count: u8,
    /// r_min (mm) and the joint whose limit holds it.
    inner: (f64, Option<&'static str>),
    /// r_max (mm) and the joint whose limit holds it.
    outer: (f64, Option<&'static str>),
}

impl fmt::Debug for ReachProfile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ReachProfile")
            .field("pieces", &self.piece_count)
            .field("nodes", &self.node_count)
            .field("r_min", &self.inner)
            .field("r_max", &self.outer)
            .finish()
    }
}

impl ReachProfile {
    /// The profile of a coupled chain; None for the free model, and for a coupled chain whose g
    /// turns too often over the θP limit to fit (its solves then split the limit each time).
    pub(crate) fn of(chain: &Chain) -> Option<ReachProfile> {
        let Model::Coupled { ratio: k } = chain.model() else { return None };
        let (sub, unit) = SubChain::of(chain.lengths(), k);
        let tp_limit = *chain.variable_limits().get(1)?;
        // Runs of monotone cells in the same direction are one monotone piece.
        // Adjacent critical cells (either side of a turning point the split hit exactly) are
        // one critical piece, at most twice the critical width. The split stops as soon as
        // there are too many pieces, so that a chain whose g turns over and over costs no more
        // to build than one that fits.
        let mut runs: Vec<(f64, f64, bool, bool)> = Vec::new();
        sub.split_into_cells(tp_limit.min, tp_limit.max, |a, b, monotone| {
            let rising = monotone && sub.dg(0.5 * (a + b)) > 0.0;
            match runs.last_mut() {
                Some(run) if run.1 == a && monotone && !run.2 && run.3 == rising => run.1 = b,
                Some(run) if run.1 == a && !monotone && run.2 && b - run.0 <= 2.0 * CRITICAL_CELL => run.1 = b,
                _ => runs.push((a, b, !monotone, rising)),
            }
            runs.len() <= PROFILE_PIECES
        });
        if runs.len() > PROFILE_PIECES {
            return None;
        }
        // Share the nodes among the monotone pieces by their widths.
        let monotone_width: f64 = runs.iter().filter(|r| !r.2).map(|r| r.1 - r.0).sum();
        let spare = PROFILE_NODES.checked_sub(1 + runs.len()).filter(|&n| n > 0)? as f64;
        let spacing = monotone_width / spare;
        let zero = Node { tp: 0.0, g: 0.0, dg: 0.0, d2g: 0.0 };
        let mut profile = ReachProfile {
            sub,
            unit,
            nodes: [zero; PROFILE_NODES],
            node_count: 0,
            pieces: [Piece { first: 0, last: 0, critical: false, mid_g: 0.0 }; PROFILE_PIECES],
            piece_count: 0,
            inner: (0.0, None),
            outer: (0.0, None),
        };
        let node = |tp: f64| {
            let p = sub.at(tp);
            Node { tp, g: p.g, dg: p.dg, d2g: p.d2g }
        };
        let mut count = 0usize;
        let mut add = |nodes: &mut [Node; PROFILE_NODES], n: Node| -> Option<u8> {
            *nodes.get_mut(count)? = n;
            count += 1;
            u8::try_from(count - 1).ok()
        };
        let mut first_node = None;
        for (i, &(a, b, critical, _)) in runs.iter().enumerate() {
            // Pieces tile the limit: a piece's first node is the previous piece's last.
            let first = match first_node {
                Some(f) => f,
                None => add(&mut profile.nodes, node(a))?,
            };
            let intervals = if critical || spacing.is_nan() || spacing <= 0.0 {
                1
            } else {
                (((b - a) / spacing).ceil() as usize).clamp(1, PROFILE_NODES)
            };
            for j in 1..intervals {
                add(&mut profile.nodes, node(a + (b - a) * j as f64 / intervals as f64))?;
            }
            let last = add(&mut profile.nodes, node(b))?;
            first_node = Some(last);
            let mid_g = if critical { sub.at(0.5 * (a + b)).g } else { 0.0 };
            *profile.pieces.get_mut(i)? = Piece { first, last, critical, mid_g };
        }
        profile.node_count = u8::try_from(count).ok()?;
        profile.piece_count = u8::try_from(runs.len()).ok()?;
        let mut extremes = GExtremes::NONE;
        for piece in profile.pieces() {
            let (a, b) = (profile.nodes[usize::from(piece.first)], profile.nodes[usize::from(piece.last)]);
            extremes.note(a.tp, a.g);
            if piece.critical {
                extremes.note(0.5 * (a.tp + b.tp), piece.mid_g);
            }
            extremes.note(b.tp, b.g);
        }
        let pip = *chain.limits().get(1)?;
        let (g_min, g_max) = (extremes.min, extremes.max);
        profile.inner = (unit * g_min.0.max(0.0).sqrt(), sub.extreme_held_by(g_min.1, tp_limit, pip));
        profile.outer = (unit * g_max.0.max(0.0).sqrt(), sub.extreme_held_by(g_max.1, tp_limit, pip));
        Some(profile)
    }

    fn pieces(&self) -> &[Piece] {
        &self.pieces[..usize::from(self.piece_count)]
    }

    fn nodes(&self) -> &[Node] {
        &self.nodes[..usize::from(self.node_count)]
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
    /// use finger_ik_kinematics::{Chain, Finger, Model};
    /// use nalgebra::Point2;
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let exact = index.solve_closed(Point2::new(12.0, -18.0), None).unwrap();
    /// assert!(exact.solutions.iter().any(|s| (s.q.x + 0.1439013).abs() < 1e-3 && (s.q.y + 2.03578803).abs() < 1e-3));
    /// ```
    pub fn solve_closed(&self, target: Point2<f64>, tip_angle: Option<f64>) -> Result<ClosedForm, InputError> {
        super::solver::validate_target(target)?;
        match (self.model(), self.joint_count(), tip_angle) {
            (Model::Coupled { ratio }, _, None) => Ok(match self.reach_profile() {
                Some(profile) => self.closed_coupled(target, ratio, profile),
                None => self.closed_coupled_by_cells(target, ratio),
            }),
            (Model::Free, 2, None) => Ok(self.closed_two_link(target)),
            (Model::Free, 3, Some(phi)) if phi.is_finite() => Ok(self.closed_with_tip_angle(target, phi)),
            (Model::Free, 3, Some(phi)) => Err(InputError::TipAngleNotFinite { value: phi }),
            (Model::Free, _, None) => Err(InputError::TipAngleRequired),
            (model, joints, Some(_)) => Err(InputError::TipAngleNotApplicable { model: model.name(), joints }),
        }
    }

    /// (a) The coupled model with its prepared [`ReachProfile`]: in each monotone piece of g
    /// whose ends straddle |p|², the one root (found between two of its nodes); in each
    /// critical cell a sign change or a tangency; then θM. The same roots, by the same rules,
    /// as [`closed_coupled_by_cells`](Self::closed_coupled_by_cells), which splits the limit
    /// into cells at every solve.
    fn closed_coupled(&self, target: Point2<f64>, k: f64, profile: &ReachProfile) -> ClosedForm {
        let sub = &profile.sub;
        let unit = profile.unit;
        let distance = length(target.x, target.y);
        let r = distance / unit;
        let r2 = r * r;
        let reach: f64 = sub.l.iter().sum();
        let tangency = 1e-13 * reach * reach;
        let bound = sub.second_derivative_bound();
        let nodes = profile.nodes();
        let tp_limit = self.variable_limits()[1];
        // The target in units of the longest phalanx (moderate whenever there is a root).
        let p = target.coords / unit;
        let mut collector = Collector::new(self, target);
        // The roots arrive sorted by θP: the lower end of the limit, then piece by piece left
        // to right, then the upper end. Near a tangency rounding noise can split one root into
        // several, a few 10⁻⁸ rad apart: a root with g − |p|² within rounding between it and
        // the previous one kept is the same root.
        let mut kept: Option<f64> = None;
        let mut root = |tp: f64, pose: Option<SubPose>| {
            if let Some(before) = kept
                && ((tp - before).abs() < SAME_SOLUTION || (sub.at(0.5 * (tp + before)).g - r2).abs() <= tangency)
            {
                return;
            }
            kept = Some(tp);
            let tp = tp_limit.clamp(tp);
            let pose = match pose {
                Some(pose) if pose.tp == tp => pose,
                _ => sub.at(tp),
            };
            let w = sub.tip(&pose);
            // θM turns w onto p: the angle from w to p, atan2(w × p, w · p). At p = 0 with
            // w = 0 every θM works; MCP's angle nearest 0 stands for them all.
            let (cross, dot) = (w.x * p.y - w.y * p.x, w.x * p.x + w.y * p.y);
            let theta_m = if distance == 0.0 && w.x == 0.0 && w.y == 0.0 { 0.0 } else { cross.atan2(dot) };
            // Forward kinematics of the fitted pose: the sub-chain w(θP) (its phalanx
            // directions are those of `pose`) turned about M by θM, whose cosine and sine are
            // dot/ρ and cross/ρ (ρ = |w|·|p|) when θM is the angle just computed.
            let rho = length(cross, dot);
            let tip = |q: &JointAngles| {
                if q.x == theta_m && q.y == pose.tp && q.z == k * pose.tp && rho > 0.0 && rho.is_finite() {
                    let (c, s) = (dot / rho, cross / rho);
                    Point2::new(unit * (c * w.x - s * w.y), unit * (s * w.x + c * w.y))
                } else {
                    self.tip(q)
                }
            };
            collector.offer_with_tip([theta_m, tp, k * tp], [true, false, false], tip);
        };
        // Each root lies in exactly one piece where the sign of g − |p|² changes (a zero
        // counts as positive); a tangency (no sign change) can only sit in a critical cell or
        // at an end of the θP limit, where it is accepted within rounding.
        if let Some(end) = nodes.first()
            && (end.g - r2).abs() <= tangency
        {
            root(end.tp, None);
        }
        for piece in profile.pieces() {
            let (first, last) = (usize::from(piece.first), usize::from(piece.last));
            let (Some(a), Some(b)) = (nodes.get(first), nodes.get(last)) else { continue };
            let (fa, fb) = (a.g - r2, b.g - r2);
            if (fa < 0.0) != (fb < 0.0) {
                if piece.critical {
                    root(bisect_bracket(|tp| sub.at(tp).g - r2, a.tp, b.tp, fa, fb), None);
                } else {
                    // The two neighbouring nodes between which the sign changes, by bisection
                    // of the node list (g − |p|² keeps the sign of `fa` at `lo`, not at `hi`).
                    let (mut lo, mut hi) = (first, last);
                    while hi - lo > 1 {
                        let mid = (lo + hi) / 2;
                        if (nodes[mid].g - r2 < 0.0) == (fa < 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    let pose = sub.root_between(&nodes[lo], &nodes[hi], r2, bound);
                    root(pose.tp, Some(pose));
                }
            } else if piece.critical && (piece.mid_g - r2).abs() <= tangency {
                root(0.5 * (a.tp + b.tp), None);
            }
        }
        if let Some(end) = nodes.last()
            && (end.g - r2).abs() <= tangency
        {
            root(end.tp, None);
        }
        let (inner, outer) = (profile.inner, profile.outer);
        collector.finish(|| {
            if distance > outer.0 {
                Unreachable::BeyondReach { distance, r_max: outer.0, set_by: outer.1 }
            } else {
                Unreachable::InsideInnerRadius { distance, r_min: inner.0, set_by: inner.1 }
            }
        })
    }

    /// (a) The coupled model without a prepared profile (g turns too often over the θP limit
    /// to keep): roots of |w(θP)| = |p| over the θP limits, cell by cell, then θM.
    fn closed_coupled_by_cells(&self, target: Point2<f64>, k: f64) -> ClosedForm {
        let (sub, unit) = SubChain::of(self.lengths(), k);
        let tp_limit = self.variable_limits()[1];
        let distance = target.x.hypot(target.y);
        let r = distance / unit;
        let r2 = r * r;
        let reach: f64 = sub.l.iter().sum();
        let tangency = 1e-13 * reach * reach;
        let f = |tp: f64| sub.g(tp) - r2;
        let mut roots: Vec<f64> = Vec::new();
        let mut extremes = GExtremes::NONE;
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
            extremes.note(a, ga);
            extremes.note(b, gb);
            if (fa < 0.0) != (fb < 0.0) {
                roots.push(bisect_bracket(f, a, b, fa, fb));
            } else if !monotone {
                let m = 0.5 * (a + b);
                let gm = sub.g(m);
                extremes.note(m, gm);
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
        let (g_min, g_max) = (extremes.min, extremes.max);
        let (r_min, r_max) = (unit * g_min.0.max(0.0).sqrt(), unit * g_max.0.max(0.0).sqrt());
        let pip = self.limits()[1];
        let otherwise = if distance > r_max {
            Unreachable::BeyondReach { distance, r_max, set_by: sub.extreme_held_by(g_max.1, tp_limit, pip) }
        } else {
            Unreachable::InsideInnerRadius { distance, r_min, set_by: sub.extreme_held_by(g_min.1, tp_limit, pip) }
        };
        collector.finish(|| otherwise)
    }

    /// The two-link law of cosines for a link of length `l1` then one of length `l2` whose
    /// end must be at `at`: the elbow (joint-2) bend, or None when |at| is out of reach.
    fn elbow(l1: f64, l2: f64, at: Vector2<f64>) -> Option<Elbow> {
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
        // At the full stretch (bend 0) or fold (bend π = −π) there is one branch, not two.
        let branches = if c.abs() == 1.0 { 1 } else { 2 };
        Some(Elbow { a, b, at: at / unit, cos: c, sin: ((1.0 - c) * (1.0 + c)).sqrt(), bend: c.acos(), branches })
    }

    /// (b) The free 3-joint finger with the distal phalanx at angle φ.
    fn closed_with_tip_angle(&self, target: Point2<f64>, phi: f64) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2, l3) = (l[0], l[1], l[2]);
        // Only φ modulo 2π matters; reducing it first keeps θD = φ − θM − θP exact in floating
        // point however many turns φ was given with (within one turn it is exact as given).
        let phi = if phi.abs() <= TAU {
            phi
        } else {
            let reduced = phi.rem_euclid(TAU);
            if reduced > PI { reduced - TAU } else { reduced }
        };
        let distal = e(phi);
        let wrist = target.coords - l3 * distal;
        let elbow = Self::elbow(l1, l2, wrist);
        let otherwise = || {
            let distance = target.x.hypot(target.y);
            if distance > self.total_length() {
                Unreachable::BeyondReach { distance, r_max: self.total_length(), set_by: None }
            } else {
                Unreachable::WristOutOfReach {
                    wrist: Point2::from(wrist),
                    distance: wrist.x.hypot(wrist.y),
                    inner: (l1 - l2).abs(),
                    outer: l1 + l2,
                }
            }
        };
        let offer_all = |collector: &mut Collector, only_fitting: bool| {
            if let Some(elbow) = &elbow {
                for tp in elbow.angles() {
                    // A branch whose PIP angle cannot fit its limit only matters for the reason.
                    if only_fitting && wrap_into(tp, &self.limits()[1]).is_err() {
                        continue;
                    }
                    let (tm, directions) = elbow.shoulder(tp);
                    let raw = [tm, tp, phi - tm - tp];
                    // Forward kinematics of the fitted pose, L1·e(θM) + L2·e(θM + θP) +
                    // L3·e(φ), with the directions the construction already has when the
                    // fitted angles are the raw ones.
                    let tip = |q: &JointAngles| match directions {
                        Some([d1, d2]) if q.as_slice() == raw => Point2::from(l1 * d1 + l2 * d2 + l3 * distal),
                        _ => self.tip(q),
                    };
                    collector.offer_with_tip(raw, [true; 3], tip);
                }
            }
        };
        let collector = Collector::fitting_first(self, target, offer_all);
        collector.finish(otherwise)
    }

    /// (c) The two-joint thumb: the law of cosines.
    fn closed_two_link(&self, target: Point2<f64>) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2) = (l[0], l[1]);
        let elbow = Self::elbow(l1, l2, target.coords);
        let ip = self.limits()[1];
        let offer_all = |collector: &mut Collector, only_fitting: bool| {
            if let Some(elbow) = &elbow {
                for ti in elbow.angles() {
                    // A branch whose IP angle cannot fit its limit only matters for the reason.
                    if only_fitting && wrap_into(ti, &ip).is_err() {
                        continue;
                    }
                    let (tm, directions) = elbow.shoulder(ti);
                    let raw = [tm, ti, 0.0];
                    // Forward kinematics of the fitted pose, L1·e(θM) + L2·e(θM + θI), with
                    // the directions the construction already has when the fitted angles are
                    // the raw ones.
                    let tip = |q: &JointAngles| match directions {
                        Some([d1, d2]) if q.as_slice() == raw => Point2::from(l1 * d1 + l2 * d2),
                        _ => self.tip(q),
                    };
                    collector.offer_with_tip(raw, [true; 3], tip);
                }
            }
        };
        let collector = Collector::fitting_first(self, target, offer_all);
        // The reach with the IP limit: r(θI)² = L1² + L2² + 2·L1·L2·cos θI over the limit;
        // the reason when there is no pose, and whether the distance is outside [r_min, r_max].
        let radial = || {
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
            (otherwise, !(r_min..=r_max).contains(&distance))
        };
        let mut form = collector.finish(|| radial().0);
        // A branch whose IP angle breaks its limit means the distance is outside the reach of
        // the IP limit: say so in terms of radii, which is what a student can see.
        if let Some(Unreachable::JointLimit { joint: "IP", .. }) = form.reason {
            let (otherwise, outside) = radial();
            if outside {
                form.reason = Some(otherwise);
            }
        }
        form
    }
}

/// The law of cosines solved for a two-link arm, in units of the longer link: the elbow's
/// cosine and sine (sin ≥ 0: the branch with a positive bend) and the bend itself.
struct Elbow {
    a: f64,
    b: f64,
    at: Vector2<f64>,
    cos: f64,
    sin: f64,
    bend: f64,
    branches: usize,
}

impl Elbow {
    /// The elbow angles, the positive bend first (one at the full stretch or fold).
    fn angles(&self) -> impl Iterator<Item = f64> + '_ {
        [self.bend, -self.bend].into_iter().take(self.branches)
    }

    /// The shoulder (joint-1) angle for the elbow angle `t2` (one of [`angles`](Self::angles)):
    /// the angle from the arm's reach vector v = (a + b·cos t2, b·sin t2), pointed along the
    /// first link, to the target, atan2(v × at, v · at).
    ///
    /// With it the directions of both links, e(t1) = (v · at, v × at)/ρ (ρ = |v|·|at|) and
    /// e(t1 + t2) by the angle-sum formulas, or None when ρ is 0 (the arm folded onto its base).
    fn shoulder(&self, t2: f64) -> (f64, Option<[Vector2<f64>; 2]>) {
        let sin = if t2 < 0.0 { -self.sin } else { self.sin };
        let v = Vector2::new(self.a + self.b * self.cos, self.b * sin);
        let (cross, dot) = (v.x * self.at.y - v.y * self.at.x, v.x * self.at.x + v.y * self.at.y);
        let rho = length(cross, dot);
        let directions = (rho > 0.0 && rho.is_finite()).then(|| {
            let (c1, s1) = (dot / rho, cross / rho);
            [Vector2::new(c1, s1), Vector2::new(c1 * self.cos - s1 * sin, s1 * self.cos + c1 * sin)]
        });
        (cross.atan2(dot), directions)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{FRAC_PI_2, PI};

    use super::*;
    use crate::{ChainSpec, Finger, MAX_COUPLING_RATIO, MAX_LIMIT_RAD, SplitMix64};

    /// Asserts that two closed forms of the same target agree: the same poses (within
    /// 10⁻⁹ rad) and the same reason, with radii and excesses within 10⁻⁹.
    fn assert_same(a: &ClosedForm, b: &ClosedForm, what: &str) {
        assert_eq!(a.solutions.len(), b.solutions.len(), "{what}: {a:?} vs {b:?}");
        for (x, y) in a.solutions.iter().zip(&b.solutions) {
            assert!(joint_jump(&x.q, &y.q) < 1e-9, "{what}: {:?} vs {:?}", x.q, y.q);
            assert!(x.residual < 1e-9 && y.residual < 1e-9, "{what}: residuals {} {}", x.residual, y.residual);
        }
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
        match (a.reason, b.reason) {
            (None, None) => {}
            (
                Some(Unreachable::BeyondReach { distance: d1, r_max: r1, set_by: s1 }),
                Some(Unreachable::BeyondReach { distance: d2, r_max: r2, set_by: s2 }),
            )
            | (
                Some(Unreachable::InsideInnerRadius { distance: d1, r_min: r1, set_by: s1 }),
                Some(Unreachable::InsideInnerRadius { distance: d2, r_min: r2, set_by: s2 }),
            ) => assert!(close(d1, d2) && close(r1, r2) && s1 == s2, "{what}: {a:?} vs {b:?}"),
            (
                Some(Unreachable::JointLimit { joint: j1, excess: e1, candidates: c1, .. }),
                Some(Unreachable::JointLimit { joint: j2, excess: e2, candidates: c2, .. }),
            ) => assert!(j1 == j2 && close(e1, e2) && c1 == c2, "{what}: {a:?} vs {b:?}"),
            (x, y) => panic!("{what}: reasons differ, {x:?} vs {y:?}"),
        }
    }

    /// The prepared reach profile (one root per monotone piece, polished by Newton's method
    /// from an interpolated guess) gives exactly what splitting the θP limit into cells at
    /// every solve gives (the bisection of the original method), for every finger, several
    /// coupling ratios, the default and wide limits, reachable targets and targets anywhere.
    #[test]
    fn the_reach_profile_agrees_with_the_cell_split() {
        let mut rng = SplitMix64::new(41);
        let mut profiled = 0;
        for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
            for ratio in [2.0 / 3.0, 0.3, 1.0, 1.5, -0.5] {
                for wide in [false, true] {
                    let mut spec = ChainSpec::finger(finger, Model::Coupled { ratio });
                    if wide {
                        spec.limits = vec![
                            JointLimit { min: -FRAC_PI_2, max: FRAC_PI_2 },
                            JointLimit { min: -PI, max: PI },
                            JointLimit { min: -PI, max: PI },
                        ];
                    }
                    let Ok(chain) = spec.build() else { continue };
                    let Some(profile) = chain.reach_profile() else { continue };
                    profiled += 1;
                    let reach = chain.total_length();
                    for case in 0..400 {
                        let target = if case % 2 == 0 {
                            Point2::new(rng.uniform(-reach, reach), rng.uniform(-reach, reach))
                        } else {
                            crate::random_reachable_target(&chain, &mut rng).1
                        };
                        let fast = chain.closed_coupled(target, ratio, profile);
                        let cells = chain.closed_coupled_by_cells(target, ratio);
                        assert_same(&fast, &cells, &format!("{finger:?} k={ratio} wide={wide} at {target:?}"));
                    }
                }
            }
        }
        // Every catalogue finger with the default limits has a profile, for every ratio tried.
        assert!(profiled >= 20, "only {profiled} chains had a profile");
    }

    /// The catalogue's coupled chains all get a profile with a handful of pieces; a chain whose
    /// g turns too often (θP over ±20 rad, or ±10⁶) gets none and is still solved, by the cell
    /// split.
    #[test]
    fn profiles_exist_for_the_catalogue_and_not_for_a_wildly_turning_chain() {
        for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
            let chain = Chain::finger(finger, Model::REPORT_COUPLED).expect("valid");
            let profile = chain.reach_profile().expect("a catalogue finger has a profile");
            assert!(profile.pieces().len() <= 3, "{finger:?}: {profile:?}");
            assert!(profile.nodes().len() >= 16, "{finger:?}: {profile:?}");
            assert!(Chain::finger(finger, Model::Free).expect("valid").reach_profile().is_none());
        }
        // A ratio of 100 over full-turn limits: θD = 100·θP sweeps ±2π while θP moves ±0.063
        // rad, and g turns more often than the profile holds.
        let mut spec = ChainSpec::finger(Finger::Index, Model::Coupled { ratio: MAX_COUPLING_RATIO });
        let turn = JointLimit { min: -MAX_LIMIT_RAD, max: MAX_LIMIT_RAD };
        spec.limits = vec![JointLimit { min: -FRAC_PI_2, max: FRAC_PI_2 }, turn, turn];
        let chain = spec.build().expect("valid");
        assert!(chain.reach_profile().is_none());
        // θP over ±10⁶ rad, where floating point cannot halve a cell down to the critical
        // width, once made the split run forever; such limits are refused since (±360°).
        let mut huge = spec.clone();
        huge.limits[1] = JointLimit { min: -1e6, max: 1e6 };
        assert!(huge.build().is_err());
        let q = chain.joint_angles(&Variables::new(0.4, -0.05, 0.0));
        let form = chain.solve_closed(chain.tip(&q), None).expect("valid");
        assert!(form.solutions.iter().any(|s| joint_jump(&s.q, &q) < 1e-7), "{form:?}");
        for s in &form.solutions {
            assert!((chain.tip(&s.q) - chain.tip(&q)).norm() < 1e-9 && chain.within_limits(&s.q, 0.0));
        }
    }
}
