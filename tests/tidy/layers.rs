//! The layer order: ARCHITECTURE.md lists the top-level modules of `src/` bottom to top in a
//! fenced `layers` block; a module may import only modules below it (`use crate::X`, a
//! `crate::X::` path, or a `super::` chain that reaches the crate root), and the CLI only the
//! modules its line in the block lists. A file's tests aside: they may set up a scene with the
//! layers above. `src/kinematics` is its own package, so Cargo itself keeps it from importing.

use std::fs;
use std::path::Path;

use super::{code, relative, root, rust_files, without_tests};

/// The layer order and the CLI's allowed modules, as ARCHITECTURE.md writes them.
#[derive(Debug, PartialEq)]
struct Layers {
    /// Top-level modules, bottom (imports nothing of the crate) to top.
    order: Vec<String>,
    /// For a binary's folder (e.g. `src/bin/finger`): the library modules it may use.
    binaries: Vec<(String, Vec<String>)>,
}

/// Reads the fenced block that opens with ```` ```layers ````: one line `a → b → c` (bottom to
/// top) and, for each binary, one line `src/bin/NAME: a, b`.
fn parse_layers(markdown: &str) -> Option<Layers> {
    let lines = markdown.lines().skip_while(|l| l.trim() != "```layers").skip(1);
    let mut layers = Layers { order: Vec::new(), binaries: Vec::new() };
    for line in lines.take_while(|l| l.trim() != "```") {
        if line.contains('→') {
            layers.order = line.split('→').map(|m| m.trim().to_string()).collect();
        } else if let Some((path, modules)) = line.split_once(':') {
            let modules = modules.split(',').map(|m| m.trim().to_string()).filter(|m| !m.is_empty()).collect();
            layers.binaries.push((path.trim().to_string(), modules));
        }
    }
    (!layers.order.is_empty()).then_some(layers)
}

/// The identifiers and punctuation of `text` with the line (from 1) of each; comments are skipped.
pub(super) fn tokens(text: &str) -> Vec<(usize, String)> {
    let mut tokens = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let mut chars = code(line).char_indices().peekable();
        while let Some((start, c)) = chars.next() {
            let token = if c.is_alphanumeric() || c == '_' {
                let mut end = start + c.len_utf8();
                while let Some(&(i, d)) = chars.peek().filter(|(_, d)| d.is_alphanumeric() || *d == '_') {
                    end = i + d.len_utf8();
                    chars.next();
                }
                code(line)[start..end].to_string()
            } else if c == ':' && chars.peek().is_some_and(|&(_, d)| d == ':') {
                chars.next();
                "::".to_string()
            } else if c.is_whitespace() {
                continue;
            } else {
                c.to_string()
            };
            tokens.push((n + 1, token));
        }
    }
    tokens
}

/// The first segments of the path or `{…}` group at `tokens[at]`, the names a path from the
/// crate root reaches: `x` in `x::y`, and `x`, `y` in `{x::a, y}`.
pub(super) fn first_segments(tokens: &[(usize, String)], at: usize) -> Vec<(usize, String)> {
    let is_name = |t: &str| t.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_');
    match tokens.get(at) {
        Some((line, t)) if is_name(t) => vec![(*line, t.clone())],
        Some((_, t)) if t == "{" => {
            let (mut depth, mut expect_item, mut names) = (1, true, Vec::new());
            for (line, t) in &tokens[at + 1..] {
                match t.as_str() {
                    "{" => depth += 1,
                    "}" if depth == 1 => break,
                    "}" => depth -= 1,
                    "," if depth == 1 => expect_item = true,
                    _ if expect_item && depth == 1 && is_name(t) => {
                        names.push((*line, t.clone()));
                        expect_item = false;
                    }
                    _ => expect_item = false,
                }
            }
            names
        }
        _ => Vec::new(),
    }
}

/// The crate-root names a file `depth` modules deep refers to, with their lines: after
/// `root::` (`crate`, or `finger_ik` for a binary) and after a chain of `super::` that
/// climbs to the root.
pub(super) fn root_references(text: &str, root_name: &str, depth: usize) -> Vec<(usize, String)> {
    let tokens = tokens(text);
    let mut references = Vec::new();
    for i in 0..tokens.len() {
        if i > 0 && tokens[i - 1].1 == "::" {
            continue;
        }
        if tokens[i].1 == root_name && tokens.get(i + 1).is_some_and(|t| t.1 == "::") {
            references.extend(first_segments(&tokens, i + 2));
        } else if tokens[i].1 == "super" {
            let mut j = i;
            let mut climbed = 0;
            while tokens.get(j).is_some_and(|t| t.1 == "super") && tokens.get(j + 1).is_some_and(|t| t.1 == "::") {
                climbed += 1;
                j += 2;
            }
            if climbed > 0 && climbed == depth {
                references.extend(first_segments(&tokens, j));
            }
        }
    }
    references
}

