//! eˣ from + − × alone, so the crowd engine gives the same bits natively and
//! in wasm32 (libm's exp differs between the platforms in the last bit, and in
//! wasm it is a slow software routine). Table-driven reduction (Tang 1989):
//! x = (32m + j) ln2/32 + r with |r| ≤ ln2/64, eˣ = 2ᵐ · 2^(j/32) · eʳ, the 32
//! values 2^(j/32) correctly rounded, eʳ a degree-6 Taylor polynomial
//! (truncation r⁷/7! < 4e-18 relative).

/// ln 2 / 32 split so that k · LN2_32_HI is exact for |k| < 2²¹ (fdlibm's
/// split of ln 2, 6.93147180369123816490e-01 + 1.90821492927058770002e-10,
/// divided by 32, which is exact).
const LN2_32_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000) / 32.0;
const LN2_32_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76) / 32.0;
/// 32 / ln 2.
const INV_LN2_32: f64 = 32.0 * std::f64::consts::LOG2_E;
/// 1.5 · 2⁵²: adding and subtracting it rounds a number below 2⁵¹ in
/// magnitude to the nearest integer (IEEE round-to-nearest-even).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// 2^(j/32), j = 0..32, correctly rounded (60-digit decimal arithmetic).
const TWO_TO_J_OVER_32: [f64; 32] = [
    1.0,
    1.0218971486541166,
    1.0442737824274138,
    1.0671404006768237,
    1.0905077326652577,
    1.1143867425958924,
    1.1387886347566916,
    1.1637248587775775,
    1.189207115002721,
    1.215247359980469,
    1.241857812073484,
    1.2690509571917332,
    1.2968395546510096,
    1.3252366431597413,
    1.3542555469368927,
    1.383909881963832,
    std::f64::consts::SQRT_2,
    1.4451808069770467,
    1.4768261459394993,
    1.5091644275934228,
    1.5422108254079407,
    1.5759808451078865,
    1.6104903319492543,
    1.645755478153965,
    1.681792830507429,
    1.718619298122478,
    1.7562521603732995,
    1.7947090750031072,
    1.8340080864093424,
    1.8741676341103,
    1.9152065613971474,
    1.9571441241754002,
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
    let kf = (x * INV_LN2_32 + ROUNDER) - ROUNDER;
    let k = kf as i64; // |k| ≤ 32 736
    let r = (x - kf * LN2_32_HI) - kf * LN2_32_LO;
    // Σ rⁿ/n!, n = 0..=6, by Estrin's scheme
    let r2 = r * r;
    let p = (1.0 + r)
        + (0.5 + r * (1.0 / 6.0)) * r2
        + ((1.0 / 24.0 + r * (1.0 / 120.0)) + r2 * (1.0 / 720.0)) * (r2 * r2);
    // k = 32m + j with 0 ≤ j < 32 (arithmetic shift: m = ⌊k/32⌋ ∈ [−1022, 1022], so 2ᵐ is normal)
    let (m, j) = (k >> 5, (k & 31) as usize);
    let scaled = p * TWO_TO_J_OVER_32[j];
    scaled * f64::from_bits(((m + 1023) as u64) << 52)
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
        // densely where the crowd evaluates it (repulsions, speed law): −80 ≤ x ≤ 0
        let mut worst: f64 = 0.0;
        for i in 0..800_000 {
            let x = -80.0 + i as f64 * 1e-4 + 3.3e-9;
            worst = worst.max(((exp(x) - x.exp()) / x.exp()).abs());
        }
        assert!(
            worst < 1e-15,
            "worst relative difference {worst} on [-80, 0]"
        );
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
