//! Property tests of the closed form (native, proptest): for any finger, any coupling ratio and
//! any in-limit pose, the closed form returns the generating pose, and every pose it returns
//! puts the tip on the target within 1e-9 mm with every joint inside its limit.
#![cfg(not(target_arch = "wasm32"))]

use finger_ik::kinematics::{Chain, Finger, JointAngles, Model, Variables};
use nalgebra::Point2;
use proptest::prelude::*;

fn any_finger() -> impl Strategy<Value = Finger> {
    prop::sample::select(vec![Finger::Index, Finger::Middle, Finger::Ring, Finger::Little])
}

/// A point of [lo, hi] from a fraction t ∈ [0, 1].
fn lerp(lo: f64, hi: f64, t: f64) -> f64 {
    lo + (hi - lo) * t
}

fn check(chain: &Chain, target: Point2<f64>, phi: Option<f64>, q: &JointAngles) -> Result<(), TestCaseError> {
    let form = chain.solve_closed(target, phi).expect("valid input");
    prop_assert!(form.solutions.iter().any(|s| (s.q - q).amax() < 1e-7), "{q:?} not among {:?}", form.solutions);
    for s in &form.solutions {
        prop_assert!((chain.tip(&s.q) - target).norm() < 1e-9);
        prop_assert!(chain.within_limits(&s.q, 0.0));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    /// The coupled model with any ratio in [0.1, 2] (the θP limit narrowed by the DIP's).
    #[test]
    fn coupled_finds_the_generating_pose(finger in any_finger(), ratio in 0.1..2.0f64, a in 0.0..=1.0f64, b in 0.0..=1.0f64) {
        let chain = Chain::finger(finger, Model::Coupled { ratio }).expect("valid");
        let lim = chain.variable_limits().to_vec();
        let q = chain.joint_angles(&Variables::new(lerp(lim[0].min, lim[0].max, a), lerp(lim[1].min, lim[1].max, b), 0.0));
        check(&chain, chain.tip(&q), None, &q)?;
    }

    /// The free model, solved with the generating pose's own tip angle.
    #[test]
    fn free_finds_the_generating_pose(finger in any_finger(), a in 0.0..=1.0f64, b in 0.0..=1.0f64, c in 0.0..=1.0f64) {
        let chain = Chain::finger(finger, Model::Free).expect("valid");
        let lim = chain.limits().to_vec();
        let q = JointAngles::new(lerp(lim[0].min, lim[0].max, a), lerp(lim[1].min, lim[1].max, b), lerp(lim[2].min, lim[2].max, c));
        check(&chain, chain.tip(&q), Some(q.sum()), &q)?;
    }

    /// The thumb.
    #[test]
    fn thumb_finds_the_generating_pose(a in 0.0..=1.0f64, b in 0.0..=1.0f64) {
        let chain = Chain::finger(Finger::Thumb, Model::Free).expect("valid");
        let lim = chain.limits().to_vec();
        let q = JointAngles::new(lerp(lim[0].min, lim[0].max, a), lerp(lim[1].min, lim[1].max, b), 0.0);
        check(&chain, chain.tip(&q), None, &q)?;
    }
}
