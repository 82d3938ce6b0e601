//! No import cycles inside a folder: the files (and sub-folders) of each module folder of `src/`
//! may use each other only one way, so each folder reads bottom to top like the layers. A file
//! uses a sibling through `super::sibling` (as many `super`s as it is deep below the folder) or
//! through the folder's absolute path (`crate::state::sibling`); its tests aside.

use std::collections::BTreeMap;
use std::fs;

use super::layers::{first_segments, root_references, tokens};
use super::{root, rust_files, without_tests};

/// The siblings each child of a folder uses: child name → (used sibling → first line).
type Uses = BTreeMap<String, BTreeMap<String, usize>>;

/// The names after the path `folder_path` (e.g. `crate::state`) in `text`, with their lines.
fn absolute_references(text: &str, folder_path: &[&str]) -> Vec<(usize, String)> {
    let tokens = tokens(text);
    let mut references = Vec::new();
    'start: for i in 0..tokens.len() {
        if i > 0 && tokens[i - 1].1 == "::" {
            continue;
        }
        let mut j = i;
        for (k, segment) in folder_path.iter().enumerate() {
            if k > 0 {
                if tokens.get(j).is_none_or(|t| t.1 != "::") {
                    continue 'start;
                }
                j += 1;
            }
            if tokens.get(j).is_none_or(|t| t.1 != *segment) {
                continue 'start;
            }
            j += 1;
        }
        if tokens.get(j).is_some_and(|t| t.1 == "::") {
            references.extend(first_segments(&tokens, j + 1));
        }
    }
    references
}

/// The uses between the children of one folder. `files`: each file's path below the folder
/// (`a.rs`, `b/mod.rs`, `b/c.rs`) and its text; `folder_path`: the folder's absolute path.
fn sibling_uses(files: &[(String, String)], folder_path: &[&str]) -> Uses {
    let children: Vec<String> = files
        .iter()
        .filter_map(|(p, _)| p.split('/').next())
        .map(|c| c.strip_suffix(".rs").unwrap_or(c).to_string())
        .filter(|c| c != "mod" && c != "lib")
        .collect();
    let mut uses = Uses::new();
    for (path, text) in files {
        let parts: Vec<&str> = path.split('/').collect();
        let child = parts[0].strip_suffix(".rs").unwrap_or(parts[0]).to_string();
        if child == "mod" || child == "lib" {
            continue;
        }
        // `a.rs` and `b/mod.rs` are one module below the folder, `b/c.rs` two.
        let depth = parts.len() - usize::from(parts.last().is_some_and(|p| *p == "mod.rs"));
        let code = without_tests(text);
        let mut found = root_references(&code, "\u{0}", depth);
        found.extend(absolute_references(&code, folder_path));
        for (line, name) in found {
            if name != child && children.contains(&name) {
                uses.entry(child.clone()).or_default().entry(name).or_insert(line);
            }
        }
    }
    uses
}

/// Each cycle among the children, as `a → b → a`, found by depth-first search.
fn cycles(uses: &Uses) -> Vec<Vec<String>> {
    fn visit(node: &str, uses: &Uses, stack: &mut Vec<String>, done: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        if let Some(at) = stack.iter().position(|s| s == node) {
            let mut cycle = stack[at..].to_vec();
            cycle.push(node.to_string());
            out.push(cycle);
            return;
        }
        if done.iter().any(|d| d == node) {
            return;
        }
        stack.push(node.to_string());
        for next in uses.get(node).into_iter().flat_map(|m| m.keys()) {
            visit(next, uses, stack, done, out);
        }
        stack.pop();
        done.push(node.to_string());
    }
    let (mut done, mut out) = (Vec::new(), Vec::new());
    for node in uses.keys() {
        visit(node, uses, &mut Vec::new(), &mut done, &mut out);
    }
    out
}

