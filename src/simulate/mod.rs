//! The Monte Carlo of the paper's time-domain approach (Sections 2.1 and
//! 3.3) above both engines: the one entry point both boundaries call for
//! `simulate`.
//!
//! Flow: [`request`] parses and validates → [`schedule`] gives each
//! density's runs → per run a traffic adapter ([`traffic`]: the agent-based
//! crowd or unrestricted traffic) gives the walkers' loads, the time-domain
//! engine records the response and [`run::run_one`] reduces it to a
//! [`RunResult`] → [`aggregate()`] averages runs into the [`report`].
//! [`estimate()`] says what a request will cost before it runs.
//!
//! Built for distribution: one run is computed from (input, density index,
//! run index) alone — its random stream ([`streams`]) is derived from (seed,
//! density index, run index), never from how many runs came before — and
//! the aggregation takes any collection of runs, so splitting runs across
//! threads or browser workers gives the same report bit for bit.

pub mod aggregate;
pub mod calibration;
pub mod estimate;
pub mod loaded;
pub mod report;
pub mod request;
pub mod run;
pub mod schedule;
pub mod streams;
pub mod traffic;

pub use aggregate::aggregate;
pub use estimate::{estimate, CostEstimate};
pub use report::SimulateReport;
pub use request::{
    parse_simulate_json, parse_simulate_json_all, parse_simulate_value, parse_simulate_value_all,
    SimulateInput, TrafficModel,
};
pub use run::{run_one, RunResult, RunWorkspace};
pub use traffic::check_traffic;

use crate::error::Error;
use crate::signal::welch::WELCH_WINDOW_SAMPLES;
use crate::trajectory::CROWD_SAMPLE_INTERVAL_S;
use report::SimulatedMode;

/// What a progress callback hears after each run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    pub density_index: usize,
    pub density_ped_m2: f64,
    pub run_index: usize,
    pub completed: usize,
    pub total: usize,
}

/// Every run of every density on the calling thread, then
/// [`report_from_runs`]; `progress` hears after each run, in order.
pub fn simulate(
    input: &SimulateInput,
    progress: impl Fn(Progress) + Sync,
) -> Result<SimulateReport, Error> {
    simulate_threaded(input, 1, &progress)
}

/// Every run of every density spread over `threads` threads (native only:
/// the browser runs one worker per core instead), then [`report_from_runs`].
/// Each run draws its own stream and the runs are aggregated in input order,
/// so the report is the same bit for bit whatever `threads`; `progress`
/// hears after each run, in completion order.
pub fn simulate_threaded(
    input: &SimulateInput,
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<SimulateReport, Error> {
    check_traffic(input)?;
    let schedules = input.density_schedules();
    let engines: Vec<_> = (0..schedules.len())
        .map(|d| run::engine(input, d))
        .collect();
    let jobs: Vec<(usize, usize)> = (0..schedules.len())
        .flat_map(|d| (0..input.runs).map(move |r| (d, r)))
        .collect();
    let runs = crate::parallel::map_in_order(
        &jobs,
        threads,
        RunWorkspace::default,
        |&(d, r), workspace| run::run_scheduled(input, &engines[d], &schedules[d], d, r, workspace),
        |completed, run| {
            progress(Progress {
                density_index: run.density_index,
                density_ped_m2: schedules[run.density_index].density_ped_m2,
                run_index: run.run_index,
                completed,
                total: jobs.len(),
            })
        },
    )?;
    Ok(report_from_runs(input, &runs))
}

/// The report of any collection of finished runs (any order, any subset, as
/// browser workers hand them back): [`aggregate()`] per density, densities
/// without a finished run left out. With every run it is [`simulate`]'s report.
pub fn report_from_runs(input: &SimulateInput, runs: &[RunResult]) -> SimulateReport {
    let schedules = input.density_schedules();
    let per_density: Vec<Vec<report::SimulatedDensity>> = (0..schedules.len())
        .filter(|&d| runs.iter().any(|r| r.density_index == d))
        .map(|d| aggregate(input, d, runs))
        .collect();
    let bridge = &input.assess.bridge;
    let mut dampers = crate::assess::dampers(&input.assess).into_iter();
    let modes = bridge
        .modes
        .iter()
        .enumerate()
        .map(|(m, mode)| SimulatedMode {
            index: m,
            frequency_hz: mode.frequency_hz,
            modal_mass_kg: mode.modal_mass_kg,
            damping_ratio: mode.damping_ratio,
            shape: mode.shape.label(),
            direction: mode.direction,
            tmd: dampers.next().flatten().map(|d| d.report),
            results: per_density
                .iter()
                .filter_map(|d| d.get(m).cloned())
                .collect(),
        })
        .collect();
    let warnings = schedule::distinct_warnings(&schedules);
    SimulateReport {
        traffic: input.traffic,
        runs: input.runs,
        seed: input.seed,
        duration_s: input.duration_s,
        force_step_s: crate::timedomain::engine::force_step_s(CROWD_SAMPLE_INTERVAL_S),
        welch_window_samples: WELCH_WINDOW_SAMPLES,
        modes,
        warnings,
    }
}
