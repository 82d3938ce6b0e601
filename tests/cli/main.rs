//! The `finger` command line, run as a user would (native only): one module per concern, each
//! checking the printed JSON and text against numbers recomputed here.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

use serde_json::Value;

mod closed_form_and_slide;
mod ik;
#[path = "../support/moments.rs"]
mod moments;
mod shapes_and_errors;
mod solid_wall;
mod statics;

/// Runs `finger` with `args`: its exit code, its stdout read as JSON (`Null` if it is not), and its stderr.
fn finger(args: &[&str]) -> (i32, Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_finger")).args(args).output().expect("the binary runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let json = serde_json::from_str(stdout.trim()).unwrap_or(Value::Null);
    (out.status.code().unwrap_or(-1), json, stderr)
}
