//! Honest failure: when a solver does not reach its target, a [`Diagnosis`] says why, in
//! types and in words.
//!
//! The reasons a student meets: the target is farther from M than any pose reaches
//! (outside r_max), closer than any pose reaches (inside r_min, the inner hole the joint
//! limits leave), beside the limit boundary so that some joints end pressed against their
//! limits, or the solver sits at a singular pose held there by a joint limit: the report's
//! weakness, where θP = 0 is both the PIP limit and the straight-finger singularity.

use std::fmt;

use nalgebra::{Matrix2x3, Point2};

use super::chain::{Chain, Variables, joint_names};
use super::error::deg;

/// Which end of its range a joint is held at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitSide {
    /// The lower bound (the most flexed for the report's limits).
    Lower,
    /// The upper bound.
    Upper,
}

impl LimitSide {
    /// "lower" or "upper".
    pub fn name(self) -> &'static str {
        match self {
            Self::Lower => "lower",
            Self::Upper => "upper",
        }
    }
}

/// A joint pressed against one of its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldJoint {
    /// The joint's name, e.g. "PIP".
    pub joint: &'static str,
    /// Which limit holds it.
    pub side: LimitSide,
    /// The limit's angle (rad); the joint sits on it (within rounding).
    pub angle: f64,
}

impl fmt::Display for HeldJoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} at its {} limit {}", self.joint, self.side.name(), deg(self.angle))
    }
}

/// Why a solve did not bring the tip onto the target.
#[derive(Debug, Clone, PartialEq)]
pub enum Diagnosis {
    /// The target is farther from M than any pose inside the limits reaches.
    OutsideReach {
        /// The target's distance from M (mm).
        distance: f64,
        /// The farthest the tip gets from M (mm); the straight finger's length when straight is allowed.
        r_max: f64,
    },
    /// The target is closer to M than any pose inside the limits reaches (the inner hole).
    InsideInnerLimit {
        /// The target's distance from M (mm).
        distance: f64,
        /// The nearest the tip gets to M (mm).
        r_min: f64,
    },
    /// The run ended with these joints pressed against their limits, the step pushing them
    /// further out, so the tip cannot come closer.
    HeldAtLimit {
        /// The joints at a limit, palm first.
        joints: Vec<HeldJoint>,
    },
    /// The run ended at a singular pose (the Jacobian has lost rank: every phalanx in line,
    /// the straight finger) that a joint limit holds it in; the step can only push that joint
    /// outward and the clamp puts it back, so the solver is stuck there.
    StuckSingular {
        /// The joint whose limit is the singularity (PIP at 0 for the report's limits).
        joint: HeldJoint,
    },
    /// The nearest reachable point lies on a fold of the workspace: a singular pose strictly
    /// inside the limits, where the reachable set ends without any joint at a limit.
    SingularFold,
    /// The iteration cap came while the run was still closing in: its last pass is the
    /// nearest to the target of the whole trace (by more than [`CLOSING_GAIN`] of the best
    /// distance before it), so the trace shows no stall, and a higher cap may well reach the
    /// target. (Which joints sit on a limit at that pass says nothing about where the run goes.)
    CappedClosingIn {
        /// The passes the run made (its trace's entries, the start pose included).
        passes: u64,
        /// The distance to the target at the pass before the last (mm).
        before: f64,
        /// The distance to the target at the last pass (mm), the nearest yet.
        last: f64,
    },
    /// The iteration cap came at the start pose, before any step: one pass shows nothing
    /// about where the run would go.
    CappedBeforeStep,
    /// The iteration cap came while the steps were still moving the pose.
    NotSettled {
        /// The length of the last step in joint space (rad).
        last_step: f64,
    },
}

impl Diagnosis {
    /// The machine-readable name used in JSON, e.g. "stuck_singular".
    pub fn name(&self) -> &'static str {
        match self {
            Self::OutsideReach { .. } => "outside_reach",
            Self::InsideInnerLimit { .. } => "inside_inner_limit",
            Self::HeldAtLimit { .. } => "held_at_limit",
            Self::StuckSingular { .. } => "stuck_singular",
            Self::SingularFold => "singular_fold",
            Self::CappedClosingIn { .. } => "capped_closing_in",
            Self::CappedBeforeStep => "capped_before_step",
            Self::NotSettled { .. } => "not_settled",
        }
    }

    /// The explanation in words (the same as `to_string()`).
    pub fn message(&self) -> String {
        self.to_string()
    }
}

