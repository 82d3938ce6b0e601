//! `finger`: the command-line face of the kinematics core, for preparing lessons and scripts.
//!
//! Angles are radians, or degrees with a `deg` suffix; lengths are mm. `--json` prints one
//! JSON object; bad input exits with status 2 and a message naming the input, rule and hint.

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use std::process::ExitCode;

    use clap::{Args, Parser, Subcommand, ValueEnum};
    use finger_ik::kinematics::{
        Chain, ChainSpec, Finger, Model, REPORT_COUPLING, REPORT_MAX_ITERATIONS, REPORT_TOLERANCE, ReportOptions,
        Solution, Variables,
    };
    use finger_ik::syntax::{parse_angle, parse_list, parse_number, parse_point};
    use nalgebra::Point2;
    use serde_json::{Value, json};

    #[derive(Parser)]
    #[command(name = "finger", version, about = "Finger IK: kinematics of human fingers from the command line")]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Forward kinematics: joint positions and tip for given joint angles.
        Fk(FkArgs),
        /// Inverse kinematics: joint angles that put the tip on a target.
        Ik(IkArgs),
    }

    #[derive(Clone, Copy, ValueEnum)]
    enum FingerArg {
        Index,
        Middle,
        Ring,
        Little,
        Thumb,
    }

    #[derive(Clone, Copy, ValueEnum)]
    enum ModelArg {
        /// Every joint independent.
        Free,
        /// θD = k·θP (the report's constrained model, k = 2/3).
        Coupled,
    }

    #[derive(Clone, Copy, ValueEnum)]
    enum SolverArg {
        /// The report's Newton step with the pseudo-inverse and a clamp.
        Report,
    }

    /// A comma-separated list of angles.
    #[derive(Clone)]
    struct Angles(Vec<f64>);

    fn angles(text: &str) -> Result<Angles, String> {
        parse_list(text, "angles", parse_angle).map(Angles).map_err(|e| e.to_string())
    }

    /// A comma-separated list of lengths in mm.
    #[derive(Clone)]
    struct Lengths(Vec<f64>);

    fn lengths(text: &str) -> Result<Lengths, String> {
        parse_list(text, "lengths", parse_number).map(Lengths).map_err(|e| e.to_string())
    }

    fn point(text: &str) -> Result<[f64; 2], String> {
        parse_point(text, "point").map_err(|e| e.to_string())
    }

    fn number(text: &str) -> Result<f64, String> {
        parse_number(text, "number").map_err(|e| e.to_string())
    }

    #[derive(Args)]
    struct ChainArgs {
        /// Which finger (phalanx lengths from Buryanov & Kotiuk).
        #[arg(long, value_enum, default_value = "index")]
        finger: FingerArg,
        /// The joint model.
        #[arg(long, value_enum, default_value = "free")]
        model: ModelArg,
        /// The ratio k of the coupled model θD = k·θP.
        #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_COUPLING)]
        coupling: f64,
        /// Custom phalanx lengths in mm, proximal first, e.g. 40,22,16.
        #[arg(long, value_parser = lengths, allow_hyphen_values = true)]
        lengths: Option<Lengths>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    }

    #[derive(Args)]
    struct FkArgs {
        #[command(flatten)]
        chain: ChainArgs,
        /// Joint angles θM,θP[,θD] (coupled: θM,θP), radians or with a deg suffix.
        #[arg(long, value_parser = angles, allow_hyphen_values = true)]
        q: Angles,
    }

    #[derive(Args)]
    struct IkArgs {
        #[command(flatten)]
        chain: ChainArgs,
        /// The solver.
        #[arg(long, value_enum, default_value = "report")]
        solver: SolverArg,
        /// Start pose, the model's variables (coupled: θM,θP). Default: the report's (−π/6, 0).
        #[arg(long, value_parser = angles, allow_hyphen_values = true)]
        start: Option<Angles>,
        /// Target x,y in mm, e.g. 12,-18.
        #[arg(long, value_parser = point, allow_hyphen_values = true)]
        target: [f64; 2],
        /// Stop when the tip is closer than this to the target (mm).
        #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_TOLERANCE)]
        tol: f64,
        /// Iteration cap.
        #[arg(long = "max-iter", default_value_t = REPORT_MAX_ITERATIONS)]
        max_iter: u64,
    }

    impl ChainArgs {
        fn finger(&self) -> Finger {
            match self.finger {
                FingerArg::Index => Finger::Index,
                FingerArg::Middle => Finger::Middle,
                FingerArg::Ring => Finger::Ring,
                FingerArg::Little => Finger::Little,
                FingerArg::Thumb => Finger::Thumb,
            }
        }

        fn model(&self) -> Model {
            match self.model {
                ModelArg::Free => Model::Free,
                ModelArg::Coupled => Model::Coupled { ratio: self.coupling },
            }
        }

        fn build(&self) -> Result<Chain, String> {
            let mut spec = ChainSpec::finger(self.finger(), self.model());
            if let Some(Lengths(l)) = &self.lengths {
                spec.lengths.clone_from(l);
            }
            spec.build().map_err(|e| e.to_string())
        }

        /// The fields every JSON answer starts with.
        fn describe(&self, chain: &Chain) -> serde_json::Map<String, Value> {
            let mut m = serde_json::Map::new();
            m.insert("finger".into(), json!(self.finger().name()));
            m.insert("model".into(), json!(chain.model().name()));
            if let Model::Coupled { ratio } = chain.model() {
                m.insert("coupling".into(), json!(ratio));
            }
            m.insert("lengths".into(), json!(chain.lengths()));
            m
        }
    }

    fn xy(p: Point2<f64>) -> Value {
        json!([p.x, p.y])
    }

    fn joints(chain: &Chain, q: &nalgebra::Vector3<f64>) -> Value {
        json!(q.as_slice()[..chain.joint_count()])
    }

    fn fk(args: &FkArgs) -> Result<(Value, String), String> {
        let chain = args.chain.build()?;
        let u = chain.variables_from(&args.q.0, "--q").map_err(|e| e.to_string())?;
        let q = chain.joint_angles(&u);
        let pose = chain.pose(&q);
        let mut out = args.chain.describe(&chain);
        out.insert("q".into(), joints(&chain, &q));
        out.insert("joints".into(), Value::Array(pose.points.iter().map(|p| xy(*p)).collect()));
        out.insert("tip".into(), xy(pose.tip()));
        out.insert("tip_angle".into(), json!(pose.tip_angle));
        let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
        let labels = if chain.joint_count() == 2 { ["M", "I", "E", ""] } else { ["M", "P", "D", "E"] };
        let mut text = String::new();
        for (name, a) in names.iter().zip(q.iter()) {
            text += &format!("{name} = {a:+.6} rad ({:+.2}°)\n", a.to_degrees());
        }
        for (label, p) in labels.iter().zip(&pose.points) {
            text += &format!("{label}: ({:9.4}, {:9.4}) mm\n", p.x, p.y);
        }
        text += &format!(
            "tip angle φ = {:+.6} rad ({:+.2}°)",
            pose.tip_angle,
            pose.tip_angle.to_degrees()
        );
        Ok((Value::Object(out), text))
    }

    fn ik(args: &IkArgs) -> Result<(Value, String), String> {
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
        };
        text + &format!(
            "{verdict}: q = {:?} rad, tip = ({:.8}, {:.8}) mm, residual {:.6} mm",
            &s.q.as_slice()[..chain.joint_count()],
            s.tip.x,
            s.tip.y,
            s.residual
        )
    }

    pub fn main() -> ExitCode {
        let cli = Cli::parse();
        let (json_wanted, result) = match &cli.command {
            Command::Fk(a) => (a.chain.json, fk(a)),
            Command::Ik(a) => (a.chain.json, ik(a)),
        };
        match result {
            Ok((value, text)) => {
                if json_wanted {
                    println!("{value}");
                } else {
                    println!("{text}");
                }
                ExitCode::SUCCESS
            }
            Err(message) => {
                if json_wanted {
                    println!("{}", json!({ "error": message }));
                }
                eprintln!("error: {message}");
                ExitCode::from(2)
            }
        }
    }
}
