//! `finger ik`: inverse kinematics, joint angles that put the tip on a target.
//!
//! One target (`--target`), a batch from a JSON file (`--targets-file`), or the report's
//! weakness measured over random reachable targets (`--random-targets N --seed S`).

use std::time::Instant;

use clap::{ArgGroup, Args, ValueEnum};
use finger_ik::analysis::penetration::{check_wall_line, penetrations};
use finger_ik::analysis::solid::{CleanWorkspace, SolidOutcome, WallVerdict, solve_dls_solid};
use finger_ik::kinematics::{
    Chain, ClosedForm, DlsOptions, InputError, JointAngles, REPORT_MAX_ITERATIONS, REPORT_START, REPORT_TOLERANCE,
    REPORT_WALL_Y, ReportOptions, Solution, SplitMix64, Status, TargetError, Unreachable, Variables, joint_jump,
    random_reachable_target, report_weakness,
};
use nalgebra::Point2;
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angle, angles, joints, number, point, xy};
use crate::targets::read_targets;

/// The solvers; each knows how to run itself, so adding one is one variant and one arm.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolverArg {
    /// The report's Newton step with the pseudo-inverse and a clamp.
    Report,
    /// Robust damped least squares: limits inside the step, adaptive damping, restarts;
    /// returns the nearest reachable point when the target is out of reach.
    Dls,
    /// The exact closed form: every solution inside the limits (q = the one nearest --start), or why there is none.
    Closed,
}

impl SolverArg {
    fn name(self) -> &'static str {
        match self {
            Self::Report => "report",
            Self::Dls => "dls",
            Self::Closed => "closed",
        }
    }

    /// The solution, and with the wall solid the wall's verdict on it.
    fn solve(
        self,
        chain: &Chain,
        start: &Variables,
        target: Point2<f64>,
        args: &IkArgs,
    ) -> Result<(Solution, Option<SolidOutcome>), String> {
        if let (Self::Dls, Some(clean)) = (self, args.clean.get()) {
            let (solution, outcome) =
                solve_dls_solid(clean, start, target, &args.dls_options()).map_err(|e| e.to_string())?;
            return Ok((solution, Some(outcome)));
        }
        match self {
            Self::Report => {
                chain.solve_report(start, target, &ReportOptions { tolerance: args.tol, max_iterations: args.max_iter })
            }
            Self::Dls => chain.solve_dls(start, target, &args.dls_options()),
            Self::Closed => {
                return Err("--solver closed solves one --target at a time (it has no iterations to batch)".into());
            }
        }
        .map(|s| (s, None))
        .map_err(|e: InputError| e.to_string())
    }
}

