//! `finger ik`: inverse kinematics, joint angles that put the tip on a target.

use clap::{Args, ValueEnum};
use finger_ik::kinematics::{
    Chain, ClosedForm, REPORT_MAX_ITERATIONS, REPORT_TOLERANCE, ReportOptions, Solution, Unreachable, Variables,
    joint_jump,
};
use nalgebra::Point2;
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angle, angles, joints, number, point, xy};

#[derive(Clone, Copy, ValueEnum)]
pub enum SolverArg {
    /// The report's Newton step with the pseudo-inverse and a clamp.
    Report,
    /// The exact closed form: every solution inside the limits (q = the one nearest --start), or why there is none.
    Closed,
}

/// A comma-separated list of angles.
#[derive(Args)]
pub struct IkArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The solver.
    #[arg(long, value_enum, default_value = "report")]
    pub solver: SolverArg,
    /// Start pose, the model's variables (coupled: θM,θP). Default: the report's (−π/6, 0).
    #[arg(long, value_parser = angles, allow_hyphen_values = true)]
    pub start: Option<Angles>,
    /// Target x,y in mm, e.g. 12,-18.
    #[arg(long, value_parser = point, allow_hyphen_values = true)]
    pub target: [f64; 2],
    /// Stop when the tip is closer than this to the target (mm).
    #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_TOLERANCE)]
    pub tol: f64,
    /// Iteration cap.
    #[arg(long = "max-iter", default_value_t = REPORT_MAX_ITERATIONS)]
    pub max_iter: u64,
    /// Closed solver, free 3-joint model: the distal phalanx angle φ = θM+θP+θD (e.g. -90deg).
    #[arg(long = "tip-angle", value_parser = angle, allow_hyphen_values = true)]
    pub tip_angle: Option<f64>,
}

pub fn run(args: &IkArgs) -> Output {
    let chain = args.chain.build()?;
    let start = match &args.start {
        Some(Angles(values)) => chain.variables_from(values, "--start").map_err(|e| e.to_string())?,
        None => Variables::from(finger_ik::kinematics::REPORT_START),
    };
    let target = Point2::new(args.target[0], args.target[1]);
    if let SolverArg::Closed = args.solver {
        return closed(args, &chain, &start, target);
    }
    if args.tip_angle.is_some() {
        return Err("--tip-angle: only the closed solver takes a tip angle (add --solver closed)".into());
    }
    let options = ReportOptions { tolerance: args.tol, max_iterations: args.max_iter };
    let solution = match args.solver {
        SolverArg::Report | SolverArg::Closed => {
            chain.solve_report(&start, target, &options).map_err(|e| e.to_string())?
        }
    };
    let mut out = args.chain.describe(&chain);
    out.insert("solver".into(), json!("report"));
    out.insert("target".into(), json!(args.target));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    out.insert("status".into(), json!(solution.status.name()));
    out.insert("iterations".into(), json!(solution.iterations));
    out.insert("q".into(), joints(&chain, &solution.q));
    out.insert("tip".into(), xy(solution.tip));
    out.insert("residual".into(), json!(solution.residual));
    out.insert("repeats_from".into(), json!(solution.repeats_from));
    let trace = solution
        .trace
        .iter()
        .map(|it| json!({"q": joints(&chain, &it.q), "tip": xy(it.tip), "error": [it.error.x, it.error.y]}))
        .collect();
    out.insert("trace".into(), Value::Array(trace));
    Ok((Value::Object(out), ik_table(&chain, &solution)))
}

fn ik_table(chain: &Chain, s: &Solution) -> String {
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
    let mut text = format!("{:>6}", "pass");
    for n in names {
        text += &format!(" {:>12}", format!("{n} (rad)"));
    }
    text += &format!(" {:>11} {:>11} {:>11}\n", "tip x (mm)", "tip y (mm)", "|err| (mm)");
    let row = |i: usize, it: &finger_ik::kinematics::Iterate| {
        let mut r = format!("{i:>6}");
        for a in &it.q.as_slice()[..chain.joint_count()] {
            r += &format!(" {a:>12.8}");
        }
        r + &format!(" {:>11.6} {:>11.6} {:>11.6}\n", it.tip.x, it.tip.y, it.error.norm())
    };
    let n = s.trace.len();
    for (i, it) in s.trace.iter().enumerate() {
        if n <= 25 || i < 12 || i + 3 >= n {
            text += &row(i, it);
        } else if i == 12 {
            text += &format!("{:>6}\n", "…");
        }
    }
    if let Some(r) = s.repeats_from {
        text += &format!("passes {}–{} repeat pass {r} exactly (every moving joint held at a limit)\n", n, s.iterations - 1);
    }
    let verdict = match s.status {
        finger_ik::kinematics::Status::Converged => format!("converged after {} iterations", s.iterations),
        finger_ik::kinematics::Status::IterationLimit => format!("not found after {} iterations", s.iterations),
    };
    text + &format!(
        "{verdict}: q = {:?} rad, tip = ({:.8}, {:.8}) mm, residual {:.6} mm",
        &s.q.as_slice()[..chain.joint_count()],
        s.tip.x,
        s.tip.y,
        s.residual
    )
}


