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

use std::f64::consts::{PI, TAU};

use nalgebra::{Matrix2, Point2, Vector2, Vector3};

use crate::kinematics::roots::golden_section_min;
use crate::kinematics::{Chain, InputError, JointAngles, Model, Variables};

/// A closed interval [a, b] of the wall line, in mm (a = b for a single touching point).
pub type Interval = [f64; 2];

pub use crate::kinematics::REPORT_WALL_Y;

/// Roots are refined until their bracket is this narrow (rad).
const PARAM_TOL: f64 = 1e-14;
/// Candidate x-values closer than this (mm) are one end of an interval.
const SAME_X: f64 = 1e-9;
/// How far outside a joint limit a computed pose may be and still count (rad).
const LIMIT_SLACK: f64 = 1e-9;
/// How far from the wall a tip may be and still be on it (mm).
const ON_WALL: f64 = 1e-9;
/// Largest angle step (rad, times the fastest rotation rate) between samples of a root search.
const SAMPLE_STEP: f64 = 4e-3;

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
    if h.is_finite() { Ok(()) } else { Err(crate::kinematics::WallError::Height { value: h }.into()) }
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
    for mcp in sub_intervals(|t| l1 * t.sin() - h, full.lo[0], full.hi[0], l1) {
        let mut bx = full;
        bx.lo[0] = mcp[0];
        bx.hi[0] = mcp[1];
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
    let a = touch_set(chain, &bx, h, &a_pieces, &|_| true).into_iter().map(|i| 0.5 * (i[0] + i[1])).collect();
    Ok(WallCases {
        proximal_horizontal_distal_vertical: a,
        distal_vertical: touch_set(chain, &bx, h, &b_pieces, &|_| true),
        proximal_horizontal: touch_set(chain, &bx, h, &c_pieces, &|_| true),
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
                return Err(crate::kinematics::OptionsError::ContactCurveCount { value: distal_count }.into());
            }
            let values: Vec<f64> = if distal_count == 1 {
                vec![0.5 * (bx.lo[2] + bx.hi[2])]
            } else {
                (0..distal_count)
                    .map(|i| bx.lo[2] + (bx.hi[2] - bx.lo[2]) * i as f64 / (distal_count - 1) as f64)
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

// ---------------------------------------------------------------------------------------------
// The pieces of joint space and their wall contacts.

/// Which joint structure the chain has.
#[derive(Clone, Copy)]
enum Shape {
    /// Three independent joints (free model).
    Free3,
    /// θD = k·θP (two variables).
    Coupled(f64),
    /// Two joints (MCP, IP).
    Thumb,
}

fn shape(chain: &Chain) -> Shape {
    match chain.model() {
        Model::Coupled { ratio } => Shape::Coupled(ratio),
        Model::Free if chain.joint_count() == 3 => Shape::Free3,
        Model::Free => Shape::Thumb,
    }
}

/// The limits in effect, one [lo, hi] per joint angle; the thumb's missing DIP is pinned at 0.
#[derive(Debug, Clone, Copy)]
struct LimitBox {
    lo: [f64; 3],
    hi: [f64; 3],
}

impl LimitBox {
    fn of(chain: &Chain) -> LimitBox {
        let mut bx = LimitBox { lo: [0.0; 3], hi: [0.0; 3] };
        for (j, limit) in chain.limits().iter().enumerate().take(3) {
            bx.lo[j] = limit.min;
            bx.hi[j] = limit.max;
        }
        bx
    }

    fn contains(&self, q: &JointAngles, slack: f64) -> bool {
        (0..3).all(|j| q[j] >= self.lo[j] - slack && q[j] <= self.hi[j] + slack)
    }
}

/// The joint space of the chain's model, as pieces whose union is all of it.
fn base_pieces(chain: &Chain) -> Vec<Piece> {
    match shape(chain) {
        Shape::Free3 => vec![Piece::Solid],
        Shape::Coupled(k) => {
            vec![Piece::Sheet(Sheet::new(chain, JointAngles::zeros(), Vector3::x(), Vector3::new(0.0, 1.0, k)))]
        }
        Shape::Thumb => vec![Piece::Sheet(Sheet::new(chain, JointAngles::zeros(), Vector3::x(), Vector3::y()))],
    }
}

/// The poses with the distal phalanx lying flat (φ = kπ): where y_D = h meets y = h.
fn distal_on_wall_pieces(chain: &Chain) -> Vec<Piece> {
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

/// The values φ₀ + k·period that φ = θM + θP + θD can take inside the box (at most 64).
fn phase_values(bx: &LimitBox, phi0: f64, period: f64) -> Vec<f64> {
    let lo: f64 = bx.lo.iter().sum();
    let hi: f64 = bx.hi.iter().sum();
    let first = ((lo - phi0) / period).ceil();
    let last = ((hi - phi0) / period).floor();
    let mut out = Vec::new();
    let mut k = first;
    while k <= last && out.len() < 64 {
        out.push(phi0 + k * period);
        k += 1.0;
    }
    out
}

/// Whether every joint other than the tip is outside the wall (y ≥ h), with a tiny slack.
fn joints_outside_wall(chain: &Chain, q: &JointAngles, h: f64) -> bool {
    let pose = chain.pose(q);
    let n = pose.points.len();
    pose.points.iter().take(n.saturating_sub(1)).all(|p| p.y >= h - ON_WALL)
}

/// A part of joint space on which the wall contacts are computed.
enum Piece {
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
    fn candidates(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<JointAngles> {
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
                for tp in multiples_of_pi(bx.lo[1], bx.hi[1]) {
                    for td in multiples_of_pi(bx.lo[2], bx.hi[2]) {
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
    fn reaches(&self, chain: &Chain, bx: &LimitBox, p: Point2<f64>, keep: &dyn Fn(&JointAngles) -> bool) -> bool {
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
        let bounds = if bx.lo[j] == bx.hi[j] { vec![bx.lo[j]] } else { vec![bx.lo[j], bx.hi[j]] };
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
        let mut extremes = roots(&|d| outer(d) - (r - l1), bx.lo[2], bx.hi[2], 1.0, l3);
        extremes.extend(roots(&|d| outer(d) - (l1 - r), bx.lo[2], bx.hi[2], 1.0, l3));
        for d in extremes {
            out.extend(Sheet::new(chain, d * Vector3::z(), Vector3::x(), Vector3::y()).fiber(chain, bx, p));
        }
    }
    out
}

fn multiples_of_pi(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut k = (lo / PI).ceil();
    while k * PI <= hi && out.len() < 16 {
        out.push(k * PI);
        k += 1.0;
    }
    out
}

/// A straight segment q(t) = q0 + t·dir, t ∈ [t0, t1], of joint space inside the box.
#[derive(Debug, Clone, Copy)]
struct Segment {
    q0: JointAngles,
    dir: JointAngles,
    t0: f64,
    t1: f64,
}

impl Segment {
    /// The part of the line q0 + t·dir inside the box, if any.
    fn clip(q0: JointAngles, dir: JointAngles, bx: &LimitBox) -> Option<Segment> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..3 {
            if dir[j].abs() < 1e-15 {
                if q0[j] < bx.lo[j] - LIMIT_SLACK || q0[j] > bx.hi[j] + LIMIT_SLACK {
                    return None;
                }
            } else {
                let a = (bx.lo[j] - q0[j]) / dir[j];
                let b = (bx.hi[j] - q0[j]) / dir[j];
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if !(t0.is_finite() && t1.is_finite()) || t0 > t1 + 1e-12 {
            return None;
        }
        let t1 = t1.max(t0);
        Some(Segment { q0, dir, t0, t1 })
    }

    fn at(&self, t: f64) -> JointAngles {
        self.q0 + t * self.dir
    }

    /// The fastest turning rate of any phalanx per unit of t: bounds how fast the tip moves.
    fn rate(&self) -> f64 {
        rate_of(&self.dir)
    }

    /// The poses of this segment with the tip on the wall y = h.
    fn wall_points(&self, chain: &Chain, h: f64) -> Vec<JointAngles> {
        roots(&|t| chain.tip(&self.at(t)).y - h, self.t0, self.t1, self.rate(), self.rate() * chain.total_length())
            .into_iter()
            .map(|t| self.at(t))
            .collect()
    }
}

fn rate_of(dir: &JointAngles) -> f64 {
    let mut sum = 0.0;
    let mut worst: f64 = 1.0;
    for j in 0..3 {
        sum += dir[j];
        worst = worst.max(sum.abs());
    }
    worst
}

/// A plane of joint space, q(s, t) = q0 + s·a + t·b, clipped to the box.
///
/// The first parameter s turns everything beyond one joint rigidly, so the tip moves on a
/// circle about a fixed centre: tip(s, t) = C + R(s)·(tip(0, t) − C). The radius
/// ρ(t) = |tip(0, t) − C| depends on t alone; where dρ/dt = 0 the sheet is singular.
struct Sheet {
    q0: JointAngles,
    a: JointAngles,
    b: JointAngles,
    center: Point2<f64>,
}

impl Sheet {
    fn new(chain: &Chain, q0: JointAngles, a: JointAngles, b: JointAngles) -> Sheet {
        // The centre is the fixed point of the rotation by 1 rad: (I − R)·C = F₁ − R·F₀.
        let f0 = chain.tip(&q0).coords;
        let f1 = chain.tip(&(q0 + a)).coords;
        let (s, c) = 1f64.sin_cos();
        let rot = Matrix2::new(c, -s, s, c);
        let center = (Matrix2::identity() - rot)
            .try_inverse()
            .map(|inv| Point2::from(inv * (f1 - rot * f0)))
            .unwrap_or_else(Point2::origin);
        Sheet { q0, a, b, center }
    }

    fn q(&self, s: f64, t: f64) -> JointAngles {
        self.q0 + s * self.a + t * self.b
    }

    /// The range of t over the box (through a joint that moves with t only).
    fn t_range(&self, bx: &LimitBox) -> (f64, f64) {
        // Every joint that moves with t alone bounds t: in the coupled model both θP and
        // θD = k·θP (with a large k the DIP limit is the narrower one, and sampling the PIP
        // range at the pace of θD took seconds).
        let mut range: Option<(f64, f64)> = None;
        for j in 0..3 {
            if self.a[j].abs() < 1e-15 && self.b[j].abs() > 1e-15 {
                let x = (bx.lo[j] - self.q0[j]) / self.b[j];
                let y = (bx.hi[j] - self.q0[j]) / self.b[j];
                let (lo, hi) = (x.min(y), x.max(y));
                range = Some(range.map_or((lo, hi), |(l, h)| (l.max(lo), h.min(hi))));
            }
        }
        match range {
            // Rounding can cross the ends of a range one ulp wide.
            Some((l, h)) if l > h => (0.5 * (l + h), 0.5 * (l + h)),
            Some(r) => r,
            None => (-TAU, TAU),
        }
    }

    fn radius(&self, chain: &Chain, t: f64) -> f64 {
        (chain.tip(&self.q(0.0, t)) - self.center).norm()
    }

    /// The sheet's edges: where one joint sits at a limit.
    fn edges(&self, bx: &LimitBox) -> Vec<Segment> {
        let mut out = Vec::new();
        for j in 0..3 {
            let (aj, bj) = (self.a[j], self.b[j]);
            if aj.abs() < 1e-15 && bj.abs() < 1e-15 {
                continue;
            }
            let bounds = if bx.lo[j] == bx.hi[j] { vec![bx.lo[j]] } else { vec![bx.lo[j], bx.hi[j]] };
            for c in bounds {
                let rhs = c - self.q0[j];
                let (point, dir) = if bj.abs() >= aj.abs() {
                    ((0.0, rhs / bj), (1.0, -aj / bj))
                } else {
                    ((rhs / aj, 0.0), (-bj / aj, 1.0))
                };
                let q0 = self.q(point.0, point.1);
                let d = dir.0 * self.a + dir.1 * self.b;
                out.extend(Segment::clip(q0, d, bx));
            }
        }
        out
    }

    /// The singular arcs: lines t = t* with dρ/dt = 0 (free joints collinear with the tip).
    fn singular_segments(&self, chain: &Chain, bx: &LimitBox) -> Vec<Segment> {
        let (t0, t1) = self.t_range(bx);
        let step = 1e-6;
        let slope = |t: f64| (self.radius(chain, t + step) - self.radius(chain, t - step)) / (2.0 * step);
        // No slope bound here: ρ″ grows without bound where the tip passes near the centre.
        roots(&slope, t0, t1, rate_of(&self.b), f64::INFINITY)
            .into_iter()
            .filter_map(|t| Segment::clip(self.q(0.0, t), self.a, bx))
            .collect()
    }

    fn wall_candidates(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<JointAngles> {
        let mut out = Vec::new();
        for seg in self.edges(bx).into_iter().chain(self.singular_segments(chain, bx)) {
            out.extend(seg.wall_points(chain, h));
        }
        out
    }

    /// Every pose of the sheet inside the box with the tip at `p` (inverse kinematics by the
    /// radius: ρ(t) = |p − C| fixes t, then s is the angle that turns tip(0, t) onto p).
    fn fiber(&self, chain: &Chain, bx: &LimitBox, p: Point2<f64>) -> Vec<JointAngles> {
        let rho = (p - self.center).norm();
        let (t0, t1) = self.t_range(bx);
        let mut out = Vec::new();
        let rate = rate_of(&self.b);
        for t in roots(&|t| self.radius(chain, t) - rho, t0, t1, rate, rate * chain.total_length()) {
            let g = chain.tip(&self.q(0.0, t)) - self.center;
            if g.norm() < 1e-12 {
                // The tip sits on the centre: every s works; take any inside the box.
                if let Some(seg) = Segment::clip(self.q(0.0, t), self.a, bx) {
                    out.push(seg.at(seg.t0));
                }
                continue;
            }
            let target = p - self.center;
            let s = target.y.atan2(target.x) - g.y.atan2(g.x);
            for m in -3..=3 {
                let q = self.q(s + TAU * f64::from(m), t);
                if bx.contains(&q, LIMIT_SLACK) {
                    out.push(q);
                }
            }
        }
        out
    }

    /// The curve of the sheet where the tip is on the wall, as polylines in (s, t); s must be
    /// θM (the sheet turns the whole finger about M).
    fn wall_polylines(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<Vec<[f64; 2]>> {
        let (t0, t1) = self.t_range(bx);
        let n = 400usize;
        const FILL: usize = 32;
        let s_mid = 0.5 * (bx.lo[0] + bx.hi[0]);
        // Branch σ ∈ {0, 1} of θM at parameter t, if it exists and lies in the box.
        let branch = |t: f64, sigma: usize| -> Option<[f64; 2]> {
            let g = chain.tip(&self.q(0.0, t)) - self.center;
            let rho = g.norm();
            if rho < 1e-12 {
                return None;
            }
            let v = (h - self.center.y) / rho;
            if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&v) {
                return None;
            }
            let v = v.clamp(-1.0, 1.0);
            let gamma = g.y.atan2(g.x);
            let s = if sigma == 0 { v.asin() - gamma } else { PI - v.asin() - gamma };
            let s = s - TAU * ((s - s_mid) / TAU).round();
            bx.contains(&self.q(s, t), 1e-12).then_some([s, t])
        };
        // Besides even samples, every t where the curve turns (ρ(t) = |h − c_y|) or meets the MCP
        // limits, so that short stretches between two samples are not lost.
        let mut ts: Vec<f64> = (0..=n).map(|i| t0 + (t1 - t0) * i as f64 / n as f64).collect();
        let rate = rate_of(&self.b);
        let slope = rate * chain.total_length();
        let level = (h - self.center.y).abs();
        ts.extend(roots(&|t| self.radius(chain, t) - level, t0, t1, rate, slope));
        for bound in [bx.lo[0], bx.hi[0]] {
            ts.extend(roots(&|t| chain.tip(&self.q(bound, t)).y - h, t0, t1, rate, slope));
        }
        // The limits of joints that move with t alone (coupled: θD = k·θP) are fixed values of t.
        for j in 0..3 {
            if self.a[j].abs() < 1e-15 && self.b[j].abs() > 1e-15 {
                for bound in [bx.lo[j], bx.hi[j]] {
                    let t = (bound - self.q0[j]) / self.b[j];
                    if (t0..=t1).contains(&t) {
                        ts.push(t);
                    }
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.dedup_by(|b, a| (*b - *a).abs() < 1e-13);
        let mut lines = Vec::new();
        for sigma in 0..2 {
            let mut line: Vec<[f64; 2]> = Vec::new();
            let mut prev: Option<(f64, bool)> = None;
            for &t in &ts {
                let here = branch(t, sigma);
                if let Some((tp, was_in)) = prev
                    && was_in != here.is_some()
                {
                    // Refine where the branch leaves the box (or turns into the other branch).
                    let (mut inside, mut outside) = if was_in { (tp, t) } else { (t, tp) };
                    for _ in 0..60 {
                        let mid = 0.5 * (inside + outside);
                        if branch(mid, sigma).is_some() { inside = mid } else { outside = mid }
                    }
                    // Near a turning point θM moves like √(t − t*), so the last step is filled
                    // with points crowding quadratically towards the end.
                    let last_inside = if was_in { tp } else { t };
                    let fill = |k: usize| {
                        let u = 1.0 - k as f64 / FILL as f64;
                        branch(inside - (inside - last_inside) * u * u, sigma)
                    };
                    if was_in {
                        line.extend((1..FILL).filter_map(fill));
                        line.extend(branch(inside, sigma));
                        if line.len() >= 2 {
                            lines.push(std::mem::take(&mut line));
                        }
                        line.clear();
                    } else {
                        line.clear();
                        line.extend(branch(inside, sigma));
                        line.extend((1..FILL).rev().filter_map(fill));
                    }
                }
                line.extend(here);
                prev = Some((t, here.is_some()));
            }
            if line.len() >= 2 {
                lines.push(line);
            }
        }
        lines
    }
}

// ---------------------------------------------------------------------------------------------
// Assembling intervals.

/// The touch set of the union of `pieces` (poses passing `keep`), as sorted disjoint intervals
/// with a pose at each end.
fn touch_set_with_poses(
    chain: &Chain,
    bx: &LimitBox,
    h: f64,
    pieces: &[Piece],
    keep: &dyn Fn(&JointAngles) -> bool,
) -> Vec<TouchInterval> {
    let mut contacts = Vec::new();
    for piece in pieces {
        for q in piece.candidates(chain, bx, h) {
            if bx.contains(&q, LIMIT_SLACK) && keep(&q) {
                let x = chain.tip(&q).x;
                if x.is_finite() {
                    contacts.push((x, q));
                }
            }
        }
    }
    let reachable = |x: f64| {
        let p = Point2::new(x, h);
        pieces.iter().any(|piece| piece.reaches(chain, bx, p, keep))
    };
    assemble_with(contacts, &reachable)
        .into_iter()
        .map(|[a, b]| TouchInterval { from: WallContact { x: a.0, q: a.1 }, to: WallContact { x: b.0, q: b.1 } })
        .collect()
}

/// The touch set of the union of `pieces` (poses passing `keep`), as sorted disjoint intervals.
fn touch_set(
    chain: &Chain,
    bx: &LimitBox,
    h: f64,
    pieces: &[Piece],
    keep: &dyn Fn(&JointAngles) -> bool,
) -> Vec<Interval> {
    touch_set_with_poses(chain, bx, h, pieces, keep).iter().map(TouchInterval::interval).collect()
}

/// Intervals from their possible ends, each end carrying its payload: between two neighbouring
/// candidates the set is all in or all out, decided at the midpoint.
fn assemble_with<T: Copy>(mut items: Vec<(f64, T)>, member: &dyn Fn(f64) -> bool) -> Vec<[(f64, T); 2]> {
    items.sort_by(|a, b| a.0.total_cmp(&b.0));
    items.dedup_by(|b, a| (b.0 - a.0).abs() <= SAME_X);
    let mut out: Vec<[(f64, T); 2]> = Vec::new();
    for (i, &item) in items.iter().enumerate() {
        let joined = i > 0 && member(0.5 * (items[i - 1].0 + item.0));
        match out.last_mut() {
            Some(last) if joined => last[1] = item,
            _ => out.push([item, item]),
        }
    }
    out
}

/// [`assemble_with`] without payload.
fn assemble(xs: Vec<f64>, member: &dyn Fn(f64) -> bool) -> Vec<Interval> {
    assemble_with(xs.into_iter().map(|x| (x, ())).collect(), member).into_iter().map(|[a, b]| [a.0, b.0]).collect()
}

/// Sorted disjoint union of touch intervals (the ends keep their poses).
fn union(mut all: Vec<TouchInterval>) -> Vec<TouchInterval> {
    all.sort_by(|a, b| a.from.x.total_cmp(&b.from.x));
    let mut out: Vec<TouchInterval> = Vec::new();
    for i in all {
        match out.last_mut() {
            Some(last) if i.from.x <= last.to.x + SAME_X => {
                if i.to.x > last.to.x {
                    last.to = i.to;
                }
            }
            _ => out.push(i),
        }
    }
    out
}

/// The sub-intervals of [lo, hi] where f ≥ 0.
pub(crate) fn sub_intervals(f: impl Fn(f64) -> f64, lo: f64, hi: f64, slope: f64) -> Vec<Interval> {
    let mut ends = roots(&f, lo, hi, 1.0, slope);
    ends.push(lo);
    ends.push(hi);
    ends.retain(|&t| f(t) >= -1e-12);
    let mut pieces = assemble(ends, &|t| f(t) >= 0.0);
    // Isolated touching points of y_P = h do not carry any contact of their own.
    pieces.retain(|i| i[1] > i[0] || lo == hi);
    pieces
}

// ---------------------------------------------------------------------------------------------
// Roots of one-variable functions.

/// Every root of `f` on [lo, hi]: sign changes refined by bisection, and double roots (or close
/// pairs) found at local minima of |f| by a golden-section search. `rate` scales the sampling to
/// how fast `f` can turn; `slope` bounds |f′|, so that minima of |f| too far from zero to hide a
/// root are skipped.
fn roots(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, rate: f64, slope: f64) -> Vec<f64> {
    if !lo.is_finite() || !hi.is_finite() || lo > hi {
        return Vec::new();
    }
    let span = hi - lo;
    if span < PARAM_TOL {
        return if f(lo).abs() <= ON_WALL { vec![lo] } else { Vec::new() };
    }
    let n = ((span * rate.max(1.0) / SAMPLE_STEP).ceil() as usize).clamp(16, 200_000);
    let ts: Vec<f64> = (0..=n).map(|i| if i == n { hi } else { lo + span * i as f64 / n as f64 }).collect();
    let vs: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
    let mut out = Vec::new();
    for i in 0..=n {
        if vs[i] == 0.0 {
            out.push(ts[i]);
            // A second root may hide next to a sample that is itself a root.
            for (a, b, other) in [(i.wrapping_sub(1), i, i.wrapping_sub(1)), (i, i + 1, i + 1)] {
                if other > n || vs[other] == 0.0 {
                    continue;
                }
                let sign = vs[other].signum();
                let (tm, vm) = golden_section_min(&|t| sign * f(t), ts[a], ts[b], PARAM_TOL);
                if vm < 0.0 {
                    out.push(if other > i { bisect(f, tm, ts[b]) } else { bisect(f, ts[a], tm) });
                }
            }
        } else if i < n && vs[i] * vs[i + 1] < 0.0 {
            out.push(bisect(f, ts[i], ts[i + 1]));
        }
    }
    for i in 0..=n {
        let here = vs[i];
        let left = if i > 0 { vs[i - 1] } else { here };
        let right = if i < n { vs[i + 1] } else { here };
        let sign = here.signum();
        let same_sign = here != 0.0 && left * sign > 0.0 && right * sign > 0.0;
        if !same_sign || here.abs() > left.abs() || here.abs() > right.abs() {
            continue;
        }
        let (a, b) = (ts[i.saturating_sub(1)], ts[(i + 1).min(n)]);
        if here.abs() > 2.0 * slope * (b - a) {
            continue;
        }
        let (tm, vm) = golden_section_min(&|t| sign * f(t), a, b, PARAM_TOL);
        if vm < 0.0 {
            out.push(bisect(f, a, tm));
            out.push(bisect(f, tm, b));
        } else if vm <= 1e-12 {
            out.push(tm);
        }
    }
    out.retain(|t| t.is_finite());
    out.sort_by(f64::total_cmp);
    out.dedup_by(|b, a| (*b - *a).abs() < 1e-11);
    out
}

/// A root of `f` in [a, b], where f(a) and f(b) have opposite signs.
fn bisect(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let mut fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if b - a < PARAM_TOL || m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_finds_simple_and_double_roots() {
        let r = roots(&|t: f64| t.sin(), -1.0, 4.0, 1.0, 1.0);
        assert_eq!(r.len(), 2);
        assert!(r[0].abs() < 1e-13 && (r[1] - PI).abs() < 1e-13);
        // (t − 1)² has a double root at 1, between samples of one sign.
        let r = roots(&|t: f64| (t - 1.0) * (t - 1.0), 0.0, 2.3, 1.0, 3.0);
        assert_eq!(r.len(), 1, "{r:?}");
        assert!((r[0] - 1.0).abs() < 1e-5);
        // A close pair (t − 1)(t − 1 − 1e-4) is split.
        let r = roots(&|t: f64| (t - 1.0) * (t - 1.0 - 1e-4), 0.0, 2.3, 1.0, 3.0);
        assert_eq!(r.len(), 2, "{r:?}");
    }

    #[test]
    fn assemble_joins_only_reachable_gaps() {
        let out = assemble(vec![3.0, 1.0, 2.0, 5.0], &|x| !(2.5..=3.5).contains(&x));
        assert_eq!(out, vec![[1.0, 2.0], [3.0, 5.0]]);
    }
}
