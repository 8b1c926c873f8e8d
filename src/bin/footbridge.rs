//! `footbridge`: the command-line boundary over the core. JSON in (a file or
//! `-` for stdin), JSON report on stdout; any error is one JSON line on stderr
//! `{"error": {"kind": ..., "field": ..., "message": ...}, "errors": [...]}`
//! (the first error, and every bad field of the input), exit status 2 for an
//! input, usage or I/O error and 70 for a defect (kind `internal`).

use footbridge_crowd::error::{Error, ErrorEnvelope, ErrorKind, Errors};
use footbridge_crowd::input::shape_csv::parse_shape_csv_all;
use footbridge_crowd::input::{parse_assess_json_all, MAX_MODES};
use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::simulate::{parse_simulate_json_all, simulate_threaded};
use footbridge_crowd::{assess, chart, AssessOptions, ChartRange};
use std::io::{Read, Write};
use std::process::ExitCode;

#[path = "footbridge/render.rs"]
mod render;
#[path = "footbridge/study.rs"]
mod study;

const USAGE: &str = "\
footbridge — vertical footbridge vibration under pedestrian crowds (HiVOSS, GESM, M-GESM)

USAGE:
  footbridge assess FILE.json [--spectra] [--compact]
  footbridge chart  FILE.json [--from HZ] [--to HZ] [--points N] [--compact]
  footbridge simulate FILE.json [--threads N] [--quiet] [--compact]
  footbridge shape FILE.csv --length L [--mode I] [--compact]
  footbridge study --runs N --out DIR [--shard I/N] [--threads N] [--seed S]
  footbridge merge --out DIR SHARD.json...
  footbridge --help | --version

