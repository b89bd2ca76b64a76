//! End-to-end tests of `uavflow simulate mapping`: the printed configuration, a short mission
//! from a TOML and from a JSON file, errors that name the field (exit 2), and SIGINT half way
//! through a run, which must leave a valid trace of the finished intervals.

mod common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{fresh, text, uavflow, write};
use uavflow_mapping::MappingConfig;
use uavflow_sim::config::{from_path, from_toml};
use uavflow_sim::trace::{read_jsonl, read_summary, CSV_FILE, JSONL_FILE, SUMMARY_FILE};
use uavflow_sim::{RunSettings, StopReason};

/// The shape of a mapping mission file, read back with the runner's parsers.
#[derive(Debug, Default, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
struct MappingRun {
    run: RunSettings,
    mapping: MappingConfig,
}

/// A short mission: 7 lanes over 600 m x 300 m, about 40 intervals.
const SMALL_TOML: &str = "[mapping.region]\nlength_m = 600.0\nwidth_m = 300.0\n";

#[test]
fn print_config_shows_the_papers_setting_as_a_file_to_edit() {
    let out = uavflow(["simulate", "mapping", "--print-config"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let printed = text(&out.stdout);
    assert_eq!(
        from_toml::<MappingRun>(&printed).unwrap(),
        MappingRun::default()
    );
    for needle in [
        "overlap_factor = 0.5",
        "bandwidth_bps = 10000000.0",
        "packet_bits = 921600.0",
        "bandwidth_scope = \"per_uav\"",
    ] {
        assert!(printed.contains(needle), "{needle} missing");
    }
}

/// What `--print-config` prints for a mission file holding `content`, in folder `name`.
fn print_config_of(name: &str, content: &str) -> String {
    let dir = fresh("simulate", name);
    let file = write(&dir, "m.toml", content);
    let out = uavflow([
        "simulate",
        "mapping",
        "--print-config",
        "--config",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    text(&out.stdout)
}

#[test]
fn print_config_reflects_the_given_file() {
    let printed = print_config_of("print_given", "[mapping]\noverlap_factor = 0.9\n");
    let run = from_toml::<MappingRun>(&printed).unwrap();
    assert_eq!(run.mapping.overlap_factor, 0.9);
}

#[test]
fn the_shared_bandwidth_scope_round_trips_through_print_config() {
    let printed = print_config_of(
        "print_shared",
        "[mapping.radio]\nbandwidth_scope = \"shared\"\n",
    );
    assert!(
        printed.contains("bandwidth_scope = \"shared\""),
        "{printed}"
    );
    let run = from_toml::<MappingRun>(&printed).unwrap();
    assert_eq!(
        run.mapping.radio.bandwidth_scope,
        uavflow_model::BandwidthScope::Shared
    );
}

#[test]
fn a_short_mission_writes_trace_summary_and_figures() {
    let dir = fresh("simulate", "short");
    let file = write(&dir, "small.toml", SMALL_TOML);
    let out_dir = dir.join("run");
    let out = uavflow([
        "simulate",
        "mapping",
        "--config",
        file.to_str().unwrap(),
        "--solver",
        "enumerate",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    for needle in [
        "mission complete",
        "saving",
        "UAV 2",
        "solve time: median",
        "baseline (kJ)",
    ] {
        assert!(stdout.contains(needle), "{needle} missing from\n{stdout}");
    }
    let rows = read_jsonl(&out_dir.join(JSONL_FILE)).unwrap();
    let summary = read_summary(&out_dir.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.stop, StopReason::MissionComplete);
    assert_eq!(rows.len(), summary.intervals);
    assert_eq!(summary.info.planned_intervals, Some(rows.len()));
    let csv = std::fs::read_to_string(out_dir.join(CSV_FILE)).unwrap();
    assert_eq!(csv.lines().count(), rows.len() + 1);
    for svg in [
        "normalised_energy.svg",
        "aggregators.svg",
        "vector_field.svg",
    ] {
        let s = std::fs::read_to_string(out_dir.join(svg)).unwrap();
        assert!(s.contains("<svg"), "{svg}");
    }
    // The configuration of the run is kept next to its trace and reads back the same.
    let kept = from_path::<MappingRun>(&out_dir.join("config.toml")).unwrap();
    assert_eq!(kept, from_toml::<MappingRun>(SMALL_TOML).unwrap());
}

#[test]
fn a_json_mission_file_is_read_as_json() {
    let dir = fresh("simulate", "json");
    let file = write(
        &dir,
        "small.json",
        r#"{"run": {"max_intervals": 4},
            "mapping": {"region": {"length_m": 600.0, "width_m": 300.0},
                        "data_types": "overlap_cliques", "gamma": "one_minus_zeta"}}"#,
    );
    let out_dir = dir.join("run");
    let out = uavflow([
        "simulate",
        "mapping",
        "--config",
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary = read_summary(&out_dir.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.stop, StopReason::IntervalLimit);
    assert_eq!(summary.intervals, 4);
}

#[test]
fn bad_configuration_values_name_the_field_and_exit_2() {
    let dir = fresh("simulate", "bad");
    let cases = [
        (
            "zeta.toml",
            "[mapping]\noverlap_factor = 1.5\n",
            "mapping.overlap_factor",
        ),
        ("unknown.toml", "[mapping]\nzeta = 0.5\n", "mapping.zeta"),
        (
            "type.toml",
            "[mapping.radio]\nbandwidth_bps = \"10M\"\n",
            "mapping.radio.bandwidth_bps",
        ),
        ("syntax.toml", "[mapping\n", "invalid TOML"),
        (
            "gamma.json",
            r#"{"mapping": {"gamma": "half"}}"#,
            "mapping.gamma",
        ),
        (
            "step.toml",
            "[mapping.guidance]\nstep_s = -1.0\n",
            "mapping.guidance.step_s",
        ),
        (
            "limit.toml",
            "[run]\nsolve_time_limit_s = 0.0\n",
            "run.solve_time_limit_s",
        ),
        (
            "scope.toml",
            "[mapping.radio]\nbandwidth_scope = \"fleet\"\n",
            "mapping.radio.bandwidth_scope",
        ),
        (
            // The default base written out beside a list of bases.
            "bases.toml",
            "[mapping]\nbase_m = [1500.0, 1500.0]\nbases_m = [[500.0, 500.0], [2500.0, 2500.0]]\n",
            "mapping.bases_m",
        ),
    ];
    for (name, content, field) in cases {
        let file = write(&dir, name, content);
        let out = uavflow(["simulate", "mapping", "--config", file.to_str().unwrap()]);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert!(stderr.contains(field), "{name}: {stderr}");
        assert!(
            stderr.contains(name),
            "{name}: the file is not named: {stderr}"
        );
        assert!(out.stdout.is_empty(), "{name}");
    }
    let missing = dir.join("does-not-exist.toml");
    let out = uavflow(["simulate", "mapping", "--config", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("does-not-exist.toml"));
}

#[test]
fn an_unknown_solver_lists_the_compiled_ones() {
    let out = uavflow(["simulate", "mapping", "--solver", "scip", "--print-config"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("enumerate"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn sigint_half_way_leaves_a_valid_trace_of_the_finished_intervals() {
    // Lanes 100 km long: several thousand intervals, far more than finish before the signal.
    let dir = fresh("simulate", "sigint");
    let file = write(
        &dir,
        "long.toml",
        "[mapping.region]\nlength_m = 600.0\nwidth_m = 100000.0\n",
    );
    let out_dir = dir.join("run");
    let mut child = Command::new(env!("CARGO_BIN_EXE_uavflow"))
        .args(["simulate", "mapping", "--config", file.to_str().unwrap()])
        .arg("--out")
        .arg(&out_dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let jsonl = out_dir.join(JSONL_FILE);
    let start = Instant::now();
    loop {
        let lines = std::fs::read_to_string(&jsonl).map_or(0, |t| t.lines().count());
        if lines >= 5 {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no trace rows appeared"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("Ctrl-C"), "{stderr}");
    let summary = read_summary(&out_dir.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.stop, StopReason::Interrupted);
    let planned = summary.info.planned_intervals.unwrap();
    assert!(
        summary.intervals >= 5 && summary.intervals < planned,
        "{}",
        summary.intervals
    );
    let rows = read_jsonl(&jsonl).unwrap();
    assert_eq!(rows.len(), summary.intervals);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.interval, k);
    }
    let csv = std::fs::read_to_string(out_dir.join(CSV_FILE)).unwrap();
    assert_eq!(csv.lines().count(), rows.len() + 1);
    let total: f64 = rows.iter().map(|r| r.energy_j).sum();
    assert!((total - summary.energy_j).abs() <= 1e-9 * total);
    assert!(text(&out.stdout).contains("interrupted"));
}
