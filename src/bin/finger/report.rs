//! `finger report`: every numeric claim of the report next to the exact value and a verdict,
//! and the same quantities for every finger and both models.

use clap::Args;
use finger_ik::analysis::claims::show_intervals;
use finger_ik::analysis::report::all_claims;
use finger_ik::analysis::wall::{Interval, REPORT_WALL_Y, analyse_wall};
use finger_ik::analysis::workspace::Workspace;
use finger_ik::kinematics::{Chain, Finger, Model};
use serde_json::{Value, json};

use crate::common::{Output, claim_json};

#[derive(Args)]
pub struct ReportArgs {
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The workspace and wall quantities of one finger and model (the wall at the report's height).
fn finger_row(finger: Finger, model: Model) -> Result<(Value, String), String> {
    let chain = Chain::finger(finger, model).map_err(|e| e.to_string())?;
    let wall = analyse_wall(&chain, REPORT_WALL_Y).map_err(|e| e.to_string())?;
    let touch: Vec<Interval> = wall.touch.iter().map(|t| t.interval()).collect();
    let clean: Vec<Interval> = wall.touch_without_penetration.iter().map(|t| t.interval()).collect();
    let ws = Workspace::of(&chain);
    let value = json!({
        "finger": finger.name(),
        "model": model.name(),
        "workspace": {
            "r_min": ws.r_min.value, "r_max": ws.r_max.value,
            "x_min": ws.x_min.value, "x_max": ws.x_max.value,
            "y_min": ws.y_min.value, "y_max": ws.y_max.value,
            "area": ws.area(),
        },
        "touch": touch,
        "touch_without_penetration": clean,
        "cases": {
            "proximal_horizontal_distal_vertical": wall.cases.proximal_horizontal_distal_vertical.first(),
            "distal_vertical": wall.cases.distal_vertical,
            "proximal_horizontal": wall.cases.proximal_horizontal,
        },
    });
    let a = wall.cases.proximal_horizontal_distal_vertical.first().map_or("none".into(), |x| format!("{x:.4}"));
    let text = format!(
        "{:<7} {:<8} r {:.4}…{:.4}, x {:.4}…{:.4}, y {:.4}…{:.4}, area {:.1} mm²\n                 \
         touch {}; without penetration {}; (a) {a}; (b) {}; (c) {}",
        finger.name(),
        model.name(),
        ws.r_min.value,
        ws.r_max.value,
        ws.x_min.value,
        ws.x_max.value,
        ws.y_min.value,
        ws.y_max.value,
        ws.area(),
        show_intervals(&touch),
        show_intervals(&clean),
        show_intervals(&wall.cases.distal_vertical),
        show_intervals(&wall.cases.proximal_horizontal)
    );
    Ok((value, text))
}

pub fn run(_args: &ReportArgs) -> Output {
    let claims = all_claims().map_err(|e| e.to_string())?;
    let mut text = String::from("The report's claims (index finger), checked under all joint limits:\n\n");
    for c in &claims {
        text += &format!(
            "[{}] {}\n    report:   {}\n    computed: {}\n    verdict:  {} — {}\n",
            c.id,
            c.statement,
            c.report,
            c.exact,
            c.verdict.label(),
            c.reason
        );
    }
    text += "\nEvery finger: workspace (mm, mm²) and the wall y = -18 mm (x in mm):\n";
    let mut fingers = Vec::new();
    for finger in Finger::ALL {
        let models: &[Model] =
            if finger == Finger::Thumb { &[Model::Free] } else { &[Model::Free, Model::REPORT_COUPLED] };
        for &model in models {
            let (value, line) = finger_row(finger, model)?;
            fingers.push(value);
            text += &line;
            text.push('\n');
        }
    }
    let value = json!({
        "claims": claims.iter().map(claim_json).collect::<Vec<_>>(),
        "fingers": fingers,
    });
    Ok((value, text.trim_end().to_string()))
}
