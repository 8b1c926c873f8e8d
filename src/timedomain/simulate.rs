//! The Monte Carlo study of the time-domain approach (paper Sections 2.1 and
//! 3.3), the one entry point both boundaries call for `simulate`.
//!
//! Built for distribution: [`run_one`] computes ONE run from (input,
//! density index, run index) alone — its random stream is derived from
//! (seed, density index, run index), never from how many runs came before —
//! and [`aggregate`] averages any collection of [`RunResult`]s (serialisable,
//! so browser workers can hand them back as JSON). [`simulate`] is the
//! sequential composition of the two, so splitting runs across workers
//! gives the same report.

use crate::assess::LoadModel;
use crate::bridge::Mode;
use crate::error::InputError;
use crate::input::{parse_assess_value, AssessInput, Range};
use crate::signal::ensemble;
use crate::signal::histogram::Histogram;
use crate::signal::welch::{self, Welch, WELCH_WINDOW_SAMPLES};
use crate::spectral::GaussianStepPdf;
use crate::spectral::{peak, response};
use crate::timedomain::calibration::{calibrated_mgesm, CalibratedMgesm};
use crate::timedomain::crowd_traffic::{self, CrowdRunStats};
use crate::timedomain::engine::{Engine, EngineWorkspace, RecordWindow, Recording};
use crate::timedomain::trajectory::CROWD_SAMPLE_INTERVAL_S;
use crate::timedomain::unrestricted::UnrestrictedTraffic;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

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
pub fn parse_simulate_json(text: &str) -> Result<SimulateInput, InputError> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| InputError::new("(document)", format!("invalid JSON: {e}")))?;
    parse_simulate_value(value)
}

