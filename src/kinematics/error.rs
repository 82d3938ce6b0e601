//! Typed errors for invalid input: each names the input, the rule it broke and a hint.
//!
//! Not converging is never an error (see [`crate::solver`]); these are only for
//! input that cannot be computed with at all: a NaN target, a negative length, a reversed limit.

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
pub(crate) fn validate_target(target: Point2<f64>) -> Result<(), InputError> {
    if !(target.x.is_finite() && target.y.is_finite()) {
        Err(InputError::TargetNotFinite { x: target.x, y: target.y })
    } else if target.x.abs().max(target.y.abs()) > MAX_TARGET_MM {
        Err(InputError::TargetTooFar { x: target.x, y: target.y })
    } else {
        Ok(())
    }
}

/// Why an input was rejected.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    /// A link (phalanx) length is not a number of millimetres from [`MIN_PHALANX_MM`](MIN_PHALANX_MM) to [`MAX_PHALANX_MM`](MAX_PHALANX_MM).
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
    /// The coupling ratio k of θD = k·θP is NaN, infinite or beyond ±[`MAX_COUPLING_RATIO`](MAX_COUPLING_RATIO).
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
    /// The wrong number of joint values was given.
    ValueCount {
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
    ValueNotFinite {
        /// What the values are, e.g. "start pose".
        what: &'static str,
        /// Which value, e.g. "θP".
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A target point has a NaN or infinite coordinate.
    TargetNotFinite {
        /// x in mm.
        x: f64,
        /// y in mm.
        y: f64,
    },
    /// A target so far from M that its distance overflows (beyond [`MAX_TARGET_MM`]).
    TargetTooFar {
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
    /// The closed form of the free 3-joint finger needs the tip angle φ (one pose per φ).
    TipAngleRequired,
    /// A tip angle was given where it follows from the target (coupled model, thumb).
    TipAngleNotApplicable {
        /// The model's name.
        model: &'static str,
        /// How many joints the chain has.
        joints: usize,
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
    /// A sliding path needs at least one target.
    NoTargets,
    /// The path would need more steps than a run renders.
    PathTooLong {
        /// The steps the path and step length need.
        steps: f64,
        /// The most steps allowed.
        max: usize,
    },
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
    /// The wall height h of the wall line y = h is NaN or infinite.
    WallHeight {
        /// The rejected value in mm.
        value: f64,
    },
    /// The wall line y = h lies at or above the MCP joint M (h ≥ 0): M, fixed at the origin,
    /// would be inside the object.
    WallAboveBase {
        /// The rejected height in mm.
        value: f64,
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
    /// A batch of targets could not be read.
    TargetList {
        /// What is wrong, e.g. "entry 3 is not a pair [x, y]".
        problem: String,
    },
}

impl fmt::Display for InputError {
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
            Self::LimitReversed { joint, min, max } => {
                write!(f, "joint {joint}: limit [{}, {}] has min above max (swap them?)", deg(*min), deg(*max))
            }
            Self::LimitBeyondTurn { joint, min, max } => {
                let (min, max) = (num(min.to_degrees()), num(max.to_degrees()));
                write!(
                    f,
                    "joint {joint}: limit [{min}°, {max}°] goes beyond ±360° \
                     (a hinge turns at most one full turn each way; e.g. -60deg,60deg)"
                )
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
            Self::ValueCount { what, expected, got, names } => {
                write!(f, "{what}: {got} values given, this model needs {expected} ({names})")
            }
            Self::ValueNotFinite { what, name, value } => {
                write!(f, "{what}: {name} = {value} is not a finite angle (give radians, or degrees with a deg suffix)")
            }
            Self::TargetNotFinite { x, y } => write!(
                f,
                "target ({x}, {y}): both coordinates must be finite numbers of millimetres \
                 (e.g. 12,-18 on the report's wall)"
            ),
            Self::TargetTooFar { x, y } => {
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
            Self::Tolerance { value } => {
                let value = num(*value);
                write!(f, "tolerance {value} mm: it must be a finite distance above 0 mm (the report uses 0.01)")
            }
            Self::MaxIterations { value } => {
                write!(f, "max iterations {value}: at least 1 iteration is needed (the report uses 10000)")
            }
            Self::TipAngleRequired => write!(
                f,
                "tip angle: the free 3-joint finger reaches a point with a whole range of distal phalanx \
                 angles, so the closed form needs one (give φ = θM+θP+θD, e.g. -90deg for a vertical distal phalanx)"
            ),
            Self::TipAngleNotApplicable { model, joints } => write!(
                f,
                "tip angle: the {model} {joints}-joint chain has only two degrees of freedom, so its tip angle \
                 follows from the target (leave the tip angle out)"
            ),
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
            Self::NoTargets => write!(f, "targets: the path needs at least one target (e.g. \"13,-18 14,-18\")"),
            Self::OffWall { what, x, y, wall_y, tolerance } => {
                let (x, y, wall_y) = (num(*x), num(*y), num(*wall_y));
                write!(
                    f,
                    "{what} ({x}, {y}): it must lie on the wall y = {wall_y} within {tolerance:e} mm \
                     (sliding along the wall starts and ends on it)"
                )
            }
            Self::WallHeight { value } => {
                let value = num(*value);
                write!(
                    f,
                    "wall height {value} mm: the wall line y = h needs a finite height in mm \
                     (the report's object is y ≤ -18)"
                )
            }
            Self::WallAboveBase { value } => {
                let value = num(*value);
                write!(
                    f,
                    "wall line y = {value} mm: a solid wall must lie below the MCP joint M at y = 0 (h < 0 mm), \
                     or M itself is inside the object (the report's wall is y = -18)"
                )
            }
            Self::ContactCurveCount { value } => write!(
                f,
                "{value} contact curves asked for: the free model's wall-contact surface is drawn as \
                 curves at fixed θD, from 1 to 1000 of them (e.g. 9)"
            ),
            Self::SolverOption { option, value, rule } => write!(f, "solver option {option} = {value}: {rule}"),
            Self::TargetList { problem } => {
                write!(f, "target list: {problem} (give a JSON array of [x, y] pairs in mm, e.g. [[12,-18],[30,-20]])")
            }
        }
    }
}

impl std::error::Error for InputError {}
