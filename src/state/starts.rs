//! Where each solver really starts: the pose its trace begins at for each choice of the start
//! menu, and the menu's words for it, computed by the same functions the solvers use.

use crate::kinematics::{Chain, REPORT_START, Variables};

use super::AppState;
use super::choices::{SolverChoice, StartPose};

/// Why the start menu's poses are what they are, for its tooltip.
pub const START_TITLE: &str = "where the solver's trace begins: the report's solver starts exactly at the pose chosen (clamped into the limits); the robust solver first moves a singular start (the straight finger) a fifth of the way towards the centre of the limit box, and the menu names that pose (θM, θP, θD); the closed form takes no start";

/// Angles in degrees for a label, e.g. "(−24°, −12°, −8°)": to 0.1°, without a trailing ".0",
/// with a true minus sign.
pub fn degrees_words(angles: &[f64]) -> String {
    let one = |a: f64| {
        let d = (a.to_degrees() * 10.0).round() / 10.0;
        // (−0.04° rounds to −0: it is shown as 0°.)
        let d = if d == 0.0 { 0.0 } else { d };
        let text = if d.fract() == 0.0 { format!("{d:.0}°") } else { format!("{d:.1}°") };
        text.replace('-', "−")
    };
    format!("({})", angles.iter().map(|&a| one(a)).collect::<Vec<_>>().join(", "))
}

/// The joint angles of the variables `u` on `chain`, as many as it has joints (θD derived in
/// the coupled model).
fn joint_angles_of(chain: &Chain, u: &Variables) -> Vec<f64> {
    chain.joint_angles(u).iter().take(chain.joint_count()).copied().collect()
}

impl AppState {
    /// The pose a solve from `start` asks for, clamped into the limits as every solver takes
    /// it: the report's guess (−π/6, 0), or the pose shown.
    pub(super) fn asked_start(&self, start: StartPose) -> Variables {
        let asked = match start {
            StartPose::Current => self.pose,
            StartPose::ReportGuess => REPORT_START,
        };
        self.chain.clamp(&asked)
    }

    /// The pose the chosen solver's trace really begins at when solving from `start` now: the
    /// report's solver starts where it is asked; the robust solver moves a singular start (the
    /// straight finger) off the singularity first ([`Chain::dls_start`], the function it uses
    /// itself); the closed form takes no start (`None`).
    pub fn first_pose(&self, start: StartPose) -> Option<Variables> {
        let asked = self.asked_start(start);
        match self.solver {
            SolverChoice::Report => Some(asked),
            SolverChoice::Robust => Some(self.chain.dls_start(&asked)),
            SolverChoice::Closed => None,
        }
    }

    /// The start menu's words for `start` with the chosen solver: the pose its trace begins at.
    /// "report's (−30°, 0°)" for the report's solver; for the robust solver, which moves the
    /// straight finger off its singularity, e.g. "(−24°, −12°, −8°): the report's moved off the
    /// singularity" (the joint angles θM, θP, θD); the closed form uses no start.
    pub fn start_label(&self, start: StartPose) -> String {
        let (name, asked) = match start {
            StartPose::ReportGuess => ("report's", self.asked_start(start)),
            StartPose::Current => ("current pose", self.asked_start(start)),
        };
        // (The pose comes first when it is not the one asked for: a narrow menu cuts the end off.)
        let Some(first) = self.first_pose(start) else {
            return format!("{name} (unused: the closed form solves exactly)");
        };
        if first == asked {
            match start {
                StartPose::ReportGuess => {
                    format!("{name} {}", degrees_words(&first.as_slice()[..self.chain.dof()]))
                }
                StartPose::Current => name.to_string(),
            }
        } else {
            let pose = degrees_words(&joint_angles_of(&self.chain, &first));
            format!("{pose}: the {name} moved off the singularity")
        }
    }
}
