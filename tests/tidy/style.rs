//! The style sheet's blocks close: `www/style.css` is read in parts (one block per feature at its
//! end), and a merge that drops a closing brace silently nests every later rule inside the last
//! media query. Each section comment (`/* --- name: … --- */`) starts at the top level, and the
//! braces balance (comments and strings left out).

use std::fs;

#[test]
fn every_block_of_the_style_sheet_closes_before_the_next_section() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/www/style.css");
    let css = fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {path}: {e}"));
    let (mut depth, mut problems) = (0i32, Vec::new());
    let (mut in_comment, mut in_string) = (false, None::<char>);
    let mut chars = css.chars().peekable();
    let mut line = 1;
    let mut at_line_start = true;
    while let Some(c) = chars.next() {
        if in_comment {
            if c == '*' && chars.peek() == Some(&'/') {
                chars.next();
                in_comment = false;
            }
        } else if let Some(q) = in_string {
            if c == q {
                in_string = None;
            }
        } else if c == '/' && chars.peek() == Some(&'*') {
            chars.next();
            in_comment = true;
            if at_line_start && chars.clone().take(4).collect::<String>() == " ---" && depth != 0 {
                problems.push(format!("www/style.css:{line}: a section starts inside a block (depth {depth})"));
            }
        } else if c == '"' || c == '\'' {
            in_string = Some(c);
        } else if c == '{' {
            depth += 1;
        } else if c == '}' {
            depth -= 1;
            if depth < 0 {
                problems.push(format!("www/style.css:{line}: a brace closes no block"));
                depth = 0;
            }
        }
        at_line_start = c == '\n';
        if c == '\n' {
            line += 1;
        }
    }
    if depth != 0 {
        problems.push(format!("www/style.css: {depth} block(s) never close"));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
