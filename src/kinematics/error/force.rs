//! Errors of the statics' inputs: a fingertip force, joint torque limits, a friction coefficient.

use std::fmt;

use super::bounds::MAX_TORQUE_NMM;
use super::text::num;

/// Why a force, a torque limit or a friction coefficient was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ForceError {
    /// The fingertip force has a NaN or infinite component.
    ForceNotFinite {
        /// Fx in N.
        fx: f64,
        /// Fy in N.
        fy: f64,
    },
    /// A joint's torque limit is negative, not finite or beyond [`MAX_TORQUE_NMM`].
    TorqueLimit {
        /// The joint's name, e.g. "PIP".
        joint: &'static str,
        /// The rejected value in N·mm.
        value: f64,
    },
    /// The wrong number of torque limits was given.
    LimitCount {
        /// How many the chain needs (one per joint).
        expected: usize,
        /// How many were given.
        got: usize,
        /// The joints' names, e.g. "MCP,PIP,DIP".
        names: String,
    },
    /// The friction coefficient μ is negative or not finite.
    Friction {
        /// The rejected value.
        value: f64,
    },
}

impl fmt::Display for ForceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ForceNotFinite { fx, fy } => write!(
                f,
                "force ({fx}, {fy}) N: both components must be finite numbers of newtons \
                 (e.g. 0,-10 to press 10 N straight into the wall)"
            ),
            Self::TorqueLimit { joint, value } => {
                let value = num(*value);
                write!(
                    f,
                    "torque limit of joint {joint} {value} N·mm: a limit must be a number from 0 to {} N·mm \
                     (it bounds |τ| both ways; e.g. 1000 for 1 N·m)",
                    num(MAX_TORQUE_NMM)
                )
            }
            Self::LimitCount { expected, got, names } => write!(
                f,
                "{got} torque limits given: this finger has {expected} joints ({names}; give {expected} \
                 comma-separated limits in N·mm)"
            ),
            Self::Friction { value } => {
                let value = num(*value);
                write!(
                    f,
                    "friction μ = {value}: the friction coefficient must be a finite number ≥ 0 \
                     (0 for a frictionless wall, 1 for a cone of ±45°)"
                )
            }
        }
    }
}

impl std::error::Error for ForceError {}
