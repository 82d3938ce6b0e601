//! The closed form of two-link arms: the thumb, and the free finger with a chosen tip angle.
//!
//! - **Free 3-DOF finger with a chosen tip angle** φ = θM + θP + θD (the direction of the
//!   distal phalanx). The DIP joint (the "wrist" of the two-link sub-problem) must sit at
//!   D = p − L3·e(φ); M–P–D is a two-link arm solved by the law of cosines (two branches,
//!   PIP flexed one way or the other); then θD = φ − θM − θP.
//! - **Two-joint thumb** (MCP, IP): the two-link law of cosines directly.
//!
//! Both are the law of cosines, one atan2 per branch whose middle joint fits its limit, and
//! forward kinematics from the directions the construction already has.

use std::f64::consts::{PI, TAU};

use nalgebra::{Point2, Vector2};

use super::collect::{Collector, LIMIT_ROUNDING};
use super::{ClosedForm, Unreachable, length};
use crate::angle::{first_at_or_above, principal_value, representatives_in};
use crate::chain::{Chain, JointAngles};
use crate::sub_chain::e;

impl Chain {
    /// The two-link law of cosines for a link of length `l1` then one of length `l2` whose
    /// end must be at `at`: the elbow (joint-2) bend, or None when |at| is out of reach.
    fn elbow(l1: f64, l2: f64, at: Vector2<f64>) -> Option<Elbow> {
        let d = at.x.hypot(at.y);
        // A distance within rounding of the full stretch or the full fold is on it.
        let rounding = 1e-12 * (l1 + l2);
        if d > l1 + l2 + rounding || d < (l1 - l2).abs() - rounding {
            return None;
        }
        // In units of the longer link, so that no square overflows.
        let unit = l1.max(l2);
        let (a, b, r) = (l1 / unit, l2 / unit, d / unit);
        let c = ((r * r - a * a - b * b) / (2.0 * a * b)).clamp(-1.0, 1.0);
        // Within rounding of the full stretch or fold the two branches are one: acos would
        // turn a rounding error of 10⁻¹⁶ in c into a spurious pair of angles ±10⁻⁸ apart.
        let c = if 1.0 - c.abs() <= 8.0 * f64::EPSILON { c.signum() } else { c };
        // At the full stretch (bend 0) or fold (bend π = −π) there is one branch, not two.
        let branches = if c.abs() == 1.0 { 1 } else { 2 };
        Some(Elbow { a, b, at: at / unit, cos: c, sin: ((1.0 - c) * (1.0 + c)).sqrt(), bend: c.acos(), branches })
    }

