//! Typed errors for invalid input, one enum per concern: each names the input, the rule it
//! broke and a hint. Here too are the bounds the checks apply and the check of a target.
//!
//! Not converging is never an error (a solver reports it as its `Status`), and neither is a
//! target out of reach (the closed form's `Unreachable`); these are only for input that cannot
//! be computed with at all: a NaN target, a negative length, a reversed limit.

mod bounds;
mod chain;
mod force;
mod options;
mod target;
mod text;

use std::fmt;

pub use bounds::{MAX_COUPLING_RATIO, MAX_LIMIT_RAD, MAX_PHALANX_MM, MAX_TARGET_MM, MAX_TORQUE_NMM, MIN_PHALANX_MM};
pub use chain::{ChainError, ValueError};
pub use force::ForceError;
pub use options::OptionsError;
pub use target::{TargetError, WallError, validate_target};
pub(crate) use text::deg;

/// Why an input was rejected: the error of its concern. Functions that check inputs of
/// several concerns (a solve: its start pose, target and options) return this; each
/// concern's error converts into it with `?`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum InputError {
    /// The chain specification.
    Chain(ChainError),
    /// A set of joint values.
    Value(ValueError),
    /// A target, tip angle or path of targets.
    Target(TargetError),
    /// The wall line.
    Wall(WallError),
    /// A solver's or an analysis's options.
    Options(OptionsError),
    /// A force, a torque limit or a friction coefficient (the statics).
    Force(ForceError),
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Chain(e) => e.fmt(f),
            Self::Value(e) => e.fmt(f),
            Self::Target(e) => e.fmt(f),
            Self::Wall(e) => e.fmt(f),
            Self::Options(e) => e.fmt(f),
            Self::Force(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for InputError {}

/// Each concern's error converts into [`InputError`] (so `?` lifts it).
macro_rules! concern {
    ($($variant:ident($error:ty)),*) => {
        $(impl From<$error> for InputError {
            fn from(e: $error) -> Self {
                Self::$variant(e)
            }
        })*
    };
}

concern!(
    Chain(ChainError),
    Value(ValueError),
    Target(TargetError),
    Wall(WallError),
    Options(OptionsError),
    Force(ForceError)
);
