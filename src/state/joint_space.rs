//! The joint-space panel's settings (shown or not, which two variables span its plane) and the
//! pose it sets: display settings like presentation mode, and one action that poses the finger.

use super::AppState;

/// What the joint-space panel shows: whether it is open, and the two variables on its axes
/// (horizontal, vertical; palm first). The coupled model and the thumb have two variables, so
/// only the free four-joint finger's choice matters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JointSpaceChoice {
    /// Whether the panel is open (`jointspace=1` in a link).
    pub shown: bool,
    /// The variables on the horizontal and the vertical axis.
    pub axes: [usize; 2],
}

impl Default for JointSpaceChoice {
    fn default() -> Self {
        JointSpaceChoice { shown: false, axes: [0, 1] }
    }
}

/// The planes a panel can show for a chain of `dof` variables: every pair, palm first.
pub fn joint_space_axes(dof: usize) -> Vec<[usize; 2]> {
    (0..dof).flat_map(|a| ((a + 1)..dof).map(move |b| [a, b])).collect()
}

impl AppState {
    /// The joint-space panel's settings.
    pub fn joint_space(&self) -> JointSpaceChoice {
        self.joint_space
    }

    /// The panel's axes as the chain has them: the chosen pair if the chain has both variables,
    /// else (θM, θP).
    pub fn joint_space_axes(&self) -> [usize; 2] {
        let axes = self.joint_space.axes;
        if joint_space_axes(self.chain.dof()).contains(&axes) { axes } else { [0, 1] }
    }

    pub(super) fn show_joint_space(&mut self, shown: bool) {
        self.joint_space.shown = shown;
    }

    pub(super) fn set_joint_space_axes(&mut self, axes: [usize; 2]) {
        if joint_space_axes(self.chain.dof()).contains(&axes) {
            self.joint_space.axes = axes;
        } else {
            let symbols = self.chain.variable_symbols();
            self.refuse(
                "joint-space axes",
                format!(
                    "{axes:?} is not a pair of this model's variables ({}, numbered from 0; give two different ones, smaller first)",
                    symbols.join(", ")
                ),
            );
        }
    }

    /// Poses the finger at `pose` (rad, padded with zeros past the model's variables), clamped to
    /// the limits, as forward kinematics: the joint-space panel's hover and drag.
    pub(super) fn set_pose(&mut self, pose: [f64; 3]) {
        if let Some(bad) = pose.iter().find(|v| !v.is_finite()) {
            return self.refuse("pose", format!("{bad} is not a finite angle (give radians, e.g. [-0.5, -1.0, 0])"));
        }
        let mut u = self.pose;
        for (i, value) in pose.iter().enumerate().take(self.chain.dof()) {
            u[i] = *value;
        }
        self.pose_without_solving(self.chain.clamp(&u));
    }
}
