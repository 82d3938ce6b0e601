//! The solid wall on the command line: `--wall-y`, `"inside_wall"` on every outcome,
//! `--solid-wall` with `--solver dls` and `closed` (statuses, `"nearest"`, `"q"`), batches,
//! `finger workspace --solid-wall` and `finger slide --solid-wall` (native only). Expected
//! values come from forward kinematics written out here.
#![cfg(not(target_arch = "wasm32"))]
// A test that unwraps fails loudly, which is what a test should do.
#![allow(clippy::unwrap_used)]

use serde_json::Value;

use super::finger;

/// P, D, E of the coupled index finger (39.8, 22.4, 15.8 mm, θD = 2/3·θP), written out.
fn index_coupled_points(q: &Value) -> [[f64; 2]; 3] {
    let (m, p) = (q[0].as_f64().unwrap(), q[1].as_f64().unwrap());
    let d = q[2].as_f64().unwrap();
    assert!((d - 2.0 / 3.0 * p).abs() < 1e-12, "θD = 2/3·θP");
    let (a, b, c) = (m, m + p, m + p + d);
    let pp = [39.8 * a.cos(), 39.8 * a.sin()];
    let dd = [pp[0] + 22.4 * b.cos(), pp[1] + 22.4 * b.sin()];
    [pp, dd, [dd[0] + 15.8 * c.cos(), dd[1] + 15.8 * c.sin()]]
}

