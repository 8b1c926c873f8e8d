//! `footbridge simulate` as a user runs it: the report's fields, progress on
//! stderr, and errors by field with exit status 2.

use crate::common::cli_runner::{error_of, footbridge, report_of};

fn input(extra: &str) -> String {
    format!(
        r#"{{"bridge": {{"length_m": 60, "width_m": 2.7, "modes": [
            {{"frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005}}]}},
          "densities_ped_m2": [0.3, 1.1]{extra}}}"#
    )
}

#[test]
fn prints_every_issue_field_and_progress() {
    let out = footbridge(
        &["simulate", "-"],
        Some(&input(
            r#", "traffic": {"model": "unrestricted"}, "runs": 2, "seed": 1, "duration_s": 60"#,
        )),
    );
    let v = report_of(&out);
    assert_eq!(v["modes"][0]["frequency_hz"], 2.17);
    let results = v["modes"][0]["results"].as_array().unwrap();
    assert_eq!(results.len(), 2);
    let r = &results[1];
    assert_eq!(r["density_ped_m2"], 1.1);
    assert_eq!(r["runs"], 2);
    for path in [
        "/step_frequency/mean_hz",
        "/step_frequency/std_hz",
        "/modal_force_variance_n2",
        "/acceleration/sigma_mean_m_s2",
        "/acceleration/a_max_mean_m_s2",
        "/acceleration/a_max_standard_error_m_s2",
        "/acceleration/a_max_p95_m_s2",
    ] {
        assert!(r.pointer(path).unwrap().as_f64().unwrap() > 0.0, "{path}");
    }
    // two runs a < b: mean (a + b)/2, standard error (sample std / √2) = (b − a)/2,
    // 95th percentile (linear between order statistics) a + 0.95 (b − a),
    // so p95 = mean + 0.9 · standard error
    let acc = &r["acceleration"];
    let (mean, se, p95) = (
        acc["a_max_mean_m_s2"].as_f64().unwrap(),
        acc["a_max_standard_error_m_s2"].as_f64().unwrap(),
        acc["a_max_p95_m_s2"].as_f64().unwrap(),
    );
    assert!((p95 - (mean + 0.9 * se)).abs() < 1e-12, "{p95} {mean} {se}");
    for (psd, values) in [
        ("modal_force_psd", "psd_n2_per_hz"),
        ("acceleration_psd", "psd_m2_s4_per_hz"),
    ] {
        let f = r[psd]["frequency_hz"].as_array().unwrap();
        let s = r[psd][values].as_array().unwrap();
        assert_eq!(f.len(), s.len());
        // bins of 100 Hz / 4096 up to 5 Hz: 205 bins
        assert_eq!(f.len(), 205);
    }
    // one progress line per run: 2 densities × 2 runs
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 4, "{stderr}");
    for line in stderr.lines() {
        let p: serde_json::Value = serde_json::from_str(line).unwrap();
        assert_eq!(p["progress"]["total"], 4);
    }
}

