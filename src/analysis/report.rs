//! Every numeric claim of the report, checked: forward kinematics, the wall cases (from
//! [`super::wall`]), the reachable set (from [`super::workspace`]), the IK runs and the sliding
//! illusion — each computed here at run time.
//!
//! [`all_claims`] is what `finger report` prints and what the lessons panel shows.

use std::f64::consts::PI;

use nalgebra::Point2;

use crate::kinematics::{
    Chain, Finger, InputError, JointAngles, Model, REPORT_START, REPORT_WALL_Y, ReportOptions, Solution, Status,
    Variables, WaypointRun, slide_waypoints,
};

use super::claims::{Claim, Printed, Quantity, ROUNDING_TOLERANCE, Shape, Unit, Verdict, wall_claims};
use super::words::{num, outcome_words, times};
use super::workspace::Workspace;

/// How far a printed joint angle may be from the exact one and still be right up to rounding
/// (rad): the report prints 7–8 decimals of its runs.
const ANGLE_TOLERANCE: f64 = 1e-6;

fn verdict_of(parts: &[Option<Verdict>]) -> Verdict {
    parts.iter().try_fold(Verdict::Right, |acc, p| p.map(|v| acc.worse(v))).unwrap_or(Verdict::Wrong)
}

/// Whether a verdict says the report is right (possibly up to rounding).
fn holds(verdict: Verdict) -> bool {
    matches!(verdict, Verdict::Right | Verdict::RightUpToRounding)
}

/// A point the report prints beside the exact one, as the card shows it: "(67.54998, −39.00)".
fn shown_pair(printed: [Printed; 2], exact: Point2<f64>) -> String {
    format!("({}, {})", printed[0].show(exact.x), printed[1].show(exact.y))
}

/// The comparison of a printed point with the exact one: the verdict, the numbers compared and
/// the answer a student predicts (the point, in mm).
fn point_claim(
    id: &'static str,
    statement: &str,
    printed: [Printed; 2],
    exact: Point2<f64>,
    reason: impl Fn(Verdict) -> String,
) -> Claim {
    let verdict = verdict_of(&[printed[0].matches(exact.x), printed[1].matches(exact.y)]);
    Claim {
        id,
        statement: statement.into(),
        report: format!("({}, {}) mm", printed[0], printed[1]),
        exact: format!("{} mm", shown_pair(printed, exact)),
        verdict,
        reason: reason(verdict),
        compared: vec![printed[0].against(exact.x), printed[1].against(exact.y)],
        answer: Some(Quantity::two(Shape::Point, [exact.x, exact.y], Unit::Mm, ROUNDING_TOLERANCE)),
    }
}

