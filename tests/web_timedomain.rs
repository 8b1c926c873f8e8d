//! The wasm half of the native/wasm agreement check (see
//! `tests/it/timedomain_fixture.rs` for how the fixture is made): the core's
//! `simulate` computed inside wasm32 must give the report a native run
//! wrote. Run by `make test-wasm-node` and `make test-wasm-chrome` (with
//! `tests/web.rs`), or alone with
//!
//!     CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
//!       cargo test --target wasm32-unknown-unknown --test web_timedomain
//!
//! Why a tolerance at all: the engine's own arithmetic is platform-identical
//! (sin/cos from + − × only, no fused multiply-add, fixed summation order),
//! but rustfft's native kernels (SIMD, chosen at run time) and the scalar
//! wasm ones round differently in the Welch spectra (~1e-15), and the
//! Gaussian draws and the matrix exponential call libm's exp/ln, whose last
//! bit may differ. 1e-12 is far above those and far below any real error.
#![cfg(target_arch = "wasm32")]

use footbridge_crowd::simulate::{parse_simulate_json, simulate};
use wasm_bindgen_test::*;

const INPUT: &str = include_str!("fixtures/timedomain_small.input.json");
const NATIVE_REPORT: &str = include_str!("fixtures/timedomain_small.report.json");

mod common;
use common::json_compare::compare;

#[wasm_bindgen_test]
fn wasm_simulate_matches_native_fixture() {
    let input = parse_simulate_json(INPUT).unwrap();
    let report = serde_json::to_value(simulate(&input, |_| {}).unwrap()).unwrap();
    let native: serde_json::Value = serde_json::from_str(NATIVE_REPORT).unwrap();
    let (worst, differing, at) = compare(&report, &native, "").expect("same shape");
    console_log!("wasm vs native: worst relative difference {worst:e} at {at}, {differing} numbers not bit-identical");
    assert!(
        worst < 1e-12,
        "worst relative difference {worst}, {differing} numbers differ"
    );
}

#[wasm_bindgen_test]
fn wasm_runs_are_bit_identical() {
    let input = parse_simulate_json(INPUT).unwrap();
    let a = serde_json::to_string(&simulate(&input, |_| {}).unwrap()).unwrap();
    let b = serde_json::to_string(&simulate(&input, |_| {}).unwrap()).unwrap();
    assert_eq!(a, b);
}
