//! The time-domain Monte Carlo with a tuned mass damper against the 2-DOF
//! spectral prediction (issue 20, "Must show"), as the single-mode
//! validation does it (`tests/timedomain_validation.rs`): unrestricted
//! traffic on the paper's two bridges as two modes of one deck (De Gasperi
//! 2.17 Hz, 51 000 kg; the ideal footbridge 1.65 Hz, 151 000 kg; L 60 m,
//! B 2.7 m, ξ 0.005), each with a Den Hartog damper of μ 0.02 — the first at
//! mid-span, the second at x = 24 m (φ = sin 0.4π = 0.951, so μ_eff 0.0181
//! and a stroke scaled by φ) — at ρ 0.3 (49 pedestrians, cheap).
//!
//! The simulated acceleration is then the 2-DOF system's (the modal equation
//! is the exact 2-DOF step); Eq 19 with the 2-DOF |H_a|² predicts its
//! ensemble σ. Tolerance as in the single-mode validation: four standard
//! errors of the runs' σ (reported by the simulation from the runs'
//! variances) plus the known bias of the unrestricted model at ρ 0.3 on De
//! Gasperi (+1.4 % without a damper: 49 pedestrians for 48.6 and its
//! constant-speed traffic).

use footbridge_crowd::simulate::{parse_simulate_json, simulate};

const INPUT: &str = r#"{ "bridge": { "length_m": 60, "width_m": 2.7, "modes": [
    { "frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005,
      "tmd": {"mass_ratio": 0.02, "position_m": 30, "tuning": "den_hartog"} },
    { "frequency_hz": 1.65, "modal_mass_kg": 151000, "damping_ratio": 0.005,
      "tmd": {"mass_ratio": 0.02, "position_m": 24, "tuning": "den_hartog"} } ] },
  "densities_ped_m2": [0.3],
  "traffic": { "model": "unrestricted" }, "runs": 30, "seed": 1, "duration_s": 600 }"#;

#[test]
fn simulated_sigma_with_the_damper_is_the_2dof_eq_19() {
    let input = parse_simulate_json(INPUT).expect("valid input");
    let report = simulate(&input, |_| {}).expect("unrestricted runs");
    let value = serde_json::to_value(&report).unwrap();
    for (m, mode) in value["modes"].as_array().unwrap().iter().enumerate() {
        let tmd = &mode["tmd"];
        assert!(
            tmd["frequency_hz"].is_number(),
            "mode {m} reports its damper"
        );
        let result = &mode["results"][0];
        let sim = result["acceleration"]["sigma_rms_m_s2"].as_f64().unwrap();
        let se = result["acceleration"]["sigma_rms_standard_error_m_s2"]
            .as_f64()
            .unwrap();
        let spectral = result["mgesm"]["with_tmd"]["sigma_m_s2"].as_f64().unwrap();
        let bare = result["mgesm"]["sigma_m_s2"].as_f64().unwrap();
        let tolerance = 4.0 * se / spectral + 0.015;
        assert!(
            (sim / spectral - 1.0).abs() < tolerance,
            "mode {m}: simulated {sim} ± {se} against 2-DOF {spectral} (bare {bare})"
        );
        // the damper matters on the ideal bridge (bare σ 2.6 times larger), so
        // agreement there is not the bare mode's by accident
        if m == 1 {
            assert!(bare > 2.0 * spectral);
        }
        // the calibrated M-GESM with the damper (the simulated step frequencies'
        // fit and histogram through the 2-DOF |H_a|²) predicts the same σ
        let calibrated = &result["calibrated_mgesm"];
        for variant in ["gaussian", "histogram"] {
            let damped = calibrated["with_tmd"][variant]["sigma_m_s2"]
                .as_f64()
                .unwrap();
            let undamped = calibrated[variant]["sigma_m_s2"].as_f64().unwrap();
            assert!(
                (sim / damped - 1.0).abs() < tolerance,
                "mode {m}: simulated {sim} ± {se} against calibrated {variant} {damped}"
            );
            // on the ideal bridge the damper lowers it (on De Gasperi at ρ 0.3 the
            // resonance is in the pdf's tail, and the lower of the damper's two
            // peaks lies nearer the crowd's mean step: σ may rise)
            if m == 1 {
                assert!(undamped > 2.0 * damped, "{variant}: {damped} vs {undamped}");
            }
        }
        // the stroke's rms against its 2-DOF integral: the simulation reports
        // no standard error for it; its run-to-run scatter is the response's,
        // so the same four standard errors and bias, doubled, bound it
        let stroke = &result["tmd_stroke"];
        let (rms, predicted) = (
            stroke["rms_m"].as_f64().unwrap(),
            stroke["spectral_rms_m"].as_f64().unwrap(),
        );
        assert!(
            (rms / predicted - 1.0).abs() < 2.0 * tolerance,
            "mode {m}: stroke {rms} against {predicted}"
        );
    }
}

