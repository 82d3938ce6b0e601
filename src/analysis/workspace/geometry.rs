//! Plane geometry the workspace is built from: unit vectors, angles modulo a full turn, and the
//! fingertip's velocity along a direction of joint space.

use std::f64::consts::TAU;

use nalgebra::Vector2;

use crate::kinematics::{Chain, JointAngles};

/// The unit vector at angle `a`: e(a) = (cos a, sin a).
pub(crate) fn e(a: f64) -> Vector2<f64> {
    let (s, c) = a.sin_cos();
    Vector2::new(c, s)
}

/// The representative of `angle` modulo a full turn inside [lo, hi], allowing `slack` radians.
pub(crate) fn angle_into(angle: f64, lo: f64, hi: f64, slack: f64) -> Option<f64> {
    let d = (angle - lo + slack).rem_euclid(TAU) - slack;
    if d <= hi - lo + slack { Some((lo + d).clamp(lo, hi)) } else { None }
}

/// A joint limit as used by the geometry: a range wider than a full turn is cut to one turn,
/// which reaches exactly the same directions.
pub(crate) fn turn(min: f64, max: f64) -> (f64, f64) {
    (min, max.min(min + TAU))
}

/// The fingertip's velocity J(q)·dq when the joints move along `dq` (joint space, every joint
/// independent): link i turns at dφᵢ = dq₁ + … + dqᵢ and moves the tip by Lᵢ·dφᵢ·(−sin φᵢ, cos φᵢ),
/// φᵢ = q₁ + … + qᵢ. The position itself is [`Chain::tip`].
pub(crate) fn tip_velocity(chain: &Chain, q: &JointAngles, dq: &JointAngles) -> Vector2<f64> {
    let (mut phi, mut dphi) = (0.0, 0.0);
    let mut v = Vector2::zeros();
    for (i, &l) in chain.lengths().iter().enumerate() {
        phi += q[i];
        dphi += dq[i];
        let (s, c) = phi.sin_cos();
        v += l * dphi * Vector2::new(-s, c);
    }
    v
}
