//! HiVOSS response spectra method (paper Section 2.3.2, Eq 24-25, Table 1).

use crate::numeric::interpolate::{bracket, mix};

/// Densities of Table 1's rows [ped/m²]; the first row applies to all ρ ≤ 0.5.
const TABLE1_DENSITIES: [f64; 3] = [0.5, 1.0, 1.5];
/// Table 1 columns, one array per coefficient, by row: k_F [kN²], C_σ, a1-a3, b1-b3, g_HS.
const K_F_KN2: [f64; 3] = [1.20e-2, 7.00e-3, 3.34e-3];
const C_SIGMA: [f64; 3] = [2.95, 3.70, 5.10];
const A1: [f64; 3] = [-0.07, -0.07, -0.08];
const A2: [f64; 3] = [0.60, 0.56, 0.50];
const A3: [f64; 3] = [0.075, 0.084, 0.085];
const B1: [f64; 3] = [0.003, 0.004, 0.005];
const B2: [f64; 3] = [-0.040, -0.045, -0.060];
const B3: [f64; 3] = [-1.000, -1.000, -1.005];
const G_HS: [f64; 3] = [3.92, 3.80, 3.74];

/// Vertical natural frequencies \[Hz\] for which HiVOSS derived Table 1 (the
/// first-harmonic critical range).
pub const CRITICAL_RANGE_HZ: (f64, f64) = (1.25, 2.3);

/// Whether the method applies at `frequency_hz`: outside the critical range
/// HiVOSS requires no check, and the quadratic fits of k1, k2 are not valid.
pub fn applies_at(frequency_hz: f64) -> bool {
    (CRITICAL_RANGE_HZ.0..=CRITICAL_RANGE_HZ.1).contains(&frequency_hz)
}

/// Table 1's coefficients at one density, interpolated linearly between rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// k_F in SI \[N²\] (Table 1's kN² × 10⁶).
    pub k_f_n2: f64,
    pub c_sigma: f64,
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub peak_factor: f64,
}

/// Table 1 at `density_ped_m2`; the flag is true when ρ > 1.5 was clamped.
pub fn coefficients(density_ped_m2: f64) -> (Coefficients, bool) {
    let at = bracket(&TABLE1_DENSITIES, density_ped_m2);
    let c = Coefficients {
        k_f_n2: mix(&K_F_KN2, at) * 1e6,
        c_sigma: mix(&C_SIGMA, at),
        a: [mix(&A1, at), mix(&A2, at), mix(&A3, at)],
        b: [mix(&B1, at), mix(&B2, at), mix(&B3, at)],
        peak_factor: mix(&G_HS, at),
    };
    (c, at.clamped && density_ped_m2 > TABLE1_DENSITIES[2])
}

/// Eq 25: standard deviation of the peak-point acceleration σ_HS [m/s²]:
/// σ² = k1 ξ^k2 C_σ σ_F² / M², k1 = a1n² + a2n + a3, k2 = b1n² + b2n + b3,
/// σ_F² = k_F Np. Zero outside the critical range (see [`applies_at`]).
pub fn acceleration_std_m_s2(
    c: &Coefficients,
    frequency_hz: f64,
    damping_ratio: f64,
    modal_mass_kg: f64,
    pedestrians: f64,
) -> f64 {
    if !applies_at(frequency_hz) {
        return 0.0;
    }
    let n = frequency_hz;
    let k1 = c.a[0] * n * n + c.a[1] * n + c.a[2];
    let k2 = c.b[0] * n * n + c.b[1] * n + c.b[2];
    let force_variance_n2 = c.k_f_n2 * pedestrians;
    (k1 * damping_ratio.powf(k2) * c.c_sigma * force_variance_n2).sqrt() / modal_mass_kg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn design_check_value_ideal_bridge() {
        // docs/design-readings.md reading 8: n 1.65, M 151 000, ξ 0.005, L 60, B 2.7, ρ 0.3 → a ≈ 0.525 m/s².
        // k1 = −0.07·2.7225 + 0.6·1.65 + 0.075 = 0.874425; k2 = 0.003·2.7225 − 0.066 − 1 = −1.0578325;
        // ξ^k2 = 271.79; σ² = 0.874425·271.79·2.95·(0.012e6·48.6)/151000² = 0.017934; σ = 0.13392; ·3.92
        let (c, clamped) = coefficients(0.3);
        assert!(!clamped);
        let sigma = acceleration_std_m_s2(&c, 1.65, 0.005, 151_000.0, 48.6);
        assert!((sigma - 0.13392).abs() < 2e-4, "{sigma}");
        assert!((sigma * c.peak_factor - 0.525).abs() < 1e-3);
    }

    #[test]
    fn zero_outside_the_critical_range() {
        let (c, _) = coefficients(0.3);
        assert_eq!(acceleration_std_m_s2(&c, 1.2, 0.005, 151_000.0, 48.6), 0.0);
        assert_eq!(acceleration_std_m_s2(&c, 2.4, 0.005, 151_000.0, 48.6), 0.0);
        assert!(acceleration_std_m_s2(&c, 2.3, 0.005, 151_000.0, 48.6) > 0.0);
    }

    #[test]
    fn rows_interpolate_and_clamp() {
        // midway between rows 1.0 and 1.5: k_F = (7.00 + 3.34)/2 ·10⁻³ kN² = 5.17e3 N²
        let (c, clamped) = coefficients(1.25);
        assert!((c.k_f_n2 - 5170.0).abs() < 1e-9);
        assert!((c.peak_factor - 3.77).abs() < 1e-12);
        assert!(!clamped);
        let (c, clamped) = coefficients(2.0);
        assert_eq!(c.peak_factor, 3.74);
        assert!(clamped);
        let (c, _) = coefficients(0.1);
        assert_eq!(c.c_sigma, 2.95);
    }
}
