//! The finger canvas's axis ticks: how many decimals their spacing needs, and their text.

/// How many decimals the axis labels need for ticks `step` mm apart (steps are 1, 2 or 5 × 10ᵏ):
/// none for steps of 1 mm or more, k for a step of 10⁻ᵏ … 9·10⁻ᵏ; at most 9.
pub fn label_decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    // A little slack so 0.001 (stored as 0.00099999…) still counts as 10⁻³.
    (-(step.log10() + 1e-9)).ceil().clamp(0.0, 9.0) as usize
}

/// One axis label: `value` with `decimals` decimals, "0" rather than "-0", a true minus sign.
pub fn tick_label(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    let zero = text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.');
    if zero { text.trim_start_matches('-').to_string() } else { text.replace('-', "−") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn label_decimals_follow_the_tick_spacing() {
        for (step, decimals) in [
            (20.0, 0),
            (10.0, 0),
            (5.0, 0),
            (1.0, 0),
            (0.5, 1),
            (0.2, 1),
            (0.1, 1),
            (0.05, 2),
            (0.01, 2),
            (0.005, 3),
            (0.002, 3),
            (0.001, 3),
            (1e-4, 4),
        ] {
            assert_eq!(label_decimals(step), decimals, "step {step}");
            // Neighbouring ticks at that spacing print differently (the labels stay distinct).
            let a = tick_label(12.0, decimals);
            let b = tick_label(12.0 + step, decimals);
            assert_ne!(a, b, "step {step}");
            // And the printed value is the tick to better than a tenth of the spacing.
            let parsed: f64 = b.replace('−', "-").parse().expect("a number");
            assert!((parsed - (12.0 + step)).abs() < 0.1 * step, "{b} for {}", 12.0 + step);
        }
        assert_eq!(label_decimals(f64::NAN), 0);
        assert_eq!(label_decimals(0.0), 0);
        assert_eq!(tick_label(12.005, 3), "12.005");
        assert_eq!(tick_label(-18.0, 3), "−18.000");
        assert_eq!(tick_label(-1e-17, 3), "0.000");
        assert_eq!(tick_label(-0.2, 0), "0");
    }
}
