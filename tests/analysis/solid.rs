//! The solid wall (`analysis::solid`), checked against independent computation written here:
//! forward kinematics and two-link inverse kinematics by hand, dense sampling of the distal
//! angle φ (free model) or of θP (coupled model) for membership, and a brute-force search of
//! joint space (a grid, then a seeded pattern search) for the nearest clean point.

// Native and optimised only: the brute-force searches take minutes unoptimised. `.ci/test`
// runs this module with `cargo test --release --test analysis -- solid::`.
#![cfg(all(not(target_arch = "wasm32"), not(debug_assertions)))]
// A test that unwraps fails loudly, which is what a test should do.
#![allow(clippy::unwrap_used)]

use std::f64::consts::{PI, TAU};

use finger_ik::analysis::penetration::{check_wall_line, penetrations};
use finger_ik::analysis::solid::{CleanWorkspace, WallVerdict, clean_orientations, solve_dls_solid};
use finger_ik::kinematics::{
    Chain, DlsOptions, Finger, InputError, JointAngles, Model, SplitMix64, Status, Variables, WallError,
};
use nalgebra::Point2;

const H: f64 = -18.0;

/// Every catalogue finger in every model it has: free, and coupled θD = 2/3·θP (not the thumb).
fn chains() -> Vec<(String, Chain)> {
    let mut out = Vec::new();
    for finger in Finger::ALL {
        for model in [Model::Free, Model::REPORT_COUPLED] {
            if let Ok(chain) = Chain::finger(finger, model) {
                out.push((format!("{} {}", finger.name(), model.name()), chain));
            }
        }
    }
    assert_eq!(out.len(), 9, "every finger free, and the four long fingers coupled");
    out
}

/// M, P, D, E (the thumb: M, I, E) by forward kinematics written out here.
fn points(chain: &Chain, q: &JointAngles) -> Vec<Point2<f64>> {
    let mut out = vec![Point2::origin()];
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (i, l) in chain.lengths().iter().enumerate() {
        phi += q[i];
        x += l * phi.cos();
        y += l * phi.sin();
        out.push(Point2::new(x, y));
    }
    out
}

fn clean_here(chain: &Chain, q: &JointAngles, h: f64) -> bool {
    points(chain, q).iter().all(|p| p.y >= h - 1e-9)
}

fn within_limits(chain: &Chain, q: &JointAngles) -> bool {
    chain.limits().iter().enumerate().all(|(i, l)| q[i] >= l.min - 1e-9 && q[i] <= l.max + 1e-9)
        && match chain.model() {
            Model::Coupled { ratio } => (q.z - ratio * q.y).abs() < 1e-9,
            Model::Free => true,
        }
}

/// `angle` moved by whole turns into [lo, hi], if it can be.
fn into(angle: f64, lo: f64, hi: f64) -> Option<f64> {
    (-3..=3).map(|k| angle + TAU * f64::from(k)).find(|a| *a >= lo - 1e-12 && *a <= hi + 1e-12)
}

/// A pose uniformly inside the limits (the coupled model: θP over its narrowed range).
fn random_pose(chain: &Chain, rng: &mut SplitMix64) -> JointAngles {
    let lim = chain.variable_limits();
    let mut u = Variables::zeros();
    for (i, l) in lim.iter().enumerate() {
        u[i] = rng.uniform(l.min, l.max);
    }
    chain.joint_angles(&u)
}

/// The two-link poses (θ1, θ2) of lengths a, b reaching `p` from the origin.
fn two_link(a: f64, b: f64, p: Point2<f64>) -> Vec<(f64, f64)> {
    let c = (p.coords.norm_squared() - a * a - b * b) / (2.0 * a * b);
    if c.abs() > 1.0 + 1e-12 {
        return vec![];
    }
    let c = c.clamp(-1.0, 1.0);
    [1.0, -1.0]
        .iter()
        .map(|s| {
            let t2 = s * c.acos();
            (p.y.atan2(p.x) - (b * t2.sin()).atan2(a + b * t2.cos()), t2)
        })
        .collect()
}

