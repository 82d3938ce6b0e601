//! Fingertip on the wall, checked against independent computations: dense seeded sampling of
//! joint space with the last joint solved in closed form (so every sample is exactly on the
//! wall), brute-force sweeps of each report case, and forward kinematics of the contact curves.
//!
//! Tolerances: sampled contacts must lie inside the computed intervals within 1e-7 mm; every
//! computed interval end must be where an independent membership test (forward kinematics and
//! two-link inverse kinematics written here, not the crate's wall code) changes, found by
//! bisection to `END` mm; and every stretch of an interval that no sample reached is probed by
//! that test every `PROBE` mm, so no gap wider than that hides inside a computed interval.

// Native only: it samples densely and runs the CLI binary.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::{PI, TAU};

use finger_ik::analysis::wall::{
    Interval, contact_curves, touch_intervals, touch_intervals_without_penetration, wall_cases,
};
use finger_ik::kinematics::{
    Chain, ChainSpec, Finger, InputError, JointAngles, JointLimit, Model, OptionsError, SplitMix64, WallError,
};
use nalgebra::Vector2;

/// How close each computed interval end must be to the end found by bisection (mm): the
/// verdicts hinge on 0.01 mm, the ends are claimed to about 1e-13 mm.
const END: f64 = 1e-6;
/// The widest stretch of a computed interval left unprobed by the membership test (mm).
const PROBE: f64 = 0.01;
/// How far outside the computed intervals a sample may be (mm).
const INSIDE: f64 = 1e-7;

fn chain(finger: Finger, model: Model) -> Chain {
    Chain::finger(finger, model).expect("catalogue fingers are valid")
}

/// Puts `angle` into [lo, hi] by whole turns if possible.
fn wrap_into(angle: f64, lo: f64, hi: f64) -> Option<f64> {
    (-3..=3).map(|k| angle + TAU * f64::from(k)).find(|a| *a >= lo - 1e-12 && *a <= hi + 1e-12)
}

/// The MCP angles (inside the limit) that put the tip on the wall, the other joints fixed:
/// turning θM swings the tip about M, so sin(θM + γ) = h/ρ in closed form.
fn solve_mcp(chain: &Chain, rest: JointAngles, h: f64) -> Vec<JointAngles> {
    let lim = chain.limits()[0];
    let g = chain.tip(&JointAngles::new(0.0, rest.y, rest.z));
    let v = h / g.coords.norm();
    if v.abs() > 1.0 {
        return Vec::new();
    }
    let gamma = g.y.atan2(g.x);
    [v.asin() - gamma, PI - v.asin() - gamma]
        .into_iter()
        .filter_map(|s| wrap_into(s, lim.min, lim.max))
        .map(|m| JointAngles::new(m, rest.y, rest.z))
        .collect()
}

/// A random angle in a limit; one draw in four sits exactly on a bound (samples the faces).
fn draw(rng: &mut SplitMix64, lim: JointLimit) -> f64 {
    match rng.next_u64() % 8 {
        0 => lim.min,
        1 => lim.max,
        _ => rng.uniform(lim.min, lim.max),
    }
}

/// Poses exactly on the wall, found by sampling joint space (faces included) and solving one
/// joint in closed form. Free model: (θM, θP) random → sin φ = (h − y_D)/L₃, and (θP, θD)
/// random → θM. Coupled and thumb: θP random → θM, and θM random → θP by a root sweep.
fn wall_samples(chain: &Chain, h: f64, count: usize, seed: u64) -> Vec<JointAngles> {
    let mut rng = SplitMix64::new(seed);
    let limits = chain.limits().to_vec();
    let lengths = chain.lengths().to_vec();
    let mut out = Vec::new();
    for i in 0..count {
        match chain.model() {
            Model::Free if lengths.len() == 3 => {
                if i % 2 == 0 {
                    let m = draw(&mut rng, limits[0]);
                    let p = draw(&mut rng, limits[1]);
                    let yd = lengths[0] * m.sin() + lengths[1] * (m + p).sin();
                    let v = (h - yd) / lengths[2];
                    if v.abs() > 1.0 {
                        continue;
                    }
                    for phi in [v.asin(), PI - v.asin()] {
                        if let Some(d) = wrap_into(phi - m - p, limits[2].min, limits[2].max) {
                            out.push(JointAngles::new(m, p, d));
                        }
                    }
                } else {
                    let rest = JointAngles::new(0.0, draw(&mut rng, limits[1]), draw(&mut rng, limits[2]));
                    out.extend(solve_mcp(chain, rest, h));
                }
            }
            _ => {
                let j = chain.variable_limits()[1];
                if i % 16 != 0 {
                    let t = rng.uniform(j.min, j.max);
                    out.extend(solve_mcp(chain, chain.joint_angles(&JointAngles::new(0.0, t, 0.0)), h));
                } else {
                    let m = draw(&mut rng, limits[0]);
                    let q = |t: f64| chain.joint_angles(&JointAngles::new(m, t, 0.0));
                    for t in sweep_roots(|t| chain.tip(&q(t)).y - h, j.min, j.max, 200) {
                        out.push(q(t));
                    }
                }
            }
        }
    }
    for q in &out {
        assert!((chain.tip(q).y - h).abs() < 1e-9, "sampler is off the wall");
        assert!(chain.within_limits(q, 1e-9));
    }
    out
}

