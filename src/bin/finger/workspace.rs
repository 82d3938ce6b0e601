//! `finger workspace`: the exact reachable workspace of the fingertip, its extremes and boundary.

use std::time::Instant;

use clap::Args;
use finger_ik::analysis::orientation::region_with_tip_angle;
use finger_ik::analysis::solid::CleanWorkspace;
use finger_ik::analysis::workspace::{Extreme, Workspace, describe_roles};
use finger_ik::kinematics::{Chain, angle_symbols};
use serde_json::{Value, json};

use crate::common::{ChainArgs, Output, joints, xy};

#[derive(Args)]
pub struct WorkspaceArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Also the sub-region reachable with this distal-phalanx angle φ = θM+θP+θD
    /// (radians or with a deg suffix, e.g. -90deg: the distal phalanx pointing straight down).
    #[arg(long = "tip-angle", value_parser = angle, allow_hyphen_values = true)]
    pub tip_angle: Option<f64>,
    /// Also the clean workspace: where the tip goes with no joint inside the solid wall y = h
    /// ("clean_area_mm2", "clean_extremes", "clean_loops").
    #[arg(long = "solid-wall")]
    pub solid_wall: bool,
    /// The wall line y = h in mm, below M (h < 0), for --solid-wall.
    #[arg(long = "wall-y", value_parser = crate::common::number, allow_hyphen_values = true, default_value_t = finger_ik::kinematics::REPORT_WALL_Y)]
    pub wall_y: f64,
}

fn angle(text: &str) -> Result<f64, String> {
    finger_ik::syntax::parse_angle(text, "--tip-angle").map_err(|e| e.to_string())
}

fn extreme_json(chain: &Chain, e: &Extreme) -> Value {
    json!({"value": e.value, "q": joints(chain, &e.q), "tip": xy(e.tip)})
}

fn pose_text(chain: &Chain, e: &Extreme) -> String {
    let names = angle_symbols(chain.joint_count());
    let angles: Vec<String> =
        names.iter().zip(e.q.iter()).map(|(n, a)| format!("{n} = {a:+.6} rad ({:+.2}°)", a.to_degrees())).collect();
    format!("{} at tip ({:.4}, {:.4}) mm", angles.join(", "), e.tip.x, e.tip.y)
}

