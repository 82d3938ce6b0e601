//! Reachable orientations of the distal phalanx, φ = θM + θP + θD, at a point of the workspace,
//! and the sub-region of the workspace reachable with a given φ.
//!
//! Free three-joint finger: with the tip at p and the distal phalanx at angle φ, the DIP joint
//! sits at D = p − L3·e(φ). D must be reached by the two-link MCP–PIP chain (two elbow branches,
//! closed form), with θM and θP inside their limits and θD = φ − θM − θP inside the DIP limit.
//! The feasible φ form intervals; their endpoints are where one of those conditions becomes
//! active (D at the reach of the two-link chain, or a joint at a limit). Each condition is a
//! smooth function of φ whose roots are bracketed on a fine grid and refined by bisection; the
//! pieces between roots are then tested exactly.
//!
//! A condition with two roots closer than one grid step (0.18°) — a point within a few µm of
//! the workspace boundary, where the range itself is that narrow — can be missed.
//!
//! Coupled model (θD = k·θP) and the thumb: a point is reached by finitely many poses (|w(θP)|
//! must equal |p|), so φ takes finitely many values, returned as degenerate intervals [φ, φ].
//!
//! Angles φ are reported modulo a full turn in the window [φ₀, φ₀ + 2π) that starts at the
//! smallest joint-angle sum the limits allow (a range crossing the window's end continues past it).

use std::f64::consts::{PI, TAU};

use nalgebra::Point2;

use super::workspace::{JointRole, JointSegment, Oracle, Region, check_point, e, trace};
use crate::kinematics::angle::{into_range, one_turn, wrap};
use crate::kinematics::{Chain, InputError, JointAngles, Model};

/// Grid on which the conditions' roots are bracketed (per elbow branch, over one turn of φ).
const PHI_GRID: usize = 2048;

/// The distal-phalanx angles with which the tip reaches one point.
#[derive(Debug, Clone, PartialEq)]
pub struct Orientations {
    /// Closed intervals [φa, φb] (rad), sorted; degenerate [φ, φ] for isolated poses; empty when
    /// the point is unreachable.
    pub ranges: Vec<[f64; 2]>,
    /// One pose inside the limits per range (at its middle) whose tip is at the point.
    pub poses: Vec<JointAngles>,
}

/// The free three-joint finger, limits cut to one turn.
struct Free {
    l: [f64; 3],
    m: (f64, f64),
    p: (f64, f64),
    d: (f64, f64),
}

impl Free {
    fn of(chain: &Chain) -> Option<Free> {
        if chain.model() != Model::Free || chain.joint_count() != 3 {
            return None;
        }
        let lim = chain.limits();
        let mut l = [0.0; 3];
        l.copy_from_slice(chain.lengths());
        Some(Free {
            l,
            m: one_turn(lim[0].min, lim[0].max),
            p: one_turn(lim[1].min, lim[1].max),
            d: one_turn(lim[2].min, lim[2].max),
        })
    }

