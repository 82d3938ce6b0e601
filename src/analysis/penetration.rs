//! Which joints of a pose lie inside the wall y < h, and how deep: the object O = {y ≤ h} the
//! finger touches. A pose is *clean* when none does (P, D and the tip E on or above the wall
//! line; the thumb: its IP joint and the tip).

use crate::kinematics::{Chain, InputError, JointAngles};

/// How far below the wall line a joint may be and still count as on it (mm): rounding only.
pub const ON_WALL: f64 = 1e-9;

/// Checks a wall line y = h: finite, and below the MCP joint M (h < 0), which the finger is
/// fixed to. A wall at or above M would hold M itself inside the object.
pub fn check_wall_line(h: f64) -> Result<(), InputError> {
    if !h.is_finite() {
        Err(crate::kinematics::WallError::Height { value: h }.into())
    } else if h >= 0.0 {
        Err(crate::kinematics::WallError::AboveBase { value: h }.into())
    } else {
        Ok(())
    }
}

/// A joint inside the wall.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Penetration {
    /// The joint's label on the canvas: "P", "D" or "E" (the thumb: "I" or "E").
    pub joint: &'static str,
    /// How far below the wall line it is (mm, > 0).
    pub depth: f64,
}

/// The canvas labels of the joints that can enter the wall: every point after M.
fn labels(chain: &Chain) -> &'static [&'static str] {
    if chain.joint_count() == 2 { &["I", "E"] } else { &["P", "D", "E"] }
}

/// Every joint of pose `q` below the wall line y = `h` (by more than [`ON_WALL`]), palm first.
///
/// ```
/// use finger_ik::analysis::penetration::penetrations;
/// use finger_ik::kinematics::{Chain, JointAngles};
/// let index = Chain::report_index();
/// // Straight down: P at y = −39.8, D at −62.2, E at −78.
/// let down = penetrations(&index, &JointAngles::new(-std::f64::consts::FRAC_PI_2, 0.0, 0.0), -18.0);
/// assert_eq!(down.iter().map(|p| p.joint).collect::<Vec<_>>(), ["P", "D", "E"]);
/// assert!((down[0].depth - 21.8).abs() < 1e-9);
/// ```
pub fn penetrations(chain: &Chain, q: &JointAngles, h: f64) -> Vec<Penetration> {
    chain
        .pose(q)
        .points
        .iter()
        .skip(1)
        .zip(labels(chain))
        .filter(|(p, _)| p.y < h - ON_WALL)
        .map(|(p, &joint)| Penetration { joint, depth: h - p.y })
        .collect()
}

/// Whether no joint of `q` is inside the wall y < `h` (allowing [`ON_WALL`]).
pub fn is_clean(chain: &Chain, q: &JointAngles, h: f64) -> bool {
    chain.pose(q).points.iter().all(|p| p.y >= h - ON_WALL)
}

/// For each joint that enters the wall in any of the poses `qs`, its largest depth (mm), palm first.
pub fn deepest_along<'a>(chain: &Chain, qs: impl Iterator<Item = &'a JointAngles>, wall_y: f64) -> Vec<Penetration> {
    let mut deepest: Vec<Penetration> = Vec::new();
    for q in qs {
        for p in penetrations(chain, q, wall_y) {
            match deepest.iter_mut().find(|d| d.joint == p.joint) {
                Some(d) => d.depth = d.depth.max(p.depth),
                None => deepest.push(p),
            }
        }
    }
    let order = |j: &str| ["P", "D", "I", "E"].iter().position(|k| *k == j);
    deepest.sort_by_key(|p| order(p.joint));
    deepest
}
