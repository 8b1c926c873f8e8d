//! The plan of one `simulate` request, built once and passed down: per
//! density its schedule, each mode's tuned mass damper as `assess` designs
//! it, the engines the runs integrate (the vertical engine of the bridge the
//! density loads, with the dampers; the lateral engine of each lateral mode)
//! and the crowd model's parameters. Every run and the report of the request
//! read it; nothing below builds its own.

use super::chart_filter::{chart_filters, ChartFilter};
use super::request::SimulateInput;
use super::schedule::DensitySchedule;
use crate::bridge::Direction;
use crate::crowd::CrowdParams;
use crate::timedomain::lateral::LateralEngine;
use crate::timedomain::Engine;
use crate::trajectory::CROWD_SAMPLE_INTERVAL_S;
use std::sync::OnceLock;

/// The tuned mass dampers `assess` designs: their one path into `simulate`.
pub(crate) use crate::assess::dampers as design_dampers;
pub(crate) use crate::remedies::Damper;

/// The engines the runs of one density integrate.
#[derive(Debug, Clone)]
pub struct DensityEngines {
    /// Every mode of the bridge the density loads ([`SimulateInput::bridge_at`]),
    /// each with its damper (the exact 2-DOF step), if any.
    pub vertical: Engine,
    /// (mode index, its lateral engine) of every lateral mode: its recording
    /// replaces the vertical engine's.
    pub lateral: Vec<(usize, LateralEngine)>,
    /// Per mode, the oscillator of each chart frequency (empty without a chart).
    pub chart: Vec<Vec<ChartFilter>>,
}

/// What every run and the report of one request share.
#[derive(Debug)]
pub struct SimulatePlan {
    input: SimulateInput,
    schedules: Vec<DensitySchedule>,
    dampers: Vec<Option<Damper>>,
    crowd: CrowdParams,
    /// Built at the first run (a report alone never needs them).
    engines: OnceLock<Vec<DensityEngines>>,
}

impl SimulatePlan {
    /// The plan of `input`: its schedules and dampers, the crowd model's
    /// default parameters; the engines follow at the first run.
    pub fn new(input: SimulateInput) -> Self {
        SimulatePlan {
            schedules: input.density_schedules(),
            dampers: design_dampers(&input.assess),
            crowd: CrowdParams::default(),
            engines: OnceLock::new(),
            input,
        }
    }

    /// The same plan with the crowd model's parameters `crowd` (crowd traffic only).
    pub fn with_crowd_params(self, crowd: CrowdParams) -> Self {
        SimulatePlan { crowd, ..self }
    }

    pub fn input(&self) -> &SimulateInput {
        &self.input
    }

    /// Every density's schedule, in input order.
    pub fn schedules(&self) -> &[DensitySchedule] {
        &self.schedules
    }

    /// Each mode's damper (`None` where the input sets none).
    pub fn dampers(&self) -> &[Option<Damper>] {
        &self.dampers
    }

    pub fn crowd_params(&self) -> &CrowdParams {
        &self.crowd
    }

    /// The engines of density number `density_index` (None past the last).
    pub fn engines(&self, density_index: usize) -> Option<&DensityEngines> {
        self.engines
            .get_or_init(|| {
                (0..self.schedules.len())
                    .map(|d| self.build_engines(d))
                    .collect()
            })
            .get(density_index)
    }

    fn build_engines(&self, density_index: usize) -> DensityEngines {
        let bridge = self.input.bridge_at(density_index);
        let systems: Vec<_> = self
            .dampers
            .iter()
            .zip(&bridge.modes)
            .map(|(damper, mode)| damper.as_ref().map(|d| d.device.on(mode)))
            .collect();
        let lateral = bridge
            .modes
            .iter()
            .enumerate()
            .filter(|(_, mode)| mode.direction == Direction::Lateral)
            .map(|(m, mode)| {
                let engine = LateralEngine::new(
                    &bridge,
                    mode,
                    CROWD_SAMPLE_INTERVAL_S,
                    self.input.lateral.force_amplitude_n,
                    self.input.lateral.feedback_n_s_m,
                );
                (m, engine)
            })
            .collect();
        let vertical = Engine::new(&bridge, CROWD_SAMPLE_INTERVAL_S)
            .with_dampers(&systems)
            .with_spin_up_force(self.input.chart.is_some());
        let step_s = vertical.force_step_s();
        let chart = self
            .input
            .assess
            .bridge
            .modes
            .iter()
            .zip(&self.dampers)
            .map(|(mode, damper)| {
                chart_filters(&self.input, mode, damper.as_ref(), density_index, step_s)
            })
            .collect();
        DensityEngines {
            vertical,
            lateral,
            chart,
        }
    }
}
