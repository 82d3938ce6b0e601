//! Closed-form inverse kinematics: every pose that puts the tip exactly on a target.
//!
//! This is the exact reference the iterative solvers are checked against. Three cases, one
//! file each:
//!
//! - **Coupled 2-DOF finger** (θD = k·θP, [`coupled`]). Rotating the whole finger by θM does
//!   not change the tip's distance from M, so the tip is R(θM)·w(θP) with the *sub-chain*
//!   w(θP) (see [`crate::sub_chain`]). A target p is reached exactly when |w(θP)| = |p| (a 1-D
//!   equation in θP over its limit interval, whose rigorous monotone split misses no root), and
//!   then θM = atan2(p) − atan2(w(θP)) (wrapped into the MCP limit).
//! - **Free 3-DOF finger with a chosen tip angle** φ = θM + θP + θD ([`two_link`]): the DIP
//!   joint must sit at D = p − L3·e(φ), and M–P–D is a two-link arm (law of cosines).
//! - **Two-joint thumb** (MCP, IP; [`two_link`]): the two-link law of cosines directly.
//!
//! Every solution inside the joint limits is returned (sorted by θP, then θM, without
//! duplicates; [`collect`]). When there is none, [`Unreachable`] says why.
//!
//! ## What is prepared once per chain, and what a solve costs
//!
//! The split of the coupled model's θP interval does not depend on the target, so
//! [`ChainSpec::build`](crate::ChainSpec::build) prepares a
//! [`ReachProfile`](crate::reach_profile::ReachProfile) once (a few microseconds) and keeps it
//! in the chain. A solve then only looks for the pieces whose ends straddle |p|², finds the two
//! nodes between which the sign changes, takes the root of the quintic Hermite interpolant
//! through them as a first guess (within about 10⁻⁹ rad) and polishes it by Newton's method kept
//! inside the bracket, to 10⁻¹⁶ rad (one evaluation of g, two sine-cosine pairs, for most
//! targets). Then θM is one atan2. The whole solve takes about 0.2 µs. A chain whose g turns
//! too often to fit the profile (θP limits of many turns) is solved the original way, splitting
//! at every solve, with the roots polished by bisection to 10⁻¹⁵ rad.

mod collect;
mod coupled;
mod two_link;

use std::fmt;

use nalgebra::Point2;

use crate::chain::{Chain, JointAngles, Model, Variables};
use crate::error::{TargetError, deg, validate_target};
use crate::joint_limit::JointLimit;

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

/// Why the closed form returns no pose inside the joint limits: the target is out of reach (or
/// held by a limit), or, for the free 3-joint finger without a tip angle, no single pose is
/// determined.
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
    /// The free 3-joint finger reaches a point along a whole curve of poses (every reachable
    /// distal phalanx direction gives one), so the closed form needs the tip angle
    /// φ = θM + θP + θD to pick one.
    NeedsTipAngle,
}

impl Unreachable {
    /// The machine-readable name used in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            Self::BeyondReach { .. } => "beyond_reach",
            Self::InsideInnerRadius { .. } => "inside_inner_radius",
            Self::JointLimit { .. } => "joint_limit",
            Self::WristOutOfReach { .. } => "wrist_out_of_reach",
            Self::NeedsTipAngle => "needs_tip_angle",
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
            Self::NeedsTipAngle => write!(
                f,
                "tip angle: the free 3-joint finger reaches a point with a whole range of distal phalanx \
                 angles, so the closed form needs one (give φ = θM+θP+θD, e.g. -90deg for a vertical distal phalanx)"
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
    /// Whether the closed form needs a tip angle to pick a pose (the free 3-joint finger).
    pub fn needs_tip_angle(&self) -> bool {
        self.reason == Some(Unreachable::NeedsTipAngle)
    }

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
pub(crate) fn length(x: f64, y: f64) -> f64 {
    let r = (x * x + y * y).sqrt();
    if r > 1e-140 && r < 1e150 { r } else { x.hypot(y) }
}

impl Chain {
    /// All exact solutions for `target` in closed form, or why there is none.
    ///
    /// `tip_angle` is the distal phalanx direction φ = θM + θP + θD; the free 3-joint finger
    /// needs it (without it the outcome is no pose, [`Unreachable::NeedsTipAngle`]: there is a
    /// whole curve of solutions), and it is not allowed for the coupled model and the thumb
    /// (whose tip angle follows from the target).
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
    pub fn solve_closed(&self, target: Point2<f64>, tip_angle: Option<f64>) -> Result<ClosedForm, TargetError> {
        validate_target(target)?;
        match (self.model(), self.joint_count(), tip_angle) {
            (Model::Coupled { ratio }, _, None) => Ok(match self.reach_profile() {
                Some(profile) => self.closed_coupled(target, ratio, profile),
                None => self.closed_coupled_by_cells(target, ratio),
            }),
            (Model::Free, 2, None) => Ok(self.closed_two_link(target)),
            (Model::Free, 3, Some(phi)) if phi.is_finite() => Ok(self.closed_with_tip_angle(target, phi)),
            (Model::Free, 3, Some(phi)) => Err(TargetError::TipAngleNotFinite { value: phi }),
            (Model::Free, _, None) => {
                Ok(ClosedForm { solutions: Vec::new(), reason: Some(Unreachable::NeedsTipAngle) })
            }
            (model, joints, Some(_)) => Err(TargetError::TipAngleNotApplicable { model: model.name(), joints }),
        }
    }
}
