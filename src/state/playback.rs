//! Playing the iterations back: the speed (a logarithmic slider, or "auto", which plays any
//! run in about [`AUTO_SECONDS`]), the clock's plan per tick, where a run gets stuck and what
//! the scrubber says about passes that repeat.

use crate::kinematics::{Diagnosis, STAGNATION_GAIN, Solution, Status};

use super::AppState;
use super::choices::SolverChoice;
use super::text::grouped;

/// The slowest and fastest playback speeds, in iterations per second.
pub const SPEED_RANGE: (f64, f64) = (0.5, 200.0);

/// The speed slider's positions run from 0 (the slowest speed) to this (the fastest), each
/// step the same factor faster: (200 / 0.5)^(1/100) ≈ 1.06, so an arrow key changes the speed
/// by about 6 % wherever the slider is.
pub const SPEED_SLIDER_STEPS: u32 = 100;

/// "Auto" plays a run's passes in about this many seconds (within [`SPEED_RANGE`]).
pub const AUTO_SECONDS: f64 = 10.0;

/// The shortest time between two ticks of the clock: one frame of a 60 Hz screen. A faster
/// speed shows several iterations per tick rather than ticking more often than the screen draws.
pub const MIN_TICK_SECONDS: f64 = 1.0 / 60.0;

/// The speed (iterations per second) at slider position `position` (0 …
/// [`SPEED_SLIDER_STEPS`], clamped; not a number gives the slowest): logarithmic, so equal
/// moves of the slider multiply the speed by equal factors.
pub fn speed_of_slider(position: f64) -> f64 {
    let (slow, fast) = SPEED_RANGE;
    let steps = f64::from(SPEED_SLIDER_STEPS);
    let t = if position.is_nan() { 0.0 } else { position.clamp(0.0, steps) / steps };
    (slow * (fast / slow).powf(t)).clamp(slow, fast)
}

/// The slider position (0 … [`SPEED_SLIDER_STEPS`], not rounded) of a speed in
/// iterations per second, clamped into [`SPEED_RANGE`]: the inverse of [`speed_of_slider`].
pub fn slider_of_speed(rate: f64) -> f64 {
    let (slow, fast) = SPEED_RANGE;
    let rate = if rate.is_nan() { slow } else { rate.clamp(slow, fast) };
    f64::from(SPEED_SLIDER_STEPS) * (rate / slow).ln() / (fast / slow).ln()
}

/// The speed at which "auto" plays a trace of `passes` steps (its entries after the first):
/// all of them in [`AUTO_SECONDS`], clamped into [`SPEED_RANGE`].
pub fn auto_rate(passes: usize) -> f64 {
    (passes as f64 / AUTO_SECONDS).clamp(SPEED_RANGE.0, SPEED_RANGE.1)
}

/// How the clock plays `rate` iterations per second: this many iterations per tick, one tick
/// every this many seconds, so that iterations / seconds is exactly `rate`. One iteration per
/// tick while the ticks are at least [`MIN_TICK_SECONDS`] apart; faster, several per tick.
pub fn tick_plan(rate: f64) -> (usize, f64) {
    let rate = if rate.is_finite() && rate > 0.0 { rate } else { SPEED_RANGE.0 };
    let per_tick = (rate * MIN_TICK_SECONDS).round().max(1.0);
    (per_tick as usize, per_tick / rate)
}

/// A speed in words, e.g. "2.0 it/s" or "30 it/s" (one decimal below 10 it/s).
pub fn rate_words(rate: f64) -> String {
    if rate < 10.0 { format!("{rate:.1} it/s") } else { format!("{rate:.0} it/s") }
}

/// The first trace entry from which no later entry comes nearer to the target than it by more
/// than [`STAGNATION_GAIN`] of its distance (the report's solver's own rule of progress), if
/// that is not the last entry: where the run stops getting anywhere.
fn stall_start(solution: &Solution) -> Option<usize> {
    let distance: Vec<f64> = solution.trace.iter().map(|it| it.error.x.hypot(it.error.y)).collect();
    let mut later_best = vec![f64::INFINITY; distance.len()];
    for i in (0..distance.len().saturating_sub(1)).rev() {
        later_best[i] = later_best[i + 1].min(distance[i + 1]);
    }
    let start = (0..distance.len()).find(|&i| later_best[i] >= distance[i] * (1.0 - STAGNATION_GAIN))?;
    (start + 1 < distance.len()).then_some(start)
}

impl AppState {
    /// The playback speed in iterations per second: the one set on the slider, or with "auto"
    /// on, the one that plays the current trace in about [`AUTO_SECONDS`]. The clock plays at
    /// this speed (see [`tick_plan`]).
    pub fn playback_rate(&self) -> f64 {
        if self.auto_speed() { auto_rate(self.trace_len().saturating_sub(1)) } else { self.speed() }
    }

    /// The trace entry where the shown run gets stuck (for "jump to where it gets stuck"), or
    /// why there is none. A fixed point or a cycle is stuck from its first repeated pass; any
    /// other run of the report's solver that stopped short, from the first pass after which
    /// the tip comes no nearer (by [`STAGNATION_GAIN`] of its distance).
    pub fn stuck_from(&self) -> Result<usize, String> {
        let Some(s) = self.solution() else {
            return Err("nothing solved yet: drag the target to solve".into());
        };
        if self.sequence().is_some() || self.solver() != SolverChoice::Report {
            return Err("only the report's solver gets stuck: this run does not".into());
        }
        match (s.status, &s.diagnosis) {
            (Status::Converged, _) => {
                return Err(format!("converged after {} iterations: it does not get stuck", s.iterations));
            }
            (_, Some(Diagnosis::CappedClosingIn { .. } | Diagnosis::CappedBeforeStep)) => {
                return Err("stopped at the cap while still closing in: no stall shows in its passes".into());
            }
            _ => {}
        }
        if let Some(from) = s.repeats_from {
            return Ok(from);
        }
        stall_start(s).ok_or_else(|| "its last pass is its nearest to the target: no stall shows".into())
    }

    /// Which passes repeat, in words, when the run reached a fixed point or a cycle, e.g. "from
    /// pass 43 on, every pass repeats the same pose".
    pub fn repeat_words(&self) -> Option<String> {
        let s = self.solution()?;
        let from = s.repeats_from?;
        Some(match s.trace.len() - from {
            1 => format!("from pass {from} on, every pass repeats the same pose"),
            period => format!("from pass {from} on, the passes go round a cycle of {period}"),
        })
    }

    /// What the scrubber shows of a run whose passes repeat, e.g. "passes 0–43 shown of 10 000;
    /// from pass 43 on, every pass repeats the same pose (passes 43–9 999)"; `None` when the
    /// trace shows every pass the run made.
    pub fn scrubber_note(&self) -> Option<String> {
        let s = self.solution()?;
        let from = s.repeats_from?;
        let last = s.trace.len().saturating_sub(1);
        let span = match s.trace.len() - from {
            1 if s.trace_gap.is_none() => format!(" (passes {from}–{})", grouped(s.iterations.saturating_sub(1))),
            _ => String::new(),
        };
        Some(format!(
            "passes 0–{last} shown of {}; {}{span}",
            grouped(s.iterations),
            self.repeat_words().unwrap_or_default()
        ))
    }
}
