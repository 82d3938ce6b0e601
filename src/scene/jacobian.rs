//! The Jacobian panel and the manipulability ellipse at the tip, both from
//! [`Chain::manipulability`](crate::kinematics::Chain::manipulability).

use nalgebra::Vector2;

use crate::kinematics::{Chain, Variables};

/// The Jacobian at a pose and what it says about how the tip can move.
#[derive(Debug, Clone, PartialEq)]
pub struct JacobianPanel {
    /// J = ∂tip/∂u, 2 rows × `dof` columns (mm per rad, shown as mm).
    pub rows: [Vec<f64>; 2],
    /// det J (mm²) for the models with two variables (coupled fingers, the thumb).
    pub det: Option<f64>,
    /// Yoshikawa's manipulability w = √det(J Jᵀ) = σ₁σ₂ (mm²).
    pub manipulability: f64,
    /// The singular values σ₁ ≥ σ₂ ≥ 0 (mm).
    pub singular_values: [f64; 2],
    /// The left singular vectors (unit, in the plane), matching `singular_values`.
    pub directions: [[f64; 2]; 2],
    /// Whether σ₂/σ₁ is below [`NEAR_SINGULAR_RATIO`] (or J vanishes).
    pub near_singular: bool,
}

/// Below this ratio σ_min/σ_max the pose counts as near a singular pose.
pub const NEAR_SINGULAR_RATIO: f64 = 0.05;

impl JacobianPanel {
    /// The panel of the model's variables `u` on `chain`.
    pub fn at(chain: &Chain, u: &Variables) -> JacobianPanel {
        let dof = chain.dof();
        let j = chain.jacobian(u);
        let rows = [(0..dof).map(|c| j[(0, c)]).collect(), (0..dof).map(|c| j[(1, c)]).collect()];
        let det = (dof == 2).then(|| j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)]);
        let m = chain.manipulability(u);
        let s = m.singular_values;
        let near_singular = s[1] < NEAR_SINGULAR_RATIO * s[0] || s[0] == 0.0 || s[1].is_nan();
        JacobianPanel { rows, det, manipulability: m.w(), singular_values: s, directions: m.directions, near_singular }
    }
}

/// The joint-space radius of the manipulability ellipse drawn (rad): the ellipse is the set of
/// tip displacements J·Δu for ‖Δu‖ ≤ this.
pub const ELLIPSE_SCALE_RAD: f64 = 0.2;

/// The manipulability ellipse at the tip: where the tip goes for joint changes ‖Δu‖ ≤ `scale`.
#[derive(Debug, Clone, PartialEq)]
pub struct Ellipse {
    /// The centre: the fingertip (mm).
    pub centre: [f64; 2],
    /// The two semi-axes as vectors σᵢ·scale·uᵢ (mm), the longer first.
    pub semi_axes: [[f64; 2]; 2],
    /// The joint-space radius (rad).
    pub scale: f64,
}

impl Ellipse {
    /// The ellipse at the pose `u` of `chain`, for joint changes up to `scale` rad.
    pub fn at(chain: &Chain, u: &Variables, scale: f64) -> Ellipse {
        let tip = chain.tip(&chain.joint_angles(u));
        Ellipse { centre: [tip.x, tip.y], semi_axes: chain.manipulability(u).semi_axes(scale), scale }
    }

