//! End-to-end tests of `uavflow simulate tracking`: a short mission writes the trace with the
//! tracker's columns and every UAV's motion, the pursuit strategy flies as a checked rule, a
//! target out of reach stops the run with exit 1 and a reason, and bad values exit 2 naming the
//! field.

mod common;

use std::path::Path;
use std::process::Output;

use common::{fresh, text, uavflow, write};
use uavflow_sim::trace::{read_jsonl, read_summary, CSV_FILE, JSONL_FILE, SUMMARY_FILE};

fn fly(dir: &Path, toml: &str) -> Output {
    let config = write(dir, "mission.toml", toml);
    let out = dir.join("out");
    uavflow([
        "simulate",
        "tracking",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--seed",
        "3",
    ])
}

#[test]
fn a_short_mission_writes_the_trackers_columns_and_the_motion() {
    let dir = fresh("simulate_tracking", "short");
    let out = fly(&dir, "[tracking]\nintervals = 4\n");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("mission complete"), "{stdout}");
    assert!(stdout.contains("position RMSE"), "{stdout}");
    let run = dir.join("out");
    let csv = std::fs::read_to_string(run.join(CSV_FILE)).unwrap();
    let header = csv.lines().next().unwrap();
    for col in [
        "uav2_speed_mps",
        "uav0_end_x_m",
        "truth_x_m",
        "estimate_y_m",
        "nees",
        "information",
        "baseline_b_j",
    ] {
        assert!(header.split(',').any(|h| h == col), "{col} missing");
    }
    let rows = read_jsonl(&run.join(JSONL_FILE)).unwrap();
    assert_eq!(rows.len(), 4);
    // The paper's start: the first interval plans against the origin (hat q(1|0) = 0), and the
    // truth starts at (20, 20) m and moves by (10, 15) m per interval plus noise.
    assert_eq!(rows[0].mission.get("predicted_x_m").unwrap(), 0.0);
    assert_eq!(rows[0].mission.get("truth_x_m").unwrap(), 20.0);
    for r in &rows {
        // pi_min = 6 holds every interval, and every UAV moves within [10, 30] m/s.
        assert!(r.mission.get("information").unwrap().as_f64().unwrap() >= 6.0 - 1e-9);
        for u in &r.uavs {
            let m = u.motion.unwrap();
            assert!((10.0 - 1e-9..=30.0 + 1e-9).contains(&m.speed_mps));
        }
        // (b) is never below the optimised plan, whose sensors it keeps.
        let b = r.mission.get("baseline_b_j").unwrap().as_f64().unwrap();
        assert!(r.energy_j <= b * (1.0 + 1e-9));
    }
    let summary = read_summary(&run.join(SUMMARY_FILE)).unwrap();
    assert_eq!(summary.info.seed, 3);
    assert!(summary.mission.get("position_rmse_m").is_some());
    assert_eq!(summary.mission.get("met_min_info_share").unwrap(), 1.0);
}

#[test]
fn the_pursuit_strategy_flies_as_a_checked_rule() {
    let dir = fresh("simulate_tracking", "pursuit");
    let out = fly(&dir, "[tracking]\nintervals = 3\nstrategy = \"direct\"\n");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let rows = read_jsonl(&dir.join("out").join(JSONL_FILE)).unwrap();
    assert_eq!(rows.len(), 3);
    for r in &rows {
        assert_eq!(r.status, "rule");
        // Every UAV in range senses and sends straight to the base: the plan is baseline (a).
        assert!((r.energy_j - r.baseline_j).abs() <= 1e-12 * r.baseline_j);
        assert!(r
            .links
            .iter()
            .all(|l| l.to == uavflow_sim::record::LinkTarget::Base));
    }
}

#[test]
fn a_target_out_of_reach_stops_with_exit_1_and_keeps_the_trace() {
    let dir = fresh("simulate_tracking", "out_of_reach");
    // The prediction is the origin, the UAVs start 5 km away: none can come within 200 m.
    let out = fly(
        &dir,
        "[tracking]\nuavs_m = [[5000.0, 0.0], [5000.0, 100.0], [5100.0, 0.0]]\n",
    );
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("interval 0 is infeasible"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("out").join(CSV_FILE)).unwrap();
    assert_eq!(csv.lines().count(), 1, "the header only");
}

#[test]
fn bad_values_exit_2_naming_the_field() {
    for (toml, field) in [
        (
            "[tracking]\nspeed_mps = [30.0, 10.0]\n",
            "tracking.speed_mps",
        ),
        ("[tracking]\ncomm_range_m = 40.0\n", "tracking.comm_range_m"),
        ("[tracking]\nintervals = 0\n", "tracking.intervals"),
        (
            "[tracking]\ninformation = \"log2\"\n",
            "tracking.information",
        ),
        (
            "[tracking.radio]\nbandwidth = 7000.0\n",
            "tracking.radio.bandwidth",
        ),
        (
            "[tracking]\nsensing_range_m = -1.0\n",
            "tracking.sensing_range_m",
        ),
        (
            "[tracking.radio]\nbandwidth_scope = \"bogus\"\n",
            "tracking.radio.bandwidth_scope",
        ),
    ] {
        let dir = fresh("simulate_tracking", "bad");
        let out = fly(&dir, toml);
        assert_eq!(out.status.code(), Some(2), "{toml}");
        let err = text(&out.stderr);
        assert!(err.contains(&format!("`{field}`")), "{toml}: {err}");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn a_protocol_strategy_flies_from_the_command_line_and_a_bad_name_exits_2() {
    let dir = fresh("simulate_tracking", "strategy_flag");
    let config = write(&dir, "mission.toml", "[tracking]\nintervals = 3\n");
    let run = |strategy: &str| {
        uavflow([
            "simulate",
            "tracking",
            "--config",
            config.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
            "--strategy",
            strategy,
        ])
    };
    let out = run("pegasis");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("strategy pegasis"),
        "{}",
        text(&out.stdout)
    );
    let rows = read_jsonl(&dir.join("out").join(JSONL_FILE)).unwrap();
    assert!(rows.iter().all(|r| r.status == "rule"));
    // At 7 kbit/s a relay breaks (bw), so the chain's plan falls back to direct.
    assert!(rows
        .iter()
        .all(|r| r.links.len() == r.uavs.iter().filter(|u| !u.sensor.is_empty()).count()));
    let bad = run("leachc");
    assert_eq!(bad.status.code(), Some(2));
    let err = text(&bad.stderr);
    assert!(err.contains("leachc") && err.contains("leach-c"), "{err}");
}
