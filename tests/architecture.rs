//! The layer order of `src/`, enforced: a top-level module may refer (`crate::x`) only to
//! modules below it, so the structure cannot decay into an import circle again.
//!
//! Bottom to top: `math` -> `fe` -> `model` -> `elements` -> `spec` -> `assembly` ->
//! `solvers` -> `analyses` -> `reference` -> `io`; the binary's `cli` sits on top and uses
//! the library as `driveline::`. The facade (`lib.rs`, `prelude.rs`, `error.rs`, which
//! wraps every layer's error) may be referred to from anywhere. References inside
//! `#[cfg(test)]` modules and comments do not count (as in the README's table of edges).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The layers, bottom first.
const LAYERS: [&str; 10] = [
    "math",
    "fe",
    "model",
    "elements",
    "spec",
    "assembly",
    "solvers",
    "analyses",
    "reference",
    "io",
];

/// Modules every layer may name.
const FACADE: [&str; 3] = ["error", "prelude", "lib"];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src is readable") {
        let p = e.expect("directory entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level module a file of `src/` belongs to.
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).expect("under src");
    let first = rel.components().next().expect("a component");
    let name = first.as_os_str().to_string_lossy();
    name.strip_suffix(".rs").unwrap_or(&name).to_string()
}

/// Code of a file without unit-test modules (from the first `#[cfg(test)]` on) and
/// comments.
fn code(text: &str) -> String {
    let cut = text.find("#[cfg(test)]").unwrap_or(text.len());
    text[..cut]
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every top-level module `text` refers to through `crate::`, with counts.
fn references(text: &str) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    let mut add = |name: &str| *out.entry(name.to_string()).or_insert(0) += 1;
    let bytes = text.as_bytes();
    let mut i = 0;
    while let Some(k) = text[i..].find("crate::") {
        let start = i + k;
        i = start + "crate::".len();
        // a path, not the tail of another identifier
        if start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_') {
            continue;
        }
        let rest = &text[i..];
        if let Some(group) = rest.strip_prefix('{') {
            // use crate::{a::b, c}: the first segment of each item at depth 0
            let mut depth = 0;
            let mut item_start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => item_start = true,
                    c if item_start && (c.is_ascii_alphabetic() || c == '_') => {
                        let name: String = group[j..]
                            .chars()
                            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect();
                        add(&name);
                        item_start = false;
                    }
                    _ => {}
                }
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                add(&name);
            }
        }
    }
    out
}

#[test]
fn layers_import_only_downward() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    let mut edges: BTreeMap<(String, String), usize> = BTreeMap::new();
    let mut violations = Vec::new();
    for f in &files {
        let from = module_of(&src, f);
        // the binary: on top of everything, and its `crate::` is the binary crate
        if from == "cli" || from == "main" {
            continue;
        }
        let text = std::fs::read_to_string(f).expect("source is readable");
        for (to, n) in references(&code(&text)) {
            if to == from || to == "self" || to == "super" {
                continue;
            }
            *edges.entry((from.clone(), to.clone())).or_insert(0) += n;
            if FACADE.contains(&from.as_str()) || FACADE.contains(&to.as_str()) {
                continue;
            }
            match (rank(&from), rank(&to)) {
                (Some(a), Some(b)) if b < a => {}
                (Some(_), Some(_)) => violations.push(format!(
                    "{}: `{from}` refers to `{to}` ({n}x), which is not below it",
                    f.strip_prefix(&src).unwrap_or(f).display()
                )),
                _ => violations.push(format!(
                    "{}: `{from}` -> `{to}`: a top-level module not in the declared order \
                     (add it to LAYERS in tests/architecture.rs and to the README)",
                    f.strip_prefix(&src).unwrap_or(f).display()
                )),
            }
        }
    }
    for ((a, b), n) in &edges {
        eprintln!("{a:>10} -> {b} ({n})");
    }
    assert!(
        violations.is_empty(),
        "imports against the layer order {}:\n{}",
        LAYERS.join(" -> "),
        violations.join("\n")
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut missing = Vec::new();
    for e in std::fs::read_dir(&src).expect("src is readable") {
        let p = e.expect("entry").path();
        let name = module_of(&src, &p);
        let known = LAYERS.contains(&name.as_str())
            || FACADE.contains(&name.as_str())
            || name == "main"
            || name == "cli";
        if !known && (p.is_dir() || p.extension().is_some_and(|x| x == "rs")) {
            missing.push(name);
        }
    }
    assert!(missing.is_empty(), "modules without a layer: {missing:?}");
}

#[test]
fn the_reference_parser_sees_groups_and_paths() {
    let r =
        references("use crate::{model::{Model, State}, math::Real};\nlet x = crate::fe::reduce();");
    assert_eq!(r.get("model"), Some(&1));
    assert_eq!(r.get("math"), Some(&1));
    assert_eq!(r.get("fe"), Some(&1));
    assert_eq!(r.len(), 3);
    // a `#[cfg(test)]` tail and comments are not code
    let c = code("use crate::a::x;\n// crate::b\n#[cfg(test)]\nmod t { use crate::c; }");
    assert_eq!(references(&c).keys().collect::<Vec<_>>(), ["a"]);
}
