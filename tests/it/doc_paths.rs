//! Every repository path the documentation names exists: in `docs/*.md`,
//! `README.md`, `tests/README.md` and the doc comments (`//!`, `///`) of
//! `src/`, so a file moved or renamed cannot leave a doc pointing at nothing.
//!
//! What counts as a path: the text of an inline code span or the target of a
//! Markdown link (fenced code blocks are commands and output, not references)
//! made only of letters, digits and `. _ - /`, that is `dir/file.ext` (any
//! extension), `dir/`, or a bare file name with a known extension
//! (`Cargo.toml`). Not paths: URLs and absolute paths (`/embed.html` on a
//! server, a machine's `/usr/bin/chromium`), globs (`*.json`), code
//! (`bridge.modes[0].shape`), a media type (`application/wasm`) and
//! placeholders the user fills in (`FILE.json`, `DIR/shard-I-of-N.json`).
//!
//! Where it must be: a link's target relative to the folder of the Markdown
//! file (as a Markdown viewer follows it); code-span text relative to the
//! repository root or to any folder from the naming file's own up (a module
//! doc may name `bin/footbridge.rs` from `src/`). A bare file name names no
//! folder, so it must be the name of some file or folder of the repository.
//! A name ending in `/` must be a folder. Build outputs (`target/`, `site/`,
//! `pkg/`, ...) and the few files that live beside the repository are listed
//! below and skipped.

use crate::common::rust_files;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// What a build, a test run or an install makes: named in the docs, never in
/// the repository (`.gitignore`), and the npm package's import specifiers.
const BUILD_OUTPUTS: &[&str] = &[
    "target/",
    "site/",
    "pkg/",
    "pkg-page/",
    "node_modules/",
    "www/vendor/",
    "e2e/artifacts/",
    "footbridge-crowd/",
];

/// Files the build or the page writes, named without their folder.
const BUILT_FILES: &[&str] = &[
    "build.json",
    "footbridge_crowd.js",
    "footbridge_crowd_bg.wasm",
    "footbridge-input.json",
];

/// The project's design notes and sources, kept beside the repository, not in it.
const BESIDE_THE_REPOSITORY: &[&str] =
    &["DESIGN.md", "codes/README.md", "codes/uk-na-figures.json"];

/// Words that stand for a name the user chooses (`FILE.json`, `OUT_DIR`, `shard-I-of-N.json`).
const PLACEHOLDERS: &[&str] = &["FILE", "DIR", "OUT", "NAME", "SHARD", "I", "N"];

/// The extensions that make a bare word a file name.
const EXTENSIONS: &[&str] = &[
    "rs", "md", "js", "mjs", "json", "toml", "lock", "csv", "html", "css", "sh", "py", "png",
    "pdf", "svg", "wasm", "txt", "yml", "yaml",
];

/// Folders the repository's tree is read without: version control and what `.gitignore` lists.
const NOT_THE_TREE: &[&str] = &[
    ".git",
    "target",
    "node_modules",
    "site",
    "pkg",
    "pkg-page",
    "www/vendor",
    "e2e/artifacts",
    "bench/.venv",
];

/// How a reference was written, which decides what it is relative to.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Code,
    Link,
}

/// A reference: its line (1-based), how it was written and its text.
type Reference = (usize, Kind, String);

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The inline code spans and link targets of one line of Markdown text.
fn references_in_line(line: &str) -> Vec<(Kind, String)> {
    let mut found = Vec::new();
    // code spans: the odd pieces between backticks (a `` `` `` span is rare and holds no path)
    let pieces: Vec<&str> = line.split('`').collect();
    for (i, piece) in pieces.iter().enumerate() {
        if i % 2 == 1 && i + 1 < pieces.len() {
            found.push((Kind::Code, piece.trim().to_string()));
        }
    }
    // link targets outside code spans: `](target)` or `](target "title")`
    let prose: String = pieces
        .iter()
        .step_by(2)
        .copied()
        .collect::<Vec<_>>()
        .join(" ");
    let mut rest = prose.as_str();
    while let Some(at) = rest.find("](") {
        let after = &rest[at + 2..];
        let end = after.find(')').unwrap_or(after.len());
        let target = after[..end].split_whitespace().next().unwrap_or("");
        let target = target.split('#').next().unwrap_or("");
        let target = target.trim_start_matches('<').trim_end_matches('>');
        found.push((Kind::Link, target.to_string()));
        rest = &after[end..];
    }
    found
}

