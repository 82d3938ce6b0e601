//! The joint-space picture's sets against the analysis (the workspace's extremes, the wall's
//! touch intervals) and against brute-force grids written out here: det J by finite
//! differences of eq. (1), the tip's height over the wall, the manipulability of the free slices.

use finger_ik::analysis::joint_space::{
    GRID, JointPlane, TOLERANCE_GRID, WallSets, coupled_singular_tp, joint_inside, singular_set, tolerance_set,
};
use finger_ik::analysis::wall::touch_intervals;
use finger_ik::analysis::workspace::Workspace;
use finger_ik::kinematics::{Chain, ChainSpec, Finger, JointLimit, Model, REPORT_WALL_Y, Variables};

/// The report's index finger: lengths 39.8, 22.4, 15.8 mm, θD = (2/3)·θP.
const L: [f64; 3] = [39.8, 22.4, 15.8];
const K: f64 = 2.0 / 3.0;

/// Eq. (1) written out: the coupled tip at (θM, θP).
fn tip(m: f64, p: f64) -> [f64; 2] {
    tip_k(m, p, K)
}

/// Eq. (1) with the coupling θD = k·θP.
fn tip_k(m: f64, p: f64, k: f64) -> [f64; 2] {
    let (a, b, c) = (m, m + p, m + p + k * p);
    [L[0] * a.cos() + L[1] * b.cos() + L[2] * c.cos(), L[0] * a.sin() + L[1] * b.sin() + L[2] * c.sin()]
}

/// det J by central finite differences of eq. (1).
fn det_fd(m: f64, p: f64) -> f64 {
    det_fd_k(m, p, K)
}

fn det_fd_k(m: f64, p: f64, k: f64) -> f64 {
    let h = 1e-6;
    let (tm1, tm0) = (tip_k(m + h, p, k), tip_k(m - h, p, k));
    let (tp1, tp0) = (tip_k(m, p + h, k), tip_k(m, p - h, k));
    let jm = [(tm1[0] - tm0[0]) / (2.0 * h), (tm1[1] - tm0[1]) / (2.0 * h)];
    let jp = [(tp1[0] - tp0[0]) / (2.0 * h), (tp1[1] - tp0[1]) / (2.0 * h)];
    jm[0] * jp[1] - jm[1] * jp[0]
}

fn report() -> (Chain, JointPlane) {
    let chain = Chain::report_index();
    assert_eq!(chain.lengths(), &L[..], "the test's eq. (1) is the report's chain");
    let plane = JointPlane::of(&chain, [0, 1], &Variables::zeros()).expect("θM, θP");
    (chain, plane)
}

#[test]
fn the_coupled_finger_is_singular_on_the_straight_line_tp_zero_and_nowhere_else_in_its_limits() {
    let (chain, plane) = report();
    let set = singular_set(&chain, &plane);
    assert!(set.a_lines.is_empty() && set.points.is_empty());
    // θP = 0 is the upper PIP limit: the straight finger.
    assert!(set.b_lines.contains(&0.0), "{:?}", set.b_lines);
    // Brute force: det J's sign changes along θP, on a 240 × 240 grid over the box, lie next
    // to a singular line; and det J vanishes on every line.
    let [lm, lp] = plane.limits;
    let n = 240;
    let step = (lp.max - lp.min) / f64::from(n);
    for i in 0..=n {
        let m = lm.min + (lm.max - lm.min) * f64::from(i) / f64::from(n);
        for j in 0..n {
            let (p0, p1) = (lp.min + step * f64::from(j), lp.min + step * f64::from(j + 1));
            if det_fd(m, p0).signum() != det_fd(m, p1).signum() && det_fd(m, p1) != 0.0 {
                assert!(
                    set.b_lines.iter().any(|&b| b >= p0 - step && b <= p1 + step),
                    "det J changes sign between θP = {p0} and {p1} (θM = {m}), away from {:?}",
                    set.b_lines
                );
            }
        }
        for &b in &set.b_lines {
            assert!(det_fd(m, b).abs() < 1e-4, "det J = {} on the singular line θP = {b}", det_fd(m, b));
        }
    }
}

