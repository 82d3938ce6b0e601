//! The `finger ik` command line: solver choice, diagnosis and nearest point in JSON, batch
//! mode from a targets file with readable errors, and the weakness measurement (native only).
#![cfg(not(target_arch = "wasm32"))]

use std::path::PathBuf;

use finger_ik::kinematics::{Chain, Finger, Model, report_weakness};
use serde_json::Value;

use super::finger;

fn temp_file(name: &str, text: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("finger-ik-{}-{name}", std::process::id()));
    std::fs::write(&path, text).expect("temp dir is writable");
    path
}

/// The tip of the coupled index finger, written out: 39.8, 22.4, 15.8 mm, θD = 2/3·θP.
fn index_coupled_tip(m: f64, p: f64) -> [f64; 2] {
    let (a, b, c) = (m, m + p, m + p + 2.0 / 3.0 * p);
    [39.8 * a.cos() + 22.4 * b.cos() + 15.8 * c.cos(), 39.8 * a.sin() + 22.4 * b.sin() + 15.8 * c.sin()]
}

#[test]
fn dls_out_of_reach_prints_nearest_and_diagnosis() {
    let (code, json, _) = finger(&["ik", "--model", "coupled", "--solver", "dls", "--target=95,0", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(json["status"], "out_of_reach");
    assert_eq!(json["diagnosis"]["name"], "outside_reach");
    let message = json["diagnosis"]["message"].as_str().unwrap_or("");
    assert!(message.contains("beyond the finger's reach r_max = 78.0 mm"), "{message}");
    let nearest = &json["nearest"];
    assert!(
        (nearest[0].as_f64().unwrap_or(0.0) - 78.0).abs() < 1e-6 && nearest[1].as_f64().unwrap_or(1.0).abs() < 1e-6
    );
}

#[test]
fn converged_runs_have_a_null_diagnosis_and_no_nearest() {
    for solver in ["report", "dls"] {
        let (code, json, _) = finger(&["ik", "--model", "coupled", "--solver", solver, "--target=12,-18", "--json"]);
        assert_eq!(code, 0);
        assert_eq!(json["status"], "converged", "{solver}");
        assert_eq!(json["diagnosis"], Value::Null);
        assert!(json.get("nearest").is_none());
    }
}

#[test]
fn report_run_2_says_held_at_mcp_and_pip_limits() {
    let (_, json, _) = finger(&["ik", "--model", "coupled", "--start=-30deg,-45deg", "--target=7,-6", "--json"]);
    assert_eq!(json["status"], "iteration_limit");
    assert_eq!(json["diagnosis"]["name"], "held_at_limit");
    let message = json["diagnosis"]["message"].as_str().unwrap_or("");
    assert!(message.contains("MCP at its lower limit") && message.contains("PIP at its lower limit"), "{message}");
}

#[test]
fn batch_mode_counts_successes_and_reports_each_target() {
    let a = index_coupled_tip(0.3, -1.0);
    let b = index_coupled_tip(-0.9, -2.0);
    let path = temp_file("ok.json", &format!("[[{},{}],[{},{}],[95,0]]", a[0], a[1], b[0], b[1]));
    let file = path.to_string_lossy().to_string();
    let (code, json, _) = finger(&["ik", "--model", "coupled", "--solver", "dls", "--targets-file", &file, "--json"]);
    assert_eq!(code, 0);
    assert_eq!(json["count"], 3);
    assert_eq!(json["converged"], 2);
    assert!(json["median_time_us"].as_f64().is_some_and(|t| t > 0.0));
    let results = json["results"].as_array().cloned().unwrap_or_default();
    assert_eq!(results.len(), 3);
    assert_eq!(results[0]["status"], "converged");
    assert_eq!(results[2]["status"], "out_of_reach");
    assert_eq!(results[2]["diagnosis"]["name"], "outside_reach");
    assert!(results[2]["nearest"].is_array());
    let _ = std::fs::remove_file(path);
}

#[test]
fn batch_mode_errors_are_readable() {
    let missing = std::env::temp_dir().join("finger-ik-no-such-file.json").to_string_lossy().to_string();
    let (code, _, err) = finger(&["ik", "--targets-file", &missing]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read it"), "{err}");
    for (name, text, expect) in [
        ("badjson", "[[1,2],", "not valid JSON"),
        ("notarray", "{\"x\":1}", "the top level is not an array"),
        ("notpair", "[[1,2],[3]]", "entry 1 is [3], not a pair"),
        ("notnumber", "[[1,\"a\"]]", "entry 0 has \"a\", not a finite number"),
        ("overflow", "[[1,1e400]]", "not valid JSON"),
    ] {
        let path = temp_file(name, text);
        let (code, _, err) = finger(&["ik", "--targets-file", &path.to_string_lossy()]);
        assert_eq!(code, 2, "{name}");
        assert!(err.contains(expect), "{name}: {err}");
        let _ = std::fs::remove_file(path);
    }
}

#[test]
fn the_weakness_measurement_is_printed() {
    let (code, json, _) =
        finger(&["ik", "--solver", "report", "--model", "coupled", "--random-targets", "40", "--seed", "3", "--json"]);
    assert_eq!(code, 0);
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("valid");
    let tally = report_weakness(&chain, 40, 3).expect("valid");
    assert_eq!(json["converged"], tally.converged);
    assert_eq!(json["failed"], tally.failed());
    assert_eq!(json["by_diagnosis"]["stuck_singular"], tally.stuck_singular);
    assert_eq!(tally.converged + tally.failed(), 40);
    let (_, dls, _) =
        finger(&["ik", "--solver", "dls", "--model", "coupled", "--random-targets", "40", "--seed", "3", "--json"]);
    assert_eq!(dls["converged"], 40, "the robust solver reaches every reachable target");
}
