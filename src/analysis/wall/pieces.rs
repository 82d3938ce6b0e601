//! The pieces joint space is cut into for the wall contacts (single poses, segments, sheets
//! and the whole box of the free finger), with each piece's candidate contacts and its exact
//! inverse kinematics of a point.

use std::f64::consts::PI;

use nalgebra::{Point2, Vector2, Vector3};

use super::joint_space::{LimitBox, Segment, Shape, multiples_of_pi, phase_values, shape};
use super::roots::roots;
use super::sheet::Sheet;
use super::{LIMIT_SLACK, ON_WALL, SAME_X};
use crate::kinematics::{Chain, JointAngles};

/// The joint space of the chain's model, as pieces whose union is all of it.
pub(super) fn base_pieces(chain: &Chain) -> Vec<Piece> {
    match shape(chain) {
        Shape::Free3 => vec![Piece::Solid],
        Shape::Coupled(k) => {
            vec![Piece::Sheet(Sheet::new(chain, JointAngles::zeros(), Vector3::x(), Vector3::new(0.0, 1.0, k)))]
        }
        Shape::Thumb => vec![Piece::Sheet(Sheet::new(chain, JointAngles::zeros(), Vector3::x(), Vector3::y()))],
    }
}

/// The poses with the distal phalanx lying flat (φ = kπ): where y_D = h meets y = h.
pub(super) fn distal_on_wall_pieces(chain: &Chain) -> Vec<Piece> {
    let bx = LimitBox::of(chain);
    let flat = phase_values(&bx, 0.0, PI);
    match shape(chain) {
        Shape::Free3 => flat
            .into_iter()
            .map(|phi| {
                Piece::Sheet(Sheet::new(
                    chain,
                    phi * Vector3::z(),
                    Vector3::new(1.0, 0.0, -1.0),
                    Vector3::new(0.0, 1.0, -1.0),
                ))
            })
            .collect(),
        Shape::Coupled(k) => flat
            .into_iter()
            .filter_map(|phi| {
                Segment::clip(phi * Vector3::x(), Vector3::new(-(1.0 + k), 1.0, k), &bx).map(Piece::Segment)
            })
            .collect(),
        Shape::Thumb => Vec::new(),
    }
}

/// Whether every joint other than the tip is outside the wall (y ≥ h), with a tiny slack.
pub(super) fn joints_outside_wall(chain: &Chain, q: &JointAngles, h: f64) -> bool {
    let pose = chain.pose(q);
    let n = pose.points.len();
    pose.points.iter().take(n.saturating_sub(1)).all(|p| p.y >= h - ON_WALL)
}

/// A part of joint space on which the wall contacts are computed.
pub(super) enum Piece {
    /// A single pose.
    Point(JointAngles),
    /// A straight segment of joint space (one free parameter).
    Segment(Segment),
    /// A plane of joint space clipped to the box (two free parameters).
    Sheet(Sheet),
    /// The whole 3-D limit box of the free three-joint finger.
    Solid,
}

