//! Identities of the kinematics that must hold for any joint angles (native, proptest).
#![cfg(not(target_arch = "wasm32"))]

use finger_ik::kinematics::{Chain, Finger, JointAngles, Model, Variables};
use proptest::prelude::*;

fn any_finger() -> impl Strategy<Value = Finger> {
    prop::sample::select(Finger::ALL.to_vec())
}

/// The catalogue limits (PIP and DIP ≤ 0) leave a negative ratio only θP = 0, a rigid finger
/// that ChainSpec::build refuses; so k ≥ 0 here.
fn any_model() -> impl Strategy<Value = Model> {
    prop_oneof![Just(Model::Free), (0.0..2.0f64).prop_map(|ratio| Model::Coupled { ratio })]
}

fn chain(finger: Finger, model: Model) -> Chain {
    let model = if finger == Finger::Thumb { Model::Free } else { model };
    Chain::finger(finger, model).expect("catalogue fingers are valid")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Eq. (1) and the product of homogeneous transforms give the same pose.
    #[test]
    fn geometric_fk_equals_transform_product(finger in any_finger(), a in -4.0..4.0f64, b in -4.0..4.0f64, c in -4.0..4.0f64) {
        let chain = chain(finger, Model::Free);
        let q = chain.joint_angles(&JointAngles::new(a, b, c));
        let geometric = chain.pose(&q);
        let product = chain.pose_by_transforms(&q);
        prop_assert_eq!(geometric.points.len(), product.points.len());
        for (g, p) in geometric.points.iter().zip(&product.points) {
            prop_assert!((g - p).norm() < 1e-12, "{g} vs {p}");
        }
        let turn = (geometric.tip_angle - product.tip_angle).rem_euclid(std::f64::consts::TAU);
        prop_assert!(turn.min(std::f64::consts::TAU - turn) < 1e-12);
        prop_assert!((chain.tip(&q) - geometric.tip()).norm() < 1e-12);
    }

    /// Every link keeps its length in every pose.
    #[test]
    fn fk_keeps_link_lengths(finger in any_finger(), a in -4.0..4.0f64, b in -4.0..4.0f64, c in -4.0..4.0f64) {
        let chain = chain(finger, Model::Free);
        let pose = chain.pose(&chain.joint_angles(&JointAngles::new(a, b, c)));
        for (w, l) in pose.points.windows(2).zip(chain.lengths()) {
            prop_assert!(((w[1] - w[0]).norm() - l).abs() < 1e-12);
        }
    }

    /// The analytic Jacobian equals a central finite difference of FK, in both models.
    #[test]
    fn jacobian_matches_finite_difference(finger in any_finger(), model in any_model(), a in -3.0..3.0f64, b in -3.0..3.0f64, c in -3.0..3.0f64) {
        let chain = chain(finger, model);
        let u = Variables::new(a, b, if chain.dof() == 3 { c } else { 0.0 });
        let jac = chain.jacobian(&u);
        let h = 1e-6;
        for j in 0..3 {
            let mut plus = u;
            let mut minus = u;
            plus[j] += h;
            minus[j] -= h;
            let fd = (chain.tip(&chain.joint_angles(&plus)) - chain.tip(&chain.joint_angles(&minus))) / (2.0 * h);
            let col = jac.column(j);
            if j < chain.dof() {
                prop_assert!((fd - col).norm() < 1e-6, "column {j}: fd {fd} vs {col}");
            } else {
                prop_assert_eq!(col.norm(), 0.0);
            }
        }
    }

    /// The report's solver never leaves the limits and its trace is consistent with FK.
    #[test]
    fn report_solver_trace_is_consistent(finger in any_finger(), x in -80.0..80.0f64, y in -80.0..80.0f64) {
        let chain = chain(finger, Model::REPORT_COUPLED);
        let options = finger_ik::kinematics::ReportOptions { max_iterations: 200, ..Default::default() };
        let run = chain.solve_report(&Variables::new(-0.5, -0.3, 0.0), nalgebra::Point2::new(x, y), &options)
            .expect("valid input");
        for it in &run.trace {
            prop_assert!(chain.within_limits(&it.q, 0.0));
            prop_assert!((chain.tip(&it.q) - it.tip).norm() == 0.0);
            prop_assert!(((nalgebra::Point2::new(x, y) - it.tip) - it.error).norm() < 1e-12);
        }
        prop_assert!(run.residual.is_finite());
    }
}
