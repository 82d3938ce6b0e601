//! The coupled finger's sub-chain w(θP) beyond the MCP joint and its squared length g(θP).
//!
//! With θD = k·θP, rotating the whole finger by θM does not change the tip's distance from M,
//! so the tip is R(θM)·w(θP) with w(θP) = (L1, 0) + L2·e(θP) + L3·e((1+k)·θP),
//! e(a) = (cos a, sin a). The tip can be at distance r from M exactly where
//! g(θP) = |w(θP)|² = r² for some θP inside its limit: a 1-D equation. (The thumb's sub-chain
//! is the same curve with L3 = 0.) This module holds w, g and its derivatives, and a split of
//! the θP interval into pieces on which g is monotone that provably misses no root.
//!
//! ## Why the split misses no root
//!
//! g(θP) = L1² + L2² + L3² + 2L1L2·cos θP + 2L1L3·cos((1+k)θP) + 2L2L3·cos(kθP).
//! Its second derivative is bounded by G2 = 2L1L2 + 2L1L3·(1+k)² + 2L2L3·k². So on a cell of
//! width h with midpoint m, |g′(θ) − g′(m)| ≤ G2·h/2: if |g′(m)| > G2·h/2, g′ has no zero in the
//! cell and g is strictly monotone there. The cells are bisected until each either passes this
//! test or is narrower than 10⁻¹⁰ rad (a cell around a critical point of g). On a monotone
//! cell the equation g = r² has at most one root, bracketed exactly when g − r² changes
//! sign between the cell's ends. Inside a critical cell |g′| ≤ G2·h, so g varies by at most
//! G2·h² (about 10⁻¹⁹ in units of the longest phalanx, where the computation is done): a sign
//! change there is bisected like any other, and without one a root can only be a tangency (the
//! target on an extreme circle), accepted when |g − r²| is within rounding; so is a root at an
//! end of the θP limit. Rounding noise near a tangency can split one root into several 10⁻⁸
//! rad apart; neighbouring roots with g within rounding of r² between them are merged.
//!
//! Everything here is in units of the longest phalanx (see [`SubChain::of`]), so that no square
//! overflows or underflows.

use nalgebra::Vector2;

use super::joint_limit::JointLimit;
use super::roots::{Bracket, NewtonPoint, bisect, newton_in_bracket};

/// Cells narrower than this (rad) are not split further by the root search.
pub const CRITICAL_CELL: f64 = 1e-10;
/// The root search gives up splitting beyond this many cells (a guard, see
/// [`SubChain::split_into_cells`]).
const MAX_CELLS: usize = 100_000;
/// Bisection of a root of g = r² stops when the bracket is narrower than this (rad).
pub const POLISH_WIDTH: f64 = 1e-15;
/// Two roots of g = r² closer than this (rad) are the same root.
const SAME_ROOT: f64 = 1e-9;
/// A Newton correction below this (rad) is exact to apply to cosines and sines: for
/// |s| < 2⁻²⁷, cos s rounds to 1 and sin s to s in double precision, so turning by s is the
/// rotation (1, s) without any approximation.
const EXACT_TURN: f64 = 1.0 / 134_217_728.0;
/// The accuracy (rad) a root of g = r² is polished to by Newton's method, as the bisection's
/// [`POLISH_WIDTH`].
const ROOT_ACCURACY: f64 = 1e-16;
/// At most this many Newton or bisection steps per root (a guard; 2 are usual).
const MAX_NEWTON_STEPS: usize = 200;

/// The unit vector e(a) = (cos a, sin a).
pub(crate) fn e(angle: f64) -> Vector2<f64> {
    let (s, c) = angle.sin_cos();
    Vector2::new(c, s)
}

/// The coupled model's sub-chain and its squared length g(θP) = |w(θP)|², in units of the
/// longest phalanx.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubChain {
    l: [f64; 3],
    k: f64,
}

/// The sub-chain at one θP: the cosines and sines of θP, kθP and (1+k)θP (the directions of
/// the intermediate and distal phalanges relative to the proximal one), g, g′ and g″.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubPose {
    /// θP (rad).
    pub tp: f64,
    /// cos θP.
    pub cos: f64,
    /// sin θP.
    pub sin: f64,
    /// cos kθP.
    pub cos_k: f64,
    /// sin kθP.
    pub sin_k: f64,
    /// cos (1+k)θP.
    pub cos_distal: f64,
    /// sin (1+k)θP.
    pub sin_distal: f64,
    /// g(θP).
    pub g: f64,
    /// g′(θP).
    pub dg: f64,
    /// g″(θP).
    pub d2g: f64,
}

