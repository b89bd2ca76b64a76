//! The layering of `docs/architecture.md` holds: read from `cargo metadata`, every workspace
//! crate depends only on the crates its layer allows, and the architecture document names every
//! crate of the workspace and no crate that does not exist.

use std::collections::BTreeMap;
use std::process::Command;

use serde_json::Value;

/// Workspace crate name -> its dependencies on other workspace crates, as (name, kind) with
/// kind `normal`, `dev` or `build`.
fn workspace_dependencies() -> BTreeMap<String, Vec<(String, String)>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: Value = serde_json::from_slice(&out.stdout).expect("cargo metadata is JSON");
    let packages = meta["packages"].as_array().expect("packages");
    let names: Vec<String> = packages
        .iter()
        .map(|p| p["name"].as_str().unwrap().to_string())
        .collect();
    packages
        .iter()
        .map(|p| {
            let deps = p["dependencies"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| names.iter().any(|n| n == d["name"].as_str().unwrap()))
                .map(|d| {
                    (
                        d["name"].as_str().unwrap().to_string(),
                        d["kind"].as_str().unwrap_or("normal").to_string(),
                    )
                })
                .collect();
            (p["name"].as_str().unwrap().to_string(), deps)
        })
        .collect()
}

/// The crates below the missions: what an application may build on.
const MISSION_BASE: &[&str] = &["uavflow-model", "uavflow-mission", "uavflow-protocols"];

/// Which workspace crates `name` may depend on outside dev-dependencies; `None`: any (the
/// binaries and the facade at the top). A crate that depends on `uavflow-mission` and is none
/// of the fixed layers is an application.
fn allowed(name: &str, deps: &[(String, String)]) -> Option<Vec<&'static str>> {
    match name {
        "uavflow-model" | "uavflow-bnb" | "uavflow-testkit" => Some(if name == "uavflow-testkit" {
            vec!["uavflow-model"]
        } else {
            vec![]
        }),
        "uavflow-formulation" => Some(vec!["uavflow-model"]),
        "uavflow-solvers" => Some(vec!["uavflow-model", "uavflow-formulation", "uavflow-bnb"]),
        "uavflow-mission" | "uavflow-protocols" => Some(vec!["uavflow-model"]),
        "uavflow-sim" => Some(vec!["uavflow-model", "uavflow-solvers", "uavflow-mission"]),
        "uavflow-cli" | "xtask" | "uavflow" => None,
        "uavflow-mapping" | "uavflow-tracking" => Some(MISSION_BASE.to_vec()),
        _ if deps.iter().any(|(d, _)| d == "uavflow-mission") => Some(MISSION_BASE.to_vec()),
        other => panic!(
            "crate `{other}` has no layer: give it one in docs/architecture.md and in this test"
        ),
    }
}

#[test]
fn every_crate_depends_only_on_what_its_layer_allows() {
    let all = workspace_dependencies();
    let mut broken = Vec::new();
    for (name, deps) in &all {
        let Some(ok) = allowed(name, deps) else {
            continue;
        };
        for (dep, kind) in deps {
            // The runner must not name a mission even for its own tests; the other layers may
            // use the test kit (and only it) in their tests.
            let dev_exempt = kind == "dev" && name != "uavflow-sim" && dep == "uavflow-testkit";
            if !ok.contains(&dep.as_str()) && !dev_exempt {
                broken.push(format!("{name} -> {dep} ({kind})"));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "dependencies the architecture forbids (docs/architecture.md): {}",
        broken.join(", ")
    );
    // The test kit is for tests and benchmarks only.
    for (name, deps) in &all {
        for (dep, kind) in deps {
            assert!(
                !(dep == "uavflow-testkit" && kind == "normal" && name != "xtask"),
                "{name} depends on uavflow-testkit outside its tests"
            );
        }
    }
}

#[test]
fn the_architecture_document_names_exactly_the_crates_that_exist() {
    let all = workspace_dependencies();
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"))
        .expect("docs/architecture.md");
    for name in all.keys().filter(|n| n.starts_with("uavflow-")) {
        assert!(
            doc.contains(&format!("`{name}`")),
            "docs/architecture.md does not describe `{name}`"
        );
    }
    let mut rest = doc.as_str();
    while let Some(at) = rest.find("uavflow-") {
        let tail = &rest[at..];
        let end = tail
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
            .unwrap_or(tail.len());
        let named = tail[..end].trim_end_matches('-');
        assert!(
            all.contains_key(named),
            "docs/architecture.md names `{named}`, which is not a crate of the workspace"
        );
        rest = &tail[end..];
    }
}