/// The reason of an unreachable target as JSON: its kind, a sentence, and its numbers.
pub fn reason_json(reason: &Unreachable) -> Value {
    let mut r = match *reason {
        Unreachable::BeyondReach { distance, r_max, set_by } => {
            json!({"distance": distance, "r_max": r_max, "set_by": set_by})
        }
        Unreachable::InsideInnerRadius { distance, r_min, set_by } => {
            json!({"distance": distance, "r_min": r_min, "set_by": set_by})
        }
        Unreachable::JointLimit { joint, angle, limit, excess, candidates } => json!({
            "joint": joint, "angle": angle, "limit": [limit.min, limit.max], "excess": excess, "candidates": candidates
        }),
        Unreachable::WristOutOfReach { wrist, distance, inner, outer } => {
            json!({"wrist": xy(wrist), "distance": distance, "inner": inner, "outer": outer})
        }
    };
    r["kind"] = json!(reason.name());
    r["message"] = json!(reason.to_string());
    r
}

/// `--solver closed`: every exact solution; "q" is the one nearest the start pose.
fn closed(args: &IkArgs, chain: &Chain, start: &Variables, target: Point2<f64>) -> Output {
    let form: ClosedForm = chain.solve_closed(target, args.tip_angle).map_err(|e| match e {
        finger_ik::kinematics::InputError::TipAngleRequired => {
            format!("--tip-angle is required with --solver closed and --model free: {e}")
        }
        finger_ik::kinematics::InputError::TipAngleNotApplicable { .. } => format!("--tip-angle: {e}"),
        other => other.to_string(),
    })?;
    let start_q = chain.joint_angles(start);
    let best = form.nearest(&start_q);
    let mut out = args.chain.describe(chain);
    out.insert("solver".into(), json!("closed"));
    out.insert("target".into(), json!(args.target));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    if let Some(phi) = args.tip_angle {
        out.insert("tip_angle".into(), json!(phi));
    }
    out.insert("status".into(), json!(if best.is_some() { "converged" } else { "unreachable" }));
    out.insert("q".into(), best.map_or(Value::Null, |s| joints(chain, &s.q)));
    out.insert("tip".into(), best.map_or(Value::Null, |s| xy(s.tip)));
    out.insert("residual".into(), best.map_or(Value::Null, |s| json!(s.residual)));
    let solutions = form
        .solutions
        .iter()
        .map(|s| json!({"q": joints(chain, &s.q), "tip": xy(s.tip), "tip_angle": s.tip_angle, "residual": s.residual}))
        .collect();
    out.insert("solutions".into(), Value::Array(solutions));
    if let Some(reason) = &form.reason {
        out.insert("reason".into(), reason_json(reason));
    }
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
    let mut text = format!(
        "closed form, target ({:.4}, {:.4}) mm: {} solution(s) inside the joint limits\n",
        target.x,
        target.y,
        form.solutions.len()
    );
    for (i, s) in form.solutions.iter().enumerate() {
        let mark = if best.is_some_and(|b| joint_jump(&b.q, &s.q) == 0.0) { "*" } else { " " };
        text += &format!("{mark}{i:>2}:");
        for (n, a) in names.iter().zip(s.q.iter()) {
            text += &format!(" {n} = {a:+.8} rad ({:+8.3}°)", a.to_degrees());
        }
        text += &format!(
            ", φ = {:+.3}°, tip ({:.6}, {:.6}) mm, residual {:.1e} mm\n",
            s.tip_angle.to_degrees(),
            s.tip.x,
            s.tip.y,
            s.residual
        );
    }
    match &form.reason {
        Some(reason) => text += &format!("unreachable: {reason}"),
        None => text += "* nearest to the start pose",
    }
    Ok((Value::Object(out), text))
}
