//! `finger report`'s claims: verdicts that follow from independent computations here.

use std::collections::HashSet;

use finger_ik::analysis::claims::Verdict;
use finger_ik::analysis::report::{all_claims, fk_claims, ik_claims};
use finger_ik::kinematics::{Chain, Finger, JointAngles, Model};
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test(unsupported = test)]
fn the_reports_expanded_rotation_is_wrong_and_its_tip_right() {
    // Independently: the rotation of a planar chain is by the sum of its angles.
    let free = Chain::finger(Finger::Index, Model::Free).expect("catalogue");
    let q = JointAngles::new(0.3, -0.8, -0.6);
    let t = free.chain_transform(&q);
    assert!((t[(0, 0)] - (q.x + q.y + q.z).cos()).abs() < 1e-12);
    let claims = fk_claims();
    let verdict = |id: &str| claims.iter().find(|c| c.id == id).map(|c| c.verdict);
    assert_eq!(verdict("fk.transform_rotation"), Some(Verdict::Wrong));
    assert_eq!(verdict("fk.transform_tip"), Some(Verdict::Right));
    // 78·cos(π/6) = 67.5500…: the report's 67.54 is a truncation, within its tolerance.
    assert_eq!(verdict("fk.start_tip"), Some(Verdict::RightUpToRounding));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_reports_ik_runs_are_reproduced() {
    let claims = ik_claims().expect("valid");
    assert_eq!(claims.len(), 3);
    for c in &claims {
        assert_eq!(c.verdict, Verdict::Right, "{}: {}", c.id, c.exact);
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn every_claim_is_complete_and_named_once() {
    let claims = all_claims().expect("valid");
    let ids: HashSet<&str> = claims.iter().map(|c| c.id).collect();
    assert_eq!(ids.len(), claims.len(), "claim ids are unique");
    for c in &claims {
        for text in [&c.statement, &c.report, &c.exact, &c.reason] {
            assert!(!text.is_empty() && !text.contains("NaN") && !text.contains("inf"), "{}: {text:?}", c.id);
        }
    }
    // At least one claim of each verdict the report earns: it is right, rounded, wrong, and
    // right only when limits are dropped.
    for v in [Verdict::Right, Verdict::RightUpToRounding, Verdict::Wrong, Verdict::RightOnlyUnderFewerLimits] {
        assert!(claims.iter().any(|c| c.verdict == v), "no claim judged {}", v.name());
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_reports_inner_radius_and_downward_reach_are_wrong() {
    use finger_ik::analysis::report::workspace_claims;
    use finger_ik::kinematics::SplitMix64;
    let free = Chain::finger(Finger::Index, Model::Free).expect("catalogue");
    // Independently: seeded sampling of the limit box finds tips closer to M than 21.47 mm.
    let mut rng = SplitMix64::new(3);
    let limits = free.limits().to_vec();
    let closest = (0..20_000)
        .map(|_| {
            let q = JointAngles::new(
                rng.uniform(limits[0].min, limits[0].max),
                rng.uniform(limits[1].min, limits[1].max),
                rng.uniform(limits[2].min, limits[2].max),
            );
            free.tip(&q).coords.norm()
        })
        .fold(f64::INFINITY, f64::min);
    assert!(closest < 21.0, "closest sampled tip {closest}");
    // The report's own pose for the lowest tip, by FK: far below −50.33.
    let y = free.tip(&JointAngles::new(-std::f64::consts::PI / 3.0, -std::f64::consts::PI / 6.0, 0.0)).y;
    assert!((y - (-34.4678 - 38.2)).abs() < 1e-3, "{y}");
    let claims = workspace_claims().expect("valid");
    let verdict = |id: &str| claims.iter().find(|c| c.id == id).map(|c| c.verdict);
    assert_eq!(verdict("workspace.r_min"), Some(Verdict::Wrong));
    assert_eq!(verdict("workspace.y_min"), Some(Verdict::Wrong));
    assert_eq!(verdict("workspace.r_max"), Some(Verdict::Right));
    assert_eq!(verdict("workspace.x_max"), Some(Verdict::Right));
}

#[wasm_bindgen_test(unsupported = test)]
fn the_coupled_dip_range_is_judged_from_its_printed_decimals() {
    use std::f64::consts::PI;
    // Independently: θD = 2/3·θP over θP ∈ [−2π/3, 0] ends at −4π/9 = −1.396263…, which rounds
    // to the −1.3963 the claim shows; the verdict compares those digits with the computed end.
    let lo = 2.0 / 3.0 * (-2.0 * PI / 3.0);
    assert!((lo - (-1.3963)).abs() < 0.5e-4, "{lo}");
    let claims = fk_claims();
    let claim = claims.iter().find(|c| c.id == "coupled.dip_range").expect("claimed");
    assert_eq!(claim.verdict, Verdict::Right, "{}", claim.exact);
    // The exact end with two digits more than the report's, and one minus sign (U+2212).
    assert_eq!(claim.exact, format!("[{}, 0.00] rad", format!("{lo:.6}").replace('-', "−")));
    assert!(claim.report.contains("−1.3963"), "{}", claim.report);
}