impl Piece {
    /// Poses of this piece on the wall that may be extremes of x.
    pub(super) fn candidates(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<JointAngles> {
        match self {
            Piece::Point(q) => {
                if bx.contains(q, LIMIT_SLACK) && (chain.tip(q).y - h).abs() <= ON_WALL {
                    vec![*q]
                } else {
                    Vec::new()
                }
            }
            Piece::Segment(seg) => seg.wall_points(chain, h),
            Piece::Sheet(sheet) => sheet.wall_candidates(chain, bx, h),
            Piece::Solid => {
                let mut out: Vec<JointAngles> =
                    solid_faces(chain, bx).iter().flat_map(|f| f.wall_candidates(chain, bx, h)).collect();
                // Interior singular poses: all links collinear (θP, θD multiples of π).
                for tp in multiples_of_pi(bx[1].min, bx[1].max) {
                    for td in multiples_of_pi(bx[2].min, bx[2].max) {
                        if let Some(seg) = Segment::clip(JointAngles::new(0.0, tp, td), Vector3::x(), bx) {
                            out.extend(seg.wall_points(chain, h));
                        }
                    }
                }
                out
            }
        }
    }

    /// Whether some pose of this piece inside the box that passes `keep` has its tip at `p`.
    pub(super) fn reaches(
        &self,
        chain: &Chain,
        bx: &LimitBox,
        p: Point2<f64>,
        keep: &dyn Fn(&JointAngles) -> bool,
    ) -> bool {
        match self {
            // Face by face, stopping at the first hit (the common case is a hit on the first face).
            Piece::Solid => {
                solid_faces(chain, bx).iter().any(|f| f.fiber(chain, bx, p).iter().any(keep))
                    || solid_extremes(chain, bx, p).iter().any(keep)
            }
            _ => self.fiber(chain, bx, p).iter().any(keep),
        }
    }

    /// Poses of this piece, inside the box, whose tip is exactly at `p` (finitely many, or for
    /// the redundant solid enough poses to meet every part of its self-motion).
    fn fiber(&self, chain: &Chain, bx: &LimitBox, p: Point2<f64>) -> Vec<JointAngles> {
        match self {
            Piece::Point(q) => {
                if bx.contains(q, LIMIT_SLACK) && (chain.tip(q) - p).norm() <= ON_WALL {
                    vec![*q]
                } else {
                    Vec::new()
                }
            }
            Piece::Segment(seg) => seg
                .wall_points(chain, p.y)
                .into_iter()
                .filter(|q| bx.contains(q, LIMIT_SLACK) && (chain.tip(q).x - p.x).abs() <= SAME_X)
                .collect(),
            Piece::Sheet(sheet) => sheet.fiber(chain, bx, p),
            Piece::Solid => solid_fiber(chain, bx, p),
        }
    }
}

/// The six faces of the free finger's limit box, each as a sheet whose first parameter is its
/// inner free joint.
fn solid_faces(chain: &Chain, bx: &LimitBox) -> Vec<Sheet> {
    let unit = [Vector3::x(), Vector3::y(), Vector3::z()];
    let mut faces = Vec::new();
    for j in 0..3 {
        let free: Vec<usize> = (0..3).filter(|&i| i != j).collect();
        let bounds = if bx[j].min == bx[j].max { vec![bx[j].min] } else { vec![bx[j].min, bx[j].max] };
        for c in bounds {
            faces.push(Sheet::new(chain, c * unit[j], unit[free[0]], unit[free[1]]));
        }
    }
    faces
}

/// Every pose of the free finger with its tip at `p` that lies on a face of the box or is an
/// extreme of θD along the self-motion (there M, P and the tip are collinear). Each connected
/// part of the self-motion inside the box contains at least one of them.
fn solid_fiber(chain: &Chain, bx: &LimitBox, p: Point2<f64>) -> Vec<JointAngles> {
    let mut out: Vec<JointAngles> = solid_faces(chain, bx).iter().flat_map(|f| f.fiber(chain, bx, p)).collect();
    out.extend(solid_extremes(chain, bx, p));
    out
}

/// The poses with the tip at `p` that are extreme in θD along the self-motion (M, P and the
/// tip collinear: |p| = L₁ ± |P→E|).
fn solid_extremes(chain: &Chain, bx: &LimitBox, p: Point2<f64>) -> Vec<JointAngles> {
    let mut out = Vec::new();
    let l = chain.lengths();
    if let [l1, l2, l3] = *l {
        let r = p.coords.norm();
        // |P→E| for a given θD (the intermediate and distal phalanges as one rigid link).
        let outer = |d: f64| (Vector2::new(l2, 0.0) + l3 * Vector2::new(d.cos(), d.sin())).norm();
        let mut extremes = roots(&|d| outer(d) - (r - l1), bx[2].min, bx[2].max, 1.0, l3);
        extremes.extend(roots(&|d| outer(d) - (l1 - r), bx[2].min, bx[2].max, 1.0, l3));
        for d in extremes {
            out.extend(Sheet::new(chain, d * Vector3::z(), Vector3::x(), Vector3::y()).fiber(chain, bx, p));
        }
    }
    out
}
