//! `make fuzz`: random assessment documents through parse → assess → checked
//! JSON, and through the `simulate` request's parsing, as a fuzzer would
//! draw them: numbers log-uniform inside the ranges the input allows
//! (`footbridge_crowd::input`'s `Range`s, not copies), at their edges, just
//! outside them, and specials (0, negatives, huge, null, strings), over every
//! key of the input (modes vertical or lateral, design codes, dampers,
//! targets, the pedestrians' mass). It
//! reports panics, valid inputs refused (a document valid by construction
//! that fails to parse, or whose report holds a non-finite number) and the
//! slowest document. Not part of `make test`; figures in docs/testing.md.
//!
//!     cargo run --release --example fuzz -- [--documents N] [--seed S] [--threads T]

use footbridge_crowd::error::Range;
use footbridge_crowd::input::remedies::{
    PEDESTRIAN_MASS_RANGE, TARGET_LIMIT_RANGE, TMD_DAMPING_RATIO_RANGE, TMD_FREQUENCY_RATIO_RANGE,
    TMD_MASS_RATIO_RANGE,
};
use footbridge_crowd::input::{
    parse_assess_value, CROSSINGS_RANGE, DAMPING_RANGE, DENSITY_RANGE, FORCE_RANGE,
    FREQUENCY_RANGE, LENGTH_RANGE, LOCK_IN_COEFFICIENT_RANGE, MASS_PER_M_RANGE, MASS_RANGE,
    SEPARATION_RANGE, UK_NA_K1_RANGE, UK_NA_K2_RANGE, UK_NA_K3_RANGE, UK_NA_K4_RANGE, WIDTH_RANGE,
};
use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::simulate::parse_simulate_value;
use footbridge_crowd::{assess, AssessOptions};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

/// Largest sampled mode shape the fuzzer draws (the allowed maximum is
/// 1001 stations; GESM's admittance makes those documents seconds each).
const MAX_FUZZ_SAMPLES: usize = 12;
/// Share of numbers drawn invalid (outside their range or of the wrong kind).
const INVALID_SHARE: f64 = 0.02;

/// A document and whether every value in it is valid by construction.
struct Draw<'r> {
    rng: &'r mut ChaCha8Rng,
    valid: bool,
}

