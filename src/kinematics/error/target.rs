//! Errors of what to reach: a target point, a tip angle, a path of targets, the wall line.

use std::fmt;

use super::num;

/// Why a point to reach or analyse, a tip angle or a path of targets was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum TargetError {
    /// A target point has a NaN or infinite coordinate.
    NotFinite {
        /// x in mm.
        x: f64,
        /// y in mm.
        y: f64,
    },
    /// A target so far from M that its distance overflows (beyond [`MAX_TARGET_MM`]).
    TooFar {
        /// x in mm.
        x: f64,
        /// y in mm.
        y: f64,
    },
    /// A point to analyse (e.g. where to look up reachable orientations) has a NaN or
    /// infinite coordinate.
    PointNotFinite {
        /// What the point is, e.g. "workspace point".
        what: &'static str,
        /// x in mm.
        x: f64,
        /// y in mm.
        y: f64,
    },
    /// A tip angle φ = θM + θP + θD to analyse is NaN or infinite.
    TipAngleNotFinite {
        /// The rejected value (rad).
        value: f64,
    },
    /// A tip angle was given where it follows from the target (coupled model, thumb).
    TipAngleNotApplicable {
        /// The model's name.
        model: &'static str,
        /// How many joints the chain has.
        joints: usize,
    },
    /// A sliding path needs at least one target.
    NoTargets,
    /// A point that must lie on the wall line y = h does not.
    OffWall {
        /// What the point is, e.g. "target 3" or "start tip".
        what: String,
        /// x in mm.
        x: f64,
        /// y in mm.
        y: f64,
        /// The wall height h in mm.
        wall_y: f64,
        /// How far off the wall a point may be (mm).
        tolerance: f64,
    },
}

impl fmt::Display for TargetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { x, y } => write!(
                f,
                "target ({x}, {y}): both coordinates must be finite numbers of millimetres \
                 (e.g. 12,-18 on the report's wall)"
            ),
            Self::TooFar { x, y } => {
                let (x, y) = (num(*x), num(*y));
                write!(
                    f,
                    "target ({x}, {y}): it must lie within 1e150 mm of M, or its distance overflows \
                     (e.g. 12,-18 on the report's wall)"
                )
            }
            Self::PointNotFinite { what, x, y } => {
                let (x, y) = (num(*x), num(*y));
                write!(
                    f,
                    "{what} ({x}, {y}): both coordinates must be finite numbers of millimetres \
                     (e.g. 40,-30 inside the index finger's workspace)"
                )
            }
            Self::TipAngleNotFinite { value } => write!(
                f,
                "tip angle φ = {value}: the distal phalanx direction must be a finite angle \
                 (give radians, e.g. -1.5708 for the distal phalanx pointing straight down)"
            ),
            Self::TipAngleNotApplicable { model, joints } => write!(
                f,
                "tip angle: the {model} {joints}-joint chain has only two degrees of freedom, so its tip angle \
                 follows from the target (leave the tip angle out)"
            ),
            Self::NoTargets => write!(f, "targets: the path needs at least one target (e.g. \"13,-18 14,-18\")"),
            Self::OffWall { what, x, y, wall_y, tolerance } => {
                let (x, y, wall_y) = (num(*x), num(*y), num(*wall_y));
                write!(
                    f,
                    "{what} ({x}, {y}): it must lie on the wall y = {wall_y} within {tolerance:e} mm \
                     (sliding along the wall starts and ends on it)"
                )
            }
        }
    }
}

impl std::error::Error for TargetError {}

/// Why a wall line y = h was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum WallError {
    /// The wall height h of the wall line y = h is NaN or infinite.
    Height {
        /// The rejected value in mm.
        value: f64,
    },
    /// The wall line y = h lies at or above the MCP joint M (h ≥ 0): M, fixed at the origin,
    /// would be inside the object.
    AboveBase {
        /// The rejected height in mm.
        value: f64,
    },
}

impl fmt::Display for WallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Height { value } => {
                let value = num(*value);
                write!(
                    f,
                    "wall height {value} mm: the wall line y = h needs a finite height in mm \
                     (the report's object is y ≤ -18)"
                )
            }
            Self::AboveBase { value } => {
                let value = num(*value);
                write!(
                    f,
                    "wall line y = {value} mm: a solid wall must lie below the MCP joint M at y = 0 (h < 0 mm), \
                     or M itself is inside the object (the report's wall is y = -18)"
                )
            }
        }
    }
}

impl std::error::Error for WallError {}
