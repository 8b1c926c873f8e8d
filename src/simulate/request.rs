//! The `simulate` request: the assessment input plus the Monte Carlo's own
//! keys (`traffic`, `runs`, `seed`, `duration_s`, `chart`, and for lateral
//! modes `lateral_force_amplitude_n` and `lateral_feedback_n_s_m`), parsed and
//! validated with errors that name the field, every error at once
//! ([`parse_simulate_value_all`]).

use crate::assess::ChartRange;
use crate::bridge::Direction;
use crate::crowd::ScenarioKind;
use crate::error::{object_of, AllOk, Error, Errors, Range};
use crate::input::{parse_assess_value_all, AssessInput};
use serde::Serialize;

/// Defaults of the extra `simulate` input keys.
pub const DEFAULT_RUNS: usize = 20;
pub const DEFAULT_SEED: u64 = 1;
pub const DEFAULT_DURATION_S: f64 = 600.0;
/// Most runs one request may ask for.
pub const MAX_RUNS: usize = 10_000;
/// Most pedestrians on the deck at once (keeps one run's cost bounded).
pub const MAX_PEDESTRIANS_ON_DECK: usize = 20_000;
/// Longest spin-up (one crossing at v_m) \[s\].
pub const MAX_CROSSING_S: f64 = 3600.0;
const DURATION_RANGE: Range = Range::closed(60.0, 3600.0, "s");
/// Mode frequencies the time domain accepts: a 600-s record and 0.024-Hz
/// Welch bins cannot resolve slower modes; 50 Hz is the 0.01-s step's Nyquist.
pub const SIMULATED_FREQUENCY_RANGE: Range = Range::closed(0.1, 50.0, "Hz");
/// Largest seed: every integer up to 2⁵³ is exact in JSON's doubles.
pub const MAX_SEED: u64 = 1 << 53;
/// A walker's lateral force amplitude (lateral modes) \[N\].
pub const LATERAL_FORCE_RANGE: Range = Range::open_closed(0.0, 5000.0, "N");
/// Dallard's k of the walkers' velocity feedback (lateral modes; 0: none) \[N·s/m\].
pub const LATERAL_FEEDBACK_RANGE: Range = Range::closed(0.0, 2000.0, "N·s/m");

/// How the time domain loads a lateral mode (`docs/lateral.md`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralLoading {
    /// αG of each walker's lateral force \[N\] (35 unless given).
    pub force_amplitude_n: f64,
    /// k of the term −k·Σφ(xᵢ)²·q̇ \[N·s/m\] (0, off, unless given).
    pub feedback_n_s_m: f64,
}

impl Default for LateralLoading {
    fn default() -> Self {
        LateralLoading {
            force_amplitude_n: crate::timedomain::lateral::LATERAL_FORCE_AMPLITUDE_N,
            feedback_n_s_m: 0.0,
        }
    }
}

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
    /// The crowd's scenario (`traffic.crowd.scenario`; crowd traffic only).
    pub crowd_scenario: ScenarioKind,
    pub runs: usize,
    pub seed: u64,
    /// Recorded duration of each run (after the spin-up) \[s\].
    pub duration_s: f64,
    /// The lateral modes' loading (unused without one).
    pub lateral: LateralLoading,
    /// The Monte Carlo design chart's sweep (`chart`), when asked for.
    pub chart: Option<ChartRange>,
}

/// Parses and validates a `simulate` request from JSON text: the first error.
pub fn parse_simulate_json(text: &str) -> Result<SimulateInput, Error> {
    Ok(parse_simulate_json_all(text)?)
}

/// Parses and validates a `simulate` request from JSON text: every error.
pub fn parse_simulate_json_all(text: &str) -> Result<SimulateInput, Errors> {
    parse_simulate_value_all(simulate_document(text)?)
}

/// The JSON document of a `simulate` request, not yet validated (the error
/// names the document when it is not JSON).
pub fn simulate_document(text: &str) -> Result<serde_json::Value, Error> {
    serde_json::from_str(text).map_err(|e| Error::input("(document)", format!("invalid JSON: {e}")))
}

/// Parses and validates a `simulate` request from a JSON value: the first error.
pub fn parse_simulate_value(value: serde_json::Value) -> Result<SimulateInput, Error> {
    Ok(parse_simulate_value_all(value)?)
}

