//! One-dimensional root finding and minimisation: bisection, bracketed Newton, golden section.
//!
//! Every search here works on a *bracket*: an interval whose ends are known to enclose what is
//! sought (a sign change of f, or the minimum of a unimodal f). A bracket never lets a search
//! wander off, so each one ends after a bounded number of steps whatever f does.

/// The most bracket halvings a bisection makes (2⁻²⁰⁰ of the interval: far past rounding).
const MAX_HALVINGS: usize = 200;

/// The most bracket reductions a golden-section search makes (0.618¹²⁰ ≈ 1e-25 of the interval).
const MAX_GOLDEN_STEPS: usize = 120;

/// A root of `f` in [l, r] by bisection, given `fl` = f(l) and `fr` = f(r) of opposite signs
/// (a zero counts as a root). Stops when the bracket is at most `width` wide, when floating
/// point cannot halve it any more, or when f is exactly 0 at a midpoint; returns that
/// midpoint, else the final bracket's midpoint.
///
/// ```
/// use finger_ik_kinematics::roots::bisect;
/// let root = bisect(|x| x * x - 2.0, 1.0, 2.0, -1.0, 2.0, 1e-15);
/// assert!((root - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn bisect(f: impl Fn(f64) -> f64, mut l: f64, mut r: f64, mut fl: f64, fr: f64, width: f64) -> f64 {
    if fl == 0.0 {
        return l;
    }
    if fr == 0.0 {
        return r;
    }
    for _ in 0..MAX_HALVINGS {
        if r - l <= width {
            break;
        }
        let m = 0.5 * (l + r);
        if m <= l || m >= r {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fl < 0.0) {
            l = m;
            fl = fm;
        } else {
            r = m;
        }
    }
    0.5 * (l + r)
}

/// Where a bracketed Newton search starts: a bracket [lo, hi] around a sign change of f,
/// f at its lower end, and the first guess inside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// f(lo), nonzero; f(hi) has the other sign.
    pub f_lo: f64,
    /// The first point to evaluate (clamped into [lo, hi] by the caller).
    pub start: f64,
}

/// One evaluation of f for [`newton_in_bracket`]: where, f there, and f′ there.
pub trait NewtonPoint {
    /// The point t.
    fn at(&self) -> f64;
    /// f(t).
    fn value(&self) -> f64;
    /// f′(t).
    fn slope(&self) -> f64;
}

/// A plain evaluation (t, f(t), f′(t)).
impl NewtonPoint for (f64, f64, f64) {
    fn at(&self) -> f64 {
        self.0
    }
    fn value(&self) -> f64 {
        self.1
    }
    fn slope(&self) -> f64 {
        self.2
    }
}

/// A root of f by Newton's method kept inside a shrinking bracket.
///
/// `eval(t)` evaluates f at t (a [`NewtonPoint`], which may carry more than f and f′, e.g. the
/// sines and cosines that produced them). Each step: stop at an exact zero; shrink the bracket
/// to the side of the sign change; take the Newton correction s = f/f′. When the corrected
/// point t − s lies inside the bracket, `last_step(point, s)` may end the search (returning
/// the final point, e.g. once s is below the accuracy wanted). Otherwise stop when the bracket
/// is at most `width` wide, or move to t − s (inside the bracket and not t itself) or else to
/// the bracket's midpoint (a bisection step). At most `max_steps` evaluations after the first.
///
/// ```
/// use finger_ik_kinematics::roots::{Bracket, newton_in_bracket};
/// let f = |t: f64| (t, t * t - 2.0, 2.0 * t);
/// let bracket = Bracket { lo: 1.0, hi: 2.0, f_lo: -1.0, start: 1.5 };
/// let last = |p: &(f64, f64, f64), s: f64| (s.abs() < 1e-12).then(|| f(p.0 - s));
/// let (root, _, _) = newton_in_bracket(f, bracket, last, 1e-15, 200);
/// assert!((root - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn newton_in_bracket<P: NewtonPoint>(
    eval: impl Fn(f64) -> P,
    bracket: Bracket,
    last_step: impl Fn(&P, f64) -> Option<P>,
    width: f64,
    max_steps: usize,
) -> P {
    let Bracket { mut lo, mut hi, mut f_lo, start } = bracket;
    let mut point = eval(start);
    for _ in 0..max_steps {
        let f = point.value();
        if f == 0.0 {
            return point;
        }
        if (f < 0.0) == (f_lo < 0.0) {
            (lo, f_lo) = (point.at(), f);
        } else {
            hi = point.at();
        }
        let s = f / point.slope();
        let next = point.at() - s;
        let inside = next >= lo && next <= hi;
        if inside && let Some(last) = last_step(&point, s) {
            return last;
        }
        if hi - lo <= width {
            return point;
        }
        let next = if inside && next != point.at() { next } else { 0.5 * (lo + hi) };
        point = eval(next);
    }
    point
}

/// The minimum of a unimodal `f` on [a, b] by golden-section search, stopping when the bracket
/// is narrower than `tol` (or after [`MAX_GOLDEN_STEPS`] reductions): (argmin, min) at the
/// bracket's midpoint.
///
/// ```
/// use finger_ik_kinematics::roots::golden_section_min;
/// let (t, v) = golden_section_min(&|x| (x - 0.3).powi(2) + 2.0, -1.0, 2.0, 1e-12);
/// assert!((t - 0.3).abs() < 1e-6 && (v - 2.0).abs() < 1e-12);
/// ```
pub fn golden_section_min(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..MAX_GOLDEN_STEPS {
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
    use super::*;

    #[test]
    fn golden_section_finds_the_vertex_of_a_parabola() {
        let (t, v) = golden_section_min(&|x| (x - 0.3).powi(2) + 2.0, -1.0, 2.0, 1e-12);
        assert!((t - 0.3).abs() < 1e-6 && (v - 2.0).abs() < 1e-12, "{t} {v}");
    }

    #[test]
    fn golden_section_approaches_a_minimum_at_an_end() {
        let (t, _) = golden_section_min(&|x| x, 1.0, 4.0, 1e-12);
        assert!((t - 1.0).abs() < 1e-9, "{t}");
    }

    #[test]
    fn bisection_returns_a_zero_end_and_otherwise_narrows_to_the_width() {
        assert_eq!(bisect(|x| x, 0.0, 1.0, 0.0, 1.0, 1e-15), 0.0);
        assert_eq!(bisect(|x| x - 1.0, 0.0, 1.0, -1.0, 0.0, 1e-15), 1.0);
        let root = bisect(f64::cos, 1.0, 2.0, 1f64.cos(), 2f64.cos(), 1e-6);
        assert!((root - std::f64::consts::FRAC_PI_2).abs() <= 1e-6, "{root}");
    }

    /// With a slope of the wrong sign Newton's step leaves the bracket every time; the search
    /// bisects instead and still ends on the root.
    #[test]
    fn newton_falls_back_to_bisection_outside_the_bracket() {
        let f = |t: f64| (t, t - 0.25, -1.0);
        let bracket = Bracket { lo: 0.0, hi: 1.0, f_lo: -0.25, start: 0.9 };
        let root = newton_in_bracket(f, bracket, |_, _| None, 1e-15, 200);
        assert!((root.0 - 0.25).abs() <= 1e-15, "{root:?}");
    }
}
