//! The orientation fan: the directions of the distal phalanx with which the tip reaches a point.

use nalgebra::Point2;

use crate::analysis::orientation::reachable_orientations;
use crate::kinematics::Chain;

/// The directions of the distal phalanx with which the tip reaches one point, as a fan of
/// segments ending at that point.
#[derive(Debug, Clone, PartialEq)]
pub struct Fan {
    /// The point (mm).
    pub at: [f64; 2],
    /// The reachable distal angles φ: intervals, degenerate [φ, φ] for isolated poses (rad).
    pub ranges: Vec<[f64; 2]>,
    /// Distal phalanges, DIP (or IP) joint first and the tip at `at` last (mm).
    pub segments: Vec<[[f64; 2]; 2]>,
    /// The text drawn beside the point, e.g. "φ ∈ [−80°, −20°]".
    pub label: String,
}

/// The largest gap between two drawn directions of a fan (rad): 3°.
const FAN_STEP: f64 = std::f64::consts::PI / 60.0;

impl Fan {
    /// The fan at `p` for `chain`, or `None` when the tip cannot reach `p` (or `p` is not finite).
    pub fn at(chain: &Chain, p: [f64; 2]) -> Option<Fan> {
        let o = reachable_orientations(chain, Point2::new(p[0], p[1])).ok()?;
        if o.ranges.is_empty() {
            return None;
        }
        let l3 = chain.lengths().last().copied()?;
        let mut segments = Vec::new();
        for &[a, b] in &o.ranges {
            let n = ((b - a) / FAN_STEP).ceil().clamp(0.0, 120.0) as usize;
            for i in 0..=n {
                let phi = if n == 0 { a } else { a + (b - a) * i as f64 / n as f64 };
                segments.push([[p[0] - l3 * phi.cos(), p[1] - l3 * phi.sin()], p]);
            }
        }
        let deg = |v: f64| format!("{:.0}°", v.to_degrees()).replace('-', "−");
        let label = if o.ranges.iter().all(|r| r[0] == r[1]) {
            format!("φ = {}", o.ranges.iter().map(|r| deg(r[0])).collect::<Vec<_>>().join(", "))
        } else {
            let parts: Vec<String> = o
                .ranges
                .iter()
                .map(|r| if r[0] == r[1] { deg(r[0]) } else { format!("[{}, {}]", deg(r[0]), deg(r[1])) })
                .collect();
            format!("φ ∈ {}", parts.join(" ∪ "))
        };
        Some(Fan { at: p, ranges: o.ranges, segments, label })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};

    #[test]
    fn a_fan_ends_at_its_point_with_the_distal_length_inside_the_ranges() {
        for (finger, model) in [
            (Finger::Index, Model::Free),
            (Finger::Index, Model::REPORT_COUPLED),
            (Finger::Thumb, Model::Free),
            (Finger::Little, Model::Free),
        ] {
            let chain = crate::kinematics::Chain::finger(finger, model).expect("catalogue");
            let l3 = chain.lengths().last().copied().expect("links");
            // A point the finger reaches: the tip of one of its own poses, whose φ must be in the fan.
            let q = chain.joint_angles(&chain.clamp(&crate::kinematics::Variables::new(-0.4, -0.7, -0.5)));
            let pose = chain.pose(&q);
            let tip = chain.tip(&q);
            let p = [tip.x, tip.y];
            let fan = Fan::at(&chain, p).expect("a reachable point has a fan");
            assert!(!fan.segments.is_empty());
            let inside = |phi: f64| {
                fan.ranges.iter().any(|r| {
                    (0..3).any(|k| {
                        let f = phi + (k as f64 - 1.0) * std::f64::consts::TAU;
                        f >= r[0] - 1e-7 && f <= r[1] + 1e-7
                    })
                })
            };
            assert!(inside(pose.tip_angle), "{finger:?} {model:?}: φ = {} not in {:?}", pose.tip_angle, fan.ranges);
            for [d, e] in &fan.segments {
                assert_eq!(*e, p);
                let (dx, dy) = (e[0] - d[0], e[1] - d[1]);
                assert!(((dx * dx + dy * dy).sqrt() - l3).abs() < 1e-9);
                assert!(inside(dy.atan2(dx)), "{finger:?}: segment angle {} outside {:?}", dy.atan2(dx), fan.ranges);
            }
            let expect = if fan.ranges.iter().all(|r| r[0] == r[1]) { "φ = " } else { "φ ∈ [" };
            assert!(fan.label.starts_with(expect) && fan.label.trim_end_matches(']').ends_with('°'), "{}", fan.label);
            // Far outside the reach, and at a non-finite point, there is no fan.
            assert_eq!(Fan::at(&chain, [2.0 * chain.total_length(), 0.0]), None);
            assert_eq!(Fan::at(&chain, [f64::NAN, 0.0]), None);
        }
    }
}
