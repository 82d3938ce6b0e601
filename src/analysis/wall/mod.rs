//! Fingertip on the wall: exactly where on the wall line y = h the fingertip can touch.
//!
//! The object of the report is the half-plane O = {y ≤ h} (h = −18 mm in the report). This
//! module answers, for any [`Chain`] and its current joint limits:
//!
//! - [`touch_intervals`]: the x-intervals of the wall line that the tip reaches with every joint
//!   inside its limits;
//! - [`touch_intervals_without_penetration`]: the same, with no other joint (M, P, D; for the
//!   thumb M and IP) inside the wall (y < h). The half-plane is convex, so then no phalanx
//!   crosses into the object either;
//! - [`wall_cases`]: the report's three special cases (proximal phalanx horizontal and/or distal
//!   phalanx vertical), under all joint limits;
//! - [`contact_curves`]: the wall-contact set in joint space, as polylines for drawing.
//!
//! # How the intervals are made exact
//!
//! The wall contacts form a set S = {q in the limit box : y(q) = h} in joint space, and the
//! touch set is its shadow on the x-axis. Each end of a touch interval is an extreme of x on S,
//! and such an extreme sits on some face of the limit box (a set of joints held at limits) at a
//! point where the joints that are still free cannot move the tip in a direction other than
//! along the wall. For a planar chain that means the free joints and the tip are collinear:
//! a *singular* pose of the free joints. So the candidates for interval ends are
//!
//! - the wall crossings of every edge of the limit box (one joint free: the tip moves on a
//!   circular arc about that joint), and
//! - the wall crossings of the singular arcs of every face (the outer free joint at a value
//!   that makes it collinear with the inner free joint and the tip; the inner joint then swings
//!   the tip on a circle of extreme radius).
//!
//! Every candidate is a root of a one-variable function, found by dense sampling and refined by
//! bisection to about 1e-14 rad (a few 1e-13 mm at the tip); double roots where the wall only
//! grazes an arc are found by a golden-section search for the extreme. Between two neighbouring
//! candidates the touch set is either all in or all out, decided by asking whether the midpoint
//! is reachable: the inverse kinematics of a point is solved exactly (law of cosines along the
//! faces of the box, plus the poses that are extreme in θD along the self-motion of the
//! redundant free finger).
//!
//! The no-penetration variant adds two constraints: y_P ≥ h, which only narrows the MCP limit
//! (L₁ sin θM ≥ h), and y_D ≥ h. Where y_D = h holds together with y = h the distal phalanx lies
//! flat on the wall (φ = kπ); those poses form extra pieces whose candidates are added.

mod intervals;
mod joint_space;
mod pieces;
mod roots;
mod sheet;

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

pub(crate) use intervals::sub_intervals;
use intervals::{touch_set_with_poses, union};
use joint_space::{LimitBox, Segment, Shape, phase_values, shape};
use pieces::{Piece, base_pieces, distal_on_wall_pieces, joints_outside_wall};
use sheet::Sheet;

use crate::kinematics::{Chain, InputError, JointAngles, OptionsError, Variables, WallError};

/// A closed interval [a, b] of the wall line, in mm (a = b for a single touching point).
pub type Interval = [f64; 2];

pub use crate::kinematics::REPORT_WALL_Y;

/// Candidate x-values closer than this (mm) are one end of an interval.
const SAME_X: f64 = 1e-9;
/// How far outside a joint limit a computed pose may be and still count (rad).
const LIMIT_SLACK: f64 = 1e-9;
/// How far from the wall a tip may be and still be on it (mm).
const ON_WALL: f64 = 1e-9;

/// One end of a touch interval: its x on the wall and a pose (inside all limits) that puts the
/// tip there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallContact {
    /// x on the wall line (mm).
    pub x: f64,
    /// Joint angles (θM, θP, θD) that reach (x, h); the thumb's third entry is 0.
    pub q: JointAngles,
}

/// A touch interval with a pose at each end (the ends show which joints sit at limits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TouchInterval {
    /// The left end.
    pub from: WallContact,
    /// The right end.
    pub to: WallContact,
}

impl TouchInterval {
    /// The plain interval [from.x, to.x].
    pub fn interval(&self) -> Interval {
        [self.from.x, self.to.x]
    }
}

/// The report's three special cases of the fingertip on the wall, under all joint limits.
#[derive(Debug, Clone, PartialEq)]
pub struct WallCases {
    /// (a) Proximal phalanx horizontal (θM = 0) and distal phalanx vertical (φ = −π/2): the
    /// contact x-values, usually one or none (the coupled model has no freedom left, so it
    /// touches only by coincidence).
    pub proximal_horizontal_distal_vertical: Vec<f64>,
    /// (b) Distal phalanx vertical only (φ = θM + θP + θD = −π/2): the x-intervals.
    pub distal_vertical: Vec<Interval>,
    /// (c) Proximal phalanx horizontal only (θM = 0): the x-intervals.
    pub proximal_horizontal: Vec<Interval>,
}

