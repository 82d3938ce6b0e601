//! The application state, its typed actions and the pure update function [`AppState::apply`].
//!
//! The page keeps one `AppState`; components dispatch [`Action`]s and read slices of it, and
//! never do kinematics themselves. Because `apply` is pure it is tested natively. Bad input is
//! never applied half-way: the state keeps its last good values and carries a [`Notice`] that
//! names the input, the rule and a hint.

use nalgebra::Point2;

use crate::analysis::wall::touch_intervals;
use crate::analysis::workspace::Workspace;
use crate::scene::ViewBox;
use crate::kinematics::{
    Chain, ChainSpec, DlsOptions, Finger, InputError, JointLimit, Model, Status, REPORT_COUPLING, REPORT_MAX_ITERATIONS,
    REPORT_START, REPORT_TOLERANCE, REPORT_WALL_Y, ReportOptions, Solution, Variables, joint_names,
};

/// Which joint model the user chose (the ratio is kept separately so it survives a switch).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// Every joint independent.
    Free,
    /// θD = k·θP.
    Coupled,
}

/// Where a solve starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartPose {
    /// From the pose currently shown.
    Current,
    /// From the report's initial guess (−π/6, 0, 0).
    ReportGuess,
}

/// Which solver runs when the target moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverChoice {
    /// The report's Newton step with the pseudo-inverse and a clamp.
    Report,
    /// Damped least squares with the limits inside the step and restarts.
    Robust,
}

impl SolverChoice {
    /// The name shown in the solver menu.
    pub fn label(self) -> &'static str {
        match self {
            Self::Report => "report (Newton + pinv)",
            Self::Robust => "robust (damped LSQ)",
        }
    }
}

/// The slowest and fastest animation speeds, in iterations per second.
pub const SPEED_RANGE: (f64, f64) = (0.5, 60.0);

/// Which end of a joint limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// The lower bound.
    Min,
    /// The upper bound.
    Max,
}

/// Something the user should read: an input that was refused, with why.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// The control the input came from, e.g. "PIP min".
    pub input: String,
    /// The message: the rule broken and a hint.
    pub message: String,
}

/// Everything the user can change, as typed actions.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// Choose a finger of the catalogue (limits reset to its defaults).
    SelectFinger(Finger),
    /// Choose the joint model.
    SelectModel(ModelKind),
    /// Set the coupling ratio k of θD = k·θP.
    SetCoupling(f64),
    /// Set one bound of one joint's limit (radians).
    SetLimit {
        /// Joint index, palm first.
        joint: usize,
        /// Which bound.
        bound: Bound,
        /// The new value (rad).
        value: f64,
    },
    /// Set one joint angle directly (forward kinematics mode; radians).
    SetJointAngle {
        /// Variable index, palm first.
        joint: usize,
        /// The new angle (rad).
        value: f64,
    },
    /// Move the target (mm) and solve.
    SetTarget([f64; 2]),
    /// Place the target on the wall line at this x (mm) and solve.
    SnapTargetToWall(f64),
    /// Set the solver tolerance (mm).
    SetTolerance(f64),
    /// Set the solver's iteration cap.
    SetMaxIterations(u64),
    /// Choose where solves start.
    SelectStart(StartPose),
    /// Choose the solver.
    SelectSolver(SolverChoice),
    /// Move the target while dragging: solve at once and show the converged pose.
    DragTarget([f64; 2]),
    /// The drag ended: replay the iterations of the last solve from the start.
    ReleaseTarget,
    /// Start playing the iterations (from the start if the last one is shown).
    Play,
    /// Stop playing.
    Pause,
    /// Show the next iteration.
    StepForward,
    /// Show the previous iteration.
    StepBack,
    /// One animation tick while playing: the next iteration, stopping at the last.
    Tick,
    /// Set the animation speed (iterations per second).
    SetSpeed(f64),
    /// Show iteration `n` of the current trace (clamped to the trace).
    ShowIteration(usize),
    /// Back to the report's defaults.
    Reset,
    /// Zoom the canvas about a world point (mm) that stays where it is on screen; a factor
    /// above 1 zooms in. Clamped between [`MIN_VIEW_MM`] and [`MAX_VIEW_REACHES`] reaches.
    ZoomAt {
        /// The point kept fixed (mm).
        centre: [f64; 2],
        /// How much larger things get (> 0).
        factor: f64,
    },
    /// Move the view by this many millimetres (the picture moves the other way).
    Pan {
        /// The shift of the view box (mm).
        by: [f64; 2],
    },
    /// Show the finger's whole reach again.
    FitView,
}

