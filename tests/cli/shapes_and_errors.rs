//! The `finger` command line: JSON shapes, number syntax, and readable failures (native only).
#![cfg(not(target_arch = "wasm32"))]

use std::process::{Command, Output};

use serde_json::Value;

fn finger(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_finger")).args(args).output().expect("the finger binary runs")
}

fn json(args: &[&str]) -> Value {
    let out = finger(args);
    assert!(out.status.success(), "finger {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("--json prints one JSON object")
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn fk_json_has_the_documented_shape_and_the_report_numbers() {
    let v = json(&["fk", "--finger", "index", "--model", "coupled", "--q=-0.1439013,-2.03578803", "--json"]);
    assert_eq!(v["finger"], "index");
    assert_eq!(v["model"], "coupled");
    let q = numbers(&v["q"]);
    assert_eq!(q.len(), 3, "the coupled model reports the derived θD too");
    assert!(close(q[2], 2.0 / 3.0 * q[1], 1e-12));
    let joints = v["joints"].as_array().expect("joints");
    assert_eq!(joints.len(), 4, "M, P, D, E");
    assert_eq!(numbers(&joints[0]), vec![0.0, 0.0]);
    let tip = numbers(&v["tip"]);
    assert!(close(tip[0], 11.9951411, 1e-6) && close(tip[1], -17.99765616, 1e-6), "{tip:?}");
    assert_eq!(numbers(&joints[3]), tip);
    let phi = v["tip_angle"].as_f64().expect("tip_angle");
    assert!(close(phi, q[0] + q[1] + q[2], 1e-12));
}

#[test]
fn fk_of_the_thumb_lists_three_points() {
    let v = json(&["fk", "--finger", "thumb", "--q", "0,-90deg", "--json"]);
    assert_eq!(v["joints"].as_array().map(Vec::len), Some(3));
    let tip = numbers(&v["tip"]);
    // Proximal along +x (31.6 mm), distal straight down (21.7 mm).
    assert!(close(tip[0], 31.6, 1e-12) && close(tip[1], -21.7, 1e-12), "{tip:?}");
}

#[test]
fn ik_prints_run_1_of_the_report() {
    let v = json(&[
        "ik",
        "--finger",
        "index",
        "--model",
        "coupled",
        "--solver",
        "report",
        "--start=-0.5235987755982988,0",
        "--target=12,-18",
        "--tol",
        "0.01",
        "--max-iter",
        "10000",
        "--json",
    ]);
    assert_eq!(v["status"], "converged");
    assert_eq!(v["iterations"], 5);
    let q = numbers(&v["q"]);
    assert!(close(q[0], -0.1439013, 1e-6) && close(q[1], -2.03578803, 1e-6), "{q:?}");
    let tip = numbers(&v["tip"]);
    assert!(close(tip[0], 11.9951411, 1e-6) && close(tip[1], -17.99765616, 1e-6));
    let trace = v["trace"].as_array().expect("trace");
    assert_eq!(trace.len(), 6);
    for key in ["q", "tip", "error"] {
        assert!(trace[0].get(key).is_some(), "trace entries carry {key}");
    }
    assert!(v["residual"].as_f64().expect("residual") < 0.01);
}

#[test]
fn ik_prints_run_2_of_the_report_with_degrees_and_a_spaced_negative_start() {
    let v = json(&["ik", "--model", "coupled", "--start", "-30deg,-45deg", "--target", "7,-6", "--json"]);
    assert_eq!(v["status"], "iteration_limit");
    assert_eq!(v["iterations"], 10_000);
    let tip = numbers(&v["tip"]);
    assert!(close(tip[0], -5.24364121, 1e-6) && close(tip[1], -18.90784857, 1e-6), "{tip:?}");
}

#[test]
fn ik_without_json_prints_a_readable_table() {
    let out = finger(&["ik", "--model", "coupled", "--target=12,-18"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("converged after 5 iterations"), "{text}");
    assert!(text.contains("tip x (mm)"), "{text}");
}

#[test]
fn bad_input_exits_2_with_a_message_naming_input_rule_and_hint() {
    let cases: [(&[&str], &str); 6] = [
        (
            &["ik", "--model", "coupled", "--start=-30deg", "--target=1,2"],
            "--start: 1 values given, this model needs 2 (θM,θP)",
        ),
        (&["ik", "--target=nan,2"], "point \"nan\": must be a finite number"),
        (&["ik", "--target=12"], "needs exactly two numbers x,y in mm, got 1"),
        (&["ik", "--target=12,-18", "--tol", "0"], "tolerance 0 mm: it must be a finite distance above 0 mm"),
        (&["fk", "--lengths", "39.8,-1,15.8", "--q", "0,0,0"], "intermediate phalanx length -1 mm"),
        (&["fk", "--finger", "thumb", "--model", "coupled", "--q", "0,0"], "the thumb has none (use the free model)"),
    ];
    for (args, expected) in cases {
        let out = finger(args);
        assert_eq!(out.status.code(), Some(2), "finger {args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(expected), "finger {args:?}: {stderr}");
    }
}

#[test]
fn bad_input_with_json_also_prints_an_error_object() {
    let out = finger(&["ik", "--target=12,-18", "--max-iter", "0", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    let v: Value = serde_json::from_slice(&out.stdout).expect("an error object");
    assert!(v["error"].as_str().is_some_and(|m| m.contains("at least 1 iteration")), "{v}");
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["fk", "ik", "statics"] {
        let out = finger(&[sub, "--help"]);
        assert!(out.status.success(), "finger {sub} --help");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("--finger") && text.contains("--json"), "{text}");
    }
}

#[test]
fn report_lists_every_claim_with_a_verdict_and_every_finger() {
    let v = json(&["report", "--json"]);
    let claims = v["claims"].as_array().expect("claims");
    assert!(claims.len() >= 10, "{} claims", claims.len());
    let verdicts = ["right", "right_up_to_rounding", "wrong", "right_only_under_fewer_limits"];
    for c in claims {
        assert!(verdicts.contains(&c["verdict"].as_str().unwrap_or("")), "{c}");
        for key in ["id", "statement", "report", "exact", "reason"] {
            assert!(c[key].as_str().is_some_and(|s| !s.is_empty()), "{key} in {c}");
        }
    }
    // Four fingers in both models, the thumb in the free one.
    assert_eq!(v["fingers"].as_array().map(Vec::len), Some(9));
}
