//! File size: no source file in `src/` has more than [`MAX_LINES_OF_CODE`] lines of code, so that
//! each file is one concern a reader can hold in mind (a larger one becomes a folder).

use std::fs;

use super::{relative, root, rust_files, without_tests};

/// The most lines of code a source file may have.
const MAX_LINES_OF_CODE: usize = 600;

/// The line numbers (from 1) of the lines of code in `text`: not blank, not a `//` comment
/// (`///` and `//!` included), and not in the file's tests.
fn lines_of_code(text: &str) -> Vec<usize> {
    let mut lines = Vec::new();
    for (n, line) in without_tests(text).lines().enumerate() {
        let trimmed = line.trim();
        if !trimmed.is_empty() && !trimmed.starts_with("//") {
            lines.push(n + 1);
        }
    }
    lines
}

/// The message for a file over the limit, or `None`: it names the line where the limit is passed.
fn over_the_limit(file: &str, text: &str) -> Option<String> {
    let lines = lines_of_code(text);
    let first_over = lines.get(MAX_LINES_OF_CODE)?;
    Some(format!(
        "{file}:{first_over}: {} lines of code, over the limit of {MAX_LINES_OF_CODE} from this line on \
         (rule: a source file in src/ has at most {MAX_LINES_OF_CODE} lines of code, not counting blank \
         lines, `//` comment lines and its tests from `#[cfg(test)]` on; split it into a folder with one \
         file per concern)",
        lines.len()
    ))
}

#[test]
fn no_source_file_is_over_600_lines_of_code() {
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    assert!(files.len() >= 10, "found only {} source files", files.len());
    files.sort();
    let offences: Vec<String> =
        files.iter().filter_map(|f| over_the_limit(&relative(f), &fs::read_to_string(f).unwrap_or_default())).collect();
    assert!(offences.is_empty(), "{}", offences.join("\n"));
}

/// The count itself: blank lines, comments and the tests do not count; code does, indented or not.
#[test]
fn lines_of_code_skip_blanks_comments_and_tests() {
    let text = "//! A module.\n\nuse std::fs;\n    // a comment\n/// A doc line.\nfn f() {\n    let x = 1; // why\n}\n#[cfg(test)]\nmod tests {\n    fn g() {}\n}\n";
    assert_eq!(lines_of_code(text), vec![3, 6, 7, 8]);
    let text = "fn f() {}\n#[cfg(all(test, not(target_arch = \"wasm32\")))]\nmod tests {}\n";
    assert_eq!(lines_of_code(text), vec![1]);
    // A test module in its own file: declared, not counted; the file itself has no code.
    let text = "mod a;\n#[cfg(test)]\nmod tests;\nfn f() {}\n";
    assert_eq!(lines_of_code(text), vec![1, 4]);
    assert_eq!(lines_of_code("//! Tests.\n#![cfg(test)]\nfn t() {}\n"), Vec::<usize>::new());
}

/// The check itself can fail, and its message names the file, the line and the rule.
#[test]
fn a_file_over_the_limit_is_named_with_its_line() {
    let text = "fn f() {}\n\n".repeat(MAX_LINES_OF_CODE + 1);
    let message = over_the_limit("src/big.rs", &text).expect("601 lines of code are over the limit");
    assert!(message.starts_with("src/big.rs:1201: 601 lines of code"), "{message}");
    assert!(message.contains("at most 600 lines of code"), "{message}");
    assert_eq!(over_the_limit("src/small.rs", &"fn f() {}\n".repeat(MAX_LINES_OF_CODE)), None);
}
