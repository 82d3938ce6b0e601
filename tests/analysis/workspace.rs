//! The exact workspace and the reachable orientations against independent computations:
//! dense seeded sampling of joint space, a brute-force optimiser, a grid area estimate with a
//! membership test written here from scratch, and closed-form areas of special chains.
#![cfg(not(target_arch = "wasm32"))]
// A test that unwraps fails loudly, which is what a test should do.
#![allow(clippy::unwrap_used)]

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use finger_ik::analysis::orientation::{reachable_orientations, region_with_tip_angle};
use finger_ik::analysis::workspace::{JointRole, Region, Workspace};
use finger_ik::kinematics::{
    Chain, ChainSpec, Finger, InputError, JointAngles, JointLimit, Model, SplitMix64, TargetError, Variables,
};
use nalgebra::Point2;
use proptest::prelude::*;

use crate::counted;

fn lim(min: f64, max: f64) -> JointLimit {
    JointLimit { min, max }
}

/// Every finger in both models with default limits, plus non-default ratios and limits.
fn chains() -> Vec<(String, Chain)> {
    let mut out = Vec::new();
    for f in Finger::ALL {
        out.push((format!("{} free", f.name()), Chain::finger(f, Model::Free).unwrap()));
        if f != Finger::Thumb {
            out.push((format!("{} coupled 2/3", f.name()), Chain::finger(f, Model::REPORT_COUPLED).unwrap()));
        }
    }
    let custom = |lengths: &[f64], limits: Vec<JointLimit>, model: Model| {
        ChainSpec { lengths: lengths.to_vec(), limits, model }.build().unwrap()
    };
    let wide = vec![lim(-1.2, 0.5), lim(-1.5, 0.3), lim(-1.0, 0.4)];
    out.push(("index free, wide limits".into(), custom(&[39.8, 22.4, 15.8], wide.clone(), Model::Free)));
    out.push(("middle coupled k=1, wide".into(), custom(&[44.6, 26.3, 17.4], wide, Model::Coupled { ratio: 1.0 })));
    out.push((
        "little coupled k=0.3".into(),
        custom(
            &[32.7, 18.1, 16.0],
            vec![lim(-0.5, 1.0), lim(-2.4, 0.0), lim(-1.0, 0.0)],
            Model::Coupled { ratio: 0.3 },
        ),
    ));
    out.push((
        "ring free, near-fist limits".into(),
        custom(&[41.4, 25.7, 17.3], vec![lim(-1.5, 0.2), lim(-2.6, -0.4), lim(-2.8, -0.3)], Model::Free),
    ));
    out.push(("thumb, other limits".into(), custom(&[31.6, 21.7], vec![lim(-0.4, 0.9), lim(-2.0, 0.6)], Model::Free)));
    out
}

/// Uniform random variables inside the model's limits.
fn random_q(chain: &Chain, rng: &mut SplitMix64) -> JointAngles {
    let mut u = Variables::zeros();
    for (i, l) in chain.variable_limits().iter().enumerate() {
        u[i] = rng.uniform(l.min, l.max);
    }
    chain.joint_angles(&u)
}

/// Even-odd point-in-polygon over all loops (holes included).
fn inside(region: &Region, p: Point2<f64>) -> bool {
    let mut odd = false;
    for l in &region.loops {
        let n = l.points.len();
        for i in 0..n {
            let (a, b) = (l.points[i], l.points[(i + 1) % n]);
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
                odd = !odd;
            }
        }
    }
    odd
}

fn distance_to_boundary(region: &Region, p: Point2<f64>) -> f64 {
    let mut best = f64::INFINITY;
    for l in &region.loops {
        let n = l.points.len();
        for i in 0..n {
            let (a, b) = (l.points[i], l.points[(i + 1) % n]);
            let ab = b - a;
            let t = ((p - a).dot(&ab) / ab.norm_squared().max(1e-300)).clamp(0.0, 1.0);
            best = best.min((p - (a + ab * t)).norm());
        }
    }
    best
}

