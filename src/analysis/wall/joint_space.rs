//! The joint space the wall contacts live in: the box of joint limits, and the straight
//! segments of joint space clipped to it.

use std::f64::consts::PI;
use std::ops::{Index, IndexMut};

use super::LIMIT_SLACK;
use super::roots::roots;
use crate::kinematics::{Chain, JointAngles, JointLimit, Model};

/// Which joint structure the chain has.
#[derive(Clone, Copy)]
pub(super) enum Shape {
    /// Three independent joints (free model).
    Free3,
    /// θD = k·θP (two variables).
    Coupled(f64),
    /// Two joints (MCP, IP).
    Thumb,
}

pub(super) fn shape(chain: &Chain) -> Shape {
    match chain.model() {
        Model::Coupled { ratio } => Shape::Coupled(ratio),
        Model::Free if chain.joint_count() == 3 => Shape::Free3,
        Model::Free => Shape::Thumb,
    }
}

/// The box of joint limits in effect, one [`JointLimit`] per joint angle (θM, θP, θD); the
/// thumb's missing third joint is pinned at 0.
#[derive(Debug, Clone, Copy)]
pub(super) struct LimitBox([JointLimit; 3]);

impl LimitBox {
    pub(super) fn of(chain: &Chain) -> LimitBox {
        let mut joints = [JointLimit { min: 0.0, max: 0.0 }; 3];
        for (joint, limit) in joints.iter_mut().zip(chain.limits()) {
            *joint = *limit;
        }
        LimitBox(joints)
    }

    /// Whether every joint angle of `q` lies inside its limit, allowing `slack` radians.
    pub(super) fn contains(&self, q: &JointAngles, slack: f64) -> bool {
        self.0.iter().zip(q.iter()).all(|(limit, &angle)| limit.contains(angle, slack))
    }
}

impl Index<usize> for LimitBox {
    type Output = JointLimit;

    fn index(&self, joint: usize) -> &JointLimit {
        &self.0[joint]
    }
}

impl IndexMut<usize> for LimitBox {
    fn index_mut(&mut self, joint: usize) -> &mut JointLimit {
        &mut self.0[joint]
    }
}

/// The values φ₀ + k·period that φ = θM + θP + θD can take inside the box (at most 64).
pub(super) fn phase_values(bx: &LimitBox, phi0: f64, period: f64) -> Vec<f64> {
    let lo: f64 = (0..3).map(|j| bx[j].min).sum();
    let hi: f64 = (0..3).map(|j| bx[j].max).sum();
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

pub(super) fn multiples_of_pi(lo: f64, hi: f64) -> Vec<f64> {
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
pub(super) struct Segment {
    q0: JointAngles,
    dir: JointAngles,
    t0: f64,
    t1: f64,
}

impl Segment {
    /// The part of the line q0 + t·dir inside the box, if any.
    pub(super) fn clip(q0: JointAngles, dir: JointAngles, bx: &LimitBox) -> Option<Segment> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..3 {
            if dir[j].abs() < 1e-15 {
                if q0[j] < bx[j].min - LIMIT_SLACK || q0[j] > bx[j].max + LIMIT_SLACK {
                    return None;
                }
            } else {
                let a = (bx[j].min - q0[j]) / dir[j];
                let b = (bx[j].max - q0[j]) / dir[j];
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

    pub(super) fn at(&self, t: f64) -> JointAngles {
        self.q0 + t * self.dir
    }

    /// The pose at the segment's first end.
    pub(super) fn start(&self) -> JointAngles {
        self.at(self.t0)
    }

    /// The fastest turning rate of any phalanx per unit of t: bounds how fast the tip moves.
    fn rate(&self) -> f64 {
        rate_of(&self.dir)
    }

    /// The poses of this segment with the tip on the wall y = h.
    pub(super) fn wall_points(&self, chain: &Chain, h: f64) -> Vec<JointAngles> {
        roots(&|t| chain.tip(&self.at(t)).y - h, self.t0, self.t1, self.rate(), self.rate() * chain.total_length())
            .into_iter()
            .map(|t| self.at(t))
            .collect()
    }
}

pub(super) fn rate_of(dir: &JointAngles) -> f64 {
    let mut sum = 0.0;
    let mut worst: f64 = 1.0;
    for j in 0..3 {
        sum += dir[j];
        worst = worst.max(sum.abs());
    }
    worst
}
