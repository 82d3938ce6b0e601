//! `finger slide`: the fingertip along the wall, by the report's waypoints or truly.

use clap::{Args, ValueEnum};
use finger_ik::analysis::solid::CleanWorkspace;
use finger_ik::analysis::wall::touch_intervals_without_penetration;
use finger_ik::kinematics::{
    CartesianOptions, CartesianRun, Chain, Departure, Model, REPORT_MAX_ITERATIONS, REPORT_TOLERANCE, REPORT_WALL_Y,
    ReportOptions, SlideFailure, Variables, WaypointRun, slide_cartesian, slide_waypoints,
};
use finger_ik::syntax::parse_points;
use nalgebra::Point2;
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angles, joints, number, xy};
use crate::ik::reason_json;

/// The report's start pose for the sequence: its run (1) result at (12, −18).
const REPORT_START: [f64; 2] = [-0.1439013, -2.03578803];
/// The report's targets.
const REPORT_TARGETS: &str = "13,-18 14,-18 15,-18 16,-18 17,-18 18,-18";

#[derive(Clone, Copy, ValueEnum)]
pub enum ModeArg {
    /// The report's sequence: each target solved by its iterative solver, warm-started.
    Waypoints,
    /// True sliding: the straight path along the wall in small exact steps.
    Cartesian,
}

#[derive(Args)]
pub struct SlideArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// How to move: the report's waypoints, or true sliding.
    #[arg(long, value_enum, default_value = "waypoints")]
    pub mode: ModeArg,
    /// Start pose, the model's variables (coupled: θM,θP). Default: the report's
    /// (−0.1439013, −2.03578803), with θD = 2/3·θP in the free model.
    #[arg(long, value_parser = angles, allow_hyphen_values = true)]
    pub start: Option<Angles>,
    /// Targets x,y in mm separated by spaces, e.g. "13,-18 14,-18".
    #[arg(long, allow_hyphen_values = true, default_value = REPORT_TARGETS)]
    pub targets: String,
    /// The wall line y = h (mm).
    #[arg(long = "wall-y", value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_WALL_Y)]
    pub wall_y: f64,
    /// Cartesian mode: the longest path step (mm).
    #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = 0.1)]
    pub step: f64,
    /// Cartesian mode: the largest joint change per step (rad). Default: 0.5 rad per mm of step.
    #[arg(long = "max-jump", value_parser = number, allow_hyphen_values = true)]
    pub max_jump: Option<f64>,
    /// Waypoints mode: the report solver's tolerance (mm).
    #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_TOLERANCE)]
    pub tol: f64,
    /// Waypoints mode: the report solver's iteration cap.
    #[arg(long = "max-iter", default_value_t = REPORT_MAX_ITERATIONS)]
    pub max_iter: u64,
    /// The wall is solid: also report where along the path no clean pose (no joint inside the
    /// wall) puts the tip ("no_clean_pose": the stretches, in mm along the path and as points).
    #[arg(long = "solid-wall")]
    pub solid_wall: bool,
}

/// The stretches of the path through `points` where no clean pose reaches the tip: each as
/// (distance along the path from, to) in mm, with its end points. Membership is exact; each
/// stretch's ends are found by bisection to 10⁻⁹ mm between samples 0.01 mm apart.
fn unclean_stretches(clean: &CleanWorkspace, points: &[Point2<f64>]) -> Vec<(f64, f64, Point2<f64>, Point2<f64>)> {
    let mut out = Vec::new();
    let mut open: Option<(f64, Point2<f64>)> = None;
    let mut along = 0.0;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let length = (b - a).norm();
        let n = ((length / 0.01).ceil() as usize).max(1);
        let at = |t: f64| a + (b - a) * t;
        let edge = |mut inside: f64, mut outside: f64, want_clean: bool| {
            for _ in 0..60 {
                let mid = 0.5 * (inside + outside);
                if clean.contains(at(mid)) == want_clean { inside = mid } else { outside = mid }
            }
            inside
        };
        let mut prev: Option<(f64, bool)> = None;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let ok = clean.contains(at(t));
            match (prev, ok, open) {
                (None, false, None) => open = Some((along, a)),
                (Some((tp, true)), false, None) => {
                    let t0 = edge(t, tp, false);
                    open = Some((along + t0 * length, at(t0)));
                }
                (Some((tp, false)), true, Some((s, sp))) => {
                    let t1 = edge(tp, t, false);
                    out.push((s, along + t1 * length, sp, at(t1)));
                    open = None;
                }
                _ => {}
            }
            prev = Some((t, ok));
        }
        along += length;
    }
    if let (Some((s, sp)), Some(&last)) = (open, points.last()) {
        out.push((s, along, sp, last));
    }
    out
}

