//! Finger IK: an interactive kinematics lab for human fingers.
//!
//! - [`kinematics`]: the pure core (finger chains, forward kinematics, Jacobian, solvers).
//! - [`analysis`]: pure analysis on top of the core (workspace, wall contact).
//! - [`syntax`]: the number and list syntax shared by the CLI and (later) the URL state.
//! - [`view`]: the region of the plane shown and the world (mm) ↔ pixel mapping.
//! - [`state`]: the page's one state, its typed actions and their pure update, the report's
//!   experiments as lessons.
//! - [`share`]: the scene as a link (URL query) and as a scene file (flat JSON): a pure codec.
//! - [`scene`]: what to draw, as plain data.
//! - [`export`]: the iteration trace as CSV and JSON text.
//! - [`gesture`]: the canvas's pointer, wheel and key gestures as a pure state machine.
//! - `app`, `render` (wasm32 only): the Leptos page and the plotters-canvas drawing.
//!
//! See ARCHITECTURE.md for the map and its invariants.

pub mod analysis;
pub mod export;
pub mod gesture;
pub use finger_ik_kinematics as kinematics;
pub mod scene;
pub mod share;
pub mod state;
pub mod syntax;
pub mod view;

// The benchmark build for Node has no page (its start function would look for a window).
#[cfg(all(target_arch = "wasm32", not(feature = "bench-exports")))]
mod app;
#[cfg(all(target_arch = "wasm32", feature = "bench-exports"))]
mod bench_exports;
#[cfg(all(target_arch = "wasm32", not(feature = "bench-exports")))]
mod render;
