//! The closed-form inverse kinematics checked against forward kinematics, generating poses,
//! an independent brute-force root count over a dense θP grid, and exact identities.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use finger_ik::kinematics::{
    Chain, ChainError, ChainSpec, ClosedForm, Finger, JointAngles, JointLimit, Model, SplitMix64, TargetError,
    Unreachable, Variables, random_reachable_target,
};
use nalgebra::Point2;
use wasm_bindgen_test::wasm_bindgen_test;

const FINGERS: [Finger; 4] = [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little];

fn chain(finger: Finger, model: Model) -> Chain {
    Chain::finger(finger, model).expect("catalogue fingers are valid")
}

fn closed(chain: &Chain, target: Point2<f64>, phi: Option<f64>) -> ClosedForm {
    chain.solve_closed(target, phi).expect("valid input")
}

/// Every returned pose reaches the target within 1e-9 mm with every joint inside its limit,
/// the list is sorted and without duplicates, and a reason is given exactly when it is empty.
fn check_solutions(chain: &Chain, target: Point2<f64>, phi: Option<f64>, form: &ClosedForm) {
    assert_eq!(form.solutions.is_empty(), form.reason.is_some(), "reason iff no solution at {target:?}");
    for s in &form.solutions {
        let tip = chain.tip(&s.q);
        assert!((tip - target).norm() < 1e-9, "FK {tip:?} ≠ target {target:?} (q = {:?})", s.q);
        assert!(chain.within_limits(&s.q, 0.0), "q = {:?} outside the limits", s.q);
        assert_eq!(chain.joint_angles(&s.variables), s.q, "variables and joints disagree");
        if let Some(phi) = phi {
            let turn = (s.tip_angle - phi) / TAU;
            assert!((turn - turn.round()).abs() < 1e-12, "tip angle {} ≠ φ {phi} (mod 2π)", s.tip_angle);
        }
    }
    for pair in form.solutions.windows(2) {
        assert!(pair[0].q.y <= pair[1].q.y, "not sorted by θP");
        assert!((pair[0].q - pair[1].q).amax() > 1e-9, "duplicate solutions");
    }
}

fn contains_pose(form: &ClosedForm, q: &JointAngles, tol: f64) -> bool {
    form.solutions.iter().any(|s| (s.q - q).amax() < tol)
}

/// Random in-limit poses of the coupled model: the closed form finds the generating pose.
#[wasm_bindgen_test(unsupported = test)]
fn coupled_recovers_random_generating_poses() {
    let mut rng = SplitMix64::new(31);
    for finger in FINGERS {
        for ratio in [2.0 / 3.0, 0.5, 1.0] {
            let chain = chain(finger, Model::Coupled { ratio });
            for _ in 0..300 {
                let (u, target) = random_reachable_target(&chain, &mut rng);
                let q = chain.joint_angles(&u);
                let form = closed(&chain, target, None);
                check_solutions(&chain, target, None, &form);
                assert!(contains_pose(&form, &q, 1e-7), "{finger:?} k={ratio}: {q:?} not among {:?}", form.solutions);
            }
        }
    }
}

/// Random in-limit poses of the free model, solved with their own tip angle.
#[wasm_bindgen_test(unsupported = test)]
fn free_with_tip_angle_recovers_random_generating_poses() {
    let mut rng = SplitMix64::new(32);
    for finger in FINGERS {
        let chain = chain(finger, Model::Free);
        for _ in 0..500 {
            // The free finger's variables are its joint angles.
            let (q, target) = random_reachable_target(&chain, &mut rng);
            let phi = q.sum();
            let form = closed(&chain, target, Some(phi));
            check_solutions(&chain, target, Some(phi), &form);
            assert!(contains_pose(&form, &q, 1e-7), "{finger:?}: {q:?} not among {:?}", form.solutions);
        }
    }
}