/// Every in-limit pose reaching `p` found by dense sampling: free model, φ over a full turn in
/// `steps` (D = p − L3·e(φ), two-link MCP–PIP); coupled model, the roots of |w(θP)|² = |p|² by
/// sign changes over `steps` cells and bisection; thumb, the two-link pose itself.
fn poses_by_sampling(chain: &Chain, p: Point2<f64>, steps: usize) -> Vec<JointAngles> {
    let l = chain.lengths();
    let lim = chain.limits();
    let mut out = Vec::new();
    let mut keep = |tm: f64, tp: f64, td: f64| {
        let m = into(tm, lim[0].min, lim[0].max);
        let pp = into(tp, lim[1].min, lim[1].max);
        let d = if l.len() == 3 { into(td, lim[2].min, lim[2].max) } else { Some(0.0) };
        if let (Some(m), Some(pp), Some(d)) = (m, pp, d) {
            out.push(JointAngles::new(m, pp, d));
        }
    };
    match (chain.model(), l.len()) {
        (Model::Free, 3) => {
            for i in 0..steps {
                let phi = -PI + TAU * i as f64 / steps as f64;
                let d = p - l[2] * nalgebra::Vector2::new(phi.cos(), phi.sin());
                for (tm, tp) in two_link(l[0], l[1], d) {
                    keep(tm, tp, phi - tm - tp);
                }
            }
            // And θP across its limit: near a corner where MCP and PIP both sit at their
            // limits the reaching φ form a range far narrower than any φ step, but θP does not.
            // With θP fixed, |(L1, 0) + L2·e(θP) + L3·e(β)| = |p| gives β = θP + θD.
            let lp = lim[1];
            for i in 0..=steps {
                let tp = lp.min + (lp.max - lp.min) * i as f64 / steps as f64;
                let a = nalgebra::Vector2::new(l[0] + l[1] * tp.cos(), l[1] * tp.sin());
                let c = (p.coords.norm_squared() - a.norm_squared() - l[2] * l[2]) / (2.0 * l[2] * a.norm());
                if c.abs() > 1.0 {
                    continue;
                }
                for beta in [a.y.atan2(a.x) + c.acos(), a.y.atan2(a.x) - c.acos()] {
                    let w = a + l[2] * nalgebra::Vector2::new(beta.cos(), beta.sin());
                    keep(p.y.atan2(p.x) - w.y.atan2(w.x), tp, beta - tp);
                }
            }
        }
        (Model::Coupled { ratio }, _) => {
            let tl = chain.variable_limits()[1];
            let w = |t: f64| {
                nalgebra::Vector2::new(
                    l[0] + l[1] * t.cos() + l[2] * ((1.0 + ratio) * t).cos(),
                    l[1] * t.sin() + l[2] * ((1.0 + ratio) * t).sin(),
                )
            };
            let f = |t: f64| w(t).norm_squared() - p.coords.norm_squared();
            for i in 0..steps {
                let (mut a, mut b) = (
                    tl.min + (tl.max - tl.min) * i as f64 / steps as f64,
                    tl.min + (tl.max - tl.min) * (i + 1) as f64 / steps as f64,
                );
                if (f(a) < 0.0) == (f(b) < 0.0) {
                    continue;
                }
                for _ in 0..80 {
                    let m = 0.5 * (a + b);
                    if (f(m) < 0.0) == (f(a) < 0.0) { a = m } else { b = m }
                }
                let t = 0.5 * (a + b);
                let wt = w(t);
                keep(p.y.atan2(p.x) - wt.y.atan2(wt.x), t, ratio * t);
            }
        }
        _ => {
            for (tm, tp) in two_link(l[0], l[1], p) {
                keep(tm, tp, 0.0);
            }
        }
    }
    out
}

/// Whether sampling finds a clean pose reaching `p`: 3600 samples, then 36 000 and 360 000 for
/// points whose clean φ-range is narrower than the coarser step (near a corner of the limits).
fn clean_by_sampling(chain: &Chain, p: Point2<f64>, h: f64) -> bool {
    p.y >= h
        && [3_600, 36_000, 360_000]
            .iter()
            .any(|&n| poses_by_sampling(chain, p, n).iter().any(|q| clean_here(chain, q, h)))
}