fn inside(intervals: &[Interval], x: f64, slack: f64) -> bool {
    intervals.iter().any(|i| x >= i[0] - slack && x <= i[1] + slack)
}

/// Every sample inside the intervals; every interval end where `member` changes (bisection, to
/// `END`); every stretch of an interval without samples longer than `PROBE` probed by `member`.
fn check_against_samples(label: &str, intervals: &[Interval], xs: &[f64], member: &dyn Fn(f64) -> bool) {
    for &x in xs {
        assert!(inside(intervals, x, INSIDE), "{label}: sampled contact x = {x} outside {intervals:?}");
    }
    for w in intervals.windows(2) {
        assert!(w[0][1] < w[1][0], "{label}: intervals not sorted and disjoint: {intervals:?}");
    }
    for (k, i) in intervals.iter().enumerate() {
        assert!(i[0] <= i[1] && i[0].is_finite() && i[1].is_finite(), "{label}: bad interval {i:?}");
        // Room on either side: half the interval and half the gaps to its neighbours.
        let before = if k > 0 { i[0] - intervals[k - 1][1] } else { f64::INFINITY };
        let after = intervals.get(k + 1).map_or(f64::INFINITY, |n| n[0] - i[1]);
        let width = i[1] - i[0];
        for (end, outward, gap) in [(i[0], -1.0, before), (i[1], 1.0, after)] {
            let found = bisect_end(member, end, outward, width, gap)
                .unwrap_or_else(|why| panic!("{label}: end {end} of {i:?}: {why}"));
            assert!((found - end).abs() <= END, "{label}: end {end} of {i:?}, bisection finds {found}");
        }
        let mut within: Vec<f64> = xs.iter().copied().filter(|&x| x >= i[0] - INSIDE && x <= i[1] + INSIDE).collect();
        within.iter_mut().for_each(|x| *x = x.clamp(i[0], i[1]));
        // A sampled contact in every interval (a single point has no inside to bisect from).
        assert!(!within.is_empty(), "{label}: no sample in interval {i:?}");
        within.push(i[0]);
        within.push(i[1]);
        within.sort_by(f64::total_cmp);
        for w in within.windows(2) {
            let steps = ((w[1] - w[0]) / PROBE).floor() as usize;
            for s in 1..=steps {
                let x = w[0] + (w[1] - w[0]) * s as f64 / (steps + 1) as f64;
                assert!(member(x), "{label}: x = {x} inside {i:?} is not touched (independent test)");
            }
        }
    }
}

/// The end of a touch interval by bisection on `member`, from a point inside (half the width
/// in, at most 1e-3 mm) to one outside (half the gap out, at most 1e-3 mm). A single-point
/// interval (width below `END`) is only checked to have nothing just outside it.
fn bisect_end(member: &dyn Fn(f64) -> bool, end: f64, outward: f64, width: f64, gap: f64) -> Result<f64, String> {
    let out_step = (0.5 * gap).min(1e-3);
    let mut out = end + outward * out_step;
    if member(out) {
        return Err(format!("{out} just outside is touched"));
    }
    if width < END {
        return Ok(end);
    }
    let mut inn = end - outward * (0.5 * width).min(1e-3);
    if !member(inn) {
        return Err(format!("{inn} just inside is not touched"));
    }
    while (out - inn).abs() > 1e-9 {
        let mid = 0.5 * (inn + out);
        if member(mid) { inn = mid } else { out = mid }
    }
    Ok(0.5 * (inn + out))
}

/// Forward kinematics written here (eq. 1): the base M, each joint and the tip of a planar chain
/// with link lengths `l` and relative angles `q`.
fn fk_points(l: &[f64], q: &[f64]) -> Vec<[f64; 2]> {
    let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
    let mut out = vec![[0.0, 0.0]];
    for (len, a) in l.iter().zip(q) {
        phi += a;
        x += len * phi.cos();
        y += len * phi.sin();
        out.push([x, y]);
    }
    out
}

/// How far `angle` lies inside `lim` (negative outside), taking the nearest whole-turn copy.
fn limit_slack(angle: f64, lim: JointLimit) -> f64 {
    let mid = 0.5 * (lim.min + lim.max);
    let a = angle - TAU * ((angle - mid) / TAU).round();
    (a - lim.min).min(lim.max - a)
}

/// The two elbow solutions of a two-link arm (lengths a, b, based at `base`) reaching `target`
/// by the law of cosines: (inner angle, outer relative angle). The third value is how far the
/// target is inside the arm's reach, as 1 − |cos ψ| (negative out of reach, ψ then clamped).
fn two_link(a: f64, b: f64, base: [f64; 2], target: [f64; 2]) -> [(f64, f64, f64); 2] {
    let (vx, vy) = (target[0] - base[0], target[1] - base[1]);
    let c = (vx * vx + vy * vy - a * a - b * b) / (2.0 * a * b);
    let psi = c.clamp(-1.0, 1.0).acos();
    [psi, -psi].map(|p| (vy.atan2(vx) - (b * p.sin()).atan2(a + b * p.cos()), p, 1.0 - c.abs()))
}

/// Which wall contacts a membership test accepts.
#[derive(Clone, Copy)]
enum Contact {
    /// Tip on the wall, all joints inside their limits.
    Touch,
    /// Also no joint (M, P, D; thumb M, IP) below the wall.
    Clean,
    /// Free model, case (b): the distal phalanx points straight down.
    DistalVertical,
    /// Free model, case (c): the proximal phalanx is horizontal (θM = 0).
    ProximalHorizontal,
}

