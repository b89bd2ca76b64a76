//! The JSON Schemas of the snapshot contract (`docs/snapshot.schema.json` for the input,
//! `docs/answer.schema.json` for the answer of `uavflow solve FILE --format json`) against the
//! repository's files and the answers the solvers write:
//!
//! - every valid snapshot under `tests/snapshots/` and `benches/snapshots/` matches the input
//!   schema, and the parser accepts it;
//! - every deliberately invalid snapshot of `tests/snapshots/invalid/` is rejected by the parser
//!   and is either not JSON, or rejected by the schema, or on the list of files that break only
//!   a rule the schema cannot express (`SEMANTIC_ONLY`, documented in `docs/snapshot-format.md`);
//! - broken variants of the contract example (an unknown field, two sensing modes, gamma 1.5,
//!   ...) are rejected by the schema;
//! - the `dp` and `enumerate` answers on every valid snapshot, built as the CLI builds them
//!   ([`SolutionReport`]), match the answer schema;
//! - the JSON examples of `docs/snapshot-format.md` match their schema.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use jsonschema::Validator;
use serde_json::{json, Value};
use uavflow::model::{Interval, Snapshot};
use uavflow::solvers::report::SolutionReport;
use uavflow::solvers::{
    solve_interval, Backend, IntervalSolution, SolveError, SolveOptions, Status,
};

/// Invalid fixtures that are not JSON at all (serde_json refuses them), so no schema applies.
const NOT_JSON: &[&str] = &[
    "empty_file.json",
    "gamma_nan_literal.json",
    "position_overflow.json",
    "syntax_missing_comma.json",
    "syntax_trailing_comma.json",
    "truncated.json",
];

/// Invalid fixtures that match the schema: each breaks a rule that relates two parts of the
/// file (or the JSON text itself), which JSON Schema cannot express; the parser rejects them.
const SEMANTIC_ONLY: &[&str] = &[
    // Repeated key: JSON parsers keep one of the values, the schema sees only that one.
    "duplicate_field.json",
    // One entry per UAV: the length of one array against the length of another.
    "eligible_length_mismatch.json",
    "info_gain_length_mismatch.json",
    "sensors_length_mismatch.json",
    // Data type indices against the number of data types.
    "sensor_index_out_of_range.json",
    "type_without_sensor.json",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: cannot read: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: not JSON: {e}", path.display()))
}

