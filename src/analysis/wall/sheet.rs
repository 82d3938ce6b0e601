//! A plane of joint space (two free parameters) and its wall contacts: its edges and
//! singular lines, the poses with the tip at a point, and the contact curve as polylines.

use std::f64::consts::{PI, TAU};

use nalgebra::{Matrix2, Point2};

use super::LIMIT_SLACK;
use super::joint_space::{LimitBox, Segment, rate_of};
use super::roots::roots;
use crate::kinematics::{Chain, JointAngles};

/// A plane of joint space, q(s, t) = q0 + s·a + t·b, clipped to the box.
///
/// The first parameter s turns everything beyond one joint rigidly, so the tip moves on a
/// circle about a fixed centre: tip(s, t) = C + R(s)·(tip(0, t) − C). The radius
/// ρ(t) = |tip(0, t) − C| depends on t alone; where dρ/dt = 0 the sheet is singular.
pub(super) struct Sheet {
    q0: JointAngles,
    a: JointAngles,
    b: JointAngles,
    center: Point2<f64>,
}

impl Sheet {
    pub(super) fn new(chain: &Chain, q0: JointAngles, a: JointAngles, b: JointAngles) -> Sheet {
        // The centre is the fixed point of the rotation by 1 rad: (I − R)·C = F₁ − R·F₀.
        let f0 = chain.tip(&q0).coords;
        let f1 = chain.tip(&(q0 + a)).coords;
        let (s, c) = 1f64.sin_cos();
        let rot = Matrix2::new(c, -s, s, c);
        let center = (Matrix2::identity() - rot)
            .try_inverse()
            .map(|inv| Point2::from(inv * (f1 - rot * f0)))
            .unwrap_or_else(Point2::origin);
        Sheet { q0, a, b, center }
    }

    fn q(&self, s: f64, t: f64) -> JointAngles {
        self.q0 + s * self.a + t * self.b
    }

    /// The range of t over the box (through a joint that moves with t only).
    fn t_range(&self, bx: &LimitBox) -> (f64, f64) {
        // Every joint that moves with t alone bounds t: in the coupled model both θP and
        // θD = k·θP (with a large k the DIP limit is the narrower one, and sampling the PIP
        // range at the pace of θD took seconds).
        let mut range: Option<(f64, f64)> = None;
        for j in 0..3 {
            if self.a[j].abs() < 1e-15 && self.b[j].abs() > 1e-15 {
                let x = (bx[j].min - self.q0[j]) / self.b[j];
                let y = (bx[j].max - self.q0[j]) / self.b[j];
                let (lo, hi) = (x.min(y), x.max(y));
                range = Some(range.map_or((lo, hi), |(l, h)| (l.max(lo), h.min(hi))));
            }
        }
        match range {
            // Rounding can cross the ends of a range one ulp wide.
            Some((l, h)) if l > h => (0.5 * (l + h), 0.5 * (l + h)),
            Some(r) => r,
            None => (-TAU, TAU),
        }
    }

    fn radius(&self, chain: &Chain, t: f64) -> f64 {
        (chain.tip(&self.q(0.0, t)) - self.center).norm()
    }

    /// The sheet's edges: where one joint sits at a limit.
    fn edges(&self, bx: &LimitBox) -> Vec<Segment> {
        let mut out = Vec::new();
        for j in 0..3 {
            let (aj, bj) = (self.a[j], self.b[j]);
            if aj.abs() < 1e-15 && bj.abs() < 1e-15 {
                continue;
            }
            let bounds = if bx[j].min == bx[j].max { vec![bx[j].min] } else { vec![bx[j].min, bx[j].max] };
            for c in bounds {
                let rhs = c - self.q0[j];
                let (point, dir) = if bj.abs() >= aj.abs() {
                    ((0.0, rhs / bj), (1.0, -aj / bj))
                } else {
                    ((rhs / aj, 0.0), (-bj / aj, 1.0))
                };
                let q0 = self.q(point.0, point.1);
                let d = dir.0 * self.a + dir.1 * self.b;
                out.extend(Segment::clip(q0, d, bx));
            }
        }
        out
    }

    /// The singular arcs: lines t = t* with dρ/dt = 0 (free joints collinear with the tip).
    fn singular_segments(&self, chain: &Chain, bx: &LimitBox) -> Vec<Segment> {
        let (t0, t1) = self.t_range(bx);
        let step = 1e-6;
        let slope = |t: f64| (self.radius(chain, t + step) - self.radius(chain, t - step)) / (2.0 * step);
        // No slope bound here: ρ″ grows without bound where the tip passes near the centre.
        roots(&slope, t0, t1, rate_of(&self.b), f64::INFINITY)
            .into_iter()
            .filter_map(|t| Segment::clip(self.q(0.0, t), self.a, bx))
            .collect()
    }