fn solid_report(
    chain: &Chain,
    args: &SlideArgs,
    path: &[Point2<f64>],
    out: &mut serde_json::Map<String, Value>,
) -> Result<String, String> {
    let clean = CleanWorkspace::new(chain, args.wall_y).map_err(|e| format!("--wall-y: {e}"))?;
    let stretches = unclean_stretches(&clean, path);
    let clean_touch = touch_intervals_without_penetration(chain, args.wall_y).map_err(|e| e.to_string())?;
    out.insert(
        "no_clean_pose".into(),
        Value::Array(
            stretches
                .iter()
                .map(|(s0, s1, p0, p1)| json!({"from_mm": s0, "to_mm": s1, "from": xy(*p0), "to": xy(*p1), "length_mm": s1 - s0}))
                .collect(),
        ),
    );
    out.insert("clean_touch".into(), json!(clean_touch));
    let total: f64 = path.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    let missing: f64 = stretches.iter().map(|s| s.1 - s.0).sum();
    let mut text = format!(
        "\nsolid wall y = {} mm: the tip touches the wall with no joint inside it only on {}\n",
        args.wall_y,
        if clean_touch.is_empty() {
            "no part of it".to_string()
        } else {
            clean_touch.iter().map(|i| format!("x ∈ [{:.4}, {:.4}] mm", i[0], i[1])).collect::<Vec<_>>().join(", ")
        }
    );
    if stretches.is_empty() {
        text += "every point of the path has a clean pose";
    } else {
        text += &format!(
            "{missing:.4} of {total:.4} mm of the path have no clean pose (the finger must enter the object):"
        );
        for (s0, s1, p0, p1) in &stretches {
            text += &format!(
                "\n  from ({:.4}, {:.4}) to ({:.4}, {:.4}) mm ({s0:.4}–{s1:.4} mm along the path)",
                p0.x, p0.y, p1.x, p1.y
            );
        }
    }
    Ok(text)
}

pub fn run(args: &SlideArgs) -> Output {
    let chain = args.chain.build()?;
    let start = match &args.start {
        Some(Angles(values)) => chain.variables_from(values, "--start").map_err(|e| e.to_string())?,
        None => default_start(&chain)?,
    };
    let targets: Vec<Point2<f64>> = parse_points(&args.targets, "--targets")
        .map_err(|e| e.to_string())?
        .into_iter()
        .map(|[x, y]| Point2::new(x, y))
        .collect();
    let mut out = args.chain.describe(&chain);
    out.insert("wall_y".into(), json!(args.wall_y));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    out.insert("targets".into(), Value::Array(targets.iter().map(|t| xy(*t)).collect()));
    // The path the tip is asked to follow: from the start's tip through the targets.
    let mut path = vec![chain.tip(&chain.joint_angles(&start))];
    path.extend(targets.iter().copied());
    let solid = |out: &mut serde_json::Map<String, Value>| {
        if args.solid_wall { solid_report(&chain, args, &path, out) } else { Ok(String::new()) }
    };
    match args.mode {
        ModeArg::Waypoints => {
            let options = ReportOptions { tolerance: args.tol, max_iterations: args.max_iter };
            let run = slide_waypoints(&chain, &start, &targets, args.wall_y, &options).map_err(|e| e.to_string())?;
            out.insert("mode".into(), json!("waypoints"));
            waypoints_json(&chain, &run, &mut out);
            let wall = solid(&mut out)?;
            Ok((Value::Object(out), waypoints_text(&chain, &run) + &wall))
        }
        ModeArg::Cartesian => {
            let mut options = CartesianOptions::with_step(args.wall_y, args.step);
            if let Some(bound) = args.max_jump {
                options.max_joint_jump = bound;
            }
            let run = slide_cartesian(&chain, &start, &targets, &options).map_err(|e| e.to_string())?;
            out.insert("mode".into(), json!("cartesian"));
            out.insert("step".into(), json!(options.step));
            out.insert("max_jump_allowed".into(), json!(options.max_joint_jump));
            cartesian_json(&chain, &run, &mut out);
            let wall = solid(&mut out)?;
            Ok((Value::Object(out), cartesian_text(&chain, &run, &options) + &wall))
        }
    }
}

