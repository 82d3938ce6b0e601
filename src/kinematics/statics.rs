//! Statics of a fingertip press: the joint torques that hold a tip force, the strongest press
//! into the wall that the joints can hold, and the force ellipse.
//!
//! Units: forces in N, torques in N·mm, lengths in mm. F = (Fx, Fy) is the force the fingertip
//! exerts on the object, gravity is ignored. By virtual work, τ·δq = F·δE for every small joint
//! change δq with δE = J_q·δq, so the joint torques that hold F are τ = J_qᵀ·F
//! ([`Chain::joint_torques`]).
//!
//! **The coupled model.** Its variables u = (θM, θP) drive the joints through q = S·u with
//! S = ∂q/∂u = [[1, 0], [0, 1], [0, k]], so its Jacobian is J = J_q·S and the generalised forces
//! of its variables are Q = (J_q·S)ᵀ·F = Sᵀ·τ ([`Chain::generalised_forces`]): Q_M = τM is the
//! torque at the MCP joint, and Q_P = τP + k·τD is the combined effort of the coupled variable,
//! the PIP torque plus k times the DIP torque, which is what turning θP (and with it θD = k·θP)
//! works against. The coupling itself is taken as an ideal constraint (a tendon that does no
//! work): it can shift torque between PIP and DIP along (0, k, −1), so PIP and DIP, each within
//! its limit, hold any Q_P with |Q_P| ≤ τmax,P + |k|·τmax,D.
//!
//! **The strongest press** ([`Chain::strongest_press`]). With joint limits |τᵢ| ≤ τmax,ᵢ the
//! forces the joints can hold form a polygon, the intersection of the slabs |aᵢ·F| ≤ bᵢ (aᵢ the
//! Jacobian's columns). Pressing into the wall below, F = (t, −N), and friction μ allows
//! |t| ≤ μ·N (the friction cone). The largest N over polygon ∩ cone is a linear program in the
//! plane, solved exactly: its optimum is a vertex, an intersection of two of the constraint
//! lines, so every intersection is tried. At a singular pose the slabs are parallel and the
//! polygon is an unbounded strip; when the strip runs inside the cone the press is unbounded,
//! an outcome said in words ([`PressOutcome::Unbounded`]), never an infinite number.
//!
//! **Default limits.** No source in the project's library gives the maximal joint moments of
//! all three index finger joints, so the defaults are equal round numbers,
//! [`DEFAULT_MAX_TORQUE_NMM`] = 1000 N·mm (1 N·m) at every joint, not a measurement. For scale:
//! Purves & Berme (J Biomed Eng 2(4):285–9, 1980) computed torques as high as 1.0 N·m at the MCP
//! and 0.6 N·m at the PIP joint of the index finger while twisting a jar cap.

use nalgebra::{Matrix2x3, Vector2, Vector3};

use super::chain::{Chain, Model, Variables, joint_names};
use super::error::{ForceError, MAX_TORQUE_NMM};

/// The default torque limit of every joint (N·mm): an equal round number, not a measurement
/// (see the module docs).
pub const DEFAULT_MAX_TORQUE_NMM: f64 = 1000.0;

/// Two constraint directions count as parallel when |a×b| ≤ this times |a|·|b| (the straight
/// finger's columns, parallel up to rounding).
const PARALLEL: f64 = 1e-12;

/// Relative slack of the feasibility checks on the polygon's vertices (rounding in the 2×2 solves).
const SLACK: f64 = 1e-9;

/// One slab of holdable forces, |a·F| ≤ b: a joint (or the coupled PIP+DIP pair) at its limit.
#[derive(Debug, Clone, Copy)]
struct Slab {
    /// The Jacobian column (mm): a·F is the joint's torque (N·mm).
    a: Vector2<f64>,
    /// The torque limit (N·mm).
    b: f64,
    /// The joints whose limits this slab is.
    joints: &'static [&'static str],
}

/// The strongest press and the polygon of holdable forces (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Press {
    /// The strongest press, or that it is unbounded.
    pub outcome: PressOutcome,
    /// Every force the joints can hold.
    pub polygon: ForcePolygon,
}

