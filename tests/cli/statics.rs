//! `finger statics`: the torques against the moment of F about each joint written out here,
//! the strongest press against the limits it must meet, the unbounded press, bad input.

use serde_json::Value;

use super::finger;
use super::moments::moments;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

const INDEX: [f64; 3] = [39.8, 22.4, 15.8];

#[test]
fn free_torques_are_the_moments_of_the_force_about_each_joint() {
    let (code, v, err) = finger(&["statics", "--q=-20deg,-60deg,-40deg", "--force=3,-10", "--json"]);
    assert_eq!(code, 0, "{err}");
    let q = [-20f64.to_radians(), -60f64.to_radians(), -40f64.to_radians()];
    let expected = moments(&INDEX, &q, [3.0, -10.0]);
    let got = numbers(&v["torques_nmm"]);
    assert_eq!(got.len(), 3);
    for (g, e) in got.iter().zip(&expected) {
        assert!((g - e).abs() < 1e-9, "{got:?} vs {expected:?}");
    }
    assert!(v.get("max_press_n").is_none(), "no press without limits or friction: {v}");
}

#[test]
fn coupled_torques_are_the_mcp_torque_and_pip_plus_k_dip() {
    let (code, v, err) = finger(&["statics", "--model", "coupled", "--q=-20deg,-60deg", "--force=0,-10", "--json"]);
    assert_eq!(code, 0, "{err}");
    let k = 2.0 / 3.0;
    let (m, p) = (-20f64.to_radians(), -60f64.to_radians());
    let tau = moments(&INDEX, &[m, p, k * p], [0.0, -10.0]);
    let got = numbers(&v["torques_nmm"]);
    assert_eq!(got.len(), 2);
    assert!((got[0] - tau[0]).abs() < 1e-9 && (got[1] - (tau[1] + k * tau[2])).abs() < 1e-9, "{got:?} vs {tau:?}");
}

/// The strongest press meets every limit, with equality on the binding joints, lies in the
/// friction cone, and is the lowest point of the polygon's part inside the cone.
#[test]
fn the_strongest_press_meets_the_limits_and_binds_where_it_says() {
    let limits = [1500.0, 700.0, 400.0];
    for (q_arg, q, mu) in [
        ("--q=-10deg,-50deg,-30deg", [-10f64, -50.0, -30.0], 0.0),
        ("--q=-10deg,-50deg,-30deg", [-10.0, -50.0, -30.0], 0.6),
        ("--q=20deg,-100deg,-80deg", [20.0, -100.0, -80.0], 1.5),
    ] {
        let q = q.map(f64::to_radians);
        let mu_arg = format!("--friction={mu}");
        let (code, v, err) = finger(&["statics", q_arg, "--max-torques=1500,700,400", &mu_arg, "--json"]);
        assert_eq!(code, 0, "{err}");
        let n = v["max_press_n"].as_f64().expect("a bounded press");
        let f = numbers(&v["max_press_force"]);
        assert!((f[1] + n).abs() < 1e-12 && f[0].abs() <= mu * n + 1e-9, "{v}");
        let tau = moments(&INDEX, &q, [f[0], f[1]]);
        let binding: Vec<&str> = v["binding"].as_array().expect("names").iter().filter_map(Value::as_str).collect();
        assert!(!binding.is_empty());
        for ((name, t), b) in ["MCP", "PIP", "DIP"].iter().zip(&tau).zip(limits) {
            assert!(t.abs() <= b * (1.0 + 1e-9), "{name}: {t} beyond {b}");
            assert_eq!(binding.contains(name), (t.abs() - b).abs() < 1e-6, "{name}: {t} vs {b}, binding {binding:?}");
        }
        let polygon: Vec<Vec<f64>> = v["polygon"].as_array().expect("vertices").iter().map(numbers).collect();
        for p in &polygon {
            let tau = moments(&INDEX, &q, [p[0], p[1]]);
            assert!(tau.iter().zip(limits).all(|(t, b)| t.abs() <= b * (1.0 + 1e-9)), "vertex {p:?}: {tau:?}");
            // A vertex inside the cone presses no harder than the strongest press.
            if p[0].abs() <= -mu * p[1] {
                assert!(-p[1] <= n + 1e-9, "vertex {p:?} presses harder than {n}");
            }
        }
    }
}

#[test]
fn a_straight_finger_in_the_cone_presses_without_bound_in_words() {
    let (code, v, err) =
        finger(&["statics", "--q=-30deg,0,0", "--max-torques=1000,1000,1000", "--friction=2", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(v["max_press_n"].is_null() && v["max_press_unbounded"] == Value::Bool(true), "{v}");
    assert!(v["max_press"].as_str().is_some_and(|s| s.starts_with("unbounded")), "{v}");
    assert!(v["polygon"].is_null());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_finger"))
        .args(["statics", "--q=-30deg,0,0", "--friction=2"])
        .output()
        .expect("the binary runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("unbounded: at this singular pose") && !text.contains("inf"), "{text}");
}

#[test]
fn statics_text_names_the_torques_with_units() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_finger"))
        .args(["statics", "--q=-20deg,-60deg,-40deg", "--force=0,-10", "--friction=0.3"])
        .output()
        .expect("the binary runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("τ at PIP:") && text.contains("N·mm") && text.contains("strongest press"), "{text}");
    assert!(text.contains("limited by") && text.contains("holdable forces: the polygon"), "{text}");
}

#[test]
fn bad_statics_input_exits_2_naming_input_rule_and_hint() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["statics", "--q=0,0,0", "--max-torques=1000,-1,1000"],
            "torque limit of joint PIP -1 N·mm: a limit must be a number from 0",
        ),
        (
            &["statics", "--q=0,0,0", "--friction=-0.2"],
            "friction μ = -0.2: the friction coefficient must be a finite number ≥ 0",
        ),
        (&["statics", "--q=0,0,0", "--force=nan,1"], "must be a finite number"),
        (&["statics", "--q=0,0,0", "--force=1"], "force \"1\": needs exactly two numbers Fx,Fy in N, got 1"),
        (&["statics", "--q=0,0,0", "--max-torques=1000,1000"], "2 torque limits given: this finger has 3 joints"),
    ];
    for (args, expected) in cases {
        let (code, _, stderr) = finger(args);
        assert_eq!(code, 2, "finger {args:?}");
        assert!(stderr.contains(expected), "finger {args:?}: {stderr}");
    }
}
