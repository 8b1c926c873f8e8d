//! The paper's stated results (Sections 4.1-4.2, Figures 9 and 11) and the
//! design notes' check value, through the public `assess` entry point.

use crate::common::*;
use footbridge_crowd::guidelines::hivoss::classes::ComfortClass;
use footbridge_crowd::{assess, AssessOptions};

fn a_max(text: &str, method: fn(&footbridge_crowd::report::DensityResult) -> f64) -> Vec<f64> {
    let report = assess(&input(text), AssessOptions::default());
    report.modes[0].results.iter().map(method).collect()
}

fn strictly_decreasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] < w[0])
}

fn strictly_increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

#[test]
fn de_gasperi_mgesm_falls_with_density() {
    // Section 4.1: "M-GESM provide a decreasing trend of maximum dynamic response on increasing density"
    let v = a_max(DE_GASPERI, |r| r.mgesm.as_ref().unwrap().a_max_m_s2);
    assert!(strictly_decreasing(&v), "{v:?}");
}

#[test]
fn ideal_bridge_mgesm_peaks_at_1_1() {
    // Section 4.2: "the dynamic response is maximum for the pedestrian density ρ = 1.1"
    let v = a_max(IDEAL, |r| r.mgesm.as_ref().unwrap().a_max_m_s2);
    let peak = v.iter().cloned().fold(f64::MIN, f64::max);
    assert_eq!(peak, v[2], "{v:?}");
}

#[test]
fn hivoss_sdof_rises_with_density_on_both_bridges() {
    for text in [DE_GASPERI, IDEAL] {
        let with_psi = a_max(text, |r| r.hivoss_sdof.a_max_m_s2);
        let without = a_max(text, |r| r.hivoss_sdof.a_max_without_psi_m_s2);
        assert!(strictly_increasing(&with_psi), "{with_psi:?}");
        assert!(strictly_increasing(&without), "{without:?}");
    }
}

#[test]
fn gesm_exceeds_mgesm_at_high_density_on_ideal_bridge() {
    let report = assess(&input(IDEAL), AssessOptions::default());
    let last = report.modes[0].results.last().unwrap();
    assert!(last.gesm.as_ref().unwrap().a_max_m_s2 > last.mgesm.as_ref().unwrap().a_max_m_s2);
}

#[test]
fn hivoss_sdof_overestimates_mgesm_on_de_gasperi() {
    // Section 4.1: "accelerations are greatly overestimated" by the SDOF method
    let report = assess(&input(DE_GASPERI), AssessOptions::default());
    for r in &report.modes[0].results {
        assert!(r.hivoss_sdof.a_max_m_s2 > 3.0 * r.mgesm.as_ref().unwrap().a_max_m_s2);
    }
}

#[test]
fn response_spectra_check_value() {
    // docs/design-readings.md reading 8: ideal footbridge at ρ = 0.3 gives a_max ≈ 0.525 m/s²
    let report = assess(&input(IDEAL), AssessOptions::default());
    let rs = report.modes[0].results[0].hivoss_rs.as_ref().unwrap();
    assert!((rs.a_max_m_s2 - 0.525).abs() < 1e-3, "{}", rs.a_max_m_s2);
    assert_eq!(rs.comfort_class, ComfortClass::CL2);
}

#[test]
fn hivoss_sdof_hand_calculation_de_gasperi() {
    // Np = 48.6; N′ = 10.8√(0.005·48.6)/162 = 0.0328633; ψ(2.17) = 0.65;
    // a = 280·N′·2.7·(120/π)/(2·0.005·51000) = 1.860780 without ψ, 1.209507 with ψ
    let report = assess(&input(DE_GASPERI), AssessOptions::default());
    let r = &report.modes[0].results[0];
    assert!((r.pedestrians - 48.6).abs() < 1e-12);
    assert!((r.hivoss_sdof.equivalent_pedestrians_per_m2 - 0.0328633).abs() < 1e-6);
    assert!((r.hivoss_sdof.psi - 0.65).abs() < 1e-12);
    assert!((r.hivoss_sdof.a_max_without_psi_m_s2 - 1.860780).abs() < 1e-5);
    assert!((r.hivoss_sdof.a_max_m_s2 - 1.209507).abs() < 1e-5);
    assert_eq!(r.hivoss_sdof.comfort_class, ComfortClass::CL3);
}

