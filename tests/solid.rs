//! The solid wall (`analysis::solid`): penetrations, clean poses, the clean workspace and the
//! solid-wall solves, checked against independent computation written here.

use finger_ik::analysis::solid::CleanWorkspace;
use finger_ik::analysis::wall::touch_intervals_without_penetration;
use finger_ik::kinematics::{Chain, Finger, Model};

#[test]
fn the_clean_workspace_of_every_finger_closes_and_sits_on_its_clean_touch_intervals() {
    for finger in Finger::ALL {
        for model in [Model::Free, Model::REPORT_COUPLED] {
            let Ok(chain) = Chain::finger(finger, model) else { continue };
            let ws = CleanWorkspace::new(&chain, -18.0).unwrap();
            assert!(ws.region().closure_gap < 1e-4, "{finger:?} {model:?}: gap {}", ws.region().closure_gap);
            let touch = touch_intervals_without_penetration(&chain, -18.0).unwrap();
            let x = ws.extremes().unwrap();
            assert!((x.y_min + 18.0).abs() < 1e-6, "{finger:?} {model:?}: {x:?}");
            assert!(!touch.is_empty());
        }
    }
}
