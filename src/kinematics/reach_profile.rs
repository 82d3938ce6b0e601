//! The coupled finger's squared reach g(θP) = |w(θP)|², split into monotone pieces once per chain.
//!
//! None of the split of [`SubChain::monotone_runs`] depends on a target. So a chain prepares it
//! once (a few microseconds) and keeps a [`ReachProfile`]: the monotone pieces of g and the
//! critical cells, with g, g′ and g″ at about twenty nodes along the pieces, and the inner and
//! outer radii. The roots of g = r² for any r then only need the pieces whose ends straddle
//! r², the two nodes between which the sign changes, and a root polished from the quintic
//! Hermite interpolant through them ([`SubChain::root_between`]). A chain whose g turns too
//! often to fit the profile (θP limits of many turns) has none, and is solved by
//! [`SubChain::roots_by_cells`] instead.

use std::fmt;

use super::joint_limit::JointLimit;
use super::roots::bisect;
use super::sub_chain::{GExtremes, Node, POLISH_WIDTH, SubChain, SubPose};

/// Most pieces (monotone stretches of g and tiny critical cells) a reach profile holds.
const PROFILE_PIECES: usize = 8;
/// Most nodes (θP with g and g′) a reach profile holds.
const PROFILE_NODES: usize = 24;

/// A stretch of θP between two nodes: either g is strictly monotone on it (then every node
/// in between is a sample for the first guesses), or it is a critical cell narrower than
/// [`CRITICAL_CELL`](crate::sub_chain::CRITICAL_CELL) around a turning point of g (then `mid_g`
/// is g at its midpoint).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    first: u8,
    last: u8,
    critical: bool,
    mid_g: f64,
}

impl Piece {
    /// The index of the piece's first node in [`ReachProfile::nodes`].
    pub fn first(&self) -> usize {
        usize::from(self.first)
    }

    /// The index of the piece's last node in [`ReachProfile::nodes`].
    pub fn last(&self) -> usize {
        usize::from(self.last)
    }

    /// Whether the piece is a critical cell around a turning point of g.
    pub fn is_critical(&self) -> bool {
        self.critical
    }
}

/// The coupled finger's squared reach g(θP) = |w(θP)|² over the θP limit, prepared once per
/// chain: where g turns (the runs of [`SubChain::monotone_runs`]), samples of g and g′ along
/// each monotone piece, and the inner and outer radii.
///
/// None of it depends on the target, so a solve only looks up the pieces whose ends straddle
/// |p|², and polishes one root in each.
#[derive(Clone, Copy, PartialEq)]
pub struct ReachProfile {
    sub: SubChain,
    unit: f64,
    tp_limit: JointLimit,
    nodes: [Node; PROFILE_NODES],
    node_count: u8,
    pieces: [Piece; PROFILE_PIECES],
    piece_count: u8,
    /// r_min (mm) and the joint whose limit holds it.
    inner: (f64, Option<&'static str>),
    /// r_max (mm) and the joint whose limit holds it.
    outer: (f64, Option<&'static str>),
}

impl fmt::Debug for ReachProfile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ReachProfile")
            .field("pieces", &self.piece_count)
            .field("nodes", &self.node_count)
            .field("r_min", &self.inner)
            .field("r_max", &self.outer)
            .finish()
    }
}

impl ReachProfile {
    /// The profile of the sub-chain of phalanx lengths `lengths` and coupling ratio `k` over
    /// the θP interval `tp_limit` (the PIP limit narrowed by the DIP's, see
    /// [`Chain::variable_limits`](crate::Chain::variable_limits)) of a PIP joint limited to
    /// `pip`; None when g turns too often over the interval to fit (its solves then split the
    /// interval each time).
    pub fn new(lengths: &[f64], k: f64, tp_limit: JointLimit, pip: JointLimit) -> Option<ReachProfile> {
        let (sub, unit) = SubChain::of(lengths, k);
        let runs = sub.monotone_runs(tp_limit.min, tp_limit.max, PROFILE_PIECES)?;
        // Share the nodes among the monotone pieces by their widths.
        let monotone_width: f64 = runs.iter().filter(|r| !r.critical).map(|r| r.end - r.start).sum();
        let spare = PROFILE_NODES.checked_sub(1 + runs.len()).filter(|&n| n > 0)? as f64;
        let spacing = monotone_width / spare;
        let zero = Node { tp: 0.0, g: 0.0, dg: 0.0, d2g: 0.0 };
        let mut profile = ReachProfile {
            sub,
            unit,
            tp_limit,
            nodes: [zero; PROFILE_NODES],
            node_count: 0,
            pieces: [Piece { first: 0, last: 0, critical: false, mid_g: 0.0 }; PROFILE_PIECES],
            piece_count: 0,
            inner: (0.0, None),
            outer: (0.0, None),
        };
        let mut count = 0usize;
        let mut add = |nodes: &mut [Node; PROFILE_NODES], n: Node| -> Option<u8> {
            *nodes.get_mut(count)? = n;
            count += 1;
            u8::try_from(count - 1).ok()
        };
        let mut first_node = None;
        for (i, run) in runs.iter().enumerate() {
            let (a, b, critical) = (run.start, run.end, run.critical);
            // Pieces tile the limit: a piece's first node is the previous piece's last.
            let first = match first_node {
                Some(f) => f,
                None => add(&mut profile.nodes, sub.node(a))?,
            };
            let intervals = if critical || spacing.is_nan() || spacing <= 0.0 {
                1
            } else {
                (((b - a) / spacing).ceil() as usize).clamp(1, PROFILE_NODES)
            };
            for j in 1..intervals {
                add(&mut profile.nodes, sub.node(a + (b - a) * j as f64 / intervals as f64))?;
            }
            let last = add(&mut profile.nodes, sub.node(b))?;
            first_node = Some(last);
            let mid_g = if critical { sub.at(0.5 * (a + b)).g } else { 0.0 };
            *profile.pieces.get_mut(i)? = Piece { first, last, critical, mid_g };
        }
        profile.node_count = u8::try_from(count).ok()?;
        profile.piece_count = u8::try_from(runs.len()).ok()?;
        let mut extremes = GExtremes::NONE;
        for piece in profile.pieces() {
            let (a, b) = (profile.nodes[piece.first()], profile.nodes[piece.last()]);
            extremes.note(a.tp, a.g);
            if piece.critical {
                extremes.note(0.5 * (a.tp + b.tp), piece.mid_g);
            }
            extremes.note(b.tp, b.g);
        }
        let (g_min, g_max) = (extremes.min, extremes.max);
        profile.inner = (unit * g_min.0.max(0.0).sqrt(), sub.extreme_held_by(g_min.1, tp_limit, pip));
        profile.outer = (unit * g_max.0.max(0.0).sqrt(), sub.extreme_held_by(g_max.1, tp_limit, pip));
        Some(profile)
    }