/// The validator of `docs/NAME`, after checking the schema against the draft 2020-12
/// meta-schema.
fn schema(name: &str) -> Validator {
    let path = root().join("docs").join(name);
    let schema = read_json(&path);
    assert_eq!(
        schema["$schema"], "https://json-schema.org/draft/2020-12/schema",
        "{name}"
    );
    if let Err(e) = jsonschema::meta::validate(&schema) {
        panic!(
            "{name} is not a valid JSON Schema: {e} at {}",
            e.instance_path()
        );
    }
    jsonschema::validator_for(&schema).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn input_schema() -> Validator {
    schema("snapshot.schema.json")
}

fn answer_schema() -> Validator {
    schema("answer.schema.json")
}

/// Every error of `value` against `validator`, one per line with its location.
fn errors(validator: &Validator, value: &Value) -> String {
    validator
        .iter_errors(value)
        .map(|e| format!("  {} at `{}`", e, e.instance_path()))
        .collect::<Vec<_>>()
        .join("\n")
}

fn assert_valid(validator: &Validator, value: &Value, what: &str) {
    assert!(
        validator.is_valid(value),
        "{what} does not match the schema:\n{}",
        errors(validator, value)
    );
}

/// The `.json` files under `dir`, at any depth, sorted.
fn json_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(d) = pending.pop() {
        for entry in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let path = entry.expect("directory entry").path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "json") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

fn invalid_dir() -> PathBuf {
    root().join("tests/snapshots/invalid")
}

/// Every snapshot of the repository meant as valid input: `tests/snapshots/**` except
/// `invalid/`, `benches/snapshots/**` and `benches/tracking-missions/**`.
fn valid_snapshots() -> Vec<PathBuf> {
    let invalid = invalid_dir();
    let mut files: Vec<PathBuf> = json_files(&root().join("tests/snapshots"))
        .into_iter()
        .filter(|p| !p.starts_with(&invalid))
        .collect();
    files.extend(json_files(&root().join("benches/snapshots")));
    files.extend(json_files(&root().join("benches/tracking-missions")));
    files
}

fn relative(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap_or(path)
        .display()
        .to_string()
}

/// The input example of the contract (`tests/snapshots/valid/contract_example.json`).
fn contract_example() -> Value {
    read_json(&root().join("tests/snapshots/valid/contract_example.json"))
}

#[test]
fn every_valid_snapshot_matches_the_input_schema() {
    let validator = input_schema();
    let files = valid_snapshots();
    assert!(files.len() >= 120, "only {} valid snapshots", files.len());
    for path in &files {
        let name = relative(path);
        let text = std::fs::read_to_string(path).unwrap();
        if let Err(e) = Snapshot::parse_interval(&text) {
            panic!("{name} is meant to be valid but the parser rejects it: {e}");
        }
        assert_valid(&validator, &read_json(path), &name);
    }
}

#[test]
fn every_invalid_fixture_is_rejected_by_the_schema_or_breaks_only_a_cross_field_rule() {
    let validator = input_schema();
    let files = json_files(&invalid_dir());
    assert!(files.len() >= 30, "only {} invalid fixtures", files.len());
    let (mut not_json, mut accepted, mut rejected) = (BTreeSet::new(), BTreeSet::new(), 0);
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        assert!(
            Snapshot::parse_interval(&text).is_err(),
            "{name}: the parser accepts a fixture meant to be invalid"
        );
        match serde_json::from_str::<Value>(&text) {
            Err(_) => {
                not_json.insert(name);
            }
            Ok(value) if validator.is_valid(&value) => {
                accepted.insert(name);
            }
            Ok(_) => rejected += 1,
        }
    }
    let expected = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<BTreeSet<_>>();
    assert_eq!(not_json, expected(NOT_JSON), "fixtures that are not JSON");
    assert_eq!(
        accepted,
        expected(SEMANTIC_ONLY),
        "fixtures the schema accepts (each must break only a rule JSON Schema cannot express; \
         update SEMANTIC_ONLY and docs/snapshot-format.md together)"
    );
    assert_eq!(rejected + not_json.len() + accepted.len(), files.len());
    assert!(
        rejected >= 24,
        "the schema rejects only {rejected} fixtures"
    );
}

/// `f` applied to a copy of the contract example.
fn broken(f: impl FnOnce(&mut Value)) -> Value {
    let mut v = contract_example();
    f(&mut v);
    v
}

/// A `target` block as in the contract's tracking example.
fn target() -> Value {
    json!({
        "position": [30.0, 35.0],
        "sensing_range_m": 200.0,
        "noise_coeff": 1e-6,
        "noise_exponent": 2.0,
        "observed_dims": 2,
        "information": "ln",
        "min_info": 6.0
    })
}

/// The contract example turned into a tracking interval (no `sensors`, a `target`).
fn tracking() -> Value {
    broken(|v| {
        let top = v.as_object_mut().unwrap();
        top.remove("sensors");
        top.insert("target".into(), target());
    })
}