impl Draw<'_> {
    fn chance(&mut self, p: f64) -> bool {
        self.rng.random::<f64>() < p
    }

    /// A number inside `range`: log-uniform over it (uniform where it spans
    /// zero), or one of its edges (the open ones nudged inside).
    fn inside(&mut self, range: &Range) -> f64 {
        let (lo, hi) = (range.min, range.max);
        let edge = |at: f64, inclusive: bool, toward: f64| {
            if inclusive {
                at
            } else {
                let step = (toward - at).signum() * at.abs().max(f64::MIN_POSITIVE) * 1e-12;
                at + step
            }
        };
        match self.rng.random_range(0..10) {
            0 => edge(lo, range.min_inclusive, hi),
            1 => edge(hi, range.max_inclusive, lo),
            _ if lo > 0.0 => {
                let lo = if range.min_inclusive {
                    lo
                } else {
                    lo * (1.0 + 1e-12)
                };
                (lo.ln() + self.rng.random::<f64>() * (hi.ln() - lo.ln())).exp()
            }
            _ if lo == 0.0 => {
                // (0, hi]: log-uniform over 300 decades below hi
                hi * 10f64.powf(-300.0 * self.rng.random::<f64>())
            }
            _ => lo + self.rng.random::<f64>() * (hi - lo),
        }
    }

    /// A number for `range`: mostly inside it, sometimes not (then the
    /// document is not valid by construction).
    fn number(&mut self, range: &Range) -> Value {
        if !self.chance(INVALID_SHARE) {
            return json!(self.inside(range));
        }
        self.valid = false;
        match self.rng.random_range(0..6) {
            0 => json!(range.min - (range.max - range.min).abs().max(1.0)),
            1 => json!(range.max * 2.0 + 1.0),
            2 => json!(-0.0),
            3 => Value::Null,
            4 => json!("1.0"),
            _ => json!(1e308),
        }
    }

    fn shape(&mut self) -> Value {
        if self.chance(0.7) {
            let k = if self.chance(0.98) {
                self.rng.random_range(1..=20)
            } else {
                self.valid = false;
                self.rng.random_range(21..40)
            };
            return json!({ "sine_half_waves": k });
        }
        let count = self.rng.random_range(3..=MAX_FUZZ_SAMPLES);
        let values: Vec<f64> = (0..count)
            .map(|_| match self.rng.random_range(0..8) {
                0 => 0.0,
                1 => self.rng.random_range(-1e300..1e300),
                _ => self.rng.random_range(-1.5..1.5),
            })
            .collect();
        if values.iter().all(|v| *v == 0.0) {
            self.valid = false;
        }
        json!({ "samples": values })
    }

    /// A mode; `lateral` says it is lateral (its checks differ), `sine` whether
    /// its shape is a sine of one half-wave (where a damper may go anywhere
    /// between 0.2 L and 0.8 L).
    fn mode(&mut self, length: &Value) -> (Value, bool, bool) {
        let shape = self.shape();
        let mut mode = json!({
            "frequency_hz": self.number(&FREQUENCY_RANGE),
            "modal_mass_kg": self.number(&MASS_RANGE),
            "damping_ratio": self.number(&DAMPING_RANGE),
            "shape": shape,
        });
        let sine = mode["shape"]["sine_half_waves"] == json!(1);
        let lateral = self.chance(0.15);
        if lateral {
            mode["direction"] = json!("lateral");
        } else if self.chance(0.01) {
            self.valid = false;
            mode["direction"] = json!("sideways");
        }
        if self.chance(0.1) {
            mode["tmd"] = self.tmd(length, sine, lateral);
        }
        (mode, lateral, sine)
    }

    /// A tuned mass damper; valid by construction only on a one-half-wave
    /// sine between 0.2 L and 0.8 L (nearer a node a damper does nothing),
    /// and on a lateral mode only with a classical or given tuning.
    fn tmd(&mut self, length: &Value, sine: bool, lateral: bool) -> Value {
        let span = length.as_f64().unwrap_or(1.0);
        let at = self.rng.random_range(0.0..1.0f64);
        if !(sine && (0.2..=0.8).contains(&at)) {
            self.valid = false;
        }
        let tuning = match self.rng.random_range(0..50) {
            0 => {
                self.valid &= !lateral;
                json!("crowd")
            }
            1..=20 => json!("den_hartog"),
            21..=40 => json!("warburton"),
            _ => json!({ "frequency_ratio": self.number(&TMD_FREQUENCY_RATIO_RANGE),
                         "damping_ratio": self.number(&TMD_DAMPING_RATIO_RANGE) }),
        };
        json!({ "mass_ratio": self.number(&TMD_MASS_RATIO_RANGE), "position_m": at * span,
                "tuning": tuning })
    }

    /// The remedies' top-level keys: a target and the pedestrians' mass.
    fn remedies(&mut self, map: &mut serde_json::Map<String, Value>) {
        if self.chance(0.15) {
            let target = if self.chance(0.5) {
                let class = ["CL1", "CL2", "CL3"][self.rng.random_range(0..3)];
                json!({ "comfort_class": class })
            } else {
                let mut limits = json!({ "a_limit_m_s2": self.number(&TARGET_LIMIT_RANGE) });
                if self.chance(0.5) {
                    limits["lateral_a_limit_m_s2"] = self.number(&TARGET_LIMIT_RANGE);
                }
                limits
            };
            map.insert("target".into(), target);
        }
        if self.chance(0.15) {
            let choice = ["exclude", "include", "auto"][self.rng.random_range(0..3)];
            map.insert("pedestrian_mass".into(), json!(choice));
            if self.chance(0.3) {
                let mass = self.number(&PEDESTRIAN_MASS_RANGE);
                map.insert("pedestrian_mass_kg".into(), mass);
            }
        }
    }

    fn codes(&mut self) -> Value {
        let mut codes = serde_json::Map::new();
        if self.chance(0.5) {
            let class = ["I", "II", "III", "IV"][self.rng.random_range(0..4)];
            let comfort = ["maximum", "mean", "minimum"][self.rng.random_range(0..3)];
            codes.insert(
                "setra".into(),
                json!({ "class": class, "required_comfort": comfort }),
            );
        }
        if self.chance(0.5) {
            let class = ["A", "B", "C", "D"][self.rng.random_range(0..4)];
            codes.insert(
                "uk_na".into(),
                json!({ "class": class, "k1": self.number(&UK_NA_K1_RANGE),
                        "k2": self.number(&UK_NA_K2_RANGE), "k3": self.number(&UK_NA_K3_RANGE),
                        "k4": self.number(&UK_NA_K4_RANGE) }),
            );
        }
        Value::Object(codes)
    }

    /// One assessment document.
    fn document(&mut self) -> Value {
        let length = self.number(&LENGTH_RANGE);
        let width = self.number(&WIDTH_RANGE);
        let drawn: Vec<(Value, bool, bool)> = (0..self.rng.random_range(1..=2))
            .map(|_| self.mode(&length))
            .collect();
        // a sampled lateral mode needs the deck's mass per metre for the UK NA's D
        let sampled_lateral = drawn.iter().any(|(_, lateral, sine)| *lateral && !*sine);
        let modes: Vec<Value> = drawn.into_iter().map(|(mode, _, _)| mode).collect();
        let mut doc = json!({ "bridge": { "length_m": length, "width_m": width, "modes": modes } });
        if self.chance(0.2) {
            doc["bridge"]["mass_per_m_kg"] = self.number(&MASS_PER_M_RANGE);
        }
        let has_mass_per_m = doc["bridge"].get("mass_per_m_kg").is_some();
        let map = doc.as_object_mut().expect("an object");
        if self.chance(0.1) {
            let k = self.number(&LOCK_IN_COEFFICIENT_RANGE);
            map.insert("lock_in_coefficient_n_s_m".into(), k);
        }
        self.remedies(map);
        if self.chance(0.8) {
            let densities: Vec<Value> = (0..self.rng.random_range(1..=4))
                .map(|_| self.number(&DENSITY_RANGE))
                .collect();
            map.insert("densities_ped_m2".into(), json!(densities));
        } else {
            let classes = ["TC1", "TC2", "TC3", "TC4", "TC5"];
            let pick = classes[self.rng.random_range(0..5)];
            // TC1 is 15 pedestrians whatever the deck: on a tiny deck that is a jam
            let area = length.as_f64().unwrap_or(1.0) * width.as_f64().unwrap_or(1.0);
            let below_jam =
                (15.0 / area).partial_cmp(&DENSITY_RANGE.max) == Some(std::cmp::Ordering::Less);
            if pick == "TC1" && !below_jam {
                self.valid = false;
            }
            map.insert("traffic_classes".into(), json!([pick]));
        }
        for (key, range) in [
            ("force_amplitude_n", &FORCE_RANGE),
            ("separation_m", &SEPARATION_RANGE),
            ("peak_crossings", &CROSSINGS_RANGE),
        ] {
            if self.chance(0.3) {
                let value = self.number(range);
                map.insert(key.into(), value);
            }
        }
        if self.chance(0.3) {
            let codes = self.codes();
            if codes.get("uk_na").is_some() && sampled_lateral && !has_mass_per_m {
                self.valid = false;
            }
            map.insert("codes".into(), codes);
        }
        doc
    }

    /// The `simulate` keys beside a document (no physics is run: parsing only).
    fn simulate_keys(&mut self, doc: &mut Value) {
        let map = doc.as_object_mut().expect("an object");
        let model = ["unrestricted", "crowd", "other"][self.rng.random_range(0..3)];
        map.insert("traffic".into(), json!({ "model": model }));
        map.insert(
            "runs".into(),
            json!(self.rng.random_range(-2.0..20_000.0f64).round()),
        );
        map.insert(
            "seed".into(),
            json!(self.rng.random_range(0..u64::MAX >> 8)),
        );
        map.insert(
            "duration_s".into(),
            json!(self.rng.random_range(0.0..5000.0f64)),
        );
    }
}

