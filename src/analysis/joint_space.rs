//! The joint-space picture: a plane of two joint variables (the coupled model's (θM, θP), or a
//! 2-D slice of the free model's with the third joint held), and the sets drawn in it: the
//! singular set, the curve of poses whose tip is on the wall, the poses with a joint inside the
//! wall, and the poses whose tip is within the tolerance of the target.
//!
//! Everything is in radians and millimetres. The singular set is found analytically:
//! - coupled (θD = k·θP): the tip is R(θM)·w(θP) (see [`SubChain`]), and det J = −g′(θP)/2 with
//!   g = |w|², so det J = 0 exactly on the horizontal lines θP = θP* where g turns (the circles
//!   of the workspace's singular boundary), found by the analysis's rigorous monotone split;
//! - free: the manipulability √det(J Jᵀ) is 0 exactly when all phalanges are collinear (every
//!   bending joint at 0 or ±180°); in a slice that is a line, points, or nothing, depending on
//!   the held joint.
//!
//! The other sets are sampled on a grid over the limit box ([`GRID`] cells a side): the wall
//! curve by marching squares on tip y − wall y, the inside-wall poses as column runs of cells,
//! and the tolerance set by Newton's method from the grid's local minima of |tip − target|,
//! then outlined exactly to first order (the image of the tolerance circle under J⁻¹).

use std::f64::consts::PI;

use crate::kinematics::sub_chain::SubChain;
use crate::kinematics::{Chain, JointLimit, Model, Variables};

/// Cells per side of the sampling grid over the limit box.
pub const GRID: usize = 120;
/// Cells per side of the coarser grid the tolerance set's search starts from (it follows the
/// target, so it is recomputed while the target is dragged; Newton's method does the rest).
pub const TOLERANCE_GRID: usize = 48;
/// Points on the outline of each tolerance spot.
const OUTLINE_POINTS: usize = 48;
/// A held bending joint counts as straight (0 or ±180°) within this (rad).
pub const STRAIGHT_SLACK: f64 = 1e-9;

/// Which two variables span the plane, and the values of the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointPlane {
    /// The variable indices on the horizontal and the vertical axis (palm first).
    pub axes: [usize; 2],
    /// The variables the plane's points start from (the held one keeps its value).
    pub held: Variables,
    /// The limits of the two axes' variables (rad).
    pub limits: [JointLimit; 2],
}

impl JointPlane {
    /// The plane of variables `axes` through `pose`; `None` if an axis is not a variable of the
    /// chain or both are the same.
    pub fn of(chain: &Chain, axes: [usize; 2], pose: &Variables) -> Option<JointPlane> {
        let limits = chain.variable_limits();
        let (a, b) = (limits.get(axes[0])?, limits.get(axes[1])?);
        (axes[0] != axes[1]).then_some(JointPlane { axes, held: *pose, limits: [*a, *b] })
    }

    /// The variables at the plane's point (a, b) (rad).
    pub fn variables(&self, a: f64, b: f64) -> Variables {
        let mut u = self.held;
        u[self.axes[0]] = a;
        u[self.axes[1]] = b;
        u
    }

    /// The plane's point of variables `u` (rad).
    pub fn point(&self, u: &Variables) -> [f64; 2] {
        [u[self.axes[0]], u[self.axes[1]]]
    }

    /// The variable held fixed, if the chain has one outside the plane: its index.
    pub fn held_axis(&self, chain: &Chain) -> Option<usize> {
        (0..chain.dof()).find(|i| !self.axes.contains(i))
    }

    /// The tip's Jacobian restricted to the plane's two variables (mm/rad): columns a, b.
    fn jacobian(&self, chain: &Chain, a: f64, b: f64) -> [[f64; 2]; 2] {
        let j = chain.jacobian(&self.variables(a, b));
        let col = |i: usize| [j[(0, i)], j[(1, i)]];
        [col(self.axes[0]), col(self.axes[1])]
    }
}

/// The singular set in a plane: lines a = c, lines b = c and single points (rad).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SingularSet {
    /// Vertical lines: the horizontal axis's variable at these values.
    pub a_lines: Vec<f64>,
    /// Horizontal lines: the vertical axis's variable at these values.
    pub b_lines: Vec<f64>,
    /// Isolated singular points (a, b).
    pub points: Vec<[f64; 2]>,
}

