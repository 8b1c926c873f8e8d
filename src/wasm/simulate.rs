//! The time-domain Monte Carlo across the browser boundary, built for a pool
//! of Web Workers: `simulate_estimate` validates a request and says what it will
//! cost, `simulate_run` computes one run (in a worker), and
//! `SimulationResults` collects finished runs on the main thread and reports
//! them — the same [`report_from_runs`] the command line's `simulate` ends
//! with, so any split of the runs gives the CLI's report. Inputs are the
//! CLI's `simulate` documents; every error is a value `{error, errors}` (the
//! first `{kind, field, message}`, and every bad field of the request).

use super::{json_value, to_js};
use crate::error::{Error, Errors, Range};
use crate::report::to_checked_json;
#[cfg(feature = "simulate-run")]
use crate::simulate::{check_traffic, RunWorkspace};
use crate::simulate::{
    estimate, parse_simulate_json_all, parse_simulate_value_all, report_from_runs, RunResult,
    SimulateInput, SimulatePlan,
};
#[cfg(feature = "simulate-run")]
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

fn parse_simulate_input(input: &JsValue) -> Result<SimulateInput, Errors> {
    if let Some(text) = input.as_string() {
        return parse_simulate_json_all(&text);
    }
    if input.is_undefined() || input.is_null() {
        return Err(Error::input(
            "(document)",
            "required: the simulate input { bridge, densities_ped_m2, traffic, runs, seed }",
        )
        .into());
    }
    let value = json_value(input)
        .map_err(|e| Error::input("(document)", format!("not a JSON document: {e}")))?;
    parse_simulate_value_all(value)
}

/// A whole number in [0, `count`) from JS, or an error naming `field`.
fn index(field: &str, value: f64, count: usize) -> Result<usize, Error> {
    let last = count.saturating_sub(1) as f64;
    Range::closed(0.0, last, "")
        .check_whole(field, Some(value))
        .map(|i| i as usize)
}

/// The validated settings of a `simulate` request and per density the work
/// of one run (crowd agent-seconds, pedestrian-mode force samples) for a time
/// estimate; or `{error}` (bad input, or a density the crowd model refuses).
#[wasm_bindgen]
pub fn simulate_estimate(input: JsValue) -> JsValue {
    to_js(parse_simulate_input(&input).and_then(|input| Ok(to_checked_json(&estimate(&input)?)?)))
}

#[cfg(feature = "simulate-run")]
thread_local! {
    /// The plan of the request this worker ran last, and its run buffers: a
    /// worker runs many runs of one request and builds the plan once for them.
    static WORKER_PLAN: RefCell<Option<(SimulatePlan, RunWorkspace)>> = const { RefCell::new(None) };
}

/// Run number `run_index` of density number `density_index`: what one
/// worker computes. Its random stream depends only on (seed, density index,
/// run index), so the result is the same in whichever worker it runs.
/// Returns the run (the CLI's internal `RunResult`) or `{error}`. The
/// request's plan is built at its first run in this worker and kept while
/// the same request's runs follow.
/// (Feature `simulate-run`, on by default; the page's lean module leaves it out.)
#[cfg(feature = "simulate-run")]
#[wasm_bindgen]
pub fn simulate_run(input: JsValue, density_index: f64, run_index: f64) -> JsValue {
    let result = parse_simulate_input(&input).and_then(|input| {
        WORKER_PLAN.with_borrow_mut(|worker| {
            if worker
                .as_ref()
                .is_some_and(|(plan, _)| *plan.input() != input)
            {
                *worker = None;
            }
            if worker.is_none() {
                check_traffic(&input)?;
            }
            let d = index("density_index", density_index, input.assess.loads.len())?;
            let r = index("run_index", run_index, input.runs)?;
            let (plan, workspace) =
                worker.get_or_insert_with(|| (SimulatePlan::new(input), RunWorkspace::default()));
            Ok(to_checked_json(&plan.run(d, r, workspace)?)?)
        })
    });
    to_js(result)
}

/// The finished runs of one simulation, held in wasm memory so that each run
/// crosses the boundary once and a report costs no re-parsing, beside the
/// request's plan (built once, with the simulation).
#[wasm_bindgen]
pub struct SimulationResults {
    plan: Result<SimulatePlan, Errors>,
    runs: Vec<RunResult>,
}

#[wasm_bindgen]
impl SimulationResults {
    /// Results of the simulation `input` (never throws: a bad input makes
    /// every later call return its error).
    #[wasm_bindgen(constructor)]
    pub fn new(input: JsValue) -> SimulationResults {
        SimulationResults {
            plan: parse_simulate_input(&input).map(SimulatePlan::new),
            runs: Vec::new(),
        }
    }

    /// Adds a run `simulate_run` returned; `{count}` of runs held, or `{error}`
    /// (a run of another request: index out of range, mode count, or twice).
    pub fn add_run(&mut self, run: JsValue) -> JsValue {
        let result = self.checked_run(&run).map(|run| {
            self.runs.push(run);
            format!("{{\"count\":{}}}", self.runs.len())
        });
        to_js(result)
    }

    /// Runs held.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> usize {
        self.runs.len()
    }

    /// The `simulate` report of the runs held (densities without a finished
    /// run left out), or `{error}`.
    pub fn report(&self) -> JsValue {
        let result = match &self.plan {
            Ok(plan) => to_checked_json(&report_from_runs(plan, &self.runs)).map_err(Errors::from),
            Err(errors) => Err(errors.clone()),
        };
        to_js(result)
    }

    fn checked_run(&self, run: &JsValue) -> Result<RunResult, Errors> {
        let input = self.plan.as_ref().map_err(Clone::clone)?.input();
        let run: RunResult = serde_wasm_bindgen::from_value(run.clone())
            .map_err(|e| Error::input("run", format!("not a run of simulate_run: {e}")))?;
        index(
            "run.density_index",
            run.density_index as f64,
            input.assess.loads.len(),
        )?;
        index("run.run_index", run.run_index as f64, input.runs)?;
        if run.modes.len() != input.assess.bridge.modes.len() {
            return Err(Error::input(
                "run.modes",
                format!(
                    "{} modes: this simulation has {}",
                    run.modes.len(),
                    input.assess.bridge.modes.len()
                ),
            )
            .into());
        }
        if self
            .runs
            .iter()
            .any(|r| (r.density_index, r.run_index) == (run.density_index, run.run_index))
        {
            return Err(Error::input(
                "run",
                format!(
                    "run {} of density {} was already added",
                    run.run_index, run.density_index
                ),
            )
            .into());
        }
        Ok(run)
    }
}
