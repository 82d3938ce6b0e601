//! Sliding along the wall: the report's waypoint sequence recomputed by a literal
//! transcription of its second appendix program, and true sliding checked step by step
//! against the wall line, the path, a first-order bound on the joint motion and the radii.

use std::f64::consts::PI;

use finger_ik::kinematics::{
    CartesianOptions, CartesianRun, Chain, ChainSpec, Finger, InputError, JointAngles, JointLimit, Model, OptionsError,
    ReportOptions, SlideFailure, TargetError, Unreachable, ValueError, Variables, WallError, slide_cartesian,
    slide_waypoints,
};
use nalgebra::{Matrix2, Matrix3, Point2, Vector2};
use wasm_bindgen_test::wasm_bindgen_test;

const WALL: f64 = -18.0;
const REPORT_START: [f64; 2] = [-0.1439013, -2.03578803];

fn index(model: Model) -> Chain {
    Chain::finger(Finger::Index, model).expect("catalogue finger")
}

fn wall_targets() -> Vec<Point2<f64>> {
    (13..=18).map(|x| Point2::new(f64::from(x), WALL)).collect()
}

fn report_start() -> Variables {
    Variables::new(REPORT_START[0], REPORT_START[1], 0.0)
}

/// The report's second appendix program, transcribed literally (its own FK and Jacobian
/// formulas with 39.8 / 22.4 / 15.8 and 5/3, `np.linalg.pinv` as the 2×2 inverse, the clamp
/// at the top of each pass, `tolerance = 0.01`), returning its `x_coordinates`,
/// `y_coordinates` lists, which figure 27 plots.
fn report_program() -> (Vec<f64>, Vec<f64>) {
    let (mp, pd, de) = (39.8, 22.4, 15.8);
    let fk = |t1: f64, t2: f64| {
        Vector2::new(
            t1.cos() * mp + (t1 + t2).cos() * pd + (t1 + 5.0 / 3.0 * t2).cos() * de,
            t1.sin() * mp + (t1 + t2).sin() * pd + (t1 + 5.0 / 3.0 * t2).sin() * de,
        )
    };
    let jacobian_inverse = |t1: f64, t2: f64| {
        let j = Matrix2::new(
            -39.8 * t1.sin() - 22.4 * (t1 + t2).sin() - 15.8 * (t1 + 5.0 / 3.0 * t2).sin(),
            -22.4 * (t1 + t2).sin() - 5.0 / 3.0 * 15.8 * (t1 + 5.0 / 3.0 * t2).sin(),
            39.8 * t1.cos() + 22.4 * (t1 + t2).cos() + 15.8 * (t1 + 5.0 / 3.0 * t2).cos(),
            22.4 * (t1 + t2).cos() + 5.0 / 3.0 * 15.8 * (t1 + 5.0 / 3.0 * t2).cos(),
        );
        j.try_inverse().expect("the wall poses are not singular")
    };
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    let mut initial = Vector2::new(REPORT_START[0], REPORT_START[1]);
    for target in [[13.0, -18.0], [14.0, -18.0], [15.0, -18.0], [16.0, -18.0], [17.0, -18.0], [18.0, -18.0]] {
        let target = Vector2::new(target[0], target[1]);
        let mut joints = initial;
        for _ in 0..10_000 {
            joints.x = joints.x.clamp(-PI / 3.0, PI / 3.0);
            joints.y = joints.y.clamp(-2.0 * PI / 3.0, 0.0);
            let diff = target - fk(joints.x, joints.y);
            let at = fk(joints.x, joints.y);
            xs.push(at.x);
            ys.push(at.y);
            if diff.norm() < 0.01 {
                break;
            }
            joints += jacobian_inverse(joints.x, joints.y) * diff;
        }
        initial = joints;
    }
    (xs, ys)
}