/// The narrowest view (mm): deep enough to see the report's 0.01 mm back-and-forth on the wall.
pub const MIN_VIEW_MM: f64 = 0.02;
/// The widest view, in multiples of the finger's reach (its total length).
pub const MAX_VIEW_REACHES: f64 = 4.0;

/// The whole state of the page.
#[derive(Debug, Clone, PartialEq)]
pub struct AppState {
    /// The chosen finger.
    pub finger: Finger,
    /// The chosen model.
    pub model: ModelKind,
    /// The coupling ratio k (used when the model is coupled).
    pub coupling: f64,
    /// One limit per joint (rad).
    pub limits: Vec<JointLimit>,
    /// The validated chain built from the fields above.
    pub chain: Chain,
    /// The pose shown (the model's variables, rad).
    pub pose: Variables,
    /// The wall line y = h (mm).
    pub wall_y: f64,
    /// The IK target (mm).
    pub target: [f64; 2],
    /// The report solver's options.
    pub options: ReportOptions,
    /// Where solves start.
    pub start: StartPose,
    /// The last solve, if any.
    pub solution: Option<Solution>,
    /// The iteration of `solution` shown.
    pub shown: usize,
    /// The solver used.
    pub solver: SolverChoice,
    /// Whether the iterations are being played.
    pub playing: bool,
    /// Animation speed (iterations per second).
    pub speed: f64,
    /// The last refused input, if any.
    pub notice: Option<Notice>,
    /// The reachable workspace of the tip for the current chain: boundary loops (mm).
    pub workspace: Vec<Vec<[f64; 2]>>,
    /// Where the tip can touch the wall line: x-intervals (mm).
    pub touch: Vec<[f64; 2]>,
    /// The region of the plane the canvas shows (mm), before it is grown to the canvas's aspect.
    pub view: ViewBox,
}

impl Default for AppState {
    /// The report's scene: the coupled index finger solving run (1) to (12, −18).
    fn default() -> Self {
        let finger = Finger::Index;
        let chain = Chain::report_index();
        let view = ViewBox::fit_reach(&chain);
        let mut state = AppState {
            finger,
            model: ModelKind::Coupled,
            coupling: REPORT_COUPLING,
            limits: chain.limits().to_vec(),
            chain,
            pose: REPORT_START,
            wall_y: REPORT_WALL_Y,
            target: [12.0, REPORT_WALL_Y],
            options: ReportOptions { tolerance: REPORT_TOLERANCE, max_iterations: REPORT_MAX_ITERATIONS },
            start: StartPose::ReportGuess,
            solution: None,
            shown: 0,
            solver: SolverChoice::Report,
            playing: false,
            speed: 2.0,
            notice: None,
            workspace: Vec::new(),
            touch: Vec::new(),
            view,
        };
        state.analyse();
        state.solve();
        state
    }
}

