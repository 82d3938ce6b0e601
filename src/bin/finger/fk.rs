//! `finger fk`: forward kinematics, joint positions and tip for given joint angles.

use clap::Args;
use serde_json::{Value, json};

use crate::common::{Angles, ChainArgs, Output, angles, joints, xy};

#[derive(Args)]
pub struct FkArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Joint angles θM,θP[,θD] (coupled: θM,θP), radians or with a deg suffix.
    #[arg(long, value_parser = angles, allow_hyphen_values = true)]
    pub q: Angles,
}

pub fn run(args: &FkArgs) -> Output {
    let chain = args.chain.build()?;
    let u = chain.variables_from(&args.q.0, "--q").map_err(|e| e.to_string())?;
    let q = chain.joint_angles(&u);
    let pose = chain.pose(&q);
    let mut out = args.chain.describe(&chain);
    out.insert("q".into(), joints(&chain, &q));
    out.insert("joints".into(), Value::Array(pose.points.iter().map(|p| xy(*p)).collect()));
    out.insert("tip".into(), xy(pose.tip()));
    out.insert("tip_angle".into(), json!(pose.tip_angle));
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
    let labels = if chain.joint_count() == 2 { ["M", "I", "E", ""] } else { ["M", "P", "D", "E"] };
    let mut text = String::new();
    for (name, a) in names.iter().zip(q.iter()) {
        text += &format!("{name} = {a:+.6} rad ({:+.2}°)\n", a.to_degrees());
    }
    for (label, p) in labels.iter().zip(&pose.points) {
        text += &format!("{label}: ({:9.4}, {:9.4}) mm\n", p.x, p.y);
    }
    text += &format!("tip angle φ = {:+.6} rad ({:+.2}°)", pose.tip_angle, pose.tip_angle.to_degrees());
    Ok((Value::Object(out), text))
}
