//! What the integration tests share: the paper's two example bridges, the
//! CLI runner (native only), the JSON comparison of the fixture tests
//! (native and wasm), the check that a report's psd integrates to its σ²,
//! and the listing of the sources the layering and doc-path tests read.
//! `tests/it/` (every native integration test, one binary) and the wasm
//! tests `tests/web*.rs` include it as `mod common`.
#![allow(dead_code)]

#[cfg(not(target_arch = "wasm32"))]
pub mod cli_runner;
pub mod json_compare;
pub mod spectra;

use footbridge_crowd::{parse_assess_json, AssessInput};
use std::path::{Path, PathBuf};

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

/// Every `.rs` file below `dir`, appended to `out` (the sources the layering
/// and doc-path tests read).
pub fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable source folder") {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}