#[test]
fn broken_snapshots_are_rejected_by_the_schema_and_the_parser() {
    let validator = input_schema();
    let choice = json!({"info_gain": [1.0, 1.0, 1.0], "min_info": 1.0,
                        "eligible": [true, true, true]});
    let cases: Vec<(&str, Value)> = vec![
        (
            "an unknown top-level field",
            broken(|v| v["fuel"] = json!(1)),
        ),
        (
            "an unknown UAV field",
            broken(|v| v["uavs"][1]["fuel"] = json!(1)),
        ),
        (
            "an unknown radio field",
            broken(|v| v["radio"]["mtu"] = json!(1)),
        ),
        (
            "an unknown data type field",
            broken(|v| v["data_types"][0]["z"] = json!(1)),
        ),
        (
            "both sensors and sensor_choice",
            broken(|v| v["sensor_choice"] = choice.clone()),
        ),
        (
            "neither sensors nor sensor_choice",
            broken(|v| {
                v.as_object_mut().unwrap().remove("sensors");
            }),
        ),
        (
            "both sensors and target",
            broken(|v| v["target"] = target()),
        ),
        ("both sensor_choice and target", {
            let mut v = tracking();
            v["sensor_choice"] = choice.clone();
            v
        }),
        (
            "gamma 1.5",
            broken(|v| v["data_types"][0]["gamma"] = json!(1.5)),
        ),
        (
            "gamma -0.5",
            broken(|v| v["data_types"][0]["gamma"] = json!(-0.5)),
        ),
        (
            "a sensing rate of 0",
            broken(|v| v["data_types"][0]["sensing_rate"] = json!(0.0)),
        ),
        (
            "a negative battery",
            broken(|v| v["uavs"][0]["battery_j"] = json!(-1.0)),
        ),
        (
            "a fractional packet size",
            broken(|v| v["radio"]["packet_bits"] = json!(1024.5)),
        ),
        (
            "a path-loss exponent below 1",
            broken(|v| v["radio"]["path_loss_exponent"] = json!(0.9)),
        ),
        (
            "a position with one coordinate",
            broken(|v| v["uavs"][0]["position"] = json!([1.0])),
        ),
        (
            "a sensor index of -1",
            broken(|v| v["sensors"][0] = json!([-1])),
        ),
        (
            "a type sensed twice by one UAV",
            broken(|v| v["sensors"][0] = json!([0, 0])),
        ),
        ("an empty fleet", broken(|v| v["uavs"] = json!([]))),
        (
            "no base",
            broken(|v| {
                v.as_object_mut().unwrap().remove("base");
            }),
        ),
        (
            "both base and bases",
            broken(|v| v["bases"] = json!([[0.0, 0.0]])),
        ),
        ("an empty bases", {
            let mut v = broken(|v| {
                v.as_object_mut().unwrap().remove("base");
            });
            v["bases"] = json!([]);
            v
        }),
        (
            "an unknown bandwidth scope",
            broken(|v| v["radio"]["bandwidth_scope"] = json!("fleet")),
        ),
        (
            "an energy weight of 0",
            broken(|v| v["uavs"][0]["energy_weight"] = json!(0.0)),
        ),
        (
            "motion without target",
            broken(|v| {
                v["motion"] = json!({"speed_mps": [10.0, 30.0], "safety_m": 50.0,
                                 "comm_range_m": 500.0});
            }),
        ),
        ("a target with two data types", {
            let mut v = tracking();
            v["data_types"] = json!([{"gamma": 0.7, "sensing_rate": 5.0},
                                     {"gamma": 0.5, "sensing_rate": 1.0}]);
            v
        }),
        ("an unknown information base", {
            let mut v = tracking();
            v["target"]["information"] = json!("log2");
            v
        }),
        ("a target without min_info", {
            let mut v = tracking();
            v["target"].as_object_mut().unwrap().remove("min_info");
            v
        }),
    ];
    for (what, value) in &cases {
        assert!(
            !validator.is_valid(value),
            "the schema accepts a snapshot with {what}"
        );
        assert!(
            Snapshot::parse_problem(&value.to_string()).is_err(),
            "the parser accepts a snapshot with {what}"
        );
    }
    // The same file without the defect matches, so each case fails for its defect alone.
    assert_valid(&validator, &contract_example(), "the contract example");
    assert_valid(
        &validator,
        &tracking(),
        "the contract example as a tracking interval",
    );
}