/// Whether the tip touches the wall y = `h` at `x` (as `contact` says), computed without the
/// crate's wall code: the last free angle is searched (θD on a grid refined by golden-section
/// search, or θP's roots for the coupled model) and the rest solved by the law of cosines.
fn member(chain: &Chain, h: f64, contact: Contact) -> impl Fn(f64) -> bool + '_ {
    let l = chain.lengths().to_vec();
    let lim = chain.limits().to_vec();
    // How far a pose is inside every limit (and, for clean contacts, every joint above the wall).
    let margin = move |q: &[f64]| {
        let mut m = q.iter().zip(&lim).map(|(&a, &j)| limit_slack(a, j)).fold(f64::INFINITY, f64::min);
        if matches!(contact, Contact::Clean) {
            let points = fk_points(chain.lengths(), q);
            m = points[..points.len() - 1].iter().map(|p| p[1] - h).fold(m, f64::min);
        }
        m
    };
    move |x: f64| match (chain.model(), l.len(), contact) {
        (Model::Coupled { ratio }, _, Contact::Touch | Contact::Clean) => {
            // θD = kθP: the tip at θM = 0 is g(θP); on the wall iff |g| = |(x, h)|, and then θM
            // turns g onto (x, h).
            let g = |t: f64| fk_points(&l, &[0.0, t, ratio * t])[3];
            let r2 = x * x + h * h;
            let pip = chain.limits()[1];
            // A coarse sweep finds the simple roots of points well inside; a fine one also the
            // close pairs near a grazing end.
            [2_000, 20_000].into_iter().any(|n| {
                sweep_roots(
                    |t| {
                        let p = g(t);
                        p[0] * p[0] + p[1] * p[1] - r2
                    },
                    pip.min,
                    pip.max,
                    n,
                )
                .into_iter()
                .any(|t| {
                    let p = g(t);
                    margin(&[h.atan2(x) - p[1].atan2(p[0]), t, ratio * t]) >= 0.0
                })
            })
        }
        (_, 2, Contact::Touch | Contact::Clean) => {
            two_link(l[0], l[1], [0.0, 0.0], [x, h]).iter().any(|&(m, p, reach)| reach.min(margin(&[m, p])) >= 0.0)
        }
        (_, _, Contact::DistalVertical) => two_link(l[0], l[1], [0.0, 0.0], [x, h + l[2]])
            .iter()
            .any(|&(m, p, reach)| reach.min(margin(&[m, p, -PI / 2.0 - m - p])) >= 0.0),
        (_, _, Contact::ProximalHorizontal) => two_link(l[1], l[2], [l[0], 0.0], [x, h])
            .iter()
            .any(|&(p, d, reach)| reach.min(margin(&[0.0, p, d])) >= 0.0),
        (_, _, Contact::Touch | Contact::Clean) => {
            // θD fixed: D's link and the distal one are one link of length ρ at angle β past θP.
            let at = |d: f64| {
                let (ex, ey) = (l[1] + l[2] * d.cos(), l[2] * d.sin());
                let (rho, beta) = (ex.hypot(ey), ey.atan2(ex));
                two_link(l[0], rho, [0.0, 0.0], [x, h])
                    .iter()
                    .map(|&(m, psi, reach)| reach.min(margin(&[m, psi - beta, d])))
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let dip = chain.limits()[2];
            let n = 1_000;
            let mut grid = Vec::with_capacity(n + 1);
            for i in 0..=n {
                let d = dip.min + (dip.max - dip.min) * i as f64 / n as f64;
                let v = at(d);
                if v >= 0.0 {
                    return true;
                }
                grid.push((d, v));
            }
            // The best local maxima of the grid, each refined within its two neighbours.
            let mut peaks: Vec<usize> = (0..=n)
                .filter(|&i| (i == 0 || grid[i].1 >= grid[i - 1].1) && (i == n || grid[i].1 >= grid[i + 1].1))
                .collect();
            peaks.sort_by(|&a, &b| grid[b].1.total_cmp(&grid[a].1));
            peaks.iter().take(8).any(|&i| {
                let (mut a, mut b) = (grid[i.saturating_sub(1)].0, grid[(i + 1).min(n)].0);
                let phi = 0.5 * (5f64.sqrt() - 1.0);
                for _ in 0..80 {
                    let (c, d) = (b - phi * (b - a), a + phi * (b - a));
                    if at(c) >= at(d) { b = d } else { a = c }
                }
                at(0.5 * (a + b)) >= 0.0
            })
        }
    }
}

fn all_chains() -> Vec<(String, Chain)> {
    let mut out = Vec::new();
    for finger in Finger::ALL {
        out.push((format!("{} free", finger.name()), chain(finger, Model::Free)));
        if finger != Finger::Thumb {
            out.push((format!("{} coupled", finger.name()), chain(finger, Model::REPORT_COUPLED)));
        }
    }
    out
}

/// One sample set per chain and height (h = −18, −5, −40 mm) checks both the touch set and the no-penetration set
/// (the samples whose joints all stay at y ≥ h), and that the second lies inside the first.
#[test]
fn touch_intervals_agree_with_sampled_wall_contacts_at_the_report_wall() {
    touch_intervals_agree_with_sampled_wall_contacts(-18.0);
}