    pub(super) fn wall_candidates(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<JointAngles> {
        let mut out = Vec::new();
        for seg in self.edges(bx).into_iter().chain(self.singular_segments(chain, bx)) {
            out.extend(seg.wall_points(chain, h));
        }
        out
    }

    /// Every pose of the sheet inside the box with the tip at `p` (inverse kinematics by the
    /// radius: ρ(t) = |p − C| fixes t, then s is the angle that turns tip(0, t) onto p).
    pub(super) fn fiber(&self, chain: &Chain, bx: &LimitBox, p: Point2<f64>) -> Vec<JointAngles> {
        let rho = (p - self.center).norm();
        let (t0, t1) = self.t_range(bx);
        let mut out = Vec::new();
        let rate = rate_of(&self.b);
        for t in roots(&|t| self.radius(chain, t) - rho, t0, t1, rate, rate * chain.total_length()) {
            let g = chain.tip(&self.q(0.0, t)) - self.center;
            if g.norm() < 1e-12 {
                // The tip sits on the centre: every s works; take any inside the box.
                if let Some(seg) = Segment::clip(self.q(0.0, t), self.a, bx) {
                    out.push(seg.start());
                }
                continue;
            }
            let target = p - self.center;
            let s = target.y.atan2(target.x) - g.y.atan2(g.x);
            for m in -3..=3 {
                let q = self.q(s + TAU * f64::from(m), t);
                if bx.contains(&q, LIMIT_SLACK) {
                    out.push(q);
                }
            }
        }
        out
    }

    /// The curve of the sheet where the tip is on the wall, as polylines in (s, t); s must be
    /// θM (the sheet turns the whole finger about M).
    pub(super) fn wall_polylines(&self, chain: &Chain, bx: &LimitBox, h: f64) -> Vec<Vec<[f64; 2]>> {
        let (t0, t1) = self.t_range(bx);
        let n = 400usize;
        const FILL: usize = 32;
        let s_mid = 0.5 * (bx[0].min + bx[0].max);
        // Branch σ ∈ {0, 1} of θM at parameter t, if it exists and lies in the box.
        let branch = |t: f64, sigma: usize| -> Option<[f64; 2]> {
            let g = chain.tip(&self.q(0.0, t)) - self.center;
            let rho = g.norm();
            if rho < 1e-12 {
                return None;
            }
            let v = (h - self.center.y) / rho;
            if !(-1.0 - 1e-12..=1.0 + 1e-12).contains(&v) {
                return None;
            }
            let v = v.clamp(-1.0, 1.0);
            let gamma = g.y.atan2(g.x);
            let s = if sigma == 0 { v.asin() - gamma } else { PI - v.asin() - gamma };
            let s = s - TAU * ((s - s_mid) / TAU).round();
            bx.contains(&self.q(s, t), 1e-12).then_some([s, t])
        };
        // Besides even samples, every t where the curve turns (ρ(t) = |h − c_y|) or meets the MCP
        // limits, so that short stretches between two samples are not lost.
        let mut ts: Vec<f64> = (0..=n).map(|i| t0 + (t1 - t0) * i as f64 / n as f64).collect();
        let rate = rate_of(&self.b);
        let slope = rate * chain.total_length();
        let level = (h - self.center.y).abs();
        ts.extend(roots(&|t| self.radius(chain, t) - level, t0, t1, rate, slope));
        for bound in [bx[0].min, bx[0].max] {
            ts.extend(roots(&|t| chain.tip(&self.q(bound, t)).y - h, t0, t1, rate, slope));
        }
        // The limits of joints that move with t alone (coupled: θD = k·θP) are fixed values of t.
        for j in 0..3 {
            if self.a[j].abs() < 1e-15 && self.b[j].abs() > 1e-15 {
                for bound in [bx[j].min, bx[j].max] {
                    let t = (bound - self.q0[j]) / self.b[j];
                    if (t0..=t1).contains(&t) {
                        ts.push(t);
                    }
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.dedup_by(|b, a| (*b - *a).abs() < 1e-13);
        let mut lines = Vec::new();
        for sigma in 0..2 {
            let mut line: Vec<[f64; 2]> = Vec::new();
            let mut prev: Option<(f64, bool)> = None;
            for &t in &ts {
                let here = branch(t, sigma);
                if let Some((tp, was_in)) = prev
                    && was_in != here.is_some()
                {
                    // Refine where the branch leaves the box (or turns into the other branch).
                    let (mut inside, mut outside) = if was_in { (tp, t) } else { (t, tp) };
                    for _ in 0..60 {
                        let mid = 0.5 * (inside + outside);
                        if branch(mid, sigma).is_some() { inside = mid } else { outside = mid }
                    }
                    // Near a turning point θM moves like √(t − t*), so the last step is filled
                    // with points crowding quadratically towards the end.
                    let last_inside = if was_in { tp } else { t };
                    let fill = |k: usize| {
                        let u = 1.0 - k as f64 / FILL as f64;
                        branch(inside - (inside - last_inside) * u * u, sigma)
                    };
                    if was_in {
                        line.extend((1..FILL).filter_map(fill));
                        line.extend(branch(inside, sigma));
                        if line.len() >= 2 {
                            lines.push(std::mem::take(&mut line));
                        }
                        line.clear();
                    } else {
                        line.clear();
                        line.extend(branch(inside, sigma));
                        line.extend((1..FILL).rev().filter_map(fill));
                    }
                }
                line.extend(here);
                prev = Some((t, here.is_some()));
            }
            if line.len() >= 2 {
                lines.push(line);
            }
        }
        lines
    }
}
