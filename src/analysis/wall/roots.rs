//! Every root of a one-variable function on an interval: sign changes refined by bisection,
//! double roots and close pairs found at local minima of |f|.

use super::ON_WALL;
use crate::kinematics::roots::{bisect, golden_section_min};

/// Roots are refined until their bracket is narrower than this (rad).
const PARAM_TOL: f64 = 1e-14;
/// Largest angle step (rad, times the fastest rotation rate) between samples of a root search.
const SAMPLE_STEP: f64 = 4e-3;

/// Every root of `f` on [lo, hi]: sign changes refined by bisection, and double roots (or close
/// pairs) found at local minima of |f| by a golden-section search. `rate` scales the sampling to
/// how fast `f` can turn; `slope` bounds |f′|, so that minima of |f| too far from zero to hide a
/// root are skipped.
pub(super) fn roots(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, rate: f64, slope: f64) -> Vec<f64> {
    if !lo.is_finite() || !hi.is_finite() || lo > hi {
        return Vec::new();
    }
    let span = hi - lo;
    if span < PARAM_TOL {
        return if f(lo).abs() <= ON_WALL { vec![lo] } else { Vec::new() };
    }
    let n = ((span * rate.max(1.0) / SAMPLE_STEP).ceil() as usize).clamp(16, 200_000);
    let ts: Vec<f64> = (0..=n).map(|i| if i == n { hi } else { lo + span * i as f64 / n as f64 }).collect();
    let vs: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
    // A sign change of f between a and b (values fa, fb), refined to a bracket narrower than
    // PARAM_TOL.
    let refine = |a: f64, b: f64, fa: f64, fb: f64| bisect(f, a, b, fa, fb, PARAM_TOL.next_down());
    let mut out = Vec::new();
    for i in 0..=n {
        if vs[i] == 0.0 {
            out.push(ts[i]);
            // A second root may hide next to a sample that is itself a root.
            for (a, b, other) in [(i.wrapping_sub(1), i, i.wrapping_sub(1)), (i, i + 1, i + 1)] {
                if other > n || vs[other] == 0.0 {
                    continue;
                }
                let sign = vs[other].signum();
                let (tm, vm) = golden_section_min(&|t| sign * f(t), ts[a], ts[b], PARAM_TOL);
                if vm < 0.0 {
                    out.push(if other > i { refine(tm, ts[b], f(tm), vs[b]) } else { refine(ts[a], tm, vs[a], f(tm)) });
                }
            }
        } else if i < n && vs[i] * vs[i + 1] < 0.0 {
            out.push(refine(ts[i], ts[i + 1], vs[i], vs[i + 1]));
        }
    }
    for i in 0..=n {
        let here = vs[i];
        let left = if i > 0 { vs[i - 1] } else { here };
        let right = if i < n { vs[i + 1] } else { here };
        let sign = here.signum();
        let same_sign = here != 0.0 && left * sign > 0.0 && right * sign > 0.0;
        if !same_sign || here.abs() > left.abs() || here.abs() > right.abs() {
            continue;
        }
        let (a, b) = (ts[i.saturating_sub(1)], ts[(i + 1).min(n)]);
        if here.abs() > 2.0 * slope * (b - a) {
            continue;
        }
        let (tm, vm) = golden_section_min(&|t| sign * f(t), a, b, PARAM_TOL);
        if vm < 0.0 {
            out.push(refine(a, tm, f(a), f(tm)));
            out.push(refine(tm, b, f(tm), f(b)));
        } else if vm <= 1e-12 {
            out.push(tm);
        }
    }
    out.retain(|t| t.is_finite());
    out.sort_by(f64::total_cmp);
    out.dedup_by(|b, a| (*b - *a).abs() < 1e-11);
    out
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;

    #[test]
    fn roots_finds_simple_and_double_roots() {
        let r = roots(&|t: f64| t.sin(), -1.0, 4.0, 1.0, 1.0);
        assert_eq!(r.len(), 2);
        assert!(r[0].abs() < 1e-13 && (r[1] - PI).abs() < 1e-13);
        // (t − 1)² has a double root at 1, between samples of one sign.
        let r = roots(&|t: f64| (t - 1.0) * (t - 1.0), 0.0, 2.3, 1.0, 3.0);
        assert_eq!(r.len(), 1, "{r:?}");
        assert!((r[0] - 1.0).abs() < 1e-5);
        // A close pair (t − 1)(t − 1 − 1e-4) is split.
        let r = roots(&|t: f64| (t - 1.0) * (t - 1.0 - 1e-4), 0.0, 2.3, 1.0, 3.0);
        assert_eq!(r.len(), 2, "{r:?}");
    }
}
