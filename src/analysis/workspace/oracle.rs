//! The exact membership test of the workspace (the "oracle"): a point p at distance r from M is
//! reachable exactly when some sub-chain point w with |w| = r has a polar angle ψ such that
//! arg p − ψ lies inside the MCP limit.

use std::f64::consts::PI;

use nalgebra::{Point2, Vector2};

use super::JointRole;
use super::geometry::e;
use super::sub_chain::{SubCircle, SubCurve, curve_w, sub_circles};
use crate::kinematics::angle::{into_range, one_turn};
use crate::kinematics::{Chain, JointAngles, Model};

/// Slack (rad) of the membership test's limit checks, so that a joint held exactly at a
/// limit (min = max) survives rounding.
const ROUNDING: f64 = 1e-12;

/// The reach of the sub-chain beyond MCP (θM = 0).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Reach {
    /// Free three-joint finger: a 2-D region of the plane, the image of the (θP, θD) box.
    Region { pip: (f64, f64), dip: (f64, f64), circles: Vec<SubCircle> },
    /// Coupled model (θD = k·θP) or the thumb (L3 = 0): a curve w(t), θP = t ∈ [lo, hi].
    Curve { k: f64, lo: f64, hi: f64, curve: Box<SubCurve> },
}

/// The exact membership test of the workspace and the data it needs.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Oracle {
    /// The phalanx lengths (mm), padded with zeros to three (the thumb has L3 = 0).
    pub(crate) l: [f64; 3],
    /// Number of hinge joints (3, or 2 for the thumb).
    pub(crate) joints: usize,
    /// The MCP limit, cut to one turn (rad).
    pub(crate) mcp: (f64, f64),
    /// Each joint's limit as given (rad); the thumb's third is (0, 0).
    joint_limits: [(f64, f64); 3],
    /// No sub-chain point is farther from M than this (the total length, plus rounding).
    reach_bound: f64,
    /// Where the sub-chain reaches.
    pub(super) reach: Reach,
    /// A pose inside the limits with the tip on M itself, if any.
    pub(super) origin: Option<JointAngles>,
}

impl Oracle {
    pub(crate) fn new(chain: &Chain) -> Oracle {
        let mut l = [0.0; 3];
        l[..chain.joint_count()].copy_from_slice(chain.lengths());
        let lim = chain.variable_limits();
        let mcp = one_turn(lim[0].min, lim[0].max);
        let reach = match (chain.model(), chain.joint_count()) {
            (Model::Free, 3) => {
                let pip = one_turn(lim[1].min, lim[1].max);
                let dip = one_turn(lim[2].min, lim[2].max);
                Reach::Region { pip, dip, circles: sub_circles(&l, pip, dip) }
            }
            (model, _) => {
                let k = match model {
                    Model::Coupled { ratio } => ratio,
                    Model::Free => 0.0,
                };
                let (lo, hi) = match model {
                    // The coupled θP range is not periodic in general; keep it as given.
                    Model::Coupled { .. } => (lim[1].min, lim[1].max),
                    Model::Free => one_turn(lim[1].min, lim[1].max),
                };
                Reach::Curve { k, lo, hi, curve: Box::new(SubCurve::new(chain.lengths(), k, lo, hi)) }
            }
        };
        let mut joint_limits = [(0.0, 0.0); 3];
        for (j, limit) in chain.limits().iter().enumerate() {
            joint_limits[j] = (limit.min, limit.max);
        }
        let reach_bound = (l[0] + l[1] + l[2]) * (1.0 + 1e-12);
        let mut oracle = Oracle { l, joints: chain.joint_count(), mcp, joint_limits, reach_bound, reach, origin: None };
        oracle.origin = oracle.sub_pose_at_origin().map(|(p, d)| JointAngles::new(mcp.0, p, d));
        oracle
    }

    /// The 1-D sub-chain's coupling k and θP range, if the reach is a curve.
    pub(crate) fn curve_params(&self) -> Option<(f64, f64, f64)> {
        match &self.reach {
            Reach::Region { .. } => None,
            Reach::Curve { k, lo, hi, .. } => Some((*k, *lo, *hi)),
        }
    }

    /// The sub-chain point for joint angles θP, θD (θM = 0).
    pub(super) fn w(&self, p: f64, d: f64) -> Vector2<f64> {
        Vector2::new(self.l[0], 0.0) + self.l[1] * e(p) + self.l[2] * e(p + d)
    }

    /// A sub-chain pose (θP, θD) inside the limits whose w is at the origin, if any.
    fn sub_pose_at_origin(&self) -> Option<(f64, f64)> {
        match &self.reach {
            Reach::Region { .. } => self.sub_pose(Vector2::zeros()),
            Reach::Curve { k, curve, .. } => {
                // |w| is smallest at a turning point or an end of the limit.
                let mut found = None;
                for &t in curve.turning_points() {
                    if curve_w(&self.l, *k, t).norm_squared() < 1e-18 {
                        found = Some((t, k * t));
                    }
                }
                found
            }
        }
    }

    /// Two-link inverse kinematics of the free sub-chain from (L1, 0): a pose (θP, θD) inside
    /// the limits whose w is `target`, if any.
    fn sub_pose(&self, target: Vector2<f64>) -> Option<(f64, f64)> {
        let Reach::Region { pip, dip, .. } = &self.reach else { return None };
        let (l2, l3) = (self.l[1], self.l[2]);
        let d = target - Vector2::new(self.l[0], 0.0);
        let s2 = d.norm_squared();
        let c = (s2 - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
        if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&c) {
            return None;
        }
        let bend = c.clamp(-1.0, 1.0).acos();
        for theta_d in [bend, -bend] {
            let theta_p = d.y.atan2(d.x) - (l3 * theta_d.sin()).atan2(l2 + l3 * theta_d.cos());
            if let (Some(tp), Some(td)) =
                (into_range(theta_p, pip.0, pip.1, ROUNDING), into_range(theta_d, dip.0, dip.1, ROUNDING))
            {
                return Some((tp, td));
            }
        }
        None
    }

