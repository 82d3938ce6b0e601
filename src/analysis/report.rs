//! Every numeric claim of the report, checked: forward kinematics, the wall cases (from
//! [`super::wall`]), the reachable set (from [`super::workspace`]), the IK runs and the sliding
//! illusion — each computed here at run time.
//!
//! [`all_claims`] is what `finger report` prints and what the lessons panel shows.

use std::f64::consts::PI;

use nalgebra::Point2;

use crate::kinematics::{
    Chain, Finger, InputError, JointAngles, Model, REPORT_START, REPORT_WALL_Y, ReportOptions, Status, Variables,
    slide_waypoints,
};

use super::claims::{Claim, Printed, Verdict, wall_claims};
use super::workspace::Workspace;

/// How far a printed joint angle may be from the exact one and still be right up to rounding
/// (rad): the report prints 7–8 decimals of its runs.
const ANGLE_TOLERANCE: f64 = 1e-6;

fn verdict_of(parts: &[Option<Verdict>]) -> Verdict {
    parts.iter().try_fold(Verdict::Right, |acc, p| p.map(|v| acc.worse(v))).unwrap_or(Verdict::Wrong)
}

fn pair(p: Point2<f64>, decimals: usize) -> String {
    format!("({:.*}, {:.*})", decimals, p.x, decimals, p.y)
}

/// The report's forward-kinematics claims: its hand computation of the start tip and error of
/// run (1), and its expanded transform product T₀³.
pub fn fk_claims() -> Vec<Claim> {
    let index = Chain::report_index();
    let start = index.joint_angles(&REPORT_START);
    let tip = index.tip(&start);
    let error = Point2::new(12.0, REPORT_WALL_Y) - tip;
    let mut claims = vec![
        Claim {
            id: "fk.start_tip",
            statement: "the index tip at the initial guess θM = −π/6, θP = 0 (eq. 3)".into(),
            report: "(67.54, −39)".into(),
            exact: pair(tip, 4),
            verdict: verdict_of(&[Printed::new(67.54, 2).matches(tip.x), Printed::new(-39.0, 0).matches(tip.y)]),
            reason: "The straight finger points along −π/6, so the tip is 78·(cos π/6, −sin π/6).".into(),
        },
        Claim {
            id: "fk.start_error",
            statement: "σT(q⁽⁰⁾) = target (12, −18) − tip".into(),
            report: "(−55.54, 21)".into(),
            exact: format!("({:.4}, {:.4})", error.x, error.y),
            verdict: verdict_of(&[Printed::new(-55.54, 2).matches(error.x), Printed::new(21.0, 0).matches(error.y)]),
            reason: "Follows from the start tip.".into(),
        },
    ];
    // The report's expanded a₁₁ = cos θM cos θP cos θD − sin θM sin θP cos θD, at a generic pose.
    let q = JointAngles::new(0.3, -0.8, -0.6);
    let free = Chain::finger(Finger::Index, Model::Free);
    if let Ok(free) = free {
        let t = free.chain_transform(&q);
        let (cm, sm, cp, sp, cd) = (q.x.cos(), q.x.sin(), q.y.cos(), q.y.sin(), q.z.cos());
        let printed_a11 = cm * cp * cd - sm * sp * cd;
        let tip_ok = (Point2::new(t[(0, 2)], t[(1, 2)]) - free.tip(&q)).norm() < 1e-12;
        claims.push(Claim {
            id: "fk.transform_rotation",
            statement: "the rotation entries a₁₁, a₁₂, a₂₁, a₂₂ of the expanded T₀³".into(),
            report: "a₁₁ = cos θM cos θP cos θD − sin θM sin θP cos θD (and alike)".into(),
            exact: format!(
                "a₁₁ = cos(θM+θP+θD); at q = (0.3, −0.8, −0.6): {:.6}, the report's formula gives {:.6}",
                t[(0, 0)],
                printed_a11
            ),
            verdict: if (printed_a11 - t[(0, 0)]).abs() < 1e-9 { Verdict::Right } else { Verdict::Wrong },
            reason: "The expansion keeps cos θD but drops every sin θD term; it is right only when θD = 0. \
                     The tip entries a₁₃, a₂₃ are right."
                .into(),
        });
        claims.push(Claim {
            id: "fk.transform_tip",
            statement: "x_E = a₁₃ and y_E = a₂₃ of T₀³ equal eq. (1)".into(),
            report: "exactly the same as equation (1)".into(),
            exact: if tip_ok { "equal to 1e-12 mm".into() } else { "different".into() },
            verdict: if tip_ok { Verdict::Right } else { Verdict::Wrong },
            reason: "The translation column of the product of Rot(θ)·Trans(L) matrices is the sum of eq. (1).".into(),
        });
    }
    let dip = index.variable_limits()[1];
    let ratio = crate::kinematics::REPORT_COUPLING;
    let (lo, hi) = (ratio * dip.min, ratio * dip.max);
    claims.push(Claim {
        id: "coupled.dip_range",
        statement: "with θD = 2/3·θP and θP ∈ [−2π/3, 0], θD ∈ [−4π/9, 0]".into(),
        report: "[−4π/9, 0] = [−1.3963, 0]".into(),
        exact: format!("[{lo:.4}, {hi:.4}]"),
        // The report writes −4π/9; the claim judges its decimal form −1.3963 (what `report`
        // shows) against the computed end, so a wrong coupling or limit makes it wrong.
        verdict: verdict_of(&[
            Printed::new(-1.3963, 4).matches_within(lo, ANGLE_TOLERANCE),
            Printed::new(0.0, 4).matches_within(hi, ANGLE_TOLERANCE),
        ]),
        reason: "2/3 of θP's range; inside θD's own limit [−2π/3, 0], so the coupling narrows nothing.".into(),
    });
    claims
}

