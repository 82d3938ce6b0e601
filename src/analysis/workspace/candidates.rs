//! The candidate boundary curves: the joint-space segments whose images contain the whole
//! workspace boundary, and the other curves (paths of joint space, lines of the plane) that
//! bound the clean workspace of the solid wall.

use std::f64::consts::TAU;
use std::rc::Rc;

use nalgebra::{Point2, Vector2};

use super::geometry::tip_velocity;
use super::oracle::{Oracle, Reach};
use super::{JointRole, JointSegment};
use crate::kinematics::{Chain, JointAngles};

/// Most samples on one candidate curve (keeps huge limits bounded).
pub(super) const MAX_SAMPLES: usize = 20_000;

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
pub(super) fn length_bound(chain: &Chain, seg: &JointSegment) -> f64 {
    let dq = seg.end - seg.start;
    if dq.y == 0.0 && dq.z == 0.0 {
        return chain.tip(&seg.start).coords.norm() * dq.x.abs();
    }
    let fastest = (0..=8).map(|i| tip_velocity(chain, &seg.at(i as f64 / 8.0), &dq).norm()).fold(0.0, f64::max);
    1.25 * fastest
}

/// How many steps of at most `spacing` (mm) cover a curve of `length` (mm): at least `min`, at
/// most [`MAX_SAMPLES`].
pub(super) fn sample_count(length: f64, spacing: f64, min: usize) -> usize {
    let n = (length / spacing).ceil();
    if n.is_finite() { (n as usize).clamp(min, MAX_SAMPLES) } else { min }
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
        at: Rc<dyn Fn(f64) -> (JointAngles, JointAngles)>,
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
    /// The tip at parameter t ∈ [0, 1].
    pub(super) fn tip(&self, chain: &Chain, t: f64) -> Point2<f64> {
        match self {
            Self::Joint(seg) => chain.tip(&seg.at(t)),
            Self::Path { at, .. } => chain.tip(&at(t).0),
            Self::Line { from, to } => from + (to - from) * t,
        }
    }

    /// The tip at parameter t ∈ [0, 1] and its velocity d tip / dt.
    pub(super) fn tip_velocity(&self, chain: &Chain, t: f64) -> (Point2<f64>, Vector2<f64>) {
        match self {
            Self::Joint(seg) => {
                let q = seg.at(t);
                (chain.tip(&q), tip_velocity(chain, &q, &(seg.end - seg.start)))
            }
            Self::Path { at, .. } => {
                let (q, dq) = at(t);
                (chain.tip(&q), tip_velocity(chain, &q, &dq))
            }
            Self::Line { from, to } => (from + (to - from) * t, to - from),
        }
    }

    /// The planar length of the curve, estimated from above (see [`length_bound`]).
    pub(super) fn length_bound(&self, chain: &Chain) -> f64 {
        match self {
            Self::Joint(seg) => length_bound(chain, seg),
            Self::Path { at, .. } => {
                let speed = |t: f64| {
                    let (q, dq) = at(t);
                    tip_velocity(chain, &q, &dq).norm()
                };
                1.25 * (0..=16).map(|i| speed(i as f64 / 16.0)).fold(0.0, f64::max)
            }
            Self::Line { from, to } => (to - from).norm(),
        }
    }

    /// The joint-space segment, when the curve is one.
    pub(super) fn joint(&self) -> Option<&JointSegment> {
        match self {
            Self::Joint(seg) => Some(seg),
            Self::Path { .. } | Self::Line { .. } => None,
        }
    }

    /// The joint angles at t (a line has none of its own: zeros, see [`BoundaryArc::candidate`]).
    pub(super) fn pose(&self, t: f64) -> JointAngles {
        match self {
            Self::Joint(seg) => seg.at(t),
            Self::Path { at, .. } => at(t).0,
            Self::Line { .. } => JointAngles::zeros(),
        }
    }

    /// What each joint does along the curve (a plane line: all moving).
    pub(super) fn roles(&self) -> [JointRole; 3] {
        match self {
            Self::Joint(seg) => seg.roles,
            Self::Path { roles, .. } => *roles,
            Self::Line { .. } => [JointRole::Moving; 3],
        }
    }
}
