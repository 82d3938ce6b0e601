//! Robustness: every public entry point of the core, the analysis, the state and the parsers,
//! fed hostile input by proptest. For each case: no panic (each call runs under
//! `catch_unwind`), no NaN or infinity anywhere in an `Ok` result, and every rejection is a
//! typed error whose message names the input, states the rule and ends with a hint.
//!
//! This is a `harness = false` test: it prints one line per entry point,
//! `robustness: <entry point> — N cases, 0 panics, 0 non-finite`, and a total, and exits non-zero
//! on any failure (with proptest's shrunk input).
//!
//! - CI size (the default, about 20 s in debug): `cargo test --test robustness`
//!   (`ROBUSTNESS_CASES` unset = 96 cases per entry point).
//! - Nightly size (≥ 10⁵ cases in all, a few minutes in release):
//!   `ROBUSTNESS_CASES=4000 ROBUSTNESS_PASSES=5000000 cargo test --release --test robustness`.
//!   `ROBUSTNESS_PASSES` is the pass budget of one report run in the property cases (default
//!   50 000); a run still going after it is counted as "long"; from 5·10⁶ on that is a failure
//!   (every run stops by then on a fixed point, a cycle or stagnation).
//! - `ROBUSTNESS_SEED` (a number) changes the cases; the default seed is fixed, so CI is reproducible.
//! - `ROBUSTNESS_ONLY=<text>` runs only the entry points whose name contains the text.
//!
//! The iteration cap of 10⁹ is also tested on fixed hard targets (unreachable, singular start,
//! start outside the limits, target inside r_min): every solver returns after a bounded
//! number of passes, counted, not timed.

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(native::run());
}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::cell::{Cell, RefCell};
    use std::fmt::Debug;
    use std::panic::{AssertUnwindSafe, catch_unwind};

    use finger_ik::analysis::claims::wall_claims;
    use finger_ik::analysis::orientation::{pose_with_tip_angle, reachable_orientations, region_with_tip_angle};
    use finger_ik::analysis::wall::{
        analyse_wall, contact_curves, touch_contacts, touch_contacts_without_penetration, touch_intervals,
        touch_intervals_without_penetration, wall_cases,
    };
    use finger_ik::analysis::workspace::Workspace;
    use finger_ik::kinematics::{
        CartesianOptions, Chain, ChainSpec, DlsOptions, Finger, JointAngles, JointLimit, MAX_COUPLING_RATIO,
        MAX_PHALANX_MM, MIN_PHALANX_MM, Model, REPORT_START, ReportOptions, ReportRun, STAGNATION_PASSES, Solution,
        SplitMix64, Status, Variables, joint_jump, pseudo_inverse, random_reachable_target, report_weakness,
        slide_cartesian, slide_waypoints,
    };
    use finger_ik::scene::Scene;
    use finger_ik::state::SharedScene;
    use finger_ik::state::{Action, AppState, Bound, ModelKind, SolverChoice, StartPose, WallMode};
    use finger_ik::syntax::{SyntaxError, parse_angle, parse_list, parse_number, parse_point, parse_points};
    use nalgebra::{Matrix2x3, Point2};
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

    thread_local! {
        static LAST_PANIC: RefCell<String> = const { RefCell::new(String::new()) };
    }

    /// What one case gave: a result to check, a rejection to check, or a broken property.
    enum Check {
        /// The `Debug` text of an `Ok` result (every number in it must be finite).
        Ok(String),
        /// A rejection's message, and the words one of which must name the input.
        Rejected(String, &'static [&'static str]),
        /// Several checks of one case.
        All(Vec<Check>),
        /// A property that does not hold.
        Broken(String),
    }

    fn ok<T: Debug>(value: &T) -> Check {
        Check::Ok(format!("{value:?}"))
    }

    fn result<T: Debug, E: std::fmt::Display>(r: &Result<T, E>, names: &'static [&'static str]) -> Check {
        match r {
            Ok(v) => ok(v),
            Err(e) => Check::Rejected(e.to_string(), names),
        }
    }

    fn syntax<T: Debug>(r: &Result<T, SyntaxError>) -> Check {
        match r {
            Ok(v) => ok(v),
            Err(e) => {
                // The crate's style: `what "input": rule (hint)`.
                let quoted = format!("{:?}", e.input);
                if !e.to_string().starts_with(&format!("{} {quoted}: ", e.what)) {
                    return Check::Broken(format!("syntax message {:?} does not quote its input", e.to_string()));
                }
                Check::Rejected(e.to_string(), &["--fuzz"])
            }
        }
    }

    fn broken_if(cond: bool, what: impl FnOnce() -> String) -> Check {
        if cond { Check::Broken(what()) } else { Check::All(vec![]) }
    }

    /// The first NaN or infinity written in a `Debug` text, as a token (not inside a word).
    fn non_finite_token(text: &str) -> Option<&str> {
        text.split(|c: char| !(c.is_alphanumeric() || c == '_')).find(|t| *t == "NaN" || *t == "inf")
    }

    /// The crate's message style: the input named, a rule after a colon, a hint in parentheses
    /// (or after "e.g." / a semicolon).
    pub(crate) fn message_problem(message: &str, names: &[&str]) -> Option<String> {
        if !names.is_empty() && !names.iter().any(|n| message.contains(n)) {
            return Some(format!("{message:?} names none of {names:?}"));
        }
        let Some((_, rule)) = message.split_once(": ") else {
            return Some(format!("{message:?} has no rule after a colon"));
        };
        let hinted = rule.find('(').is_some_and(|open| rule[open..].contains(')')) || rule.contains("e.g.");
        if !hinted {
            return Some(format!("{message:?} has no hint"));
        }
        None
    }

    #[derive(Default)]
    struct Tally {
        cases: Cell<u64>,
        panics: Cell<u64>,
        non_finite: Cell<u64>,
        rejected: Cell<u64>,
        long: Cell<u64>,
    }

    fn evaluate(check: Check, tally: &Tally) -> Result<(), String> {
        match check {
            Check::Ok(text) => match non_finite_token(&text) {
                Some(t) => {
                    tally.non_finite.set(tally.non_finite.get() + 1);
                    let at = text.find(t).unwrap_or(0);
                    let shown: String = text.get(at.saturating_sub(100)..).unwrap_or(&text).chars().take(160).collect();
                    Err(format!("non-finite number {t} in an Ok result: …{shown}…"))
                }
                None => Ok(()),
            },
            Check::Rejected(message, names) => {
                tally.rejected.set(tally.rejected.get() + 1);
                match message_problem(&message, names) {
                    Some(p) => Err(format!("rejection message: {p}")),
                    None => Ok(()),
                }
            }
            Check::All(checks) => checks.into_iter().try_for_each(|c| evaluate(c, tally)),
            Check::Broken(why) => Err(why),
        }
    }

    struct Harness {
        cases: u32,
        passes: u64,
        seed: u64,
        total: u64,
        panics: u64,
        non_finite: u64,
        failures: Vec<String>,
        entry: u64,
        only: Option<String>,
    }

    impl Harness {
        fn entry<S>(&mut self, name: &str, weight: f64, strategy: S, case: impl Fn(S::Value) -> Check)
        where
            S: Strategy,
            S::Value: Debug,
        {
            if self.only.as_ref().is_some_and(|only| !name.contains(only.as_str())) {
                return;
            }
            let tally = Tally::default();
            let clock = std::time::Instant::now();
            let cases = ((f64::from(self.cases) * weight).ceil() as u32).max(1);
            let config = Config { cases, failure_persistence: None, max_shrink_iters: 256, ..Config::default() };
            self.entry += 1;
            let mut seed = [0u8; 32];
            seed[..8].copy_from_slice(&self.seed.to_le_bytes());
            seed[8..16].copy_from_slice(&self.entry.to_le_bytes());
            let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &seed));
            let outcome = runner.run(&strategy, |value| {
                tally.cases.set(tally.cases.get() + 1);
                watchdog::start(name, &value);
                let outcome = catch_unwind(AssertUnwindSafe(|| case(value)));
                let seconds = watchdog::stop();
                if seconds > watchdog::slow_seconds() {
                    return Err(TestCaseError::fail(format!("a slow case: {seconds:.1} s (ROBUSTNESS_SLOW)")));
                }
                match outcome {
                    Ok(check) => evaluate(check, &tally).map_err(TestCaseError::fail),
                    Err(_) => {
                        tally.panics.set(tally.panics.get() + 1);
                        Err(TestCaseError::fail(format!("panic: {}", LAST_PANIC.with(|p| p.borrow().clone()))))
                    }
                }
            });
            let long = tally.long.get();
            let long_text = if long > 0 { format!(", {long} long") } else { String::new() };
            println!(
                "robustness: {name} — {} cases, {} panics, {} non-finite ({} rejected{long_text}; {:.1} s)",
                tally.cases.get(),
                tally.panics.get(),
                tally.non_finite.get(),
                tally.rejected.get(),
                clock.elapsed().as_secs_f64()
            );
            self.total += tally.cases.get();
            self.panics += tally.panics.get();
            self.non_finite += tally.non_finite.get();
            if let Err(e) = outcome {
                self.failures.push(format!("{name}: {e}"));
            }
        }
    }

    /// A freeze is a failure too: every case is timed, and a watchdog thread prints the input
    /// of a case still running after `ROBUSTNESS_SLOW` seconds (default 60), so a hang names
    /// its input even if it never returns; a case that does return that late fails.
    mod watchdog {
        use std::fmt::Debug;
        use std::sync::Mutex;
        use std::time::{Duration, Instant};

        struct Current {
            entry: String,
            input: String,
            since: Option<Instant>,
            reported: bool,
        }

        static CURRENT: Mutex<Current> =
            Mutex::new(Current { entry: String::new(), input: String::new(), since: None, reported: false });

        pub fn slow_seconds() -> f64 {
            std::env::var("ROBUSTNESS_SLOW").ok().and_then(|v| v.trim().parse().ok()).unwrap_or(60.0)
        }

        /// Starts the thread that watches the running case.
        pub fn spawn() {
            let limit = slow_seconds();
            std::thread::spawn(move || {
                loop {
                    std::thread::sleep(Duration::from_secs(1));
                    let Ok(mut current) = CURRENT.lock() else { return };
                    let seconds = current.since.map_or(0.0, |since| since.elapsed().as_secs_f64());
                    if seconds > limit && !current.reported {
                        current.reported = true;
                        eprintln!(
                            "robustness: SLOW {} — a case running for {seconds:.0} s: {}",
                            current.entry, current.input
                        );
                    }
                }
            });
        }

        pub fn start(entry: &str, input: &impl Debug) {
            if let Ok(mut current) = CURRENT.lock() {
                current.entry.clear();
                current.entry.push_str(entry);
                current.input = format!("{input:?}");
                current.since = Some(Instant::now());
                current.reported = false;
            }
        }

        /// The seconds the case took.
        pub fn stop() -> f64 {
            CURRENT.lock().ok().and_then(|mut c| c.since.take()).map_or(0.0, |s| s.elapsed().as_secs_f64())
        }
    }

    // ---- strategies ------------------------------------------------------------------

    fn special() -> impl Strategy<Value = f64> {
        prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            1e300,
            -1e300,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            1e-300,
            1e15,
            -1e15,
        ])
    }

    /// Mostly `range`, often a special value, sometimes any bit pattern.
    fn hostile(range: std::ops::Range<f64>) -> impl Strategy<Value = f64> + Clone {
        prop_oneof![6 => range, 3 => special(), 1 => any::<f64>()]
    }

    fn finger() -> impl Strategy<Value = Finger> {
        prop::sample::select(Finger::ALL.to_vec())
    }

    fn hostile_point(scale: f64) -> impl Strategy<Value = Point2<f64>> {
        (hostile(-scale..scale), hostile(-scale..scale)).prop_map(|(x, y)| Point2::new(x, y))
    }

    fn hostile_pose() -> impl Strategy<Value = Variables> {
        (hostile(-4.0..4.0), hostile(-4.0..4.0), hostile(-4.0..4.0)).prop_map(|(a, b, c)| Variables::new(a, b, c))
    }

    /// Iteration caps: 0, 1, a few, the report's, 10⁹ and u64::MAX.
    fn cap() -> impl Strategy<Value = u64> + Clone {
        prop::sample::select(vec![0u64, 1, 2, 3, 10, 100, 10_000, 1_000_000_000, u64::MAX])
    }

    /// A spec as a person might type it: any count of lengths and limits, any numbers.
    fn any_spec() -> impl Strategy<Value = ChainSpec> {
        let limit = (hostile(-4.0..4.0), hostile(-4.0..4.0)).prop_map(|(min, max)| JointLimit { min, max });
        let model = prop_oneof![Just(Model::Free), hostile(-3.0..3.0).prop_map(|ratio| Model::Coupled { ratio })];
        (
            prop::sample::select(vec![0usize, 1, 2, 3, 3, 3, 3, 4]),
            prop::collection::vec(hostile(0.5..60.0), 0..5),
            prop::collection::vec(limit, 0..5),
            model,
            any::<bool>(),
        )
            .prop_map(|(n, lengths, limits, model, equal)| {
                let mut lengths: Vec<f64> = lengths.into_iter().cycle().take(n).collect();
                if lengths.len() < n {
                    lengths.resize(n, 30.0);
                }
                let mut limits: Vec<JointLimit> = limits.into_iter().cycle().take(n).collect();
                if equal && let Some(l) = limits.first_mut() {
                    l.max = l.min;
                }
                ChainSpec { lengths, limits, model }
            })
    }

    /// A valid chain, often an odd one: tiny or huge phalanges, zero-width or reversed-looking
    /// limits, extreme ratios. Specs that do not build fall back to the catalogue finger.
    fn valid_chain() -> impl Strategy<Value = Chain> {
        // Scaled and stretched lengths are kept within the accepted 1 … 500 mm (extremes included).
        let scale = prop::sample::select(vec![1.0, 1.0, 1.0, 1e-4, 1e4]);
        let lows = prop::array::uniform3(-4.0..1.0f64);
        let widths = prop::array::uniform3(prop_oneof![1 => Just(0.0), 1 => 1e-9..1e-3f64, 6 => 0.05..3.5f64]);
        let ratio = prop_oneof![3 => -1.5..2.0f64, 1 => Just(0.0), 1 => Just(MAX_COUPLING_RATIO), 1 => Just(-1e-6)];
        (
            finger(),
            any::<bool>(),
            scale,
            prop::array::uniform3(0.3..3.0f64),
            any::<bool>(),
            lows,
            widths,
            any::<bool>(),
            ratio,
        )
            .prop_map(|(finger, catalogue, scale, stretch, default_limits, lows, widths, coupled, ratio)| {
                let mut spec = ChainSpec::finger(finger, Model::Free);
                let n = spec.lengths.len();
                if !catalogue {
                    for (l, s) in spec.lengths.iter_mut().zip(stretch) {
                        *l = (*l * s * scale).clamp(MIN_PHALANX_MM, MAX_PHALANX_MM);
                    }
                }
                if !default_limits {
                    spec.limits = (0..n).map(|i| JointLimit { min: lows[i], max: lows[i] + widths[i] }).collect();
                }
                if coupled && n == 3 {
                    spec.model = Model::Coupled { ratio };
                }
                spec.build().unwrap_or_else(|_| Chain::report_index())
            })
    }

    fn report_options() -> impl Strategy<Value = ReportOptions> {
        (hostile(1e-6..1.0), cap()).prop_map(|(tolerance, max_iterations)| ReportOptions { tolerance, max_iterations })
    }

    fn dls_options() -> impl Strategy<Value = DlsOptions> {
        let valid = (
            1e-6..1.0f64,
            prop::sample::select(vec![1u64, 10, 10_000, 1_000_000_000]),
            prop::sample::select(vec![1u64, 5, 100]),
            0u32..40,
            any::<u64>(),
            any::<bool>(),
        )
            .prop_map(|(tolerance, max_iterations, per_start, restarts, seed, record_trace)| DlsOptions {
                tolerance,
                max_iterations,
                max_iterations_per_start: per_start,
                restarts,
                seed,
                record_trace,
                ..DlsOptions::default()
            });
        let hostile_options = (
            hostile(1e-6..1.0),
            cap(),
            prop::sample::select(vec![0u64, 1, 5, 100, 1_000_000_000]),
            prop::sample::select(vec![0u32, 1, 4, 16, 1_000, 1_001, u32::MAX]),
            any::<u64>(),
            hostile(1e-6..10.0),
            hostile(0.0..1e-6),
            any::<bool>(),
        )
            .prop_map(
                |(tolerance, max_iterations, per_start, restarts, seed, initial_damping, min_step, record_trace)| {
                    DlsOptions {
                        tolerance,
                        max_iterations,
                        max_iterations_per_start: per_start,
                        restarts,
                        seed,
                        initial_damping,
                        min_step,
                        record_trace,
                    }
                },
            );
        prop_oneof![3 => valid, 1 => hostile_options]
    }

    /// Checks a solver's `Ok` result beyond finiteness: the trace inside the limits, a
    /// converged tip within the tolerance, the passes within the cap.
    fn solution_checks(chain: &Chain, s: &Solution, tolerance: f64, cap: u64) -> Check {
        let outside = s.trace.iter().position(|it| !chain.within_limits(&it.q, 1e-12));
        let message = s.diagnosis.as_ref().map(|d| d.message()).unwrap_or_default();
        Check::All(vec![
            ok(s),
            Check::Ok(message),
            broken_if(outside.is_some(), || format!("iterate {outside:?} outside the limits")),
            broken_if(
                s.status == Status::Converged && s.residual.partial_cmp(&tolerance) != Some(std::cmp::Ordering::Less),
                || format!("converged with residual {} ≥ tolerance {tolerance}", s.residual),
            ),
            broken_if(s.iterations > cap, || format!("{} iterations over the cap {cap}", s.iterations)),
            broken_if((s.status == Status::Converged) == s.diagnosis.is_some(), || {
                "a diagnosis iff not converged".into()
            }),
        ])
    }

    /// The report's solver on this input, advanced in chunks within `budget` passes.
    #[allow(clippy::too_many_arguments)]
    fn report_case(
        chain: &Chain,
        start: Variables,
        target: Point2<f64>,
        options: ReportOptions,
        chunk: u64,
        budget: u64,
        long: &Cell<u64>,
        fail_long: bool,
    ) -> Check {
        let mut run = match ReportRun::new(chain, &start, target, &options) {
            Ok(run) => run,
            Err(e) => return Check::Rejected(e.to_string(), &["target", "tolerance", "iterations", "start pose"]),
        };
        let mut checks = Vec::new();
        while run.passes() < budget {
            if let Some(solution) = run.advance(chunk.min(budget - run.passes()).max(1)) {
                let cap = options.max_iterations;
                checks.push(solution_checks(chain, &solution, options.tolerance, cap));
                if solution.iterations < cap && solution.status != Status::Converged {
                    checks.push(broken_if(solution.status != Status::Stagnated, || {
                        "stopped early but not as stagnated".into()
                    }));
                }
                return Check::All(checks);
            }
            if run.passes() < 3 * chunk {
                checks.push(ok(&run.snapshot()));
            }
        }
        long.set(long.get() + 1);
        checks.push(ok(&run.snapshot()));
        checks.push(broken_if(fail_long, || format!("still running after {budget} passes")));
        Check::All(checks)
    }

    // ---- the state's actions ------------------------------------------------------

    fn hostile_action() -> impl Strategy<Value = Action> {
        let x = hostile(-120.0..120.0);
        let pair = (x.clone(), x.clone()).prop_map(|(a, b)| [a, b]);
        let angle = hostile(-4.0..4.0);
        prop_oneof![
            finger().prop_map(Action::SelectFinger),
            prop_oneof![Just(ModelKind::Free), Just(ModelKind::Coupled)].prop_map(Action::SelectModel),
            hostile(-3.0..3.0).prop_map(Action::SetCoupling),
            (0..5usize, any::<bool>(), angle.clone()).prop_map(|(joint, min, value)| Action::SetLimit {
                joint,
                bound: if min { Bound::Min } else { Bound::Max },
                value
            }),
            (0..4usize, angle.clone()).prop_map(|(joint, value)| Action::SetJointAngle { joint, value }),
            pair.clone().prop_map(Action::SetTarget),
            x.clone().prop_map(Action::SnapTargetToWall),
            hostile(1e-6..1.0).prop_map(Action::SetTolerance),
            cap().prop_map(Action::SetMaxIterations),
            prop_oneof![Just(StartPose::Current), Just(StartPose::ReportGuess)].prop_map(Action::SelectStart),
            prop::sample::select(vec![SolverChoice::Report, SolverChoice::Robust, SolverChoice::Closed])
                .prop_map(Action::SelectSolver),
            pair.clone().prop_map(Action::DragTarget),
            Just(Action::ReleaseTarget),
            Just(Action::Play),
            Just(Action::Pause),
            Just(Action::StepForward),
            Just(Action::StepBack),
            Just(Action::Tick),
            hostile(0.0..100.0).prop_map(Action::SetSpeed),
            any::<usize>().prop_map(Action::ShowIteration),
            Just(Action::Reset),
            prop::sample::select(vec![0u64, 1, 1_000, 20_000]).prop_map(|passes| Action::Advance { passes }),
            Just(Action::Cancel),
            prop_oneof![Just(WallMode::Waypoints), Just(WallMode::Cartesian)].prop_map(Action::RunWallSequence),
            (pair.clone(), hostile(0.0..10.0)).prop_map(|(centre, factor)| Action::ZoomAt { centre, factor }),
            pair.prop_map(|by| Action::Pan { by }),
            Just(Action::FitView),
            query_text().prop_map(|q| Action::LoadShared(SharedScene::from_query(&q).0)),
        ]
    }

    /// The numbers of a solution, checked without formatting its (possibly long) trace.
    fn solution_finite(s: &Solution) -> bool {
        let f = |v: &[f64]| v.iter().all(|x| x.is_finite());
        f(s.variables.as_slice())
            && f(s.q.as_slice())
            && f(&[s.tip.x, s.tip.y, s.residual])
            && s.trace.iter().all(|it| {
                f(it.variables.as_slice()) && f(it.q.as_slice()) && f(&[it.tip.x, it.tip.y, it.error.x, it.error.y])
            })
    }

    fn state_checks(before: &AppState, after: &AppState) -> Check {
        let mut checks = vec![
            ok(&(
                after.pose(),
                after.target(),
                after.view(),
                after.wall_y(),
                after.coupling(),
                &after.limits(),
                &after.chain(),
            )),
            ok(&(&after.options(), after.speed(), &after.touch(), &after.headline(), after.shared())),
            Check::Ok(after.status_line()),
            Check::Ok(finger_ik::export::tips_json(after)),
            broken_if(after.solution().is_some_and(|s| !solution_finite(s)), || {
                let s = after.solution().map(|s| {
                    format!(
                        "{:?} {} {:?} {:?}",
                        s.status,
                        s.residual,
                        s.tip,
                        s.trace.iter().find(|it| !it.error.x.is_finite() || !it.error.y.is_finite())
                    )
                });
                format!("non-finite solution: {s:?}, target {:?}", after.target())
            }),
            broken_if(after.workspace().iter().flatten().flatten().any(|v| !v.is_finite()), || {
                "non-finite workspace".into()
            }),
            broken_if(after.solution().is_some_and(|s| after.shown() >= s.trace.len().max(1)), || {
                "shown past the trace".into()
            }),
            broken_if(!after.chain().within_limits(&after.chain().joint_angles(&after.pose()), 1e-9), || {
                "pose outside the limits".into()
            }),
            broken_if(after.solver() == SolverChoice::Closed && !after.closed_form_applies(), || {
                "the closed form is chosen for a chain it cannot solve (the free 3-joint finger)".into()
            }),
        ];
        if let Some(n) = after.notice() {
            checks.push(Check::Rejected(format!("{}: {}", n.input, n.message), &[]));
            // A refusal leaves everything as it was; a notice of a taken input says what else
            // changed with it (the closed form giving way to the robust solver on the free finger).
            if n.refused {
                let quiet = after.clone().without_notice();
                let was = before.clone().without_notice();
                checks.push(broken_if(quiet != was, || format!("refused ({}) but the state changed", n.message)));
            }
        }
        Check::All(checks)
    }

    // ---- parser inputs ----------------------------------------------------------------

    /// Text that is nearly a number, angle, list or point: numbers in every form, suffixes,
    /// separators, blanks and junk, glued together.
    fn near_valid() -> impl Strategy<Value = String> {
        let number = prop_oneof![
            any::<f64>().prop_map(|v| format!("{v}")),
            any::<f64>().prop_map(|v| format!("{v:e}")),
            (-1000i64..1000).prop_map(|v| v.to_string()),
            Just("1e999".to_string()),
            Just("-1e-999".to_string()),
            Just("NaN".to_string()),
            Just("inf".to_string()),
            Just("-infinity".to_string()),
            Just(".5".to_string()),
            Just("5.".to_string()),
            Just("+3".to_string()),
            Just("0x10".to_string()),
            Just("1_000".to_string()),
            Just("١٢".to_string()),
        ];
        let piece = prop_oneof![
            4 => number,
            1 => prop::sample::select(vec!["deg", "°", "rad", " deg", "degrees", ",", ";", " ", "", "\t", ",,", "e", "-", "\u{0}", "<script>", "%2C"])
                .prop_map(str::to_string),
        ];
        prop::collection::vec(piece, 0..8).prop_map(|parts| parts.concat())
    }

    /// Valid numbers, angles and lists, as people write them.
    fn valid_text() -> impl Strategy<Value = String> {
        let item = (-1e6..1e6f64, prop::sample::select(vec!["", "", "deg", "rad", "°"]), any::<bool>())
            .prop_map(|(v, suffix, pad)| if pad { format!(" {v}{suffix} ") } else { format!("{v}{suffix}") });
        (prop::collection::vec(item, 1..5), prop::sample::select(vec![",", " ", ";"]))
            .prop_map(|(items, sep)| items.join(sep))
    }

    fn any_text() -> impl Strategy<Value = String> {
        prop_oneof![3 => valid_text(), 3 => near_valid(), 1 => any::<String>(), 1 => ".{0,40}"]
    }

    /// Query strings: real scenes with one field mangled, and junk.
    fn query_text() -> impl Strategy<Value = String> {
        let key = prop::sample::select(vec![
            "finger", "model", "k", "lim", "wall", "target", "solver", "tol", "iter", "start", "pose", "fk", "seq",
            "shown", "view", "zoom", "", "%66inger",
        ]);
        let value = prop_oneof![
            near_valid(),
            any::<String>(),
            prop::sample::select(vec!["index", "thumb", "coupled", "closed", "current", "waypoints", "1"])
                .prop_map(str::to_string)
        ];
        let base = prop::sample::select(vec![
            SharedScene::default().to_query(),
            "finger=thumb&model=free&lim=-1,0.1,-1.3,0.1".to_string(),
            "finger=ring&solver=robust&start=current&pose=0.1,-0.2,-0.3&fk=1&shown=3".to_string(),
            String::new(),
        ]);
        (base, prop::collection::vec((key, value), 0..4), any::<bool>()).prop_map(|(base, extra, question)| {
            let mut q = if question { format!("?{base}") } else { base };
            for (k, v) in extra {
                q.push('&');
                q.push_str(k);
                q.push('=');
                q.push_str(&v);
            }
            q
        })
    }

    fn json_text() -> impl Strategy<Value = String> {
        let value = prop_oneof![
            any::<f64>().prop_map(|v| format!("{v}")),
            near_valid().prop_map(|v| format!("{v:?}")),
            near_valid().prop_map(|v| format!("[{v}]")),
            any::<String>().prop_map(|v| format!("{v:?}")),
            prop::sample::select(vec!["true", "false", "null", "{}", "[", "\"\\u12\"", "-", "1e999", "[1,]"])
                .prop_map(str::to_string),
        ];
        let key =
            prop::sample::select(vec!["finger", "model", "k", "lim", "tol", "iter", "view", "shown", "format", "x"]);
        let fields = prop::collection::vec((key, value), 0..5);
        prop_oneof![
            3 => fields.prop_map(|f| format!("{{{}}}", f.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect::<Vec<_>>().join(","))),
            1 => Just(SharedScene::default().to_json()),
            1 => any::<String>(),
            1 => Just(SharedScene::default().to_json()).prop_flat_map(|j| (Just(j.clone()), 0..j.len()).prop_map(|(j, cut)| j.get(..cut).unwrap_or_default().to_string())),
        ]
    }

    /// A shared scene read back: every notice well formed, and the scene valid (a page loads
    /// it without a notice) and reproduced by its own link and file.
    fn scene_checks(scene: &SharedScene, notices: &[finger_ik::state::Notice]) -> Check {
        let mut checks = vec![ok(scene)];
        for n in notices {
            checks.push(Check::Rejected(n.message.clone(), &[]));
            checks.push(broken_if(n.message.len() > 600, || format!("a notice of {} bytes", n.message.len())));
        }
        let again = SharedScene::from_query(&scene.to_query());
        checks.push(broken_if(again != (scene.clone(), vec![]), || {
            format!("the link does not reproduce {scene:?}: {again:?}")
        }));
        let file = SharedScene::from_json(&scene.to_json());
        checks.push(broken_if(file != (scene.clone(), vec![]), || {
            format!("the file does not reproduce {scene:?}: {file:?}")
        }));
        Check::All(checks)
    }

    pub fn run() -> i32 {
        std::panic::set_hook(Box::new(|info| {
            LAST_PANIC.with(|p| *p.borrow_mut() = info.to_string());
        }));
        watchdog::spawn();
        let env = |name: &str| std::env::var(name).ok().and_then(|v| v.trim().parse::<u64>().ok());
        let mut h = Harness {
            cases: env("ROBUSTNESS_CASES").map_or(96, |c| c.clamp(1, u64::from(u32::MAX)) as u32),
            passes: env("ROBUSTNESS_PASSES").unwrap_or(50_000).max(1),
            seed: env("ROBUSTNESS_SEED").unwrap_or(2026),
            total: 0,
            panics: 0,
            non_finite: 0,
            failures: Vec::new(),
            entry: 0,
            only: std::env::var("ROBUSTNESS_ONLY").ok(),
        };
        let budget = h.passes;
        let fail_long = budget >= 5_000_000;
        println!(
            "robustness: {} cases per entry point (ROBUSTNESS_CASES), report runs within {budget} passes, seed {}",
            h.cases, h.seed
        );

        // ---- the core ----
        h.entry("ChainSpec::build", 2.0, any_spec(), |spec| {
            let built = spec.build();
            let bad_length = spec.lengths.iter().any(|l| !(l.is_finite() && *l > 0.0));
            let bad_limit = spec.limits.iter().any(|l| !(l.min.is_finite() && l.max.is_finite() && l.min <= l.max));
            let bad_ratio = matches!(spec.model, Model::Coupled { ratio } if !ratio.is_finite());
            Check::All(vec![
                result(&built, &["phalanx", "link lengths", "joint", "coupling", "coupled"]),
                broken_if(built.is_ok() && (bad_length || bad_limit || bad_ratio), || {
                    "an invalid spec was accepted".into()
                }),
                broken_if(built.as_ref().is_ok_and(|c| c.variable_limits().iter().any(|l| l.min > l.max)), || {
                    "empty variable limit".into()
                }),
            ])
        });
        // Joint angles up to 10¹⁵ rad: beyond that, FK's running sum θM + θP + θD can overflow
        // (f64::MAX + f64::MAX = ∞), a limit of the direct API listed in the report; every path
        // from the page, the CLI or the solvers clamps the angles into the limits first.
        let q_range = prop_oneof![4 => -4.0..4.0f64, 1 => -1e6..1e6f64, 1 => special().prop_filter("finite", |v| v.is_finite() && v.abs() <= 1e15)];
        let qs = (q_range.clone(), q_range.clone(), q_range).prop_map(|(a, b, c)| JointAngles::new(a, b, c));
        let values = prop::collection::vec(hostile(-4.0..4.0), 0..5);
        h.entry(
            "Chain geometry (tip, pose, transforms, Jacobian, clamp, limits, variables_from)",
            1.0,
            (valid_chain(), qs, values),
            |(chain, q, values)| {
                let u = chain.clamp(&q);
                let joints = chain.joint_angles(&u);
                let transforms: Vec<_> = (0..chain.joint_count()).map(|j| chain.link_transform(j, &q)).collect();
                let tip = chain.tip(&q);
                Check::All(vec![
                    ok(&(tip, chain.pose(&q), chain.pose_by_transforms(&q), chain.chain_transform(&q), transforms)),
                    ok(&(
                        chain.jacobian(&u),
                        u,
                        joints,
                        chain.limit_centre(),
                        chain.held_joints(&u, 1e-9),
                        chain.is_singular(&u),
                    )),
                    broken_if(!chain.within_limits(&joints, 1e-12), || {
                        format!("clamped {u:?} gives {joints:?} outside the limits")
                    }),
                    broken_if(tip.coords.norm() > chain.total_length() * (1.0 + 1e-12), || {
                        "tip beyond the chain's length".into()
                    }),
                    result(&chain.variables_from(&values, "--start"), &["--start"]),
                ])
            },
        );
        h.entry("Chain::radial_reach", 1.0, valid_chain(), |chain| {
            let r = chain.radial_reach();
            let tip = |q: &JointAngles| chain.tip(q).coords.norm();
            Check::All(vec![
                ok(&r),
                broken_if(
                    r.r_min.partial_cmp(&(r.r_max + 1e-9 * r.r_max.max(1.0))) == Some(std::cmp::Ordering::Greater)
                        || r.r_min.is_nan(),
                    || format!("r_min {} > r_max {}", r.r_min, r.r_max),
                ),
                broken_if((tip(&r.q_max) - r.r_max).abs() > 1e-9 * r.r_max.max(1e-9), || {
                    "q_max does not attain r_max".into()
                }),
            ])
        });
        let passes_cell = Cell::new(0u64);
        let long = Cell::new(0u64);
        h.entry(
            "Chain::solve_report / ReportRun (advance, snapshot)",
            1.0,
            (
                valid_chain(),
                hostile_pose(),
                (hostile(-1.5..1.5), hostile(-1.5..1.5)),
                report_options(),
                prop::sample::select(vec![1u64, 7, 1000, 10_000, u64::MAX]),
            ),
            |(chain, start, (x, y), options, chunk)| {
                let target = Point2::new(x * chain.total_length(), y * chain.total_length());
                passes_cell.set(passes_cell.get() + 1);
                report_case(&chain, start, target, options, chunk, budget, &long, fail_long)
            },
        );
        if long.get() > 0 {
            println!(
                "robustness:   ({} report runs were still going after {budget} passes: counted as long, see ROBUSTNESS_PASSES)",
                long.get()
            );
        }
        h.entry(
            "Chain::solve_dls",
            1.0,
            (valid_chain(), hostile_pose(), (hostile(-1.5..1.5), hostile(-1.5..1.5)), dls_options()),
            |(chain, start, (x, y), options)| {
                let target = Point2::new(x * chain.total_length(), y * chain.total_length());
                match chain.solve_dls(&start, target, &options) {
                    Ok(s) => {
                        let bound = (u64::from(options.restarts) + 1).saturating_mul(options.max_iterations_per_start);
                        Check::All(vec![
                            solution_checks(&chain, &s, options.tolerance, options.max_iterations),
                            broken_if(s.iterations > bound, || {
                                format!("{} steps over (restarts + 1) × per-start cap {bound}", s.iterations)
                            }),
                            broken_if(s.status == Status::Stagnated, || {
                                "the robust solver never stagnates as the report's".into()
                            }),
                        ])
                    }
                    Err(e) => Check::Rejected(
                        e.to_string(),
                        &["target", "tolerance", "iterations", "start pose", "solver option"],
                    ),
                }
            },
        );
        h.entry(
            "Chain::solve_closed / ClosedForm::nearest / joint_jump",
            1.0,
            (valid_chain(), hostile_point(100.0), prop::option::of(hostile(-4.0..4.0)), hostile_pose()),
            |(chain, target, phi, near)| {
                match chain.solve_closed(target, phi) {
                    Ok(form) => {
                        // The pose to stay near comes in as every caller reads one: checked by
                        // variables_from (a NaN is refused there, naming the start pose), then clamped.
                        let near = match chain.variables_from(&near.as_slice()[..chain.dof()], "start pose") {
                            Ok(u) => u,
                            Err(e) => return Check::Rejected(e.to_string(), &["start pose"]),
                        };
                        let q = chain.joint_angles(&chain.clamp(&near));
                        let nearest = form.nearest(&q).copied();
                        let outside = form.solutions.iter().any(|s| !chain.within_limits(&s.q, 1e-9));
                        let scale = chain.total_length().max(target.coords.norm());
                        let off =
                            form.solutions.iter().any(|s| (chain.tip(&s.q) - target).norm() > 1e-6 * scale.max(1.0));
                        Check::All(vec![
                            ok(&form),
                            ok(&(nearest, nearest.map(|n| joint_jump(&n.q, &q)))),
                            Check::Ok(form.reason.map(|r| r.to_string()).unwrap_or_default()),
                            broken_if(outside, || "an exact pose outside the limits".into()),
                            broken_if(off, || "an exact pose whose tip is off the target".into()),
                        ])
                    }
                    Err(e) => Check::Rejected(e.to_string(), &["target", "tip angle"]),
                }
            },
        );
        h.entry(
            "slide_waypoints",
            0.5,
            (
                valid_chain(),
                hostile_pose(),
                prop::collection::vec(hostile_point(60.0), 0..4),
                hostile(-60.0..60.0),
                (hostile(1e-4..1.0), prop::sample::select(vec![0u64, 1, 5, 60])),
            ),
            |(chain, start, targets, wall, (tolerance, max_iterations))| {
                let options = ReportOptions { tolerance, max_iterations };
                match slide_waypoints(&chain, &start, &targets, wall, &options) {
                    Ok(run) => Check::All(
                        run.steps
                            .iter()
                            .map(|s| solution_checks(&chain, &s.solution, tolerance, max_iterations))
                            .chain([ok(&run.departure), ok(&run.joint_path_departure), ok(&run.overshoot)])
                            .collect(),
                    ),
                    Err(e) => {
                        Check::Rejected(e.to_string(), &["target", "tolerance", "iterations", "start pose", "wall"])
                    }
                }
            },
        );
        h.entry(
            "slide_cartesian",
            0.5,
            (
                valid_chain(),
                prop_oneof![3 => prop::array::uniform3(-2.0..2.0f64).prop_map(|[a, b, c]| Variables::new(a, b, c)), 1 => hostile_pose()],
                prop::collection::vec(prop_oneof![4 => -3.0..3.0f64, 1 => special()], 0..3),
                prop_oneof![3 => Just(true), 1 => Just(false)],
                hostile(-30.0..30.0),
                prop_oneof![3 => 0.05..1.0f64, 1 => special()],
                prop::option::of(hostile(0.01..1.0)),
            ),
            |(chain, start, dxs, on_wall, wall, step, jump)| {
                let u = chain.clamp(&start);
                let tip = chain.tip(&chain.joint_angles(&u));
                let h = if on_wall { tip.y } else { wall };
                let targets: Vec<Point2<f64>> = dxs.iter().map(|dx| Point2::new(tip.x + dx, h)).collect();
                let mut options = CartesianOptions::with_step(h, step);
                if let Some(j) = jump {
                    options.max_joint_jump = j;
                }
                let start = if on_wall { u } else { start };
                match slide_cartesian(&chain, &start, &targets, &options) {
                    Ok(run) => {
                        let outside = run.steps.iter().any(|s| !chain.within_limits(&s.q, 1e-9));
                        Check::All(vec![
                            ok(&run),
                            Check::Ok(run.failure.as_ref().map(|f| f.to_string()).unwrap_or_default()),
                            broken_if(outside, || "a sliding pose outside the limits".into()),
                        ])
                    }
                    Err(e) => Check::Rejected(e.to_string(), &["target", "start", "wall", "step", "joint jump", "path"]),
                }
            },
        );
        h.entry(
            "report_weakness / random_reachable_target",
            0.5,
            (valid_chain(), 0..4usize, any::<u64>()),
            |(chain, n, seed)| {
                let mut rng = SplitMix64::new(seed);
                let (u, tip) = random_reachable_target(&chain, &mut rng);
                let reach = chain.radial_reach().r_max;
                Check::All(vec![
                    ok(&(u, tip)),
                    broken_if(tip.coords.norm() > reach * (1.0 + 1e-9) + 1e-12, || {
                        "a reachable target beyond r_max".into()
                    }),
                    result(&report_weakness(&chain, n, seed), &[]),
                ])
            },
        );
        let entry = prop_oneof![4 => -1e3..1e3f64, 1 => Just(0.0), 1 => -1e-200..1e-200f64, 1 => -1e150..1e150f64];
        h.entry("pseudo_inverse", 1.0, prop::array::uniform6(entry), |m| {
            let j = Matrix2x3::from_row_slice(&m);
            let p = pseudo_inverse(&j);
            // The Moore–Penrose identity J·J⁺·J = J, to rounding, where J is not extreme.
            let moderate = m.iter().all(|v| v.abs() < 1e6 && (v.abs() > 1e-100 || *v == 0.0));
            let scale = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let identity = (j * p * j - j).amax();
            Check::All(vec![
                ok(&p),
                broken_if(moderate && identity > 1e-9 * scale.max(1.0), || format!("J J⁺ J − J = {identity}")),
            ])
        });

        // ---- the analysis ----
        h.entry(
            "Workspace::of / contains / pose_at / area / extremes",
            0.5,
            (valid_chain(), hostile_point(100.0)),
            |(chain, p)| {
                let ws = Workspace::of(&chain);
                let pose = ws.pose_at(p);
                let bad_pose = pose.as_ref().is_ok_and(|q| q.is_some_and(|q| !chain.within_limits(&q, 1e-9)));
                Check::All(vec![
                    ok(&ws),
                    ok(&(ws.area(), ws.extremes(), ws.boundary_points().count())),
                    result(&ws.contains(p), &["point"]),
                    result(&pose, &["point"]),
                    broken_if(bad_pose, || "a workspace pose outside the limits".into()),
                    broken_if(ws.area() < 0.0 || ws.area().is_nan(), || "negative area".into()),
                ])
            },
        );
        h.entry(
            "reachable_orientations / pose_with_tip_angle",
            1.0,
            (valid_chain(), hostile_point(100.0), hostile(-4.0..4.0)),
            |(chain, p, phi)| {
                let pose = pose_with_tip_angle(&chain, p, phi);
                let bad = pose.as_ref().is_ok_and(|q| q.is_some_and(|q| !chain.within_limits(&q, 1e-9)));
                Check::All(vec![
                    result(&reachable_orientations(&chain, p), &["point"]),
                    result(&pose, &["point", "tip angle"]),
                    broken_if(bad, || "a pose with the tip angle outside the limits".into()),
                ])
            },
        );
        h.entry("region_with_tip_angle", 0.5, (valid_chain(), hostile(-4.0..4.0)), |(chain, phi)| {
            result(&region_with_tip_angle(&chain, phi), &["tip angle"])
        });
        h.entry(
            "wall: touch intervals and contacts (with and without penetration)",
            1.0,
            (valid_chain(), hostile(-80.0..80.0)),
            |(chain, wall)| {
                Check::All(vec![
                    result(&touch_intervals(&chain, wall), &["wall"]),
                    result(&touch_contacts(&chain, wall), &["wall"]),
                    result(&touch_intervals_without_penetration(&chain, wall), &["wall"]),
                    result(&touch_contacts_without_penetration(&chain, wall), &["wall"]),
                ])
            },
        );
        h.entry(
            "wall: wall_cases / analyse_wall / wall_claims",
            0.5,
            (valid_chain(), hostile(-80.0..80.0)),
            |(chain, wall)| {
                Check::All(vec![
                    result(&wall_cases(&chain, wall), &["wall"]),
                    result(&analyse_wall(&chain, wall), &["wall"]),
                    result(&wall_claims(wall), &["wall"]),
                ])
            },
        );
        h.entry(
            "wall: contact_curves",
            0.5,
            (valid_chain(), hostile(-80.0..80.0), prop::sample::select(vec![0usize, 1, 2, 9, 1000, 1001, usize::MAX])),
            |(chain, wall, count)| {
                // 1000 curves are valid but slow in debug: draw them on the catalogue finger only.
                let chain = if count == 1000 { Chain::report_index() } else { chain };
                result(&contact_curves(&chain, wall, count), &["wall", "contact curves"])
            },
        );

        // ---- the state ----
        // (At the nightly size this entry found a sequence that froze: a coupling ratio of 10³⁰⁰
        // after a wall sequence; see tests/regressions/robustness.rs.)
        h.entry(
            "AppState::apply (random action sequences)",
            0.5,
            prop::collection::vec(hostile_action(), 1..10),
            |actions| {
                let mut state = AppState::default();
                let mut checks = Vec::new();
                for action in actions {
                    let before = state.clone();
                    state.apply(action);
                    checks.push(state_checks(&before, &state));
                }
                checks.push(ok(&Scene::of_state(&state, true)));
                Check::All(checks)
            },
        );

        // ---- the parsers (fuzz) ----
        h.entry("parse_number", 2.0, any_text(), |text| {
            let r = parse_number(&text, "--fuzz");
            let round = r.as_ref().ok().map(|v| parse_number(&format!("{v}"), "--fuzz"));
            Check::All(vec![syntax(&r), broken_if(round.is_some_and(|again| again != r), || "no round trip".into())])
        });
        h.entry("parse_angle", 2.0, any_text(), |text| {
            let r = parse_angle(&text, "--fuzz");
            let round = r.as_ref().ok().map(|v| parse_angle(&format!("{v}rad"), "--fuzz"));
            Check::All(vec![syntax(&r), broken_if(round.is_some_and(|again| again != r), || "no round trip".into())])
        });
        h.entry("parse_list (numbers and angles)", 2.0, any_text(), |text| {
            let numbers = parse_list(&text, "--fuzz", parse_number);
            let angles = parse_list(&text, "--fuzz", parse_angle);
            let round = numbers.as_ref().ok().map(|v| {
                parse_list(&v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(","), "--fuzz", parse_number)
            });
            Check::All(vec![
                syntax(&numbers),
                syntax(&angles),
                broken_if(round.is_some_and(|again| again != numbers), || "no round trip".into()),
            ])
        });
        h.entry("parse_point / parse_points", 2.0, any_text(), |text| {
            let point = parse_point(&text, "--fuzz");
            let points = parse_points(&text, "--fuzz");
            let round = points.as_ref().ok().map(|ps| {
                parse_points(&ps.iter().map(|p| format!("{},{}", p[0], p[1])).collect::<Vec<_>>().join(" "), "--fuzz")
            });
            Check::All(vec![
                syntax(&point),
                syntax(&points),
                broken_if(round.is_some_and(|again| again != points), || "no round trip".into()),
            ])
        });
        h.entry("SharedScene::from_query (links)", 2.0, query_text(), |q| {
            let (scene, notices) = SharedScene::from_query(&q);
            scene_checks(&scene, &notices)
        });
        h.entry("SharedScene::from_json (scene files)", 2.0, json_text(), |j| {
            let (scene, notices) = SharedScene::from_json(&j);
            scene_checks(&scene, &notices)
        });
        let cli = env!("CARGO_BIN_EXE_finger");
        h.entry(
            "the finger CLI (hostile arguments)",
            0.25,
            (
                prop::sample::select(vec!["fk", "ik", "workspace", "wall", "slide", "orient"]),
                prop::sample::select(vec![
                    "--q",
                    "--target",
                    "--lengths",
                    "--coupling",
                    "--tol",
                    "--max-iter",
                    "--start",
                    "--wall-y",
                    "--targets",
                    "--step",
                ]),
                any_text(),
            ),
            |(command, flag, value)| {
                let value = value.replace('\0', "");
                let out = std::process::Command::new(cli).args([command, flag, &value]).output();
                match out {
                    Ok(out) => {
                        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
                        Check::All(vec![
                            broken_if(out.status.code() == Some(101) || stderr.contains("panicked"), || {
                                format!("the CLI panicked: {stderr}")
                            }),
                            broken_if(!out.status.success() && stderr.trim().is_empty(), || {
                                "a failure without a message".into()
                            }),
                            Check::Ok(String::from_utf8_lossy(&out.stdout).to_string()),
                        ])
                    }
                    Err(e) => Check::Broken(format!("the CLI did not start: {e}")),
                }
            },
        );

        // ---- an iteration cap of 10⁹ on hard targets: bounded work ----
        let hard_cases = h.only.as_ref().is_none_or(|only| "cap 10⁹ on hard targets".contains(only.as_str()));
        match if hard_cases { catch_unwind(no_hang_cases) } else { Ok(0) } {
            Ok(hard) => {
                println!("robustness: cap 10⁹ on hard targets — {hard} cases, every solver returned within its bound");
                h.total += hard;
            }
            Err(_) => h.failures.push(format!("cap 10⁹ on hard targets: {}", LAST_PANIC.with(|p| p.borrow().clone()))),
        }

        println!(
            "robustness: total — {} cases, {} panics, {} non-finite, {} failures",
            h.total,
            h.panics,
            h.non_finite,
            h.failures.len()
        );
        for f in &h.failures {
            println!("robustness: FAILED {f}");
        }
        // The line `.ci/test` counts: one "test" per entry point that held.
        if h.failures.is_empty() {
            println!("test result: ok. 1 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out");
            0
        } else {
            println!("test result: FAILED. 0 passed; 1 failed; 0 ignored; 0 measured; 0 filtered out");
            1
        }
    }

    /// Every solver with a cap of 10⁹ on hard targets returns after a bounded number of passes:
    /// the report's by a fixed point or a cycle (exactly the result of the whole loop), the
    /// robust one by stagnation within (restarts + 1) × its per-start cap. Panics on failure.
    fn no_hang_cases() -> u64 {
        let cap = 1_000_000_000;
        let mut count = 0;
        let straight = Variables::new(0.0, 0.0, 0.0);
        let outside = Variables::new(5.0, 5.0, 5.0);
        for finger in Finger::ALL {
            for model in [Model::Free, Model::REPORT_COUPLED] {
                let Ok(chain) = Chain::finger(finger, model) else { continue };
                let reach = chain.radial_reach();
                let targets = [
                    Point2::new(reach.r_max * 1.5, 0.0),
                    Point2::new(-reach.r_max * 0.9, -reach.r_max * 0.3),
                    Point2::new(reach.r_min * 0.5, 0.0),
                    Point2::new(0.0, 0.0),
                ];
                for start in [REPORT_START, straight, outside] {
                    for target in targets {
                        let options = ReportOptions { tolerance: 0.01, max_iterations: cap };
                        let s = chain.solve_report(&start, target, &options).expect("valid input");
                        let computed = s.trace.len() as u64 + s.trace_gap.map_or(0, |g| g.passes);
                        assert!(
                            computed <= 2 * STAGNATION_PASSES,
                            "{finger:?} {model:?} from {start:?} to {target}: {computed} passes"
                        );
                        assert!(
                            s.status == Status::Converged || s.repeats_from.is_some() || s.status == Status::Stagnated
                        );
                        let dls = DlsOptions { max_iterations: cap, ..DlsOptions::default() };
                        let r = chain.solve_dls(&start, target, &dls).expect("valid input");
                        assert!(
                            r.iterations <= (u64::from(dls.restarts) + 1) * dls.max_iterations_per_start,
                            "{}",
                            r.iterations
                        );
                        assert_ne!(
                            r.status,
                            Status::IterationLimit,
                            "the robust solver stops on stagnation, not on the cap"
                        );
                        count += 2;
                    }
                }
            }
        }
        count
    }
}
