//! Tracing the boundary of a planar set among candidate curves that contain it.
//!
//! The set is known only through an exact membership test. Four steps turn that test and the
//! candidate curves into closed boundary loops:
//!
//! 1. [`stretches_along`] each candidate curve: samples are classified by the side test
//!    [`side_of`] (is the set on exactly one side of the curve here?), and where the answer
//!    changes between two samples [`junction`] bisects for the point where it changes. Each run
//!    of samples with the set on one side is a [`Stretch`] of boundary, oriented with the set on
//!    its left.
//! 2. [`snap_to_segment_ends`]: where two candidate curves touch tangentially the side test is
//!    fuzzy, so a stretch end near the exact touching pose (the end of another candidate
//!    segment on the same joint line) moves onto it.
//! 3. [`Polyline::along`]: each stretch as vertices on the exact curve, with its share of the
//!    area by Green's theorem.
//! 4. [`chain_into_loops`]: stretches are joined end to start into closed loops (an
//!    [`OpenLoop`] grows until the nearest next start is its own start); a gap left by a
//!    boundary stretch too short for the samples to see is closed by the candidate curve
//!    through both of its ends ([`Bridges`]). Slivers along near-tangent curves are dropped.

use nalgebra::{Point2, Vector2};

use super::candidates::{Candidate, MAX_SAMPLES, sample_count};
use super::{BoundaryArc, BoundaryLoop, JointSegment, Region, shoelace};
use crate::kinematics::{Chain, JointAngles};

/// Offset (mm) to either side of a candidate curve at which membership is tested.
const SIDE_STEP: f64 = 1e-7;
/// Loops enclosing less than this (mm²) are slivers too (a thin piece along a near-tangency).
const SLIVER_AREA: f64 = 1e-3;
/// Gaps (mm) between consecutive pieces above which a bridging candidate curve is sought.
const GAP: f64 = 1e-4;
/// How close (mm) a bridging curve must pass to both ends of a gap.
const BRIDGE: f64 = 1e-4;
/// Piece ends closer than this (mm) to the end of a candidate segment snap to it.
const SNAP: f64 = 0.01;
/// Loops shorter than this (mm) are slivers along tangential contacts of candidate curves.
const SLIVER: f64 = 0.05;
/// Spacing (mm, an upper bound along the curve) of the samples classified as boundary or not.
const CLASSIFY_SPACING: f64 = 1.0;
/// Largest spacing (mm, an upper bound along the curve) of the boundary polygon's vertices.
const VERTEX_SPACING: f64 = 0.25;
/// Bisection steps when locating a junction between boundary and interior along a curve.
const JUNCTION_STEPS: usize = 40;
/// Spacing (mm) of the coarse samples that tell which curves pass near a gap.
const COARSE_SPACING: f64 = 0.5;

/// The set's membership test: whether the tip can be at a point.
type Membership<'a> = &'a dyn Fn(Point2<f64>) -> bool;

/// Traces the boundary of the set `contains` among the images of `segments`.
pub(crate) fn trace(chain: &Chain, segments: &[JointSegment], contains: Membership) -> Region {
    let candidates: Vec<Candidate> = segments.iter().cloned().map(Candidate::Joint).collect();
    trace_candidates(chain, &candidates, contains)
}

/// Traces the boundary of the set `contains` among the `curves` (images of joint-space
/// segments and paths, and plane lines).
pub(crate) fn trace_candidates(chain: &Chain, curves: &[Candidate], contains: Membership) -> Region {
    let lengths: Vec<f64> = curves.iter().map(|curve| curve.length_bound(chain)).collect();
    let mut stretches: Vec<Stretch> =
        (0..curves.len()).flat_map(|ci| stretches_along(chain, curves, ci, lengths[ci], contains)).collect();
    snap_to_segment_ends(chain, curves, &mut stretches);
    let lines: Vec<Polyline> =
        stretches.iter().map(|s| Polyline::along(chain, &curves[s.curve], lengths[s.curve], s.t0, s.t1)).collect();
    let bridges = Bridges::new(chain, curves, &lengths);
    chain_into_loops(chain, curves, &stretches, &lines, &bridges)
}

