//! The time-domain engine's throughput case of the bench (native and
//! wasm32): unrestricted traffic at ρ 0.7 on the De Gasperi deck,
//! pedestrians × duration varied to show the cost is linear.

use footbridge_crowd::bridge::{Footbridge, Mode, ModeShape};
use footbridge_crowd::simulate::traffic::unrestricted::UnrestrictedTraffic;
use footbridge_crowd::timedomain::{Engine, RecordWindow, WalkerLoads};
use rand::SeedableRng;

/// (pedestrians on the deck, recorded duration [s]) of the README's table.
pub const CASES: [(usize, f64); 4] = [(50, 120.0), (200, 120.0), (800, 120.0), (200, 480.0)];

/// The De Gasperi deck with `modes` modes: mode k at (k+1)·2.17 Hz, k+1 half-waves.
pub fn de_gasperi(modes: usize) -> Footbridge {
    Footbridge {
        mass_per_m_kg: None,
        length_m: 60.0,
        width_m: 2.7,
        modes: (0..modes)
            .map(|k| Mode {
                direction: footbridge_crowd::bridge::Direction::Vertical,
                frequency_hz: 2.17 * (k + 1) as f64,
                modal_mass_kg: 51_000.0,
                damping_ratio: 0.005,
                shape: ModeShape::Sine {
                    half_waves: k as u32 + 1,
                },
            })
            .collect(),
    }
}

/// One case ready to run: the engine, its loads, the whole record window, and
/// how many pedestrian-force samples one run computes.
pub struct ThroughputCase {
    pub engine: Engine,
    pub loads: WalkerLoads,
    pub window: RecordWindow,
    /// Every 0.01-s interval of every walker (the unrestricted tracks are on
    /// the deck but for ≤ 1 sample at each end).
    pub force_samples: u64,
}

impl ThroughputCase {
    pub fn new(modes: usize, pedestrians: usize, duration_s: f64) -> Self {
        let (mut traffic, _) = UnrestrictedTraffic::new(60.0, 2.7, 0.7, 280.0);
        traffic.pedestrians = pedestrians;
        let samples = (duration_s / 0.2) as usize + 1;
        let loads = traffic.generate(samples, 0.2, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
        let engine = Engine::new(&de_gasperi(modes), 0.2);
        let force_samples = loads
            .walkers
            .iter()
            .map(|w| (w.end_sample() - w.first_sample - 1) as u64 * engine.substeps() as u64)
            .sum();
        let window = RecordWindow {
            start_sample: 0,
            end_sample: samples - 1,
        };
        ThroughputCase {
            engine,
            loads,
            window,
            force_samples,
        }
    }
}
