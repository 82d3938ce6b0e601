//! The control a notice belongs to ([`AppState::notice_control`]): each refused input of a
//! control points back at that control, so the page can show its notice beside it; a notice
//! about no single control points at none.

use finger_ik::kinematics::{Finger, joint_names};
use finger_ik::state::{Action, AppState, Bound, ModelKind, NoticeControl, SolverChoice};
use finger_ik::syntax::{parse_count, parse_number};
use wasm_bindgen_test::wasm_bindgen_test;

/// The state after `action`, with the action's notice refused (checked) and its control.
fn refused(mut state: AppState, action: Action) -> Option<NoticeControl> {
    state.apply(action.clone());
    assert!(state.notice().is_some_and(|n| n.refused), "{action:?} was not refused");
    state.notice_control()
}

#[wasm_bindgen_test(unsupported = test)]
fn a_reversed_limit_points_at_its_own_slider_on_every_finger() {
    for finger in [Finger::Index, Finger::Thumb] {
        let mut state = AppState::default();
        state.apply(Action::SelectFinger(finger));
        let joints = state.limits().len();
        assert_eq!(joints, joint_names(joints).len());
        for joint in 0..joints {
            let limit = state.limits()[joint];
            // A min above the max, and a max below the min: both are refused.
            for (bound, value) in [(Bound::Min, limit.max + 0.5), (Bound::Max, limit.min - 0.5)] {
                let got = refused(state.clone(), Action::SetLimit { joint, bound, value });
                assert_eq!(got, Some(NoticeControl::Limit { joint, bound }), "{finger:?} joint {joint} {bound:?}");
            }
        }
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn typed_fields_and_menus_point_at_themselves() {
    let state = AppState::default();
    let unreadable = |what: &str| Action::Unreadable(parse_number("abc", what).expect_err("not a number"));
    assert_eq!(refused(state.clone(), unreadable("coupling ratio k")), Some(NoticeControl::Coupling));
    assert_eq!(refused(state.clone(), unreadable("tolerance")), Some(NoticeControl::Tolerance));
    let count = Action::Unreadable(parse_count("1.5", "max iterations").expect_err("not a count"));
    assert_eq!(refused(state.clone(), count), Some(NoticeControl::MaxIterations));
    assert_eq!(refused(state.clone(), Action::SetCoupling(f64::NAN)), Some(NoticeControl::Coupling));
    assert_eq!(refused(state.clone(), Action::SetTolerance(-1.0)), Some(NoticeControl::Tolerance));
    assert_eq!(refused(state.clone(), Action::SetMaxIterations(0)), Some(NoticeControl::MaxIterations));
    for joint in 0..state.chain().dof() {
        let got = refused(state.clone(), Action::SetJointAngle { joint, value: f64::INFINITY });
        assert_eq!(got, Some(NoticeControl::JointAngle(joint)));
    }
    // The closed form on the free three-joint finger is refused at the solver menu.
    let mut free = state.clone();
    free.apply(Action::SelectModel(ModelKind::Free));
    assert_eq!(refused(free, Action::SelectSolver(SolverChoice::Closed)), Some(NoticeControl::Solver));
}

#[wasm_bindgen_test(unsupported = test)]
fn notices_about_no_single_control_stay_in_the_status_area() {
    let state = AppState::default();
    assert_eq!(refused(state.clone(), Action::SetTarget([f64::NAN, 0.0])), None);
    assert_eq!(refused(state.clone(), Action::ZoomAt { centre: [0.0, 0.0], factor: 0.0 }), None);
    assert_eq!(refused(state.clone(), Action::Pan { by: [f64::NAN, 0.0] }), None);
    // No notice, no control; and the next action clears both.
    assert_eq!(state.notice_control(), None);
    let mut s = state;
    s.apply(Action::SetTolerance(-1.0));
    s.apply(Action::StepBack);
    assert_eq!((s.notice().is_none(), s.notice_control()), (true, None));
}

#[wasm_bindgen_test(unsupported = test)]
fn names_that_are_not_controls_of_this_chain_point_at_none() {
    // The thumb has MCP and IP: no PIP, no θD; the index finger has no IP.
    assert_eq!(NoticeControl::of("PIP min", 2, &["θM", "θI"]), None);
    assert_eq!(
        NoticeControl::of("IP max", 2, &["θM", "θI"]),
        Some(NoticeControl::Limit { joint: 1, bound: Bound::Max })
    );
    assert_eq!(NoticeControl::of("IP max", 3, &["θM", "θP"]), None);
    assert_eq!(NoticeControl::of("θD", 3, &["θM", "θP"]), None);
    assert_eq!(NoticeControl::of("DIP middle", 3, &["θM", "θP"]), None);
    assert_eq!(NoticeControl::of("", 3, &["θM", "θP"]), None);
}
