//! The `unrestricted` traffic model, for validating the engine against the
//! spectral formulas: round(ρBL) pedestrians on the deck (at least one),
//! all walking at the mean speed v_m of Eq 11, each with a constant step
//! frequency drawn from the M-GESM Gaussian for (ρ, B) (Table 4) and a
//! uniform random phase. Initial positions are uniform on [0, L); whoever
//! leaves at x = L is replaced at x = 0, at that instant, by a new
//! pedestrian with new draws, so the deck always holds the same number.
//! Statistics are recorded after a spin-up of one crossing, L / v_m.

use crate::pedestrian;
use crate::spectral::{mgesm, GaussianStepPdf};
use crate::timedomain::walker::{WalkerLoad, WalkerLoads};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// The model's parameters at one density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnrestrictedTraffic {
    pub length_m: f64,
    /// Pedestrians on the deck at every instant.
    pub pedestrians: usize,
    /// v_m of Eq 11 [m/s].
    pub speed_m_s: f64,
    /// The M-GESM step-frequency pdf at (ρ, B).
    pub step_pdf: GaussianStepPdf,
    /// αG \[N\].
    pub force_amplitude_n: f64,
}

impl UnrestrictedTraffic {
    /// The model on a deck of `length_m` × `width_m` at `density_ped_m2`,
    /// with the M-GESM warnings if (ρ, B) lies outside Table 4.
    pub fn new(
        length_m: f64,
        width_m: f64,
        density_ped_m2: f64,
        force_amplitude_n: f64,
    ) -> (Self, Vec<String>) {
        let (step_pdf, warnings) = mgesm::step_pdf(density_ped_m2, width_m);
        let model = UnrestrictedTraffic {
            length_m,
            pedestrians: pedestrians_on_deck(density_ped_m2 * width_m * length_m),
            speed_m_s: pedestrian::mean_speed_m_s(density_ped_m2),
            step_pdf,
            force_amplitude_n,
        };
        (model, warnings)
    }

    /// One crossing, L / v_m \[s\]: the spin-up before recording.
    pub fn crossing_time_s(&self) -> f64 {
        self.length_m / self.speed_m_s
    }

    /// Loads for `samples` trajectory samples every `sample_interval_s`.
    /// Draws, in order: every slot's initial position, then slot by slot each
    /// pedestrian's step frequency and phase.
    pub fn generate(
        &self,
        samples: usize,
        sample_interval_s: f64,
        rng: &mut impl Rng,
    ) -> WalkerLoads {
        let length = self.length_m;
        let speed = self.speed_m_s;
        let crossing = self.crossing_time_s();
        let end_time = samples.saturating_sub(1) as f64 * sample_interval_s;
        let starts: Vec<f64> = (0..self.pedestrians)
            .map(|_| rng.random::<f64>() * length)
            .collect();
        let mut walkers = Vec::new();
        for x0 in starts {
            // the slot's first pedestrian entered at x = 0 at t = −x0 / v
            let mut entry_s = -x0 / speed;
            while entry_s < end_time {
                let z: f64 = StandardNormal.sample(rng);
                let frequency = self.step_pdf.mean_hz + self.step_pdf.std_hz * z;
                let phase = rng.random::<f64>();
                let exit_s = entry_s + crossing;
                let first = (entry_s / sample_interval_s).floor().max(0.0) as usize;
                let last = ((exit_s / sample_interval_s).ceil() as usize).min(samples - 1);
                if first < last {
                    let count = last - first + 1;
                    walkers.push(WalkerLoad {
                        first_sample: first,
                        position_m: (first..=last)
                            .map(|c| speed * (c as f64 * sample_interval_s - entry_s))
                            .collect(),
                        step_frequency_hz: vec![frequency; count],
                        force_amplitude_n: self.force_amplitude_n,
                        initial_phase_cycles: phase,
                    });
                }
                entry_s = exit_s;
            }
        }
        WalkerLoads {
            sample_interval_s,
            samples,
            walkers,
        }
    }
}

/// round(Np), at least one pedestrian (Np = ρBL).
pub fn pedestrians_on_deck(pedestrians: f64) -> usize {
    (pedestrians.round() as usize).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn deck_always_holds_round_rho_b_l() {
        // De Gasperi deck at ρ = 0.3: 48.6 → 49 pedestrians at v_m = 1.3367 m/s
        let (model, warnings) = UnrestrictedTraffic::new(60.0, 2.7, 0.3, 280.0);
        assert!(warnings.is_empty());
        assert_eq!(model.pedestrians, 49);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let loads = model.generate(1001, 0.2, &mut rng);
        for c in [0, 250, 999] {
            let on_deck = loads
                .walkers
                .iter()
                .filter(|w| (w.first_sample..w.end_sample()).contains(&c))
                .filter(|w| (0.0..60.0).contains(&w.position_m[c - w.first_sample]))
                .count();
            assert_eq!(on_deck, 49, "sample {c}");
        }
        // speed: consecutive samples 0.2 s apart are v·0.2 apart
        let w = &loads.walkers[0];
        assert!((w.position_m[1] - w.position_m[0] - 0.2 * model.speed_m_s).abs() < 1e-12);
    }
}