/// Parses and validates a `simulate` request from a JSON value: the keys
/// `traffic`, `runs`, `seed`, `duration_s` (and the lateral loading's) are
/// taken out, the rest is the `assess` input (unknown keys are still
/// errors). Every error, the assessment input's first, then the
/// simulation's keys; checked only when the assessment input is good: its
/// lateral modes' dampers and its modes' frequencies, and (when every key
/// is good too) each density's pedestrians and crossing time.
pub fn parse_simulate_value_all(mut value: serde_json::Value) -> Result<SimulateInput, Errors> {
    let (traffic, runs, seed, duration, lateral_force, lateral_feedback, chart) =
        match value.as_object_mut() {
            Some(map) => (
                map.remove("traffic"),
                map.remove("runs"),
                map.remove("seed"),
                map.remove("duration_s"),
                map.remove("lateral_force_amplitude_n"),
                map.remove("lateral_feedback_n_s_m"),
                map.remove("chart"),
            ),
            None => (None, None, None, None, None, None, None),
        };
    let assess = parse_assess_value_all(value);
    let no_lateral_damper = assess.as_ref().map_or(Ok(()), check_no_lateral_damper);
    let runs = match runs {
        None => Ok(DEFAULT_RUNS),
        Some(v) => whole_number("runs", &v, 1, MAX_RUNS as u64).map(|runs| runs as usize),
    };
    let seed = match seed {
        None => Ok(DEFAULT_SEED),
        Some(v) => whole_number("seed", &v, 0, MAX_SEED),
    };
    let duration_s = match duration {
        None => Ok(DEFAULT_DURATION_S),
        Some(v) => match v.as_f64() {
            Some(d) => DURATION_RANGE.check("duration_s", Some(d)),
            None => Err(Error::input(
                "duration_s",
                "must be a number in [60, 3600] s",
            )),
        },
    };
    let number =
        |field: &str, value: Option<serde_json::Value>, range: Range, default: f64| match value {
            None => Ok(default),
            Some(v) => range.check(field, v.as_f64()),
        };
    let defaults = LateralLoading::default();
    let force_amplitude_n = number(
        "lateral_force_amplitude_n",
        lateral_force,
        LATERAL_FORCE_RANGE,
        defaults.force_amplitude_n,
    );
    let feedback_n_s_m = number(
        "lateral_feedback_n_s_m",
        lateral_feedback,
        LATERAL_FEEDBACK_RANGE,
        defaults.feedback_n_s_m,
    );
    let frequencies = assess.as_ref().map_or(Ok(()), check_simulated_frequencies);
    let chart = super::chart_request::parse_chart(chart);
    let (
        assess,
        (),
        (traffic, crowd_scenario),
        runs,
        seed,
        duration_s,
        (force_amplitude_n, feedback_n_s_m),
        ((), chart),
    ) = (
        assess,
        no_lateral_damper,
        parse_traffic(traffic),
        runs,
        seed,
        duration_s,
        (force_amplitude_n, feedback_n_s_m).all_ok(),
        (frequencies, chart).all_ok(),
    )
        .all_ok()?;
    let input = SimulateInput {
        assess,
        traffic,
        crowd_scenario,
        runs,
        seed,
        duration_s,
        lateral: LateralLoading {
            force_amplitude_n,
            feedback_n_s_m,
        },
        chart,
    };
    super::chart_request::check_chart_modes(
        input.chart,
        &input.assess.bridge.modes,
        input.lateral.feedback_n_s_m,
    )?;
    check_densities(&input)?;
    Ok(input)
}

/// The lateral engine has no damper: a lateral mode's `tmd` is refused.
fn check_no_lateral_damper(assess: &AssessInput) -> Result<(), Error> {
    match (0..assess.bridge.modes.len()).find(|&i| {
        assess.bridge.modes[i].direction == Direction::Lateral
            && assess.remedies.damper(i).is_some()
    }) {
        None => Ok(()),
        Some(index) => Err(Error::input(
            format!("bridge.modes[{index}].tmd"),
            "the lateral engine has no damper: `simulate` takes dampers on vertical modes only (`assess` checks a lateral mode's damper)",
        )),
    }
}

/// Every mode's frequency in [`SIMULATED_FREQUENCY_RANGE`].
fn check_simulated_frequencies(assess: &AssessInput) -> Result<(), Errors> {
    assess
        .bridge
        .modes
        .iter()
        .enumerate()
        .map(|(i, mode)| {
            SIMULATED_FREQUENCY_RANGE.check(
                &format!("bridge.modes[{i}].frequency_hz"),
                Some(mode.frequency_hz),
            )
        })
        .collect::<Vec<_>>()
        .all_ok()
        .map(|_| ())
}

