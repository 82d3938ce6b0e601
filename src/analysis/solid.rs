//! The wall as a solid object: the object O = {y ≤ h} is something the finger touches, never
//! something it passes through.
//!
//! - which joints of a pose lie inside the wall, and how deep: [`super::penetration`];
//! - a pose is *clean* when P, D and the tip E are all on or above the wall line (the thumb:
//!   its IP joint and the tip). M sits at the origin above the wall (h < 0), and the half-plane
//!   is convex, so then no phalanx enters the object either;
//! - [`CleanWorkspace`]: where the tip can go cleanly (its exact boundary, area and extremes),
//!   the clean pose nearest a previous one, the nearest clean reachable point, and
//!   [`CleanWorkspace::solve`], the solid-wall verdict on a target;
//! - [`solve_dls_solid`]: the robust solver with the wall solid (its trace, then a clean end).
//!
//! # Where the clean tip can be
//!
//! The clean poses are the limit box cut by y_P ≥ h, y_D ≥ h and y_E ≥ h. y_P = L1·sin θM ≥ h
//! only narrows the MCP limit (to one or two pieces). The boundary of the clean workspace then
//! lies on the images of:
//! - the ordinary workspace boundary candidates of the finger with its MCP limit narrowed;
//! - the wall line itself (the tip on the wall);
//! - free model, D on the wall: the tip swings about D as θD turns (θM or θP at a limit, or
//!   the MCP–PIP pair straight or folded), the line y = h + L3 (the distal phalanx vertical
//!   above D as D slides along the wall), and the curves where D slides along the wall with
//!   θD held at a limit;
//! - coupled model, D on the wall: the one curve where D slides along the wall.
//!
//! The curves on which D slides are followed in joint space in steps of at most
//! [`WALL_CURVE_STEP`] rad, so the boundary there is within about 0.005 mm of the exact curve;
//! every other piece lies on its exact curve. Membership is exact: the clean φ-ranges in
//! closed form (free model) or the clean poses of the closed form (coupled model, thumb).

use std::f64::consts::PI;
use std::sync::OnceLock;

use nalgebra::{Point2, Vector2};

use super::orientation::{Orientations, free_clean_reachable, free_nearest_clean, sampled_poses};
use super::penetration::{Penetration, check_wall_line, is_clean, penetrations};
use super::wall::sub_intervals;
use super::workspace::{
    Candidate, JointRole, JointSegment, Oracle, Region, candidate_segments, check_point, e, trace_candidates,
};
use crate::kinematics::angle::{into_range, one_turn};
use crate::kinematics::{
    Chain, ChainSpec, DlsOptions, InputError, Iterate, JointAngles, JointLimit, Model, REPORT_WALL_Y, Solution, Status,
    Variables,
};

/// The longest joint-space step (rad) along a curve on which D slides along the wall.
pub const WALL_CURVE_STEP: f64 = 0.01;

/// The distal-phalanx angles φ with which a clean pose puts the tip at `p`: free model, exact
/// closed intervals (their ends in closed form); coupled model and thumb, the finitely many
/// clean poses as degenerate ranges [φ, φ]. Empty when `p` is below the wall or no clean pose
/// reaches it.
///
/// ```
/// use finger_ik::analysis::solid::clean_orientations;
/// use finger_ik::kinematics::{Chain, Finger, Model};
/// use nalgebra::Point2;
/// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
/// // On the wall at x = 40 the distal phalanx may point anywhere from flat to steeply down.
/// let o = clean_orientations(&index, Point2::new(40.0, -18.0), -18.0).unwrap();
/// assert!(!o.ranges.is_empty() && o.poses.iter().all(|q| finger_ik::analysis::penetration::is_clean(&index, q, -18.0)));
/// ```
pub fn clean_orientations(chain: &Chain, p: Point2<f64>, h: f64) -> Result<Orientations, InputError> {
    check_wall_line(h)?;
    super::orientation::clean_orientations(chain, p, h)
}

/// The deepest joint of `q` inside the wall and its depth (mm), or None when clean.
fn deepest(chain: &Chain, q: &JointAngles, h: f64) -> Option<Penetration> {
    penetrations(chain, q, h).into_iter().max_by(|a, b| a.depth.total_cmp(&b.depth))
}