/// The report's run leaves the wall: its largest departure, recomputed from the literal
/// program's plotted points, is more than the report's own 0.01 mm tolerance, and where it
/// happens the tip has also overshot its target (the back and forth of figure 27).
#[wasm_bindgen_test(unsupported = test)]
fn report_waypoints_leave_the_wall() {
    let chain = index(Model::REPORT_COUPLED);
    let run = slide_waypoints(&chain, &report_start(), &wall_targets(), WALL, &ReportOptions::default())
        .expect("valid input");
    let (xs, ys) = report_program();
    let iterates: Vec<Point2<f64>> = run.steps.iter().flat_map(|s| s.solution.trace.iter().map(|it| it.tip)).collect();
    assert_eq!(iterates.len(), xs.len(), "same number of plotted points");
    for (p, (x, y)) in iterates.iter().zip(xs.iter().zip(&ys)) {
        assert!((p.x - x).abs() < 1e-9 && (p.y - y).abs() < 1e-9, "{p:?} vs ({x}, {y})");
    }
    let expected = ys.iter().map(|y| (y - WALL).abs()).fold(0.0, f64::max);
    assert!((run.departure.distance - expected).abs() < 1e-9, "{} vs {expected}", run.departure.distance);
    let at = run.steps[run.departure.step].solution.trace[run.departure.iterate].tip;
    assert_eq!(at, run.departure.tip);
    assert!(run.departure.distance > 0.01, "departure {} mm", run.departure.distance);
    // Every solve converged onto the wall, within the report's tolerance.
    for step in &run.steps {
        assert!(step.solution.residual < 0.01);
    }
    // The overshoot past the targets, recomputed from the plotted points: a point beyond the
    // target it is heading for (the targets increase, so beyond = larger x).
    let mut k = 0;
    let mut overshoot: f64 = 0.0;
    for (s, step) in run.steps.iter().enumerate() {
        for _ in &step.solution.trace {
            overshoot = overshoot.max(xs[k] - (13.0 + s as f64));
            k += 1;
        }
    }
    assert!(overshoot > 0.0 && (run.overshoot.distance - overshoot).abs() < 1e-9);
    // The joint-interpolated path departs at least as far as the iterates.
    assert!(run.joint_path_departure.distance >= run.departure.distance);
}

/// Forward kinematics written here (eq. 1): the tip of a chain with `lengths` at joint angles
/// `q` (padded with zeros past the thumb's two joints).
fn fk_tip(lengths: &[f64], q: &JointAngles) -> Point2<f64> {
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (l, a) in lengths.iter().zip(q.iter()) {
        phi += a;
        x += l * phi.cos();
        y += l * phi.sin();
    }
    Point2::new(x, y)
}

/// Every rendered step of a Cartesian run is on the wall (FK recomputed here), on the path
/// between consecutive targets, in steps of at most `step`, visiting every target.
fn check_on_wall_and_path(chain: &Chain, run: &CartesianRun, start_x: f64, targets: &[Point2<f64>], step: f64) {
    let mut xs = vec![start_x];
    xs.extend(targets.iter().map(|t| t.x));
    let mut segment = 0;
    let mut visited = 0;
    for (i, s) in run.steps.iter().enumerate() {
        let tip = fk_tip(chain.lengths(), &s.q);
        assert!((tip.y - WALL).abs() < 1e-9, "step {i}: tip {tip:?} not exactly on the wall");
        assert!((tip - s.point).norm() < 1e-9, "step {i}: tip {tip:?} not at its path point {:?}", s.point);
        assert!(chain.within_limits(&s.q, 1e-12), "step {i}: {:?} outside the limits", s.q);
        if i == 0 {
            assert!((s.point.x - start_x).abs() < 1e-12);
            continue;
        }
        let prev = run.steps[i - 1].point.x;
        assert!((s.point.x - prev).abs() <= step + 1e-12, "step {i} longer than {step}");
        // Between the current segment's ends.
        let (a, b) = (xs[segment], xs[segment + 1]);
        assert!(s.point.x >= a.min(b) - 1e-12 && s.point.x <= a.max(b) + 1e-12, "step {i} off the segment");
        if (s.point.x - b).abs() < 1e-12 {
            visited += 1;
            segment += 1;
        }
    }
    if run.failure.is_none() {
        assert_eq!(visited, targets.len(), "not every target was visited");
    }
}