#[test]
fn every_critical_radius_of_the_workspace_lies_on_a_singular_line() {
    // The workspace's r_min and r_max are attained where |tip| turns in θP (then det J = 0) or
    // at a θP limit; r_max = 78 mm is the straight finger.
    let (chain, _) = report();
    let limit = chain.variable_limits()[1];
    let tps = coupled_singular_tp(chain.lengths(), K, limit);
    let ws = Workspace::of(&chain);
    for (name, extreme) in ws.extremes().into_iter().filter(|(n, _)| n.starts_with('r')) {
        let tp = extreme.q[1];
        let at_limit = (tp - limit.min).abs() < 1e-9 || (tp - limit.max).abs() < 1e-9;
        let on_line = tps.iter().any(|&s| (s - tp).abs() < 1e-6);
        assert!(at_limit || on_line, "{name} at θP = {tp} is neither at a limit nor singular ({tps:?})");
        if name == "r_max" {
            assert!((extreme.value - 78.0).abs() < 1e-9 && on_line, "{name} = {}", extreme.value);
        }
    }
    // A finger that bends further (PIP and DIP to −170°, k = 1): |w(θP)| turns inside the
    // limit too. Brute force: det J changes sign along θP only next to the lines found.
    let mut spec = ChainSpec::finger(Finger::Index, Model::Coupled { ratio: 1.0 });
    spec.limits[1] = JointLimit { min: -170f64.to_radians(), max: 0.0 };
    spec.limits[2] = JointLimit { min: -170f64.to_radians(), max: 0.0 };
    let wide = spec.build().expect("a coupled chain");
    let limit = wide.variable_limits()[1];
    let tps = coupled_singular_tp(wide.lengths(), 1.0, limit);
    assert!(tps.iter().any(|&t| t < -0.1), "an interior turning point: {tps:?}");
    let n = 2000;
    let step = (limit.max - limit.min) / f64::from(n);
    let mut changes = 0;
    for j in 0..n {
        let (p0, p1) = (limit.min + step * f64::from(j), limit.min + step * f64::from(j + 1));
        if det_fd_k(0.3, p0, 1.0).signum() != det_fd_k(0.3, p1, 1.0).signum() && det_fd_k(0.3, p1, 1.0) != 0.0 {
            changes += 1;
            assert!(tps.iter().any(|&b| b >= p0 - step && b <= p1 + step), "sign change at θP ≈ {p0}, off {tps:?}");
        }
    }
    for &tp in &tps {
        assert!(det_fd_k(0.3, tp, 1.0).abs() < 1e-4, "det J = {} at θP = {tp}", det_fd_k(0.3, tp, 1.0));
    }
    assert_eq!(
        changes,
        tps.iter().filter(|&&t| t > limit.min && t < -1e-9).count(),
        "each interior line is a sign change"
    );
}

#[test]
fn the_wall_curve_is_where_the_tip_height_over_the_wall_changes_sign() {
    let (chain, plane) = report();
    let h = REPORT_WALL_Y;
    let sets = WallSets::compute(&chain, &plane, h, GRID);
    assert!(!sets.wall_curve.is_empty());
    // On the curve the tip is on the wall, to the grid's interpolation error.
    for seg in &sets.wall_curve {
        for p in seg {
            let y = tip(p[0], p[1])[1];
            assert!((y - h).abs() < 0.05, "tip y = {y} at a curve point {p:?}");
        }
    }
    // Brute force on a grid three times finer: every sign change of tip y − h lies within two
    // of the curve's grid cells of a curve segment.
    let [lm, lp] = plane.limits;
    let cell = ((lm.max - lm.min) / GRID as f64).max((lp.max - lp.min) / GRID as f64);
    let n = 3 * GRID;
    let at = |i: usize, j: usize| {
        let m = lm.min + (lm.max - lm.min) * i as f64 / n as f64;
        let p = lp.min + (lp.max - lp.min) * j as f64 / n as f64;
        (m, p, tip(m, p)[1] - h)
    };
    let near_curve = |m: f64, p: f64| {
        sets.wall_curve
            .iter()
            .any(|s| s.iter().any(|q| (q[0] - m).abs() <= 2.0 * cell && (q[1] - p).abs() <= 2.0 * cell))
    };
    let mut changes = 0;
    for i in 0..n {
        for j in 0..=n {
            let (m0, p0, f0) = at(i, j);
            let (m1, _, f1) = at(i + 1, j);
            if (f0 < 0.0) != (f1 < 0.0) {
                changes += 1;
                assert!(
                    near_curve(0.5 * (m0 + m1), p0),
                    "tip y − h changes sign at θM ≈ {m0}, θP = {p0}, off the curve"
                );
            }
        }
    }
    assert!(changes > 0);
    // The analysis's touch intervals: the tips along the curve span exactly the x the tip can
    // touch on the wall (to the grid's resolution, ≈ 1 mm here).
    let intervals = touch_intervals(&chain, h).expect("the report's wall");
    let xs: Vec<f64> = sets.wall_curve.iter().flatten().map(|p| tip(p[0], p[1])[0]).collect();
    for &x in &xs {
        assert!(intervals.iter().any(|iv| x >= iv[0] - 0.05 && x <= iv[1] + 0.05), "tip x = {x} outside {intervals:?}");
    }
    for iv in &intervals {
        for end in iv {
            assert!(xs.iter().any(|x| (x - end).abs() < 1.0), "touch interval end {end} mm not on the curve");
        }
    }
}