/// The model's variables of joint angles `q` (coupled: (θM, θP, 0)).
pub fn variables_of(chain: &Chain, q: &JointAngles) -> Variables {
    match chain.model() {
        Model::Free => *q,
        Model::Coupled { .. } => Variables::new(q.x, q.y, 0.0),
    }
}

/// What the solid wall makes of a target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WallVerdict {
    /// A clean pose puts the tip on the target.
    Clean,
    /// The target is reachable, but every pose that reaches it puts a joint inside the wall;
    /// `joint` is the deepest one of the pose that enters least, `depth` mm deep.
    BlockedByWall {
        /// "P", "D" or "E" (the thumb: "I").
        joint: &'static str,
        /// Its depth (mm) in the least-penetrating pose.
        depth: f64,
    },
    /// The target lies below the wall line, inside the object.
    TargetInsideWall,
    /// No pose inside the joint limits reaches the target, wall or not.
    OutOfReach,
}

impl WallVerdict {
    /// The machine-readable status: "converged", "blocked_by_wall", "target_inside_wall" or
    /// "out_of_reach".
    pub fn name(&self) -> &'static str {
        match self {
            Self::Clean => "converged",
            Self::BlockedByWall { .. } => "blocked_by_wall",
            Self::TargetInsideWall => "target_inside_wall",
            Self::OutOfReach => "out_of_reach",
        }
    }
}

/// The solid wall's answer for one target.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidOutcome {
    /// What the wall makes of the target.
    pub verdict: WallVerdict,
    /// The clean pose returned: on the target when [`WallVerdict::Clean`], else at `nearest`
    /// (or the pose it was asked to stay near, when no clean pose exists at all).
    pub q: JointAngles,
    /// The tip of `q` (mm).
    pub tip: Point2<f64>,
    /// When not clean: the nearest clean reachable point to the target (mm), None when the
    /// finger has no clean pose at all.
    pub nearest: Option<Point2<f64>>,
}

/// Where the tip can go with no joint inside the wall, for one chain and wall line.
///
/// Membership and poses are computed on demand; the boundary is traced once, when first needed.
#[derive(Debug, Clone)]
pub struct CleanWorkspace {
    chain: Chain,
    wall_y: f64,
    /// The ordinary workspace's membership test (reachable at all, wall or not).
    oracle: Oracle,
    region: OnceLock<Region>,
}

/// Two clean workspaces are equal when their chain and wall are: everything else follows from
/// them (whether the boundary has been traced yet does not count).
impl PartialEq for CleanWorkspace {
    fn eq(&self, other: &Self) -> bool {
        self.chain == other.chain && self.wall_y == other.wall_y
    }
}

/// The clean workspace's extremes, read off its boundary (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CleanExtremes {
    /// Smallest x of a clean tip.
    pub x_min: f64,
    /// Largest x.
    pub x_max: f64,
    /// Smallest y (the wall line itself when the tip can touch it cleanly).
    pub y_min: f64,
    /// Largest y.
    pub y_max: f64,
    /// Nearest distance from M.
    pub r_min: f64,
    /// Farthest distance from M.
    pub r_max: f64,
}

impl CleanWorkspace {
    /// The clean workspace of `chain` against the wall y = `h` (checked: finite, below M).
    pub fn new(chain: &Chain, h: f64) -> Result<CleanWorkspace, InputError> {
        check_wall_line(h)?;
        Ok(CleanWorkspace { chain: chain.clone(), wall_y: h, oracle: Oracle::new(chain), region: OnceLock::new() })
    }

    /// The report's scene: the coupled index finger against the wall y = −18 mm.
    pub fn report() -> CleanWorkspace {
        let chain = Chain::report_index();
        CleanWorkspace { oracle: Oracle::new(&chain), chain, wall_y: REPORT_WALL_Y, region: OnceLock::new() }
    }

    /// The wall height h (mm).
    pub fn wall_y(&self) -> f64 {
        self.wall_y
    }

    /// The chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// Whether a clean pose puts the tip at `p` (exact up to rounding; false for NaN).
    pub fn contains(&self, p: Point2<f64>) -> bool {
        if !(p.x.is_finite() && p.y >= self.wall_y && p.y.is_finite()) {
            return false;
        }
        // Not reachable at all: no clean pose either (the ordinary test is the cheaper one).
        if !self.oracle.contains(p) {
            return false;
        }
        match free_clean_reachable(&self.chain, p, self.wall_y) {
            Some(reachable) => reachable,
            None => self
                .chain
                .solve_closed(p, None)
                .is_ok_and(|exact| exact.solutions.iter().any(|s| is_clean(&self.chain, &s.q, self.wall_y))),
        }
    }