#[test]
fn touch_intervals_agree_with_sampled_wall_contacts_at_a_high_wall() {
    touch_intervals_agree_with_sampled_wall_contacts(-5.0);
}

#[test]
fn touch_intervals_agree_with_sampled_wall_contacts_at_a_low_wall() {
    touch_intervals_agree_with_sampled_wall_contacts(-40.0);
}

fn touch_intervals_agree_with_sampled_wall_contacts(h: f64) {
    for (name, chain) in all_chains() {
        let label = format!("{name} h={h}");
        let touch = touch_intervals(&chain, h).expect("valid");
        let clean = touch_intervals_without_penetration(&chain, h).expect("valid");
        let samples = wall_samples(&chain, h, 40_000, 1);
        let xs: Vec<f64> = samples.iter().map(|q| chain.tip(q).x).collect();
        check_against_samples(&label, &touch, &xs, &member(&chain, h, Contact::Touch));
        for i in &clean {
            assert!(inside(&touch, i[0], 1e-9) && inside(&touch, i[1], 1e-9), "{label}: {i:?} not in {touch:?}");
        }
        let clean_xs: Vec<f64> = samples
            .iter()
            .filter(|q| {
                let pose = chain.pose(q);
                pose.points[..pose.points.len() - 1].iter().all(|p| p.y >= h)
            })
            .map(|q| chain.tip(q).x)
            .collect();
        check_against_samples(
            &format!("{label} no penetration"),
            &clean,
            &clean_xs,
            &member(&chain, h, Contact::Clean),
        );
    }
}

#[test]
fn a_wall_out_of_reach_or_above_the_base() {
    for (name, chain) in all_chains() {
        let below = -chain.total_length() - 1.0;
        assert!(touch_intervals(&chain, below).expect("valid").is_empty(), "{name}");
        assert!(touch_intervals_without_penetration(&chain, below).expect("valid").is_empty(), "{name}");
        let cases = wall_cases(&chain, below).expect("valid");
        assert!(cases.proximal_horizontal_distal_vertical.is_empty() && cases.distal_vertical.is_empty());
        assert!(cases.proximal_horizontal.is_empty());
        // Above M the base joint is inside the object: no clean contact at all.
        assert!(touch_intervals_without_penetration(&chain, 5.0).expect("valid").is_empty(), "{name}");
    }
    // The index finger reaches y = 5 (θM up to +60°), so the plain touch set is not empty.
    let index = chain(Finger::Index, Model::Free);
    let xs: Vec<f64> = wall_samples(&index, 5.0, 20_000, 3).iter().map(|q| index.tip(q).x).collect();
    check_against_samples(
        "index h=5",
        &touch_intervals(&index, 5.0).expect("valid"),
        &xs,
        &member(&index, 5.0, Contact::Touch),
    );
}

#[test]
fn invalid_wall_heights_are_typed_errors() {
    let index = chain(Finger::Index, Model::Free);
    for h in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(touch_intervals(&index, h), Err(InputError::Wall(WallError::Height { .. }))));
        assert!(matches!(
            touch_intervals_without_penetration(&index, h),
            Err(InputError::Wall(WallError::Height { .. }))
        ));
        assert!(matches!(wall_cases(&index, h), Err(InputError::Wall(WallError::Height { .. }))));
        assert!(matches!(contact_curves(&index, h, 5), Err(InputError::Wall(WallError::Height { .. }))));
    }
    assert!(matches!(
        contact_curves(&index, -18.0, 0),
        Err(InputError::Options(OptionsError::ContactCurveCount { value: 0 }))
    ));
    let message = touch_intervals(&index, f64::NAN).expect_err("NaN is rejected").to_string();
    assert!(message.contains("wall height") && message.contains("finite"), "{message}");
}

/// Roots of g on a fine grid, refined by bisection: a brute force independent of the library.
fn sweep_roots(g: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let at = |i: usize| lo + (hi - lo) * i as f64 / n as f64;
    for i in 0..n {
        let (mut a, mut b) = (at(i), at(i + 1));
        let (fa, fb) = (g(a), g(b));
        if fa == 0.0 {
            out.push(a);
        }
        if fa * fb < 0.0 {
            for _ in 0..100 {
                let m = 0.5 * (a + b);
                if (g(m) < 0.0) == (fa < 0.0) { a = m } else { b = m }
            }
            out.push(0.5 * (a + b));
        }
    }
    out
}

