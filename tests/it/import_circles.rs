//! No import circle among the modules of one folder (docs/ARCHITECTURE.md),
//! read from the sources: in every folder of `src/` (the CLI's
//! `src/bin/footbridge/` included) the modules side by side name each other
//! in no circle, direct or round several. The floors between the top-level
//! modules are `layering`'s; this is the same rule inside each of them.
//!
//! What a file names, comments dropped: `super::x` (and `super::{x, y}`,
//! `super::super::x`) the module `x` beside it or beside an ancestor;
//! `crate::a::b::x` the module `x` inside `a::b`. A name that is not a module
//! (an item of the parent's own file) is no arrow; a parent naming its child
//! or a child its parent is not one either. A file's unit tests (its `mod
//! tests` block, at its end) are left out: a test may check one module
//! against the one beside it.

use super::layering::{code_only, group_heads};
use crate::common::rust_files;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// A module as a path from the crate root: `src/simulate/chart.rs` →
/// [simulate, chart]; `src/simulate/traffic/mod.rs` → [simulate, traffic];
/// `src/bin/footbridge/study.rs` → [bin, footbridge, study].
type ModulePath = Vec<String>;

fn module_path(src: &Path, file: &Path) -> ModulePath {
    let relative = file.strip_prefix(src).expect("a file under src/");
    let mut path: ModulePath = relative
        .components()
        .map(|c| {
            c.as_os_str()
                .to_string_lossy()
                .trim_end_matches(".rs")
                .to_string()
        })
        .collect();
    if path
        .last()
        .is_some_and(|last| last == "mod" || last == "lib")
    {
        path.pop();
    }
    path
}

/// The paths named by `rest`, the text right after a `super::` or
/// `crate::`: `a::b::c`, or `a::{b, c::d}` as [a, b] and [a, c].
fn paths_after(rest: &str) -> Vec<ModulePath> {
    let mut prefix = Vec::new();
    let mut rest = rest;
    loop {
        if let Some(group) = rest.strip_prefix('{') {
            return group_heads(group)
                .into_iter()
                .map(|head| [prefix.clone(), vec![head]].concat())
                .collect();
        }
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if name.is_empty() {
            return vec![prefix];
        }
        rest = &rest[name.len()..];
        prefix.push(name);
        match rest.strip_prefix("::") {
            Some(after) => rest = after,
            None => return vec![prefix],
        }
    }
}

/// Every module path the code of module `own` names through `super::` or `crate::`.
fn named_paths(own: &[String], code: &str) -> Vec<ModulePath> {
    // a binary's `crate::` is its own root (src/bin/NAME.rs)
    let crate_root: ModulePath = if own.first().is_some_and(|m| m == "bin") {
        own.iter().take(2).cloned().collect()
    } else {
        Vec::new()
    };
    let mut named = Vec::new();
    for keyword in ["super::", "crate::"] {
        for (at, _) in code.match_indices(keyword) {
            let before = code[..at].chars().next_back();
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue; // inside a longer path: counted from its start
            }
            let mut rest = &code[at + keyword.len()..];
            let base: ModulePath = if keyword == "crate::" {
                crate_root.clone()
            } else {
                let mut ups = 1;
                while let Some(after) = rest.strip_prefix("super::") {
                    rest = after;
                    ups += 1;
                }
                own[..own.len().saturating_sub(ups)].to_vec()
            };
            named.extend(
                paths_after(rest)
                    .into_iter()
                    .map(|p| [base.clone(), p].concat()),
            );
        }
    }
    named
}

/// A file's code before its unit tests (`#[cfg(test)]` on a `mod tests`
/// block, at the file's end).
fn before_tests(code: &str) -> &str {
    let mut end = code.len();
    for (at, _) in code.match_indices("\n#[cfg(test)]\n") {
        let next = code[at..].lines().nth(2).unwrap_or("");
        if next.ends_with("mod tests {") {
            end = at;
            break;
        }
    }
    &code[..end]
}

