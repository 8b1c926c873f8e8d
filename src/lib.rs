//! footbridge-crowd: vertical vibration serviceability of footbridges under
//! pedestrian crowds, after Venuti & Tubino, "Human-induced loading and
//! dynamic response of footbridges in the vertical direction due to
//! restricted pedestrian traffic".
//!
//! The crate is the pure domain core (no wasm or CLI types below `wasm` and
//! `bin/`): [`input`] parses and validates, [`assess::assess`] computes every
//! method, [`report`] is what comes back. `wasm` (wasm32 only) is the browser
//! boundary, `bin/footbridge.rs` the command line.

pub mod assess;
pub mod bridge;
pub mod crowd;
pub mod dynamics;
pub mod error;
pub mod guidelines;
pub mod input;
pub mod numeric;
pub mod parallel;
pub mod pedestrian;
pub mod remedies;
pub mod report;
pub mod signal;
pub mod simulate;
pub mod spectral;
pub mod study;
pub mod timedomain;
pub mod trajectory;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use assess::{assess, chart, AssessOptions, ChartRange};
pub use error::{Error, Errors};
pub use input::{parse_assess_json, parse_assess_value, AssessInput};
