//! One-dimensional search shared by the core and the analysis: golden-section minimisation.

/// The most bracket reductions a search makes (0.618¹²⁰ ≈ 1e-25 of the interval).
const MAX_STEPS: usize = 120;

/// The minimum of a unimodal `f` on [a, b] by golden-section search, stopping when the bracket
/// is narrower than `tol` (or after [`MAX_STEPS`] reductions): (argmin, min) at the bracket's
/// midpoint.
pub fn golden_section_min(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..MAX_STEPS {
        if b - a < tol {
            break;
        }
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    let t = 0.5 * (a + b);
    (t, f(t))
}

#[cfg(test)]
mod tests {
    use super::golden_section_min;

    #[test]
    fn finds_the_vertex_of_a_parabola() {
        let (t, v) = golden_section_min(&|x| (x - 0.3).powi(2) + 2.0, -1.0, 2.0, 1e-12);
        assert!((t - 0.3).abs() < 1e-6 && (v - 2.0).abs() < 1e-12, "{t} {v}");
    }

    #[test]
    fn a_minimum_at_an_end_is_approached() {
        let (t, _) = golden_section_min(&|x| x, 1.0, 4.0, 1e-12);
        assert!((t - 1.0).abs() < 1e-9, "{t}");
    }
}
