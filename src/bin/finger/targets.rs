//! The list of targets `finger ik --targets-file` reads: `[[x,y],…]` in mm, as JSON.

use std::fmt;

use nalgebra::Point2;
use serde_json::Value;

/// Why a list of targets could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetListError {
    /// What is wrong, e.g. "entry 3 is not a pair [x, y]".
    pub problem: String,
}

impl fmt::Display for TargetListError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let problem = &self.problem;
        write!(f, "target list: {problem} (give a JSON array of [x, y] pairs in mm, e.g. [[12,-18],[30,-20]])")
    }
}

impl std::error::Error for TargetListError {}

/// Reads `[[x,y],…]` from a JSON file, with readable errors for every way it can be wrong.
pub fn read_targets(path: &std::path::Path) -> Result<Vec<Point2<f64>>, String> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("targets file {shown}: cannot read it ({e})"))?;
    parse_targets(&text).map_err(|e| format!("targets file {shown}: {e}"))
}

/// Parses `[[x,y],…]` (mm), checking the shape and that every coordinate is finite.
pub fn parse_targets(text: &str) -> Result<Vec<Point2<f64>>, TargetListError> {
    let bad = |problem: String| TargetListError { problem };
    let value: Value = serde_json::from_str(text).map_err(|e| bad(format!("not valid JSON ({e})")))?;
    let Value::Array(items) = value else {
        return Err(bad("the top level is not an array".into()));
    };
    let mut out = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let pair = match item {
            Value::Array(p) if p.len() == 2 => p,
            _ => return Err(bad(format!("entry {i} is {item}, not a pair [x, y]"))),
        };
        let mut xy = [0.0; 2];
        for (k, c) in pair.iter().enumerate() {
            match c.as_f64() {
                Some(v) if v.is_finite() => xy[k] = v,
                _ => return Err(bad(format!("entry {i} has {c}, not a finite number of mm"))),
            }
        }
        out.push(Point2::new(xy[0], xy[1]));
    }
    Ok(out)
}