    /// Whether any pose inside the limits puts the tip at `p`, wall or not.
    pub fn reachable(&self, p: Point2<f64>) -> bool {
        p.x.is_finite() && p.y.is_finite() && self.oracle.contains(p)
    }

    /// Among the clean poses whose tip is at `p`, the one nearest `near` (largest joint
    /// difference); None when no clean pose reaches `p`.
    pub fn nearest_pose(&self, p: Point2<f64>, near: &JointAngles) -> Option<JointAngles> {
        if !(p.x.is_finite() && p.y.is_finite()) || p.y < self.wall_y {
            return None;
        }
        if let Some(found) = free_nearest_clean(&self.chain, p, self.wall_y, near) {
            return found;
        }
        let exact = self.chain.solve_closed(p, None).ok()?;
        exact
            .solutions
            .iter()
            .filter(|s| is_clean(&self.chain, &s.q, self.wall_y))
            .min_by(|a, b| (a.q - near).amax().total_cmp(&(b.q - near).amax()))
            .map(|s| s.q)
    }

    /// The boundary of the clean workspace (traced on first use).
    pub fn region(&self) -> &Region {
        self.region.get_or_init(|| {
            let candidates = clean_candidates(&self.chain, self.wall_y);
            trace_candidates(&self.chain, &candidates, &|p| self.contains(p))
        })
    }

    /// Area of the clean workspace (mm²).
    pub fn area(&self) -> f64 {
        self.region().area
    }

    /// The extremes of the clean workspace, None when it is empty.
    pub fn extremes(&self) -> Option<CleanExtremes> {
        let mut points = self.region().loops.iter().flat_map(|l| l.points.iter());
        let first = points.next()?;
        let r = first.coords.norm();
        let mut x =
            CleanExtremes { x_min: first.x, x_max: first.x, y_min: first.y, y_max: first.y, r_min: r, r_max: r };
        for p in points {
            let r = p.coords.norm();
            x = CleanExtremes {
                x_min: x.x_min.min(p.x),
                x_max: x.x_max.max(p.x),
                y_min: x.y_min.min(p.y),
                y_max: x.y_max.max(p.y),
                r_min: x.r_min.min(r),
                r_max: x.r_max.max(r),
            };
        }
        if self.contains(Point2::origin()) {
            x.r_min = 0.0;
        }
        Some(x)
    }

