//! A mode shape read from CSV (`input::shape_csv`) through the whole assessment: stations given at
//! equal spacing are the samples as they are; unequally spaced stations are resampled to 1 001 equal
//! stations of their piecewise-linear interpolant, which loses nothing when every kink of the
//! polyline falls on an equal station (χ of Eq 14 is exact for a piecewise-linear shape on either
//! grid) and, for a smooth shape, changes a_max by less than the stated 0.5 %.

use footbridge_crowd::input::shape_csv::{parse_shape_csv, RESAMPLED_STATIONS};
use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::{assess, parse_assess_json, AssessOptions};
use serde_json::{json, Value};
use std::f64::consts::PI;

const SPAN_M: f64 = 60.0;
const FIELD: &str = "bridge.modes[0].shape";

/// De Gasperi's mode (2.17 Hz, 51 000 kg, ξ 0.005) on the 60 × 2.7 m deck with `shape`.
fn report(shape: Value) -> Value {
    let document = json!({"bridge": {"length_m": SPAN_M, "width_m": 2.7, "modes": [
        {"frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005, "shape": shape}]}});
    let input = parse_assess_json(&document.to_string()).expect("a valid document");
    to_checked_value(&assess(&input, AssessOptions::default())).expect("a finite report")
}

/// a_max of every method at every density: [(method, density index, a_max)].
fn a_max(report: &Value) -> Vec<(&'static str, usize, f64)> {
    let results = report["modes"][0]["results"].as_array().expect("results");
    results
        .iter()
        .enumerate()
        .flat_map(|(d, r)| {
            ["hivoss_sdof", "hivoss_rs", "gesm", "mgesm"]
                .into_iter()
                .map(move |m| (m, d, r[m]["a_max_m_s2"].as_f64().expect("a_max")))
        })
        .collect()
}

fn samples_of(csv: &str) -> Value {
    json!({"samples": parse_shape_csv(csv, SPAN_M, FIELD).expect("a valid CSV").samples})
}

#[test]
fn equal_stations_with_x_are_the_samples_as_given() {
    // x at 0, 15, 30, 45, 60 m: equal, so phi is used as it is (normalised by 2)
    let from_csv = report(samples_of("x_m,phi\n0,0\n15,1.2\n30,2\n45,1.2\n60,0\n"));
    let direct = report(json!({"samples": [0.0, 0.6, 1.0, 0.6, 0.0]}));
    assert_eq!(a_max(&from_csv), a_max(&direct));
}

#[test]
fn resampling_a_polyline_with_kinks_on_the_grid_loses_nothing() {
    // the triangle 0 → 1 at 30 m → 0, given at unequal stations 0, 12, 30, 51, 60 m (its only kink,
    // 30 m, is station 500 of 1 001): its interpolant at 1 001 equal stations is the same triangle as
    // the three samples [0, 1, 0], so every a_max agrees to rounding (1e-9 relative)
    let csv = "0,0\n12,0.4\n30,1\n51,0.3\n60,0\n";
    let shape = parse_shape_csv(csv, SPAN_M, FIELD).unwrap();
    assert!(shape.resampled);
    assert_eq!(shape.samples.len(), RESAMPLED_STATIONS);
    let resampled = a_max(&report(json!({"samples": shape.samples})));
    let triangle = a_max(&report(json!({"samples": [0.0, 1.0, 0.0]})));
    for ((method, d, got), (_, _, expected)) in resampled.iter().zip(&triangle) {
        assert!(
            ((got - expected) / expected).abs() < 1e-9,
            "{method} density {d}: {got} vs {expected}"
        );
    }
}

#[test]
fn a_sine_at_unequal_stations_gives_the_sine_within_half_a_percent() {
    // sin(πx/L) at 41 cosine-spaced stations x_i = L(1 − cos(πi/40))/2 (spacing up to πL/80 at
    // mid-span): the polyline's error is at most h²/8·(π/L)² ≈ 1.9e-3 of the peak, the resampling
    // adds at most (H/4)·|Δslope| ≈ 1e-4 (H = L/1000), so a_max differs from the closed form of one
    // sine half-wave by well under the 0.5 % stated in docs/mode-shapes.md
    let csv: String = (0..=40)
        .map(|i| {
            let x = SPAN_M * (1.0 - (PI * i as f64 / 40.0).cos()) / 2.0;
            format!("{x}, {}\n", (PI * x / SPAN_M).sin())
        })
        .collect();
    let shape = parse_shape_csv(&csv, SPAN_M, FIELD).unwrap();
    assert!(shape.resampled);
    let resampled = a_max(&report(json!({"samples": shape.samples})));
    let sine = a_max(&report(json!({"sine_half_waves": 1})));
    for ((method, d, got), (_, _, expected)) in resampled.iter().zip(&sine) {
        let relative = ((got - expected) / expected).abs();
        assert!(
            relative < 5e-3,
            "{method} density {d}: {got} vs {expected} ({relative:.2e})"
        );
    }
}
