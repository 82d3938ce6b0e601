//! The robust solver against independent computations: reachable targets drawn from random
//! in-limit poses must all be solved within 0.01 mm inside the limits; unreachable targets
//! must end at the nearest reachable point, checked by a brute-force search in this file
//! (a dense grid over the joint box, polished by golden-section coordinate descent).

use std::f64::consts::PI;
use wasm_bindgen_test::wasm_bindgen_test;

use finger_ik::kinematics::{
    Chain, Diagnosis, DlsOptions, Finger, InputError, Model, OptionsError, SplitMix64, Status, TargetError, Variables,
};
use nalgebra::Point2;

/// Every finger with every model tested: free, the report's k = 2/3, and a k that narrows θP.
fn chains() -> Vec<(String, Chain)> {
    let mut out = Vec::new();
    for finger in Finger::ALL {
        let models: &[Model] = if finger == Finger::Thumb {
            &[Model::Free]
        } else {
            &[Model::Free, Model::REPORT_COUPLED, Model::Coupled { ratio: 1.2 }]
        };
        for &model in models {
            let chain = Chain::finger(finger, model).expect("catalogue fingers are valid");
            out.push((format!("{} {model:?}", finger.name()), chain));
        }
    }
    out
}

/// The variables' limit box, written out from the chain's joint limits (coupled: θP also
/// keeps θD = k·θP inside the DIP limit).
fn limit_box(chain: &Chain) -> Vec<(f64, f64)> {
    let l = chain.limits();
    match chain.model() {
        Model::Free => l.iter().map(|j| (j.min, j.max)).collect(),
        Model::Coupled { ratio } => {
            let (a, b) = (l[2].min / ratio, l[2].max / ratio);
            let (a, b) = if ratio > 0.0 { (a, b) } else { (b, a) };
            vec![(l[0].min, l[0].max), (l[1].min.max(a), l[1].max.min(b))]
        }
    }
}

/// The fingertip by eq. (1), written out here rather than taken from the library.
fn tip_of(chain: &Chain, u: &[f64]) -> Point2<f64> {
    let lengths = chain.lengths();
    let q: Vec<f64> = match chain.model() {
        Model::Free => u.to_vec(),
        Model::Coupled { ratio } => vec![u[0], u[1], ratio * u[1]],
    };
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (l, a) in lengths.iter().zip(&q) {
        phi += a;
        x += l * phi.cos();
        y += l * phi.sin();
    }
    Point2::new(x, y)
}

fn random_in_box(b: &[(f64, f64)], rng: &mut SplitMix64) -> Vec<f64> {
    b.iter().map(|&(lo, hi)| rng.uniform(lo, hi)).collect()
}

fn vars(u: &[f64]) -> Variables {
    let mut v = Variables::zeros();
    for (i, &a) in u.iter().enumerate() {
        v[i] = a;
    }
    v
}

