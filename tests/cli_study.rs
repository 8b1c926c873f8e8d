//! `footbridge study` and `merge` as a user runs them (errors by field; a
//! shard merged into the summary).

use footbridge_crowd::crowd::study::{run_job, StudyJob};
use footbridge_crowd::crowd::CrowdParams;
use std::process::Command;

fn footbridge(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_footbridge"))
        .args(args)
        .output()
        .unwrap()
}

fn error_field(out: &std::process::Output) -> String {
    assert_eq!(out.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&out.stderr).unwrap();
    v["error"]["field"].as_str().unwrap().to_string()
}

#[test]
fn study_arguments_are_checked_by_name() {
    let dir = std::env::temp_dir().join("footbridge-cli-study-errors");
    let d = dir.to_str().unwrap();
    assert_eq!(
        error_field(&footbridge(&["study", "--runs", "0", "--out", d])),
        "--runs"
    );
    assert_eq!(
        error_field(&footbridge(&[
            "study", "--runs", "1", "--out", d, "--shard", "2/2"
        ])),
        "--shard"
    );
    assert_eq!(error_field(&footbridge(&["study", "--runs", "1"])), "--out");
    assert_eq!(error_field(&footbridge(&["merge", "--out", d])), "FILE");
}

#[test]
fn a_shard_merges_into_the_summary() {
    // one cheap run of the B 1.5 m, ρ 0.3 cell (Table 4: 1.6509 Hz)
    let job = StudyJob {
        width_index: 0,
        density_index: 0,
        run: 0,
        seed: 5,
    };
    let result = run_job(job, &CrowdParams::default()).unwrap();
    let dir = std::env::temp_dir().join("footbridge-cli-study-merge");
    std::fs::create_dir_all(&dir).unwrap();
    let shard = dir.join("shard-0-of-1.json");
    std::fs::write(&shard, serde_json::to_string(&vec![result]).unwrap()).unwrap();
    let out = footbridge(&[
        "merge",
        "--out",
        dir.to_str().unwrap(),
        shard.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("| 1.5 | 0.3 | 1 |"), "{md}");
    assert!(md.contains("1.6509"));
    let csv = std::fs::read_to_string(dir.join("table4.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2);
}
