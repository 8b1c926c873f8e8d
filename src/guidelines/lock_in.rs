//! Lock-in of a lateral mode after Dallard et al. (2001), *The London
//! Millennium Footbridge*, The Structural Engineer 79(22): each walker on a
//! swaying deck adds a lateral force k·v proportional to the deck's lateral
//! velocity there (k ≈ 300 N·s/m per pedestrian, measured at 0.5-1.0 Hz), a
//! negative damping. With N walkers spread evenly over the deck the modal
//! equation's damping 2ξωM falls by k·(N/L)·∫φ²dx and vanishes at the critical
//! number N_L = 4π·ξ·f·M·L / (k·∫φ²dx) (= 8π·ξ·f·M/k for a sine mode).
//! Lateral modes only; not a comfort check.

use crate::bridge::{Footbridge, Mode};
use serde::Serialize;
use std::f64::consts::PI;

/// The walker's lateral force coefficient k \[N·s/m\] unless given (Dallard et al. 2001).
pub const DEFAULT_COEFFICIENT_N_S_M: f64 = 300.0;

/// Frequencies at which Dallard et al. measured k \[Hz\]: outside, the result
/// carries a warning (Macdonald 2009 finds the negative damping over about
/// 0.7-1.7 Hz, so k = 300 is conservative there but not confined to 1 Hz).
pub const MEASURED_FROM_HZ: f64 = 0.5;
pub const MEASURED_TO_HZ: f64 = 1.0;

/// Critical number of pedestrians N_L [-]: N_L = 4π·ξ·f·M·L / (k·∫φ²dx)
/// (Dallard et al. 2001), φ normalised to max |φ| = 1 as M is.
pub fn critical_pedestrians(mode: &Mode, length_m: f64, coefficient_n_s_m: f64) -> f64 {
    4.0 * PI * mode.damping_ratio * mode.frequency_hz * mode.modal_mass_kg * length_m
        / (coefficient_n_s_m * mode.shape.square_integral_m(length_m))
}

/// The damping ratio at which `pedestrians` walkers are the critical number
/// [-]: N_L(ξ) = N solved for ξ, ξ_L = N·k·∫φ²dx / (4π·f·M·L) (Dallard et
/// al. 2001); the mode stays stable under N walkers above it.
pub fn critical_damping_ratio(
    mode: &Mode,
    length_m: f64,
    coefficient_n_s_m: f64,
    pedestrians: f64,
) -> f64 {
    pedestrians * coefficient_n_s_m * mode.shape.square_integral_m(length_m)
        / (4.0 * PI * mode.frequency_hz * mode.modal_mass_kg * length_m)
}

/// Lock-in of one lateral mode at one density.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LockInResult {
    /// N_L [-].
    pub critical_pedestrians: f64,
    /// N_L/(B·L) [ped/m²].
    pub critical_density_ped_m2: f64,
    /// ρ·B·L at this density.
    pub pedestrians: f64,
    /// ρ·B·L < N_L: the net modal damping stays positive (at N_L it is zero).
    pub stable: bool,
}

/// The lock-in numbers of `mode` of `bridge` with `density_ped_m2` on the
/// deck and the walker's coefficient `coefficient_n_s_m` \[N·s/m\].
pub fn assess(
    bridge: &Footbridge,
    mode: &Mode,
    density_ped_m2: f64,
    coefficient_n_s_m: f64,
) -> LockInResult {
    let critical = critical_pedestrians(mode, bridge.length_m, coefficient_n_s_m);
    let pedestrians = bridge.pedestrians(density_ped_m2);
    LockInResult {
        critical_pedestrians: critical,
        critical_density_ped_m2: critical / bridge.deck_area_m2(),
        pedestrians,
        stable: pedestrians < critical,
    }
}

