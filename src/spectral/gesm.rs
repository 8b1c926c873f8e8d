//! The Generalized Equivalent Spectral Model of Ferrarotti & Tubino (2016) as
//! the paper states it: force-per-length psd (Eq 9), coherence (Eq 12) and the
//! modal admittance χ (Eq 14), so that S_F = S_f χ (Eq 13).
//!
//! χ is written through the mode shape's autocorrelation
//! R(r) = ∫₀^{L−r} φ(x) φ(x+r) dx, so χ = 2 ∫₀ᴸ Coh(r) R(r) dr. For sine
//! modes R and the integral are closed forms; other shapes use a numerical
//! double integral.

use crate::bridge::ModeShape;
use crate::numeric::quadrature;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Step-frequency standard deviation of the original GESM \[Hz\].
pub const GESM_STEP_STD_HZ: f64 = 0.18;
/// Coherence decay coefficients of Eq 12: C = exp(C₁ n_m + C₂) [1/m].
const DECAY_C1: f64 = 22.7;
const DECAY_C2: f64 = -41.0;

/// Exponential decay coefficient C of Eq 12 [1/m] at mean step frequency `mean_step_hz`.
pub fn coherence_decay_per_m(mean_step_hz: f64) -> f64 {
    (DECAY_C1 * mean_step_hz + DECAY_C2).exp()
}

/// Eq 12: coherence of the force per unit length at separation `r_m` \[m\]:
/// 1 within the separation distance ε, exp[−C(r − ε)] beyond.
pub fn coherence(r_m: f64, separation_m: f64, decay_per_m: f64) -> f64 {
    if r_m < separation_m {
        1.0
    } else {
        (-decay_per_m * (r_m - separation_m)).exp()
    }
}

/// The constant factor of Eq 9 that multiplies p_N(n): (αG)² Np / (4 εL) [N²/m²].
pub fn force_per_length_psd_scale(
    force_amplitude_n: f64,
    pedestrians: f64,
    separation_m: f64,
    length_m: f64,
) -> f64 {
    force_amplitude_n * force_amplitude_n * pedestrians / (4.0 * separation_m * length_m)
}

/// Eq 14: admittance χ \[m²\] of `shape` on a span `length_m` for coherence Eq 12.
/// Closed form for sine modes, numerical double integral otherwise. χ is the
/// variance gain of a force field, so it is held at ≥ 0: for a mode whose
/// ∫φ vanishes (an even number of half-waves) under near-full coherence the
/// exact value is 0 and rounding could otherwise leave −1e-15.
pub fn admittance_m2(shape: &ModeShape, length_m: f64, separation_m: f64, decay_per_m: f64) -> f64 {
    let chi = match shape {
        ModeShape::Sine { half_waves } => {
            admittance_sine_closed_form(*half_waves, length_m, separation_m, decay_per_m)
        }
        ModeShape::Sampled { .. } => {
            admittance_numerical(shape, length_m, separation_m, decay_per_m)
        }
    };
    chi.max(0.0)
}

/// ∫₀ᵁ e^{su} du and ∫₀ᵁ u e^{su} du for complex s ≠ 0.
fn exp_moments(s: Complex64, upper: f64) -> (Complex64, Complex64) {
    let e = (s * upper).exp();
    let zeroth = (e - 1.0) / s;
    let first = e * (upper / s - 1.0 / (s * s)) + 1.0 / (s * s);
    (zeroth, first)
}

/// Eq 14 in closed form for φ = sin(kπx/L), whose autocorrelation is
/// R(r) = ½[(L − r) cos(ar) + sin(ar)/a], a = kπ/L. With s = −C + ia:
/// near part 2∫₀^ε R dr and tail 2∫_ε^L e^{−C(r−ε)} R dr are moments of e^{su}.
pub fn admittance_sine_closed_form(
    half_waves: u32,
    length_m: f64,
    separation_m: f64,
    decay_per_m: f64,
) -> f64 {
    let a = f64::from(half_waves) * PI / length_m;
    let near_end = separation_m.min(length_m);
    // near part, C = 0, r from 0 to min(ε, L): (L − r) e^{iar} and e^{iar}/a
    let (i0, j0) = exp_moments(Complex64::new(0.0, a), near_end);
    let near = (i0 * length_m - j0).re + i0.im / a;
    if separation_m >= length_m {
        return near;
    }
    // tail, u = r − ε from 0 to L − ε, phase e^{iaε} factored out
    let tail_len = length_m - separation_m;
    let (i1, j1) = exp_moments(Complex64::new(-decay_per_m, a), tail_len);
    let phase = Complex64::from_polar(1.0, a * separation_m);
    let tail = (phase * (i1 * tail_len - j1)).re + (phase * i1).im / a;
    near + tail
}

