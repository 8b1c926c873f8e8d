//! The `simulate` request: the assessment input plus the Monte Carlo's own
//! keys (`traffic`, `runs`, `seed`, `duration_s`), parsed and validated with
//! errors that name the field.

use crate::error::{Error, Range};
use crate::input::{parse_assess_value, AssessInput};
use crate::remedies::PedestrianMassRule;
use serde::Serialize;

/// Defaults of the extra `simulate` input keys.
pub const DEFAULT_RUNS: usize = 20;
pub const DEFAULT_SEED: u64 = 1;
pub const DEFAULT_DURATION_S: f64 = 600.0;
/// Most runs one request may ask for.
pub const MAX_RUNS: usize = 10_000;
/// Most pedestrians on the deck at once (keeps one run's cost bounded).
pub const MAX_PEDESTRIANS_ON_DECK: usize = 20_000;
/// Longest spin-up (one crossing at v_m) [s].
pub const MAX_CROSSING_S: f64 = 3600.0;
const DURATION_RANGE: Range = Range::closed(60.0, 3600.0, "s");
/// Mode frequencies the time domain accepts: a 600-s record and 0.024-Hz
/// Welch bins cannot resolve slower modes; 50 Hz is the 0.01-s step's Nyquist.
pub const SIMULATED_FREQUENCY_RANGE: Range = Range::closed(0.1, 50.0, "Hz");
/// Largest seed: every integer up to 2⁵³ is exact in JSON's doubles.
pub const MAX_SEED: u64 = 1 << 53;

/// Which traffic model makes the pedestrians.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TrafficModel {
    /// Constant speed v_m, constant M-GESM step frequencies (validation).
    Unrestricted,
    /// The agent-based crowd (paper Section 3.1).
    Crowd,
}

/// A validated `simulate` request: the assessment input plus the Monte Carlo settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateInput {
    pub assess: AssessInput,
    pub traffic: TrafficModel,
    pub runs: usize,
    pub seed: u64,
    /// Recorded duration of each run (after the spin-up) [s].
    pub duration_s: f64,
}

/// Parses and validates a `simulate` request from JSON text.
pub fn parse_simulate_json(text: &str) -> Result<SimulateInput, Error> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| Error::input("(document)", format!("invalid JSON: {e}")))?;
    parse_simulate_value(value)
}

/// Parses and validates a `simulate` request from a JSON value: the keys
/// `traffic`, `runs`, `seed`, `duration_s` are taken out, the rest is the
/// `assess` input (unknown keys are still errors).
pub fn parse_simulate_value(mut value: serde_json::Value) -> Result<SimulateInput, Error> {
    let (traffic, runs, seed, duration) = match value.as_object_mut() {
        Some(map) => (
            map.remove("traffic"),
            map.remove("runs"),
            map.remove("seed"),
            map.remove("duration_s"),
        ),
        None => (None, None, None, None),
    };
    let assess = parse_assess_value(value)?;
    if let Some(option) = assess.remedies.pedestrian_mass {
        if option.rule != PedestrianMassRule::Exclude {
            return Err(Error::input(
                "pedestrian_mass",
                "the time-domain simulation uses the empty deck's modes: only \"exclude\" is simulated",
            ));
        }
    }
    let traffic = parse_traffic(traffic)?;
    let runs = match runs {
        None => DEFAULT_RUNS,
        Some(v) => whole_number("runs", &v, 1, MAX_RUNS as u64)? as usize,
    };
    let seed = match seed {
        None => DEFAULT_SEED,
        Some(v) => whole_number("seed", &v, 0, MAX_SEED)?,
    };
    let duration_s = match duration {
        None => DEFAULT_DURATION_S,
        Some(v) => match v.as_f64() {
            Some(d) => DURATION_RANGE.check("duration_s", Some(d))?,
            None => {
                return Err(Error::input(
                    "duration_s",
                    "must be a number in [60, 3600] s",
                ))
            }
        },
    };
    for (i, mode) in assess.bridge.modes.iter().enumerate() {
        SIMULATED_FREQUENCY_RANGE.check(
            &format!("bridge.modes[{i}].frequency_hz"),
            Some(mode.frequency_hz),
        )?;
    }
    let input = SimulateInput {
        assess,
        traffic,
        runs,
        seed,
        duration_s,
    };
    for (i, schedule) in input.density_schedules().iter().enumerate() {
        let field = if input.assess.loads[i].traffic_class.is_some() {
            format!("traffic_classes[{i}]")
        } else {
            format!("densities_ped_m2[{i}]")
        };
        if schedule.traffic.pedestrians > MAX_PEDESTRIANS_ON_DECK {
            return Err(Error::input(
                field,
                format!(
                    "gives {} pedestrians on the deck: the simulation allows at most {MAX_PEDESTRIANS_ON_DECK}",
                    schedule.traffic.pedestrians
                ),
            ));
        }
        let crossing = schedule.traffic.crossing_time_s();
        if crossing.is_nan() || crossing > MAX_CROSSING_S {
            return Err(Error::input(
                field,
                format!(
                    "one crossing at v_m = {:.4} m/s takes {:.0} s: the simulation allows at most {MAX_CROSSING_S} s",
                    schedule.traffic.speed_m_s,
                    schedule.traffic.crossing_time_s()
                ),
            ));
        }
    }
    Ok(input)
}

fn parse_traffic(value: Option<serde_json::Value>) -> Result<TrafficModel, Error> {
    let Some(value) = value else {
        return Ok(TrafficModel::Unrestricted);
    };
    let map = value.as_object().ok_or_else(|| {
        Error::input(
            "traffic",
            "must be an object: { \"model\": \"unrestricted\" | \"crowd\" }",
        )
    })?;
    if let Some(key) = map.keys().find(|k| k.as_str() != "model") {
        return Err(Error::input(
            format!("traffic.{key}"),
            "unknown field: allowed `model`",
        ));
    }
    match map.get("model").map(|m| m.as_str()) {
        None => Ok(TrafficModel::Unrestricted),
        Some(Some("unrestricted")) => Ok(TrafficModel::Unrestricted),
        Some(Some("crowd")) => Ok(TrafficModel::Crowd),
        Some(_) => Err(Error::input(
            "traffic.model",
            "allowed: \"unrestricted\" or \"crowd\"",
        )),
    }
}

/// A whole number of `value` in [min, max], or an error naming `field`.
fn whole_number(field: &str, value: &serde_json::Value, min: u64, max: u64) -> Result<u64, Error> {
    Range::closed(min as f64, max as f64, "").check_whole(field, value.as_f64())
}
