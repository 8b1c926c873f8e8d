//! Throughput of the time-domain engine: pedestrian-force samples per second
//! (one pedestrian at one 0.01-s force step: Eq 6, Eq 7 for one mode, plus
//! the mode's exact Eq 3 step shared by all pedestrians). Unrestricted
//! traffic on the De Gasperi deck; pedestrians × duration varied to show
//! the cost is linear. Results are recorded in the README.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use footbridge_crowd::timedomain::{EngineWorkspace, Recording};

#[path = "../tests/common/throughput_case.rs"]
mod throughput_case;
use throughput_case::{ThroughputCase, CASES};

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

fn benches(c: &mut Criterion) {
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

criterion_group!(timedomain, benches);
criterion_main!(timedomain);
