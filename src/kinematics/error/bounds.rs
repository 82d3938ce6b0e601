//! The bounds the input checks apply: phalanx lengths, joint limits, the coupling, targets.

/// The shortest phalanx a chain accepts (mm). The analyses' tolerances are in millimetres: the
/// workspace is exact to 10⁻⁵ of its area for every phalanx from 1 to 500 mm, and its tracing
/// breaks down at 10⁻⁴ mm or 10⁵ mm (a negative area).
/// Human phalanges are about 10 to 50 mm.
pub const MIN_PHALANX_MM: f64 = 1.0;

/// The longest phalanx a chain accepts (mm); see [`MIN_PHALANX_MM`].
pub const MAX_PHALANX_MM: f64 = 500.0;

/// The farthest a joint limit may lie from 0 (rad): one full turn. A hinge's range is at most a
/// turn each way; the analyses sample a limit's range, and a limit of 10¹⁵ rad would make the
/// wall analysis sample for minutes.
pub const MAX_LIMIT_RAD: f64 = std::f64::consts::TAU;

/// The largest coupling ratio |k| a chain accepts. A finger's DIP follows its PIP at about 2/3
/// (the report) and at most about 1 (Rijpkema & Girard); 100 is already no finger, and keeps
/// every Jacobian entry (up to k·L3 per radian) far from overflow, where a ratio like 10³⁰⁰
/// would turn the solvers' arithmetic into infinities.
pub const MAX_COUPLING_RATIO: f64 = 100.0;

/// The farthest a target may be from M along either axis (mm): its squared distance stays finite.
pub const MAX_TARGET_MM: f64 = 1e150;

/// The largest joint torque limit the statics accept (N·mm): a million times a finger's
/// (about 10³ N·mm), and far from overflow in the force polygon's arithmetic.
pub const MAX_TORQUE_NMM: f64 = 1e9;