    /// The clean reachable point nearest `p` and a clean pose (nearest `near`) that puts the
    /// tip there; `p` itself when a clean pose reaches it. None when there is no clean pose.
    ///
    /// Off the clean workspace the nearest point lies on its boundary: the nearest point of the
    /// traced boundary polygon (vertices on the exact curves, at most 0.25 mm apart), moved
    /// inward by at most 10⁻³ mm until a clean pose reaches it.
    pub fn nearest_point(&self, p: Point2<f64>, near: &JointAngles) -> Option<(Point2<f64>, JointAngles)> {
        if let Some(q) = self.nearest_pose(p, near) {
            return Some((self.chain.tip(&q), q));
        }
        // The nearest point of the boundary polygon: (distance, loop, segment, parameter).
        let mut best: Option<(f64, usize, usize, f64)> = None;
        for (li, lp) in self.region().loops.iter().enumerate() {
            let n = lp.points.len();
            for i in 0..n {
                let (a, b) = (lp.points[i], lp.points[(i + 1) % n]);
                let ab = b - a;
                let len2 = ab.norm_squared();
                let t = if len2 > 0.0 { ((p - a).dot(&ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
                let d = (a + ab * t - p).norm();
                if best.is_none_or(|(bd, ..)| d < bd) {
                    best = Some((d, li, i, t));
                }
            }
        }
        let (_, li, i, t) = best?;
        let lp = &self.region().loops[li];
        let n = lp.points.len();
        let (a, b) = (lp.points[i], lp.points[(i + 1) % n]);
        let foot = a + (b - a) * t;
        let up = Vector2::new(0.0, 1.0);
        // The boundary itself is exact only to rounding, so the foot is moved into the set:
        // inward (the set lies on the left of the boundary), inward and up (at a corner on the
        // wall line "inward" can run along it), and along the boundary towards its neighbours
        // (into a cusp, where two boundary curves meet tangentially and inward overshoots).
        let inward = {
            let ab = b - a;
            if ab.norm() > 0.0 { Vector2::new(-ab.y, ab.x) / ab.norm() } else { up }
        };
        let try_at = |at: Point2<f64>| {
            self.nearest_pose(at, near)
                .filter(|q| is_clean(&self.chain, q, self.wall_y))
                .map(|q| (self.chain.tip(&q), q))
        };
        for step in [0.0, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3] {
            for at in [foot + inward * step, foot + (inward + up) * step] {
                if let Some(found) = try_at(at) {
                    return Some(found);
                }
            }
        }
        for along in [1e-4, 1e-3, 3e-3, 6e-3] {
            for dir in [1usize, n - 1] {
                // Walk `along` mm from the foot around the loop, then a hair inward.
                let (mut at, mut j, mut left) = (foot, if dir == 1 { (i + 1) % n } else { i }, along);
                while left > 0.0 {
                    let next = lp.points[j];
                    let d = (next - at).norm();
                    if d >= left {
                        at += (next - at) * (left / d);
                        left = 0.0;
                    } else {
                        at = next;
                        left -= d;
                        j = (j + dir) % n;
                    }
                }
                for hair in [0.0, 1e-9, 1e-7] {
                    if let Some(found) = try_at(at + (inward + up) * hair) {
                        return Some(found);
                    }
                }
            }
        }
        None
    }

    /// The solid wall's verdict on `target`, with the clean pose nearest `near` that reaches it
    /// or, failing that, reaches the nearest clean point.
    pub fn solve(&self, target: Point2<f64>, near: &JointAngles) -> Result<SolidOutcome, InputError> {
        check_point(target).map_err(|_| crate::kinematics::TargetError::PointNotFinite {
            what: "target",
            x: target.x,
            y: target.y,
        })?;
        if target.y >= self.wall_y
            && let Some(q) = self.nearest_pose(target, near)
        {
            return Ok(SolidOutcome { verdict: WallVerdict::Clean, q, tip: self.chain.tip(&q), nearest: None });
        }
        let verdict = if target.y < self.wall_y {
            WallVerdict::TargetInsideWall
        } else if self.reachable(target) {
            self.least_penetration(target)
        } else {
            WallVerdict::OutOfReach
        };
        let (nearest, q) = match self.nearest_point(target, near) {
            Some((tip, q)) => (Some(tip), q),
            None => (None, *near),
        };
        Ok(SolidOutcome { verdict, q, tip: self.chain.tip(&q), nearest })
    }

    /// A reachable target with no clean pose: the joint that blocks it, from the pose that
    /// enters the wall least (free model: 256 distal angles across each reachable range).
    fn least_penetration(&self, target: Point2<f64>) -> WallVerdict {
        let poses = sampled_poses(&self.chain, target, 256).unwrap_or_default();
        let least = poses
            .iter()
            .filter_map(|q| deepest(&self.chain, q, self.wall_y))
            .min_by(|a, b| a.depth.total_cmp(&b.depth));
        match least {
            Some(p) => WallVerdict::BlockedByWall { joint: p.joint, depth: p.depth },
            // Every sampled pose was within rounding of clean: the tip touches the object there.
            None => WallVerdict::BlockedByWall { joint: "E", depth: 0.0 },
        }
    }
}

/// The robust solver with the wall solid: the damped least-squares run (its trace is what the
/// page animates), then, unless it ended on a clean pose within the tolerance, one more step to
/// the clean pose [`CleanWorkspace::solve`] chooses: the one nearest the solver's end when that
/// end is clean, else nearest the start (so a drag moves continuously). The solution's status is
/// [`Status::Converged`] exactly when the outcome is [`WallVerdict::Clean`].
pub fn solve_dls_solid(
    clean: &CleanWorkspace,
    start: &Variables,
    target: Point2<f64>,
    options: &DlsOptions,
) -> Result<(Solution, SolidOutcome), InputError> {
    let chain = &clean.chain;
    let h = clean.wall_y;
    let mut solution = chain.solve_dls(start, target, options)?;
    if solution.status == Status::Converged && is_clean(chain, &solution.q, h) && target.y >= h {
        let outcome = SolidOutcome { verdict: WallVerdict::Clean, q: solution.q, tip: solution.tip, nearest: None };
        return Ok((solution, outcome));
    }
    let near = if is_clean(chain, &solution.q, h) { solution.q } else { chain.joint_angles(start) };
    let outcome = clean.solve(target, &near)?;
    if outcome.q != solution.q {
        let variables = variables_of(chain, &outcome.q);
        solution.trace.push(Iterate { variables, q: outcome.q, tip: outcome.tip, error: target - outcome.tip });
        solution.iterations += 1;
        solution.variables = variables;
        solution.q = outcome.q;
        solution.tip = outcome.tip;
        solution.residual = (target - outcome.tip).norm();
    }
    if outcome.verdict == WallVerdict::Clean {
        solution.status = Status::Converged;
        solution.diagnosis = None;
    } else {
        solution.status = Status::OutOfReach;
        if outcome.verdict != WallVerdict::OutOfReach {
            solution.diagnosis = None;
        }
    }
    Ok((solution, outcome))
}

fn padded(chain: &Chain) -> [f64; 3] {
    let mut l = [0.0; 3];
    l[..chain.joint_count()].copy_from_slice(chain.lengths());
    l
}

/// The candidate curves of the clean workspace's boundary (see the module notes).
fn clean_candidates(chain: &Chain, h: f64) -> Vec<Candidate> {
    let l = padded(chain);
    let reach = chain.total_length() + 1.0;
    let mut out = vec![Candidate::Line { from: Point2::new(-reach, h), to: Point2::new(reach, h) }];
    let lim = chain.variable_limits();
    let mcp = one_turn(lim[0].min, lim[0].max);
    let pieces = sub_intervals(|t| l[0] * t.sin() - h, mcp.0, mcp.1, l[0]);
    if chain.model() == Model::Free && chain.joint_count() == 3 {
        out.push(Candidate::Line { from: Point2::new(-reach, h + l[2]), to: Point2::new(reach, h + l[2]) });
    }
    for piece in pieces {
        let mut limits: Vec<JointLimit> = chain.limits().to_vec();
        limits[0] = JointLimit { min: piece[0], max: piece[1] };
        let spec = ChainSpec { lengths: chain.lengths().to_vec(), limits, model: chain.model() };
        let Ok(narrowed) = spec.build() else { continue };
        out.extend(candidate_segments(&Oracle::new(&narrowed)).into_iter().map(Candidate::Joint));
        let nl = narrowed.variable_limits();
        let pip = (nl[1].min, nl[1].max);
        match (chain.model(), chain.joint_count()) {
            (Model::Free, 3) => {
                let pip = one_turn(pip.0, pip.1);
                let dip = one_turn(nl[2].min, nl[2].max);
                out.extend(distal_swings(&l, h, (piece[0], piece[1]), pip, dip));
                for (td, role) in [(dip.0, JointRole::AtMin), (dip.1, JointRole::AtMax)] {
                    let roles = [JointRole::Moving, JointRole::Moving, role];
                    out.extend(wall_curve(&l, h, (piece[0], piece[1]), pip, (td, 0.0), roles));
                }
            }
            (Model::Coupled { ratio }, 3) => {
                let roles = [JointRole::Moving, JointRole::Moving, JointRole::Coupled];
                out.extend(wall_curve(&l, h, (piece[0], piece[1]), pip, (0.0, ratio), roles));
            }
            _ => {}
        }
    }
    out
}

/// θM that puts D = R(θM)·(L1 + L2·e(θP)) on the wall line, on branch `b` (0 or 1), inside
/// the MCP piece `mcp`.
fn mcp_for_wall(l: &[f64; 3], h: f64, tp: f64, b: usize, mcp: (f64, f64)) -> Option<f64> {
    let d = Vector2::new(l[0], 0.0) + l[1] * e(tp);
    let rho = d.norm();
    if rho < 1e-12 || h.abs() > rho {
        return None;
    }
    let a = (h / rho).asin();
    let elevation = if b == 0 { a } else { PI - a };
    into_range(elevation - d.y.atan2(d.x), mcp.0, mcp.1, 1e-12)
}

/// Free model, D on the wall and θD turning through the DIP limit (the tip swings about D):
/// where θM sits at an end of its piece, θP at a limit, or the MCP–PIP pair is straight or folded.
fn distal_swings(l: &[f64; 3], h: f64, mcp: (f64, f64), pip: (f64, f64), dip: (f64, f64)) -> Vec<Candidate> {
    let mut out = Vec::new();
    let mut swing = |tm: f64, tp: f64, roles: [JointRole; 3]| {
        out.push(Candidate::Joint(JointSegment {
            start: JointAngles::new(tm, tp, dip.0),
            end: JointAngles::new(tm, tp, dip.1),
            roles,
        }));
    };
    for (tm, role) in [(mcp.0, JointRole::AtMin), (mcp.1, JointRole::AtMax)] {
        let p = l[0] * e(tm);
        let dy = h - p.y;
        if dy.abs() > l[1] {
            continue;
        }
        let dx = (l[1] * l[1] - dy * dy).sqrt();
        for sx in [dx, -dx] {
            if let Some(tp) = into_range(dy.atan2(sx) - tm, pip.0, pip.1, 1e-12) {
                swing(tm, tp, [role, JointRole::Held(tp), JointRole::Moving]);
            }
        }
    }
    let mut held = vec![(pip.0, JointRole::AtMin), (pip.1, JointRole::AtMax)];
    for k in -2..=2 {
        let t = k as f64 * PI;
        if t > pip.0 && t < pip.1 {
            held.push((t, if k % 2 == 0 { JointRole::Straight } else { JointRole::Folded }));
        }
    }
    for (tp, role) in held {
        for b in 0..2 {
            if let Some(tm) = mcp_for_wall(l, h, tp, b, mcp) {
                swing(tm, tp, [JointRole::Moving, role, JointRole::Moving]);
            }
        }
    }
    out
}

/// The curve where D slides along the wall while θP runs through `pip` and θD = `dip.0 +
/// dip.1·θP` (free model: θD held, (td, 0); coupled: (0, k)), on both branches of θM: one exact
/// candidate per run of θP for which θM stays inside its piece, the run's ends found by
/// bisection. Along it dθM/dθP = −L2·cos(θM + θP) / x_D (from y_D = L1·sin θM + L2·sin(θM + θP) = h).
fn wall_curve(
    l: &[f64; 3],
    h: f64,
    mcp: (f64, f64),
    pip: (f64, f64),
    dip: (f64, f64),
    roles: [JointRole; 3],
) -> Vec<Candidate> {
    let mut out = Vec::new();
    let span = pip.1 - pip.0;
    // Also refuses a NaN span.
    if span.is_nan() || span <= 0.0 {
        return out;
    }
    let n = ((span / WALL_CURVE_STEP).ceil() as usize).clamp(1, 4000);
    let at = |i: usize| if i == n { pip.1 } else { pip.0 + span * i as f64 / n as f64 };
    let l = *l;
    for b in 0..2 {
        let valid = |tp: f64| mcp_for_wall(&l, h, tp, b, mcp).is_some();
        // The end of validity between a valid `good` and an invalid `bad` θP.
        let edge = |mut good: f64, mut bad: f64| {
            for _ in 0..60 {
                let mid = 0.5 * (good + bad);
                if valid(mid) { good = mid } else { bad = mid }
            }
            good
        };
        let mut runs: Vec<(f64, f64)> = Vec::new();
        let mut open: Option<f64> = None;
        for i in 0..=n {
            let tp = at(i);
            match (valid(tp), open) {
                (true, None) => open = Some(if i == 0 { tp } else { edge(tp, at(i - 1)) }),
                (false, Some(a)) => {
                    runs.push((a, edge(at(i - 1), tp)));
                    open = None;
                }
                _ => {}
            }
        }
        if let Some(a) = open {
            runs.push((a, pip.1));
        }
        for (a, z) in runs {
            if z - a < 1e-12 {
                continue;
            }
            // θM is continuous along a run, but `into_range` may wrap it by a turn: follow it.
            let first = mcp_for_wall(&l, h, a, b, mcp).unwrap_or(mcp.0);
            let pose = move |t: f64| {
                let tp = a + (z - a) * t;
                let tm0 = mcp_for_wall(&l, h, tp, b, (first - PI, first + PI)).unwrap_or(first);
                let td = dip.0 + dip.1 * tp;
                let xd = l[0] * tm0.cos() + l[1] * (tm0 + tp).cos();
                let slope = if xd.abs() > 1e-12 { -l[1] * (tm0 + tp).cos() / xd } else { 0.0 };
                let dz = z - a;
                (JointAngles::new(tm0, tp, td), JointAngles::new(slope * dz, dz, dip.1 * dz))
            };
            out.push(Candidate::Path { at: std::rc::Rc::new(pose), roles });
        }
    }
    out
}
