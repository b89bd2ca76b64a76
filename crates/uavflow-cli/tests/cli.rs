//! End-to-end tests of the `uavflow` binary: exit statuses, stdout/stderr discipline, the
//! contract's JSON and the text table, on the fixtures in `tests/snapshots/` at the top of the
//! repository.

mod common;

use std::path::{Path, PathBuf};

use common::{answer_json, snapshots, solve, solve_json, stderr, stdout, uavflow};
use serde_json::Value;

/// Rows of `invalid/EXPECTED.md`: (file name, text stderr must contain).
fn manifest() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(snapshots().join("invalid/EXPECTED.md"))
        .expect("invalid/EXPECTED.md is readable");
    text.lines()
        .filter_map(|line| {
            let cells: Vec<&str> = line.trim().trim_matches('|').split('|').collect();
            let file = cells.first()?.trim();
            let expected = cells.get(1)?.trim();
            file.ends_with(".json")
                .then(|| (file.to_string(), expected.to_string()))
        })
        .collect()
}

/// The `.json` files in `dir`, sorted.
fn json_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("fixture folder is readable")
        .map(|e| e.expect("fixture entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
}

fn as_f64(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("{what} is not a number: {v}"))
}

/// `a` equals `b` to 1e-12 relative (exactly, when `b` is zero).
fn assert_close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs(),
        "{what}: got {a:e}, expected {b:e}"
    );
}

#[test]
fn manifest_lists_every_invalid_fixture_once() {
    let rows = manifest();
    let listed: Vec<&str> = rows.iter().map(|(f, _)| f.as_str()).collect();
    let mut present: Vec<String> = json_files(&snapshots().join("invalid"))
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    present.sort();
    let mut sorted = listed.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), listed.len(), "a file is listed twice");
    assert_eq!(sorted, present, "EXPECTED.md and the *.json files differ");
    assert!(rows.len() >= 18, "only {} malformed fixtures", rows.len());
}

#[test]
fn every_invalid_snapshot_exits_2_naming_file_and_field() {
    for (file, expected) in manifest() {
        let path = snapshots().join("invalid").join(&file);
        for format in ["text", "json"] {
            let out = solve(&path, &["--format", format]);
            let err = stderr(&out);
            assert_eq!(out.status.code(), Some(2), "{file} ({format}): {err}");
            assert!(
                out.stdout.is_empty(),
                "{file} ({format}) wrote to stdout: {}",
                stdout(&out)
            );
            assert!(
                err.contains(&path.display().to_string()),
                "{file}: stderr does not name the file: {err}"
            );
            assert!(
                err.contains(&expected),
                "{file}: stderr does not contain {expected}: {err}"
            );
            assert!(err.starts_with("error: "), "{file}: {err}");
            assert_eq!(err.lines().count(), 1, "{file}: one line expected: {err}");
        }
    }
}

#[test]
fn unreadable_inputs_exit_2_with_a_clear_message() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let not_utf8 = tmp.join("uavflow-cli-not-utf8.json");
    std::fs::write(&not_utf8, b"{\"uavs\": [\xff\xfe]}").expect("temporary file");
    let missing = snapshots().join("invalid/does_not_exist.json");
    let dir = snapshots().join("invalid");
    for (path, needle) in [
        (&not_utf8, "not UTF-8"),
        (&missing, "cannot read the file"),
        (&dir, "cannot read the file"),
    ] {
        let out = solve(path, &[]);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{}: {err}", path.display());
        assert!(out.stdout.is_empty(), "{}", path.display());
        assert!(err.contains(&path.display().to_string()), "{err}");
        assert!(err.contains(needle), "{err}");
    }
}

#[test]
fn infeasible_snapshot_exits_1_with_a_reason_naming_the_uav() {
    let path = snapshots().join("infeasible/bandwidth_too_small.json");
    let json = solve_json(&path, 1);
    assert_eq!(json["status"], "infeasible", "{json}");
    let reason = json["reason"].as_str().expect("a reason");
    assert!(reason.contains("UAV 1"), "{reason}");
    assert!(json["energy_j"].is_null(), "{json}");

    let out = solve(&path, &[]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("status:      infeasible"), "{text}");
    assert!(text.contains("reason:") && text.contains("UAV 1"), "{text}");
}