    /// The sub-chain profiled.
    pub fn sub_chain(&self) -> &SubChain {
        &self.sub
    }

    /// The unit of the sub-chain's lengths: the longest phalanx (mm).
    pub fn unit(&self) -> f64 {
        self.unit
    }

    /// The smallest distance from M the tip reaches, r_min (mm), and the joint whose limit
    /// holds it (None when it is the sub-chain's own extreme).
    pub fn inner(&self) -> (f64, Option<&'static str>) {
        self.inner
    }

    /// The largest distance from M the tip reaches, r_max (mm), and the joint whose limit
    /// holds it.
    pub fn outer(&self) -> (f64, Option<&'static str>) {
        self.outer
    }

    /// The pieces, left to right; they tile the θP interval.
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces[..usize::from(self.piece_count)]
    }

    /// The nodes, left to right.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes[..usize::from(self.node_count)]
    }

    /// Hands every θP of the interval with g(θP) = `r2` (in units of the longest phalanx,
    /// squared) to `root`, sorted, without duplicates, put onto the interval, each with the
    /// sub-chain there, until `root` returns false. The same roots, by the same rules, as
    /// [`SubChain::roots_by_cells`].
    pub fn roots(&self, r2: f64, mut root: impl FnMut(SubPose) -> bool) {
        let sub = &self.sub;
        let tangency = sub.tangency();
        let bound = sub.second_derivative_bound();
        let nodes = self.nodes();
        // The roots arrive sorted by θP: the lower end of the limit, then piece by piece left
        // to right, then the upper end. Near a tangency rounding noise can split one root into
        // several, a few 10⁻⁸ rad apart: a root with g − r² within rounding between it and
        // the previous one kept is the same root.
        let mut kept: Option<f64> = None;
        // `found` says whether to go on.
        let mut found = |tp: f64, pose: Option<SubPose>| {
            if let Some(before) = kept
                && sub.same_root(tp, before, r2)
            {
                return true;
            }
            kept = Some(tp);
            let tp = self.tp_limit.clamp(tp);
            root(match pose {
                Some(pose) if pose.tp == tp => pose,
                _ => sub.at(tp),
            })
        };
        // Each root lies in exactly one piece where the sign of g − r² changes (a zero
        // counts as positive); a tangency (no sign change) can only sit in a critical cell or
        // at an end of the θP limit, where it is accepted within rounding.
        if let Some(end) = nodes.first()
            && (end.g - r2).abs() <= tangency
            && !found(end.tp, None)
        {
            return;
        }
        for piece in self.pieces() {
            let (first, last) = (piece.first(), piece.last());
            let (Some(a), Some(b)) = (nodes.get(first), nodes.get(last)) else { continue };
            let (fa, fb) = (a.g - r2, b.g - r2);
            let go_on = if (fa < 0.0) != (fb < 0.0) {
                if piece.critical {
                    found(bisect(|tp| sub.at(tp).g - r2, a.tp, b.tp, fa, fb, POLISH_WIDTH), None)
                } else {
                    // The two neighbouring nodes between which the sign changes, by bisection
                    // of the node list (g − r² keeps the sign of `fa` at `lo`, not at `hi`).
                    let (mut lo, mut hi) = (first, last);
                    while hi - lo > 1 {
                        let mid = (lo + hi) / 2;
                        if (nodes[mid].g - r2 < 0.0) == (fa < 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    let pose = sub.root_between(&nodes[lo], &nodes[hi], r2, bound);
                    found(pose.tp, Some(pose))
                }
            } else if piece.critical && (piece.mid_g - r2).abs() <= tangency {
                found(0.5 * (a.tp + b.tp), None)
            } else {
                true
            };
            if !go_on {
                return;
            }
        }
        if let Some(end) = nodes.last()
            && (end.g - r2).abs() <= tangency
        {
            found(end.tp, None);
        }
    }
}
