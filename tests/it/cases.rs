//! The validation cases, `tests/cases/*.json` (format: docs/validation.md): the
//! published and hand values the page's validation page also computes live.
//! Each case's input goes through `assess` and the value at its path is held to
//! its expected value; a case the page cannot compute (`"checked_by":
//! "native"`) names the native test that checks it, which must exist.

use footbridge_crowd::report::to_checked_value;
use footbridge_crowd::{assess, parse_assess_value, AssessOptions};
use serde_json::Value;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every case file, by file name.
fn case_files() -> Vec<(String, Value)> {
    let mut files: Vec<_> = std::fs::read_dir(Path::new(ROOT).join("tests/cases"))
        .expect("tests/cases exists")
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path).unwrap();
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            let value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, value)
        })
        .collect()
}

/// The values at `path` (`modes[0].results[*].mgesm.a_max_m_s2`): one, or one per `[*]` element.
fn values_at(report: &Value, path: &str) -> Result<Vec<Value>, String> {
    let mut current = vec![report.clone()];
    for segment in path.split('.') {
        let (name, indices) = segment.split_once('[').unwrap_or((segment, ""));
        current = current
            .iter()
            .map(|v| v.get(name).cloned().ok_or(format!("no `{name}` in {path}")))
            .collect::<Result<_, _>>()?;
        for index in indices.split('[').filter(|s| !s.is_empty()) {
            let index = index.trim_end_matches(']');
            let mut next = Vec::new();
            for v in &current {
                let items = v
                    .as_array()
                    .ok_or(format!("`{name}` is not a list in {path}"))?;
                if index == "*" {
                    next.extend(items.iter().cloned());
                } else {
                    let i: usize = index.parse().map_err(|_| format!("bad index {index}"))?;
                    next.push(
                        items
                            .get(i)
                            .cloned()
                            .ok_or(format!("no {name}[{i}] in {path}"))?,
                    );
                }
            }
            current = next;
        }
    }
    Ok(current)
}

fn numbers(values: &[Value]) -> Result<Vec<f64>, String> {
    values
        .iter()
        .map(|v| v.as_f64().ok_or(format!("{v} is not a number")))
        .collect()
}

/// Whether `values` meet `expected` (and `tolerance` for a number); the reason when not.
fn meets(values: &[Value], expected: &Value, tolerance: Option<&Value>) -> Result<(), String> {
    let fail = |what: String| Err(format!("{values:?}: {what}"));
    match expected {
        Value::Number(e) => {
            let e = e.as_f64().unwrap();
            let tolerance = tolerance.ok_or("a number needs a tolerance")?;
            let (relative, absolute) = (tolerance.get("relative"), tolerance.get("absolute"));
            for x in numbers(values)? {
                let within = match (
                    relative.and_then(Value::as_f64),
                    absolute.and_then(Value::as_f64),
                ) {
                    (Some(r), None) => (x / e - 1.0).abs() <= r,
                    (None, Some(a)) => (x - e).abs() <= a,
                    _ => return Err(format!("tolerance {tolerance}: one of relative, absolute")),
                };
                if !within {
                    return fail(format!("not {e} within {tolerance}"));
                }
            }
            Ok(())
        }
        Value::String(_) | Value::Bool(_) => match values.iter().all(|v| v == expected) {
            true => Ok(()),
            false => fail(format!("not {expected}")),
        },
        Value::Object(rule) => {
            let x = numbers(values)?;
            let (key, bound) = rule.iter().next().ok_or("an empty rule")?;
            let ok = match (key.as_str(), bound) {
                ("above", b) => x.iter().all(|v| *v > b.as_f64().unwrap()),
                ("below", b) => x.iter().all(|v| *v < b.as_f64().unwrap()),
                ("trend", b) if b == "strictly_increasing" => x.windows(2).all(|w| w[1] > w[0]),
                ("trend", b) if b == "strictly_decreasing" => x.windows(2).all(|w| w[1] < w[0]),
                ("largest_at", b) => {
                    let at = b.as_u64().ok_or("largest_at: an index")? as usize;
                    at < x.len() && x.iter().all(|v| *v <= x[at])
                }
                _ => return Err(format!("unknown rule {expected}")),
            };
            match (ok, x.len() > 1 || matches!(key.as_str(), "above" | "below")) {
                (true, true) => Ok(()),
                (true, false) => fail(format!("{key} needs a [*] path")),
                (false, _) => fail(format!("not {expected}")),
            }
        }
        other => Err(format!("unknown expected value {other}")),
    }
}

