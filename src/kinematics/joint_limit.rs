//! The range a hinge joint may turn through: a joint limit, checked once when a chain is built.

use super::error::{ChainError, MAX_LIMIT_RAD};

/// The range a hinge joint may turn through, in radians (`min ≤ max`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimit {
    /// Lower bound (rad).
    pub min: f64,
    /// Upper bound (rad).
    pub max: f64,
}

impl JointLimit {
    /// Puts `angle` inside the limit (the report's "the joint will resist").
    pub fn clamp(&self, angle: f64) -> f64 {
        angle.clamp(self.min, self.max)
    }

    /// Whether `angle` lies inside the limit, allowing `slack` radians either side.
    pub fn contains(&self, angle: f64, slack: f64) -> bool {
        angle >= self.min - slack && angle <= self.max + slack
    }

    /// Checks the limit of the joint named `joint`: finite, min ≤ max, within a turn of 0.
    pub(crate) fn validate(&self, joint: &'static str) -> Result<(), ChainError> {
        if !self.min.is_finite() || !self.max.is_finite() {
            return Err(ChainError::LimitNotFinite { joint, min: self.min, max: self.max });
        }
        if self.min > self.max {
            return Err(ChainError::LimitReversed { joint, min: self.min, max: self.max });
        }
        if self.min.abs() > MAX_LIMIT_RAD || self.max.abs() > MAX_LIMIT_RAD {
            return Err(ChainError::LimitBeyondTurn { joint, min: self.min, max: self.max });
        }
        Ok(())
    }
}