    /// The two-link solution for elbow branch `s` (±1): (cos θP, θM, θP, θD), cos θP unclamped.
    fn branch(&self, tip: Point2<f64>, phi: f64, s: f64) -> (f64, f64, f64, f64) {
        let [l1, l2, l3] = self.l;
        let dv = tip.coords - l3 * e(phi);
        let c = (dv.norm_squared() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        let tp = s * c.clamp(-1.0, 1.0).acos();
        let tm = dv.y.atan2(dv.x) - (l2 * tp.sin()).atan2(l1 + l2 * tp.cos());
        (c, tm, tp, phi - tm - tp)
    }

    /// The eight conditions of branch `s`, each ≥ 0 when satisfied (near its roots).
    fn conditions(&self, tip: Point2<f64>, phi: f64, s: f64) -> [f64; 8] {
        let (c, tm, tp, td) = self.branch(tip, phi, s);
        let side = |x: f64, lo: f64, hi: f64, upper: bool| {
            if hi - lo >= TAU {
                1.0
            } else if upper {
                wrap(hi - x)
            } else {
                wrap(x - lo)
            }
        };
        [
            1.0 - c,
            1.0 + c,
            side(tm, self.m.0, self.m.1, false),
            side(tm, self.m.0, self.m.1, true),
            side(tp, self.p.0, self.p.1, false),
            side(tp, self.p.0, self.p.1, true),
            side(td, self.d.0, self.d.1, false),
            side(td, self.d.0, self.d.1, true),
        ]
    }

    /// A pose inside the limits (allowing `slack`) with tip at `tip` and distal angle `phi`.
    fn pose(&self, tip: Point2<f64>, phi: f64, slack: f64) -> Option<JointAngles> {
        for s in [1.0, -1.0] {
            let (c, tm, tp, td) = self.branch(tip, phi, s);
            if c.abs() > 1.0 + slack {
                continue;
            }
            if let (Some(m), Some(p), Some(d)) = (
                into_range(tm, self.m.0, self.m.1, slack),
                into_range(tp, self.p.0, self.p.1, slack),
                into_range(td, self.d.0, self.d.1, slack),
            ) {
                return Some(JointAngles::new(m, p, d));
            }
        }
        None
    }

    fn window(&self) -> f64 {
        self.m.0 + self.p.0 + self.d.0
    }

    fn orientations(&self, tip: Point2<f64>) -> Orientations {
        let start = self.window();
        let mut roots = vec![start, start + TAU];
        for s in [1.0, -1.0] {
            let at = |i: usize| start + TAU * i as f64 / PHI_GRID as f64;
            let mut prev = self.conditions(tip, at(0), s);
            for i in 1..=PHI_GRID {
                let cur = self.conditions(tip, at(i), s);
                for j in 0..8 {
                    if (prev[j] >= 0.0) != (cur[j] >= 0.0) {
                        let (mut a, mut b) = (at(i - 1), at(i));
                        let a_sign = prev[j] >= 0.0;
                        for _ in 0..60 {
                            let mid = 0.5 * (a + b);
                            if (self.conditions(tip, mid, s)[j] >= 0.0) == a_sign { a = mid } else { b = mid }
                        }
                        let root = 0.5 * (a + b);
                        // A jump of the wrapped angle by a full turn is not a root.
                        if self.conditions(tip, root, s)[j].abs() < 1e-6 {
                            roots.push(root);
                        }
                    }
                }
                prev = cur;
            }
        }
        self.assemble(start, roots, |phi, slack| self.pose(tip, phi, slack))
    }

    /// The feasible φ-ranges from the sorted candidate ends `roots` (which include the window's
    /// ends): each root and each gap between two roots is an atom, tested by `pose_at(φ, slack)`
    /// (a root with slack, a gap at its middle without); feasible atoms merge into ranges, and
    /// each range gets a witness pose at its middle.
    fn assemble(
        &self,
        start: f64,
        mut roots: Vec<f64>,
        pose_at: impl Fn(f64, f64) -> Option<JointAngles>,
    ) -> Orientations {
        roots.sort_by(f64::total_cmp);
        roots.dedup_by(|a, b| (*a - *b).abs() < 1e-13);
        // Atoms in order: root 0, gap (0,1), root 1, …; feasible atoms merge into ranges.
        let mut ranges: Vec<[f64; 2]> = Vec::new();
        let mut open: Option<f64> = None;
        let mut last_end = start;
        let close = |open: &mut Option<f64>, end: f64, ranges: &mut Vec<[f64; 2]>| {
            if let Some(a) = open.take() {
                ranges.push([a, end]);
            }
        };
        for (i, &r) in roots.iter().enumerate() {
            if pose_at(r, 1e-9).is_some() {
                open.get_or_insert(r);
                last_end = r;
            } else {
                close(&mut open, last_end, &mut ranges);
            }
            if let Some(&next) = roots.get(i + 1) {
                let mid = 0.5 * (r + next);
                if pose_at(mid, 0.0).is_some() {
                    open.get_or_insert(r);
                    last_end = next;
                } else {
                    close(&mut open, last_end, &mut ranges);
                }
            }
        }
        close(&mut open, last_end, &mut ranges);
        // The window's ends are the same direction: join a range ending there to one starting there.
        if ranges.len() >= 2 {
            let (first, last) = (ranges[0], ranges[ranges.len() - 1]);
            if first[0] <= start + 1e-12 && last[1] >= start + TAU - 1e-12 {
                ranges.remove(0);
                if let Some(l) = ranges.last_mut() {
                    l[1] = first[1] + TAU;
                }
            }
        }
        // Every range has a witness pose by construction; keep the answer consistent if not.
        let witness = |r: &[f64; 2]| {
            let mid = 0.5 * (r[0] + r[1]);
            pose_at(mid, 0.0).or_else(|| pose_at(mid, 1e-9))
        };
        ranges.retain(|r| witness(r).is_some());
        let poses = ranges.iter().filter_map(witness).collect();
        Orientations { ranges, poses }
    }

    /// The pose with tip at `tip`, distal angle `phi`, every joint inside its limit (allowing
    /// `slack` rad) and no joint inside the wall y < h (allowing `slack` mm): P = L1·e(θM) and
    /// D = tip − L3·e(φ) on or above the wall line. The elbow branch with P higher comes first.
    fn clean_pose(&self, tip: Point2<f64>, phi: f64, slack: f64, h: f64) -> Option<JointAngles> {
        [1.0, -1.0]
            .into_iter()
            .filter_map(|s| self.clean_branch(tip, phi, slack, h, s))
            .max_by(|a, b| a.x.sin().total_cmp(&b.x.sin()))
    }

    /// [`clean_pose`](Self::clean_pose) on elbow branch `s` (±1) only.
    fn clean_branch(&self, tip: Point2<f64>, phi: f64, slack: f64, h: f64, s: f64) -> Option<JointAngles> {
        let [l1, _, l3] = self.l;
        if tip.y < h - slack || tip.y - l3 * phi.sin() < h - slack {
            return None;
        }
        let q = self.branch_pose(tip, phi, slack, s)?;
        (l1 * q.x.sin() >= h - slack).then_some(q)
    }

    /// The pose on elbow branch `s` with tip at `tip` and distal angle `phi`, inside the limits
    /// (allowing `slack` rad), wall or not.
    fn branch_pose(&self, tip: Point2<f64>, phi: f64, slack: f64, s: f64) -> Option<JointAngles> {
        let (c, tm, tp, td) = self.branch(tip, phi, s);
        if c.abs() > 1.0 + slack {
            return None;
        }
        Some(JointAngles::new(
            into_range(tm, self.m.0, self.m.1, slack)?,
            into_range(tp, self.p.0, self.p.1, slack)?,
            into_range(td, self.d.0, self.d.1, slack)?,
        ))
    }

    /// Whether some clean pose reaches `tip`: the first feasible atom of the clean φ-ranges.
    fn clean_reachable(&self, tip: Point2<f64>, h: f64) -> bool {
        if tip.y < h {
            return false;
        }
        let mut roots = self.clean_roots(tip, h);
        roots.sort_by(f64::total_cmp);
        // The open gaps first: a clean tip usually has a whole range of φ.
        roots.windows(2).any(|w| self.clean_pose(tip, 0.5 * (w[0] + w[1]), 0.0, h).is_some())
            || roots.iter().any(|&r| self.clean_pose(tip, r, 1e-9, h).is_some())
    }

    /// Among the clean poses reaching `tip`, the one nearest `near` (largest joint difference):
    /// each clean φ-range on each elbow branch sampled, the best sample refined by
    /// golden-section search between its neighbours.
    fn nearest_clean(&self, tip: Point2<f64>, h: f64, near: &JointAngles) -> Option<JointAngles> {
        const SAMPLES: usize = 24;
        let ranges = self.clean_orientations(tip, h).ranges;
        let mut best: Option<(f64, JointAngles)> = None;
        let [l1, l2, l3] = self.l;
        // The pose itself, not only its construction, keeps every joint out of the wall (a
        // range end solved with slack can land a few 1e-8 mm inside it).
        let clean = |q: &JointAngles| {
            let yp = l1 * q.x.sin();
            let yd = yp + l2 * (q.x + q.y).sin();
            let ye = yd + l3 * (q.x + q.y + q.z).sin();
            [yp, yd, ye].iter().all(|&y| y >= h - 1e-9)
        };
        let mut consider = |q: JointAngles| {
            if !clean(&q) {
                return;
            }
            let d = (q - near).amax();
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, q));
            }
        };
        for r in &ranges {
            for s in [1.0, -1.0] {
                let at = |phi: f64| {
                    let slack = if phi == r[0] || phi == r[1] || r[1] - r[0] < 1e-9 { 1e-9 } else { 0.0 };
                    self.clean_branch(tip, phi, slack, h, s)
                };
                let span = r[1] - r[0];
                let n = if span < 1e-9 { 0 } else { SAMPLES };
                let phis: Vec<f64> =
                    (0..=n).map(|i| if i == n { r[1] } else { r[0] + span * i as f64 / n.max(1) as f64 }).collect();
                let cost = |phi: f64| at(phi).map_or(f64::INFINITY, |q| (q - near).amax());
                let Some((i, _)) = phis
                    .iter()
                    .map(|&p| cost(p))
                    .enumerate()
                    .filter(|(_, c)| c.is_finite())
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                else {
                    continue;
                };
                let (lo, hi) = (phis[i.saturating_sub(1)], phis[(i + 1).min(n)]);
                let (phi, _) = crate::kinematics::roots::golden_section_min(&cost, lo, hi, 1e-12);
                for candidate in [phi, phis[i]] {
                    if let Some(q) = at(candidate) {
                        consider(q);
                    }
                }
            }
        }
        best.map(|(_, q)| q)
    }

    /// Every pose inside the limits (either branch) with tip at `tip` and distal angle `phi`.
    fn poses(&self, tip: Point2<f64>, phi: f64) -> Vec<JointAngles> {
        [1.0, -1.0].into_iter().filter_map(|s| self.branch_pose(tip, phi, 1e-9, s)).collect()
    }

    /// Every φ at which one condition of [`clean_pose`](Self::clean_pose) changes, in closed
    /// form. Each condition is a circle constraint a·cos ψ + b·sin ψ = c with ψ = φ + β:
    /// - |D| = r, D = p − L3·e(φ): the two-link reach (r = L1 ± L2) and θP at a limit
    ///   (r² = L1² + L2² + 2L1L2·cos θP);
    /// - θM at m: P = L1·e(m) fixed, |p − P − L3·e(φ)| = L2 (m a limit, or where y_P = h);
    /// - θD at d: θM + θP = φ − d, so P = p − L3·e(φ) − L2·e(φ − d) and |P| = L1;
    /// - y_D = h: p.y − L3·sin φ = h.
    fn clean_roots(&self, tip: Point2<f64>, h: f64) -> Vec<f64> {
        let [l1, l2, l3] = self.l;
        let start = self.window();
        let mut roots = vec![start, start + TAU];
        // a·cos ψ + b·sin ψ = c, ψ = φ + β: pushes the φ solutions into the window.
        let mut circle = |a: f64, b: f64, c: f64, beta: f64| {
            let r = a.hypot(b);
            if r < 1e-300 || c.abs() > r * (1.0 + 1e-12) {
                return;
            }
            let base = b.atan2(a);
            let delta = (c / r).clamp(-1.0, 1.0).acos();
            for psi in [base + delta, base - delta] {
                roots.push(start + (psi - beta - start).rem_euclid(TAU));
            }
        };
        // |q − ρ·e(φ + β)|² = K  ⇔  q·e(φ + β) = (|q|² + ρ² − K) / 2ρ.
        let mut distance = |q: nalgebra::Vector2<f64>, rho: f64, beta: f64, k2: f64| {
            if rho > 0.0 {
                circle(q.x, q.y, (q.norm_squared() + rho * rho - k2) / (2.0 * rho), beta);
            }
        };
        let p = tip.coords;
        let mut reach = vec![(l1 + l2).powi(2), (l1 - l2).powi(2)];
        for t in [self.p.0, self.p.1] {
            reach.push(l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * t.cos());
        }
        for r2 in reach {
            distance(p, l3, 0.0, r2);
        }
        let mut mcp = vec![self.m.0, self.m.1];
        if (h / l1).abs() <= 1.0 {
            let a = (h / l1).asin();
            mcp.extend([a, PI - a]);
        }
        for m in mcp {
            distance(p - l1 * e(m), l3, 0.0, l2 * l2);
        }
        for d in [self.d.0, self.d.1] {
            // L3·e(φ) + L2·e(φ − d) = ρ·e(φ + β).
            let v = nalgebra::Vector2::new(l3, 0.0) + l2 * e(-d);
            distance(p, v.norm(), v.y.atan2(v.x), l1 * l1);
        }
        circle(0.0, l3, p.y - h, 0.0);
        roots
    }

    fn clean_orientations(&self, tip: Point2<f64>, h: f64) -> Orientations {
        let roots = self.clean_roots(tip, h);
        self.assemble(self.window(), roots, |phi, slack| self.clean_pose(tip, phi, slack, h))
    }
}