#[test]
fn penetrations_are_the_joints_below_the_wall_by_forward_kinematics_written_here() {
    let mut rng = SplitMix64::new(13);
    for (name, chain) in chains() {
        let labels: &[&str] = if chain.joint_count() == 2 { &["I", "E"] } else { &["P", "D", "E"] };
        for _ in 0..500 {
            let q = random_pose(&chain, &mut rng);
            let pts = points(&chain, &q);
            let expected: Vec<(&str, f64)> =
                pts[1..].iter().zip(labels).filter(|(p, _)| p.y < H - 1e-9).map(|(p, l)| (*l, H - p.y)).collect();
            let got: Vec<(&str, f64)> = penetrations(&chain, &q, H).iter().map(|p| (p.joint, p.depth)).collect();
            assert_eq!(got.len(), expected.len(), "{name} {q:?}");
            for (g, e) in got.iter().zip(&expected) {
                assert_eq!(g.0, e.0, "{name} {q:?}");
                assert!((g.1 - e.1).abs() < 1e-9 && g.1 > 0.0, "{name} {q:?}: {g:?} vs {e:?}");
            }
        }
    }
}

#[test]
fn a_wall_at_or_above_m_or_not_finite_is_refused_with_the_rule_and_a_hint() {
    for h in [0.0, 5.0] {
        let e = check_wall_line(h).unwrap_err();
        assert!(matches!(e, InputError::Wall(WallError::AboveBase { .. })), "{e:?}");
        let text = e.to_string();
        assert!(
            text.contains(&format!("y = {h} mm")) && text.contains("below the MCP joint M") && text.contains("-18"),
            "{text}"
        );
    }
    assert!(matches!(check_wall_line(f64::NAN), Err(InputError::Wall(WallError::Height { .. }))));
    assert!(CleanWorkspace::new(&Chain::report_index(), 1.0).is_err());
    assert!(check_wall_line(-18.0).is_ok());
}

/// Free model: the clean φ-ranges against 20 000 sampled distal angles with the pose solved
/// here: every clean sample lies in a range, every range's middle is clean, and each range end
/// has a clean sample within two sampling steps (or the range is narrower than that).
#[test]
fn the_clean_distal_angle_ranges_match_dense_sampling() {
    const STEPS: usize = 20_000;
    let step = TAU / STEPS as f64;
    let mut rng = SplitMix64::new(7);
    let mut nonempty = 0;
    for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
        let chain = Chain::finger(finger, Model::Free).unwrap();
        let l = chain.lengths().to_vec();
        for _ in 0..60 {
            let q = random_pose(&chain, &mut rng);
            let p = points(&chain, &q)[3];
            let got = clean_orientations(&chain, p, H).unwrap();
            let in_range = |phi: f64| {
                got.ranges.iter().any(|r| {
                    (0..3).any(|k| {
                        let f = phi + TAU * f64::from(k - 1);
                        f >= r[0] - 1e-9 && f <= r[1] + 1e-9
                    })
                })
            };
            let clean_at = |phi: f64| {
                let d = p - l[2] * nalgebra::Vector2::new(phi.cos(), phi.sin());
                two_link(l[0], l[1], d).into_iter().any(|(tm, tp)| {
                    let lim = chain.limits();
                    match (
                        into(tm, lim[0].min, lim[0].max),
                        into(tp, lim[1].min, lim[1].max),
                        into(phi - tm - tp, lim[2].min, lim[2].max),
                    ) {
                        (Some(m), Some(pp), Some(dd)) => clean_here(&chain, &JointAngles::new(m, pp, dd), H),
                        _ => false,
                    }
                })
            };
            let samples: Vec<f64> = (0..STEPS).map(|i| -PI + step * i as f64).filter(|&f| clean_at(f)).collect();
            for &f in &samples {
                assert!(in_range(f), "{finger:?} p = {p:?}: clean φ = {f} outside {:?}", got.ranges);
            }
            for r in &got.ranges {
                assert!(clean_at(0.5 * (r[0] + r[1])), "{finger:?} p = {p:?}: middle of {r:?} is not clean");
                if r[1] - r[0] > 4.0 * step {
                    for end in [r[0], r[1]] {
                        let near = samples
                            .iter()
                            .any(|&f| (0..3).any(|k| (f + TAU * f64::from(k - 1) - end).abs() <= 2.0 * step));
                        assert!(near, "{finger:?} p = {p:?}: no clean sample near the end {end} of {r:?}");
                    }
                }
            }
            for q in &got.poses {
                assert!(clean_here(&chain, q, H) && within_limits(&chain, q));
                assert!((points(&chain, q)[3] - p).norm() < 1e-9);
            }
            nonempty += usize::from(!got.ranges.is_empty());
        }
    }
    // The draw is of in-limit tips: many have clean poses, many (below or at the wall) none.
    assert!(nonempty > 60 && nonempty < 200, "{nonempty} of 240 points had clean ranges");
}

