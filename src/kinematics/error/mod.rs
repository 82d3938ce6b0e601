//! Typed errors for invalid input, one enum per concern: each names the input, the rule it
//! broke and a hint. Here too are the bounds the checks apply and the check of a target.
//!
//! Not converging is never an error (a solver reports it as its `Status`), and neither is a
//! target out of reach (the closed form's `Unreachable`); these are only for input that cannot
//! be computed with at all: a NaN target, a negative length, a reversed limit.

mod chain;
mod options;
mod target;

pub use chain::{ChainError, ValueError};
pub use options::OptionsError;
pub use target::{TargetError, WallError};

use std::fmt;

use nalgebra::Point2;

/// Formats an angle in radians as degrees with one decimal, the way people read limits.
pub(crate) fn deg(rad: f64) -> String {
    format!("{:.1}°", rad.to_degrees())
}

/// A number in a message: as typed for everyday magnitudes, in exponent form beyond them
/// (1e300, not three hundred digits).
pub(crate) struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-6..1e16).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// Wraps a number for a message (see [`Num`]).
pub(crate) fn num(v: f64) -> Num {
    Num(v)
}

/// The shortest phalanx a chain accepts (mm). The analyses' tolerances are in millimetres: the
/// workspace is exact to 10⁻⁵ of its area for every phalanx from 1 to 500 mm, and its tracing
/// broke down at 10⁻⁴ mm or 10⁵ mm (a negative area, found by the robustness harness).
/// Human phalanges are about 10 to 50 mm.
pub const MIN_PHALANX_MM: f64 = 1.0;

/// The longest phalanx a chain accepts (mm); see [`MIN_PHALANX_MM`].
pub const MAX_PHALANX_MM: f64 = 500.0;

/// The farthest a joint limit may lie from 0 (rad): one full turn. A hinge's range is at most a
/// turn each way; the analyses sample a limit's range, and a limit of 10¹⁵ rad (accepted once)
/// made the wall analysis sample for minutes.
pub const MAX_LIMIT_RAD: f64 = std::f64::consts::TAU;

/// The largest coupling ratio |k| a chain accepts. A finger's DIP follows its PIP at about 2/3
/// (the report) and at most about 1 (Rijpkema & Girard); 100 is already no finger, and keeps
/// every Jacobian entry (up to k·L3 per radian) far from overflow, where a ratio like 10³⁰⁰
/// turned the solvers' arithmetic into infinities.
pub const MAX_COUPLING_RATIO: f64 = 100.0;

/// The farthest a target may be from M along either axis (mm): its squared distance stays finite.
pub const MAX_TARGET_MM: f64 = 1e150;

/// Checks a target point: both coordinates finite and within [`MAX_TARGET_MM`] of M.
pub(crate) fn validate_target(target: Point2<f64>) -> Result<(), TargetError> {
    if !(target.x.is_finite() && target.y.is_finite()) {
        Err(TargetError::NotFinite { x: target.x, y: target.y })
    } else if target.x.abs().max(target.y.abs()) > MAX_TARGET_MM {
        Err(TargetError::TooFar { x: target.x, y: target.y })
    } else {
        Ok(())
    }
}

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
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Chain(e) => e.fmt(f),
            Self::Value(e) => e.fmt(f),
            Self::Target(e) => e.fmt(f),
            Self::Wall(e) => e.fmt(f),
            Self::Options(e) => e.fmt(f),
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

concern!(Chain(ChainError), Value(ValueError), Target(TargetError), Wall(WallError), Options(OptionsError));