/// The distal-phalanx angles with which the tip reaches `p` by a *clean* pose: every joint
/// inside its limit and none inside the wall y < `h` (P, D and the tip E on or above the wall
/// line). Free model: exact, the ends of the ranges in closed form (see `Free::clean_roots`);
/// coupled model and thumb: the finitely many poses of [`reachable_orientations`] that are clean.
/// `h` is not checked here (see [`super::penetration::check_wall_line`]).
pub(crate) fn clean_orientations(chain: &Chain, p: Point2<f64>, h: f64) -> Result<Orientations, InputError> {
    check_point(p)?;
    if let Some(free) = Free::of(chain) {
        return Ok(free.clean_orientations(p, h));
    }
    let all = reachable_orientations(chain, p)?;
    let (ranges, poses) =
        all.ranges.into_iter().zip(all.poses).filter(|(_, q)| super::penetration::is_clean(chain, q, h)).unzip();
    Ok(Orientations { ranges, poses })
}

/// Free model only: whether some clean pose reaches `p` (None for other models).
pub(crate) fn free_clean_reachable(chain: &Chain, p: Point2<f64>, h: f64) -> Option<bool> {
    Free::of(chain).map(|free| free.clean_reachable(p, h))
}

/// Free model only: the clean pose reaching `p` nearest `near` (outer None for other models).
pub(crate) fn free_nearest_clean(
    chain: &Chain,
    p: Point2<f64>,
    h: f64,
    near: &JointAngles,
) -> Option<Option<JointAngles>> {
    Free::of(chain).map(|free| free.nearest_clean(p, h, near))
}

