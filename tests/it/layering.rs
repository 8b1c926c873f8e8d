//! The floors of the crate (docs/ARCHITECTURE.md), read from the sources: a
//! module imports only modules on floors below its own, so the two engines
//! (`crowd`, `timedomain`, one floor) never import each other and nothing
//! below `simulate` knows the Monte Carlo. Comments (doc links included) do
//! not count; `crate::Name` re-exported at the crate root counts as the
//! module it comes from.

use crate::common::rust_files;
use std::collections::BTreeMap;
use std::path::Path;

/// Every top-level module of `src/` with its floor, lowest first.
const FLOORS: &[(&str, u32)] = &[
    ("error", 0),
    ("warning", 0),
    ("numeric", 1),
    ("signal", 1),
    ("parallel", 1),
    ("bridge", 1),
    ("pedestrian", 1),
    ("dynamics", 2),
    ("trajectory", 2),
    ("spectral", 2),
    ("guidelines", 3),
    ("crowd", 4),
    ("timedomain", 4),
    ("remedies", 4),
    ("input", 5),
    ("report", 5),
    ("assess", 6),
    ("simulate", 7),
    ("study", 8),
    ("loads", 8),
    ("wasm", 9),
];

fn floor_of(module: &str) -> Option<u32> {
    FLOORS.iter().find(|(m, _)| *m == module).map(|(_, f)| *f)
}

/// The top-level module a source file belongs to (`src/crowd/model.rs` → crowd).
fn module_of(src: &Path, file: &Path) -> Option<String> {
    let relative = file.strip_prefix(src).ok()?;
    let first = relative.components().next()?.as_os_str().to_str()?;
    Some(first.trim_end_matches(".rs").to_string())
}

/// The source without comments: `//` to the end of the line (so `///` and
/// `//!` doc links go too).
pub(super) fn code_only(text: &str) -> String {
    text.lines()
        .map(|line| line.find("//").map_or(line, |at| &line[..at]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Names at the top level of a `{a, b::c, d::{e}}` group (the text after `{`).
pub(super) fn group_heads(after_brace: &str) -> Vec<String> {
    let (mut depth, mut current, mut heads) = (0i32, String::new(), Vec::new());
    for c in after_brace.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                heads.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        if depth == 0 {
            current.push(c);
        }
    }
    heads.push(current);
    heads
        .iter()
        .map(|h| h.trim().split("::").next().unwrap_or("").trim().to_string())
        .filter(|h| !h.is_empty())
        .collect()
}

/// Every `crate::x` head the code names (`crate::{x, y}` gives both).
fn crate_heads(code: &str) -> Vec<String> {
    let mut heads = Vec::new();
    for (at, _) in code.match_indices("crate::") {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // footbridge_crowd::… in the binaries is read separately
        }
        let rest = &code[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            heads.extend(group_heads(group));
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            heads.push(name);
        }
    }
    heads
}

/// Names the crate root re-exports (`pub use assess::{assess, chart}`) → their module.
fn root_reexports(lib: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for line in code_only(lib).lines() {
        let Some(path) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let path = path.trim_end_matches(';');
        let Some((module, names)) = path.split_once("::") else {
            continue;
        };
        let names = names.trim_start_matches('{').trim_end_matches('}');
        for name in names.split(',') {
            map.insert(name.trim().to_string(), module.to_string());
        }
    }
    map
}

/// Every (file, module, imported module) of the sources where the import is
/// not on a lower floor.
fn violations(src: &Path) -> Vec<String> {
    let lib = std::fs::read_to_string(src.join("lib.rs")).expect("lib.rs");
    let reexports = root_reexports(&lib);
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut found = Vec::new();
    for file in files {
        let Some(module) = module_of(src, &file) else {
            continue;
        };
        if module == "lib" || module == "bin" {
            continue;
        }
        let Some(own) = floor_of(&module) else {
            found.push(format!(
                "{}: module `{module}` has no floor in tests/it/layering.rs",
                file.display()
            ));
            continue;
        };
        let code = code_only(&std::fs::read_to_string(&file).expect("source"));
        for head in crate_heads(&code) {
            let target = reexports.get(&head).cloned().unwrap_or(head);
            if target == module {
                continue;
            }
            match floor_of(&target) {
                Some(floor) if floor < own => {}
                Some(floor) => found.push(format!(
                    "{}: `{module}` (floor {own}) imports `{target}` (floor {floor})",
                    file.display()
                )),
                None => found.push(format!(
                    "{}: `{module}` names `crate::{target}`, which has no floor",
                    file.display()
                )),
            }
        }
    }
    found
}

#[test]
fn no_floor_imports_its_own_or_a_higher_one() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let found = violations(&src);
    assert!(found.is_empty(), "layering broken:\n{}", found.join("\n"));
}

#[test]
fn the_checker_sees_groups_reexports_and_skips_comments() {
    let code = code_only(
        "use crate::{error::Error, simulate::run};\n/// [`crate::study`]\nlet x = crate::crowd::simulate;",
    );
    assert_eq!(crate_heads(&code), vec!["error", "simulate", "crowd"]);
    let map = root_reexports("pub use assess::{assess, chart, AssessOptions};\n");
    assert_eq!(map.get("chart").map(String::as_str), Some("assess"));
}

#[test]
fn an_engine_importing_the_monte_carlo_is_caught() {
    // a copy of the sources with `use crate::simulate` added to src/crowd/
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let copy = std::env::temp_dir().join(format!("layering-{}", std::process::id()));
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    for file in &files {
        let target = copy.join(file.strip_prefix(&src).unwrap());
        std::fs::create_dir_all(target.parent().unwrap()).unwrap();
        std::fs::copy(file, &target).unwrap();
    }
    let engine = copy.join("crowd/mod.rs");
    let text = std::fs::read_to_string(&engine).unwrap();
    std::fs::write(
        &engine,
        format!("use crate::simulate::SimulateInput;\n{text}"),
    )
    .unwrap();
    let found = violations(&copy);
    std::fs::remove_dir_all(&copy).ok();
    assert!(
        found
            .iter()
            .any(|v| v.contains("`crowd` (floor 4) imports `simulate` (floor 7)")),
        "{found:?}"
    );
}
