//! Eq 19 checked by an independent integration: adaptive Simpson quadrature,
//! written here, against the core's composite Gauss–Legendre. Both must agree
//! to 1e-6 relative on the paper's bridges and densities, and on awkward cases.

use footbridge_crowd::bridge::{Mode, ModeShape};
use footbridge_crowd::spectral::mgesm::{TABLE4_MEAN_HZ, TABLE4_STD_HZ};
use footbridge_crowd::spectral::response::{acceleration_psd, acceleration_variance_m2_s4};
use footbridge_crowd::spectral::{GaussianStepPdf, ModalForceSpectrum};

#[allow(clippy::too_many_arguments)]
fn simpson(
    f: &dyn Fn(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fm: f64,
    fb: f64,
    whole: f64,
    tol: f64,
    depth: u32,
) -> f64 {
    let m = 0.5 * (a + b);
    let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
    let (flm, frm) = (f(lm), f(rm));
    let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    if depth == 0 || (left + right - whole).abs() <= 15.0 * tol {
        return left + right + (left + right - whole) / 15.0;
    }
    simpson(f, a, m, fa, flm, fm, left, tol / 2.0, depth - 1)
        + simpson(f, m, b, fm, frm, fb, right, tol / 2.0, depth - 1)
}

/// ∫ₐᵇ f by adaptive Simpson on 2000 starting intervals, absolute tolerance `tol`.
fn adaptive_simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    let n = 2000;
    let h = (b - a) / n as f64;
    (0..n)
        .map(|i| {
            let (x0, x1) = (a + h * i as f64, a + h * (i + 1) as f64);
            let (f0, fm, f1) = (f(x0), f(0.5 * (x0 + x1)), f(x1));
            let whole = (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1);
            simpson(f, x0, x1, f0, fm, f1, whole, tol / n as f64, 40)
        })
        .sum()
}

fn mode(frequency_hz: f64, modal_mass_kg: f64, damping_ratio: f64) -> Mode {
    Mode {
        direction: footbridge_crowd::bridge::Direction::Vertical,
        frequency_hz,
        modal_mass_kg,
        damping_ratio,
        shape: ModeShape::Sine { half_waves: 1 },
    }
}

fn check(mode: &Mode, pdf: GaussianStepPdf) {
    let force = ModalForceSpectrum {
        scale_n2: 952_560.0,
        step_pdf: pdf,
    };
    let fast = acceleration_variance_m2_s4(mode, &force);
    let hi = (pdf.mean_hz + 14.0 * pdf.std_hz).max(mode.frequency_hz * 3.0);
    let reference = adaptive_simpson(
        &|n| acceleration_psd(mode, &force, n),
        0.0,
        hi,
        fast * 1e-10,
    );
    assert!(
        (fast / reference - 1.0).abs() < 1e-6,
        "n_j={} μ={} σ={}: {fast} vs {reference}",
        mode.frequency_hz,
        pdf.mean_hz,
        pdf.std_hz
    );
}

#[test]
fn eq19_agrees_with_adaptive_simpson_on_paper_cases() {
    for m in [mode(2.17, 51_000.0, 0.005), mode(1.65, 151_000.0, 0.005)] {
        for (means, stds) in TABLE4_MEAN_HZ.iter().zip(TABLE4_STD_HZ.iter()) {
            for (&mean_hz, &std_hz) in means.iter().zip(stds) {
                check(&m, GaussianStepPdf { mean_hz, std_hz });
            }
        }
        // the original GESM's wide pdf
        check(
            &m,
            GaussianStepPdf {
                mean_hz: 1.9115,
                std_hz: 0.18,
            },
        );
    }
}

#[test]
fn eq19_agrees_on_awkward_cases() {
    // (n_j, M, ξ, mean, std): resonance at the mean with very light and very heavy
    // damping, resonance far above and far below the load, a mean near zero
    let cases = [
        (1.6, 1e5, 0.0005, 1.6, 0.04),
        (1.6, 1e5, 0.2, 1.6, 0.04),
        (8.0, 1e5, 0.01, 1.5, 0.05),
        (0.5, 1e5, 0.01, 1.8, 0.1),
        (1.8, 1e5, 0.005, 0.1, 0.18),
    ];
    for (n_j, mass, xi, mean_hz, std_hz) in cases {
        check(&mode(n_j, mass, xi), GaussianStepPdf { mean_hz, std_hz });
    }
}