/// How hard the tip can press into the wall.
#[derive(Debug, Clone, PartialEq)]
pub enum PressOutcome {
    /// The largest normal force the joints can hold, F = (t, −N) with |t| ≤ μN.
    Strongest {
        /// N, the normal force into the wall (N, ≥ 0).
        normal_n: f64,
        /// t, the tangential force along the wall at that press (N).
        tangential_n: f64,
        /// The joints whose torque limits bind at that press, palm first.
        binding: Vec<&'static str>,
    },
    /// The pose is singular and the force it cannot feel points into the wall inside the
    /// friction cone: the joints hold any press along `direction` (a unit vector).
    Unbounded {
        /// The direction of the unbounded press (unit, pointing into the wall).
        direction: [f64; 2],
    },
}

impl PressOutcome {
    /// The outcome in words, with units.
    pub fn describe(&self) -> String {
        match self {
            Self::Strongest { normal_n, tangential_n, binding } => {
                let by = if binding.is_empty() { "no joint".to_string() } else { binding.join(" and ") };
                format!("strongest press {normal_n:.2} N (tangential {tangential_n:.2} N), limited by {by}")
            }
            Self::Unbounded { .. } => "unbounded: at this singular pose the joints feel no force along \
                 the finger, so they hold any press along it (the bones take it)"
                .to_string(),
        }
    }
}

/// The forces the joints can hold, the intersection of their slabs.
#[derive(Debug, Clone, PartialEq)]
pub enum ForcePolygon {
    /// A bounded convex polygon: its vertices (N) counter-clockwise (one or two when a limit is 0).
    Vertices(Vec<[f64; 2]>),
    /// An unbounded strip or the whole plane: the pose is singular, so some force direction
    /// loads no joint.
    Unbounded,
}

/// The force ellipse: the image of the unit torque ball ‖τ‖ ≤ 1 N·mm under J⁺ᵀ, i.e. the
/// forces F with ‖JᵀF‖ ≤ 1. Its axes are the manipulability ellipse's, with lengths 1/σᵢ: the
/// tip is strong where it is slow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceEllipse {
    /// The axes' directions (unit), the manipulability ellipse's u₁, u₂.
    pub directions: [[f64; 2]; 2],
    /// The semi-axis lengths 1/σᵢ (N per N·mm); None where σᵢ = 0 (a singular pose), along
    /// which the ellipse is unbounded.
    pub semi_axes: [Option<f64>; 2],
}

impl Chain {
    /// The joint torques τ = J_qᵀ·F (N·mm, one per joint, zero past
    /// [`joint_count`](Chain::joint_count)) that hold the tip force `force` = (Fx, Fy) (N) at
    /// the variables `u`.
    pub fn joint_torques(&self, u: &Variables, force: [f64; 2]) -> Result<Vector3<f64>, ForceError> {
        let f = checked_force(force)?;
        Ok(self.joint_jacobian(&self.joint_angles(u)).transpose() * f)
    }

    /// The generalised forces (J·S)ᵀ·F of the model's variables (N·mm, zero past
    /// [`dof`](Chain::dof)): the joint torques in the free model; in the coupled model the MCP
    /// torque and the coupled variable's combined effort τP + k·τD (see the module docs).
    pub fn generalised_forces(&self, u: &Variables, force: [f64; 2]) -> Result<Vector3<f64>, ForceError> {
        let f = checked_force(force)?;
        Ok(self.jacobian(u).transpose() * f)
    }

    /// S = ∂q/∂u (3×3, zero past [`dof`](Chain::dof)): the identity in the free model,
    /// [[1, 0], [0, 1], [0, k]] in the coupled one.
    pub fn coupling_matrix(&self) -> nalgebra::Matrix3<f64> {
        let mut s = nalgebra::Matrix3::zeros();
        match self.model() {
            Model::Free => {
                for i in 0..self.joint_count() {
                    s[(i, i)] = 1.0;
                }
            }
            Model::Coupled { ratio } => {
                s[(0, 0)] = 1.0;
                s[(1, 1)] = 1.0;
                s[(2, 1)] = ratio;
            }
        }
        s
    }