/// The references of a document's lines, fenced code blocks left out; `doc_line`
/// gives the documentation text of a line, or None for a line that is not documentation.
fn references(text: &str, doc_line: fn(&str) -> Option<&str>) -> Vec<Reference> {
    let mut in_fence = false;
    let mut found = Vec::new();
    for (number, line) in text.lines().enumerate() {
        let Some(doc) = doc_line(line) else {
            in_fence = false;
            continue;
        };
        if doc.trim_start().starts_with("```") {
            in_fence = !in_fence;
            continue;
        }
        if in_fence {
            continue;
        }
        for (kind, text) in references_in_line(doc) {
            found.push((number + 1, kind, text));
        }
    }
    found
}

/// A Markdown line is documentation throughout.
fn markdown(line: &str) -> Option<&str> {
    Some(line)
}

/// The documentation text of a Rust line: what follows `//!` or `///`.
fn rust_doc(line: &str) -> Option<&str> {
    let trimmed = line.trim_start();
    trimmed
        .strip_prefix("//!")
        .or_else(|| trimmed.strip_prefix("///"))
}

/// Whether `text` is written as a repository path (see the module doc).
fn looks_like_path(text: &str) -> bool {
    let allowed = |c: char| c.is_ascii_alphanumeric() || "._-/".contains(c);
    if text.is_empty() || text.starts_with('/') || !text.chars().all(allowed) {
        return false;
    }
    let components: Vec<&str> = text.trim_end_matches('/').split('/').collect();
    if components.iter().any(|c| c.is_empty()) {
        return false;
    }
    let placeholder = components.iter().any(|c| {
        c.split(['-', '_', '.'])
            .any(|word| PLACEHOLDERS.contains(&word))
    });
    let extension = components
        .last()
        .and_then(|last| last.rsplit_once('.'))
        .filter(|(stem, ext)| !stem.is_empty() && !ext.is_empty())
        .map(|(_, ext)| ext);
    let shaped = if text.contains('/') {
        text.ends_with('/') || extension.is_some()
    } else {
        extension.is_some_and(|ext| EXTENSIONS.contains(&ext))
    };
    !placeholder && shaped
}

/// Whether the path `text` is a build output or lives beside the repository.
fn skipped(text: &str) -> bool {
    let plain = text.trim_start_matches("./");
    BUILD_OUTPUTS
        .iter()
        .any(|prefix| plain.starts_with(prefix) || plain == prefix.trim_end_matches('/'))
        || BUILT_FILES.contains(&plain)
        || BESIDE_THE_REPOSITORY.contains(&plain)
}

/// Every file and folder name of the repository's tree (for bare file names).
fn names_in_tree(root: &Path, dir: &Path, names: &mut BTreeSet<String>) {
    for entry in std::fs::read_dir(dir).expect("readable folder") {
        let path = entry.expect("directory entry").path();
        let relative = path
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if NOT_THE_TREE.contains(&relative.as_str()) {
            continue;
        }
        names.insert(path.file_name().unwrap().to_string_lossy().into_owned());
        if path.is_dir() {
            names_in_tree(root, &path, names);
        }
    }
}

/// Whether the reference `text`, named in the file `naming` (relative to
/// `root`), is a path that exists.
fn exists(root: &Path, naming: &Path, kind: Kind, text: &str, names: &BTreeSet<String>) -> bool {
    let folder = naming.parent().unwrap_or(Path::new(""));
    let found = |base: &Path| {
        let path = root.join(base).join(text);
        if text.ends_with('/') {
            path.is_dir()
        } else {
            path.exists()
        }
    };
    match kind {
        Kind::Link => found(folder),
        Kind::Code if !text.contains('/') => names.contains(text),
        Kind::Code => folder.ancestors().any(found),
    }
}

