//! Touch intervals from their candidate ends: sorting, joining neighbours whose midpoint is
//! reachable, and the union of intervals.

use nalgebra::Point2;

use super::joint_space::LimitBox;
use super::pieces::Piece;
use super::roots::roots;
use super::{Interval, LIMIT_SLACK, SAME_X, TouchInterval, WallContact};
use crate::kinematics::{Chain, JointAngles};

/// The touch set of the union of `pieces` (poses passing `keep`), as sorted disjoint intervals
/// with a pose at each end.
pub(super) fn touch_set_with_poses(
    chain: &Chain,
    bx: &LimitBox,
    h: f64,
    pieces: &[Piece],
    keep: &dyn Fn(&JointAngles) -> bool,
) -> Vec<TouchInterval> {
    let mut contacts = Vec::new();
    for piece in pieces {
        for q in piece.candidates(chain, bx, h) {
            if bx.contains(&q, LIMIT_SLACK) && keep(&q) {
                let x = chain.tip(&q).x;
                if x.is_finite() {
                    contacts.push((x, q));
                }
            }
        }
    }
    let reachable = |x: f64| {
        let p = Point2::new(x, h);
        pieces.iter().any(|piece| piece.reaches(chain, bx, p, keep))
    };
    assemble_with(contacts, &reachable)
        .into_iter()
        .map(|[a, b]| TouchInterval { from: WallContact { x: a.0, q: a.1 }, to: WallContact { x: b.0, q: b.1 } })
        .collect()
}

/// Intervals from their possible ends, each end carrying its payload: between two neighbouring
/// candidates the set is all in or all out, decided at the midpoint.
fn assemble_with<T: Copy>(mut items: Vec<(f64, T)>, member: &dyn Fn(f64) -> bool) -> Vec<[(f64, T); 2]> {
    items.sort_by(|a, b| a.0.total_cmp(&b.0));
    items.dedup_by(|b, a| (b.0 - a.0).abs() <= SAME_X);
    let mut out: Vec<[(f64, T); 2]> = Vec::new();
    for (i, &item) in items.iter().enumerate() {
        let joined = i > 0 && member(0.5 * (items[i - 1].0 + item.0));
        match out.last_mut() {
            Some(last) if joined => last[1] = item,
            _ => out.push([item, item]),
        }
    }
    out
}

/// [`assemble_with`] without payload.
fn assemble(xs: Vec<f64>, member: &dyn Fn(f64) -> bool) -> Vec<Interval> {
    assemble_with(xs.into_iter().map(|x| (x, ())).collect(), member).into_iter().map(|[a, b]| [a.0, b.0]).collect()
}

/// Sorted disjoint union of touch intervals (the ends keep their poses).
pub(super) fn union(mut all: Vec<TouchInterval>) -> Vec<TouchInterval> {
    all.sort_by(|a, b| a.from.x.total_cmp(&b.from.x));
    let mut out: Vec<TouchInterval> = Vec::new();
    for i in all {
        match out.last_mut() {
            Some(last) if i.from.x <= last.to.x + SAME_X => {
                if i.to.x > last.to.x {
                    last.to = i.to;
                }
            }
            _ => out.push(i),
        }
    }
    out
}

/// The sub-intervals of [lo, hi] where f ≥ 0.
pub(crate) fn sub_intervals(f: impl Fn(f64) -> f64, lo: f64, hi: f64, slope: f64) -> Vec<Interval> {
    let mut ends = roots(&f, lo, hi, 1.0, slope);
    ends.push(lo);
    ends.push(hi);
    ends.retain(|&t| f(t) >= -1e-12);
    let mut pieces = assemble(ends, &|t| f(t) >= 0.0);
    // Isolated touching points of y_P = h do not carry any contact of their own.
    pieces.retain(|i| i[1] > i[0] || lo == hi);
    pieces
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assemble_joins_only_reachable_gaps() {
        let out = assemble(vec![3.0, 1.0, 2.0, 5.0], &|x| !(2.5..=3.5).contains(&x));
        assert_eq!(out, vec![[1.0, 2.0], [3.0, 5.0]]);
    }
}