/// Every pose inside the limits whose tip is at `p`, sampled: free model, `per_range` distal
/// angles across each reachable φ-range, both elbow branches; otherwise the finitely many.
pub(crate) fn sampled_poses(chain: &Chain, p: Point2<f64>, per_range: usize) -> Result<Vec<JointAngles>, InputError> {
    check_point(p)?;
    let Some(free) = Free::of(chain) else { return Ok(reachable_orientations(chain, p)?.poses) };
    // With the wall at −∞ every pose is clean: the closed-form ranges of all reaching poses.
    let all = free.clean_orientations(p, f64::NEG_INFINITY);
    let n = per_range.max(1);
    Ok(all
        .ranges
        .iter()
        .flat_map(|r| (0..=n).map(move |i| r[0] + (r[1] - r[0]) * i as f64 / n as f64))
        .flat_map(|phi| free.poses(p, phi))
        .collect())
}

/// The start of the φ window: the smallest joint-angle sum the limits allow.
fn window_start(chain: &Chain) -> f64 {
    let lim = chain.variable_limits();
    match chain.model() {
        Model::Coupled { ratio } => {
            let m = 1.0 + ratio;
            lim[0].min + (m * lim[1].min).min(m * lim[1].max)
        }
        Model::Free => lim.iter().map(|l| l.min).sum(),
    }
}

