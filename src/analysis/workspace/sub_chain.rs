//! The sub-chain beyond the MCP joint: where the fingertip would be with θM = 0,
//! w = (L1, 0) + L2·e(θP) + L3·e(θP + θD).
//!
//! Free three-joint finger: w covers a region of the plane, bounded by circles (one joint
//! turning while the other is held at a limit, straight or folded) — [`SubCircle`].
//! Coupled model (θD = k·θP) and the thumb: w runs along one curve w(t), θP = t — [`SubCurve`],
//! on the kinematics package's rigorous split of |w|² into monotone runs, the same split the
//! closed form solves on.

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::JointRole;
use super::geometry::e;
use crate::kinematics::JointLimit;
use crate::kinematics::reach_profile::ReachProfile;
use crate::kinematics::sub_chain::SubChain;

/// A circle in the sub-chain plane traced by one joint while the others are held:
/// w = center + radius·e(t + phase) for the moving joint's angle t ∈ [lo, hi].
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SubCircle {
    /// The centre C of the circle (mm).
    pub(super) center: Vector2<f64>,
    /// Its radius ρ (mm).
    pub(super) radius: f64,
    /// Added to the moving joint's angle t, the direction of the radius: e(t + phase).
    pub(super) phase: f64,
    /// The moving joint's limit, lower end (rad).
    pub(super) lo: f64,
    /// The moving joint's limit, upper end (rad).
    pub(super) hi: f64,
    /// Which joint moves: 1 (PIP) or 2 (DIP).
    pub(super) moving: usize,
    /// The angle of the held joint.
    pub(super) held: f64,
    /// Role of the held joint.
    pub(super) held_role: JointRole,
    /// Precomputed: |C|, arg C, |C|² + ρ² and 2ρ|C| (for |w|² = |C|² + ρ² + 2ρ|C|cos(φ − arg C)).
    pub(super) cn: f64,
    pub(super) base: f64,
    pub(super) sum2: f64,
    pub(super) prod2: f64,
}

impl SubCircle {
    /// (θP, θD) at the moving joint's angle t.
    pub(super) fn joints(&self, t: f64) -> (f64, f64) {
        if self.moving == 1 { (t, self.held) } else { (self.held, t) }
    }
}

/// The candidate circles of the free sub-chain: the four edges of its (θP, θD) box and the
/// singular lines θD = 0 or π strictly inside the DIP limit.
pub(super) fn sub_circles(l: &[f64; 3], pip: (f64, f64), dip: (f64, f64)) -> Vec<SubCircle> {
    let mut out = Vec::new();
    let base = Vector2::new(l[0], 0.0);
    // PIP held, DIP moving: w = (L1,0) + L2 e(θP) + L3 e(θP + θD), a circle about the DIP joint.
    for (p, role) in [(pip.0, JointRole::AtMin), (pip.1, JointRole::AtMax)] {
        if role == JointRole::AtMax && pip.1 == pip.0 {
            continue;
        }
        out.push(SubCircle {
            center: base + l[1] * e(p),
            radius: l[2],
            phase: p,
            lo: dip.0,
            hi: dip.1,
            moving: 2,
            held: p,
            held_role: role,
            cn: 0.0,
            base: 0.0,
            sum2: 0.0,
            prod2: 0.0,
        });
    }
    // DIP held, PIP moving: w = (L1,0) + e(θP)·(L2 + L3 e(θD)), a circle about the PIP joint.
    let mut held = vec![(dip.0, JointRole::AtMin)];
    if dip.1 > dip.0 {
        held.push((dip.1, JointRole::AtMax));
    }
    let n0 = (dip.0 / PI).floor() as i64;
    for n in n0..=n0 + 3 {
        let a = n as f64 * PI;
        if a > dip.0 && a < dip.1 {
            held.push((a, if n % 2 == 0 { JointRole::Straight } else { JointRole::Folded }));
        }
    }
    for (d, role) in held {
        let u = Vector2::new(l[1], 0.0) + l[2] * e(d);
        out.push(SubCircle {
            center: base,
            radius: u.norm(),
            phase: u.y.atan2(u.x),
            lo: pip.0,
            hi: pip.1,
            moving: 1,
            held: d,
            held_role: role,
            cn: 0.0,
            base: 0.0,
            sum2: 0.0,
            prod2: 0.0,
        });
    }
    for c in &mut out {
        c.cn = c.center.norm();
        c.base = c.center.y.atan2(c.center.x);
        c.sum2 = c.cn * c.cn + c.radius * c.radius;
        c.prod2 = 2.0 * c.radius * c.cn;
    }
    out
}

/// The 1-D sub-chain curve w(t) = (L1,0) + L2 e(t) + L3 e((1+k)t).
pub(super) fn curve_w(l: &[f64; 3], k: f64, t: f64) -> Vector2<f64> {
    Vector2::new(l[0], 0.0) + l[1] * e(t) + l[2] * e((1.0 + k) * t)
}

/// The 1-D sub-chain of the coupled model (θD = k·θP) or the thumb (L3 = 0, k = 0): w(θP) for
/// θP in its limit, with the poses where |w| is extremal.
#[derive(Clone, PartialEq)]
pub(super) struct SubCurve {
    /// The sub-chain in units of the longest phalanx, `unit` mm.
    sub: SubChain,
    unit: f64,
    /// The θP limit.
    limit: JointLimit,
    /// The split prepared once, when |w|² has few enough monotone runs.
    profile: Option<ReachProfile>,
    /// The ends of the θP limit and every θP between where |w| turns (rad), in order.
    turning: Vec<f64>,
}

impl std::fmt::Debug for SubCurve {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SubCurve")
            .field("sub", &self.sub)
            .field("limit", &self.limit)
            .field("turning", &self.turning)
            .finish()
    }
}

impl SubCurve {
    /// The sub-chain of phalanx lengths `lengths` (mm) with θD = `k`·θP, θP in [lo, hi].
    pub(super) fn new(lengths: &[f64], k: f64, lo: f64, hi: f64) -> SubCurve {
        let (sub, unit) = SubChain::of(lengths, k);
        let limit = JointLimit { min: lo, max: hi };
        let mut turning = vec![lo];
        let mut after_critical = true;
        for run in sub.monotone_runs(lo, hi, usize::MAX).unwrap_or_default() {
            // A critical run is a tiny cell around a turning point; between two monotone runs
            // the turning point is their common end.
            if run.critical {
                turning.push(0.5 * (run.start + run.end));
            } else if !after_critical {
                turning.push(run.start);
            }
            after_critical = run.critical;
        }
        turning.push(hi);
        turning.dedup();
        let profile = ReachProfile::new(lengths, k, limit, limit);
        SubCurve { sub, unit, limit, profile, turning }
    }

    /// The ends of the θP limit and the θP between where |w| turns.
    pub(super) fn turning_points(&self) -> &[f64] {
        &self.turning
    }

    /// Calls `visit(θP)` for every θP with |w(θP)| = `r` (mm), in order; stops when `visit`
    /// returns true, and says whether it did.
    pub(super) fn at_radius(&self, r: f64, mut visit: impl FnMut(f64) -> bool) -> bool {
        let r2 = (r / self.unit) * (r / self.unit);
        let mut stopped = false;
        match &self.profile {
            Some(profile) => profile.roots(r2, |pose| {
                stopped = visit(pose.tp);
                !stopped
            }),
            None => {
                for tp in self.sub.roots_by_cells(self.limit, r2).roots {
                    if visit(tp) {
                        return true;
                    }
                }
            }
        }
        stopped
    }
}