/// Brute force nearest reachable point: a dense grid over the joint box, then the best few
/// grid points polished by cyclic golden-section searches along each variable.
fn brute_nearest(chain: &Chain, target: Point2<f64>) -> (f64, Point2<f64>) {
    let b = limit_box(chain);
    let per = if b.len() == 3 { 30 } else { 200 };
    let dist = |u: &[f64]| (tip_of(chain, u) - target).norm();
    let mut samples: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut idx = vec![0usize; b.len()];
    loop {
        let u: Vec<f64> =
            idx.iter().zip(&b).map(|(&i, &(lo, hi))| lo + (hi - lo) * i as f64 / (per - 1) as f64).collect();
        samples.push((dist(&u), u));
        let mut k = 0;
        while k < idx.len() {
            idx[k] += 1;
            if idx[k] < per {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
        if k == idx.len() {
            break;
        }
    }
    samples.sort_by(|a, c| a.0.total_cmp(&c.0));
    let mut best = (f64::INFINITY, Point2::origin());
    for (_, start) in samples.iter().take(5) {
        let mut u = [0.0; 3];
        u[..start.len()].copy_from_slice(start);
        let m = b.len();
        let d_at = |u: &[f64; 3]| dist(&u[..m]);
        let mut h: Vec<f64> = b.iter().map(|&(lo, hi)| 2.0 * (hi - lo) / (per - 1) as f64).collect();
        for _ in 0..50 {
            for k in 0..m {
                let (lo, hi) = ((u[k] - h[k]).max(b[k].0), (u[k] + h[k]).min(b[k].1));
                let along = |t: f64| {
                    let mut w = u;
                    w[k] = t;
                    d_at(&w)
                };
                let (mut a, mut c) = (lo, hi);
                let g = (5f64.sqrt() - 1.0) / 2.0;
                for _ in 0..40 {
                    let (x1, x2) = (c - g * (c - a), a + g * (c - a));
                    if along(x1) < along(x2) { c = x2 } else { a = x1 }
                }
                let t = 0.5 * (a + c);
                if along(t) < d_at(&u) {
                    u[k] = t;
                }
                h[k] = (h[k] * 0.75).max(1e-9);
            }
        }
        let d = d_at(&u);
        if d < best.0 {
            best = (d, tip_of(chain, &u[..m]));
        }
    }
    best
}

/// Reachable targets (tips of uniform random in-limit poses), 2000 per finger and model, from
/// a random start and from the report's straight start: all converge within 0.01 mm, with
/// every joint inside its limits, checked by FK and limits written out in this file.
#[wasm_bindgen_test(unsupported = test)]
fn every_reachable_target_is_solved_within_tolerance_inside_the_limits() {
    let options = DlsOptions::default();
    for (name, chain) in chains() {
        let b = limit_box(&chain);
        let mut rng = SplitMix64::new(0xD15);
        let mut solved = 0;
        let n = 2000;
        for i in 0..n {
            let u_true = random_in_box(&b, &mut rng);
            let target = tip_of(&chain, &u_true);
            let start =
                if i % 2 == 0 { vars(&random_in_box(&b, &mut rng)) } else { Variables::new(-PI / 6.0, 0.0, 0.0) };
            let run = chain.solve_dls(&start, target, &options).expect("valid input");
            let u = &run.variables.as_slice()[..b.len()];
            let inside = u.iter().zip(&b).all(|(&a, &(lo, hi))| a >= lo && a <= hi);
            let reached = (tip_of(&chain, u) - target).norm() < 0.01;
            assert!(inside, "{name}: target {target} solved outside the limits at {u:?}");
            assert!(chain.within_limits(&run.q, 0.0), "{name}: joint angles {:?} outside the limits", run.q);
            if run.status == Status::Converged && reached && run.diagnosis.is_none() {
                solved += 1;
            } else {
                panic!("{name}: target {target} (from {u_true:?}) not solved: {:?} {:?}", run.status, run.diagnosis);
            }
        }
        assert_eq!(solved, n, "{name}");
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    BeyondReach,
    InnerHole,
    BesideLimits,
}

/// Seeded unreachable targets of the three kinds for a chain, classified by brute force.
/// An unreachable target of a kind, with the brute-force (distance, nearest tip).
type Unreachable = (Kind, Point2<f64>, (f64, Point2<f64>));

fn unreachable_targets(chain: &Chain, seed: u64, per_kind: usize) -> Vec<Unreachable> {
    let reach = chain.radial_reach();
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::new();
    for kind in [Kind::BeyondReach, Kind::InnerHole, Kind::BesideLimits] {
        let mut found = 0;
        let mut tries = 0;
        while found < per_kind && tries < 200 {
            tries += 1;
            let angle = rng.uniform(-PI, PI);
            let r = match kind {
                Kind::BeyondReach => reach.r_max + rng.uniform(0.5, 30.0),
                Kind::InnerHole => rng.uniform(0.0, reach.r_min - 0.5),
                Kind::BesideLimits => rng.uniform(reach.r_min + 0.5, reach.r_max - 0.5),
            };
            let target = Point2::new(r * angle.cos(), r * angle.sin());
            let brute = brute_nearest(chain, target);
            if kind == Kind::BesideLimits && brute.0 < 0.5 {
                continue; // reachable (or nearly): not a test of the nearest point
            }
            out.push((kind, target, brute));
            found += 1;
        }
        assert_eq!(found, per_kind, "could not find {kind:?} targets");
    }
    out
}

/// For unreachable targets the tip ends within 0.01 mm of the brute-force nearest point, no
/// farther from the target than it, the status says out of reach and the diagnosis matches
/// the kind of target.
#[wasm_bindgen_test(unsupported = test)]
fn unreachable_targets_end_at_the_nearest_reachable_point() {
    check_nearest_points(77, 2);
}

/// The same with many more targets (run with `cargo test --release -- --ignored`).
#[wasm_bindgen_test(unsupported = test)]
#[ignore = "heavy sweep, run in release"]
fn unreachable_targets_end_at_the_nearest_reachable_point_heavy_sweep() {
    check_nearest_points(2026, 25);
}

fn check_nearest_points(seed: u64, per_kind: usize) {
    let options = DlsOptions::default();
    for (name, chain) in chains() {
        let reach = chain.radial_reach();
        for (kind, target, (brute_distance, brute_tip)) in unreachable_targets(&chain, seed, per_kind) {
            let run = chain.solve_dls(&Variables::new(-PI / 6.0, 0.0, 0.0), target, &options).expect("valid input");
            assert_eq!(run.status, Status::OutOfReach, "{name} {kind:?} {target}");
            assert!(chain.within_limits(&run.q, 0.0), "{name} {kind:?}: nearest pose outside the limits");
            assert!((tip_of(&chain, &run.variables.as_slice()[..chain.dof()]) - run.tip).norm() < 1e-9);
            assert!(
                run.residual <= brute_distance + 1e-4,
                "{name} {kind:?} {target}: solver {} mm, brute force {brute_distance} mm",
                run.residual
            );
            assert!(
                (run.tip - brute_tip).norm() <= 0.01,
                "{name} {kind:?} {target}: nearest {} vs brute force {brute_tip}",
                run.tip
            );
            let d = target.coords.norm();
            match (kind, &run.diagnosis) {
                (Kind::BeyondReach, Some(Diagnosis::OutsideReach { distance, r_max })) => {
                    assert!((distance - d).abs() < 1e-12 && (r_max - reach.r_max).abs() < 1e-12);
                }
                (Kind::InnerHole, Some(Diagnosis::InsideInnerLimit { distance, r_min })) => {
                    assert!((distance - d).abs() < 1e-12 && (r_min - reach.r_min).abs() < 1e-12);
                }
                (Kind::BesideLimits, Some(Diagnosis::HeldAtLimit { joints })) => assert!(!joints.is_empty()),
                (Kind::BesideLimits, Some(Diagnosis::SingularFold)) => {}
                (k, other) => panic!("{name} {k:?} {target}: diagnosis {other:?}"),
            }
        }
    }
}

/// r_min and r_max against dense sampling of the joint box: no sample beats them, the
/// closest sample comes within the grid's resolution, and the returned poses attain them.
#[wasm_bindgen_test(unsupported = test)]
fn radial_reach_bounds_every_sample_and_is_attained() {
    for (name, chain) in chains() {
        let reach = chain.radial_reach();
        let b = limit_box(&chain);
        let mut rng = SplitMix64::new(5);
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for _ in 0..40_000 {
            let r = tip_of(&chain, &random_in_box(&b, &mut rng)).coords.norm();
            lo = lo.min(r);
            hi = hi.max(r);
        }
        assert!(lo >= reach.r_min - 1e-9 && hi <= reach.r_max + 1e-9, "{name}: samples [{lo}, {hi}] vs {reach:?}");
        assert!(lo - reach.r_min < 0.2 && reach.r_max - hi < 0.2, "{name}: samples [{lo}, {hi}] vs {reach:?}");
        // r_min is the distance from M to the nearest reachable point: brute force agrees.
        let (brute_min, _) = brute_nearest(&chain, Point2::origin());
        assert!((brute_min - reach.r_min).abs() < 1e-6, "{name}: brute force r_min {brute_min} vs {}", reach.r_min);
        for (q, r) in [(reach.q_min, reach.r_min), (reach.q_max, reach.r_max)] {
            assert!(chain.within_limits(&q, 1e-12), "{name}: {q:?}");
            assert!((chain.tip(&q).coords.norm() - r).abs() < 1e-9, "{name}");
        }
    }
}

/// The straight finger reaches 78 mm: a target at 95 mm ends at (78, 0) with the message.
#[wasm_bindgen_test(unsupported = test)]
fn a_target_beyond_reach_ends_on_the_straight_finger_with_the_reason_in_words() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    let run = chain.solve_dls(&chain.limit_centre(), Point2::new(95.0, 0.0), &DlsOptions::default()).expect("valid");
    assert_eq!(run.status, Status::OutOfReach);
    assert!((run.tip - Point2::new(78.0, 0.0)).norm() < 1e-6);
    let d = run.diagnosis.expect("a failure says why");
    assert_eq!(d.name(), "outside_reach");
    assert!(d.message().starts_with("target 95.0 mm from M, beyond the finger's reach r_max = 78.0 mm"), "{d}");
}

/// An iteration cap of 10⁹ does not hang on an unreachable target: stagnation ends every
/// start, so the steps stay within (restarts + 1) × the per-start cap.
#[wasm_bindgen_test(unsupported = test)]
fn a_huge_iteration_cap_never_hangs() {
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("valid");
    let options = DlsOptions { max_iterations: 1_000_000_000, ..DlsOptions::default() };
    let run = chain.solve_dls(&chain.limit_centre(), Point2::new(5.0, 5.0), &options).expect("valid");
    assert_eq!(run.status, Status::OutOfReach);
    assert!(run.iterations <= u64::from(options.restarts + 1) * options.max_iterations_per_start);
    assert!(matches!(run.diagnosis, Some(Diagnosis::InsideInnerLimit { .. })));
}

/// A small budget runs out: the status is the iteration limit and the diagnosis says not settled.
#[wasm_bindgen_test(unsupported = test)]
fn a_spent_budget_is_an_iteration_limit_not_out_of_reach() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    let options = DlsOptions { max_iterations: 1, ..DlsOptions::default() };
    let run = chain.solve_dls(&Variables::new(1.0, -2.0, -2.0), Point2::new(60.0, -30.0), &options).expect("valid");
    assert_eq!(run.status, Status::IterationLimit);
    assert_eq!(run.iterations, 1);
    assert!(matches!(run.diagnosis, Some(Diagnosis::NotSettled { .. })));
}

/// The trace is recorded only when asked; then it starts at the start pose and ends at the answer.
#[wasm_bindgen_test(unsupported = test)]
fn the_trace_is_optional_and_ends_at_the_solution() {
    let chain = Chain::finger(Finger::Middle, Model::REPORT_COUPLED).expect("valid");
    let start = Variables::new(-PI / 6.0, -0.5, 0.0);
    let target = Point2::new(30.0, -40.0);
    let quiet = chain.solve_dls(&start, target, &DlsOptions::default()).expect("valid");
    assert!(quiet.trace.is_empty());
    let traced =
        chain.solve_dls(&start, target, &DlsOptions { record_trace: true, ..DlsOptions::default() }).expect("valid");
    assert_eq!(traced.variables, quiet.variables);
    assert_eq!(traced.trace.first().map(|it| it.variables), Some(start));
    assert_eq!(traced.trace.last().map(|it| it.tip), Some(traced.tip));
    for it in &traced.trace {
        assert!((it.error - (target - it.tip)).norm() < 1e-12);
        assert!(chain.within_limits(&it.q, 0.0));
    }
    // The report's straight start is singular: the solver first moves 20 % towards the centre
    // (it was 5 % until the benchmark showed that 20 % saves about 1.5 steps per solve; the
    // check is the same: the first recorded iterate is the nudged start, not the straight one).
    let straight = Variables::new(-PI / 6.0, 0.0, 0.0);
    let run =
        chain.solve_dls(&straight, target, &DlsOptions { record_trace: true, ..DlsOptions::default() }).expect("valid");
    let first = run.trace.first().map(|it| it.variables).unwrap_or(straight);
    assert!((first - (straight + 0.2 * (chain.limit_centre() - straight))).norm() < 1e-12, "{first}");
}

/// The straight start is recognised from its angles (all joints after the first at 0), without
/// its Jacobian being computed. That shortcut must agree with the Jacobian's own verdict: the
/// straight pose's Jacobian (SVD here) is singular, and a start bent by only 1e-9 rad, which the
/// solver judges by its Jacobian, is nudged to the same place and solved the same way.
#[wasm_bindgen_test(unsupported = test)]
fn the_straight_start_is_nudged_as_its_singular_jacobian_asks() {
    for (name, chain) in chains() {
        let n = chain.dof();
        let mut straight = Variables::zeros();
        straight[0] = -PI / 6.0;
        let sv = chain.jacobian(&straight).svd(false, false).singular_values;
        assert!(sv.min() <= 1e-9 * sv.max(), "{name}: the straight finger is singular, {sv}");
        let mut bent = straight;
        for i in 1..n {
            bent[i] = -1e-9;
        }
        let centre = chain.limit_centre();
        let target = chain.tip(&chain.joint_angles(&(centre + 0.3 * (straight - centre))));
        let options = DlsOptions { record_trace: true, ..DlsOptions::default() };
        let a = chain.solve_dls(&straight, target, &options).expect("valid");
        let b = chain.solve_dls(&bent, target, &options).expect("valid");
        let first = |run: &finger_ik::kinematics::Solution| run.trace.first().map(|it| it.variables);
        let (fa, fb) = (first(&a).expect("traced"), first(&b).expect("traced"));
        assert!((fa - fb).norm() < 1e-8, "{name}: nudged to {fa} and {fb}");
        assert!((fa - straight).norm() > 0.1, "{name}: the straight start was not nudged");
        for run in [&a, &b] {
            assert_eq!(run.status, Status::Converged, "{name}");
            assert!(run.residual < 0.01 && chain.within_limits(&run.q, 0.0), "{name}");
        }
        assert!((a.variables - b.variables).norm() < 1e-6, "{name}: {} vs {}", a.variables, b.variables);
        assert_eq!(a.iterations, b.iterations, "{name}");
    }
}

/// Bad options are typed errors naming the option.
#[wasm_bindgen_test(unsupported = test)]
fn bad_options_are_rejected_with_the_option_named() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    let start = chain.limit_centre();
    let t = Point2::new(40.0, 0.0);
    let bad = DlsOptions { initial_damping: 0.0, ..DlsOptions::default() };
    let err = chain.solve_dls(&start, t, &bad).expect_err("zero damping");
    assert!(matches!(err, InputError::Options(OptionsError::SolverOption { option: "initial_damping", .. })));
    assert!(err.to_string().contains("initial_damping"));
    let bad = DlsOptions { tolerance: f64::NAN, ..DlsOptions::default() };
    assert!(matches!(chain.solve_dls(&start, t, &bad), Err(InputError::Options(OptionsError::Tolerance { .. }))));
    assert!(matches!(
        chain.solve_dls(&start, Point2::new(f64::NAN, 0.0), &DlsOptions::default()),
        Err(InputError::Target(TargetError::NotFinite { .. }))
    ));
}