impl SingularSet {
    /// Whether the set is empty in the plane's limit box.
    pub fn is_empty(&self) -> bool {
        self.a_lines.is_empty() && self.b_lines.is_empty() && self.points.is_empty()
    }
}

/// The values of `limit` at which an angle is 0 or ±180° (straight, or folded back).
fn straight_values(limit: &JointLimit) -> Vec<f64> {
    [-2.0 * PI, -PI, 0.0, PI, 2.0 * PI].into_iter().filter(|&v| limit.contains(v, 0.0)).collect()
}

/// Whether an angle is 0 or ±180° within [`STRAIGHT_SLACK`].
fn is_straight(angle: f64) -> bool {
    angle.sin().abs() <= STRAIGHT_SLACK
}

/// The θP at which the coupled sub-chain's g(θP) = |w(θP)|² turns (g′ = 0) inside `limit`:
/// the midpoints of the critical runs of the analysis's monotone split, and the ends of the
/// limit where g′ vanishes there too (θP = 0 always does: the straight finger).
pub fn coupled_singular_tp(lengths: &[f64], k: f64, limit: JointLimit) -> Vec<f64> {
    let (sub, _unit) = SubChain::of(lengths, k);
    let mut out: Vec<f64> = Vec::new();
    let mut push = |tp: f64| {
        if !out.iter().any(|&o| (o - tp).abs() < 1e-7) {
            out.push(tp);
        }
    };
    // The derivative is in units of the longest phalanx: a zero at an end is exact to rounding.
    for end in [limit.min, limit.max] {
        if sub.dg(end).abs() <= 1e-12 {
            push(end);
        }
    }
    sub.split_into_cells(limit.min, limit.max, |a, b, monotone| {
        if !monotone {
            push(0.5 * (a + b));
        }
        true
    });
    out.sort_by(f64::total_cmp);
    out
}

/// The singular set of `chain` in `plane`: where det J = 0 (coupled, thumb) or the
/// manipulability is 0 (free), analytically.
pub fn singular_set(chain: &Chain, plane: &JointPlane) -> SingularSet {
    let mut set = SingularSet::default();
    match chain.model() {
        Model::Coupled { ratio } => {
            // The plane's axes are θM and θP (in either order); det J depends on θP only.
            let tps = coupled_singular_tp(chain.lengths(), ratio, chain.variable_limits()[1]);
            if plane.axes[0] == 1 {
                set.a_lines = tps;
            } else {
                set.b_lines = tps;
            }
        }
        Model::Free => {
            // Collinear phalanges: every bending variable (index ≥ 1) straight.
            let held_bent = (1..chain.dof()).filter(|i| !plane.axes.contains(i)).any(|i| !is_straight(plane.held[i]));
            if held_bent {
                return set;
            }
            let [a_bends, b_bends] = [plane.axes[0] >= 1, plane.axes[1] >= 1];
            let a_values = straight_values(&plane.limits[0]);
            let b_values = straight_values(&plane.limits[1]);
            match (a_bends, b_bends) {
                (true, true) => {
                    set.points = a_values.iter().flat_map(|&a| b_values.iter().map(move |&b| [a, b])).collect()
                }
                (true, false) => set.a_lines = a_values,
                (false, true) => set.b_lines = b_values,
                (false, false) => {}
            }
        }
    }
    set
}

/// A grid over the plane's limit box: `GRID` cells a side, node (i, j) at (a_i, b_j).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// The horizontal axis's range (rad).
    pub a: [f64; 2],
    /// The vertical axis's range (rad).
    pub b: [f64; 2],
    /// Cells a side.
    pub n: usize,
}

impl Grid {
    /// The grid over `plane`'s limit box; a zero-width limit is widened by a hair so that the
    /// box still has cells.
    pub fn over(plane: &JointPlane, n: usize) -> Grid {
        let widen = |l: &JointLimit| if l.max > l.min { [l.min, l.max] } else { [l.min - 1e-6, l.max + 1e-6] };
        Grid { a: widen(&plane.limits[0]), b: widen(&plane.limits[1]), n: n.max(2) }
    }

    /// Node i of the horizontal axis (rad).
    pub fn a_at(&self, i: usize) -> f64 {
        self.a[0] + (self.a[1] - self.a[0]) * i as f64 / self.n as f64
    }

    /// Node j of the vertical axis (rad).
    pub fn b_at(&self, j: usize) -> f64 {
        self.b[0] + (self.b[1] - self.b[0]) * j as f64 / self.n as f64
    }