/// Which side of a candidate curve the set lies on, at one point of the curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// Only on the curve's left: a boundary point, passed with the set on the left.
    Left,
    /// Only on its right: a boundary point, passed the other way round.
    Right,
    /// On both sides, on neither, or the curve stands still here: not a boundary point.
    Neither,
}

/// The side test at parameter t of `curve`: membership [`SIDE_STEP`] to its left and right.
fn side_of(chain: &Chain, curve: &Candidate, t: f64, contains: Membership) -> Side {
    let (p, v) = curve.tip_velocity(chain, t);
    let speed = v.norm();
    if speed < 1e-12 {
        return Side::Neither;
    }
    let n = Vector2::new(-v.y, v.x) * (SIDE_STEP / speed);
    match (contains(p + n), contains(p - n)) {
        (true, false) => Side::Left,
        (false, true) => Side::Right,
        _ => Side::Neither,
    }
}

/// A stretch of boundary along candidate `curve`, run from t0 to t1 with the set on its left
/// (t1 < t0 when the curve itself runs the other way round).
struct Stretch {
    curve: usize,
    t0: f64,
    t1: f64,
}

impl Stretch {
    /// The stretch between parameters `a` < `b`, on which the set lies to the `side`.
    fn oriented(curve: usize, a: f64, b: f64, side: Side) -> Stretch {
        let (t0, t1) = if side == Side::Left { (a, b) } else { (b, a) };
        Stretch { curve, t0, t1 }
    }
}

/// The parameters at which `curve` (of planar length at most `length`) is classified: uniform
/// samples, samples just inside its ends, and samples on both sides of every point where
/// another candidate segment ends on it (an arc about M touching its edge), since short
/// boundary stretches start and end at such points. Sorted, inside [0, 1].
fn sample_parameters(curves: &[Candidate], curve: &Candidate, length: f64) -> Vec<f64> {
    let n = sample_count(length, CLASSIFY_SPACING, 8);
    // Several offsets (mm along the curve): near a tangential touch the side test is fuzzy
    // within about √(2 × side step × radius) ≈ 2 µm, so the larger offsets land outside it.
    let deltas = [1e-5, 1e-3, 1e-2, 5e-2].map(|d| (d / length).min(0.5 / n as f64));
    let mut ts: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
    for delta in deltas {
        ts.extend([delta, 1.0 - delta]);
    }
    if let Candidate::Joint(seg) = curve {
        for q in curves.iter().filter_map(Candidate::joint).flat_map(|other| [other.start, other.end]) {
            let te = seg.project(&q);
            if te > 0.0 && te < 1.0 && (seg.at(te) - q).norm() < 1e-9 {
                for delta in deltas {
                    ts.extend([te - delta, te + delta]);
                }
            }
        }
    }
    ts.retain(|t| (0.0..=1.0).contains(t));
    ts.sort_by(f64::total_cmp);
    ts
}

/// The boundary stretches along candidate `ci` (planar length at most `length`).
fn stretches_along(chain: &Chain, curves: &[Candidate], ci: usize, length: f64, contains: Membership) -> Vec<Stretch> {
    if length < 1e-9 {
        return Vec::new();
    }
    let curve = &curves[ci];
    let mut out = Vec::new();
    let mut run_start: Option<f64> = None;
    let mut prev_side = Side::Neither;
    let mut prev_t = 0.0;
    for (i, &t) in sample_parameters(curves, curve, length).iter().enumerate() {
        let side = side_of(chain, curve, t, contains);
        let changed = i > 0 && side != prev_side;
        let at = if changed { junction(chain, curve, contains, prev_t, t, prev_side) } else { 0.0 };
        if i == 0 || changed {
            if let Some(start) = run_start.take() {
                out.push(Stretch::oriented(ci, start, at, prev_side));
            }
            if side != Side::Neither {
                run_start = Some(at);
            }
        }
        prev_side = side;
        prev_t = t;
    }
    if let Some(start) = run_start {
        out.push(Stretch::oriented(ci, start, 1.0, prev_side));
    }
    out
}

