//! Crowd statistics of paper §3.1-3.2 from one run's trajectories: the
//! full-occupancy window T_full, the mean deck density and speed over it, and
//! the step-frequency samples (Eq 10 of the 5-s moving average of speed) of
//! the pedestrians on the deck during T_full, pooled so runs can be merged.

use super::scenario::CrowdScenario;
use crate::trajectory::Trajectories;
use serde::{Deserialize, Serialize};

/// Fraction of Np = ρBL on the deck that opens and closes T_full (paper §3.1).
pub const FULL_OCCUPANCY_FRACTION: f64 = 0.95;
/// Lower edge of the step-frequency histogram \[Hz\].
pub const HISTOGRAM_FROM_HZ: f64 = 0.8;
/// Bin width of the step-frequency histogram \[Hz\].
pub const HISTOGRAM_BIN_HZ: f64 = 0.01;
/// Number of bins of the step-frequency histogram (0.8 to 2.6 Hz).
pub const HISTOGRAM_BINS: usize = 180;

/// Pooled step-frequency samples: moments and a histogram, mergeable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepFrequencyPool {
    /// Number of samples.
    pub count: u64,
    /// Sum of the samples \[Hz\].
    pub sum_hz: f64,
    /// Sum of their squares \[Hz²\].
    pub sum_sq_hz2: f64,
    /// counts per bin from [`HISTOGRAM_FROM_HZ`] in steps of [`HISTOGRAM_BIN_HZ`]
    /// (samples outside fall in the end bins).
    pub histogram: Vec<u64>,
}

impl Default for StepFrequencyPool {
    fn default() -> Self {
        StepFrequencyPool {
            count: 0,
            sum_hz: 0.0,
            sum_sq_hz2: 0.0,
            histogram: vec![0; HISTOGRAM_BINS],
        }
    }
}

impl StepFrequencyPool {
    /// Adds one step-frequency sample `n_hz` \[Hz\].
    pub fn add(&mut self, n_hz: f64) {
        self.count += 1;
        self.sum_hz += n_hz;
        self.sum_sq_hz2 += n_hz * n_hz;
        let bin = ((n_hz - HISTOGRAM_FROM_HZ) / HISTOGRAM_BIN_HZ)
            .floor()
            .clamp(0.0, (HISTOGRAM_BINS - 1) as f64);
        self.histogram[bin as usize] += 1;
    }

    /// Adds every sample of `other` (another run's pool).
    pub fn merge(&mut self, other: &StepFrequencyPool) {
        self.count += other.count;
        self.sum_hz += other.sum_hz;
        self.sum_sq_hz2 += other.sum_sq_hz2;
        for (a, b) in self.histogram.iter_mut().zip(&other.histogram) {
            *a += b;
        }
    }

    /// Mean \[Hz\] (0 when empty).
    pub fn mean_hz(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum_hz / self.count as f64
        }
    }

    /// Standard deviation \[Hz\] (population; 0 when empty).
    pub fn std_hz(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let m = self.mean_hz();
        (self.sum_sq_hz2 / self.count as f64 - m * m)
            .max(0.0)
            .sqrt()
    }

    /// Probability density per bin [1/Hz] (bin centres from [`Self::bin_centres_hz`]).
    pub fn pdf_per_hz(&self) -> Vec<f64> {
        let total = self.count.max(1) as f64 * HISTOGRAM_BIN_HZ;
        self.histogram.iter().map(|&c| c as f64 / total).collect()
    }

    /// Centre of every histogram bin \[Hz\].
    pub fn bin_centres_hz() -> Vec<f64> {
        (0..HISTOGRAM_BINS)
            .map(|k| HISTOGRAM_FROM_HZ + (k as f64 + 0.5) * HISTOGRAM_BIN_HZ)
            .collect()
    }
}

