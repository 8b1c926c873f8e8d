//! The per-density schedule of a request: the unrestricted traffic of the
//! density (its pedestrians, speed and crossing time), the samples of one run
//! and the window the statistics are taken over (after one crossing's spin-up).

use super::request::SimulateInput;
use super::traffic::unrestricted::UnrestrictedTraffic;
use crate::report::distinct;
use crate::timedomain::{RecordWindow, FORCE_STEP_S};
use crate::trajectory::CROWD_SAMPLE_INTERVAL_S;

/// Everything one density's runs share.
#[derive(Debug, Clone)]
pub struct DensitySchedule {
    pub density_ped_m2: f64,
    pub traffic: UnrestrictedTraffic,
    /// Trajectory samples of a run.
    pub samples: usize,
    pub window: RecordWindow,
    pub warnings: Vec<String>,
}

impl SimulateInput {
    /// The schedule of every density, in input order.
    pub fn density_schedules(&self) -> Vec<DensitySchedule> {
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
                DensitySchedule {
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
    /// at least 5 Hz, at most Nyquist \[Hz\].
    pub fn psd_max_hz(&self) -> f64 {
        let highest = self
            .assess
            .bridge
            .modes
            .iter()
            .fold(0.0_f64, |m, mode| m.max(mode.frequency_hz));
        (1.25 * highest).clamp(5.0, 0.5 / FORCE_STEP_S)
    }
}

/// Every distinct warning of the density schedules, once, in order.
pub fn distinct_warnings(schedules: &[DensitySchedule]) -> Vec<String> {
    distinct(schedules.iter().flat_map(|s| s.warnings.iter()))
}