#[test]
fn the_shaded_cells_are_the_poses_with_a_joint_inside_the_wall() {
    let (chain, plane) = report();
    let h = REPORT_WALL_Y;
    let sets = WallSets::compute(&chain, &plane, h, GRID);
    assert!(!sets.inside.is_empty());
    // Brute force: P, D, E written out; at the centre of each grid cell, shaded iff inside.
    let g = sets.grid;
    for i in 0..g.n {
        for j in 0..g.n {
            let (m, p) = (0.5 * (g.a_at(i) + g.a_at(i + 1)), 0.5 * (g.b_at(j) + g.b_at(j + 1)));
            let pp = L[0] * m.sin();
            let dd = pp + L[1] * (m + p).sin();
            let inside = pp < h || dd < h || tip(m, p)[1] < h;
            let shaded = sets.inside.iter().any(|r| m > r[0] && m < r[1] && p > r[2] && p < r[3]);
            assert_eq!(inside, shaded, "θM = {m}, θP = {p}");
            assert_eq!(inside, joint_inside(&chain, &Variables::new(m, p, 0.0), h));
        }
    }
}

#[test]
fn the_tolerance_set_surrounds_the_poses_that_reach_the_target_and_is_empty_out_of_reach() {
    let (chain, plane) = report();
    // Run (1)'s target: reachable; the report's tolerance 0.01 mm.
    let spots = tolerance_set(&chain, &plane, [12.0, -18.0], 0.01, TOLERANCE_GRID);
    assert!(!spots.is_empty() && spots.len() <= 2, "{} spots", spots.len());
    for s in &spots {
        let t = tip(s.centre[0], s.centre[1]);
        assert!((t[0] - 12.0).hypot(t[1] + 18.0) < 1e-8, "{t:?}");
        for p in &s.outline {
            let t = tip(p[0], p[1]);
            let d = (t[0] - 12.0).hypot(t[1] + 18.0);
            assert!((d - 0.01).abs() < 1e-4, "an outline point {d} mm from the target");
        }
    }
    // Run (2)'s target (7, −6) lies inside the inner boundary: no pose within tolerance.
    assert!(tolerance_set(&chain, &plane, [7.0, -6.0], 0.01, TOLERANCE_GRID).is_empty());
}

#[test]
fn a_free_slice_is_singular_only_where_the_phalanges_can_be_in_line() {
    let chain = Chain::finger(Finger::Index, Model::Free).expect("free index");
    let w = |u: Variables| chain.manipulability(&u).w();
    // θD held straight: the (θM, θP) slice is singular on θP = 0.
    let straight = JointPlane::of(&chain, [0, 1], &Variables::zeros()).expect("plane");
    let set = singular_set(&chain, &straight);
    assert_eq!(set.b_lines, vec![0.0]);
    assert!(w(straight.variables(-0.4, 0.0)) < 1e-9);
    // θD held bent: no singular pose in the slice; brute force: the manipulability stays away from 0.
    let bent = JointPlane::of(&chain, [0, 1], &Variables::new(0.0, 0.0, -30f64.to_radians())).expect("plane");
    assert!(singular_set(&chain, &bent).is_empty());
    let [la, lb] = bent.limits;
    let smallest = (0..=60)
        .flat_map(|i| (0..=60).map(move |j| (i, j)))
        .map(|(i, j)| {
            let a = la.min + (la.max - la.min) * f64::from(i) / 60.0;
            let b = lb.min + (lb.max - lb.min) * f64::from(j) / 60.0;
            w(bent.variables(a, b))
        })
        .fold(f64::INFINITY, f64::min);
    assert!(smallest > 1.0, "manipulability {smallest} mm² in a slice said to have no singular pose");
    // The (θP, θD) slice: one point, the straight finger, where w = 0.
    let pd = JointPlane::of(&chain, [1, 2], &Variables::new(-0.5, 0.0, 0.0)).expect("plane");
    let set = singular_set(&chain, &pd);
    assert_eq!(set.points, vec![[0.0, 0.0]]);
    assert!(set.a_lines.is_empty() && set.b_lines.is_empty());
    assert!(w(pd.variables(0.0, 0.0)) < 1e-9 && w(pd.variables(-0.05, 0.0)) > 1e-3);
    // Not a plane: the same variable twice, or one the chain does not have.
    assert!(JointPlane::of(&chain, [1, 1], &Variables::zeros()).is_none());
    assert!(JointPlane::of(&Chain::report_index(), [0, 2], &Variables::zeros()).is_none());
}
