//! End-to-end tests of `uavflow solve` and `uavflow export` on tracking intervals (`target`,
//! `motion`): the answer's `motion` and `information`, energies at the end positions, exit
//! status 1 for an unreachable target and 2 for every bad input, naming the field.

mod common;

use std::path::{Path, PathBuf};

use common::{answer_json, solve, solve_json, stderr, stdout, uavflow};
use serde_json::Value;

/// The `tests/snapshots/tracking` folder at the top of the repository.
fn tracking() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/snapshots/tracking")
}

fn num(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("{what} is not a number: {v}"))
}

fn point(v: &Value, what: &str) -> [f64; 2] {
    [num(&v[0], what), num(&v[1], what)]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// pi(d) = 2 ln(1 / (1e-6 max(d, 1)^2)): the paper's K, beta and H.
fn pi(d: f64) -> f64 {
    2.0 * (1.0 / (1e-6 * d.max(1.0).powi(2))).ln()
}

/// Energy of one UAV sensing 5 packets of 1024 bit and sending them `d` m straight to the
/// base with the paper's constants: 5120 bit * (50e-9 + 45e-9 + 0.1e-9 d^2) J/bit.
fn direct_j(d: f64) -> f64 {
    5120.0 * (50e-9 + 45e-9 + 0.1e-9 * d * d)
}

#[test]
fn the_contract_example_is_answered_with_motion_and_information() {
    let json = solve_json(&tracking().join("contract_example.json"), 0);
    // B*h = 7000 bit: a relay or aggregator would carry at least 10240 or 7168 bit, so one
    // sensor sends straight to the base (one suffices: pi >= 6 within 223 m of the target).
    // Every UAV ends at least |q_i| - 30 m from the base: UAV 0 at (0, 100) and UAV 1 at
    // (100, 0) at least 70 m, UAV 2 at (100, 100) at least 111.4 m. Flying straight at the base
    // at 30 m/s, UAV 0 ends at (0, 70), 46.1 m from the target (30, 35): the optimum is
    //   5120 * (95e-9 + 0.1e-9 * 70^2) = 5120 * 585e-9 = 2.9952e-3 J,
    // and the relaxation at the closest reachable positions proves it.
    assert_eq!(json["status"], "optimal", "{json}");
    let energy = num(&json["energy_j"], "energy_j");
    assert!((energy - direct_j(70.0)).abs() < 1e-12, "{energy}");
    assert!((direct_j(70.0) - 2.9952e-3).abs() < 1e-15);
    assert!((num(&json["bound_j"], "bound_j") - energy).abs() < 1e-12);

    let starts = [[0.0, 100.0], [100.0, 0.0], [100.0, 100.0]];
    let target = [30.0, 35.0];
    let motion = json["motion"].as_array().expect("a motion per UAV");
    assert_eq!(motion.len(), 3);
    let mut ends = Vec::new();
    for (i, m) in motion.iter().enumerate() {
        let v = num(&m["speed_mps"], "speed_mps");
        let psi = num(&m["heading_rad"], "heading_rad");
        let end = point(&m["end_position"], "end_position");
        assert!((10.0..=30.0).contains(&v), "UAV {i}: speed {v}");
        let flown = [starts[i][0] + v * psi.cos(), starts[i][1] + v * psi.sin()];
        assert!(dist(flown, end) < 1e-9, "UAV {i}: {flown:?} != {end:?}");
        ends.push(end);
    }
    for i in 0..3 {
        for j in i + 1..3 {
            let d = dist(ends[i], ends[j]);
            assert!((50.0..=500.0).contains(&d), "UAVs {i}, {j}: {d} m");
        }
    }
    // The one sensor is 70 m from the base; its information is pi at its end position.
    let sensors: Vec<usize> = (0..3)
        .filter(|&i| json["sensors"][i] == serde_json::json!([0]))
        .collect();
    assert_eq!(sensors.len(), 1, "{json}");
    let s = sensors[0];
    assert!((dist(ends[s], [0.0, 0.0]) - 70.0).abs() < 1e-9);
    let information = num(&json["information"], "information");
    assert!((information - pi(dist(ends[s], target))).abs() < 1e-9);
    assert!(information >= 6.0);
    // The link's distance, energies and loads are at the end positions: the sensor's transmit
    // energy is (45e-9 + 0.1e-9 * 70^2) * 5120 = 2.7392e-3 J, its load 5120 bit.
    let u = &json["uavs"][s];
    assert!((num(&u["transmit_j"], "transmit_j") - 2.7392e-3).abs() < 1e-12);
    assert_eq!(num(&u["load_bits"], "load_bits"), 5120.0);
    // Baseline: every UAV within r_s = 200 m of the target at the end positions senses and
    // sends straight to the base from there.
    let baseline: f64 = ends
        .iter()
        .filter(|&&p| dist(p, target) <= 200.0)
        .map(|&p| direct_j(dist(p, [0.0, 0.0])))
        .sum();
    let reported = num(&json["baseline_energy_j"], "baseline_energy_j");
    assert!(
        (reported - baseline).abs() < 1e-12,
        "{reported} != {baseline}"
    );
}

#[test]
fn with_two_bases_the_sensor_flies_towards_the_base_it_can_get_nearest_to() {
    // The contract example with a second base b1 = (20, 50) beside b0 = (0, 0). Each UAV ends
    // at least |q_i - b| - 30 m from a base b: UAV 0 at (0, 100) sqrt(2900) - 30 = 23.85 m
    // from b1 (70 m from b0); UAV 1 at (100, 0) and UAV 2 at (100, 100) sqrt(80^2 + 50^2) -
    // 30 = 64.34 m from b1 (70 m and 111.4 m from b0). B h = 7000 bit
    // allows no relay, so one sensor sends straight to a base: UAV 0, flying at 30 m/s
    // straight at b1 (heading atan2(-50, 20)), ends at (0, 100) + 30 (20, -50) / sqrt(2900),
    // 41.7 m from the target (pi = 2 ln(1e6 / 41.7^2) = 13.2 >= 6):
    //   d^2 = (sqrt(2900) - 30)^2 = 3800 - 60 sqrt(2900) = 568.90 m^2,
    //   E = 5120 * (95e-9 + 0.1e-9 d^2) = 0.77768 mJ,
    // proven by the relaxation at the closest reachable positions (the same 23.85 m).
    let json = solve_json(&tracking().join("two_bases.json"), 0);
    assert_eq!(json["status"], "optimal", "{json}");
    let d2 = 3800.0 - 60.0 * 2900f64.sqrt();
    let energy = num(&json["energy_j"], "energy_j");
    assert!((energy - direct_j(d2.sqrt())).abs() < 1e-12, "{energy}");
    assert!((direct_j(d2.sqrt()) - 0.77768e-3).abs() < 1e-8);
    assert!((num(&json["bound_j"], "bound_j") - energy).abs() < 1e-12);
    let links = json["links"].as_array().unwrap();
    assert_eq!(links.len(), 1, "{json}");
    assert_eq!(links[0]["from"], 0, "{json}");
    assert_eq!(links[0]["to"], serde_json::json!({"base": 1}), "{json}");
    let m = &json["motion"][0];
    assert!(
        (num(&m["speed_mps"], "speed_mps") - 30.0).abs() < 1e-6,
        "{m}"
    );
    let heading = (-50.0f64).atan2(20.0);
    assert!(
        (num(&m["heading_rad"], "heading_rad") - heading).abs() < 1e-6,
        "{m}"
    );
    // Baseline: every UAV within r_s of the target at the end positions senses and sends
    // straight to its nearest base.
    let bases = [[0.0, 0.0], [20.0, 50.0]];
    let baseline: f64 = json["motion"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| point(&m["end_position"], "end_position"))
        .filter(|&p| dist(p, [30.0, 35.0]) <= 200.0)
        .map(|p| direct_j(dist(p, bases[0]).min(dist(p, bases[1]))))
        .sum();
    let reported = num(&json["baseline_energy_j"], "baseline_energy_j");
    assert!(
        (reported - baseline).abs() < 1e-12,
        "{reported} != {baseline}"
    );
    let out = solve(&tracking().join("two_bases.json"), &[]);
    let text = stdout(&out);
    for needle in [
        "UAV 0 -> base 1  type 0  5.000 packets  (23.9 m)",
        "senses and sends straight to its nearest base",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn the_text_answer_shows_each_uavs_motion_and_the_information() {
    let out = solve(&tracking().join("contract_example.json"), &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for needle in [
        "status:      optimal",
        "target:      at (30, 35) m, r_s = 200 m, pi_min = 6 (ln",
        "motion:      decided with the routing: v in [10, 30] m/s, r_safe = 50 m, r_c = 500 m",
        "motion (constant speed and heading over h = 1 s):",
        "speed m/s",
        "heading rad",
        "end m",
        "(70.0 m)",
        "total energy:     2.995 mJ",
        "information:      ",
        "at the end positions senses and sends straight to the base",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn a_target_file_without_motion_reports_the_information_at_the_given_positions() {
    let json = solve_json(&tracking().join("fixed_positions.json"), 0);
    // At the start positions one sensor 100 m from the base (UAV 0 or 1) is best:
    // 5120 * (95e-9 + 0.1e-9 * 100^2) = 5.6064e-3 J. Its pi: UAV 0 is sqrt(30^2 + 65^2) =
    // 71.59 m from the target (pi = 2 ln(1e6 / 5125) = 10.547), UAV 1 sqrt(70^2 + 35^2) =
    // 78.26 m (pi = 2 ln(1e6 / 6125) = 10.191).
    assert_eq!(json["status"], "optimal");
    assert!(json.get("motion").is_none(), "{json}");
    let energy = num(&json["energy_j"], "energy_j");
    assert!((energy - direct_j(100.0)).abs() < 1e-12, "{energy}");
    let information = num(&json["information"], "information");
    let expected = if json["sensors"][0] == serde_json::json!([0]) {
        pi(5125f64.sqrt())
    } else {
        pi(6125f64.sqrt())
    };
    assert!(
        (information - expected).abs() < 1e-9,
        "{information} != {expected}"
    );
    // Baseline: all three are within 200 m and send straight: 2 * 5.6064e-3 +
    // 5120 * (95e-9 + 0.1e-9 * 20000) = 1.12128e-2 + 1.07264e-2 = 2.19392e-2 J.
    let baseline = num(&json["baseline_energy_j"], "baseline_energy_j");
    assert!((baseline - 2.19392e-2).abs() < 1e-12, "{baseline}");
}

#[test]
fn an_unreachable_target_exits_1_with_a_reason() {
    // The target at (2000, 2000) is more than 2600 m from every UAV: flying 30 m none comes
    // within r_s = 200 m.
    let path = tracking().join("target_out_of_reach.json");
    let json = solve_json(&path, 1);
    assert_eq!(json["status"], "infeasible");
    let reason = json["reason"].as_str().expect("a reason");
    assert!(
        reason.contains("even at the closest reachable positions"),
        "{reason}"
    );
    assert!(reason.contains("sensing range"), "{reason}");
    assert!(json["energy_j"].is_null() && json["information"].is_null());
    let out = solve(&path, &[]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stdout(&out).contains("reason:           even at the closest reachable positions"));
}

#[test]
fn a_tiny_time_limit_gives_a_plan_or_limit_reached_with_a_bound() {
    let out = solve(
        &tracking().join("contract_example.json"),
        &["--time-limit", "0.000001", "--format", "json"],
    );
    let json = answer_json(&out, "contract_example.json at 1 us");
    match out.status.code() {
        Some(0) => assert!(json["energy_j"].is_number(), "{json}"),
        Some(3) => {
            assert_eq!(json["status"], "limit_reached", "{json}");
            assert!(json["bound_j"].is_number(), "{json}");
            assert_eq!(json["motion"], serde_json::json!([]));
        }
        other => panic!("exit {other:?}: {}", stderr(&out)),
    }
}

/// The contract example with `from` replaced by `to`.
fn variant(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(tracking().join("contract_example.json")).unwrap();
    assert!(text.contains(from), "{from:?} is not in the fixture");
    text.replace(from, to)
}

#[test]
fn every_bad_tracking_input_exits_2_naming_the_field() {
    let target_object = r#""target": {
    "position": [30.0, 35.0],
    "sensing_range_m": 200.0,
    "noise_coeff": 1e-6,
    "noise_exponent": 2.0,
    "observed_dims": 2,
    "information": "ln",
    "min_info": 6.0
  },"#;
    let cases = [
        ("negative_speed", variant("[10.0, 30.0]", "[-10.0, 30.0]"), "`motion.speed_mps`"),
        ("reversed_speeds", variant("[10.0, 30.0]", "[30.0, 10.0]"), "`motion.speed_mps`"),
        ("three_speeds", variant("[10.0, 30.0]", "[10.0, 20.0, 30.0]"), "`motion.speed_mps`"),
        ("one_speed", variant("[10.0, 30.0]", "[10.0]"), "`motion.speed_mps`"),
        ("speed_number", variant("[10.0, 30.0]", "20.0"), "`motion.speed_mps`"),
        ("speed_string", variant("[10.0, 30.0]", "[\"10\", 30.0]"), "`motion.speed_mps[0]`"),
        (
            "safety_at_range",
            variant("\"safety_m\": 50.0", "\"safety_m\": 500.0"),
            "`motion.safety_m`",
        ),
        (
            "safety_above_range",
            variant("\"safety_m\": 50.0", "\"safety_m\": 800.0"),
            "`motion.safety_m`",
        ),
        (
            "zero_sensing_range",
            variant("\"sensing_range_m\": 200.0", "\"sensing_range_m\": 0.0"),
            "`target.sensing_range_m`",
        ),
        (
            "negative_sensing_range",
            variant("\"sensing_range_m\": 200.0", "\"sensing_range_m\": -1.0"),
            "`target.sensing_range_m`",
        ),
        (
            "zero_noise",
            variant("\"noise_coeff\": 1e-6", "\"noise_coeff\": 0"),
            "`target.noise_coeff`",
        ),
        (
            "negative_noise",
            variant("\"noise_coeff\": 1e-6", "\"noise_coeff\": -1e-6"),
            "`target.noise_coeff`",
        ),
        (
            "unknown_information",
            variant("\"ln\"", "\"log2\""),
            "`target.information`",
        ),
        (
            "zero_dims",
            variant("\"observed_dims\": 2", "\"observed_dims\": 0"),
            "`target.observed_dims`",
        ),
        (
            "two_data_types",
            variant(
                "{ \"gamma\": 0.7, \"sensing_rate\": 5.0 }",
                "{ \"gamma\": 0.7, \"sensing_rate\": 5.0 }, { \"gamma\": 0.5, \"sensing_rate\": 2.0 }",
            ),
            "`target`",
        ),
        (
            "target_and_sensors",
            variant("\"base\": [0.0, 0.0],", "\"base\": [0.0, 0.0], \"sensors\": [[0], [], []],"),
            "`target`",
        ),
        (
            "target_and_choice",
            variant(
                "\"base\": [0.0, 0.0],",
                "\"base\": [0.0, 0.0], \"sensor_choice\": { \"info_gain\": [7, 7, 7], \"min_info\": 6, \"eligible\": [true, true, true] },",
            ),
            "`target`",
        ),
        (
            "motion_without_target",
            variant(target_object, "\"sensors\": [[0], [], []],"),
            "`motion`",
        ),
        (
            "unknown_target_field",
            variant("\"min_info\": 6.0", "\"min_info\": 6.0, \"velocity\": [10, 15]"),
            "`target.velocity`",
        ),
        (
            "unknown_motion_field",
            variant("\"comm_range_m\": 500.0", "\"comm_range_m\": 500.0, \"turn_rate\": 1"),
            "`motion.turn_rate`",
        ),
        ("target_not_object", variant(target_object, "\"target\": [30.0, 35.0],"), "`target`"),
    ];
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("uavflow-tracking-invalid");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text, field) in cases {
        let path = dir.join(format!("{name}.json"));
        std::fs::write(&path, text).unwrap();
        for format in ["text", "json"] {
            let out = solve(&path, &["--format", format]);
            let err = stderr(&out);
            assert_eq!(out.status.code(), Some(2), "{name} ({format}): {err}");
            assert!(out.stdout.is_empty(), "{name}: {}", stdout(&out));
            assert!(err.contains(&path.display().to_string()), "{name}: {err}");
            assert!(err.contains(field), "{name}: {field} not in {err}");
            assert_eq!(err.lines().count(), 1, "{name}: {err}");
        }
    }
}

#[test]
fn exporting_a_motion_file_exits_2_and_a_fixed_target_file_exports() {
    let file = tracking().join("contract_example.json");
    let out = uavflow([
        std::ffi::OsStr::new("export"),
        file.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("lp"),
    ]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(out.stdout.is_empty());
    assert!(
        err.contains("`motion`") && err.contains("fixed-position"),
        "{err}"
    );
    let file = tracking().join("fixed_positions.json");
    let out = uavflow([
        std::ffi::OsStr::new("export"),
        file.as_os_str(),
        std::ffi::OsStr::new("--format"),
        std::ffi::OsStr::new("lp"),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("bw_u0"), "{}", stdout(&out));
}