#[derive(Default)]
struct Tally {
    documents: u64,
    valid: u64,
    panics: Vec<String>,
    refused_valid: Vec<String>,
    slowest_s: f64,
    slowest: String,
}

impl Tally {
    fn merge(&mut self, other: Tally) {
        self.documents += other.documents;
        self.valid += other.valid;
        self.panics.extend(other.panics);
        self.refused_valid.extend(other.refused_valid);
        if other.slowest_s > self.slowest_s {
            self.slowest_s = other.slowest_s;
            self.slowest = other.slowest;
        }
    }
}

/// Runs one document through parse → assess → checked JSON and `simulate`'s parser.
fn check(doc: Value, valid: bool, sim: Value, tally: &mut Tally) {
    let text = doc.to_string();
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let checked = parse_assess_value(doc).map(|input| {
            let report = assess(&input, AssessOptions { spectra: false });
            to_checked_value(&report).map(|_| ())
        });
        let _ = parse_simulate_value(sim);
        checked
    }));
    let seconds = start.elapsed().as_secs_f64();
    tally.documents += 1;
    tally.valid += valid as u64;
    if seconds > tally.slowest_s {
        tally.slowest_s = seconds;
        tally.slowest = text.clone();
    }
    match outcome {
        Err(_) => tally.panics.push(text),
        Ok(Err(error)) if valid => tally
            .refused_valid
            .push(format!("{text}\n  parse: {error}")),
        Ok(Ok(Err(error))) if valid => tally
            .refused_valid
            .push(format!("{text}\n  report: {error}")),
        Ok(_) => {}
    }
}