/// Each run draws its own stream and the runs are aggregated in order, so
/// the report does not depend on the number of threads.
#[test]
fn threads_give_the_same_report() {
    let text = input(r#", "runs": 3, "duration_s": 60"#);
    let report = |threads: &str| {
        let out = footbridge(
            &[
                "simulate",
                "-",
                "--quiet",
                "--compact",
                "--threads",
                threads,
            ],
            Some(&text),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    assert_eq!(report("1"), report("3"));
    let out = footbridge(&["simulate", "-", "--threads", "0"], Some(&text));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--threads"));
}

#[test]
fn quiet_and_defaults() {
    let out = footbridge(
        &["simulate", "-", "--quiet", "--compact"],
        Some(&input(r#", "runs": 1, "duration_s": 60"#)),
    );
    assert!(out.stderr.is_empty());
    let v = report_of(&out);
    assert_eq!(v["traffic"], "unrestricted");
    assert_eq!(v["seed"], 1);
    assert_eq!(v["force_step_s"], 0.01);
    // one run: no spread to estimate
    for r in v["modes"][0]["results"].as_array().unwrap() {
        assert_eq!(r["acceleration"]["a_max_standard_error_m_s2"], 0.0);
    }
}

#[test]
fn errors_name_the_field_and_range() {
    let cases = [
        (r#", "runs": 0"#, "runs", "[1, 10000]"),
        (r#", "runs": 2.5"#, "runs", "whole number"),
        (r#", "seed": -1"#, "seed", "[0, "),
        (r#", "duration_s": 10"#, "duration_s", "[60, 3600] s"),
        (r#", "duration_s": "long""#, "duration_s", "number"),
        (
            r#", "traffic": {"model": "swarm"}"#,
            "traffic.model",
            "unrestricted",
        ),
        (
            r#", "traffic": {"model": "crowd", "agents": 3}"#,
            "traffic.agents",
            "unknown",
        ),
        (r#", "traffic": "crowd""#, "traffic", "object"),
        (r#", "unknown_key": 1"#, "unknown_key", "unknown"),
    ];
    for (extra, field, text) in cases {
        let (f, message) = error_of(&footbridge(&["simulate", "-"], Some(&input(extra))));
        assert!(f.contains(field), "{extra}: field {f}");
        assert!(message.contains(text), "{extra}: {message}");
    }
    // the assess input's own validation still applies
    let bad = input("").replace("0.005", "0.5");
    let (f, message) = error_of(&footbridge(&["simulate", "-"], Some(&bad)));
    assert_eq!(f, "bridge.modes[0].damping_ratio");
    assert!(message.contains("[0.0001, 0.2]"));
}

#[test]
fn crowd_model_feeds_the_time_domain() {
    // a short deck (20 m, 200 m starting area) keeps this fast
    let text = r#"{"bridge": {"length_m": 20, "width_m": 2.7, "modes": [
        {"frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005}]},
        "densities_ped_m2": [0.3, 1.5], "traffic": {"model": "crowd"}, "runs": 1}"#;
    let out = footbridge(&["simulate", "-", "--quiet"], Some(text));
    let v = report_of(&out);
    assert_eq!(v["traffic"], "crowd");
    let results = v["modes"][0]["results"].as_array().unwrap();
    let speed = |k: usize| results[k]["crowd"]["speed_mean_m_s"].as_f64().unwrap();
    let density = |k: usize| {
        results[k]["crowd"]["deck_density_mean_ped_m2"]
            .as_f64()
            .unwrap()
    };
    // speed falls with density, within the desired-speed range of paper §3.1
    assert!(speed(0) > speed(1) && speed(1) > 0.65 && speed(0) < 2.05);
    // over T_full the deck holds at least 95 % of ρBL
    assert!(density(0) >= 0.95 * 0.3 && density(1) >= 0.95 * 1.5);
    for r in results {
        assert!(r["crowd"]["full_occupancy_s"].as_f64().unwrap() > 0.0);
        let n = r["step_frequency"]["mean_hz"].as_f64().unwrap();
        // between Eq 10 at the slowest (0.65 m/s: 1.33 Hz) and fastest (2.05 m/s: 2.34 Hz) desired speeds
        assert!(n > 1.33 && n < 2.34, "{n}");
        assert!(r["acceleration"]["a_max_mean_m_s2"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn crowd_model_rejects_what_it_cannot_simulate() {
    let text = r#"{"bridge": {"length_m": 20, "width_m": 2.7, "modes": [
        {"frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005}]},
        "densities_ped_m2": [3.0], "traffic": {"model": "crowd"}, "runs": 1}"#;
    let (f, message) = error_of(&footbridge(&["simulate", "-", "--quiet"], Some(text)));
    assert_eq!(f, "densities_ped_m2");
    assert!(message.contains("[0.001, 2.5]"), "{message}");
}

#[test]
fn too_many_pedestrians_is_an_error() {
    // 5 ped/m² on 2000 m × 50 m: 500 000 pedestrians on the deck
    let text = r#"{"bridge": {"length_m": 2000, "width_m": 50, "modes": [
        {"frequency_hz": 2.0, "modal_mass_kg": 1e6, "damping_ratio": 0.01}]},
        "densities_ped_m2": [5.0]}"#;
    let (f, message) = error_of(&footbridge(&["simulate", "-"], Some(text)));
    assert_eq!(f, "densities_ped_m2[0]");
    assert!(message.contains("at most 20000"), "{message}");
}
