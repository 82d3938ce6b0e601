//! `finger ik`: inverse kinematics, joint angles that put the tip on a target.

use clap::{Args, ValueEnum};
use finger_ik::kinematics::{Chain, REPORT_MAX_ITERATIONS, REPORT_TOLERANCE, ReportOptions, Solution, Variables};
use nalgebra::Point2;
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angles, joints, number, point, xy};

#[derive(Clone, Copy, ValueEnum)]
pub enum SolverArg {
    /// The report's Newton step with the pseudo-inverse and a clamp.
    Report,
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
}

pub fn run(args: &IkArgs) -> Output {
    let chain = args.chain.build()?;
    let start = match &args.start {
        Some(Angles(values)) => chain.variables_from(values, "--start").map_err(|e| e.to_string())?,
        None => Variables::new(-std::f64::consts::PI / 6.0, 0.0, 0.0),
    };
    let target = Point2::new(args.target[0], args.target[1]);
    let options = ReportOptions { tolerance: args.tol, max_iterations: args.max_iter };
    let solution = match args.solver {
        SolverArg::Report => chain.solve_report(&start, target, &options).map_err(|e| e.to_string())?,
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
        finger_ik::kinematics::Status::OutOfReach => format!("out of reach (nearest point after {} iterations)", s.iterations),
    };
    text + &format!(
        "{verdict}: q = {:?} rad, tip = ({:.8}, {:.8}) mm, residual {:.6} mm",
        &s.q.as_slice()[..chain.joint_count()],
        s.tip.x,
        s.tip.y,
        s.residual
    )
}

