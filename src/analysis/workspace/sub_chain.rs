//! The sub-chain beyond the MCP joint: where the fingertip would be with θM = 0,
//! w = (L1, 0) + L2·e(θP) + L3·e(θP + θD).
//!
//! Free three-joint finger: w covers a region of the plane, bounded by circles (one joint
//! turning while the other is held at a limit, straight or folded) — [`SubCircle`].
//! Coupled model (θD = k·θP) and the thumb: w runs along one curve w(t), θP = t, cut into
//! pieces on which |w| is monotone — [`MonotonePiece`] — so that the points at a given
//! distance from M are found by one root per piece.

use std::f64::consts::PI;

use nalgebra::Vector2;

use super::JointRole;
use super::geometry::e;
use crate::kinematics::roots::bisect;

/// The turning points of |w| along the 1-D sub-chain are refined until their bracket is
/// narrower than 1e-15 rad.
const TURNING_WIDTH: f64 = 1e-15f64.next_down();

/// A circle in the sub-chain plane traced by one joint while the others are held:
/// w = center + radius·e(t + phase) for the moving joint's angle t ∈ [lo, hi].
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SubCircle {
    /// The centre C of the circle (mm).
    pub(super) center: Vector2<f64>,
    /// Its radius ρ (mm).
    pub(super) radius: f64,
    /// Added to the moving joint's angle t, the direction of the radius: e(t + phase).
    pub(super) phase: f64,
    /// The moving joint's limit, lower end (rad).
    pub(super) lo: f64,
    /// The moving joint's limit, upper end (rad).
    pub(super) hi: f64,
    /// Which joint moves: 1 (PIP) or 2 (DIP).
    pub(super) moving: usize,
    /// The angle of the held joint.
    pub(super) held: f64,
    /// Role of the held joint.
    pub(super) held_role: JointRole,
    /// Precomputed: |C|, arg C, |C|² + ρ² and 2ρ|C| (for |w|² = |C|² + ρ² + 2ρ|C|cos(φ − arg C)).
    pub(super) cn: f64,
    pub(super) base: f64,
    pub(super) sum2: f64,
    pub(super) prod2: f64,
}

impl SubCircle {
    /// (θP, θD) at the moving joint's angle t.
    pub(super) fn joints(&self, t: f64) -> (f64, f64) {
        if self.moving == 1 { (t, self.held) } else { (self.held, t) }
    }
}

/// A piece of the 1-D sub-chain curve on which |w|² is monotone.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct MonotonePiece {
    /// Where the piece starts (θP, rad).
    pub(super) t0: f64,
    /// Where it ends (θP, rad).
    pub(super) t1: f64,
    /// |w|² at `t0` (mm²).
    pub(super) f0: f64,
    /// |w|² at `t1` (mm²).
    pub(super) f1: f64,
}

/// The candidate circles of the free sub-chain: the four edges of its (θP, θD) box and the
/// singular lines θD = 0 or π strictly inside the DIP limit.
pub(super) fn sub_circles(l: &[f64; 3], pip: (f64, f64), dip: (f64, f64)) -> Vec<SubCircle> {
    let mut out = Vec::new();
    let base = Vector2::new(l[0], 0.0);
    // PIP held, DIP moving: w = (L1,0) + L2 e(θP) + L3 e(θP + θD), a circle about the DIP joint.
    for (p, role) in [(pip.0, JointRole::AtMin), (pip.1, JointRole::AtMax)] {
        if role == JointRole::AtMax && pip.1 == pip.0 {
            continue;
        }
        out.push(SubCircle {
            center: base + l[1] * e(p),
            radius: l[2],
            phase: p,
            lo: dip.0,
            hi: dip.1,
            moving: 2,
            held: p,
            held_role: role,
            cn: 0.0,
            base: 0.0,
            sum2: 0.0,
            prod2: 0.0,
        });
    }
    // DIP held, PIP moving: w = (L1,0) + e(θP)·(L2 + L3 e(θD)), a circle about the PIP joint.
    let mut held = vec![(dip.0, JointRole::AtMin)];
    if dip.1 > dip.0 {
        held.push((dip.1, JointRole::AtMax));
    }
    let n0 = (dip.0 / PI).floor() as i64;
    for n in n0..=n0 + 3 {
        let a = n as f64 * PI;
        if a > dip.0 && a < dip.1 {
            held.push((a, if n % 2 == 0 { JointRole::Straight } else { JointRole::Folded }));
        }
    }
    for (d, role) in held {
        let u = Vector2::new(l[1], 0.0) + l[2] * e(d);
        out.push(SubCircle {
            center: base,
            radius: u.norm(),
            phase: u.y.atan2(u.x),
            lo: pip.0,
            hi: pip.1,
            moving: 1,
            held: d,
            held_role: role,
            cn: 0.0,
            base: 0.0,
            sum2: 0.0,
            prod2: 0.0,
        });
    }
    for c in &mut out {
        c.cn = c.center.norm();
        c.base = c.center.y.atan2(c.center.x);
        c.sum2 = c.cn * c.cn + c.radius * c.radius;
        c.prod2 = 2.0 * c.radius * c.cn;
    }
    out
}