fn default_start(chain: &Chain) -> Result<Variables, String> {
    let [tm, tp] = REPORT_START;
    match (chain.model(), chain.joint_count()) {
        (Model::Coupled { .. }, _) => Ok(Variables::new(tm, tp, 0.0)),
        (Model::Free, 3) => Ok(Variables::new(tm, tp, 2.0 / 3.0 * tp)),
        _ => {
            Err("--start: the thumb has no default start pose (give --start=θM,θI, e.g. --start=-20deg,-30deg)".into())
        }
    }
}

fn departure_json(d: &Departure) -> Value {
    json!({"distance": d.distance, "step": d.step, "iterate": d.iterate, "tip": xy(d.tip)})
}

fn waypoints_json(chain: &Chain, run: &WaypointRun, out: &mut serde_json::Map<String, Value>) {
    let steps = run
        .steps
        .iter()
        .map(|s| {
            let iterates: Vec<Value> =
                s.solution.trace.iter().map(|it| json!({"q": joints(chain, &it.q), "tip": xy(it.tip)})).collect();
            json!({
                "target": xy(s.target),
                "status": s.solution.status.name(),
                "iterations": s.solution.iterations,
                "q": joints(chain, &s.solution.q),
                "tip": xy(s.solution.tip),
                "residual": s.solution.residual,
                "iterates": iterates,
            })
        })
        .collect();
    out.insert("steps".into(), Value::Array(steps));
    out.insert("max_departure".into(), departure_json(&run.departure));
    out.insert("joint_path_departure".into(), departure_json(&run.joint_path_departure));
    out.insert("overshoot".into(), departure_json(&run.overshoot));
}

fn failure_json(f: &SlideFailure) -> Value {
    let mut v = match *f {
        SlideFailure::LeavesReachableSet { x, reason } => json!({"x": x, "reason": reason_json(&reason)}),
        SlideFailure::BranchFlip { x, jump, bound } => {
            json!({"x": x, "jump": if jump.is_finite() { json!(jump) } else { Value::Null }, "bound": bound})
        }
    };
    v["kind"] = json!(f.name());
    v["message"] = json!(f.to_string());
    v
}

/// The step with the largest wall error.
fn worst_wall_step(run: &CartesianRun) -> usize {
    run.steps.iter().enumerate().max_by(|a, b| a.1.wall_error.total_cmp(&b.1.wall_error)).map_or(0, |(i, _)| i)
}

fn cartesian_json(chain: &Chain, run: &CartesianRun, out: &mut serde_json::Map<String, Value>) {
    let steps = run
        .steps
        .iter()
        .map(|s| {
            json!({
                "point": xy(s.point),
                "q": joints(chain, &s.q),
                "tip": xy(s.tip),
                "tip_angle": s.tip_angle,
                "wall_error": s.wall_error,
                "joint_jump": s.joint_jump,
            })
        })
        .collect();
    out.insert("status".into(), json!(if run.failure.is_none() { "completed" } else { "failed" }));
    out.insert("steps".into(), Value::Array(steps));
    let worst = worst_wall_step(run);
    let tip = run.steps.get(worst).map_or(Value::Null, |s| xy(s.tip));
    out.insert("max_departure".into(), json!({"distance": run.max_wall_error, "step": worst, "tip": tip}));
    out.insert("max_path_error".into(), json!(run.max_path_error));
    out.insert("max_joint_jump".into(), json!({"rad": run.max_joint_jump.0, "step": run.max_joint_jump.1}));
    if let Some(f) = &run.failure {
        out.insert("failure".into(), failure_json(f));
    }
}