    /// Calls `visit(ψ, θP, θD)` for the sub-chain points at distance `r` from M that lie on the
    /// candidate curves (1-D reach: all of them); stops when `visit` returns true.
    pub(crate) fn points_at_radius(&self, r: f64, mut visit: impl FnMut(f64, f64, f64) -> bool) -> bool {
        match &self.reach {
            Reach::Region { circles, .. } => {
                for c in circles {
                    if c.prod2 < 1e-12 {
                        continue;
                    }
                    let cosine = (r * r - c.sum2) / c.prod2;
                    if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&cosine) {
                        continue;
                    }
                    let base = c.base;
                    let delta = cosine.clamp(-1.0, 1.0).acos();
                    for phi in [base + delta, base - delta] {
                        if let Some(t) = into_range(phi - c.phase, c.lo, c.hi, ROUNDING) {
                            let w = c.center + c.radius * e(phi);
                            let (p, d) = c.joints(t);
                            if visit(w.y.atan2(w.x), p, d) {
                                return true;
                            }
                        }
                    }
                }
                false
            }
            Reach::Curve { k, curve, .. } => curve.at_radius(r, |t| {
                let w = curve_w(&self.l, *k, t);
                visit(w.y.atan2(w.x), t, k * t)
            }),
        }
    }

    /// Whether the tip can be at `p` (exact up to rounding).
    pub(crate) fn contains(&self, p: Point2<f64>) -> bool {
        self.pose_at(p).is_some()
    }

    /// A pose inside the limits whose tip is at `p`, if any.
    pub(crate) fn pose_at(&self, p: Point2<f64>) -> Option<JointAngles> {
        let r = p.coords.norm();
        if r < 1e-12 {
            return self.origin;
        }
        if r > self.reach_bound {
            return None;
        }
        let theta = p.y.atan2(p.x);
        let (a, b) = self.mcp;
        let mut found = None;
        self.points_at_radius(r, |psi, tp, td| {
            if let Some(m) = into_range(theta - psi, a, b, ROUNDING) {
                found = Some(JointAngles::new(m, tp, td));
                true
            } else {
                false
            }
        });
        if found.is_some() {
            return found;
        }
        // No candidate point falls in the MCP window, so the window lies inside one gap between
        // candidates, where membership is constant: test its middle.
        let mid = (a + b) / 2.0;
        self.sub_pose(r * e(theta - mid)).map(|(tp, td)| JointAngles::new(mid, tp, td))
    }

    /// Roles of PIP and DIP at θP = t on the 1-D sub-chain: each at a limit, or held/coupled.
    fn curve_roles(&self, t: f64, k: f64) -> (JointRole, JointRole) {
        let at = |v: f64, lim: (f64, f64)| {
            if (v - lim.0).abs() < 1e-12 {
                Some(JointRole::AtMin)
            } else if (v - lim.1).abs() < 1e-12 {
                Some(JointRole::AtMax)
            } else {
                None
            }
        };
        let pip = at(t, self.joint_limits[1]).unwrap_or(JointRole::Held(t));
        let dip = if self.joints == 3 {
            at(k * t, self.joint_limits[2]).unwrap_or(JointRole::Coupled)
        } else {
            JointRole::Absent
        };
        (pip, dip)
    }

    /// Sub-chain poses (θP, θD) where |w| may be extremal: corners of the box and critical
    /// points of |w| along the candidate curves.
    pub(super) fn critical_sub_poses(&self) -> Vec<(f64, f64, JointRole, JointRole)> {
        let mut out: Vec<(f64, f64, JointRole, JointRole)> = Vec::new();
        // Two sub-chain poses with the same w give the same arc about M: keep one.
        let mut push = |p: f64, d: f64, rp: JointRole, rd: JointRole| {
            let w = self.w(p, d);
            if !out.iter().any(|o| (self.w(o.0, o.1) - w).norm() < 1e-9) {
                out.push((p, d, rp, rd));
            }
        };
        match &self.reach {
            Reach::Region { circles, .. } => {
                for c in circles {
                    let end_role = |t: f64| if t == c.lo { JointRole::AtMin } else { JointRole::AtMax };
                    let mut ts: Vec<(f64, JointRole)> = vec![(c.lo, end_role(c.lo)), (c.hi, end_role(c.hi))];
                    // |w|² = |C|² + ρ² + 2ρ|C|cos(t + phase − arg C) is extremal where the
                    // moving link points along or against the line from M to the circle's centre.
                    let base = c.center.y.atan2(c.center.x) - c.phase;
                    if c.center.norm() > 1e-12 {
                        let n0 = ((c.lo - base) / PI).ceil() as i64;
                        let n1 = ((c.hi - base) / PI).floor() as i64;
                        for n in n0..=n1.min(n0 + 4) {
                            let t = base + n as f64 * PI;
                            if t > c.lo && t < c.hi {
                                ts.push((t, JointRole::Held(t)));
                            }
                        }
                    }
                    for (t, role) in ts {
                        let (p, d) = c.joints(t);
                        if c.moving == 1 { push(p, d, role, c.held_role) } else { push(p, d, c.held_role, role) }
                    }
                }
            }
            Reach::Curve { k, curve, .. } => {
                for &t in curve.turning_points() {
                    let (rp, rd) = self.curve_roles(t, *k);
                    push(t, k * t, rp, rd);
                }
            }
        }
        out
    }
}