/// The tips of random clean poses: the solid solve (closed form) and the robust solver with the
/// wall solid both return a clean pose on the target, for every finger and model, every time.
#[test]
fn every_random_clean_target_gets_a_clean_pose_on_it() {
    let mut rng = SplitMix64::new(2026);
    for (name, chain) in chains() {
        let clean = CleanWorkspace::new(&chain, H).unwrap();
        let mut solved = 0;
        while solved < 150 {
            let q0 = random_pose(&chain, &mut rng);
            if !clean_here(&chain, &q0, H) {
                continue;
            }
            let target = *points(&chain, &q0).last().unwrap();
            let near = random_pose(&chain, &mut rng);
            let out = clean.solve(target, &near).unwrap();
            assert_eq!(out.verdict, WallVerdict::Clean, "{name}: {target:?}");
            assert!(clean_here(&chain, &out.q, H) && within_limits(&chain, &out.q), "{name}: {:?}", out.q);
            assert!((points(&chain, &out.q).last().unwrap() - target).norm() < 1e-7, "{name}: {target:?} {:?}", out.q);
            let start = Variables::from_iterator(near.iter().copied());
            let start = if chain.dof() == 2 { Variables::new(start.x, start.y, 0.0) } else { start };
            let (solution, outcome) = solve_dls_solid(&clean, &start, target, &DlsOptions::default()).unwrap();
            assert_eq!(
                (solution.status, outcome.verdict),
                (Status::Converged, WallVerdict::Clean),
                "{name}: {target:?}"
            );
            assert!(
                clean_here(&chain, &solution.q, H) && within_limits(&chain, &solution.q),
                "{name}: {:?}",
                solution.q
            );
            let tip = *points(&chain, &solution.q).last().unwrap();
            assert!((tip - target).norm() <= DlsOptions::default().tolerance, "{name}: {target:?} → {tip:?}");
            solved += 1;
        }
    }
}

/// The nearest clean reachable point by brute force: a grid over the limit box (coupled: 300²,
/// free: 45³), then zooming grids: around each of the best 8 poses a grid of 21 points per
/// joint spanning one step of the level before, until the step is below 10⁻⁷ rad. Exhaustive
/// within each box, so it follows the joint limits and the wall constraints wherever they bind.
fn brute_nearest(chain: &Chain, target: Point2<f64>, h: f64) -> f64 {
    let lim = chain.variable_limits();
    let n = lim.len();
    let dist = |u: &Variables| -> f64 {
        let q = chain.joint_angles(u);
        if (0..n).any(|i| u[i] < lim[i].min || u[i] > lim[i].max) || !clean_here(chain, &q, h) {
            return f64::INFINITY;
        }
        (points(chain, &q).last().unwrap() - target).norm()
    };
    // Every pose of a grid with `per` points per joint over [lo, hi], with its distance.
    let grid = |lo: Variables, hi: Variables, per: usize| -> Vec<(f64, Variables)> {
        let mut out = Vec::new();
        for k in 0..per.pow(n as u32) {
            let mut u = Variables::zeros();
            let mut rest = k;
            for i in 0..n {
                u[i] = lo[i] + (hi[i] - lo[i]) * (rest % per) as f64 / (per - 1) as f64;
                rest /= per;
            }
            let d = dist(&u);
            if d.is_finite() {
                out.push((d, u));
            }
        }
        out
    };
    let (mut lo, mut hi) = (Variables::zeros(), Variables::zeros());
    for i in 0..n {
        (lo[i], hi[i]) = (lim[i].min, lim[i].max);
    }
    let per: usize = if n == 2 { 300 } else { 45 };
    let mut step = (hi - lo) / (per - 1) as f64;
    let mut best = grid(lo, hi, per);
    while step.max() > 1e-7 {
        best.sort_by(|a, b| a.0.total_cmp(&b.0));
        best.truncate(8);
        let mut next = best.clone();
        for (_, u) in &best {
            next.extend(grid(u - step, u + step, 21));
        }
        best = next;
        step /= 10.0;
    }
    best.iter().map(|b| b.0).fold(f64::INFINITY, f64::min)
}