/// Random in-limit poses of the two-joint thumb.
#[wasm_bindgen_test(unsupported = test)]
fn thumb_recovers_random_generating_poses() {
    let mut rng = SplitMix64::new(33);
    let chain = chain(Finger::Thumb, Model::Free);
    for _ in 0..500 {
        let (q, target) = random_reachable_target(&chain, &mut rng);
        let form = closed(&chain, target, None);
        check_solutions(&chain, target, None, &form);
        assert!(contains_pose(&form, &q, 1e-7), "{q:?} not among {:?}", form.solutions);
    }
}

/// Whether `angle` + 2πn lies inside [lo, hi] for some n, with a margin.
fn fits(angle: f64, lo: f64, hi: f64, margin: f64) -> Option<bool> {
    let n = ((lo - angle) / TAU).ceil();
    let a = angle + n * TAU;
    let inside = a <= hi;
    // Too close to an edge to decide robustly on a grid: skip this case.
    let near_edge = (a - lo).abs() < margin
        || (a - hi).abs() < margin
        || (a - TAU - lo).abs() < margin
        || (a - TAU - hi).abs() < margin;
    if near_edge { None } else { Some(inside) }
}

/// The sign changes of a sampled function (x, f(x)), located by linear interpolation. A
/// sample near 0 with no sign change next to it is a near-tangency (or a root at the end of
/// the grid), too delicate for a grid: then None, and the case is skipped.
fn grid_roots(grid: &[(f64, f64)]) -> Option<Vec<f64>> {
    let changes = |j: usize, k: usize| (grid[j].1 < 0.0) != (grid[k].1 < 0.0);
    for i in 0..grid.len() {
        let left = i > 0 && changes(i - 1, i);
        let right = i + 1 < grid.len() && changes(i, i + 1);
        if grid[i].1.abs() < 1e-3 && !left && !right {
            return None;
        }
    }
    let mut roots = Vec::new();
    for i in 1..grid.len() {
        if changes(i - 1, i) {
            let ((a, fa), (b, fb)) = (grid[i - 1], grid[i]);
            roots.push(a + (b - a) * fa / (fa - fb));
        }
    }
    Some(roots)
}

/// Counts poses by brute force: sample the radial mismatch |tip(0, θP)| − |p| on a dense θP
/// grid (forward kinematics with θM = 0, not the closed form's sub-chain formula), count sign
/// changes, and keep those whose θM = atan2(p) − atan2(tip(0, θP)) fits the MCP limit.
/// Returns None when the case is too close to a tangency or a limit edge for a grid.
fn brute_force_coupled_count(chain: &Chain, target: Point2<f64>) -> Option<usize> {
    let lim = chain.variable_limits().to_vec();
    let n = 10_000;
    let r = target.coords.norm();
    let tip_at = |tp: f64| chain.tip(&chain.joint_angles(&Variables::new(0.0, tp, 0.0)));
    let grid: Vec<(f64, f64)> = (0..=n)
        .map(|i| {
            let tp = lim[1].min + (lim[1].max - lim[1].min) * i as f64 / n as f64;
            (tp, tip_at(tp).coords.norm() - r)
        })
        .collect();
    let mut count = 0;
    for tp in grid_roots(&grid)? {
        let w = tip_at(tp);
        let tm = target.y.atan2(target.x) - w.y.atan2(w.x);
        if fits(tm, lim[0].min, lim[0].max, 1e-4)? {
            count += 1;
        }
    }
    Some(count)
}

