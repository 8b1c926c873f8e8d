//! sin and cos of a phase given in cycles, 2π c, from + − × alone: no libm,
//! so it is fast in the engine's inner loops and gives the same bits on
//! every platform (native and wasm agree exactly). Accurate to ~1 ulp of
//! the reduced argument: quadrant reduction to |x| ≤ π/4, then Taylor
//! polynomials to x¹⁵ (sin) and x¹⁶ (cos), whose first neglected terms are
//! below 1e-16.

use std::f64::consts::TAU;

// 1/(2k+1)! and 1/(2k)!
const S3: f64 = -1.0 / 6.0;
const S5: f64 = 1.0 / 120.0;
const S7: f64 = -1.0 / 5040.0;
const S9: f64 = 1.0 / 362_880.0;
const S11: f64 = -1.0 / 39_916_800.0;
const S13: f64 = 1.0 / 6_227_020_800.0;
const S15: f64 = -1.0 / 1_307_674_368_000.0;
const C2: f64 = -0.5;
const C4: f64 = 1.0 / 24.0;
const C6: f64 = -1.0 / 720.0;
const C8: f64 = 1.0 / 40_320.0;
const C10: f64 = -1.0 / 3_628_800.0;
const C12: f64 = 1.0 / 479_001_600.0;
const C14: f64 = -1.0 / 87_178_291_200.0;
const C16: f64 = 1.0 / 20_922_789_888_000.0;

/// (sin 2πc, cos 2πc) for a phase `c` in cycles (|c| up to ~1e12 keeps full
/// accuracy of the fractional part's representation).
#[inline]
pub fn sin_cos_cycles(c: f64) -> (f64, f64) {
    let quarter_turns = (4.0 * c).round();
    let x = TAU * (c - 0.25 * quarter_turns); // |x| ≤ π/4
    let x2 = x * x;
    let s = x
        * (1.0
            + x2 * (S3 + x2 * (S5 + x2 * (S7 + x2 * (S9 + x2 * (S11 + x2 * (S13 + x2 * S15)))))));
    let co = 1.0
        + x2 * (C2
            + x2 * (C4 + x2 * (C6 + x2 * (C8 + x2 * (C10 + x2 * (C12 + x2 * (C14 + x2 * C16)))))));
    let quadrant = quarter_turns - 4.0 * (0.25 * quarter_turns).floor();
    if quadrant == 0.0 {
        (s, co)
    } else if quadrant == 1.0 {
        (co, -s)
    } else if quadrant == 2.0 {
        (-s, -co)
    } else {
        (-co, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_libm() {
        // against std's sin/cos over many turns, both signs, and the quadrant edges
        let mut worst: f64 = 0.0;
        for i in -20_000..=20_000 {
            let c = i as f64 * 0.000_731 + 0.125 * (i % 7) as f64;
            let (s, co) = sin_cos_cycles(c);
            let (rs, rc) = (TAU * c).sin_cos();
            worst = worst.max(((s - rs).abs()).max((co - rc).abs()) / (1.0 + c.abs()));
        }
        for c in [0.0, 0.125, 0.25, 0.375, 0.5, 0.75, 1.0, -0.25] {
            let (s, co) = sin_cos_cycles(c);
            let (rs, rc) = (TAU * c).sin_cos();
            worst = worst.max((s - rs).abs()).max((co - rc).abs());
        }
        // relative to 1 + |c|: libm's own argument 2πc carries an error ~|c|·1e-16
        assert!(worst < 2e-15, "worst {worst}");
        assert_eq!(sin_cos_cycles(0.0), (0.0, 1.0));
    }
}
