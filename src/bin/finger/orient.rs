//! `finger orient`: the distal-phalanx angles φ with which the tip reaches a point.

use clap::Args;
use finger_ik::analysis::orientation::reachable_orientations;
use nalgebra::Point2;
use serde_json::{Value, json};

use crate::common::{ChainArgs, Output, joints, point};

#[derive(Args)]
pub struct OrientArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The point x,y in mm, e.g. --at=40,-30.
    #[arg(long, value_parser = point, allow_hyphen_values = true)]
    pub at: [f64; 2],
}

pub fn run(args: &OrientArgs) -> Output {
    let chain = args.chain.build()?;
    let p = Point2::new(args.at[0], args.at[1]);
    let o = reachable_orientations(&chain, p).map_err(|e| e.to_string())?;
    let mut out = args.chain.describe(&chain);
    out.insert("at".into(), json!(args.at));
    out.insert("ranges".into(), json!(o.ranges));
    out.insert("poses".into(), Value::Array(o.poses.iter().map(|q| joints(&chain, q)).collect()));
    let mut text = format!(
        "point ({}, {}) mm, {} finger, {} model: ",
        args.at[0],
        args.at[1],
        args.chain.finger().name(),
        chain.model().name()
    );
    if o.ranges.is_empty() {
        text += "unreachable (no pose inside the limits puts the tip there)";
    } else {
        text += "distal phalanx angle φ = θM+θP+θD (mod 360°)\n";
        for (r, q) in o.ranges.iter().zip(&o.poses) {
            let pose: Vec<String> = q.as_slice()[..chain.joint_count()].iter().map(|a| format!("{a:+.6}")).collect();
            if r[0] == r[1] {
                text +=
                    &format!("  φ = {:+.6} rad ({:+.2}°), pose ({}) rad\n", r[0], r[0].to_degrees(), pose.join(", "));
            } else {
                text += &format!(
                    "  {:+.6} ≤ φ ≤ {:+.6} rad ({:+.2}° … {:+.2}°, width {:.2}°), e.g. pose ({}) rad\n",
                    r[0],
                    r[1],
                    r[0].to_degrees(),
                    r[1].to_degrees(),
                    (r[1] - r[0]).to_degrees(),
                    pose.join(", ")
                );
            }
        }
        text = text.trim_end().to_string();
    }
    Ok((Value::Object(out), text))
}