/// The largest joint change of a step is bounded to first order by the inverse Jacobian:
/// |Δq| ≤ ‖J⁻¹‖·|Δp| for the 2-DOF models; for the free finger with its tip angle also
/// moving, |Δq| ≤ ‖A⁻¹‖·|(Δp, Δφ)| with A = [J; 1 1 1]. Checked with 10 % slack for the
/// second-order term, and against the run's own bound.
fn check_joint_jumps(chain: &Chain, run: &CartesianRun, bound: f64) {
    let mut largest: f64 = 0.0;
    for i in 1..run.steps.len() {
        let (a, b) = (&run.steps[i - 1], &run.steps[i]);
        let jump = (b.q - a.q).amax();
        assert!((jump - b.joint_jump).abs() < 1e-15, "reported jump differs");
        assert!(jump <= bound, "step {i}: jump {jump} above the bound {bound}");
        largest = largest.max(jump);
        let dp = (b.tip - a.tip).norm();
        let inverse_norm = |u: &Variables| {
            let j = chain.jacobian(u);
            if chain.dof() == 2 {
                let m = Matrix2::new(j[(0, 0)], j[(0, 1)], j[(1, 0)], j[(1, 1)]);
                1.0 / m.singular_values().min()
            } else {
                let m = Matrix3::new(j[(0, 0)], j[(0, 1)], j[(0, 2)], j[(1, 0)], j[(1, 1)], j[(1, 2)], 1.0, 1.0, 1.0);
                1.0 / m.singular_values().min()
            }
        };
        let k = inverse_norm(&a.variables).max(inverse_norm(&b.variables));
        let dphi = b.tip_angle - a.tip_angle;
        let change = if chain.dof() == 2 { dp } else { (dp * dp + dphi * dphi).sqrt() };
        assert!(jump <= 1.1 * k * change + 1e-12, "step {i}: jump {jump} > first-order bound {}", k * change);
    }
    assert!((largest - run.max_joint_jump.0).abs() < 1e-15);
}

/// True sliding of the report's sequence, coupled model: on the wall and continuous.
#[wasm_bindgen_test(unsupported = test)]
fn coupled_slides_truly_along_the_wall() {
    let chain = index(Model::REPORT_COUPLED);
    let options = CartesianOptions::default();
    let start = report_start();
    let run = slide_cartesian(&chain, &start, &wall_targets(), &options).expect("valid input");
    assert!(run.failure.is_none(), "{:?}", run.failure);
    let start_x = chain.tip(&chain.joint_angles(&start)).x;
    check_on_wall_and_path(&chain, &run, start_x, &wall_targets(), options.step);
    check_joint_jumps(&chain, &run, options.max_joint_jump);
    assert!(run.max_wall_error < 1e-9);
    // The same targets by waypoints leave the wall by far more.
    let waypoints = slide_waypoints(&chain, &start, &wall_targets(), WALL, &ReportOptions::default()).expect("valid");
    assert!(waypoints.departure.distance > 1e6 * run.max_wall_error.max(1e-15));
    // The branch is kept: θP stays on one side, and the motion ends at the closed form's
    // unique pose at (18, −18).
    let end = chain.solve_closed(Point2::new(18.0, WALL), None).expect("valid");
    assert_eq!(end.solutions.len(), 1);
    let last = run.steps.last().expect("steps");
    assert!((last.q - end.solutions[0].q).amax() < 1e-12);
}

