//! The paper's time-domain approach (Section 2.1, Eq 3 and 5-7; Section 3.3):
//! pedestrians as moving harmonic loads with time-variant step frequency,
//! fed by trajectories from any traffic model, the exact modal response,
//! and the Monte Carlo study (`simulate`).
//!
//! Flow: a traffic model gives [`Trajectories`] (or [`WalkerLoads`]
//! directly) → [`Engine::run`] records modal forces and accelerations →
//! [`simulate::run_one`] reduces one run to a [`simulate::RunResult`] →
//! [`simulate::aggregate`] averages runs into the report.

pub mod calibration;
pub mod crowd_traffic;
pub mod engine;
pub mod force;
pub mod phase;
pub mod plan;
pub mod sdof;
pub mod simulate;
pub mod trajectory;
pub mod unrestricted;
pub mod walker;

pub use engine::{Engine, EngineWorkspace, RecordWindow, Recording, FORCE_STEP_S};
pub use trajectory::{Track, Trajectories, CROWD_SAMPLE_INTERVAL_S, STEP_FREQUENCY_WINDOW_S};
pub use walker::{WalkerLoad, WalkerLoads};
