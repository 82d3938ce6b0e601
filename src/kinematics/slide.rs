//! Sliding the fingertip along a wall y = h: the report's waypoint "illusion", measured, and
//! true sliding along a subdivided Cartesian path.
//!
//! **Waypoints** ([`slide_waypoints`]) is what the report's second appendix program does: each
//! target is solved by the report's iterative solver, warm-started from the previous result.
//! Only the converged poses lie on the wall; the iterates in between (which the report's
//! figure 27 plots, joined by straight lines) step back and forth off it. The departure is
//! measured over every iterate; the straight segments between iterates add nothing, because
//! |y − h| is convex along a segment and so is largest at one of its ends. The tip path an
//! animation would draw by interpolating the *joints* linearly between iterates is sampled
//! too ([`WaypointRun::joint_path_departure`]).
//!
//! **Cartesian** ([`slide_cartesian`]) is true sliding: the straight path along the wall is cut
//! into steps of at most `step` mm and each step is solved in closed form
//! ([`Chain::solve_closed`]), so the tip is on the wall to rounding. Joint continuity: the
//! solution nearest the previous pose is taken (the same branch), and a step whose nearest
//! solution is more than the jump bound away is a failure, as is a point no pose reaches.
//! The free 3-joint finger has a curve of poses per point; there the distal phalanx angle φ
//! is continued: each step tries 25 values of φ within ± three jump bounds of the previous
//! step's φ (a jump of at most one bound per joint moves φ by at most three) and keeps the
//! pose nearest the previous one; only when none is within the bound are all φ scanned
//! (every 0.001 rad) before the step is declared a failure.

use std::f64::consts::PI;
use std::fmt;

use nalgebra::Point2;

use super::chain::{Chain, JointAngles, Model, Variables};
use super::closed_form::{ExactPose, Unreachable, joint_jump};
use super::error::{InputError, OptionsError, TargetError, WallError};
use super::solver::{REPORT_WALL_Y, ReportOptions, Solution};

/// A start tip this close to the wall (mm) counts as on it (the report's tolerance).
pub const START_ON_WALL: f64 = 0.01;
/// A target this close to the wall (mm) counts as on it.
pub const TARGET_ON_WALL: f64 = 1e-9;
/// Tip angles tried on each side of the previous one (spread over ± three jump bounds), per
/// step, in the free model.
const TIP_ANGLE_TRIES: i32 = 12;
/// The spacing of the full-circle tip-angle scan that tells "unreachable" from "a flip".
const TIP_ANGLE_SCAN: f64 = 1e-3;
/// The default joint jump bound per mm of path step (rad/mm): a continuous motion of the
/// report's fingers along the wall turns its joints by at most about 0.05 rad per mm away from
/// singular poses, so this leaves a margin of ten.
pub const JUMP_PER_MM: f64 = 0.5;
/// The most steps a Cartesian run renders.
pub const MAX_STEPS: usize = 1_000_000;
/// Samples per iterate-to-iterate segment for [`WaypointRun::joint_path_departure`].
const JOINT_PATH_SAMPLES: usize = 64;

/// How far the tip strays (from the wall, or past a target) and where.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Departure {
    /// The distance (mm): |y_tip − h| for a departure from the wall; for an overshoot, how
    /// far past the target along the direction of travel.
    pub distance: f64,
    /// Which waypoint solve (0 = the first target).
    pub step: usize,
    /// Which iterate of that solve's trace (0 = its start pose).
    pub iterate: usize,
    /// The tip there (mm).
    pub tip: Point2<f64>,
}

/// One waypoint of the report's sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct WaypointStep {
    /// The target of this solve.
    pub target: Point2<f64>,
    /// The report solver's outcome, with every iterate in its trace.
    pub solution: Solution,
}

