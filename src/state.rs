//! The application state, its typed actions and the pure update function [`AppState::apply`].
//!
//! The page keeps one `AppState`; components dispatch [`Action`]s and read slices of it, and
//! never do kinematics themselves. Because `apply` is pure it is tested natively. Bad input is
//! never applied half-way: the state keeps its last good values and carries a [`Notice`] that
//! names the input, the rule and a hint.

use nalgebra::Point2;

use crate::analysis::solid::{
    CleanWorkspace, Penetration, SolidOutcome, WallVerdict, check_wall_line, penetrations, solve_dls_solid,
};
use crate::analysis::wall::{touch_intervals, touch_intervals_without_penetration};
use crate::analysis::workspace::Workspace;
use crate::kinematics::{
    CartesianOptions, Chain, ChainError, ChainSpec, DlsOptions, Finger, InputError, Iterate, JointLimit,
    MAX_COUPLING_RATIO, Model, REPORT_COUPLING, REPORT_MAX_ITERATIONS, REPORT_START, REPORT_TOLERANCE, REPORT_WALL_Y,
    ReportOptions, ReportRun, Solution, Status, TargetError, ValueError, Variables, joint_names, slide_cartesian,
    slide_waypoints,
};
use crate::lessons::Lesson;
use crate::scene::ViewBox;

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
    /// The closed form: every exact pose, the one nearest the current pose shown (coupled
    /// model and thumb only; the free 3-joint finger has a whole curve of solutions).
    Closed,
}

impl SolverChoice {
    /// The name shown in the solver menu.
    pub fn label(self) -> &'static str {
        match self {
            Self::Report => "report (Newton + pinv)",
            Self::Robust => "robust (damped LSQ)",
            Self::Closed => "closed form (exact)",
        }
    }

    /// The value used in the solver menu: "report", "robust", "closed".
    pub fn name(self) -> &'static str {
        match self {
            Self::Report => "report",
            Self::Robust => "robust",
            Self::Closed => "closed",
        }
    }

    /// The choice named `name` (see [`name`](Self::name)).
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Report, Self::Robust, Self::Closed].into_iter().find(|c| c.name() == name)
    }
}

/// How the report's wall sequence (x = 12 → 18 mm on y = −18) is run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WallMode {
    /// The report's way: one Newton solve per waypoint x = 13 … 18, warm-started. Every
    /// waypoint lands on the wall, but the iterates between them leave it (the illusion).
    Waypoints,
    /// True sliding: the tip follows the wall in steps of 0.1 mm, each pose in closed form.
    Cartesian,
}

impl WallMode {
    /// The name shown in the mode menu.
    pub fn label(self) -> &'static str {
        match self {
            Self::Waypoints => "waypoints (the report's illusion)",
            Self::Cartesian => "cartesian (true sliding)",
        }
    }

    /// The value used in the mode menu: "waypoints" or "cartesian".
    pub fn name(self) -> &'static str {
        match self {
            Self::Waypoints => "waypoints",
            Self::Cartesian => "cartesian",
        }
    }

    /// The mode named `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Waypoints, Self::Cartesian].into_iter().find(|m| m.name() == name)
    }
}

/// Passes of a pending report solve computed per animation frame. It equals the report's
/// iteration cap, so every solve with the report's options finishes at once, in one frame.
pub const PASSES_PER_FRAME: u64 = REPORT_MAX_ITERATIONS;

/// Passes per frame while the target is dragged: a failing report solve (10 000 passes, about
/// 15 ms in the browser) would make every move of the drag late, so it is spread over a few
/// frames instead; a converging solve (a few dozen passes) still shows its pose at once.
pub const DRAG_PASSES_PER_FRAME: u64 = 1_000;

/// The report's pose for its target (12, −18), where its wall sequence starts.
pub const WALL_SEQUENCE_START: Variables = Variables::new(-0.1439013, -2.03578803, 0.0);

/// At most this many tips of the trace are written into [`AppState::trace_json`].
pub const TRACE_JSON_MAX: usize = 2_000;

/// A count with its digits grouped by threes with spaces, e.g. "1 000 000 000".
pub fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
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

/// Something the user should read: an input that was refused, with why, or one that was taken
/// and changed another setting with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// The control the input came from, e.g. "PIP min".
    pub input: String,
    /// The message: the rule broken and a hint, or what else changed.
    pub message: String,
    /// True when the input was refused and everything is as it was; false when it was taken
    /// and the message says which other setting changed with it.
    pub refused: bool,
}

/// A solver that does better than the report's on the current target, offered in the status
/// line with a one-click re-solve ([`Action::ResolveWith`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Rescue {
    /// The solver offered (the first of `reaching`, or the robust solver when the solid wall
    /// blocks every solver).
    pub solver: SolverChoice,
    /// Every solver that was run on the target and reached it (cleanly, with the solid wall on),
    /// the robust solver first.
    pub reaching: Vec<SolverChoice>,
    /// Why it is offered: the report's solver did not converge (else it converged with a
    /// joint inside the wall, and a clean pose exists).
    pub report_failed: bool,
    /// With the solid wall on, the joint that every pose reaching the target puts inside the
    /// wall, when no clean pose reaches it (the offered solver then stops at the nearest clean point).
    pub blocked_by: Option<&'static str>,
}

/// A depth or distance in mm for the status line: one decimal from 0.1 mm, else two
/// significant digits (a converged tip may be a few micrometres inside the wall).
pub fn mm(d: f64) -> String {
    if d >= 0.1 { format!("{d:.1} mm") } else { format!("{d:.1e} mm") }
}

/// The joints inside the wall in words, e.g. "D is 6.1 mm inside the wall" or
/// "P is 21.8 mm, D 44.2 mm and E 60.0 mm inside the wall"; None when clean.
pub fn penetration_words(inside: &[Penetration]) -> Option<String> {
    let (first, rest) = inside.split_first()?;
    let mut out = format!("{} is {}", first.joint, mm(first.depth));
    for (i, p) in rest.iter().enumerate() {
        out.push_str(if i + 1 == rest.len() { " and " } else { ", " });
        out.push_str(&format!("{} {}", p.joint, mm(p.depth)));
    }
    out.push_str(" inside the wall");
    Some(out)
}

/// The path x = `from` → `to` along the wall line against where the tip touches it cleanly
/// (`clean` x-intervals, mm): what of the path can be done with no joint inside the object.
pub fn clean_path_words(clean: &[[f64; 2]], from: f64, to: f64, wall_y: f64) -> String {
    let (a, b) = (from.min(to), from.max(to));
    let length = b - a;
    let mut clean_length = 0.0;
    let mut dirty: Vec<[f64; 2]> = Vec::new();
    let mut x = a;
    for t in clean.iter().filter(|t| t[1] > a && t[0] < b) {
        let (lo, hi) = (t[0].max(a), t[1].min(b));
        if lo > x {
            dirty.push([x, lo]);
        }
        clean_length += hi - lo;
        x = x.max(hi);
    }
    if x < b {
        dirty.push([x, b]);
    }
    let spans = |v: &[[f64; 2]]| {
        v.iter().map(|t| format!("x = {:.2} to {:.2} mm", t[0], t[1])).collect::<Vec<_>>().join(" and ")
    };
    let touch = if clean.is_empty() {
        format!("the tip cannot touch y = {wall_y} mm with every joint out of the object")
    } else {
        format!("cleanly, the tip touches y = {wall_y} mm only for {}", spans(clean))
    };
    let dirty_length = length - clean_length;
    if dirty.is_empty() {
        format!("{touch}: the whole path x = {a:.2} → {b:.2} mm can be done cleanly")
    } else {
        format!(
            "{touch}, so {dirty_length:.2} of the path's {length:.2} mm ({}) is impossible without a joint inside the object",
            spans(&dirty)
        )
    }
}

/// For each joint that enters the wall in any of the poses `qs`, its largest depth (mm), palm first.
pub fn deepest_along<'a>(
    chain: &Chain,
    qs: impl Iterator<Item = &'a crate::kinematics::JointAngles>,
    wall_y: f64,
) -> Vec<Penetration> {
    let mut deepest: Vec<Penetration> = Vec::new();
    for q in qs {
        for p in penetrations(chain, q, wall_y) {
            match deepest.iter_mut().find(|d| d.joint == p.joint) {
                Some(d) => d.depth = d.depth.max(p.depth),
                None => deepest.push(p),
            }
        }
    }
    let order = |j: &str| ["P", "D", "I", "E"].iter().position(|k| *k == j);
    deepest.sort_by_key(|p| order(p.joint));
    deepest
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
    /// Compute up to this many more passes of the pending report solve (one animation frame).
    Advance {
        /// The pass budget.
        passes: u64,
    },
    /// Stop the pending solve and show what it reached.
    Cancel,
    /// Run the report's wall sequence in this mode (switches to the report's scene).
    RunWallSequence(WallMode),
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
    /// Show or hide the reachable workspace on the canvas.
    ShowWorkspace(bool),
    /// Show or hide the clean workspace (where the tip goes with no joint inside the wall).
    ShowClean(bool),
    /// Make the wall solid (targets stop on it; the robust solver and the closed form return
    /// clean poses) or not (everything as without it, penetrations flagged).
    SetSolidWall(bool),
    /// Solve the current target again with this solver, from the pose the last solve started
    /// from, keeping the scene (target, limits, finger): the one-click re-solve the status line
    /// offers when the report's solver fails on a reachable target ([`AppState::rescue`]).
    ResolveWith(SolverChoice),
    /// Set up the scene of one of the report's experiments and open its card.
    OpenLesson(Lesson),
    /// Close the lesson card (the scene stays).
    CloseLesson,
    /// Text typed into a field could not be read: show why; nothing else changes.
    Unreadable(crate::syntax::SyntaxError),
    /// Load a shared scene (from a link or a scene file): checked like the controls' input,
    /// then the scene is solved (or posed) as it was and its iteration and view are shown.
    /// An invalid scene is refused as a whole and the state kept.
    LoadShared(crate::share::SharedScene),
    /// The viewer asks for reduced motion (`prefers-reduced-motion: reduce`): no automatic replays.
    SetReducedMotion(bool),
}

