//! The view box (placeholder until the view module lands).
pub use crate::scene::ViewBox;