#[test]
fn every_sampled_tip_lies_inside_the_boundary() {
    let mut rng = SplitMix64::new(11);
    for (name, chain) in chains() {
        let ws = Workspace::of(&chain);
        // Junctions found by bisection of the side test sit within a few µm of the exact ones.
        assert!(ws.region.closure_gap < 1e-3, "{name}: loops do not close ({})", ws.region.closure_gap);
        let mut worst: f64 = 0.0;
        for _ in 0..4000 {
            let tip = chain.tip(&random_q(&chain, &mut rng));
            if !inside(&ws.region, tip) {
                worst = worst.max(distance_to_boundary(&ws.region, tip));
            }
        }
        // Polygon chords cut inside the curved boundary by at most their sagitta (≈ 5e-4 mm).
        assert!(worst < 2e-3, "{name}: a sampled tip lies {worst} mm outside the boundary");
    }
}

/// The better of dense sampling and a projected compass search from the best samples.
fn brute_force_max(chain: &Chain, f: &dyn Fn(Point2<f64>) -> f64, rng: &mut SplitMix64) -> f64 {
    let limits = chain.variable_limits().to_vec();
    let value = |u: &Variables| f(chain.tip(&chain.joint_angles(u)));
    let mut samples: Vec<(f64, Variables)> = (0..3000)
        .map(|_| {
            let mut u = Variables::zeros();
            for (i, l) in limits.iter().enumerate() {
                // Limits are hit exactly a tenth of the time: extremes often sit at a limit.
                let pick = rng.next_f64();
                u[i] = if pick < 0.05 {
                    l.min
                } else if pick < 0.1 {
                    l.max
                } else {
                    rng.uniform(l.min, l.max)
                };
            }
            (value(&u), u)
        })
        .collect();
    samples.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut best = samples[0].0;
    for (mut fu, mut u) in samples.into_iter().take(8) {
        let mut step = 0.2;
        while step > 1e-11 {
            let mut improved = false;
            for i in 0..limits.len() {
                for s in [step, -step] {
                    let mut v = u;
                    v[i] = (v[i] + s).clamp(limits[i].min, limits[i].max);
                    let fv = value(&v);
                    if fv > fu {
                        (fu, u, improved) = (fv, v, true);
                    }
                }
            }
            if !improved {
                step /= 2.0;
            }
        }
        best = best.max(fu);
    }
    best
}

/// An extreme's name, our value (as a maximum) and the function maximised.
type Check<'a> = (&'a str, f64, &'a dyn Fn(Point2<f64>) -> f64);

#[test]
fn extremes_are_attained_and_never_beaten_by_brute_force() {
    let mut rng = SplitMix64::new(5);
    for (name, chain) in chains() {
        let ws = Workspace::of(&chain);
        let checks: [Check; 6] = [
            ("r_max", ws.r_max.value, &|p: Point2<f64>| p.coords.norm()),
            ("r_min", -ws.r_min.value, &|p: Point2<f64>| -p.coords.norm()),
            ("x_max", ws.x_max.value, &|p: Point2<f64>| p.x),
            ("x_min", -ws.x_min.value, &|p: Point2<f64>| -p.x),
            ("y_max", ws.y_max.value, &|p: Point2<f64>| p.y),
            ("y_min", -ws.y_min.value, &|p: Point2<f64>| -p.y),
        ];
        for (what, ours, f) in checks {
            let brute = brute_force_max(&chain, f, &mut rng);
            assert!(brute <= ours + 1e-9, "{name} {what}: brute force {brute} beats ours {ours}");
            assert!(ours - brute < 1e-6, "{name} {what}: ours {ours} but brute force only reaches {brute}");
        }
        for (what, e) in ws.extremes() {
            assert!(chain.within_limits(&e.q, 1e-12), "{name} {what}: q {:?} outside the limits", e.q);
            if let Model::Coupled { ratio } = chain.model() {
                assert!((e.q.z - ratio * e.q.y).abs() < 1e-12, "{name} {what}: q breaks the coupling");
            }
            let tip = chain.tip(&e.q);
            assert!((tip - e.tip).norm() < 1e-9, "{name} {what}: tip is not FK(q)");
            let v = match what {
                "r_min" | "r_max" => tip.coords.norm(),
                "x_min" | "x_max" => tip.x,
                _ => tip.y,
            };
            assert!((v - e.value).abs() < 1e-9, "{name} {what}: FK(q) gives {v}, not {}", e.value);
        }
        // The polygon's own extremes agree with the exact ones within 0.001 mm.
        let xs = ws.boundary_points().map(|p| p.x);
        let xmax = xs.fold(f64::NEG_INFINITY, f64::max);
        let ymin = ws.boundary_points().map(|p| p.y).fold(f64::INFINITY, f64::min);
        assert!((xmax - ws.x_max.value).abs() < 1e-3, "{name}: polygon x_max {xmax}");
        assert!((ymin - ws.y_min.value).abs() < 1e-3, "{name}: polygon y_min {ymin}");
    }
}