#[test]
fn case_a_proximal_horizontal_distal_vertical_by_brute_force() {
    for (name, chain) in all_chains() {
        for h in [-18.0, -5.0, -40.0] {
            let cases = wall_cases(&chain, h).expect("valid");
            let got = &cases.proximal_horizontal_distal_vertical;
            let lim = chain.limits();
            let expected: Vec<f64> = match chain.model() {
                Model::Free if chain.joint_count() == 3 => {
                    // θM = 0, θD = −π/2 − θP: sweep θP.
                    let q = |p: f64| JointAngles::new(0.0, p, -PI / 2.0 - p);
                    sweep_roots(|p| chain.tip(&q(p)).y - h, lim[1].min, lim[1].max, 20_000)
                        .into_iter()
                        .filter(|&p| chain.within_limits(&q(p), 1e-9))
                        .map(|p| chain.tip(&q(p)).x)
                        .collect()
                }
                Model::Coupled { ratio } => {
                    // No freedom left: θP = −π/(2(1 + k)); touches only by coincidence.
                    let p = -PI / 2.0 / (1.0 + ratio);
                    let q = JointAngles::new(0.0, p, ratio * p);
                    if chain.within_limits(&q, 0.0) && (chain.tip(&q).y - h).abs() < 1e-9 {
                        vec![chain.tip(&q).x]
                    } else {
                        vec![]
                    }
                }
                Model::Free => {
                    let q = JointAngles::new(0.0, -PI / 2.0, 0.0);
                    if chain.within_limits(&q, 0.0) && (chain.tip(&q).y - h).abs() < 1e-9 {
                        vec![chain.tip(&q).x]
                    } else {
                        vec![]
                    }
                }
            };
            assert_eq!(got.len(), expected.len(), "{name} h={h}: {got:?} vs {expected:?}");
            for (g, e) in got.iter().zip(&expected) {
                assert!((g - e).abs() < 1e-9, "{name} h={h}: {g} vs {e}");
            }
        }
    }
    // The closed form for the index finger: sin θP = (h + L₃)/L₂, α = L₁ + L₂ cos θP.
    let index = chain(Finger::Index, Model::Free);
    let alpha = 39.8 + (22.4f64.powi(2) - (-18.0f64 + 15.8).powi(2)).sqrt();
    let got = wall_cases(&index, -18.0).expect("valid").proximal_horizontal_distal_vertical;
    assert_eq!(got.len(), 1);
    assert!((got[0] - alpha).abs() < 1e-9, "{} vs {alpha}", got[0]);
}

/// Free model (b): θM on a grid, y_D = h + L₃ solved for θM + θP, θD = −π/2 − θM − θP.
fn brute_distal_vertical(chain: &Chain, h: f64, n: usize) -> Vec<f64> {
    let (l, lim) = (chain.lengths(), chain.limits());
    let mut xs = Vec::new();
    for i in 0..=n {
        let m = lim[0].min + (lim[0].max - lim[0].min) * i as f64 / n as f64;
        let v = (h + l[2] - l[0] * m.sin()) / l[1];
        if v.abs() > 1.0 {
            continue;
        }
        for psi in [v.asin(), PI - v.asin()] {
            let Some(p) = wrap_into(psi - m, lim[1].min, lim[1].max) else { continue };
            let Some(d) = wrap_into(-PI / 2.0 - m - p, lim[2].min, lim[2].max) else { continue };
            xs.push(chain.tip(&JointAngles::new(m, p, d)).x);
        }
    }
    // And ψ = θM + θP on a grid, solving L₁ sin θM = h + L₃ − L₂ sin ψ (covers the poses where
    // the θM grid is nearly tangent to the contact curve).
    let (psi_lo, psi_hi) = (lim[0].min + lim[1].min, lim[0].max + lim[1].max);
    for i in 0..=n {
        let psi = psi_lo + (psi_hi - psi_lo) * i as f64 / n as f64;
        let v = (h + l[2] - l[1] * psi.sin()) / l[0];
        if v.abs() > 1.0 {
            continue;
        }
        for mm in [v.asin(), PI - v.asin()] {
            let Some(m) = wrap_into(mm, lim[0].min, lim[0].max) else { continue };
            let Some(p) = wrap_into(psi - m, lim[1].min, lim[1].max) else { continue };
            let Some(d) = wrap_into(-PI / 2.0 - m - p, lim[2].min, lim[2].max) else { continue };
            xs.push(chain.tip(&JointAngles::new(m, p, d)).x);
        }
    }
    xs
}

/// Free model (c): θM = 0, θP on a grid, sin(θP + θD) = (h − L₂ sin θP)/L₃ (the brief's check).
fn brute_proximal_horizontal(chain: &Chain, h: f64, n: usize) -> Vec<f64> {
    let (l, lim) = (chain.lengths(), chain.limits());
    let mut xs = Vec::new();
    for i in 0..=n {
        let p = lim[1].min + (lim[1].max - lim[1].min) * i as f64 / n as f64;
        let v = (h - l[1] * p.sin()) / l[2];
        if v.abs() > 1.0 {
            continue;
        }
        for phi in [v.asin(), PI - v.asin()] {
            let Some(d) = wrap_into(phi - p, lim[2].min, lim[2].max) else { continue };
            xs.push(chain.tip(&JointAngles::new(0.0, p, d)).x);
        }
    }
    // And θD on a grid: θP swings the tip about P = (L₁, 0), so sin(θP + γ) = h/ρ.
    for i in 0..=n {
        let d = lim[2].min + (lim[2].max - lim[2].min) * i as f64 / n as f64;
        let g = Vector2::new(l[1] + l[2] * d.cos(), l[2] * d.sin());
        let v = h / g.norm();
        if v.abs() > 1.0 {
            continue;
        }
        let gamma = g.y.atan2(g.x);
        for s in [v.asin() - gamma, PI - v.asin() - gamma] {
            let Some(p) = wrap_into(s, lim[1].min, lim[1].max) else { continue };
            xs.push(chain.tip(&JointAngles::new(0.0, p, d)).x);
        }
    }
    xs
}

