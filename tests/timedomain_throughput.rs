//! Engine throughput measured in CPU time of the running thread (Linux
//! /proc/thread-self/schedstat), for a shared, loaded machine where wall-clock
//! benchmarks (benches/timedomain.rs) are noisy. Not a timed test: ignored by
//! default, prints and asserts nothing about speed. Run with
//!
//!     cargo test --release --test timedomain_throughput -- --ignored --nocapture

// native only (processes, files, native-only dev-dependencies): not a wasm32 test
#![cfg(not(target_arch = "wasm32"))]

use footbridge_crowd::timedomain::{EngineWorkspace, Recording};

#[path = "common/throughput_case.rs"]
mod throughput_case;
use throughput_case::{ThroughputCase, CASES};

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
        for (pedestrians, duration_s) in CASES {
            let case = ThroughputCase::new(modes, pedestrians, duration_s);
            let (engine, loads, window, count) =
                (&case.engine, &case.loads, case.window, case.force_samples);
            let (mut ws, mut rec) = (EngineWorkspace::default(), Recording::default());
            engine.run(loads, window, &mut ws, &mut rec);
            let repeats = (200_000_000 / count).max(1);
            let start = thread_cpu_ns().unwrap();
            for _ in 0..repeats {
                engine.run(loads, window, &mut ws, &mut rec);
            }
            let seconds = (thread_cpu_ns().unwrap() - start) as f64 * 1e-9;
            println!(
                "native engine {modes} mode(s), {pedestrians} ped x {duration_s} s: {:.1} M pedestrian-force samples per CPU-second",
                (count * repeats) as f64 / seconds / 1e6
            );
        }
    }
}