/// Parses and validates a `simulate` request from a JSON value: the keys
/// `traffic`, `runs`, `seed`, `duration_s` are taken out, the rest is the
/// `assess` input (unknown keys are still errors).
pub fn parse_simulate_value(mut value: serde_json::Value) -> Result<SimulateInput, InputError> {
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
                return Err(InputError::new(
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
    for (i, plan) in input.density_plans().iter().enumerate() {
        let field = if input.assess.loads[i].traffic_class.is_some() {
            format!("traffic_classes[{i}]")
        } else {
            format!("densities_ped_m2[{i}]")
        };
        if plan.traffic.pedestrians > MAX_PEDESTRIANS_ON_DECK {
            return Err(InputError::new(
                field,
                format!(
                    "gives {} pedestrians on the deck: the simulation allows at most {MAX_PEDESTRIANS_ON_DECK}",
                    plan.traffic.pedestrians
                ),
            ));
        }
        let crossing = plan.traffic.crossing_time_s();
        if crossing.is_nan() || crossing > MAX_CROSSING_S {
            return Err(InputError::new(
                field,
                format!(
                    "one crossing at v_m = {:.4} m/s takes {:.0} s: the simulation allows at most {MAX_CROSSING_S} s",
                    plan.traffic.speed_m_s,
                    plan.traffic.crossing_time_s()
                ),
            ));
        }
    }
    Ok(input)
}

fn parse_traffic(value: Option<serde_json::Value>) -> Result<TrafficModel, InputError> {
    let Some(value) = value else {
        return Ok(TrafficModel::Unrestricted);
    };
    let map = value.as_object().ok_or_else(|| {
        InputError::new(
            "traffic",
            "must be an object: { \"model\": \"unrestricted\" | \"crowd\" }",
        )
    })?;
    if let Some(key) = map.keys().find(|k| k.as_str() != "model") {
        return Err(InputError::new(
            format!("traffic.{key}"),
            "unknown field: allowed `model`",
        ));
    }
    match map.get("model").map(|m| m.as_str()) {
        None => Ok(TrafficModel::Unrestricted),
        Some(Some("unrestricted")) => Ok(TrafficModel::Unrestricted),
        Some(Some("crowd")) => Ok(TrafficModel::Crowd),
        Some(_) => Err(InputError::new(
            "traffic.model",
            "allowed: \"unrestricted\" or \"crowd\"",
        )),
    }
}

fn whole_number(
    field: &str,
    value: &serde_json::Value,
    min: u64,
    max: u64,
) -> Result<u64, InputError> {
    let message = || format!("must be a whole number in [{min}, {max}]");
    let number = value
        .as_f64()
        .ok_or_else(|| InputError::new(field, message()))?;
    if number.fract() != 0.0 || number < min as f64 || number > max as f64 {
        return Err(InputError::new(
            field,
            format!("{number} is out of range: {}", message()),
        ));
    }
    Ok(number as u64)
}

/// Everything one density's runs share.
#[derive(Debug, Clone)]
pub struct DensityPlan {
    pub density_ped_m2: f64,
    pub traffic: UnrestrictedTraffic,
    /// Trajectory samples of a run.
    pub samples: usize,
    pub window: RecordWindow,
    pub warnings: Vec<String>,
}

impl SimulateInput {
    /// The plan of every density, in input order.
    pub fn density_plans(&self) -> Vec<DensityPlan> {
        let bridge = &self.assess.bridge;
        let dt = CROWD_SAMPLE_INTERVAL_S;
        self.assess
            .loads
            .iter()
            .map(|load| {
                let (traffic, warnings) = UnrestrictedTraffic::new(
                    bridge.length_m,
                    bridge.width_m,
                    load.density_ped_m2,
                    self.assess.constants.force_amplitude_n,
                );
                let spin_up = traffic.crossing_time_s();
                let start_sample = if spin_up.is_finite() {
                    (spin_up / dt).ceil() as usize
                } else {
                    0
                };
                let end_sample = start_sample + (self.duration_s / dt).round() as usize;
                DensityPlan {
                    density_ped_m2: load.density_ped_m2,
                    traffic,
                    samples: end_sample + 1,
                    window: RecordWindow {
                        start_sample,
                        end_sample,
                    },
                    warnings,
                }
            })
            .collect()
    }

    /// Highest frequency of the reported spectra: 1.25 × the highest mode,
    /// at least 5 Hz, at most Nyquist [Hz].
    pub fn psd_max_hz(&self) -> f64 {
        let highest = self
            .assess
            .bridge
            .modes
            .iter()
            .fold(0.0_f64, |m, mode| m.max(mode.frequency_hz));
        (1.25 * highest).clamp(5.0, 0.5 / crate::timedomain::FORCE_STEP_S)
    }
}

/// Every distinct warning of the density plans, once, in order.
pub fn distinct_warnings(plans: &[DensityPlan]) -> Vec<String> {
    let mut warnings: Vec<String> = Vec::new();
    for w in plans.iter().flat_map(|p| p.warnings.iter()) {
        if !warnings.contains(w) {
            warnings.push(w.clone());
        }
    }
    warnings
}

/// The random stream of one run: ChaCha8 keyed by (seed, density index),
/// stream = run index. Independent of every other run, on every platform.
pub fn run_rng(seed: u64, density_index: usize, run_index: usize) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&(density_index as u64).to_le_bytes());
    let mut rng = ChaCha8Rng::from_seed(key);
    rng.set_stream(run_index as u64);
    rng
}

/// One mode's numbers from one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRun {
    /// Variance of F_j over the recording [N²].
    pub modal_force_variance_n2: f64,
    /// Variance of the antinode acceleration [(m/s²)²].
    pub acceleration_variance_m2_s4: f64,
    /// max |p̈| over the recording [m/s²].
    pub a_max_m_s2: f64,
    /// Σ S Δf and Σ n S Δf of the whole one-sided force psd.
    pub modal_force_psd_moments: [f64; 2],
    /// Welch psd of F_j, bins 0 … the reported band [N²/Hz].
    pub modal_force_psd_n2_per_hz: Vec<f64>,
    /// Welch psd of the acceleration, same bins [(m/s²)²/Hz].
    pub acceleration_psd_m2_s4_per_hz: Vec<f64>,
}

