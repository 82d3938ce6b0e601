//! The number and list syntax people type: `-0.52`, `-30deg`, `12,-18`, `13,-18 14,-18`.
//!
//! Angles are radians unless they carry a `deg` (or `°`) suffix; a `rad` suffix is allowed.
//! Every failure is a [`SyntaxError`] naming the input, the rule and a hint.

use std::fmt;

/// Why a piece of text is not a valid number, angle or list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SyntaxError {
    /// What was being read, e.g. "--target".
    pub what: String,
    /// The text that was rejected.
    pub input: String,
    /// The rule it broke and a hint.
    pub rule: String,
}

impl fmt::Display for SyntaxError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {:?}: {}", self.what, self.input, self.rule)
    }
}

impl std::error::Error for SyntaxError {}

fn error(what: &str, input: &str, rule: &str) -> SyntaxError {
    SyntaxError { what: what.to_string(), input: input.to_string(), rule: rule.to_string() }
}

/// A finite number, e.g. `-18` or `0.01`.
///
/// ```
/// use finger_ik::syntax::parse_number;
/// assert_eq!(parse_number("-18", "--wall-y"), Ok(-18.0));
/// assert!(parse_number("inf", "--tol").is_err());
/// ```
pub fn parse_number(text: &str, what: &str) -> Result<f64, SyntaxError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(error(what, text, "is empty (type a number like 12.5)"));
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(error(what, text, "must be a finite number (e.g. 12.5)")),
        Err(_) => Err(error(what, text, "is not a number (write it like 12.5 or -18)")),
    }
}

/// A whole count, e.g. an iteration cap `10000` (digits only, at most 18 of them).
///
/// ```
/// use finger_ik::syntax::parse_count;
/// assert_eq!(parse_count(" 10000 ", "max iterations"), Ok(10_000));
/// assert!(parse_count("1e3", "max iterations").is_err());
/// assert!(parse_count("-1", "max iterations").is_err());
/// ```
pub fn parse_count(text: &str, what: &str) -> Result<u64, SyntaxError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(error(what, text, "is empty (type a whole number like 10000)"));
    }
    if !t.bytes().all(|b| b.is_ascii_digit()) {
        return Err(error(what, text, "is not a whole number (digits only, like 10000)"));
    }
    if t.len() > 18 {
        return Err(error(what, text, "is too large (at most 18 digits; 1000000000 is already a very long run)"));
    }
    t.parse::<u64>().map_err(|_| error(what, text, "is not a whole number (digits only, like 10000)"))
}

/// An angle: radians, or degrees with a `deg`/`°` suffix, e.g. `-0.52`, `-30deg`.
///
/// ```
/// use finger_ik::syntax::parse_angle;
/// assert_eq!(parse_angle("-30deg", "--q"), Ok((-30f64).to_radians()));
/// assert_eq!(parse_angle("0.5rad", "--q"), Ok(0.5));
/// ```
pub fn parse_angle(text: &str, what: &str) -> Result<f64, SyntaxError> {
    let t = text.trim();
    let (number, degrees) = if let Some(n) = t.strip_suffix("deg").or_else(|| t.strip_suffix('°')) {
        (n, true)
    } else if let Some(n) = t.strip_suffix("rad") {
        (n, false)
    } else {
        (t, false)
    };
    let v = number
        .trim()
        .parse::<f64>()
        .map_err(|_| error(what, text, "is not an angle (write radians like -0.52, or degrees like -30deg)"))?;
    let v = if degrees { v.to_radians() } else { v };
    if v.is_finite() { Ok(v) } else { Err(error(what, text, "must be a finite angle (e.g. -0.52 or -30deg)")) }
}

/// An angle typed where degrees are the unit (a limit's field): degrees, with or without a
/// `deg`/`°` suffix, or radians with a `rad` suffix, e.g. `-120`, `-120deg`, `-2.0944rad`.
///
/// ```
/// use finger_ik::syntax::parse_degrees;
/// assert_eq!(parse_degrees("-120", "PIP min"), Ok((-120f64).to_radians()));
/// assert_eq!(parse_degrees(" -2.0944rad ", "PIP min"), Ok(-2.0944));
/// assert_eq!(parse_degrees("10°", "IP max"), Ok(10f64.to_radians()));
/// assert!(parse_degrees("-2π/3", "PIP min").is_err());
/// ```
pub fn parse_degrees(text: &str, what: &str) -> Result<f64, SyntaxError> {
    let t = text.trim();
    let (number, radians) = match t.strip_suffix("rad") {
        Some(n) => (n, true),
        None => (t.strip_suffix("deg").or_else(|| t.strip_suffix('°')).unwrap_or(t), false),
    };
    let hint = "is not an angle (write degrees like -120, or radians with rad like -2.0944rad)";
    if number.trim().is_empty() {
        return Err(error(what, text, "is empty (write degrees like -120, or radians with rad like -2.0944rad)"));
    }
    let v = number.trim().parse::<f64>().map_err(|_| error(what, text, hint))?;
    let v = if radians { v } else { v.to_radians() };
    if v.is_finite() { Ok(v) } else { Err(error(what, text, "must be a finite angle (e.g. -120 or -2.0944rad)")) }
}

/// A comma-separated list, each item read by `item`, e.g. `-0.52,0`.
pub fn parse_list(
    text: &str,
    what: &str,
    item: fn(&str, &str) -> Result<f64, SyntaxError>,
) -> Result<Vec<f64>, SyntaxError> {
    if text.trim().is_empty() {
        return Err(error(what, text, "is empty (give comma-separated values like -0.52,0)"));
    }
    text.split(',').map(|part| item(part, what)).collect()
}

/// A point `x,y` in mm, e.g. `12,-18`.
///
/// ```
/// use finger_ik::syntax::parse_point;
/// assert_eq!(parse_point("12,-18", "--target"), Ok([12.0, -18.0]));
/// assert!(parse_point("12", "--target").is_err());
/// ```
pub fn parse_point(text: &str, what: &str) -> Result<[f64; 2], SyntaxError> {
    match parse_list(text, what, parse_number)?.as_slice() {
        &[x, y] => Ok([x, y]),
        values => {
            Err(error(what, text, &format!("needs exactly two numbers x,y in mm, got {} (e.g. 12,-18)", values.len())))
        }
    }
}

/// Points separated by spaces or semicolons, e.g. `13,-18 14,-18`.
pub fn parse_points(text: &str, what: &str) -> Result<Vec<[f64; 2]>, SyntaxError> {
    let points: Vec<&str> = text.split([' ', ';']).filter(|s| !s.is_empty()).collect();
    if points.is_empty() {
        return Err(error(what, text, "is empty (give points like \"13,-18 14,-18\")"));
    }
    points.into_iter().map(|p| parse_point(p, what)).collect()
}
