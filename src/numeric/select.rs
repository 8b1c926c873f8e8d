//! Larger, smaller and clamp of two floats by plain comparisons, for the crowd
//! step's hot path. `f64::max`, `min` and `clamp` also order NaN (and `clamp`
//! checks its bounds), which wasm32 cannot do in one instruction: there every
//! use is a call. The crowd's operands are finite (validated inputs, bounded
//! state), so a comparison gives the same number.

/// The larger of `a` and `b` (`b` if either is NaN).
#[inline(always)]
pub fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// The smaller of `a` and `b` (`b` if either is NaN).
#[inline(always)]
pub fn smaller(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `x` limited to [lo, hi] (lo ≤ hi assumed).
#[inline(always)]
pub fn clamped(x: f64, lo: f64, hi: f64) -> f64 {
    smaller(larger(x, lo), hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agree_with_std_on_finite_numbers() {
        let values = [-3.5, -0.0, 0.0, 1e-300, 2.0, 7.25, f64::MAX];
        for &a in &values {
            for &b in &values {
                assert_eq!(larger(a, b), a.max(b), "{a} {b}");
                assert_eq!(smaller(a, b), a.min(b), "{a} {b}");
                if a <= b {
                    assert_eq!(clamped(1.5, a, b), 1.5f64.clamp(a, b));
                }
            }
        }
    }
}
