//! Where the canvas's labels go: the joint labels' directions, and every label placed clear of
//! the links, the marks and each other, in the plot.

/// Unit vector from `from` towards `to`; `None` when they coincide.
fn unit(from: [f64; 2], to: [f64; 2]) -> Option<[f64; 2]> {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let n = dx.hypot(dy);
    (n > 1e-12 && n.is_finite()).then(|| [dx / n, dy / n])
}

/// Where each joint's label goes, for the chain's points M … E: at a joint, along the bisector of
/// the outer angle between the two phalanges that meet there (the palm, along −x, counts as the
/// link before M); at the tip E, straight on along the distal phalanx, beyond the fingertip and
/// whatever target it touches. Where the two links are in line, the label goes to their left
/// (the dorsal side of a straight finger).
pub fn label_directions(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let up = [0.0, 1.0];
    (0..points.len())
        .map(|i| {
            let back = if i == 0 { Some([-1.0, 0.0]) } else { unit(points[i], points[i - 1]) };
            let Some(ahead) = points.get(i + 1).and_then(|&next| unit(points[i], next)) else {
                // The tip: on along the last link.
                return back.map_or(up, |b| [-b[0], -b[1]]);
            };
            let Some(back) = back else { return [-ahead[1], ahead[0]] };
            // The outer bisector points away from the sum of the two link directions; when the
            // links are in line (a zero sum), to the left of the link ahead.
            let sum = [back[0] + ahead[0], back[1] + ahead[1]];
            unit(sum, [0.0, 0.0]).unwrap_or([-ahead[1], ahead[0]])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};
    use crate::scene::Scene;

    fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
        a[0] * b[0] + a[1] * b[1]
    }

    /// The labels point away from the links: at a bent joint the direction makes an obtuse angle
    /// with both links (equal angles: the bisector), at the tip it continues the last link.
    #[test]
    fn labels_point_away_from_the_links_that_meet_at_their_joint() {
        let mut rng = crate::kinematics::SplitMix64::new(5);
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            for _ in 0..200 {
                let q = crate::kinematics::JointAngles::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-2.0, 0.0),
                    rng.uniform(-2.0, 0.0),
                );
                let scene = Scene::new(&chain, &q, -18.0, None, None);
                let at: Vec<[f64; 2]> = scene.joints.iter().map(|j| j.at).collect();
                for (i, joint) in scene.joints.iter().enumerate() {
                    let d = joint.outward;
                    assert!((d[0].hypot(d[1]) - 1.0).abs() < 1e-12, "unit length");
                    let link = |a: [f64; 2], b: [f64; 2]| {
                        let n = (b[0] - a[0]).hypot(b[1] - a[1]);
                        [(b[0] - a[0]) / n, (b[1] - a[1]) / n]
                    };
                    let back = if i == 0 { [-1.0, 0.0] } else { link(joint.at, at[i - 1]) };
                    if i + 1 == at.len() {
                        assert!(dot(d, back) < -1.0 + 1e-12, "the tip's label continues the distal phalanx");
                        continue;
                    }
                    let ahead = link(joint.at, at[i + 1]);
                    let (cb, ca) = (dot(d, back), dot(d, ahead));
                    assert!(cb <= 1e-12 && ca <= 1e-12, "{finger:?} {i}: away from both links ({cb}, {ca})");
                    assert!((cb - ca).abs() < 1e-9, "the bisector: equal angles with both links");
                }
            }
        }
        // A straight finger: every label to the left of the links (up), the tip's straight on.
        let points = [[0.0, 0.0], [40.0, 0.0], [65.0, 0.0], [85.0, 0.0]];
        assert_eq!(label_directions(&points), vec![[0.0, 1.0], [0.0, 1.0], [0.0, 1.0], [1.0, 0.0]]);
    }
}
