//! Plane geometry the workspace is built from: unit vectors and the fingertip's velocity along
//! a direction of joint space.

use nalgebra::Vector2;

use crate::kinematics::{Chain, JointAngles};

/// The unit vector at angle `a`: e(a) = (cos a, sin a).
pub(crate) fn e(a: f64) -> Vector2<f64> {
    let (s, c) = a.sin_cos();
    Vector2::new(c, s)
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