/// One run's results: what a worker hands back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    pub density_index: usize,
    pub run_index: usize,
    /// Step frequencies of pedestrians on the deck, one per pedestrian per 0.2-s sample.
    pub step_frequency: Histogram,
    /// Mean number of pedestrians on the deck over the recording.
    pub pedestrians_on_deck: f64,
    pub modes: Vec<ModeRun>,
    /// The crowd run's own T_full statistics (crowd traffic only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crowd: Option<CrowdRunStats>,
}

/// Reusable buffers for [`run_one`].
#[derive(Debug)]
pub struct RunWorkspace {
    engine: EngineWorkspace,
    recording: Recording,
    welch: Welch,
    psd: Vec<f64>,
}

impl Default for RunWorkspace {
    fn default() -> Self {
        let welch = Welch::new(WELCH_WINDOW_SAMPLES);
        RunWorkspace {
            psd: vec![0.0; welch.bins()],
            engine: EngineWorkspace::default(),
            recording: Recording::default(),
            welch,
        }
    }
}

/// Runs number `run_index` of density number `density_index`.
pub fn run_one(
    input: &SimulateInput,
    density_index: usize,
    run_index: usize,
    workspace: &mut RunWorkspace,
) -> Result<RunResult, InputError> {
    let plan = input
        .density_plans()
        .into_iter()
        .nth(density_index)
        .ok_or_else(|| InputError::new("density_index", "no such density"))?;
    let engine = Engine::new(&input.assess.bridge, CROWD_SAMPLE_INTERVAL_S);
    run_planned(input, &engine, &plan, density_index, run_index, workspace)
}

fn run_planned(
    input: &SimulateInput,
    engine: &Engine,
    plan: &DensityPlan,
    density_index: usize,
    run_index: usize,
    ws: &mut RunWorkspace,
) -> Result<RunResult, InputError> {
    let mut rng = run_rng(input.seed, density_index, run_index);
    // Each model gives the loads of the run and the samples to record.
    let mut crowd_stats = None;
    let (loads, window) = match input.traffic {
        TrafficModel::Unrestricted => (
            plan.traffic
                .generate(plan.samples, engine.sample_interval_s(), &mut rng),
            plan.window,
        ),
        TrafficModel::Crowd => {
            let bridge = &input.assess.bridge;
            let (loads, window, own) = crowd_traffic::crowd_loads(
                bridge.length_m,
                bridge.width_m,
                plan.density_ped_m2,
                input.assess.constants.force_amplitude_n,
                &mut rng,
            )?;
            crowd_stats = Some(own);
            (loads, window)
        }
    };
    engine.run(&loads, window, &mut ws.engine, &mut ws.recording);
    let mut result = reduce_recording(input, window, density_index, run_index, ws);
    result.crowd = crowd_stats;
    Ok(result)
}

/// Reduces a run's recording to its statistics and spectra.
fn reduce_recording(
    input: &SimulateInput,
    window: RecordWindow,
    density_index: usize,
    run_index: usize,
    ws: &mut RunWorkspace,
) -> RunResult {
    let dt = ws.recording.force_step_s;
    let bin_hz = ws.welch.bin_frequency_hz(1, dt);
    let band_bins = ((input.psd_max_hz() / bin_hz).floor() as usize + 1).min(ws.welch.bins());
    let recording = &ws.recording;
    let modes = recording
        .modal_force_n
        .iter()
        .zip(&recording.acceleration_m_s2)
        .map(|(force, acceleration)| {
            ws.welch.psd_into(force, dt, &mut ws.psd);
            let (m0, m1) = welch::moments(&ws.psd, bin_hz);
            let force_psd = ws.psd[..band_bins].to_vec();
            ws.welch.psd_into(acceleration, dt, &mut ws.psd);
            ModeRun {
                modal_force_variance_n2: ensemble::variance(force),
                acceleration_variance_m2_s4: ensemble::variance(acceleration),
                a_max_m_s2: ensemble::max_abs(acceleration),
                modal_force_psd_moments: [m0, m1],
                modal_force_psd_n2_per_hz: force_psd,
                acceleration_psd_m2_s4_per_hz: ws.psd[..band_bins].to_vec(),
            }
        })
        .collect();
    let window_samples = window.end_sample.saturating_sub(window.start_sample);
    RunResult {
        density_index,
        run_index,
        pedestrians_on_deck: recording.step_frequency_hz.count as f64
            / window_samples.max(1) as f64,
        step_frequency: recording.step_frequency_hz.clone(),
        modes,
        crowd: None,
    }
}

