//! The paper's time-domain loads and response (Section 2.1, Eq 3 and 5-7;
//! Section 3.3): pedestrians as moving harmonic loads with time-variant step
//! frequency, and the exact modal response.
//!
//! Flow: a traffic model gives [`crate::trajectory::Trajectories`] (or
//! [`WalkerLoads`] directly) → [`Engine::run`] records modal forces and
//! accelerations. Loads and response only: which traffic made the
//! trajectories, and the Monte Carlo over runs, are the floors above
//! ([`crate::crowd`] is a sibling; [`crate::simulate`] drives both).

pub mod engine;
pub mod force;
pub mod lateral;
pub mod phase;
pub mod walker;

pub use engine::{Engine, EngineWorkspace, RecordWindow, Recording, FORCE_STEP_S};
pub use walker::{WalkerLoad, WalkerLoads};
