//! The exact reachable workspace of the fingertip, traced from the geometry of the chain.
//!
//! The tip is E = R(θM)·w, where w = (L1, 0) + L2·e(θP) + L3·e(θP + θD) is where the fingertip
//! would be with θM = 0 (the "sub-chain reach" beyond the MCP joint; e(a) = (cos a, sin a)).
//! Turning the MCP joint only rotates w about M, so a point p at distance r from M is reachable
//! exactly when some sub-chain point w with |w| = r has a polar angle ψ with arg p − ψ inside the
//! MCP limit. That gives an exact membership test ([`Workspace::contains`]).
//!
//! The boundary of the reachable set lies on finitely many curves, each the image of a straight
//! segment in joint space ([`JointSegment`]; listed in [`Workspace::candidates`]):
//! - MCP at a limit while the sub-chain runs along an edge of its joint box (PIP or DIP at a
//!   limit), or along a singular curve of the sub-chain (DIP straight, θD = 0, or folded, θD = π,
//!   where its Jacobian loses rank);
//! - circular arcs about M (MCP moving) through the sub-chain poses where |w| is extremal along
//!   those edges and curves, and through the corners of the box.
//!
//! Each candidate curve is sampled, and every sample is classified with the exact membership
//! test 0.1 µm to either side: a boundary point has the reachable set on exactly one side.
//! Where the classification changes, bisection finds the junction. The boundary pieces are
//! oriented with the reachable set on their left and chained into closed loops (outer boundary
//! counter-clockwise, holes clockwise). The area is Green's theorem on the exact curves.
//!
//! Accuracy: vertices lie on the exact curves; junctions where two curves cross are placed by
//! bisection to about 1e-6 mm (up to 1e-4 mm where they cross at a grazing angle), and junctions
//! at tangential touches snap to the exact touching pose. Loops shorter than 0.05 mm or
//! enclosing less than 0.001 mm² are slivers of near-tangent candidate curves and are dropped.
//!
//! The extremes (r, x, y) are attained on the boundary, and every candidate curve lies inside
//! the reachable set (all its poses are inside the limits), so they are found by 1-D
//! optimisation along the candidate curves with the derivative's root refined by bisection.

use std::f64::consts::{PI, TAU};

use nalgebra::{Point2, Vector2};

use crate::kinematics::{Chain, InputError, JointAngles, Model, joint_names};

/// Slack (rad) of the membership test's limit checks, so that a joint held exactly at a
/// limit (min = max) survives rounding.
const ROUNDING: f64 = 1e-12;
/// Offset (mm) to either side of a candidate curve at which membership is tested.
const SIDE_STEP: f64 = 1e-7;
/// Loops enclosing less than this (mm²) are slivers too (a thin piece along a near-tangency).
const SLIVER_AREA: f64 = 1e-3;
/// Gaps (mm) between consecutive pieces above which a bridging candidate curve is sought.
const GAP: f64 = 1e-4;
/// How close (mm) a bridging curve must pass to both ends of a gap.
const BRIDGE: f64 = 1e-4;
/// Piece ends closer than this (mm) to the end of a candidate segment snap to it.
const SNAP: f64 = 0.01;
/// Loops shorter than this (mm) are slivers along tangential contacts of candidate curves.
const SLIVER: f64 = 0.05;
/// Spacing (mm, an upper bound along the curve) of the samples classified as boundary or not.
const CLASSIFY_SPACING: f64 = 1.0;
/// Largest spacing (mm, an upper bound along the curve) of the boundary polygon's vertices.
const VERTEX_SPACING: f64 = 0.25;
/// Spacing (mm) of the samples that bracket the extremes before refinement.
const EXTREME_SPACING: f64 = 1.0;
/// Most samples on one candidate curve (keeps huge limits bounded).
const MAX_SAMPLES: usize = 20_000;
/// Bisection steps when locating a junction between boundary and interior along a curve.
const JUNCTION_STEPS: usize = 40;

/// The unit vector at angle `a`: e(a) = (cos a, sin a).
pub(crate) fn e(a: f64) -> Vector2<f64> {
    let (s, c) = a.sin_cos();
    Vector2::new(c, s)
}

/// The representative of `angle` modulo a full turn inside [lo, hi], allowing `slack` radians.
pub(crate) fn angle_into(angle: f64, lo: f64, hi: f64, slack: f64) -> Option<f64> {
    let d = (angle - lo + slack).rem_euclid(TAU) - slack;
    if d <= hi - lo + slack { Some((lo + d).clamp(lo, hi)) } else { None }
}

/// A joint limit as used by the geometry: a range wider than a full turn is cut to one turn,
/// which reaches exactly the same directions.
pub(crate) fn turn(min: f64, max: f64) -> (f64, f64) {
    (min, max.min(min + TAU))
}

/// Tip position and its velocity along a joint-space direction, for padded lengths.
pub(crate) fn tip_and_velocity(l: &[f64; 3], q: &JointAngles, dq: &JointAngles) -> (Point2<f64>, Vector2<f64>) {
    let (mut phi, mut dphi) = (0.0, 0.0);
    let mut p = Vector2::zeros();
    let mut v = Vector2::zeros();
    for i in 0..3 {
        phi += q[i];
        dphi += dq[i];
        let (s, c) = phi.sin_cos();
        p += l[i] * Vector2::new(c, s);
        v += l[i] * dphi * Vector2::new(-s, c);
    }
    (Point2::from(p), v)
}