    /// (b) The free 3-joint finger with the distal phalanx at angle φ.
    pub(super) fn closed_with_tip_angle(&self, target: Point2<f64>, phi: f64) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2, l3) = (l[0], l[1], l[2]);
        // Only φ modulo 2π matters; reducing it first keeps θD = φ − θM − θP exact in floating
        // point however many turns φ was given with (within one turn it is exact as given).
        let phi = if phi.abs() <= TAU { phi } else { principal_value(phi) };
        let distal = e(phi);
        let wrist = target.coords - l3 * distal;
        let elbow = Self::elbow(l1, l2, wrist);
        let otherwise = || {
            let distance = target.x.hypot(target.y);
            if distance > self.total_length() {
                Unreachable::BeyondReach { distance, r_max: self.total_length(), set_by: None }
            } else {
                Unreachable::WristOutOfReach {
                    wrist: Point2::from(wrist),
                    distance: wrist.x.hypot(wrist.y),
                    inner: (l1 - l2).abs(),
                    outer: l1 + l2,
                }
            }
        };
        let offer_all = |collector: &mut Collector, only_fitting: bool| {
            if let Some(elbow) = &elbow {
                for tp in elbow.angles() {
                    // A branch whose PIP angle cannot fit its limit only matters for the reason.
                    if only_fitting && representatives_in(tp, &self.limits()[1], LIMIT_ROUNDING).is_err() {
                        continue;
                    }
                    let (tm, directions) = elbow.shoulder(tp);
                    let raw = [tm, tp, phi - tm - tp];
                    // Forward kinematics of the fitted pose, L1·e(θM) + L2·e(θM + θP) +
                    // L3·e(φ), with the directions the construction already has when the
                    // fitted angles are the raw ones.
                    let tip = |q: &JointAngles| match directions {
                        Some([d1, d2]) if q.as_slice() == raw => Point2::from(l1 * d1 + l2 * d2 + l3 * distal),
                        _ => self.tip(q),
                    };
                    collector.offer_with_tip(raw, [true; 3], tip);
                }
            }
        };
        let collector = Collector::fitting_first(self, target, offer_all);
        collector.finish(otherwise)
    }

    /// (c) The two-joint thumb: the law of cosines.
    pub(super) fn closed_two_link(&self, target: Point2<f64>) -> ClosedForm {
        let l = self.lengths();
        let (l1, l2) = (l[0], l[1]);
        let elbow = Self::elbow(l1, l2, target.coords);
        let ip = self.limits()[1];
        let offer_all = |collector: &mut Collector, only_fitting: bool| {
            if let Some(elbow) = &elbow {
                for ti in elbow.angles() {
                    // A branch whose IP angle cannot fit its limit only matters for the reason.
                    if only_fitting && representatives_in(ti, &ip, LIMIT_ROUNDING).is_err() {
                        continue;
                    }
                    let (tm, directions) = elbow.shoulder(ti);
                    let raw = [tm, ti, 0.0];
                    // Forward kinematics of the fitted pose, L1·e(θM) + L2·e(θM + θI), with
                    // the directions the construction already has when the fitted angles are
                    // the raw ones.
                    let tip = |q: &JointAngles| match directions {
                        Some([d1, d2]) if q.as_slice() == raw => Point2::from(l1 * d1 + l2 * d2),
                        _ => self.tip(q),
                    };
                    collector.offer_with_tip(raw, [true; 3], tip);
                }
            }
        };
        let collector = Collector::fitting_first(self, target, offer_all);
        // The reach with the IP limit: r(θI)² = L1² + L2² + 2·L1·L2·cos θI over the limit;
        // the reason when there is no pose, and whether the distance is outside [r_min, r_max].
        let radial = || {
            let contains = |a: f64| first_at_or_above(a, ip.min) <= ip.max;
            let cos_max = if contains(0.0) { 1.0 } else { ip.min.cos().max(ip.max.cos()) };
            let cos_min = if contains(PI) { -1.0 } else { ip.min.cos().min(ip.max.cos()) };
            let unit = l1.max(l2);
            let (a, b) = (l1 / unit, l2 / unit);
            let reach = |c: f64| unit * (a * a + b * b + 2.0 * a * b * c).max(0.0).sqrt();
            let distance = target.x.hypot(target.y);
            let (r_min, r_max) = (reach(cos_min), reach(cos_max));
            let held = |interior: bool| (!interior).then_some("IP");
            let otherwise = if distance > r_max {
                Unreachable::BeyondReach { distance, r_max, set_by: held(contains(0.0)) }
            } else {
                Unreachable::InsideInnerRadius { distance, r_min, set_by: held(contains(PI)) }
            };
            (otherwise, !(r_min..=r_max).contains(&distance))
        };
        let mut form = collector.finish(|| radial().0);
        // A branch whose IP angle breaks its limit means the distance is outside the reach of
        // the IP limit: say so in terms of radii, which is what a student can see.
        if let Some(Unreachable::JointLimit { joint: "IP", .. }) = form.reason {
            let (otherwise, outside) = radial();
            if outside {
                form.reason = Some(otherwise);
            }
        }
        form
    }
}

/// The law of cosines solved for a two-link arm, in units of the longer link: the elbow's
/// cosine and sine (sin ≥ 0: the branch with a positive bend) and the bend itself.
struct Elbow {
    a: f64,
    b: f64,
    at: Vector2<f64>,
    cos: f64,
    sin: f64,
    bend: f64,
    branches: usize,
}

impl Elbow {
    /// The elbow angles, the positive bend first (one at the full stretch or fold).
    fn angles(&self) -> impl Iterator<Item = f64> + '_ {
        [self.bend, -self.bend].into_iter().take(self.branches)
    }

    /// The shoulder (joint-1) angle for the elbow angle `t2` (one of [`angles`](Self::angles)):
    /// the angle from the arm's reach vector v = (a + b·cos t2, b·sin t2), pointed along the
    /// first link, to the target, atan2(v × at, v · at).
    ///
    /// With it the directions of both links, e(t1) = (v · at, v × at)/ρ (ρ = |v|·|at|) and
    /// e(t1 + t2) by the angle-sum formulas, or None when ρ is 0 (the arm folded onto its base).
    fn shoulder(&self, t2: f64) -> (f64, Option<[Vector2<f64>; 2]>) {
        let sin = if t2 < 0.0 { -self.sin } else { self.sin };
        let v = Vector2::new(self.a + self.b * self.cos, self.b * sin);
        let (cross, dot) = (v.x * self.at.y - v.y * self.at.x, v.x * self.at.x + v.y * self.at.y);
        let rho = length(cross, dot);
        let directions = (rho > 0.0 && rho.is_finite()).then(|| {
            let (c1, s1) = (dot / rho, cross / rho);
            [Vector2::new(c1, s1), Vector2::new(c1 * self.cos - s1 * sin, s1 * self.cos + c1 * sin)]
        });
        (cross.atan2(dot), directions)
    }
}
