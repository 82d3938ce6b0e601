//! Yoshikawa's manipulability of a pose: the singular values of the Jacobian J, the directions
//! they stretch, and w = σ₁σ₂, which say how easily the tip moves each way.
//!
//! The singular value decomposition J = U Σ Vᵀ turns the unit ball of joint changes ‖Δu‖ ≤ 1
//! into the ellipse of tip displacements J·Δu: its semi-axes are σᵢ·uᵢ, the columns uᵢ of U
//! scaled by the singular values. At a singular pose σ₂ = 0 and the ellipse flattens to a segment.

use super::chain::{Chain, Variables};

/// The manipulability of one pose (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Manipulability {
    /// The singular values σ₁ ≥ σ₂ ≥ 0 of J (mm per rad).
    pub singular_values: [f64; 2],
    /// The left singular vectors u₁, u₂ (unit, in the plane), matching `singular_values`: the
    /// directions of the manipulability ellipse's axes.
    pub directions: [[f64; 2]; 2],
}

impl Manipulability {
    /// Yoshikawa's w = √det(J Jᵀ) = σ₁σ₂ (mm² per rad²): zero at a singular pose.
    pub fn w(&self) -> f64 {
        self.singular_values[0] * self.singular_values[1]
    }

    /// The semi-axes σᵢ·`scale`·uᵢ of the ellipse of tip displacements J·Δu for ‖Δu‖ ≤ `scale`
    /// rad (mm), the longer first.
    pub fn semi_axes(&self, scale: f64) -> [[f64; 2]; 2] {
        let axis = |i: usize| {
            let [dx, dy] = self.directions[i];
            let r = self.singular_values[i] * scale;
            [dx * r, dy * r]
        };
        [axis(0), axis(1)]
    }
}

impl Chain {
    /// The manipulability at the model's variables `u`, from the SVD of [`Chain::jacobian`].
    ///
    /// The unused third column of J is zero, so the singular values are those of its 2×dof
    /// part. A Jacobian that is not finite (an overflowed pose) counts as the zero matrix:
    /// nalgebra's SVD does not accept NaN.
    pub fn manipulability(&self, u: &Variables) -> Manipulability {
        let j = self.jacobian(u);
        let finite = j.iter().all(|v| v.is_finite());
        let svd = if finite { j.svd(true, false) } else { nalgebra::Matrix2x3::zeros().svd(true, false) };
        let (mut s, mut dirs) = ([svd.singular_values[0], svd.singular_values[1]], [[1.0, 0.0], [0.0, 1.0]]);
        if let Some(uu) = svd.u {
            dirs = [[uu[(0, 0)], uu[(1, 0)]], [uu[(0, 1)], uu[(1, 1)]]];
        }
        if s[0] < s[1] {
            s.swap(0, 1);
            dirs.swap(0, 1);
        }
        Manipulability { singular_values: s, directions: dirs }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Finger, Model};

    #[test]
    fn w_is_the_square_root_of_det_j_jt_and_the_directions_are_unit_and_orthogonal() {
        let index = Chain::finger(Finger::Index, Model::Free).expect("catalogue");
        let u = Variables::new(-0.4, -0.9, -0.5);
        let m = index.manipulability(&u);
        let j = index.jacobian(&u);
        let jjt = j * j.transpose();
        assert!((m.w() - jjt.determinant().sqrt()).abs() < 1e-9 * jjt.determinant().sqrt());
        assert!(m.singular_values[0] >= m.singular_values[1] && m.singular_values[1] > 0.0);
        let [a, b] = m.directions;
        assert!((a[0].hypot(a[1]) - 1.0).abs() < 1e-12 && (b[0].hypot(b[1]) - 1.0).abs() < 1e-12);
        assert!((a[0] * b[0] + a[1] * b[1]).abs() < 1e-12);
        let axes = m.semi_axes(0.5);
        assert!((axes[0][0].hypot(axes[0][1]) - 0.5 * m.singular_values[0]).abs() < 1e-12);
    }

    #[test]
    fn a_jacobian_that_is_not_finite_has_no_manipulability() {
        let index = Chain::finger(Finger::Index, Model::Free).expect("catalogue");
        let m = index.manipulability(&Variables::new(f64::NAN, 0.0, 0.0));
        assert_eq!(m.singular_values, [0.0, 0.0]);
        assert_eq!(m.w(), 0.0);
    }
}