/// The number of coupled solutions agrees with the brute-force count, for random targets in
/// a box around the workspace (reachable or not), every finger, three ratios.
#[wasm_bindgen_test(unsupported = test)]
fn coupled_solution_count_matches_brute_force() {
    let mut rng = SplitMix64::new(34);
    let mut compared = 0;
    let mut with_two_or_more = 0;
    for finger in FINGERS {
        for (ratio, wide) in [(2.0 / 3.0, false), (0.3, false), (1.5, false), (2.0 / 3.0, true), (0.3, true)] {
            // Wide limits (PIP and DIP ±π, MCP ±π/2) let the PIP bend either way: since g is
            // even in θP, most reachable targets then have two solutions.
            let mut spec = ChainSpec::finger(finger, Model::Coupled { ratio });
            if wide {
                spec.limits = vec![
                    JointLimit { min: -FRAC_PI_2, max: FRAC_PI_2 },
                    JointLimit { min: -PI, max: PI },
                    JointLimit { min: -PI, max: PI },
                ];
            }
            let chain = spec.build().expect("valid limits");
            let reach = chain.total_length();
            for case in 0..30 {
                // Half the targets anywhere in a box around the finger, half reachable ones.
                let target = if case % 2 == 0 {
                    Point2::new(rng.uniform(-reach, reach), rng.uniform(-reach, reach))
                } else {
                    random_reachable_target(&chain, &mut rng).1
                };
                let form = closed(&chain, target, None);
                check_solutions(&chain, target, None, &form);
                if let Some(count) = brute_force_coupled_count(&chain, target) {
                    assert_eq!(form.solutions.len(), count, "{finger:?} k={ratio} at {target:?}: {form:?}");
                    compared += 1;
                    with_two_or_more += usize::from(count >= 2);
                }
            }
        }
    }
    assert!(compared >= 450, "only {compared} cases compared");
    assert!(with_two_or_more > 0, "no target with several solutions was compared");
}

/// The free model with a tip angle: the number of solutions agrees with a brute-force count
/// over a θP grid of the wrist-distance mismatch |(L1,0) + L2·e(θP)| − |D|, each candidate
/// checked against all three limits.
#[wasm_bindgen_test(unsupported = test)]
fn free_solution_count_matches_brute_force() {
    let mut rng = SplitMix64::new(35);
    let chain = chain(Finger::Index, Model::Free);
    let [l1, l2, l3] = [39.8, 22.4, 15.8];
    let lim = chain.limits().to_vec();
    let mut compared = 0;
    let mut nonzero = 0;
    'cases: for case in 0..400 {
        // Half anywhere with any tip angle; half near a reachable pose's own tip angle.
        let (target, phi) = if case % 2 == 0 {
            (Point2::new(rng.uniform(-40.0, 78.0), rng.uniform(-78.0, 40.0)), rng.uniform(-PI, PI))
        } else {
            let (q, tip) = random_reachable_target(&chain, &mut rng);
            (tip, q.sum() + rng.uniform(-0.3, 0.3))
        };
        let form = closed(&chain, target, Some(phi));
        check_solutions(&chain, target, Some(phi), &form);
        let wrist = target.coords - l3 * nalgebra::Vector2::new(phi.cos(), phi.sin());
        let d = wrist.norm();
        let n = 10_000;
        let grid: Vec<(f64, f64)> = (0..=n)
            .map(|i| {
                let tp = -PI + TAU * i as f64 / n as f64;
                (tp, (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * tp.cos()).sqrt() - d)
            })
            .collect();
        let Some(roots) = grid_roots(&grid) else { continue };
        let mut count = 0;
        for tp in roots {
            let tm = wrist.y.atan2(wrist.x) - (l2 * tp.sin()).atan2(l1 + l2 * tp.cos());
            let td = phi - tm - tp;
            let ok = [(tm, 0), (tp, 1), (td, 2)]
                .iter()
                .map(|&(a, j)| fits(a, lim[j].min, lim[j].max, 1e-4))
                .collect::<Option<Vec<bool>>>();
            match ok {
                Some(v) => count += usize::from(v.iter().all(|&b| b)),
                None => continue 'cases,
            }
        }
        assert_eq!(form.solutions.len(), count, "at {target:?}, φ = {phi}: {form:?}");
        compared += 1;
        nonzero += usize::from(count > 0);
    }
    assert!(compared >= 300 && nonzero >= 100, "compared {compared}, with solutions {nonzero}");
}

