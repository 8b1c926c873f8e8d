//! Crowd engine speed inside wasm32, for the README's "wasm ≥ 0.6× native"
//! figure: the same scenario and runs as `cargo bench --bench crowd`
//! (B 2.7 m, ρ 0.3 and 1.5, default parameters, seeds 0-2), after one
//! untimed warm-up run. Not a timed
//! test: ignored by default, it prints and never asserts. Run with
//!
//!     CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
//!       cargo test --release --target wasm32-unknown-unknown --test web_crowd -- --include-ignored --nocapture
#![cfg(target_arch = "wasm32")]

use footbridge_crowd::crowd::{simulate, CrowdParams, CrowdScenario};
use wasm_bindgen_test::*;

#[wasm_bindgen_test]
#[ignore]
fn wasm_crowd_throughput() {
    let params = CrowdParams::default();
    // one untimed run first: V8 starts wasm in its baseline compiler and
    // tiers the hot code up while it runs (a page's worker runs many runs)
    let warm_up = CrowdScenario::new(60.0, 2.7, 0.3).expect("valid scenario");
    simulate(&warm_up, &params, 99).expect("run");
    for rho in [0.3, 1.5] {
        let scenario = CrowdScenario::new(60.0, 2.7, rho).expect("valid scenario");
        let (mut agent_s, start) = (0.0, js_sys::Date::now());
        for seed in 0..3 {
            agent_s += simulate(&scenario, &params, seed)
                .expect("run")
                .agent_seconds;
        }
        let seconds = (js_sys::Date::now() - start) / 1000.0;
        console_log!(
            "wasm crowd B 2.7 rho {rho}: {agent_s:.3e} agent-s in {seconds:.2} s = {:.0} agent-s per s",
            agent_s / seconds
        );
    }
}