/// A target 1e200 mm away: the squared error overflows to infinity, yet the
/// outcome stays finite: pose, tip, residual and distance.
#[wasm_bindgen_test(unsupported = test)]
fn a_very_far_target_gives_a_finite_outcome() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    // The farthest target a solver answers (MAX_TARGET_MM = 1e150 mm); beyond it, refused.
    assert!(matches!(
        chain.solve_dls(&chain.limit_centre(), Point2::new(0.0, 1e200), &DlsOptions::default()),
        Err(finger_ik::kinematics::InputError::Target(finger_ik::kinematics::TargetError::TooFar { .. }))
    ));
    let target = Point2::new(0.0, 1e149);
    let run = chain.solve_dls(&chain.limit_centre(), target, &DlsOptions::default()).expect("valid");
    assert_eq!(run.status, Status::OutOfReach);
    assert!(run.residual.is_finite() && run.tip.x.is_finite() && run.tip.y.is_finite());
    assert!(run.variables.iter().all(|v| v.is_finite()));
    match run.diagnosis {
        Some(Diagnosis::OutsideReach { distance, .. }) => assert!(distance.is_finite()),
        other => panic!("{other:?}"),
    }
}

/// Regression: beside the limit boundary, where the boundary arc (the tip turning about D,
/// radius 15.8 mm) curves almost like a circle about the target, Gauss–Newton crawled and
/// stopped 0.037 mm along the arc from the nearest point, with a distance only 6e-6 mm too
/// long. The Newton polish on the full Hessian puts it within 0.01 mm (brute force here).
#[wasm_bindgen_test(unsupported = test)]
fn nearest_point_is_exact_where_the_boundary_curves_like_a_circle_about_the_target() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("valid");
    let target = Point2::new(32.32644600812142, 55.46143900846912);
    let run = chain.solve_dls(&Variables::new(-PI / 6.0, 0.0, 0.0), target, &DlsOptions::default()).expect("valid");
    let (brute_distance, brute_tip) = brute_nearest(&chain, target);
    assert_eq!(run.status, Status::OutOfReach);
    assert!(run.residual <= brute_distance + 1e-9, "{} vs {brute_distance}", run.residual);
    assert!((run.tip - brute_tip).norm() <= 0.01, "{} vs {brute_tip}", run.tip);
}

