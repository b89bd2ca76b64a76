//! Tracking snapshots: `target` and `motion` parse into intervals, every bad input names its
//! field, and writing an interval then parsing it gives it back.

use crate::{
    Interval, MotionLimits, MotionProblem, Problem, Radio, Sensing, SensorChoice, Snapshot,
    SnapshotError, Target, Uav,
};

/// The tracking example of the snapshot contract ("Tracking intervals"), with the paper's
/// radio constants written out.
const TRACKING: &str = r#"{
  "uavs": [ { "position": [0.0, 100.0], "battery_j": 10.0 },
            { "position": [100.0, 0.0], "battery_j": 10.0 },
            { "position": [100.0, 100.0], "battery_j": 10.0 } ],
  "base": [0.0, 0.0],
  "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
  "target": {
    "position": [30.0, 35.0],
    "sensing_range_m": 200.0,
    "noise_coeff": 1e-6,
    "noise_exponent": 2.0,
    "observed_dims": 2,
    "information": "ln",
    "min_info": 6.0
  },
  "motion": { "speed_mps": [10.0, 30.0], "safety_m": 50.0, "comm_range_m": 500.0 },
  "radio": {
    "packet_bits": 1024, "bandwidth_bps": 7000.0, "interval_s": 1.0,
    "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
    "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10, "path_loss_exponent": 2.0
  }
}"#;

/// The tracking example without `motion`: positions fixed.
fn fixed_text() -> String {
    TRACKING.replace(
        r#""motion": { "speed_mps": [10.0, 30.0], "safety_m": 50.0, "comm_range_m": 500.0 },"#,
        "",
    )
}

fn err_of(text: &str) -> SnapshotError {
    match Snapshot::parse_interval(text) {
        Ok(i) => panic!("accepted: {i:?}"),
        Err(e) => e,
    }
}

#[test]
fn contract_tracking_example_is_a_motion_interval() {
    let Interval::Moving(m) = Snapshot::parse_interval(TRACKING).unwrap() else {
        panic!("a file with `motion` is a motion interval");
    };
    assert_eq!(m.n(), 3);
    assert_eq!(m.limits().speed_mps, [10.0, 30.0]);
    assert_eq!(m.limits().safety_m, 50.0);
    assert_eq!(m.limits().comm_range_m, 500.0);
    assert_eq!(m.target().position, [30.0, 35.0]);
    assert_eq!(m.interval_s(), 1.0);
    // The start problem's sensor choice is measured at the start positions:
    //   UAV 0 at (0, 100): d^2 = 30^2 + 65^2 = 5125 m^2, pi = 2 ln(1 / (1e-6 * 5125))
    //   = 2 ln(195.12) = 10.547; UAV 1 at (100, 0): d^2 = 70^2 + 35^2 = 6125, pi = 2 ln(163.27)
    //   = 10.191; UAV 2 at (100, 100): d^2 = 70^2 + 65^2 = 9125, pi = 2 ln(109.59) = 9.394.
    //   All within r_s = 200 m.
    let Sensing::Choice(c) = m.start().sensing() else {
        panic!("sensors are chosen");
    };
    for (got, d2) in c.info_gain.iter().zip([5125.0, 6125.0, 9125.0]) {
        let expected = 2.0 * (1.0 / (1e-6_f64 * d2)).ln();
        assert!((got - expected).abs() < 1e-12, "{got} != {expected}");
    }
    assert!((c.info_gain[0] - 10.547).abs() < 1e-3);
    assert_eq!(c.eligible, vec![true, true, true]);
    assert_eq!(c.min_info, 6.0);
    assert_eq!(m.start().target(), Some(m.target()));
}

#[test]
fn target_without_motion_is_a_fixed_interval_that_remembers_its_target() {
    let text = fixed_text();
    let Interval::Fixed(p) = Snapshot::parse_interval(&text).unwrap() else {
        panic!("no `motion`: positions are fixed");
    };
    let t = p.target().expect("the problem remembers its target");
    assert_eq!(t.sensing_range_m, 200.0);
    let Sensing::Choice(c) = p.sensing() else {
        panic!("sensors are chosen");
    };
    // UAV 2 at (100, 100): 2 ln(1 / (1e-6 * 9125)) = 9.394 (as above).
    assert!((c.info_gain[2] - 2.0 * (1e6 / 9125.0f64).ln()).abs() < 1e-12);
    // The fixed-position API reads the same file into the same problem.
    assert_eq!(Snapshot::parse_problem(&text).unwrap(), p);
}

