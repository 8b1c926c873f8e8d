//! The native half of the native/wasm agreement check. The fixture
//! `tests/fixtures/timedomain_small.report.json` is the `simulate` report of
//! `timedomain_small.input.json` (3 modes: sine, two half-waves, sampled;
//! 2 densities × 2 runs of 60 s) written by a native run:
//!
//!     UPDATE_FIXTURES=1 cargo test --release --test it timedomain_fixture
//!
//! (which also rewrites `crowd_short.run-1-1.json`, one crowd run that
//! `tests/web_worker.rs` recomputes inside a dedicated Web Worker)
//!
//! This test recomputes it natively and compares; `tests/web_timedomain.rs`
//! computes the same report inside wasm32 (wasm-bindgen-test) and compares it
//! with the checked-in file, so the two platforms are compared through a
//! number neither test produced in the same process.

use footbridge_crowd::simulate::{parse_simulate_json, simulate};

const INPUT: &str = include_str!("../fixtures/timedomain_small.input.json");
const REPORT_PATH: &str = "tests/fixtures/timedomain_small.report.json";

use crate::common::json_compare::compare;

#[test]
fn native_report_matches_fixture() {
    let input = parse_simulate_json(INPUT).unwrap();
    let report = serde_json::to_value(simulate(&input, |_| {}).unwrap()).unwrap();
    assert_matches_fixture(&report, REPORT_PATH, |report| {
        serde_json::to_string_pretty(report).unwrap()
    });
}

/// Compares `value` with the JSON file at `path` (rewriting the file first,
/// as `written` renders it, when `UPDATE_FIXTURES` is set). Same code, same
/// platform: the same bits (tolerance only for another CPU's FFT kernels;
/// rustfft picks SIMD paths at run time).
fn assert_matches_fixture(
    value: &serde_json::Value,
    path: &str,
    written: impl Fn(&serde_json::Value) -> String,
) {
    if std::env::var_os("UPDATE_FIXTURES").is_some() {
        std::fs::write(path, written(value)).unwrap();
    }
    let text = std::fs::read_to_string(path).expect("fixture present");
    let fixture: serde_json::Value = serde_json::from_str(&text).unwrap();
    let (worst, differing, at) = compare(value, &fixture, "").expect("same shape");
    assert!(
        worst < 1e-12,
        "worst relative difference {worst} at {at}, {differing} numbers differ"
    );
}

const CROWD_INPUT: &str = include_str!("../fixtures/crowd_short.input.json");
const CROWD_RUN_PATH: &str = "tests/fixtures/crowd_short.run-1-1.json";

/// The native half of the worker check (`tests/web_worker.rs`): run 1 of
/// density 1 of the short crowd simulation, as `SimulatePlan::run` computes it natively.
#[test]
fn native_crowd_run_matches_fixture() {
    use footbridge_crowd::simulate::{RunWorkspace, SimulatePlan};
    let input = parse_simulate_json(CROWD_INPUT).unwrap();
    let run = SimulatePlan::new(input)
        .run(1, 1, &mut RunWorkspace::default())
        .unwrap();
    let run = serde_json::to_value(run).unwrap();
    assert_matches_fixture(&run, CROWD_RUN_PATH, |run| {
        serde_json::to_string(run).unwrap() + "\n"
    });
}