/// The narrowest side of the view (mm): the canvas shows 0.01–0.02 mm across, deep enough to see
/// the report's 0.01 mm back-and-forth on the wall (its figure 27) and the 0.0054 mm residual of run (1).
pub const MIN_VIEW_MM: f64 = 0.01;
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
    /// Whether the target is being dragged: the panels below the canvas wait for the release
    /// (the canvas itself follows every move).
    pub dragging: bool,
    /// Animation speed (iterations per second).
    pub speed: f64,
    /// The last refused input, if any.
    pub notice: Option<Notice>,
    /// The reachable workspace of the tip for the current chain: boundary loops (mm).
    pub workspace: Vec<Vec<[f64; 2]>>,
    /// Where the tip can touch the wall line: x-intervals (mm).
    pub touch: Vec<[f64; 2]>,
    /// Where the tip can touch the wall line with no joint inside the wall: x-intervals (mm).
    pub clean_touch: Vec<[f64; 2]>,
    /// The wall is solid (on by default): targets stop on its surface and the robust solver and
    /// the closed form return only clean poses (no joint inside the object).
    pub solid_wall: bool,
    /// Whether the canvas shows the clean workspace (where the tip goes with no joint inside).
    pub show_clean: bool,
    /// Where the tip can go with no joint inside the wall, for the current chain and wall (its
    /// boundary is traced when first asked for).
    pub clean: CleanWorkspace,
    /// The solid wall's verdict on the last solve by the robust solver or the closed form with
    /// the solid wall on (None otherwise).
    pub solid_outcome: Option<SolidOutcome>,
    /// The report's solver failed on a reachable target (or, with the solid wall on, reached it
    /// with a joint inside the wall where a clean pose exists): the solver that does better.
    pub rescue: Option<Rescue>,
    /// A report solve too long for one frame, advanced by [`Action::Advance`].
    pub pending: Option<ReportRun>,
    /// The target was released while its solve was still pending: replay it once it ends.
    pub replay_when_solved: bool,
    /// What the last run was, in words, when the status line says more than a plain solve
    /// (a cancelled run, the wall sequence, the closed form).
    pub headline: Option<String>,
    /// The region of the plane the canvas shows (mm), before it is grown to the canvas's aspect.
    pub view: ViewBox,
    /// Whether the canvas shows the reachable workspace.
    pub show_workspace: bool,
    /// The lesson whose card is open, if any.
    pub lesson: Option<Lesson>,
    /// The pose shown when the last solve began: where it starts with [`StartPose::Current`]
    /// and the closed form's reference pose (kept so that a shared scene solves the same).
    pub solved_from: Variables,
    /// The wall sequence shown, if the last run was one.
    pub sequence: Option<WallMode>,
    /// The viewer prefers reduced motion: a release or a finished solve shows the final
    /// iteration instead of replaying the iterations (Play still plays them).
    pub reduced_motion: bool,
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
            dragging: false,
            speed: 2.0,
            notice: None,
            workspace: Vec::new(),
            touch: Vec::new(),
            clean_touch: Vec::new(),
            solid_wall: true,
            show_clean: true,
            clean: CleanWorkspace::report(),
            solid_outcome: None,
            rescue: None,
            view,
            pending: None,
            replay_when_solved: false,
            show_workspace: true,
            lesson: None,
            headline: None,
            solved_from: REPORT_START,
            sequence: None,
            reduced_motion: false,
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
                // Checked here too: on the free model (and the thumb) the chain does not use k,
                // but the state keeps it for the coupled model, and links carry it.
                if !(k.is_finite() && k.abs() <= MAX_COUPLING_RATIO) {
                    return self.refuse("coupling ratio k", ChainError::CouplingRatio { value: k }.to_string());
                }
                self.rebuild(self.finger, self.model, k, self.limits.clone(), "coupling ratio k");
            }
            Action::SetLimit { joint, bound, value } => {
                let names = joint_names(self.limits.len());
                let Some(&name) = names.get(joint) else {
                    return self.refuse(
                        "joint limit",
                        format!(
                            "joint {joint} does not exist on this finger (its {} joints are numbered from 0)",
                            names.len()
                        ),
                    );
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
                    return self.refuse(
                        "joint angle",
                        format!(
                            "this model has no variable number {joint} (its variables are {}, numbered from 0)",
                            symbols.join(",")
                        ),
                    );
                };
                if !value.is_finite() {
                    return self.refuse(symbol, format!("{value} is not a finite angle (give degrees like -30)"));
                }
                let mut pose = self.pose;
                pose[joint] = value;
                self.pose = self.chain.clamp(&pose);
                self.sequence = None;
                self.solution = None;
                self.shown = 0;
                self.pending = None;
                self.headline = None;
                self.solid_outcome = None;
                self.rescue = None;
            }
            Action::SetTarget(target) => {
                if let Err(e) = self.check_target(target) {
                    return self.refuse("target", e.to_string());
                }
                // The solid wall: a target moved into the object stops on its surface.
                self.target = if self.solid_wall { [target[0], target[1].max(self.wall_y)] } else { target };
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
                if solver == SolverChoice::Closed && !self.closed_form_applies() {
                    return self.refuse("solver", CLOSED_NEEDS_TIP_ANGLE.to_string());
                }
                self.solver = solver;
                self.solve();
            }
            Action::DragTarget(target) => {
                // A refused target changes nothing (it used to stop playing and start a drag).
                if let Err(e) = self.check_target(target) {
                    return self.refuse("target", e.to_string());
                }
                self.playing = false;
                self.dragging = true;
                self.apply(Action::SetTarget(target));
            }
            Action::ReleaseTarget => {
                self.dragging = false;
                self.replay_when_solved = self.pending.is_some();
                self.update_rescue();
                self.replay();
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
            Action::ZoomAt { centre, factor } => {
                if !(centre.iter().all(|v| v.is_finite()) && factor.is_finite() && factor > 0.0) {
                    return self.refuse("zoom", format!("zoom by {factor} about {centre:?}: give a finite point and a factor > 0 (e.g. 1.25 to zoom in)"));
                }
                // A zoom about a point far off (10³⁰⁸ mm) would overflow the box: the point is
                // taken no farther than the widest view, and the view's centre kept in it.
                let bound = self.view_centre_bound();
                self.zoom_view(centre.map(|c| c.clamp(-bound, bound)), factor);
            }
            Action::Pan { by } => {
                if !by.iter().all(|v| v.is_finite()) {
                    return self.refuse("pan", format!("pan by {by:?}: give finite millimetres (e.g. [5, 0])"));
                }
                self.pan_by(by);
            }
            Action::FitView => self.view = ViewBox::fit_reach(&self.chain),
            Action::Reset => *self = AppState { reduced_motion: self.reduced_motion, ..AppState::default() },
            Action::ShowWorkspace(shown) => self.show_workspace = shown,
            Action::ShowClean(shown) => self.show_clean = shown,
            Action::SetSolidWall(solid) => {
                self.solid_wall = solid;
                // The scene's solve again, from where it started (a wall sequence and a posed
                // finger do not depend on the setting).
                if self.sequence.is_none() && !self.is_posed() {
                    self.pose = self.solved_from;
                    self.solve();
                }
            }
            Action::ResolveWith(solver) => {
                if solver == SolverChoice::Closed && !self.closed_form_applies() {
                    return self.refuse("solver", CLOSED_NEEDS_TIP_ANGLE.to_string());
                }
                self.solver = solver;
                if !self.is_posed() {
                    self.pose = self.solved_from;
                }
                self.solve();
            }
            Action::OpenLesson(lesson) => lesson.open(self),
            Action::CloseLesson => self.lesson = None,
            Action::Unreadable(e) => {
                let input = e.what.clone();
                self.refuse(&input, e.to_string());
            }
            Action::Advance { passes } => {
                if let Some(run) = &mut self.pending {
                    match run.advance(passes) {
                        Some(solution) => {
                            self.pending = None;
                            self.adopt(solution);
                            self.update_rescue();
                            if std::mem::take(&mut self.replay_when_solved) {
                                self.replay();
                            }
                        }
                        None => {
                            if let Some(it) = run.last() {
                                self.pose = it.variables;
                            }
                        }
                    }
                }
            }
            Action::Cancel => {
                self.replay_when_solved = false;
                if let Some(run) = self.pending.take() {
                    let (done, cap) = (run.passes(), run.options().max_iterations);
                    let why = match run.snapshot() {
                        Some(solution) => {
                            let mut why =
                                solution.diagnosis.as_ref().map(|d| format!(" — {}", d.message())).unwrap_or_default();
                            if let Some(g) = solution.trace_gap {
                                let tail = solution.trace.len() - g.after - 1;
                                why.push_str(&format!(
                                    " (trace: the first {} and last {} passes)",
                                    grouped(g.after as u64 + 1),
                                    grouped(tail as u64)
                                ));
                            }
                            self.adopt(solution);
                            self.update_rescue();
                            why
                        }
                        None => String::new(),
                    };
                    self.headline = Some(format!("cancelled after {} of {} passes{why}", grouped(done), grouped(cap)));
                }
            }
            Action::RunWallSequence(mode) => self.run_wall_sequence(mode),
            Action::LoadShared(scene) => self.load_shared(scene),
            Action::SetReducedMotion(reduce) => {
                self.reduced_motion = reduce;
                if reduce {
                    self.playing = false;
                }
            }
        }
    }

    /// The automatic replay of a new solve from its first iteration, unless the viewer prefers
    /// reduced motion (then the final iteration stays shown).
    fn replay(&mut self) {
        if self.trace_len() > 1 && !self.reduced_motion {
            self.show(0);
            self.playing = true;
        }
    }

    /// Checks a whole shared scene and adopts it, or refuses it and keeps everything.
    fn load_shared(&mut self, scene: crate::share::SharedScene) {
        let model = match scene.model {
            ModelKind::Free => Model::Free,
            ModelKind::Coupled => Model::Coupled { ratio: scene.coupling },
        };
        let spec = ChainSpec { lengths: scene.finger.phalanx_lengths().to_vec(), limits: scene.limits.clone(), model };
        let view = scene.view;
        let view_ok = [view.x_min, view.x_max, view.y_min, view.y_max].iter().all(|v| v.is_finite())
            && view.x_min < view.x_max
            && view.y_min < view.y_max;
        let checked = spec.build().map_err(InputError::from).and_then(|chain| {
            if !scene.coupling.is_finite() {
                return Err(ChainError::CouplingRatio { value: scene.coupling }.into());
            }
            check_wall_line(scene.wall_y)?;
            self.check_target(scene.target)?;
            scene.options.validate()?;
            chain.variables_from(&scene.pose[..chain.dof()], "shared pose")?;
            if let Some((i, &value)) = scene.pose.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(ValueError::NotFinite {
                    what: "shared pose", name: ["θM", "θP", "θD"][i.min(2)], value
                }
                .into());
            }
            Ok(chain)
        });
        let chain = match checked {
            Ok(chain) => chain,
            Err(e) => return self.refuse("shared scene", e.to_string()),
        };
        if !view_ok {
            return self.refuse(
                "shared scene",
                format!("view {view:?}: the view needs finite edges, min below max (use fit)"),
            );
        }
        let closed_ok = scene.model == ModelKind::Coupled || chain.joint_count() == 2;
        if scene.solver == SolverChoice::Closed && !closed_ok {
            return self.refuse("shared scene", CLOSED_NEEDS_TIP_ANGLE.to_string());
        }
        self.finger = scene.finger;
        self.model = scene.model;
        self.coupling = scene.coupling;
        self.limits = scene.limits;
        self.chain = chain;
        self.wall_y = scene.wall_y;
        self.target = scene.target;
        self.options = scene.options;
        self.start = scene.start;
        self.solver = scene.solver;
        self.solid_wall = scene.solid_wall;
        self.playing = false;
        self.dragging = false;
        self.analyse();
        let pose = self.chain.clamp(&Variables::from_column_slice(&scene.pose));
        if let Some(mode) = scene.sequence {
            self.run_wall_sequence(mode);
        } else if scene.posed {
            self.pose = pose;
            self.solution = None;
            self.shown = 0;
            self.pending = None;
            self.headline = None;
            self.sequence = None;
            self.solid_outcome = None;
            self.rescue = None;
        } else {
            self.pose = pose;
            self.solve();
        }
        if let Some(n) = scene.shown {
            self.show(n);
        }
        self.view = view;
    }

    /// Whether the closed form can solve this chain without a tip angle (coupled or thumb).
    pub fn closed_form_applies(&self) -> bool {
        self.model == ModelKind::Coupled || self.chain.joint_count() == 2
    }

    /// Shows a finished solution from its last iterate.
    fn adopt(&mut self, solution: Solution) {
        self.shown = solution.trace.len().saturating_sub(1);
        self.pose = solution.variables;
        self.solution = Some(solution);
    }

    /// The tips of the current trace as JSON, for tests and for reading:
    /// `{"length": n, "tips": [[x, y], …], "inside_wall": [[{"joint": "D", "depth_mm": 6.1}, …], …],
    /// "wall_y_mm": h, "solid_wall": true, "verdict": "blocked_by_wall" | … | null,
    /// "nearest_mm": [x, y] | null}` with n the trace length, at most [`TRACE_JSON_MAX`] tips (mm),
    /// the first ones, and for each the joints of its pose inside the wall (empty when clean);
    /// the verdict and the nearest clean point are the solid wall's, when it judged the solve.
    pub fn trace_json(&self) -> String {
        let trace = self.solution.as_ref().map_or(&[][..], |s| &s.trace[..]);
        let tips: Vec<String> =
            trace.iter().take(TRACE_JSON_MAX).map(|it| format!("[{},{}]", it.tip.x, it.tip.y)).collect();
        let inside: Vec<String> = trace
            .iter()
            .take(TRACE_JSON_MAX)
            .map(|it| inside_wall_json(&penetrations(&self.chain, &it.q, self.wall_y)))
            .collect();
        let (verdict, nearest) = match &self.solid_outcome {
            Some(o) => (
                format!("\"{}\"", o.verdict.name()),
                o.nearest.map_or_else(|| "null".to_string(), |p| format!("[{},{}]", p.x, p.y)),
            ),
            None => ("null".to_string(), "null".to_string()),
        };
        format!(
            "{{\"length\":{},\"tips\":[{}],\"inside_wall\":[{}],\"wall_y_mm\":{},\"solid_wall\":{},\"verdict\":{verdict},\"nearest_mm\":{nearest}}}",
            trace.len(),
            tips.join(","),
            inside.join(","),
            self.wall_y,
            self.solid_wall
        )
    }

    /// The report's wall sequence from its pose for (12, −18) over x = 13 … 18 on y = −18,
    /// on the report's coupled index finger; the whole run becomes the trace.
    fn run_wall_sequence(&mut self, mode: WallMode) {
        let chain = Chain::report_index();
        self.finger = Finger::Index;
        self.model = ModelKind::Coupled;
        self.coupling = REPORT_COUPLING;
        self.limits = chain.limits().to_vec();
        self.chain = chain;
        self.wall_y = REPORT_WALL_Y;
        self.analyse();
        self.pending = None;
        self.playing = false;
        self.headline = None;
        self.solid_outcome = None;
        self.rescue = None;
        self.target = [18.0, REPORT_WALL_Y];
        let targets: Vec<Point2<f64>> = (13..=18).map(|x| Point2::new(f64::from(x), REPORT_WALL_Y)).collect();
        let (trace, status, headline) = match mode {
            WallMode::Waypoints => {
                match slide_waypoints(
                    &self.chain,
                    &WALL_SEQUENCE_START,
                    &targets,
                    self.wall_y,
                    &ReportOptions::default(),
                ) {
                    Ok(run) => {
                        let trace: Vec<Iterate> =
                            run.steps.iter().flat_map(|s| s.solution.trace.iter().copied()).collect();
                        let all = run.steps.iter().all(|s| s.solution.status == Status::Converged);
                        let d = run.departure;
                        let headline = format!(
                            "wall sequence, {}: {} solves, {} iterates in all; largest departure from the wall {:.6} mm at waypoint {}, iterate {}",
                            mode.label(),
                            run.steps.len(),
                            trace.len(),
                            d.distance,
                            d.step,
                            d.iterate
                        );
                        (trace, if all { Status::Converged } else { Status::IterationLimit }, headline)
                    }
                    Err(e) => return self.refuse("wall sequence", e.to_string()),
                }
            }
            WallMode::Cartesian => {
                match slide_cartesian(&self.chain, &WALL_SEQUENCE_START, &targets, &CartesianOptions::default()) {
                    Ok(run) => {
                        let trace: Vec<Iterate> = run
                            .steps
                            .iter()
                            .map(|s| Iterate { variables: s.variables, q: s.q, tip: s.tip, error: s.point - s.tip })
                            .collect();
                        let stopped = run.failure.as_ref().map(|f| format!("; stopped: {f}")).unwrap_or_default();
                        let headline = format!(
                            "wall sequence, {}: {} steps of at most {} mm; stays within {:.1e} mm of the wall{stopped}",
                            mode.label(),
                            trace.len(),
                            CartesianOptions::default().step,
                            run.max_wall_error
                        );
                        (
                            trace,
                            if run.failure.is_none() { Status::Converged } else { Status::IterationLimit },
                            headline,
                        )
                    }
                    Err(e) => return self.refuse("wall sequence", e.to_string()),
                }
            }
        };
        // The solid object along the way: what of the path a clean pose can do at all, and how
        // deep the run's poses go.
        let from = trace.first().map_or(12.0, |it| it.tip.x);
        let deepest = deepest_along(&self.chain, trace.iter().map(|it| &it.q), self.wall_y);
        let inside = penetration_words(&deepest).map_or_else(
            || "; no joint enters the wall along the run".to_string(),
            |w| format!("; along the run {}", w.replacen(" is ", " reaches ", 1)),
        );
        let headline = format!(
            "{headline}. {}{inside}",
            capitalised(&clean_path_words(&self.clean_touch, from, 18.0, self.wall_y))
        );
        match solution_of_trace(trace, status) {
            Some(solution) => {
                self.adopt(solution);
                self.headline = Some(headline);
                self.sequence = Some(mode);
                self.solved_from = WALL_SEQUENCE_START;
            }
            None => self.refuse("wall sequence", "the run produced no pose".into()),
        }
    }

    /// The closed form for `target`: the exact pose nearest the current one, or why none. With
    /// the solid wall on, only the clean poses count: the one nearest the current pose, or else
    /// the solid wall's verdict and the nearest clean reachable point.
    fn solve_closed_form(&mut self, target: Point2<f64>) {
        if self.solid_wall {
            return self.solve_closed_solid(target);
        }
        match self.chain.solve_closed(target, None) {
            Ok(closed) if !closed.needs_tip_angle() => {
                let here = self.chain.joint_angles(&self.pose);
                match closed.nearest(&here).copied() {
                    Some(exact) => {
                        let count = closed.solutions.len();
                        let it = Iterate {
                            variables: exact.variables,
                            q: exact.q,
                            tip: exact.tip,
                            error: target - exact.tip,
                        };
                        if let Some(solution) = solution_of_trace(vec![it], Status::Converged) {
                            self.adopt(solution);
                        }
                        self.headline = Some(format!(
                            "closed form: the exact pose nearest the current one ({count} {} inside the limits), tip {:.1e} mm from the target",
                            if count == 1 { "solution" } else { "solutions" },
                            exact.residual
                        ));
                    }
                    None => {
                        self.solution = None;
                        self.shown = 0;
                        let reason = closed.reason.map_or_else(|| "no pose found".to_string(), |r| r.to_string());
                        self.headline = Some(format!("closed form: no pose reaches the target — {reason}"));
                    }
                }
            }
            Ok(_) => {
                self.solution = None;
                self.shown = 0;
                self.headline = Some(format!("closed form: {CLOSED_NEEDS_TIP_ANGLE}"));
            }
            Err(e) => self.refuse("solve", e.to_string()),
        }
    }

    /// The closed form with the solid wall: the clean exact pose nearest the current one.
    fn solve_closed_solid(&mut self, target: Point2<f64>) {
        let here = self.chain.joint_angles(&self.pose);
        let outcome = match self.clean.solve(target, &here) {
            Ok(outcome) => outcome,
            Err(e) => return self.refuse("solve", e.to_string()),
        };
        let variables = crate::analysis::solid::variables_of(&self.chain, &outcome.q);
        let it = Iterate { variables, q: outcome.q, tip: outcome.tip, error: target - outcome.tip };
        let status = if outcome.verdict == WallVerdict::Clean { Status::Converged } else { Status::OutOfReach };
        if let Some(solution) = solution_of_trace(vec![it], status) {
            self.adopt(solution);
        }
        self.headline = Some(match self.verdict_words(&outcome) {
            Some(words) => format!("closed form: {words}"),
            None => {
                let (clean, count) = self.chain.solve_closed(target, None).map_or((1, 1), |c| {
                    (
                        c.solutions
                            .iter()
                            .filter(|x| crate::analysis::solid::is_clean(&self.chain, &x.q, self.wall_y))
                            .count(),
                        c.solutions.len(),
                    )
                });
                format!(
                    "closed form: the clean pose nearest the current one ({clean} of the {count} exact {} inside the limits keep every joint out of the wall), tip {:.1e} mm from the target",
                    if count == 1 { "pose" } else { "poses" },
                    (target - outcome.tip).norm()
                )
            }
        });
        self.solid_outcome = Some(outcome);
    }

    /// The solid wall's verdict in words, None when a clean pose reaches the target.
    fn verdict_words(&self, outcome: &SolidOutcome) -> Option<String> {
        let [x, y] = self.target;
        let at = format!("({x:.2}, {y:.2}) mm");
        let nearest = match outcome.nearest {
            Some(p) => {
                let away = (p.x - x).hypot(p.y - y);
                format!(
                    "the tip is at the nearest clean reachable point ({:.2}, {:.2}) mm, {away:.2} mm away",
                    p.x, p.y
                )
            }
            None if self.clean.region().loops.is_empty() => {
                "no pose of this finger keeps every joint out of the wall, so the finger stays where it was".to_string()
            }
            None => "no nearest clean reachable point was found, so the finger stays where it was".to_string(),
        };
        Some(match outcome.verdict {
            WallVerdict::Clean => return None,
            WallVerdict::BlockedByWall { joint, depth } => {
                let deep = if depth > 0.0 { format!(" (at least {} deep)", mm(depth)) } else { String::new() };
                format!(
                    "blocked by the wall: every pose that reaches {at} puts {joint} inside the object{deep}; {nearest}"
                )
            }
            WallVerdict::TargetInsideWall => {
                format!("the target {at} is inside the object (below the wall line y = {} mm); {nearest}", self.wall_y)
            }
            WallVerdict::OutOfReach => format!("unreachable — no pose within the joint limits reaches {at}; {nearest}"),
        })
    }

    /// The joints of the pose shown that are inside the wall, palm first (empty when clean).
    pub fn inside_wall(&self) -> Vec<Penetration> {
        penetrations(&self.chain, &self.chain.joint_angles(&self.pose), self.wall_y)
    }

    /// Whether the scene is forward kinematics only (nothing solved, nothing pending).
    pub fn is_posed(&self) -> bool {
        self.solution.is_none() && self.pending.is_none() && self.headline.is_none()
    }

    /// The robust solver's options: the report's tolerance and cap, the trace recorded or not.
    fn dls_options(&self, record_trace: bool) -> DlsOptions {
        DlsOptions {
            tolerance: self.options.tolerance,
            max_iterations: self.options.max_iterations,
            record_trace,
            ..DlsOptions::default()
        }
    }

    /// Where the last solve started (clamped into the limits).
    fn last_start(&self) -> Variables {
        let start = match self.start {
            StartPose::Current => self.solved_from,
            StartPose::ReportGuess => REPORT_START,
        };
        self.chain.clamp(&start)
    }

    /// Finds [`Rescue`] for the shown report solve (not while dragging: the release does it).
    fn update_rescue(&mut self) {
        self.rescue = if self.dragging { None } else { self.find_rescue() };
    }

    /// The report's solver ended without converging on a reachable target, or (solid wall on)
    /// converged with a joint inside the wall where a clean pose exists: runs the robust solver
    /// and, where it applies, the closed form on the same target from the same start, and says
    /// which reach it.
    fn find_rescue(&self) -> Option<Rescue> {
        if self.solver != SolverChoice::Report || self.pending.is_some() || self.sequence.is_some() {
            return None;
        }
        let solution = self.solution.as_ref()?;
        let target = Point2::new(self.target[0], self.target[1]);
        if !self.clean.reachable(target) {
            return None;
        }
        let report_failed = solution.status != Status::Converged;
        // (A tip within the tolerance under the wall line is as good as on it: nothing to mend.)
        let enters_needlessly = self.solid_wall
            && penetrations(&self.chain, &solution.q, self.wall_y).iter().any(|p| p.depth > self.options.tolerance)
            && self.clean.contains(target);
        if !(report_failed || enters_needlessly) {
            return None;
        }
        let start = self.last_start();
        let options = self.dls_options(false);
        let here = self.chain.joint_angles(&self.solved_from);
        let mut reaching = Vec::new();
        let mut blocked_by = None;
        if self.solid_wall {
            // With the wall solid both solvers end on the clean pose CleanWorkspace::solve finds
            // (solve_dls_solid steps to it when its run does not end clean), so each reaches the
            // target exactly when a clean pose does.
            if self.clean.contains(target) {
                reaching.push(SolverChoice::Robust);
                if self.closed_form_applies() {
                    reaching.push(SolverChoice::Closed);
                }
            } else if let Ok(SolidOutcome { verdict: WallVerdict::BlockedByWall { joint, .. }, .. }) =
                self.clean.solve(target, &here)
            {
                blocked_by = Some(joint);
            }
        } else {
            if self.chain.solve_dls(&start, target, &options).is_ok_and(|s| s.status == Status::Converged) {
                reaching.push(SolverChoice::Robust);
            }
            if self.closed_form_applies()
                && self.chain.solve_closed(target, None).is_ok_and(|c| !c.solutions.is_empty())
            {
                reaching.push(SolverChoice::Closed);
            }
        }
        match reaching.first() {
            Some(&solver) => Some(Rescue { solver, reaching, report_failed, blocked_by: None }),
            // The solid wall blocks every pose: the robust solver shows the nearest clean point.
            None if report_failed && blocked_by.is_some() => {
                Some(Rescue { solver: SolverChoice::Robust, reaching, report_failed, blocked_by })
            }
            None => None,
        }
    }

    /// The rescue in words, for the status line.
    fn rescue_words(&self, r: &Rescue) -> String {
        let name = |s: SolverChoice| match s {
            SolverChoice::Report => "the report's solver",
            SolverChoice::Robust => "the robust solver",
            SolverChoice::Closed => "the closed form",
        };
        let also = match r.reaching.get(1) {
            Some(&other) => format!(", and so does {}", name(other)),
            None => String::new(),
        };
        if let Some(joint) = r.blocked_by {
            return format!(
                "the target is reachable, but only with {joint} inside the wall: with the wall solid, {} stops at the nearest clean point (turn the solid wall off to reach the target)",
                name(r.solver)
            );
        }
        let cleanly = if self.solid_wall { " with no joint inside the wall" } else { "" };
        if r.report_failed {
            format!("the target is reachable: {} reaches it{cleanly}{also}", name(r.solver))
        } else {
            format!("{} reaches the target{cleanly}{also}", name(r.solver))
        }
    }

    /// Recomputes what depends only on the chain and the wall: the workspace and the touch set.
    fn analyse(&mut self) {
        let ws = Workspace::of(&self.chain);
        self.workspace = ws.region.loops.iter().map(|l| l.points.iter().map(|p| [p.x, p.y]).collect()).collect();
        self.touch = touch_intervals(&self.chain, self.wall_y).unwrap_or_default();
        self.clean_touch = touch_intervals_without_penetration(&self.chain, self.wall_y).unwrap_or_default();
        // The wall line was checked (finite, below M) before it was set.
        if let Ok(clean) = CleanWorkspace::new(&self.chain, self.wall_y) {
            self.clean = clean;
        }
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

    /// How many passes of a pending solve one frame computes: fewer while dragging.
    pub fn passes_per_frame(&self) -> u64 {
        if self.dragging { DRAG_PASSES_PER_FRAME } else { PASSES_PER_FRAME }
    }

    /// What happened, in words: the status line under the canvas. It ends by naming every
    /// joint of the pose shown that is inside the wall, and with the solver that does better
    /// when the report's solver fails on a reachable target ([`AppState::rescue`]).
    pub fn status_line(&self) -> String {
        self.status_with(Some(&self.pose))
    }

    /// The status line, with the joints inside the wall of `pose` (None: without them, for
    /// the canvas description, whose own sentence names them).
    fn status_with(&self, pose: Option<&Variables>) -> String {
        let mut line = self.solve_status();
        // (With the wall solid, a report solve's penetrations are the report's algorithm's: the
        // wall checkbox says that only the robust solver and the closed form keep out of it.)
        if let Some(words) = pose
            .and_then(|pose| penetration_words(&penetrations(&self.chain, &self.chain.joint_angles(pose), self.wall_y)))
        {
            line.push_str("; ");
            line.push_str(&words);
        }
        if let Some(rescue) = &self.rescue {
            line.push_str(" — ");
            line.push_str(&self.rescue_words(rescue));
        }
        line
    }

    /// What screen readers hear once a solve has settled: the status line, with the joints
    /// inside the wall of the solve's final pose rather than of the iteration shown, so that a
    /// replay does not change it at every step.
    pub fn announcement(&self) -> String {
        self.status_with(Some(self.solution.as_ref().map_or(&self.pose, |s| &s.variables)))
    }

    /// The status line's account of the solve (or of the sliders' pose).
    fn solve_status(&self) -> String {
        if let Some(run) = &self.pending {
            return format!("solving… {} of {} passes", grouped(run.passes()), grouped(run.options().max_iterations));
        }
        if let Some(headline) = &self.headline {
            return headline.clone();
        }
        if self.solver == SolverChoice::Robust
            && let Some(words) = self.solid_outcome.as_ref().and_then(|o| self.verdict_words(o))
        {
            return words;
        }
        let Some(s) = &self.solution else {
            return "forward kinematics: move the joint sliders, or drag the target to solve".into();
        };
        let why = s.diagnosis.as_ref().map(|d| format!(" — {}", d.message())).unwrap_or_default();
        match s.status {
            Status::Converged => {
                format!("converged after {} iterations (tip {:.4} mm from the target)", s.iterations, s.residual)
            }
            Status::IterationLimit => {
                let kept = s.trace_gap.map_or_else(String::new, |g| {
                    format!(" (trace: the first {} and last {} passes)", g.after + 1, s.trace.len() - g.after - 1)
                });
                // A cycle of passes was found and cut short (a fixed point says so in its diagnosis).
                let cycle = s
                    .repeats_from
                    .filter(|r| s.trace.len() - r >= 2)
                    .map(|r| format!(" (the passes go round a cycle of {} from iteration {r})", s.trace.len() - r))
                    .unwrap_or_default();
                format!("not found after {} iterations{why}{kept}{cycle}", grouped(s.iterations))
            }
            Status::OutOfReach => format!("unreachable — nearest reachable point shown{why}"),
            Status::Stagnated => {
                format!("stopped after {} iterations: no nearer for a long while{why}", grouped(s.iterations))
            }
        }
    }

    /// The canvas in words, for screen readers (its `aria-describedby`): finger, model, tip,
    /// target, the iteration shown, the wall and where the tip can touch it, and the status line.
    pub fn scene_description(&self) -> String {
        let q = self.chain.joint_angles(&self.pose);
        let tip = self.chain.tip(&q);
        let model = match self.model {
            ModelKind::Free => "free model".to_string(),
            ModelKind::Coupled => format!("coupled model θD = {:.4}·θP", self.coupling),
        };
        let angles: Vec<String> = crate::kinematics::angle_symbols(self.chain.joint_count())
            .iter()
            .zip(q.iter())
            .map(|(n, a)| format!("{n} = {:.1}°", a.to_degrees()))
            .collect();
        let [x, y] = self.target;
        let away = (tip.x - x).hypot(tip.y - y);
        let iteration = match self.trace_len() {
            0 => "no solve shown".to_string(),
            n => format!("iteration {} of {}", self.shown, n - 1),
        };
        let touch = if self.touch.is_empty() {
            "the tip cannot touch it".to_string()
        } else {
            let spans: Vec<String> = self.touch.iter().map(|t| format!("x = {:.1} to {:.1} mm", t[0], t[1])).collect();
            format!("the tip can touch it for {}", spans.join(" and "))
        };
        format!(
            "{} finger, {model}; joint angles {}. Tip at x = {:.3} mm, y = {:.3} mm; target at x = {x:.3} mm, y = {y:.3} mm, {away:.4} mm away; {iteration}. Wall line y = {} mm: {touch}. Status: {}.",
            self.finger.name(),
            angles.join(", "),
            tip.x,
            tip.y,
            self.wall_y,
            self.status_with(None)
        )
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
        self.notice = Some(Notice { input: input.to_string(), message, refused: true });
    }

    fn check_target(&self, target: [f64; 2]) -> Result<(), InputError> {
        if !target.iter().all(|v| v.is_finite()) {
            Err(TargetError::NotFinite { x: target[0], y: target[1] }.into())
        } else if target.iter().any(|v| v.abs() > crate::kinematics::MAX_TARGET_MM) {
            Err(TargetError::TooFar { x: target[0], y: target[1] }.into())
        } else {
            Ok(())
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
                // The closed form has no answer for the free 3-joint finger: a change to it
                // from the closed form goes on with the robust solver, and says so (a link
                // never carries the pair the page cannot solve with).
                if self.solver == SolverChoice::Closed && !self.closed_form_applies() {
                    self.solver = SolverChoice::Robust;
                    self.notice = Some(Notice {
                        input: "solver".to_string(),
                        message: format!("closed form: {CLOSED_NEEDS_TIP_ANGLE}; the robust solver is used instead"),
                        refused: false,
                    });
                }
                // A shorter finger has a narrower widest view: the view shrinks into it (as a
                // link of this finger would be read) and its centre stays within it.
                self.zoom_view(self.view.centre(), 1.0);
                self.analyse();
                self.solve();
            }
            Err(e) => self.refuse(input, e.to_string()),
        }
    }

    /// How far from M the view's centre may go (mm): half the widest view of the finger.
    fn view_centre_bound(&self) -> f64 {
        0.5 * MAX_VIEW_REACHES * self.chain.total_length()
    }

    /// Zooms the view by `factor` about `about`, its sides kept between the narrowest view and
    /// the finger's widest, and its centre within the widest view.
    fn zoom_view(&mut self, about: [f64; 2], factor: f64) {
        self.view = self.view.zoomed(about, factor, MIN_VIEW_MM, MAX_VIEW_REACHES * self.chain.total_length());
        self.pan_by([0.0, 0.0]);
    }

    /// Moves the view by `by` mm, keeping its centre within the widest view of the finger, so
    /// it cannot get lost.
    fn pan_by(&mut self, by: [f64; 2]) {
        let bound = self.view_centre_bound();
        let v = self.view;
        let c = v.centre();
        let dx = (c[0] + by[0]).clamp(-bound, bound) - c[0];
        let dy = (c[1] + by[1]).clamp(-bound, bound) - c[1];
        self.view = ViewBox { x_min: v.x_min + dx, x_max: v.x_max + dx, y_min: v.y_min + dy, y_max: v.y_max + dy };
    }

    /// Solves for the current target from the chosen start and shows the final iteration.
    fn solve(&mut self) {
        let start = match self.start {
            StartPose::Current => self.pose,
            StartPose::ReportGuess => REPORT_START,
        };
        let target = Point2::new(self.target[0], self.target[1]);
        let start = self.chain.clamp(&start);
        self.solved_from = self.pose;
        self.pending = None;
        self.replay_when_solved = false;
        self.headline = None;
        self.sequence = None;
        self.solid_outcome = None;
        self.rescue = None;
        let result = match self.solver {
            SolverChoice::Report => match ReportRun::new(&self.chain, &start, target, &self.options) {
                Ok(mut run) => match run.advance(self.passes_per_frame()) {
                    Some(solution) => Ok(solution),
                    None => {
                        // Too long for one frame: the page advances it frame by frame.
                        self.playing = false;
                        self.solution = None;
                        self.shown = 0;
                        if let Some(it) = run.last() {
                            self.pose = it.variables;
                        }
                        self.pending = Some(run);
                        return;
                    }
                },
                Err(e) => Err(e),
            },
            SolverChoice::Closed => {
                self.playing = false;
                return self.solve_closed_form(target);
            }
            SolverChoice::Robust if self.solid_wall => {
                solve_dls_solid(&self.clean, &start, target, &self.dls_options(true)).map(|(solution, outcome)| {
                    self.solid_outcome = Some(outcome);
                    solution
                })
            }
            SolverChoice::Robust => self.chain.solve_dls(&start, target, &self.dls_options(true)),
        };
        self.playing = false;
        match result {
            Ok(solution) => {
                self.adopt(solution);
                self.update_rescue();
            }
            Err(e) => self.refuse("solve", e.to_string()),
        }
    }
}