/// Reachable targets that no clean pose reaches, targets inside the object and targets out of
/// reach: the verdict, and the nearest clean point against the brute force, within 0.01 mm;
/// the pose returned is clean and puts the tip on the point it names.
#[test]
fn blocked_inside_and_unreachable_targets_go_to_the_brute_force_nearest_clean_point() {
    let mut rng = SplitMix64::new(404);
    for (name, chain) in chains() {
        let clean = CleanWorkspace::new(&chain, H).unwrap();
        let mut cases: Vec<(Point2<f64>, &str)> = Vec::new();
        let (mut blocked, mut inside) = (0, 0);
        // The thumb has no blocked targets: its IP joint can be inside the wall only with the
        // tip there too (IP flexes at most 80°, extends at most 10°), so the search is bounded.
        for _ in 0..5000 {
            if blocked == 1 && inside == 1 {
                break;
            }
            let q = random_pose(&chain, &mut rng);
            let tip = *points(&chain, &q).last().unwrap();
            if tip.y < H && inside < 1 {
                cases.push((tip, "target_inside_wall"));
                inside += 1;
            } else if tip.y >= H && !clean_by_sampling(&chain, tip, H) && blocked < 1 {
                cases.push((tip, "blocked_by_wall"));
                blocked += 1;
            }
        }
        assert_eq!((blocked, inside), (usize::from(chain.joint_count() == 3), 1), "{name}");
        cases.push((Point2::new(chain.total_length() + 5.0, 3.0), "out_of_reach"));
        for (target, verdict) in cases {
            let near = chain.joint_angles(&chain.limit_centre());
            let out = clean.solve(target, &near).unwrap();
            assert_eq!(out.verdict.name(), verdict, "{name}: {target:?}");
            let nearest = out.nearest.expect("every catalogue finger has clean poses");
            assert!(
                clean_here(&chain, &out.q, H) && within_limits(&chain, &out.q),
                "{name}: {:?} {:?} {:?}",
                out.q,
                points(&chain, &out.q),
                out.verdict
            );
            assert!((points(&chain, &out.q).last().unwrap() - nearest).norm() < 1e-9);
            let ours = (nearest - target).norm();
            let brute = brute_nearest(&chain, target, H);
            assert!(
                (ours - brute).abs() <= 0.01,
                "{name}: {target:?} ({verdict}): ours {ours} mm, brute force {brute} mm"
            );
            if let WallVerdict::BlockedByWall { joint, depth } = out.verdict {
                assert!(["P", "D", "I"].contains(&joint) && depth > 0.0, "{name}: {joint} {depth}");
            }
        }
    }
}