impl AppState {
    /// Applies one action. Invalid input leaves every field as it was and sets `notice`.
    pub fn apply(&mut self, action: Action) {
        self.notice = None;
        match action {
            Action::SelectFinger(finger) => {
                let model = if finger == Finger::Thumb { ModelKind::Free } else { self.model };
                self.rebuild(finger, model, self.coupling, finger.default_limits(), "finger");
            }
            Action::SelectModel(model) => {
                self.rebuild(self.finger, model, self.coupling, self.limits.clone(), "model");
            }
            Action::SetCoupling(k) => {
                self.rebuild(self.finger, self.model, k, self.limits.clone(), "coupling ratio k");
            }
            Action::SetLimit { joint, bound, value } => {
                let names = joint_names(self.limits.len());
                let Some(&name) = names.get(joint) else {
                    return self.refuse("joint limit", format!("joint {joint} does not exist on this finger"));
                };
                let mut limits = self.limits.clone();
                let label = match bound {
                    Bound::Min => {
                        limits[joint].min = value;
                        format!("{name} min")
                    }
                    Bound::Max => {
                        limits[joint].max = value;
                        format!("{name} max")
                    }
                };
                self.rebuild(self.finger, self.model, self.coupling, limits, &label);
            }
            Action::SetJointAngle { joint, value } => {
                let symbols = self.chain.variable_symbols();
                let Some(&symbol) = symbols.get(joint) else {
                    return self.refuse("joint angle", format!("this model has no variable number {joint}"));
                };
                if !value.is_finite() {
                    return self.refuse(symbol, format!("{value} is not a finite angle (give degrees like -30)"));
                }
                let mut pose = self.pose;
                pose[joint] = value;
                self.pose = self.chain.clamp(&pose);
                self.solution = None;
                self.shown = 0;
            }
            Action::SetTarget(target) => {
                if let Err(e) = self.check_target(target) {
                    return self.refuse("target", e.to_string());
                }
                self.target = target;
                self.solve();
            }
            Action::SnapTargetToWall(x) => self.apply(Action::SetTarget([x, self.wall_y])),
            Action::SetTolerance(tolerance) => {
                self.set_options(ReportOptions { tolerance, ..self.options }, "tolerance");
            }
            Action::SetMaxIterations(max_iterations) => {
                self.set_options(ReportOptions { max_iterations, ..self.options }, "max iterations");
            }
            Action::SelectStart(start) => {
                self.start = start;
                self.solve();
            }
            Action::ShowIteration(n) => self.show(n),
            Action::SelectSolver(solver) => {
                self.solver = solver;
                self.solve();
            }
            Action::DragTarget(target) => {
                self.playing = false;
                self.apply(Action::SetTarget(target));
            }
            Action::ReleaseTarget => {
                if self.trace_len() > 1 {
                    self.show(0);
                    self.playing = true;
                }
            }
            Action::Play => {
                if self.shown + 1 >= self.trace_len() {
                    self.show(0);
                }
                self.playing = self.trace_len() > 1;
            }
            Action::Pause => self.playing = false,
            Action::StepForward => {
                self.playing = false;
                self.show(self.shown + 1);
            }
            Action::StepBack => {
                self.playing = false;
                self.show(self.shown.saturating_sub(1));
            }
            Action::Tick => {
                if self.playing {
                    self.show(self.shown + 1);
                    if self.shown + 1 >= self.trace_len() {
                        self.playing = false;
                    }
                }
            }
            Action::SetSpeed(speed) => {
                if speed.is_finite() && (SPEED_RANGE.0..=SPEED_RANGE.1).contains(&speed) {
                    self.speed = speed;
                } else {
                    self.refuse(
                        "speed",
                        format!(
                            "{speed} iterations per second: the speed must lie in [{}, {}] (e.g. 2)",
                            SPEED_RANGE.0, SPEED_RANGE.1
                        ),
                    );
                }
            }
            Action::Reset => *self = AppState::default(),
            Action::ZoomAt { centre, factor } => {
                if !(centre.iter().all(|v| v.is_finite()) && factor.is_finite() && factor > 0.0) {
                    return self.refuse("zoom", format!("zoom by {factor} about {centre:?}: give a finite point and a factor > 0"));
                }
                self.view = self.view.zoomed(centre, factor, MIN_VIEW_MM, MAX_VIEW_REACHES * self.chain.total_length());
            }
            Action::Pan { by } => {
                if !by.iter().all(|v| v.is_finite()) {
                    return self.refuse("pan", format!("pan by {by:?}: give finite millimetres"));
                }
                // Keep the centre of the view within the widest view of the finger, so it cannot get lost.
                let bound = 0.5 * MAX_VIEW_REACHES * self.chain.total_length();
                let v = self.view;
                let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
                let dx = (c[0] + by[0]).clamp(-bound, bound) - c[0];
                let dy = (c[1] + by[1]).clamp(-bound, bound) - c[1];
                self.view = ViewBox { x_min: v.x_min + dx, x_max: v.x_max + dx, y_min: v.y_min + dy, y_max: v.y_max + dy };
            }
            Action::FitView => self.view = ViewBox::fit_reach(&self.chain),
        }
    }

    /// Recomputes what depends only on the chain and the wall: the workspace and the touch set.
    fn analyse(&mut self) {
        let ws = Workspace::of(&self.chain);
        self.workspace =
            ws.region.loops.iter().map(|l| l.points.iter().map(|p| [p.x, p.y]).collect()).collect();
        self.touch = touch_intervals(&self.chain, self.wall_y).unwrap_or_default();
    }

    /// Number of iterations in the current trace (0 without a solve).
    pub fn trace_len(&self) -> usize {
        self.solution.as_ref().map_or(0, |s| s.trace.len())
    }

    /// Shows iteration `n` of the trace (clamped to it) and poses the finger there.
    fn show(&mut self, n: usize) {
        if let Some(s) = &self.solution {
            self.shown = n.min(s.trace.len().saturating_sub(1));
            if let Some(it) = s.trace.get(self.shown) {
                self.pose = it.variables;
            }
        }
    }

