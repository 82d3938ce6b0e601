//! Tidy checks that keep the architecture's invariants true (native only), one module per rule;
//! each failure names the file, the line and the rule.
//!
//! - `purity`: the pure parts import no UI or wasm crate, no clock and no IO, so they are tested
//!   natively and behave the same in the browser.
//! - `doc_lines`: every Rust source file starts with a `//!` line saying what it is for.
//! - `layers`: no top-level module of `src/` imports one above it in the layer order written in
//!   ARCHITECTURE.md, and the CLI uses only the modules listed there for it.
//! - `cycles`: inside each module folder, the files use each other one way only.
//! - `size`: no source file in `src/` has more than 600 lines of code.
//! - `style`: the style sheet's blocks close before each next section.
#![cfg(not(target_arch = "wasm32"))]

use std::fs;
use std::path::{Path, PathBuf};

mod cycles;
mod doc_lines;
mod layers;
mod purity;
mod size;
mod style;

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

/// The path of `file` relative to the repository root, as the messages print it.
fn relative(file: &Path) -> String {
    file.strip_prefix(root()).unwrap_or(file).display().to_string()
}

/// The code of a line: what comes before a `//` comment.
fn code(line: &str) -> &str {
    line.split("//").next().unwrap_or("")
}

/// A source file without its tests: the text before the first line that starts with
/// `#[cfg(test)]` or `#[cfg(all(test` and opens an inline module or item; a file that is a test
/// module itself (it starts, after its `//!` lines, with `#![cfg(test)]`) has none. A declaration
/// of a test module kept in its own file (`#[cfg(test)]` then `mod tests;`) is left out and the
/// rest of the file kept (as blank lines, so line numbers stay those of the file).
fn without_tests(text: &str) -> String {
    let is_test_cfg = |line: &str| line.starts_with("#[cfg(test)]") || line.starts_with("#[cfg(all(test");
    if text
        .lines()
        .find(|l| !l.starts_with("//!") && !l.trim().is_empty())
        .is_some_and(|l| l.starts_with("#![cfg(test)]"))
    {
        return String::new();
    }
    let mut out = String::new();
    let mut lines = text.split_inclusive('\n').peekable();
    while let Some(line) = lines.next() {
        if is_test_cfg(line) {
            match lines.peek() {
                Some(next) if next.trim_start().starts_with("mod ") && next.trim_end().ends_with(';') => {
                    // Blank lines in their place keep the line numbers of what follows.
                    lines.next();
                    out.push_str("\n\n");
                    continue;
                }
                _ => return out,
            }
        }
        out.push_str(line);
    }
    out
}