/// The report's warm-started waypoint sequence and how far its iterates leave the wall.
#[derive(Debug, Clone, PartialEq)]
pub struct WaypointRun {
    /// The wall height h (mm).
    pub wall_y: f64,
    /// One solve per target, in order; each starts from the previous one's result.
    pub steps: Vec<WaypointStep>,
    /// The largest |y − h| over every iterate of every solve (and so over the straight
    /// segments joining them, as plotted in the report's figure 27).
    pub departure: Departure,
    /// The largest |y − h| of the tip when the joints move linearly from each iterate to the
    /// next (sampled, 64 samples per segment), the path an animated finger would trace.
    pub joint_path_departure: Departure,
    /// The largest overshoot of an iterate past its target along x in the direction of
    /// travel: the "back and forth" of the report's figure 27 (0 when none overshoots).
    pub overshoot: Departure,
}

/// Runs the report's waypoint sequence: from `start`, each target in order by
/// [`Chain::solve_report`], warm-started from the previous result (as the report's code does,
/// also after a solve that did not converge).
///
/// The report's run: every solve converges onto the wall, yet its first Newton step lifts the
/// tip almost 0.03 mm off it, three times the report's own tolerance.
/// ```
/// use finger_ik_kinematics::{Chain, Finger, Model, ReportOptions, Variables, slide_waypoints};
/// use nalgebra::Point2;
/// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
/// let start = Variables::new(-0.1439013, -2.03578803, 0.0);
/// let targets: Vec<_> = (13..=18).map(|x| Point2::new(f64::from(x), -18.0)).collect();
/// let run = slide_waypoints(&index, &start, &targets, -18.0, &ReportOptions::default()).unwrap();
/// assert!(run.steps.iter().all(|s| s.solution.residual < 0.01));
/// assert!(run.departure.distance > 0.02);
/// ```
pub fn slide_waypoints(
    chain: &Chain,
    start: &Variables,
    targets: &[Point2<f64>],
    wall_y: f64,
    options: &ReportOptions,
) -> Result<WaypointRun, InputError> {
    check_wall(wall_y)?;
    if targets.is_empty() {
        return Err(TargetError::NoTargets.into());
    }
    let mut steps = Vec::with_capacity(targets.len());
    let mut from = *start;
    for &target in targets {
        let solution = chain.solve_report(&from, target, options)?;
        from = solution.variables;
        steps.push(WaypointStep { target, solution });
    }
    let off = |tip: Point2<f64>| (tip.y - wall_y).abs();
    let none = Departure { distance: -1.0, step: 0, iterate: 0, tip: Point2::origin() };
    let (mut departure, mut joint_path_departure) = (none, none);
    let mut overshoot = Departure { distance: 0.0, ..none };
    for (s, step) in steps.iter().enumerate() {
        let trace = &step.solution.trace;
        let from_x = trace.first().map_or(step.target.x, |it| it.tip.x);
        let direction = (step.target.x - from_x).signum();
        for (i, it) in trace.iter().enumerate() {
            let past = (it.tip.x - step.target.x) * direction;
            if past > overshoot.distance {
                overshoot = departure_point(past, s, i, it.tip);
            }
            if off(it.tip) > departure.distance {
                departure = Departure { distance: off(it.tip), step: s, iterate: i, tip: it.tip };
            }
            if off(it.tip) > joint_path_departure.distance {
                joint_path_departure = departure_point(off(it.tip), s, i, it.tip);
            }
            if let Some(next) = trace.get(i + 1) {
                for k in 1..JOINT_PATH_SAMPLES {
                    let t = k as f64 / JOINT_PATH_SAMPLES as f64;
                    let q = it.q + (next.q - it.q) * t;
                    let tip = chain.tip(&q);
                    if off(tip) > joint_path_departure.distance {
                        joint_path_departure = departure_point(off(tip), s, i, tip);
                    }
                }
            }
        }
    }
    Ok(WaypointRun { wall_y, steps, departure, joint_path_departure, overshoot })
}

fn departure_point(distance: f64, step: usize, iterate: usize, tip: Point2<f64>) -> Departure {
    Departure { distance, step, iterate, tip }
}