#[derive(Args)]
#[command(group(ArgGroup::new("targets").required(true).args(["target", "targets_file", "random_targets"])))]
#[command(after_help = "\
Examples:
  finger ik --model coupled --target=12,-18                   the report's run (1)
  finger ik --model coupled --solver dls --target=95,0 --json  out of reach: \"nearest\" and \"diagnosis\"
  finger ik --model coupled --solver dls --targets-file t.json --json
                                                               batch: t.json is [[x,y],...]; success count, median time
  finger ik --solver report --model coupled --random-targets 1000 --seed 1
                                                               the report's weakness: its solver from (-pi/6, 0) on 1000
                                                               reachable targets, counted by diagnosis
  finger ik --model coupled --solver dls --solid-wall --target=12,-18 --json
                                                               the solid wall: \"blocked_by_wall\" (D would be inside it),
                                                               \"nearest\" the nearest clean reachable point")]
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
    pub target: Option<[f64; 2]>,
    /// Batch mode: a JSON file holding an array of targets [[x,y],…] in mm.
    #[arg(long = "targets-file", value_name = "F.json")]
    pub targets_file: Option<std::path::PathBuf>,
    /// Weakness mode: solve N reachable targets (tips of uniformly random in-limit poses) from
    /// the start and count the outcomes by diagnosis.
    #[arg(long = "random-targets", value_name = "N")]
    pub random_targets: Option<usize>,
    /// Seed of the random targets (SplitMix64).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Stop when the tip is closer than this to the target (mm).
    #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_TOLERANCE)]
    pub tol: f64,
    /// Iteration cap (dls: the total over all restarts).
    #[arg(long = "max-iter", default_value_t = REPORT_MAX_ITERATIONS)]
    pub max_iter: u64,
    /// dls: record the iterates for the trace (the report's solver always records them).
    #[arg(long)]
    pub trace: bool,
    /// Closed solver, free 3-joint model: the distal phalanx angle φ = θM+θP+θD (e.g. -90deg).
    #[arg(long = "tip-angle", value_parser = angle, allow_hyphen_values = true)]
    pub tip_angle: Option<f64>,
    /// The wall line y = h in mm, below M (h < 0). Every outcome lists the joints of its pose
    /// inside the wall ("inside_wall").
    #[arg(long = "wall-y", value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_WALL_Y)]
    pub wall_y: f64,
    /// The wall is solid (--solver dls or closed): only clean poses, no joint inside the wall.
    /// Status "converged" (a clean pose within --tol), "blocked_by_wall" (reachable only with a
    /// joint inside the wall), "target_inside_wall" or "out_of_reach"; every other status comes
    /// with "nearest", the nearest clean reachable tip, and "q", its pose.
    #[arg(long = "solid-wall")]
    pub solid_wall: bool,
    /// The clean workspace, when the wall is solid (set by `run`).
    #[arg(skip)]
    pub clean: std::cell::OnceCell<Box<CleanWorkspace>>,
}

impl IkArgs {
    fn dls_options(&self) -> DlsOptions {
        DlsOptions {
            tolerance: self.tol,
            max_iterations: self.max_iter,
            record_trace: self.trace,
            ..DlsOptions::default()
        }
    }
}

pub fn run(args: &IkArgs) -> Output {
    let chain = args.chain.build()?;
    check_wall_line(args.wall_y).map_err(|e| format!("--wall-y: {e}"))?;
    if args.solid_wall {
        if args.solver == SolverArg::Report {
            return Err("--solid-wall: the report's solver is the report's algorithm, which ignores the wall \
                        (its penetrations are listed in \"inside_wall\"); use --solver dls or --solver closed"
                .into());
        }
        if args.random_targets.is_some() {
            return Err("--solid-wall: not with --random-targets (the report's weakness has no wall); \
                        use --targets-file for a batch"
                .into());
        }
        let clean = CleanWorkspace::new(&chain, args.wall_y).map_err(|e| format!("--wall-y: {e}"))?;
        let _ = args.clean.set(Box::new(clean));
    }
    let start = match &args.start {
        Some(Angles(values)) => chain.variables_from(values, "--start").map_err(|e| e.to_string())?,
        None => REPORT_START,
    };
    if args.tip_angle.is_some() && args.solver != SolverArg::Closed {
        return Err("--tip-angle: only the closed solver takes a tip angle (add --solver closed)".into());
    }
    if let Some(path) = &args.targets_file {
        let targets = read_targets(path)?;
        return batch(args, &chain, &start, &targets);
    }
    if let Some(n) = args.random_targets {
        return weakness(args, &chain, &start, n);
    }
    let Some(target) = args.target else {
        return Err("give --target=x,y, --targets-file F.json or --random-targets N".into());
    };
    let target = Point2::new(target[0], target[1]);
    if args.solver == SolverArg::Closed {
        return closed(args, &chain, &start, target);
    }
    let (solution, solid) = args.solver.solve(&chain, &start, target, args)?;
    let mut out = args.chain.describe(&chain);
    out.insert("solver".into(), json!(args.solver.name()));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    for (k, v) in outcome(args, &chain, target, &solution, solid.as_ref()) {
        out.insert(k, v);
    }
    out.insert("repeats_from".into(), json!(solution.repeats_from));
    let trace = solution
        .trace
        .iter()
        .map(|it| json!({"q": joints(&chain, &it.q), "tip": xy(it.tip), "error": [it.error.x, it.error.y]}))
        .collect();
    out.insert("trace".into(), Value::Array(trace));
    let mut text = ik_table(&chain, &solution);
    text += &wall_text(&chain, &solution.q, args.wall_y, solid.as_ref());
    Ok((Value::Object(out), text))
}