/// Joints inside the wall as JSON, as the CLI writes them: `[{"joint":"D","depth_mm":6.1}, …]`.
pub fn inside_wall_json(inside: &[Penetration]) -> String {
    let items: Vec<String> =
        inside.iter().map(|p| format!("{{\"joint\":\"{}\",\"depth_mm\":{}}}", p.joint, p.depth)).collect();
    format!("[{}]", items.join(","))
}

/// `text` with its first letter in capitals.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// Why the closed form is not offered for the free 3-joint finger.
pub const CLOSED_NEEDS_TIP_ANGLE: &str = "the free finger needs a tip angle (its 3 joints reach a point along a whole curve of poses); choose the coupled model or the thumb";

/// A solution whose trace is `trace` (a wall sequence, a closed-form pose), ending at its last entry.
fn solution_of_trace(trace: Vec<Iterate>, status: Status) -> Option<Solution> {
    let last = *trace.last()?;
    Some(Solution {
        status,
        iterations: trace.len() as u64 - 1,
        variables: last.variables,
        q: last.q,
        tip: last.tip,
        residual: last.error.x.hypot(last.error.y),
        trace,
        repeats_from: None,
        diagnosis: None,
        trace_gap: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Status;
    // Each test runs natively and under `wasm-pack test --node`, where the page runs the reducer.
    use wasm_bindgen_test::wasm_bindgen_test;

    /// The default scene with the solid wall off: the lab as it was before the wall was solid
    /// (targets below the wall line, poses through it, every one flagged).
    fn solid_off() -> AppState {
        let mut s = AppState::default();
        s.apply(Action::SetSolidWall(false));
        s
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_default_scene_is_the_reports_run_1() {
        let s = AppState::default();
        let solution = s.solution.as_ref().expect("solved");
        assert_eq!((solution.status, solution.iterations), (Status::Converged, 5));
        assert_eq!(s.shown, 5);
        assert_eq!(s.pose, solution.variables);
    }

    #[wasm_bindgen_test(unsupported = test)]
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

    #[wasm_bindgen_test(unsupported = test)]
    fn a_nan_target_is_refused_and_the_old_target_kept() {
        let mut s = AppState::default();
        s.apply(Action::SetTarget([f64::NAN, 1.0]));
        assert_eq!(s.target, [12.0, REPORT_WALL_Y]);
        assert_eq!(s.notice.map(|n| n.input), Some("target".to_string()));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn snapping_puts_the_target_exactly_on_the_wall() {
        let mut s = AppState::default();
        s.apply(Action::SnapTargetToWall(15.0));
        assert_eq!(s.target, [15.0, REPORT_WALL_Y]);
        assert!(s.solution.as_ref().is_some_and(|x| x.status == Status::Converged));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_zero_tolerance_is_refused_and_a_valid_cap_adopted() {
        let mut s = AppState::default();
        s.apply(Action::SetTolerance(0.0));
        assert_eq!(s.notice.as_ref().map(|n| n.input.as_str()), Some("tolerance"));
        assert_eq!(s.options.tolerance, REPORT_TOLERANCE);
        s.apply(Action::SetMaxIterations(3));
        assert_eq!((s.notice.is_none(), s.options.max_iterations), (true, 3));
        assert!(s.solution.as_ref().is_some_and(|x| x.status == crate::kinematics::Status::IterationLimit));
    }

    #[wasm_bindgen_test(unsupported = test)]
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

    #[wasm_bindgen_test(unsupported = test)]
    fn dragging_shows_the_converged_pose_and_release_replays() {
        let mut s = AppState::default();
        s.apply(Action::DragTarget([20.0, -30.0]));
        let last = s.trace_len() - 1;
        assert_eq!(s.shown, last);
        assert!(!s.playing);
        assert!(s.dragging);
        s.apply(Action::ReleaseTarget);
        assert_eq!((s.shown, s.playing, s.dragging), (0, true, false));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_robust_solver_reaches_what_the_report_cannot() {
        let mut s = AppState::default();
        // From the straight finger the report's solver is stuck at θP = 0 for this target.
        s.apply(Action::SetTarget([50.0, -10.0]));
        assert!(s.status_line().contains("stuck: singular pose held at a joint limit"), "{}", s.status_line());
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        assert!(s.status_line().starts_with("converged"), "{}", s.status_line());
        s.apply(Action::SetTarget([95.0, 0.0]));
        assert!(
            s.status_line().starts_with("unreachable — no pose within the joint limits reaches (95.00, 0.00) mm"),
            "{}",
            s.status_line()
        );
        s.apply(Action::SetSolidWall(false));
        assert!(s.status_line().starts_with("unreachable — nearest reachable point shown"), "{}", s.status_line());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_speed_outside_its_range_is_refused() {
        let mut s = AppState::default();
        s.apply(Action::SetSpeed(f64::NAN));
        assert_eq!((s.speed, s.notice.map(|n| n.input)), (2.0, Some("speed".to_string())));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn choosing_the_thumb_switches_to_the_free_model() {
        let mut s = AppState::default();
        s.apply(Action::SelectFinger(Finger::Thumb));
        assert_eq!((s.model, s.chain.joint_count()), (ModelKind::Free, 2));
        assert!(s.notice.is_none());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn scrubbing_shows_an_iteration_and_is_clamped_to_the_trace() {
        let mut s = AppState::default();
        s.apply(Action::ShowIteration(2));
        let trace = s.solution.clone().expect("solved").trace;
        assert_eq!((s.shown, s.pose), (2, trace[2].variables));
        s.apply(Action::ShowIteration(1_000_000));
        assert_eq!(s.shown, trace.len() - 1);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn joint_angles_are_kept_inside_their_limits() {
        let mut s = AppState::default();
        s.apply(Action::SetJointAngle { joint: 1, value: 1.0 });
        assert_eq!(s.pose.y, 0.0, "PIP max is 0");
        s.apply(Action::SetJointAngle { joint: 7, value: 0.0 });
        assert!(s.notice.is_some());
    }

    /// The report's run far from its reach, (−30, −85) from its start, never settles (it
    /// wanders without repeating a pass, until it stagnates after about 1.1·10⁶ passes; the
    /// run to (90, −30) used before falls into a short cycle, now detected at once); with a
    /// cap of 10⁹ it becomes a pending run that the frames advance and Cancel stops.
    fn a_long_run() -> AppState {
        let mut s = solid_off();
        s.apply(Action::SetMaxIterations(1_000_000_000));
        s.apply(Action::SetTarget([-30.0, -85.0]));
        s
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_long_solve_is_pending_and_advanced_frame_by_frame() {
        let mut s = a_long_run();
        let run = s.pending.clone().expect("too long for one frame");
        assert_eq!(run.passes(), PASSES_PER_FRAME);
        assert!(s.solution.is_none());
        assert!(s.status_line().starts_with("solving… 10 000 of 1 000 000 000 passes"), "{}", s.status_line());
        s.apply(Action::Advance { passes: 2_500 });
        assert!(s.status_line().starts_with("solving… 12 500 of 1 000 000 000 passes"), "{}", s.status_line());
        // The pose shown is the run's latest iterate, the same as a plain solve capped there.
        let capped = s.chain.solve_report(
            &REPORT_START,
            Point2::new(-30.0, -85.0),
            &ReportOptions { max_iterations: 12_500, ..s.options },
        );
        assert_eq!(Some(s.pose), capped.map(|c| c.variables).ok());
        s.apply(Action::Cancel);
        assert!(s.pending.is_none());
        let line = s.status_line();
        assert!(line.starts_with("cancelled after 12 500 of 1 000 000 000 passes — "), "{line}");
        let solution = s.solution.clone().expect("the run so far is kept");
        assert_eq!((solution.iterations, solution.trace.len()), (12_500, 11_000));
        assert!(line.contains("(trace: the first 10 000 and last 1 000 passes)"), "{line}");
        assert_eq!(s.pose, solution.variables);
        assert_eq!(s.shown, solution.trace.len() - 1);
        // A new solve replaces the headline.
        s.apply(Action::SetTarget([12.0, -18.0]));
        assert!(s.status_line().starts_with("converged after 5 iterations"), "{}", s.status_line());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_pending_run_ends_on_its_own_and_a_new_target_replaces_it() {
        let mut s = solid_off();
        s.apply(Action::SetMaxIterations(25_000));
        s.apply(Action::SetTarget([-30.0, -85.0]));
        assert!(s.pending.is_some());
        s.apply(Action::Advance { passes: PASSES_PER_FRAME });
        s.apply(Action::Advance { passes: PASSES_PER_FRAME });
        assert!(s.pending.is_none());
        let solution = s.solution.clone().expect("finished");
        assert_eq!((solution.status, solution.iterations), (Status::IterationLimit, 25_000));
        assert!(s.status_line().contains("(trace: the first 10000 and last 1000 passes)"), "{}", s.status_line());
        s.apply(Action::SetTarget([-30.0, -85.0]));
        assert!(s.pending.is_some());
        s.apply(Action::DragTarget([12.0, -18.0]));
        assert!(s.pending.is_none(), "a short solve finishes in the same frame");
        assert_eq!(s.solution.as_ref().map(|x| x.iterations), Some(5));
        // Advance and Cancel without a pending run change nothing.
        let before = s.clone();
        s.apply(Action::Advance { passes: 10 });
        s.apply(Action::Cancel);
        assert_eq!(s, before);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_scene_description_reads_the_pose_target_and_status() {
        let mut s = solid_off();
        s.apply(Action::SetTarget([20.0, -30.0]));
        s.apply(Action::ShowIteration(1));
        let text = s.scene_description();
        // The tip of iteration 1, from the trace itself (not from the pose the state keeps).
        let tip = s.solution.as_ref().and_then(|x| x.trace.get(1)).map(|it| it.tip).expect("a trace");
        for part in [
            "index finger, coupled model θD = 0.6667·θP".to_string(),
            format!("Tip at x = {:.3} mm, y = {:.3} mm", tip.x, tip.y),
            "target at x = 20.000 mm, y = -30.000 mm".to_string(),
            format!("iteration 1 of {}", s.trace_len() - 1),
            format!("Status: {}.", s.status_with(None)),
        ] {
            assert!(text.contains(&part), "{part:?} missing from {text:?}");
        }
        // Every touch interval of the wall is given in words (not only as a green bar).
        assert!(!s.touch.is_empty());
        for t in &s.touch {
            assert!(text.contains(&format!("x = {:.1} to {:.1} mm", t[0], t[1])), "{text}");
        }
        s.apply(Action::SelectFinger(Finger::Thumb));
        assert!(s.scene_description().starts_with("thumb finger, free model; joint angles θM = "));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn reduced_motion_shows_the_final_iteration_instead_of_replaying() {
        // A drag release: with motion the replay starts at iteration 0; reduced, the last one stays.
        let mut moving = solid_off();
        moving.apply(Action::DragTarget([20.0, -30.0]));
        let last = moving.trace_len() - 1;
        assert!(last > 1, "the solve takes several iterations");
        let mut still = moving.clone();
        moving.apply(Action::ReleaseTarget);
        assert_eq!((moving.shown, moving.playing), (0, true));
        still.apply(Action::SetReducedMotion(true));
        still.apply(Action::ReleaseTarget);
        assert_eq!((still.shown, still.playing, still.dragging), (last, false, false));
        assert_eq!(
            still.pose,
            still.solution.as_ref().map(|x| x.variables).unwrap_or_default(),
            "posed at the final iteration"
        );
        // Play still plays on request, from the first iteration, to the end.
        still.apply(Action::Play);
        assert_eq!((still.shown, still.playing), (0, true));
        for _ in 0..last {
            still.apply(Action::Tick);
        }
        assert_eq!((still.shown, still.playing), (last, false));

        // A long solve finished after the release: no replay either.
        let mut s = solid_off();
        s.apply(Action::SetReducedMotion(true));
        s.apply(Action::DragTarget([-30.0, -85.0]));
        s.apply(Action::ReleaseTarget);
        assert!(s.replay_when_solved);
        s.apply(Action::Advance { passes: s.passes_per_frame() });
        assert!(s.pending.is_none());
        assert_eq!((s.shown, s.playing), (s.trace_len() - 1, false));
        let mut whole = solid_off();
        whole.apply(Action::SetTarget([-30.0, -85.0]));
        assert_eq!(s.solution, whole.solution, "the same run as in one go");

        // Turning reduced motion on stops a replay; Reset keeps the viewer's preference.
        let mut p = AppState::default();
        p.apply(Action::Play);
        assert!(p.playing);
        p.apply(Action::SetReducedMotion(true));
        assert!(!p.playing);
        p.apply(Action::Reset);
        assert!(p.reduced_motion);
        p.apply(Action::SetReducedMotion(false));
        assert!(!p.reduced_motion);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_failing_solve_while_dragging_is_spread_over_frames_and_replays_after_release() {
        // (−30, −85) is out of reach and the report's solver never repeats a pass there: it runs
        // to its cap of 10 000 passes.
        let mut whole = solid_off();
        whole.apply(Action::SetTarget([-30.0, -85.0]));
        let expected = whole.solution.clone().expect("one frame is enough when not dragging");
        assert_eq!(expected.iterations, REPORT_MAX_ITERATIONS);

        let mut s = solid_off();
        s.apply(Action::DragTarget([-30.0, -85.0]));
        assert_eq!(s.passes_per_frame(), DRAG_PASSES_PER_FRAME);
        assert_eq!(s.pending.as_ref().map(ReportRun::passes), Some(DRAG_PASSES_PER_FRAME));
        assert!(s.status_line().starts_with("solving… 1 000 of 10 000 passes"), "{}", s.status_line());
        s.apply(Action::ReleaseTarget);
        assert_eq!(s.passes_per_frame(), PASSES_PER_FRAME);
        assert!(!s.playing, "nothing to replay yet");
        s.apply(Action::Advance { passes: s.passes_per_frame() });
        // The same run as in one go, and it replays from its first iteration.
        assert!(s.pending.is_none());
        assert_eq!(s.solution.as_ref(), Some(&expected));
        assert_eq!((s.shown, s.playing), (0, true));
        // A new drag forgets the replay of a run it replaced.
        s.apply(Action::DragTarget([-30.0, -85.0]));
        s.apply(Action::ReleaseTarget);
        s.apply(Action::DragTarget([12.0, -18.0]));
        assert!(!s.replay_when_solved);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn unreadable_text_only_sets_the_notice() {
        let mut s = AppState::default();
        let before = s.clone();
        let e = crate::syntax::parse_count("abc", "max iterations").expect_err("not a count");
        s.apply(Action::Unreadable(e));
        let notice = s.notice.clone().expect("a notice");
        assert_eq!(notice.input, "max iterations");
        assert_eq!(notice.message, "max iterations \"abc\": is not a whole number (digits only, like 10000)");
        assert_eq!(AppState { notice: None, ..s }, before);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn counts_are_grouped_by_threes() {
        assert_eq!(grouped(0), "0");
        assert_eq!(grouped(999), "999");
        assert_eq!(grouped(1_000), "1 000");
        assert_eq!(grouped(123_456), "123 456");
        assert_eq!(grouped(1_000_000_000), "1 000 000 000");
    }

    /// The largest |y + 18| over the trace's tips, computed here from the trace itself.
    fn wall_departure(s: &AppState) -> (f64, usize) {
        let trace = &s.solution.as_ref().expect("a trace").trace;
        trace
            .iter()
            .enumerate()
            .map(|(i, it)| ((it.tip.y - REPORT_WALL_Y).abs(), i))
            .fold((-1.0, 0), |a, b| if b.0 > a.0 { b } else { a })
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_wall_sequence_by_waypoints_leaves_the_wall() {
        let mut s = AppState::default();
        s.apply(Action::SelectFinger(Finger::Little));
        s.apply(Action::RunWallSequence(WallMode::Waypoints));
        assert_eq!((s.finger, s.model, s.chain.clone()), (Finger::Index, ModelKind::Coupled, Chain::report_index()));
        let solution = s.solution.clone().expect("a trace");
        // Six solves from the report's pose, each warm-started from the previous result: the
        // trace starts at that pose and ends on the wall at x = 18 within the report's tolerance.
        assert_eq!(solution.trace[0].variables, WALL_SEQUENCE_START);
        let end = solution.trace.last().expect("entries").tip;
        assert!((end - Point2::new(18.0, -18.0)).norm() < REPORT_TOLERANCE);
        let (far, at) = wall_departure(&s);
        assert!(far > 0.02 && far < 0.05, "the first Newton step lifts the tip ~0.03 mm: {far}");
        assert_eq!(at, 1, "the first step of the first solve");
        let line = s.status_line();
        assert!(
            line.contains(&format!("largest departure from the wall {far:.6} mm at waypoint 0, iterate 1")),
            "{line}"
        );
        assert_eq!(s.shown, solution.trace.len() - 1);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_wall_sequence_by_sliding_stays_on_the_wall() {
        let mut s = AppState::default();
        s.apply(Action::RunWallSequence(WallMode::Cartesian));
        let solution = s.solution.clone().expect("a trace");
        // The start tip's foot on the wall (x ≈ 12), then 11 steps to x = 13 and 10 per mm to 18.
        assert_eq!(solution.trace.len(), 62);
        let (far, _) = wall_departure(&s);
        assert!(far < 1e-9, "{far}");
        for pair in solution.trace.windows(2) {
            let dx = pair[1].tip.x - pair[0].tip.x;
            assert!(dx > 0.09 && dx <= 0.1 + 1e-9, "steps of at most 0.1 mm along x: {dx}");
        }
        let line = s.status_line();
        assert!(line.contains(&format!("stays within {far:.1e} mm of the wall")), "{line}");
        assert!((solution.tip - Point2::new(18.0, -18.0)).norm() < 1e-9);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_closed_form_gives_an_exact_pose_or_the_reason() {
        let mut s = solid_off();
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        let solution = s.solution.clone().expect("exact");
        assert_eq!(solution.trace.len(), 1);
        // The tip of the pose, recomputed here by forward kinematics, is the target.
        let tip = s.chain.tip(&s.chain.joint_angles(&s.pose));
        assert!((tip - Point2::new(12.0, -18.0)).norm() < 1e-9);
        // Nearest the current pose, which was the report's solution for this target.
        // (that one is within the report's 0.01 mm, so its angles agree to about 10⁻³ rad).
        assert!((s.pose.x + 0.1439013).abs() < 1e-3 && (s.pose.y + 2.03578803).abs() < 1e-3, "{:?}", s.pose);
        assert!(s.status_line().starts_with("closed form: the exact pose nearest"), "{}", s.status_line());
        s.apply(Action::SetTarget([95.0, 0.0]));
        assert!(s.solution.is_none());
        assert!(
            s.status_line().starts_with("closed form: no pose reaches the target — beyond the reach"),
            "{}",
            s.status_line()
        );
        // The free finger: the option is refused, with the reason.
        s.apply(Action::SelectSolver(SolverChoice::Report));
        s.apply(Action::SelectModel(ModelKind::Free));
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        assert_eq!(s.solver, SolverChoice::Report);
        assert!(s.notice.as_ref().is_some_and(|n| n.message.starts_with("the free finger needs a tip angle")));
        // From the closed form to the free finger: the robust solver goes on, with a notice.
        s.apply(Action::SelectModel(ModelKind::Coupled));
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        assert_eq!(s.solver, SolverChoice::Closed);
        s.apply(Action::SelectModel(ModelKind::Free));
        assert_eq!(s.solver, SolverChoice::Robust);
        assert!(
            s.notice
                .as_ref()
                .is_some_and(|n| n.input == "solver" && n.message.contains("the robust solver is used instead"))
        );
        assert_eq!(
            crate::share::SharedScene::from_query(&s.shared().to_query()).1,
            vec![],
            "its link reads back without a notice"
        );
        // The thumb (free, two joints) has a closed form.
        s.apply(Action::SelectFinger(Finger::Thumb));
        s.apply(Action::SetTarget([40.0, -20.0]));
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        let tip = s.chain.tip(&s.chain.joint_angles(&s.pose));
        assert!((tip - Point2::new(40.0, -20.0)).norm() < 1e-9, "{tip}");
    }

    #[wasm_bindgen_test(unsupported = test)]
    #[cfg(not(target_arch = "wasm32"))] // serde_json is a native-only dependency
    fn the_trace_json_lists_the_tips() {
        let s = AppState::default();
        let json: serde_json::Value = serde_json::from_str(&s.trace_json()).expect("valid JSON");
        let trace = &s.solution.as_ref().expect("solved").trace;
        assert_eq!(json["length"], 6);
        assert_eq!(json["tips"][5][0].as_f64(), Some(trace[5].tip.x));
        assert_eq!(json["tips"][5][1].as_f64(), Some(trace[5].tip.y));
    }

    /// The report's index finger (39.8, 22.4, 15.8 mm) by eq. (1), written out here: P, D and E
    /// for joint angles (θM, θP, θD).
    fn index_points(q: [f64; 3]) -> [[f64; 2]; 3] {
        let (l1, l2, l3) = (39.8, 22.4, 15.8);
        let (a, b, c) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let p = [l1 * a.cos(), l1 * a.sin()];
        let d = [p[0] + l2 * b.cos(), p[1] + l2 * b.sin()];
        [p, d, [d[0] + l3 * c.cos(), d[1] + l3 * c.sin()]]
    }

    /// P, D and E of the pose shown, by [`index_points`] (coupled: θD = 2/3 θP).
    fn shown_points(s: &AppState) -> [[f64; 2]; 3] {
        index_points([s.pose.x, s.pose.y, 2.0 / 3.0 * s.pose.y])
    }

    fn is_clean_here(points: &[[f64; 2]; 3]) -> bool {
        points.iter().all(|p| p[1] >= REPORT_WALL_Y - 1e-9)
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_target_moved_into_the_object_stops_on_its_surface_unless_the_wall_is_off() {
        let mut s = AppState::default();
        assert!(s.solid_wall, "on by default");
        s.apply(Action::DragTarget([29.0, -49.0]));
        assert_eq!(s.target, [29.0, REPORT_WALL_Y], "stopped on the wall line");
        // Dragging on inside the object slides it along the wall; lifting it off is a plain drag.
        s.apply(Action::DragTarget([35.0, -60.0]));
        assert_eq!(s.target, [35.0, REPORT_WALL_Y]);
        s.apply(Action::DragTarget([35.0, -10.0]));
        assert_eq!(s.target, [35.0, -10.0]);
        s.apply(Action::ReleaseTarget);
        // The arrow keys too: a nudge down from the wall stays on it.
        s.apply(Action::SnapTargetToWall(40.0));
        s.apply(Action::SetTarget([40.0, REPORT_WALL_Y - 0.5]));
        assert_eq!(s.target, [40.0, REPORT_WALL_Y]);
        // The robust solver puts the tip there, on the wall line, with no joint in the object.
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        let points = shown_points(&s);
        assert!(
            (points[2][0] - 40.0).hypot(points[2][1] + 18.0) < REPORT_TOLERANCE && is_clean_here(&points),
            "{points:?}"
        );
        // Off: as before, the target goes into the object.
        s.apply(Action::SetSolidWall(false));
        s.apply(Action::DragTarget([29.0, -49.0]));
        assert_eq!(s.target, [29.0, -49.0]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_robust_solver_and_the_closed_form_return_clean_poses_with_the_wall_solid() {
        for solver in [SolverChoice::Robust, SolverChoice::Closed] {
            let mut s = AppState::default();
            s.apply(Action::SelectSolver(solver));
            // Targets that clean poses reach (eq. (1) here), and one on the wall line.
            let mut targets = vec![[40.0, -18.0]];
            for (m, p) in [(0.1, -0.3), (0.3, -0.9), (0.4, -1.2), (0.9, -2.0)] {
                let points = index_points([m, p, 2.0 / 3.0 * p]);
                assert!(is_clean_here(&points));
                targets.push(points[2]);
            }
            for target in targets {
                s.apply(Action::SetTarget(target));
                let points = shown_points(&s);
                let e = points[2];
                assert!(
                    (e[0] - target[0]).hypot(e[1] - target[1]) < REPORT_TOLERANCE,
                    "{solver:?} {target:?}: tip {e:?}"
                );
                assert!(is_clean_here(&points), "{solver:?} {target:?}: {points:?}");
                assert!(s.inside_wall().is_empty());
                assert!(!s.status_line().contains("inside the wall"), "{}", s.status_line());
            }
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_closed_form_with_the_solid_wall_moves_continuously_along_a_drag() {
        let mut s = AppState::default();
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        s.apply(Action::SetTarget([30.0, -5.0]));
        let mut last = s.pose;
        for i in 1..=40 {
            s.apply(Action::DragTarget([30.0 + 0.5 * f64::from(i), -5.0 - 0.3 * f64::from(i)]));
            assert!(is_clean_here(&shown_points(&s)), "step {i}");
            let jump = (s.pose - last).amax();
            assert!(jump < 0.05, "step {i}: the pose jumped by {jump} rad");
            last = s.pose;
        }
    }

    /// The clean tip nearest `target` by brute force: the coupled index finger's limit box on a
    /// grid, every pose with P, D and E on or above the wall line.
    fn brute_nearest_clean(target: [f64; 2]) -> (f64, [f64; 2]) {
        let n = 1200;
        let (m0, m1) = (-std::f64::consts::FRAC_PI_3, std::f64::consts::FRAC_PI_3);
        let (p0, p1) = (-2.0 * std::f64::consts::FRAC_PI_3, 0.0);
        let mut best = (f64::INFINITY, [0.0, 0.0]);
        for i in 0..=n {
            let m = m0 + (m1 - m0) * f64::from(i) / f64::from(n);
            for j in 0..=n {
                let p = p0 + (p1 - p0) * f64::from(j) / f64::from(n);
                let points = index_points([m, p, 2.0 / 3.0 * p]);
                if is_clean_here(&points) {
                    let e = points[2];
                    let d = (e[0] - target[0]).hypot(e[1] - target[1]);
                    if d < best.0 {
                        best = (d, e);
                    }
                }
            }
        }
        best
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_target_every_pose_of_which_enters_the_wall_is_blocked_and_the_tip_goes_to_the_nearest_clean_point() {
        let mut s = AppState::default();
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        s.apply(Action::SetTarget([12.0, -18.0]));
        let line = s.status_line();
        assert!(
            line.starts_with(
                "blocked by the wall: every pose that reaches (12.00, -18.00) mm puts D inside the object"
            ),
            "{line}"
        );
        let points = shown_points(&s);
        assert!(is_clean_here(&points), "{points:?}");
        let (best, at) = brute_nearest_clean([12.0, -18.0]);
        let e = points[2];
        let d = (e[0] - 12.0).hypot(e[1] + 18.0);
        // No clean tip is nearer than the one shown; the grid's spacing (≈ 0.1 mm at the tip) bounds the gap.
        assert!(d <= best + 1e-6 && d > best - 0.15, "shown {e:?} at {d} mm; brute force {at:?} at {best} mm");
        assert!(
            line.contains(&format!("nearest clean reachable point ({:.2}, {:.2}) mm, {d:.2} mm away", e[0], e[1])),
            "{line}"
        );
        // The closed form says the same.
        s.apply(Action::SelectSolver(SolverChoice::Closed));
        let line = s.status_line();
        assert!(
            line.starts_with(
                "closed form: blocked by the wall: every pose that reaches (12.00, -18.00) mm puts D inside"
            ),
            "{line}"
        );
        assert!(is_clean_here(&shown_points(&s)));
        // Out of reach and inside the object: said so, and the nearest clean point given.
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        s.apply(Action::SetTarget([95.0, 0.0]));
        assert!(s.status_line().starts_with("unreachable — no pose within the joint limits reaches (95.00, 0.00) mm; the tip is at the nearest clean reachable point"));
        s.apply(Action::SetSolidWall(false));
        s.apply(Action::SetTarget([29.0, -49.0]));
        s.apply(Action::SetSolidWall(true));
        assert_eq!(s.target, [29.0, -49.0], "the setting keeps the target; the solve says where it is");
        let line = s.status_line();
        assert!(line.starts_with("the target (29.00, -49.00) mm is inside the object (below the wall line y = -18 mm); the tip is at the nearest clean reachable point"), "{line}");
        assert!(is_clean_here(&shown_points(&s)));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_status_line_says_which_joints_are_inside_the_wall_for_any_pose_shown() {
        // Forward kinematics: the finger straight down at θM = −60°.
        let mut s = AppState::default();
        s.apply(Action::SetJointAngle { joint: 0, value: -std::f64::consts::FRAC_PI_3 });
        s.apply(Action::SetJointAngle { joint: 1, value: 0.0 });
        let [p, d, e] = index_points([-std::f64::consts::FRAC_PI_3, 0.0, 0.0]);
        let expected = format!(
            "P is {:.1} mm, D {:.1} mm and E {:.1} mm inside the wall",
            -18.0 - p[1],
            -18.0 - d[1],
            -18.0 - e[1]
        );
        assert!(s.status_line().ends_with(&expected), "{} vs {expected}", s.status_line());
        // The screen reader's description (the state's, then the canvas's wall sentence) names
        // each joint once, with its depth.
        let described = format!("{} {}", s.scene_description(), crate::scene::solid_wall_description(&s));
        for (joint, y) in [("P", p[1]), ("D", d[1]), ("E", e[1])] {
            let phrase = format!("{joint} is {:.1} mm inside the wall", -18.0 - y);
            assert_eq!(described.matches(&phrase).count(), 1, "{phrase:?} in {described:?}");
        }
        // Run (1): the report's pose puts D inside, and the status says the report's solver ignores the wall.
        let s = AppState::default();
        let [_, d, e] = shown_points(&s);
        assert!(e[1] > -18.0 && d[1] < -18.0, "{d:?} {e:?}");
        let expected = format!("; D is {:.1} mm inside the wall", -18.0 - d[1]);
        assert!(s.status_line().ends_with(&expected), "{}", s.status_line());
        // Every iteration of a replay: the one shown, here the report's start pose (−30°, 0).
        let mut s = AppState::default();
        s.apply(Action::ShowIteration(0));
        let [p, d, e] = index_points([-std::f64::consts::FRAC_PI_6, 0.0, 0.0]);
        let expected = format!(
            "P is {:.1} mm, D {:.1} mm and E {:.1} mm inside the wall",
            -18.0 - p[1],
            -18.0 - d[1],
            -18.0 - e[1]
        );
        assert!(s.status_line().contains(&expected), "{} vs {expected}", s.status_line());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_failure_of_the_reports_solver_on_a_reachable_target_offers_the_solver_that_reaches_it() {
        for solid in [true, false] {
            let mut s = AppState::default();
            s.apply(Action::SetSolidWall(solid));
            // From the straight finger the report's solver is stuck at θP = 0 for this target.
            s.apply(Action::SetTarget([50.0, -10.0]));
            let line = s.status_line();
            assert!(line.contains("stuck: singular pose"), "{line}");
            let cleanly = if solid { " with no joint inside the wall" } else { "" };
            assert!(
                line.ends_with(&format!(
                    "the target is reachable: the robust solver reaches it{cleanly}, and so does the closed form"
                )),
                "{line}"
            );
            let rescue = s.rescue.clone().expect("offered");
            assert_eq!(
                (rescue.solver, rescue.reaching.clone()),
                (SolverChoice::Robust, vec![SolverChoice::Robust, SolverChoice::Closed])
            );
            let (limits, target, finger) = (s.limits.clone(), s.target, s.finger);
            s.apply(Action::ResolveWith(rescue.solver));
            assert_eq!(
                (s.solver, s.limits.clone(), s.target, s.finger),
                (SolverChoice::Robust, limits, target, finger),
                "the scene is kept"
            );
            let points = shown_points(&s);
            assert!((points[2][0] - 50.0).hypot(points[2][1] + 10.0) < REPORT_TOLERANCE, "{points:?}");
            assert!(s.status_line().starts_with("converged"), "{}", s.status_line());
            assert!(s.rescue.is_none(), "nothing more to offer");
        }
        // The closed form is offered where the robust solver cannot help, and never for an
        // unreachable target.
        let mut s = AppState::default();
        s.apply(Action::SetTarget([95.0, 0.0]));
        assert_eq!(s.solution.as_ref().map(|x| x.status == Status::Converged), Some(false));
        assert!(s.rescue.is_none() && !s.status_line().contains("reachable:"), "{}", s.status_line());
        // While dragging nothing is searched; the release finds it.
        let mut s = AppState::default();
        s.apply(Action::DragTarget([50.0, -10.0]));
        assert!(s.rescue.is_none());
        s.apply(Action::ReleaseTarget);
        assert!(s.rescue.is_some());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn turning_the_solid_wall_off_and_on_solves_the_scene_again_from_where_it_started() {
        let mut s = AppState::default();
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        let on = s.clone();
        assert!(s.status_line().starts_with("blocked by the wall"));
        s.apply(Action::SetSolidWall(false));
        let points = shown_points(&s);
        assert!(
            (points[2][0] - 12.0).hypot(points[2][1] + 18.0) < REPORT_TOLERANCE && !is_clean_here(&points),
            "{points:?}"
        );
        assert!(s.status_line().starts_with("converged") && s.status_line().contains("D is"), "{}", s.status_line());
        s.apply(Action::SetSolidWall(true));
        assert_eq!((&s.solution, s.pose, s.status_line()), (&on.solution, on.pose, on.status_line()));
        // A posed finger stays as it is.
        s.apply(Action::SetJointAngle { joint: 0, value: -0.2 });
        let posed = s.clone();
        s.apply(Action::SetSolidWall(false));
        assert_eq!((s.pose, s.solution.clone()), (posed.pose, None));
    }

    #[wasm_bindgen_test(unsupported = test)]
    #[cfg(not(target_arch = "wasm32"))] // serde_json is a native-only dependency
    fn the_trace_json_lists_the_joints_inside_the_wall_for_each_entry() {
        let s = AppState::default();
        let json: serde_json::Value = serde_json::from_str(&s.trace_json()).expect("valid JSON");
        let trace = &s.solution.as_ref().expect("solved").trace;
        let inside = json["inside_wall"].as_array().expect("a list");
        assert_eq!(inside.len(), trace.len());
        for (entry, it) in inside.iter().zip(trace) {
            let [p, d, e] = index_points([it.q.x, it.q.y, it.q.z]);
            let expected: Vec<(&str, f64)> = [("P", p), ("D", d), ("E", e)]
                .into_iter()
                .filter(|(_, at)| at[1] < -18.0 - 1e-9)
                .map(|(j, at)| (j, -18.0 - at[1]))
                .collect();
            let got: Vec<(&str, f64)> = entry
                .as_array()
                .expect("a list")
                .iter()
                .map(|x| (x["joint"].as_str().unwrap_or("?"), x["depth_mm"].as_f64().unwrap_or(f64::NAN)))
                .collect();
            assert_eq!(got.len(), expected.len(), "{got:?} vs {expected:?}");
            for (g, x) in got.iter().zip(&expected) {
                assert!(g.0 == x.0 && (g.1 - x.1).abs() < 1e-9, "{got:?} vs {expected:?}");
            }
        }
        assert_eq!(
            inside[0].as_array().map(Vec::len),
            Some(3),
            "the report's start pose (−30°, 0) has P, D and E inside"
        );
        assert_eq!(inside[5][0]["joint"], "D", "run (1)'s pose has D inside");
        assert_eq!((json["solid_wall"].as_bool(), json["verdict"].is_null()), (Some(true), true));
        let mut s = AppState::default();
        s.apply(Action::SelectSolver(SolverChoice::Robust));
        let json: serde_json::Value = serde_json::from_str(&s.trace_json()).expect("valid JSON");
        assert_eq!(json["verdict"], "blocked_by_wall");
        assert!(
            json["inside_wall"].as_array().and_then(|v| v.last()).and_then(|v| v.as_array()).is_some_and(Vec::is_empty)
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_wall_sequence_says_how_much_of_its_path_a_clean_pose_can_do() {
        let mut s = AppState::default();
        s.apply(Action::RunWallSequence(WallMode::Waypoints));
        let start = s.clean_touch.first().map(|t| t[0]).expect("the tip touches the wall cleanly somewhere");
        assert!(start > 17.0 && start < 18.0, "{start}");
        let from = s.solution.as_ref().and_then(|x| x.trace.first()).map(|it| it.tip.x).expect("a trace");
        let line = s.status_line();
        let expected = format!(
            "Cleanly, the tip touches y = -18 mm only for x = {start:.2} to {:.2} mm, so {:.2} of the path's {:.2} mm (x = {from:.2} to {start:.2} mm) is impossible without a joint inside the object",
            s.clean_touch[0][1],
            start - from,
            18.0 - from
        );
        assert!(line.contains(&expected), "{line}\n{expected}");
        // And how deep the run goes, from its poses (eq. (1) written out here).
        let deepest_d = s
            .solution
            .as_ref()
            .expect("a trace")
            .trace
            .iter()
            .map(|it| -18.0 - index_points([it.q.x, it.q.y, it.q.z])[1][1])
            .fold(f64::MIN, f64::max);
        assert!(line.contains(&format!("along the run D reaches {deepest_d:.1} mm inside the wall")), "{line}");
    }

    /// The pixel of a world point on a typical canvas for a state's view.
    fn pixel_of(s: &AppState, p: [f64; 2]) -> [f64; 2] {
        crate::scene::Layout { width: 1600.0, height: 1100.0, dpr: 2.0 }.viewport(&s.view).to_pixel(p)
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn zooming_about_a_point_keeps_it_under_the_cursor() {
        let mut s = AppState::default();
        let centre = [15.0, -18.0];
        let before = pixel_of(&s, centre);
        let width = s.view.x_max - s.view.x_min;
        for _ in 0..6 {
            s.apply(Action::ZoomAt { centre, factor: 3.0 });
            let after = pixel_of(&s, centre);
            assert!(
                (after[0] - before[0]).abs() < 1e-6 && (after[1] - before[1]).abs() < 1e-6,
                "{before:?} → {after:?}"
            );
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

    /// Found by the robustness harness: a zoom about (0, f64::MAX) by a tiny factor made the
    /// view −∞ tall. The point is clamped into the widest view, the view stays finite and its
    /// centre within it, as a pan keeps it.
    #[wasm_bindgen_test(unsupported = test)]
    fn a_zoom_about_a_far_point_keeps_the_view_finite_and_near() {
        let bound = 0.5 * MAX_VIEW_REACHES * AppState::default().chain.total_length();
        for (centre, factor) in [([0.0, f64::MAX], 1.86e-308), ([f64::MIN, 1e300], 1e308), ([1e6, -1e6], 0.5)] {
            let mut s = AppState::default();
            s.apply(Action::ZoomAt { centre, factor });
            let v = s.view;
            assert!([v.x_min, v.x_max, v.y_min, v.y_max].iter().all(|c| c.is_finite()), "{v:?}");
            assert!(v.x_min < v.x_max && v.y_min < v.y_max, "{v:?}");
            let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
            assert!(c[0].abs() <= bound * (1.0 + 1e-12) && c[1].abs() <= bound * (1.0 + 1e-12), "{c:?} beyond {bound}");
        }
    }

    /// Found by tests/share.rs (a latent flake): zoomed out to the index finger's widest view,
    /// then the thumb: the view was wider than the thumb's widest, and its link read back with
    /// a notice. The view now shrinks into the new finger's bounds on every rebuild.
    #[wasm_bindgen_test(unsupported = test)]
    fn a_shorter_finger_shrinks_a_wide_view_into_its_bounds() {
        let mut s = AppState::default();
        s.apply(Action::ZoomAt { centre: [0.0, 0.0], factor: 0.2 });
        s.apply(Action::SelectFinger(Finger::Thumb));
        let widest = MAX_VIEW_REACHES * s.chain.total_length();
        let v = s.view;
        assert!(
            v.x_max - v.x_min <= widest * (1.0 + 1e-12) && v.y_max - v.y_min <= widest * (1.0 + 1e-12),
            "{v:?} vs {widest}"
        );
        assert_eq!(crate::share::SharedScene::from_query(&s.shared().to_query()).1, vec![]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn zoom_is_clamped_between_ten_microns_and_four_reaches() {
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

    #[wasm_bindgen_test(unsupported = test)]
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

    #[wasm_bindgen_test(unsupported = test)]
    fn panning_moves_the_view_by_the_given_millimetres_and_fit_restores_it() {
        let mut s = AppState::default();
        let v0 = s.view;
        s.apply(Action::ZoomAt { centre: [0.0, 0.0], factor: 10.0 });
        s.apply(Action::Pan { by: [2.5, -1.0] });
        let v = s.view;
        assert!((v.x_min - (v0.x_min / 10.0 + 2.5)).abs() < 1e-12 && (v.y_max - (v0.y_max / 10.0 - 1.0)).abs() < 1e-12);
        // The picture moves the other way: a point 2.5 mm right of the old centre is now at the centre
        // (zooming about M by 10 brought the centre to a tenth of its distance from M).
        let c = [(v.x_min + v.x_max) / 2.0, (v.y_min + v.y_max) / 2.0];
        let c0 = (v0.x_min + v0.x_max) / 2.0;
        assert!((c[0] - (c0 / 10.0 + 2.5)).abs() < 1e-12);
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