/// What a joint does along one boundary arc; the UI labels the arcs with this.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointRole {
    /// The joint turns along the arc.
    Moving,
    /// Held at its lower limit.
    AtMin,
    /// Held at its upper limit.
    AtMax,
    /// Held straight (0) inside its limits: the chain beyond the previous joint is singular there.
    Straight,
    /// Held folded back (π) inside its limits: also a singular curve.
    Folded,
    /// Held at this angle (rad) inside its limits, where the distance from M is extremal along an edge.
    Held(f64),
    /// Follows the PIP joint by the coupling θD = k·θP.
    Coupled,
    /// The chain has no such joint (the thumb's third entry).
    Absent,
}

impl JointRole {
    fn phrase(&self) -> String {
        match self {
            Self::Moving => "moving".into(),
            Self::AtMin => "at min".into(),
            Self::AtMax => "at max".into(),
            Self::Straight => "straight (singular)".into(),
            Self::Folded => "folded back (singular)".into(),
            Self::Held(a) => format!("held at {:.1}°", a.to_degrees()),
            Self::Coupled => "coupled".into(),
            Self::Absent => String::new(),
        }
    }
}

/// Names which joint does what along a curve, e.g. "MCP at max, PIP at min, DIP moving".
pub fn describe_roles(roles: &[JointRole; 3], joints: usize) -> String {
    joint_names(joints)
        .iter()
        .zip(roles)
        .filter(|(_, r)| **r != JointRole::Absent)
        .map(|(n, r)| format!("{n} {}", r.phrase()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A straight segment in joint space, q(t) = start + t·(end − start) for t ∈ [0, 1]; its image
/// under forward kinematics is a candidate boundary curve of the workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSegment {
    /// Joint angles at t = 0.
    pub start: JointAngles,
    /// Joint angles at t = 1.
    pub end: JointAngles,
    /// What each joint does along the segment.
    pub roles: [JointRole; 3],
}

impl JointSegment {
    /// Joint angles at parameter `t`.
    pub fn at(&self, t: f64) -> JointAngles {
        self.start + (self.end - self.start) * t
    }
}

/// A value of the workspace that is attained, with the pose that attains it.
#[derive(Debug, Clone, PartialEq)]
pub struct Extreme {
    /// The value (mm).
    pub value: f64,
    /// Joint angles that attain it (inside the limits).
    pub q: JointAngles,
    /// The tip at `q`.
    pub tip: Point2<f64>,
}

/// One named piece of a boundary loop: its vertices are `points[first..=last]` of the loop.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryArc {
    /// What each joint does along the arc.
    pub roles: [JointRole; 3],
    /// Joint angles at the arc's first vertex.
    pub q_start: JointAngles,
    /// Joint angles at the arc's last vertex.
    pub q_end: JointAngles,
    /// Index of the first vertex in the loop.
    pub first: usize,
    /// Index of the last vertex in the loop.
    pub last: usize,
    /// Index of the candidate curve this arc lies on, in the list the region was traced from
    /// (a plane line, such as the wall, has no poses of its own: its `q_start`, `q_end` are
    /// zeros unless the tracer's caller fills them in).
    pub candidate: usize,
}

/// A closed boundary curve, as a polygon whose vertices lie on the exact curve.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryLoop {
    /// Vertices in order (the last connects back to the first); reachable set on the left.
    pub points: Vec<Point2<f64>>,
    /// The named pieces, in order along the loop.
    pub arcs: Vec<BoundaryArc>,
    /// Whether this loop is a hole (clockwise) rather than an outer boundary (counter-clockwise).
    pub hole: bool,
}

/// A planar region traced from candidate curves: loops, area and how well the loops closed.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Boundary loops (outer ones counter-clockwise, holes clockwise).
    pub loops: Vec<BoundaryLoop>,
    /// Area in mm² (Green's theorem on the exact boundary curves).
    pub area: f64,
    /// Largest distance (mm) between the end of one boundary piece and the start of the next;
    /// about 1e-6 when the tracing is sound.
    pub closure_gap: f64,
}

impl Region {
    /// Area of the boundary polygons themselves (shoelace formula), in mm².
    pub fn polygon_area(&self) -> f64 {
        self.loops.iter().map(|l| shoelace(&l.points)).sum()
    }
}

/// Signed area of a closed polygon (positive when counter-clockwise).
pub fn shoelace(points: &[Point2<f64>]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a.x * b.y - a.y * b.x
        })
        .sum::<f64>()
        / 2.0
}

/// A circle in the sub-chain plane traced by one joint while the others are held:
/// w = center + radius·e(t + phase) for the moving joint's angle t ∈ [lo, hi].
#[derive(Debug, Clone, PartialEq)]
struct SubCircle {
    center: Vector2<f64>,
    radius: f64,
    phase: f64,
    lo: f64,
    hi: f64,
    /// Which joint moves: 1 (PIP) or 2 (DIP).
    moving: usize,
    /// The angle of the held joint.
    held: f64,
    /// Role of the held joint.
    held_role: JointRole,
    /// Precomputed: |C|, arg C, |C|² + ρ² and 2ρ|C| (for |w|² = |C|² + ρ² + 2ρ|C|cos(φ − arg C)).
    cn: f64,
    base: f64,
    sum2: f64,
    prod2: f64,
}

impl SubCircle {
    /// (θP, θD) at the moving joint's angle t.
    fn joints(&self, t: f64) -> (f64, f64) {
        if self.moving == 1 { (t, self.held) } else { (self.held, t) }
    }
}

