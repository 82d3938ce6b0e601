//! The solid wall in words: the `inside-wall` readout and the canvas's description for screen
//! readers (the joints inside the wall, the clean touch intervals, where the finger must enter).

use crate::analysis::penetration::penetrations;
use crate::state::AppState;

use super::wall::must_enter_of_state;

/// A depth (mm) with `decimals` decimals, but never rounded down to zero: a joint a few
/// microns inside reads "0.004", not "0.0" (at most 4 significant figures of a tiny depth).
pub fn depth_text(depth: f64, decimals: usize) -> String {
    let unit = 10f64.powi(-(decimals as i32));
    if depth >= 0.5 * unit || depth.is_nan() || depth <= 0.0 {
        format!("{depth:.decimals$}")
    } else {
        // Enough decimals for two significant figures, at most 12.
        let d = ((-depth.log10()).ceil() as usize + 1).clamp(decimals, 12);
        format!("{depth:.d$}")
    }
}

/// One joint of a pose inside the wall: its label and depth (mm), for the readout and the
/// description.
#[derive(Debug, Clone, PartialEq)]
pub struct Inside {
    /// "P", "D" or "E" (the thumb: "I" or "E").
    pub joint: &'static str,
    /// Depth below the wall line (mm, > 0).
    pub depth: f64,
}

/// The joints of the pose the state shows that lie inside the wall, palm first.
pub fn inside_wall(state: &AppState) -> Vec<Inside> {
    let q = state.chain().joint_angles(&state.pose());
    penetrations(state.chain(), &q, state.wall_y())
        .into_iter()
        .map(|p| Inside { joint: p.joint, depth: p.depth })
        .collect()
}

/// The `inside-wall` readout: each joint of the shown pose inside the wall with its depth,
/// e.g. "D 6.094 mm"; empty when the pose is clean.
pub fn inside_wall_readout(state: &AppState) -> String {
    inside_wall(state)
        .iter()
        .map(|i| format!("{} {} mm", i.joint, depth_text(i.depth, 3)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What the canvas shows of the solid wall, in words for screen readers (appended to the
/// state's scene description): the joints of the shown pose inside the wall ("D is 6.1 mm
/// inside the wall"), the clean touch intervals, the clean workspace overlay and, for the wall
/// sequence, the stretch of its path where the finger must enter the object.
pub fn solid_wall_description(state: &AppState) -> String {
    let inside = inside_wall(state);
    let mut out = String::new();
    if inside.is_empty() {
        out.push_str("No joint is inside the wall.");
    } else {
        let parts: Vec<String> =
            inside.iter().map(|i| format!("{} is {} mm inside the wall", i.joint, depth_text(i.depth, 1))).collect();
        out.push_str(&format!("Warning: {}.", join_words(&parts)));
    }
    let spans = |intervals: &[[f64; 2]]| {
        join_words(
            &intervals
                .iter()
                .map(|t| format!("x = {:.1} to {:.1} mm", t[0], t[1]).replace('-', "−"))
                .collect::<Vec<_>>(),
        )
    };
    if state.clean_touch().is_empty() {
        out.push_str(" With no joint inside the wall the tip cannot touch it.");
    } else {
        out.push_str(&format!(
            " With no joint inside the wall the tip can touch it for {}.",
            spans(state.clean_touch())
        ));
    }
    if state.show_clean() {
        out.push_str(" The clean workspace, where the tip can go with no joint inside the wall, is shown hatched.");
    }
    let must_enter = must_enter_of_state(state);
    if !must_enter.is_empty() {
        out.push_str(&format!(
            " On the wall sequence's path the finger must enter the object for {}.",
            spans(&must_enter)
        ));
    }
    out
}

/// "a", "a and b", "a, b and c".
fn join_words(parts: &[String]) -> String {
    match parts {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depths_are_never_rounded_to_zero() {
        assert_eq!(depth_text(6.094, 1), "6.1");
        assert_eq!(depth_text(0.04, 1), "0.040");
        assert_eq!(depth_text(0.004_2, 1), "0.0042");
        assert_eq!(depth_text(6.0944, 3), "6.094");
        assert_eq!(depth_text(0.000_2, 3), "0.00020");
    }
}