pub fn run(args: &WorkspaceArgs) -> Output {
    let chain = args.chain.build()?;
    let started = Instant::now();
    let ws = Workspace::of(&chain);
    let elapsed = started.elapsed().as_secs_f64() * 1e3;
    let mut out = args.chain.describe(&chain);
    let mut extremes = serde_json::Map::new();
    for (name, e) in ws.extremes() {
        out.insert(name.into(), json!(e.value));
        extremes.insert(name.into(), extreme_json(&chain, e));
    }
    out.insert("area".into(), json!(ws.area()));
    out.insert("extremes".into(), Value::Object(extremes));
    let outer: Vec<Value> = ws.boundary_points().map(|p| xy(*p)).collect();
    let loops: Vec<Value> = ws
        .region
        .loops
        .iter()
        .map(|l| {
            json!({
                "hole": l.hole,
                "points": l.points.iter().map(|p| xy(*p)).collect::<Vec<_>>(),
                "arcs": l.arcs.iter().map(|a| json!({
                    "label": describe_roles(&a.roles, chain.joint_count()),
                    "first": a.first,
                    "last": a.last,
                    "q_start": joints(&chain, &a.q_start),
                    "q_end": joints(&chain, &a.q_end),
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    out.insert("boundary".into(), Value::Array(outer));
    out.insert("loops".into(), Value::Array(loops));
    out.insert("closure_gap".into(), json!(ws.region.closure_gap));
    out.insert("elapsed_ms".into(), json!(elapsed));
    let mut text = format!(
        "reachable workspace of the {} finger, {} model: area {:.3} mm², {} boundary loop(s), {} vertices\n",
        args.chain.finger().name(),
        chain.model().name(),
        ws.area(),
        ws.region.loops.len(),
        ws.boundary_points().count()
    );
    for (name, e) in ws.extremes() {
        text += &format!("{name:>5} = {:>10.6} mm   {}\n", e.value, pose_text(&chain, e));
    }
    for (i, l) in ws.region.loops.iter().enumerate() {
        text += &format!("loop {i} ({}):\n", if l.hole { "hole" } else { "outer boundary" });
        for a in &l.arcs {
            let (p, q) = (l.points[a.first], l.points[a.last]);
            text += &format!(
                "  ({:8.3}, {:8.3}) → ({:8.3}, {:8.3}) mm: {}\n",
                p.x,
                p.y,
                q.x,
                q.y,
                describe_roles(&a.roles, chain.joint_count())
            );
        }
    }
    if args.solid_wall {
        let clean = CleanWorkspace::new(&chain, args.wall_y).map_err(|e| format!("--wall-y: {e}"))?;
        let started = Instant::now();
        let area = clean.area();
        let elapsed = started.elapsed().as_secs_f64() * 1e3;
        out.insert("wall_y".into(), json!(args.wall_y));
        out.insert("clean_area_mm2".into(), json!(area));
        out.insert("clean_elapsed_ms".into(), json!(elapsed));
        out.insert("clean_closure_gap".into(), json!(clean.region().closure_gap));
        let loops: Vec<Value> = clean
            .region()
            .loops
            .iter()
            .map(|l| json!({"hole": l.hole, "points": l.points.iter().map(|p| xy(*p)).collect::<Vec<_>>()}))
            .collect();
        out.insert("clean_loops".into(), Value::Array(loops));
        match clean.extremes() {
            Some(x) => {
                out.insert(
                    "clean_extremes".into(),
                    json!({"x_min": x.x_min, "x_max": x.x_max, "y_min": x.y_min, "y_max": x.y_max, "r_min": x.r_min, "r_max": x.r_max}),
                );
                text += &format!(
                    "clean workspace (no joint inside the wall y = {} mm): area {area:.3} mm² ({:.1} % of the reachable), \
                     x ∈ [{:.4}, {:.4}] mm, y ∈ [{:.4}, {:.4}] mm, r ∈ [{:.4}, {:.4}] mm\n",
                    args.wall_y,
                    100.0 * area / ws.area(),
                    x.x_min,
                    x.x_max,
                    x.y_min,
                    x.y_max,
                    x.r_min,
                    x.r_max
                );
            }
            None => {
                out.insert("clean_extremes".into(), Value::Null);
                text += &format!("clean workspace (no joint inside the wall y = {} mm): empty\n", args.wall_y);
            }
        }
    }
    if let Some(phi) = args.tip_angle {
        let sub = region_with_tip_angle(&chain, phi).map_err(|e| e.to_string())?;
        let loops: Vec<Value> = sub
            .region
            .loops
            .iter()
            .map(|l| json!({"hole": l.hole, "points": l.points.iter().map(|p| xy(*p)).collect::<Vec<_>>()}))
            .collect();
        let curves: Vec<Value> = sub.curves.iter().map(|c| Value::Array(c.iter().map(|p| xy(*p)).collect())).collect();
        out.insert(
            "tip_angle_region".into(),
            json!({"tip_angle": phi, "area": sub.region.area, "loops": loops, "curves": curves}),
        );
        if sub.curves.is_empty() {
            text += &format!(
                "with the distal phalanx at φ = {:+.2}°: area {:.3} mm² in {} loop(s)\n",
                phi.to_degrees(),
                sub.region.area,
                sub.region.loops.len()
            );
        } else {
            text += &format!(
                "with the distal phalanx at φ = {:+.2}°: {} curve(s) (this model has one degree of freedom left)\n",
                phi.to_degrees(),
                sub.curves.len()
            );
        }
    }
    text += &format!("traced in {elapsed:.2} ms (closure gap {:.1e} mm)", ws.region.closure_gap);
    Ok((Value::Object(out), text))
}
