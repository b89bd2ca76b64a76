//! `uavflow simulate ... --snapshots DIR`: every interval's problem is written as a snapshot
//! file, and solving that file again, from the command line or through the library, gives the
//! trace's decision: the same status and energy (1e-9 relative) for every interval of the
//! paper's tracking and mapping missions.

mod common;

use std::path::Path;

use common::{answer_json, fresh, solve, text, uavflow};
use uavflow_model::Snapshot;
use uavflow_sim::trace::{read_jsonl, JSONL_FILE};
use uavflow_sim::TraceRow;
use uavflow_solvers::{solve_interval, Backend, SolveOptions};

/// Flies `mission` with the paper's setting into `dir/out`, snapshots into `dir/snap`; the rows.
fn fly(dir: &Path, mission: &str) -> Vec<TraceRow> {
    let (out, snap) = (dir.join("out"), dir.join("snap"));
    let run = uavflow([
        "simulate",
        mission,
        "--out",
        out.to_str().unwrap(),
        "--snapshots",
        snap.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    let rows = read_jsonl(&out.join(JSONL_FILE)).unwrap();
    let files = std::fs::read_dir(&snap).unwrap().count();
    assert_eq!(files, rows.len(), "one snapshot per flown interval");
    rows
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

#[test]
fn every_tracking_snapshot_solved_from_the_cli_gives_the_traces_energy() {
    let dir = fresh("snapshots_out", "tracking");
    let rows = fly(&dir, "tracking");
    assert_eq!(rows.len(), 60, "the paper's mission flies 60 intervals");
    for r in &rows {
        let file = dir.join("snap").join(format!("{}.json", r.interval));
        let out = solve(&file, &["--format", "json"]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let a = answer_json(&out, &file.display().to_string());
        assert_eq!(a["status"], r.status.as_str(), "interval {}", r.interval);
        let e = a["energy_j"].as_f64().unwrap();
        assert!(
            close(e, r.energy_j),
            "interval {}: solved again {e} J, trace {} J",
            r.interval,
            r.energy_j
        );
        // The motion is part of the question: the answer carries one motion per UAV.
        assert_eq!(a["motion"].as_array().unwrap().len(), 3);
    }
}

#[test]
fn every_mapping_snapshot_solved_again_gives_the_traces_energy() {
    let dir = fresh("snapshots_out", "mapping");
    let rows = fly(&dir, "mapping");
    assert!(
        rows.len() > 100,
        "the paper's survey flies hundreds of intervals"
    );
    let solver = Backend::default_backend().solver().unwrap();
    let options = SolveOptions::default();
    for r in &rows {
        let file = dir.join("snap").join(format!("{}.json", r.interval));
        let interval = Snapshot::parse_interval(&std::fs::read_to_string(&file).unwrap()).unwrap();
        let answer = solve_interval(solver.as_ref(), &interval, &options).unwrap();
        let e = answer.solution().energy_j().unwrap();
        assert!(
            close(e, r.energy_j),
            "interval {}: solved again {e} J, trace {} J",
            r.interval,
            r.energy_j
        );
    }
    // And a few through the command line, as a user would.
    for r in rows.iter().step_by(rows.len() / 4) {
        let file = dir.join("snap").join(format!("{}.json", r.interval));
        let out = solve(&file, &["--format", "json"]);
        let a = answer_json(&out, &file.display().to_string());
        assert!(close(a["energy_j"].as_f64().unwrap(), r.energy_j));
    }
}