/// The top-level module of a file under `src/` and how many modules deep the file is:
/// `state.rs` and `state/mod.rs` are `state` at depth 1, `state/apply.rs` at depth 2.
fn module_of(relative_to_src: &Path) -> Option<(String, usize)> {
    let parts: Vec<String> = relative_to_src.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let first = parts.first()?;
    let name = first.strip_suffix(".rs").unwrap_or(first).to_string();
    let depth = parts.len() - usize::from(parts.last().is_some_and(|p| p == "mod.rs"));
    Some((name, depth))
}

/// Every breach of the layer order in the crate's source files `files` (path under `src/`, text).
fn layer_offences(layers: &Layers, files: &[(String, String)]) -> Vec<String> {
    let position = |m: &str| layers.order.iter().position(|l| l == m);
    let mut offences = Vec::new();
    let mut unlisted = Vec::new();
    for (path, text) in files {
        if let Some((binary, allowed)) = layers.binaries.iter().find(|(b, _)| path.starts_with(&format!("{b}/"))) {
            for (line, used) in root_references(text, "finger_ik", 0) {
                if !allowed.contains(&used) {
                    offences.push(format!(
                        "{path}:{line}: {binary} uses `{used}` (rule: {binary} uses only {}, ARCHITECTURE.md's layers block)",
                        allowed.join(", ")
                    ));
                }
            }
            continue;
        }
        let Some((module, depth)) = module_of(Path::new(path.strip_prefix("src/").unwrap_or(path))) else { continue };
        if module == "lib" || module == "bin" || module == "kinematics" {
            continue;
        }
        let Some(own) = position(&module) else {
            if !unlisted.contains(&module) {
                offences.push(format!(
                    "{path}:1: top-level module `{module}` is not in the layer order (rule: ARCHITECTURE.md's layers block lists every top-level module of src/)"
                ));
                unlisted.push(module);
            }
            continue;
        };
        for (line, imported) in root_references(&without_tests(text), "crate", depth) {
            if position(&imported).is_some_and(|p| p > own) {
                offences.push(format!(
                    "{path}:{line}: `{module}` imports `{imported}`, which is above it (rule: a module imports only modules below it in ARCHITECTURE.md's layer order)"
                ));
            }
        }
    }
    offences
}

#[test]
fn no_module_imports_one_above_it_in_the_layer_order() {
    let architecture = fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap_or_default();
    let layers = parse_layers(&architecture).expect("ARCHITECTURE.md has a ```layers block with a line `a → b → …`");
    let mut paths = Vec::new();
    rust_files(&root().join("src"), &mut paths);
    paths.sort();
    let files: Vec<(String, String)> =
        paths.iter().map(|p| (relative(p), fs::read_to_string(p).unwrap_or_default())).collect();
    assert!(files.len() >= 10, "found only {} source files", files.len());
    let offences = layer_offences(&layers, &files);
    assert!(offences.is_empty(), "the layer order: {}\n{}", layers.order.join(" → "), offences.join("\n"));
}

/// The checks themselves: the block is read, and each kind of import is found on its line.
#[test]
fn the_layer_check_catches_each_kind_of_import() {
    let markdown = "# Map\n\n```layers\nlow → mid → high\nsrc/bin/tool: low\n```\n";
    let layers = parse_layers(markdown).expect("a block");
    assert_eq!(layers.order, ["low", "mid", "high"]);
    assert_eq!(layers.binaries, [("src/bin/tool".to_string(), vec!["low".to_string()])]);
    let files = [
        ("src/low.rs".to_string(), "use crate::mid::X; // above\nuse crate::low::Y;\n".to_string()),
        (
            "src/mid/a.rs".to_string(),
            "use super::super::{low::A,\n    high::B};\nfn f() { super::b::g() }\n".to_string(),
        ),
        (
            "src/mid/mod.rs".to_string(),
            "fn f() -> crate::high::C { todo!() }\n#[cfg(test)]\nmod tests { use super::*; use crate::high::D; }\n"
                .to_string(),
        ),
        ("src/other.rs".to_string(), "use crate::low;\n".to_string()),
        ("src/bin/tool/main.rs".to_string(), "use finger_ik::{low::A, mid::B};\nuse crate::cli;\n".to_string()),
    ];
    let offences = layer_offences(&layers, &files);
    let places: Vec<&str> = offences.iter().map(|o| o.split(' ').next().unwrap_or("")).collect();
    assert_eq!(
        places,
        ["src/low.rs:1:", "src/mid/a.rs:2:", "src/mid/mod.rs:1:", "src/other.rs:1:", "src/bin/tool/main.rs:1:"],
        "{offences:#?}"
    );
    assert!(
        offences[0].contains("`low` imports `mid`, which is above it (rule: a module imports only modules below it"),
        "{}",
        offences[0]
    );
    assert!(offences[3].contains("`other` is not in the layer order"), "{}", offences[3]);
    assert!(offences[4].contains("src/bin/tool uses `mid`"), "{}", offences[4]);
}