/// The report's forward-kinematics claims: its hand computation of the start tip and error of
/// run (1), and its expanded transform product T₀³.
pub fn fk_claims() -> Vec<Claim> {
    let index = Chain::report_index();
    let start = index.joint_angles(&REPORT_START);
    let tip = index.tip(&start);
    let error = Point2::new(12.0, REPORT_WALL_Y) - tip;
    let error = Point2::new(error.x, error.y);
    let mut claims = vec![
        point_claim(
            "fk.start_tip",
            "the index tip at the initial guess θM = −π/6, θP = 0 (eq. 3)",
            [Printed::new(67.54, 2), Printed::new(-39.0, 0)],
            tip,
            |v| {
                let how = if holds(v) { "within" } else { "farther than" };
                format!(
                    "The straight finger points along −π/6, so the tip is 78·(cos π/6, −sin π/6); the report's \
                     numbers are {how} the tolerance {} mm of it.",
                    num(ROUNDING_TOLERANCE, 2)
                )
            },
        ),
        point_claim(
            "fk.start_error",
            "σT(q⁽⁰⁾) = target (12, −18) − tip",
            [Printed::new(-55.54, 2), Printed::new(21.0, 0)],
            error,
            |v| {
                if holds(v) {
                    "Follows from the start tip.".to_string()
                } else {
                    "The target minus the start tip computed here is not the report's error.".to_string()
                }
            },
        ),
    ];
    // The report's expanded a₁₁ = cos θM cos θP cos θD − sin θM sin θP cos θD, at a generic pose.
    let q = JointAngles::new(0.3, -0.8, -0.6);
    let free = Chain::finger(Finger::Index, Model::Free);
    if let Ok(free) = free {
        let t = free.chain_transform(&q);
        let (cm, sm, cp, sp, cd) = (q.x.cos(), q.x.sin(), q.y.cos(), q.y.sin(), q.z.cos());
        let printed_a11 = cm * cp * cd - sm * sp * cd;
        let tip_gap = (Point2::new(t[(0, 2)], t[(1, 2)]) - free.tip(&q)).norm();
        let tip_ok = tip_gap < 1e-12;
        let rotation_ok = (printed_a11 - t[(0, 0)]).abs() < 1e-9;
        claims.push(Claim {
            id: "fk.transform_rotation",
            statement: "the rotation entries a₁₁, a₁₂, a₂₁, a₂₂ of the expanded T₀³".into(),
            report: "a₁₁ = cos θM cos θP cos θD − sin θM sin θP cos θD (and alike)".into(),
            exact: format!(
                "a₁₁ = cos(θM+θP+θD); at q = (0.3, −0.8, −0.6) rad: {}, the report's formula gives {}",
                num(t[(0, 0)], 6),
                num(printed_a11, 6)
            ),
            verdict: if rotation_ok { Verdict::Right } else { Verdict::Wrong },
            reason: if rotation_ok {
                "At this pose the expansion equals cos(θM + θP + θD).".into()
            } else {
                format!(
                    "The expansion keeps cos θD but drops every sin θD term, {} off here; it is right only when θD = 0. \
                     The tip entries a₁₃, a₂₃ are right.",
                    num((printed_a11 - t[(0, 0)]).abs(), 6)
                )
            },
            compared: Vec::new(),
            answer: None,
        });
        claims.push(Claim {
            id: "fk.transform_tip",
            statement: "x_E = a₁₃ and y_E = a₂₃ of T₀³ equal eq. (1)".into(),
            report: "exactly the same as equation (1)".into(),
            exact: if tip_ok { "equal to within 10⁻¹² mm".into() } else { format!("{} mm apart", num(tip_gap, 6)) },
            verdict: if tip_ok { Verdict::Right } else { Verdict::Wrong },
            reason: if tip_ok {
                "The translation column of the product of Rot(θ)·Trans(L) matrices is the sum of eq. (1).".into()
            } else {
                "The translation column of the product differs from eq. (1) here.".into()
            },
            compared: Vec::new(),
            answer: None,
        });
    }
    let dip = index.variable_limits()[1];
    let ratio = crate::kinematics::REPORT_COUPLING;
    let (lo, hi) = (ratio * dip.min, ratio * dip.max);
    // The report writes −4π/9; the claim judges its decimal form −1.3963 (what `report` shows)
    // against the computed end, so a wrong coupling or limit makes it wrong.
    let ends = [Printed::new(-1.3963, 4), Printed::new(0.0, 0)];
    let verdict =
        verdict_of(&[ends[0].matches_within(lo, ANGLE_TOLERANCE), ends[1].matches_within(hi, ANGLE_TOLERANCE)]);
    claims.push(Claim {
        id: "coupled.dip_range",
        statement: "with θD = 2/3·θP and θP ∈ [−2π/3, 0], θD ∈ [−4π/9, 0]".into(),
        report: "[−4π/9, 0] = [−1.3963, 0] rad".into(),
        exact: format!("[{}, {}] rad", ends[0].show(lo), ends[1].show(hi)),
        verdict,
        reason: if holds(verdict) {
            "2/3 of θP's range; inside θD's own limit [−2π/3, 0], so the coupling narrows nothing.".into()
        } else {
            "2/3 of θP's range computed here is not the report's.".into()
        },
        compared: vec![ends[0].against(lo), ends[1].against(hi)],
        answer: Some(Quantity::two(Shape::Range, [lo, hi], Unit::Rad, ANGLE_TOLERANCE)),
    });
    claims
}