    /// The strongest press into the wall below the tip at the variables `u`, with the torque
    /// limits `max_torques` (N·mm, one per joint, palm first) and the wall's friction
    /// coefficient `friction` (μ ≥ 0); see the module docs.
    ///
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model, PressOutcome, Variables};
    /// let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    /// let press = index.strongest_press(&Variables::new(-0.3, -1.2, -0.6), &[1000.0; 3], 0.0).unwrap();
    /// let PressOutcome::Strongest { normal_n, tangential_n, .. } = press.outcome else { panic!() };
    /// assert!(normal_n > 0.0 && tangential_n == 0.0);
    /// ```
    pub fn strongest_press(&self, u: &Variables, max_torques: &[f64], friction: f64) -> Result<Press, ForceError> {
        let slabs = self.slabs(u, max_torques)?;
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(ForceError::Friction { value: friction });
        }
        let polygon = polygon(&slabs);
        if let Some(direction) = unbounded_press(&slabs, friction) {
            return Ok(Press { outcome: PressOutcome::Unbounded { direction }, polygon });
        }
        // The constraint lines of the LP in F: each slab's two sides and the cone's two edges
        // t = ±μN, i.e. (1, ±μ)·F = 0 with F = (t, −N).
        let mut lines: Vec<(Vector2<f64>, f64)> = slab_lines(&slabs);
        lines.push((Vector2::new(1.0, friction), 0.0));
        lines.push((Vector2::new(1.0, -friction), 0.0));
        let in_cone = |f: &Vector2<f64>| f.x.abs() <= -friction * f.y + SLACK * (1.0 + f.norm());
        let mut best = Vector2::<f64>::zeros();
        for f in vertices(&lines) {
            if !(feasible(&slabs, &f) && in_cone(&f)) {
                continue;
            }
            let (n, best_n) = (-f.y, -best.y);
            let tie = (n - best_n).abs() <= SLACK * (1.0 + best_n.abs());
            if (n > best_n && !tie) || (tie && f.x.abs() < best.x.abs()) {
                best = f;
            }
        }
        let binding = binding(&slabs, &best);
        let tangential_n = if friction == 0.0 { 0.0 } else { best.x };
        let outcome = PressOutcome::Strongest { normal_n: (-best.y).max(0.0), tangential_n, binding };
        Ok(Press { outcome, polygon })
    }

    /// The force ellipse at the variables `u` (of the model's Jacobian, like the
    /// manipulability ellipse it is the dual of).
    pub fn force_ellipse(&self, u: &Variables) -> ForceEllipse {
        let m = self.manipulability(u);
        let cutoff = PARALLEL * m.singular_values[0];
        let inverse = |s: f64| if s > cutoff && s > 0.0 { Some(1.0 / s) } else { None };
        ForceEllipse {
            directions: m.directions,
            semi_axes: [inverse(m.singular_values[0]), inverse(m.singular_values[1])],
        }
    }

    /// The slabs of holdable forces: one per joint in the free model; in the coupled model the
    /// MCP's and the coupled pair's |Q_P| ≤ τmax,P + |k|·τmax,D.
    fn slabs(&self, u: &Variables, max_torques: &[f64]) -> Result<Vec<Slab>, ForceError> {
        let n = self.joint_count();
        let names = joint_names(n);
        if max_torques.len() != n {
            return Err(ForceError::LimitCount { expected: n, got: max_torques.len(), names: names.join(",") });
        }
        for (&joint, &value) in names.iter().zip(max_torques) {
            if !(value.is_finite() && (0.0..=MAX_TORQUE_NMM).contains(&value)) {
                return Err(ForceError::TorqueLimit { joint, value });
            }
        }
        let j: Matrix2x3<f64> = self.jacobian(u);
        let column = |i: usize| Vector2::new(j[(0, i)], j[(1, i)]);
        Ok(match self.model() {
            Model::Free => (0..n).map(|i| Slab { a: column(i), b: max_torques[i], joints: &names[i..=i] }).collect(),
            Model::Coupled { ratio } => vec![
                Slab { a: column(0), b: max_torques[0], joints: &names[0..1] },
                Slab { a: column(1), b: max_torques[1] + ratio.abs() * max_torques[2], joints: &names[1..3] },
            ],
        })
    }
}

/// The force as a vector, if both components are finite.
fn checked_force(force: [f64; 2]) -> Result<Vector2<f64>, ForceError> {
    let [fx, fy] = force;
    if fx.is_finite() && fy.is_finite() { Ok(Vector2::new(fx, fy)) } else { Err(ForceError::ForceNotFinite { fx, fy }) }
}

