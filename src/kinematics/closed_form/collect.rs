//! The closed form's solution collector: poses inside the limits, and the one that breaks them least.

use nalgebra::Point2;

use super::{ClosedForm, ExactPose, Unreachable, joint_jump, length};
use crate::angle::{Representatives, nearest_representative, representatives_in};
use crate::chain::{Chain, JointAngles, MAX_JOINTS, Model, Variables, joint_names};

/// Two solutions closer than this in every joint (rad) are the same solution.
const SAME_SOLUTION: f64 = 1e-9;
/// An angle this close (rad) outside a limit is rounding, and is put onto the limit.
pub(super) const LIMIT_ROUNDING: f64 = 1e-12;

/// Collects poses inside the limits and remembers the pose that breaks them least.
pub(super) struct Collector<'a> {
    chain: &'a Chain,
    target: Point2<f64>,
    solutions: Vec<ExactPose>,
    candidates: usize,
    least_broken: Option<(f64, usize, f64)>,
}

impl<'a> Collector<'a> {
    pub(super) fn new(chain: &'a Chain, target: Point2<f64>) -> Self {
        // Room for both elbow branches, allocated once.
        Self { chain, target, solutions: Vec::with_capacity(2), candidates: 0, least_broken: None }
    }

    /// The poses of `offer_all(collector, only_fitting)`: first only the branches whose angles
    /// can fit their limits; when they give no pose, every branch in order, so that the reason
    /// names the least broken.
    pub(super) fn fitting_first(chain: &'a Chain, target: Point2<f64>, offer_all: impl Fn(&mut Self, bool)) -> Self {
        let mut collector = Self::new(chain, target);
        offer_all(&mut collector, true);
        if collector.solutions.is_empty() {
            collector = Self::new(chain, target);
            offer_all(&mut collector, false);
        }
        collector
    }

    /// Offers a geometric solution (ignoring limits) given by its raw joint angles.
    ///
    /// `turns[j]` says whether joint j may be moved by whole turns (±2π) to fit its limit:
    /// true for independent joints, false for θP and θD of the coupled model, where θD = k·θP
    /// ties the two and a turn of θP is not a turn of θD.
    pub(super) fn offer(&mut self, raw: [f64; 3], turns: [bool; 3]) {
        let chain = self.chain;
        self.offer_with_tip(raw, turns, |q| chain.tip(q));
    }

    /// [`offer`](Self::offer) with the fingertip of the fitted joint angles computed by
    /// `tip` (forward kinematics; the coupled model reuses the sub-chain it already has).
    pub(super) fn offer_with_tip(
        &mut self,
        raw: [f64; 3],
        turns: [bool; 3],
        tip: impl Fn(&JointAngles) -> Point2<f64>,
    ) {
        self.candidates += 1;
        let n = self.chain.joint_count();
        let limits = self.chain.limits();
        let mut choices = [Representatives::NONE; MAX_JOINTS];
        let mut worst: Option<(f64, usize, f64)> = None;
        for (j, limit) in limits.iter().enumerate() {
            let fitted = if turns[j] {
                representatives_in(raw[j], limit, LIMIT_ROUNDING)
            } else if limit.contains(raw[j], LIMIT_ROUNDING) {
                Ok(Representatives::one(limit.clamp(raw[j])))
            } else {
                Err((limit.min - raw[j]).max(raw[j] - limit.max))
            };
            match fitted {
                Ok(list) => choices[j] = list,
                Err(excess) => {
                    if worst.is_none_or(|w| excess > w.0) {
                        let angle = if turns[j] { nearest_representative(raw[j], limit).0 } else { raw[j] };
                        worst = Some((excess, j, angle));
                    }
                }
            }
        }
        if let Some(w) = worst {
            if self.least_broken.is_none_or(|b| w.0 < b.0) {
                self.least_broken = Some(w);
            }
            return;
        }
        // Every combination of in-limit representatives (one, unless a limit spans over 2π).
        if choices[..n].iter().all(|c| c.len() == 1) {
            let mut q = JointAngles::zeros();
            for (j, c) in choices[..n].iter().enumerate() {
                q[j] = c.as_slice()[0];
            }
            self.push(q, tip(&q));
            return;
        }
        let mut index = [0usize; MAX_JOINTS];
        loop {
            let mut q = JointAngles::zeros();
            for j in 0..n {
                q[j] = choices[j].as_slice().get(index[j]).copied().unwrap_or(0.0);
            }
            self.push(q, tip(&q));
            let mut j = 0;
            loop {
                if j == n {
                    return;
                }
                index[j] += 1;
                if index[j] < choices[j].len() {
                    break;
                }
                index[j] = 0;
                j += 1;
            }
        }
    }

    /// Records a pose inside the limits with its fingertip `tip` by forward kinematics.
    fn push(&mut self, q: JointAngles, tip: Point2<f64>) {
        let variables = match self.chain.model() {
            Model::Free => q,
            Model::Coupled { .. } => Variables::new(q.x, q.y, 0.0),
        };
        // The distal direction φ = θM + θP + θD, summed as `Chain::pose` sums it.
        let tip_angle = self.chain.lengths().iter().zip(q.iter()).fold(0.0, |phi, (_, &a)| phi + a);
        self.solutions.push(ExactPose {
            variables,
            q,
            tip,
            tip_angle,
            residual: length(tip.x - self.target.x, tip.y - self.target.y),
        });
    }

    /// The solutions found, or (computed only then) `otherwise` as the reason there are none.
    pub(super) fn finish(mut self, otherwise: impl FnOnce() -> Unreachable) -> ClosedForm {
        self.solutions
            .sort_by(|a, b| a.q.y.total_cmp(&b.q.y).then(a.q.x.total_cmp(&b.q.x)).then(a.q.z.total_cmp(&b.q.z)));
        self.solutions.dedup_by(|a, b| joint_jump(&a.q, &b.q) < SAME_SOLUTION);
        if !self.solutions.is_empty() {
            return ClosedForm { solutions: self.solutions, reason: None };
        }
        let reason = match self.least_broken {
            Some((excess, j, angle)) => Unreachable::JointLimit {
                joint: joint_names(self.chain.joint_count())[j],
                angle,
                limit: self.chain.limits()[j],
                excess,
                candidates: self.candidates,
            },
            None => otherwise(),
        };
        ClosedForm { solutions: Vec::new(), reason: Some(reason) }
    }
}