/// Regression (found by tests/kinematics/dls/properties.rs): with k = −1.088…, θP's limit derived from
/// the DIP limit as bound/k gave θD = k·θP one ulp above the DIP limit, so a pose on that
/// limit (here the target's own pose) was reported with a joint outside its limits.
#[wasm_bindgen_test(unsupported = test)]
fn coupled_limits_keep_dip_inside_its_limit_under_rounding() {
    use finger_ik::kinematics::{ChainSpec, JointLimit};
    let ratio = -1.0882121325637992;
    let limit = |low: f64, width: f64| JointLimit { min: low, max: low + width };
    let spec = ChainSpec {
        lengths: vec![39.8, 22.4, 15.8],
        limits: vec![
            limit(0.0, 0.05),
            limit(-1.6656298813317938, 0.3548021188458245),
            limit(-0.06840148543222, 1.4949486983381608),
        ],
        model: Model::Coupled { ratio },
    };
    let chain = spec.build().expect("feasible coupling");
    let p = chain.variable_limits()[1];
    for end in [p.min, p.max] {
        let dip = ratio * end;
        assert!(dip >= spec.limits[2].min && dip <= spec.limits[2].max, "θD = {dip} outside {:?}", spec.limits[2]);
    }
    let u = Variables::new(0.0, p.min, 0.0);
    let target = tip_of(&chain, &[u.x, u.y]);
    let run = chain.solve_dls(&Variables::new(0.02, p.max, 0.0), target, &DlsOptions::default()).expect("valid");
    assert_eq!(run.status, Status::Converged);
    assert!(chain.within_limits(&run.q, 0.0), "{:?}", run.q);
}