#[test]
fn the_optional_fields_of_the_contract_match_the_input_schema() {
    let validator = input_schema();
    let mut full = tracking();
    full["motion"] = json!({"speed_mps": [10.0, 30.0], "safety_m": 50.0, "comm_range_m": 500.0});
    full["radio"]["bandwidth_scope"] = json!("shared");
    full["uavs"][0]["energy_weight"] = json!(2.5);
    let top = full.as_object_mut().unwrap();
    top.remove("base");
    top.insert("bases".into(), json!([[0.0, 0.0], [500.0, 500.0]]));
    assert_valid(
        &validator,
        &full,
        "a tracking interval with every optional field",
    );
    let per_uav = broken(|v| v["radio"]["bandwidth_scope"] = json!("per_uav"));
    assert_valid(&validator, &per_uav, "bandwidth_scope per_uav");
    // A whole number of bits may be written with a fraction (the parser reads an f64).
    let bits = broken(|v| v["radio"]["packet_bits"] = json!(1024.0));
    assert_valid(&validator, &bits, "packet_bits 1024.0");
    assert!(Snapshot::parse_problem(&bits.to_string()).is_ok());
    // JSON Schema's `integer` takes 0.0 as an integer; the parser wants indices written as 0.
    let index = broken(|v| v["sensors"][0] = json!([0.0]));
    assert_valid(&validator, &index, "sensors[0] = [0.0]");
    assert!(Snapshot::parse_problem(&index.to_string()).is_err());
}

/// The fenced JSON blocks of `docs/snapshot-format.md`, in order.
fn doc_examples() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("docs/snapshot-format.md"))
        .expect("docs/snapshot-format.md is readable");
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in text.lines() {
        match (&mut current, line.trim_end()) {
            (None, "```json") => current = Some(String::new()),
            (Some(block), "```") => {
                blocks.push(std::mem::take(block));
                current = None;
            }
            (Some(block), l) => {
                block.push_str(l);
                block.push('\n');
            }
            (None, _) => {}
        }
    }
    assert!(current.is_none(), "an unclosed code block");
    blocks
}

#[test]
fn the_examples_of_the_contract_match_the_schemas() {
    let (input, answer) = (input_schema(), answer_schema());
    let blocks = doc_examples();
    assert!(blocks.len() >= 3, "only {} JSON examples", blocks.len());
    let radio = contract_example()["radio"].clone();
    let (mut inputs, mut answers) = (0, 0);
    for (k, block) in blocks.iter().enumerate() {
        let mut value: Value = serde_json::from_str(block)
            .unwrap_or_else(|e| panic!("example {k} is not JSON: {e}\n{block}"));
        if value.get("status").is_some() {
            answers += 1;
            assert_valid(&answer, &value, &format!("answer example {k}"));
        } else {
            inputs += 1;
            // The tracking example abbreviates the radio block as `{"...": "as above"}`.
            if value["radio"] == json!({"...": "as above"}) {
                value["radio"] = radio.clone();
            }
            assert_valid(&input, &value, &format!("input example {k}"));
        }
    }
    assert!(
        inputs >= 2 && answers >= 1,
        "{inputs} inputs, {answers} answers"
    );
    let first: Value = serde_json::from_str(&blocks[0]).unwrap();
    assert_eq!(
        first,
        contract_example(),
        "the first example is tests/snapshots/valid/contract_example.json"
    );
}

/// An answer with a plan, as `uavflow solve` writes it for the contract example.
fn answer_example() -> Value {
    json!({
        "status": "optimal",
        "solver": "dp",
        "energy_j": 0.0112128,
        "bound_j": 0.0112128,
        "baseline_energy_j": 0.0112128,
        "sensors": [[0], [0], []],
        "links": [{"from": 0, "to": "base", "data_type": 0, "packets": 5.0},
                  {"from": 1, "to": "base", "data_type": 0, "packets": 5.0}],
        "aggregators": [[], [], []],
        "uavs": [{"energy_j": 0.0056064, "sense_j": 0.000256, "process_j": 0.0,
                  "receive_j": 0.0, "transmit_j": 0.0053504, "load_bits": 5120.0}],
        "solve_seconds": 0.0001,
        "nodes": 3
    })
}