/// A piece of the 1-D sub-chain curve on which |w|² is monotone.
#[derive(Debug, Clone, PartialEq)]
struct MonotonePiece {
    t0: f64,
    t1: f64,
    f0: f64,
    f1: f64,
}

/// The reach of the sub-chain beyond MCP (θM = 0).
#[derive(Debug, Clone, PartialEq)]
enum Reach {
    /// Free three-joint finger: a 2-D region of the plane, the image of the (θP, θD) box.
    Region { pip: (f64, f64), dip: (f64, f64), circles: Vec<SubCircle> },
    /// Coupled model (θD = k·θP) or the thumb (L3 = 0): a curve w(t), θP = t ∈ [lo, hi].
    Curve { k: f64, lo: f64, hi: f64, pieces: Vec<MonotonePiece> },
}

/// The exact membership test of the workspace and the data it needs.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Oracle {
    pub(crate) l: [f64; 3],
    pub(crate) joints: usize,
    pub(crate) mcp: (f64, f64),
    joint_limits: [(f64, f64); 3],
    /// No sub-chain point is farther from M than this (the total length, plus rounding).
    reach_bound: f64,
    reach: Reach,
    origin: Option<JointAngles>,
}

impl Oracle {
    pub(crate) fn new(chain: &Chain) -> Oracle {
        let mut l = [0.0; 3];
        l[..chain.joint_count()].copy_from_slice(chain.lengths());
        let lim = chain.variable_limits();
        let mcp = turn(lim[0].min, lim[0].max);
        let reach = match (chain.model(), chain.joint_count()) {
            (Model::Free, 3) => {
                let pip = turn(lim[1].min, lim[1].max);
                let dip = turn(lim[2].min, lim[2].max);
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
                    Model::Free => turn(lim[1].min, lim[1].max),
                };
                Reach::Curve { k, lo, hi, pieces: monotone_pieces(&l, k, lo, hi) }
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
    fn w(&self, p: f64, d: f64) -> Vector2<f64> {
        Vector2::new(self.l[0], 0.0) + self.l[1] * e(p) + self.l[2] * e(p + d)
    }

    /// A sub-chain pose (θP, θD) inside the limits whose w is at the origin, if any.
    fn sub_pose_at_origin(&self) -> Option<(f64, f64)> {
        match &self.reach {
            Reach::Region { .. } => self.sub_pose(Vector2::zeros()),
            Reach::Curve { k, pieces, .. } => {
                let mut found = None;
                for piece in pieces {
                    if piece.f0.min(piece.f1) < 1e-18 {
                        let t = if piece.f0 <= piece.f1 { piece.t0 } else { piece.t1 };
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
                (angle_into(theta_p, pip.0, pip.1, ROUNDING), angle_into(theta_d, dip.0, dip.1, ROUNDING))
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
                        if let Some(t) = angle_into(phi - c.phase, c.lo, c.hi, ROUNDING) {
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
            Reach::Curve { k, pieces, .. } => {
                let r2 = r * r;
                for piece in pieces {
                    let (lo, hi) = (piece.f0.min(piece.f1), piece.f0.max(piece.f1));
                    if r2 < lo || r2 > hi {
                        continue;
                    }
                    let t = solve_monotone(&self.l, *k, piece, r2);
                    let w = curve_w(&self.l, *k, t);
                    if visit(w.y.atan2(w.x), t, k * t) {
                        return true;
                    }
                }
                false
            }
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
            if let Some(m) = angle_into(theta - psi, a, b, ROUNDING) {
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
    fn critical_sub_poses(&self) -> Vec<(f64, f64, JointRole, JointRole)> {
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
            Reach::Curve { k, pieces, .. } => {
                for piece in pieces {
                    for t in [piece.t0, piece.t1] {
                        let (rp, rd) = self.curve_roles(t, *k);
                        push(t, k * t, rp, rd);
                    }
                }
            }
        }
        out
    }
}

/// The candidate circles of the free sub-chain: the four edges of its (θP, θD) box and the
/// singular lines θD = 0 or π strictly inside the DIP limit.
fn sub_circles(l: &[f64; 3], pip: (f64, f64), dip: (f64, f64)) -> Vec<SubCircle> {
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
fn curve_w(l: &[f64; 3], k: f64, t: f64) -> Vector2<f64> {
    Vector2::new(l[0], 0.0) + l[1] * e(t) + l[2] * e((1.0 + k) * t)
}

/// |w(t)|² and its derivative 2 w·w'.
fn curve_f_g(l: &[f64; 3], k: f64, t: f64) -> (f64, f64) {
    let m = 1.0 + k;
    let w = curve_w(l, k, t);
    let (s1, c1) = t.sin_cos();
    let (s2, c2) = (m * t).sin_cos();
    let dw = Vector2::new(-l[1] * s1 - l[2] * m * s2, l[1] * c1 + l[2] * m * c2);
    (w.norm_squared(), 2.0 * w.dot(&dw))
}

/// Splits [lo, hi] where d|w|²/dt changes sign, so that |w| is monotone on each piece.
fn monotone_pieces(l: &[f64; 3], k: f64, lo: f64, hi: f64) -> Vec<MonotonePiece> {
    let span = hi - lo;
    let freq = 1.0f64.max((1.0 + k).abs()).max(k.abs());
    let n = ((span * freq * 40.0).ceil() as usize).clamp(64, 8192);
    let mut breaks = vec![lo];
    if span > 0.0 {
        let mut prev_t = lo;
        let mut prev_g = curve_f_g(l, k, lo).1;
        for i in 1..=n {
            let t = lo + span * i as f64 / n as f64;
            let g = curve_f_g(l, k, t).1;
            if prev_g != 0.0 && g != 0.0 && (prev_g < 0.0) != (g < 0.0) {
                let (mut a, mut b) = (prev_t, t);
                for _ in 0..80 {
                    let mid = 0.5 * (a + b);
                    if (curve_f_g(l, k, mid).1 < 0.0) == (prev_g < 0.0) {
                        a = mid
                    } else {
                        b = mid
                    }
                    if b - a < 1e-15 {
                        break;
                    }
                }
                breaks.push(0.5 * (a + b));
            } else if g == 0.0 && i < n {
                breaks.push(t);
            }
            if g != 0.0 {
                prev_g = g;
            }
            prev_t = t;
        }
    }
    breaks.push(hi);
    breaks
        .windows(2)
        .filter(|w| w[1] > w[0] || span == 0.0)
        .map(|w| MonotonePiece { t0: w[0], t1: w[1], f0: curve_f_g(l, k, w[0]).0, f1: curve_f_g(l, k, w[1]).0 })
        .collect()
}

/// The t on a monotone piece where |w(t)|² = r2 (safeguarded Newton).
fn solve_monotone(l: &[f64; 3], k: f64, piece: &MonotonePiece, r2: f64) -> f64 {
    let increasing = piece.f1 >= piece.f0;
    let (mut a, mut b) = (piece.t0, piece.t1);
    let mut t =
        if piece.f1 != piece.f0 { a + (b - a) * ((r2 - piece.f0) / (piece.f1 - piece.f0)).clamp(0.0, 1.0) } else { a };
    for _ in 0..60 {
        let (f, g) = curve_f_g(l, k, t);
        let h = f - r2;
        if h == 0.0 {
            return t;
        }
        if (h < 0.0) == increasing {
            a = t
        } else {
            b = t
        }
        let newton = t - h / g;
        let next = if g != 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        if (next - t).abs() < 1e-15 || b - a < 1e-15 {
            return next;
        }
        t = next;
    }
    t
}

/// The joint-space segments whose images contain the whole workspace boundary.
pub(crate) fn candidate_segments(oracle: &Oracle) -> Vec<JointSegment> {
    let (a, b) = oracle.mcp;
    let mut mcps = vec![(a, JointRole::AtMin)];
    if b > a {
        mcps.push((b, JointRole::AtMax));
    }
    if b - a >= TAU {
        // A full turn of MCP: only the circles about M can bound the set.
        mcps.clear();
    }
    let mut out = Vec::new();
    match &oracle.reach {
        Reach::Region { circles, .. } => {
            for c in circles {
                for &(m, role) in &mcps {
                    let (p0, d0) = c.joints(c.lo);
                    let (p1, d1) = c.joints(c.hi);
                    let roles = if c.moving == 1 {
                        [role, JointRole::Moving, c.held_role]
                    } else {
                        [role, c.held_role, JointRole::Moving]
                    };
                    out.push(JointSegment {
                        start: JointAngles::new(m, p0, d0),
                        end: JointAngles::new(m, p1, d1),
                        roles,
                    });
                }
            }
        }
        Reach::Curve { k, lo, hi, .. } => {
            let dip = if oracle.joints == 3 { JointRole::Coupled } else { JointRole::Absent };
            for &(m, role) in &mcps {
                out.push(JointSegment {
                    start: JointAngles::new(m, *lo, k * lo),
                    end: JointAngles::new(m, *hi, k * hi),
                    roles: [role, JointRole::Moving, dip],
                });
            }
        }
    }
    if b > a {
        for (p, d, rp, rd) in oracle.critical_sub_poses() {
            if oracle.w(p, d).norm() > 1e-9 {
                out.push(JointSegment {
                    start: JointAngles::new(a, p, d),
                    end: JointAngles::new(b, p, d),
                    roles: [JointRole::Moving, rp, rd],
                });
            }
        }
    }
    out
}

/// The planar length of a segment's image, estimated from above: exact for an arc about M
/// (only θM moves), otherwise the largest tip speed of nine samples, with a margin.
fn length_bound(l: &[f64; 3], seg: &JointSegment) -> f64 {
    let dq = seg.end - seg.start;
    if dq.y == 0.0 && dq.z == 0.0 {
        let (p, _) = tip_and_velocity(l, &seg.start, &dq);
        return p.coords.norm() * dq.x.abs();
    }
    let fastest = (0..=8).map(|i| tip_and_velocity(l, &seg.at(i as f64 / 8.0), &dq).1.norm()).fold(0.0, f64::max);
    1.25 * fastest
}

fn sample_count(length: f64, spacing: f64, min: usize) -> usize {
    let n = (length / spacing).ceil();
    if n.is_finite() { (n as usize).clamp(min, MAX_SAMPLES) } else { min }
}

/// A traced piece of boundary along one candidate segment, t from `t0` to `t1`.
struct Piece {
    seg: usize,
    t0: f64,
    t1: f64,
}

/// A candidate boundary curve: the image of a joint-space segment, or a straight line of the
/// plane that is not such an image (the wall line, where the solid wall cuts the workspace).
#[derive(Clone)]
pub(crate) enum Candidate {
    /// The tip along a straight segment of joint space.
    Joint(JointSegment),
    /// The tip along a curve of joint space, t ∈ [0, 1] ↦ (q(t), dq/dt) (where D slides along
    /// the wall, the constraint ties θM to θP).
    Path {
        /// The pose and its derivative at t.
        at: std::rc::Rc<dyn Fn(f64) -> (JointAngles, JointAngles)>,
        /// What each joint does along the curve.
        roles: [JointRole; 3],
    },
    /// The straight line from `from` to `to` in the plane (mm).
    Line {
        /// Start of the line (mm).
        from: Point2<f64>,
        /// End of the line (mm).
        to: Point2<f64>,
    },
}

impl Candidate {
    /// The tip at parameter t ∈ [0, 1] and its velocity d tip / dt.
    fn tip_velocity(&self, l: &[f64; 3], t: f64) -> (Point2<f64>, Vector2<f64>) {
        match self {
            Self::Joint(seg) => tip_and_velocity(l, &seg.at(t), &(seg.end - seg.start)),
            Self::Path { at, .. } => {
                let (q, dq) = at(t);
                tip_and_velocity(l, &q, &dq)
            }
            Self::Line { from, to } => (from + (to - from) * t, to - from),
        }
    }

    fn length_bound(&self, l: &[f64; 3]) -> f64 {
        match self {
            Self::Joint(seg) => length_bound(l, seg),
            Self::Path { .. } => {
                1.25 * (0..=16).map(|i| self.tip_velocity(l, i as f64 / 16.0).1.norm()).fold(0.0, f64::max)
            }
            Self::Line { from, to } => (to - from).norm(),
        }
    }

    fn joint(&self) -> Option<&JointSegment> {
        match self {
            Self::Joint(seg) => Some(seg),
            Self::Path { .. } | Self::Line { .. } => None,
        }
    }

    /// The joint angles at t (a line has none of its own: zeros, see [`BoundaryArc::candidate`]).
    fn pose(&self, t: f64) -> JointAngles {
        match self {
            Self::Joint(seg) => seg.at(t),
            Self::Path { at, .. } => at(t).0,
            Self::Line { .. } => JointAngles::zeros(),
        }
    }

    fn roles(&self) -> [JointRole; 3] {
        match self {
            Self::Joint(seg) => seg.roles,
            Self::Path { roles, .. } => *roles,
            Self::Line { .. } => [JointRole::Moving; 3],
        }
    }
}

/// Traces the boundary of the set `contains` among the images of `segments`.
pub(crate) fn trace(l: &[f64; 3], segments: &[JointSegment], contains: &dyn Fn(Point2<f64>) -> bool) -> Region {
    let candidates: Vec<Candidate> = segments.iter().cloned().map(Candidate::Joint).collect();
    trace_candidates(l, &candidates, contains)
}

/// Traces the boundary of the set `contains` among the images of `segments` (joint-space
/// segments and plane lines).
pub(crate) fn trace_candidates(l: &[f64; 3], segments: &[Candidate], contains: &dyn Fn(Point2<f64>) -> bool) -> Region {
    // +1: the set lies on the curve's left only; −1: on its right only; 0: not a boundary point.
    let classify = |seg: &Candidate, t: f64| -> i8 {
        let (p, v) = seg.tip_velocity(l, t);
        let speed = v.norm();
        if speed < 1e-12 {
            return 0;
        }
        let n = Vector2::new(-v.y, v.x) * (SIDE_STEP / speed);
        match (contains(p + n), contains(p - n)) {
            (true, false) => 1,
            (false, true) => -1,
            _ => 0,
        }
    };
    let mut pieces: Vec<Piece> = Vec::new();
    for (si, seg) in segments.iter().enumerate() {
        let length = seg.length_bound(l);
        if length < 1e-9 {
            continue;
        }
        let n = sample_count(length, CLASSIFY_SPACING, 8);
        // Several offsets (mm along the curve): near a tangential touch the side test is fuzzy
        // within about √(2 × side step × radius) ≈ 2 µm, so the larger offsets land outside it.
        let deltas = [1e-5, 1e-3, 1e-2, 5e-2].map(|d| (d / length).min(0.5 / n as f64));
        let mut ts: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
        for delta in deltas {
            ts.extend([delta, 1.0 - delta]);
        }
        // Uniform samples, plus samples just inside the segment's ends and on both sides of
        // every point where another candidate segment ends on it (an arc about M touching its
        // edge): short boundary stretches start and end at such points.
        if let Candidate::Joint(seg) = seg {
            let dq = seg.end - seg.start;
            let dq2 = dq.norm_squared();
            for other in segments.iter().filter_map(Candidate::joint) {
                for q in [other.start, other.end] {
                    let te = (q - seg.start).dot(&dq) / dq2;
                    if te > 0.0 && te < 1.0 && (seg.at(te) - q).norm() < 1e-9 {
                        for delta in deltas {
                            ts.extend([te - delta, te + delta]);
                        }
                    }
                }
            }
        }
        ts.retain(|t| (0.0..=1.0).contains(t));
        ts.sort_by(f64::total_cmp);
        let mut run_start: Option<f64> = None;
        let mut prev_status = 0i8;
        let mut prev_t = 0.0;
        for (i, &t) in ts.iter().enumerate() {
            let status = classify(seg, t);
            let mut at = 0.0;
            if i > 0 && status != prev_status {
                // Locate the junction between the two classifications by bisection.
                let (mut lo, mut hi) = (prev_t, t);
                for _ in 0..JUNCTION_STEPS {
                    let mid = 0.5 * (lo + hi);
                    if classify(seg, mid) == prev_status { lo = mid } else { hi = mid }
                }
                at = 0.5 * (lo + hi);
            }
            if i == 0 || status != prev_status {
                if let Some(t0) = run_start.take() {
                    let (t0, t1) = if prev_status > 0 { (t0, at) } else { (at, t0) };
                    pieces.push(Piece { seg: si, t0, t1 });
                }
                if status != 0 {
                    run_start = Some(at);
                }
            }
            prev_status = status;
            prev_t = t;
        }
        if let Some(t0) = run_start {
            let (t0, t1) = if prev_status > 0 { (t0, 1.0) } else { (1.0, t0) };
            pieces.push(Piece { seg: si, t0, t1 });
        }
    }
    // Where two candidate curves touch tangentially (an arc about M meets the edge it is
    // extremal on, or two edges meet at a corner), the side test cannot place the junction
    // closer than about √(side step × radius); the exact junction is the end of a candidate
    // segment, so a piece end close to one that lies on the piece's own joint line snaps to it.
    let ends: Vec<(JointAngles, Point2<f64>)> = segments
        .iter()
        .filter_map(Candidate::joint)
        .flat_map(|s| [s.start, s.end])
        .map(|q| (q, tip_and_velocity(l, &q, &JointAngles::zeros()).0))
        .collect();
    for piece in &mut pieces {
        let Candidate::Joint(seg) = &segments[piece.seg] else { continue };
        let dq = seg.end - seg.start;
        let dq2 = dq.norm_squared();
        for t in [&mut piece.t0, &mut piece.t1] {
            let tip = tip_and_velocity(l, &seg.at(*t), &dq).0;
            let mut best: Option<f64> = None;
            for (q, p) in &ends {
                if (p - tip).norm() < SNAP {
                    let te = (q - seg.start).dot(&dq) / dq2;
                    let closer = best.is_none_or(|b| (te - *t).abs() < (b - *t).abs());
                    if (-1e-9..=1.0 + 1e-9).contains(&te) && (seg.at(te) - q).norm() < 1e-9 && closer {
                        best = Some(te.clamp(0.0, 1.0));
                    }
                }
            }
            if let Some(b) = best {
                *t = b;
            }
        }
    }
    // Each piece as vertices (set on the left) and its share of Green's theorem, ½∫(x dy − y dx),
    // by 3-point Gauss–Legendre on each step between vertices.
    let nodes = [(-(0.6f64).sqrt(), 5.0 / 9.0), (0.0, 8.0 / 9.0), ((0.6f64).sqrt(), 5.0 / 9.0)];
    let lengths: Vec<f64> = segments.iter().map(|seg| seg.length_bound(l)).collect();
    let render = |si: usize, t0: f64, t1: f64| -> (Vec<Point2<f64>>, f64) {
        let seg = &segments[si];
        let span = t1 - t0;
        let n = ((lengths[si] * span.abs() / VERTEX_SPACING).ceil() as usize).clamp(1, MAX_SAMPLES);
        let mut points = Vec::with_capacity(n + 1);
        let mut green = 0.0;
        for i in 0..=n {
            let t = t0 + span * i as f64 / n as f64;
            points.push(seg.tip_velocity(l, t).0);
            if i < n {
                let half = 0.5 * span / n as f64;
                let mid = t + half;
                for (x, weight) in nodes {
                    let (p, v) = seg.tip_velocity(l, mid + half * x);
                    green += 0.5 * weight * half * (p.x * v.y - p.y * v.x);
                }
            }
        }
        (points, green)
    };
    let oriented: Vec<(Vec<Point2<f64>>, f64)> = pieces.iter().map(|p| render(p.seg, p.t0, p.t1)).collect();
    // A boundary stretch shorter than the classification spacing between two crossings can be
    // missed; it then shows as a gap between two pieces. Bridge it with the candidate curve
    // that passes through both ends of the gap.
    let nearest_t = |si: usize, target: Point2<f64>| -> (f64, f64) {
        let seg = &segments[si];
        let n = ((lengths[si] / 0.02).ceil() as usize).clamp(50, MAX_SAMPLES);
        let dist = |t: f64| (seg.tip_velocity(l, t).0 - target).norm();
        let best = (0..=n).map(|i| i as f64 / n as f64).min_by(|a, b| dist(*a).total_cmp(&dist(*b))).unwrap_or(0.0);
        let (mut a, mut b) = ((best - 1.0 / n as f64).max(0.0), (best + 1.0 / n as f64).min(1.0));
        for _ in 0..80 {
            let (m1, m2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
            if dist(m1) < dist(m2) { b = m2 } else { a = m1 }
        }
        let t = 0.5 * (a + b);
        (t, dist(t))
    };
    // Each curve sampled every half millimetre (at most): a curve can pass within BRIDGE of a
    // point only if one of its samples lies within half a millimetre (plus BRIDGE) of it, so
    // the fine search below runs only on the few curves near a gap.
    let coarse: Vec<Vec<Point2<f64>>> = segments
        .iter()
        .zip(&lengths)
        .map(|(seg, &length)| {
            let n = ((length / 0.5).ceil() as usize).clamp(1, MAX_SAMPLES);
            (0..=n).map(|i| seg.tip_velocity(l, i as f64 / n as f64).0).collect()
        })
        .collect();
    let passes_near = |si: usize, p: Point2<f64>| coarse[si].iter().any(|c| (c - p).norm() <= 0.26 + BRIDGE);
    let bridge = |from: Point2<f64>, to: Point2<f64>| -> Option<(usize, f64, f64)> {
        (0..segments.len()).filter(|&si| lengths[si] > 1e-9 && passes_near(si, from) && passes_near(si, to)).find_map(
            |si| {
                let (t0, d0) = nearest_t(si, from);
                if d0 > BRIDGE {
                    return None;
                }
                let (t1, d1) = nearest_t(si, to);
                // The bridge must be about as long as the gap, not a detour along the curve.
                let detour = lengths[si] * (t1 - t0).abs() > 3.0 * (to - from).norm() + 1e-3;
                (d1 <= BRIDGE && !detour).then_some((si, t0, t1))
            },
        )
    };
    // Chain the pieces end to start into loops.
    let mut used = vec![false; oriented.len()];
    let mut loops = Vec::new();
    let mut area = 0.0;
    let mut closure_gap: f64 = 0.0;
    while let Some(first) = used.iter().position(|u| !u) {
        let mut points: Vec<Point2<f64>> = Vec::new();
        let mut arcs = Vec::new();
        let mut green = 0.0;
        let mut perimeter = 0.0;
        let mut current = first;
        let start = oriented[first].0.first().copied().unwrap_or_else(Point2::origin);
        let mut gap: f64 = 0.0;
        loop {
            used[current] = true;
            let (pts, g) = &oriented[current];
            let piece = &pieces[current];
            let s = &segments[piece.seg];
            green += g;
            perimeter += pts.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>();
            let first_index = points.len();
            points.extend_from_slice(pts);
            arcs.push(BoundaryArc {
                roles: s.roles(),
                q_start: s.pose(piece.t0),
                q_end: s.pose(piece.t1),
                first: first_index,
                last: points.len().saturating_sub(1),
                candidate: piece.seg,
            });
            let end = points.last().copied().unwrap_or(start);
            let close = (start - end).norm();
            let next = (0..oriented.len())
                .filter(|&j| !used[j])
                .map(|j| (j, (oriented[j].0.first().copied().unwrap_or(end) - end).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1));
            let (target, distance) = match next {
                Some((j, d)) if d < close => (oriented[j].0.first().copied().unwrap_or(end), d),
                _ => (start, close),
            };
            if distance > GAP
                && let Some((si, t0, t1)) = bridge(end, target)
            {
                let (pts, g) = render(si, t0, t1);
                let s = &segments[si];
                green += g;
                perimeter += pts.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>();
                let first_index = points.len();
                points.extend_from_slice(&pts);
                arcs.push(BoundaryArc {
                    roles: s.roles(),
                    q_start: s.pose(t0),
                    q_end: s.pose(t1),
                    first: first_index,
                    last: points.len().saturating_sub(1),
                    candidate: si,
                });
                let end = points.last().copied().unwrap_or(start);
                let close = (start - end).norm();
                let next = (0..oriented.len())
                    .filter(|&j| !used[j])
                    .map(|j| (j, (oriented[j].0.first().copied().unwrap_or(end) - end).norm()))
                    .min_by(|x, y| x.1.total_cmp(&y.1));
                match next {
                    Some((j, d)) if d < close => {
                        gap = gap.max(d);
                        current = j;
                        continue;
                    }
                    _ => {
                        gap = gap.max(close);
                        break;
                    }
                }
            }
            match next {
                Some((j, d)) if d < close => {
                    gap = gap.max(d);
                    current = j;
                }
                _ => {
                    gap = gap.max(close);
                    break;
                }
            }
        }
        // A sliver where two candidate curves touch tangentially (they are closer than the side
        // step over a short stretch) is not part of the boundary.
        if perimeter < SLIVER || shoelace(&points).abs() < SLIVER_AREA {
            continue;
        }
        closure_gap = closure_gap.max(gap);
        area += green;
        let hole = shoelace(&points) < 0.0;
        loops.push(BoundaryLoop { points, arcs, hole });
    }
    Region { loops, area, closure_gap }
}

/// The six objectives whose maxima give the extremes: r, −r, x, −x, y, −y, each with its
/// derivative along a curve of velocity `v`.
fn objective(k: usize, p: Point2<f64>, v: Vector2<f64>) -> (f64, f64) {
    let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
    let (f, df) = match k / 2 {
        0 => {
            let r = p.coords.norm();
            (r, if r > 0.0 { p.coords.dot(&v) / r } else { 0.0 })
        }
        1 => (p.x, v.x),
        _ => (p.y, v.y),
    };
    (sign * f, sign * df)
}

/// The maxima of the six [`objective`]s over all segments, in one pass: samples bracket every
/// local maximum, whose derivative root is then refined by bisection.
fn maximise_all(l: &[f64; 3], segments: &[JointSegment]) -> [Option<(f64, JointAngles, Point2<f64>)>; 6] {
    let mut best: [Option<(f64, JointAngles, Point2<f64>)>; 6] = Default::default();
    let offer = |best: &mut [Option<(f64, JointAngles, Point2<f64>)>; 6], k: usize, f: f64, q: JointAngles, p| {
        if f.is_finite() && best[k].as_ref().is_none_or(|b| f > b.0) {
            best[k] = Some((f, q, p));
        }
    };
    for seg in segments {
        let dq = seg.end - seg.start;
        let eval = |t: f64| {
            let q = seg.at(t);
            let (p, v) = tip_and_velocity(l, &q, &dq);
            (q, p, v)
        };
        let n = sample_count(length_bound(l, seg), EXTREME_SPACING, 8);
        let mut prev_df = [0.0; 6];
        let mut prev_t = 0.0;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let (q, p, v) = eval(t);
            for (k, prev) in prev_df.iter_mut().enumerate() {
                let (f, df) = objective(k, p, v);
                offer(&mut best, k, f, q, p);
                if i > 0 && *prev > 0.0 && df <= 0.0 {
                    // A local maximum between the samples: bisect the derivative's sign change.
                    let (mut a, mut b) = (prev_t, t);
                    for _ in 0..60 {
                        let mid = 0.5 * (a + b);
                        let (_, pm, vm) = eval(mid);
                        if objective(k, pm, vm).1 > 0.0 {
                            a = mid
                        } else {
                            b = mid
                        }
                        if b - a < 1e-15 {
                            break;
                        }
                    }
                    let (qm, pm, vm) = eval(0.5 * (a + b));
                    offer(&mut best, k, objective(k, pm, vm).0, qm, pm);
                }
                *prev = df;
            }
            prev_t = t;
        }
    }
    best
}

/// The exact reachable workspace of one finger under its model and joint limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    /// Boundary loops, area and closure diagnostics.
    pub region: Region,
    /// Nearest reach to M.
    pub r_min: Extreme,
    /// Farthest reach from M.
    pub r_max: Extreme,
    /// Smallest x of the tip.
    pub x_min: Extreme,
    /// Largest x of the tip.
    pub x_max: Extreme,
    /// Smallest y of the tip (the largest downward reach).
    pub y_min: Extreme,
    /// Largest y of the tip.
    pub y_max: Extreme,
    /// The candidate boundary curves (joint-space segments) the boundary was traced from.
    pub candidates: Vec<JointSegment>,
    oracle: Oracle,
}

impl Workspace {
    /// Computes the workspace of `chain` (any finger, free or coupled, its current limits).
    ///
    /// ```
    /// use finger_ik::analysis::workspace::Workspace;
    /// use finger_ik::kinematics::{Chain, Finger, Model};
    /// let ws = Workspace::of(&Chain::finger(Finger::Index, Model::Free).unwrap());
    /// assert!((ws.r_max.value - 78.0).abs() < 1e-9);
    /// ```
    pub fn of(chain: &Chain) -> Workspace {
        let oracle = Oracle::new(chain);
        let l = oracle.l;
        let candidates = candidate_segments(&oracle);
        let region = trace(&l, &candidates, &|p| oracle.contains(p));
        let fallback = || {
            let q = JointAngles::new(oracle.mcp.0, 0.0, 0.0);
            (0.0, q, tip_and_velocity(&l, &q, &JointAngles::zeros()).0)
        };
        let [r_max, r_min, x_max, x_min, y_max, y_min] = maximise_all(&l, &candidates).map(|best| {
            let (f, q, tip) = best.unwrap_or_else(fallback);
            (f, q, tip)
        });
        let extreme = |(f, q, tip): (f64, JointAngles, Point2<f64>), sign: f64| Extreme { value: sign * f, q, tip };
        let mut r_min = extreme(r_min, -1.0);
        if let Some(q) = oracle.origin {
            r_min = Extreme { value: 0.0, q, tip: tip_and_velocity(&l, &q, &JointAngles::zeros()).0 };
        }
        Workspace {
            r_max: extreme(r_max, 1.0),
            r_min,
            x_min: extreme(x_min, -1.0),
            x_max: extreme(x_max, 1.0),
            y_min: extreme(y_min, -1.0),
            y_max: extreme(y_max, 1.0),
            region,
            candidates,
            oracle,
        }
    }

    /// Area of the reachable set in mm².
    pub fn area(&self) -> f64 {
        self.region.area
    }

    /// Whether the tip can reach `p` (exact membership test).
    pub fn contains(&self, p: Point2<f64>) -> Result<bool, InputError> {
        check_point(p)?;
        Ok(self.oracle.contains(p))
    }

    /// A pose inside the limits whose tip is at `p`, or `None` when `p` is unreachable.
    pub fn pose_at(&self, p: Point2<f64>) -> Result<Option<JointAngles>, InputError> {
        check_point(p)?;
        Ok(self.oracle.pose_at(p))
    }

    /// The six extremes with their names: r_min, r_max, x_min, x_max, y_min, y_max.
    pub fn extremes(&self) -> [(&'static str, &Extreme); 6] {
        [
            ("r_min", &self.r_min),
            ("r_max", &self.r_max),
            ("x_min", &self.x_min),
            ("x_max", &self.x_max),
            ("y_min", &self.y_min),
            ("y_max", &self.y_max),
        ]
    }

    /// Every boundary vertex of every loop, loops one after another.
    pub fn boundary_points(&self) -> impl Iterator<Item = &Point2<f64>> {
        self.region.loops.iter().flat_map(|l| l.points.iter())
    }
}

/// Rejects a point with a NaN or infinite coordinate.
pub(crate) fn check_point(p: Point2<f64>) -> Result<(), InputError> {
    if p.x.is_finite() && p.y.is_finite() {
        Ok(())
    } else {
        Err(crate::kinematics::TargetError::PointNotFinite { what: "workspace point", x: p.x, y: p.y }.into())
    }
}
