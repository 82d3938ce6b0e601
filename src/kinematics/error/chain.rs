//! Errors of a chain specification: phalanx lengths, joint limits, the coupling, joint values.

use std::fmt;

use super::{MAX_COUPLING_RATIO, MAX_PHALANX_MM, MIN_PHALANX_MM, deg, num};

/// Why a chain specification ([`ChainSpec`](crate::ChainSpec)) was rejected: its phalanx lengths,
/// joint limits or coupling.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ChainError {
    /// A link (phalanx) length is not a number of millimetres from [`MIN_PHALANX_MM`] to [`MAX_PHALANX_MM`].
    LinkLength {
        /// Which phalanx, e.g. "proximal".
        link: &'static str,
        /// The rejected value in mm.
        value: f64,
    },
    /// The number of link lengths does not match the finger.
    LinkCount {
        /// How many the finger has.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A joint limit bound is NaN or infinite.
    LimitNotFinite {
        /// Which joint, e.g. "PIP".
        joint: &'static str,
        /// Lower bound (rad).
        min: f64,
        /// Upper bound (rad).
        max: f64,
    },
    /// A joint limit bound lies more than a full turn (±360°) from 0.
    LimitBeyondTurn {
        /// Which joint, e.g. "PIP".
        joint: &'static str,
        /// Lower bound (rad).
        min: f64,
        /// Upper bound (rad).
        max: f64,
    },
    /// A joint limit has its lower bound above its upper bound.
    LimitReversed {
        /// Which joint.
        joint: &'static str,
        /// Lower bound (rad).
        min: f64,
        /// Upper bound (rad).
        max: f64,
    },
    /// The coupling ratio k of θD = k·θP is NaN, infinite or beyond ±[`MAX_COUPLING_RATIO`].
    CouplingRatio {
        /// The rejected ratio.
        value: f64,
    },
    /// The coupled model was asked of a chain without a DIP joint (the thumb).
    CouplingNeedsThreeJoints {
        /// How many joints the chain has.
        joints: usize,
    },
    /// With this ratio no θP inside the PIP limits gives a θD = k·θP inside the DIP limits.
    CouplingInfeasible {
        /// The ratio k.
        ratio: f64,
        /// The PIP limit (rad).
        pip: (f64, f64),
        /// The DIP limit (rad).
        dip: (f64, f64),
    },
    /// With this ratio exactly one θP gives a θD = k·θP inside the DIP limits, although the PIP
    /// limits allow a range: the coupled finger would be rigid.
    CouplingRigid {
        /// The ratio k.
        ratio: f64,
        /// The one PIP angle left (rad).
        only: f64,
        /// The PIP limit (rad).
        pip: (f64, f64),
        /// The DIP limit (rad).
        dip: (f64, f64),
    },
    /// The number of joint limits does not match the number of joints.
    LimitCount {
        /// How many joints the chain has.
        expected: usize,
        /// How many limits were given.
        got: usize,
        /// Names of the joints, e.g. "MCP,PIP,DIP".
        names: String,
    },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::LinkLength { link, value } => {
                let value = num(*value);
                write!(
                    f,
                    "{link} phalanx length {value} mm: a length must be a number from {min} to {max} mm \
                     (human phalanges are about 10 to 50 mm; e.g. 39.8 for the index finger's proximal phalanx)",
                    min = MIN_PHALANX_MM,
                    max = MAX_PHALANX_MM
                )
            }
            Self::LinkCount { expected, got } => write!(
                f,
                "{got} link lengths given: this finger has {expected} phalanges \
                 (give {expected} comma-separated lengths in mm)"
            ),
            Self::LimitNotFinite { joint, min, max } => write!(
                f,
                "joint {joint}: limit [{min}, {max}] is not a pair of finite angles \
                 (give two numbers in radians, or with a deg suffix)"
            ),
            Self::LimitBeyondTurn { joint, min, max } => {
                let (min, max) = (num(min.to_degrees()), num(max.to_degrees()));
                write!(
                    f,
                    "joint {joint}: limit [{min}°, {max}°] goes beyond ±360° \
                     (a hinge turns at most one full turn each way; e.g. -60deg,60deg)"
                )
            }
            Self::LimitReversed { joint, min, max } => {
                write!(f, "joint {joint}: limit [{}, {}] has min above max (swap them?)", deg(*min), deg(*max))
            }
            Self::CouplingRatio { value } => {
                let value = num(*value);
                write!(
                    f,
                    "coupling ratio k = {value}: k in θD = k·θP must be a finite number from −{max} to {max} \
                     (the report uses k = 2/3 ≈ 0.6667)",
                    max = MAX_COUPLING_RATIO
                )
            }
            Self::CouplingNeedsThreeJoints { joints } => write!(
                f,
                "coupled model on a {joints}-joint chain: θD = k·θP needs a DIP joint, \
                 and the thumb has none (use the free model)"
            ),
            Self::CouplingInfeasible { ratio, pip, dip } => write!(
                f,
                "coupling ratio k = {}: no θP in PIP [{}, {}] gives θD = k·θP inside DIP [{}, {}] \
                 (widen a limit or change k)",
                num(*ratio),
                deg(pip.0),
                deg(pip.1),
                deg(dip.0),
                deg(dip.1)
            ),
            Self::CouplingRigid { ratio, only, pip, dip } => write!(
                f,
                "coupling ratio k = {}: only θP = {} in PIP [{}, {}] gives θD = k·θP inside DIP [{}, {}], \
                 so the finger could not bend (a k of the other sign turns the DIP against the PIP; \
                 the report uses k = 2/3)",
                num(*ratio),
                deg(*only + 0.0), // + 0.0 turns −0 into 0
                deg(pip.0),
                deg(pip.1),
                deg(dip.0),
                deg(dip.1)
            ),
            Self::LimitCount { expected, got, names } => {
                write!(f, "joint limits: {got} values given, this model needs {expected} ({names})")
            }
        }
    }
}

impl std::error::Error for ChainError {}

/// Why a set of joint values (a start pose, a pose to show) was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ValueError {
    /// The wrong number of joint values was given.
    Count {
        /// What the values are, e.g. "start pose".
        what: &'static str,
        /// How many the model needs.
        expected: usize,
        /// How many were given.
        got: usize,
        /// Names of the expected values, e.g. "θM,θP".
        names: String,
    },
    /// A joint value is NaN or infinite.
    NotFinite {
        /// What the values are, e.g. "start pose".
        what: &'static str,
        /// Which value, e.g. "θP".
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Count { what, expected, got, names } => {
                write!(f, "{what}: {got} values given, this model needs {expected} ({names})")
            }
            Self::NotFinite { what, name, value } => {
                write!(f, "{what}: {name} = {value} is not a finite angle (give radians, or degrees with a deg suffix)")
            }
        }
    }
}

impl std::error::Error for ValueError {}