/// The distal-phalanx angles φ = θM + θP + θD (θM + θI for the thumb) with which the tip reaches
/// `p`, exact; empty when `p` is unreachable.
///
/// ```
/// use finger_ik::analysis::orientation::reachable_orientations;
/// use finger_ik::kinematics::{Chain, Finger, Model};
/// use nalgebra::Point2;
/// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
/// // The straight finger is the only pose reaching (78, 0): φ = 0.
/// let o = reachable_orientations(&index, Point2::new(78.0, 0.0)).unwrap();
/// assert_eq!(o.ranges.len(), 1);
/// assert!(o.ranges[0][0].abs() < 1e-6 && o.ranges[0][1].abs() < 1e-6);
/// ```
pub fn reachable_orientations(chain: &Chain, p: Point2<f64>) -> Result<Orientations, InputError> {
    check_point(p)?;
    if let Some(free) = Free::of(chain) {
        return Ok(free.orientations(p));
    }
    let oracle = Oracle::new(chain);
    let start = window_start(chain);
    let (a, b) = oracle.mcp;
    let mut found: Vec<(f64, JointAngles)> = Vec::new();
    let r = p.coords.norm();
    let theta = p.y.atan2(p.x);
    let normal = |phi: f64| start + (phi - start).rem_euclid(TAU);
    if r < 1e-12 {
        // At M itself every MCP angle works: φ sweeps the whole MCP range.
        if let Some(q) = oracle.pose_at(p) {
            let rest = q.y + q.z;
            let (lo, hi) = (normal(a + rest), normal(a + rest) + (b - a).min(TAU));
            return Ok(Orientations { ranges: vec![[lo, hi]], poses: vec![JointAngles::new(0.5 * (a + b), q.y, q.z)] });
        }
        return Ok(Orientations { ranges: vec![], poses: vec![] });
    }
    oracle.points_at_radius(r, |psi, tp, td| {
        if let Some(m) = into_range(theta - psi, a, b, 1e-12) {
            let q = JointAngles::new(m, tp, td);
            let phi = normal(m + tp + td);
            if !found.iter().any(|(f, _)| (f - phi).abs() < 1e-9) {
                found.push((phi, q));
            }
        }
        false
    });
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    Ok(Orientations {
        ranges: found.iter().map(|(f, _)| [*f, *f]).collect(),
        poses: found.into_iter().map(|(_, q)| q).collect(),
    })
}