/// Each density's pedestrians on the deck (at most [`MAX_PEDESTRIANS_ON_DECK`])
/// and crossing time (at most [`MAX_CROSSING_S`]), every bad density named.
fn check_densities(input: &SimulateInput) -> Result<(), Errors> {
    let checks: Vec<Result<(), Error>> = input
        .density_schedules()
        .iter()
        .enumerate()
        .map(|(i, schedule)| {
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
            Ok(())
        })
        .collect();
    checks.all_ok().map(|_| ())
}

/// `traffic`: `{ "model": "unrestricted" | "crowd", "crowd": { "scenario": "paper" | "steady" } }`,
/// the crowd's object with the crowd model only.
fn parse_traffic(value: Option<serde_json::Value>) -> Result<(TrafficModel, ScenarioKind), Error> {
    let Some(value) = value else {
        return Ok((TrafficModel::Unrestricted, ScenarioKind::Paper));
    };
    let map = object_of(
        Some(&value),
        "traffic",
        &["model", "crowd"],
        "must be an object: { \"model\": \"unrestricted\" | \"crowd\" }",
        "unknown field: allowed `model`, `crowd`",
    )?;
    let model = match map.get("model").map(|m| m.as_str()) {
        None => TrafficModel::Unrestricted,
        Some(Some("unrestricted")) => TrafficModel::Unrestricted,
        Some(Some("crowd")) => TrafficModel::Crowd,
        Some(_) => {
            return Err(Error::input(
                "traffic.model",
                "allowed: \"unrestricted\" or \"crowd\"",
            ))
        }
    };
    let scenario = match map.get("crowd") {
        None => ScenarioKind::Paper,
        Some(_) if model != TrafficModel::Crowd => {
            return Err(Error::input(
                "traffic.crowd",
                "applies to the crowd model only: give \"model\": \"crowd\"",
            ))
        }
        Some(crowd) => parse_crowd_scenario(crowd)?,
    };
    Ok((model, scenario))
}

/// `traffic.crowd`: `{ "scenario": "paper" | "steady" }` ("paper" when absent).
fn parse_crowd_scenario(crowd: &serde_json::Value) -> Result<ScenarioKind, Error> {
    let map = object_of(
        Some(crowd),
        "traffic.crowd",
        &["scenario"],
        "must be an object: { \"scenario\": \"paper\" | \"steady\" }",
        "unknown field: allowed `scenario`",
    )?;
    match map.get("scenario") {
        None => Ok(ScenarioKind::Paper),
        Some(name) => ScenarioKind::from_name("traffic.crowd.scenario", name.as_str()),
    }
}