/// Regression (found by tests/kinematics/dls/properties.rs in about 1 % of its runs, on the coupled model
/// and the thumb): under narrow limits the search from the limit corner, from the centre (whose
/// first long step is clamped onto that corner) and from every restart ended at a constrained
/// local minimum 0.057 mm off a reachable target, θP held at its lower limit where |M→tip|
/// turns back. A two-variable chain now falls back to its exact poses. The target is the tip of
/// an in-limit pose, by forward kinematics written in this file.
#[wasm_bindgen_test(unsupported = test)]
fn a_two_variable_chain_held_in_a_local_minimum_takes_its_exact_pose() {
    use finger_ik::kinematics::{ChainSpec, JointLimit};
    let (lows, widths) = (
        [0.0, -1.838_215_523_478_840_9, -2.179_577_838_562_714],
        [1.961_818_126_104_275_3, 0.847_877_546_489_299_4, 0.076_153_523_799_995_76],
    );
    let mut spec = ChainSpec::finger(Finger::Little, Model::Coupled { ratio: 1.204_918_652_012_740_2 });
    spec.limits = (0..3).map(|i| JointLimit { min: lows[i], max: lows[i] + widths[i] }).collect();
    let chain = spec.build().expect("feasible coupling");
    let l = chain.variable_limits();
    let u = Variables::new(
        l[0].min + 0.140_591_210_083_947_12 * (l[0].max - l[0].min),
        l[1].min + 0.525_018_968_348_328_5 * (l[1].max - l[1].min),
        0.0,
    );
    let target = tip_of(&chain, &[u.x, u.y]);
    let run = chain.solve_dls(&Variables::new(l[0].min, l[1].min, 0.0), target, &DlsOptions::default()).expect("valid");
    assert_eq!(run.status, Status::Converged, "{:?}", run.diagnosis);
    assert!((tip_of(&chain, &[run.variables.x, run.variables.y]) - target).norm() < 0.01);
    assert!(chain.within_limits(&run.q, 0.0), "{:?}", run.q);
}

