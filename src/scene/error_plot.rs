//! The error-vs-iteration plot as data: the points on a log axis, its ranges, and the line
//! reduced for drawing.

use crate::state::AppState;

/// The smallest error drawn on the log axis (mm): an exact hit (error 0) is drawn at this floor,
/// since log 0 does not exist.
pub const ERROR_FLOOR_MM: f64 = 1e-12;

/// The data of the error-vs-iteration plot (log y axis).
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorPlot {
    /// (pass, |error| in mm), the error clamped below at [`ERROR_FLOOR_MM`].
    pub points: Vec<[f64; 2]>,
    /// How many errors were below the floor and drawn at it.
    pub clamped: usize,
    /// The pass shown (the marker), if there is a trace.
    pub shown: Option<usize>,
    /// The solver's tolerance (mm), drawn as a horizontal line.
    pub tolerance: f64,
    /// The y range of the axis (mm): both positive, decades around the data and the tolerance.
    pub y_range: [f64; 2],
    /// The x range of the axis (passes).
    pub x_range: [f64; 2],
}

impl ErrorPlot {
    /// The plot of the current trace's errors.
    pub fn of_state(state: &AppState) -> ErrorPlot {
        let tolerance = state.options().tolerance;
        let errors: Vec<f64> =
            state.solution().map(|s| s.trace.iter().map(|it| it.error.norm()).collect()).unwrap_or_default();
        let clamped = errors.iter().filter(|e| e.is_nan() || **e < ERROR_FLOOR_MM).count();
        let points: Vec<[f64; 2]> = errors
            .iter()
            .enumerate()
            .map(|(i, e)| [i as f64, if *e >= ERROR_FLOOR_MM { *e } else { ERROR_FLOOR_MM }])
            .collect();
        let (lo, hi) = points
            .iter()
            .map(|p| p[1])
            .chain([tolerance.max(ERROR_FLOOR_MM)])
            .fold((f64::INFINITY, 0.0_f64), |(lo, hi), e| (lo.min(e), hi.max(e)));
        // Whole decades, with at least one decade of room.
        let y_min = 10f64.powf(lo.log10().floor());
        let y_max = 10f64.powf(hi.log10().ceil()).max(y_min * 10.0);
        let last = points.len().saturating_sub(1) as f64;
        ErrorPlot {
            shown: (!points.is_empty()).then(|| state.shown().min(points.len() - 1)),
            points,
            clamped,
            tolerance,
            y_range: [y_min, y_max],
            x_range: [0.0, last.max(1.0)],
        }
    }

    /// How many labels the iteration axis asks for: at most 8, and no more than there are whole
    /// passes in its range, so that the ticks fall on whole passes (a short run of 2 passes got
    /// ticks at 0, 0.5, 1, 1.5, 2, printed "0 0 1 2 2").
    pub fn iteration_labels(&self) -> usize {
        let passes = (self.x_range[1] - self.x_range[0]).round();
        if passes.is_finite() && passes >= 1.0 { (passes as usize + 1).min(8) } else { 2 }
    }
}

impl ErrorPlot {
    /// The points to draw as a line: all of them when there are at most `2·buckets`, otherwise
    /// the smallest and largest error of each of `buckets` runs of passes (in pass order), so the
    /// drawn envelope is the same as the full line's at screen resolution.
    pub fn decimated(&self, buckets: usize) -> Vec<[f64; 2]> {
        let buckets = buckets.max(1);
        if self.points.len() <= 2 * buckets {
            return self.points.clone();
        }
        let run = self.points.len().div_ceil(buckets);
        let mut out = Vec::with_capacity(2 * buckets + 2);
        out.extend(self.points.first().copied());
        for chunk in self.points.chunks(run) {
            let by_error = |a: &&[f64; 2], b: &&[f64; 2]| a[1].total_cmp(&b[1]);
            if let (Some(lo), Some(hi)) = (chunk.iter().min_by(by_error), chunk.iter().max_by(by_error)) {
                let (a, b) = if lo[0] <= hi[0] { (lo, hi) } else { (hi, lo) };
                for p in [a, b] {
                    if out.last().is_none_or(|end| end[0] < p[0]) {
                        out.push(*p);
                    }
                }
            }
        }
        if let Some(&last) = self.points.last()
            && out.last() != Some(&last)
        {
            out.push(last);
        }
        out
    }
}

