//! `finger wall`: where the fingertip can touch the wall y = h, the report's three cases, and
//! the report's claims about them checked against the exact values.

use clap::Args;
use finger_ik::analysis::claims::wall_claims;
use finger_ik::analysis::wall::{
    Interval, REPORT_WALL_Y, TouchInterval, WallAnalysis, WallContact, analyse_wall, contact_curves,
};
use finger_ik::kinematics::Chain;
use serde_json::{Value, json};

use crate::common::{ChainArgs, Output, claim_json, joints, number};

#[derive(Args)]
pub struct WallArgs {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The wall line y = h in mm (the object is y ≤ h).
    #[arg(long = "wall-y", value_parser = number, allow_hyphen_values = true, default_value_t = REPORT_WALL_Y)]
    pub wall_y: f64,
    /// Also give the wall-contact set in joint space as polylines; for the free model, this
    /// many curves at evenly spread θD values.
    #[arg(long = "contact-curves", num_args = 0..=1, default_missing_value = "9")]
    pub contact_curves: Option<usize>,
}

fn intervals_json(intervals: &[Interval]) -> Value {
    json!(intervals)
}

pub fn run(args: &WallArgs) -> Output {
    let chain = args.chain.build()?;
    let h = args.wall_y;
    let analysis = analyse_wall(&chain, h).map_err(|e| e.to_string())?;
    let claims = wall_claims(REPORT_WALL_Y).map_err(|e| e.to_string())?;
    let mut out = args.chain.describe(&chain);
    out.insert("wall_y".into(), json!(h));
    let plain = |t: &[TouchInterval]| t.iter().map(TouchInterval::interval).collect::<Vec<_>>();
    let poses = |t: &[TouchInterval]| {
        Value::Array(t.iter().map(|i| json!([joints(&chain, &i.from.q), joints(&chain, &i.to.q)])).collect())
    };
    out.insert("touch".into(), intervals_json(&plain(&analysis.touch)));
    out.insert("touch_without_penetration".into(), intervals_json(&plain(&analysis.touch_without_penetration)));
    out.insert(
        "touch_poses".into(),
        json!({
            "touch": poses(&analysis.touch),
            "touch_without_penetration": poses(&analysis.touch_without_penetration),
        }),
    );
    let a = &analysis.cases.proximal_horizontal_distal_vertical;
    let a_json = match a.as_slice() {
        [] => Value::Null,
        [x] => json!(x),
        many => json!(many),
    };
    out.insert(
        "cases".into(),
        json!({
            "proximal_horizontal_distal_vertical": a_json,
            "distal_vertical": intervals_json(&analysis.cases.distal_vertical),
            "proximal_horizontal": intervals_json(&analysis.cases.proximal_horizontal),
        }),
    );
    out.insert("claims".into(), Value::Array(claims.iter().map(claim_json).collect()));
    let mut text = wall_text(&chain, &analysis);
    if let Some(count) = args.contact_curves {
        let curves = contact_curves(&chain, h, count).map_err(|e| e.to_string())?;
        let list: Vec<Value> =
            curves.curves.iter().map(|c| json!({"theta_d": c.distal, "polylines": c.polylines})).collect();
        out.insert("contact_curves".into(), json!({"axes": curves.axes, "curves": list}));
        let lines: usize = curves.curves.iter().map(|c| c.polylines.len()).sum();
        let vertices: usize = curves.curves.iter().flat_map(|c| &c.polylines).map(Vec::len).sum();
        text += &format!(
            "\ncontact curves in ({}, {}): {} curve(s), {lines} polylines, {vertices} vertices (see --json)\n",
            curves.axes[0],
            curves.axes[1],
            curves.curves.len()
        );
    }
    text += "\nreport claims (index finger, free model, wall y = -18 mm):\n";
    for c in &claims {
        text += &format!(
            "  {:<16} report: {:<22} exact: {:<22} {}\n    {}\n",
            c.id,
            c.report,
            c.exact,
            c.verdict.label(),
            c.reason
        );
    }
    Ok((Value::Object(out), text.trim_end().to_string()))
}

fn show(intervals: &[Interval]) -> String {
    if intervals.is_empty() {
        return "none".into();
    }
    intervals
        .iter()
        .map(|i| if i[0] == i[1] { format!("x = {:.4} mm", i[0]) } else { format!("{:.4} ≤ x ≤ {:.4} mm", i[0], i[1]) })
        .collect::<Vec<_>>()
        .join(", ")
}

/// "x = 5.2798 mm at θM = -60.00°, θP = …" for one interval end.
fn show_end(chain: &Chain, end: &WallContact) -> String {
    let names = finger_ik::kinematics::angle_symbols(chain.joint_count());
    let angles: Vec<String> =
        names.iter().zip(end.q.iter()).map(|(n, a)| format!("{n} = {a:+.4} rad ({:+.2}°)", a.to_degrees())).collect();
    format!("x = {:.4} mm at {}", end.x, angles.join(", "))
}

fn show_touch(chain: &Chain, touch: &[TouchInterval]) -> String {
    if touch.is_empty() {
        return " none\n".into();
    }
    let mut text = String::from("\n");
    for t in touch {
        text += &format!("    from {}\n      to {}\n", show_end(chain, &t.from), show_end(chain, &t.to));
    }
    text
}

fn wall_text(chain: &Chain, a: &WallAnalysis) -> String {
    let mut text = format!("wall y = {} mm (object y ≤ {} mm)\n", a.wall_y, a.wall_y);
    text += &format!("touch (all joints in their limits):{}", show_touch(chain, &a.touch));
    text += &format!("touch with no joint inside the wall:{}", show_touch(chain, &a.touch_without_penetration));
    let c = &a.cases;
    let alpha = if c.proximal_horizontal_distal_vertical.is_empty() {
        "none".to_string()
    } else {
        c.proximal_horizontal_distal_vertical.iter().map(|x| format!("x = {x:.4} mm")).collect::<Vec<_>>().join(", ")
    };
    text += "report's cases under all limits:\n";
    text += &format!("  (a) proximal horizontal (θM = 0 rad, 0°) and distal vertical (φ = -π/2 rad, -90°): {alpha}\n");
    text += &format!("  (b) distal vertical (φ = -1.570796 rad, -90°): {}\n", show(&c.distal_vertical));
    text += &format!("  (c) proximal horizontal (θM = 0 rad, 0°): {}\n", show(&c.proximal_horizontal));
    text
}
