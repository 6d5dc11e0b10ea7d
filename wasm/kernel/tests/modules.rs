//! The kernel's modules use each other one way: no two modules, directly or through others, use
//! each other (`crate::module` in a module's code, its tests left out). A cycle makes a reader
//! hold two files in mind to understand either; this test names the cycle it finds. A module split
//! into parts (`src/run.rs` with `src/run/known.rs`, ...) is one module: its parts' uses are its.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The modules a source text's code (not its tests) uses, other than `name`.
fn used_by(path: &Path, name: &str, used: &mut BTreeSet<String>) {
    let text = std::fs::read_to_string(path).expect("a module's text");
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    for part in code.split("crate::").skip(1) {
        let module: String = part.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        if !module.is_empty() && module != name {
            used.insert(module);
        }
    }
}

/// Each module of src/ with the modules its code (not its tests) uses.
fn uses() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = BTreeMap::new();
    for entry in std::fs::read_dir(&src).expect("the kernel's src/") {
        let path = entry.expect("a file of src/").path();
        if path.extension().and_then(|e| e.to_str()) != Some("rs") {
            continue;
        }
        let name = path.file_stem().and_then(|s| s.to_str()).expect("a module name").to_string();
        let mut used = BTreeSet::new();
        used_by(&path, &name, &mut used);
        // Its parts, if it has any; a part named tests.rs is its tests.
        if let Ok(parts) = std::fs::read_dir(src.join(&name)) {
            for part in parts {
                let part = part.expect("a file of a module's folder").path();
                if part.extension().and_then(|e| e.to_str()) == Some("rs") && part.file_stem() != Some("tests".as_ref())
                {
                    used_by(&part, &name, &mut used);
                }
            }
        }
        out.insert(name, used);
    }
    out
}

/// A cycle through `from`, if there is one, as the modules on it.
fn cycle(graph: &BTreeMap<String, BTreeSet<String>>, from: &str) -> Option<Vec<String>> {
    fn walk(
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        seen: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        let last = path.last().expect("a path has a start").clone();
        for next in graph.get(&last).into_iter().flatten() {
            if *next == path[0] {
                let mut found = path.clone();
                found.push(next.clone());
                return Some(found);
            }
            if seen.insert(next.clone()) {
                path.push(next.clone());
                if let Some(found) = walk(graph, path, seen) {
                    return Some(found);
                }
                path.pop();
            }
        }
        None
    }
    walk(graph, &mut vec![from.to_string()], &mut BTreeSet::new())
}

#[test]
fn no_two_modules_use_each_other() {
    let graph = uses();
    // The scan sees the kernel: its modules, and the uses that are there.
    assert!(graph.len() >= 12, "{} modules", graph.len());
    assert!(graph["run"].contains("archive") && graph["archive"].contains("trial"), "{graph:?}");
    // A part's uses count: `dynamics` reads the body only in its part `dynamics/walker.rs`.
    assert!(graph["dynamics"].contains("body"), "{graph:?}");
    for module in graph.keys() {
        assert_eq!(cycle(&graph, module), None, "a cycle through {module}");
    }
    // And the search finds one where there is one.
    let mut with_cycle = graph.clone();
    with_cycle.get_mut("trial").expect("trial").insert("run".to_string());
    assert!(cycle(&with_cycle, "run").is_some());
}
