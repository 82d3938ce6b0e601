//! Purity: the pure core (`src/kinematics`, `src/analysis`) and the app-model layer (`state`,
//! `share`, `scene`, `view`, `gesture`, `export`, tests aside) never mention a UI or wasm crate,
//! the clock or IO.

use std::fs;
use std::path::PathBuf;

use super::{code, relative, root, rust_files, without_tests};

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

/// The top-level modules of the app-model layer that are pure too, so that the state, the shared
/// scene and everything drawn is tested natively; each is `src/NAME.rs`, `src/NAME/` or both.
const PURE_APP_MODEL: [&str; 6] = ["state", "share", "scene", "view", "gesture", "export"];

/// Every line of `files` that mentions a forbidden word, as `file:line: message`; with
/// `tests_aside`, not in a file's tests (which run under `wasm-bindgen-test` too).
fn offences(files: &[PathBuf], what: &str, tests_aside: bool) -> Vec<String> {
    let mut offences = Vec::new();
    for file in files {
        let text = fs::read_to_string(file).unwrap_or_default();
        let text = if tests_aside { without_tests(&text) } else { text };
        for (n, line) in text.lines().enumerate() {
            for word in FORBIDDEN_IN_CORE {
                if code(line).contains(word) {
                    offences.push(format!("{}:{}: `{word}` in {what}", relative(file), n + 1));
                }
            }
        }
    }
    offences
}

#[test]
fn pure_core_imports_no_ui_clock_or_io() {
    let mut files = Vec::new();
    for dir in ["src/kinematics", "src/analysis"] {
        rust_files(&root().join(dir), &mut files);
    }
    assert!(files.len() >= 5, "found only {} core files", files.len());
    let offences = offences(&files, "the pure core", false);
    assert!(offences.is_empty(), "{}", offences.join("\n"));
}

#[test]
fn app_model_imports_no_ui_clock_or_io() {
    let mut files = Vec::new();
    let mut missing = Vec::new();
    for name in PURE_APP_MODEL {
        let (file, dir) = (root().join(format!("src/{name}.rs")), root().join(format!("src/{name}")));
        if !file.is_file() && !dir.is_dir() {
            missing.push(format!(
                "src/{name}.rs: missing (rule: the pure app-model module `{name}` is src/{name}.rs or src/{name}/)"
            ));
        }
        if file.is_file() {
            files.push(file);
        }
        if dir.is_dir() {
            rust_files(&dir, &mut files);
        }
    }
    let offences =
        offences(&files, "the pure app-model layer (rule: no UI crate, clock or IO outside the tests)", true);
    let all: Vec<String> = missing.into_iter().chain(offences).collect();
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// The tidy check itself can fail: a line that imports the clock is caught.
#[test]
fn the_forbidden_word_check_catches_an_offence() {
    let line = "use std::time::Instant; // timing";
    let code = line.split("//").next().unwrap_or("");
    assert!(FORBIDDEN_IN_CORE.iter().any(|w| code.contains(w)));
}
