//! The forces overlay's settings in the state and the shared scene: the toggle, μ and the
//! pressing force, refused when out of range, carried by a link as `forces=1` and `mu=`, and
//! the scene's forces drawn only when the tip is on the wall.

use finger_ik::kinematics::{DEFAULT_MAX_TORQUE_NMM, PressOutcome};
use finger_ik::scene::Scene;
use finger_ik::state::{Action, AppState, DEFAULT_FRICTION, ForcesAction, SharedScene};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test(unsupported = test)]
fn the_toggle_and_the_sliders_set_the_forces_and_bad_values_are_refused() {
    let mut state = AppState::default();
    assert!(!state.forces().shown, "off by default");
    state.apply(Action::Forces(ForcesAction::Show(true)));
    state.apply(Action::Forces(ForcesAction::SetFriction(0.8)));
    state.apply(Action::Forces(ForcesAction::SetPress(25.0)));
    let f = state.forces();
    assert!(f.shown && f.friction == 0.8 && f.press_n == 25.0 && state.notice().is_none());
    for bad in [Action::Forces(ForcesAction::SetFriction(-0.1)), Action::Forces(ForcesAction::SetFriction(f64::NAN))] {
        state.apply(bad);
        let notice = state.notice().expect("refused");
        assert!(notice.refused && notice.message.starts_with("friction μ = ") && notice.message.contains("(0 for"));
        assert_eq!(state.forces().friction, 0.8, "kept");
    }
    state.apply(Action::Forces(ForcesAction::SetPress(f64::INFINITY)));
    assert!(state.notice().is_some_and(|n| n.message.starts_with("pressing force inf N: ")));
    assert_eq!(state.forces().press_n, 25.0, "kept");
}

/// A link carries `forces=1` and `mu=`, and reads back the same scene; a bad μ in a link falls
/// back alone with a notice.
#[wasm_bindgen_test(unsupported = test)]
fn the_link_carries_forces_and_mu() {
    let mut state = AppState::default();
    let plain = state.shared().to_query();
    assert!(!plain.contains("forces") && !plain.contains("mu="), "off and default: not written: {plain}");
    state.apply(Action::Forces(ForcesAction::Show(true)));
    state.apply(Action::Forces(ForcesAction::SetFriction(0.3)));
    let scene = state.shared();
    let query = scene.to_query();
    assert!(query.contains("&forces=1&mu=0.3"), "{query}");
    assert_eq!(SharedScene::from_query(&query), (scene.clone(), vec![]));
    let (file, notices) = SharedScene::from_json(&scene.to_json());
    assert!(notices.is_empty() && file == scene, "{notices:?}");
    let mut page = AppState::default();
    page.apply(Action::LoadShared(SharedScene::from_query(&query).0));
    assert!(page.forces().shown && page.forces().friction == 0.3 && page.notice().is_none());
    let (bad, notices) = SharedScene::from_query("forces=1&mu=-2");
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert!(notices[0].message.starts_with("mu \"-2\": ") && notices[0].message.contains("(0 for"), "{notices:?}");
    assert!(bad.forces && bad.friction == DEFAULT_FRICTION);
    let (_, notices) = SharedScene::from_query("forces=maybe");
    assert!(notices.len() == 1 && notices[0].message.starts_with("forces \"maybe\": "), "{notices:?}");
}

/// The report's run (1) ends with the tip on the wall: the scene has the forces, with the
/// state's μ and press; off the wall (a target above it) it has none.
#[wasm_bindgen_test(unsupported = test)]
fn the_scene_has_forces_only_with_the_tip_on_the_wall() {
    let mut state = AppState::default();
    assert!(Scene::of_state(&state, false).forces.is_none(), "the overlay is off");
    state.apply(Action::Forces(ForcesAction::Show(true)));
    state.apply(Action::Forces(ForcesAction::SetPress(20.0)));
    let forces = Scene::of_state(&state, false).forces.expect("run (1) ends on the wall");
    assert_eq!(forces.force, [0.0, -20.0]);
    assert_eq!(forces.friction, DEFAULT_FRICTION);
    assert!(forces.bars.iter().all(|b| b.limit_nmm >= DEFAULT_MAX_TORQUE_NMM));
    assert!(matches!(forces.press, PressOutcome::Strongest { normal_n, .. } if normal_n > 0.0));
    state.apply(Action::SetTarget([40.0, 10.0]));
    assert!(Scene::of_state(&state, false).forces.is_none(), "the tip is off the wall");
}