/// The straight finger: (78, 0) is reached only by all joints at 0, in both models.
#[wasm_bindgen_test(unsupported = test)]
fn straight_finger_is_the_only_pose_at_full_reach() {
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    let form = closed(&coupled, Point2::new(78.0, 0.0), None);
    assert_eq!(form.solutions.len(), 1, "{form:?}");
    assert!(form.solutions[0].q.amax() < 1e-6);
    let free = chain(Finger::Index, Model::Free);
    let form = closed(&free, Point2::new(78.0, 0.0), Some(0.0));
    assert_eq!(form.solutions.len(), 1, "{form:?}");
    assert!(form.solutions[0].q.amax() < 1e-6);
    // Rotated by θM = −π/4 (inside the MCP limit), the straight finger still reaches 78 mm.
    let target = Point2::new(78.0 * (-PI / 4.0).cos(), 78.0 * (-PI / 4.0).sin());
    let form = closed(&coupled, target, None);
    assert_eq!(form.solutions.len(), 1);
    assert!((form.solutions[0].q.x + PI / 4.0).abs() < 1e-6 && form.solutions[0].q.y.abs() < 1e-6);
}

/// Beyond 78 mm: beyond the reach, with r_max = the finger's length.
#[wasm_bindgen_test(unsupported = test)]
fn beyond_the_reach_names_r_max() {
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    let form = closed(&coupled, Point2::new(60.0, 60.0), None);
    match form.reason {
        Some(Unreachable::BeyondReach { distance, r_max, set_by }) => {
            assert!((distance - 60.0 * 2f64.sqrt()).abs() < 1e-12);
            assert!((r_max - 78.0).abs() < 1e-9);
            // The straight finger is the sub-chain's own maximum (g′(0) = 0), not a limit's.
            assert_eq!(set_by, None);
        }
        other => panic!("expected beyond the reach, got {other:?}"),
    }
}

/// Close to M: inside the inner radius. For k = 2/3 the sub-chain is shortest at the PIP
/// limit θP = −2π/3, so r_min = |w(−2π/3)| computed here from the link vectors.
#[wasm_bindgen_test(unsupported = test)]
fn inside_the_inner_radius_names_r_min() {
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    let form = closed(&coupled, Point2::new(5.0, -5.0), None);
    let tp = -2.0 * PI / 3.0;
    let w = nalgebra::Vector2::new(
        39.8 + 22.4 * tp.cos() + 15.8 * (5.0 * tp / 3.0).cos(),
        22.4 * tp.sin() + 15.8 * (5.0 * tp / 3.0).sin(),
    );
    match form.reason {
        Some(Unreachable::InsideInnerRadius { r_min, set_by, .. }) => {
            assert!((r_min - w.norm()).abs() < 1e-9, "{r_min} vs {}", w.norm());
            assert_eq!(set_by, Some("PIP"));
        }
        other => panic!("expected inside the inner radius, got {other:?}"),
    }
    // With the PIP kept flexed (θP ≤ −0.5) the outer radius is |w(−0.5)|, held by the PIP limit.
    let mut spec = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
    spec.limits[1].max = -0.5;
    let held = spec.build().expect("valid");
    let tp: f64 = -0.5;
    let w = nalgebra::Vector2::new(
        39.8 + 22.4 * tp.cos() + 15.8 * (5.0 * tp / 3.0).cos(),
        22.4 * tp.sin() + 15.8 * (5.0 * tp / 3.0).sin(),
    );
    match closed(&held, Point2::new(77.0, 0.0), None).reason {
        Some(Unreachable::BeyondReach { r_max, set_by, .. }) => {
            assert!((r_max - w.norm()).abs() < 1e-9, "{r_max} vs {}", w.norm());
            assert_eq!(set_by, Some("PIP"));
        }
        other => panic!("expected beyond the reach, got {other:?}"),
    }
}

