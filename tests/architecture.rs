//! The library's modules form no dependency cycle: data flows one way (src/lib.rs,
//! docs/ARCHITECTURE.md). Read from the source text: every `crate::<module>` a file names is an
//! edge from its top-level module.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Top-level module -> the top-level modules it names, for the library's files.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let top = first.trim_end_matches(".rs").to_string();
        if top == "main" || top == "lib" || top == "cli" {
            continue;
        }
        let text = std::fs::read_to_string(&f).unwrap();
        let deps = g.entry(top.clone()).or_default();
        for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
            for (i, _) in line.match_indices("crate::") {
                let rest = &line[i + 7..];
                // `crate::{a::X, b}` names several modules at once.
                let heads: Vec<&str> = match rest.strip_prefix('{') {
                    Some(group) => group.split('}').next().unwrap_or("").split(',').collect(),
                    None => vec![rest],
                };
                for head in heads {
                    let name: String = head
                        .trim()
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if !name.is_empty() && name != top {
                        deps.insert(name);
                    }
                }
            }
        }
    }
    let tops: BTreeSet<String> = g.keys().cloned().collect();
    for deps in g.values_mut() {
        deps.retain(|d| tops.contains(d));
    }
    g
}

#[test]
fn architecture_has_no_module_cycle() {
    let g = graph();
    assert!(g.len() > 10, "found the modules: {:?}", g.keys());
    // Kahn's algorithm: repeatedly remove modules whose dependencies are all removed.
    let mut left = g.clone();
    while !left.is_empty() {
        let free: Vec<String> = left
            .iter()
            .filter(|(_, d)| d.iter().all(|x| !left.contains_key(x)))
            .map(|(k, _)| k.clone())
            .collect();
        assert!(
            !free.is_empty(),
            "module cycle among {:?}",
            left.iter()
                .map(|(k, d)| format!("{k} -> {d:?}"))
                .collect::<Vec<_>>()
        );
        for k in free {
            left.remove(&k);
        }
    }
}

#[test]
fn architecture_models_know_no_scenario_and_numerics_no_output() {
    let g = graph();
    for low in [
        "units",
        "error",
        "io",
        "observe",
        "linalg",
        "model",
        "inputs",
        "integrate",
        "analysis",
        "detect",
        "sysid",
    ] {
        let d = &g[low];
        for high in [
            "scenario", "report", "plot", "viz", "sim", "simulate", "ident",
        ] {
            assert!(!d.contains(high), "{low} imports {high}: {d:?}");
        }
    }
}