/// The native test `file::name` exists (a `fn name(` in that file).
fn test_exists(test: &str) -> Result<(), String> {
    let (file, name) = test.split_once("::").ok_or("test: file::function")?;
    let source =
        std::fs::read_to_string(Path::new(ROOT).join(file)).map_err(|e| format!("{file}: {e}"))?;
    match source.contains(&format!("fn {name}(")) {
        true => Ok(()),
        false => Err(format!("no fn {name} in {file}")),
    }
}

/// One case: its fields, its test, and (unless native) its value through `assess`.
fn check(name: &str, case: &Value) -> Result<(), String> {
    if case["id"] != name {
        return Err(format!("id {} is not the file name", case["id"]));
    }
    for key in ["group", "title", "source", "test"] {
        if case[key].as_str().is_none_or(str::is_empty) {
            return Err(format!("`{key}` is required"));
        }
    }
    test_exists(case["test"].as_str().unwrap())?;
    if case["checked_by"] == "native" {
        return Ok(());
    }
    let input =
        parse_assess_value(case["input"].clone()).map_err(|e| format!("input: {}", e.message))?;
    let report =
        to_checked_value(&assess(&input, AssessOptions::default())).map_err(|e| e.message)?;
    let mut values = values_at(&report, case["path"].as_str().ok_or("`path` is required")?)?;
    if let Some(divisor) = case.get("divided_by") {
        let divisors = numbers(&values_at(&report, divisor.as_str().unwrap())?)?;
        let x = numbers(&values)?;
        if x.len() != divisors.len() {
            return Err("path and divided_by differ in length".into());
        }
        values = x
            .iter()
            .zip(&divisors)
            .map(|(a, b)| Value::from(a / b))
            .collect();
    }
    meets(&values, &case["expected"], case.get("tolerance"))
}

#[test]
fn every_case_meets_its_published_or_hand_value() {
    let files = case_files();
    assert!(files.len() >= 40, "{} case files", files.len());
    let failures: Vec<String> = files
        .iter()
        .filter_map(|(name, case)| check(name, case).err().map(|e| format!("{name}: {e}")))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_checker_fails_what_it_should() {
    // each rule on numbers it must refuse, so a case cannot pass by a rule that never fails
    let v = |x: &[f64]| x.iter().map(|&a| Value::from(a)).collect::<Vec<_>>();
    let rule = |text: &str| serde_json::from_str::<Value>(text).unwrap();
    let tol = rule(r#"{"relative": 0.01}"#);
    assert!(meets(&v(&[1.005]), &Value::from(1.0), Some(&tol)).is_ok());
    assert!(meets(&v(&[1.02]), &Value::from(1.0), Some(&tol)).is_err());
    assert!(meets(&v(&[1.0]), &Value::from(1.0), None).is_err());
    assert!(meets(
        &v(&[3.0, 2.0, 1.0]),
        &rule(r#"{"trend": "strictly_decreasing"}"#),
        None
    )
    .is_ok());
    assert!(meets(
        &v(&[3.0, 3.0, 1.0]),
        &rule(r#"{"trend": "strictly_decreasing"}"#),
        None
    )
    .is_err());
    assert!(meets(
        &v(&[1.0]),
        &rule(r#"{"trend": "strictly_decreasing"}"#),
        None
    )
    .is_err());
    assert!(meets(&v(&[1.0, 3.0, 2.0]), &rule(r#"{"largest_at": 1}"#), None).is_ok());
    assert!(meets(&v(&[1.0, 3.0, 4.0]), &rule(r#"{"largest_at": 1}"#), None).is_err());
    assert!(meets(&v(&[1.5]), &rule(r#"{"above": 1.0}"#), None).is_ok());
    assert!(meets(&v(&[1.5, 0.9]), &rule(r#"{"above": 1.0}"#), None).is_err());
    assert!(meets(&[Value::from("CL2")], &Value::from("CL3"), None).is_err());
    let report = rule(r#"{"modes": [{"results": [{"a": 1.0}, {"a": 2.0}]}]}"#);
    assert_eq!(
        values_at(&report, "modes[0].results[*].a").unwrap(),
        v(&[1.0, 2.0])
    );
    assert_eq!(
        values_at(&report, "modes[0].results[1].a").unwrap(),
        v(&[2.0])
    );
    assert!(values_at(&report, "modes[0].results[2].a").is_err());
    assert!(test_exists("tests/it/cases.rs::no_such_test").is_err());
}
