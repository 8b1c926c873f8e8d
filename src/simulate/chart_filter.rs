//! The oscillators of a Monte Carlo design chart and one run through them:
//! per chart frequency the mode (mass, damping, shape, its damper, the
//! crowd's mass at the density) with its natural frequency swept, stepped
//! exactly as the engine steps the mode (Eq 3 exact for a force linear
//! within each 0.01-s step: [`ExactSdof`], with a damper [`ExactTwoDof`], a
//! lateral mode the lateral engine's [`LateralSdof`]), and each run's modal
//! force through all of them ([`chart_run`]). The statistics over the runs
//! are [`super::chart`]'s.

use super::request::SimulateInput;
use crate::bridge::{Direction, Mode};
use crate::dynamics::sdof::{ExactSdof, SdofState};
use crate::dynamics::two_dof::{ExactTwoDof, TwoDofState};
use crate::remedies::Damper;
use crate::signal::ensemble::RunningMoments;
use crate::timedomain::lateral::LateralSdof;
use serde::{Deserialize, Serialize};

/// One run's response at every chart frequency.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChartRun {
    /// Variance of the antinode acceleration over the recording [(m/s²)²].
    pub acceleration_variance_m2_s4: Vec<f64>,
    /// max |p̈| over the recording [m/s²].
    pub a_max_m_s2: Vec<f64>,
}

/// One chart frequency's oscillator: the mode's own step at that frequency.
#[derive(Debug, Clone)]
pub enum ChartFilter {
    Sdof(ExactSdof),
    Damper(ExactTwoDof),
    Lateral(LateralSdof),
}

impl ChartFilter {
    /// The filter of `mode` (as the density loads it, its natural frequency
    /// the chart's) for the force step `step_s`: its damper's exact 2-DOF
    /// step when `damper` is given, the lateral engine's step for a lateral mode.
    pub fn new(mode: &Mode, damper: Option<&Damper>, step_s: f64) -> Self {
        match (mode.direction, damper) {
            (Direction::Lateral, _) => ChartFilter::Lateral(LateralSdof::new(mode, step_s)),
            (Direction::Vertical, Some(d)) => {
                ChartFilter::Damper(ExactTwoDof::new(&d.device.on(mode), step_s))
            }
            (Direction::Vertical, None) => ChartFilter::Sdof(ExactSdof::new(
                mode.frequency_hz,
                mode.damping_ratio,
                mode.modal_mass_kg,
                step_s,
            )),
        }
    }
}

/// An exact step map and the acceleration it reports, as the engines use them.
trait Oscillator {
    type State: Default;
    fn step(&self, state: &mut Self::State, force_start_n: f64, force_end_n: f64);
    fn acceleration_m_s2(&self, state: &Self::State, force_n: f64) -> f64;
}

/// [`Oscillator`] for each exact step of `system => state`, forwarding to the step's own methods.
macro_rules! oscillator {
    ($($system:ident => $state:ty),* $(,)?) => {$(
        impl Oscillator for $system {
            type State = $state;
            fn step(&self, state: &mut $state, force_start_n: f64, force_end_n: f64) {
                $system::step(self, state, force_start_n, force_end_n);
            }
            fn acceleration_m_s2(&self, state: &$state, force_n: f64) -> f64 {
                $system::acceleration_m_s2(self, state, force_n)
            }
        }
    )*};
}

/// The mode's own step on the map's coordinates (p, ṗ/ω), as the engine's
/// [`ExactSdof::step`] takes it but without converting them at each step.
impl Oscillator for ExactSdof {
    type State = [f64; 2];
    fn step(&self, y: &mut [f64; 2], force_start_n: f64, force_end_n: f64) {
        self.step_scaled(y, force_start_n, force_end_n);
    }
    fn acceleration_m_s2(&self, y: &[f64; 2], force_n: f64) -> f64 {
        self.acceleration_scaled_m_s2(y, force_n)
    }
}

oscillator!(
    ExactTwoDof => TwoDofState,
    LateralSdof => SdofState,
);

/// Filters stepped side by side in [`respond_interleaved`]: independent
/// recurrences, so a core overlaps their steps instead of waiting on one.
const INTERLEAVED_FILTERS: usize = 8;