/// One sample of the squared reach: θP, g(θP), g′(θP) and g″(θP).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// θP (rad).
    pub tp: f64,
    /// g(θP).
    pub g: f64,
    /// g′(θP).
    pub dg: f64,
    /// g″(θP).
    pub d2g: f64,
}

/// The extremes of g = |w(θP)|² seen over the θP limit, and where: the inner and outer radii.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GExtremes {
    /// (g, θP) of the smallest g seen.
    pub min: (f64, f64),
    /// (g, θP) of the largest g seen.
    pub max: (f64, f64),
}

impl GExtremes {
    /// Nothing seen yet.
    pub const NONE: GExtremes = GExtremes { min: (f64::INFINITY, 0.0), max: (f64::NEG_INFINITY, 0.0) };

    /// Takes g at θP = `tp` into account.
    pub fn note(&mut self, tp: f64, g: f64) {
        if g < self.min.0 {
            self.min = (g, tp);
        }
        if g > self.max.0 {
            self.max = (g, tp);
        }
    }
}

/// A run of adjacent cells of the split: g strictly monotone in one direction over all of it,
/// or a critical cell (at most twice [`CRITICAL_CELL`] wide) around a turning point of g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    /// Where the run starts (rad).
    pub start: f64,
    /// Where it ends (rad).
    pub end: f64,
    /// Whether it is a critical cell rather than a monotone stretch.
    pub critical: bool,
    /// Whether g rises along it (false for critical cells).
    pub rising: bool,
}

/// The roots of g = r² over a θP limit found by [`SubChain::roots_by_cells`], with the
/// extremes of g seen on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct CellRoots {
    /// Every θP with g(θP) = r², sorted, put onto the limit, without duplicates.
    pub roots: Vec<f64>,
    /// The smallest and largest g at the cells' ends and critical midpoints.
    pub extremes: GExtremes,
}

impl NewtonPoint for SubPose {
    fn at(&self) -> f64 {
        self.tp
    }
    fn value(&self) -> f64 {
        self.g
    }
    fn slope(&self) -> f64 {
        self.dg
    }
}

/// A sub-chain pose with g shifted by r²: Newton's method on g − r².
struct Shifted(SubPose, f64);

impl NewtonPoint for Shifted {
    fn at(&self) -> f64 {
        self.0.tp
    }
    fn value(&self) -> f64 {
        self.0.g - self.1
    }
    fn slope(&self) -> f64 {
        self.0.dg
    }
}

impl SubChain {
    /// The sub-chain of a chain with phalanx lengths `l` (a missing third one is 0, as for the
    /// thumb) and coupling ratio k, and the unit (the longest phalanx, mm).
    pub fn of(l: &[f64], k: f64) -> (SubChain, f64) {
        // Work in units of the longest phalanx, so that no square overflows or underflows
        // (the margin 10⁻¹² · G2 in the monotonicity test then covers the rounding of g′).
        let unit = l.iter().fold(0.0_f64, |a, &b| a.max(b));
        let at = |i: usize| l.get(i).map_or(0.0, |&x| x / unit);
        (SubChain { l: [at(0), at(1), at(2)], k }, unit)
    }

    /// The phalanx lengths L1, L2, L3 in units of the longest (L3 = 0 for the thumb).
    pub fn lengths(&self) -> [f64; 3] {
        self.l
    }

    /// The coupling ratio k.
    pub fn ratio(&self) -> f64 {
        self.k
    }

    /// w(θP), the tip with θM = 0.
    pub fn w(&self, tp: f64) -> Vector2<f64> {
        Vector2::new(self.l[0], 0.0) + self.l[1] * e(tp) + self.l[2] * e((1.0 + self.k) * tp)
    }

