//! The paper's mapping mission end to end with the default solver: 3 UAVs, 3000 m x 3000 m,
//! B = 10 Mbit/s, zeta = 0.5. Every plan passes the checker (the runner re-checks each one and
//! fails otherwise), the trace files sum to the reported totals, and an identical repeat gives
//! the identical trace, measured solve times aside.

mod common;

use std::path::PathBuf;

use uavflow_mapping::{MappingConfig, Survey};
use uavflow_sim::trace::{read_jsonl, read_summary, CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{Outcome, Runner, StopReason, TraceRow, TraceWriter};
use uavflow_solvers::Backend;

use common::without_times;

fn out_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

fn fly(config: MappingConfig, dir: Option<&PathBuf>) -> Outcome {
    let mut mission = Survey::new(config).unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    match dir {
        Some(d) => {
            let mut writer = TraceWriter::create(d).unwrap();
            Runner::new(&mut mission, solver.as_ref())
                .observer(&mut writer)
                .run()
                .unwrap()
        }
        None => Runner::new(&mut mission, solver.as_ref()).run().unwrap(),
    }
}

fn json_round_trip(rows: &[TraceRow]) -> Vec<TraceRow> {
    rows.iter()
        .map(|r| serde_json::from_str(&serde_json::to_string(r).unwrap()).unwrap())
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-12)
}

#[test]
fn the_papers_mission_runs_end_to_end_and_its_trace_adds_up() {
    let dir = out_dir("paper_mission");
    let config = MappingConfig::default();
    let planned = Survey::new(config.clone()).unwrap().planned_intervals();
    let outcome = fly(config.clone(), Some(&dir));
    let s = &outcome.summary;
    assert_eq!(s.stop, StopReason::MissionComplete);
    assert_eq!(s.intervals, planned);
    assert_eq!(outcome.rows.len(), planned);
    // 11 lanes of 3000 m at 10 m/s for UAV 1 alone take 3300 s = 660 intervals.
    assert!(planned > 660 && planned < 800, "{planned}");

    // Each row is consistent with itself.
    for r in &outcome.rows {
        assert_eq!(r.status, "optimal");
        let sum: f64 = r.uavs.iter().map(|u| u.energy_j).sum();
        assert!(close(sum, r.energy_j), "interval {}", r.interval);
        for u in &r.uavs {
            let parts = u.sense_j + u.process_j + u.receive_j + u.transmit_j;
            assert!(close(parts, u.energy_j), "interval {}", r.interval);
            assert!(u.load_bits <= 10e6 * 5.0 * (1.0 + 1e-9));
        }
        let base: f64 = r.uavs.iter().map(|u| u.baseline_j).sum();
        assert!(close(base, r.baseline_j));
        assert!(
            r.energy_j <= r.baseline_j * (1.0 + 1e-9),
            "interval {}",
            r.interval
        );
        assert!(close(r.normalised, r.energy_j / r.baseline_j));
    }

    // The files hold exactly the rows, and their sums are the reported totals.
    // serde_json's default reader may be one unit in the last place off the written value, so
    // the rows are compared with the same JSON round trip applied to the originals.
    let read = read_jsonl(&dir.join(JSONL_FILE)).unwrap();
    assert!(
        read == json_round_trip(&outcome.rows),
        "the JSON Lines trace differs"
    );
    let total: f64 = read.iter().map(|r| r.energy_j).sum();
    let baseline: f64 = read.iter().map(|r| r.baseline_j).sum();
    assert!(close(total, s.energy_j) && close(baseline, s.baseline_j));
    for (i, u) in s.uavs.iter().enumerate() {
        let e: f64 = read.iter().map(|r| r.uavs[i].energy_j).sum();
        assert!(close(e, u.energy_j));
        let agg = read.iter().filter(|r| r.aggregates(i)).count();
        assert_eq!(agg, u.aggregator_intervals);
    }
    let summary = read_summary(&dir.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.stop, s.stop);
    assert_eq!(summary.intervals, s.intervals);
    assert!(close(summary.energy_j, s.energy_j) && close(summary.saving, s.saving));
    let csv = std::fs::read_to_string(dir.join(CSV_FILE)).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), planned + 1);
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (energy, base) = (col("energy_j"), col("baseline_j"));
    let mut csv_total = 0.0;
    let mut csv_base = 0.0;
    for line in &lines[1..] {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len());
        csv_total += cells[energy].parse::<f64>().unwrap();
        csv_base += cells[base].parse::<f64>().unwrap();
    }
    assert_eq!(csv_total, s.energy_j);
    assert_eq!(csv_base, s.baseline_j);

    // Aggregation pays off in this setting: the chain case with gamma = 0.5.
    assert!(s.saving > 0.2, "saving {}", s.saving);

    // The same run again gives the same trace, solve times aside.
    let again = fly(config, None);
    assert!(
        without_times(&again.rows) == without_times(&outcome.rows),
        "the repeat differs"
    );
    assert_eq!(again.summary.energy_j, s.energy_j);
}

/// FNV-1a, 64 bit, of `bytes`.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The runner knows no mission: the paper's mission flown through it gives the trace the
/// mapping-specific runner gave before the mission layer was opened, cell for cell. The digest
/// is FNV-1a of `trace.csv` as that runner wrote it for `uavflow simulate mapping` (default
/// setting, dp), with the `solve_s` and `nodes` columns removed (the solver's time and work,
/// which change with its implementation, not with its answers; lines joined by `\n`, final
/// newline kept); here the same is taken of today's CSV without those and without the
/// survey's own columns (`uav{i}_lane`, `fallback`), which are additions.
#[test]
fn the_papers_mission_gives_the_same_trace_as_before_the_mission_layer() {
    let dir = out_dir("paper_mission_identity");
    let outcome = fly(MappingConfig::default(), Some(&dir));
    assert_eq!(outcome.rows.len(), 719);
    // The closing figure of the mapping runs: 990.071 kJ against 2038.730 kJ.
    assert_eq!(format!("{:.4}", outcome.summary.normalised), "0.4856");
    let csv = std::fs::read_to_string(dir.join(CSV_FILE)).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let keep: Vec<usize> = (0..header.len())
        .filter(|&k| {
            let name = header[k];
            name != "solve_s"
                && name != "nodes"
                && name != "fallback"
                && !(name.starts_with("uav") && name.ends_with("_lane"))
        })
        .collect();
    assert_eq!(keep.len(), header.len() - 2 - 3 - 1);
    let mut old = String::new();
    for line in std::iter::once(header.join(",")).chain(lines.map(str::to_string)) {
        let cells: Vec<&str> = line.split(',').collect();
        let kept: Vec<&str> = keep.iter().map(|&k| cells[k]).collect();
        old.push_str(&kept.join(","));
        old.push('\n');
    }
    assert_eq!(old.len(), 390_799);
    assert_eq!(fnv1a(old.as_bytes()), 0x0bca_29b8_e4c2_a54b);
    // The lanes: UAV 0 starts on lane 1, and every UAV ends its mission with no lane.
    let first = &outcome.rows[0].mission;
    assert_eq!(first.get("uav0_lane"), Some(&serde_json::json!(1)));
    assert_eq!(first.get("uav2_lane"), Some(&serde_json::json!(3)));
    assert_eq!(
        outcome.summary.mission.get("lanes"),
        Some(&serde_json::json!(31))
    );
}