#[test]
fn answers_with_the_contract_additions_match_and_broken_answers_do_not() {
    let validator = answer_schema();
    assert_valid(&validator, &answer_example(), "the answer example");
    let mut tracking = answer_example();
    tracking["motion"] = json!([
        {"speed_mps": 10.0, "heading_rad": 0.5, "end_position": [8.8, 104.8]},
        {"speed_mps": 30.0, "heading_rad": -3.1, "end_position": [70.0, -1.2]},
        {"speed_mps": 10.0, "heading_rad": 3.0, "end_position": [90.1, 101.4]}
    ]);
    tracking["information"] = json!(18.4);
    tracking["objective"] = json!(0.02);
    tracking["links"][1]["to"] = json!({"base": 1});
    tracking["links"][0]["to"] = json!(2);
    assert_valid(
        &validator,
        &tracking,
        "an answer with motion, information, objective",
    );
    let infeasible = json!({
        "status": "infeasible", "solver": "dp", "reason": "UAV 1 cannot fit its own data",
        "energy_j": null, "bound_j": null, "baseline_energy_j": 0.03,
        "sensors": [], "links": [], "aggregators": [], "uavs": [], "solve_seconds": 0.0,
        "nodes": 0
    });
    assert_valid(&validator, &infeasible, "an infeasible answer");
    let mut limit = infeasible.clone();
    limit["status"] = json!("limit_reached");
    limit["reason"] = json!("the time limit of 0.001 s was reached");
    assert_valid(&validator, &limit, "a limit_reached answer without a bound");
    limit["bound_j"] = json!(0.01);
    assert_valid(&validator, &limit, "a limit_reached answer with a bound");

    let with = |f: &dyn Fn(&mut Value)| {
        let mut v = answer_example();
        f(&mut v);
        v
    };
    let cases: Vec<(&str, Value)> = vec![
        (
            "an unknown status",
            with(&|v| v["status"] = json!("stopped")),
        ),
        ("an unknown field", with(&|v| v["gap"] = json!(0.0))),
        (
            "no baseline",
            with(&|v| {
                v.as_object_mut().unwrap().remove("baseline_energy_j");
            }),
        ),
        (
            "a link to `Base`",
            with(&|v| v["links"][0]["to"] = json!("Base")),
        ),
        (
            "a link to base -1",
            with(&|v| v["links"][0]["to"] = json!({"base": -1})),
        ),
        (
            "a link without packets",
            with(&|v| {
                v["links"][0].as_object_mut().unwrap().remove("packets");
            }),
        ),
        (
            "negative packets",
            with(&|v| v["links"][0]["packets"] = json!(-1.0)),
        ),
        (
            "a plan without energy",
            with(&|v| v["energy_j"] = json!(null)),
        ),
        (
            "a plan with a reason",
            with(&|v| v["reason"] = json!("why")),
        ),
        (
            "a UAV without load",
            with(&|v| {
                v["uavs"][0].as_object_mut().unwrap().remove("load_bits");
            }),
        ),
        (
            "motion without end position",
            with(&|v| {
                v["motion"] = json!([{"speed_mps": 10.0, "heading_rad": 0.5}]);
            }),
        ),
        ("an infeasible answer without reason", {
            let mut v = infeasible.clone();
            v.as_object_mut().unwrap().remove("reason");
            v
        }),
        ("an infeasible answer with links", {
            let mut v = infeasible.clone();
            v["links"] = answer_example()["links"].clone();
            v
        }),
    ];
    for (what, value) in &cases {
        assert!(
            !validator.is_valid(value),
            "the answer schema accepts {what}"
        );
    }
}