/// Membership written here from scratch (not the library's): the free finger reaches p iff for
/// some θD on a fine grid the two-link chain (L1, |L2 + L3·e(θD)|) reaches p in closed form
/// inside the MCP and PIP limits; the 1-D models by bracketing |w(θP)| = |p| on a fine grid.
fn reachable_by_scan(chain: &Chain, p: Point2<f64>, dip_steps: usize) -> bool {
    let l = chain.lengths();
    let lims = chain.variable_limits();
    let ok = |a: f64, lo: f64, hi: f64| hi - lo >= TAU - 1e-12 || (a - lo).rem_euclid(TAU) <= hi - lo;
    let r = p.coords.norm();
    let theta = p.y.atan2(p.x);
    match (chain.model(), l.len()) {
        (Model::Free, 3) => {
            let (d0, d1) = (lims[2].min, lims[2].max);
            (0..=dip_steps).any(|i| {
                let d = d0 + (d1 - d0) * i as f64 / dip_steps as f64;
                let (ux, uy) = (l[1] + l[2] * d.cos(), l[2] * d.sin());
                let rho = ux.hypot(uy);
                let c = (r * r - l[0] * l[0] - rho * rho) / (2.0 * l[0] * rho);
                if c.abs() > 1.0 {
                    return false;
                }
                [c.acos(), -c.acos()].into_iter().any(|elbow| {
                    let tm = theta - (rho * elbow.sin()).atan2(l[0] + rho * elbow.cos());
                    let tp = elbow - uy.atan2(ux);
                    ok(tm, lims[0].min, lims[0].max) && ok(tp, lims[1].min, lims[1].max)
                })
            })
        }
        (model, _) => {
            let k = if let Model::Coupled { ratio } = model { ratio } else { 0.0 };
            let l3 = l.get(2).copied().unwrap_or(0.0);
            let w = |t: f64| {
                (l[0] + l[1] * t.cos() + l3 * ((1.0 + k) * t).cos(), l[1] * t.sin() + l3 * ((1.0 + k) * t).sin())
            };
            let f = |t: f64| {
                let (x, y) = w(t);
                x * x + y * y - r * r
            };
            let (lo, hi) = (lims[1].min, lims[1].max);
            let n = 1500;
            (1..=n).any(|i| {
                let (mut a, mut b) = (lo + (hi - lo) * (i - 1) as f64 / n as f64, lo + (hi - lo) * i as f64 / n as f64);
                if (f(a) > 0.0) == (f(b) > 0.0) {
                    return false;
                }
                for _ in 0..50 {
                    let m = 0.5 * (a + b);
                    if (f(m) > 0.0) == (f(a) > 0.0) { a = m } else { b = m }
                }
                let (x, y) = w(a);
                ok(theta - y.atan2(x), lims[0].min, lims[0].max)
            })
        }
    }
}

/// Area of the set `member` on a grid of cell `h` over the box (the cell-centre rule).
fn grid_area(ws: &Workspace, h: f64, member: &dyn Fn(Point2<f64>) -> bool) -> f64 {
    let (x0, x1, y0, y1) = (ws.x_min.value, ws.x_max.value, ws.y_min.value, ws.y_max.value);
    let mut count = 0usize;
    let nx = ((x1 - x0) / h).ceil() as usize;
    let ny = ((y1 - y0) / h).ceil() as usize;
    for i in 0..nx {
        for j in 0..ny {
            let p = Point2::new(x0 + (i as f64 + 0.5) * h, y0 + (j as f64 + 0.5) * h);
            if member(p) {
                count += 1;
            }
        }
    }
    count as f64 * h * h
}

