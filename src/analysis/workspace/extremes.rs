//! The workspace's extremes (nearest and farthest reach, smallest and largest x and y): each
//! is attained on the boundary, and every candidate curve lies inside the reachable set, so
//! they are maxima along the candidate curves, bracketed by samples and refined by bisection
//! of the derivative's sign change.

use nalgebra::{Point2, Vector2};

use super::JointSegment;
use super::candidates::{length_bound, sample_count};
use super::geometry::tip_velocity;
use crate::kinematics::{Chain, JointAngles};

/// Spacing (mm) of the samples that bracket the extremes before refinement.
const EXTREME_SPACING: f64 = 1.0;

/// The best value of one objective so far, with the pose and tip attaining it.
pub(super) type Best = Option<(f64, JointAngles, Point2<f64>)>;

/// The six objectives whose maxima give the extremes: r, −r, x, −x, y, −y, each with its
/// derivative along a curve of velocity `v`.
fn objective(k: usize, p: Point2<f64>, v: Vector2<f64>) -> (f64, f64) {
    let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
    let (f, df) = match k / 2 {
        0 => {
            let r = p.coords.norm();
            (r, if r > 0.0 { p.coords.dot(&v) / r } else { 0.0 })
        }
        1 => (p.x, v.x),
        _ => (p.y, v.y),
    };
    (sign * f, sign * df)
}

/// The maxima of the six [`objective`]s over all segments, in one pass: samples bracket every
/// local maximum, whose derivative root is then refined by bisection.
pub(super) fn maximise_all(chain: &Chain, segments: &[JointSegment]) -> [Best; 6] {
    let mut best: [Best; 6] = Default::default();
    let offer = |best: &mut [Best; 6], k: usize, f: f64, q: JointAngles, p| {
        if f.is_finite() && best[k].as_ref().is_none_or(|b| f > b.0) {
            best[k] = Some((f, q, p));
        }
    };
    for seg in segments {
        let dq = seg.end - seg.start;
        let eval = |t: f64| {
            let q = seg.at(t);
            (q, chain.tip(&q), tip_velocity(chain, &q, &dq))
        };
        let n = sample_count(length_bound(chain, seg), EXTREME_SPACING, 8);
        let mut prev_df = [0.0; 6];
        let mut prev_t = 0.0;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let (q, p, v) = eval(t);
            for (k, prev) in prev_df.iter_mut().enumerate() {
                let (f, df) = objective(k, p, v);
                offer(&mut best, k, f, q, p);
                if i > 0 && *prev > 0.0 && df <= 0.0 {
                    // A local maximum between the samples: bisect the derivative's sign change.
                    let (mut a, mut b) = (prev_t, t);
                    for _ in 0..60 {
                        let mid = 0.5 * (a + b);
                        let (_, pm, vm) = eval(mid);
                        if objective(k, pm, vm).1 > 0.0 {
                            a = mid
                        } else {
                            b = mid
                        }
                        if b - a < 1e-15 {
                            break;
                        }
                    }
                    let (qm, pm, vm) = eval(0.5 * (a + b));
                    offer(&mut best, k, objective(k, pm, vm).0, qm, pm);
                }
                *prev = df;
            }
            prev_t = t;
        }
    }
    best
}