FILE.json is the assessment input (see README); `-` reads it from stdin.
  assess   every method for every mode and density; --spectra adds the one-sided
           psd of the modal force and of the acceleration, and the step pdfs.
  chart    sweeps each mode's natural frequency (default 1.0 to 5.0 Hz, 400 points)
           and reports a_max of every method at every density.
  simulate the time-domain Monte Carlo: FILE.json is the assess input plus
           { \"traffic\": { \"model\": \"unrestricted\" }, \"runs\": 20, \"seed\": 1, \"duration_s\": 600 }
           (those defaults); runs on every core (--threads N: N threads, the same
           report); one progress line per run on stderr unless --quiet. A lateral
           mode (\"direction\": \"lateral\") also takes \"lateral_force_amplitude_n\": 35
           and \"lateral_feedback_n_s_m\": 0 (Dallard's k; docs/lateral.md).
  shape    a mode shape from CSV (`x_m, phi` or `phi` per line; docs/mode-shapes.md) for a
           span of L m: prints {\"shape\": {\"samples\": [...]}, \"stations\", \"has_x\",
           \"resampled\", \"warnings\"}, the shape ready for bridge.modes[I].shape (I: 0 by
           default, only for the field errors name).
  study    the paper's crowd study (Section 3): widths 1.5, 2.7, 4.5 m x densities
           0.3, 0.7, 1.1, 1.5 ped/m2, N runs per cell on every core; writes
           study.json, table4.csv, summary.md in DIR (with --shard I/N only
           shard-I-of-N.json, joined later by merge). Progress on stderr.
  merge    joins shard files into study.json, table4.csv and summary.md in DIR.
Errors: one JSON line on stderr {\"error\": {\"kind\", \"field\", \"message\"}, \"errors\": [...]}
(the first error, then all: every bad field of the input); exit status 2 for kind
input, usage or io, 70 for internal (a defect: please report it).
";

/// Command-line arguments after the subcommand: one positional file and flags.
struct Args {
    file: Option<String>,
    flags: Vec<(String, Option<String>)>,
}

impl Args {
    /// Splits `raw` into the file and `--flag [value]` pairs; `valued` lists
    /// the flags that take a value.
    fn parse(raw: &[String], valued: &[&str], switches: &[&str]) -> Result<Self, Error> {
        let mut file = None;
        let mut flags = Vec::new();
        let mut iter = raw.iter();
        while let Some(arg) = iter.next() {
            if arg.starts_with("--") {
                if valued.contains(&arg.as_str()) {
                    let value = iter
                        .next()
                        .ok_or_else(|| Error::usage(arg.as_str(), "needs a value"))?;
                    flags.push((arg.clone(), Some(value.clone())));
                } else if switches.contains(&arg.as_str()) {
                    flags.push((arg.clone(), None));
                } else {
                    return Err(Error::usage(
                        arg.as_str(),
                        "unknown option (see footbridge --help)",
                    ));
                }
            } else if file.is_none() {
                file = Some(arg.clone());
            } else {
                return Err(Error::usage(
                    arg.as_str(),
                    "unexpected argument: give one input file",
                ));
            }
        }
        Ok(Args { file, flags })
    }

    fn has(&self, name: &str) -> bool {
        self.flags.iter().any(|(n, _)| n == name)
    }

    fn value(&self, name: &str) -> Option<&str> {
        self.flags
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .and_then(|(_, v)| v.as_deref())
    }

    fn number(&self, name: &str, default: f64) -> Result<f64, Error> {
        match self.value(name) {
            None => Ok(default),
            Some(text) => text
                .parse::<f64>()
                .map_err(|_| Error::usage(name, format!("'{text}' is not a number"))),
        }
    }

    fn input_text(&self) -> Result<String, Error> {
        let path = self
            .file
            .as_deref()
            .ok_or_else(|| Error::usage("FILE", "give the input JSON file, or - for stdin"))?;
        if path == "-" {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| Error::io("FILE", format!("cannot read stdin: {e}")))?;
            Ok(text)
        } else {
            std::fs::read_to_string(path)
                .map_err(|e| Error::io("FILE", format!("cannot read {path}: {e}")))
        }
    }
}

/// `merge --out DIR FILE...`: many positional files.
struct MultiArgs {
    out: String,
    files: Vec<String>,
}

impl MultiArgs {
    fn parse(raw: &[String]) -> Result<Self, Error> {
        let (mut out, mut files) = (None, Vec::new());
        let mut iter = raw.iter();
        while let Some(arg) = iter.next() {
            if arg == "--out" {
                out = Some(
                    iter.next()
                        .ok_or_else(|| Error::usage("--out", "needs a value"))?
                        .clone(),
                );
            } else if arg.starts_with("--") {
                return Err(Error::usage(
                    arg.as_str(),
                    "unknown option (see footbridge --help)",
                ));
            } else {
                files.push(arg.clone());
            }
        }
        let out = out.ok_or_else(|| Error::usage("--out", "give the output directory"))?;
        if files.is_empty() {
            return Err(Error::usage("FILE", "give one or more shard files"));
        }
        Ok(MultiArgs { out, files })
    }
}

fn run(argv: &[String]) -> Result<String, Errors> {
    let (command, rest) = argv.split_first().ok_or_else(|| {
        Error::usage(
            "command",
            "missing: assess, chart or simulate (see footbridge --help)",
        )
    })?;
    let value = match command.as_str() {
        "assess" => {
            let args = Args::parse(rest, &[], &["--spectra", "--compact"])?;
            let input = parse_assess_json_all(&args.input_text()?)?;
            let report = assess(
                &input,
                AssessOptions {
                    spectra: args.has("--spectra"),
                },
            );
            (to_checked_value(&report)?, args.has("--compact"))
        }
        "chart" => {
            let args = Args::parse(rest, &["--from", "--to", "--points"], &["--compact"])?;
            let points = args.number("--points", 400.0)?;
            if points.fract() != 0.0 || points < 0.0 {
                return Err(Error::usage(
                    "--points",
                    format!("{points} is not a whole number"),
                )
                .into());
            }
            let range = ChartRange::new_all(
                args.number("--from", 1.0)?,
                args.number("--to", 5.0)?,
                points as usize,
            )
            .map_err(|errors| errors.map(|e| Error::usage(format!("--{}", e.field), e.message)))?;
            let input = parse_assess_json_all(&args.input_text()?)?;
            (
                to_checked_value(&chart(&input, range))?,
                args.has("--compact"),
            )
        }
        "simulate" => {
            let args = Args::parse(rest, &["--threads"], &["--quiet", "--compact"])?;
            let input = parse_simulate_json_all(&args.input_text()?)?;
            let threads = study::whole(&args, "--threads", study::cores(), 1.0, 256.0)? as usize;
            let quiet = args.has("--quiet");
            let report = simulate_threaded(&input, threads, &|p| {
                if !quiet {
                    eprintln!(
                        "{{\"progress\":{{\"completed\":{},\"total\":{},\"density_ped_m2\":{},\"run\":{}}}}}",
                        p.completed, p.total, p.density_ped_m2, p.run_index
                    );
                }
            })?;
            (to_checked_value(&report)?, args.has("--compact"))
        }
        "shape" => {
            let args = Args::parse(rest, &["--length", "--mode"], &["--compact"])?;
            let length_m = args.value("--length").ok_or_else(|| {
                Error::usage("--length", "give the span L [m] the stations run along")
            })?;
            let length_m = length_m
                .parse::<f64>()
                .map_err(|_| Error::usage("--length", format!("'{length_m}' is not a number")))?;
            let mode = study::whole(&args, "--mode", 0.0, 0.0, (MAX_MODES - 1) as f64)?;
            let text = args.input_text()?;
            let field = format!("bridge.modes[{mode}].shape");
            let shape = parse_shape_csv_all(&text, length_m, &field)?;
            (to_checked_value(&shape.report())?, args.has("--compact"))
        }
        "study" => {
            let args = Args::parse(
                rest,
                &["--runs", "--out", "--shard", "--threads", "--seed"],
                &["--compact"],
            )?;
            (study::run_study(&args)?, args.has("--compact"))
        }
        "merge" => {
            let args = MultiArgs::parse(rest)?;
            (study::merge(&args.out, &args.files)?, false)
        }
        other => {
            return Err(Error::usage(
                "command",
                format!(
                "unknown command '{other}': use assess, chart, simulate, shape, study or merge (see footbridge --help)"
            ),
            )
            .into())
        }
    };
    let (json, compact) = value;
    let text = if compact {
        serde_json::to_string(&json)
    } else {
        serde_json::to_string_pretty(&json)
    };
    Ok(text.map_err(|e| Error::internal("(report)", e.to_string()))?)
}

/// The exit status of an error: 2 for the user's input, command line or files,
/// 70 (EX_SOFTWARE of sysexits.h) for a defect of this program.
fn exit_status(kind: ErrorKind) -> u8 {
    match kind {
        ErrorKind::Input | ErrorKind::Usage | ErrorKind::Io => 2,
        ErrorKind::Internal => 70,
    }
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match argv.first().map(String::as_str) {
        Some("--help" | "-h" | "help") => {
            print!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Some("--version" | "-V") => {
            println!("footbridge {}", env!("CARGO_PKG_VERSION"));
            return ExitCode::SUCCESS;
        }
        _ => {}
    }
    match run(&argv) {
        Ok(text) => {
            let mut out = std::io::stdout().lock();
            // a closed pipe (e.g. `| head`) is not an error worth a panic
            let _ = writeln!(out, "{text}");
            ExitCode::SUCCESS
        }
        Err(errors) => {
            let line =
                serde_json::to_string(&ErrorEnvelope::of(&errors)).unwrap_or_else(|_| {
                    String::from(
                        "{\"error\":{\"kind\":\"internal\",\"field\":\"(error)\",\"message\":\"unprintable error\"},\"errors\":[{\"kind\":\"internal\",\"field\":\"(error)\",\"message\":\"unprintable error\"}]}",
                    )
                });
            eprintln!("{line}");
            ExitCode::from(exit_status(errors.first().kind))
        }
    }
}