/// The responses of `maps` (each with its index into `out`) to a modal force
/// history from rest at t = 0 (`spin_up`, then `window`, one value per force
/// step), as the engine steps a mode (the first force step is the state at
/// rest; each later one is stepped from the last): the variance and max |p̈|
/// of each one's acceleration over `window`'s steps, written to `out`.
/// Every filter takes the same steps in the same order as alone, so its
/// numbers do not depend on its neighbours.
fn respond_interleaved<O: Oscillator>(
    maps: &[(usize, &O)],
    spin_up: &[f64],
    window: &[f64],
    out: &mut [[f64; 2]],
) {
    for block in maps.chunks(INTERLEAVED_FILTERS) {
        let mut states: [O::State; INTERLEAVED_FILTERS] = Default::default();
        let mut moments = [RunningMoments::default(); INTERLEAVED_FILTERS];
        let (states, moments) = (&mut states[..block.len()], &mut moments[..block.len()]);
        let mut previous = 0.0;
        for (k, &force) in spin_up.iter().chain(window).enumerate() {
            if k > 0 {
                for (state, (_, map)) in states.iter_mut().zip(block) {
                    map.step(state, previous, force);
                }
            }
            previous = force;
            if k >= spin_up.len() {
                for ((state, moment), (_, map)) in states.iter().zip(moments.iter_mut()).zip(block)
                {
                    moment.add(map.acceleration_m_s2(state, force));
                }
            }
        }
        for ((index, _), moment) in block.iter().zip(moments.iter()) {
            out[*index] = [moment.variance(), moment.max_abs()];
        }
    }
}

/// Every chart frequency's filter of mode `mode` (with its `damper`, if
/// any) at density number `density_index` of `input` (empty without a chart).
pub fn chart_filters(
    input: &SimulateInput,
    mode: &Mode,
    damper: Option<&Damper>,
    density_index: usize,
    step_s: f64,
) -> Vec<ChartFilter> {
    let Some(range) = input.chart else {
        return Vec::new();
    };
    range
        .frequencies_hz()
        .into_iter()
        .map(|frequency_hz| {
            let swept = mode.at_frequency(frequency_hz);
            let (loaded, _) = input.mode_at(&swept, density_index);
            ChartFilter::new(&loaded, damper, step_s)
        })
        .collect()
}

/// One run's chart of one mode: every filter's response to the run's modal
/// force (`spin_up` from t = 0, then the recorded `window`), each kind of
/// filter stepped interleaved, eight at a time.
pub fn chart_run(filters: &[ChartFilter], spin_up: &[f64], window: &[f64]) -> ChartRun {
    let (mut sdof, mut damper, mut lateral) = (Vec::new(), Vec::new(), Vec::new());
    for (index, filter) in filters.iter().enumerate() {
        match filter {
            ChartFilter::Sdof(map) => sdof.push((index, map)),
            ChartFilter::Damper(map) => damper.push((index, map)),
            ChartFilter::Lateral(map) => lateral.push((index, map)),
        }
    }
    let mut out = vec![[0.0; 2]; filters.len()];
    respond_interleaved(&sdof, spin_up, window, &mut out);
    respond_interleaved(&damper, spin_up, window, &mut out);
    respond_interleaved(&lateral, spin_up, window, &mut out);
    ChartRun {
        acceleration_variance_m2_s4: out.iter().map(|[variance, _]| *variance).collect(),
        a_max_m_s2: out.iter().map(|[_, a_max]| *a_max).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::ensemble;

    /// Eleven filters (a block of eight and one of three), each against the
    /// engine's own stepping of that oscillator alone ([`ExactSdof::step`] on
    /// (p, ṗ) and a two-pass variance): the interleaved, buffer-free chart
    /// gives every filter's variance and peak to rounding.
    #[test]
    fn interleaved_filters_equal_each_filter_stepped_alone_by_the_engine() {
        let step_s = 0.01;
        let maps: Vec<ExactSdof> = (0..11)
            .map(|i| ExactSdof::new(1.5 + 0.1 * i as f64, 0.005, 51_000.0, step_s))
            .collect();
        let force = |k: usize| 300.0 * (2.0 * std::f64::consts::PI * 1.9 * k as f64 * step_s).sin();
        let spin_up: Vec<f64> = (0..2_000).map(force).collect();
        let window: Vec<f64> = (2_000..8_000).map(force).collect();
        let indexed: Vec<(usize, &ExactSdof)> = maps.iter().enumerate().collect();
        let mut out = vec![[0.0; 2]; maps.len()];
        respond_interleaved(&indexed, &spin_up, &window, &mut out);
        for (map, [variance, a_max]) in maps.iter().zip(&out) {
            let mut state = SdofState::default();
            let mut accelerations = Vec::new();
            for (k, pair) in spin_up
                .iter()
                .chain(&window)
                .collect::<Vec<_>>()
                .windows(2)
                .enumerate()
            {
                map.step(&mut state, *pair[0], *pair[1]);
                if k + 1 >= spin_up.len() {
                    accelerations.push(map.acceleration_m_s2(&state, *pair[1]));
                }
            }
            let alone = [
                ensemble::variance(&accelerations),
                ensemble::max_abs(&accelerations),
            ];
            assert_eq!(accelerations.len(), window.len());
            assert!(
                (variance - alone[0]).abs() <= 1e-12 * alone[0],
                "{variance} vs {}",
                alone[0]
            );
            assert!(
                (a_max - alone[1]).abs() <= 1e-12 * alone[1],
                "{a_max} vs {}",
                alone[1]
            );
        }
    }
}