/// Step-frequency statistics over runs (paper Section 3.2, Figure 3).
#[derive(Debug, Clone, Serialize)]
pub struct StepFrequencyStats {
    /// Gaussian fit (moments) of all on-deck samples of all runs [Hz].
    pub mean_hz: f64,
    pub std_hz: f64,
    pub histogram: HistogramReport,
}

#[derive(Debug, Clone, Serialize)]
pub struct HistogramReport {
    pub bin_width_hz: f64,
    pub bin_centre_hz: Vec<f64>,
    pub density_per_hz: Vec<f64>,
    /// The Gaussian fit (`mean_hz`, `std_hz`) at the bin centres [1/Hz] (Figure 3).
    pub gaussian_fit_per_hz: Vec<f64>,
    /// The M-GESM Gaussian (Table 4) at the bin centres [1/Hz] (Figure 3).
    pub mgesm_per_hz: Vec<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct AccelerationStats {
    /// Mean over runs of each run's σ of the antinode acceleration [m/s²].
    pub sigma_mean_m_s2: f64,
    /// √(mean over runs of the variance): the ensemble σ Eq 19 predicts [m/s²].
    pub sigma_rms_m_s2: f64,
    /// Standard error of `sigma_rms_m_s2` (from the runs' variances, delta method).
    pub sigma_rms_standard_error_m_s2: f64,
    /// Mean over runs of max |p̈| [m/s²].
    pub a_max_mean_m_s2: f64,
    /// Standard error of `a_max_mean_m_s2`: the runs' sample std / √runs
    /// (0 for one run) [m/s²].
    pub a_max_standard_error_m_s2: f64,
    /// 95th percentile over runs of max |p̈| [m/s²].
    pub a_max_p95_m_s2: f64,
    /// Mean over runs of a_max / σ.
    pub peak_factor_mean: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ForcePsdReport {
    pub frequency_hz: Vec<f64>,
    pub psd_n2_per_hz: Vec<f64>,
    /// Σ n S / Σ S over the whole one-sided psd, averaged over runs [Hz].
    pub centroid_hz: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct AccelerationPsdReport {
    pub frequency_hz: Vec<f64>,
    pub psd_m2_s4_per_hz: Vec<f64>,
}

/// The spectral (M-GESM) prediction for the same mode and density, for comparison.
#[derive(Debug, Clone, Serialize)]
pub struct SpectralReference {
    pub mean_step_hz: f64,
    pub std_step_hz: f64,
    /// (αG)² Np ½⟨φ²⟩ with Np = ρBL (Eq 15) [N²].
    pub modal_force_variance_n2: f64,
    /// Eq 19 [m/s²].
    pub sigma_m_s2: f64,
    /// Eq 20-21 [m/s²].
    pub a_max_m_s2: f64,
}

/// One mode at one density, averaged over runs.
#[derive(Debug, Clone, Serialize)]
pub struct SimulatedDensity {
    pub density_ped_m2: f64,
    pub runs: usize,
    pub pedestrians_on_deck: f64,
    pub step_frequency: StepFrequencyStats,
    pub modal_force_variance_n2: f64,
    pub modal_force_variance_standard_error_n2: f64,
    pub acceleration: AccelerationStats,
    pub modal_force_psd: ForcePsdReport,
    pub acceleration_psd: AccelerationPsdReport,
    pub mgesm: SpectralReference,
    /// The M-GESM with the simulated step frequencies (their Gaussian fit, and
    /// their histogram) instead of Table 4; absent when no step frequency was recorded.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub calibrated_mgesm: Option<CalibratedMgesm>,
    /// Crowd traffic only: run means of the crowd's own T_full statistics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crowd: Option<CrowdDensityStats>,
    pub warnings: Vec<String>,
}

/// The crowd's statistics over T_full, averaged over runs (paper §3.1).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CrowdDensityStats {
    pub speed_mean_m_s: f64,
    pub deck_density_mean_ped_m2: f64,
    pub full_occupancy_s: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct SimulatedMode {
    pub index: usize,
    pub frequency_hz: f64,
    pub modal_mass_kg: f64,
    pub damping_ratio: f64,
    pub shape: String,
    pub results: Vec<SimulatedDensity>,
}

/// `simulate` output.
#[derive(Debug, Clone, Serialize)]
pub struct SimulateReport {
    pub traffic: TrafficModel,
    pub runs: usize,
    pub seed: u64,
    pub duration_s: f64,
    pub force_step_s: f64,
    pub welch_window_samples: usize,
    pub modes: Vec<SimulatedMode>,
    pub warnings: Vec<String>,
}

/// What a progress callback hears after each run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    pub density_index: usize,
    pub density_ped_m2: f64,
    pub run_index: usize,
    pub completed: usize,
    pub total: usize,
}

/// Averages `runs` (any order, any subset) of density number `density_index`
/// into one result per mode.
pub fn aggregate(
    input: &SimulateInput,
    density_index: usize,
    runs: &[RunResult],
) -> Vec<SimulatedDensity> {
    let plans = input.density_plans();
    let Some(plan) = plans.get(density_index) else {
        return Vec::new();
    };
    let bridge = &input.assess.bridge;
    let load = input.assess.loads[density_index];
    let mut ordered: Vec<&RunResult> = runs
        .iter()
        .filter(|r| r.density_index == density_index)
        .collect();
    ordered.sort_by_key(|r| r.run_index);

    let mut histogram = Histogram::new(
        crate::timedomain::engine::STEP_HISTOGRAM_LOWER_HZ,
        crate::timedomain::engine::STEP_HISTOGRAM_BIN_HZ,
        crate::timedomain::engine::STEP_HISTOGRAM_BINS,
    );
    for run in &ordered {
        histogram.merge(&run.step_frequency);
    }
    let fit = histogram.gaussian_fit();
    let occupied: Vec<usize> = match histogram.occupied_range() {
        Some((first, last)) if histogram.count > 0 => (first..=last).collect(),
        _ => Vec::new(),
    };
    let centres: Vec<f64> = occupied.iter().map(|&i| histogram.bin_centre(i)).collect();
    let gaussian_at_centres = |pdf: GaussianStepPdf| -> Vec<f64> {
        if pdf.std_hz > 0.0 {
            centres.iter().map(|&n| pdf.density_per_hz(n)).collect()
        } else {
            vec![0.0; centres.len()]
        }
    };
    let (table4_pdf, _) = crate::spectral::mgesm::step_pdf(plan.density_ped_m2, bridge.width_m);
    let step_frequency = StepFrequencyStats {
        mean_hz: fit.map_or(0.0, |f| f.mean),
        std_hz: fit.map_or(0.0, |f| f.std),
        histogram: HistogramReport {
            bin_width_hz: histogram.bin_width,
            density_per_hz: occupied.iter().map(|&i| histogram.density(i)).collect(),
            gaussian_fit_per_hz: fit.map_or_else(
                || vec![0.0; centres.len()],
                |f| {
                    gaussian_at_centres(GaussianStepPdf {
                        mean_hz: f.mean,
                        std_hz: f.std,
                    })
                },
            ),
            mgesm_per_hz: gaussian_at_centres(table4_pdf),
            bin_centre_hz: centres.clone(),
        },
    };
    let pedestrians_on_deck = ensemble::mean(
        &ordered
            .iter()
            .map(|r| r.pedestrians_on_deck)
            .collect::<Vec<_>>(),
    );
    let bin_hz = 1.0 / (WELCH_WINDOW_SAMPLES as f64 * crate::timedomain::FORCE_STEP_S);
    let crowd_runs: Vec<CrowdRunStats> = ordered.iter().filter_map(|r| r.crowd).collect();
    let crowd = (!crowd_runs.is_empty()).then(|| {
        let mean = |f: fn(&CrowdRunStats) -> f64| {
            ensemble::mean(&crowd_runs.iter().map(f).collect::<Vec<_>>())
        };
        CrowdDensityStats {
            speed_mean_m_s: mean(|c| c.speed_mean_m_s),
            deck_density_mean_ped_m2: mean(|c| c.deck_density_mean_ped_m2),
            full_occupancy_s: mean(|c| c.full_occupancy_s),
        }
    });

    bridge
        .modes
        .iter()
        .enumerate()
        .map(|(m, mode)| {
            let runs_of_mode: Vec<&ModeRun> =
                ordered.iter().filter_map(|r| r.modes.get(m)).collect();
            let pick =
                |f: fn(&ModeRun) -> f64| runs_of_mode.iter().map(|r| f(r)).collect::<Vec<f64>>();
            let force_variances = pick(|r| r.modal_force_variance_n2);
            let acc_variances = pick(|r| r.acceleration_variance_m2_s4);
            let sigmas: Vec<f64> = acc_variances.iter().map(|v| v.sqrt()).collect();
            let a_max = pick(|r| r.a_max_m_s2);
            let peak_factors: Vec<f64> = a_max
                .iter()
                .zip(&sigmas)
                .map(|(a, s)| if *s > 0.0 { a / s } else { 0.0 })
                .collect();
            let sigma_rms = ensemble::mean(&acc_variances).sqrt();
            let m0: f64 = runs_of_mode
                .iter()
                .map(|r| r.modal_force_psd_moments[0])
                .sum();
            let m1: f64 = runs_of_mode
                .iter()
                .map(|r| r.modal_force_psd_moments[1])
                .sum();
            let bins = runs_of_mode
                .iter()
                .map(|r| r.modal_force_psd_n2_per_hz.len())
                .min()
                .unwrap_or(0);
            let average = |get: fn(&ModeRun) -> &Vec<f64>| -> Vec<f64> {
                let count = runs_of_mode.len().max(1) as f64;
                (0..bins)
                    .map(|k| runs_of_mode.iter().map(|r| get(r)[k]).sum::<f64>() / count)
                    .collect()
            };
            let frequency_hz: Vec<f64> = (0..bins).map(|k| k as f64 * bin_hz).collect();

            let model = LoadModel::new(bridge, mode, load, &input.assess.constants);
            let mgesm_sigma = response::acceleration_variance_m2_s4(mode, &model.mgesm).sqrt();
            let (g, _) = peak::davenport_peak_factor(mode.frequency_hz, model.observation_time_s);
            SimulatedDensity {
                density_ped_m2: plan.density_ped_m2,
                runs: runs_of_mode.len(),
                pedestrians_on_deck,
                step_frequency: step_frequency.clone(),
                modal_force_variance_n2: ensemble::mean(&force_variances),
                modal_force_variance_standard_error_n2: ensemble::standard_error(&force_variances),
                acceleration: AccelerationStats {
                    sigma_mean_m_s2: ensemble::mean(&sigmas),
                    sigma_rms_m_s2: sigma_rms,
                    sigma_rms_standard_error_m_s2: if sigma_rms > 0.0 {
                        ensemble::standard_error(&acc_variances) / (2.0 * sigma_rms)
                    } else {
                        0.0
                    },
                    a_max_mean_m_s2: ensemble::mean(&a_max),
                    a_max_standard_error_m_s2: ensemble::standard_error(&a_max),
                    a_max_p95_m_s2: ensemble::percentile(&a_max, 95.0),
                    peak_factor_mean: ensemble::mean(&peak_factors),
                },
                modal_force_psd: ForcePsdReport {
                    frequency_hz: frequency_hz.clone(),
                    psd_n2_per_hz: average(|r| &r.modal_force_psd_n2_per_hz),
                    centroid_hz: if m0 > 0.0 { m1 / m0 } else { 0.0 },
                },
                acceleration_psd: AccelerationPsdReport {
                    frequency_hz,
                    psd_m2_s4_per_hz: average(|r| &r.acceleration_psd_m2_s4_per_hz),
                },
                mgesm: SpectralReference {
                    mean_step_hz: model.mgesm.step_pdf.mean_hz,
                    std_step_hz: model.mgesm.step_pdf.std_hz,
                    modal_force_variance_n2: model.mgesm.variance_n2(),
                    sigma_m_s2: mgesm_sigma,
                    a_max_m_s2: g * mgesm_sigma,
                },
                calibrated_mgesm: calibrated_mgesm(mode, model.mgesm.scale_n2, g, &histogram),
                crowd,
                warnings: warnings_of(plan, mode),
            }
        })
        .collect()
}

fn warnings_of(plan: &DensityPlan, _mode: &Mode) -> Vec<String> {
    plan.warnings.clone()
}

/// Checks up front that the traffic model accepts every density (the crowd
/// model has its own deck and density ranges; errors name the field).
pub fn check_traffic(input: &SimulateInput) -> Result<(), InputError> {
    if input.traffic == TrafficModel::Crowd {
        let bridge = &input.assess.bridge;
        for plan in &input.density_plans() {
            crowd_traffic::check_scenario(bridge.length_m, bridge.width_m, plan.density_ped_m2)?;
        }
    }
    Ok(())
}

/// Every run of every density on the calling thread, then
/// [`report_from_runs`]; `progress` hears after each run, in order.
pub fn simulate(
    input: &SimulateInput,
    progress: impl Fn(Progress) + Sync,
) -> Result<SimulateReport, InputError> {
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
) -> Result<SimulateReport, InputError> {
    check_traffic(input)?;
    let plans = input.density_plans();
    let engine = Engine::new(&input.assess.bridge, CROWD_SAMPLE_INTERVAL_S);
    let jobs: Vec<(usize, usize)> = (0..plans.len())
        .flat_map(|d| (0..input.runs).map(move |r| (d, r)))
        .collect();
    let runs = crate::parallel::map_in_order(
        &jobs,
        threads,
        RunWorkspace::default,
        |&(d, r), workspace| run_planned(input, &engine, &plans[d], d, r, workspace),
        |completed, run| {
            progress(Progress {
                density_index: run.density_index,
                density_ped_m2: plans[run.density_index].density_ped_m2,
                run_index: run.run_index,
                completed,
                total: jobs.len(),
            })
        },
    )?;
    Ok(report_from_runs(input, &runs))
}

/// The report of any collection of finished runs (any order, any subset, as
/// browser workers hand them back): [`aggregate`] per density, densities
/// without a finished run left out. With every run it is [`simulate`]'s report.
pub fn report_from_runs(input: &SimulateInput, runs: &[RunResult]) -> SimulateReport {
    let plans = input.density_plans();
    let per_density: Vec<Vec<SimulatedDensity>> = (0..plans.len())
        .filter(|&d| runs.iter().any(|r| r.density_index == d))
        .map(|d| aggregate(input, d, runs))
        .collect();
    let bridge = &input.assess.bridge;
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
            results: per_density
                .iter()
                .filter_map(|d| d.get(m).cloned())
                .collect(),
        })
        .collect();
    let warnings = distinct_warnings(&plans);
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
