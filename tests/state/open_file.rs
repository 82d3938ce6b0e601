//! Opening a scene file ([`SharedScene::open_file`]): a good file opens as saved; a file that
//! is not a scene, or has one bad field, is refused as a whole with a notice per problem that
//! names the field, the rule and a hint, and the state is left as it was.

use finger_ik::kinematics::Finger;
use finger_ik::share::{MAX_SHARED_LEN, SCENE_FORMAT};
use finger_ik::state::{Action, AppState, ModelKind, SharedScene};
use wasm_bindgen_test::wasm_bindgen_test;

/// A saved scene of its own: ring finger, free model, target (25, −10) mm.
fn saved() -> SharedScene {
    let mut state = AppState::default();
    state.apply(Action::SelectFinger(Finger::Ring));
    state.apply(Action::SelectModel(ModelKind::Free));
    state.apply(Action::SetTarget([25.0, -10.0]));
    state.shared()
}

#[wasm_bindgen_test(unsupported = test)]
fn a_saved_scene_opens_as_it_was_saved() {
    let scene = saved();
    assert_eq!(SharedScene::open_file(&scene.to_json()), Ok(scene.clone()));
    // Hand-written without the format line, with only some fields: the rest are the defaults.
    let partial = SharedScene::open_file("{\"finger\":\"ring\"}").expect("a scene");
    assert_eq!(partial.finger, Finger::Ring);
    assert_eq!(partial.target, SharedScene::defaults().target);
}

#[wasm_bindgen_test(unsupported = test)]
fn a_file_that_is_not_a_scene_is_refused_with_why() {
    let long = format!("{{\"finger\":\"{}\"}}", "x".repeat(MAX_SHARED_LEN));
    let cases: [(&str, &str); 6] = [
        ("not json at all", "scene file: not a JSON object: expected '{' at byte 0 ("),
        ("{\"finger\":\"index\",", "scene file: not a JSON object: "),
        ("{}", "scene file: has none of a scene's fields ("),
        ("{\"colour\":\"red\"}", "scene file: has none of a scene's fields ("),
        ("{\"format\":\"png\",\"finger\":\"ring\"}", "format \"png\": not a Finger IK scene ("),
        (&long, "scene file: "),
    ];
    for (text, starts) in cases {
        let problems = SharedScene::open_file(text).expect_err(text.get(..30).unwrap_or(text));
        assert!(problems.iter().any(|n| n.message.starts_with(starts)), "{text:.40}: {problems:?}");
        for n in &problems {
            assert!(n.refused && n.message.contains('(') && n.message.contains(')'), "{n:?} has a hint");
            assert!(!n.message.contains("default"), "{n:?}: nothing of a refused file is used, no default either");
        }
    }
    assert!(SCENE_FORMAT.starts_with("finger-ik-scene/"));
}

#[wasm_bindgen_test(unsupported = test)]
fn one_bad_field_refuses_the_file_and_names_the_field_the_rule_and_a_hint() {
    let good = saved().to_json();
    // Wrong type, out of range, reversed, unknown: (the field as the file has it, the bad one).
    let cases: [(&str, &str, &str); 6] = [
        ("\"tol\":0.01", "\"tol\":-1", "tol \"-1\": "),
        ("\"wall\":-18", "\"wall\":5", "wall \"5\": "),
        ("\"finger\":\"ring\"", "\"finger\":\"toe\"", "finger \"toe\": "),
        ("\"iter\":10000", "\"iter\":0", "iter \"0\": "),
        ("\"target\":[25,-10]", "\"target\":[25]", "target \"25\": needs 2 comma-separated numbers"),
        ("\"solid\":true", "\"solid\":true,\"colour\":1", "\"colour\": not a scene field"),
    ];
    for (field, bad, starts) in cases {
        assert!(good.contains(field), "{good} has {field}");
        let broken = good.replacen(field, bad, 1);
        let problems = SharedScene::open_file(&broken).expect_err(bad);
        assert_eq!(problems.len(), 1, "{bad}: {problems:?}");
        let message = &problems[0].message;
        assert!(message.starts_with(starts), "{bad}: {message}");
        assert!(message.contains('(') && message.contains(')'), "{message} has a hint");
        assert!(!message.contains("default"), "{message}");
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn a_refused_file_leaves_the_state_as_it_was() {
    // What the page does with a file (app/share.rs): load it only when it opens.
    let mut state = AppState::default();
    state.apply(Action::SelectFinger(Finger::Little));
    state.apply(Action::SetTarget([18.0, -25.0]));
    let before = state.clone();
    for text in ["garbage", "{\"tol\":\"NaN\"}", "{\"finger\":\"ring\",\"wall\":1e999}"] {
        if let Ok(scene) = SharedScene::open_file(text) {
            state.apply(Action::LoadShared(scene));
        }
        assert_eq!(state, before, "{text}");
    }
}