/// A warning when `frequency_hz` is outside the range k was measured in.
pub fn frequency_warning(frequency_hz: f64) -> Option<String> {
    (!(MEASURED_FROM_HZ..=MEASURED_TO_HZ).contains(&frequency_hz)).then(|| {
        format!(
            "Lock-in (Dallard et al. 2001): {frequency_hz} Hz is outside 0.5-1.0 Hz, where k was measured; \
             later tests (Macdonald 2009) find the negative damping over about 0.7-1.7 Hz"
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridge::{Direction, ModeShape};
    use crate::guidelines::fixtures::deck_of;
    use crate::numeric::quadrature::composite;

    fn lateral(shape: ModeShape) -> Mode {
        Mode {
            frequency_hz: 0.8,
            modal_mass_kg: 120_000.0,
            damping_ratio: 0.007,
            shape,
            direction: Direction::Lateral,
        }
    }

    #[test]
    fn sine_mode_by_hand() {
        // 8π·ξ·f·M/k = 8π·0.007·0.8·120 000/300 = 25.132741·2.24 = 56.29734
        let mode = lateral(ModeShape::Sine { half_waves: 1 });
        let hand = 8.0 * PI * 0.007 * 0.8 * 120_000.0 / 300.0;
        assert!((hand - 56.297_340).abs() < 1e-5);
        let n = critical_pedestrians(&mode, 144.0, 300.0);
        assert!((n / hand - 1.0).abs() < 1e-12, "{n} vs {hand}");
        // two half-waves: ∫φ² is still L/2, so the same N_L
        let two = lateral(ModeShape::Sine { half_waves: 2 });
        assert!((critical_pedestrians(&two, 144.0, 300.0) / hand - 1.0).abs() < 1e-12);
    }

    #[test]
    fn critical_damping_by_hand() {
        // sine mode: ξ_L = N·k·(L/2)/(4π·f·M·L) = N·k/(8π·f·M); 100 walkers on
        // the mode above: 100·300/(8π·0.8·120 000) = 30 000/2 412 743.2 = 0.012434
        let mode = lateral(ModeShape::Sine { half_waves: 1 });
        let xi = critical_damping_ratio(&mode, 144.0, 300.0, 100.0);
        assert!((xi - 0.012_434).abs() < 1e-6, "{xi}");
        // and at that damping N_L is exactly the 100 walkers
        let at = Mode {
            damping_ratio: xi,
            ..mode
        };
        assert!((critical_pedestrians(&at, 144.0, 300.0) / 100.0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn sampled_sine_by_its_square_integral() {
        // stations φᵢ = sin(πi/n): the linear interpolant's ∫φ² = h·Σ(a² + ab + b²)/3
        // = (L/6)(2 + cos(π/n)) (Σsin² = n/2, Σ sinᵢ sinᵢ₊₁ = (n/2)cos(π/n)), so
        // N_L = 4πξfML/(k·(L/6)(2 + cos(π/n))) = 24πξfM/(k(2 + cos(π/n))).
        let length = 144.0;
        for n in [20_usize, 200, 1000] {
            let values: Vec<f64> = (0..=n).map(|i| (PI * i as f64 / n as f64).sin()).collect();
            let mode = lateral(ModeShape::sampled_normalised(&values));
            let hand =
                24.0 * PI * 0.007 * 0.8 * 120_000.0 / (300.0 * (2.0 + (PI / n as f64).cos()));
            let ours = critical_pedestrians(&mode, length, 300.0);
            assert!((ours / hand - 1.0).abs() < 1e-9, "n {n}: {ours} vs {hand}");
            // an independent quadrature of φ(x)² (Gauss-Legendre on every segment)
            let square = composite(&mode.shape.kinks_m(length), |x| {
                mode.shape.value(x, length).powi(2)
            });
            let by_quadrature = 4.0 * PI * 0.007 * 0.8 * 120_000.0 * length / (300.0 * square);
            assert!((ours / by_quadrature - 1.0).abs() < 1e-9);
            // and towards the sine's 8πξfM/k as the stations get denser: O(1/n²)
            let sine = 8.0 * PI * 0.007 * 0.8 * 120_000.0 / 300.0;
            assert!((ours / sine - 1.0).abs() < 2.0 / (n * n) as f64);
        }
    }

    #[test]
    fn density_and_stability() {
        // L 144 m, B 4 m: N_L = 56.297 → 0.097738 ped/m²; ρ 0.05 → 28.8 walkers, stable;
        // ρ 0.1 → 57.6 > 56.3, not stable
        let mode = lateral(ModeShape::Sine { half_waves: 1 });
        let bridge = deck_of(144.0, 4.0, &mode);
        let low = assess(&bridge, &mode, 0.05, 300.0);
        assert!((low.critical_density_ped_m2 - 56.297_34 / 576.0).abs() < 1e-7);
        assert!((low.pedestrians - 28.8).abs() < 1e-12);
        assert!(low.stable);
        let high = assess(&bridge, &mode, 0.1, 300.0);
        assert!(!high.stable);
        // k halves: N_L doubles
        let soft = assess(&bridge, &mode, 0.1, 150.0);
        assert!((soft.critical_pedestrians / high.critical_pedestrians - 2.0).abs() < 1e-12);
        assert!(soft.stable);
    }
}
