//! Shared argument types of the `finger` subcommands: the chain, number syntax, JSON helpers.

use clap::{Args, ValueEnum};
use finger_ik::kinematics::{Chain, ChainSpec, Finger, Model, REPORT_COUPLING};
use finger_ik::syntax::{parse_angle, parse_list, parse_number, parse_point};
use nalgebra::Point2;
use serde_json::{Value, json};

/// What every subcommand returns: the JSON object and the readable text.
pub type Output = Result<(Value, String), String>;

#[derive(Clone, Copy, ValueEnum)]
pub enum FingerArg {
    Index,
    Middle,
    Ring,
    Little,
    Thumb,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum ModelArg {
    /// Every joint independent.
    Free,
    /// θD = k·θP (the report's constrained model, k = 2/3).
    Coupled,
}

#[derive(Clone)]
pub struct Angles(pub Vec<f64>);

pub fn angles(text: &str) -> Result<Angles, String> {
    parse_list(text, "angles", parse_angle).map(Angles).map_err(|e| e.to_string())
}

/// A comma-separated list of lengths in mm.
#[derive(Clone)]
pub struct Lengths(pub Vec<f64>);

pub fn lengths(text: &str) -> Result<Lengths, String> {
    parse_list(text, "lengths", parse_number).map(Lengths).map_err(|e| e.to_string())
}

pub fn angle(text: &str) -> Result<f64, String> {
    parse_angle(text, "angle").map_err(|e| e.to_string())
}

pub fn point(text: &str) -> Result<[f64; 2], String> {
    parse_point(text, "point").map_err(|e| e.to_string())
}

pub fn number(text: &str) -> Result<f64, String> {
    parse_number(text, "number").map_err(|e| e.to_string())
}

#[derive(Args)]
pub struct ChainArgs {
    /// Which finger (phalanx lengths from Buryanov & Kotiuk).
    #[arg(long, value_enum, default_value = "index")]
    pub finger: FingerArg,
    /// The joint model.
    #[arg(long, value_enum, default_value = "free")]
    pub model: ModelArg,
    /// The ratio k of the coupled model θD = k·θP (from −100 to 100).
    #[arg(long, value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_COUPLING)]
    pub coupling: f64,
    /// Custom phalanx lengths in mm (each 1 to 500), proximal first, e.g. 40,22,16.
    #[arg(long, value_parser = lengths, allow_hyphen_values = true)]
    pub lengths: Option<Lengths>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

impl ChainArgs {
    pub fn finger(&self) -> Finger {
        match self.finger {
            FingerArg::Index => Finger::Index,
            FingerArg::Middle => Finger::Middle,
            FingerArg::Ring => Finger::Ring,
            FingerArg::Little => Finger::Little,
            FingerArg::Thumb => Finger::Thumb,
        }
    }

    pub fn model(&self) -> Model {
        match self.model {
            ModelArg::Free => Model::Free,
            ModelArg::Coupled => Model::Coupled { ratio: self.coupling },
        }
    }

    pub fn build(&self) -> Result<Chain, String> {
        let mut spec = ChainSpec::finger(self.finger(), self.model());
        if let Some(Lengths(l)) = &self.lengths {
            spec.lengths.clone_from(l);
        }
        spec.build().map_err(|e| e.to_string())
    }

    /// The fields every JSON answer starts with.
    pub fn describe(&self, chain: &Chain) -> serde_json::Map<String, Value> {
        let mut m = serde_json::Map::new();
        m.insert("finger".into(), json!(self.finger().name()));
        m.insert("model".into(), json!(chain.model().name()));
        if let Model::Coupled { ratio } = chain.model() {
            m.insert("coupling".into(), json!(ratio));
        }
        m.insert("lengths".into(), json!(chain.lengths()));
        m
    }
}

pub fn xy(p: Point2<f64>) -> Value {
    json!([p.x, p.y])
}

pub fn joints(chain: &Chain, q: &nalgebra::Vector3<f64>) -> Value {
    json!(q.as_slice()[..chain.joint_count()])
}

/// A checked report claim as JSON: id, statement, the report's value, the exact one, verdict, reason.
pub fn claim_json(c: &finger_ik::analysis::claims::Claim) -> Value {
    json!({
        "id": c.id,
        "statement": c.statement,
        "report": c.report,
        "exact": c.exact,
        "verdict": c.verdict.name(),
        "reason": c.reason,
    })
}
