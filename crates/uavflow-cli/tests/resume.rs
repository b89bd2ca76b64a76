//! `uavflow simulate ... --resume`: a run killed with SIGKILL three times and resumed each time
//! ends with the files of an uninterrupted run (solve times aside); a trace cut in the middle
//! of a line resumes cleanly; a resume with other settings than the recorded run is refused
//! naming the setting (exit 2); a run started without --resume over an earlier trace says so.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{fresh, text, uavflow, write};
use serde_json::Value;

/// The files a finished tracking run writes.
const FILES: [&str; 9] = [
    "trace.jsonl",
    "trace.csv",
    "summary.json",
    "config.toml",
    "normalised_energy.svg",
    "aggregators.svg",
    "trajectories.svg",
    "position_error.svg",
    "batteries.svg",
];

/// `simulate tracking --config CONFIG --out OUT EXTRA...` as arguments.
fn args(config: &Path, out: &Path, extra: &[&str]) -> Vec<String> {
    let mut a: Vec<String> = ["simulate", "tracking", "--config"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    a.push(config.display().to_string());
    a.push("--out".into());
    a.push(out.display().to_string());
    a.extend(extra.iter().map(|s| s.to_string()));
    a
}

/// Lines of `path` that end with a newline (0 when it does not exist).
fn complete_lines(path: &Path) -> usize {
    std::fs::read(path).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count())
}

/// Starts the run and kills it (SIGKILL) as soon as its trace has `lines` complete lines;
/// returns whether it was still running when killed.
fn kill_at(run_args: &[String], trace: &Path, lines: usize) -> bool {
    let mut child = Command::new(env!("CARGO_BIN_EXE_uavflow"))
        .args(run_args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(300);
    loop {
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        if complete_lines(trace) >= lines {
            // Child::kill sends SIGKILL on Unix: no handler runs, nothing is flushed.
            child.kill().unwrap();
            child.wait().unwrap();
            return true;
        }
        assert!(
            Instant::now() < deadline,
            "the run never reached {lines} rows"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// A JSON Lines trace without the rows' solve times.
fn rows_without_solve_times(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| {
            let mut row: Value = serde_json::from_str(l).unwrap();
            row.as_object_mut().unwrap().remove("solve_s");
            row
        })
        .collect()
}

/// A CSV trace without its `solve_s` column.
fn csv_without_solve_times(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|&c| c == "solve_s").unwrap();
    text.lines()
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(col);
            cells.join(",")
        })
        .collect()
}

/// A summary without the solve-time fields.
fn summary_without_solve_times(path: &Path) -> Value {
    let mut s: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let o = s.as_object_mut().unwrap();
    assert!(o.remove("solve_s_median").is_some() && o.remove("solve_s_worst").is_some());
    s
}

/// Every file of run `got` equals that of run `want`, solve times aside.
fn same_files(want: &Path, got: &Path) {
    let (w, g) = (want.join("trace.jsonl"), got.join("trace.jsonl"));
    assert_eq!(rows_without_solve_times(&w), rows_without_solve_times(&g));
    let (w, g) = (want.join("trace.csv"), got.join("trace.csv"));
    assert_eq!(csv_without_solve_times(&w), csv_without_solve_times(&g));
    let (w, g) = (want.join("summary.json"), got.join("summary.json"));
    assert_eq!(
        summary_without_solve_times(&w),
        summary_without_solve_times(&g)
    );
    same_bytes(want, got, &FILES[3..]);
}

/// The files `names` of run `got` equal those of run `want` byte for byte.
fn same_bytes(want: &Path, got: &Path, names: &[&str]) {
    for name in names {
        assert_eq!(
            std::fs::read(want.join(name)).unwrap(),
            std::fs::read(got.join(name)).unwrap(),
            "{name} differs"
        );
    }
}

#[test]
fn a_run_killed_three_times_and_resumed_ends_as_an_uninterrupted_run() {
    // 30 tracking intervals solved by branch and bound (about 0.1 s each in a debug build), so
    // that the kills land while the run is going.
    let dir = fresh("resume", "killed");
    let config = write(&dir, "mission.toml", "[tracking]\nintervals = 30\n");
    let reference = dir.join("reference");
    let run = uavflow(args(&config, &reference, &["--solver", "bnb"]));
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    assert_eq!(complete_lines(&reference.join("trace.jsonl")), 30);

    let out = dir.join("killed");
    let trace = out.join("trace.jsonl");
    let first = args(&config, &out, &["--solver", "bnb"]);
    let again = args(&config, &out, &["--solver", "bnb", "--resume"]);
    let mut interrupted = 0;
    for (k, lines) in [6, 14, 22].into_iter().enumerate() {
        let run_args = if k == 0 { &first } else { &again };
        let before = complete_lines(&trace);
        if kill_at(run_args, &trace, lines) {
            interrupted += 1;
        }
        let after = complete_lines(&trace);
        assert!(after >= before.max(lines), "{after} rows after the kill");
        assert!(!out.join("summary.json").exists() || after == 30);
    }
    // The kills are meant to land mid-run; one that came after the end still tests a resume.
    assert!(
        interrupted >= 2,
        "only {interrupted} of the 3 kills interrupted the run"
    );
    let last = uavflow(&again);
    assert_eq!(last.status.code(), Some(0), "{}", text(&last.stderr));
    assert!(
        text(&last.stderr).contains("recorded intervals flown again"),
        "{}",
        text(&last.stderr)
    );
    same_files(&reference, &out);
}