/// A pose inside the limits whose tip is at `p` with distal-phalanx angle `phi` (mod 2π), if any.
/// Free model: closed form (two elbow branches). Coupled model and thumb: among the finitely
/// many poses reaching `p`, one whose φ matches within 1e-9 rad.
pub fn pose_with_tip_angle(chain: &Chain, p: Point2<f64>, phi: f64) -> Result<Option<JointAngles>, InputError> {
    check_point(p)?;
    if !phi.is_finite() {
        return Err(crate::kinematics::TargetError::TipAngleNotFinite { value: phi }.into());
    }
    if let Some(free) = Free::of(chain) {
        return Ok(free.pose(p, phi, 0.0).or_else(|| free.pose(p, phi, 1e-9)));
    }
    let o = reachable_orientations(chain, p)?;
    Ok(o.ranges.iter().zip(o.poses).find(|(r, _)| wrap(r[0] - phi).abs() < 1e-9).map(|(_, q)| q))
}

/// The part of the workspace reachable with the distal phalanx at angle φ.
#[derive(Debug, Clone, PartialEq)]
pub struct TipAngleRegion {
    /// The angle φ asked for (rad).
    pub tip_angle: f64,
    /// Free model: a 2-D region with its boundary loops and area.
    pub region: Region,
    /// Coupled model and thumb: fixing φ leaves one degree of freedom, so the set is a curve;
    /// its polylines (empty in the free model).
    pub curves: Vec<Vec<Point2<f64>>>,
}

