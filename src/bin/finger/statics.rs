//! `finger statics`: the joint torques τ = Jᵀ·F that hold a fingertip force, and the strongest
//! press into the wall below the tip that the joints' torque limits allow.

use clap::Args;
use finger_ik::kinematics::{Chain, DEFAULT_MAX_TORQUE_NMM, ForcePolygon, PressOutcome, Variables};
use finger_ik::syntax::{parse_list, parse_number};
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angles, number};

#[derive(Args)]
pub struct StaticsArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Joint angles θM,θP[,θD] (coupled: θM,θP), radians or with a deg suffix.
    #[arg(long, value_parser = angles, allow_hyphen_values = true)]
    pub q: Angles,
    /// The force Fx,Fy in N that the fingertip exerts on the object, e.g. 0,-10 to press 10 N
    /// down into the wall.
    #[arg(long, value_parser = force, allow_hyphen_values = true, default_value = "0,-10")]
    pub force: Force,
    /// Torque limits |τ| ≤ τmax of the joints in N·mm, palm first, e.g. 1000,1000,1000 (the
    /// default when only --friction is given: equal round numbers, not a measurement). Either
    /// this or --friction asks for the strongest press.
    #[arg(long, value_parser = limits, allow_hyphen_values = true)]
    pub max_torques: Option<Limits>,
    /// The wall's friction coefficient μ ≥ 0 (0 when only --max-torques is given: a frictionless wall).
    #[arg(long, value_parser = number, allow_hyphen_values = true)]
    pub friction: Option<f64>,
}

/// A force Fx,Fy in N.
#[derive(Clone)]
pub struct Force(pub [f64; 2]);

fn force(text: &str) -> Result<Force, String> {
    match parse_list(text, "force", parse_number).map_err(|e| e.to_string())?.as_slice() {
        &[x, y] => Ok(Force([x, y])),
        values => {
            Err(format!("force \"{text}\": needs exactly two numbers Fx,Fy in N, got {} (e.g. 0,-10)", values.len()))
        }
    }
}

/// Torque limits in N·mm, one per joint.
#[derive(Clone)]
pub struct Limits(pub Vec<f64>);

fn limits(text: &str) -> Result<Limits, String> {
    parse_list(text, "torque limits", parse_number).map(Limits).map_err(|e| e.to_string())
}

pub fn run(args: &StaticsArgs) -> Output {
    let chain = args.chain.build()?;
    let u = chain.variables_from(&args.q.0, "--q").map_err(|e| e.to_string())?;
    let f = args.force.0;
    let tau = chain.generalised_forces(&u, f).map_err(|e| e.to_string())?;
    let names = variable_names(&chain);
    let mut out = args.chain.describe(&chain);
    out.insert("q".into(), json!(u.as_slice()[..chain.dof()]));
    out.insert("force_n".into(), json!(f));
    out.insert("torques_nmm".into(), json!(tau.as_slice()[..chain.dof()]));
    let mut text = format!("tip force F = ({:.3}, {:.3}) N\n", f[0], f[1]);
    for (name, t) in names.iter().zip(tau.iter()) {
        text += &format!("{name}: {t:+.3} N·mm\n");
    }
    if args.max_torques.is_some() || args.friction.is_some() {
        text += &press(&chain, &u, args, &mut out)?;
    }
    Ok((Value::Object(out), text.trim_end().to_string()))
}

/// What each torque is: the joint's, or in the coupled model the coupled variable's effort.
fn variable_names(chain: &Chain) -> Vec<String> {
    let joints = finger_ik::kinematics::joint_names(chain.joint_count());
    match chain.model() {
        finger_ik::kinematics::Model::Free => joints.iter().map(|j| format!("τ at {j}")).collect(),
        finger_ik::kinematics::Model::Coupled { .. } => {
            vec!["τ at MCP".to_string(), "τP + k·τD (the coupled PIP+DIP effort)".to_string()]
        }
    }
}

/// The strongest press: adds its fields to `out` and returns its lines of text.
fn press(
    chain: &Chain,
    u: &Variables,
    args: &StaticsArgs,
    out: &mut serde_json::Map<String, Value>,
) -> Result<String, String> {
    let default = vec![DEFAULT_MAX_TORQUE_NMM; chain.joint_count()];
    let max = args.max_torques.as_ref().map_or(&default, |l| &l.0);
    let mu = args.friction.unwrap_or(0.0);
    let press = chain.strongest_press(u, max, mu).map_err(|e| e.to_string())?;
    out.insert("max_torques_nmm".into(), json!(max));
    out.insert("friction".into(), json!(mu));
    out.insert("max_press".into(), json!(press.outcome.describe()));
    let mut text = format!("torque limits {max:?} N·mm, friction μ = {mu}\n{}\n", press.outcome.describe());
    match &press.outcome {
        PressOutcome::Strongest { normal_n, tangential_n, binding } => {
            out.insert("max_press_n".into(), json!(normal_n));
            out.insert("max_press_force".into(), json!([tangential_n, -normal_n]));
            out.insert("binding".into(), json!(binding));
        }
        PressOutcome::Unbounded { direction } => {
            out.insert("max_press_n".into(), Value::Null);
            out.insert("max_press_unbounded".into(), json!(true));
            out.insert("max_press_direction".into(), json!(direction));
            out.insert("binding".into(), json!([]));
        }
    }
    match &press.polygon {
        ForcePolygon::Vertices(v) => {
            out.insert("polygon".into(), json!(v));
            let points: Vec<String> = v.iter().map(|p| format!("({:.2}, {:.2})", p[0], p[1])).collect();
            text += &format!("holdable forces: the polygon {} N", points.join(" "));
        }
        ForcePolygon::Unbounded => {
            out.insert("polygon".into(), Value::Null);
            text += "holdable forces: an unbounded strip (a singular pose: some force loads no joint)";
        }
    }
    Ok(text)
}