/// Per folder, its modules' arrows to the modules beside them: (folder, from, to).
fn sibling_arrows(files: &[(ModulePath, String)]) -> BTreeSet<(ModulePath, String, String)> {
    let modules: BTreeSet<ModulePath> = files
        .iter()
        .flat_map(|(path, _)| (1..=path.len()).map(|n| path[..n].to_vec()))
        .collect();
    let mut arrows = BTreeSet::new();
    for (own, code) in files {
        for named in named_paths(own, &code_only(before_tests(code))) {
            let common = own.iter().zip(&named).take_while(|(a, b)| a == b).count();
            if common >= own.len() || common >= named.len() {
                continue; // the module itself, an ancestor or a descendant
            }
            let folder = own[..common].to_vec();
            let to = [folder.clone(), vec![named[common].clone()]].concat();
            if modules.contains(&to) {
                arrows.insert((folder, own[common].clone(), named[common].clone()));
            }
        }
    }
    arrows
}

/// Every folder's circle, as "folder: a → b → a" (one per folder at most).
fn circles(files: &[(ModulePath, String)]) -> Vec<String> {
    let mut by_folder: BTreeMap<ModulePath, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for (folder, from, to) in sibling_arrows(files) {
        by_folder
            .entry(folder)
            .or_default()
            .entry(from)
            .or_default()
            .insert(to);
    }
    let mut found = Vec::new();
    for (folder, graph) in &by_folder {
        if let Some(circle) = first_circle(graph) {
            found.push(format!("src/{}: {}", folder.join("/"), circle.join(" → ")));
        }
    }
    found
}

/// A circle of `graph` (each node's arrows), as its nodes with the first repeated at the end.
fn first_circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit<'a>(
        node: &'a str,
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        trail: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
    ) -> Option<Vec<String>> {
        if let Some(at) = trail.iter().position(|n| *n == node) {
            let mut circle: Vec<String> = trail[at..].iter().map(|n| n.to_string()).collect();
            circle.push(node.to_string());
            return Some(circle);
        }
        if !done.insert(node) {
            return None;
        }
        trail.push(node);
        for next in graph.get(node).into_iter().flatten() {
            if let Some(circle) = visit(next, graph, trail, done) {
                return Some(circle);
            }
        }
        trail.pop();
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|start| visit(start, graph, &mut Vec::new(), &mut done))
}

#[test]
fn no_folder_of_src_has_an_import_circle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    rust_files(&src, &mut paths);
    let files: Vec<(ModulePath, String)> = paths
        .iter()
        .map(|f| {
            (
                module_path(&src, f),
                std::fs::read_to_string(f).expect("source"),
            )
        })
        .collect();
    let found = circles(&files);
    assert!(found.is_empty(), "import circles:\n{}", found.join("\n"));
}

#[test]
fn the_checker_finds_a_circle_of_siblings_and_ignores_comments_parents_and_items() {
    let file = |path: &str, code: &str| {
        let path: ModulePath = path.split('/').map(String::from).collect();
        (path, code.to_string())
    };
    // a → b by `super::b`, b → c by a group (after a test-only item, which ends nothing),
    // c → a by `crate::`: one circle of three
    let circle = [
        file("m/a", "use super::b::Thing;"),
        file(
            "m/b",
            "#[cfg(test)]\npub(crate) mod fixtures;\nuse super::{c::Other, Item};",
        ),
        file("m/c", "let x = crate::m::a::f();"),
        file("m", "mod a; use self::a::Thing;"),
    ];
    assert_eq!(circles(&circle), vec!["src/m: a → b → c → a"]);
    // the arrow back only in a comment or a unit test, to the parent's own item, or to the parent: no circle
    let none = [
        file("m/a", "use super::b::Thing;"),
        file(
            "m/b",
            "// use super::a::Thing;\nuse super::Item;\nuse crate::m;\n#[cfg(test)]\nmod tests {\n    use super::super::a::f;\n}",
        ),
        file("m", "pub struct Item;"),
    ];
    assert_eq!(circles(&none), Vec::<String>::new());
    // `super::super::x` from a folder's file is an arrow of the folder's parent
    let deep = [
        file("m/a/inner", "use super::super::b::Thing;"),
        file("m/b", "use super::a::inner::Thing;"),
    ];
    assert_eq!(circles(&deep), vec!["src/m: a → b → a"]);
}