#[test]
fn mgesm_uses_table4_for_the_deck_width() {
    let report = assess(&input(DE_GASPERI), AssessOptions::default());
    let means: Vec<f64> = report.modes[0]
        .results
        .iter()
        .map(|r| r.mgesm.as_ref().unwrap().mean_step_hz)
        .collect();
    assert_eq!(means, vec![1.7894, 1.6732, 1.5822, 1.4831]);
    // Eq 15 variance (αG)²Np/4 = 78400·48.6/4 = 952 560 N²
    assert!(
        (report.modes[0].results[0]
            .mgesm
            .as_ref()
            .unwrap()
            .modal_force_variance_n2
            - 952_560.0)
            .abs()
            < 1e-6
    );
}

#[test]
fn gesm_mean_step_from_eq10_and_eq11() {
    // ρ = 0.3: v_m = 1.336738 m/s, n_m = 1.911532 Hz (hand values in pedestrian.rs)
    let report = assess(&input(DE_GASPERI), AssessOptions::default());
    let g = report.modes[0].results[0].gesm.as_ref().unwrap();
    assert!((g.mean_step_hz - 1.911532).abs() < 2e-5);
    assert_eq!(g.std_step_hz, 0.18);
}

#[test]
fn sampled_sine_agrees_with_analytic_sine() {
    // 201 stations of sin(πx/L) reproduce the sine mode to discretisation accuracy
    let samples: Vec<String> = (0..=200)
        .map(|i| format!("{}", (std::f64::consts::PI * i as f64 / 200.0).sin()))
        .collect();
    let sampled = format!(
        r#"{{"bridge": {{"length_m": 60, "width_m": 2.7, "modes": [
        {{"frequency_hz": 1.65, "modal_mass_kg": 151000, "damping_ratio": 0.005,
          "shape": {{"samples": [{}]}}}}]}}}}"#,
        samples.join(",")
    );
    let a = assess(&input(IDEAL), AssessOptions::default());
    let b = assess(&input(&sampled), AssessOptions::default());
    for (x, y) in a.modes[0].results.iter().zip(&b.modes[0].results) {
        for (p, q) in [
            (
                x.gesm.as_ref().unwrap().a_max_m_s2,
                y.gesm.as_ref().unwrap().a_max_m_s2,
            ),
            (
                x.mgesm.as_ref().unwrap().a_max_m_s2,
                y.mgesm.as_ref().unwrap().a_max_m_s2,
            ),
            (x.hivoss_sdof.a_max_m_s2, y.hivoss_sdof.a_max_m_s2),
            (
                x.gesm.as_ref().unwrap().admittance_m2,
                y.gesm.as_ref().unwrap().admittance_m2,
            ),
        ] {
            assert!((p / q - 1.0).abs() < 1e-3, "{p} vs {q}");
        }
    }
}

#[test]
fn traffic_classes_give_hivoss_densities() {
    let text = one_mode(
        1.65,
        151000.0,
        r#", "traffic_classes": ["TC1", "TC2", "TC3", "TC4", "TC5"]"#,
    );
    let report = assess(&input(&text), AssessOptions::default());
    let d: Vec<f64> = report.modes[0]
        .results
        .iter()
        .map(|r| r.density_ped_m2)
        .collect();
    // TC1 = 15 pedestrians on 162 m²
    assert!((d[0] - 15.0 / 162.0).abs() < 1e-12);
    assert_eq!(&d[1..], &[0.2, 0.5, 1.0, 1.5]);
    assert!((report.modes[0].results[0].pedestrians - 15.0).abs() < 1e-9);
}

#[test]
fn clamping_outside_table4_warns() {
    let text = one_mode(1.65, 151000.0, r#", "densities_ped_m2": [2.0]"#);
    let report = assess(&input(&text), AssessOptions::default());
    assert!(report.warnings.iter().any(|w| w.contains("Table 4")));
    assert!(report.warnings.iter().any(|w| w.contains("Table 1")));
}

#[test]
fn two_half_wave_mode_has_no_full_coherence_gain() {
    // For an antisymmetric mode ∫φ = 0, so as C → 0 χ → 0: GESM at very high density
    // (C tiny) must give a much smaller χ than the one-half-wave mode at the same density.
    let one = assess(
        &input(&one_mode(1.65, 151000.0, r#", "densities_ped_m2": [2.5]"#)),
        AssessOptions::default(),
    );
    let text = r#"{"bridge": {"length_m": 60, "width_m": 2.7, "modes": [
        {"frequency_hz": 1.65, "modal_mass_kg": 151000, "damping_ratio": 0.005,
         "shape": {"sine_half_waves": 2}}]}, "densities_ped_m2": [2.5]}"#;
    let two = assess(&input(text), AssessOptions::default());
    assert!(
        two.modes[0].results[0].gesm.as_ref().unwrap().admittance_m2
            < 0.2 * one.modes[0].results[0].gesm.as_ref().unwrap().admittance_m2
    );
}