#[test]
fn sensing_range_is_measured_at_the_given_positions() {
    // r_s = 80 m: UAV 0 is 71.6 m from the target (eligible), UAVs 1 and 2 are 78.3 m and
    // 95.5 m away (sqrt(6125) = 78.26, sqrt(9125) = 95.52): eligible, not eligible.
    let text = fixed_text().replace("\"sensing_range_m\": 200.0", "\"sensing_range_m\": 80.0");
    let Interval::Fixed(p) = Snapshot::parse_interval(&text).unwrap() else {
        panic!("fixed");
    };
    let Sensing::Choice(c) = p.sensing() else {
        panic!("chosen");
    };
    assert_eq!(c.eligible, vec![true, true, false]);
}

#[test]
fn log10_information_is_read() {
    // UAV 0: 2 log10(1 / (1e-6 * 5125)) = 2 log10(195.122) = 2 * 2.290306 = 4.580612.
    let text = fixed_text().replace("\"ln\"", "\"log10\"");
    let Interval::Fixed(p) = Snapshot::parse_interval(&text).unwrap() else {
        panic!("fixed");
    };
    let Sensing::Choice(c) = p.sensing() else {
        panic!("chosen");
    };
    assert!(
        (c.info_gain[0] - 4.580612).abs() < 1e-6,
        "{}",
        c.info_gain[0]
    );
}

#[test]
fn the_fixed_position_api_refuses_a_motion_file() {
    let err = Snapshot::parse_problem(TRACKING).unwrap_err();
    assert_eq!(err.field(), "motion");
    assert!(err.to_string().contains("interval API"), "{err}");
}