/// Everything [`analyse_wall`] computes for one wall height.
#[derive(Debug, Clone, PartialEq)]
pub struct WallAnalysis {
    /// The wall line y = h (mm).
    pub wall_y: f64,
    /// Where the tip can touch with every joint inside its limits (with the poses at the ends).
    pub touch: Vec<TouchInterval>,
    /// Where it can touch with no joint inside the wall as well.
    pub touch_without_penetration: Vec<TouchInterval>,
    /// The report's three cases.
    pub cases: WallCases,
}

/// One curve family member of the wall-contact set in joint space.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactCurve {
    /// The free model's fixed θD of this curve (rad); `None` for the coupled model and the
    /// thumb, whose contact set is itself a curve.
    pub distal: Option<f64>,
    /// Polylines of (θM, θP) (thumb: (θM, θIP)) in rad, each inside the limit box, along which
    /// the tip is on the wall.
    pub polylines: Vec<Vec<[f64; 2]>>,
}

impl ContactCurve {
    /// The joint angles of one polyline vertex (adds θD = k·θP when coupled, or the fixed θD).
    pub fn joint_angles(&self, chain: &Chain, vertex: [f64; 2]) -> JointAngles {
        chain.joint_angles(&Variables::new(vertex[0], vertex[1], self.distal.unwrap_or(0.0)))
    }
}

/// The wall-contact set in joint space, for drawing.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactCurves {
    /// Names of the two plotted axes, e.g. `["θM", "θP"]`.
    pub axes: [&'static str; 2],
    /// One curve (coupled, thumb) or one per θD value (free model).
    pub curves: Vec<ContactCurve>,
}

fn check_wall(h: f64) -> Result<(), InputError> {
    if h.is_finite() { Ok(()) } else { Err(WallError::Height { value: h }.into()) }
}

/// The x-intervals of the wall line y = `h` that the fingertip touches with every joint inside
/// its limits, sorted and disjoint; empty when the wall is out of reach.
///
/// ```
/// use finger_ik::analysis::wall::touch_intervals;
/// use finger_ik::kinematics::{Chain, Finger, Model};
/// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
/// assert!(touch_intervals(&index, -18.0).unwrap().len() >= 1);
/// assert!(touch_intervals(&index, -100.0).unwrap().is_empty());
/// ```
pub fn touch_intervals(chain: &Chain, h: f64) -> Result<Vec<Interval>, InputError> {
    Ok(touch_contacts(chain, h)?.iter().map(TouchInterval::interval).collect())
}

/// [`touch_intervals`] with a pose attaining each end.
pub fn touch_contacts(chain: &Chain, h: f64) -> Result<Vec<TouchInterval>, InputError> {
    check_wall(h)?;
    let bx = LimitBox::of(chain);
    let pieces = base_pieces(chain);
    Ok(touch_set_with_poses(chain, &bx, h, &pieces, &|_| true))
}

/// The x-intervals where the tip touches the wall y = `h` while no joint (M, P, D; thumb: M, IP)
/// lies inside the wall (y < h). A subset of [`touch_intervals`]. When h > 0 the base joint M
/// itself is inside the object and the result is empty.
pub fn touch_intervals_without_penetration(chain: &Chain, h: f64) -> Result<Vec<Interval>, InputError> {
    Ok(touch_contacts_without_penetration(chain, h)?.iter().map(TouchInterval::interval).collect())
}

/// [`touch_intervals_without_penetration`] with a pose attaining each end.
pub fn touch_contacts_without_penetration(chain: &Chain, h: f64) -> Result<Vec<TouchInterval>, InputError> {
    check_wall(h)?;
    if h > 0.0 {
        return Ok(Vec::new());
    }
    let full = LimitBox::of(chain);
    let l1 = chain.lengths().first().copied().unwrap_or(0.0);
    let mut pieces = base_pieces(chain);
    pieces.extend(distal_on_wall_pieces(chain));
    let keep = |q: &JointAngles| joints_outside_wall(chain, q, h);
    let mut all = Vec::new();
    // y_P = L₁ sin θM ≥ h narrows the MCP limit to one or two sub-intervals.
    for mcp in sub_intervals(|t| l1 * t.sin() - h, full[0].min, full[0].max, l1) {
        let mut bx = full;
        bx[0].min = mcp[0];
        bx[0].max = mcp[1];
        all.extend(touch_set_with_poses(chain, &bx, h, &pieces, &keep));
    }
    Ok(union(all))
}