/// A whole number of `value` in [min, max], or an error naming `field`.
fn whole_number(field: &str, value: &serde_json::Value, min: u64, max: u64) -> Result<u64, Error> {
    Range::closed(min as f64, max as f64, "").check_whole(field, value.as_f64())
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// De Gasperi's deck and first mode (paper Section 4.1).
    const BRIDGE: &str = r#""bridge": {"length_m": 60, "width_m": 2.7, "modes": [
        {"frequency_hz": 2.17, "modal_mass_kg": 51000, "damping_ratio": 0.005}]}"#;

    /// The `simulate` request of [`BRIDGE`] and `extra`, the rest of the
    /// document (empty, or starting with a comma), parsed.
    pub(in crate::simulate) fn parse(extra: &str) -> Result<SimulateInput, Error> {
        parse_simulate_json(&format!("{{{BRIDGE}{extra}}}"))
    }

    fn field_of(extra: &str) -> String {
        parse(extra).expect_err("refused").field
    }

    #[test]
    fn the_crowds_scenario_is_paper_unless_steady_is_asked_for() {
        assert_eq!(parse("").unwrap().crowd_scenario, ScenarioKind::Paper);
        let crowd = |scenario: &str| {
            parse(&format!(
                r#", "traffic": {{"model": "crowd", "crowd": {{"scenario": {scenario}}}}}"#
            ))
        };
        assert_eq!(
            crowd(r#""steady""#).unwrap().crowd_scenario,
            ScenarioKind::Steady
        );
        assert_eq!(
            crowd(r#""paper""#).unwrap().crowd_scenario,
            ScenarioKind::Paper
        );
        for bad in [r#""ring""#, "1", "null"] {
            let error = crowd(bad).unwrap_err();
            assert_eq!(error.field, "traffic.crowd.scenario", "{bad}");
            assert!(error.message.contains(r#""paper" or "steady""#));
        }
        let field = |extra: &str| field_of(extra);
        assert_eq!(
            field(r#", "traffic": {"model": "unrestricted", "crowd": {"scenario": "steady"}}"#),
            "traffic.crowd"
        );
        assert_eq!(
            field(r#", "traffic": {"model": "crowd", "crowd": "steady"}"#),
            "traffic.crowd"
        );
        assert_eq!(
            field(r#", "traffic": {"model": "crowd", "crowd": {"window_s": 9}}"#),
            "traffic.crowd.window_s"
        );
    }

    #[test]
    fn absent_keys_take_the_defaults() {
        let input = parse("").unwrap();
        assert_eq!(input.traffic, TrafficModel::Unrestricted);
        assert_eq!((input.runs, input.seed), (DEFAULT_RUNS, DEFAULT_SEED));
        assert_eq!(input.duration_s, DEFAULT_DURATION_S);
        // the paper's four densities when none are given
        assert_eq!(input.assess.loads.len(), 4);
    }

    #[test]
    fn given_keys_are_taken() {
        let input =
            parse(r#", "traffic": {"model": "crowd"}, "runs": 3, "seed": 9007199254740992, "duration_s": 60"#)
                .unwrap();
        assert_eq!(input.traffic, TrafficModel::Crowd);
        assert_eq!(
            (input.runs, input.seed, input.duration_s),
            (3, 1 << 53, 60.0)
        );
    }

    #[test]
    fn each_bad_key_is_named() {
        assert_eq!(field_of(r#", "runs": 0"#), "runs");
        assert_eq!(field_of(r#", "runs": 2.5"#), "runs");
        assert_eq!(field_of(r#", "runs": 10001"#), "runs");
        assert_eq!(field_of(r#", "seed": -1"#), "seed");
        assert_eq!(field_of(r#", "seed": 9007199254740994"#), "seed");
        assert_eq!(field_of(r#", "duration_s": 59.9"#), "duration_s");
        assert_eq!(field_of(r#", "duration_s": "600""#), "duration_s");
        assert_eq!(field_of(r#", "traffic": "crowd""#), "traffic");
        assert_eq!(
            field_of(r#", "traffic": {"model": "dense"}"#),
            "traffic.model"
        );
        assert_eq!(
            field_of(r#", "traffic": {"mode": "crowd"}"#),
            "traffic.mode"
        );
        // the rest is the assessment input, with its own checks and unknown keys
        assert_eq!(field_of(r#", "run": 2"#), "run");
    }

    #[test]
    fn the_time_domain_limits_are_checked_up_front() {
        // 50 Hz, the 0.01-s force step's Nyquist frequency, is the highest mode accepted
        let fast = r#"{"bridge": {"length_m": 60, "width_m": 2.7, "modes": [
            {"frequency_hz": 50, "modal_mass_kg": 51000, "damping_ratio": 0.005}]}}"#;
        assert!(parse_simulate_json(fast).is_ok());
        // 2000 m × 50 m at 1 ped/m² puts 100 000 pedestrians on the deck (> 20 000)
        let crowded = r#"{"bridge": {"length_m": 2000, "width_m": 50, "modes": [
            {"frequency_hz": 2, "modal_mass_kg": 51000, "damping_ratio": 0.005}]},
            "densities_ped_m2": [0.1, 1.0]}"#;
        assert_eq!(
            parse_simulate_json(crowded).unwrap_err().field,
            "densities_ped_m2[1]"
        );
        // at 5.3 ped/m² Eq 11 gives v_m = 1.34·(1 − e^(−0.354·5.4·(1/5.3 − 1/5.4))) ≈ 0.0089 m/s:
        // one 60-m crossing takes ≈ 6 700 s, over the 3 600-s limit
        let slow = format!("{{{BRIDGE}, \"densities_ped_m2\": [5.3]}}");
        let error = parse_simulate_json(&slow).unwrap_err();
        assert_eq!(error.field, "densities_ped_m2[0]");
        assert!(error.message.contains("3600"), "{}", error.message);
    }
}
