//! The closed form of the coupled finger (θD = k·θP): the roots of |w(θP)| = |p|, then θM.
//!
//! The tip is R(θM)·w(θP) (see [`crate::sub_chain`]): a target p is reached exactly when
//! |w(θP)| = |p| for some θP inside its limit, and then θM = atan2(p) − atan2(w(θP)) turns the
//! sub-chain onto p (wrapped into the MCP limit by the collector).

use nalgebra::Point2;

use super::collect::Collector;
use super::{ClosedForm, Unreachable, length};
use crate::chain::{Chain, JointAngles};
use crate::reach_profile::ReachProfile;
use crate::sub_chain::SubChain;

impl Chain {
    /// (a) The coupled model with its prepared [`ReachProfile`]: in each monotone piece of g
    /// whose ends straddle |p|², the one root (found between two of its nodes); in each
    /// critical cell a sign change or a tangency; then θM. The same roots, by the same rules,
    /// as [`closed_coupled_by_cells`](Self::closed_coupled_by_cells), which splits the limit
    /// into cells at every solve.
    pub(super) fn closed_coupled(&self, target: Point2<f64>, k: f64, profile: &ReachProfile) -> ClosedForm {
        let sub = profile.sub_chain();
        let unit = profile.unit();
        let distance = length(target.x, target.y);
        let r = distance / unit;
        let r2 = r * r;
        // The target in units of the longest phalanx (moderate whenever there is a root).
        let p = target.coords / unit;
        let mut collector = Collector::new(self, target);
        profile.roots(r2, |pose| {
            let w = sub.tip(&pose);
            // θM turns w onto p: the angle from w to p, atan2(w × p, w · p). At p = 0 with
            // w = 0 every θM works; MCP's angle nearest 0 stands for them all.
            let (cross, dot) = (w.x * p.y - w.y * p.x, w.x * p.x + w.y * p.y);
            let theta_m = if distance == 0.0 && w.x == 0.0 && w.y == 0.0 { 0.0 } else { cross.atan2(dot) };
            // Forward kinematics of the fitted pose: the sub-chain w(θP) (its phalanx
            // directions are those of `pose`) turned about M by θM, whose cosine and sine are
            // dot/ρ and cross/ρ (ρ = |w|·|p|) when θM is the angle just computed.
            let rho = length(cross, dot);
            let tip = |q: &JointAngles| {
                if q.x == theta_m && q.y == pose.tp && q.z == k * pose.tp && rho > 0.0 && rho.is_finite() {
                    let (c, s) = (dot / rho, cross / rho);
                    Point2::new(unit * (c * w.x - s * w.y), unit * (s * w.x + c * w.y))
                } else {
                    self.tip(q)
                }
            };
            let tp = pose.tp;
            collector.offer_with_tip([theta_m, tp, k * tp], [true, false, false], tip);
            true
        });
        let (inner, outer) = (profile.inner(), profile.outer());
        collector.finish(|| {
            if distance > outer.0 {
                Unreachable::BeyondReach { distance, r_max: outer.0, set_by: outer.1 }
            } else {
                Unreachable::InsideInnerRadius { distance, r_min: inner.0, set_by: inner.1 }
            }
        })
    }

