//! `simulate` arm: the whole Monte Carlo on stdout, or with `--shard I/N
//! --out DIR` one shard's runs in `DIR/shard-I-of-N.json`; `--chart` adds
//! the design chart to the request; and the merge of simulate shards into
//! `DIR/simulate.json`. The work is in
//! `footbridge_crowd::simulate`, the shards' split is the study's.

use super::args::{cores, Args};
use super::output::{to_json, write};
use footbridge_crowd::error::{Error, Errors};
use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::simulate::{
    parse_simulate_value_all, report_from_runs, simulate_document, simulate_shard,
    simulate_threaded, Progress, RunResult, SimulatePlan,
};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::Path;

/// The key that marks a shard file of `simulate` (a study shard is a list).
pub const SHARD_KEY: &str = "simulate_shard";

/// What `simulate --shard I/N` writes: which shard, the request it is of
/// (the input document as run), and its runs.
#[derive(Debug, Serialize, Deserialize)]
pub struct SimulateShard {
    pub simulate_shard: ShardIndex,
    pub request: Value,
    pub runs: Vec<RunResult>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShardIndex {
    pub index: usize,
    pub count: usize,
}

/// `simulate FILE.json [--shard I/N --out DIR] [--threads N] [--quiet]`: the
/// report, or (with `--shard`) the shard file written and what it holds.
pub fn run_simulate(args: &Args, request: Value) -> Result<Value, Errors> {
    let input = parse_simulate_value_all(request.clone())?;
    let threads = args.whole("--threads", cores(), 1.0, 256.0)? as usize;
    let quiet = args.has("--quiet");
    let progress = |p: Progress| {
        if !quiet {
            eprintln!(
                "{{\"progress\":{{\"completed\":{},\"total\":{},\"density_ped_m2\":{},\"run\":{}}}}}",
                p.completed, p.total, p.density_ped_m2, p.run_index
            );
        }
    };
    let shard = args.shard("--shard")?;
    let out = args.value("--out");
    match (shard, out) {
        (None, None) => Ok(to_checked_value(&simulate_threaded(
            &input, threads, &progress,
        )?)?),
        (Some((index, count)), Some(out)) => {
            let dir = Path::new(out);
            std::fs::create_dir_all(dir)
                .map_err(|e| Error::io("--out", format!("cannot create {out}: {e}")))?;
            let runs = simulate_shard(&input, (index, count), threads, &progress)?;
            let shard = SimulateShard {
                simulate_shard: ShardIndex { index, count },
                request,
                runs,
            };
            let file = write(
                dir,
                &format!("shard-{index}-of-{count}.json"),
                &to_json(&shard)?,
            )?;
            Ok(json!({ "runs": shard.runs.len(), "files": [file] }))
        }
        (Some(_), None) => Err(Error::usage("--out", "--shard needs the output directory").into()),
        (None, Some(_)) => Err(Error::usage("--shard", "--out goes with --shard I/N").into()),
    }
}

/// The request document of `simulate`'s input file (or stdin), with
/// `--chart [--from HZ --to HZ --points N]` as its `chart` (each flag
/// absent: the document's own value, else 1 Hz, 5 Hz, 400 points).
pub fn request_document(args: &Args) -> Result<Value, Error> {
    let mut request = simulate_document(&args.input_text()?)?;
    let sweep = ["--from", "--to", "--points"];
    if !args.has("--chart") {
        return match sweep.iter().find(|flag| args.value(flag).is_some()) {
            Some(flag) => Err(Error::usage(*flag, "goes with --chart")),
            None => Ok(request),
        };
    }
    let Some(map) = request.as_object_mut() else {
        return Ok(request); // not an object: the parse names the document
    };
    let given = map.get("chart").cloned().unwrap_or(Value::Null);
    let mut chart = serde_json::Map::new();
    for (flag, key, default) in [
        ("--from", "from_hz", 1.0),
        ("--to", "to_hz", 5.0),
        ("--points", "points", 400.0),
    ] {
        let value = match args.value(flag) {
            Some(_) => json!(args.number(flag, default)?),
            None => given.get(key).cloned().unwrap_or(json!(default)),
        };
        chart.insert(key.to_string(), value);
    }
    map.insert("chart".to_string(), Value::Object(chart));
    Ok(request)
}

/// Merges simulate shards (`shards[k]` read from `files[k]`) into
/// `DIR/simulate.json`: the report of every run of their one request, the
/// text `simulate` prints for it. Every shard must be of the same request
/// and every run must be there (a run present twice is kept once).
pub fn merge_simulate(
    dir: &Path,
    files: &[String],
    shards: Vec<SimulateShard>,
) -> Result<Value, Errors> {
    let Some(first) = shards.first() else {
        return Err(Error::usage("FILE", "give one or more shard files").into());
    };
    let request = first.request.clone();
    if let Some(k) = shards.iter().position(|s| s.request != request) {
        return Err(Error::input(
            "FILE",
            format!(
                "{} is a shard of another request than {}",
                files[k], files[0]
            ),
        )
        .into());
    }
    let plan = SimulatePlan::new(parse_simulate_value_all(request)?);
    let mut runs: Vec<RunResult> = shards.into_iter().flat_map(|s| s.runs).collect();
    runs.sort_by_key(|r| (r.density_index, r.run_index));
    runs.dedup_by_key(|r| (r.density_index, r.run_index));
    let jobs = plan.jobs();
    let held: Vec<(usize, usize)> = runs
        .iter()
        .map(|r| (r.density_index, r.run_index))
        .collect();
    if held != jobs {
        let missing = jobs.iter().filter(|j| !held.contains(j)).count();
        return Err(Error::input(
            "FILE",
            format!(
                "the shards hold {} of the request's {} runs ({missing} missing, or runs of no job of it): give every shard",
                held.len(),
                jobs.len()
            ),
        )
        .into());
    }
    let report = to_checked_value(&report_from_runs(&plan, &runs))?;
    let text = serde_json::to_string_pretty(&report)
        .map_err(|e| Error::internal("(report)", e.to_string()))?;
    let file = write(dir, "simulate.json", &format!("{text}\n"))?;
    Ok(json!({ "runs": runs.len(), "files": [file] }))
}
