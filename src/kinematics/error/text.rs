//! How numbers and angles are written in error messages.

use std::fmt;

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
