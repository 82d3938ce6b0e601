//! Helpers the scene's tests share: forward kinematics written out by hand and a long trace.
#![cfg(test)]

use crate::state::AppState;

/// The tip by forward kinematics, written out independently of the crate: the sum of the
/// links along their absolute angles.
pub(crate) fn fk(lengths: &[f64], q: &[f64]) -> [f64; 2] {
    let (mut phi, mut p) = (0.0, [0.0, 0.0]);
    for (l, a) in lengths.iter().zip(q) {
        phi += a;
        p = [p[0] + l * phi.cos(), p[1] + l * phi.sin()];
    }
    p
}

pub(crate) fn long_trace_state(n: usize) -> AppState {
    let mut state = AppState::default();
    if let Some(s) = state.solution_mut() {
        let first = s.trace[0];
        s.trace = (0..n)
            .map(|i| {
                let mut it = first;
                it.q[0] = i as f64 * 1e-4;
                it
            })
            .collect();
    }
    state
}