#[test]
fn cases_b_and_c_of_the_free_model_by_brute_force() {
    for finger in [Finger::Index, Finger::Middle, Finger::Ring, Finger::Little] {
        let chain = chain(finger, Model::Free);
        for h in [-18.0, -5.0, -40.0] {
            let cases = wall_cases(&chain, h).expect("valid");
            let label = format!("{} h={h}", finger.name());
            check_against_samples(
                &format!("{label} (b)"),
                &cases.distal_vertical,
                &brute_distal_vertical(&chain, h, 40_000),
                &member(&chain, h, Contact::DistalVertical),
            );
            check_against_samples(
                &format!("{label} (c)"),
                &cases.proximal_horizontal,
                &brute_proximal_horizontal(&chain, h, 40_000),
                &member(&chain, h, Contact::ProximalHorizontal),
            );
        }
    }
}

#[test]
fn cases_b_and_c_of_the_coupled_model_and_thumb_are_isolated_points() {
    let mut chains: Vec<(String, Chain)> = all_chains().into_iter().filter(|(n, _)| !n.ends_with(" free")).collect();
    chains.push(("thumb".into(), chain(Finger::Thumb, Model::Free)));
    for (name, chain) in chains {
        let k = match chain.model() {
            Model::Coupled { ratio } => ratio,
            Model::Free => 0.0,
        };
        let last = |p: f64| if chain.joint_count() == 3 { k * p } else { 0.0 };
        let lim = chain.limits()[1];
        for h in [-18.0, -5.0, -40.0] {
            let cases = wall_cases(&chain, h).expect("valid");
            // (b): θM = −π/2 − (1 + k)θP (thumb: −π/2 − θIP), sweep θP.
            let qb = |p: f64| JointAngles::new(-PI / 2.0 - p - last(p), p, last(p));
            let b: Vec<f64> = sweep_roots(|p| chain.tip(&qb(p)).y - h, lim.min, lim.max, 20_000)
                .into_iter()
                .filter(|&p| chain.within_limits(&qb(p), 1e-9))
                .map(|p| chain.tip(&qb(p)).x)
                .collect();
            // (c): θM = 0, sweep θP.
            let qc = |p: f64| JointAngles::new(0.0, p, last(p));
            let c: Vec<f64> = sweep_roots(|p| chain.tip(&qc(p)).y - h, lim.min, lim.max, 20_000)
                .into_iter()
                .filter(|&p| chain.within_limits(&qc(p), 1e-9))
                .map(|p| chain.tip(&qc(p)).x)
                .collect();
            for (what, got, expected) in [("b", &cases.distal_vertical, b), ("c", &cases.proximal_horizontal, c)] {
                assert_eq!(got.len(), expected.len(), "{name} h={h} ({what}): {got:?} vs {expected:?}");
                for (g, e) in got.iter().zip(&expected) {
                    assert!(
                        (g[0] - g[1]).abs() < 1e-12 && (g[0] - e).abs() < 1e-9,
                        "{name} h={h} ({what}): {g:?} vs {e}"
                    );
                }
            }
        }
    }
}

#[test]
fn contact_curves_lie_on_the_wall_inside_the_limits_and_cover_the_contacts() {
    for (name, chain) in all_chains() {
        for h in [-18.0, -40.0] {
            let curves = contact_curves(&chain, h, 7).expect("valid");
            let expected_curves = if chain.dof() == 3 { 7 } else { 1 };
            assert_eq!(curves.curves.len(), expected_curves, "{name}");
            let mut vertices = 0;
            for curve in &curves.curves {
                for line in &curve.polylines {
                    for &v in line {
                        let q = curve.joint_angles(&chain, v);
                        assert!((chain.tip(&q).y - h).abs() < 1e-9, "{name} h={h}: vertex {v:?} off the wall");
                        assert!(chain.within_limits(&q, 1e-9), "{name} h={h}: vertex {v:?} outside the limits");
                        vertices += 1;
                    }
                }
            }
            assert!(vertices > 100, "{name} h={h}: only {vertices} vertices");
            // Free model: on each curve's θD, poses solved from random θP lie close to its polylines.
            if chain.dof() == 3 {
                let mut rng = SplitMix64::new(6);
                let pip = chain.limits()[1];
                for curve in &curves.curves {
                    let d = curve.distal.expect("free curves carry θD");
                    for _ in 0..100 {
                        for q in solve_mcp(&chain, JointAngles::new(0.0, rng.uniform(pip.min, pip.max), d), h) {
                            let dist = curve
                                .polylines
                                .iter()
                                .flat_map(|l| l.windows(2))
                                .map(|w| segment_distance([q.x, q.y], w[0], w[1]))
                                .fold(f64::INFINITY, f64::min);
                            assert!(dist < 2e-3, "{name} h={h} θD={d}: wall pose {q:?} is {dist} rad from the curve");
                        }
                    }
                }
            }
            // Two-variable models: every sampled wall pose lies close to a polyline.
            if chain.dof() == 2 {
                let curve = &curves.curves[0];
                for q in wall_samples(&chain, h, 300, 4) {
                    let d = curve
                        .polylines
                        .iter()
                        .flat_map(|l| l.windows(2))
                        .map(|w| segment_distance([q.x, q.y], w[0], w[1]))
                        .fold(f64::INFINITY, f64::min);
                    assert!(d < 2e-3, "{name} h={h}: sampled wall pose {q:?} is {d} rad from the curve");
                }
            }
        }
    }
}

fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
}

