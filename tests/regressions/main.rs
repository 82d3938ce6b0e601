//! Regression tests, one per bug: those the robustness harness (`tests/robustness.rs`) found.
//! They run natively and under `wasm-pack test --node`; the 1.1·10⁶-pass one optimised only.

mod robustness;
