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

mod candidates;
mod extremes;
mod geometry;
mod oracle;
mod sub_chain;
mod trace;

use nalgebra::Point2;

pub(crate) use candidates::{Candidate, candidate_segments};
pub(crate) use geometry::e;
pub(crate) use oracle::Oracle;
pub(crate) use trace::{trace, trace_candidates};

use crate::kinematics::{Chain, InputError, JointAngles, TargetError, joint_names};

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

    /// The parameter t of the point of the segment's line nearest to `q` (in joint space);
    /// NaN for a segment of zero length.
    pub(crate) fn project(&self, q: &JointAngles) -> f64 {
        let dq = self.end - self.start;
        (q - self.start).dot(&dq) / dq.norm_squared()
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
        let candidates = candidate_segments(&oracle);
        let region = trace(chain, &candidates, &|p| oracle.contains(p));
        let fallback = || {
            let q = JointAngles::new(oracle.mcp.0, 0.0, 0.0);
            (0.0, q, chain.tip(&q))
        };
        let [r_max, r_min, x_max, x_min, y_max, y_min] = extremes::maximise_all(chain, &candidates).map(|best| {
            let (f, q, tip) = best.unwrap_or_else(fallback);
            (f, q, tip)
        });
        let extreme = |(f, q, tip): (f64, JointAngles, Point2<f64>), sign: f64| Extreme { value: sign * f, q, tip };
        let mut r_min = extreme(r_min, -1.0);
        if let Some(q) = oracle.origin {
            r_min = Extreme { value: 0.0, q, tip: chain.tip(&q) };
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
        Err(TargetError::PointNotFinite { what: "workspace point", x: p.x, y: p.y }.into())
    }
}