/// The clean workspace's boundary, every 19th vertex of every loop: 0.1 mm to its inner side a
/// clean pose reaches the point, 0.1 mm to its outer side none does (found by sampling, above).
/// Vertices within 0.3 mm of a corner (where two boundary curves meet) are skipped: there the
/// outer side can lie inside the set again.
#[test]
fn the_clean_workspace_boundary_is_within_a_tenth_of_a_millimetre() {
    for (name, chain) in chains() {
        let clean = CleanWorkspace::new(&chain, H).unwrap();
        let region = clean.region();
        assert!(region.closure_gap < 1e-4, "{name}: gap {}", region.closure_gap);
        assert!(region.area > 50.0, "{name}: area {}", region.area);
        let mut checked = 0;
        // Distance from a point to the whole traced boundary (every segment of every loop).
        let to_boundary = |x: Point2<f64>| {
            let mut d = f64::INFINITY;
            for lp in &region.loops {
                let n = lp.points.len();
                for j in 0..n {
                    let (a, b) = (lp.points[j], lp.points[(j + 1) % n]);
                    let ab = b - a;
                    let t = if ab.norm_squared() > 0.0 {
                        ((x - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    d = d.min((a + ab * t - x).norm());
                }
            }
            d
        };
        for lp in &region.loops {
            let corners: Vec<Point2<f64>> =
                lp.arcs.iter().flat_map(|a| [lp.points[a.first], lp.points[a.last]]).collect();
            let n = lp.points.len();
            for i in (0..n).step_by(19) {
                let (a, b) = (lp.points[(i + n - 1) % n], lp.points[(i + 1) % n]);
                let p = lp.points[i];
                if corners.iter().any(|c| (c - p).norm() < 0.3) || (b - a).norm() < 1e-9 {
                    continue;
                }
                let t = (b - a).normalize();
                let inward = nalgebra::Vector2::new(-t.y, t.x);
                // Only where the boundary is locally one curve, on both sides: within a wedge
                // between two boundary curves that meet tangentially (the top corner, where
                // MCP and the straight finger reach their limits together) the offset points
                // cross to the other side.
                let one_curve = [0.02, 0.05, 0.1, 0.2]
                    .iter()
                    .all(|&s| to_boundary(p + inward * s) > 0.95 * s && to_boundary(p - inward * s) > 0.95 * s);
                if !one_curve {
                    continue;
                }
                assert!(
                    clean_by_sampling(&chain, p + inward * 0.1, H),
                    "{name}: {:?} inside the boundary is not clean",
                    p + inward * 0.1
                );
                assert!(
                    !clean_by_sampling(&chain, p - inward * 0.1, H),
                    "{name}: {:?} outside the boundary is clean",
                    p - inward * 0.1
                );
                checked += 1;
            }
        }
        assert!(checked > 10, "{name}: only {checked} boundary points checked");
    }
}

/// The report's coupled index finger touches y = −18 without penetration only from x ≈ 17.68:
/// the clean workspace's lowest stretch is that clean touch interval (the report's 12 → 18 wall
/// path is mostly impossible cleanly).
#[test]
fn the_report_finger_touches_the_wall_cleanly_only_from_x_17_68() {
    let clean = CleanWorkspace::new(&Chain::report_index(), H).unwrap();
    assert!(!clean.contains(Point2::new(12.0, H)) && !clean.contains(Point2::new(17.6, H)));
    assert!(clean.contains(Point2::new(17.7, H)) && clean.contains(Point2::new(40.0, H)));
    // The report's run (1) target is reachable, but only with a joint inside the wall.
    let out = clean.solve(Point2::new(12.0, H), &JointAngles::new(-PI / 6.0, 0.0, 0.0)).unwrap();
    assert!(matches!(out.verdict, WallVerdict::BlockedByWall { joint: "D", .. }), "{:?}", out.verdict);
    let nearest = out.nearest.unwrap();
    assert!((nearest.y - H).abs() < 1e-3 || nearest.y > H, "{nearest:?}");
}
/// A nearest clean point at a corner on the wall line (the free index finger with its MCP
/// limit at −30°: the clean touch starts at x = 13.7005, right at a corner of the boundary):
/// found, clean, and as near as the brute force's.
#[test]
fn a_nearest_clean_point_at_a_corner_on_the_wall_is_found() {
    use finger_ik::kinematics::{ChainSpec, JointLimit};
    let mut spec = finger_ik::kinematics::ChainSpec::finger(Finger::Index, Model::Free);
    spec.limits[0] = JointLimit { min: -30f64.to_radians(), max: PI / 3.0 };
    let chain = ChainSpec::build(&spec).unwrap();
    let clean = CleanWorkspace::new(&chain, H).unwrap();
    let target = Point2::new(12.0, H);
    let out = clean.solve(target, &chain.joint_angles(&finger_ik::kinematics::REPORT_START)).unwrap();
    assert!(matches!(out.verdict, WallVerdict::BlockedByWall { joint: "D", .. }), "{:?}", out.verdict);
    let nearest = out.nearest.expect("a clean point exists");
    assert!(clean_here(&chain, &out.q, H) && within_limits(&chain, &out.q));
    let ours = (nearest - target).norm();
    let brute = brute_nearest(&chain, target, H);
    assert!((ours - brute).abs() <= 0.01, "ours {ours} mm, brute force {brute} mm");
}
