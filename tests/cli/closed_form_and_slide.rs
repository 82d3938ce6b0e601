//! The `finger ik --solver closed` and `finger slide` commands, run as a user would: JSON
//! shapes, numbers recomputed from the printed data, and readable errors.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;

use super::finger;

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// The index finger's tip for joint angles, recomputed here from the catalogue lengths.
fn index_tip(q: &[Value]) -> (f64, f64) {
    let lengths = [39.8, 22.4, 15.8];
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (l, a) in lengths.iter().zip(q) {
        phi += f(a);
        x += l * phi.cos();
        y += l * phi.sin();
    }
    (x, y)
}

#[test]
fn ik_closed_prints_every_solution_in_the_report_solvers_shape() {
    let (code, v, _) = finger(&["ik", "--model", "coupled", "--solver", "closed", "--target=12,-18", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(v["status"], "converged");
    assert_eq!(v["solver"], "closed");
    let solutions = v["solutions"].as_array().expect("solutions");
    assert_eq!(solutions.len(), 1);
    let (x, y) = index_tip(v["q"].as_array().expect("q"));
    assert!((x - 12.0).abs() < 1e-9 && (y + 18.0).abs() < 1e-9, "({x}, {y})");
    assert!(f(&v["residual"]) < 1e-9);
    assert!(v.get("reason").is_none());
}

#[test]
fn ik_closed_says_why_when_unreachable() {
    let (code, v, _) = finger(&["ik", "--model", "coupled", "--solver", "closed", "--target=0,78", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(v["status"], "unreachable");
    assert_eq!(v["solutions"].as_array().map(Vec::len), Some(0));
    assert_eq!(v["reason"]["kind"], "joint_limit");
    assert_eq!(v["reason"]["joint"], "MCP");
    assert!((f(&v["reason"]["excess"]) - std::f64::consts::PI / 6.0).abs() < 1e-6);
    assert!(v["q"].is_null());
}

#[test]
fn ik_closed_free_model_needs_a_tip_angle() {
    let (code, _, stderr) = finger(&["ik", "--solver", "closed", "--target=12,-18"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("--tip-angle is required"), "{stderr}");
    let (code, v, _) = finger(&["ik", "--solver", "closed", "--target=40,-40", "--tip-angle=-90deg", "--json"]);
    assert_eq!(code, 0);
    let solutions = v["solutions"].as_array().expect("solutions");
    assert_eq!(solutions.len(), 1, "the PIP-hyperextended branch breaks the PIP limit");
    for s in solutions {
        let q = s["q"].as_array().expect("q");
        let (x, y) = index_tip(q);
        assert!((x - 40.0).abs() < 1e-9 && (y + 40.0).abs() < 1e-9);
        let phi: f64 = q.iter().map(f).sum();
        assert!((phi + std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    }
}

#[test]
fn ik_report_solver_output_is_unchanged() {
    let (code, v, _) = finger(&["ik", "--model", "coupled", "--target=12,-18", "--json"]);
    assert_eq!(code, 0);
    let mut keys: Vec<&str> = v.as_object().expect("object").keys().map(String::as_str).collect();
    keys.sort_unstable();
    let expected = [
        "coupling",
        "diagnosis",
        "finger",
        "inside_wall",
        "iterations",
        "lengths",
        "model",
        "q",
        "repeats_from",
        "residual",
        "solver",
        "start",
        "status",
        "target",
        "tip",
        "trace",
    ];
    assert_eq!(keys, expected);
    assert_eq!(v["iterations"], 5);
}

#[test]
fn slide_waypoints_departure_matches_its_printed_iterates() {
    let (code, v, _) = finger(&[
        "slide",
        "--model",
        "coupled",
        "--start=-0.1439013,-2.03578803",
        "--targets",
        "13,-18 14,-18 15,-18 16,-18 17,-18 18,-18",
        "--mode",
        "waypoints",
        "--json",
    ]);
    assert_eq!(code, 0);
    let steps = v["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 6);
    let mut largest: f64 = 0.0;
    for s in steps {
        for it in s["iterates"].as_array().expect("iterates") {
            largest = largest.max((f(&it["tip"][1]) + 18.0).abs());
        }
        assert_eq!(s["status"], "converged");
    }
    assert!((f(&v["max_departure"]["distance"]) - largest).abs() < 1e-12);
    assert!(largest > 0.01, "the iterates leave the wall: {largest}");
}

#[test]
fn slide_cartesian_stays_on_the_wall_and_fails_honestly() {
    let (code, v, _) = finger(&["slide", "--model", "coupled", "--mode", "cartesian", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(v["status"], "completed");
    let steps = v["steps"].as_array().expect("steps");
    let mut jump: f64 = 0.0;
    for pair in steps.windows(2) {
        let (a, b) = (pair[0]["q"].as_array().expect("q"), pair[1]["q"].as_array().expect("q"));
        for (x, y) in a.iter().zip(b) {
            jump = jump.max((f(x) - f(y)).abs());
        }
    }
    // The README claims the Cartesian slide stays within 2·10⁻¹⁴ mm of the wall: every printed
    // pose, through forward kinematics here, is on the wall and at its path point to 1e-9 mm,
    // and so is the printed largest departure.
    for (i, s) in steps.iter().enumerate() {
        let mut q: Vec<Value> = s["q"].as_array().expect("q").clone();
        q.truncate(3);
        let (x, y) = index_tip(&q);
        assert!((y + 18.0).abs() < 1e-9, "step {i}: tip y = {y} is off the wall");
        assert!((x - f(&s["point"][0])).abs() < 1e-9, "step {i}: tip x = {x} is not at its path point");
    }
    assert!(f(&v["max_departure"]["distance"]).abs() < 1e-9, "{}", v["max_departure"]);
    assert!((jump - f(&v["max_joint_jump"]["rad"])).abs() < 1e-12);
    assert!(jump <= f(&v["max_jump_allowed"]));
    let (code, v, _) = finger(&["slide", "--model", "coupled", "--mode", "cartesian", "--targets", "80,-18", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(v["status"], "failed");
    assert_eq!(v["failure"]["kind"], "leaves_reachable_set");
    assert_eq!(v["failure"]["reason"]["kind"], "beyond_reach");
    let (code, _, stderr) = finger(&["slide", "--mode", "cartesian", "--targets", "13,-17"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("must lie on the wall"), "{stderr}");
}