// Property tests (native, proptest).
mod properties;

/// The robust solver's real start (issue 16: the page named the report's (−30°, 0°) while the
/// trace began elsewhere): from the straight finger it moves a fifth of the way to the centre
/// of the limit box, here θM −30° → −24° (centre 0°), θP 0° → −12° (centre −60°), θD = ⅔θP = −8°,
/// and its trace begins exactly at `dls_start`.
#[wasm_bindgen_test(unsupported = test)]
fn the_robust_solver_starts_where_dls_start_says() {
    let index = Chain::finger(Finger::Index, Model::REPORT_COUPLED).expect("valid");
    let report = Variables::new(-PI / 6.0, 0.0, 0.0);
    let start = index.dls_start(&report);
    let q = index.joint_angles(&start);
    for (got, want) in [(q.x, -24.0), (q.y, -12.0), (q.z, -8.0)] {
        assert!((got.to_degrees() - want).abs() < 1e-9, "{}° against {want}°", got.to_degrees());
    }
    let options = DlsOptions { record_trace: true, ..DlsOptions::default() };
    let run = index.solve_dls(&report, Point2::new(12.0, -18.0), &options).expect("valid");
    assert_eq!(run.trace[0].variables, start);
    // A bent start is no singularity: it is taken as it is (clamped into the limits).
    let bent = Variables::new(0.2, -1.0, 0.0);
    assert_eq!(index.dls_start(&bent), bent);
    let run = index.solve_dls(&bent, Point2::new(12.0, -18.0), &options).expect("valid");
    assert_eq!(run.trace[0].variables, bent);
}