/// The same two modes with the crowd's mass included: at ρ 0.3 the crowd
/// adds ΔM = ρ·B·m_p·L/2 = 0.3·2.7·70·30 = 1701 kg to each sine mode, so De
/// Gasperi's mode falls to 2.17·√(51000/52701) = 2.13470 Hz and the ideal
/// footbridge's to 1.65·√(151000/152701) = 1.64080 Hz. The runs integrate
/// the loaded modes: their σ is the loaded 2-DOF Eq 19 within the tolerance
/// above, and that prediction differs from the empty deck's by more than
/// the tolerance on at least one mode, so the agreement is not the empty
/// mode's by accident.
#[test]
fn simulated_sigma_with_the_crowd_s_mass_is_the_loaded_mode_s() {
    let text = INPUT.replace(
        r#""densities_ped_m2": [0.3],"#,
        r#""densities_ped_m2": [0.3], "pedestrian_mass": "include","#,
    );
    let input = parse_simulate_json(&text).expect("pedestrian mass is simulated");
    let report = simulate(&input, |_| {}).expect("unrestricted runs");
    let value = serde_json::to_value(&report).unwrap();
    let empty = simulate(&parse_simulate_json(INPUT).unwrap(), |_| {}).unwrap();
    let empty = serde_json::to_value(&empty).unwrap();
    let loaded_hz = [
        2.17 * (51000.0_f64 / 52701.0).sqrt(),
        1.65 * (151000.0_f64 / 152701.0).sqrt(),
    ];
    let mut distinguished = false;
    for (m, mode) in value["modes"].as_array().unwrap().iter().enumerate() {
        let result = &mode["results"][0];
        assert_eq!(result["pedestrian_mass_included"], true);
        assert!((result["pedestrian_modal_mass_kg"].as_f64().unwrap() - 1701.0).abs() < 1e-9);
        assert!((result["loaded_frequency_hz"].as_f64().unwrap() - loaded_hz[m]).abs() < 1e-5);
        let sim = result["acceleration"]["sigma_rms_m_s2"].as_f64().unwrap();
        let se = result["acceleration"]["sigma_rms_standard_error_m_s2"]
            .as_f64()
            .unwrap();
        let spectral = result["mgesm"]["with_tmd"]["sigma_m_s2"].as_f64().unwrap();
        let tolerance = 4.0 * se / spectral + 0.015;
        assert!(
            (sim / spectral - 1.0).abs() < tolerance,
            "mode {m}: simulated {sim} ± {se} against the loaded 2-DOF {spectral}"
        );
        let unloaded = empty["modes"][m]["results"][0]["mgesm"]["with_tmd"]["sigma_m_s2"]
            .as_f64()
            .unwrap();
        distinguished |= (spectral / unloaded - 1.0).abs() > tolerance;
    }
    assert!(
        distinguished,
        "the crowd's mass changes a prediction by more than the tolerance"
    );
}