/// A reachable distance in a forbidden direction: the MCP limit is named, by how much.
#[wasm_bindgen_test(unsupported = test)]
fn mcp_limit_is_named_with_its_excess() {
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    // The straight finger pointing straight up needs θM = π/2, π/6 beyond the MCP limit π/3.
    let form = closed(&coupled, Point2::new(0.0, 78.0), None);
    match form.reason {
        Some(Unreachable::JointLimit { joint, excess, .. }) => {
            assert_eq!(joint, "MCP");
            assert!((excess - PI / 6.0).abs() < 1e-6, "excess {excess}");
        }
        other => panic!("expected the MCP limit, got {other:?}"),
    }
}

/// The free model: a pose with θD = +0.3 (hyperextended past the DIP limit 0) is the only
/// way to reach its tip with its tip angle, except the mirror branch that extends the PIP by
/// +0.5, so the DIP joint is named, 0.3 rad beyond its limit.
#[wasm_bindgen_test(unsupported = test)]
fn free_model_names_the_dip_limit() {
    let free = chain(Finger::Index, Model::Free);
    let q = JointAngles::new(0.0, -0.5, 0.3);
    let form = closed(&free, free.tip(&q), Some(q.sum()));
    match form.reason {
        Some(Unreachable::JointLimit { joint, excess, candidates, .. }) => {
            assert_eq!((joint, candidates), ("DIP", 2));
            assert!((excess - 0.3).abs() < 1e-9, "excess {excess}");
        }
        other => panic!("expected the DIP limit, got {other:?}"),
    }
}

/// The free model with a tip angle that puts the DIP joint out of the two-link reach.
#[wasm_bindgen_test(unsupported = test)]
fn wrist_out_of_reach() {
    let free = chain(Finger::Index, Model::Free);
    // Tip at (78, 0) with the distal phalanx pointing back (φ = π): D = (93.8, 0).
    let form = closed(&free, Point2::new(78.0, 0.0), Some(PI));
    match form.reason {
        Some(Unreachable::WristOutOfReach { wrist, distance, inner, outer }) => {
            assert!((wrist.x - 93.8).abs() < 1e-9 && wrist.y.abs() < 1e-9);
            assert!((distance - 93.8).abs() < 1e-9);
            assert!((inner - 17.4).abs() < 1e-9 && (outer - 62.2).abs() < 1e-9);
        }
        other => panic!("expected the wrist out of reach, got {other:?}"),
    }
}

/// The thumb: straight at (53.3, 0); with the IP flexed by 80° (its limit) the distance is
/// the inner radius, and closer is inside it.
#[wasm_bindgen_test(unsupported = test)]
fn thumb_identities() {
    let thumb = chain(Finger::Thumb, Model::Free);
    let form = closed(&thumb, Point2::new(53.3, 0.0), None);
    assert_eq!(form.solutions.len(), 1);
    assert!(form.solutions[0].q.amax() < 1e-6);
    let a = 80f64.to_radians();
    let r_min = (31.6f64.powi(2) + 21.7f64.powi(2) + 2.0 * 31.6 * 21.7 * a.cos()).sqrt();
    let form = closed(&thumb, Point2::new(0.0, -(r_min - 1.0)), None);
    match form.reason {
        Some(Unreachable::InsideInnerRadius { r_min: got, set_by, .. }) => {
            assert!((got - r_min).abs() < 1e-9);
            assert_eq!(set_by, Some("IP"));
        }
        other => panic!("expected inside the inner radius, got {other:?}"),
    }
}

/// Both elbow branches of an interior target are found (the law of cosines gives ±θP).
#[wasm_bindgen_test(unsupported = test)]
fn free_model_has_both_branches_when_limits_allow() {
    let mut spec = finger_ik::kinematics::ChainSpec::finger(Finger::Index, Model::Free);
    for l in &mut spec.limits {
        *l = finger_ik::kinematics::JointLimit { min: -PI, max: PI };
    }
    let free = spec.build().expect("valid");
    let q = JointAngles::new(0.2, -1.0, -0.4);
    let form = closed(&free, free.tip(&q), Some(q.sum()));
    assert_eq!(form.solutions.len(), 2, "{form:?}");
    assert!((form.solutions[0].q.y + 1.0).abs() < 1e-9 && (form.solutions[1].q.y - 1.0).abs() < 1e-9);
}