/// `valid/shared_channel.json` is the hand-worked case of `tests/shared_channel_by_hand.rs`:
/// two sensors 400 m out, a relay halfway to each, B h = 3000 bit on one shared channel. Both
/// relayed would send 4000 bit, so one sensor is relayed (8.275 mJ) and one sends straight to
/// the base (16.095 mJ): 24.370 mJ, 3000 bit on the channel.
#[test]
fn shared_channel_snapshot_solves_with_one_relay() {
    let json = solve_json(&snapshots().join("valid/shared_channel.json"), 0);
    assert_eq!(json["status"], "optimal", "{json}");
    let energy = json["energy_j"].as_f64().expect("an energy");
    assert!((energy - 24.370e-3).abs() < 1e-12, "{json}");
    let sent: f64 = json["links"]
        .as_array()
        .expect("links")
        .iter()
        .map(|l| l["packets"].as_f64().unwrap() * 1000.0)
        .sum();
    assert!((sent - 3000.0).abs() < 1e-9, "{json}");
    let out = solve(&snapshots().join("valid/shared_channel.json"), &[]);
    let text = stdout(&out);
    assert!(text.contains("one channel shared by the fleet"), "{text}");
    assert!(
        text.contains("shared channel:   3.000 kbit sent of B*h = 3.000 kbit (100.0 %)"),
        "{text}"
    );
}

/// The same fleet with B h = 1500 bit: the two sensors alone must send 2000 bit.
#[test]
fn shared_channel_too_small_exits_1_naming_the_channel() {
    let path = snapshots().join("infeasible/shared_channel_too_small.json");
    let json = solve_json(&path, 1);
    assert_eq!(json["status"], "infeasible", "{json}");
    let reason = json["reason"].as_str().expect("a reason");
    assert!(
        reason.contains("the fleet's own data needs 2000 bit")
            && reason.contains("the channel carries B h = 1500 bit"),
        "{reason}"
    );
}

/// Every contract field, and energies that add up, in one JSON answer with a plan.
fn check_contract_shape(json: &Value, n: usize) {
    for field in [
        "status",
        "solver",
        "energy_j",
        "bound_j",
        "baseline_energy_j",
        "sensors",
        "links",
        "aggregators",
        "uavs",
        "solve_seconds",
    ] {
        assert!(json.get(field).is_some(), "no `{field}` in {json}");
    }
    for field in ["sensors", "aggregators", "uavs"] {
        assert_eq!(json[field].as_array().map(Vec::len), Some(n), "{field}");
    }
    assert!(as_f64(&json["solve_seconds"], "solve_seconds") >= 0.0);
    let uavs = json["uavs"].as_array().unwrap();
    let mut sum = 0.0;
    for (i, u) in uavs.iter().enumerate() {
        let parts: f64 = ["sense_j", "process_j", "receive_j", "transmit_j"]
            .iter()
            .map(|k| as_f64(&u[k], k))
            .sum();
        let total = as_f64(&u["energy_j"], "energy_j");
        assert!(
            (total - parts).abs() <= 1e-12 * total.abs().max(1e-300),
            "UAV {i}: {total} != {parts}"
        );
        assert!(as_f64(&u["load_bits"], "load_bits") >= 0.0);
        sum += total;
    }
    let energy = as_f64(&json["energy_j"], "energy_j");
    assert!(
        (energy - sum).abs() <= 1e-12 * energy.abs(),
        "energy_j {energy} != sum over UAVs {sum}"
    );
    // The bound is on the objective: sum_i w_i E_i with energy weights, else the energy.
    let objective = json
        .get("objective")
        .map_or(energy, |o| as_f64(o, "objective"));
    assert!(as_f64(&json["bound_j"], "bound_j") <= objective * (1.0 + 1e-9));
    for link in json["links"].as_array().expect("links") {
        for k in ["from", "to", "data_type", "packets"] {
            assert!(link.get(k).is_some(), "no `{k}` in link {link}");
        }
        let to = &link["to"];
        let base_k = to.get("base").is_some_and(Value::is_u64);
        assert!(to == "base" || to.is_u64() || base_k, "link target {to}");
    }
}

