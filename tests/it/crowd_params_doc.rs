//! The parameter table of `docs/crowd-model.md` is the code's
//! (`footbridge_crowd::crowd::params::PARAMETERS`): every row's name,
//! default and unit as the doc shows them, and every parameter of the code
//! has its row, so the hand-written table cannot drift from the model.

use footbridge_crowd::crowd::params::PARAMETERS;

const CROWD_MODEL: &str = include_str!("../../docs/crowd-model.md");

/// One row of the doc's table: its line (1-based) and its name, default and unit cells.
struct DocRow {
    line: usize,
    name: String,
    default: String,
    unit: String,
}

/// The rows of the table under `## Parameters` (`| name | symbol | default | unit | source |`).
fn doc_rows(text: &str) -> Vec<DocRow> {
    let section = text
        .lines()
        .enumerate()
        .skip_while(|(_, line)| line.trim() != "## Parameters")
        .skip(1)
        .take_while(|(_, line)| !line.starts_with("## "));
    section
        .filter(|(_, line)| line.starts_with("| `"))
        .map(|(i, line)| {
            let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
            assert!(cells.len() >= 5, "line {}: {line}", i + 1);
            DocRow {
                line: i + 1,
                name: cells[0].trim_matches('`').to_string(),
                default: cells[2].to_string(),
                unit: cells[3].to_string(),
            }
        })
        .collect()
}

#[test]
fn the_docs_parameter_table_is_the_codes() {
    let rows = doc_rows(CROWD_MODEL);
    let mut wrong = Vec::new();
    for row in &rows {
        let Some(spec) = PARAMETERS.iter().find(|s| s.name == row.name) else {
            wrong.push(format!("line {}: `{}` is no parameter", row.line, row.name));
            continue;
        };
        // the doc's decimal and the code's literal are the same f64 when they
        // are the same number
        if row.default.parse::<f64>() != Ok(spec.default) {
            wrong.push(format!(
                "line {}: `{}` default {} in the doc, {} in the code",
                row.line, row.name, row.default, spec.default
            ));
        }
        if row.unit != spec.unit {
            wrong.push(format!(
                "line {}: `{}` unit {} in the doc, {} in the code",
                row.line, row.name, row.unit, spec.unit
            ));
        }
        if rows.iter().filter(|r| r.name == row.name).count() > 1 {
            wrong.push(format!("line {}: `{}` twice", row.line, row.name));
        }
    }
    for spec in PARAMETERS {
        if !rows.iter().any(|r| r.name == spec.name) {
            wrong.push(format!("`{}` has no row in the doc", spec.name));
        }
    }
    assert!(
        wrong.is_empty(),
        "docs/crowd-model.md's parameter table:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_table_is_read_row_by_row() {
    // a two-row table between headings, with a row of another section after it
    let text = "## Parameters\n\nprose\n\n| name | symbol | default | unit | source |\n\
                |---|---|---|---|---|\n| `a_m` | a | 0.5 | m | here |\n\
                | `b` | | 3 | - | there |\n\n## Next\n\n| `c` | | 1 | s | no |\n";
    let rows = doc_rows(text);
    let read: Vec<(usize, &str, &str, &str)> = rows
        .iter()
        .map(|r| (r.line, r.name.as_str(), r.default.as_str(), r.unit.as_str()))
        .collect();
    assert_eq!(read, [(7, "a_m", "0.5", "m"), (8, "b", "3", "-")]);
}
