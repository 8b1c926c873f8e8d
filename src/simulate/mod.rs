//! The Monte Carlo of the paper's time-domain approach (Sections 2.1 and
//! 3.3) above both engines: the one entry point both boundaries call for
//! `simulate`.
//!
//! Flow: [`request`] parses and validates → [`plan`] is built once per
//! request: each density's [`schedule`], the dampers and the engines → per
//! run ([`SimulatePlan::run`]) a traffic adapter ([`traffic`]: the
//! agent-based crowd or unrestricted traffic) gives the walkers' loads, the
//! plan's engine records the response and [`run`] reduces it to a
//! [`RunResult`] (with the design chart's responses, [`chart`]) →
//! [`aggregate()`] averages runs into the [`report`].
//! [`estimate()`] says what a request will cost before it runs.
//!
//! Built for distribution: one run is computed from (input, density index,
//! run index) alone — its random stream ([`streams`]) is derived from (seed,
//! density index, run index), never from how many runs came before — and
//! the aggregation takes any collection of runs, so splitting runs across
//! threads or browser workers gives the same report bit for bit.

pub mod aggregate;
pub mod calibration;
pub mod chart;
pub mod chart_filter;
pub mod chart_methods;
pub mod chart_request;
pub mod estimate;
pub mod loaded;
pub mod plan;
pub mod report;
pub mod request;
pub mod run;
pub mod schedule;
pub mod streams;
pub mod traffic;

pub use aggregate::aggregate;
pub use estimate::{estimate, CostEstimate};
pub use plan::SimulatePlan;
pub use report::SimulateReport;
pub use request::{
    parse_simulate_json, parse_simulate_json_all, parse_simulate_value, parse_simulate_value_all,
    simulate_document, SimulateInput, TrafficModel,
};
pub use run::{RunResult, RunWorkspace};
pub use traffic::check_traffic;

use crate::error::Error;
use crate::report::ReportedMode;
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
/// the browser runs one worker per core instead), then [`report_from_runs`],
/// all from one [`SimulatePlan`]. Each run draws its own stream and the runs
/// are aggregated in input order, so the report is the same bit for bit
/// whatever `threads`; `progress` hears after each run, in completion order.
pub fn simulate_threaded(
    input: &SimulateInput,
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<SimulateReport, Error> {
    check_traffic(input)?;
    let plan = SimulatePlan::new(input.clone());
    let runs = run_jobs(&plan, &plan.jobs(), threads, progress)?;
    Ok(report_from_runs(&plan, &runs))
}

/// The runs of shard `index` of `count` of `input`'s jobs ([`SimulatePlan::jobs`]
/// split as [`crate::parallel::shard`] splits them) on `threads` threads:
/// what one machine of many computes. Every shard's runs together, in any
/// order, give [`report_from_runs`] the report [`simulate`] gives.
pub fn simulate_shard(
    input: &SimulateInput,
    (index, count): (usize, usize),
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Vec<RunResult>, Error> {
    check_traffic(input)?;
    let plan = SimulatePlan::new(input.clone());
    let jobs = crate::parallel::shard(&plan.jobs(), index, count);
    run_jobs(&plan, &jobs, threads, progress)
}

impl SimulatePlan {
    /// Every run of the request as (density index, run index): density by
    /// density, run by run.
    pub fn jobs(&self) -> Vec<(usize, usize)> {
        let runs = self.input().runs;
        (0..self.schedules().len())
            .flat_map(|d| (0..runs).map(move |r| (d, r)))
            .collect()
    }
}

/// The runs `jobs` ((density, run) pairs of `plan`'s request) on `threads`
/// threads, in that order; `progress` hears after each run.
fn run_jobs(
    plan: &SimulatePlan,
    jobs: &[(usize, usize)],
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Vec<RunResult>, Error> {
    let schedules = plan.schedules();
    crate::parallel::map_in_order(
        jobs,
        threads,
        RunWorkspace::default,
        |&(d, r), workspace| plan.run(d, r, workspace),
        |completed, run| {
            progress(Progress {
                density_index: run.density_index,
                density_ped_m2: schedules[run.density_index].density_ped_m2,
                run_index: run.run_index,
                completed,
                total: jobs.len(),
            })
        },
    )
}

/// The report of any collection of finished runs of `plan`'s request (any
/// order, any subset, as browser workers hand them back): [`aggregate()`]
/// per density, densities without a finished run left out. With every run
/// it is [`simulate`]'s report.
pub fn report_from_runs(plan: &SimulatePlan, runs: &[RunResult]) -> SimulateReport {
    let (input, schedules) = (plan.input(), plan.schedules());
    let per_density: Vec<Vec<report::SimulatedDensity>> = (0..schedules.len())
        .filter(|&d| runs.iter().any(|r| r.density_index == d))
        .map(|d| aggregate(plan, d, runs))
        .collect();
    let bridge = &input.assess.bridge;
    let mut dampers = plan.dampers().iter();
    let modes = bridge
        .modes
        .iter()
        .enumerate()
        .map(|(m, mode)| SimulatedMode {
            mode: ReportedMode::of(m, mode),
            tmd: dampers
                .next()
                .and_then(Option::as_ref)
                .map(|d| d.report.clone()),
            results: per_density
                .iter()
                .filter_map(|d| d.get(m).cloned())
                .collect(),
            chart: chart::mode_chart(plan, m, runs),
        })
        .collect();
    let warnings = schedule::distinct_warnings(schedules);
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