#[test]
fn contract_example_is_solved_optimally_with_every_contract_field() {
    let json = solve_json(&snapshots().join("valid/contract_example.json"), 0);
    check_contract_shape(&json, 3);
    assert_eq!(json["status"], "optimal");
    // The default backend answers; its name is whatever `uavflow --help` lists first.
    assert!(json["solver"].as_str().is_some_and(|s| !s.is_empty()));
}

#[test]
fn contract_example_matches_the_optimum_worked_out_by_hand() {
    // 3 UAVs at (0,100), (100,0), (100,100), base at (0,0); UAVs 0 and 1 sense type 0 (gamma
    // 0.7, 5 packets of L = 1024 bit); B*h = 7000 bit. UAV 0 alone must send 5 * 1024 = 5120
    // bit. A relay or aggregator would receive those 5120 bit and send at least as much again
    // (5120 bit relaying, 0.7 * 10240 = 7168 bit aggregating), far above 7000 bit, so the
    // optimum is both sensors sending straight to the base, 100 m away each:
    //   sensing  per sensor: 50e-9 J/bit * 1024 bit * 5                  = 2.56e-4 J
    //   transmit per sensor: (45e-9 + 0.1e-9 * 100^2) J/bit * 1024 * 5   = 1.045e-6 * 5120
    //                                                                    = 5.3504e-3 J
    //   per sensor 5.6064e-3 J, total 2 * 5.6064e-3 = 1.12128e-2 J, no processing, no
    //   receiving; the baseline (every sensor straight to the base) is the same plan.
    let sense = 50e-9 * 1024.0 * 5.0;
    let transmit = (45e-9 + 0.1e-9 * 100.0_f64.powi(2)) * 1024.0 * 5.0;
    let per_sensor = sense + transmit;
    let total = 2.0 * per_sensor;

    let json = solve_json(&snapshots().join("valid/contract_example.json"), 0);
    assert_eq!(json["status"], "optimal");
    assert_close(as_f64(&json["energy_j"], "energy_j"), total, "energy_j");
    assert_close(as_f64(&json["bound_j"], "bound_j"), total, "bound_j");
    assert_close(
        as_f64(&json["baseline_energy_j"], "baseline_energy_j"),
        total,
        "baseline_energy_j",
    );
    assert_eq!(json["sensors"], serde_json::json!([[0], [0], []]));
    assert_eq!(json["aggregators"], serde_json::json!([[], [], []]));
    let mut links: Vec<(u64, String, u64, f64)> = json["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                l["from"].as_u64().unwrap(),
                l["to"].to_string(),
                l["data_type"].as_u64().unwrap(),
                as_f64(&l["packets"], "packets"),
            )
        })
        .collect();
    links.sort_by_key(|l| l.0);
    assert_eq!(
        links,
        vec![
            (0, "\"base\"".to_string(), 0, 5.0),
            (1, "\"base\"".to_string(), 0, 5.0)
        ]
    );
    let uavs = json["uavs"].as_array().unwrap();
    for i in [0, 1] {
        let u = &uavs[i];
        assert_close(as_f64(&u["sense_j"], "sense_j"), sense, "sense_j");
        assert_close(
            as_f64(&u["transmit_j"], "transmit_j"),
            transmit,
            "transmit_j",
        );
        assert_close(as_f64(&u["energy_j"], "energy_j"), per_sensor, "energy_j");
        assert_eq!(as_f64(&u["process_j"], "process_j"), 0.0);
        assert_eq!(as_f64(&u["receive_j"], "receive_j"), 0.0);
        assert_eq!(as_f64(&u["load_bits"], "load_bits"), 5120.0);
    }
    for k in [
        "energy_j",
        "sense_j",
        "process_j",
        "receive_j",
        "transmit_j",
        "load_bits",
    ] {
        assert_eq!(as_f64(&uavs[2][k], k), 0.0, "UAV 2 is idle: {k}");
    }
}