/// R(r) = ∫₀^{L−r} φ(x) φ(x+r) dx \[m\] by composite Gauss–Legendre, with panel
/// edges at the shape's kinks (and the kinks shifted by r) so that a sampled
/// shape is integrated exactly.
pub fn shape_autocorrelation_m(shape: &ModeShape, length_m: f64, r_m: f64) -> f64 {
    let upper = length_m - r_m;
    if upper <= 0.0 {
        return 0.0;
    }
    let mut edges: Vec<f64> = match shape {
        ModeShape::Sine { half_waves } => {
            let panels = 8 * *half_waves as usize;
            (0..=panels)
                .map(|i| upper * i as f64 / panels as f64)
                .collect()
        }
        ModeShape::Sampled { .. } => {
            let kinks = shape.kinks_m(length_m);
            let mut e = vec![0.0, upper];
            e.extend(kinks.iter().copied().filter(|&k| k > 0.0 && k < upper));
            e.extend(
                kinks
                    .iter()
                    .map(|k| k - r_m)
                    .filter(|&k| k > 0.0 && k < upper),
            );
            e
        }
    };
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    quadrature::composite(&edges, |x| {
        shape.value(x, length_m) * shape.value(x + r_m, length_m)
    })
}

/// Eq 14 by numerical double integration, χ = 2 ∫₀ᴸ Coh(r) R(r) dr, for any
/// shape. The outer integral is split at ε and at the kinks of R, and the tail
/// stops where the coherence falls below e⁻⁴⁰.
pub fn admittance_numerical(
    shape: &ModeShape,
    length_m: f64,
    separation_m: f64,
    decay_per_m: f64,
) -> f64 {
    let near_end = separation_m.min(length_m);
    let tail_end = if decay_per_m > 0.0 {
        length_m.min(separation_m + 40.0 / decay_per_m)
    } else {
        length_m
    };
    let mut edges: Vec<f64> = (0..=16).map(|i| near_end * i as f64 / 16.0).collect();
    if tail_end > near_end {
        edges.extend((1..=64).map(|i| near_end + (tail_end - near_end) * i as f64 / 64.0));
    }
    edges.extend(
        shape
            .kinks_m(length_m)
            .into_iter()
            .filter(|&k| k > 0.0 && k < tail_end),
    );
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    2.0 * quadrature::composite(&edges, |r| {
        coherence(r, separation_m, decay_per_m) * shape_autocorrelation_m(shape, length_m, r)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: f64 = 60.0;
    const EPS: f64 = 4.0;

    #[test]
    fn sine_autocorrelation_matches_design_closed_form() {
        // R(r) = ½[(L − r) cos(πr/L) + (L/π) sin(πr/L)]
        let shape = ModeShape::Sine { half_waves: 1 };
        for r in [0.0, 3.0, 17.5, 42.0, 59.0] {
            let closed = 0.5 * ((L - r) * (PI * r / L).cos() + L / PI * (PI * r / L).sin());
            assert!((shape_autocorrelation_m(&shape, L, r) - closed).abs() < 1e-10);
        }
    }

    #[test]
    fn closed_form_agrees_with_double_integral() {
        for k in 1..=3 {
            let shape = ModeShape::Sine { half_waves: k };
            for c in [0.0, 1.27e-3, 0.05, 1.0, 10.93, 200.0] {
                let closed = admittance_sine_closed_form(k, L, EPS, c);
                let numerical = admittance_numerical(&shape, L, EPS, c);
                assert!(
                    (closed - numerical).abs() <= 1e-9 * closed.abs().max(1.0),
                    "k={k} C={c}: {closed} vs {numerical}"
                );
            }
        }
    }

    #[test]
    fn antisymmetric_mode_under_full_coherence_is_zero_not_negative() {
        // φ = sin(2πx/L) has ∫φ = 0, so with C → 0 χ = (∫φ)² = 0 exactly
        for c in [0.0, 1e-18, 3.5e-18] {
            let chi = admittance_m2(&ModeShape::Sine { half_waves: 2 }, 47.134, EPS, c);
            assert!((0.0..1e-9).contains(&chi), "{chi}");
        }
    }

    #[test]
    fn full_coherence_limit() {
        // C → 0: χ → (∫φ dx)² = (2L/π)² = 1459.06 m²
        let chi = admittance_sine_closed_form(1, L, EPS, 0.0);
        assert!((chi - (2.0 * L / PI).powi(2)).abs() < 1e-9);
    }

    #[test]
    fn uncorrelated_limit() {
        // C → ∞: χ → 2∫₀^ε R dr. Expanding R(r) = ½[L − (π²/2L) r² + (π²/3L²) r³ + O(r⁴)]:
        // 2∫₀^ε R dr = εL − π²ε³/(6L) + π²ε⁴/(12L²) + O(ε⁵/L³)
        //            = 240 − 1.754596 + 0.058487 = 238.3039 m² (≈ εL = 240 within 1 %)
        let chi = admittance_sine_closed_form(1, L, EPS, 1e9);
        assert!((chi / (EPS * L) - 1.0).abs() < 1e-2, "{chi}");
        assert!((chi - 238.3039).abs() < 0.01, "{chi}");
    }

    #[test]
    fn separation_longer_than_span_gives_full_coherence() {
        let chi = admittance_sine_closed_form(1, 3.0, 4.0, 5.0);
        assert!((chi - (6.0 / PI).powi(2)).abs() < 1e-12);
    }

    #[test]
    fn decay_coefficient_hand_value() {
        // n_m = 1.911532: 22.7·1.911532 − 41 = 2.391776; e^2.391776 = 10.9334
        assert!((coherence_decay_per_m(1.911532) - 10.9334).abs() < 1e-3);
    }
}