/// What the wall makes of the returned pose, in words: the solid wall's verdict, and the joints
/// inside the wall.
fn wall_text(chain: &Chain, q: &JointAngles, h: f64, solid: Option<&SolidOutcome>) -> String {
    let mut text = String::new();
    if let Some(o) = solid {
        let nearest = o
            .nearest
            .map_or("none: the finger has no clean pose".to_string(), |p| format!("({:.4}, {:.4}) mm", p.x, p.y));
        text += &match o.verdict {
            WallVerdict::Clean => format!("\nsolid wall y = {h} mm: clean, no joint inside the wall"),
            WallVerdict::BlockedByWall { joint, depth } => format!(
                "\nsolid wall y = {h} mm: blocked by the wall: every pose reaching the target puts {joint} inside \
                 the object (at least {depth:.4} mm deep); nearest clean reachable point {nearest}"
            ),
            WallVerdict::TargetInsideWall => {
                format!(
                    "\nsolid wall y = {h} mm: the target is inside the wall; nearest clean reachable point {nearest}"
                )
            }
            WallVerdict::OutOfReach => {
                format!("\nsolid wall y = {h} mm: out of reach; nearest clean reachable point {nearest}")
            }
        };
    }
    for p in penetrations(chain, q, h) {
        text += &format!("\n{} is {:.4} mm inside the wall y = {h} mm", p.joint, p.depth);
    }
    text
}

/// The joints of `q` inside the wall y = h: `[{"joint": "D", "depth_mm": 6.1}, …]`.
fn inside_wall(chain: &Chain, q: &JointAngles, h: f64) -> Value {
    Value::Array(penetrations(chain, q, h).iter().map(|p| json!({"joint": p.joint, "depth_mm": p.depth})).collect())
}

/// The solid wall's fields: status, and for every other status the nearest clean point (the
/// tip of "q") and, when blocked, the joint that blocks it.
fn solid_fields(m: &mut serde_json::Map<String, Value>, outcome: &SolidOutcome) {
    m.insert("status".into(), json!(outcome.verdict.name()));
    if outcome.verdict != WallVerdict::Clean {
        m.insert("nearest".into(), outcome.nearest.map_or(Value::Null, xy));
    }
    if let WallVerdict::BlockedByWall { joint, depth } = outcome.verdict {
        m.insert("blocked_by".into(), json!({"joint": joint, "depth_mm": depth}));
    }
}

