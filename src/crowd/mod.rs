//! Agent-based crowd on the paper's scenario (Section 3.1) or a steady one:
//! who walks where, every 0.2 s, for the time-domain engine and for the
//! crowd statistics of Section 3.2 (Table 4, Figure 2). Pure core: no I/O, no threads; a seed
//! gives one result on every target.
//!
//! - [`params`]: the table of every parameter (default, unit, range, source),
//!   validated by name;
//! - [`scenario`]: deck, starting area and the scenario's kind;
//! - [`placement`]: where the walkers start and their desired speeds;
//! - [`grid`]: cell-grid neighbour search;
//! - [`model`]: the operational-model trait and the social-force crowd;
//! - [`engine`]: the step loop as a pipeline (sample, exit, neighbourhood,
//!   perceive, advance, swap) and trajectory recording;
//! - [`stats`]: T_full, mean density and speed, pooled step frequencies;
//! - [`steady`]: the steady scenario's ring, warm-up and recording window.
//!
//! The traffic model only: it knows nothing of loads, responses or the
//! Monte Carlo above it ([`crate::simulate`], [`crate::study`]).

pub mod engine;
pub mod grid;
pub mod model;
pub mod params;
pub mod placement;
pub mod scenario;
pub mod stats;
pub mod steady;

pub use engine::{simulate, CrowdRun};
pub use params::CrowdParams;
pub use scenario::{CrowdScenario, ScenarioKind};
pub use stats::{crowd_run_stats, run_stats, OccupancyStats, RunStats};