#[test]
fn area_matches_a_grid_estimate_with_an_independent_membership_test() {
    // Stated tolerance: 0.5 % (grid of 1 mm cells, DIP scanned in 400 steps; both errors
    // scale with the perimeter and are far below this).
    let all = chains();
    for (name, chain) in all.iter().filter(|(n, _)| {
        ["index free", "index coupled 2/3", "thumb free", "index free, wide limits", "little coupled k=0.3"]
            .contains(&n.as_str())
    }) {
        let ws = Workspace::of(chain);
        let estimate = grid_area(&ws, 1.0, &|p| reachable_by_scan(chain, p, 400));
        let rel = (ws.area() - estimate).abs() / estimate;
        assert!(rel < 5e-3, "{name}: area {} vs grid {estimate} ({:.3} %)", ws.area(), 100.0 * rel);
        // Green's theorem on the curves and the polygon's shoelace area agree to 0.1 %.
        let poly = ws.region.polygon_area();
        assert!((poly - ws.area()).abs() / ws.area() < 1e-3, "{name}: polygon area {poly} vs {}", ws.area());
    }
}

#[test]
fn area_of_special_chains_equals_closed_forms() {
    let (l1, l2) = (31.6, 21.7);
    // A two-link chain with both joints turning fully: the annulus, r from L1 − L2 to L1 + L2.
    let annulus = ChainSpec { lengths: vec![l1, l2], limits: vec![lim(-PI, PI), lim(-PI, PI)], model: Model::Free }
        .build()
        .unwrap();
    let ws = Workspace::of(&annulus);
    let exact = PI * ((l1 + l2).powi(2) - (l1 - l2).powi(2));
    assert!((ws.area() - exact).abs() / exact < 1e-3, "annulus {} vs {exact}", ws.area());
    assert_eq!(ws.region.loops.iter().filter(|l| l.hole).count(), 1, "the annulus has one hole");
    assert!((ws.r_min.value - (l1 - l2)).abs() < 1e-9 && (ws.r_max.value - (l1 + l2)).abs() < 1e-9);
    // MCP through Δ, the distal joint fully round: a circle of radius L2 at distance L1 swept
    // through Δ ≥ 2·asin(L2/L1) covers 2·Δ·L1·L2 + π·L2².
    let delta = PI;
    let swept =
        ChainSpec { lengths: vec![l1, l2], limits: vec![lim(-FRAC_PI_2, FRAC_PI_2), lim(-PI, PI)], model: Model::Free }
            .build()
            .unwrap();
    let ws = Workspace::of(&swept);
    let exact = 2.0 * delta * l1 * l2 + PI * l2 * l2;
    assert!((ws.area() - exact).abs() / exact < 1e-3, "swept circle {} vs {exact}", ws.area());
    // Free finger with DIP held (min = max): a two-link chain of length ρ = |L2 + L3·e(θD)|.
    let (a, b, c, d) = (39.8, 22.4, 15.8, -0.7f64);
    let rho = (b + c * d.cos()).hypot(c * d.sin());
    let held =
        ChainSpec { lengths: vec![a, b, c], limits: vec![lim(-PI, PI), lim(-PI, PI), lim(d, d)], model: Model::Free }
            .build()
            .unwrap();
    let ws = Workspace::of(&held);
    let exact = 4.0 * PI * a * rho;
    assert!((ws.area() - exact).abs() / exact < 1e-3, "held DIP annulus {} vs {exact}", ws.area());
    // Coupled with k = −1: θD = −θP keeps the distal phalanx parallel to the proximal one, so
    // w = (L1 + L3, 0) + L2·e(θP), a circle: the swept-circle formula with L1 + L3.
    let coupled = ChainSpec {
        lengths: vec![a, b, c],
        limits: vec![lim(-FRAC_PI_2, FRAC_PI_2), lim(-PI, PI), lim(-PI, PI)],
        model: Model::Coupled { ratio: -1.0 },
    }
    .build()
    .unwrap();
    let ws = Workspace::of(&coupled);
    let exact = 2.0 * PI * (a + c) * b + PI * b * b;
    assert!((ws.area() - exact).abs() / exact < 1e-3, "coupled k=-1 {} vs {exact}", ws.area());
}