impl fmt::Display for Diagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::OutsideReach { distance, r_max } => write!(
                f,
                "target {distance:.1} mm from M, beyond the finger's reach r_max = {r_max:.1} mm \
                 (no pose inside the joint limits gets that far)"
            ),
            Self::InsideInnerLimit { distance, r_min } => write!(
                f,
                "target {distance:.1} mm from M, closer than any pose reaches: the joint limits keep \
                 the tip at least r_min = {r_min:.1} mm from M"
            ),
            Self::HeldAtLimit { joints } => {
                write!(f, "held at a joint limit: ")?;
                for (i, j) in joints.iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{j}")?;
                }
                let pronoun = if joints.len() == 1 { "it" } else { "them" };
                write!(f, "; the step pushes {pronoun} further out, so the tip gets no closer")
            }
            Self::StuckSingular { joint } => write!(
                f,
                "stuck: singular pose held at a joint limit ({joint}): the phalanges are in line, \
                 the Jacobian has lost rank, the step can only push {} outward and the clamp puts it back",
                joint.joint
            ),
            Self::SingularFold => write!(
                f,
                "the nearest reachable point is on a fold of the workspace: a singular pose inside \
                 the limits, beyond which no pose reaches"
            ),
            Self::CappedClosingIn { passes, before, last } => write!(
                f,
                "stopped at the cap after {passes} passes, still closing in: the last pass brought the tip from \
                 {before:.3} mm to {last:.3} mm of the target, the nearest yet (a higher iteration cap may reach it)"
            ),
            Self::CappedBeforeStep => write!(
                f,
                "stopped at the cap after 1 pass, before any step: too few passes to tell whether the tip gets closer"
            ),
            Self::NotSettled { last_step } => write!(
                f,
                "not settled: the iteration cap came while the pose was still moving (last step {last_step:.2e} rad)"
            ),
        }
    }
}

/// How much nearer than every earlier pass a capped run's last pass must be, as a fraction of
/// the best distance before it, for the run to count as still closing in
/// ([`Diagnosis::CappedClosingIn`]): one part in a million, far above the rounding with which
/// a run held at a limit wobbles (about 1e-15), far below what a Newton step gains.
pub const CLOSING_GAIN: f64 = 1e-6;

/// A variable this close to a limit (rad) counts as held there.
pub(crate) const HELD_SLACK: f64 = 1e-9;

/// Below this ratio σ_min/σ_max of the Jacobian a pose counts as singular.
pub(crate) const SINGULAR_RATIO: f64 = 1e-7;

