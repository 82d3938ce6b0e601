//! Errors of the solvers' and analyses' options: tolerances, caps, step lengths.

use std::fmt;

use super::num;

/// Why a solver or analysis option was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum OptionsError {
    /// The convergence tolerance is not a finite positive distance.
    Tolerance {
        /// The rejected value in mm.
        value: f64,
    },
    /// The iteration cap is zero.
    MaxIterations {
        /// The rejected value.
        value: u64,
    },
    /// A path step length is not a finite positive distance.
    StepSize {
        /// The rejected value in mm.
        value: f64,
    },
    /// A bound on the joint jump per step is not a finite positive angle.
    JointJumpBound {
        /// The rejected value in radians.
        value: f64,
    },
    /// The path would need more steps than a run renders.
    PathTooLong {
        /// The steps the path and step length need.
        steps: f64,
        /// The most steps allowed.
        max: usize,
    },
    /// Too few or too many curves were asked for to draw the free model's wall-contact surface.
    ContactCurveCount {
        /// The rejected count.
        value: usize,
    },
    /// A solver option is outside its allowed range.
    SolverOption {
        /// The option's name, e.g. "initial_damping".
        option: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule it broke, with the default as a hint.
        rule: &'static str,
    },
}

impl fmt::Display for OptionsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Tolerance { value } => {
                let value = num(*value);
                write!(f, "tolerance {value} mm: it must be a finite distance above 0 mm (the report uses 0.01)")
            }
            Self::MaxIterations { value } => {
                write!(f, "max iterations {value}: at least 1 iteration is needed (the report uses 10000)")
            }
            Self::StepSize { value } => {
                let value = num(*value);
                write!(f, "step {value} mm: the path step must be a finite distance above 0 mm (e.g. 0.1)")
            }
            Self::JointJumpBound { value } => {
                let value = num(*value);
                write!(f, "joint jump bound {value} rad: it must be a finite angle above 0 (e.g. 0.05)")
            }
            Self::PathTooLong { steps, max } => write!(
                f,
                "path: {steps:.0} steps of this length are needed, at most {max} are rendered (use a longer step)"
            ),
            Self::ContactCurveCount { value } => write!(
                f,
                "{value} contact curves asked for: the free model's wall-contact surface is drawn as \
                 curves at fixed θD, from 1 to 1000 of them (e.g. 9)"
            ),
            Self::SolverOption { option, value, rule } => write!(f, "solver option {option} = {value}: {rule}"),
        }
    }
}

impl std::error::Error for OptionsError {}