/// The report's run (1) ends within 0.01 mm of (12, −18); the exact pose is near it.
#[wasm_bindgen_test(unsupported = test)]
fn report_run_1_is_near_an_exact_solution() {
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    let form = closed(&coupled, Point2::new(12.0, -18.0), None);
    assert!(contains_pose(&form, &coupled.joint_angles(&Variables::new(-0.1439013, -2.03578803, 0.0)), 1e-3));
}

/// Invalid input is a typed error, never a panic.
#[wasm_bindgen_test(unsupported = test)]
fn invalid_input_is_a_typed_error() {
    let free = chain(Finger::Index, Model::Free);
    let coupled = chain(Finger::Index, Model::REPORT_COUPLED);
    let thumb = chain(Finger::Thumb, Model::Free);
    assert!(matches!(free.solve_closed(Point2::new(f64::NAN, 0.0), Some(0.0)), Err(TargetError::NotFinite { .. })));
    assert!(free.solve_closed(Point2::new(10.0, 0.0), None).is_ok_and(|form| form.needs_tip_angle()));
    assert!(matches!(
        free.solve_closed(Point2::new(10.0, 0.0), Some(f64::INFINITY)),
        Err(TargetError::TipAngleNotFinite { .. })
    ));
    assert!(matches!(
        coupled.solve_closed(Point2::new(10.0, 0.0), Some(0.0)),
        Err(TargetError::TipAngleNotApplicable { .. })
    ));
    assert!(matches!(
        thumb.solve_closed(Point2::new(10.0, 0.0), Some(0.0)),
        Err(TargetError::TipAngleNotApplicable { .. })
    ));
    // A tip angle given with many turns is the same tip angle.
    let q = JointAngles::new(0.1, -0.7, -0.4);
    let turned = closed(&free, free.tip(&q), Some(q.sum() + 1e6 * TAU));
    assert!(contains_pose(&turned, &q, 1e-6), "{turned:?}");
    for s in &turned.solutions {
        assert!(s.residual < 1e-9);
    }
    // The origin and huge targets are answered, not rejected.
    for target in [Point2::origin(), Point2::new(1e149, -1e149)] {
        let form = closed(&coupled, target, None);
        assert!(form.solutions.is_empty() && form.reason.is_some());
        let form = closed(&free, target, Some(FRAC_PI_2));
        assert!(form.solutions.is_empty() && form.reason.is_some());
    }
}

/// Extreme but valid chains (phalanges at the accepted 1 mm and 500 mm) are answered without
/// running away or producing NaN; beyond them (10⁻²⁰⁰ mm, 10¹⁴⁰ mm) the chain is refused.
#[wasm_bindgen_test(unsupported = test)]
fn extreme_chains_are_answered() {
    for lengths in [vec![1e-200, 1e-200, 1e-200], vec![1e140, 2e140, 1e140], vec![1.0, 1e-9, 1e9]] {
        let mut spec = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
        spec.lengths = lengths.clone();
        assert!(matches!(spec.build(), Err(ChainError::LinkLength { .. })), "{lengths:?}");
    }
    for lengths in [vec![1.0, 1.0, 1.0], vec![250.0, 500.0, 250.0], vec![1.0, 1.0, 500.0], vec![500.0, 1.0, 1.0]] {
        let mut spec = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
        spec.lengths = lengths.clone();
        let chain = spec.build().expect("valid");
        let q = chain.joint_angles(&Variables::new(0.3, -1.0, 0.0));
        let target = chain.tip(&q);
        let form = closed(&chain, target, None);
        assert!(contains_pose(&form, &q, 1e-6), "{lengths:?}: {form:?}");
        for s in &form.solutions {
            assert!(s.q.iter().all(|a| a.is_finite()) && s.residual <= 1e-9 * chain.total_length().min(f64::MAX));
        }
        // Targets up to MAX_TARGET_MM (1e150 mm) are answered; beyond it they are refused.
        let far = closed(&chain, Point2::new(1e149, 1e149), None);
        assert!(
            matches!(far.reason, Some(Unreachable::BeyondReach { r_max, .. }) if r_max.is_finite() && r_max > 0.0),
            "{far:?}"
        );
        assert!(matches!(chain.solve_closed(Point2::new(1e300, 1e300), None), Err(TargetError::TooFar { .. })));
    }
}