fn angles_deg(chain: &Chain, q: &nalgebra::Vector3<f64>) -> String {
    q.as_slice()[..chain.joint_count()]
        .iter()
        .map(|a| format!("{:+9.3}°", a.to_degrees()))
        .collect::<Vec<_>>()
        .join(" ")
}

fn waypoints_text(chain: &Chain, run: &WaypointRun) -> String {
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count()).join(" ");
    let mut text = format!(
        "the report's waypoints along the wall y = {} mm (each target solved from the previous result)\n",
        run.wall_y
    );
    text += &format!(
        "{:>4} {:>4}  {:>11} {:>11} {:>10}   joints ({names})\n",
        "step", "pass", "tip x (mm)", "tip y (mm)", "|y-h| (mm)"
    );
    for (s, step) in run.steps.iter().enumerate() {
        for (i, it) in step.solution.trace.iter().enumerate() {
            text += &format!(
                "{s:>4} {i:>4}  {:>11.6} {:>11.6} {:>10.6}   {}\n",
                it.tip.x,
                it.tip.y,
                (it.tip.y - run.wall_y).abs(),
                angles_deg(chain, &it.q)
            );
        }
        text += &format!(
            "        → target ({}, {}): {} after {} iterations, residual {:.6} mm\n",
            step.target.x,
            step.target.y,
            step.solution.status.name(),
            step.solution.iterations,
            step.solution.residual
        );
    }
    let d = &run.departure;
    let o = &run.overshoot;
    let side = if d.tip.y > run.wall_y {
        "above the wall: the tip lifts off the object"
    } else {
        "below the wall: inside the object"
    };
    text += &format!(
        "largest departure from the wall: {:.6} mm, at step {} pass {} (tip ({:.6}, {:.6}) mm, {side})\n",
        d.distance, d.step, d.iterate, d.tip.x, d.tip.y
    );
    text += &format!("largest overshoot past a target: {:.6} mm, at step {} pass {}\n", o.distance, o.step, o.iterate);
    let j = &run.joint_path_departure;
    text + &format!(
        "with the joints moving linearly between passes the tip departs up to {:.6} mm (step {} pass {})",
        j.distance, j.step, j.iterate
    )
}

fn cartesian_text(chain: &Chain, run: &CartesianRun, options: &CartesianOptions) -> String {
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count()).join(" ");
    let mut text = format!(
        "true sliding along the wall y = {} mm in steps of at most {} mm (joint jump allowed {:.3}°)\n",
        run.wall_y,
        options.step,
        options.max_joint_jump.to_degrees()
    );
    text += &format!(
        "{:>5}  {:>11} {:>11} {:>10} {:>9}   joints ({names})\n",
        "step", "tip x (mm)", "tip y (mm)", "|y-h| (mm)", "jump"
    );
    let n = run.steps.len();
    for (i, s) in run.steps.iter().enumerate() {
        if n <= 40 || i < 10 || i + 10 >= n || i % 10 == 0 {
            text += &format!(
                "{i:>5}  {:>11.6} {:>11.6} {:>10.1e} {:>8.3}°   {}\n",
                s.tip.x,
                s.tip.y,
                s.wall_error,
                s.joint_jump.to_degrees(),
                angles_deg(chain, &s.q)
            );
        } else if i % 10 == 1 {
            text += "  …\n";
        }
    }
    text += &format!(
        "{} steps; largest departure from the wall {:.1e} mm (step {}); largest joint jump {:.4}° (step {})\n",
        n,
        run.max_wall_error,
        worst_wall_step(run),
        run.max_joint_jump.0.to_degrees(),
        run.max_joint_jump.1
    );
    match &run.failure {
        Some(f) => text + &format!("stopped: {f}"),
        None => text + "completed: every target reached along the wall",
    }
}
