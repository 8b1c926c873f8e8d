//! Throughput of the time-domain engine: pedestrian-force samples per second
//! (one pedestrian at one 0.01-s force step: Eq 6, Eq 7 for one mode, plus
//! the mode's exact Eq 3 step shared by all pedestrians). Unrestricted
//! traffic on the De Gasperi deck; pedestrians × duration varied to show
//! the cost is linear. Results are recorded in the README.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use footbridge_crowd::bridge::{Footbridge, Mode, ModeShape};
use footbridge_crowd::timedomain::unrestricted::UnrestrictedTraffic;
use footbridge_crowd::timedomain::{Engine, EngineWorkspace, RecordWindow, Recording, WalkerLoads};
use rand::SeedableRng;

fn de_gasperi(modes: usize) -> Footbridge {
    Footbridge {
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
    }
}

/// Unrestricted loads with `pedestrians` on the deck for `duration_s`.
fn loads(pedestrians: usize, duration_s: f64) -> WalkerLoads {
    let (mut traffic, _) = UnrestrictedTraffic::new(60.0, 2.7, 0.7, 280.0);
    traffic.pedestrians = pedestrians;
    let samples = (duration_s / 0.2) as usize + 1;
    traffic.generate(samples, 0.2, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1))
}

/// Pedestrian-force samples the engine computes: every interval of every
/// walker (the unrestricted tracks are on the deck but for ≤ 1 sample at each end).
fn force_samples(loads: &WalkerLoads, substeps: usize) -> u64 {
    loads
        .walkers
        .iter()
        .map(|w| (w.end_sample() - w.first_sample - 1) as u64 * substeps as u64)
        .sum()
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine one mode");
    group.sample_size(10);
    let bridge = de_gasperi(1);
    for (pedestrians, duration_s) in [(50, 120.0), (200, 120.0), (800, 120.0), (200, 480.0)] {
        let loads = loads(pedestrians, duration_s);
        let engine = Engine::new(&bridge, 0.2);
        let samples = force_samples(&loads, engine.substeps());
        group.throughput(Throughput::Elements(samples));
        let mut workspace = EngineWorkspace::default();
        let mut recording = Recording::default();
        let window = RecordWindow {
            start_sample: 0,
            end_sample: loads.samples - 1,
        };
        group.bench_with_input(
            BenchmarkId::from_parameter(format!("{pedestrians} ped x {duration_s} s")),
            &loads,
            |b, loads| {
                b.iter(|| engine.run(black_box(loads), window, &mut workspace, &mut recording))
            },
        );
    }
    group.finish();

    let mut group = c.benchmark_group("engine four modes");
    group.sample_size(10);
    let bridge = de_gasperi(4);
    let loads = loads(200, 120.0);
    let engine = Engine::new(&bridge, 0.2);
    group.throughput(Throughput::Elements(force_samples(
        &loads,
        engine.substeps(),
    )));
    let mut workspace = EngineWorkspace::default();
    let mut recording = Recording::default();
    let window = RecordWindow {
        start_sample: 0,
        end_sample: loads.samples - 1,
    };
    group.bench_function("200 ped x 120 s", |b| {
        b.iter(|| engine.run(black_box(&loads), window, &mut workspace, &mut recording))
    });
    group.finish();
}

criterion_group!(timedomain, benches);
criterion_main!(timedomain);
