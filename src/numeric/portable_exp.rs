//! eˣ from + − × alone, so the crowd engine gives the same bits natively and
//! in wasm32 (libm's exp differs between the platforms in the last bit, and in
//! wasm it is a slow software routine). Cody–Waite reduction x = k ln 2 + r,
//! |r| ≤ ½ ln 2, then a degree-12 Taylor polynomial (Estrin's scheme) of eʳ (truncation error
//! below r¹³/13! ≈ 1.7e-16 relative) and 2ᵏ from the exponent bits.

/// ln 2 split so that k · LN2_HI is exact for |k| < 2¹¹.
/// (fdlibm's split: 6.93147180369123816490e-01 and 1.90821492927058770002e-10)
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);

/// 1/n! for n = 0..=12.
const INV_FACTORIAL: [f64; 13] = [
    1.0,
    1.0,
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
];

/// eˣ to within a few ulp for −708 ≤ x ≤ 709; 0 below, +∞ above, NaN for NaN.
#[inline]
pub fn exp(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    if x < -708.0 {
        return 0.0;
    }
    if x > 709.0 {
        return f64::INFINITY;
    }
    let t = x * std::f64::consts::LOG2_E;
    // round to nearest by truncation (no libm call)
    let k = if t >= 0.0 {
        (t + 0.5) as i64
    } else {
        (t - 0.5) as i64
    };
    let kf = k as f64;
    let r = (x - kf * LN2_HI) - kf * LN2_LO;
    // Σ rⁿ/n!, n = 0..=12, by Estrin's scheme (pairs, then powers r², r⁴,
    // r⁸: a short dependency chain instead of Horner's twelve steps)
    let c = &INV_FACTORIAL;
    let (r2, pair) = (r * r, |n: usize| c[n] + c[n + 1] * r);
    let r4 = r2 * r2;
    let low = (pair(0) + pair(2) * r2) + (pair(4) + pair(6) * r2) * r4;
    let high = (pair(8) + pair(10) * r2) + c[12] * r4;
    let p = low + high * (r4 * r4);
    // 2ᵏ; k ∈ [−1022, 1023] after the range checks
    p * f64::from_bits(((k + 1023) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::exp;

    #[test]
    fn agrees_with_libm_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = -700.0;
        while x < 700.0 {
            let (ours, libm) = (exp(x), x.exp());
            worst = worst.max(((ours - libm) / libm).abs());
            x += 0.012_345_678_9;
        }
        assert!(worst < 1e-15, "worst relative difference {worst}");
    }

    #[test]
    fn exact_points_and_limits() {
        assert_eq!(exp(0.0), 1.0);
        // within one ulp of e
        assert!((exp(1.0) - std::f64::consts::E).abs() <= std::f64::consts::E * f64::EPSILON);
        assert_eq!(exp(-1000.0), 0.0);
        assert_eq!(exp(1000.0), f64::INFINITY);
        assert!(exp(f64::NAN).is_nan());
    }
}
