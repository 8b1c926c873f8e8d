//! One run of the Monte Carlo: the traffic model's loads, the engine's
//! recording (Eq 3, 5-7) and its reduction to the run's statistics and Welch
//! spectra (Section 3.3), serialisable so browser workers can hand it back.

use super::chart_filter::{chart_run, ChartRun};
use super::plan::{DensityEngines, SimulatePlan};
use super::request::{SimulateInput, TrafficModel};
use super::schedule::DensitySchedule;
use super::streams::run_rng;
use super::traffic::crowd::{self as crowd_traffic, CrowdRunStats};
use crate::dynamics::sdof::SdofState;
use crate::error::Error;
use crate::signal::ensemble;
use crate::signal::histogram::Histogram;
use crate::signal::welch::{self, Welch, WELCH_WINDOW_SAMPLES};
use crate::timedomain::{EngineWorkspace, RecordWindow, Recording, WalkerLoads};
use serde::{Deserialize, Serialize};

/// One mode's numbers from one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeRun {
    /// Variance of F_j over the recording \[N²\].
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
    /// The damper's stroke: its variance \[m²\] and max |stroke| \[m\], when the mode has a damper.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_m2_and_max_m: Option<[f64; 2]>,
    /// The run's chart of the mode, when the request has `chart`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chart: Option<ChartRun>,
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
    /// The crowd run's own statistics (crowd traffic only): T_full, the
    /// speed and density over it, the step frequencies in the Table 4 bins.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crowd: Option<CrowdRunStats>,
}

/// Reusable buffers for [`SimulatePlan::run`].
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

impl SimulatePlan {
    /// Runs number `run_index` of density number `density_index` of the
    /// plan's request, on the plan's engines: its own random stream
    /// ([`run_rng`]), the traffic model's loads, the recording and its reduction.
    pub fn run(
        &self,
        density_index: usize,
        run_index: usize,
        ws: &mut RunWorkspace,
    ) -> Result<RunResult, Error> {
        let schedule = self.schedule_of(density_index)?;
        let engines = self.engines(density_index).ok_or_else(no_density)?;
        let input = self.input();
        let engine = &engines.vertical;
        let mut rng = run_rng(input.seed, density_index, run_index);
        // Each model gives the loads of the run and the samples to record.
        let mut crowd_stats = None;
        let (loads, window) = match input.traffic {
            TrafficModel::Unrestricted => (
                schedule
                    .traffic
                    .generate(schedule.samples, engine.sample_interval_s(), &mut rng),
                schedule.window,
            ),
            TrafficModel::Crowd => {
                let (loads, window, own) = crowd_traffic::crowd_loads(
                    self.crowd_deck(schedule),
                    input.crowd_scenario,
                    input.assess.constants.force_amplitude_n,
                    self.crowd_params(),
                    &mut rng,
                )?;
                crowd_stats = Some(own);
                (loads, window)
            }
        };
        engine.run(&loads, window, &mut ws.engine, &mut ws.recording);
        record_lateral_modes(engines, &loads, window, &mut ws.recording);
        let mut result = reduce_recording(input, window, density_index, run_index, ws);
        let recording = &ws.recording;
        for (m, (mode, filters)) in result.modes.iter_mut().zip(&engines.chart).enumerate() {
            if !filters.is_empty() {
                mode.chart = Some(chart_run(
                    filters,
                    &recording.spin_up_modal_force_n[m],
                    &recording.modal_force_n[m],
                ));
            }
        }
        result.crowd = crowd_stats;
        Ok(result)
    }

    /// The crowd of run number `run_index` of density number `density_index`
    /// and its statistics, without its loads or any mode's response: the
    /// crowd, drawn from the same stream ([`run_rng`]), that [`Self::run`]
    /// loads the bridge with, for a caller that needs only the crowd
    /// (the study's cells of a width no study bridge has).
    pub fn crowd_stats(
        &self,
        density_index: usize,
        run_index: usize,
    ) -> Result<CrowdRunStats, Error> {
        let input = self.input();
        if input.traffic != TrafficModel::Crowd {
            return Err(Error::input(
                "traffic.model",
                "the crowd's statistics need \"crowd\"",
            ));
        }
        let schedule = self.schedule_of(density_index)?;
        let mut rng = run_rng(input.seed, density_index, run_index);
        let (_, own) = crowd_traffic::crowd_with_stats(
            self.crowd_deck(schedule),
            input.crowd_scenario,
            self.crowd_params(),
            &mut rng,
        )?;
        Ok(own)
    }

    /// The schedule of density number `density_index`.
    fn schedule_of(&self, density_index: usize) -> Result<&DensitySchedule, Error> {
        self.schedules().get(density_index).ok_or_else(no_density)
    }

    /// [L, B, ρ] of the crowd that walks `schedule`'s density on the deck.
    fn crowd_deck(&self, schedule: &DensitySchedule) -> [f64; 3] {
        let bridge = &self.input().assess.bridge;
        [bridge.length_m, bridge.width_m, schedule.density_ped_m2]
    }
}

/// The error of a density index past the request's last.
fn no_density() -> Error {
    Error::input("density_index", "no such density")
}

/// Replaces the recording of every lateral mode by its lateral engine's
/// ([`crate::timedomain::lateral::LateralEngine`]: the walkers' lateral force at half their step
/// frequency and, if asked for, Dallard's velocity feedback), over the same
/// force steps as the vertical engine records.
fn record_lateral_modes(
    engines: &DensityEngines,
    loads: &WalkerLoads,
    window: RecordWindow,
    recording: &mut Recording,
) {
    let substeps = engines.vertical.substeps();
    let end = window.end_sample.min(loads.samples.saturating_sub(1));
    let (from, to) = (window.start_sample.min(end) * substeps, end * substeps);
    for (m, lateral) in &engines.lateral {
        let lateral = lateral.run(loads, SdofState::default());
        recording.modal_force_n[*m].clear();
        recording.modal_force_n[*m].extend_from_slice(&lateral.modal_force_n[from..to]);
        if !engines.chart[*m].is_empty() {
            recording.spin_up_modal_force_n[*m].clear();
            recording.spin_up_modal_force_n[*m].extend_from_slice(&lateral.modal_force_n[..from]);
        }
        recording.acceleration_m_s2[*m].clear();
        recording.acceleration_m_s2[*m].extend_from_slice(&lateral.acceleration_m_s2[from..to]);
    }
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
        .zip(&recording.stroke_m)
        .map(|((force, acceleration), stroke)| {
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
                stroke_m2_and_max_m: (!stroke.is_empty())
                    .then(|| [ensemble::variance(stroke), ensemble::max_abs(stroke)]),
                chart: None,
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