/// One IK run as the report prints it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedRun {
    /// The claim's id.
    pub id: &'static str,
    /// The start (θM, θP), rad.
    pub start: [f64; 2],
    /// The target, mm.
    pub target: [f64; 2],
    /// How the report's run ended.
    pub status: Status,
    /// Its iteration count.
    pub iterations: u64,
    /// Its final (θM, θP), rad, with the digits it prints.
    pub q: [f64; 2],
    /// Its final tip, mm, with the digits it prints.
    pub tip: [f64; 2],
}

/// The report's runs (1) and (2) as it prints them.
pub const PRINTED_RUNS: [PrintedRun; 2] = [
    PrintedRun {
        id: "ik.run_1",
        start: [-PI / 6.0, 0.0],
        target: [12.0, -18.0],
        status: Status::Converged,
        iterations: 5,
        q: [-0.1439013, -2.03578803],
        tip: [11.9951411, -17.99765616],
    },
    PrintedRun {
        id: "ik.run_2",
        start: [-PI / 6.0, -PI / 4.0],
        target: [7.0, -6.0],
        status: Status::IterationLimit,
        iterations: 10_000,
        // The report prints −π/3 as −1.04719755: its number, not an approximation of ours.
        #[allow(clippy::approx_constant)]
        q: [-1.04719755, -2.0943951],
        tip: [-5.24364121, -18.90784857],
    },
];

/// A printed run judged against a run computed here (`run`, on `chain`); the reason says
/// "Reproduced" only when the verdict holds.
pub fn run_claim(printed: &PrintedRun, chain: &Chain, run: &Solution) -> Claim {
    let PrintedRun { id, start, target, status, iterations, q, tip } = *printed;
    let digits = |v: f64| {
        let text = format!("{v}");
        text.split('.').nth(1).map_or(0, |d| d.len() as u32)
    };
    let p = |v: f64| Printed::new(v, digits(v));
    let (pq, ptip) = ([p(q[0]), p(q[1])], [p(tip[0]), p(tip[1])]);
    let verdict = verdict_of(&[
        (run.status == status && run.iterations == iterations).then_some(Verdict::Right),
        pq[0].matches_within(run.variables.x, ANGLE_TOLERANCE),
        pq[1].matches_within(run.variables.y, ANGLE_TOLERANCE),
        ptip[0].matches_within(run.tip.x, ANGLE_TOLERANCE),
        ptip[1].matches_within(run.tip.y, ANGLE_TOLERANCE),
    ]);
    let limits = chain.variable_limits();
    let at_lower = (0..2).all(|j| (run.variables[j] - limits[j].min).abs() < 1e-12);
    let reason = match (holds(verdict), run.status) {
        (true, Status::Converged) => {
            "Reproduced: the same algorithm (clamp, pinv with NumPy's cut-off) gives the same iterates.".to_string()
        }
        (true, _) if at_lower => format!(
            "Reproduced: both joints end clamped at their lower limits ({}, {}) rad, a fixed point the clamped \
             Newton step cannot leave, so the cap is reached.",
            num(limits[0].min, 4),
            num(limits[1].min, 4)
        ),
        (true, _) => "Reproduced: the same algorithm gives the same last iterate.".to_string(),
        (false, _) => format!(
            "Not reproduced: here the run is {} and its tip ends {} mm from the report's.",
            outcome_words(run.status, run.iterations),
            num((run.tip - Point2::new(tip[0], tip[1])).norm(), 4)
        ),
    };
    Claim {
        id,
        statement: format!(
            "index finger, coupled, from ({}, {}) rad to ({}, {}) mm, tolerance 0.01 mm, cap 10 000",
            num(start[0], 4),
            num(start[1], 4),
            num(target[0], 0),
            num(target[1], 0)
        ),
        report: format!(
            "{}, q = ({}, {}) rad, tip ({}, {}) mm",
            outcome_words(status, iterations),
            pq[0],
            pq[1],
            ptip[0],
            ptip[1]
        ),
        exact: format!(
            "{}, q = ({}, {}) rad, tip {} mm",
            outcome_words(run.status, run.iterations),
            pq[0].show(run.variables.x),
            pq[1].show(run.variables.y),
            shown_pair(ptip, run.tip)
        ),
        verdict,
        reason,
        compared: vec![
            pq[0].against(run.variables.x),
            pq[1].against(run.variables.y),
            ptip[0].against(run.tip.x),
            ptip[1].against(run.tip.y),
        ],
        answer: Some(Quantity::two(Shape::Point, [run.tip.x, run.tip.y], Unit::Mm, ROUNDING_TOLERANCE)),
    }
}