#[test]
fn changed_limits_change_the_touch_set_consistently() {
    // A stiff PIP joint (θP ∈ [−30°, 0]) and a user coupling ratio k = 1.
    let mut spec = ChainSpec::finger(Finger::Index, Model::Free);
    spec.limits[1] = JointLimit { min: -PI / 6.0, max: 0.0 };
    let stiff = spec.build().expect("valid");
    let coupled = Chain::finger(Finger::Middle, Model::Coupled { ratio: 1.0 }).expect("valid");
    // Every joint free to turn all the way round (the angles wrap).
    let mut spec = ChainSpec::finger(Finger::Ring, Model::Free);
    spec.limits = vec![JointLimit { min: -PI, max: PI }; 3];
    let loose = spec.build().expect("valid");
    for (name, chain) in [("stiff PIP", stiff), ("middle k=1", coupled), ("ring, full turns", loose)] {
        for h in [-18.0, -30.0] {
            let samples = wall_samples(&chain, h, 60_000, 5);
            let xs: Vec<f64> = samples.iter().map(|q| chain.tip(q).x).collect();
            check_against_samples(
                &format!("{name} h={h}"),
                &touch_intervals(&chain, h).expect("valid"),
                &xs,
                &member(&chain, h, Contact::Touch),
            );
            let clean: Vec<f64> = samples
                .iter()
                .filter(|q| chain.pose(q).points.iter().rev().skip(1).all(|p| p.y >= h))
                .map(|q| chain.tip(q).x)
                .collect();
            let computed = touch_intervals_without_penetration(&chain, h).expect("valid");
            check_against_samples(
                &format!("{name} h={h} no penetration"),
                &computed,
                &clean,
                &member(&chain, h, Contact::Clean),
            );
        }
    }
}

fn extremes(xs: &[f64], keep: impl Fn(f64) -> bool) -> (f64, f64) {
    xs.iter().copied().filter(|&x| keep(x)).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
}

/// The verdicts on the report's wall claims follow from brute-force sweeps under all limits and
/// under the limits the report's derivations used (the others opened to a full turn).
#[test]
fn report_wall_claims_match_brute_force_sweeps() {
    use finger_ik::analysis::claims::{Verdict, wall_claims};
    let claims = wall_claims(-18.0).expect("valid");
    let verdict = |id: &str| claims.iter().find(|c| c.id == id).map(|c| c.verdict);
    let index = chain(Finger::Index, Model::Free);
    let turn = JointLimit { min: -PI, max: PI };
    let with = |joints: &[usize]| {
        let mut spec = ChainSpec::finger(Finger::Index, Model::Free);
        for &j in joints {
            spec.limits[j] = turn;
        }
        spec.build().expect("valid")
    };

    // (a): the closed form L₁ + √(L₂² − (h + L₃)²) = 62.0917; the printed 62.094 is 0.0023 off.
    let alpha = 39.8 + (22.4f64.powi(2) - 2.2f64.powi(2)).sqrt();
    assert!((alpha - 62.094).abs() > 0.0005 && (alpha - 62.094).abs() < 0.01);
    assert_eq!(verdict("wall.a"), Some(Verdict::RightUpToRounding));

    // (b) under all limits: x_D ≥ L₁ cos θM − L₂ ≥ 19.9 − 22.4 > −34.48, so no negative range;
    // the positive range is the report's 34.48…62.16 (34.488 truncated).
    let all_b = brute_distal_vertical(&index, -18.0, 200_000);
    let (lo, hi) = extremes(&all_b, |_| true);
    assert!(lo > 0.0, "{lo}");
    assert!((lo - 34.4883).abs() < 2e-3 && (hi - 62.1611).abs() < 2e-3, "{lo} {hi}");
    assert_eq!(verdict("wall.b.positive"), Some(Verdict::RightUpToRounding));
    // With only θP's limit (θM, θD free) the mirror range exists.
    let few_b = brute_distal_vertical(&with(&[0, 2]), -18.0, 200_000);
    let (neg_lo, neg_hi) = extremes(&few_b, |x| x < 0.0);
    assert!((neg_lo + 62.16).abs() < 0.01 && (neg_hi + 34.48).abs() < 0.01, "{neg_lo} {neg_hi}");
    assert_eq!(verdict("wall.b.negative"), Some(Verdict::RightOnlyUnderFewerLimits));

    // (c) under all limits: far range 48.372…73.493 (right), near range starts at 12.86, not 6.11.
    let all_c = brute_proximal_horizontal(&index, -18.0, 200_000);
    let (far_lo, far_hi) = extremes(&all_c, |x| x > 39.8);
    let (near_lo, near_hi) = extremes(&all_c, |x| x < 39.8);
    assert!((far_lo - 48.37).abs() < 0.005 && (far_hi - 73.49).abs() < 0.005, "{far_lo} {far_hi}");
    assert!((near_lo - 12.8621).abs() < 2e-3 && (near_hi - 31.23).abs() < 0.005, "{near_lo} {near_hi}");
    assert_eq!(verdict("wall.c.far"), Some(Verdict::Right));
    // With only θD's limit (θP free) the near range reaches down to 6.11.
    let few_c = brute_proximal_horizontal(&with(&[1]), -18.0, 200_000);
    let (few_lo, _) = extremes(&few_c, |x| x < 39.8);
    assert!((few_lo - 6.11).abs() < 0.005, "{few_lo}");
    assert_eq!(verdict("wall.c.near"), Some(Verdict::RightOnlyUnderFewerLimits));

    // The claims' exact values are the ones computed by the analysis, not constants.
    let near = claims.iter().find(|c| c.id == "wall.c.near").map(|c| c.exact.clone()).unwrap_or_default();
    assert!(near.contains(&format!("{near_lo:.2}")), "{near} vs {near_lo}");
    // At another wall height the report's formulas are re-run and still judged.
    let other = wall_claims(-10.0).expect("valid");
    assert_eq!(other.len(), 5);
    assert!(other.iter().all(|c| !c.reason.is_empty() && !c.exact.contains("NaN")));
}