/// The per-target fields: target, status, iterations, q, tip, residual, diagnosis, nearest,
/// inside_wall (and with the wall solid, its verdict).
fn outcome(
    args: &IkArgs,
    chain: &Chain,
    target: Point2<f64>,
    s: &Solution,
    solid: Option<&SolidOutcome>,
) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert("target".into(), xy(target));
    m.insert("status".into(), json!(s.status.name()));
    m.insert("iterations".into(), json!(s.iterations));
    m.insert("q".into(), joints(chain, &s.q));
    m.insert("tip".into(), xy(s.tip));
    m.insert("residual".into(), json!(s.residual));
    let diagnosis = s.diagnosis.as_ref().map(|d| json!({"name": d.name(), "message": d.message()}));
    m.insert("diagnosis".into(), diagnosis.unwrap_or(Value::Null));
    if s.status == Status::OutOfReach {
        m.insert("nearest".into(), xy(s.tip));
    }
    m.insert("inside_wall".into(), inside_wall(chain, &s.q, args.wall_y));
    if let Some(solid) = solid {
        solid_fields(&mut m, solid);
    }
    m
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn batch(args: &IkArgs, chain: &Chain, start: &Variables, targets: &[Point2<f64>]) -> Output {
    let mut results = Vec::with_capacity(targets.len());
    let mut times = Vec::with_capacity(targets.len());
    let mut converged = 0;
    let mut text = String::new();
    for &t in targets {
        let clock = Instant::now();
        let (s, solid) = args.solver.solve(chain, start, t, args)?;
        times.push(clock.elapsed().as_secs_f64() * 1e6);
        if s.status == Status::Converged {
            converged += 1;
        }
        text += &format!(
            "({:8.3}, {:8.3}): {:<18} {:>6} it, tip ({:8.3}, {:8.3}), residual {:.4} mm",
            t.x,
            t.y,
            solid.as_ref().map_or(s.status.name(), |o| o.verdict.name()),
            s.iterations,
            s.tip.x,
            s.tip.y,
            s.residual
        );
        if let Some(d) = &s.diagnosis {
            text += &format!(" — {d}");
        }
        text += "\n";
        let mut o = outcome(args, chain, t, &s, solid.as_ref());
        o.insert("time_us".into(), json!(times.last()));
        results.push(Value::Object(o));
    }
    let median_us = median(times);
    text += &format!(
        "{converged} of {} converged ({} solver); median time per solve {median_us:.2} µs",
        targets.len(),
        args.solver.name()
    );
    let mut out = args.chain.describe(chain);
    out.insert("solver".into(), json!(args.solver.name()));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    out.insert("count".into(), json!(targets.len()));
    out.insert("converged".into(), json!(converged));
    out.insert("median_time_us".into(), json!(median_us));
    out.insert("results".into(), Value::Array(results));
    Ok((Value::Object(out), text))
}

