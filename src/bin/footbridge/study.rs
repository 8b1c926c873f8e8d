//! `study` arm: argument checks, files and progress; the work is in
//! `footbridge_crowd::study`, the files' text in [`super::render`].

use super::args::{cores, Args};
use super::output::{to_json, write};
use super::render::{markdown, table4_csv};
use footbridge_crowd::crowd::{CrowdParams, ScenarioKind};
use footbridge_crowd::error::Error;
use footbridge_crowd::study::{shard, study_jobs, summarize, JobResult, StudyPlan};
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

/// Writes study.json, table4.csv and summary.md for `results`.
pub fn write_summary(
    dir: &Path,
    results: &[JobResult],
    elapsed_s: f64,
    scenario: Option<ScenarioKind>,
) -> Result<Value, Error> {
    let summary = summarize(results);
    let mut study = json!({ "summary": summary, "elapsed_s": elapsed_s });
    if let Some(kind) = scenario {
        study["scenario"] = json!(kind);
    }
    let files = vec![
        write(dir, "study.json", &to_json(&study)?)?,
        write(dir, "table4.csv", &table4_csv(&summary))?,
        write(dir, "summary.md", &markdown(&summary, None))?,
    ];
    Ok(json!({
        "runs": results.len(),
        "worst_mean_error_hz": summary.worst_mean_error_hz,
        "worst_std_ratio_error": summary.worst_std_ratio_error,
        "elapsed_s": elapsed_s,
        "files": files,
    }))
}

pub fn run_study(args: &Args) -> Result<Value, Error> {
    let runs = args.whole("--runs", 100.0, 1.0, 10_000.0)? as usize;
    let threads = args.whole("--threads", cores(), 1.0, 256.0)? as usize;
    let seed = args.whole("--seed", 1.0, 0.0, 1e15)?;
    let out = args.required("--out", "give the output directory")?;
    let dir = Path::new(out);
    std::fs::create_dir_all(dir)
        .map_err(|e| Error::io("--out", format!("cannot create {out}: {e}")))?;
    let all = study_jobs(runs, seed);
    let (jobs, shard_name) = match args.shard("--shard")? {
        None => (all, None),
        Some((i, n)) => (shard(&all, i, n), Some(format!("shard-{i}-of-{n}.json"))),
    };
    let scenario = ScenarioKind::from_name(
        "--scenario",
        Some(args.value("--scenario").unwrap_or("paper")),
    )?;
    let plan = StudyPlan::of_scenario(runs, seed, &CrowdParams::default(), scenario)?;
    let started = Instant::now();
    let progress = |done: usize, total: usize, r: &JobResult| {
        eprintln!(
            "study: {done}/{total} B {} m ρ {} run {} n_m {:.4} Hz ({:.0} s elapsed)",
            r.width_m,
            r.density_ped_m2,
            r.job.run,
            r.stats.step_frequency.mean(),
            started.elapsed().as_secs_f64()
        );
    };
    let results = plan.run_jobs(&jobs, threads, &progress)?;
    let elapsed = started.elapsed().as_secs_f64();
    match shard_name {
        Some(name) => {
            let file = write(dir, &name, &to_json(&results)?)?;
            Ok(json!({ "runs": results.len(), "elapsed_s": elapsed, "files": [file] }))
        }
        None => write_summary(dir, &results, elapsed, Some(scenario)),
    }
}
