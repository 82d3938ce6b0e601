//! The iteration table: the window of rows around the iteration shown.

use crate::kinematics::JointAngles;
use crate::state::AppState;

/// One row of the iteration table: the pass, the joint angles, the tip and its distance to the target.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationRow {
    /// The pass number, 0 for the start pose.
    pub pass: usize,
    /// The joint angles q = (θM, θP, θD) at this pass (rad; θD derived in the coupled model).
    pub q: JointAngles,
    /// The fingertip (mm).
    pub tip: [f64; 2],
    /// |target − tip| (mm).
    pub error: f64,
}

/// The rows of the iteration table that are rendered: a window around the iteration shown,
/// so that a trace of 10 000 iterations does not put 10 000 rows in the page.
#[derive(Debug, Clone, PartialEq)]
pub struct TableWindow {
    /// The rows `first..=last` of the trace (empty without a solve).
    pub rows: Vec<IterationRow>,
    /// The first pass in `rows`.
    pub first: usize,
    /// The last pass in `rows`.
    pub last: usize,
    /// The number of passes in the whole trace.
    pub total: usize,
    /// The pass shown on the canvas (its row is highlighted).
    pub shown: usize,
}

/// How many rows the table renders on each side of the iteration shown.
pub const TABLE_HALF_WINDOW: usize = 30;

impl TableWindow {
    /// The rows within `half` passes of the iteration shown (the window is shifted, not cut,
    /// near either end of the trace so that it keeps `2·half + 1` rows when the trace has them).
    pub fn of_state(state: &AppState, half: usize) -> TableWindow {
        let Some(solution) = state.solution().filter(|s| !s.trace.is_empty()) else {
            return TableWindow { rows: Vec::new(), first: 0, last: 0, total: 0, shown: 0 };
        };
        let total = solution.trace.len();
        let shown = state.shown().min(total - 1);
        let width = (2 * half + 1).min(total);
        let first = shown.saturating_sub(half).min(total - width);
        let last = first + width - 1;
        let rows = solution.trace[first..=last]
            .iter()
            .enumerate()
            .map(|(i, it)| IterationRow { pass: first + i, q: it.q, tip: [it.tip.x, it.tip.y], error: it.error.norm() })
            .collect();
        TableWindow { rows, first, last, total, shown }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::testing::{fk, long_trace_state};

    #[test]
    fn the_table_shows_the_report_run_and_its_error_is_the_distance_to_the_target() {
        let state = AppState::default();
        let table = TableWindow::of_state(&state, TABLE_HALF_WINDOW);
        // The report's run (1): converged at pass 5 with the tip at (11.995, −17.998).
        assert_eq!((table.first, table.last, table.total, table.shown), (0, 5, 6, 5));
        let row = &table.rows[5];
        assert_eq!(row.pass, 5);
        assert!((row.tip[0] - 11.995).abs() < 5e-4 && (row.tip[1] + 17.998).abs() < 5e-4, "{:?}", row.tip);
        for row in &table.rows {
            let tip = fk(state.chain().lengths(), row.q.as_slice());
            assert!((tip[0] - row.tip[0]).abs() < 1e-9 && (tip[1] - row.tip[1]).abs() < 1e-9);
            let d = ((state.target()[0] - tip[0]).powi(2) + (state.target()[1] - tip[1]).powi(2)).sqrt();
            assert!((row.error - d).abs() < 1e-9, "pass {}: {} vs {d}", row.pass, row.error);
        }
        // The start pose of run (1) is the straight finger at θM = −30°.
        assert!((table.rows[0].q[0] + 30f64.to_radians()).abs() < 1e-12 && table.rows[0].q[1] == 0.0);
    }

    #[test]
    fn a_long_trace_renders_a_window_around_the_shown_iteration() {
        let mut state = long_trace_state(10_000);
        for (shown, first, last) in [(5000, 4970, 5030), (0, 0, 60), (9999, 9939, 9999), (12, 0, 60)] {
            let solution = state.solution().cloned();
            state.set_solution_shown(solution, shown);
            let t = TableWindow::of_state(&state, TABLE_HALF_WINDOW);
            assert_eq!((t.first, t.last, t.total, t.rows.len()), (first, last, 10_000, 61), "shown {shown}");
            let row = &t.rows[shown - first];
            assert_eq!(row.pass, shown);
            assert!((row.q[0] - shown as f64 * 1e-4).abs() < 1e-12, "the row of the shown pass is that pass");
        }
        state.set_solution_shown(None, 0);
        assert!(TableWindow::of_state(&state, TABLE_HALF_WINDOW).rows.is_empty());
    }
}