fn xy(v: &Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

#[test]
fn the_report_run_1_lists_d_inside_the_wall_with_its_depth() {
    let (code, json, _) = finger(&["ik", "--model", "coupled", "--target=12,-18", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(json["status"], "converged");
    let [p, d, e] = index_coupled_points(&json["q"]);
    assert!(p[1] > -18.0 && e[1] > -18.0 - 0.01 && d[1] < -18.0);
    let inside = json["inside_wall"].as_array().unwrap();
    let named: Vec<&str> = inside.iter().map(|j| j["joint"].as_str().unwrap()).collect();
    let expected: Vec<&str> =
        [("P", p), ("D", d), ("E", e)].iter().filter(|(_, pt)| pt[1] < -18.0 - 1e-9).map(|(n, _)| *n).collect();
    assert_eq!(named, expected);
    let depth = inside.iter().find(|j| j["joint"] == "D").unwrap()["depth_mm"].as_f64().unwrap();
    assert!((depth - (-18.0 - d[1])).abs() < 1e-9 && depth > 6.0, "{depth}");
    // A wall lower down: D clears it, nothing is listed.
    let (_, low, _) = finger(&["ik", "--model", "coupled", "--target=12,-18", "--wall-y=-30", "--json"]);
    assert_eq!(low["inside_wall"], Value::Array(vec![]));
}

#[test]
fn a_wall_at_or_above_m_is_refused_with_the_rule_and_a_hint() {
    for h in ["--wall-y=0", "--wall-y=5", "--wall-y=nan"] {
        let (code, _, err) =
            finger(&["ik", "--model", "coupled", "--solver", "dls", "--solid-wall", "--target=40,-18", h]);
        assert_ne!(code, 0, "{h}");
        assert!(
            err.contains("--wall-y") && (err.contains("below the MCP joint M") || err.contains("finite")),
            "{h}: {err}"
        );
    }
    let (code, _, err) = finger(&["ik", "--model", "coupled", "--solid-wall", "--target=40,-18"]);
    assert_ne!(code, 0);
    assert!(err.contains("--solid-wall") && err.contains("--solver dls"), "{err}");
}

#[test]
fn the_solid_dls_and_closed_form_block_run_1_on_d_and_go_to_a_clean_point() {
    for solver in ["dls", "closed"] {
        let (code, json, err) =
            finger(&["ik", "--model", "coupled", "--solver", solver, "--solid-wall", "--target=12,-18", "--json"]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(json["status"], "blocked_by_wall", "{solver}");
        assert_eq!(json["blocked_by"]["joint"], "D", "{solver}");
        let pts = index_coupled_points(&json["q"]);
        assert!(pts.iter().all(|p| p[1] >= -18.0 - 1e-9), "{solver}: the returned pose is clean: {pts:?}");
        let nearest = xy(&json["nearest"]);
        assert!(
            (nearest[0] - pts[2][0]).abs() < 1e-9 && (nearest[1] - pts[2][1]).abs() < 1e-9,
            "{solver}: nearest is q's tip"
        );
        assert_eq!(json["inside_wall"], Value::Array(vec![]));
        // The nearest clean point is nearer than the clean wall's own end (17.683, -18).
        let d = ((nearest[0] - 12.0).powi(2) + (nearest[1] + 18.0).powi(2)).sqrt();
        assert!(d < 5.7, "{solver}: {d}");
    }
}

#[test]
fn clean_targets_converge_cleanly_and_the_other_statuses_name_the_nearest_clean_point() {
    for solver in ["dls", "closed"] {
        let (_, json, _) =
            finger(&["ik", "--model", "coupled", "--solver", solver, "--solid-wall", "--target=40,-18", "--json"]);
        assert_eq!(json["status"], "converged", "{solver}");
        let pts = index_coupled_points(&json["q"]);
        assert!(pts.iter().all(|p| p[1] >= -18.0 - 1e-9), "{solver}: {pts:?}");
        assert!((pts[2][0] - 40.0).abs() < 0.01 && (pts[2][1] + 18.0).abs() < 0.01, "{solver}: {pts:?}");
        assert!(json.get("nearest").is_none(), "{solver}");

        let (_, inside, _) =
            finger(&["ik", "--model", "coupled", "--solver", solver, "--solid-wall", "--target=40,-30", "--json"]);
        assert_eq!(inside["status"], "target_inside_wall", "{solver}");
        // Straight above, on the wall: (40, -18) is clean, so it is the nearest clean point.
        let n = xy(&inside["nearest"]);
        assert!((n[0] - 40.0).abs() < 0.01 && (n[1] + 18.0).abs() < 0.01, "{solver}: {n:?}");
        let pts = index_coupled_points(&inside["q"]);
        assert!((pts[2][0] - n[0]).abs() < 1e-9 && (pts[2][1] - n[1]).abs() < 1e-9);

        let (_, far, _) =
            finger(&["ik", "--model", "coupled", "--solver", solver, "--solid-wall", "--target=95,0", "--json"]);
        assert_eq!(far["status"], "out_of_reach", "{solver}");
        // Straight out along +x: the straight finger's tip (78, 0), 17 mm away, is clean and
        // nearest (along the reach circle the distance is flat: compare distances).
        let n = xy(&far["nearest"]);
        let d = ((n[0] - 95.0).powi(2) + n[1].powi(2)).sqrt();
        assert!((d - 17.0).abs() < 0.01 && (n[0].hypot(n[1]) - 78.0).abs() < 1e-3, "{solver}: {n:?}");
    }
}

#[test]
fn a_batch_with_the_wall_solid_gives_each_result_its_status_and_nearest_point() {
    let path = std::env::temp_dir().join(format!("finger-ik-{}-solid.json", std::process::id()));
    std::fs::write(&path, "[[12,-18],[40,-18],[40,-30],[95,0]]").unwrap();
    let file = path.to_str().unwrap();
    let (code, json, err) =
        finger(&["ik", "--model", "coupled", "--solver", "dls", "--solid-wall", "--targets-file", file, "--json"]);
    assert_eq!(code, 0, "{err}");
    let statuses: Vec<&str> =
        json["results"].as_array().unwrap().iter().map(|r| r["status"].as_str().unwrap()).collect();
    assert_eq!(statuses, ["blocked_by_wall", "converged", "target_inside_wall", "out_of_reach"]);
    for r in json["results"].as_array().unwrap() {
        assert_eq!(r["inside_wall"], Value::Array(vec![]));
        assert_eq!(r.get("nearest").is_some(), r["status"] != "converged");
    }
    assert_eq!(json["converged"], 1);
}

#[test]
fn the_clean_workspace_is_smaller_and_its_lowest_points_lie_on_the_wall() {
    let (code, json, err) = finger(&["workspace", "--model", "coupled", "--solid-wall", "--json"]);
    assert_eq!(code, 0, "{err}");
    let (area, clean) = (json["area"].as_f64().unwrap(), json["clean_area_mm2"].as_f64().unwrap());
    assert!(clean > 0.2 * area && clean < 0.6 * area, "{clean} of {area}");
    let x = &json["clean_extremes"];
    assert!((x["y_min"].as_f64().unwrap() + 18.0).abs() < 1e-6);
    // The straight finger at the MCP limit, (78·cos 60°, 78·sin 60°), and straight out, 78.
    assert!((x["y_max"].as_f64().unwrap() - 78.0 * (std::f64::consts::PI / 3.0).sin()).abs() < 1e-3);
    assert!((x["r_max"].as_f64().unwrap() - 78.0).abs() < 1e-3);
    assert!(json["clean_closure_gap"].as_f64().unwrap() < 1e-4);
    // A lower wall leaves more room.
    let (_, lower, _) = finger(&["workspace", "--model", "coupled", "--solid-wall", "--wall-y=-40", "--json"]);
    assert!(lower["clean_area_mm2"].as_f64().unwrap() > clean);
}

#[test]
fn the_report_wall_path_has_no_clean_pose_until_x_17_68() {
    let (code, json, err) = finger(&["slide", "--model", "coupled", "--solid-wall", "--json"]);
    assert_eq!(code, 0, "{err}");
    let stretches = json["no_clean_pose"].as_array().unwrap();
    assert_eq!(stretches.len(), 1, "{stretches:?}");
    let to = xy(&stretches[0]["to"]);
    // Where D reaches the wall as the tip does: the coupled finger's clean touch starts there.
    assert!(to[0] > 17.6 && to[0] < 17.8 && (to[1] + 18.0).abs() < 1e-6, "{to:?}");
    let from = xy(&stretches[0]["from"]);
    assert!(from[0] < 12.01, "{from:?}");
}