/// Statistics of one run over its full-occupancy window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunStats {
    /// Duration of T_full \[s\] (0 if the deck never held 95 % of Np).
    pub full_occupancy_s: f64,
    /// First sample of T_full.
    pub full_from_sample: usize,
    /// Last sample of T_full (equal to the first when empty).
    pub full_to_sample: usize,
    /// Mean over T_full of (pedestrians on the deck)/(BL) [ped/m²].
    pub deck_density_mean_ped_m2: f64,
    /// Mean speed of the pedestrians on the deck over T_full [m/s] (all agent-samples).
    pub speed_mean_m_s: f64,
    /// Step frequencies of the pedestrians on the deck over T_full.
    pub step_frequency: StepFrequencyPool,
}

/// Number of pedestrians on the deck [0, L] at every sample.
pub fn on_deck_counts(deck_length_m: f64, trajectories: &Trajectories) -> Vec<u32> {
    let mut on_deck = vec![0u32; trajectories.samples];
    for track in &trajectories.tracks {
        for (k, &x) in track.position_m.iter().enumerate() {
            if (0.0..=deck_length_m).contains(&x) {
                on_deck[track.first_sample + k] += 1;
            }
        }
    }
    on_deck
}

/// The samples from the first to the last with at least 95 % of the run's
/// own peak occupancy: the recording window when a crowd never reaches 95 %
/// of ρBL (its flow saturates below ρ), so the response is still taken over
/// the fullest part of the run. None for a run that never had anyone on the deck.
pub fn peak_occupancy_window(
    deck_length_m: f64,
    trajectories: &Trajectories,
) -> Option<(usize, usize)> {
    let on_deck = on_deck_counts(deck_length_m, trajectories);
    let peak = *on_deck.iter().max()?;
    if peak == 0 {
        return None;
    }
    let threshold = FULL_OCCUPANCY_FRACTION * peak as f64;
    let first = on_deck.iter().position(|&c| c as f64 >= threshold)?;
    let last = on_deck.iter().rposition(|&c| c as f64 >= threshold)?;
    (last > first).then_some((first, last))
}

/// T_full and the pooled statistics of `trajectories` for `scenario`.
pub fn run_stats(scenario: &CrowdScenario, trajectories: &Trajectories) -> RunStats {
    let l = scenario.deck_length_m;
    let samples = trajectories.samples;
    let on_deck = on_deck_counts(l, trajectories);
    let threshold = FULL_OCCUPANCY_FRACTION * scenario.deck_pedestrians();
    let full = |k: &usize| on_deck[*k] as f64 >= threshold;
    let first = (0..samples).find(full);
    let last = (0..samples).rev().find(full);
    let mut stats = RunStats {
        full_occupancy_s: 0.0,
        full_from_sample: 0,
        full_to_sample: 0,
        deck_density_mean_ped_m2: 0.0,
        speed_mean_m_s: 0.0,
        step_frequency: StepFrequencyPool::default(),
    };
    let (Some(first), Some(last)) = (first, last) else {
        return stats;
    };
    stats = window_stats(scenario, trajectories, &on_deck, first, last);
    stats.full_occupancy_s = (last - first) as f64 * trajectories.sample_interval_s;
    stats
}

/// Calls `f(track index, sample index, step frequency [Hz], speed [m/s])` for every
/// sample first..=last of a pedestrian on the deck, the step frequency being
/// Eq 10 of the 5-s moving average of speed (paper §3.2).
pub fn for_each_deck_sample(
    scenario: &CrowdScenario,
    trajectories: &Trajectories,
    first: usize,
    last: usize,
    mut f: impl FnMut(usize, usize, f64, f64),
) {
    let l = scenario.deck_length_m;
    let window = trajectories.step_frequency_window_samples();
    let (mut scratch, mut frequency) = (Vec::new(), Vec::new());
    for (index, track) in trajectories.tracks.iter().enumerate() {
        let (from, to) = (track.first_sample, track.end_sample());
        if to <= first || from > last {
            continue;
        }
        track.step_frequency_into(window, &mut scratch, &mut frequency);
        for k in from.max(first)..to.min(last + 1) {
            let j = k - from;
            if (0.0..=l).contains(&track.position_m[j]) {
                f(index, k, frequency[j], track.speed_m_s[j]);
            }
        }
    }
}