fn check_wall(wall_y: f64) -> Result<(), WallError> {
    if wall_y.is_finite() { Ok(()) } else { Err(WallError::Height { value: wall_y }) }
}

/// Options of true sliding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartesianOptions {
    /// The wall height h (mm). Default −18, the report's.
    pub wall_y: f64,
    /// The longest path step (mm). Default 0.1.
    pub step: f64,
    /// The largest joint jump allowed per step (rad, largest over the joints). Default
    /// 0.5 rad per mm of step (0.05 rad for 0.1 mm). A pose farther than this from the
    /// previous one is not a continuation of the motion but a jump to another branch.
    pub max_joint_jump: f64,
}

impl Default for CartesianOptions {
    fn default() -> Self {
        Self::with_step(REPORT_WALL_Y, 0.1)
    }
}

impl CartesianOptions {
    /// The options for a wall and a step, with the default jump bound
    /// [`JUMP_PER_MM`] × step.
    pub fn with_step(wall_y: f64, step: f64) -> Self {
        Self { wall_y, step, max_joint_jump: JUMP_PER_MM * step }
    }

    /// Checks every option.
    pub fn validate(&self) -> Result<(), InputError> {
        check_wall(self.wall_y)?;
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(OptionsError::StepSize { value: self.step }.into());
        }
        if !(self.max_joint_jump.is_finite() && self.max_joint_jump > 0.0) {
            return Err(OptionsError::JointJumpBound { value: self.max_joint_jump }.into());
        }
        Ok(())
    }
}

/// One rendered step of true sliding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideStep {
    /// The point of the path this step solves (on the wall).
    pub point: Point2<f64>,
    /// The model's variables.
    pub variables: Variables,
    /// The joint angles.
    pub q: JointAngles,
    /// The fingertip by forward kinematics (mm).
    pub tip: Point2<f64>,
    /// The distal phalanx direction φ (rad).
    pub tip_angle: f64,
    /// |y_tip − h| (mm).
    pub wall_error: f64,
    /// The largest joint change from the previous step (from the start pose for step 0), rad.
    pub joint_jump: f64,
}

/// Why true sliding stopped before the end of the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlideFailure {
    /// No pose inside the limits reaches this point of the path.
    LeavesReachableSet {
        /// x of the point (mm).
        x: f64,
        /// Why (in the free model: for the tip angle continued from the previous step).
        reason: Unreachable,
    },
    /// The point is reachable, but only by poses farther than the jump bound from the
    /// previous one: following the path would need a jump to another branch.
    BranchFlip {
        /// x of the point (mm).
        x: f64,
        /// The smallest jump that would reach it (rad); infinite when no reachable pose
        /// is within the tip angles tried (free model).
        jump: f64,
        /// The bound (rad).
        bound: f64,
    },
}

impl fmt::Display for SlideFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::LeavesReachableSet { x, reason } => {
                write!(f, "the path leaves the reachable set at x = {x:.4} mm: {reason}")
            }
            Self::BranchFlip { x, jump, bound } if jump.is_finite() => write!(
                f,
                "would need a branch flip at x = {x:.4} mm: the nearest pose is {:.3}° away, more than the {:.3}° allowed per step",
                jump.to_degrees(),
                bound.to_degrees()
            ),
            Self::BranchFlip { x, bound, .. } => write!(
                f,
                "would need a branch flip at x = {x:.4} mm: the point is reachable, but not with a tip angle \
                 within {:.3}° of the previous step's",
                bound.to_degrees()
            ),
        }
    }
}

impl SlideFailure {
    /// The machine-readable name used in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            Self::LeavesReachableSet { .. } => "leaves_reachable_set",
            Self::BranchFlip { .. } => "branch_flip",
        }
    }
}

