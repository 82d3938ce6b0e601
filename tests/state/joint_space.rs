//! The joint-space panel's state: the pose it sets (clamped, one undo step a stroke, refused
//! when not finite), its plane's choice, and the open panel in the link (`jointspace=1`).

use finger_ik::kinematics::Finger;
use finger_ik::state::{Action, AppState, ModelKind, SharedScene};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test(unsupported = test)]
fn a_stroke_in_joint_space_poses_the_finger_and_is_undone_as_one_step() {
    let mut s = AppState::default();
    s.apply(Action::StartHistory);
    let before = s.shared();
    for (i, p) in [-0.2, -0.4, -0.6].iter().enumerate() {
        s.apply(Action::SetPose { pose: [-0.1 * i as f64, *p, 0.0], stroke: 1 });
    }
    assert!(s.is_posed() && s.solution().is_none());
    assert!((s.pose().x + 0.2).abs() < 1e-15 && (s.pose().y + 0.6).abs() < 1e-15, "{:?}", s.pose());
    assert_eq!(s.undo_depth(), 1, "one stroke, one step");
    // A second stroke is a step of its own.
    s.apply(Action::SetPose { pose: [-0.3, -1.0, 0.0], stroke: 2 });
    assert_eq!(s.undo_depth(), 2);
    s.apply(Action::Undo);
    s.apply(Action::Undo);
    assert_eq!(s.shared(), before, "two undos bring back the solved scene");
    assert!(s.solution().is_some());
}

#[wasm_bindgen_test(unsupported = test)]
fn a_pose_outside_the_limits_is_clamped_and_a_non_finite_one_refused() {
    let mut s = AppState::default();
    let limits = s.chain().variable_limits().to_vec();
    s.apply(Action::SetPose { pose: [-10.0, 5.0, 0.0], stroke: 0 });
    assert_eq!([s.pose().x, s.pose().y], [limits[0].min, limits[1].max]);
    let kept = s.pose();
    s.apply(Action::SetPose { pose: [f64::NAN, 0.0, 0.0], stroke: 0 });
    let notice = s.notice().expect("refused");
    assert!(
        notice.refused && notice.input == "pose" && notice.message.contains("NaN is not a finite angle"),
        "{notice:?}"
    );
    assert_eq!(s.pose(), kept);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_plane_is_a_pair_of_the_models_variables() {
    let mut s = AppState::default();
    assert_eq!(s.joint_space_axes(), [0, 1]);
    s.apply(Action::SetJointSpaceAxes([0, 2]));
    assert!(s.notice().is_some_and(|n| n.refused && n.message.contains("θM, θP")), "the coupled model has two");
    s.apply(Action::SelectModel(ModelKind::Free));
    s.apply(Action::SetJointSpaceAxes([1, 2]));
    assert_eq!(s.joint_space_axes(), [1, 2]);
    // The thumb has two variables: its plane falls back to them.
    s.apply(Action::SelectFinger(Finger::Thumb));
    assert_eq!(s.joint_space_axes(), [0, 1]);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_open_panel_travels_in_the_link_but_not_in_the_file_nor_the_history() {
    let mut s = AppState::default();
    assert!(!s.shared().to_query().contains("jointspace"));
    s.apply(Action::StartHistory);
    s.apply(Action::ShowJointSpace(true));
    assert_eq!(s.undo_depth(), 0, "showing a panel is not a step");
    let query = s.shared().to_query();
    assert!(query.ends_with("&jointspace=1"), "{query}");
    assert!(!s.shared().to_json().contains("jointspace"));
    let (scene, notices) = SharedScene::from_query(&query);
    assert!(notices.is_empty() && scene.joint_space, "{notices:?}");
    let mut page = AppState::default();
    page.apply(Action::LoadShared(scene));
    assert!(page.joint_space().shown);
    page.apply(Action::Reset);
    assert!(page.joint_space().shown, "reset keeps the panel, as it keeps presentation mode");
    let (_, notices) = SharedScene::from_query("jointspace=maybe");
    assert!(notices.len() == 1 && notices[0].message.starts_with("jointspace \"maybe\": "), "{notices:?}");
}