/// True sliding with the free finger (tip angle continued) and the thumb.
#[wasm_bindgen_test(unsupported = test)]
fn free_finger_and_thumb_slide_along_the_wall() {
    let free = index(Model::Free);
    let options = CartesianOptions::default();
    let start = Variables::new(REPORT_START[0], REPORT_START[1], 2.0 / 3.0 * REPORT_START[1]);
    let run = slide_cartesian(&free, &start, &wall_targets(), &options).expect("valid input");
    assert!(run.failure.is_none(), "{:?}", run.failure);
    check_on_wall_and_path(&free, &run, free.tip(&free.joint_angles(&start)).x, &wall_targets(), options.step);
    check_joint_jumps(&free, &run, options.max_joint_jump);
    // Back and forth along the wall: 18 → 13 → 18.
    let there_and_back = [Point2::new(13.0, WALL), Point2::new(18.0, WALL)];
    let run = slide_cartesian(&free, &start, &there_and_back, &options).expect("valid input");
    assert!(run.failure.is_none(), "{:?}", run.failure);
    check_on_wall_and_path(&free, &run, free.tip(&free.joint_angles(&start)).x, &there_and_back, options.step);
    check_joint_jumps(&free, &run, options.max_joint_jump);
    // The thumb on the wall y = −18, from its pose at (40, −18) to (48, −18) and back to 38.
    let thumb = Chain::finger(Finger::Thumb, Model::Free).expect("thumb");
    let at = thumb.solve_closed(Point2::new(40.0, WALL), None).expect("valid");
    let start = at.solutions.first().expect("reachable").variables;
    let targets = [Point2::new(48.0, WALL), Point2::new(38.0, WALL)];
    let run = slide_cartesian(&thumb, &start, &targets, &options).expect("valid input");
    assert!(run.failure.is_none(), "{:?}", run.failure);
    check_on_wall_and_path(&thumb, &run, 40.0, &targets, options.step);
    check_joint_jumps(&thumb, &run, options.max_joint_jump);
}

/// Sliding out to x = 80 leaves the reachable set where the wall leaves the outer circle
/// r = 78 mm, x = √(78² − 18²); sliding in towards M leaves it where the wall enters the inner
/// circle, r_min = |w(−2π/3)| (the sub-chain at the PIP limit, from the link vectors).
#[wasm_bindgen_test(unsupported = test)]
fn leaving_the_reachable_set_is_reported_where_it_happens() {
    let chain = index(Model::REPORT_COUPLED);
    let options = CartesianOptions::default();
    let run = slide_cartesian(&chain, &report_start(), &[Point2::new(80.0, WALL)], &options).expect("valid");
    let x_out = (78.0f64 * 78.0 - 18.0 * 18.0).sqrt();
    match run.failure {
        Some(SlideFailure::LeavesReachableSet { x, reason: Unreachable::BeyondReach { r_max, .. } }) => {
            assert!(x > x_out && x <= x_out + options.step + 1e-9, "x {x} vs {x_out}");
            assert!((r_max - 78.0).abs() < 1e-9);
        }
        other => panic!("expected beyond the reach, got {other:?}"),
    }
    let last = run.steps.last().expect("steps").point.x;
    assert!(last <= x_out && last > x_out - options.step);
    check_on_wall_and_path(
        &chain,
        &run,
        chain.tip(&chain.joint_angles(&report_start())).x,
        &[Point2::new(80.0, WALL)],
        options.step,
    );

    let tp = -2.0 * PI / 3.0;
    let w = Vector2::new(
        39.8 + 22.4 * tp.cos() + 15.8 * (5.0 * tp / 3.0).cos(),
        22.4 * tp.sin() + 15.8 * (5.0 * tp / 3.0).sin(),
    );
    let x_in = (w.norm_squared() - 18.0 * 18.0).sqrt();
    let run = slide_cartesian(&chain, &report_start(), &[Point2::new(0.0, WALL)], &options).expect("valid");
    match run.failure {
        Some(SlideFailure::LeavesReachableSet { x, reason: Unreachable::InsideInnerRadius { r_min, .. } }) => {
            assert!(x < x_in && x >= x_in - options.step - 1e-9, "x {x} vs {x_in}");
            assert!((r_min - w.norm()).abs() < 1e-9);
        }
        other => panic!("expected inside the inner radius, got {other:?}"),
    }
}