/// True sliding along the wall, and how well it kept to it.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianRun {
    /// The wall height h (mm).
    pub wall_y: f64,
    /// Every rendered step, from the start tip's foot on the wall to the last target (or to
    /// the last point before a failure).
    pub steps: Vec<SlideStep>,
    /// The largest |y_tip − h| over the steps (mm).
    pub max_wall_error: f64,
    /// The largest distance of a step's tip from its path point (mm).
    pub max_path_error: f64,
    /// The largest joint jump of a step (rad), and which step.
    pub max_joint_jump: (f64, usize),
    /// Why the path could not be followed to its end, if it could not.
    pub failure: Option<SlideFailure>,
}

/// True sliding: from `start` (whose tip must be within 0.01 mm of the wall) along the wall
/// through `targets` (each on the wall), in steps of at most `options.step` mm.
///
/// The same targets as the report's, truly: every step's tip on the wall to rounding.
/// ```
/// use finger_ik_kinematics::{CartesianOptions, Chain, Finger, Model, Variables, slide_cartesian};
/// use nalgebra::Point2;
/// let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
/// let start = Variables::new(-0.1439013, -2.03578803, 0.0);
/// let targets: Vec<_> = (13..=18).map(|x| Point2::new(f64::from(x), -18.0)).collect();
/// let run = slide_cartesian(&index, &start, &targets, &CartesianOptions::default()).unwrap();
/// assert!(run.failure.is_none() && run.max_wall_error < 1e-9);
/// assert!(run.max_joint_jump.0 < CartesianOptions::default().max_joint_jump);
/// ```
pub fn slide_cartesian(
    chain: &Chain,
    start: &Variables,
    targets: &[Point2<f64>],
    options: &CartesianOptions,
) -> Result<CartesianRun, InputError> {
    options.validate()?;
    chain.variables_from(&start.as_slice()[..chain.dof()], "start pose")?;
    if targets.is_empty() {
        return Err(TargetError::NoTargets.into());
    }
    let h = options.wall_y;
    let start_q = chain.joint_angles(start);
    let start_tip = chain.tip(&start_q);
    if (start_tip.y - h).abs() > START_ON_WALL {
        return Err(off_wall("start tip".into(), start_tip, h, START_ON_WALL));
    }
    let mut xs = vec![start_tip.x];
    for (i, t) in targets.iter().enumerate() {
        if !(t.x.is_finite() && t.y.is_finite()) {
            return Err(TargetError::NotFinite { x: t.x, y: t.y }.into());
        }
        if (t.y - h).abs() > TARGET_ON_WALL {
            return Err(off_wall(format!("target {}", i + 1), *t, h, TARGET_ON_WALL));
        }
        xs.push(t.x);
    }
    // The path points: the start tip's foot on the wall, then each segment subdivided.
    let steps: f64 = xs.windows(2).map(|p| ((p[1] - p[0]).abs() / options.step).ceil().max(1.0)).sum();
    if steps.is_nan() || steps > MAX_STEPS as f64 {
        return Err(OptionsError::PathTooLong { steps, max: MAX_STEPS }.into());
    }
    let mut points = vec![xs[0]];
    for pair in xs.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let n = ((b - a).abs() / options.step).ceil().max(1.0) as usize;
        points.extend((1..=n).map(|i| a + (b - a) * (i as f64 / n as f64)));
    }
    let mut run = CartesianRun {
        wall_y: h,
        steps: Vec::with_capacity(points.len()),
        max_wall_error: 0.0,
        max_path_error: 0.0,
        max_joint_jump: (0.0, 0),
        failure: None,
    };
    let mut previous = start_q;
    for x in points {
        let point = Point2::new(x, h);
        match next_pose(chain, point, &previous, options.max_joint_jump)? {
            Ok(pose) => {
                let jump = joint_jump(&pose.q, &previous);
                let step = SlideStep {
                    point,
                    variables: pose.variables,
                    q: pose.q,
                    tip: pose.tip,
                    tip_angle: pose.tip_angle,
                    wall_error: (pose.tip.y - h).abs(),
                    joint_jump: jump,
                };
                run.max_wall_error = run.max_wall_error.max(step.wall_error);
                run.max_path_error = run.max_path_error.max((pose.tip - point).norm());
                if jump > run.max_joint_jump.0 {
                    run.max_joint_jump = (jump, run.steps.len());
                }
                run.steps.push(step);
                previous = pose.q;
            }
            Err(failure) => {
                run.failure = Some(failure);
                break;
            }
        }
    }
    Ok(run)
}