#[test]
fn every_bad_tracking_input_names_its_field() {
    let cases: Vec<(String, &str, &str)> = vec![
        (
            TRACKING.replace("[10.0, 30.0]", "[-1.0, 30.0]"),
            "motion.speed_mps",
            "zero or positive",
        ),
        (
            TRACKING.replace("[10.0, 30.0]", "[30.0, 10.0]"),
            "motion.speed_mps",
            "reversed",
        ),
        (
            TRACKING.replace("[10.0, 30.0]", "[10.0, 20.0, 30.0]"),
            "motion.speed_mps",
            "two numbers",
        ),
        (
            TRACKING.replace("[10.0, 30.0]", "[10.0]"),
            "motion.speed_mps",
            "two numbers",
        ),
        (
            TRACKING.replace("[10.0, 30.0]", "10.0"),
            "motion.speed_mps",
            "sequence",
        ),
        (
            TRACKING.replace("[10.0, 30.0]", "[\"slow\", 30.0]"),
            "motion.speed_mps[0]",
            "invalid type",
        ),
        (
            TRACKING.replace("\"safety_m\": 50.0", "\"safety_m\": 500.0"),
            "motion.safety_m",
            "below the communication range",
        ),
        (
            TRACKING.replace("\"safety_m\": 50.0", "\"safety_m\": 600.0"),
            "motion.safety_m",
            "below the communication range",
        ),
        (
            TRACKING.replace("\"comm_range_m\": 500.0", "\"comm_range_m\": 0.0"),
            "motion.comm_range_m",
            "greater than zero",
        ),
        (
            TRACKING.replace("\"safety_m\": 50.0", "\"safety_m\": -1.0"),
            "motion.safety_m",
            "zero or positive",
        ),
        (
            TRACKING.replace("\"sensing_range_m\": 200.0", "\"sensing_range_m\": 0.0"),
            "target.sensing_range_m",
            "greater than zero",
        ),
        (
            TRACKING.replace("\"sensing_range_m\": 200.0", "\"sensing_range_m\": -5.0"),
            "target.sensing_range_m",
            "greater than zero",
        ),
        (
            TRACKING.replace("\"noise_coeff\": 1e-6", "\"noise_coeff\": 0.0"),
            "target.noise_coeff",
            "greater than zero",
        ),
        (
            TRACKING.replace("\"noise_coeff\": 1e-6", "\"noise_coeff\": -1e-6"),
            "target.noise_coeff",
            "greater than zero",
        ),
        (
            TRACKING.replace("\"noise_exponent\": 2.0", "\"noise_exponent\": -2.0"),
            "target.noise_exponent",
            "zero or positive",
        ),
        (
            TRACKING.replace("\"ln\"", "\"log2\""),
            "target.information",
            "unknown variant `log2`",
        ),
        (
            TRACKING.replace("\"observed_dims\": 2", "\"observed_dims\": 0"),
            "target.observed_dims",
            "at least 1",
        ),
        (
            TRACKING.replace("\"observed_dims\": 2", "\"observed_dims\": -1"),
            "target.observed_dims",
            "invalid value",
        ),
        (
            TRACKING.replace(
                "{ \"gamma\": 0.7, \"sensing_rate\": 5.0 }",
                "{ \"gamma\": 0.7, \"sensing_rate\": 5.0 }, { \"gamma\": 0.5, \"sensing_rate\": 1.0 }",
            ),
            "target",
            "exactly one data type",
        ),
        (
            TRACKING.replace("\"base\": [0.0, 0.0],", "\"base\": [0.0, 0.0], \"sensors\": [[0], [], []],"),
            "target",
            "exactly one of",
        ),
        (
            TRACKING.replace(
                "\"base\": [0.0, 0.0],",
                "\"base\": [0.0, 0.0], \"sensor_choice\": {\"info_gain\": [7, 7, 7], \"min_info\": 6, \"eligible\": [true, true, true]},",
            ),
            "target",
            "exactly one of",
        ),
        (
            TRACKING.replace("\"min_info\": 6.0", "\"min_info\": 6.0, \"color\": 1"),
            "target.color",
            "unknown field",
        ),
        (
            TRACKING.replace("\"comm_range_m\": 500.0", "\"comm_range_m\": 500.0, \"turn_rate\": 1"),
            "motion.turn_rate",
            "unknown field",
        ),
        (
            TRACKING.replace("\"min_info\": 6.0", "\"min_info\": 6.0, \"min_info\": 7.0"),
            "target.min_info",
            "duplicate field",
        ),
        (
            TRACKING.replace(",\n    \"min_info\": 6.0", ""),
            "target.min_info",
            "missing field",
        ),
    ];
    for (text, field, needle) in cases {
        let err = err_of(&text);
        assert_eq!(err.field(), field, "{err}");
        assert!(err.to_string().contains(needle), "{needle:?} not in {err}");
    }
    // An unknown top-level field is named in the parser's message.
    let err = err_of(&TRACKING.replace("\"base\"", "\"waypoints\": [], \"base\""));
    assert!(
        err.to_string().contains("unknown field `waypoints`"),
        "{err}"
    );
}

#[test]
fn motion_without_target_is_an_error_naming_motion() {
    let text = TRACKING.replace(
        r#""target": {
    "position": [30.0, 35.0],
    "sensing_range_m": 200.0,
    "noise_coeff": 1e-6,
    "noise_exponent": 2.0,
    "observed_dims": 2,
    "information": "ln",
    "min_info": 6.0
  },"#,
        "\"sensors\": [[0], [], []],",
    );
    assert!(!text.contains("target"), "{text}");
    let err = err_of(&text);
    assert_eq!(err.field(), "motion");
    assert!(err.to_string().contains("needs a `target`"), "{err}");
    // Neither `sensors` nor `sensor_choice` nor `target`: the message lists all three.
    let err = err_of(&text.replace("\"sensors\": [[0], [], []],", ""));
    assert!(err.to_string().contains("`target`"), "{err}");
}

#[test]
fn target_and_motion_must_be_objects() {
    let err = err_of(&TRACKING.replace(
        r#"{ "speed_mps": [10.0, 30.0], "safety_m": 50.0, "comm_range_m": 500.0 }"#,
        "[[10.0, 30.0], 50.0, 500.0]",
    ));
    assert_eq!(err.field(), "motion", "{err}");
    // An array for `target` fails in serde on its first element; the array is the defect.
    let err = err_of(&TRACKING.replace("\"target\": {", "\"target\": [[30.0, 35.0]], \"x\": {"));
    assert_eq!(err.field(), "target", "{err}");
    assert!(err.to_string().contains("JSON object"), "{err}");
}