fn weakness(args: &IkArgs, chain: &Chain, start: &Variables, n: usize) -> Output {
    let mut out = args.chain.describe(chain);
    out.insert("solver".into(), json!(args.solver.name()));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    out.insert("random_targets".into(), json!(n));
    out.insert("seed".into(), json!(args.seed));
    let share = |k: usize| if n == 0 { 0.0 } else { k as f64 / n as f64 };
    let text = if args.solver == SolverArg::Report && *start == REPORT_START {
        let t = report_weakness(chain, n, args.seed).map_err(|e| e.to_string())?;
        out.insert("converged".into(), json!(t.converged));
        out.insert("failed".into(), json!(t.failed()));
        out.insert("failed_share".into(), json!(t.failed_share()));
        out.insert(
            "by_diagnosis".into(),
            json!({"stuck_singular": t.stuck_singular, "held_at_limit": t.held_at_limit,
                   "not_settled": t.not_settled, "other": t.other}),
        );
        format!(
            "the report's solver from (−π/6, 0) on {n} reachable targets (seed {}):\n\
             converged        {:5} ({:5.1} %)\n\
             failed           {:5} ({:5.1} %), all on reachable targets:\n  \
               stuck_singular {:5} ({:5.1} %)  stuck: singular pose held at a joint limit (θP = 0, the straight finger)\n  \
               held_at_limit  {:5} ({:5.1} %)\n  \
               not_settled    {:5} ({:5.1} %)\n  \
               other          {:5} ({:5.1} %)",
            args.seed,
            t.converged,
            100.0 * share(t.converged),
            t.failed(),
            100.0 * share(t.failed()),
            t.stuck_singular,
            100.0 * share(t.stuck_singular),
            t.held_at_limit,
            100.0 * share(t.held_at_limit),
            t.not_settled,
            100.0 * share(t.not_settled),
            t.other,
            100.0 * share(t.other)
        )
    } else {
        // Any other solver or start: the same targets, counted by status and diagnosis.
        let mut rng = SplitMix64::new(args.seed);
        let mut counts: std::collections::BTreeMap<&'static str, usize> = Default::default();
        let mut converged = 0;
        for _ in 0..n {
            let (_, target) = random_reachable_target(chain, &mut rng);
            let (s, _) = args.solver.solve(chain, start, target, args)?;
            if s.status == Status::Converged {
                converged += 1;
            } else {
                *counts.entry(s.diagnosis.as_ref().map_or("none", |d| d.name())).or_default() += 1;
            }
        }
        out.insert("converged".into(), json!(converged));
        out.insert("failed".into(), json!(n - converged));
        out.insert("failed_share".into(), json!(share(n - converged)));
        out.insert("by_diagnosis".into(), json!(counts));
        let mut t = format!(
            "the {} solver on {n} reachable targets (seed {}): converged {converged} ({:.1} %)",
            args.solver.name(),
            args.seed,
            100.0 * share(converged)
        );
        for (name, k) in &counts {
            t += &format!("\n  {name:<18} {k:5} ({:5.1} %)", 100.0 * share(*k));
        }
        t
    };
    Ok((Value::Object(out), text))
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
    match s.repeats_from {
        Some(r) if r + 1 == n => {
            text += &format!(
                "passes {}–{} repeat pass {r} exactly (every moving joint held at a limit)\n",
                n,
                s.iterations - 1
            );
        }
        Some(r) => {
            text += &format!(
                "passes {}–{} go round the cycle of passes {r}–{} exactly (a cycle of {} passes, found and cut short)\n",
                n,
                s.iterations - 1,
                n - 1,
                n - r
            );
        }
        None => {}
    }
    let verdict = match s.status {
        Status::Converged => format!("converged after {} iterations", s.iterations),
        Status::IterationLimit => format!("not found after {} iterations", s.iterations),
        Status::OutOfReach => format!("out of reach, nearest reachable point found after {} iterations", s.iterations),
        Status::Stagnated => {
            format!("stopped after {} iterations: no nearer to the target for a long while", s.iterations)
        }
    };
    let mut text = text
        + &format!(
            "{verdict}: q = {:?} rad, tip = ({:.8}, {:.8}) mm, residual {:.6} mm",
            &s.q.as_slice()[..chain.joint_count()],
            s.tip.x,
            s.tip.y,
            s.residual
        );
    if let Some(d) = &s.diagnosis {
        text += &format!("\nwhy: {d}");
    }
    text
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
        Unreachable::NeedsTipAngle => json!({}),
    };
    r["kind"] = json!(reason.name());
    r["message"] = json!(reason.to_string());
    r
}

/// `--solver closed --solid-wall`: the clean pose nearest the start pose (the free model needs
/// no tip angle: among all clean poses; with one, among the clean ones at that tip angle), or
/// the wall's verdict with the nearest clean point. "solutions" lists every exact solution with
/// its "inside_wall".
fn closed_solid(
    args: &IkArgs,
    clean: &CleanWorkspace,
    chain: &Chain,
    start: &Variables,
    target: Point2<f64>,
) -> Output {
    let start_q = chain.joint_angles(start);
    let h = args.wall_y;
    let mut outcome = clean.solve(target, &start_q).map_err(|e| e.to_string())?;
    let mut solutions = Vec::new();
    if chain.model() != finger_ik::kinematics::Model::Free || chain.joint_count() == 2 || args.tip_angle.is_some() {
        let form = chain.solve_closed(target, args.tip_angle).map_err(|e| format!("--tip-angle: {e}"))?;
        if args.tip_angle.is_some() && outcome.verdict == WallVerdict::Clean {
            // At the chosen tip angle: the clean solution nearest the start, if there is one.
            match form
                .solutions
                .iter()
                .filter(|s| penetrations(chain, &s.q, h).is_empty())
                .min_by(|a, b| joint_jump(&a.q, &start_q).total_cmp(&joint_jump(&b.q, &start_q)))
            {
                Some(s) => (outcome.q, outcome.tip) = (s.q, s.tip),
                None => {
                    let (joint, depth) = least_entering(chain, &form, h);
                    outcome.verdict = WallVerdict::BlockedByWall { joint, depth };
                }
            }
        }
        solutions = form.solutions.iter().map(|s| json!({"q": joints(chain, &s.q), "tip": xy(s.tip), "tip_angle": s.tip_angle, "inside_wall": inside_wall(chain, &s.q, h)})).collect();
    }
    let mut out = args.chain.describe(chain);
    out.insert("solver".into(), json!("closed"));
    out.insert("target".into(), xy(target));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    out.insert("wall_y".into(), json!(h));
    if let Some(phi) = args.tip_angle {
        out.insert("tip_angle".into(), json!(phi));
    }
    out.insert("q".into(), joints(chain, &outcome.q));
    out.insert("tip".into(), xy(outcome.tip));
    out.insert("residual".into(), json!((target - outcome.tip).norm()));
    solid_fields(&mut out, &outcome);
    out.insert("inside_wall".into(), inside_wall(chain, &outcome.q, h));
    out.insert("solutions".into(), Value::Array(solutions));
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
    let mut text = format!(
        "closed form, solid wall y = {h} mm, target ({:.4}, {:.4}) mm: {}\n",
        target.x,
        target.y,
        outcome.verdict.name()
    );
    for (n, a) in names.iter().zip(outcome.q.iter()) {
        text += &format!(" {n} = {a:+.8} rad ({:+8.3}°)", a.to_degrees());
    }
    text += &format!(", tip ({:.6}, {:.6}) mm", outcome.tip.x, outcome.tip.y);
    text += &wall_text(chain, &outcome.q, h, Some(&outcome));
    Ok((Value::Object(out), text))
}