fn off_wall(what: String, p: Point2<f64>, wall_y: f64, tolerance: f64) -> InputError {
    TargetError::OffWall { what, x: p.x, y: p.y, wall_y, tolerance }.into()
}

/// The exact pose at `point` that continues `previous`, or why there is none.
fn next_pose(
    chain: &Chain,
    point: Point2<f64>,
    previous: &JointAngles,
    bound: f64,
) -> Result<Result<ExactPose, SlideFailure>, InputError> {
    let needs_tip_angle = matches!(chain.model(), Model::Free) && chain.joint_count() == 3;
    if !needs_tip_angle {
        let form = chain.solve_closed(point, None)?;
        return Ok(match (form.nearest(previous), form.reason) {
            (Some(pose), _) if joint_jump(&pose.q, previous) <= bound => Ok(*pose),
            (Some(pose), _) => Err(SlideFailure::BranchFlip { x: point.x, jump: joint_jump(&pose.q, previous), bound }),
            (None, Some(reason)) => Err(SlideFailure::LeavesReachableSet { x: point.x, reason }),
            (None, None) => Err(SlideFailure::BranchFlip { x: point.x, jump: f64::INFINITY, bound }),
        });
    }
    // The free finger: continue the tip angle φ from the previous pose's. As φ is the sum of
    // the three joint angles, a step within the bound changes φ by at most three bounds.
    let phi0 = previous.sum();
    // Beyond half a turn either way the window would only repeat tip angles (and a bound
    // near f64::MAX made 3·bound infinite).
    let window = (3.0 * bound).min(PI);
    let mut best: Option<ExactPose> = None;
    let mut first_reason = None;
    let consider = |phi: f64, best: &mut Option<ExactPose>| -> Result<Option<Unreachable>, InputError> {
        let form = chain.solve_closed(point, Some(phi))?;
        if let Some(pose) = form.nearest(previous)
            && best.is_none_or(|b| joint_jump(&pose.q, previous) < joint_jump(&b.q, previous))
        {
            *best = Some(*pose);
        }
        Ok(form.reason)
    };
    for j in 0..=2 * TIP_ANGLE_TRIES {
        // 0, +1, −1, +2, −2, …: the previous tip angle first.
        let signed = if j % 2 == 1 { (j + 1) / 2 } else { -(j / 2) };
        let phi = phi0 + window * f64::from(signed) / f64::from(TIP_ANGLE_TRIES);
        let reason = consider(phi, &mut best)?;
        if j == 0 {
            first_reason = reason;
        }
    }
    if let Some(pose) = best
        && joint_jump(&pose.q, previous) <= bound
    {
        return Ok(Ok(pose));
    }
    // No tip angle near the previous one works: scan them all, to find a continuation the
    // window missed, or to tell a branch flip from a point that no pose reaches.
    let scan = (2.0 * PI / TIP_ANGLE_SCAN).ceil() as usize;
    for i in 0..scan {
        consider(-PI + i as f64 * TIP_ANGLE_SCAN, &mut best)?;
    }
    let nearest = best.map(|pose| (joint_jump(&pose.q, previous), pose));
    if let Some((jump, pose)) = nearest
        && jump <= bound
    {
        return Ok(Ok(pose));
    }
    let nearest = nearest.map(|(jump, _)| jump);
    Ok(Err(match (nearest, first_reason) {
        (Some(jump), _) => SlideFailure::BranchFlip { x: point.x, jump, bound },
        (None, Some(reason)) => SlideFailure::LeavesReachableSet { x: point.x, reason },
        (None, None) => SlideFailure::BranchFlip { x: point.x, jump: f64::INFINITY, bound },
    }))
}
