//! Random streams: every run draws from its own stream, derived from the
//! request's seed and the run's (density, run) indices alone, so runs can be
//! computed in any order, on any thread or worker, with one result.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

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