/// The message for each cycle of one folder, naming the file and line of each use in it.
fn cycle_offences(folder: &str, uses: &Uses) -> Vec<String> {
    cycles(uses)
        .iter()
        .map(|cycle| {
            let places: Vec<String> = cycle
                .windows(2)
                .map(|w| format!("{folder}/{}: uses `{}` (line {})", w[0], w[1], uses[&w[0]][&w[1]]))
                .collect();
            format!(
                "{folder}: {} (rule: the files of a folder use each other one way only; {})",
                cycle.join(" → "),
                places.join("; ")
            )
        })
        .collect()
}

#[test]
fn no_folder_of_src_has_an_import_cycle() {
    let src = root().join("src");
    let mut paths = Vec::new();
    rust_files(&src, &mut paths);
    let mut folders: BTreeMap<String, Vec<(String, String)>> = BTreeMap::new();
    for path in &paths {
        let Ok(below) = path.strip_prefix(&src) else { continue };
        let text = fs::read_to_string(path).unwrap_or_default();
        // Every folder above the file that is a module folder (it has a mod.rs, or is src/ itself).
        let parts: Vec<String> = below.iter().map(|p| p.to_string_lossy().into_owned()).collect();
        for cut in 0..parts.len() {
            let folder = parts[..cut].join("/");
            let dir = if folder.is_empty() { src.clone() } else { src.join(&folder) };
            if cut > 0 && !dir.join("mod.rs").exists() {
                continue;
            }
            folders.entry(folder).or_default().push((parts[cut..].join("/"), text.clone()));
        }
    }
    assert!(folders.len() >= 8, "found only {} module folders", folders.len());
    let mut offences = Vec::new();
    for (folder, files) in &folders {
        if folder.starts_with("bin") {
            continue;
        }
        // The kinematics package's root is src/kinematics/mod.rs: its path from `crate` is empty.
        let module_path: Vec<&str> = if folder == "kinematics" || folder.starts_with("kinematics/") {
            folder.split('/').skip(1).collect()
        } else {
            folder.split('/').filter(|s| !s.is_empty()).collect()
        };
        let absolute: Vec<&str> = std::iter::once("crate").chain(module_path).collect();
        let name = if folder.is_empty() { "src".to_string() } else { format!("src/{folder}") };
        offences.extend(cycle_offences(&name, &sibling_uses(files, &absolute)));
    }
    assert!(offences.is_empty(), "{}", offences.join("\n"));
}

/// The check itself: a use through `super::`, through the folder's absolute path and from a
/// sub-folder's file each count; a cycle is named with its lines; tests aside.
#[test]
fn a_cycle_between_siblings_is_named_with_its_lines() {
    let files = [
        ("a.rs".to_string(), "use super::b::X;\n".to_string()),
        ("b/mod.rs".to_string(), "mod inner;\n".to_string()),
        ("b/inner.rs".to_string(), "fn f() { crate::f::c::g() }\n".to_string()),
        (
            "c.rs".to_string(),
            "//! c\nuse super::{a::Y, d};\n#[cfg(test)]\nmod tests { use super::super::b; }\n".to_string(),
        ),
        ("d.rs".to_string(), "use super::super::a;\n".to_string()),
        ("mod.rs".to_string(), "mod a; mod b; mod c; mod d;\n".to_string()),
    ];
    let uses = sibling_uses(&files, &["crate", "f"]);
    assert_eq!(uses["a"].keys().collect::<Vec<_>>(), ["b"]);
    assert_eq!(uses["b"].keys().collect::<Vec<_>>(), ["c"]);
    assert_eq!(uses["c"].keys().collect::<Vec<_>>(), ["a", "d"], "the tests' use of b is aside");
    assert!(!uses.contains_key("d"), "two supers from d.rs climb above the folder");
    let offences = cycle_offences("src/f", &uses);
    assert_eq!(offences.len(), 1, "{offences:#?}");
    assert!(offences[0].starts_with("src/f: a → b → c → a (rule:"), "{}", offences[0]);
    assert!(offences[0].contains("src/f/b: uses `c` (line 1)"), "{}", offences[0]);
}