/// The free finger with a tip angle and the thumb, with extreme but valid lengths (1 mm and
/// 500 mm phalanges).
#[wasm_bindgen_test(unsupported = test)]
fn extreme_two_link_chains_are_answered() {
    for scale in [1.0, 250.0] {
        let mut spec = ChainSpec::finger(Finger::Index, Model::Free);
        spec.lengths = vec![2.0 * scale, scale, scale];
        let free = spec.build().expect("valid");
        let q = JointAngles::new(0.3, -1.0, -0.5);
        let form = closed(&free, free.tip(&q), Some(q.sum()));
        assert!(contains_pose(&form, &q, 1e-6), "{scale}: {form:?}");
        let mut spec = ChainSpec::finger(Finger::Thumb, Model::Free);
        spec.lengths = vec![2.0 * scale, scale];
        let thumb = spec.build().expect("valid");
        let q = JointAngles::new(-0.3, -0.5, 0.0);
        let form = closed(&thumb, thumb.tip(&q), None);
        assert!(contains_pose(&form, &q, 1e-6), "{scale}: {form:?}");
        let far = closed(&thumb, Point2::new(1e149, 0.0), None);
        assert!(matches!(far.reason, Some(Unreachable::BeyondReach { r_max, .. }) if r_max.is_finite()), "{far:?}");
        assert!(matches!(thumb.solve_closed(Point2::new(1e300, 0.0), None), Err(TargetError::TooFar { .. })));
    }
}

/// A second method: wherever the report's iterative solver converges (from its start
/// (−π/6, 0), within 0.01 mm), its pose lies next to one of the exact solutions, within the
/// first-order distance ‖J⁻¹‖·residual that its leftover error allows.
#[wasm_bindgen_test(unsupported = test)]
fn report_solver_converges_next_to_an_exact_solution() {
    let chain = chain(Finger::Index, Model::REPORT_COUPLED);
    let mut rng = SplitMix64::new(36);
    let mut converged = 0;
    // A few hundred passes are plenty for the runs that converge at all.
    let options = finger_ik::kinematics::ReportOptions { max_iterations: 300, ..Default::default() };
    for _ in 0..200 {
        let (_, target) = random_reachable_target(&chain, &mut rng);
        let run = chain.solve_report(&Variables::new(-PI / 6.0, 0.0, 0.0), target, &options).expect("valid");
        if run.status != finger_ik::kinematics::Status::Converged {
            continue;
        }
        converged += 1;
        let form = closed(&chain, target, None);
        let near = form.solutions.iter().any(|s| {
            let j = chain.jacobian(&s.variables);
            let m = nalgebra::Matrix2::new(j[(0, 0)], j[(0, 1)], j[(1, 0)], j[(1, 1)]);
            let inverse_norm = 1.0 / m.singular_values().min();
            (s.q - run.q).amax() <= 1.5 * inverse_norm * run.residual + 1e-9
        });
        assert!(near, "report pose {:?} (residual {}) not next to {:?}", run.q, run.residual, form.solutions);
    }
    assert!(converged >= 20, "only {converged} runs converged");
}

// Property tests (native, proptest).
mod properties;
