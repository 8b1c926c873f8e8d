//! `merge` arm: the shards of `study` ([`super::study`]) or of `simulate`
//! ([`super::simulate`]) into the files the unsharded command writes.

use super::simulate::{merge_simulate, SimulateShard, SHARD_KEY};
use super::study::write_summary;
use footbridge_crowd::error::{Error, Errors};
use footbridge_crowd::study::JobResult;
use serde_json::Value;
use std::path::Path;

/// `merge --out DIR SHARD.json...`: study shards (lists of runs) into the
/// study's files, or simulate shards (objects with `simulate_shard`) into
/// `DIR/simulate.json`; one kind at a time.
pub fn merge(out: &str, files: &[String]) -> Result<Value, Errors> {
    let mut study: Vec<JobResult> = Vec::new();
    let mut simulate: Vec<SimulateShard> = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(f)
            .map_err(|e| Error::io("FILE", format!("cannot read {f}: {e}")))?;
        let value: Value = serde_json::from_str(&text)
            .map_err(|e| Error::input("FILE", format!("{f} is not JSON: {e}")))?;
        if value.get(SHARD_KEY).is_some() {
            simulate.push(
                serde_json::from_value(value).map_err(|e| {
                    Error::input("FILE", format!("{f} is not a simulate shard: {e}"))
                })?,
            );
        } else {
            let mut part: Vec<JobResult> = serde_json::from_value(value)
                .map_err(|e| Error::input("FILE", format!("{f} is not a study shard: {e}")))?;
            study.append(&mut part);
        }
    }
    if !simulate.is_empty() && simulate.len() != files.len() {
        return Err(Error::input(
            "FILE",
            "give the shards of a study or of a simulation, not both",
        )
        .into());
    }
    let dir = Path::new(out);
    std::fs::create_dir_all(dir)
        .map_err(|e| Error::io("--out", format!("cannot create {out}: {e}")))?;
    if !simulate.is_empty() {
        return merge_simulate(dir, files, simulate);
    }
    study.sort_by_key(|r| {
        (
            r.job.width_index,
            r.job.density_index,
            r.job.run,
            r.job.seed,
        )
    });
    study.dedup_by_key(|r| {
        (
            r.job.width_index,
            r.job.density_index,
            r.job.run,
            r.job.seed,
        )
    });
    Ok(write_summary(dir, &study, 0.0, None)?)
}