#[test]
fn relay_chain_matches_the_optimum_worked_out_by_hand() {
    // UAVs at (0,900), (0,600), (0,300), base at (0,0), 300 m apart on a line; UAVs 0 and 1
    // sense 5 packets of 1024 bit (gamma 0.5), B*h = 100 kbit. With d^2 path loss the chain
    // 0 -> 1 -> 2 -> base is best: UAV 1 aggregates 10 packets into 5, UAV 2 relays them.
    //   sensing    2 * 50e-9 * 5120                    = 5.12e-4 J
    //   processing 10e-9 * 1024 * 10 (at UAV 1)        = 1.024e-4 J
    //   receiving  2 * 135e-9 * 5120 (UAVs 1 and 2)    = 1.3824e-3 J
    //   transmit   3 hops * (45e-9 + 0.1e-9 * 300^2) * 5120 = 3 * 9.045e-6 * 5120 = 0.1389312 J
    // Every other routing sends some stream over 600 m or more, which alone costs more
    // (3.6045e-5 J/bit * 5120 bit = 0.1845 J).
    let hop = (45e-9 + 0.1e-9 * 300.0_f64.powi(2)) * 5120.0;
    let total = 2.0 * 50e-9 * 5120.0 + 10e-9 * 1024.0 * 10.0 + 2.0 * 135e-9 * 5120.0 + 3.0 * hop;
    let json = solve_json(&snapshots().join("valid/relay_chain.json"), 0);
    check_contract_shape(&json, 3);
    assert_eq!(json["status"], "optimal");
    assert!(
        (as_f64(&json["energy_j"], "energy_j") - total).abs() <= 1e-9 * total,
        "energy_j {} != {total}",
        json["energy_j"]
    );
    assert_eq!(json["aggregators"], serde_json::json!([[], [0], []]));
    let out = solve(&snapshots().join("valid/relay_chain.json"), &[]);
    let text = stdout(&out);
    assert!(text.contains("UAV 0 -> UAV 1"), "{text}");
    assert!(text.contains("UAV 1 -> UAV 2"), "{text}");
    assert!(text.contains("UAV 2 -> base"), "{text}");
    assert!(text.contains("sensor(0) aggregator(0)"), "{text}");
    assert!(text.contains("relay(0)"), "{text}");
}

#[test]
fn every_valid_snapshot_has_a_plan_in_both_formats() {
    for path in json_files(&snapshots().join("valid")) {
        let json = solve_json(&path, 0);
        let n = json["uavs"].as_array().map_or(0, Vec::len);
        check_contract_shape(&json, n);
        let out = solve(&path, &["--format", "text"]);
        assert_eq!(out.status.code(), Some(0), "{}", path.display());
        assert!(out.stderr.is_empty(), "{}", stderr(&out));
    }
}