fn run(documents: u64, seed: u64, stream: u64) -> Tally {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    let mut tally = Tally::default();
    for _ in 0..documents {
        let mut draw = Draw {
            rng: &mut rng,
            valid: true,
        };
        let doc = draw.document();
        let mut sim = doc.clone();
        draw.simulate_keys(&mut sim);
        let valid = draw.valid;
        check(doc, valid, sim, &mut tally);
    }
    tally
}

fn flag(args: &[String], name: &str, default: u64) -> u64 {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let documents = flag(&args, "--documents", 1_000_000);
    let seed = flag(&args, "--seed", 1);
    let threads = flag(
        &args,
        "--threads",
        std::thread::available_parallelism().map_or(1, |n| n.get() as u64),
    )
    .max(1);
    std::panic::set_hook(Box::new(|_| {})); // panics are counted, not printed
    let start = Instant::now();
    let mut tally = Tally::default();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let share = documents / threads + u64::from(t < documents % threads);
                scope.spawn(move || run(share, seed, t))
            })
            .collect();
        for handle in handles {
            tally.merge(handle.join().expect("a fuzz thread"));
        }
    });
    let _ = std::panic::take_hook();
    println!(
        "{} documents ({} valid by construction) in {:.1} s on {threads} threads, seed {seed}",
        tally.documents,
        tally.valid,
        start.elapsed().as_secs_f64()
    );
    println!("panics: {}", tally.panics.len());
    println!("valid inputs refused: {}", tally.refused_valid.len());
    println!("slowest document: {:.4} s", tally.slowest_s);
    println!("  {}", tally.slowest);
    for text in tally.panics.iter().take(5) {
        println!("panic: {text}");
    }
    for text in tally.refused_valid.iter().take(10) {
        println!("refused: {text}");
    }
    if !tally.panics.is_empty() || !tally.refused_valid.is_empty() {
        std::process::exit(1);
    }
}