    /// The values of `f` at every node, row j = b index: `values[j * (n + 1) + i]`.
    fn sample(&self, mut f: impl FnMut(f64, f64) -> f64) -> Vec<f64> {
        let m = self.n + 1;
        let mut out = Vec::with_capacity(m * m);
        for j in 0..m {
            for i in 0..m {
                out.push(f(self.a_at(i), self.b_at(j)));
            }
        }
        out
    }
}

/// The sets that depend on the chain, the plane and the wall only (not on the target).
#[derive(Debug, Clone, PartialEq)]
pub struct WallSets {
    /// The grid they were sampled on.
    pub grid: Grid,
    /// The curve tip y = wall y, as segments [(a, b), (a, b)] (rad).
    pub wall_curve: Vec<[[f64; 2]; 2]>,
    /// The poses with a joint (P, D or the tip E) below the wall, as rectangles
    /// [a0, a1, b0, b1] (rad): runs of grid cells whose centre pose is inside.
    pub inside: Vec<[f64; 4]>,
}

/// Marching squares: the segments where the bilinear interpolation of the node values `v`
/// crosses zero (`v[j * (n + 1) + i]`).
fn zero_contour(grid: &Grid, v: &[f64]) -> Vec<[[f64; 2]; 2]> {
    let m = grid.n + 1;
    let mut segments = Vec::new();
    let lerp = |p: [f64; 2], q: [f64; 2], fp: f64, fq: f64| {
        let t = fp / (fp - fq);
        [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
    };
    for j in 0..grid.n {
        for i in 0..grid.n {
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let f = corners.map(|(ci, cj)| v[cj * m + ci]);
            let p = corners.map(|(ci, cj)| [grid.a_at(ci), grid.b_at(cj)]);
            let mut crossings = Vec::with_capacity(4);
            for e in 0..4 {
                let (s, t) = (e, (e + 1) % 4);
                if (f[s] < 0.0) != (f[t] < 0.0) {
                    crossings.push(lerp(p[s], p[t], f[s], f[t]));
                }
            }
            match crossings.len() {
                2 => segments.push([crossings[0], crossings[1]]),
                4 => {
                    // A saddle: pair the crossings by the sign at the cell's centre.
                    let centre = f.iter().sum::<f64>() / 4.0;
                    if (centre < 0.0) == (f[0] < 0.0) {
                        segments.push([crossings[0], crossings[3]]);
                        segments.push([crossings[1], crossings[2]]);
                    } else {
                        segments.push([crossings[0], crossings[1]]);
                        segments.push([crossings[2], crossings[3]]);
                    }
                }
                _ => {}
            }
        }
    }
    segments
}

/// Whether the pose of variables `u` has a joint after M (P, D, or the tip) below `wall_y`.
pub fn joint_inside(chain: &Chain, u: &Variables, wall_y: f64) -> bool {
    chain.pose(&chain.joint_angles(u)).points.iter().skip(1).any(|p| p.y < wall_y)
}

impl WallSets {
    /// Samples the wall curve and the inside-wall poses of `chain` in `plane`.
    pub fn compute(chain: &Chain, plane: &JointPlane, wall_y: f64, n: usize) -> WallSets {
        let grid = Grid::over(plane, n);
        let heights = grid.sample(|a, b| chain.tip(&chain.joint_angles(&plane.variables(a, b))).y - wall_y);
        let wall_curve = zero_contour(&grid, &heights);
        let mut inside = Vec::new();
        for i in 0..grid.n {
            let (a0, a1) = (grid.a_at(i), grid.a_at(i + 1));
            let mut run: Option<f64> = None;
            for j in 0..=grid.n {
                let hit = j < grid.n && {
                    let (b0, b1) = (grid.b_at(j), grid.b_at(j + 1));
                    joint_inside(chain, &plane.variables(0.5 * (a0 + a1), 0.5 * (b0 + b1)), wall_y)
                };
                match (hit, run) {
                    (true, None) => run = Some(grid.b_at(j)),
                    (false, Some(b0)) => {
                        inside.push([a0, a1, b0, grid.b_at(j)]);
                        run = None;
                    }
                    _ => {}
                }
            }
        }
        WallSets { grid, wall_curve, inside }
    }
}

/// One connected piece of the tolerance set: a pose whose tip is on the target, and the
/// outline of the poses whose tip is within the tolerance of it (to first order: the image of
/// the tolerance circle under the plane's J⁻¹).
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceSpot {
    /// The pose (a, b) whose tip is the target (rad).
    pub centre: [f64; 2],
    /// The outline (rad), closed (its last point is its first).
    pub outline: Vec<[f64; 2]>,
}

/// The poses in the plane whose tip lies within `tolerance` of `target`, inside the limit box.
pub fn tolerance_set(
    chain: &Chain,
    plane: &JointPlane,
    target: [f64; 2],
    tolerance: f64,
    n: usize,
) -> Vec<ToleranceSpot> {
    let grid = Grid::over(plane, n);
    let m = grid.n + 1;
    let dist = grid.sample(|a, b| {
        let tip = chain.tip(&chain.joint_angles(&plane.variables(a, b)));
        (tip.x - target[0]).hypot(tip.y - target[1])
    });
    let mut spots: Vec<ToleranceSpot> = Vec::new();
    let (da, db) = ((grid.a[1] - grid.a[0]) / grid.n as f64, (grid.b[1] - grid.b[0]) / grid.n as f64);
    for j in 0..m {
        for i in 0..m {
            let d = dist[j * m + i];
            // A local minimum of the sampled distance (ties broken towards lower indices).
            let lower = |ci: usize, cj: usize| dist[cj * m + ci] < d;
            let neighbours = [(-1i64, -1i64), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)];
            let is_min = neighbours.iter().all(|&(di, dj)| {
                let (ci, cj) = (i as i64 + di, j as i64 + dj);
                ci < 0 || cj < 0 || ci >= m as i64 || cj >= m as i64 || !lower(ci as usize, cj as usize)
            });
            if !is_min {
                continue;
            }
            let Some(centre) = newton_on_plane(chain, plane, target, [grid.a_at(i), grid.b_at(j)]) else { continue };
            let inside = |v: f64, r: [f64; 2], step: f64| v >= r[0] - 1e-9 * step && v <= r[1] + 1e-9 * step;
            if !inside(centre[0], grid.a, da) || !inside(centre[1], grid.b, db) {
                continue;
            }
            if spots.iter().any(|s| (s.centre[0] - centre[0]).abs() < da && (s.centre[1] - centre[1]).abs() < db) {
                continue;
            }
            let Some(outline) = outline(chain, plane, centre, tolerance) else { continue };
            spots.push(ToleranceSpot { centre, outline });
        }
    }
    spots
}