/// Where between parameters `lo` (classified `side_at_lo`) and `hi` (classified otherwise) the
/// side test changes its answer, by bisection.
fn junction(chain: &Chain, curve: &Candidate, contains: Membership, mut lo: f64, mut hi: f64, side_at_lo: Side) -> f64 {
    for _ in 0..JUNCTION_STEPS {
        let mid = 0.5 * (lo + hi);
        if side_of(chain, curve, mid, contains) == side_at_lo { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// Moves each stretch end that lies within [`SNAP`] of the end of a candidate segment, and on
/// that end's joint line, onto it: where two candidate curves touch tangentially (an arc about
/// M meets the edge it is extremal on, or two edges meet at a corner) the side test cannot place
/// the junction closer than about √(side step × radius), and the exact junction is that end.
fn snap_to_segment_ends(chain: &Chain, curves: &[Candidate], stretches: &mut [Stretch]) {
    let ends: Vec<(JointAngles, Point2<f64>)> =
        curves.iter().filter_map(Candidate::joint).flat_map(|s| [s.start, s.end]).map(|q| (q, chain.tip(&q))).collect();
    for stretch in stretches {
        let Candidate::Joint(seg) = &curves[stretch.curve] else { continue };
        for t in [&mut stretch.t0, &mut stretch.t1] {
            if let Some(snapped) = nearest_segment_end(chain, seg, *t, &ends) {
                *t = snapped;
            }
        }
    }
}

/// The parameter on `seg`, nearest to `t`, of a segment end from `ends` (pose and tip) that
/// lies on `seg` within [`SNAP`] of its tip at `t`.
fn nearest_segment_end(chain: &Chain, seg: &JointSegment, t: f64, ends: &[(JointAngles, Point2<f64>)]) -> Option<f64> {
    let tip = chain.tip(&seg.at(t));
    let mut best: Option<f64> = None;
    for (q, p) in ends {
        if (p - tip).norm() < SNAP {
            let te = seg.project(q);
            let closer = best.is_none_or(|b| (te - t).abs() < (b - t).abs());
            if (-1e-9..=1.0 + 1e-9).contains(&te) && (seg.at(te) - q).norm() < 1e-9 && closer {
                best = Some(te.clamp(0.0, 1.0));
            }
        }
    }
    best
}

/// A stretch of boundary as drawn: vertices on the exact curve, and its share of the area.
struct Polyline {
    points: Vec<Point2<f64>>,
    /// ½∮(x dy − y dx) along the exact curve (mm²).
    green: f64,
}

impl Polyline {
    /// `curve` (planar length at most `length`) from t0 to t1, vertices at most
    /// [`VERTEX_SPACING`] apart; the share of Green's theorem, ½∫(x dy − y dx), by 3-point
    /// Gauss–Legendre on each step between vertices.
    fn along(chain: &Chain, curve: &Candidate, length: f64, t0: f64, t1: f64) -> Polyline {
        let nodes = [(-(0.6f64).sqrt(), 5.0 / 9.0), (0.0, 8.0 / 9.0), ((0.6f64).sqrt(), 5.0 / 9.0)];
        let span = t1 - t0;
        let n = ((length * span.abs() / VERTEX_SPACING).ceil() as usize).clamp(1, MAX_SAMPLES);
        let mut points = Vec::with_capacity(n + 1);
        let mut green = 0.0;
        for i in 0..=n {
            let t = t0 + span * i as f64 / n as f64;
            points.push(curve.tip(chain, t));
            if i < n {
                let half = 0.5 * span / n as f64;
                let mid = t + half;
                for (x, weight) in nodes {
                    let (p, v) = curve.tip_velocity(chain, mid + half * x);
                    green += 0.5 * weight * half * (p.x * v.y - p.y * v.x);
                }
            }
        }
        Polyline { points, green }
    }

    /// Length of the polygon (mm).
    fn perimeter(&self) -> f64 {
        self.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum::<f64>()
    }

    fn first(&self) -> Option<Point2<f64>> {
        self.points.first().copied()
    }
}

/// Finds the candidate curve that bridges a gap between two stretches: a boundary stretch
/// shorter than the classification spacing, between two crossings, can be missed by the
/// samples; it then shows as a gap, and the curve that passes through both of its ends is it.
struct Bridges<'a> {
    chain: &'a Chain,
    curves: &'a [Candidate],
    lengths: &'a [f64],
    /// Each curve sampled every [`COARSE_SPACING`] (at most): a curve passes within
    /// [`BRIDGE`] of a point only if one of its samples lies within half a spacing (plus
    /// [`BRIDGE`]) of it, so the fine search runs only on the few curves near a gap.
    coarse: Vec<Vec<Point2<f64>>>,
}

impl<'a> Bridges<'a> {
    fn new(chain: &'a Chain, curves: &'a [Candidate], lengths: &'a [f64]) -> Bridges<'a> {
        let coarse = curves
            .iter()
            .zip(lengths)
            .map(|(curve, &length)| {
                let n = ((length / COARSE_SPACING).ceil() as usize).clamp(1, MAX_SAMPLES);
                (0..=n).map(|i| curve.tip(chain, i as f64 / n as f64)).collect()
            })
            .collect();
        Bridges { chain, curves, lengths, coarse }
    }

    /// Whether curve `ci` may pass within [`BRIDGE`] of `p`.
    fn passes_near(&self, ci: usize, p: Point2<f64>) -> bool {
        self.coarse[ci].iter().any(|c| (c - p).norm() <= 0.26 + BRIDGE)
    }

    /// The parameter of curve `ci` nearest to `target`, and the distance there: the best of
    /// samples 0.02 mm apart, refined by ternary search.
    fn nearest_t(&self, ci: usize, target: Point2<f64>) -> (f64, f64) {
        let curve = &self.curves[ci];
        let n = ((self.lengths[ci] / 0.02).ceil() as usize).clamp(50, MAX_SAMPLES);
        let dist = |t: f64| (curve.tip(self.chain, t) - target).norm();
        let best = (0..=n).map(|i| i as f64 / n as f64).min_by(|a, b| dist(*a).total_cmp(&dist(*b))).unwrap_or(0.0);
        let (mut a, mut b) = ((best - 1.0 / n as f64).max(0.0), (best + 1.0 / n as f64).min(1.0));
        for _ in 0..80 {
            let (m1, m2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
            if dist(m1) < dist(m2) { b = m2 } else { a = m1 }
        }
        let t = 0.5 * (a + b);
        (t, dist(t))
    }

    /// A curve through `from` and `to` (within [`BRIDGE`]) whose piece between them is about as
    /// long as the gap: the curve's index and the parameters at the two ends.
    fn find(&self, from: Point2<f64>, to: Point2<f64>) -> Option<(usize, f64, f64)> {
        (0..self.curves.len())
            .filter(|&ci| self.lengths[ci] > 1e-9 && self.passes_near(ci, from) && self.passes_near(ci, to))
            .find_map(|ci| {
                let (t0, d0) = self.nearest_t(ci, from);
                if d0 > BRIDGE {
                    return None;
                }
                let (t1, d1) = self.nearest_t(ci, to);
                // The bridge must be about as long as the gap, not a detour along the curve.
                let detour = self.lengths[ci] * (t1 - t0).abs() > 3.0 * (to - from).norm() + 1e-3;
                (d1 <= BRIDGE && !detour).then_some((ci, t0, t1))
            })
    }
}

/// A boundary loop being put together, stretch after stretch.
struct OpenLoop {
    /// Where the loop started (its first stretch's first vertex).
    start: Point2<f64>,
    points: Vec<Point2<f64>>,
    arcs: Vec<BoundaryArc>,
    /// Green's theorem so far (mm²).
    green: f64,
    /// Polygon length so far (mm).
    perimeter: f64,
    /// The largest jump so far from one stretch's end to the next one's start (mm).
    gap: f64,
}

/// What follows the end of an open loop.
enum Next {
    /// The unused stretch whose start is nearest, `distance` away.
    Stretch { index: usize, start: Point2<f64>, distance: f64 },
    /// Nothing nearer than the loop's own start, `distance` away: the loop closes.
    Close { distance: f64 },
}

impl Next {
    fn distance(&self) -> f64 {
        match self {
            Next::Stretch { distance, .. } | Next::Close { distance } => *distance,
        }
    }
}

impl OpenLoop {
    fn new(start: Point2<f64>) -> OpenLoop {
        OpenLoop { start, points: Vec::new(), arcs: Vec::new(), green: 0.0, perimeter: 0.0, gap: 0.0 }
    }

    /// Appends `line`, the piece of candidate `ci` (`curve`) from t0 to t1, as a named arc.
    fn append(&mut self, line: &Polyline, curve: &Candidate, ci: usize, t0: f64, t1: f64) {
        self.green += line.green;
        self.perimeter += line.perimeter();
        let first = self.points.len();
        self.points.extend_from_slice(&line.points);
        self.arcs.push(BoundaryArc {
            roles: curve.roles(),
            q_start: curve.pose(t0),
            q_end: curve.pose(t1),
            first,
            last: self.points.len().saturating_sub(1),
            candidate: ci,
        });
    }

    fn end(&self) -> Point2<f64> {
        self.points.last().copied().unwrap_or(self.start)
    }

    /// The nearest start of an unused stretch, if it is nearer than the loop's own start.
    fn next(&self, lines: &[Polyline], used: &[bool]) -> Next {
        let end = self.end();
        let close = (self.start - end).norm();
        let nearest = (0..lines.len())
            .filter(|&j| !used[j])
            .map(|j| (j, (lines[j].first().unwrap_or(end) - end).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1));
        match nearest {
            Some((index, distance)) if distance < close => {
                Next::Stretch { index, start: lines[index].first().unwrap_or(end), distance }
            }
            _ => Next::Close { distance: close },
        }
    }
}

/// Joins the stretches (drawn as `lines`) end to start into closed loops.
fn chain_into_loops(
    chain: &Chain,
    curves: &[Candidate],
    stretches: &[Stretch],
    lines: &[Polyline],
    bridges: &Bridges,
) -> Region {
    let mut used = vec![false; lines.len()];
    let mut loops = Vec::new();
    let mut area = 0.0;
    let mut closure_gap: f64 = 0.0;
    while let Some(first) = used.iter().position(|u| !u) {
        let mut open = OpenLoop::new(lines[first].first().unwrap_or_else(Point2::origin));
        let mut current = first;
        loop {
            used[current] = true;
            let s = &stretches[current];
            open.append(&lines[current], &curves[s.curve], s.curve, s.t0, s.t1);
            let mut next = open.next(lines, &used);
            let target = match next {
                Next::Stretch { start, .. } => start,
                Next::Close { .. } => open.start,
            };
            if next.distance() > GAP
                && let Some((ci, t0, t1)) = bridges.find(open.end(), target)
            {
                let bridge = Polyline::along(chain, &curves[ci], bridges.lengths[ci], t0, t1);
                open.append(&bridge, &curves[ci], ci, t0, t1);
                next = open.next(lines, &used);
            }
            open.gap = open.gap.max(next.distance());
            match next {
                Next::Stretch { index, .. } => current = index,
                Next::Close { .. } => break,
            }
        }
        // A sliver where two candidate curves touch tangentially (they are closer than the side
        // step over a short stretch) is not part of the boundary.
        if open.perimeter < SLIVER || shoelace(&open.points).abs() < SLIVER_AREA {
            continue;
        }
        closure_gap = closure_gap.max(open.gap);
        area += open.green;
        let hole = shoelace(&open.points) < 0.0;
        loops.push(BoundaryLoop { points: open.points, arcs: open.arcs, hole });
    }
    Region { loops, area, closure_gap }
}