/// Both sides a·F = ±b of every slab that constrains (a ≠ 0).
fn slab_lines(slabs: &[Slab]) -> Vec<(Vector2<f64>, f64)> {
    slabs.iter().filter(|s| s.a.norm() > 0.0).flat_map(|s| [(s.a, s.b), (s.a, -s.b)]).collect()
}

/// Every point where two of the lines a·F = c cross (parallel pairs skipped), and the origin.
fn vertices(lines: &[(Vector2<f64>, f64)]) -> Vec<Vector2<f64>> {
    let mut out = vec![Vector2::zeros()];
    for (i, (a1, c1)) in lines.iter().enumerate() {
        for (a2, c2) in &lines[i + 1..] {
            let det = a1.x * a2.y - a1.y * a2.x;
            if det.abs() <= PARALLEL * a1.norm() * a2.norm() {
                continue;
            }
            out.push(Vector2::new((c1 * a2.y - c2 * a1.y) / det, (a1.x * c2 - a2.x * c1) / det));
        }
    }
    out
}

/// Whether the slabs hold F (up to rounding).
fn feasible(slabs: &[Slab], f: &Vector2<f64>) -> bool {
    slabs.iter().all(|s| s.a.dot(f).abs() <= s.b + SLACK * (1.0 + s.b + s.a.norm() * f.norm()))
}

/// The joints whose slabs are at their limit at F, palm first.
fn binding(slabs: &[Slab], f: &Vector2<f64>) -> Vec<&'static str> {
    slabs
        .iter()
        .filter(|s| s.a.norm() > 0.0 && s.a.dot(f).abs() >= s.b - SLACK * (1.0 + s.b + s.a.norm() * f.norm()))
        .flat_map(|s| s.joints.iter().copied())
        .collect()
}

/// The directions no slab constrains, if they are a line (rank 1) or the plane (rank 0), as a
/// unit vector d (any for rank 0): a·d = 0 for every slab.
fn free_direction(slabs: &[Slab]) -> Option<Option<Vector2<f64>>> {
    let active: Vec<Vector2<f64>> = slabs.iter().map(|s| s.a).filter(|a| a.norm() > 0.0).collect();
    let Some(first) = active.first() else { return Some(None) };
    let parallel = active.iter().all(|a| (first.x * a.y - first.y * a.x).abs() <= PARALLEL * first.norm() * a.norm());
    parallel.then(|| Some(Vector2::new(-first.y, first.x).normalize()))
}

/// The direction of an unbounded press, if there is one: a free direction pointing into the
/// wall inside the friction cone.
fn unbounded_press(slabs: &[Slab], friction: f64) -> Option<[f64; 2]> {
    match free_direction(slabs)? {
        None => Some([0.0, -1.0]),
        Some(d) => {
            let d = if d.y > 0.0 { -d } else { d };
            (d.y < 0.0 && d.x.abs() <= -friction * d.y + PARALLEL).then_some([d.x, d.y])
        }
    }
}

/// The polygon of holdable forces: the slabs' feasible crossings in counter-clockwise order.
fn polygon(slabs: &[Slab]) -> ForcePolygon {
    if free_direction(slabs).is_some() {
        return ForcePolygon::Unbounded;
    }
    let scale = slabs.iter().map(|s| s.b / s.a.norm()).fold(0.0, f64::max);
    let mut points: Vec<Vector2<f64>> = Vec::new();
    for f in vertices(&slab_lines(slabs)) {
        let new = points.iter().all(|p| (p - f).norm() > SLACK * (1.0 + scale));
        if feasible(slabs, &f) && new {
            points.push(f);
        }
    }
    // The polygon is symmetric about the origin (a candidate of `vertices`), so the origin is a
    // vertex only when the polygon is that one point.
    if points.len() > 1 {
        points.retain(|p| p.norm() > SLACK * (1.0 + scale));
    }
    points.sort_by(|p, q| p.y.atan2(p.x).total_cmp(&q.y.atan2(q.x)));
    ForcePolygon::Vertices(points.iter().map(|p| [p.x, p.y]).collect())
}