/// Mean density, speed and pooled step frequencies over samples first..=last
/// (`full_occupancy_s` left 0: the caller says whether this is T_full).
pub fn window_stats(
    scenario: &CrowdScenario,
    trajectories: &Trajectories,
    on_deck: &[u32],
    first: usize,
    last: usize,
) -> RunStats {
    let mut stats = RunStats {
        full_occupancy_s: 0.0,
        full_from_sample: first,
        full_to_sample: last,
        deck_density_mean_ped_m2: 0.0,
        speed_mean_m_s: 0.0,
        step_frequency: StepFrequencyPool::default(),
    };
    let area = scenario.deck_length_m * scenario.deck_width_m;
    let occupied: f64 = on_deck[first..=last].iter().map(|&c| c as f64).sum();
    stats.deck_density_mean_ped_m2 = occupied / ((last - first + 1) as f64 * area);
    let mut speed_sum = 0.0;
    let mut speed_count = 0u64;
    for_each_deck_sample(
        scenario,
        trajectories,
        first,
        last,
        |_, _, n_hz, speed_m_s| {
            stats.step_frequency.add(n_hz);
            speed_sum += speed_m_s;
            speed_count += 1;
        },
    );
    stats.speed_mean_m_s = if speed_count > 0 {
        speed_sum / speed_count as f64
    } else {
        0.0
    };
    stats
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::Track;

    #[test]
    fn pool_moments_match_hand_values() {
        // samples 1.5, 1.7: mean 1.6, population std 0.1
        let mut p = StepFrequencyPool::default();
        p.add(1.5);
        p.add(1.7);
        assert!((p.mean_hz() - 1.6).abs() < 1e-12);
        assert!((p.std_hz() - 0.1).abs() < 1e-9);
        let mut q = StepFrequencyPool::default();
        q.merge(&p);
        assert_eq!(q, p);
    }

    #[test]
    fn full_occupancy_window_of_a_steady_stream() {
        // deck 10 m × 1 m at ρ 0.5: Np = 5, threshold 4.75 → need 5 on the deck.
        // Pedestrians every 2 m at 1 m/s: one enters every 2 s; 5 on the deck
        // from the 5th entry on. Speed 1 m/s → Eq 10: 1.69 Hz for all.
        let scenario = CrowdScenario::new(10.0, 1.0, 0.5).unwrap();
        let dt = 0.2;
        let samples = 400;
        let tracks = (0..20)
            .map(|p| {
                let start = -2.0 * p as f64 - 6.0;
                Track {
                    first_sample: 0,
                    position_m: (0..samples).map(|k| start + k as f64 * dt).collect(),
                    speed_m_s: vec![1.0; samples],
                }
            })
            .collect();
        let t = Trajectories {
            sample_interval_s: dt,
            samples,
            tracks,
        };
        let s = run_stats(&scenario, &t);
        assert!(s.full_occupancy_s > 0.0);
        assert!((s.step_frequency.mean_hz() - 1.69).abs() < 1e-9);
        assert!(s.step_frequency.std_hz() < 1e-6);
        assert!((s.speed_mean_m_s - 1.0).abs() < 1e-12);
        // 5 or 6 on a 10 m² deck: mean density between 0.5 and 0.6
        assert!(s.deck_density_mean_ped_m2 >= 0.5 && s.deck_density_mean_ped_m2 <= 0.6);
    }

    #[test]
    fn peak_window_of_a_deck_that_never_fills() {
        // deck 10 m: three walkers at 1 m/s entering 1 s apart; all three on
        // the deck from t = 2 s (walker 3 enters) to t = 10 s (walker 1 leaves):
        // samples 10..=50 at 0.2 s
        let tracks = (0..3)
            .map(|p| Track {
                first_sample: 0,
                position_m: (0..100).map(|k| k as f64 * 0.2 - p as f64).collect(),
                speed_m_s: vec![1.0; 100],
            })
            .collect();
        let t = Trajectories {
            sample_interval_s: 0.2,
            samples: 100,
            tracks,
        };
        assert_eq!(peak_occupancy_window(10.0, &t), Some((10, 50)));
    }
}
