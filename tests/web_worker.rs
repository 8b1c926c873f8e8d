//! One short crowd run through the browser boundary (`wasm::simulate::simulate_run`)
//! inside a dedicated Web Worker — where the page's worker pool runs it — must
//! give the run the native code wrote (`tests/fixtures/crowd_short.run-1-1.json`,
//! checked natively by `tests/it/timedomain_fixture.rs`), and the runs collected
//! by `SimulationResults` must report like `simulate`. Run by
//! `scripts/test-wasm.sh worker` (headless Chromium, WASM_BINDGEN_USE_DEDICATED_WORKER=1);
//! the test itself fails unless its global scope is a DedicatedWorkerGlobalScope.
#![cfg(target_arch = "wasm32")]

use footbridge_crowd::wasm::simulate::{simulate_run, SimulationResults};
use serde_json::Value;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_dedicated_worker);

const INPUT: &str = include_str!("fixtures/crowd_short.input.json");
const NATIVE_RUN: &str = include_str!("fixtures/crowd_short.run-1-1.json");

mod common;
use common::json_compare::compare;

fn to_value(js: &JsValue) -> Value {
    let text = js_sys::JSON::stringify(js).unwrap().as_string().unwrap();
    serde_json::from_str(&text).unwrap()
}

fn global_scope_name() -> String {
    let global = js_sys::global();
    let constructor = js_sys::Reflect::get(&global, &JsValue::from_str("constructor")).unwrap();
    js_sys::Reflect::get(&constructor, &JsValue::from_str("name"))
        .unwrap()
        .as_string()
        .unwrap_or_default()
}

#[wasm_bindgen_test]
fn crowd_run_in_a_dedicated_worker_matches_native() {
    let scope = global_scope_name();
    assert_eq!(
        scope, "DedicatedWorkerGlobalScope",
        "not in a dedicated worker"
    );
    let input = js_sys::JSON::parse(INPUT).unwrap();
    let run = simulate_run(input.clone(), 1.0, 1.0);
    let value = to_value(&run);
    assert!(value.get("error").is_none(), "{value}");
    let native: Value = serde_json::from_str(NATIVE_RUN).unwrap();
    let (worst, differing, at) = compare(&value, &native, "").expect("same shape");
    console_log!(
        "ran in {scope}: crowd run vs native, worst relative difference {worst:e} at {at}, {differing} numbers not bit-identical"
    );
    // Not 1e-12 as for unrestricted traffic (tests/web_timedomain.rs): the crowd
    // calls exp and powf for every agent at every step (wasm: the libm crate;
    // native: glibc), whose last bits differ, so trajectories differ at ~1e-14
    // (measured: the step-frequency sums 4e-14 apart, every histogram count
    // equal), and the phase integral of Eq 6 over ~2·10⁴ force steps carries that
    // to 1.3e-10 of a force-spectrum peak. A real fault (another seed, run or
    // density; a pedestrian lost) moves these numbers by percents.
    assert!(worst < 1e-9, "worst relative difference {worst} at {at}");

    // collected on "the main thread" and reported: one run, one density
    let mut results = SimulationResults::new(input.clone());
    assert_eq!(to_value(&results.add_run(run.clone()))["count"], 1);
    let again = to_value(&results.add_run(run));
    assert_eq!(
        again["error"]["field"], "run",
        "a run added twice is refused"
    );
    let report = to_value(&results.report());
    let result = &report["modes"][0]["results"];
    assert_eq!(result.as_array().unwrap().len(), 1);
    assert_eq!(result[0]["density_ped_m2"], 0.8);
    assert_eq!(result[0]["runs"], 1);
}

#[wasm_bindgen_test]
fn bad_indices_are_error_values() {
    let input = js_sys::JSON::parse(INPUT).unwrap();
    let error = to_value(&simulate_run(input.clone(), 2.0, 0.0));
    assert_eq!(error["error"]["field"], "density_index");
    let error = to_value(&simulate_run(input, 0.0, 2.5));
    assert_eq!(error["error"]["field"], "run_index");
}
