//! `footbridge`: the command-line boundary over the core. JSON in (a file or
//! `-` for stdin), JSON report on stdout; any error is one JSON line on stderr
//! `{"error": {"kind": ..., "field": ..., "message": ...}, "errors": [...]}`
//! (the first error, and every bad field of the input), exit status 2 for an
//! input, usage or I/O error and 70 for a defect (kind `internal`).

use footbridge_crowd::error::{whole_number, Error, ErrorEnvelope, ErrorKind, Errors};
use footbridge_crowd::input::shape_csv::parse_shape_csv_all;
use footbridge_crowd::input::{parse_assess_json_all, MAX_MODES};
use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::{assess, chart, AssessOptions, ChartRange};
use serde_json::Value;
use std::io::Write;
use std::process::ExitCode;

use args::{as_usage, number, Args, MultiArgs};

#[path = "footbridge/args.rs"]
mod args;
#[path = "footbridge/help.rs"]
mod help;
#[path = "footbridge/loads.rs"]
mod loads;
#[path = "footbridge/merge.rs"]
mod merge;
#[path = "footbridge/output.rs"]
mod output;
#[path = "footbridge/render.rs"]
mod render;
#[path = "footbridge/simulate.rs"]
mod simulate;
#[path = "footbridge/study.rs"]
mod study;

/// What a command prints: its report, and whether on one line (`--compact`).
struct Printed {
    report: Value,
    compact: bool,
}

impl Printed {
    /// `report`, already checked, to print as the command line's `--compact` says.
    fn of(report: Value, args: &Args) -> Self {
        Printed {
            report,
            compact: args.has("--compact"),
        }
    }
}

/// `assess FILE.json [--spectra] [--compact]`.
fn assess_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(raw, &[], &["--spectra", "--compact"])?;
    let input = parse_assess_json_all(&args.input_text()?)?;
    let options = AssessOptions {
        spectra: args.has("--spectra"),
    };
    printed(&assess(&input, options), &args)
}

/// `chart FILE.json [--from HZ] [--to HZ] [--points N] [--compact]`.
fn chart_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(raw, &["--from", "--to", "--points"], &["--compact"])?;
    let points = whole_number("--points", args.number("--points", 400.0)?).map_err(as_usage)?;
    let range = ChartRange::new_all(
        args.number("--from", 1.0)?,
        args.number("--to", 5.0)?,
        usize::try_from(points).unwrap_or(usize::MAX),
    )
    .map_err(|errors| errors.map(|e| Error::usage(format!("--{}", e.field), e.message)))?;
    let input = parse_assess_json_all(&args.input_text()?)?;
    printed(&chart(&input, range), &args)
}

/// `simulate FILE.json [--chart [--from HZ] [--to HZ] [--points N]] [--shard I/N --out DIR] [--threads N] [--quiet] [--compact]`.
fn simulate_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(
        raw,
        &[
            "--threads",
            "--shard",
            "--out",
            "--from",
            "--to",
            "--points",
        ],
        &["--quiet", "--compact", "--chart"],
    )?;
    let request = simulate::request_document(&args)?;
    let report = simulate::run_simulate(&args, request)?;
    Ok(Printed::of(report, &args))
}

/// `loads FILE.json [--threads N] [--quiet] [--compact]`.
fn loads_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(raw, &["--threads"], &["--quiet", "--compact"])?;
    let report = loads::run_loads(&args)?;
    Ok(Printed::of(report, &args))
}

/// `shape FILE.csv --length L [--mode I] [--compact]`.
fn shape_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(raw, &["--length", "--mode"], &["--compact"])?;
    let length_m = number(
        "--length",
        args.required("--length", "give the span L [m] the stations run along")?,
    )?;
    let mode = args.whole("--mode", 0.0, 0.0, (MAX_MODES - 1) as f64)?;
    let text = args.input_text()?;
    let field = format!("bridge.modes[{mode}].shape");
    let shape = parse_shape_csv_all(&text, length_m, &field)?;
    printed(&shape.report(), &args)
}

/// `study --runs N --out DIR [--shard I/N] [--threads N] [--seed S] [--scenario paper|steady] [--compact]`.
fn study_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = Args::parse(
        raw,
        &[
            "--runs",
            "--out",
            "--shard",
            "--threads",
            "--seed",
            "--scenario",
        ],
        &["--compact"],
    )?;
    let report = study::run_study(&args)?;
    printed(&report, &args)
}

/// `merge --out DIR SHARD.json...`.
fn merge_command(raw: &[String]) -> Result<Printed, Errors> {
    let args = MultiArgs::parse(raw)?;
    let report = merge::merge(&args.out, &args.files)?;
    Ok(Printed {
        report,
        compact: false,
    })
}

/// A command's report, checked for non-finite numbers, to print as `--compact` says.
fn printed(report: &impl serde::Serialize, args: &Args) -> Result<Printed, Errors> {
    Ok(Printed::of(to_checked_value(report)?, args))
}

/// The command `argv` names, run on the rest of `argv`: the text to print.
fn run(argv: &[String]) -> Result<String, Errors> {
    let (name, rest) = argv.split_first().ok_or_else(|| {
        Error::usage(
            "command",
            format!("missing: {} (see footbridge --help)", help::command_names()),
        )
    })?;
    let command = help::command(name).ok_or_else(|| {
        Error::usage(
            "command",
            format!(
                "unknown command '{name}': use {} (see footbridge --help)",
                help::command_names()
            ),
        )
    })?;
    let Printed { report, compact } = (command.run)(rest)?;
    let text = if compact {
        serde_json::to_string(&report)
    } else {
        serde_json::to_string_pretty(&report)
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
            print!("{}", help::usage());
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
