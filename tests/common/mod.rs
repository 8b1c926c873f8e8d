//! What the integration tests share: the paper's two example bridges, the
//! CLI runner (native only), the JSON comparison of the fixture tests
//! (native and wasm), and the check that a report's psd integrates to its σ². `tests/it/` (every native integration test, one
//! binary) and the wasm tests `tests/web*.rs` include it as `mod common`.
#![allow(dead_code)]

#[cfg(not(target_arch = "wasm32"))]
pub mod cli_runner;
pub mod json_compare;
pub mod spectra;

use footbridge_crowd::{parse_assess_json, AssessInput};

/// De Gasperi footbridge (paper Section 4.1).
pub const DE_GASPERI: &str = include_str!("../../examples/de-gasperi.json");
/// The ideal footbridge (paper Section 4.2).
pub const IDEAL: &str = include_str!("../../examples/ideal-footbridge.json");

pub fn input(text: &str) -> AssessInput {
    parse_assess_json(text).expect("fixture parses")
}

/// Input JSON for one sine mode on a 60 × 2.7 m deck.
pub fn one_mode(frequency_hz: f64, modal_mass_kg: f64, extra: &str) -> String {
    format!(
        r#"{{"bridge": {{"length_m": 60, "width_m": 2.7, "modes": [
            {{"frequency_hz": {frequency_hz}, "modal_mass_kg": {modal_mass_kg}, "damping_ratio": 0.005}}]}}{extra}}}"#
    )
}
