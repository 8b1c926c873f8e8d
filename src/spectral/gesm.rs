//! The Generalized Equivalent Spectral Model of Ferrarotti & Tubino (2016) as
//! the paper states it: force-per-length psd (Eq 9), coherence (Eq 12) and the
//! modal admittance χ (Eq 14), so that S_F = S_f χ (Eq 13).
//!
//! χ is written through the mode shape's autocorrelation
//! R(r) = ∫₀^{L−r} φ(x) φ(x+r) dx, so χ = 2 ∫₀ᴸ Coh(r) R(r) dr. For sine
//! modes R and the integral are closed forms; for a sampled (piecewise-linear)
//! shape R is a cubic between multiples of the station spacing, exact from
//! lag sums of the stations, and the integral is closed form interval by
//! interval. The numerical double integral of both survives in the tests as
//! the independent reference.

use crate::bridge::ModeShape;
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
/// Closed form for sine modes; for a sampled shape exact for its piecewise-linear
/// interpolant ([`admittance_sampled_m2`]). χ is the
/// variance gain of a force field, so it is held at ≥ 0: for a mode whose
/// ∫φ vanishes (an even number of half-waves) under near-full coherence the
/// exact value is 0 and rounding could otherwise leave −1e-15.
pub fn admittance_m2(shape: &ModeShape, length_m: f64, separation_m: f64, decay_per_m: f64) -> f64 {
    let chi = match shape {
        ModeShape::Sine { half_waves } => {
            admittance_sine_closed_form(*half_waves, length_m, separation_m, decay_per_m)
        }
        ModeShape::Sampled { values } => {
            admittance_sampled_m2(values, length_m, separation_m, decay_per_m)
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

/// The autocorrelation R(r) = ∫₀^{L−r} φ(x) φ(x+r) dx \[m\] of the piecewise-linear
/// interpolant of `values` (equally spaced stations x_i = ih, h = L/n, i = 0…n),
/// as one cubic per lag interval: entry j holds c₀…c₃ with
/// R((j+s)h) = h (c₀ + c₁s + c₂s² + c₃s³) for s ∈ \[0, 1\], j = 0…n−1.
///
/// Derivation. On segment k (x = (k+t)h, t ∈ \[0, 1\], k = 0…n−1) φ = a_k + b_k t with
/// a_k = φ_k and b_k = φ_{k+1} − φ_k; φ = 0 off the deck, so segments outside
/// 0…n−1 are zero. For r = (j+s)h the point x + r = (k+j+t+s)h lies on segment
/// k+j at local coordinate t+s when t < 1−s, and on segment k+j+1 at t+s−1 otherwise:
///
/// R/h = Σ_k ∫₀^{1−s} (a_k + b_k t)(a_{k+j} + b_{k+j}(t+s)) dt
///     + Σ_k ∫_{1−s}^1 (a_k + b_k t)(a_{k+j+1} + b_{k+j+1}(t+s−1)) dt.
///
/// With the discrete lag sums P^{uv}_m = Σ_k u_k v_{k+m} (u, v ∈ {a, b}; zero for
/// m ≥ n) and u = 1 − s, the first sum is
/// (P^{aa}_j + s P^{ab}_j) u + (P^{ab}_j + P^{ba}_j + s P^{bb}_j) u²/2 + P^{bb}_j u³/3
/// and the second, with τ = t − (1−s) ∈ \[0, s\] and A_k = a_k + b_k(1−s),
/// (P^{aa}_{j+1} + u P^{ba}_{j+1}) s + (P^{ab}_{j+1} + u P^{bb}_{j+1} + P^{ba}_{j+1}) s²/2
/// + P^{bb}_{j+1} s³/3. Expanded in powers of s (P at lag j, Q at lag j+1):
///
/// c₀ = P^{aa} + (P^{ab} + P^{ba})/2 + P^{bb}/3  (= R(jh)/h, exact from the stations)
/// c₁ = −P^{aa} − P^{ba} − P^{bb}/2 + Q^{aa} + Q^{ba}
/// c₂ = (P^{ba} − P^{ab})/2 + (Q^{ab} − Q^{ba} + Q^{bb})/2
/// c₃ = P^{bb}/6 − Q^{bb}/6
///
/// so the cubic on \[jh, (j+1)h\] ends at c₀ of lag j+1 (R is continuous). The
/// lag sums cost O(n²) multiply-adds (10⁶ for 1 001 stations).
pub fn sampled_autocorrelation_cubics(values: &[f64]) -> Vec<[f64; 4]> {
    let n = values.len().saturating_sub(1);
    let a = &values[..n];
    let b: Vec<f64> = values.windows(2).map(|w| w[1] - w[0]).collect();
    // lag sums P^{aa}, P^{ab}, P^{ba}, P^{bb} for lags 0…n (lag n is zero)
    let mut lags = vec![[0.0_f64; 4]; n + 1];
    for (m, lag) in lags.iter_mut().enumerate().take(n) {
        *lag = lag_sums(&a[..n - m], &b[..n - m], &a[m..], &b[m..]);
    }
    lags.windows(2)
        .map(|w| {
            let [paa, pab, pba, pbb] = w[0];
            let [qaa, qab, qba, qbb] = w[1];
            [
                paa + 0.5 * (pab + pba) + pbb / 3.0,
                -paa - pba - 0.5 * pbb + qaa + qba,
                0.5 * (pba - pab) + 0.5 * (qab - qba + qbb),
                (pbb - qbb) / 6.0,
            ]
        })
        .collect()
}

/// Σ_k u_k v_k over the four pairs (a, a), (a, b), (b, a), (b, b) of the
/// leading (`a0`, `b0`) and lagged (`am`, `bm`) segment coefficients, with
/// eight independent partial sums per pair so that the loop vectorises.
fn lag_sums(a0: &[f64], b0: &[f64], am: &[f64], bm: &[f64]) -> [f64; 4] {
    const W: usize = 8;
    let len = a0.len();
    let mut acc = [[0.0_f64; W]; 4];
    let chunks = len / W;
    for c in 0..chunks {
        let r = c * W..c * W + W;
        let (x, y, p, q) = (&a0[r.clone()], &b0[r.clone()], &am[r.clone()], &bm[r]);
        for l in 0..W {
            acc[0][l] += x[l] * p[l];
            acc[1][l] += x[l] * q[l];
            acc[2][l] += y[l] * p[l];
            acc[3][l] += y[l] * q[l];
        }
    }
    let mut out = acc.map(|lanes| lanes.iter().sum::<f64>());
    for k in chunks * W..len {
        out[0] += a0[k] * am[k];
        out[1] += a0[k] * bm[k];
        out[2] += b0[k] * am[k];
        out[3] += b0[k] * bm[k];
    }
    out
}

/// ∫₀¹ e^{−z t} t^k dt [-] for k = 0…3 and z ≥ 0 (z may be +∞). Below z = 1 by
/// its power series Σ (−z)ᵐ / (m! (m+k+1)), which has no cancellation; above,
/// by the upward recurrence m_k = (k m_{k−1} − e^{−z})/z from m₀ = −expm1(−z)/z,
/// whose error grows at most by k/z ≤ 3 a step.
fn exp_moments_unit(z: f64) -> [f64; 4] {
    if z < 1.0 {
        let mut out = [0.0; 4];
        let mut term = 1.0; // (−z)ᵐ / m!
        for m in 0..40 {
            for (k, o) in out.iter_mut().enumerate() {
                *o += term / (m + k + 1) as f64;
            }
            term *= -z / (m + 1) as f64;
            if term.abs() < 1e-18 {
                break;
            }
        }
        out
    } else if z.is_infinite() {
        [0.0; 4]
    } else {
        let e = (-z).exp();
        let m0 = -(-z).exp_m1() / z;
        let m1 = (m0 - e) / z;
        let m2 = (2.0 * m1 - e) / z;
        let m3 = (3.0 * m2 - e) / z;
        [m0, m1, m2, m3]
    }
}

/// ∫_{s₀}^{1} e^{−κ(s−s₀)} p(s) ds [-] for the cubic p = c₀ + c₁s + c₂s² + c₃s³:
/// p shifted to s₀ (its Taylor coefficients there) against the moments
/// ∫₀^w e^{−κτ} τᵏ dτ = w^{k+1} m_k(κw), w = 1 − s₀.
fn exp_weighted_cubic_integral(c: &[f64; 4], s0: f64, kappa: f64) -> f64 {
    let w = 1.0 - s0;
    if w <= 0.0 {
        return 0.0;
    }
    let q = [
        c[0] + s0 * (c[1] + s0 * (c[2] + s0 * c[3])),
        c[1] + s0 * (2.0 * c[2] + 3.0 * s0 * c[3]),
        c[2] + 3.0 * s0 * c[3],
        c[3],
    ];
    let m = exp_moments_unit(kappa * w);
    w * (q[0] * m[0] + w * (q[1] * m[1] + w * (q[2] * m[2] + w * q[3] * m[3])))
}

/// Eq 14 for a sampled shape, exact for its piecewise-linear interpolant:
/// χ = 2 ∫₀ᴸ Coh(r) R(r) dr \[m²\] with R the cubics of
/// [`sampled_autocorrelation_cubics`] and Coh of Eq 12 (1 below ε = `separation_m`
/// \[m\], e^{−C(r−ε)} beyond, C = `decay_per_m` \[1/m\]). On lag interval j,
/// r = (j+s)h and dr = h ds, so χ = 2h² Σ_j ∫₀¹ Coh((j+s)h) p_j(s) ds: the
/// near part (s < ε/h − j) is a polynomial integral, the tail one
/// `exp_weighted_cubic_integral` scaled by e^{−C(r₀−ε)} at its start r₀.
/// C = 0 gives (∫φ dx)², C = +∞ the integral over |x − x'| < ε.
pub fn admittance_sampled_m2(
    values: &[f64],
    length_m: f64,
    separation_m: f64,
    decay_per_m: f64,
) -> f64 {
    let n = values.len().saturating_sub(1);
    if n == 0 {
        return 0.0;
    }
    let h = length_m / n as f64;
    let cubics = sampled_autocorrelation_cubics(values);
    let eps_in_steps = separation_m / h;
    let kappa = decay_per_m * h;
    let mut sum = 0.0;
    for (j, c) in cubics.iter().enumerate() {
        let near_end = (eps_in_steps - j as f64).clamp(0.0, 1.0);
        if near_end > 0.0 {
            let s = near_end;
            sum += s * (c[0] + s * (c[1] / 2.0 + s * (c[2] / 3.0 + s * c[3] / 4.0)));
        }
        if near_end < 1.0 {
            // the tail starts at r₀ = (j + near_end) h ≥ ε
            let offset_m = (j as f64 - eps_in_steps) * h;
            let scale = if offset_m > 0.0 {
                (-decay_per_m * offset_m).exp()
            } else {
                1.0
            };
            if scale == 0.0 {
                break;
            }
            sum += scale * exp_weighted_cubic_integral(c, near_end, kappa);
        }
    }
    2.0 * h * h * sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::quadrature;

    /// R(r) = ∫₀^{L−r} φ(x) φ(x+r) dx \[m\] by composite Gauss–Legendre, with panel
    /// edges at the shape's kinks (and the kinks shifted by r) so that a sampled
    /// shape is integrated exactly.
    fn shape_autocorrelation_m(shape: &ModeShape, length_m: f64, r_m: f64) -> f64 {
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

    /// The reference implementation of Eq 14 for the tests: numerical double integration, χ = 2 ∫₀ᴸ Coh(r) R(r) dr, for any
    /// shape. The outer integral is split at ε and at the kinks of R, and the tail
    /// stops where the coherence falls below e⁻⁴⁰.
    fn admittance_numerical(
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

    /// A sampled shape from `f` at `stations` equal stations on \[0, `length`\].
    fn sampled(stations: usize, length: f64, f: impl Fn(f64) -> f64) -> ModeShape {
        let n = (stations - 1) as f64;
        ModeShape::Sampled {
            values: (0..stations).map(|i| f(length * i as f64 / n)).collect(),
        }
    }

    /// A reproducible random piecewise-linear shape (values in [−1, 1]).
    fn random_shape(stations: usize, seed: u64) -> ModeShape {
        let mut state = seed;
        let values = (0..stations)
            .map(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            })
            .collect();
        ModeShape::Sampled { values }
    }

    /// First mode of a continuous beam of two equal spans L/2 (simply supported
    /// at 0, L/2, L): each span bends as a half-wave of opposite sign,
    /// φ = sin(2πx/L), the support's curvature being zero.
    fn two_span_first_mode(stations: usize) -> ModeShape {
        let span = L / 2.0;
        sampled(stations, L, |x| {
            if x <= span {
                (PI * x / span).sin()
            } else {
                -(PI * (x - span) / span).sin()
            }
        })
    }

    fn values(shape: &ModeShape) -> &[f64] {
        match shape {
            ModeShape::Sampled { values } => values,
            ModeShape::Sine { .. } => unreachable!("sampled shapes only"),
        }
    }

    /// (∫φ dx)² of the piecewise-linear interpolant, by the trapezoid rule (exact).
    fn integral_squared(shape: &ModeShape) -> f64 {
        let v = values(shape);
        let h = L / (v.len() - 1) as f64;
        let integral: f64 = v.windows(2).map(|w| 0.5 * (w[0] + w[1]) * h).sum();
        integral * integral
    }

    #[test]
    fn sampled_autocorrelation_cubics_match_reference_integral() {
        for shape in [random_shape(17, 3), two_span_first_mode(41)] {
            let v = values(&shape);
            let h = L / (v.len() - 1) as f64;
            for (j, c) in sampled_autocorrelation_cubics(v).iter().enumerate() {
                for s in [0.0, 0.13, 0.5, 0.87, 1.0] {
                    let r = (j as f64 + s) * h;
                    let cubic = h * (c[0] + s * (c[1] + s * (c[2] + s * c[3])));
                    let reference = shape_autocorrelation_m(&shape, L, r);
                    assert!(
                        (cubic - reference).abs() < 1e-12 * L,
                        "j={j} s={s}: {cubic} vs {reference}"
                    );
                }
            }
        }
    }

    #[test]
    fn unit_exponential_moments_match_quadrature() {
        // both branches and the switch at z = 1, against 40-panel Gauss–Legendre
        for z in [
            0.0, 1e-12, 1e-6, 1e-3, 0.3, 0.999_999, 1.0, 1.000_001, 4.0, 60.0,
        ] {
            let m = exp_moments_unit(z);
            for (k, mk) in m.iter().enumerate() {
                let q = quadrature::uniform(0.0, 1.0, 40, |t| (-z * t).exp() * t.powi(k as i32));
                assert!(
                    (mk - q).abs() <= 1e-14 * q.abs().max(1e-300),
                    "z={z} k={k}: {mk} vs {q}"
                );
            }
        }
        // z → ∞: m_k → k!/z^{k+1} (the e^{−z} terms are below 1e-4000)
        let z = 1e4;
        for (k, mk) in exp_moments_unit(z).iter().enumerate() {
            let factorial = [1.0, 1.0, 2.0, 6.0][k];
            let limit = factorial / z.powi(k as i32 + 1);
            assert!(
                (mk - limit).abs() <= 1e-14 * limit,
                "k={k}: {mk} vs {limit}"
            );
        }
        assert_eq!(exp_moments_unit(f64::INFINITY), [0.0; 4]);
    }

    #[test]
    fn exact_sampled_admittance_agrees_with_numerical_double_integral() {
        // The reference integrates every kink-to-kink panel of R with 10-point
        // Gauss–Legendre: exact for R (piecewise cubic) and, with ≥ 64 panels over
        // the coherence's 40 decay lengths, accurate to ~1e-14 for e^{−C r}·R.
        // Tolerance 1e-9 relative, plus 1e-12 (∫|φ|)² for the χ that vanish
        // (an antisymmetric shape under full coherence).
        let shapes = [
            ("sine, 21 stations", sampled(21, L, |x| (PI * x / L).sin())),
            (
                "sine, 101 stations",
                sampled(101, L, |x| (PI * x / L).sin()),
            ),
            ("two-span first mode, 41 stations", two_span_first_mode(41)),
            ("random, 33 stations", random_shape(33, 7)),
        ];
        for (name, shape) in &shapes {
            let scale = shape.abs_integral_m(L).powi(2);
            for eps in [0.7, EPS, 37.3, L, 75.0] {
                for c in [
                    0.0,
                    1e-9,
                    1.27e-3,
                    0.05,
                    1.0,
                    10.93,
                    200.0,
                    1e6,
                    f64::INFINITY,
                ] {
                    let exact = admittance_sampled_m2(values(shape), L, eps, c);
                    let numerical = admittance_numerical(shape, L, eps, c);
                    assert!(
                        (exact - numerical).abs() <= 1e-9 * numerical.abs() + 1e-12 * scale,
                        "{name} ε={eps} C={c}: {exact} vs {numerical}"
                    );
                }
            }
        }
    }

    #[test]
    fn exact_sampled_admittance_limits() {
        for shape in [random_shape(33, 11), two_span_first_mode(41)] {
            let v = values(&shape);
            let full = integral_squared(&shape);
            let scale = shape.abs_integral_m(L).powi(2);
            // C → 0 and ε ≥ L: (∫φ)²
            for (eps, c) in [(EPS, 0.0), (EPS, 1e-15), (L, 5.0), (2.0 * L, 1e9)] {
                let chi = admittance_sampled_m2(v, L, eps, c);
                assert!(
                    (chi - full).abs() <= 1e-12 * scale,
                    "ε={eps} C={c}: {chi} vs {full}"
                );
            }
            // C → ∞: ∫∫ over |x − x'| < ε, the reference with the coherence an indicator
            let band_edges: Vec<f64> = {
                let mut e = shape.kinks_m(L);
                e.retain(|&k| k < EPS);
                e.push(EPS);
                e
            };
            let band_exact =
                2.0 * quadrature::composite(&band_edges, |r| shape_autocorrelation_m(&shape, L, r));
            for c in [1e12, f64::INFINITY] {
                let chi = admittance_sampled_m2(v, L, EPS, c);
                assert!(
                    (chi - band_exact).abs() <= 1e-9 * band_exact.abs(),
                    "C={c}: {chi} vs {band_exact}"
                );
            }
        }
    }

    #[test]
    fn sampled_sine_converges_to_closed_form() {
        // linear interpolation errs by O(h²): the error falls 4× per halving of h
        let c = 10.93;
        let closed = admittance_sine_closed_form(1, L, EPS, c);
        let error = |stations: usize| {
            let shape = sampled(stations, L, |x| (PI * x / L).sin());
            (admittance_m2(&shape, L, EPS, c) - closed).abs() / closed
        };
        let (e251, e501, e1001) = (error(251), error(501), error(1001));
        assert!(e1001 < 1e-5, "{e1001}");
        for ratio in [e251 / e501, e501 / e1001] {
            assert!((ratio - 4.0).abs() < 0.1, "{e251} {e501} {e1001}");
        }
    }
}
