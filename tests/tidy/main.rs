//! Tidy checks that keep the architecture's invariants true (native only).
//!
//! - The pure parts (`src/kinematics`, `src/analysis`) import no UI or wasm crate, no clock
//!   and no IO, so they are tested natively and behave the same in the browser.
//! - Every Rust source file starts with a `//!` line saying what it is for.
#![cfg(not(target_arch = "wasm32"))]

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = fs::read_dir(dir).unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()));
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Words that must not appear in the pure core's code (comments are skipped).
const FORBIDDEN_IN_CORE: [&str; 11] = [
    "leptos",
    "web_sys",
    "wasm_bindgen",
    "js_sys",
    "plotters",
    "std::time",
    "Instant",
    "std::fs",
    "std::io",
    "std::net",
    "std::env",
];

#[test]
fn pure_core_imports_no_ui_clock_or_io() {
    let mut files = Vec::new();
    for dir in ["src/kinematics", "src/analysis"] {
        rust_files(&root().join(dir), &mut files);
    }
    assert!(files.len() >= 5, "found only {} core files", files.len());
    let mut offences = Vec::new();
    for file in &files {
        let text = fs::read_to_string(file).unwrap_or_default();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for word in FORBIDDEN_IN_CORE {
                if code.contains(word) {
                    offences.push(format!("{}:{}: `{word}` in the pure core", file.display(), n + 1));
                }
            }
        }
    }
    assert!(offences.is_empty(), "{}", offences.join("\n"));
}

#[test]
fn every_module_says_what_it_is_for() {
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    rust_files(&root().join("tests"), &mut files);
    let missing: Vec<String> = files
        .iter()
        .filter(|f| !fs::read_to_string(f).unwrap_or_default().trim_start().starts_with("//!"))
        .map(|f| f.display().to_string())
        .collect();
    assert!(missing.is_empty(), "files without a leading //! doc line: {missing:?}");
}

/// The tidy check itself can fail: a line that imports the clock is caught.
#[test]
fn the_forbidden_word_check_catches_an_offence() {
    let line = "use std::time::Instant; // timing";
    let code = line.split("//").next().unwrap_or("");
    assert!(FORBIDDEN_IN_CORE.iter().any(|w| code.contains(w)));
}
