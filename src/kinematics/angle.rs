//! Angles modulo a full turn: which of a + 2πn fit a joint limit, and reducing an angle's turns.
//!
//! A hinge at angle a is in the same place at a + 2πn for every whole n, so an angle found by
//! geometry (an atan2, a law of cosines) is one *representative*; whether the joint can take it
//! depends on whether some representative lies inside the joint's limit.

use std::f64::consts::{PI, TAU};

use super::joint_limit::JointLimit;

/// At most this many 2π-equivalent angles of one joint are kept (limits wider than 2π).
pub const MAX_TURNS: usize = 4;

/// Up to [`MAX_TURNS`] angles of one joint (its 2π-equivalent representatives inside a
/// limit), held inline so that listing them allocates nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Representatives {
    angles: [f64; MAX_TURNS],
    len: usize,
}

impl Representatives {
    /// No angle.
    pub const NONE: Self = Self { angles: [0.0; MAX_TURNS], len: 0 };

    /// The one angle `angle`.
    pub fn one(angle: f64) -> Self {
        let mut r = Self::NONE;
        r.push(angle);
        r
    }

    /// Adds `angle` (ignored once [`MAX_TURNS`] are held).
    pub fn push(&mut self, angle: f64) {
        if let Some(slot) = self.angles.get_mut(self.len) {
            *slot = angle;
            self.len += 1;
        }
    }

    /// The angles held, in the order pushed.
    pub fn as_slice(&self) -> &[f64] {
        &self.angles[..self.len]
    }

    /// How many angles are held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no angle is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// The representatives a + 2πn of `angle` inside `limit` (widened by `slack` either side, and
/// each then put onto the limit), lowest first; or, when there is none, how far outside the
/// limit the nearest representative is (rad, > 0).
///
/// ```
/// use finger_ik_kinematics::JointLimit;
/// use finger_ik_kinematics::angle::representatives_in;
/// use std::f64::consts::PI;
/// let mcp = JointLimit { min: -PI / 3.0, max: PI / 3.0 };
/// assert_eq!(representatives_in(0.1 + 2.0 * PI, &mcp, 0.0).map(|r| r.len()), Ok(1));
/// assert!(representatives_in(PI, &mcp, 0.0).is_err());
/// ```
pub fn representatives_in(angle: f64, limit: &JointLimit, slack: f64) -> Result<Representatives, f64> {
    let lo = limit.min - slack;
    let hi = limit.max + slack;
    let first = ((lo - angle) / TAU).ceil();
    let mut out = Representatives::NONE;
    let mut n = first;
    while out.len < MAX_TURNS {
        let a = angle + n * TAU;
        if a > hi {
            break;
        }
        out.push(limit.clamp(a));
        n += 1.0;
    }
    if out.len == 0 {
        // Below min by (min − a) mod 2π going up, or above max by (a − max) mod 2π going down.
        let up = (limit.min - angle).rem_euclid(TAU);
        let down = (angle - limit.max).rem_euclid(TAU);
        Err(up.min(down))
    } else {
        Ok(out)
    }
}

/// The representative of `angle` nearest to its limit interval, with its excess (0 when inside).
pub fn nearest_representative(angle: f64, limit: &JointLimit) -> (f64, f64) {
    let up = (limit.min - angle).rem_euclid(TAU);
    let down = (angle - limit.max).rem_euclid(TAU);
    if up <= down { (limit.min - up, up) } else { (limit.max + down, down) }
}

/// The lowest representative a + 2πn of `angle` at or above `min`.
pub fn first_at_or_above(angle: f64, min: f64) -> f64 {
    ((min - angle) / TAU).ceil() * TAU + angle
}

/// The representative of `angle` in (−π, π] (rem_euclid, exact up to one rounding).
pub fn principal_value(angle: f64) -> f64 {
    let reduced = angle.rem_euclid(TAU);
    if reduced > PI { reduced - TAU } else { reduced }
}

/// x − 2π·round(x / 2π): the signed angle difference in [−π, π].
pub fn wrap(x: f64) -> f64 {
    x - TAU * (x / TAU).round()
}

/// The representative of `angle` modulo a full turn inside [lo, hi], allowing `slack` radians.
pub fn into_range(angle: f64, lo: f64, hi: f64, slack: f64) -> Option<f64> {
    let d = (angle - lo + slack).rem_euclid(TAU) - slack;
    if d <= hi - lo + slack { Some((lo + d).clamp(lo, hi)) } else { None }
}

/// A joint range [min, max] cut to at most one turn, which reaches exactly the same directions.
pub fn one_turn(min: f64, max: f64) -> (f64, f64) {
    (min, max.min(min + TAU))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_limit_wider_than_a_turn_holds_several_representatives() {
        let wide = JointLimit { min: -PI, max: 7.0 };
        let reps = representatives_in(0.5, &wide, 0.0).expect("inside");
        assert_eq!(reps.as_slice(), &[0.5, 0.5 + TAU]);
        // Outside a narrow limit: the excess is the distance to the nearer end, modulo a turn.
        let narrow = JointLimit { min: 0.0, max: 0.5 };
        assert!((representatives_in(0.75, &narrow, 0.0).expect_err("outside") - 0.25).abs() < 1e-15);
        assert_eq!(nearest_representative(0.75, &narrow), (0.75, 0.25));
    }

    #[test]
    fn reductions_land_in_their_ranges() {
        assert!((principal_value(3.0 * PI + 0.5) - (-PI + 0.5)).abs() < 1e-12);
        assert_eq!(principal_value(PI), PI);
        assert!((wrap(TAU + 0.25) - 0.25).abs() < 1e-15);
        assert_eq!(into_range(0.25 + TAU, 0.0, 1.0, 0.0).map(|a| (a - 0.25).abs() < 1e-15), Some(true));
        assert_eq!(into_range(2.0, 0.0, 1.0, 0.0), None);
        assert_eq!(one_turn(0.0, 10.0), (0.0, TAU));
        assert_eq!(first_at_or_above(0.25, 1.0), 0.25 + TAU);
    }
}
