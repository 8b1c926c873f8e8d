//! No `simulate` input makes the core panic or report a non-finite number:
//! random JSON documents, and small valid bridges anywhere in their ranges
//! (small so that each case runs in a moment).

use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::simulate::{parse_simulate_json, simulate};
use proptest::prelude::*;
use serde_json::{json, Value};

fn any_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>().prop_map(|f| json!(f)),
        any::<i64>().prop_map(|i| json!(i)),
        "[a-z_]{0,12}".prop_map(Value::String),
        Just(json!({"model": "unrestricted"})),
        Just(json!({"model": "crowd"})),
        Just(json!({"model": 3})),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn random_extra_keys_are_values_or_errors(
        traffic in any_value(), runs in any_value(), seed in any_value(), duration in any_value(),
    ) {
        let doc = json!({
            "bridge": {"length_m": 20, "width_m": 1.0, "modes": [
                {"frequency_hz": 2.0, "modal_mass_kg": 10000, "damping_ratio": 0.01}]},
            "densities_ped_m2": [0.5], "traffic": traffic, "runs": runs, "seed": seed,
            "duration_s": duration
        });
        if let Ok(input) = parse_simulate_json(&doc.to_string()) {
            if input.runs <= 2 && input.duration_s <= 120.0 {
                if let Ok(report) = simulate(&input, |_| {}) {
                    prop_assert!(to_checked_value(&report).is_ok());
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Valid small inputs anywhere in their ranges: every reported number is finite.
    #[test]
    fn valid_small_inputs_give_finite_reports(
        length in 1.0..80.0f64, width in 0.1..4.0f64, f in 0.1..50.0f64,
        m in 1.0..1e10f64, xi in 1e-4..0.2f64, rho in 1e-4..4.0f64,
        k in 1u32..4, sampled in any::<bool>(), seed in 0u64..1000,
    ) {
        let shape = if sampled {
            json!({"samples": [0.0, 0.3, -1.0, 0.7, 0.1]})
        } else {
            json!({"sine_half_waves": k})
        };
        let doc = json!({
            "bridge": {"length_m": length, "width_m": width, "modes": [
                {"frequency_hz": f, "modal_mass_kg": m, "damping_ratio": xi, "shape": shape}]},
            "densities_ped_m2": [rho], "runs": 1, "seed": seed, "duration_s": 60
        });
        match parse_simulate_json(&doc.to_string()) {
            Ok(input) => {
                let report = simulate(&input, |_| {}).expect("unrestricted runs");
                prop_assert!(to_checked_value(&report).is_ok(), "{doc}");
            }
            // only the crossing-time limit may refuse these (ρ near jam density)
            Err(e) => prop_assert!(e.field.starts_with("densities_ped_m2"), "{e}"),
        }
    }
}
