//! The position Jacobian J = ∂(x, y)/∂u of the fingertip with respect to the model's variables.
//!
//! For joint j, moving θⱼ turns everything beyond it about joint j, so its column is the sum
//! over the later links of Lᵢ·(−sin φᵢ, cos φᵢ). In the coupled model θD = k·θP, so the θP
//! column gains k times the θD column: the report's (5/3)·DE terms for k = 2/3.

use nalgebra::{Matrix2x3, Vector2};

use super::chain::{Chain, JointAngles, Model, Variables};

impl Chain {
    /// The 2×3 Jacobian of the tip with respect to the variables `u`. Only the first
    /// [`dof`](Chain::dof) columns are used; the rest are zero (2×2 in the coupled model).
    ///
    /// At the straight finger every column is parallel, so J loses rank (a singular pose):
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, Variables};
    /// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    /// let j = index.jacobian(&Variables::new(-std::f64::consts::PI / 6.0, 0.0, 0.0));
    /// let det = j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)];
    /// assert!(det.abs() < 1e-9);
    /// ```
    #[doc(alias = "jacob0")]
    pub fn jacobian(&self, u: &Variables) -> Matrix2x3<f64> {
        let joints = self.joint_jacobian(&self.joint_angles(u));
        match self.model() {
            Model::Free => joints,
            Model::Coupled { ratio } => {
                let mut jac = Matrix2x3::zeros();
                jac.set_column(0, &joints.column(0));
                jac.set_column(1, &(joints.column(1) + ratio * joints.column(2)));
                jac
            }
        }
    }

    /// The 2×3 Jacobian ∂E/∂q of the tip with respect to the joint angles `q`, one column per
    /// joint whatever the model (zero past [`joint_count`](Chain::joint_count)). The coupled
    /// model's [`jacobian`](Chain::jacobian) is this times S = ∂q/∂u.
    pub fn joint_jacobian(&self, q: &JointAngles) -> Matrix2x3<f64> {
        // Perpendicular of each link, scaled by its length: Lᵢ·(−sin φᵢ, cos φᵢ).
        let mut phi = 0.0;
        let mut perp = [Vector2::zeros(); 3];
        for (i, &l) in self.lengths().iter().enumerate() {
            phi += q[i];
            perp[i] = l * Vector2::new(-phi.sin(), phi.cos());
        }
        // Column j sums the perpendiculars of links j and beyond.
        let mut jac = Matrix2x3::zeros();
        let mut sum = Vector2::zeros();
        for j in (0..self.joint_count()).rev() {
            sum += perp[j];
            jac.set_column(j, &sum);
        }
        jac
    }
}