/// Of the poses of `form`, the one that enters the wall least: its deepest joint and depth (mm).
fn least_entering(chain: &Chain, form: &ClosedForm, h: f64) -> (&'static str, f64) {
    form.solutions
        .iter()
        .filter_map(|s| penetrations(chain, &s.q, h).into_iter().max_by(|a, b| a.depth.total_cmp(&b.depth)))
        .min_by(|a, b| a.depth.total_cmp(&b.depth))
        .map_or(("E", 0.0), |p| (p.joint, p.depth))
}

/// `--solver closed`: every exact solution; "q" is the one nearest the start pose.
fn closed(args: &IkArgs, chain: &Chain, start: &Variables, target: Point2<f64>) -> Output {
    if let Some(clean) = args.clean.get() {
        return closed_solid(args, clean, chain, start, target);
    }
    let form: ClosedForm = chain.solve_closed(target, args.tip_angle).map_err(|e| match e {
        TargetError::TipAngleNotApplicable { .. } => format!("--tip-angle: {e}"),
        other => other.to_string(),
    })?;
    if let Some(reason @ Unreachable::NeedsTipAngle) = form.reason {
        return Err(format!("--tip-angle is required with --solver closed and --model free: {reason}"));
    }
    let start_q = chain.joint_angles(start);
    let best = form.nearest(&start_q);
    let mut out = args.chain.describe(chain);
    out.insert("solver".into(), json!("closed"));
    out.insert("target".into(), xy(target));
    out.insert("start".into(), json!(start.as_slice()[..chain.dof()]));
    if let Some(phi) = args.tip_angle {
        out.insert("tip_angle".into(), json!(phi));
    }
    out.insert("status".into(), json!(if best.is_some() { "converged" } else { "unreachable" }));
    out.insert("q".into(), best.map_or(Value::Null, |s| joints(chain, &s.q)));
    out.insert("tip".into(), best.map_or(Value::Null, |s| xy(s.tip)));
    out.insert("residual".into(), best.map_or(Value::Null, |s| json!(s.residual)));
    out.insert("inside_wall".into(), best.map_or(json!([]), |s| inside_wall(chain, &s.q, args.wall_y)));
    let solutions = form
        .solutions
        .iter()
        .map(|s| {
            json!({"q": joints(chain, &s.q), "tip": xy(s.tip), "tip_angle": s.tip_angle, "residual": s.residual,
                   "inside_wall": inside_wall(chain, &s.q, args.wall_y)})
        })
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
