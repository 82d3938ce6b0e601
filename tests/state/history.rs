//! Undo and redo ([`Action::Undo`], [`Action::Redo`]), the switch notice of a lesson or the wall
//! sequence with its way back ([`Action::BackToScene`]), and the finger round trip that keeps
//! the model.
//!
//! Scenes are compared as their links ([`SharedScene::to_query`]), so what undo restores is
//! checked by the share codec, not by the history's own comparison.

use finger_ik::kinematics::{Finger, JointLimit};
use finger_ik::state::{
    Action, AppState, Bound, Lesson, ModelKind, SharedScene, SolverChoice, StartPose, UNDO_STEPS, WallMode,
};
use wasm_bindgen_test::wasm_bindgen_test;

/// The scene as a link carries it.
fn link(state: &AppState) -> String {
    state.shared().to_query()
}

/// A state some steps away from the default: ring finger, free model, a PIP limit moved, the
/// wall passable, the robust solver on a new target.
fn changed() -> AppState {
    let mut state = AppState::default();
    for action in [
        Action::SelectFinger(Finger::Ring),
        Action::SelectModel(ModelKind::Free),
        Action::SetLimit { joint: 1, bound: Bound::Min, value: -1.5 },
        Action::SetSolidWall(false),
        Action::SelectSolver(SolverChoice::Robust),
        Action::SetTarget([25.0, -30.0]),
    ] {
        state.apply(action);
        assert_eq!(state.notice().filter(|n| n.refused), None);
    }
    state
}