/// The 1-D sub-chain curve w(t) = (L1,0) + L2 e(t) + L3 e((1+k)t).
pub(super) fn curve_w(l: &[f64; 3], k: f64, t: f64) -> Vector2<f64> {
    Vector2::new(l[0], 0.0) + l[1] * e(t) + l[2] * e((1.0 + k) * t)
}

/// |w(t)|² and its derivative 2 w·w'.
pub(super) fn curve_f_g(l: &[f64; 3], k: f64, t: f64) -> (f64, f64) {
    let m = 1.0 + k;
    let w = curve_w(l, k, t);
    let (s1, c1) = t.sin_cos();
    let (s2, c2) = (m * t).sin_cos();
    let dw = Vector2::new(-l[1] * s1 - l[2] * m * s2, l[1] * c1 + l[2] * m * c2);
    (w.norm_squared(), 2.0 * w.dot(&dw))
}

/// Splits [lo, hi] where d|w|²/dt changes sign, so that |w| is monotone on each piece.
pub(super) fn monotone_pieces(l: &[f64; 3], k: f64, lo: f64, hi: f64) -> Vec<MonotonePiece> {
    let span = hi - lo;
    let freq = 1.0f64.max((1.0 + k).abs()).max(k.abs());
    let n = ((span * freq * 40.0).ceil() as usize).clamp(64, 8192);
    let mut breaks = vec![lo];
    if span > 0.0 {
        let mut prev_t = lo;
        let mut prev_g = curve_f_g(l, k, lo).1;
        for i in 1..=n {
            let t = lo + span * i as f64 / n as f64;
            let g = curve_f_g(l, k, t).1;
            if prev_g != 0.0 && g != 0.0 && (prev_g < 0.0) != (g < 0.0) {
                breaks.push(bisect(|t| curve_f_g(l, k, t).1, prev_t, t, prev_g, g, TURNING_WIDTH));
            } else if g == 0.0 && i < n {
                breaks.push(t);
            }
            if g != 0.0 {
                prev_g = g;
            }
            prev_t = t;
        }
    }
    breaks.push(hi);
    breaks
        .windows(2)
        .filter(|w| w[1] > w[0] || span == 0.0)
        .map(|w| MonotonePiece { t0: w[0], t1: w[1], f0: curve_f_g(l, k, w[0]).0, f1: curve_f_g(l, k, w[1]).0 })
        .collect()
}

/// The t on a monotone piece where |w(t)|² = r2 (safeguarded Newton).
pub(super) fn solve_monotone(l: &[f64; 3], k: f64, piece: &MonotonePiece, r2: f64) -> f64 {
    let increasing = piece.f1 >= piece.f0;
    let (mut a, mut b) = (piece.t0, piece.t1);
    let mut t =
        if piece.f1 != piece.f0 { a + (b - a) * ((r2 - piece.f0) / (piece.f1 - piece.f0)).clamp(0.0, 1.0) } else { a };
    for _ in 0..60 {
        let (f, g) = curve_f_g(l, k, t);
        let h = f - r2;
        if h == 0.0 {
            return t;
        }
        if (h < 0.0) == increasing {
            a = t
        } else {
            b = t
        }
        let newton = t - h / g;
        let next = if g != 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        if (next - t).abs() < 1e-15 || b - a < 1e-15 {
            return next;
        }
        t = next;
    }
    t
}