/// An interval built in code, as a mission would: two UAVs, log10 information, batteries on one.
fn runner_interval() -> MotionProblem {
    let uavs = vec![
        Uav {
            position: [12.5, -40.25],
            battery_j: Some(0.02),
            energy_weight: 1.0,
        },
        Uav {
            position: [-230.0, 17.0 / 3.0],
            battery_j: None,
            energy_weight: 1.0,
        },
    ];
    let placeholder = Sensing::Choice(SensorChoice {
        info_gain: vec![0.0; 2],
        min_info: 3.5,
        eligible: vec![false; 2],
    });
    let start = Problem::new(
        uavs,
        [1.0, 2.0],
        vec![crate::DataType {
            gamma: 0.55,
            sensing_rate: 4.0,
        }],
        placeholder,
        Radio {
            bandwidth_bps: 20000.0,
            ..Radio::PAPER_TRACKING
        },
    )
    .unwrap();
    MotionProblem::new(
        start,
        Target {
            position: [0.1, 1.0 / 7.0],
            sensing_range_m: 150.0,
            noise_coeff: 3e-7,
            noise_exponent: 2.5,
            observed_dims: 3,
            information: crate::InfoBase::Log10,
            min_info: 3.5,
        },
        MotionLimits {
            speed_mps: [12.0, 27.5],
            safety_m: 40.0,
            comm_range_m: 450.0,
        },
    )
    .unwrap()
}

#[test]
fn written_intervals_parse_back_to_themselves() {
    let moving = Interval::Moving(runner_interval());
    let fixed_target = match Snapshot::parse_interval(&fixed_text()).unwrap() {
        i @ Interval::Fixed(_) => i,
        other => panic!("{other:?}"),
    };
    let Interval::Moving(m) = &moving else {
        unreachable!()
    };
    let at_ends = Interval::Fixed(m.at(&[[30.0, -20.0], [-210.0, 10.0]]).unwrap());
    let plain = Interval::Fixed(
        Snapshot::parse_problem(&fixed_text().replace(
            r#""target": {
    "position": [30.0, 35.0],
    "sensing_range_m": 200.0,
    "noise_coeff": 1e-6,
    "noise_exponent": 2.0,
    "observed_dims": 2,
    "information": "ln",
    "min_info": 6.0
  },"#,
            "\"sensors\": [[0], [0], []],",
        ))
        .unwrap(),
    );
    for interval in [
        moving,
        fixed_target,
        at_ends,
        plain,
        Snapshot::parse_interval(TRACKING).unwrap(),
    ] {
        let text = Snapshot::from_interval(&interval).to_json();
        let back = Snapshot::parse_interval(&text).unwrap();
        assert_eq!(back, interval, "{text}");
    }
}

#[test]
fn a_written_motion_interval_has_the_contract_shape() {
    let text = Snapshot::from_interval(&Interval::Moving(runner_interval())).to_json();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(
        v.get("sensors").is_none() && v.get("sensor_choice").is_none(),
        "{v}"
    );
    assert_eq!(v["target"]["information"], "log10");
    assert_eq!(v["target"]["observed_dims"], 3);
    assert_eq!(v["motion"]["speed_mps"], serde_json::json!([12.0, 27.5]));
    assert_eq!(v["motion"]["safety_m"], 40.0);
    assert_eq!(v["uavs"][0]["position"], serde_json::json!([12.5, -40.25]));
}

#[test]
fn motion_problems_built_in_code_validate_their_limits_and_target() {
    let m = runner_interval();
    let bad_limits = MotionLimits {
        speed_mps: [5.0, 1.0],
        ..*m.limits()
    };
    let err = MotionProblem::new(m.start().clone(), *m.target(), bad_limits).unwrap_err();
    assert_eq!(err.field(), "motion.speed_mps");
    let bad_target = Target {
        observed_dims: 0,
        ..*m.target()
    };
    let err = MotionProblem::new(m.start().clone(), bad_target, *m.limits()).unwrap_err();
    assert_eq!(err.field(), "target.observed_dims");
}