#[test]
fn text_format_shows_the_table_totals_and_units() {
    let path = snapshots().join("valid/contract_example.json");
    let out = solve(&path, &["--solver", "enumerate"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for needle in [
        &format!("file:        {}", path.display()),
        "solver:      enumerate",
        "status:      optimal",
        "solve time:",
        "sense mJ",
        "process mJ",
        "receive mJ",
        "transmit mJ",
        "total mJ",
        "load kbit",
        "load % B*h",
        "UAV 0 -> base  type 0  5.000 packets  (100.0 m)",
        "UAV 1 -> base  type 0  5.000 packets  (100.0 m)",
        "total energy:     11.21 mJ",
        "baseline energy:  11.21 mJ",
        "saving:           0.00 %",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn unknown_solver_exits_2_and_lists_the_available_ones() {
    let out = solve(
        &snapshots().join("valid/contract_example.json"),
        &["--solver", "scip"],
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    assert!(err.contains("unknown solver `scip`"), "{err}");
    assert!(err.contains("available: enumerate"), "{err}");
}

#[test]
fn bad_time_limits_exit_2() {
    for bad in ["-1", "0", "abc", "nan", "inf", "1e300", ""] {
        let out = solve(
            &snapshots().join("valid/contract_example.json"),
            &["--time-limit", bad],
        );
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "--time-limit {bad:?}: {err}");
        assert!(out.stdout.is_empty(), "--time-limit {bad:?}");
        assert!(err.contains("--time-limit"), "{err}");
    }
}

#[test]
fn bad_memory_limits_exit_2() {
    for bad in ["0", "-5", "abc", "1.5", ""] {
        let out = solve(
            &snapshots().join("valid/contract_example.json"),
            &["--memory-limit-mib", bad],
        );
        let err = stderr(&out);
        assert_eq!(
            out.status.code(),
            Some(2),
            "--memory-limit-mib {bad:?}: {err}"
        );
        assert!(out.stdout.is_empty(), "--memory-limit-mib {bad:?}");
        assert!(err.contains("--memory-limit-mib"), "{err}");
    }
}

#[test]
fn the_memory_budget_reaches_the_search() {
    // The 10-UAV survey interval with two bases needs more than 2 GiB to be proved; with a
    // 1 MiB budget the search stops with a plan, the same as the library's at that budget.
    let path = snapshots().join("limits/survey_n10_two_bases_b10_interval0.json");
    let out = solve(&path, &["--memory-limit-mib", "1", "--format", "json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = answer_json(&out, "survey_n10_two_bases_b10_interval0.json");
    assert_eq!(json["status"], "feasible");
    let energy = as_f64(&json["energy_j"], "energy_j");
    let problem =
        uavflow_model::Snapshot::parse_problem(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let options = uavflow_solvers::SolveOptions::default()
        .with_memory_limit_bytes(1 << 20)
        .unwrap();
    let library = uavflow_solvers::Backend::Dp
        .solver()
        .unwrap()
        .solve(&problem, &options)
        .unwrap();
    let expected = library.energy_j().unwrap();
    assert!(
        (energy - expected).abs() <= 1e-9 * expected,
        "CLI {energy} J, library {expected} J"
    );
}

#[test]
fn a_generous_time_limit_still_gives_the_optimum() {
    let out = solve(
        &snapshots().join("valid/contract_example.json"),
        &["--time-limit", "60", "--format", "json"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = answer_json(&out, "contract_example.json --time-limit 60");
    assert_eq!(json["status"], "optimal");
}

#[test]
fn bad_usage_exits_2() {
    for args in [
        vec!["solve"],
        vec!["solve", "a.json", "--format", "yaml"],
        vec!["solve", "a.json", "--bogus"],
        vec!["frobnicate"],
        vec![],
    ] {
        let out = uavflow(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn help_documents_every_option_with_units_and_the_exit_codes() {
    let out = uavflow(["solve", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    let help = stdout(&out);
    for needle in [
        "--solver <NAME>",
        "enumerate",
        "--time-limit <SECONDS>",
        "seconds",
        "--memory-limit-mib <MIB>",
        "--format <FORMAT>",
        "mJ",
        "kbit",
        "Exit status:",
        "  0  ",
        "  1  ",
        "  2  ",
        "  3  ",
        "  4  ",
        "limit_reached",
    ] {
        assert!(help.contains(needle), "missing {needle:?} in\n{help}");
    }
    let out = uavflow(["--help"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(stdout(&out).contains("solve"), "{}", stdout(&out));
}

#[test]
fn a_time_limit_that_stops_the_search_gives_a_feasible_plan_with_bound_and_gap() {
    // 8 UAVs, all sensing: 8^7 = 2.1e6 routing forests, seconds of search in a debug build; a
    // 1 ms limit stops it long before the end with the best plan so far.
    let path = snapshots().join("limits/eight_uavs.json");
    let out = solve(&path, &["--time-limit", "0.001", "--format", "json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = answer_json(&out, "eight_uavs.json --time-limit 0.001");
    check_contract_shape(&json, 8);
    let status = json["status"].as_str().unwrap();
    assert!(status == "feasible" || status == "optimal", "{status}");
    let energy = as_f64(&json["energy_j"], "energy_j");
    let baseline = as_f64(&json["baseline_energy_j"], "baseline_energy_j");
    assert!(energy <= baseline * (1.0 + 1e-12), "{energy} > {baseline}");

    let out = solve(&path, &["--time-limit", "0.001"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    if text.contains("status:      feasible") {
        assert!(text.contains("lower bound:"), "{text}");
        assert!(text.contains("gap:"), "{text}");
    }
}

#[test]
fn an_instance_too_large_for_the_backend_exits_4_without_output() {
    let path = snapshots().join("limits/twelve_uavs.json");
    let out = solve(&path, &["--format", "json", "--solver", "enumerate"]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(4), "{err}");
    assert!(out.stdout.is_empty(), "{}", stdout(&out));
    assert!(err.contains(&path.display().to_string()), "{err}");
    assert!(err.contains("cannot solve this instance"), "{err}");
}

#[test]
fn export_writes_labelled_models_and_rejects_invalid_snapshots() {
    let file = snapshots().join("paper/cycle_example.json");
    let out = uavflow([
        std::ffi::OsStr::new("export"),
        file.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("lp"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let lp = stdout(&out);
    for row in ["c3_u0_z0:", "eq3a_u2_z0:", "bw_u1:", "deliv_u0_u1_z0:"] {
        assert!(lp.contains(row), "no {row} in the LP file");
    }
    let dir = std::env::temp_dir().join(format!("uavflow-cli-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let target = dir.join("cycle.mps");
    let out = uavflow([
        std::ffi::OsStr::new("export"),
        file.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("mps"),
        std::ffi::OsStr::new("-o"),
        target.as_os_str(),
        std::ffi::OsStr::new("--delivery"),
        std::ffi::OsStr::new("paper-literal-allows-data-loss"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let mps = std::fs::read_to_string(&target).unwrap();
    assert!(mps.starts_with("NAME cycle_example") && mps.contains("c7lo_u0_u1_z0"));
    assert!(
        !mps.contains("deliv_"),
        "the literal model has no delivery rows"
    );
    std::fs::remove_dir_all(&dir).ok();

    let bad = snapshots().join("invalid/gamma_above_one.json");
    let out = uavflow([
        std::ffi::OsStr::new("export"),
        bad.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("mps"),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(stderr(&out).contains("data_types[0].gamma"));
}

/// `tests/snapshots/valid/energy_weights.json` (worked by hand in `tests/energy_weights.rs`):
/// with w_0 = 25 both UAVs send straight to the base, energy 26572.8 uJ, objective
/// 25 * 5606.4 + 20966.4 = 161126.4 uJ; the text names the objective too. Without weights
/// there is no `objective` field.
#[test]
fn energy_weights_add_the_objective_to_the_answer() {
    let path = snapshots().join("valid/energy_weights.json");
    let json = solve_json(&path, 0);
    assert_eq!(json["status"], "optimal", "{json}");
    assert_close(
        as_f64(&json["energy_j"], "energy_j"),
        26572.8e-6,
        "energy_j",
    );
    assert_close(
        as_f64(&json["objective"], "objective"),
        161126.4e-6,
        "objective",
    );
    assert_close(as_f64(&json["bound_j"], "bound_j"), 161126.4e-6, "bound_j");
    let out = solve(&path, &[]);
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(text.contains("objective:        161.1 mJ"), "{text}");
    let plain = solve_json(&snapshots().join("valid/contract_example.json"), 0);
    assert!(plain.get("objective").is_none(), "{plain}");
}

/// The 200-UAV, 8-base fixture (`clustered_problem`, seed 1) is past `dp`'s 32 UAVs: without
/// `--solver` the CLI decomposes it, says so in one line and prints the gap; `--solver decomp`
/// answers with a bound below its energy and an energy below the direct plan's.
#[test]
fn a_fleet_past_the_exact_sizes_is_decomposed() {
    let path = snapshots().join("valid/fleet200.json");
    let out = solve(&path, &["--time-limit", "1"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let first = text.lines().next().unwrap_or("");
    assert!(
        first.starts_with("fleet of 200 UAVs past the exact backends' sizes: decomposed into ")
            && first.ends_with(" parts (decomp)"),
        "{text}"
    );
    assert!(text.contains("solver:      decomp"), "{text}");
    assert!(text.contains("gap:"), "{text}");
    let json = solve_json(&path, 0);
    let named = solve(&path, &["--solver", "decomp", "--format", "json"]);
    assert_eq!(named.status.code(), Some(0), "{}", stderr(&named));
    let named: Value = serde_json::from_str(&stdout(&named)).unwrap();
    for answer in [&json, &named] {
        assert_eq!(answer["solver"], "decomp");
        let e = as_f64(&answer["energy_j"], "energy_j");
        let b = as_f64(&answer["bound_j"], "bound_j");
        let direct = as_f64(&answer["baseline_energy_j"], "baseline_energy_j");
        assert!(0.0 < b && b <= e && e <= direct, "{b} {e} {direct}");
    }
}