#[wasm_bindgen_test(unsupported = test)]
fn each_kind_of_step_is_undone_and_redone() {
    let ring = {
        let mut s = AppState::default();
        s.apply(Action::SelectFinger(Finger::Ring));
        s.shared()
    };
    let steps: Vec<(Action, &str)> = vec![
        (Action::SelectFinger(Finger::Middle), "finger"),
        (Action::SelectModel(ModelKind::Free), "model"),
        (Action::SetCoupling(0.5), "coupling ratio k"),
        (Action::SetLimit { joint: 2, bound: Bound::Max, value: 0.2 }, "joint limit"),
        (Action::SetJointAngle { joint: 0, value: -0.3 }, "joint angle"),
        (Action::SetTarget([20.0, -10.0]), "target"),
        (Action::SnapTargetToWall(15.0), "target"),
        (Action::SetTolerance(0.1), "tolerance"),
        (Action::SetMaxIterations(3), "max iterations"),
        (Action::SelectStart(StartPose::Current), "start"),
        (Action::SelectSolver(SolverChoice::Robust), "solver"),
        (Action::SetSolidWall(false), "solid wall"),
        (Action::ResolveWith(SolverChoice::Closed), "re-solve"),
        (Action::OpenLesson(Lesson::RunTwo), "lesson"),
        (Action::RunWallSequence(WallMode::Cartesian), "wall sequence"),
        (Action::LoadShared(ring), "opened scene"),
        (Action::Reset, "reset"),
    ];
    for (action, what) in steps {
        // From a scene of its own, so that each step changes something.
        let mut state = AppState::default();
        state.apply(Action::SetTarget([10.0, -20.0]));
        let before = link(&state);
        state.apply(action.clone());
        assert_eq!(state.notice().filter(|n| n.refused), None, "{action:?}");
        let after = link(&state);
        assert_ne!(before, after, "{action:?} changes the scene");
        assert_eq!(state.undo_step(), Some(what), "{action:?}");
        state.apply(Action::Undo);
        assert_eq!(link(&state), before, "undo of {action:?}");
        assert_eq!(
            state.notice().map(|n| (n.refused, n.message.clone())),
            Some((false, format!("undid {what} (redo brings it back)")))
        );
        assert_eq!(state.redo_step(), Some(what));
        state.apply(Action::Redo);
        assert_eq!(link(&state), after, "redo of {action:?}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn closing_a_lesson_card_is_undone_with_the_card() {
    let mut state = AppState::default();
    state.apply(Action::OpenLesson(Lesson::RunOne));
    state.apply(Action::CloseLesson);
    assert_eq!(state.lesson(), None);
    state.apply(Action::Undo);
    assert_eq!(state.lesson(), Some(Lesson::RunOne));
    state.apply(Action::Undo);
    assert_eq!(state.lesson(), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn reset_undone_restores_the_whole_scene() {
    let mut state = changed();
    state.apply(Action::ZoomAt { centre: [20.0, -20.0], factor: 2.0 });
    let before = link(&state);
    let (limits, target) = (state.limits().to_vec(), state.target());
    state.apply(Action::Reset);
    assert_eq!(link(&state), SharedScene::default().to_query(), "reset gives the report's scene");
    assert_eq!(state.undo_step(), Some("reset"));
    state.apply(Action::Undo);
    assert_eq!(link(&state), before);
    assert_eq!((state.finger(), state.model(), state.solver()), (Finger::Ring, ModelKind::Free, SolverChoice::Robust));
    assert_eq!(state.limits(), &limits[..]);
    assert_eq!(limits[1], JointLimit { min: -1.5, max: Finger::Ring.default_limits()[1].max });
    assert_eq!(state.target(), target);
    assert!(!state.solid_wall());
}

#[wasm_bindgen_test(unsupported = test)]
fn one_slider_in_a_row_is_one_step_and_another_slider_a_new_one() {
    let mut state = AppState::default();
    let start = link(&state);
    for deg in [-100.0_f64, -95.0, -90.0, -80.0] {
        state.apply(Action::SetLimit { joint: 1, bound: Bound::Min, value: deg.to_radians() });
        // The replay of the new solve runs between the moves: the clock does not end the step.
        state.apply(Action::Tick);
    }
    let moved = link(&state);
    state.apply(Action::SetLimit { joint: 1, bound: Bound::Max, value: 0.1 });
    assert_eq!(state.undo_depth(), 2);
    state.apply(Action::Undo);
    assert_eq!(link(&state), moved);
    state.apply(Action::Undo);
    assert_eq!(link(&state), start, "the four moves of PIP min are one step");
    assert_eq!(state.undo_step(), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_same_slider_after_another_action_is_a_new_step() {
    let mut state = AppState::default();
    state.apply(Action::SetJointAngle { joint: 0, value: -0.2 });
    state.apply(Action::Play);
    state.apply(Action::SetJointAngle { joint: 0, value: -0.4 });
    assert_eq!(state.undo_depth(), 2);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_slider_moved_back_where_it_began_leaves_no_step() {
    let mut state = AppState::default();
    state.apply(Action::SetJointAngle { joint: 1, value: -0.5 });
    let posed = link(&state);
    let theta_m = state.pose()[0];
    state.apply(Action::SetJointAngle { joint: 0, value: theta_m - 0.2 });
    assert_eq!(state.undo_depth(), 2);
    state.apply(Action::SetJointAngle { joint: 0, value: theta_m });
    assert_eq!(link(&state), posed);
    assert_eq!(state.undo_depth(), 1, "the θM slider's step is gone");
    assert_eq!(state.undo_step(), Some("joint angle"));
}

#[wasm_bindgen_test(unsupported = test)]
fn one_drag_of_the_target_is_one_step() {
    let mut state = AppState::default();
    let start = link(&state);
    for x in [13.0, 15.0, 18.0, 20.0] {
        state.apply(Action::DragTarget([x, -10.0]));
        assert_eq!(state.undo_step(), Some("target move"));
    }
    state.apply(Action::ReleaseTarget);
    assert_eq!(state.undo_depth(), 1);
    assert_eq!(state.target(), [20.0, -10.0]);
    state.apply(Action::Undo);
    assert_eq!(link(&state), start);
    assert_eq!(state.target(), [12.0, -18.0]);
    assert_eq!(state.undo_step(), None);
}

#[wasm_bindgen_test(unsupported = test)]
fn playback_view_and_hover_are_not_steps() {
    let mut state = AppState::default();
    for action in [
        Action::Play,
        Action::Tick,
        Action::Pause,
        Action::StepBack,
        Action::StepForward,
        Action::ShowIteration(1),
        Action::SetSpeed(10.0),
        Action::ZoomAt { centre: [10.0, -10.0], factor: 2.0 },
        Action::Pan { by: [3.0, 0.0] },
        Action::FitView,
        Action::Hover(Some([20.0, -20.0])),
        Action::ShowWorkspace(false),
        Action::ShowClean(false),
    ] {
        state.apply(action.clone());
        assert_eq!(state.undo_step(), None, "{action:?}");
    }
    // A refused input changes nothing, so it is no step either.
    state.apply(Action::SetTolerance(-1.0));
    assert!(state.notice().is_some_and(|n| n.refused));
    assert_eq!(state.undo_step(), None);
    let kept = state.clone().without_notice();
    state.apply(Action::Undo);
    let notice = state.notice().cloned().expect("a notice");
    assert!(notice.refused && notice.message.starts_with("nothing to undo: "), "{notice:?}");
    assert_eq!(state.without_notice(), kept);
}

#[wasm_bindgen_test(unsupported = test)]
fn at_least_twenty_steps_are_undone_and_the_oldest_beyond_the_bound_dropped() {
    const { assert!(UNDO_STEPS >= 20, "the issue asks for at least 20 steps") };
    let mut state = AppState::default();
    let mut links = vec![link(&state)];
    // Two joint sliders in turn: each move is a step of its own (no solve, so this is quick).
    for i in 0..UNDO_STEPS + 10 {
        state.apply(Action::SetJointAngle { joint: i % 2, value: -0.01 * (i + 1) as f64 });
        links.push(link(&state));
    }
    assert_eq!(state.undo_depth(), UNDO_STEPS);
    for back in 1..=UNDO_STEPS {
        state.apply(Action::Undo);
        assert_eq!(link(&state), links[links.len() - 1 - back], "undo number {back}");
    }
    let oldest = link(&state);
    assert_eq!(oldest, links[10]);
    state.apply(Action::Undo);
    assert!(state.notice().is_some_and(|n| n.refused), "the bound is reached");
    assert_eq!(link(&state), oldest);
    // And all the way forward again.
    for _ in 0..UNDO_STEPS {
        state.apply(Action::Redo);
    }
    assert_eq!(link(&state), links[links.len() - 1]);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_scene_the_page_opens_with_is_where_the_history_starts() {
    let mut state = AppState::default();
    state.apply(Action::LoadShared(changed().shared()));
    assert_eq!(state.undo_step(), Some("opened scene"));
    let opened = link(&state);
    state.apply(Action::StartHistory);
    assert_eq!((state.undo_step(), state.redo_step()), (None, None));
    assert_eq!(link(&state), opened, "the scene stays");
}

#[wasm_bindgen_test(unsupported = test)]
fn a_new_step_clears_what_redo_would_bring_back() {
    let mut state = AppState::default();
    state.apply(Action::SetTarget([20.0, -10.0]));
    state.apply(Action::Undo);
    assert_eq!(state.redo_step(), Some("target"));
    state.apply(Action::SetTolerance(0.1));
    assert_eq!(state.redo_step(), None);
    let kept = link(&state);
    state.apply(Action::Redo);
    assert!(state.notice().is_some_and(|n| n.refused && n.message.starts_with("nothing to redo: ")));
    assert_eq!(link(&state), kept);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_wall_sequence_on_the_thumb_says_it_switched_and_one_click_brings_the_thumb_back() {
    let mut state = AppState::default();
    state.apply(Action::SelectFinger(Finger::Thumb));
    state.apply(Action::SetTarget([20.0, 10.0]));
    let thumb = link(&state);
    state.apply(Action::RunWallSequence(WallMode::Waypoints));
    assert_eq!((state.finger(), state.model()), (Finger::Index, ModelKind::Coupled));
    assert_eq!(state.switched(), Some("switched to the index finger, coupled model, for the wall sequence"));
    let sequence = link(&state);
    state.apply(Action::BackToScene);
    assert_eq!(state.switched(), None);
    assert_eq!(link(&state), thumb);
    assert_eq!(state.finger(), Finger::Thumb);
    // Going back is a step of its own: undo shows the sequence again.
    assert_eq!(state.undo_step(), Some("back to your scene"));
    state.apply(Action::Undo);
    assert_eq!(link(&state), sequence);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_lesson_that_switches_the_model_says_so_and_the_next_step_ends_the_offer() {
    let mut state = AppState::default();
    state.apply(Action::SelectModel(ModelKind::Free));
    let free = link(&state);
    state.apply(Action::OpenLesson(Lesson::RunOne));
    let message = state.switched().expect("a switch notice").to_string();
    assert!(message.starts_with("switched to the index finger, coupled model, for the lesson “"), "{message}");
    assert!(message.contains(Lesson::RunOne.title()), "{message}");
    state.apply(Action::BackToScene);
    assert_eq!(link(&state), free);
    assert_eq!(state.lesson(), None);
    // No switch: no notice; and a step after a switch ends its offer.
    state.apply(Action::Reset);
    state.apply(Action::RunWallSequence(WallMode::Cartesian));
    assert_eq!(state.switched(), None, "the default scene is already the index finger, coupled");
    state.apply(Action::SelectFinger(Finger::Thumb));
    state.apply(Action::RunWallSequence(WallMode::Cartesian));
    assert!(state.switched().is_some());
    state.apply(Action::SetTolerance(0.1));
    assert_eq!(state.switched(), None);
    state.apply(Action::BackToScene);
    assert!(state.notice().is_some_and(|n| n.refused));
}

#[wasm_bindgen_test(unsupported = test)]
fn a_round_trip_through_the_thumb_keeps_the_model() {
    let mut state = AppState::default();
    assert_eq!(state.model(), ModelKind::Coupled);
    state.apply(Action::SelectFinger(Finger::Thumb));
    assert_eq!(state.model(), ModelKind::Free, "the thumb has the free model only");
    state.apply(Action::SelectFinger(Finger::Index));
    assert_eq!(state.model(), ModelKind::Coupled);
    // The free model comes back free, also on another finger.
    state.apply(Action::SelectModel(ModelKind::Free));
    state.apply(Action::SelectFinger(Finger::Thumb));
    state.apply(Action::SelectFinger(Finger::Middle));
    assert_eq!(state.model(), ModelKind::Free);
    // Across a finger change that is not the thumb the model stays as it is anyway.
    state.apply(Action::SelectModel(ModelKind::Coupled));
    state.apply(Action::SelectFinger(Finger::Little));
    assert_eq!(state.model(), ModelKind::Coupled);
}

#[wasm_bindgen_test(unsupported = test)]
fn the_model_kept_on_the_thumb_survives_undo_and_redo() {
    let mut state = AppState::default();
    state.apply(Action::SelectFinger(Finger::Thumb));
    state.apply(Action::SetTarget([20.0, 10.0]));
    state.apply(Action::Undo);
    state.apply(Action::Redo);
    state.apply(Action::SelectFinger(Finger::Ring));
    assert_eq!(state.model(), ModelKind::Coupled);
}
