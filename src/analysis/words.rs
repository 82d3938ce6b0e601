//! Numbers and outcomes as the cards print them: one minus sign (U+2212) for every negative
//! number, counts grouped by threes, a solver's outcome as a phrase.
//!
//! The lesson cards, the report's claims and the status line share these, so a number or an
//! outcome reads the same wherever it appears.

use crate::kinematics::Status;

/// The minus sign of every number on a card (U+2212), never the ASCII hyphen.
pub const MINUS: char = '−';

/// `v` with `decimals` decimals and a U+2212 minus, e.g. "−39.00"; a value that prints as
/// zero has no sign ("0.0000", not "−0.0000").
pub fn num(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        Some(rest) => format!("{MINUS}{rest}"),
        None => text,
    }
}

/// `v` as Rust prints it shortest (every digit it has), with a U+2212 minus, e.g. "−1.04719755".
pub fn num_shortest(v: f64) -> String {
    let text = format!("{v}");
    text.strip_prefix('-').map_or(text.clone(), |rest| format!("{MINUS}{rest}"))
}

/// A count with its digits grouped by threes with spaces, e.g. "1 000 000 000".
pub fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// A solver's outcome after `iterations` passes as a phrase, e.g. "converged after 5
/// iterations", "not found after 10 000 iterations" (the status line starts with it too).
pub fn outcome_words(status: Status, iterations: u64) -> String {
    let n = grouped(iterations);
    match status {
        Status::Converged => format!("converged after {n} iterations"),
        Status::IterationLimit => format!("not found after {n} iterations"),
        Status::Stagnated => format!("stopped after {n} iterations"),
        Status::OutOfReach => "out of reach".to_string(),
    }
}

/// Text made elsewhere (the status line's phrases) typeset for a card: every ASCII hyphen
/// right before a digit becomes the U+2212 minus, e.g. "y = -18 mm" → "y = −18 mm".
pub fn minus_signs(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        let before_digit = chars.peek().is_some_and(char::is_ascii_digit);
        out.push(if c == '-' && before_digit { MINUS } else { c });
    }
    out
}

/// How many times `part` is `whole`, in words: "3.1 times" (one decimal).
pub fn times(part: f64, whole: f64) -> String {
    format!("{} times", num(part / whole, 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_one_minus_sign_and_no_negative_zero() {
        assert_eq!(num(-39.0, 2), "−39.00");
        assert_eq!(num(67.549_981, 5), "67.54998");
        assert_eq!(num(-0.000_01, 4), "0.0000");
        assert_eq!(num_shortest(-17.997_656_16), "−17.99765616");
        assert_eq!(outcome_words(Status::IterationLimit, 10_000), "not found after 10 000 iterations");
        assert_eq!(times(0.031, 0.01), "3.1 times");
        assert_eq!(minus_signs("(12, -18) mm, x-range, -x"), "(12, −18) mm, x-range, -x");
    }
}