/// Newton's method on the plane's two variables for tip = target, from `start`; the pose if it
/// converges to within 10⁻⁹ mm.
fn newton_on_plane(chain: &Chain, plane: &JointPlane, target: [f64; 2], start: [f64; 2]) -> Option<[f64; 2]> {
    let [mut a, mut b] = start;
    for _ in 0..60 {
        let tip = chain.tip(&chain.joint_angles(&plane.variables(a, b)));
        let e = [target[0] - tip.x, target[1] - tip.y];
        if e[0].hypot(e[1]) < 1e-9 {
            return Some([a, b]);
        }
        let [ja, jb] = plane.jacobian(chain, a, b);
        let det = ja[0] * jb[1] - jb[0] * ja[1];
        if det.abs() < 1e-12 {
            return None;
        }
        let step_a = (jb[1] * e[0] - jb[0] * e[1]) / det;
        let step_b = (-ja[1] * e[0] + ja[0] * e[1]) / det;
        // Steps larger than a tenth of a turn leave the basin the grid found.
        if step_a.hypot(step_b) > 0.6 {
            return None;
        }
        a += step_a;
        b += step_b;
    }
    None
}

/// The first-order outline of the poses within `tolerance` of the tip at `centre`: centre +
/// J⁻¹·(tolerance·(cos t, sin t)).
fn outline(chain: &Chain, plane: &JointPlane, centre: [f64; 2], tolerance: f64) -> Option<Vec<[f64; 2]>> {
    let [ja, jb] = plane.jacobian(chain, centre[0], centre[1]);
    let det = ja[0] * jb[1] - jb[0] * ja[1];
    if det.abs() < 1e-12 {
        return None;
    }
    Some(
        (0..=OUTLINE_POINTS)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / OUTLINE_POINTS as f64;
                let e = [tolerance * t.cos(), tolerance * t.sin()];
                [centre[0] + (jb[1] * e[0] - jb[0] * e[1]) / det, centre[1] + (-ja[1] * e[0] + ja[0] * e[1]) / det]
            })
            .collect(),
    )
}
