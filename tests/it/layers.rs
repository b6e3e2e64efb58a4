//! Dependencies point one way: every `crate::` path in the library names a
//! module of its own layer or of a layer below (`src/lib.rs`, "Layers").
//! Within the model, the shared modules (`units`, `regression`, `frame`)
//! import none of the three papers' folders.

use std::path::{Path, PathBuf};

/// The library's top-level modules, bottom layer first. Modules on one
/// line are one layer and may not import each other.
const LAYERS: [&[&str]; 9] = [
    &["model", "columns"],
    &["geometry"],
    &["blocking"],
    &["fleet"],
    &["scenario"],
    &["sim"],
    &["study", "sweep", "observe"],
    &["report"],
    &["output"],
];

/// The model's shared modules and the paper folders they may not import.
const MODEL_SHARED: [&str; 3] = ["units", "regression", "frame"];
const MODEL_PAPERS: [&str; 3] = ["traffic", "manoeuvring", "wind"];

fn layer(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

/// Every `crate::a::b` path in `source`, as `(line, a, b)`.
fn crate_paths(source: &str) -> Vec<(usize, String, String)> {
    let mut out = Vec::new();
    for (n, line) in source.lines().enumerate() {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            let after = &rest[i + "crate::".len()..];
            let ident = |s: &str| -> String {
                s.chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect()
            };
            let top = ident(after);
            let second = after[top.len()..]
                .strip_prefix("::")
                .map(ident)
                .unwrap_or_default();
            out.push((n + 1, top, second));
            rest = after;
        }
    }
    out
}

/// The violations in one file of module `own` (its top-level module) and,
/// inside the model, `own_sub` (`units`, `traffic`, …).
fn violations(path: &str, own: &str, own_sub: &str, source: &str) -> Vec<String> {
    let Some(own_layer) = layer(own) else {
        return vec![format!("{path}: `{own}` is in no layer of this test")];
    };
    let mut out = Vec::new();
    for (line, top, second) in crate_paths(source) {
        if top == own {
            if own == "model"
                && MODEL_SHARED.contains(&own_sub)
                && MODEL_PAPERS.contains(&second.as_str())
            {
                out.push(format!(
                    "{path}:{line}: the shared model::{own_sub} imports model::{second}"
                ));
            }
            continue;
        }
        match layer(&top) {
            Some(l) if l < own_layer => {}
            Some(_) => out.push(format!(
                "{path}:{line}: `{own}` imports `crate::{top}`, a layer at or above its own"
            )),
            None => out.push(format!("{path}:{line}: `crate::{top}` is in no layer")),
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn no_module_imports_from_a_layer_above() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut found = Vec::new();
    let mut checked = 0;
    for file in &files {
        let relative = file.strip_prefix(&src).unwrap();
        let parts: Vec<String> = relative
            .iter()
            .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
            .collect();
        // The binary (main.rs, cli/) sits on top; lib.rs only declares.
        if matches!(parts[0].as_str(), "main" | "lib" | "cli") {
            continue;
        }
        let own_sub = parts.get(1).map_or("", String::as_str);
        let source = std::fs::read_to_string(file).unwrap();
        found.extend(violations(
            &relative.display().to_string(),
            &parts[0],
            own_sub,
            &source,
        ));
        checked += 1;
    }
    assert!(
        checked > 60,
        "only {checked} files found under {}",
        src.display()
    );
    assert!(found.is_empty(), "upward imports:\n{}", found.join("\n"));
}

#[test]
fn an_upward_import_is_caught() {
    // Each of these, added to a real file, must fail the test above.
    let upward = "use crate::sim::run::RunSummary;\n";
    assert_eq!(
        violations("model/units.rs", "model", "units", upward).len(),
        1
    );
    let sideways = "fn f() -> crate::sweep::Task { todo!() }\n";
    assert_eq!(
        violations("observe/mod.rs", "observe", "mod", sideways).len(),
        1
    );
    let into_a_paper = "use crate::model::traffic::speed::regression_speed_kn;\n";
    assert_eq!(
        violations("model/units.rs", "model", "units", into_a_paper).len(),
        1
    );
    // Downward and own-module paths are fine.
    let fine = "use crate::model::units::kn_to_mps;\nuse crate::sim::engine::Simulation;\n";
    assert!(violations("report/x.rs", "report", "x", fine).is_empty());
    assert!(violations("model/traffic/x.rs", "model", "traffic", fine).len() == 1);
}
