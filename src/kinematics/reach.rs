//! How near to and how far from the MCP joint M the fingertip can get: r_min and r_max.
//!
//! Turning θM rotates the whole finger about M without changing the tip's distance from M,
//! so |tip| depends only on the joints beyond M. In the coupled model and for the thumb that
//! leaves one angle, and r is a smooth function of it; in the free model, for a fixed θD the
//! distal pair P→E is a fixed vector of length ρ(θD) at angle α(θD) from the intermediate
//! phalanx, so r² = L₁² + ρ² + 2L₁ρ·cos(θP + α) and the best θP follows exactly from where
//! the cosine peaks inside the PIP limit; only θD is then searched. The one-angle searches
//! sample the limit interval densely and refine the best sample by golden-section search,
//! which is exact to rounding for these smooth, few-humped functions.

use nalgebra::Vector2;

use std::f64::consts::PI;

use super::chain::{Chain, JointAngles, Model, Variables};
use super::roots::golden_section_min;

/// The radial extremes of the reachable set: the annulus r_min ≤ |tip| ≤ r_max around M
/// that contains every reachable tip position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialReach {
    /// The smallest distance of the tip from M over all poses inside the limits (mm).
    pub r_min: f64,
    /// Joint angles that attain `r_min` (θM = 0 when 0 is inside the MCP limit).
    pub q_min: JointAngles,
    /// The largest distance of the tip from M over all poses inside the limits (mm).
    pub r_max: f64,
    /// Joint angles that attain `r_max`.
    pub q_max: JointAngles,
}

/// Samples of a one-angle search before the golden-section refinement.
const SAMPLES: usize = 512;

/// The angle in `[lo, hi]` where `f` is largest, by dense sampling then golden-section search
/// on the bracket around the best sample. Returns (angle, value).
fn argmax_1d(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    if hi <= lo {
        return (lo, f(lo));
    }
    let step = (hi - lo) / SAMPLES as f64;
    let mut best = (lo, f(lo));
    for i in 1..=SAMPLES {
        let x = if i == SAMPLES { hi } else { lo + step * i as f64 };
        let v = f(x);
        if v > best.1 {
            best = (x, v);
        }
    }
    let (a, b) = ((best.0 - step).max(lo), (best.0 + step).min(hi));
    let (x, neg) = golden_section_min(&|t| -f(t), a, b, 0.0);
    if -neg > best.1 {
        best = (x, -neg);
    }
    best
}

/// The largest value of cos over the angle interval [a, b] (b − a < 2π), and where.
fn cos_max_on(a: f64, b: f64) -> (f64, f64) {
    // cos peaks at multiples of 2π; the first one at or after a:
    let peak = (a / std::f64::consts::TAU).ceil() * std::f64::consts::TAU;
    if peak <= b {
        return (peak, 1.0);
    }
    if a.cos() >= b.cos() { (a, a.cos()) } else { (b, b.cos()) }
}

impl Chain {
    /// r_min and r_max of the fingertip's distance from M, with poses that attain them.
    ///
    /// For the index finger with the report's limits (free model) the straight finger reaches
    /// 78 mm, and curling PIP fully with DIP at about −94° brings the tip to 18.76 mm from M:
    /// closer than the report's annulus bound 21.47.
    /// ```
    /// use finger_ik_kinematics::{Chain, Finger, Model};
    /// let reach = Chain::finger(Finger::Index, Model::Free).unwrap().radial_reach();
    /// assert!((reach.r_max - 78.0).abs() < 1e-9);
    /// assert!((reach.r_min - 18.758).abs() < 1e-3);
    /// assert_eq!(reach.q_min.y, -2.0 * std::f64::consts::PI / 3.0);
    /// ```
    pub fn radial_reach(&self) -> RadialReach {
        let lengths = self.lengths();
        let limits = self.variable_limits();
        let mcp = limits.first().map_or(0.0, |l| l.clamp(0.0));
        if let (Model::Free, &[l1, l2, l3], &[_, pip, dip]) = (self.model(), lengths, limits) {
            // For a fixed θD, the best θP (largest or smallest r) in closed form.
            let best_pip = move |dip_angle: f64, largest: bool| -> (f64, f64) {
                let distal = Vector2::new(l2 + l3 * dip_angle.cos(), l3 * dip_angle.sin());
                let (rho, alpha) = (distal.norm(), distal.y.atan2(distal.x));
                // r² = L₁² + ρ² + 2L₁ρ·cos(θP + α): maximise ±cos over θP + α ∈ [min+α, max+α].
                let (at, c) = if largest {
                    cos_max_on(pip.min + alpha, pip.max + alpha)
                } else {
                    let (at, c) = cos_max_on(pip.min + alpha + PI, pip.max + alpha + PI);
                    (at - PI, -c)
                };
                let r2 = (l1 * l1 + rho * rho + 2.0 * l1 * rho * c).max(0.0);
                (pip.clamp(at - alpha), r2)
            };
            let (dmax, r2max) = argmax_1d(|d| best_pip(d, true).1, dip.min, dip.max);
            let (dmin, r2min_neg) = argmax_1d(|d| -best_pip(d, false).1, dip.min, dip.max);
            return RadialReach {
                r_min: (-r2min_neg).max(0.0).sqrt(),
                q_min: JointAngles::new(mcp, best_pip(dmin, false).0, dmin),
                r_max: r2max.sqrt(),
                q_max: JointAngles::new(mcp, best_pip(dmax, true).0, dmax),
            };
        }
        // One angle beyond M: θP (θD = k·θP derived) in the coupled model, θI for the thumb.
        let pose = |t: f64| self.joint_angles(&Variables::new(mcp, t, 0.0));
        let Some(&second) = limits.get(1) else {
            let r = self.total_length();
            return RadialReach { r_min: r, q_min: pose(0.0), r_max: r, q_max: pose(0.0) };
        };
        let radius2 = |t: f64| self.tip(&pose(t)).coords.norm_squared();
        let (tmax, r2max) = argmax_1d(radius2, second.min, second.max);
        let (tmin, r2min_neg) = argmax_1d(|t| -radius2(t), second.min, second.max);
        RadialReach { r_min: (-r2min_neg).max(0.0).sqrt(), q_min: pose(tmin), r_max: r2max.sqrt(), q_max: pose(tmax) }
    }
}
