//! `uavflow replay`: a run's recorded intervals solved again agree with the trace, with the same
//! backend and with another one; an energy edited by hand in the trace is reported with its
//! interval (exit 1); a run without snapshots is refused naming the option (exit 2).

mod common;

use std::path::Path;

use common::{fresh, text, uavflow};

fn fly(dir: &Path) {
    let out = dir.join("out");
    let run = uavflow([
        "simulate",
        "tracking",
        "--out",
        out.to_str().unwrap(),
        "--snapshots",
        out.join("snapshots").to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
}

#[test]
fn a_replay_agrees_and_an_edited_energy_is_reported() {
    let dir = fresh("replay", "tracking");
    fly(&dir);
    let out = dir.join("out");
    let same = uavflow(["replay", out.to_str().unwrap()]);
    assert_eq!(
        same.status.code(),
        Some(0),
        "{}{}",
        text(&same.stdout),
        text(&same.stderr)
    );
    let said = text(&same.stdout);
    assert!(
        said.contains("replayed 60 of 60") && said.contains(": 0 differ"),
        "{said}"
    );

    // Another backend on a few intervals: the same optima.
    let other = uavflow([
        "replay",
        out.to_str().unwrap(),
        "--solver",
        "enumerate",
        "--intervals",
        "5..9",
    ]);
    assert_eq!(other.status.code(), Some(0), "{}", text(&other.stdout));
    assert!(text(&other.stdout).contains("replayed 5 of 5 recorded intervals with enumerate"));

    // Interval 17's energy edited by hand (+1 %): reported, exit 1.
    let trace = out.join("trace.jsonl");
    let edited: Vec<String> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .map(|line| {
            let mut row: serde_json::Value = serde_json::from_str(line).unwrap();
            if row["interval"] == 17 {
                let e = row["energy_j"].as_f64().unwrap();
                row["energy_j"] = serde_json::json!(e * 1.01);
            }
            row.to_string()
        })
        .collect();
    std::fs::write(&trace, edited.join("\n") + "\n").unwrap();
    let diff = uavflow(["replay", out.to_str().unwrap()]);
    assert_eq!(diff.status.code(), Some(1), "{}", text(&diff.stdout));
    let said = text(&diff.stdout);
    assert!(said.contains("interval 17: energy"), "{said}");
    assert!(said.contains(": 1 differ"), "{said}");
    assert!(!said.contains("interval 16:"), "{said}");
}

#[test]
fn a_run_without_snapshots_is_refused_naming_the_option() {
    let dir = fresh("replay", "no_snapshots");
    let out = dir.join("out");
    let run = uavflow([
        "simulate",
        "tracking",
        "--out",
        out.to_str().unwrap(),
        "--seed",
        "1",
    ]);
    assert_eq!(run.status.code(), Some(0));
    let refused = uavflow(["replay", out.to_str().unwrap(), "--intervals", "0..2"]);
    assert_eq!(refused.status.code(), Some(2));
    let err = text(&refused.stderr);
    assert!(
        err.contains("--snapshots") && err.contains("0.json"),
        "{err}"
    );
}