/// The report's three cases for the wall y = `h`, computed under all joint limits of `chain`
/// (free model: the report's setting; coupled model and thumb: the same conditions with their
/// fewer degrees of freedom, giving isolated points as degenerate intervals).
pub fn wall_cases(chain: &Chain, h: f64) -> Result<WallCases, InputError> {
    check_wall(h)?;
    let bx = LimitBox::of(chain);
    let vertical = phase_values(&bx, -PI / 2.0, TAU);
    let mut a_pieces = Vec::new();
    let mut b_pieces = Vec::new();
    let e_m = Vector3::x();
    let e_p = Vector3::y();
    let e_d = Vector3::z();
    match shape(chain) {
        Shape::Free3 => {
            for &phi in &vertical {
                // θM = 0 and θP + θD = φ: one free angle, θP, with θD = φ − θP.
                a_pieces.extend(Segment::clip(phi * e_d, Vector3::new(0.0, 1.0, -1.0), &bx).map(Piece::Segment));
                b_pieces.push(Piece::Sheet(Sheet::new(
                    chain,
                    phi * e_d,
                    Vector3::new(1.0, 0.0, -1.0),
                    Vector3::new(0.0, 1.0, -1.0),
                )));
            }
        }
        Shape::Coupled(k) => {
            for &phi in &vertical {
                if (1.0 + k).abs() > 1e-12 {
                    let tp = phi / (1.0 + k);
                    a_pieces.push(Piece::Point(JointAngles::new(0.0, tp, k * tp)));
                }
                b_pieces.extend(Segment::clip(phi * e_m, Vector3::new(-(1.0 + k), 1.0, k), &bx).map(Piece::Segment));
            }
        }
        Shape::Thumb => {
            for &phi in &vertical {
                a_pieces.push(Piece::Point(JointAngles::new(0.0, phi, 0.0)));
                b_pieces.extend(Segment::clip(phi * e_m, Vector3::new(-1.0, 1.0, 0.0), &bx).map(Piece::Segment));
            }
        }
    }
    let c_pieces: Vec<Piece> = match shape(chain) {
        Shape::Free3 => vec![Piece::Sheet(Sheet::new(chain, JointAngles::zeros(), e_p, e_d))],
        Shape::Coupled(k) => Segment::clip(JointAngles::zeros(), Vector3::new(0.0, 1.0, k), &bx)
            .map(Piece::Segment)
            .into_iter()
            .collect(),
        Shape::Thumb => Segment::clip(JointAngles::zeros(), e_p, &bx).map(Piece::Segment).into_iter().collect(),
    };
    let touch_set = |pieces: &[Piece]| -> Vec<Interval> {
        touch_set_with_poses(chain, &bx, h, pieces, &|_| true).iter().map(TouchInterval::interval).collect()
    };
    let a = touch_set(&a_pieces).into_iter().map(|i| 0.5 * (i[0] + i[1])).collect();
    Ok(WallCases {
        proximal_horizontal_distal_vertical: a,
        distal_vertical: touch_set(&b_pieces),
        proximal_horizontal: touch_set(&c_pieces),
    })
}

/// Touch intervals, no-penetration intervals and the report's cases in one call.
pub fn analyse_wall(chain: &Chain, h: f64) -> Result<WallAnalysis, InputError> {
    Ok(WallAnalysis {
        wall_y: h,
        touch: touch_contacts(chain, h)?,
        touch_without_penetration: touch_contacts_without_penetration(chain, h)?,
        cases: wall_cases(chain, h)?,
    })
}

/// The most curves [`contact_curves`] draws for the free model (each is a whole polyline).
pub const MAX_CONTACT_CURVES: usize = 1_000;

/// The wall-contact set in joint space as polylines inside the limit box.
///
/// Coupled model: the curve(s) in the (θM, θP) plane; thumb: in (θM, θIP); free model: the
/// contact surface drawn as `distal_count` curves in (θM, θP), one per θD value evenly spread
/// over the DIP limit (ends included). Each curve is exact pointwise: for a given θP the tip
/// circles about M as θM turns, so θM = asin((h − c_y)/ρ) − γ or π − asin(…) − γ in closed form;
/// the ends where a curve leaves the box are refined by bisection.
pub fn contact_curves(chain: &Chain, h: f64, distal_count: usize) -> Result<ContactCurves, InputError> {
    check_wall(h)?;
    let bx = LimitBox::of(chain);
    let e_m = Vector3::x();
    let e_p = Vector3::y();
    let (axes, sheets): ([&'static str; 2], Vec<(Option<f64>, Sheet)>) = match shape(chain) {
        Shape::Free3 => {
            if !(1..=MAX_CONTACT_CURVES).contains(&distal_count) {
                return Err(OptionsError::ContactCurveCount { value: distal_count }.into());
            }
            let values: Vec<f64> = if distal_count == 1 {
                vec![0.5 * (bx[2].min + bx[2].max)]
            } else {
                (0..distal_count)
                    .map(|i| bx[2].min + (bx[2].max - bx[2].min) * i as f64 / (distal_count - 1) as f64)
                    .collect()
            };
            let sheets = values.into_iter().map(|d| (Some(d), Sheet::new(chain, d * Vector3::z(), e_m, e_p))).collect();
            (["θM", "θP"], sheets)
        }
        Shape::Coupled(k) => {
            (["θM", "θP"], vec![(None, Sheet::new(chain, JointAngles::zeros(), e_m, Vector3::new(0.0, 1.0, k)))])
        }
        Shape::Thumb => (["θM", "θIP"], vec![(None, Sheet::new(chain, JointAngles::zeros(), e_m, e_p))]),
    };
    let curves = sheets
        .into_iter()
        .map(|(distal, sheet)| ContactCurve { distal, polylines: sheet.wall_polylines(chain, &bx, h) })
        .collect();
    Ok(ContactCurves { axes, curves })
}
