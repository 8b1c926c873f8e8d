//! The wasm half of the native/wasm agreement check (see
//! `tests/timedomain_fixture.rs` for how the fixture is made): the core's
//! `simulate` computed inside wasm32 must give the report a native run
//! wrote. Run with
//!
//!     CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
//!       cargo test --target wasm32-unknown-unknown --test web_timedomain
//!
//! Why a tolerance at all: the engine's own arithmetic is platform-identical
//! (sin/cos from + − × only, no fused multiply-add, fixed summation order),
//! but rustfft's native kernels (SIMD, chosen at run time) and the scalar
//! wasm ones round differently in the Welch spectra (~1e-15), and the
//! Gaussian draws and the matrix exponential call libm's exp/ln, whose last
//! bit may differ. 1e-12 is far above those and far below any real error.
#![cfg(target_arch = "wasm32")]

use footbridge_crowd::timedomain::simulate::{parse_simulate_json, simulate};
use wasm_bindgen_test::*;

const INPUT: &str = include_str!("fixtures/timedomain_small.input.json");
const NATIVE_REPORT: &str = include_str!("fixtures/timedomain_small.report.json");

/// Compares the numbers of two JSON trees of the same shape (None if the
/// shapes differ). A number's difference is relative to its own magnitude,
/// or, inside an array of numbers (a spectrum), to the array's largest
/// magnitude: FFT rounding is relative to the whole transform, so the far
/// tail of a spectrum carries the rounding of its peak. Returns the worst
/// difference, how many numbers are not bit-identical, and where the worst is.
fn compare(
    a: &serde_json::Value,
    b: &serde_json::Value,
    path: &str,
) -> Option<(f64, usize, String)> {
    use serde_json::Value;
    let scalar = |x: f64, y: f64, scale: f64, at: String| {
        let diff = if x == y {
            0.0
        } else {
            (x - y).abs() / scale.max(1e-300)
        };
        Some((diff, usize::from(x != y), at))
    };
    let worse = |acc: (f64, usize, String), next: (f64, usize, String)| {
        let count = acc.1 + next.1;
        if next.0 > acc.0 {
            (next.0, count, next.2)
        } else {
            (acc.0, count, acc.2)
        }
    };
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64()?, y.as_f64()?);
            scalar(x, y, x.abs().max(y.abs()), path.to_string())
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            let numbers: Option<Vec<(f64, f64)>> = x
                .iter()
                .zip(y)
                .map(|(p, q)| Some((p.as_f64()?, q.as_f64()?)))
                .collect();
            match numbers {
                Some(pairs) if !pairs.is_empty() => {
                    let scale = pairs
                        .iter()
                        .fold(0.0_f64, |m, (p, q)| m.max(p.abs()).max(q.abs()));
                    pairs.iter().enumerate().try_fold(
                        (0.0, 0, String::new()),
                        |acc, (i, (p, q))| {
                            scalar(*p, *q, scale, format!("{path}[{i}]"))
                                .map(|next| worse(acc, next))
                        },
                    )
                }
                _ => x.iter().zip(y).enumerate().try_fold(
                    (0.0, 0, String::new()),
                    |acc, (i, (p, q))| {
                        compare(p, q, &format!("{path}[{i}]")).map(|next| worse(acc, next))
                    },
                ),
            }
        }
        (Value::Object(x), Value::Object(y)) if x.len() == y.len() => {
            x.iter().try_fold((0.0, 0, String::new()), |acc, (k, p)| {
                compare(p, y.get(k)?, &format!("{path}.{k}")).map(|next| worse(acc, next))
            })
        }
        (x, y) if x == y => Some((0.0, 0, String::new())),
        _ => None,
    }
}

#[wasm_bindgen_test]
fn wasm_simulate_matches_native_fixture() {
    let input = parse_simulate_json(INPUT).unwrap();
    let report = serde_json::to_value(simulate(&input, |_| {}).unwrap()).unwrap();
    let native: serde_json::Value = serde_json::from_str(NATIVE_REPORT).unwrap();
    let (worst, differing, at) = compare(&report, &native, "").expect("same shape");
    console_log!("wasm vs native: worst relative difference {worst:e} at {at}, {differing} numbers not bit-identical");
    assert!(
        worst < 1e-12,
        "worst relative difference {worst}, {differing} numbers differ"
    );
}

#[wasm_bindgen_test]
fn wasm_runs_are_bit_identical() {
    let input = parse_simulate_json(INPUT).unwrap();
    let a = serde_json::to_string(&simulate(&input, |_| {}).unwrap()).unwrap();
    let b = serde_json::to_string(&simulate(&input, |_| {}).unwrap()).unwrap();
    assert_eq!(a, b);
}

/// Throughput in wasm (the README's benchmark table): not a timed test —
/// ignored by default, run with `-- --include-ignored`; it prints, never asserts.
#[wasm_bindgen_test]
#[ignore]
fn wasm_engine_throughput() {
    use footbridge_crowd::bridge::{Footbridge, Mode, ModeShape};
    use footbridge_crowd::timedomain::unrestricted::UnrestrictedTraffic;
    use footbridge_crowd::timedomain::{Engine, EngineWorkspace, RecordWindow, Recording};
    use rand::SeedableRng;
    let bridge = Footbridge {
        length_m: 60.0,
        width_m: 2.7,
        modes: vec![Mode {
            frequency_hz: 2.17,
            modal_mass_kg: 51_000.0,
            damping_ratio: 0.005,
            shape: ModeShape::Sine { half_waves: 1 },
        }],
    };
    for (pedestrians, duration_s) in [(50usize, 120.0), (200, 120.0), (800, 120.0), (200, 480.0)] {
        let (mut traffic, _) = UnrestrictedTraffic::new(60.0, 2.7, 0.7, 280.0);
        traffic.pedestrians = pedestrians;
        let samples = (duration_s / 0.2) as usize + 1;
        let loads = traffic.generate(samples, 0.2, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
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
        engine.run(&loads, window, &mut ws, &mut rec); // warm up
        let repeats = 5;
        let start = js_sys::Date::now();
        for _ in 0..repeats {
            engine.run(&loads, window, &mut ws, &mut rec);
        }
        let seconds = (js_sys::Date::now() - start) / 1000.0;
        console_log!(
            "wasm engine one mode, {pedestrians} ped x {duration_s} s: {:.1} M pedestrian-force samples/s",
            (count * repeats) as f64 / seconds / 1e6
        );
    }
}
