//! The finger and its ghosts: the labelled joints of a pose, each with its depth inside the wall.

use crate::analysis::penetration::penetrations;
use crate::kinematics::{Chain, JointAngles, point_letters};

use super::placement::label_directions;
use super::text::depth_text;

/// A labelled point of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// "M", "P", "D" or "E" (the thumb: "M", "I", "E"; see [`point_letters`]).
    pub label: &'static str,
    /// Position in mm.
    pub at: [f64; 2],
    /// The unit direction its label goes in, away from the phalanges that meet here (see
    /// [`label_directions`]), so that no label sits on a link, on the tip's target or on the palm.
    pub outward: [f64; 2],
    /// How far the joint lies inside the wall (mm below the wall line), when it does: the
    /// canvas draws it in the warning colour with this depth beside it.
    pub depth: Option<f64>,
}

impl Joint {
    /// The canvas's warning beside a joint inside the wall, e.g. "D 6.1 mm inside"; None when
    /// the joint is not inside.
    pub fn inside_label(&self) -> Option<String> {
        self.depth.map(|d| format!("{} {} mm inside", self.label, depth_text(d, 1)))
    }
}

/// How many earlier poses are drawn as ghosts at most (the report's figures 9–14 show six).
pub const MAX_GHOSTS: usize = 8;

/// The joints of pose `q`, labelled, each with its depth inside the wall y = `wall_y` (the
/// core's [`penetrations`], so the canvas flags exactly what the solid wall counts as inside).
pub(super) fn labelled(chain: &Chain, q: &JointAngles, wall_y: f64) -> Vec<Joint> {
    let labels = point_letters(chain.joint_count());
    let points: Vec<[f64; 2]> = chain.pose(q).points.iter().map(|p| [p.x, p.y]).collect();
    let outward = label_directions(&points);
    let inside = penetrations(chain, q, wall_y);
    points
        .iter()
        .zip(labels)
        .zip(outward)
        .map(|((&at, &label), outward)| {
            let depth = inside.iter().find(|p| p.joint == label).map(|p| p.depth);
            Joint { label, at, outward, depth }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};
    use crate::scene::{Scene, inside_wall, inside_wall_readout, solid_wall_description};
    use crate::state::AppState;

    /// The joints of a pose by forward kinematics written out here (not the crate's): M, then
    /// each joint after the links along their absolute angles.
    fn joints_by_hand(lengths: &[f64], q: &[f64]) -> Vec<[f64; 2]> {
        let (mut phi, mut p) = (0.0, [0.0, 0.0]);
        let mut out = vec![p];
        for (l, a) in lengths.iter().zip(q) {
            phi += a;
            p = [p[0] + l * phi.cos(), p[1] + l * phi.sin()];
            out.push(p);
        }
        out
    }

    /// Checks every joint's flag against the hand-computed pose: a depth h − y exactly when y < h.
    fn assert_flags(joints: &[Joint], lengths: &[f64], q: &[f64], h: f64, what: &str) {
        let by_hand = joints_by_hand(lengths, q);
        assert_eq!(joints.len(), by_hand.len());
        for (j, p) in joints.iter().zip(&by_hand) {
            match j.depth {
                Some(d) => {
                    assert!(p[1] < h, "{what}: {} at y = {} is flagged but not inside", j.label, p[1]);
                    assert!((d - (h - p[1])).abs() < 1e-9, "{what}: {} depth {d} vs {}", j.label, h - p[1]);
                }
                None => assert!(p[1] >= h - 1e-9, "{what}: {} at y = {} is inside but not flagged", j.label, p[1]),
            }
        }
    }

    /// The report's run (1) ends with D about 6 mm inside the wall y = −18: the scene flags D
    /// (and no other joint) with its depth h − y_D, y_D = L1 sin θM + L2 sin(θM + θP), and
    /// every ghost's joints likewise; a pose held above the wall has no flag at all.
    #[test]
    fn a_joint_inside_the_wall_is_flagged_with_its_depth_and_a_clean_pose_has_none() {
        let state = AppState::default();
        let solution = state.solution().expect("solved");
        let last = solution.trace.last().expect("a trace");
        let lengths = state.chain().lengths();
        let (tm, tp) = (last.q[0], last.q[1]);
        let h = state.wall_y();
        let y_d = lengths[0] * tm.sin() + lengths[1] * (tm + tp).sin();
        assert!((h - y_d - 6.1).abs() < 0.1, "the report's D is about 6 mm inside: {}", h - y_d);
        let scene = Scene::of_state(&state, false);
        let flagged: Vec<(&str, f64)> = scene.joints.iter().filter_map(|j| j.depth.map(|d| (j.label, d))).collect();
        assert_eq!(flagged.len(), 1, "{flagged:?}");
        assert_eq!(flagged[0].0, "D");
        assert!((flagged[0].1 - (h - y_d)).abs() < 1e-9, "{} vs {}", flagged[0].1, h - y_d);
        assert_eq!(scene.joints[2].inside_label().as_deref(), Some("D 6.1 mm inside"));
        assert_eq!(scene.joints[1].inside_label(), None);
        assert_flags(&scene.joints, lengths, last.q.as_slice(), h, "pose shown");
        // The ghosts: every earlier iteration, flagged joint by joint.
        assert_eq!(scene.ghosts.len(), solution.trace.len() - 1);
        for (i, (ghost, it)) in scene.ghosts.iter().zip(&solution.trace).enumerate() {
            assert_flags(ghost, lengths, it.q.as_slice(), h, &format!("ghost {i}"));
        }
        assert!(scene.ghosts.iter().flatten().any(|j| j.depth.is_some()), "some earlier iterate is inside too");
        // Stepping back to iteration 0 (the straight finger at −30°): the shown pose is the start's.
        let mut start = state.clone();
        start.apply(crate::state::Action::ShowIteration(0));
        let scene0 = Scene::of_state(&start, false);
        assert_flags(&scene0.joints, lengths, solution.trace[0].q.as_slice(), h, "iteration 0");
        // A pose held above the wall, on every finger: nothing is flagged.
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            let q = crate::kinematics::JointAngles::new(0.2, -0.3, -0.2);
            let clean = Scene::new(&chain, &q, -18.0, None, None);
            assert!(clean.joints.iter().all(|j| j.depth.is_none() && j.inside_label().is_none()), "{finger:?}");
        }
        // The readout and the words for screen readers say the same.
        assert_eq!(inside_wall_readout(&state), format!("D {:.3} mm", h - y_d));
        assert!(
            solid_wall_description(&state).starts_with("Warning: D is 6.1 mm inside the wall."),
            "{}",
            solid_wall_description(&state)
        );
        let mut lifted = state.clone();
        lifted.apply(crate::state::Action::SetTarget([40.0, 10.0]));
        if inside_wall(&lifted).is_empty() {
            assert_eq!(inside_wall_readout(&lifted), "");
            assert!(solid_wall_description(&lifted).starts_with("No joint is inside the wall."));
        }
    }
}