    /// What happened, in words: the status line under the canvas.
    pub fn status_line(&self) -> String {
        let Some(s) = &self.solution else {
            return "forward kinematics: move the joint sliders, or drag the target to solve".into();
        };
        let why = s.diagnosis.as_ref().map(|d| format!(" — {}", d.message())).unwrap_or_default();
        match s.status {
            Status::Converged => format!(
                "converged after {} iterations (tip {:.4} mm from the target)",
                s.iterations, s.residual
            ),
            Status::IterationLimit => format!("not found after {} iterations{why}", s.iterations),
            Status::OutOfReach => format!("unreachable — nearest reachable point shown{why}"),
        }
    }

    /// Adopts valid solver options and re-solves; refuses invalid ones.
    fn set_options(&mut self, options: ReportOptions, input: &str) {
        match options.validate() {
            Ok(()) => {
                self.options = options;
                self.solve();
            }
            Err(e) => self.refuse(input, e.to_string()),
        }
    }

    fn refuse(&mut self, input: &str, message: String) {
        self.notice = Some(Notice { input: input.to_string(), message });
    }

    fn check_target(&self, target: [f64; 2]) -> Result<(), InputError> {
        if target.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(InputError::TargetNotFinite { x: target[0], y: target[1] })
        }
    }

    /// Builds the chain for new settings; on success adopts them and re-solves.
    fn rebuild(&mut self, finger: Finger, model: ModelKind, coupling: f64, limits: Vec<JointLimit>, input: &str) {
        let model_value = match model {
            ModelKind::Free => Model::Free,
            ModelKind::Coupled => Model::Coupled { ratio: coupling },
        };
        let spec = ChainSpec { lengths: finger.phalanx_lengths().to_vec(), limits, model: model_value };
        match spec.build() {
            Ok(chain) => {
                // Keep the joint angles the new model shares with the old one.
                let q = self.chain.joint_angles(&self.pose);
                let mut pose = Variables::zeros();
                pose.as_mut_slice()[..chain.dof()].copy_from_slice(&q.as_slice()[..chain.dof()]);
                self.pose = chain.clamp(&pose);
                self.finger = finger;
                self.model = model;
                self.coupling = coupling;
                self.limits = spec.limits;
                self.chain = chain;
                self.analyse();
                self.solve();
            }
            Err(e) => self.refuse(input, e.to_string()),
        }
    }

    /// Solves for the current target from the chosen start and shows the final iteration.
    fn solve(&mut self) {
        let start = match self.start {
            StartPose::Current => self.pose,
            StartPose::ReportGuess => REPORT_START,
        };
        let target = Point2::new(self.target[0], self.target[1]);
        let start = self.chain.clamp(&start);
        let result = match self.solver {
            SolverChoice::Report => self.chain.solve_report(&start, target, &self.options),
            SolverChoice::Robust => self.chain.solve_dls(
                &start,
                target,
                &DlsOptions {
                    tolerance: self.options.tolerance,
                    max_iterations: self.options.max_iterations,
                    record_trace: true,
                    ..DlsOptions::default()
                },
            ),
        };
        self.playing = false;
        match result {
            Ok(solution) => {
                self.shown = solution.trace.len().saturating_sub(1);
                self.pose = solution.variables;
                self.solution = Some(solution);
            }
            Err(e) => self.refuse("solve", e.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Status;

    #[test]
    fn the_default_scene_is_the_reports_run_1() {
        let s = AppState::default();
        let solution = s.solution.as_ref().expect("solved");
        assert_eq!((solution.status, solution.iterations), (Status::Converged, 5));
        assert_eq!(s.shown, 5);
        assert_eq!(s.pose, solution.variables);
    }

    #[test]
    fn a_reversed_limit_is_refused_and_nothing_is_lost() {
        let mut s = AppState::default();
        let before = s.clone();
        s.apply(Action::SetLimit { joint: 1, bound: Bound::Min, value: 0.5 });
        let notice = s.notice.clone().expect("a notice");
        assert_eq!(notice.input, "PIP min");
        assert!(notice.message.contains("min above max (swap them?)"), "{}", notice.message);
        s.notice = None;
        assert_eq!(s, before);
    }

    #[test]
    fn a_nan_target_is_refused_and_the_old_target_kept() {
        let mut s = AppState::default();
        s.apply(Action::SetTarget([f64::NAN, 1.0]));
        assert_eq!(s.target, [12.0, REPORT_WALL_Y]);
        assert_eq!(s.notice.map(|n| n.input), Some("target".to_string()));
    }

    #[test]
    fn snapping_puts_the_target_exactly_on_the_wall() {
        let mut s = AppState::default();
        s.apply(Action::SnapTargetToWall(15.0));
        assert_eq!(s.target, [15.0, REPORT_WALL_Y]);
        assert!(s.solution.as_ref().is_some_and(|x| x.status == Status::Converged));
    }

    #[test]
    fn a_zero_tolerance_is_refused_and_a_valid_cap_adopted() {
        let mut s = AppState::default();
        s.apply(Action::SetTolerance(0.0));
        assert_eq!(s.notice.as_ref().map(|n| n.input.as_str()), Some("tolerance"));
        assert_eq!(s.options.tolerance, REPORT_TOLERANCE);
        s.apply(Action::SetMaxIterations(3));
        assert_eq!((s.notice.is_none(), s.options.max_iterations), (true, 3));
        assert!(s.solution.as_ref().is_some_and(|x| x.status == crate::kinematics::Status::IterationLimit));
    }

    #[test]
    fn playing_steps_through_the_trace_and_stops_at_the_end() {
        let mut s = AppState::default();
        let n = s.trace_len();
        assert_eq!(n, 6);
        s.apply(Action::Play);
        assert!(s.playing);
        assert_eq!(s.shown, 0, "play from the last iteration restarts");
        for k in 1..n {
            s.apply(Action::Tick);
            assert_eq!(s.shown, k);
        }
        assert!(!s.playing, "stops on the last iteration");
        s.apply(Action::Tick);
        assert_eq!(s.shown, n - 1);
        s.apply(Action::StepBack);
        assert_eq!(s.shown, n - 2);
        s.apply(Action::StepForward);
        s.apply(Action::StepForward);
        assert_eq!(s.shown, n - 1);
    }

    #[test]
    fn dragging_shows_the_converged_pose_and_release_replays() {
        let mut s = AppState::default();
        s.apply(Action::DragTarget([20.0, -30.0]));
        let last = s.trace_len() - 1;
        assert_eq!(s.shown, last);
        assert!(!s.playing);
        s.apply(Action::ReleaseTarget);
        assert_eq!((s.shown, s.playing), (0, true));
    }

    #[test]
    fn the_robust_solver_reaches_what_the_report_cannot() {
        let mut s = AppState::default();
        // From the straight finger the report's solver is stuck at θP = 0 for this target.
        s.apply(Action::SetTarget([50.0, -10.0]));
        assert!(s.status_line().contains("stuck: singular pose held at a joint limit"), "{}", s.status_line());
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        assert!(s.status_line().starts_with("converged"), "{}", s.status_line());
        s.apply(Action::SetTarget([95.0, 0.0]));
        assert!(s.status_line().starts_with("unreachable — nearest reachable point shown"), "{}", s.status_line());
    }

    #[test]
    fn a_speed_outside_its_range_is_refused() {
        let mut s = AppState::default();
        s.apply(Action::SetSpeed(f64::NAN));
        assert_eq!((s.speed, s.notice.map(|n| n.input)), (2.0, Some("speed".to_string())));
    }

    #[test]
    fn choosing_the_thumb_switches_to_the_free_model() {
        let mut s = AppState::default();
        s.apply(Action::SelectFinger(Finger::Thumb));
        assert_eq!((s.model, s.chain.joint_count()), (ModelKind::Free, 2));
        assert!(s.notice.is_none());
    }

    #[test]
    fn scrubbing_shows_an_iteration_and_is_clamped_to_the_trace() {
        let mut s = AppState::default();
        s.apply(Action::ShowIteration(2));
        let trace = s.solution.clone().expect("solved").trace;
        assert_eq!((s.shown, s.pose), (2, trace[2].variables));
        s.apply(Action::ShowIteration(1_000_000));
        assert_eq!(s.shown, trace.len() - 1);
    }

    #[test]
    fn joint_angles_are_kept_inside_their_limits() {
        let mut s = AppState::default();
        s.apply(Action::SetJointAngle { joint: 1, value: 1.0 });
        assert_eq!(s.pose.y, 0.0, "PIP max is 0");
        s.apply(Action::SetJointAngle { joint: 7, value: 0.0 });
        assert!(s.notice.is_some());
    }

    /// The pixel of a world point on a typical canvas for a state's view.
    fn pixel_of(s: &AppState, p: [f64; 2]) -> [f64; 2] {
        crate::scene::Layout { width: 1600.0, height: 1100.0, dpr: 2.0 }.viewport(&s.view).to_pixel(p)
    }

    #[test]
    fn zooming_about_a_point_keeps_it_under_the_cursor() {
        let mut s = AppState::default();
        let centre = [15.0, -18.0];
        let before = pixel_of(&s, centre);
        let width = s.view.x_max - s.view.x_min;
        for _ in 0..6 {
            s.apply(Action::ZoomAt { centre, factor: 3.0 });
            let after = pixel_of(&s, centre);
            assert!((after[0] - before[0]).abs() < 1e-6 && (after[1] - before[1]).abs() < 1e-6, "{before:?} → {after:?}");
        }
        // Another point moves away from the centre by the total zoom (3⁶, or up to the clamp).
        let w = s.view.x_max - s.view.x_min;
        assert!((width / w - 729.0).abs() < 1e-6, "{}", width / w);
        // Zooming out again by the same factors restores the view (up to rounding).
        let first = AppState::default().view;
        for _ in 0..6 {
            s.apply(Action::ZoomAt { centre, factor: 1.0 / 3.0 });
        }
        assert!((s.view.x_min - first.x_min).abs() < 1e-9 && (s.view.y_max - first.y_max).abs() < 1e-9, "{:?}", s.view);
    }

    #[test]
    fn zoom_is_clamped_between_twenty_microns_and_four_reaches() {
        let mut s = AppState::default();
        for _ in 0..40 {
            s.apply(Action::ZoomAt { centre: [12.0, -18.0], factor: 2.0 });
        }
        let v = s.view;
        let short = (v.x_max - v.x_min).min(v.y_max - v.y_min);
        assert!((short - MIN_VIEW_MM).abs() < 1e-12, "{short}");
        assert!(v.x_min < 12.0 && 12.0 < v.x_max && v.y_min < -18.0 && -18.0 < v.y_max);
        for _ in 0..80 {
            s.apply(Action::ZoomAt { centre: [12.0, -18.0], factor: 0.5 });
        }
        let v = s.view;
        let long = (v.x_max - v.x_min).max(v.y_max - v.y_min);
        assert!((long - 4.0 * s.chain.total_length()).abs() < 1e-9, "{long}");
        assert!(s.notice.is_none());
    }

    #[test]
    fn a_nan_zoom_or_pan_is_refused_and_the_view_kept() {
        let mut s = AppState::default();
        let view = s.view;
        for action in [
            Action::ZoomAt { centre: [f64::NAN, 0.0], factor: 2.0 },
            Action::ZoomAt { centre: [0.0, 0.0], factor: f64::NAN },
            Action::ZoomAt { centre: [0.0, 0.0], factor: 0.0 },
            Action::ZoomAt { centre: [0.0, 0.0], factor: f64::INFINITY },
            Action::Pan { by: [f64::NAN, 1.0] },
        ] {
            s.apply(action.clone());
            assert_eq!(s.view, view, "{action:?}");
            assert!(s.notice.is_some(), "{action:?}");
        }
    }

    #[test]
    fn panning_moves_the_view_by_the_given_millimetres_and_fit_restores_it() {
        let mut s = AppState::default();
        let v0 = s.view;
        s.apply(Action::ZoomAt { centre: [0.0, 0.0], factor: 10.0 });
        s.apply(Action::Pan { by: [2.5, -1.0] });
        let v = s.view;
        assert!((v.x_min - (v0.x_min / 10.0 + 2.5)).abs() < 1e-12 && (v.y_max - (v0.y_max / 10.0 - 1.0)).abs() < 1e-12);
        // The picture moves the other way: a point 2.5 mm right of the old centre is now at the centre.
        let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
        assert!((c[0] - 2.5).abs() < 1e-12);
        // Panning far away stops with the centre within the widest view.
        s.apply(Action::Pan { by: [1e6, 0.0] });
        let c = (s.view.x_min + s.view.x_max) / 2.0;
        assert!((c - 2.0 * s.chain.total_length()).abs() < 1e-9, "{c}");
        s.apply(Action::FitView);
        assert_eq!(s.view, v0);
        s.apply(Action::SelectFinger(Finger::Little));
        s.apply(Action::FitView);
        assert_eq!(s.view, ViewBox::fit_reach(&s.chain));
        assert!(s.view.x_max < v0.x_max, "the little finger is shorter");
    }
}