#[test]
fn boundary_arcs_are_labelled_by_the_joints_at_their_limits() {
    for (name, chain) in chains() {
        let ws = Workspace::of(&chain);
        for l in &ws.region.loops {
            for arc in &l.arcs {
                for (q, at) in [(arc.q_start, arc.first), (arc.q_end, arc.last)] {
                    assert!(chain.within_limits(&q, 1e-9), "{name}: arc pose {q:?} outside limits");
                    assert!((chain.tip(&q) - l.points[at]).norm() < 1e-9, "{name}: arc end is not FK(q)");
                    for (j, role) in arc.roles.iter().enumerate().take(chain.joint_count()) {
                        let limit = chain.limits()[j];
                        match role {
                            JointRole::AtMin => assert!((q[j] - limit.min).abs() < 1e-9, "{name}: {role:?} {q:?}"),
                            JointRole::AtMax => assert!((q[j] - limit.max).abs() < 1e-9, "{name}: {role:?} {q:?}"),
                            JointRole::Straight => assert!(q[j].abs() < 1e-12),
                            _ => {}
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn the_reports_index_finger_claims() {
    let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    let ws = Workspace::of(&index);
    // The report's inner radius is |E| at θP = θD = −2π/3, a corner of the box but not the
    // minimum of |E|: |E| still falls as θD opens from the limit.
    let corner = index.tip(&JointAngles::new(0.0, -2.0 * PI / 3.0, -2.0 * PI / 3.0)).coords.norm();
    assert!((corner - 21.47).abs() < 5e-3, "the report's corner radius is {corner}");
    let nearby = index.tip(&JointAngles::new(0.0, -2.0 * PI / 3.0, -2.0 * PI / 3.0 + 0.3)).coords.norm();
    assert!(nearby < corner && ws.r_min.value < nearby, "r_min {} not below {nearby}", ws.r_min.value);
    assert!((ws.r_max.value - 78.0).abs() < 1e-12 && (ws.x_max.value - 78.0).abs() < 1e-12);
    // The report's pose for the lowest tip is right, its value is not: FK there gives −72.67.
    let report_pose = index.tip(&JointAngles::new(-PI / 3.0, -PI / 6.0, 0.0));
    assert!((ws.y_min.value - report_pose.y).abs() < 1e-9, "y_min {} vs FK {}", ws.y_min.value, report_pose.y);
    assert!(ws.y_min.value < -72.6 && (ws.y_min.q - JointAngles::new(-PI / 3.0, -PI / 6.0, 0.0)).norm() < 1e-6);
}

#[test]
fn invalid_points_and_angles_are_typed_errors() {
    let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    let ws = Workspace::of(&index);
    let nan = Point2::new(f64::NAN, 1.0);
    assert!(matches!(ws.contains(nan), Err(InputError::Target(TargetError::PointNotFinite { .. }))));
    assert!(matches!(
        reachable_orientations(&index, Point2::new(1.0, f64::INFINITY)),
        Err(InputError::Target(TargetError::PointNotFinite { .. }))
    ));
    let err = region_with_tip_angle(&index, f64::NAN).unwrap_err();
    assert!(matches!(err, InputError::Target(TargetError::TipAngleNotFinite { .. })));
    assert!(err.to_string().contains("tip angle"), "{err}");
}

/// Closed-form poses written here: D = p − L3·e(φ), two-link inverse kinematics for D.
fn poses_with_tip_angle(chain: &Chain, p: Point2<f64>, phi: f64) -> Vec<JointAngles> {
    let l = chain.lengths();
    let dx = p.x - l[2] * phi.cos();
    let dy = p.y - l[2] * phi.sin();
    let c = (dx * dx + dy * dy - l[0] * l[0] - l[1] * l[1]) / (2.0 * l[0] * l[1]);
    if c.abs() > 1.0 {
        return vec![];
    }
    let into = |a: f64, lim: JointLimit| {
        let t = lim.min + (a - lim.min).rem_euclid(TAU);
        (t <= lim.max).then_some(t)
    };
    let lims = chain.limits();
    [c.acos(), -c.acos()]
        .into_iter()
        .filter_map(|tp| {
            let tm = dy.atan2(dx) - (l[1] * tp.sin()).atan2(l[0] + l[1] * tp.cos());
            let td = phi - tm - tp;
            Some(JointAngles::new(into(tm, lims[0])?, into(tp, lims[1])?, into(td, lims[2])?))
        })
        .collect()
}

fn in_ranges(ranges: &[[f64; 2]], phi: f64, tol: f64) -> bool {
    ranges.iter().any(|r| {
        let d = (phi - r[0] + tol).rem_euclid(TAU) - tol;
        d <= r[1] - r[0] + tol
    })
}

#[test]
fn orientation_ranges_are_exact_for_the_free_model() {
    let mut rng = SplitMix64::new(9);
    for (name, chain) in chains().into_iter().filter(|(_, c)| c.model() == Model::Free && c.joint_count() == 3) {
        for _ in 0..60 {
            let q = random_q(&chain, &mut rng);
            let p = chain.tip(&q);
            let o = reachable_orientations(&chain, p).unwrap();
            // The sampled pose's own φ lies in the ranges.
            assert!(in_ranges(&o.ranges, q.sum(), 1e-7), "{name}: φ {} of {q:?} not in {:?}", q.sum(), o.ranges);
            // Every φ inside a range gives a pose within limits reaching p; every φ well outside none.
            for r in &o.ranges {
                for s in [0.0, 0.25, 0.5, 0.75, 1.0] {
                    let phi = r[0] + s * (r[1] - r[0]);
                    let inner = (phi - r[0]).min(r[1] - phi);
                    let poses = poses_with_tip_angle(&chain, p, phi);
                    if inner > 1e-6 {
                        assert!(!poses.is_empty(), "{name}: φ {phi} in {r:?} has no pose reaching {p}");
                    }
                    for pose in poses {
                        assert!((chain.tip(&pose) - p).norm() < 1e-9);
                    }
                }
            }
            for i in 0..360 {
                let phi = i as f64 / 360.0 * TAU;
                if !in_ranges(&o.ranges, phi, 1e-6) {
                    assert!(
                        poses_with_tip_angle(&chain, p, phi).is_empty(),
                        "{name}: φ {phi} reaches {p} but is outside {:?}",
                        o.ranges
                    );
                }
            }
            for (r, pose) in o.ranges.iter().zip(&o.poses) {
                assert!(chain.within_limits(pose, 1e-9) && (chain.tip(pose) - p).norm() < 1e-9);
                assert!(in_ranges(&[*r], pose.sum(), 1e-9));
            }
        }
        // Far outside r_max nothing reaches.
        assert!(reachable_orientations(&chain, Point2::new(200.0, 0.0)).unwrap().ranges.is_empty());
    }
}

#[test]
fn orientations_of_the_one_dimensional_models_are_the_poses_reaching_the_point() {
    let mut rng = SplitMix64::new(21);
    for (name, chain) in chains().into_iter().filter(|(_, c)| c.dof() == 2) {
        for _ in 0..100 {
            let q = random_q(&chain, &mut rng);
            let p = chain.tip(&q);
            let o = reachable_orientations(&chain, p).unwrap();
            assert!(in_ranges(&o.ranges, q.sum(), 1e-7), "{name}: φ {} of {q:?} not in {:?}", q.sum(), o.ranges);
            assert!(o.ranges.len() <= 4, "{name}: {} poses", o.ranges.len());
            for (r, pose) in o.ranges.iter().zip(&o.poses) {
                assert_eq!(r[0], r[1], "{name}: a 2-DOF model reaches a point with isolated φ only");
                assert!(chain.within_limits(pose, 1e-9), "{name}: pose {pose:?} outside the limits");
                assert!((chain.tip(pose) - p).norm() < 1e-7, "{name}: pose misses {p}");
                assert!(in_ranges(&[*r], pose.sum(), 1e-9));
            }
        }
        assert!(reachable_orientations(&chain, Point2::new(0.0, 200.0)).unwrap().ranges.is_empty());
    }
}

#[test]
fn region_with_the_distal_phalanx_vertical() {
    let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    let phi = -FRAC_PI_2;
    let down = region_with_tip_angle(&index, phi).unwrap();
    assert!(down.region.closure_gap < 1e-3);
    // Independent estimate: a grid with the closed-form poses written in this file.
    let ws = Workspace::of(&index);
    let estimate = grid_area(&ws, 0.5, &|p| !poses_with_tip_angle(&index, p, phi).is_empty());
    let rel = (down.region.area - estimate).abs() / estimate;
    assert!(rel < 5e-3, "vertical-distal area {} vs grid {estimate}", down.region.area);
    // Sampled poses with φ = −π/2 put the tip inside the region's polygon.
    let mut rng = SplitMix64::new(4);
    let sub = &down.region;
    let mut tested = 0;
    while tested < 2000 {
        let (tm, tp) = (rng.uniform(-PI / 3.0, PI / 3.0), rng.uniform(-2.0 * PI / 3.0, 0.0));
        let q = JointAngles::new(tm, tp, phi - tm - tp);
        if index.within_limits(&q, 0.0) {
            let tip = index.tip(&q);
            assert!(inside(sub, tip) || distance_to_boundary(sub, tip) < 2e-3, "{tip} outside");
            tested += 1;
        }
    }
    // Coupled: fixing φ leaves a curve.
    let coupled = Chain::finger(Finger::Index, Model::REPORT_COUPLED).unwrap();
    let curve = region_with_tip_angle(&coupled, phi).unwrap();
    assert!(curve.region.loops.is_empty() && !curve.curves.is_empty());
    for c in &curve.curves {
        for p in c {
            let o = reachable_orientations(&coupled, *p).unwrap();
            assert!(in_ranges(&o.ranges, phi, 1e-7), "{p} on the φ curve but φ not reachable there");
        }
    }
}

/// Cases drawn for `random_limits_keep_the_workspace_sound`.
const RANDOM_LIMIT_CASES: u32 = 24;
/// At least this many of them must build: a coupled chain whose ratio no θP satisfies within
/// both limits is rejected by the core and skipped, and a generator that drew mostly such
/// chains would test nothing. With the ranges below 24 of 28 built (the regressions file adds
/// 4 cases to the 24).
const RANDOM_LIMIT_MIN_BUILT: usize = 16;

/// Random limits and ratios: sampled tips stay inside, the loops close, the membership test
/// agrees with sampled tips, and brute-force extremes never beat ours. Run through `counted` so
/// that the skipped cases are counted and bounded after the run.
#[test]
fn random_limits_keep_the_workspace_sound() {
    let strategy = (
        prop::sample::select(Finger::ALL.to_vec()),
        any::<bool>(),
        0.2..1.5f64,
        (-1.5..0.0f64, 0.1..1.8f64),
        (-2.5..-0.3f64, 0.1..2.0f64),
        (-2.5..-0.2f64, 0.1..2.0f64),
        any::<u64>(),
    );
    let (built, skipped) = counted::run_counting_skips(
        file!(),
        RANDOM_LIMIT_CASES,
        &strategy,
        |(finger, coupled, ratio, m, p, d, seed)| {
            let mut spec = ChainSpec::finger(
                finger,
                if coupled && finger != Finger::Thumb { Model::Coupled { ratio } } else { Model::Free },
            );
            spec.limits[0] = lim(m.0, m.0 + m.1);
            spec.limits[1] = lim(p.0, p.0 + p.1);
            if spec.limits.len() == 3 {
                spec.limits[2] = lim(d.0, d.0 + d.1);
            }
            // A ratio that no θP can satisfy within both limits is rejected by the core; skip it.
            let Ok(chain) = spec.build() else { return Ok(false) };
            let ws = Workspace::of(&chain);
            prop_assert!(ws.region.closure_gap < 1e-3, "closure gap {}", ws.region.closure_gap);
            prop_assert!(ws.area() > 0.0 && ws.area().is_finite());
            // Green's theorem on the curves and the shoelace area of the polygon agree only if the
            // loops are really closed (a missing piece shows up as a wedge to the origin).
            let poly = ws.region.polygon_area();
            prop_assert!((poly - ws.area()).abs() <= 1e-3 * ws.area() + 1e-3, "polygon {poly} vs {}", ws.area());
            let mut rng = SplitMix64::new(seed);
            for _ in 0..300 {
                let q = random_q(&chain, &mut rng);
                let tip = chain.tip(&q);
                prop_assert!(inside(&ws.region, tip) || distance_to_boundary(&ws.region, tip) < 2e-3, "{tip} outside");
                prop_assert!(ws.contains(tip).unwrap(), "membership test rejects FK of {q:?}");
            }
            let brute = brute_force_max(&chain, &|p| -p.y, &mut rng);
            prop_assert!(brute <= -ws.y_min.value + 1e-9 && -ws.y_min.value - brute < 1e-5);
            Ok(true)
        },
    );
    // Shown with `--nocapture`: how many drawn chains built.
    eprintln!("{built} of {} drawn chains built, {skipped} skipped", built + skipped);
    assert!(
        built >= RANDOM_LIMIT_MIN_BUILT,
        "only {built} of {} drawn chains built ({skipped} skipped)",
        built + skipped
    );
}

#[test]
fn degenerate_limits_give_zero_area_and_exact_extremes() {
    let mut rng = SplitMix64::new(8);
    // MCP held: the coupled finger's tip runs along one curve.
    let mut held_mcp = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
    held_mcp.limits[0] = lim(0.3, 0.3);
    // Every joint held: a single point.
    let mut all_held = ChainSpec::finger(Finger::Middle, Model::Free);
    all_held.limits = vec![lim(0.2, 0.2), lim(-1.0, -1.0), lim(-0.5, -0.5)];
    // PIP held, MCP moving: a region swept by one circle arc.
    let mut held_pip = ChainSpec::finger(Finger::Ring, Model::Free);
    held_pip.limits[1] = lim(-0.8, -0.8);
    for spec in [held_mcp, all_held, held_pip] {
        let chain = spec.build().unwrap();
        let ws = Workspace::of(&chain);
        assert!(ws.area().is_finite() && ws.area() >= 0.0);
        let brute = brute_force_max(&chain, &|p| p.x, &mut rng);
        assert!(brute <= ws.x_max.value + 1e-9 && ws.x_max.value - brute < 1e-6, "x_max {} vs {brute}", ws.x_max.value);
        let brute = brute_force_max(&chain, &|p| -p.coords.norm(), &mut rng);
        assert!(
            -brute <= ws.r_min.value + 1e-6 && ws.r_min.value + brute < 1e-9,
            "r_min {} vs {}",
            ws.r_min.value,
            -brute
        );
        for _ in 0..200 {
            let tip = chain.tip(&random_q(&chain, &mut rng));
            assert!(ws.contains(tip).unwrap(), "{tip} rejected");
        }
    }
    let mut held_mcp = ChainSpec::finger(Finger::Index, Model::REPORT_COUPLED);
    held_mcp.limits[0] = lim(0.3, 0.3);
    assert!(Workspace::of(&held_mcp.build().unwrap()).area().abs() < 1e-6, "a curve has no area");
}

/// Runs the `finger` binary and parses its JSON answer.
fn cli_json(args: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_finger")).args(args).output().unwrap();
    assert!(out.status.success(), "finger {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_cli_prints_the_workspace_and_orientations_as_json() {
    let index = Chain::finger(Finger::Index, Model::Free).unwrap();
    let v = cli_json(&["workspace", "--finger", "index", "--model", "free", "--json"]);
    // The CLI's numbers are those of an FK of its own poses, checked here.
    for key in ["r_min", "r_max", "x_min", "x_max", "y_min", "y_max"] {
        let value = v[key].as_f64().unwrap();
        let q: Vec<f64> = v["extremes"][key]["q"].as_array().unwrap().iter().map(|a| a.as_f64().unwrap()).collect();
        let tip = index.tip(&JointAngles::new(q[0], q[1], q[2]));
        let fk = match key {
            "r_min" | "r_max" => tip.coords.norm(),
            "x_min" | "x_max" => tip.x,
            _ => tip.y,
        };
        assert!((fk - value).abs() < 1e-9, "{key}: FK of its q gives {fk}, CLI says {value}");
    }
    let boundary = v["boundary"].as_array().unwrap();
    assert!(boundary.len() > 100);
    let area = v["area"].as_f64().unwrap();
    let mc = grid_area(&Workspace::of(&index), 1.0, &|p| reachable_by_scan(&index, p, 300));
    assert!((area - mc).abs() / mc < 5e-3, "CLI area {area} vs grid {mc}");
    let coupled = cli_json(&["workspace", "--finger", "ring", "--model", "coupled", "--coupling", "0.8", "--json"]);
    assert_eq!(coupled["coupling"].as_f64(), Some(0.8));
    let o = cli_json(&["orient", "--finger", "index", "--model", "free", "--at=40,-30", "--json"]);
    let ranges = o["ranges"].as_array().unwrap();
    assert_eq!(ranges.len(), 1);
    let phi = 0.5 * (ranges[0][0].as_f64().unwrap() + ranges[0][1].as_f64().unwrap());
    assert!(!poses_with_tip_angle(&index, Point2::new(40.0, -30.0), phi).is_empty());
    let far = cli_json(&["orient", "--finger", "thumb", "--model", "free", "--at=0,90", "--json"]);
    assert_eq!(far["ranges"].as_array().map(Vec::len), Some(0));
}