    /// g(θP) = |w(θP)|², from three cosines.
    pub fn g(&self, tp: f64) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        l1 * l1
            + l2 * l2
            + l3 * l3
            + 2.0 * l1 * l2 * tp.cos()
            + 2.0 * l1 * l3 * ((1.0 + k) * tp).cos()
            + 2.0 * l2 * l3 * (k * tp).cos()
    }

    /// g′(θP), from three sines.
    pub fn dg(&self, tp: f64) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        -2.0 * l1 * l2 * tp.sin()
            - 2.0 * l1 * l3 * (1.0 + k) * ((1.0 + k) * tp).sin()
            - 2.0 * l2 * l3 * k * (k * tp).sin()
    }

    /// The rounding within which g = r² counts as a tangency (an extreme of g touching r²).
    pub fn tangency(&self) -> f64 {
        let reach: f64 = self.l.iter().sum();
        1e-13 * reach * reach
    }

    /// The sub-chain at θP: two sine-cosine pairs (θP and kθP); the distal phalanx's
    /// direction (1+k)θP follows by the angle-sum formulas.
    pub fn at(&self, tp: f64) -> SubPose {
        let (sin, cos) = tp.sin_cos();
        let (sin_k, cos_k) = (self.k * tp).sin_cos();
        self.complete(tp, cos, sin, cos_k, sin_k)
    }

    /// The sample of g at θP (see [`at`](Self::at)).
    pub fn node(&self, tp: f64) -> Node {
        let p = self.at(tp);
        Node { tp, g: p.g, dg: p.dg, d2g: p.d2g }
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
    pub fn tip(&self, pose: &SubPose) -> Vector2<f64> {
        let [l1, l2, l3] = self.l;
        Vector2::new(l1 + l2 * pose.cos + l3 * pose.cos_distal, l2 * pose.sin + l3 * pose.sin_distal)
    }

    /// Which limit holds an extreme of g found at θP = `tp`: at an end of the θP interval
    /// `tp_limit` where g still changes, the limit of that end, the PIP's own (`pip`) or the
    /// DIP's divided by k (when that is narrower); `None` inside the interval or where g is flat.
    pub fn extreme_held_by(&self, tp: f64, tp_limit: JointLimit, pip: JointLimit) -> Option<&'static str> {
        let at_end = tp == tp_limit.min || tp == tp_limit.max;
        let slope = self.dg(tp).abs() > 1e-9 * self.second_derivative_bound();
        let pip_end = tp == pip.min || tp == pip.max;
        (at_end && slope).then_some(if pip_end { "PIP" } else { "DIP" })
    }

    /// The bound G2 on |g″| that makes the monotonicity test rigorous.
    pub fn second_derivative_bound(&self) -> f64 {
        let [l1, l2, l3] = self.l;
        let k = self.k;
        2.0 * l1 * l2 + 2.0 * l1 * l3 * (1.0 + k) * (1.0 + k) + 2.0 * l2 * l3 * k * k
    }

    /// Splits [a, b] into cells on which g is monotone (`true`) or tiny critical cells (`false`).
    pub fn monotone_cells(&self, a: f64, b: f64) -> Vec<(f64, f64, bool)> {
        let mut out = Vec::new();
        self.split_into_cells(a, b, |l, r, monotone| {
            out.push((l, r, monotone));
            true
        });
        out
    }

    /// Hands the cells of [`monotone_cells`](Self::monotone_cells) to `cell`, left to right,
    /// until it returns false.
    pub fn split_into_cells(&self, a: f64, b: f64, mut cell: impl FnMut(f64, f64, bool) -> bool) {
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

    /// The split of [a, b] as runs: monotone cells in the same direction joined into one run,
    /// adjacent critical cells (either side of a turning point the split hit exactly) into one
    /// critical run. None when there are more than `most` runs: the split then stops at once,
    /// so a g that turns over and over costs no more than one that fits.
    pub fn monotone_runs(&self, a: f64, b: f64, most: usize) -> Option<Vec<Run>> {
        let mut runs: Vec<Run> = Vec::new();
        self.split_into_cells(a, b, |a, b, monotone| {
            let rising = monotone && self.dg(0.5 * (a + b)) > 0.0;
            match runs.last_mut() {
                Some(run) if run.end == a && monotone && !run.critical && run.rising == rising => run.end = b,
                Some(run) if run.end == a && !monotone && run.critical && b - run.start <= 2.0 * CRITICAL_CELL => {
                    run.end = b
                }
                _ => runs.push(Run { start: a, end: b, critical: !monotone, rising }),
            }
            runs.len() <= most
        });
        (runs.len() <= most).then_some(runs)
    }

    /// The root of g = `r2` between two nodes of a monotone piece where g − r2 changes sign.
    ///
    /// The first guess solves the quintic Hermite interpolant of g through the two nodes
    /// (their g, g′ and g″; a few polynomial Newton steps, no trigonometry): its error in g is
    /// at most max|g⁽⁶⁾|·h⁶/46080 for nodes h apart, about 10⁻⁹ for h = 0.1 rad. Then
    /// Newton's method on g itself, kept inside the shrinking bracket (a step that would leave
    /// it is replaced by a bisection). It stops when the next correction s is so small that
    /// the point after it is exact to [`ROOT_ACCURACY`] (Newton's error after a step s is at
    /// most ½·max|g″|·s²/|g′|, `bound` being max|g″|) and applying it is exact
    /// ([`EXACT_TURN`]): usually after one evaluation of g, two near a turning point of g.
    pub fn root_between(&self, a: &Node, b: &Node, r2: f64, bound: f64) -> SubPose {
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
        let (lo, hi) = (a.tp, b.tp);
        let bracket = Bracket { lo, hi, f_lo: fa, start: (a.tp + t * h).clamp(lo, hi) };
        let k = self.k;
        let last_step = |point: &Shifted, s: f64| {
            (s.abs() * k.abs().max(1.0) <= EXACT_TURN && 0.5 * bound * s * s <= ROOT_ACCURACY * point.0.dg.abs())
                .then(|| Shifted(self.turned(&point.0, s), r2))
        };
        newton_in_bracket(|tp| Shifted(self.at(tp), r2), bracket, last_step, POLISH_WIDTH, MAX_NEWTON_STEPS).0
    }

    /// Every θP in `tp_limit` with g(θP) = `r2`, splitting the limit into cells at this call
    /// (no prepared profile): a bisection to [`POLISH_WIDTH`] in each cell where g − r2 changes
    /// sign, tangencies in critical cells and at the limit's ends.
    pub fn roots_by_cells(&self, tp_limit: JointLimit, r2: f64) -> CellRoots {
        let tangency = self.tangency();
        let f = |tp: f64| self.g(tp) - r2;
        let mut roots: Vec<f64> = Vec::new();
        let mut extremes = GExtremes::NONE;
        // Each root lies in exactly one cell where the sign of g − r² changes (a zero counts
        // as positive); a tangency (no sign change) can only sit in a critical cell or at an
        // end of the θP limit, where it is accepted within rounding.
        // The cells tile the θP limit left to right: g at a cell's left end is usually g at
        // the previous cell's right end, evaluated once.
        let mut previous_end = (f64::NAN, 0.0);
        for (a, b, monotone) in self.monotone_cells(tp_limit.min, tp_limit.max) {
            let ga = if a == previous_end.0 { previous_end.1 } else { self.g(a) };
            let gb = self.g(b);
            previous_end = (b, gb);
            let (fa, fb) = (ga - r2, gb - r2);
            extremes.note(a, ga);
            extremes.note(b, gb);
            if (fa < 0.0) != (fb < 0.0) {
                roots.push(bisect(f, a, b, fa, fb, POLISH_WIDTH));
            } else if !monotone {
                let m = 0.5 * (a + b);
                let gm = self.g(m);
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
        // apart: two neighbouring roots with g − r² within rounding between them are one.
        roots.dedup_by(|later, kept| (*later - *kept).abs() < SAME_ROOT || f(0.5 * (*later + *kept)).abs() <= tangency);
        for tp in &mut roots {
            *tp = tp_limit.clamp(*tp);
        }
        CellRoots { roots, extremes }
    }

    /// Whether a root at `tp` is the one at `before` again (see [`SAME_ROOT`] and
    /// [`tangency`](Self::tangency)), judged from g at their midpoint by [`at`](Self::at).
    pub(crate) fn same_root(&self, tp: f64, before: f64, r2: f64) -> bool {
        (tp - before).abs() < SAME_ROOT || (self.at(0.5 * (tp + before)).g - r2).abs() <= self.tangency()
    }
}
