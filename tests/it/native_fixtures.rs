//! The expected reports of the wasm boundary test (`tests/web.rs`) are the
//! native command line's output: this checks the committed files against the
//! CLI as built now, so they never drift from the core. Regenerate them with
//! `make fixtures`.

use crate::common::cli_runner::{footbridge, report_of};

fn cli_json(args: &[&str]) -> serde_json::Value {
    report_of(&footbridge(args, None))
}

fn fixture(name: &str) -> serde_json::Value {
    let path = format!(
        "{}/tests/fixtures/native/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("fixture exists (make fixtures)");
    serde_json::from_str(&text).expect("fixture is JSON")
}

#[test]
fn fixtures_are_the_current_cli_output() {
    let examples = format!("{}/examples", env!("CARGO_MANIFEST_DIR"));
    let de_gasperi = format!("{examples}/de-gasperi.json");
    let ideal = format!("{examples}/ideal-footbridge.json");
    assert_eq!(
        cli_json(&["assess", &de_gasperi]),
        fixture("de-gasperi.assess.json"),
        "run make fixtures"
    );
    assert_eq!(
        cli_json(&["assess", &ideal]),
        fixture("ideal-footbridge.assess.json"),
        "run make fixtures"
    );
    assert_eq!(
        cli_json(&[
            "chart",
            &de_gasperi,
            "--from",
            "1",
            "--to",
            "5",
            "--points",
            "41"
        ]),
        fixture("de-gasperi.chart-1-5-41.json"),
        "run make fixtures"
    );
}