/// σ_min/σ_max of a 2×n Jacobian, from the eigenvalues of J·Jᵀ (2×2, closed form).
pub(crate) fn singular_ratio(jac: &Matrix2x3<f64>) -> f64 {
    let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
    for j in 0..3 {
        let (x, y) = (jac[(0, j)], jac[(1, j)]);
        a += x * x;
        b += x * y;
        c += y * y;
    }
    let mean = 0.5 * (a + c);
    let spread = (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let (large, small) = (mean + spread, (mean - spread).max(0.0));
    if large <= 0.0 { 0.0 } else { (small / large).sqrt() }
}

impl Chain {
    /// The variables of `u` that sit on a limit (within `slack` rad), named by the joint whose
    /// limit it is (in the coupled model θP's range may come from the DIP limit through k).
    pub fn held_joints(&self, u: &Variables, slack: f64) -> Vec<HeldJoint> {
        let names = joint_names(self.joint_count());
        let joint_limits = self.limits();
        let mut held = Vec::new();
        for (i, limit) in self.variable_limits().iter().enumerate() {
            let side = if u[i] <= limit.min + slack {
                LimitSide::Lower
            } else if u[i] >= limit.max - slack {
                LimitSide::Upper
            } else {
                continue;
            };
            let bound = if side == LimitSide::Lower { limit.min } else { limit.max };
            let own =
                joint_limits.get(i).is_some_and(|l| (if side == LimitSide::Lower { l.min } else { l.max }) == bound);
            // The angle reported is the limit itself (u may sit a few ulps inside it).
            let mut on_limit = *u;
            on_limit[i] = bound;
            let (joint, angle) = match (own, self.joint_angles(&on_limit).get(2)) {
                (false, Some(&dip)) => ("DIP", dip),
                _ => (names.get(i).copied().unwrap_or("?"), bound),
            };
            held.push(HeldJoint { joint, side, angle });
        }
        held
    }

    /// Whether the Jacobian at `u` has (numerically) lost rank: a singular pose.
    pub fn is_singular(&self, u: &Variables) -> bool {
        singular_ratio(&self.jacobian(u)) < SINGULAR_RATIO
    }

    /// Why the report's solver stopped short at `u` (the last pass) for `target`.
    ///
    /// Outside r_max first (no pose could do better); then the mechanism that holds the run:
    /// a singular pose held by a limit, joints held at limits; then inside r_min; else the
    /// run had not settled.
    pub(crate) fn diagnose_report(&self, u: &Variables, target: Point2<f64>, last_step: f64) -> Diagnosis {
        let radial = self.radial_diagnosis(target);
        if let Some(outside @ Diagnosis::OutsideReach { .. }) = radial {
            return outside;
        }
        // Rounding can leave a held joint a few ulps inside its limit, where the next
        // Newton step pushes it out again: count it as held.
        let held = self.held_joints(u, HELD_SLACK);
        if self.is_singular(u)
            && let Some(joint) = held.iter().rev().find(|h| h.joint != "MCP").or(held.first())
        {
            return Diagnosis::StuckSingular { joint: *joint };
        }
        if !held.is_empty() {
            return Diagnosis::HeldAtLimit { joints: held };
        }
        radial.unwrap_or(Diagnosis::NotSettled { last_step })
    }

    /// Why the report's solver stopped short at the iteration cap (not at a fixed point or a
    /// cycle) at the variables `u`, told only from what the capped trace shows, given as the
    /// distance to the target of each of its passes (mm): beyond r_max whatever the trace;
    /// [`Diagnosis::CappedBeforeStep`] when the cap left only the start pose;
    /// [`Diagnosis::CappedClosingIn`] when the last pass is the nearest yet; otherwise the tip
    /// came no nearer in its last pass, and the final pose says why
    /// ([`diagnose_report`](Self::diagnose_report)). `None` for an empty trace.
    pub(crate) fn diagnose_capped(
        &self,
        u: &Variables,
        distances: &[f64],
        target: Point2<f64>,
        last_step: f64,
    ) -> Option<Diagnosis> {
        let (&now, earlier) = distances.split_last()?;
        if let Some(outside @ Diagnosis::OutsideReach { .. }) = self.radial_diagnosis(target) {
            return Some(outside);
        }
        let Some(&before) = earlier.last() else {
            return Some(Diagnosis::CappedBeforeStep);
        };
        let best_before = earlier.iter().copied().fold(f64::INFINITY, f64::min);
        if now < best_before * (1.0 - CLOSING_GAIN) {
            return Some(Diagnosis::CappedClosingIn { passes: distances.len() as u64, before, last: now });
        }
        Some(self.diagnose_report(u, target, last_step))
    }

    /// The target against the radial reach of the chain: [`Diagnosis::OutsideReach`] beyond
    /// r_max, [`Diagnosis::InsideInnerLimit`] inside r_min, `None` in between.
    pub(crate) fn radial_diagnosis(&self, target: Point2<f64>) -> Option<Diagnosis> {
        let reach = self.radial_reach();
        let distance = target.x.hypot(target.y);
        if distance > reach.r_max {
            Some(Diagnosis::OutsideReach { distance, r_max: reach.r_max })
        } else if distance < reach.r_min {
            Some(Diagnosis::InsideInnerLimit { distance, r_min: reach.r_min })
        } else {
            None
        }
    }
}