/// With the PIP and DIP free to bend both ways (±π), the branch with the PIP hyperextended
/// ends when the PIP reaches its limit π; the point beyond is reached only by the other
/// branch, far away: a branch flip, reported at that x, not a silent jump.
#[wasm_bindgen_test(unsupported = test)]
fn a_branch_flip_is_refused() {
    let mut spec = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
    spec.limits[1] = JointLimit { min: -PI, max: PI };
    spec.limits[2] = JointLimit { min: -PI, max: PI };
    let chain = spec.build().expect("valid");
    let at = chain.solve_closed(Point2::new(12.0, WALL), None).expect("valid");
    let start = at.solutions.iter().find(|s| s.q.y > 0.0).expect("a hyperextended branch").variables;
    let options = CartesianOptions::default();
    let run = slide_cartesian(&chain, &start, &[Point2::new(40.0, WALL)], &options).expect("valid");
    let Some(SlideFailure::BranchFlip { x, jump, bound }) = run.failure else {
        panic!("expected a branch flip, got {:?}", run.failure)
    };
    let last = run.steps.last().expect("steps");
    assert!(last.q.y > 0.0 && PI - last.q.y < 0.01, "the branch ends at the PIP limit: {:?}", last.q);
    let beyond = chain.solve_closed(Point2::new(x, WALL), None).expect("valid");
    assert!(!beyond.solutions.is_empty(), "the point beyond is reachable");
    for s in &beyond.solutions {
        assert!((s.q - last.q).amax() > bound, "a continuation existed: {:?}", s.q);
        assert!(s.q.y < 0.0, "only the flexed branch reaches it");
    }
    assert!(jump > bound && bound == options.max_joint_jump);
    check_on_wall_and_path(&chain, &run, 12.0, &[Point2::new(40.0, WALL)], options.step);
}

/// Invalid input is a typed error.
#[wasm_bindgen_test(unsupported = test)]
fn invalid_input_is_a_typed_error() {
    let chain = index(Model::REPORT_COUPLED);
    let start = report_start();
    let targets = wall_targets();
    let options = CartesianOptions::default();
    assert_eq!(slide_cartesian(&chain, &start, &[], &options), Err(InputError::Target(TargetError::NoTargets)));
    assert!(matches!(
        slide_cartesian(&chain, &start, &targets, &CartesianOptions { step: 0.0, ..options }),
        Err(InputError::Options(OptionsError::StepSize { .. }))
    ));
    assert!(matches!(
        slide_cartesian(&chain, &start, &targets, &CartesianOptions { max_joint_jump: f64::NAN, ..options }),
        Err(InputError::Options(OptionsError::JointJumpBound { .. }))
    ));
    assert!(matches!(
        slide_cartesian(&chain, &start, &targets, &CartesianOptions { step: 1e-9, ..options }),
        Err(InputError::Options(OptionsError::PathTooLong { .. }))
    ));
    assert!(matches!(
        slide_cartesian(&chain, &start, &[Point2::new(14.0, -17.0)], &options),
        Err(InputError::Target(TargetError::OffWall { .. }))
    ));
    // The report's start pose is 0.0023 mm off the wall y = −18, but 1 mm off y = −17.
    assert!(matches!(
        slide_cartesian(&chain, &start, &[Point2::new(14.0, -17.0)], &CartesianOptions { wall_y: -17.0, ..options }),
        Err(InputError::Target(TargetError::OffWall { .. }))
    ));
    assert!(matches!(
        slide_waypoints(&chain, &start, &targets, f64::INFINITY, &ReportOptions::default()),
        Err(InputError::Wall(WallError::Height { .. }))
    ));
    assert!(matches!(
        slide_waypoints(&chain, &Variables::new(f64::NAN, 0.0, 0.0), &targets, WALL, &ReportOptions::default()),
        Err(InputError::Value(ValueError::NotFinite { .. }))
    ));
}