/// A LEACH run of five UAVs with small batteries: head rounds, hashed draws and two UAVs out
/// of energy before the run stops (exit 1, infeasible) after 19 intervals.
const LEACH: &str = "[tracking]\nstrategy = \"leach\"\nbattery_j = 0.3\nintervals = 80\n\
uavs_m = [[0.0, 100.0], [100.0, 0.0], [100.0, 100.0], [200.0, 0.0], [0.0, 200.0]]\n";

#[test]
fn a_trace_cut_in_the_middle_of_a_line_resumes_cleanly() {
    let dir = fresh("resume", "cut");
    let config = write(&dir, "mission.toml", LEACH);
    let reference = dir.join("reference");
    let run = uavflow(args(&config, &reference, &[]));
    assert_eq!(run.status.code(), Some(1), "{}", text(&run.stderr));
    let rows = std::fs::read_to_string(reference.join("trace.jsonl")).unwrap();
    let lines: Vec<&str> = rows.lines().collect();
    assert_eq!(lines.len(), 19);
    assert!(
        lines.iter().filter(|l| l.contains("\"depleted\"")).count() >= 1,
        "the run is meant to have a UAV out of energy"
    );

    // The run as a kill would leave it while writing interval 8: rows 0..=7, half of row 8,
    // no summary, no figures, a CSV one row ahead.
    let out = dir.join("cut");
    std::fs::create_dir_all(&out).unwrap();
    let kept: String = lines[..8].iter().map(|l| format!("{l}\n")).collect();
    let half = &lines[8][..lines[8].len() / 2];
    std::fs::write(out.join("trace.jsonl"), format!("{kept}{half}")).unwrap();
    let csv = std::fs::read_to_string(reference.join("trace.csv")).unwrap();
    let csv_kept: String = csv.lines().take(10).map(|l| format!("{l}\n")).collect();
    std::fs::write(out.join("trace.csv"), csv_kept).unwrap();
    for name in ["config.toml", "run.json"] {
        std::fs::copy(reference.join(name), out.join(name)).unwrap();
    }
    let resumed = uavflow(args(&config, &out, &["--resume"]));
    assert_eq!(resumed.status.code(), Some(1), "{}", text(&resumed.stderr));
    let said = text(&resumed.stderr);
    assert!(
        said.contains("dropped a partly written last line"),
        "{said}"
    );
    assert!(said.contains("8 recorded intervals flown again"), "{said}");
    same_files(&reference, &out);
    // A protocol's intervals have no solve time: the files are equal byte for byte.
    same_bytes(&reference, &out, &FILES);
}

#[test]
fn a_resume_with_other_settings_is_refused_naming_them() {
    let dir = fresh("resume", "settings");
    let config = write(&dir, "mission.toml", LEACH);
    let out = dir.join("out");
    let run = uavflow(args(&config, &out, &[]));
    assert_eq!(run.status.code(), Some(1), "{}", text(&run.stderr));
    let trace = std::fs::read(out.join("trace.jsonl")).unwrap();

    let other = uavflow(args(&config, &out, &["--resume", "--strategy", "pegasis"]));
    assert_eq!(other.status.code(), Some(2), "{}", text(&other.stderr));
    let err = text(&other.stderr);
    assert!(
        err.contains("`tracking.strategy`") && err.contains("\"leach\"") && err.contains("pegasis"),
        "{err}"
    );
    let other = uavflow(args(&config, &out, &["--resume", "--solver", "enumerate"]));
    assert_eq!(other.status.code(), Some(2), "{}", text(&other.stderr));
    let err = text(&other.stderr);
    assert!(err.contains("solver") && err.contains("enumerate"), "{err}");
    let other = uavflow(args(&config, &out, &["--resume", "--seed", "3"]));
    assert_eq!(other.status.code(), Some(2), "{}", text(&other.stderr));
    assert!(text(&other.stderr).contains("`run.seed`"));
    // Nothing was written over.
    assert_eq!(std::fs::read(out.join("trace.jsonl")).unwrap(), trace);

    // A complete line that is not a row is refused naming the line; a row edited by hand is
    // not what the run flies again: refused naming the field.
    let first_line = &trace[..=trace.iter().position(|&b| b == b'\n').unwrap()];
    let mut broken = first_line.to_vec();
    broken.extend_from_slice(b"{\"interval\": 1,\n");
    std::fs::write(out.join("trace.jsonl"), broken).unwrap();
    let bad = uavflow(args(&config, &out, &["--resume"]));
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad.stderr));
    assert!(
        text(&bad.stderr).contains("line 2"),
        "{}",
        text(&bad.stderr)
    );
    let mut row: Value = serde_json::from_slice(first_line).unwrap();
    row["energy_j"] = serde_json::json!(1.0);
    std::fs::write(out.join("trace.jsonl"), format!("{row}\n")).unwrap();
    let bad = uavflow(args(&config, &out, &["--resume"]));
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad.stderr));
    let err = text(&bad.stderr);
    assert!(
        err.contains("interval 0") && err.contains("`energy_j`"),
        "{err}"
    );

    // Nothing to resume.
    let empty = dir.join("empty");
    let none = uavflow(args(&config, &empty, &["--resume"]));
    assert_eq!(none.status.code(), Some(2));
    assert!(text(&none.stderr).contains("no run to continue"));

    // Without --resume an earlier trace is replaced, and stderr says so.
    let fresh_run = uavflow(args(&config, &out, &[]));
    assert_eq!(fresh_run.status.code(), Some(1));
    assert!(
        text(&fresh_run.stderr).contains("replacing the trace of an earlier run (1 intervals)"),
        "{}",
        text(&fresh_run.stderr)
    );
}
