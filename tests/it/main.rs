//! Every native integration test, in one binary (one link, one run): each
//! module is one subject. The wasm tests are `tests/web*.rs` (they build for
//! wasm32 only); what both share is `tests/common/`. Where a new test goes:
//! `tests/README.md`.

// runs the native binary and uses native-only dev-dependencies (proptest)
#![cfg(not(target_arch = "wasm32"))]

#[path = "../common/mod.rs"]
mod common;

mod beam;
mod calibrated_mgesm;
mod cases;
mod cli;
mod cli_loads;
mod cli_simulate;
mod cli_study;
mod codes;
mod codes_aashto;
mod codes_timber_steel;
mod crowd_params_doc;
mod crowd_physics;
mod crowd_steady;
mod crowd_table4;
mod doc_paths;
mod import_circles;
mod input_errors;
mod lateral;
mod layering;
mod loads_convected;
mod method_table;
mod native_fixtures;
mod no_panic;
mod no_panic_loads;
mod no_panic_simulate;
mod paper_trends;
mod peak_factor;
mod remedies;
mod rgesm;
mod shape_csv;
mod simulate_chart;
mod spectral_accuracy;
mod timedomain_engine;
mod timedomain_fixture;
mod timedomain_tmd;
mod timedomain_validation;