/// One IK run as the report prints it.
struct PrintedRun {
    id: &'static str,
    start: [f64; 2],
    target: [f64; 2],
    status: Status,
    iterations: u64,
    q: [f64; 2],
    tip: [f64; 2],
}

/// The report's IK runs (1), (2) and the waypoint sequence (3) with its "illusion" of sliding.
pub fn ik_claims() -> Result<Vec<Claim>, InputError> {
    let index = Chain::report_index();
    let options = ReportOptions::default();
    let mut claims = Vec::new();
    let runs = [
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
    for PrintedRun { id, start, target, status, iterations, q, tip } in runs {
        let run = index.solve_report(
            &Variables::new(start[0], start[1], 0.0),
            Point2::new(target[0], target[1]),
            &options,
        )?;
        let digits = |v: f64| {
            let text = format!("{v}");
            text.split('.').nth(1).map_or(0, |d| d.len() as u32)
        };
        let verdict = verdict_of(&[
            (run.status == status && run.iterations == iterations).then_some(Verdict::Right),
            Printed::new(q[0], digits(q[0])).matches_within(run.variables.x, ANGLE_TOLERANCE),
            Printed::new(q[1], digits(q[1])).matches_within(run.variables.y, ANGLE_TOLERANCE),
            Printed::new(tip[0], digits(tip[0])).matches_within(run.tip.x, ANGLE_TOLERANCE),
            Printed::new(tip[1], digits(tip[1])).matches_within(run.tip.y, ANGLE_TOLERANCE),
        ]);
        let outcome = if status == Status::Converged { "found after" } else { "not found after" };
        claims.push(Claim {
            id,
            statement: format!(
                "index finger, coupled, from ({:.4}, {:.4}) to ({}, {}), tolerance 0.01 mm, cap 10 000",
                start[0], start[1], target[0], target[1]
            ),
            report: format!(
                "{outcome} {iterations} iterations, q = ({}, {}), tip ({}, {})",
                q[0], q[1], tip[0], tip[1]
            ),
            exact: format!(
                "{} {} iterations, q = ({:.8}, {:.8}), tip ({:.8}, {:.8})",
                run.status.name(),
                run.iterations,
                run.variables.x,
                run.variables.y,
                run.tip.x,
                run.tip.y
            ),
            verdict,
            reason: if status == Status::Converged {
                "Reproduced: the same algorithm (clamp, pinv with NumPy's cut-off) gives the same iterates.".into()
            } else {
                "Reproduced: both joints end clamped at their lower limits (−π/3, −2π/3), a fixed point the \
                 clamped Newton step cannot leave, so the cap is reached."
                    .into()
            },
        });
    }
    let targets: Vec<Point2<f64>> = (13..=18).map(|x| Point2::new(f64::from(x), REPORT_WALL_Y)).collect();
    let slide =
        slide_waypoints(&index, &Variables::new(-0.1439013, -2.03578803, 0.0), &targets, REPORT_WALL_Y, &options)?;
    let all_converged = slide.steps.iter().all(|s| s.solution.status == Status::Converged);
    claims.push(Claim {
        id: "ik.run_3_illusion",
        statement: "warm-started waypoints (13, −18) … (18, −18) only look like sliding: the tip steps back and forth"
            .into(),
        report: "each target reached; the zoom (figure 27) shows the tip leaving the wall".into(),
        exact: format!(
            "{}; the largest departure from the wall is {:.6} mm (waypoint {}, iterate {}), overshoot {:.6} mm",
            if all_converged { "every target converges" } else { "not every target converges" },
            slide.departure.distance,
            slide.departure.step,
            slide.departure.iterate,
            slide.overshoot.distance
        ),
        verdict: if all_converged && slide.departure.distance > options.tolerance {
            Verdict::Right
        } else {
            Verdict::Wrong
        },
        reason: "The first Newton step of each solve lifts the tip off the wall by about three times the \
                 tolerance and overshoots the target; true sliding (Cartesian steps) stays on it."
            .into(),
    });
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
    let deg =
        |q: &JointAngles| format!("({:.2}°, {:.2}°, {:.2}°)", q.x.to_degrees(), q.y.to_degrees(), q.z.to_degrees());
    // The report's inner radius: |E| at its corner θP = θD = −2π/3.
    let corner = JointAngles::new(0.0, -2.0 * PI / 3.0, -2.0 * PI / 3.0);
    let corner_r = free.tip(&corner).coords.norm();
    let report_pose = JointAngles::new(-PI / 3.0, -PI / 6.0, 0.0);
    let report_pose_y = free.tip(&report_pose).y;
    let mut claims = vec![Claim {
        id: "workspace.r_min",
        statement: "the tip stays outside the circle r = √461.16 about M (the annulus' inner radius)".into(),
        report: "r ≥ 21.47, at θP = θD = −2π/3".into(),
        exact: format!(
            "r_min = {:.4} at {}; |E| at the report's corner is {corner_r:.4}",
            ws.r_min.value,
            deg(&ws.r_min.q)
        ),
        verdict: Verdict::judge(Printed::new(21.47, 2).matches(ws.r_min.value), None),
        reason: "The corner θP = θD = −2π/3 is not the minimum of |E|: there ∂|E|/∂θD ≠ 0, and opening the DIP \
                 until the distal phalanx points back at M shortens the reach to |MD| − DE."
            .into(),
    }];
    for (id, statement, printed, extreme) in [
        ("workspace.r_max", "the tip stays inside the circle r = 78 about M", 78.0, &ws.r_max),
        ("workspace.x_max", "the largest x of the tip, all joints at 0", 78.0, &ws.x_max),
    ] {
        claims.push(Claim {
            id,
            statement: statement.into(),
            report: format!("{printed}"),
            exact: format!("{:.4} at {}", extreme.value, deg(&extreme.q)),
            verdict: Verdict::judge(Printed::new(printed, 0).matches(extreme.value), None),
            reason: "The straight finger reaches the sum of the phalanges, 39.8 + 22.4 + 15.8.".into(),
        });
    }
    claims.push(Claim {
        id: "workspace.y_min",
        statement: "the largest downward reach, at θM = −π/3, θP = −π/6, θD = 0".into(),
        report: "−50.33".into(),
        exact: format!(
            "y_min = {:.4} at {}; the report's own pose gives {report_pose_y:.4}",
            ws.y_min.value,
            deg(&ws.y_min.q)
        ),
        verdict: Verdict::judge(Printed::new(-50.33, 2).matches(ws.y_min.value), None),
        reason: "The pose is right (the intermediate and distal phalanges point straight down) but the arithmetic \
                 is not: sin(−π/3)·39.8 = −34.47, not −12.13."
            .into(),
    });
    Ok(claims)
}