/// The sub-region of the workspace that the tip reaches with the distal phalanx at angle `phi`
/// (e.g. −π/2: the distal phalanx pointing straight down).
///
/// ```
/// use finger_ik::analysis::orientation::region_with_tip_angle;
/// use finger_ik::kinematics::{Chain, Finger, Model};
/// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
/// let down = region_with_tip_angle(&index, -std::f64::consts::FRAC_PI_2).unwrap();
/// assert!(down.region.area > 100.0 && down.curves.is_empty());
/// ```
pub fn region_with_tip_angle(chain: &Chain, phi: f64) -> Result<TipAngleRegion, InputError> {
    if !phi.is_finite() {
        return Err(crate::kinematics::TargetError::TipAngleNotFinite { value: phi }.into());
    }
    let given = phi;
    // Millions of turns are the same direction: reduce such an angle to one turn, so that the
    // count of turns below stays a small integer (an angle like 1e300 overflowed it).
    let phi = if phi.abs() > 1e6 { phi.rem_euclid(TAU) } else { phi };
    let empty = Region { loops: vec![], area: 0.0, closure_gap: 0.0 };
    let Some(free) = Free::of(chain) else {
        return Ok(TipAngleRegion { tip_angle: given, region: empty, curves: tip_angle_curves(chain, phi) });
    };
    let (m, p, d) = (free.m, free.p, free.d);
    let mut segments = Vec::new();
    let n0 = ((m.0 + p.0 + d.0 - phi) / TAU).floor() as i64;
    for n in n0..=n0 + 4 {
        let phin = phi + TAU * n as f64;
        // Joint-space polygon: the (θM, θP) box cut by the strip θD = φn − θM − θP ∈ [d0, d1].
        let mut poly = vec![(m.0, p.0), (m.1, p.0), (m.1, p.1), (m.0, p.1)];
        poly = clip(&poly, |(x, y)| x + y - (phin - d.1));
        poly = clip(&poly, |(x, y)| (phin - d.0) - (x + y));
        let role_of = |a: (f64, f64), b: (f64, f64)| -> [JointRole; 3] {
            let eq = |u: f64, v: f64| (u - v).abs() < 1e-12;
            if eq(a.0, m.0) && eq(b.0, m.0) {
                [JointRole::AtMin, JointRole::Moving, JointRole::Moving]
            } else if eq(a.0, m.1) && eq(b.0, m.1) {
                [JointRole::AtMax, JointRole::Moving, JointRole::Moving]
            } else if eq(a.1, p.0) && eq(b.1, p.0) {
                [JointRole::Moving, JointRole::AtMin, JointRole::Moving]
            } else if eq(a.1, p.1) && eq(b.1, p.1) {
                [JointRole::Moving, JointRole::AtMax, JointRole::Moving]
            } else if eq(a.0 + a.1, phin - d.1) {
                [JointRole::Moving, JointRole::Moving, JointRole::AtMax]
            } else {
                [JointRole::Moving, JointRole::Moving, JointRole::AtMin]
            }
        };
        let q = |v: (f64, f64)| JointAngles::new(v.0, v.1, phin - v.0 - v.1);
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            if (a.0 - b.0).abs() + (a.1 - b.1).abs() > 1e-12 {
                segments.push(JointSegment { start: q(a), end: q(b), roles: role_of(a, b) });
            }
        }
        // Singular lines of the MCP–PIP chain (θP = 0 or π) inside the polygon.
        let k0 = (p.0 / PI).floor() as i64;
        for k in k0..=k0 + 3 {
            let c = k as f64 * PI;
            if c > p.0 && c < p.1 {
                let lo = m.0.max(phin - d.1 - c);
                let hi = m.1.min(phin - d.0 - c);
                if hi > lo {
                    let role = if k % 2 == 0 { JointRole::Straight } else { JointRole::Folded };
                    segments.push(JointSegment {
                        start: q((lo, c)),
                        end: q((hi, c)),
                        roles: [JointRole::Moving, role, JointRole::Moving],
                    });
                }
            }
        }
    }
    let region = trace(chain, &segments, &|pt| free.pose(pt, phi, 0.0).is_some());
    Ok(TipAngleRegion { tip_angle: given, region, curves: vec![] })
}

/// One step of Sutherland–Hodgman: keeps the part of a convex polygon where `side` ≥ 0.
fn clip(poly: &[(f64, f64)], side: impl Fn((f64, f64)) -> f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sa, sb) = (side(a), side(b));
        if sa >= 0.0 {
            out.push(a);
        }
        if (sa >= 0.0) != (sb >= 0.0) {
            let t = sa / (sa - sb);
            out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    out
}

/// Coupled model or thumb: the curves of tips with distal angle φ (one degree of freedom left).
fn tip_angle_curves(chain: &Chain, phi: f64) -> Vec<Vec<Point2<f64>>> {
    let oracle = Oracle::new(chain);
    let Some((k, lo, hi)) = oracle.curve_params() else { return vec![] };
    let (a, b) = oracle.mcp;
    let slope = 1.0 + k;
    let mut curves = Vec::new();
    let start = window_start(chain);
    let n0 = ((start - phi) / TAU).floor() as i64;
    let tips = |f: &dyn Fn(f64) -> JointAngles, t0: f64, t1: f64| -> Vec<Point2<f64>> {
        let n = 400;
        (0..=n).map(|i| chain.tip(&f(t0 + (t1 - t0) * i as f64 / n as f64))).collect()
    };
    if slope.abs() < 1e-12 {
        // φ = θM: the whole sub-chain curve turned by θM = φ, if φ is inside the MCP limit.
        if let Some(m) = into_range(phi, a, b, 0.0) {
            curves.push(tips(&|t| JointAngles::new(m, t, k * t), lo, hi));
        }
        return curves;
    }
    for n in n0..=n0 + 8 {
        let phin = phi + TAU * n as f64;
        // θM = φn − (1 + k)·θP must stay inside [a, b].
        let (u0, u1) = ((phin - b) / slope, (phin - a) / slope);
        let (t0, t1) = (u0.min(u1).max(lo), u0.max(u1).min(hi));
        if t1 >= t0 {
            curves.push(tips(&|t| JointAngles::new(phin - slope * t, t, k * t), t0, t1));
        }
    }
    curves
}
