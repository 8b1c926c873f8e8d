//! Throughput of the time-domain engine: pedestrian-force samples per second
//! (one pedestrian at one 0.01-s force step: Eq 6, Eq 7 for one mode, plus
//! the mode's exact Eq 3 step shared by all pedestrians). Unrestricted
//! traffic on the De Gasperi deck; pedestrians × duration varied to show
//! the cost is linear. Figures in docs/benchmarks.md.
//!
//! Native (`cargo bench --bench timedomain`): a table in CPU time of the
//! running thread (Linux /proc/thread-self/schedstat, so other processes on
//! a shared machine do not count), then criterion's wall-clock groups.
//! wasm32 (`CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
//! cargo bench --target wasm32-unknown-unknown --bench timedomain`): the same
//! cases under wasm-bindgen-test's criterion, in Node.

mod throughput_case;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use super::throughput_case::{ThroughputCase, CASES};
    use criterion::{black_box, BenchmarkId, Criterion, Throughput};
    use footbridge_crowd::timedomain::{EngineWorkspace, Recording};

    fn thread_cpu_ns() -> Option<u64> {
        let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
        text.split_whitespace().next()?.parse().ok()
    }

    /// Each case run until ~2·10⁸ samples, timed in the thread's CPU time.
    pub fn cpu_time_table() {
        if thread_cpu_ns().is_none() {
            println!("no /proc/thread-self/schedstat here: CPU-time table skipped");
            return;
        }
        println!("| modes | pedestrians × duration | M pedestrian-force samples per CPU-s |");
        println!("|---|---|---|");
        for modes in [1usize, 4] {
            for (pedestrians, duration_s) in CASES {
                let case = ThroughputCase::new(modes, pedestrians, duration_s);
                let (mut ws, mut rec) = (EngineWorkspace::default(), Recording::default());
                case.engine.run(&case.loads, case.window, &mut ws, &mut rec);
                let repeats = (200_000_000 / case.force_samples).max(1);
                let start = thread_cpu_ns().unwrap_or(0);
                for _ in 0..repeats {
                    case.engine.run(&case.loads, case.window, &mut ws, &mut rec);
                }
                let seconds = (thread_cpu_ns().unwrap_or(0) - start) as f64 * 1e-9;
                println!(
                    "| {modes} | {pedestrians} × {duration_s} s | {:.1} |",
                    (case.force_samples * repeats) as f64 / seconds / 1e6
                );
            }
        }
    }

    fn bench_case(
        group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
        name: String,
        case: ThroughputCase,
    ) {
        group.throughput(Throughput::Elements(case.force_samples));
        let (mut workspace, mut recording) = (EngineWorkspace::default(), Recording::default());
        group.bench_with_input(BenchmarkId::from_parameter(name), &case, |b, case| {
            b.iter(|| {
                case.engine.run(
                    black_box(&case.loads),
                    case.window,
                    &mut workspace,
                    &mut recording,
                )
            })
        });
    }

    pub fn wall_clock(c: &mut Criterion) {
        let mut group = c.benchmark_group("engine one mode");
        group.sample_size(10);
        for (pedestrians, duration_s) in CASES {
            let name = format!("{pedestrians} ped x {duration_s} s");
            bench_case(
                &mut group,
                name,
                ThroughputCase::new(1, pedestrians, duration_s),
            );
        }
        group.finish();

        let mut group = c.benchmark_group("engine four modes");
        group.sample_size(10);
        bench_case(
            &mut group,
            "200 ped x 120 s".into(),
            ThroughputCase::new(4, 200, 120.0),
        );
        group.finish();
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    native::cpu_time_table();
    let mut criterion = criterion::Criterion::default().configure_from_args();
    native::wall_clock(&mut criterion);
    criterion.final_summary();
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use super::throughput_case::{ThroughputCase, CASES};
    use footbridge_crowd::timedomain::{EngineWorkspace, Recording};
    use wasm_bindgen_test::{wasm_bindgen_bench, Criterion};

    #[wasm_bindgen_bench]
    fn engine_one_mode(c: &mut Criterion) {
        for (pedestrians, duration_s) in CASES {
            let case = ThroughputCase::new(1, pedestrians, duration_s);
            let (mut ws, mut rec) = (EngineWorkspace::default(), Recording::default());
            let name = format!(
                "wasm engine one mode {pedestrians} ped x {duration_s} s ({} samples)",
                case.force_samples
            );
            c.bench_function(&name, |b| {
                b.iter(|| case.engine.run(&case.loads, case.window, &mut ws, &mut rec))
            });
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
