//! The paper's time-domain approach (Section 2.1, Eq 3 and 5-7; Section 3.3):
//! pedestrians as moving harmonic loads with time-variant step frequency,
//! fed by trajectories from any traffic model.

pub mod trajectory;

pub use trajectory::{Track, Trajectories, CROWD_SAMPLE_INTERVAL_S, STEP_FREQUENCY_WINDOW_S};
