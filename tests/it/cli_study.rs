//! `footbridge study` and `merge` as a user runs them (errors by field; a
//! shard merged into the summary).

use crate::common::cli_runner::{error_of, footbridge};
use footbridge_crowd::crowd::CrowdParams;
use footbridge_crowd::simulate::RunWorkspace;
use footbridge_crowd::study::{StudyJob, StudyPlan};

#[test]
fn study_arguments_are_checked_by_name() {
    let dir = std::env::temp_dir().join("footbridge-cli-study-errors");
    let d = dir.to_str().unwrap();
    assert_eq!(
        error_of(&footbridge(&["study", "--runs", "0", "--out", d], None)).0,
        "--runs"
    );
    assert_eq!(
        error_of(&footbridge(
            &["study", "--runs", "1", "--out", d, "--shard", "2/2"],
            None
        ))
        .0,
        "--shard"
    );
    assert_eq!(
        error_of(&footbridge(&["study", "--runs", "1"], None)).0,
        "--out"
    );
    assert_eq!(
        error_of(&footbridge(&["merge", "--out", d], None)).0,
        "FILE"
    );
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
    let plan = StudyPlan::new(1, 5, &CrowdParams::default()).unwrap();
    let result = plan.run_job(job, &mut RunWorkspace::default()).unwrap();
    let dir = std::env::temp_dir().join("footbridge-cli-study-merge");
    std::fs::create_dir_all(&dir).unwrap();
    let shard = dir.join("shard-0-of-1.json");
    std::fs::write(&shard, serde_json::to_string(&vec![result]).unwrap()).unwrap();
    let out = footbridge(
        &[
            "merge",
            "--out",
            dir.to_str().unwrap(),
            shard.to_str().unwrap(),
        ],
        None,
    );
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

/// The worked example of docs/study.md, run as written (with the CLI cargo
/// built): two shards on two "machines", merged, equal the unsharded study.
#[test]
fn the_documented_two_shard_example_runs() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/study.md"))
        .expect("docs/study.md");
    let example = doc
        .split("## A worked example")
        .nth(1)
        .and_then(|rest| rest.split("```sh\n").nth(1))
        .and_then(|block| block.split("```").next())
        .expect("the worked example's shell block");
    let script = example.replace(
        "fb=target/release/footbridge",
        &format!("fb={}", env!("CARGO_BIN_EXE_footbridge")),
    );
    assert_ne!(
        script, example,
        "the example names the CLI as fb=target/release/footbridge"
    );
    let out = std::process::Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("bash runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("2 shards merged = the whole study"),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
