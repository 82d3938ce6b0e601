//! Property tests of the robust solver (native, proptest): for any finger, any coupling
//! ratio and any joint limits, the tip of a random in-limit pose is reached within 0.01 mm
//! with every joint inside its limits; the target is checked by FK written out here.
#![cfg(not(target_arch = "wasm32"))]

use finger_ik::kinematics::{ChainSpec, DlsOptions, Finger, JointLimit, Model, Status, Variables};
use nalgebra::Point2;
use proptest::prelude::*;

use crate::counted;

fn tip_of(lengths: &[f64], q: &[f64]) -> Point2<f64> {
    let (mut phi, mut x, mut y) = (0.0, 0.0, 0.0);
    for (l, a) in lengths.iter().zip(q) {
        phi += a;
        x += l * phi.cos();
        y += l * phi.sin();
    }
    Point2::new(x, y)
}

/// Cases drawn (besides those replayed from the regressions file).
const CASES: u32 = 4000;
/// At least this many of the drawn cases must build: a generator that drew mostly chains the
/// core rejects (a coupling no θP satisfies inside both limits) would test nothing. With the
/// ranges below 3354 of 4003 built (84 %; the regressions file adds 3 cases to the 4000).
const MIN_BUILT: usize = 3000;

/// Run through `counted` (not the `proptest!` macro) so that the skipped cases are counted and
/// bounded after the run.
#[test]
fn any_reachable_target_is_solved_under_any_limits() {
    let strategy = (
        prop::sample::select(Finger::ALL.to_vec()),
        any::<bool>(),
        -1.5..2.0f64,
        prop::array::uniform3(-2.5..0.3f64),
        prop::array::uniform3(0.05..2.5f64),
        prop::array::uniform3(0.0..=1.0f64),
        prop::array::uniform3(0.0..=1.0f64),
    );
    let (built, skipped) = counted::run_counting_skips(
        file!(),
        CASES,
        &strategy,
        |(finger, coupled, ratio, lows, widths, fractions, start)| {
            let mut spec = ChainSpec::finger(finger, Model::Free);
            let n = spec.lengths.len();
            spec.limits = (0..n).map(|i| JointLimit { min: lows[i], max: lows[i] + widths[i] }).collect();
            if coupled && n == 3 {
                spec.model = Model::Coupled { ratio };
            }
            let Ok(chain) = spec.build() else {
                // This ratio leaves no θP with θD = k·θP inside both limits: nothing to solve.
                return Ok(false);
            };
            let dof = chain.dof();
            let limits = chain.variable_limits();
            let mut u = Variables::zeros();
            let mut s = Variables::zeros();
            for i in 0..dof {
                u[i] = limits[i].min + fractions[i] * (limits[i].max - limits[i].min);
                s[i] = limits[i].min + start[i] * (limits[i].max - limits[i].min);
            }
            let q: Vec<f64> = match chain.model() {
                Model::Free => u.as_slice()[..n].to_vec(),
                Model::Coupled { ratio } => vec![u[0], u[1], ratio * u[1]],
            };
            let target = tip_of(chain.lengths(), &q);
            let run = chain.solve_dls(&s, target, &DlsOptions::default()).expect("valid input");
            prop_assert_eq!(run.status, Status::Converged, "target {} diagnosis {:?}", target, run.diagnosis);
            let solved = tip_of(chain.lengths(), &run.q.as_slice()[..n]);
            prop_assert!((solved - target).norm() < 0.01, "tip {} target {}", solved, target);
            for (i, l) in spec.limits.iter().enumerate() {
                prop_assert!(run.q[i] >= l.min && run.q[i] <= l.max, "joint {} = {} outside {:?}", i, run.q[i], l);
            }
            Ok(true)
        },
    );
    // Shown with `--nocapture`: how many drawn chains built.
    eprintln!("{built} of {} drawn chains built, {skipped} skipped", built + skipped);
    assert!(built >= MIN_BUILT, "only {built} of {} drawn chains built ({skipped} skipped)", built + skipped);
}
