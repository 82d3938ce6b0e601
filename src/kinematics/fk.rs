//! Forward kinematics: where the joints and the fingertip are for given joint angles.
//!
//! Computed two ways, as in the report: the geometric sums of its eq. (1) (each phalanx
//! points at the sum of the angles before it), and the product of homogeneous transforms
//! T = T_M · T_P · T_D, each a rotation by the joint angle followed by a translation along
//! the rotated link. A property test checks that the two agree.

use nalgebra::{Matrix3, Point2, Vector2};

use super::chain::{Chain, JointAngles};

/// The finger's joint positions and the fingertip orientation for one set of joint angles.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// M (at the origin), P, D and the tip E, in mm; the thumb has M, IP joint, tip.
    pub points: Vec<Point2<f64>>,
    /// Direction of the distal phalanx, φ = θM + θP + θD (rad, from the x-axis).
    pub tip_angle: f64,
}

impl Pose {
    /// The fingertip E.
    pub fn tip(&self) -> Point2<f64> {
        self.points.last().copied().unwrap_or_else(Point2::origin)
    }
}

impl Chain {
    /// The fingertip position, by eq. (1): x = Σ Lᵢ cos φᵢ, y = Σ Lᵢ sin φᵢ, φᵢ = θ₁ + … + θᵢ.
    ///
    /// The report's run (1) ends, coupled index finger, at q = (−0.1439013, −2.03578803):
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, Variables};
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let q = index.joint_angles(&Variables::new(-0.1439013, -2.03578803, 0.0));
    /// let tip = index.tip(&q);
    /// assert!((tip.x - 11.9951411).abs() < 1e-6 && (tip.y + 17.99765616).abs() < 1e-6);
    /// ```
    pub fn tip(&self, q: &JointAngles) -> Point2<f64> {
        let mut phi = 0.0;
        let mut tip = Point2::origin();
        for (i, &l) in self.lengths().iter().enumerate() {
            phi += q[i];
            let (s, c) = phi.sin_cos();
            tip.x += l * c;
            tip.y += l * s;
        }
        tip
    }

    /// All joint positions and the tip angle, by the geometric sums of eq. (1).
    ///
    /// The straight finger lies along the x-axis and reaches the sum of its lengths:
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, JointAngles};
    /// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    /// let pose = index.pose(&JointAngles::zeros());
    /// assert_eq!(pose.tip().x, 78.0);
    /// ```
    pub fn pose(&self, q: &JointAngles) -> Pose {
        let mut phi = 0.0;
        let mut at = Point2::origin();
        let mut points = Vec::with_capacity(self.joint_count() + 1);
        points.push(at);
        for (i, &l) in self.lengths().iter().enumerate() {
            phi += q[i];
            at += l * Vector2::new(phi.cos(), phi.sin());
            points.push(at);
        }
        Pose { points, tip_angle: phi }
    }

    /// The homogeneous transform of each link, Tᵢ = Rot(θᵢ) · Trans(Lᵢ, 0).
    pub fn link_transform(&self, joint: usize, q: &JointAngles) -> Matrix3<f64> {
        Matrix3::new_rotation(q[joint]) * Matrix3::new_translation(&Vector2::new(self.lengths()[joint], 0.0))
    }

    /// The whole chain's transform T = T₁ · T₂ · T₃ (the report's T₀³): its last column is
    /// the tip (a₁₃, a₂₃), its upper-left 2×2 block the tip's rotation by φ.
    pub fn chain_transform(&self, q: &JointAngles) -> Matrix3<f64> {
        (0..self.joint_count()).fold(Matrix3::identity(), |t, j| t * self.link_transform(j, q))
    }

    /// All joint positions and the tip angle, by the product of homogeneous transforms.
    pub fn pose_by_transforms(&self, q: &JointAngles) -> Pose {
        let mut t = Matrix3::identity();
        let mut points = vec![Point2::origin()];
        for j in 0..self.joint_count() {
            t *= self.link_transform(j, q);
            points.push(Point2::new(t[(0, 2)], t[(1, 2)]));
        }
        Pose { points, tip_angle: t[(1, 0)].atan2(t[(0, 0)]) }
    }
}