/// The label of an iteration-axis tick: the pass number, or nothing between whole passes.
pub fn iteration_tick_label(value: f64) -> String {
    if (value - value.round()).abs() < 1e-9 { format!("{value:.0}") } else { String::new() }
}

/// How many x-buckets a long error trace is reduced to for drawing (about one per pixel column).
pub const ERROR_PLOT_BUCKETS: usize = 1000;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::testing::long_trace_state;
    use nalgebra::Vector2;

    #[test]
    fn the_iteration_axis_labels_whole_passes_only() {
        let plot = |last: f64| ErrorPlot {
            points: vec![],
            clamped: 0,
            shown: None,
            tolerance: 0.01,
            y_range: [1e-3, 1.0],
            x_range: [0.0, last],
        };
        // A tick step of at least one pass: at most passes + 1 labels on [0, passes].
        for (last, want) in [(1.0, 2), (2.0, 3), (5.0, 6), (7.0, 8), (9.0, 8), (10_000.0, 8)] {
            assert_eq!(plot(last).iteration_labels(), want, "{last} passes");
        }
        assert_eq!(iteration_tick_label(2.0), "2");
        assert_eq!(iteration_tick_label(10_000.0), "10000");
        assert_eq!(iteration_tick_label(0.5), "");
        assert_eq!(iteration_tick_label(1.5), "");
    }

    #[test]
    fn the_error_plot_is_the_trace_on_whole_decades_and_exact_hits_sit_on_the_floor() {
        let mut state = AppState::default();
        let solution = state.solution().cloned();
        state.set_solution_shown(solution, 2);
        let plot = ErrorPlot::of_state(&state);
        let trace = &state.solution().expect("solved").trace;
        assert_eq!(plot.points.len(), trace.len());
        assert_eq!(plot.shown, Some(2));
        assert_eq!(plot.clamped, 0);
        assert_eq!(plot.tolerance, 0.01);
        for (p, it) in plot.points.iter().zip(trace) {
            assert_eq!(p[1], it.error.norm());
            assert!(plot.y_range[0] <= p[1] && p[1] <= plot.y_range[1]);
        }
        assert!(plot.y_range[0] <= 0.01 && 0.01 <= plot.y_range[1]);
        for bound in plot.y_range {
            let decade = bound.log10();
            assert!((decade - decade.round()).abs() < 1e-9, "{bound} is a power of ten");
        }
        // An exact hit: error 0 is drawn at the floor and counted, the axis stays finite.
        if let Some(s) = state.solution_mut() {
            s.trace[3].error = Vector2::zeros();
        }
        let plot = ErrorPlot::of_state(&state);
        assert_eq!(plot.clamped, 1);
        assert_eq!(plot.points[3][1], ERROR_FLOOR_MM);
        assert!(plot.y_range[0] > 0.0 && plot.y_range[0] <= ERROR_FLOOR_MM && plot.y_range[1].is_finite());
        state.set_solution_shown(None, 0);
        let empty = ErrorPlot::of_state(&state);
        assert!(empty.points.is_empty() && empty.shown.is_none() && empty.y_range[0] > 0.0);
    }

    #[test]
    fn a_long_error_trace_is_drawn_from_each_buckets_extremes() {
        let mut state = long_trace_state(10_000);
        if let Some(s) = state.solution_mut() {
            for (i, it) in s.trace.iter_mut().enumerate() {
                // A back-and-forth: 1 mm on even passes, 0.01 mm on odd ones, one spike of 50 mm.
                let e = if i == 7777 {
                    50.0
                } else if i % 2 == 0 {
                    1.0
                } else {
                    0.01
                };
                it.error = Vector2::new(e, 0.0);
            }
        }
        let plot = ErrorPlot::of_state(&state);
        let line = plot.decimated(ERROR_PLOT_BUCKETS);
        assert!(line.len() <= 2 * ERROR_PLOT_BUCKETS + 2, "{} points", line.len());
        assert!(line.windows(2).all(|w| w[0][0] < w[1][0]), "in pass order");
        assert!(line.contains(&[7777.0, 50.0]), "the spike survives");
        assert_eq!(line.first(), plot.points.first());
        assert_eq!(line.last(), plot.points.last());
        let (lo, hi) = line.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), p| (l.min(p[1]), h.max(p[1])));
        assert_eq!((lo, hi), (0.01, 50.0));
        // Short traces are drawn as they are.
        let short = ErrorPlot::of_state(&AppState::default());
        assert_eq!(short.decimated(ERROR_PLOT_BUCKETS), short.points);
    }
}
