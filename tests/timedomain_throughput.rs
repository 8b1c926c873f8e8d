//! Engine throughput measured in CPU time of the running thread (Linux
//! /proc/thread-self/schedstat), for a shared, loaded machine where wall-clock
//! benchmarks (benches/timedomain.rs) are noisy. Not a timed test: ignored by
//! default, prints and asserts nothing about speed. Run with
//!
//!     cargo test --release --test timedomain_throughput -- --ignored --nocapture

// native only (processes, files, native-only dev-dependencies): not a wasm32 test
#![cfg(not(target_arch = "wasm32"))]

use footbridge_crowd::bridge::{Footbridge, Mode, ModeShape};
use footbridge_crowd::timedomain::unrestricted::UnrestrictedTraffic;
use footbridge_crowd::timedomain::{Engine, EngineWorkspace, RecordWindow, Recording};
use rand::SeedableRng;

fn thread_cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

#[test]
#[ignore]
fn engine_throughput_in_cpu_time() {
    let Some(_) = thread_cpu_ns() else {
        println!("no /proc/thread-self/schedstat here");
        return;
    };
    for modes in [1usize, 4] {
        let bridge = Footbridge {
            length_m: 60.0,
            width_m: 2.7,
            modes: (0..modes)
                .map(|k| Mode {
                    frequency_hz: 2.17 * (k + 1) as f64,
                    modal_mass_kg: 51_000.0,
                    damping_ratio: 0.005,
                    shape: ModeShape::Sine {
                        half_waves: k as u32 + 1,
                    },
                })
                .collect(),
        };
        for (pedestrians, duration_s) in
            [(50usize, 120.0), (200, 120.0), (800, 120.0), (200, 480.0)]
        {
            let (mut traffic, _) = UnrestrictedTraffic::new(60.0, 2.7, 0.7, 280.0);
            traffic.pedestrians = pedestrians;
            let samples = (duration_s / 0.2) as usize + 1;
            let loads =
                traffic.generate(samples, 0.2, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
            let engine = Engine::new(&bridge, 0.2);
            let count: u64 = loads
                .walkers
                .iter()
                .map(|w| (w.end_sample() - w.first_sample - 1) as u64 * engine.substeps() as u64)
                .sum();
            let window = RecordWindow {
                start_sample: 0,
                end_sample: samples - 1,
            };
            let (mut ws, mut rec) = (EngineWorkspace::default(), Recording::default());
            engine.run(&loads, window, &mut ws, &mut rec);
            let repeats = (200_000_000 / count).max(1);
            let start = thread_cpu_ns().unwrap();
            for _ in 0..repeats {
                engine.run(&loads, window, &mut ws, &mut rec);
            }
            let seconds = (thread_cpu_ns().unwrap() - start) as f64 * 1e-9;
            println!(
                "native engine {modes} mode(s), {pedestrians} ped x {duration_s} s: {:.1} M pedestrian-force samples per CPU-second",
                (count * repeats) as f64 / seconds / 1e6
            );
        }
    }
}