    /// (a) The coupled model without a prepared profile (g turns too often over the θP limit
    /// to keep): roots of |w(θP)| = |p| over the θP limits, cell by cell, then θM.
    pub(super) fn closed_coupled_by_cells(&self, target: Point2<f64>, k: f64) -> ClosedForm {
        let (sub, unit) = SubChain::of(self.lengths(), k);
        let tp_limit = self.variable_limits()[1];
        let distance = target.x.hypot(target.y);
        let r = distance / unit;
        let found = sub.roots_by_cells(tp_limit, r * r);
        let mut collector = Collector::new(self, target);
        let direction = target.y.atan2(target.x);
        for tp in found.roots {
            let w = sub.w(tp);
            // At p = 0 with w = 0 every θM works; MCP's angle nearest 0 stands for them all.
            let theta_m = if distance == 0.0 && w.x == 0.0 && w.y == 0.0 { 0.0 } else { direction - w.y.atan2(w.x) };
            collector.offer([theta_m, tp, k * tp], [true, false, false]);
        }
        let (g_min, g_max) = (found.extremes.min, found.extremes.max);
        let (r_min, r_max) = (unit * g_min.0.max(0.0).sqrt(), unit * g_max.0.max(0.0).sqrt());
        let pip = self.limits()[1];
        let otherwise = if distance > r_max {
            Unreachable::BeyondReach { distance, r_max, set_by: sub.extreme_held_by(g_max.1, tp_limit, pip) }
        } else {
            Unreachable::InsideInnerRadius { distance, r_min, set_by: sub.extreme_held_by(g_min.1, tp_limit, pip) }
        };
        collector.finish(|| otherwise)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{FRAC_PI_2, PI};

    use super::*;
    use crate::closed_form::joint_jump;
    use crate::{ChainSpec, Finger, JointLimit, MAX_COUPLING_RATIO, MAX_LIMIT_RAD, Model, SplitMix64, Variables};

    /// Asserts that two closed forms of the same target agree: the same poses (within
    /// 10⁻⁹ rad) and the same reason, with radii and excesses within 10⁻⁹.
    fn assert_same(a: &ClosedForm, b: &ClosedForm, what: &str) {
        assert_eq!(a.solutions.len(), b.solutions.len(), "{what}: {a:?} vs {b:?}");
        for (x, y) in a.solutions.iter().zip(&b.solutions) {
            assert!(joint_jump(&x.q, &y.q) < 1e-9, "{what}: {:?} vs {:?}", x.q, y.q);
            assert!(x.residual < 1e-9 && y.residual < 1e-9, "{what}: residuals {} {}", x.residual, y.residual);
        }
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
        match (a.reason, b.reason) {
            (None, None) => {}
            (
                Some(Unreachable::BeyondReach { distance: d1, r_max: r1, set_by: s1 }),
                Some(Unreachable::BeyondReach { distance: d2, r_max: r2, set_by: s2 }),
            )
            | (
                Some(Unreachable::InsideInnerRadius { distance: d1, r_min: r1, set_by: s1 }),
                Some(Unreachable::InsideInnerRadius { distance: d2, r_min: r2, set_by: s2 }),
            ) => assert!(close(d1, d2) && close(r1, r2) && s1 == s2, "{what}: {a:?} vs {b:?}"),
            (
                Some(Unreachable::JointLimit { joint: j1, excess: e1, candidates: c1, .. }),
                Some(Unreachable::JointLimit { joint: j2, excess: e2, candidates: c2, .. }),
            ) => assert!(j1 == j2 && close(e1, e2) && c1 == c2, "{what}: {a:?} vs {b:?}"),
            (x, y) => panic!("{what}: reasons differ, {x:?} vs {y:?}"),
        }
    }

    /// The prepared reach profile (one root per monotone piece, polished by Newton's method
    /// from an interpolated guess) gives exactly what splitting the θP limit into cells at
    /// every solve gives (the bisection of the original method), for every finger, several
    /// coupling ratios, the default and wide limits, reachable targets and targets anywhere.
    #[test]
    fn the_reach_profile_agrees_with_the_cell_split() {
        let mut rng = SplitMix64::new(41);
        let mut profiled = 0;
        for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
            for ratio in [2.0 / 3.0, 0.3, 1.0, 1.5, -0.5] {
                for wide in [false, true] {
                    let mut spec = ChainSpec::finger(finger, Model::Coupled { ratio });
                    if wide {
                        spec.limits = vec![
                            JointLimit { min: -FRAC_PI_2, max: FRAC_PI_2 },
                            JointLimit { min: -PI, max: PI },
                            JointLimit { min: -PI, max: PI },
                        ];
                    }
                    let Ok(chain) = spec.build() else { continue };
                    let Some(profile) = chain.reach_profile() else { continue };
                    profiled += 1;
                    let reach = chain.total_length();
                    for case in 0..400 {
                        let target = if case % 2 == 0 {
                            Point2::new(rng.uniform(-reach, reach), rng.uniform(-reach, reach))
                        } else {
                            crate::random_reachable_target(&chain, &mut rng).1
                        };
                        let fast = chain.closed_coupled(target, ratio, profile);
                        let cells = chain.closed_coupled_by_cells(target, ratio);
                        assert_same(&fast, &cells, &format!("{finger:?} k={ratio} wide={wide} at {target:?}"));
                    }
                }
            }
        }
        // Every catalogue finger with the default limits has a profile, for every ratio tried.
        assert!(profiled >= 20, "only {profiled} chains had a profile");
    }

    /// The catalogue's coupled chains all get a profile with a handful of pieces; a chain whose
    /// g turns too often (θP over ±20 rad, or ±10⁶) gets none and is still solved, by the cell
    /// split.
    #[test]
    fn profiles_exist_for_the_catalogue_and_not_for_a_wildly_turning_chain() {
        for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
            let chain = Chain::finger(finger, Model::REPORT_COUPLED).expect("valid");
            let profile = chain.reach_profile().expect("a catalogue finger has a profile");
            assert!(profile.pieces().len() <= 3, "{finger:?}: {profile:?}");
            assert!(profile.nodes().len() >= 16, "{finger:?}: {profile:?}");
            assert!(Chain::finger(finger, Model::Free).expect("valid").reach_profile().is_none());
        }
        // A ratio of 100 over full-turn limits: θD = 100·θP sweeps ±2π while θP moves ±0.063
        // rad, and g turns more often than the profile holds.
        let mut spec = ChainSpec::finger(Finger::Index, Model::Coupled { ratio: MAX_COUPLING_RATIO });
        let turn = JointLimit { min: -MAX_LIMIT_RAD, max: MAX_LIMIT_RAD };
        spec.limits = vec![JointLimit { min: -FRAC_PI_2, max: FRAC_PI_2 }, turn, turn];
        let chain = spec.build().expect("valid");
        assert!(chain.reach_profile().is_none());
        // θP over ±10⁶ rad, where floating point cannot halve a cell down to the critical
        // width, once made the split run forever; such limits are refused since (±360°).
        let mut huge = spec.clone();
        huge.limits[1] = JointLimit { min: -1e6, max: 1e6 };
        assert!(huge.build().is_err());
        let q = chain.joint_angles(&Variables::new(0.4, -0.05, 0.0));
        let form = chain.solve_closed(chain.tip(&q), None).expect("valid");
        assert!(form.solutions.iter().any(|s| joint_jump(&s.q, &q) < 1e-7), "{form:?}");
        for s in &form.solutions {
            assert!((chain.tip(&s.q) - chain.tip(&q)).norm() < 1e-9 && chain.within_limits(&s.q, 0.0));
        }
    }
}