/// The paths `text` (the file `naming`, relative to `root`) names that do not
/// exist, as `file:line: path` lines.
fn missing_in(
    root: &Path,
    naming: &Path,
    references: &[Reference],
    names: &BTreeSet<String>,
) -> Vec<String> {
    references
        .iter()
        .filter(|(_, _, text)| looks_like_path(text) && !skipped(text))
        .filter(|(_, kind, text)| !exists(root, naming, *kind, text, names))
        .map(|(line, _, text)| format!("{}:{line}: {text}", naming.display()))
        .collect()
}

/// The documents this test reads, relative to the root: Markdown first, then `src/`.
fn documents(root: &Path) -> Vec<PathBuf> {
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .expect("docs/")
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.push(root.join("README.md"));
    docs.push(root.join("tests/README.md"));
    rust_files(&root.join("src"), &mut docs);
    docs.sort();
    docs.iter()
        .map(|path| path.strip_prefix(root).unwrap().to_path_buf())
        .collect()
}

#[test]
fn every_path_the_docs_name_exists() {
    let root = root();
    let mut names = BTreeSet::new();
    names_in_tree(&root, &root, &mut names);
    let mut missing = Vec::new();
    let documents = documents(&root);
    for naming in &documents {
        let text = std::fs::read_to_string(root.join(naming)).expect("readable document");
        let found = if naming.extension().is_some_and(|e| e == "rs") {
            references(&text, rust_doc)
        } else {
            references(&text, markdown)
        };
        missing.extend(missing_in(&root, naming, &found, &names));
    }
    assert!(documents.len() > 50, "read {} documents", documents.len());
    assert!(
        missing.is_empty(),
        "{} paths named in the docs do not exist:\n{}",
        missing.len(),
        missing.join("\n")
    );
}

#[test]
fn what_counts_as_a_path() {
    for path in [
        "src/error.rs",
        "docs/",
        "tests/it/",
        "Cargo.toml",
        "../www/state.js",
        "simulate/worker.js",
        "tests/fixtures/timedomain_small.input.json",
    ] {
        assert!(looks_like_path(path), "{path}");
    }
    for not_a_path in [
        "https://example.org/a.js",
        "/usr/bin/chromium",
        "/embed.html",
        "*.json",
        "tests/cases/*.json",
        "FILE.json",
        "DIR/shard-I-of-N.json",
        "OUT_DIR",
        "bridge.modes[0].shape",
        "JSON.parse",
        "application/wasm",
        "m/s",
        "codes.setra",
        ".wasm",
        "r/ζ",
        "0.02@30:0.95/0.07",
        "footbridge assess examples/de-gasperi.json",
    ] {
        assert!(!looks_like_path(not_a_path), "{not_a_path}");
    }
    assert!(skipped("target/release/footbridge") && skipped("pkg/") && skipped("site"));
    assert!(!skipped("src/pkg/x.rs"));
}

#[test]
fn a_missing_path_is_reported_with_its_file_and_line() {
    // a document of three lines naming, in order: a file that exists, a
    // folder written as a file, a link to a missing page, a URL and a fenced
    // command; only lines 2 and 3 hold missing paths
    let root = root();
    let text = "See `src/error.rs` and [the page](ARCHITECTURE.md#the-floors).\n\
                The model is `src/crowd/model.rs`, `src/error.rs/`.\n\
                [Gone](gone.md), <https://example.org/x.md>\n\
                ```sh\nfootbridge assess `examples/nothing.json`\n```\n";
    let names = BTreeSet::from([String::from("error.rs")]);
    let found = references(text, markdown);
    let missing = missing_in(&root, Path::new("docs/example.md"), &found, &names);
    assert_eq!(
        missing,
        [
            "docs/example.md:2: src/crowd/model.rs",
            "docs/example.md:2: src/error.rs/",
            "docs/example.md:3: gone.md",
        ]
    );
}
