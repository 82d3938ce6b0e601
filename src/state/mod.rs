//! The application state, its typed actions and the pure update function [`AppState::apply`].
//!
//! The page keeps one `AppState`; components dispatch [`Action`]s and read slices of it, and
//! never do kinematics themselves. Because `apply` is pure it is tested natively. Bad input is
//! never applied half-way: the state keeps its last good values and carries a [`Notice`] that
//! names the input, the rule and a hint.
//!
//! The folder, bottom to top (a file uses only those above it in this list, and `mod.rs`):
//! - `choices`: every menu's options, with the names links and test ids use;
//! - `actions`: what the user can do;
//! - `lessons`: the report's experiments as data, a script of actions each;
//! - `snapshot`: the scene as plain data ([`SharedScene`]) and its one checker;
//! - `view_ops`: zoom and pan within the finger's widest view;
//! - `solving`: the solvers on the target, the wall sequence, the closed-form adapter, the rescue;
//! - `text`: the status line and the canvas description;
//! - `reducer`: [`AppState::apply`], which runs all of the above.

mod actions;
mod choices;
pub mod lessons;
mod reducer;
mod snapshot;
mod solving;
#[cfg(test)]
mod tests;
mod text;
mod view_ops;

pub use actions::Action;
pub use choices::{Bound, Lesson, ModelKind, SolverChoice, StartPose, WallMode, closed_form_applies};
pub use reducer::SPEED_RANGE;
pub use snapshot::{SharedScene, check_target};
pub use solving::{DRAG_PASSES_PER_FRAME, PASSES_PER_FRAME, WALL_SEQUENCE_START, deepest_along};
pub use text::{CLOSED_NEEDS_TIP_ANGLE, clean_path_words, grouped, mm, penetration_words};
pub use view_ops::{MAX_VIEW_REACHES, MIN_VIEW_MM, SHARED_VIEW_SLACK, check_shared_view};

use crate::analysis::solid::{CleanWorkspace, Penetration, SolidOutcome, penetrations};
use crate::kinematics::{
    Chain, Finger, JointLimit, REPORT_COUPLING, REPORT_MAX_ITERATIONS, REPORT_START, REPORT_TOLERANCE, REPORT_WALL_Y,
    ReportOptions, ReportRun, Solution, Variables,
};
use crate::view::ViewBox;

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
    /// The joints of the pose shown that are inside the wall, palm first (empty when clean).
    pub fn inside_wall(&self) -> Vec<Penetration> {
        penetrations(&self.chain, &self.chain.joint_angles(&self.pose), self.wall_y)
    }

    /// Whether the scene is forward kinematics only (nothing solved, nothing pending).
    pub fn is_posed(&self) -> bool {
        self.solution.is_none() && self.pending.is_none() && self.headline.is_none()
    }

    /// Number of iterations in the current trace (0 without a solve).
    pub fn trace_len(&self) -> usize {
        self.solution.as_ref().map_or(0, |s| s.trace.len())
    }

    /// Whether the closed form can solve this chain without a tip angle (coupled or thumb).
    pub fn closed_form_applies(&self) -> bool {
        closed_form_applies(self.model, self.chain.joint_count())
    }
}