    /// `n` points around the ellipse (mm), closed (the first repeated at the end).
    pub fn outline(&self, n: usize) -> Vec<[f64; 2]> {
        let n = n.max(3);
        let (a, b) = (Vector2::from(self.semi_axes[0]), Vector2::from(self.semi_axes[1]));
        (0..=n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let p = a * t.cos() + b * t.sin();
                [self.centre[0] + p.x, self.centre[1] + p.y]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};
    use crate::scene::Scene;
    use crate::scene::testing::fk;
    use crate::state::AppState;

    /// J by central differences of [`fk`] in the model's variables (coupled: θD = k·θP).
    fn jacobian_by_differences(lengths: &[f64], k: Option<f64>, u: &[f64]) -> Vec<[f64; 2]> {
        let q_of = |u: &[f64]| -> Vec<f64> {
            match k {
                Some(k) => vec![u[0], u[1], k * u[1]],
                None => u.to_vec(),
            }
        };
        let h = 1e-6;
        (0..u.len())
            .map(|c| {
                let (mut up, mut dn) = (u.to_vec(), u.to_vec());
                up[c] += h;
                dn[c] -= h;
                let (a, b) = (fk(lengths, &q_of(&up)), fk(lengths, &q_of(&dn)));
                [(a[0] - b[0]) / (2.0 * h), (a[1] - b[1]) / (2.0 * h)]
            })
            .collect()
    }

    #[test]
    fn det_j_of_the_coupled_finger_equals_the_finite_difference_of_fk() {
        let state = AppState::default();
        let k = 2.0 / 3.0;
        for u in [[-0.3, -0.5], [0.4, -1.2], [-0.9, -0.05], [0.1, -2.0]] {
            let v = Variables::new(u[0], u[1], 0.0);
            let panel = JacobianPanel::at(state.chain(), &v);
            let j = jacobian_by_differences(state.chain().lengths(), Some(k), &u);
            let det = j[0][0] * j[1][1] - j[1][0] * j[0][1];
            let got = panel.det.expect("two variables");
            assert!((got - det).abs() < 1e-5 * det.abs().max(1.0), "{got} vs {det}");
            assert!((panel.manipulability - det.abs()).abs() < 1e-5 * det.abs().max(1.0));
            for (c, column) in j.iter().enumerate() {
                assert!((panel.rows[0][c] - column[0]).abs() < 1e-5 && (panel.rows[1][c] - column[1]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn the_singular_values_are_those_of_j_jt_and_the_ellipse_has_them_as_axes() {
        let chain = Chain::finger(Finger::Middle, Model::Free).expect("catalogue");
        for u in [Variables::new(-0.3, -0.5, -0.7), Variables::new(0.5, -1.5, -0.2), Variables::new(0.0, -0.1, -0.1)] {
            let panel = JacobianPanel::at(&chain, &u);
            assert_eq!(panel.det, None, "three variables: no determinant");
            let j = jacobian_by_differences(chain.lengths(), None, u.as_slice());
            // A = J Jᵀ (2×2), its eigenvalues in closed form.
            let a = j.iter().fold([0.0; 3], |m, c| [m[0] + c[0] * c[0], m[1] + c[0] * c[1], m[2] + c[1] * c[1]]);
            let (tr, det) = (a[0] + a[2], a[0] * a[2] - a[1] * a[1]);
            let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
            let (l1, l2) = (tr / 2.0 + disc, tr / 2.0 - disc);
            let [s1, s2] = panel.singular_values;
            assert!((s1 * s1 - l1).abs() < 1e-4 * l1 && (s2 * s2 - l2).abs() < 1e-4 * l1, "{s1} {s2} vs {l1} {l2}");
            assert!((panel.manipulability - det.max(0.0).sqrt()).abs() < 1e-4 * l1);
            for (i, d) in panel.directions.iter().enumerate() {
                // A·uᵢ = σᵢ²·uᵢ.
                let au = [a[0] * d[0] + a[1] * d[1], a[1] * d[0] + a[2] * d[1]];
                let s2 = panel.singular_values[i].powi(2);
                assert!((au[0] - s2 * d[0]).abs() < 1e-4 * l1 && (au[1] - s2 * d[1]).abs() < 1e-4 * l1);
            }
            let e = Ellipse::at(&chain, &u, ELLIPSE_SCALE_RAD);
            let len = |v: [f64; 2]| v[0].hypot(v[1]);
            assert!((len(e.semi_axes[0]) - s1 * ELLIPSE_SCALE_RAD).abs() < 1e-9);
            assert!((len(e.semi_axes[1]) - s2 * ELLIPSE_SCALE_RAD).abs() < 1e-9);
            let dot = e.semi_axes[0][0] * e.semi_axes[1][0] + e.semi_axes[0][1] * e.semi_axes[1][1];
            assert!(dot.abs() < 1e-9 * s1 * s1, "perpendicular axes");
            let tip = fk(chain.lengths(), u.as_slice());
            assert!((e.centre[0] - tip[0]).abs() < 1e-9 && (e.centre[1] - tip[1]).abs() < 1e-9);
            // Every outline point is the tip plus J·Δu for a Δu of norm `scale`: inside the bound.
            for p in e.outline(48) {
                assert!(((p[0] - tip[0]).hypot(p[1] - tip[1])) <= s1 * ELLIPSE_SCALE_RAD * (1.0 + 1e-9));
            }
        }
    }

    #[test]
    fn the_straight_finger_is_singular_and_its_ellipse_is_a_segment() {
        let state = AppState::default();
        let trace = &state.solution().expect("solved").trace;
        let start = JacobianPanel::at(state.chain(), &trace[0].variables);
        assert!(start.near_singular, "{:?}", start.singular_values);
        assert!(start.det.expect("coupled").abs() < 1e-9);
        let end = JacobianPanel::at(state.chain(), &trace[trace.len() - 1].variables);
        assert!(!end.near_singular, "{:?}", end.singular_values);
        let e = Ellipse::at(state.chain(), &trace[0].variables, ELLIPSE_SCALE_RAD);
        let outline = e.outline(40);
        assert_eq!(outline.first(), outline.last(), "closed");
        // All points on the line through the tip along the first axis: a segment.
        let a = e.semi_axes[0];
        for p in &outline {
            let (dx, dy) = (p[0] - e.centre[0], p[1] - e.centre[1]);
            assert!((dx * a[1] - dy * a[0]).abs() < 1e-9 * a[0].hypot(a[1]).max(1.0));
        }
        // The tip moves perpendicular to the straight finger: the segment is perpendicular to M→E.
        let tip = state.chain().tip(&trace[0].q);
        assert!((a[0] * tip.x + a[1] * tip.y).abs() < 1e-9 * a[0].hypot(a[1]) * tip.coords.norm());
        assert!(Scene::of_state(&state, false).ellipse.is_some());
    }
}
