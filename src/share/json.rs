//! The scene as a flat JSON object: writing a string literal, and a strict reader of one flat object.

use std::fmt::Write as _;

/// Writes a JSON string literal.
pub(super) fn json_string(text: &str, out: &mut String) {
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if u32::from(c) < 0x20 || c == '<' || c == '>' || c == '&' => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

/// A strict reader of one flat JSON object whose values are strings, numbers, booleans, null
/// or arrays of numbers. Each value comes back as the text the query string would carry:
/// numbers as written, arrays comma-joined, `true`/`false` as `1`/`0`, null as empty.
pub(super) fn parse_flat_object(text: &str) -> Result<Vec<(String, String)>, String> {
    let mut r = Reader { s: text.as_bytes(), i: 0 };
    r.space();
    r.expect(b'{')?;
    let mut pairs = Vec::new();
    r.space();
    if r.peek() == Some(b'}') {
        r.i += 1;
    } else {
        loop {
            r.space();
            let key = r.string()?;
            r.space();
            r.expect(b':')?;
            r.space();
            let value = r.value()?;
            pairs.push((key, value));
            r.space();
            match r.next() {
                Some(b',') => continue,
                Some(b'}') => break,
                _ => return Err(format!("expected , or }} at byte {}", r.i.saturating_sub(1))),
            }
        }
    }
    r.space();
    if r.i < r.s.len() {
        return Err(format!("text after the object at byte {}", r.i));
    }
    Ok(pairs)
}

struct Reader<'a> {
    s: &'a [u8],
    i: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let b = self.peek();
        self.i += 1;
        b
    }

    fn space(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.i += 1;
        }
    }

    fn expect(&mut self, want: u8) -> Result<(), String> {
        match self.next() {
            Some(b) if b == want => Ok(()),
            _ => Err(format!("expected '{}' at byte {}", char::from(want), self.i.saturating_sub(1))),
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = String::new();
        loop {
            let start = self.i;
            // Copy a run of plain bytes at once (it is valid UTF-8: it came from a &str and
            // stops only at ASCII bytes).
            while let Some(b) = self.peek() {
                if b == b'"' || b == b'\\' || b < 0x20 {
                    break;
                }
                self.i += 1;
            }
            out.push_str(&String::from_utf8_lossy(self.s.get(start..self.i).unwrap_or_default()));
            match self.next() {
                Some(b'"') => return Ok(out),
                Some(b'\\') => {
                    let c = match self.next() {
                        Some(b'"') => '"',
                        Some(b'\\') => '\\',
                        Some(b'/') => '/',
                        Some(b'n') => '\n',
                        Some(b't') => '\t',
                        Some(b'r') => '\r',
                        Some(b'b') => '\u{8}',
                        Some(b'f') => '\u{c}',
                        Some(b'u') => {
                            let hex = self.s.get(self.i..self.i + 4).and_then(|h| std::str::from_utf8(h).ok());
                            let code = hex.and_then(|h| u32::from_str_radix(h, 16).ok());
                            self.i += 4;
                            code.and_then(char::from_u32).unwrap_or('\u{fffd}')
                        }
                        _ => return Err(format!("bad escape in a string at byte {}", self.i.saturating_sub(1))),
                    };
                    out.push(c);
                }
                _ => return Err(format!("unterminated string at byte {start}")),
            }
        }
    }

    fn number(&mut self) -> Result<String, String> {
        let start = self.i;
        while matches!(self.peek(), Some(b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')) {
            self.i += 1;
        }
        match std::str::from_utf8(self.s.get(start..self.i).unwrap_or_default()) {
            Ok(t) if !t.is_empty() => Ok(t.to_string()),
            _ => Err(format!("expected a value at byte {start}")),
        }
    }

    fn word(&mut self, word: &str) -> bool {
        let end = self.i + word.len();
        if self.s.get(self.i..end) == Some(word.as_bytes()) {
            self.i = end;
            true
        } else {
            false
        }
    }

    fn value(&mut self) -> Result<String, String> {
        match self.peek() {
            Some(b'"') => self.string(),
            Some(b'[') => {
                self.i += 1;
                let mut items = Vec::new();
                self.space();
                if self.peek() == Some(b']') {
                    self.i += 1;
                    return Ok(String::new());
                }
                loop {
                    self.space();
                    items.push(self.number()?);
                    self.space();
                    match self.next() {
                        Some(b',') => continue,
                        Some(b']') => return Ok(items.join(",")),
                        _ => return Err(format!("expected , or ] at byte {}", self.i.saturating_sub(1))),
                    }
                }
            }
            _ if self.word("true") => Ok("1".into()),
            _ if self.word("false") => Ok("0".into()),
            _ if self.word("null") => Ok(String::new()),
            _ => self.number(),
        }
    }
}