/// The wall sequence's claim from its run: the "sliding" is an illusion when every target
/// converges and the tip leaves the wall by more than the `tolerance` (mm) on the way.
pub fn illusion_claim(slide: &WaypointRun, tolerance: f64) -> Claim {
    let all_converged = slide.steps.iter().all(|s| s.solution.status == Status::Converged);
    let lifts = slide.departure.distance > tolerance;
    let verdict = if all_converged && lifts { Verdict::Right } else { Verdict::Wrong };
    let reason = if verdict == Verdict::Right {
        format!(
            "A Newton step lifts the tip off the wall by up to {} mm, {} the tolerance of {} mm, and overshoots \
             the target by up to {} mm; true sliding (Cartesian steps) stays on it.",
            num(slide.departure.distance, 4),
            times(slide.departure.distance, tolerance),
            num(tolerance, 2),
            num(slide.overshoot.distance, 4)
        )
    } else if !all_converged {
        "Not every waypoint converges here, so the run is not the report's sequence.".to_string()
    } else {
        format!(
            "The tip stays within {} mm of the wall, inside the tolerance of {} mm: no departure to see.",
            num(slide.departure.distance, 4),
            num(tolerance, 2)
        )
    };
    Claim {
        id: "ik.run_3_illusion",
        statement: "warm-started waypoints (13, −18) … (18, −18) only look like sliding: the tip steps back and forth"
            .into(),
        report: "each target reached; the zoom (figure 27) shows the tip leaving the wall".into(),
        exact: format!(
            "{}; the largest departure from the wall is {} mm (waypoint {}, iterate {}), overshoot {} mm",
            if all_converged { "every target converges" } else { "not every target converges" },
            num(slide.departure.distance, 6),
            slide.departure.step,
            slide.departure.iterate,
            num(slide.overshoot.distance, 6)
        ),
        verdict,
        reason,
        compared: Vec::new(),
        answer: Some(Quantity::number(slide.departure.distance, Unit::Mm, ROUNDING_TOLERANCE)),
    }
}

/// The report's IK runs (1), (2) and the waypoint sequence (3) with its "illusion" of sliding.
pub fn ik_claims() -> Result<Vec<Claim>, InputError> {
    let index = Chain::report_index();
    let options = ReportOptions::default();
    let mut claims = Vec::new();
    for printed in &PRINTED_RUNS {
        let run = index.solve_report(
            &Variables::new(printed.start[0], printed.start[1], 0.0),
            Point2::new(printed.target[0], printed.target[1]),
            &options,
        )?;
        claims.push(run_claim(printed, &index, &run));
    }
    let targets: Vec<Point2<f64>> = (13..=18).map(|x| Point2::new(f64::from(x), REPORT_WALL_Y)).collect();
    let slide =
        slide_waypoints(&index, &Variables::new(-0.1439013, -2.03578803, 0.0), &targets, REPORT_WALL_Y, &options)?;
    claims.push(illusion_claim(&slide, options.tolerance));
    Ok(claims)
}

/// Every claim of the report checked here, in the report's order.
pub fn all_claims() -> Result<Vec<Claim>, InputError> {
    let mut claims = fk_claims();
    claims.extend(wall_claims(REPORT_WALL_Y)?);
    claims.extend(workspace_claims()?);
    claims.extend(ik_claims()?);
    Ok(claims)
}