/// Tangent and far walls: the top of the workspace is a single touching point, finite
/// heights far away give empty sets, and nothing is NaN.
#[test]
fn extreme_walls_give_points_or_nothing_and_never_nan() {
    let index = chain(Finger::Index, Model::Free);
    // The straight finger at θM = π/3 is the highest pose: y = 78 sin 60°, x = 78 cos 60° = 39.
    let top = 78.0 * (PI / 3.0).sin();
    let at_top = touch_intervals(&index, top).expect("valid");
    assert_eq!(at_top.len(), 1, "{at_top:?}");
    assert!((at_top[0][0] - 39.0).abs() < 1e-9 && (at_top[0][1] - 39.0).abs() < 1e-9, "{at_top:?}");
    assert!(touch_intervals(&index, top + 1e-6).expect("valid").is_empty());
    for (name, chain) in all_chains() {
        for h in [1e300, -1e300, f64::MAX, f64::MIN, 0.0, 1e-300] {
            let touch = touch_intervals(&chain, h).expect("valid");
            let clean = touch_intervals_without_penetration(&chain, h).expect("valid");
            let cases = wall_cases(&chain, h).expect("valid");
            let all = touch.iter().chain(&clean).chain(&cases.distal_vertical).chain(&cases.proximal_horizontal);
            assert!(all.flatten().all(|x| x.is_finite()), "{name} h={h}");
            if h.abs() > 1e3 {
                assert!(touch.is_empty() && clean.is_empty(), "{name} h={h}");
            }
        }
    }
}

/// The command line prints the library's answer in the documented JSON shape.
#[test]
fn the_cli_prints_the_wall_json() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_finger"))
        .args(["wall", "--finger", "middle", "--model", "coupled", "--wall-y", "-25", "--contact-curves", "--json"])
        .output()
        .expect("the finger binary runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let middle = chain(Finger::Middle, Model::REPORT_COUPLED);
    let touch = touch_intervals(&middle, -25.0).expect("valid");
    let printed: Vec<[f64; 2]> = serde_json::from_value(v["touch"].clone()).expect("intervals");
    assert_eq!(printed, touch);
    assert!(v["touch_without_penetration"].is_array());
    assert!(v["cases"]["proximal_horizontal_distal_vertical"].is_null());
    assert!(v["cases"]["distal_vertical"].is_array() && v["cases"]["proximal_horizontal"].is_array());
    let claims = v["claims"].as_array().expect("claims");
    assert_eq!(claims.len(), 5);
    assert!(claims.iter().all(|c| c["verdict"].is_string() && c["reason"].is_string()));
    assert_eq!(v["contact_curves"]["axes"], serde_json::json!(["θM", "θP"]));
    // Bad input: exit status 2 and a message.
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_finger"))
        .args(["wall", "--wall-y", "nan", "--json"])
        .output()
        .expect("the finger binary runs");
    assert_eq!(bad.status.code(), Some(2));
}

/// The pose given at each interval end really puts the tip there, inside the limits (and,
/// for the no-penetration set, with every joint out of the wall): forward kinematics.
#[test]
fn interval_ends_come_with_poses_that_attain_them() {
    use finger_ik::analysis::wall::{touch_contacts, touch_contacts_without_penetration};
    for (name, chain) in all_chains() {
        for h in [-18.0, -40.0] {
            for (clean, contacts) in [
                (false, touch_contacts(&chain, h).expect("valid")),
                (true, touch_contacts_without_penetration(&chain, h).expect("valid")),
            ] {
                assert!(!contacts.is_empty(), "{name} h={h}");
                for end in contacts.iter().flat_map(|t| [t.from, t.to]) {
                    let pose = chain.pose(&end.q);
                    let tip = pose.tip();
                    assert!((tip.x - end.x).abs() < 1e-9 && (tip.y - h).abs() < 1e-9, "{name} h={h}: {end:?} → {tip}");
                    assert!(chain.within_limits(&end.q, 1e-9), "{name} h={h}: {end:?} outside the limits");
                    if clean {
                        assert!(pose.points.iter().all(|p| p.y >= h - 1e-9), "{name} h={h}: {end:?} penetrates");
                    }
                }
            }
        }
    }
}

/// Identity: the farthest contact is the straight finger swung down onto the wall, at
/// x = √(L² − h²) with L the finger's total length (its θM = asin(h/L) is inside the limit).
#[test]
fn the_far_end_is_the_straight_finger_on_the_wall() {
    for (name, chain) in all_chains() {
        for h in [-5.0, -18.0, -40.0] {
            let reach = chain.total_length();
            let far = (reach * reach - h * h).sqrt();
            for set in [touch_intervals(&chain, h), touch_intervals_without_penetration(&chain, h)] {
                let set = set.expect("valid");
                let last = set.last().map(|i| i[1]).unwrap_or(f64::NAN);
                assert!((last - far).abs() < 1e-9, "{name} h={h}: far end {last} vs √(L² − h²) = {far}");
            }
        }
    }
}