/// The JSON answer exactly as `uavflow solve FILE --format json` builds it.
fn answer_json(interval: &Interval, answer: &IntervalSolution) -> Value {
    let text = SolutionReport::of_interval(interval, answer).to_json();
    serde_json::from_str(&text).expect("the report is JSON")
}

#[test]
fn every_dp_and_enumerate_answer_on_the_snapshots_matches_the_answer_schema() {
    let validator = answer_schema();
    // A time limit keeps the largest bench instances (15 and 20 UAVs) to a second each; an
    // answer stopped by it (`feasible`, `limit_reached`) has to match the schema too.
    let options = SolveOptions::default().with_time_limit_s(1.0).unwrap();
    let mut statuses = BTreeSet::new();
    let (mut answers, mut refused, mut moving) = (0, 0, 0);
    let files = valid_snapshots();
    for path in &files {
        let name = relative(path);
        let interval = Snapshot::parse_interval(&std::fs::read_to_string(path).unwrap()).unwrap();
        for backend in [Backend::Dp, Backend::Enumerate] {
            let solver = backend.solver().unwrap();
            let answer = match solve_interval(solver.as_ref(), &interval, &options) {
                Ok(s) => s,
                Err(SolveError::TooLarge { .. }) => {
                    refused += 1;
                    continue;
                }
                Err(e) => panic!("{name}: {} failed: {e}", backend.name()),
            };
            let solution = answer.solution();
            if matches!(interval, Interval::Moving(_)) {
                moving += 1;
            }
            let json = answer_json(&interval, &answer);
            assert_valid(&validator, &json, &format!("{name} ({})", backend.name()));
            assert_eq!(json["solver"], backend.name(), "{name}");
            assert_eq!(json["status"], solution.status().as_str(), "{name}");
            statuses.insert(solution.status().as_str());
            answers += 1;
        }
    }
    // Stopped searches, with a plan (`feasible`) and without (`limit_reached`, as `dp` answers
    // on the 15-UAV instance at 1 ns): limits far below the search time.
    for file in [
        "tests/snapshots/limits/eight_uavs.json",
        "benches/snapshots/n15-t1-tightbw-nobat-s1.json",
    ] {
        let text = std::fs::read_to_string(root().join(file)).unwrap();
        let interval = Snapshot::parse_interval(&text).unwrap();
        for backend in [Backend::Dp, Backend::Enumerate] {
            for limit in [1e-9, 1e-6, 1e-4, 1e-3] {
                let options = SolveOptions::default().with_time_limit_s(limit).unwrap();
                let solver = backend.solver().unwrap();
                let answer = match solve_interval(solver.as_ref(), &interval, &options) {
                    Ok(s) => s,
                    Err(SolveError::TooLarge { .. }) => continue,
                    Err(e) => panic!("{file}: {} failed: {e}", backend.name()),
                };
                let solution = answer.solution();
                let json = answer_json(&interval, &answer);
                let what = format!("{file} ({}) at {limit} s", backend.name());
                assert_valid(&validator, &json, &what);
                statuses.insert(solution.status().as_str());
                answers += 1;
            }
        }
    }
    eprintln!(
        "{answers} answers on {} snapshots match the answer schema ({refused} refused as too \
         large); statuses seen: {statuses:?}",
        files.len()
    );
    for status in [Status::Optimal, Status::Infeasible] {
        assert!(statuses.contains(status.as_str()), "no {status} answer");
    }
    assert!(
        statuses.contains(Status::Feasible.as_str())
            || statuses.contains(Status::LimitReached.as_str()),
        "no answer stopped by a time limit"
    );
    assert!(answers >= files.len(), "{answers} answers");
    // The tracking snapshots with `motion` are answered with `motion` and `information`.
    assert!(moving >= 2, "{moving} answers to motion intervals");
}