/// The report's claims about the reachable set of the free index finger ("Reachability Space").
pub fn workspace_claims() -> Result<Vec<Claim>, InputError> {
    let free = Chain::finger(Finger::Index, Model::Free)?;
    let ws = Workspace::of(&free);
    let deg = |q: &JointAngles| {
        format!("({}°, {}°, {}°)", num(q.x.to_degrees(), 2), num(q.y.to_degrees(), 2), num(q.z.to_degrees(), 2))
    };
    // The report's inner radius: |E| at its corner θP = θD = −2π/3.
    let corner = JointAngles::new(0.0, -2.0 * PI / 3.0, -2.0 * PI / 3.0);
    let corner_r = free.tip(&corner).coords.norm();
    let report_pose = JointAngles::new(-PI / 3.0, -PI / 6.0, 0.0);
    let report_pose_y = free.tip(&report_pose).y;
    let r_min = Printed::new(21.47, 2);
    let verdict = Verdict::judge(r_min.matches(ws.r_min.value), None);
    let mut claims = vec![Claim {
        id: "workspace.r_min",
        statement: "the tip stays outside the circle r = √461.16 about M (the annulus' inner radius)".into(),
        report: "r ≥ 21.47 mm, at θP = θD = −2π/3".into(),
        exact: format!(
            "r_min = {} mm at {}; |E| at the report's corner is {} mm",
            r_min.show(ws.r_min.value),
            deg(&ws.r_min.q),
            num(corner_r, 4)
        ),
        verdict,
        reason: if holds(verdict) {
            "The corner θP = θD = −2π/3 is where |E| is least.".into()
        } else {
            format!(
                "The corner θP = θD = −2π/3 is not the minimum of |E|: opening the DIP until the distal phalanx \
                 points back at M shortens the reach to |MD| − DE = {} mm, {} mm less than at the corner.",
                num(ws.r_min.value, 4),
                num(corner_r - ws.r_min.value, 2)
            )
        },
        compared: vec![r_min.against(ws.r_min.value)],
        answer: Some(Quantity::number(ws.r_min.value, Unit::Mm, ROUNDING_TOLERANCE)),
    }];
    for (id, statement, extreme) in [
        ("workspace.r_max", "the tip stays inside the circle r = 78 about M", &ws.r_max),
        ("workspace.x_max", "the largest x of the tip, all joints at 0", &ws.x_max),
    ] {
        let printed = Printed::new(78.0, 0);
        let verdict = Verdict::judge(printed.matches(extreme.value), None);
        claims.push(Claim {
            id,
            statement: statement.into(),
            report: format!("{printed} mm"),
            exact: format!("{} mm at {}", printed.show(extreme.value), deg(&extreme.q)),
            verdict,
            reason: if holds(verdict) {
                "The straight finger reaches the sum of the phalanges, 39.8 + 22.4 + 15.8.".into()
            } else {
                "The straight finger's reach computed here is not the report's.".into()
            },
            compared: vec![printed.against(extreme.value)],
            answer: Some(Quantity::number(extreme.value, Unit::Mm, ROUNDING_TOLERANCE)),
        });
    }
    let y_min = Printed::new(-50.33, 2);
    let verdict = Verdict::judge(y_min.matches(ws.y_min.value), None);
    let sin_term = 39.8 * (-PI / 3.0).sin();
    claims.push(Claim {
        id: "workspace.y_min",
        statement: "the largest downward reach, at θM = −π/3, θP = −π/6, θD = 0".into(),
        report: format!("{y_min} mm"),
        exact: format!(
            "y_min = {} mm at {}; the report's own pose gives {} mm",
            y_min.show(ws.y_min.value),
            deg(&ws.y_min.q),
            num(report_pose_y, 4)
        ),
        verdict,
        reason: if holds(verdict) {
            "The pose and the arithmetic agree with the lowest point computed here.".into()
        } else {
            format!(
                "The pose is right (the intermediate and distal phalanges point straight down) but the arithmetic \
                 is not: sin(−π/3)·39.8 = {}, not −12.13.",
                num(sin_term, 2)
            )
        },
        compared: vec![y_min.against(ws.y_min.value)],
        answer: Some(Quantity::number(ws.y_min.value, Unit::Mm, ROUNDING_TOLERANCE)),
    });
    Ok(claims)
}
