//! A bracketing root finder for a continuous function of one variable: the
//! Illinois variant of regula falsi, which keeps a sign-changing bracket at
//! every step (so it cannot leave the interval) and converges superlinearly.
//! Not a general solver: the caller supplies a bracket with a sign change.

/// The root of `f` in [`lo`, `hi`], where `f(lo)` and `f(hi)` have opposite
/// signs (or one is zero), to within `tolerance` in the argument. `None`
/// when the ends do not bracket a root or `f` is not finite there.
pub fn illinois(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tolerance: f64) -> Option<f64> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f(a), f(b));
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return None;
    }
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    // which end was kept last time: -1 a, +1 b, 0 none
    let mut kept = 0;
    for _ in 0..200 {
        if (b - a).abs() <= tolerance {
            break;
        }
        let mut c = b - fb * (b - a) / (fb - fa);
        // a step that lands on an end (round-off) falls back to bisection
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return Some(c);
        }
        if fc * fb < 0.0 {
            // the root lies between c and b: a is replaced by b
            a = b;
            fa = fb;
            kept = 0;
        } else {
            // b is replaced, a kept: halve its value when kept twice (Illinois)
            if kept == -1 {
                fa *= 0.5;
            }
            kept = -1;
        }
        b = c;
        fb = fc;
    }
    Some(if fa.abs() < fb.abs() { a } else { b })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_root_of_two() {
        // x² − 2 on [0, 2]: √2 = 1.41421356237…
        let x = illinois(|x| x * x - 2.0, 0.0, 2.0, 1e-14).unwrap();
        assert!((x - std::f64::consts::SQRT_2).abs() < 1e-13);
    }

    #[test]
    fn flat_then_steep_function() {
        // e^(10x) − 1 − 1e-3 on [−1, 1]: x = ln(1.001)/10
        let x = illinois(|x| (10.0 * x).exp() - 1.001, -1.0, 1.0, 1e-15).unwrap();
        assert!((x - 1.001_f64.ln() / 10.0).abs() < 1e-13);
    }

    #[test]
    fn no_bracket_is_none() {
        assert!(illinois(|x| x * x + 1.0, -1.0, 1.0, 1e-12).is_none());
    }
}
