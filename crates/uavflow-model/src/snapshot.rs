//! The snapshot file of `docs/snapshot-format.md` (the contract, with its JSON Schema
//! `docs/snapshot.schema.json`): serde shape and conversion to a validated [`Problem`], or to an
//! [`Interval`] when the file is a tracking interval whose motion is a decision.

mod tracking;

use serde::{Deserialize, Serialize};

use crate::error::SnapshotError;
use crate::motion::{Interval, MotionProblem};
use crate::radio::Radio;
use crate::scenario::{DataType, Problem, Sensing, SensorChoice, Uav};
pub use tracking::{MotionSpec, TargetSpec};

/// One UAV as written in a snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UavSpec {
    /// Position (x, y), m.
    pub position: [f64; 2],
    /// Energy state e_i, J (optional: no limit when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub battery_j: Option<f64>,
    /// Weight w_i of the UAV's energy in the objective sum_i w_i E_i (optional, default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub energy_weight: Option<f64>,
}

/// One data type as written in a snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DataTypeSpec {
    /// Aggregation ratio gamma_z in [0, 1].
    pub gamma: f64,
    /// Sensing rate lambda_bar_z, packets per interval.
    pub sensing_rate: f64,
}

/// Free sensor choice as written in a snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorChoiceSpec {
    /// Information contribution of each UAV as a sensor (dimensionless).
    pub info_gain: Vec<f64>,
    /// Minimum total information contribution pi_min (dimensionless).
    pub min_info: f64,
    /// Which UAVs may sense (within sensing range).
    pub eligible: Vec<bool>,
}

/// A decision interval as a file: the public snapshot contract, SI units, 0-based indices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshot {
    /// The fleet.
    pub uavs: Vec<UavSpec>,
    /// Base-station position (x, y), m (exclusive with `bases`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<[f64; 2]>,
    /// Several base stations (x, y), m, indexed from 0 (exclusive with `base`; at least one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bases: Option<Vec<[f64; 2]>>,
    /// Data types.
    pub data_types: Vec<DataTypeSpec>,
    /// Fixed sensing assignment: `sensors[i]` lists the types UAV i senses.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensors: Option<Vec<Vec<usize>>>,
    /// Free sensor choice of data type 0 (exclusive with `sensors` and `target`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_choice: Option<SensorChoiceSpec>,
    /// The tracked target: sensors chosen against it (exclusive with `sensors` and
    /// `sensor_choice`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<TargetSpec>,
    /// Motion limits: the UAVs' motion over the interval is a decision (needs `target`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionSpec>,
    /// Radio and energy constants.
    pub radio: Radio,
}

/// A parse error with the path of the field; for a missing or repeated field the path ends in
/// that field's name rather than in its parent.
fn parse_error<E: serde::de::Error + std::fmt::Display>(
    e: serde_path_to_error::Error<E>,
) -> SnapshotError {
    let mut field = e.path().to_string();
    let message = e.inner().to_string();
    for prefix in ["missing field `", "duplicate field `"] {
        if let Some(rest) = message.strip_prefix(prefix) {
            if let Some(name) = rest.split('`').next() {
                field = if field == "." {
                    name.to_string()
                } else {
                    format!("{field}.{name}")
                };
            }
        }
    }
    SnapshotError::Parse { field, message }
}

/// Serde accepts a JSON array in place of a struct; the contract has named fields only, so
/// every object of the snapshot must be a JSON object.
fn require_objects(v: &serde_json::Value) -> Result<(), SnapshotError> {
    use serde_json::Value;
    let not_object = |field: String| SnapshotError::Parse {
        field,
        message: "must be a JSON object with named fields".into(),
    };
    let Value::Object(top) = v else {
        return Err(not_object(".".into()));
    };
    for key in ["radio", "sensor_choice", "target", "motion"] {
        if let Some(x) = top.get(key) {
            if !x.is_object() && !x.is_null() {
                return Err(not_object(key.into()));
            }
        }
    }
    for key in ["uavs", "data_types"] {
        if let Some(Value::Array(items)) = top.get(key) {
            if let Some(k) = items.iter().position(|x| !x.is_object()) {
                return Err(not_object(format!("{key}[{k}]")));
            }
        }
    }
    Ok(())
}

impl Snapshot {
    /// Parses snapshot JSON; unknown and missing fields are errors that name the field.
    pub fn from_json(text: &str) -> Result<Snapshot, SnapshotError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let snapshot: Snapshot = match serde_path_to_error::deserialize(&mut *de) {
            Ok(s) => s,
            Err(e) => {
                // An array in place of an object makes serde complain about its first element;
                // the real defect is the array.
                if let Ok(value) = serde_json::from_str::<serde_json::Value>(text) {
                    require_objects(&value)?;
                }
                return Err(parse_error(e));
            }
        };
        de.end().map_err(|e| SnapshotError::Parse {
            field: ".".into(),
            message: format!("unexpected content after the snapshot object: {e}"),
        })?;
        // The text parsed, so it parses as a generic value too; serde also accepts an array in
        // place of a struct, which the contract does not.
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| SnapshotError::Parse {
                field: ".".into(),
                message: e.to_string(),
            })?;
        require_objects(&value)?;
        Ok(snapshot)
    }

    /// Parses and validates snapshot JSON in one step into a fixed-position [`Problem`]; a file
    /// with `motion` is refused (read it with [`Snapshot::parse_interval`]).
    pub fn parse_problem(text: &str) -> Result<Problem, SnapshotError> {
        Snapshot::from_json(text)?.into_problem()
    }

    /// Parses and validates snapshot JSON in one step into an [`Interval`]: fixed positions, or
    /// a tracking interval whose motion is a decision.
    pub fn parse_interval(text: &str) -> Result<Interval, SnapshotError> {
        Snapshot::from_json(text)?.into_interval()
    }

    /// Validates the snapshot and builds the fixed-position [`Problem`]. A file with `motion`
    /// is an error naming `motion`: its answer depends on a motion, use
    /// [`Snapshot::into_interval`].
    pub fn into_problem(self) -> Result<Problem, SnapshotError> {
        let moving = || SnapshotError::Invalid {
            field: "motion".into(),
            problem: "the file decides the UAVs' motion, so it is not a fixed-position problem: \
                      read it with the interval API (`Snapshot::into_interval`, \
                      `Snapshot::parse_interval`)"
                .into(),
        };
        if self.motion.is_some() {
            return Err(moving());
        }
        match self.into_interval()? {
            Interval::Fixed(p) => Ok(p),
            Interval::Moving(_) => Err(moving()),
        }
    }

    /// Validates the snapshot and builds its [`Interval`]: `Fixed` for `sensors`,
    /// `sensor_choice`, or `target` without `motion` (sensors chosen against the target at the
    /// given positions); `Moving` for `target` with `motion`. Every error names the field.
    pub fn into_interval(self) -> Result<Interval, SnapshotError> {
        let Snapshot {
            uavs,
            base,
            bases,
            data_types,
            sensors,
            sensor_choice,
            target,
            motion,
            radio,
        } = self;
        let invalid = |field: &str, problem: &str| SnapshotError::Invalid {
            field: field.into(),
            problem: problem.into(),
        };
        let (bases, listed) = match (base, bases) {
            (Some(b), None) => (vec![b], false),
            (None, Some(list)) => (list, true),
            (Some(_), Some(_)) => {
                return Err(invalid(
                    "bases",
                    "both `base` and `bases` are given: keep exactly one (`base` for one \
                     station, `bases` for a list)",
                ))
            }
            (None, None) => {
                return Err(invalid(
                    "base",
                    "neither `base` nor `bases` is given: add exactly one, such as \
                     \"base\": [0.0, 0.0]",
                ))
            }
        };
        let problem_of = |uavs, data_types, sensing, radio| {
            if listed {
                Problem::new_with_bases(uavs, bases.clone(), data_types, sensing, radio)
            } else {
                Problem::new(uavs, bases[0], data_types, sensing, radio)
            }
        };
        if motion.is_some() && target.is_none() {
            return Err(invalid(
                "motion",
                "`motion` needs a `target`: only a tracking interval decides the UAVs' motion",
            ));
        }
        if target.is_some() && (sensors.is_some() || sensor_choice.is_some()) {
            return Err(invalid(
                "target",
                "`target` replaces `sensors` and `sensor_choice`: give exactly one of \
                 `sensors`, `sensor_choice` and `target`",
            ));
        }
        let uavs: Vec<Uav> = uavs
            .into_iter()
            .map(|u| Uav {
                position: u.position,
                battery_j: u.battery_j,
                energy_weight: u.energy_weight.unwrap_or(1.0),
            })
            .collect();
        let data_types: Vec<DataType> = data_types
            .into_iter()
            .map(|t| DataType {
                gamma: t.gamma,
                sensing_rate: t.sensing_rate,
            })
            .collect();
        if let Some(spec) = target {
            let target = spec.to_target();
            target.validate()?;
            if data_types.len() != 1 {
                return Err(SnapshotError::Invalid {
                    field: "target".into(),
                    problem: format!(
                        "a tracking interval has exactly one data type (the target's state), \
                         `data_types` has {}",
                        data_types.len()
                    ),
                });
            }
            let limits = motion.as_ref().map(MotionSpec::to_limits).transpose()?;
            // The placeholder choice is replaced by the target's in `with_target`.
            let n = uavs.len();
            let placeholder = Sensing::Choice(SensorChoice {
                info_gain: vec![0.0; n],
                min_info: target.min_info,
                eligible: vec![false; n],
            });
            let problem = problem_of(uavs, data_types, placeholder, radio)?;
            return match limits {
                None => Ok(Interval::Fixed(problem.with_target(target)?)),
                Some(limits) => Ok(Interval::Moving(MotionProblem::new(
                    problem, target, limits,
                )?)),
            };
        }
        let sensing = match (sensors, sensor_choice) {
            (Some(s), None) => Sensing::Fixed(s),
            (None, Some(c)) => Sensing::Choice(SensorChoice {
                info_gain: c.info_gain,
                min_info: c.min_info,
                eligible: c.eligible,
            }),
            (Some(_), Some(_)) => {
                return Err(invalid(
                    "sensors",
                    "both `sensors` and `sensor_choice` are given: keep exactly one",
                ))
            }
            (None, None) => {
                return Err(invalid(
                    "sensors",
                    "neither `sensors`, `sensor_choice` nor `target` is given: add exactly one",
                ))
            }
        };
        problem_of(uavs, data_types, sensing, radio).map(Interval::Fixed)
    }

    /// The snapshot that describes `problem` (inverse of [`Snapshot::into_problem`]): a problem
    /// with a target is written with `target`, its sensor choice being computed from it. The
    /// positions are written, not the distances, so a problem built with
    /// [`Problem::with_distances`] is not described faithfully.
    pub fn from_problem(problem: &Problem) -> Snapshot {
        let (sensors, sensor_choice, target) = match (problem.target(), problem.sensing()) {
            (Some(t), _) => (None, None, Some(TargetSpec::from_target(t))),
            (None, Sensing::Fixed(s)) => (Some(s.clone()), None, None),
            (None, Sensing::Choice(c)) => (
                None,
                Some(SensorChoiceSpec {
                    info_gain: c.info_gain.clone(),
                    min_info: c.min_info,
                    eligible: c.eligible.clone(),
                }),
                None,
            ),
        };
        Snapshot {
            uavs: problem
                .uavs()
                .iter()
                .map(|u| UavSpec {
                    position: u.position,
                    battery_j: u.battery_j,
                    energy_weight: Some(u.energy_weight).filter(|&w| w != 1.0),
                })
                .collect(),
            base: Some(problem.bases()[0]).filter(|_| !problem.lists_bases()),
            bases: Some(problem.bases().to_vec()).filter(|_| problem.lists_bases()),
            data_types: problem
                .data_types()
                .iter()
                .map(|t| DataTypeSpec {
                    gamma: t.gamma,
                    sensing_rate: t.sensing_rate,
                })
                .collect(),
            sensors,
            sensor_choice,
            target,
            motion: None,
            radio: *problem.radio(),
        }
    }

    /// The snapshot that describes `interval` (inverse of [`Snapshot::into_interval`]): a
    /// motion interval is written at its start positions with its `target` and `motion`.
    pub fn from_interval(interval: &Interval) -> Snapshot {
        match interval {
            Interval::Fixed(p) => Snapshot::from_problem(p),
            Interval::Moving(m) => Snapshot {
                motion: Some(MotionSpec::from_limits(m.limits())),
                ..Snapshot::from_problem(m.start())
            },
        }
    }

    /// The snapshot as pretty-printed JSON (numbers round-trip exactly).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a snapshot of plain numbers serialises")
    }
}

#[cfg(test)]
mod tracking_tests;

#[cfg(test)]
mod tests {
    use super::*;

    /// The input example of the snapshot contract, verbatim.
    const CONTRACT: &str = r#"{
      "uavs": [ { "position": [0.0, 100.0], "battery_j": 10.0 },
                { "position": [100.0, 0.0] },
                { "position": [100.0, 100.0] } ],
      "base": [0.0, 0.0],
      "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
      "sensors": [ [0], [0], [] ],
      "radio": {
        "packet_bits": 1024,
        "bandwidth_bps": 7000.0,
        "interval_s": 1.0,
        "sense_j_per_bit": 5e-8,
        "process_j_per_bit": 1e-8,
        "receive_j_per_bit": 1.35e-7,
        "transmit_j_per_bit": 4.5e-8,
        "amplifier_j_per_bit_m_beta": 1e-10,
        "path_loss_exponent": 2.0
      }
    }"#;

    #[test]
    fn contract_example_parses_and_round_trips() {
        let p = Snapshot::parse_problem(CONTRACT).unwrap();
        assert_eq!((p.n(), p.m()), (3, 1));
        assert_eq!(p.uavs()[0].battery_j, Some(10.0));
        assert_eq!(p.uavs()[1].battery_j, None);
        // d(UAV 2, base) = sqrt(100^2 + 100^2) = 141.42 m.
        assert!((p.distance_m(2, crate::Node::Base(0)) - 20000f64.sqrt()).abs() < 1e-12);
        let again = serde_json::to_string(&Snapshot::from_problem(&p)).unwrap();
        assert_eq!(Snapshot::parse_problem(&again).unwrap(), p);
    }

    #[test]
    fn duplicate_fields_are_rejected() {
        let text = CONTRACT.replace(
            "\"base\": [0.0, 0.0],",
            "\"base\": [0.0, 0.0], \"base\": [1.0, 1.0],",
        );
        assert_eq!(Snapshot::parse_problem(&text).unwrap_err().field(), "base");
    }

    #[test]
    fn trailing_content_and_arrays_for_objects_are_rejected() {
        let err = Snapshot::parse_problem(&format!("{CONTRACT} {{}}")).unwrap_err();
        assert!(err.to_string().contains("after the snapshot"), "{err}");
        let text = CONTRACT.replace("{ \"gamma\": 0.7, \"sensing_rate\": 5.0 }", "[0.7, 5.0]");
        let err = Snapshot::parse_problem(&text).unwrap_err();
        assert_eq!(err.field(), "data_types[0]");
    }

    #[test]
    fn missing_field_path_ends_in_the_field() {
        let text = CONTRACT.replace("\"packet_bits\": 1024,", "");
        assert_eq!(
            Snapshot::parse_problem(&text).unwrap_err().field(),
            "radio.packet_bits"
        );
        let text = CONTRACT.replace("\"base\": [0.0, 0.0],", "");
        assert_eq!(Snapshot::parse_problem(&text).unwrap_err().field(), "base");
    }

    #[test]
    fn far_apart_positions_are_rejected() {
        let text = CONTRACT.replace("[100.0, 0.0]", "[1e200, 0.0]");
        let err = Snapshot::parse_problem(&text).unwrap_err();
        assert!(err.field().starts_with("uavs["), "{err}");
    }

    #[test]
    fn unknown_nested_field_is_named() {
        let text = CONTRACT.replace("\"battery_j\": 10.0", "\"battery_j\": 10.0, \"fuel\": 1");
        let err = Snapshot::parse_problem(&text).unwrap_err();
        assert_eq!(err.field(), "uavs[0].fuel");
        assert!(err.to_string().contains("unknown field `fuel`"), "{err}");
    }

    #[test]
    fn both_and_neither_sensing_modes_are_rejected() {
        let both = CONTRACT.replace(
            "\"sensors\": [ [0], [0], [] ],",
            "\"sensors\": [ [0], [0], [] ], \"sensor_choice\": {\"info_gain\": [1,1,1], \"min_info\": 1, \"eligible\": [true,true,true]},",
        );
        let err = Snapshot::parse_problem(&both).unwrap_err();
        assert!(err.to_string().contains("both"), "{err}");
        let neither = CONTRACT.replace("\"sensors\": [ [0], [0], [] ],", "");
        let err = Snapshot::parse_problem(&neither).unwrap_err();
        assert!(err.to_string().contains("neither"), "{err}");
    }

    #[test]
    fn gamma_outside_unit_interval_names_the_type() {
        let text = CONTRACT.replace("\"gamma\": 0.7", "\"gamma\": 1.5");
        let err = Snapshot::parse_problem(&text).unwrap_err();
        assert_eq!(err.field(), "data_types[0].gamma");
    }

    #[test]
    fn energy_weights_parse_default_to_one_and_round_trip() {
        let p = Snapshot::parse_problem(CONTRACT).unwrap();
        assert!(!p.is_weighted());
        assert_eq!(p.energy_weight(1), 1.0);
        let text = CONTRACT.replace(
            "\"battery_j\": 10.0",
            "\"battery_j\": 10.0, \"energy_weight\": 2.5",
        );
        let p = Snapshot::parse_problem(&text).unwrap();
        assert!(p.is_weighted());
        assert_eq!((p.energy_weight(0), p.energy_weight(1)), (2.5, 1.0));
        // 2.5 * 1 + 1 * 2 + 1 * 4 = 8.5.
        assert_eq!(p.objective_of([1.0, 2.0, 4.0]), 8.5);
        let back = Snapshot::from_problem(&p).to_json();
        assert_eq!(Snapshot::parse_problem(&back).unwrap(), p);
        // A weight of 1 is not written back: the file stays as it was without weights.
        let plain = Snapshot::from_problem(&Snapshot::parse_problem(CONTRACT).unwrap()).to_json();
        assert!(!plain.contains("energy_weight"), "{plain}");
    }

    #[test]
    fn bad_energy_weights_name_the_field() {
        for bad in ["0", "0.0", "-1", "-0.5", "1e400", "\"heavy\""] {
            let text = CONTRACT.replace(
                "{ \"position\": [100.0, 0.0] }",
                &format!("{{ \"position\": [100.0, 0.0], \"energy_weight\": {bad} }}"),
            );
            let err = Snapshot::parse_problem(&text).unwrap_err();
            assert!(
                err.to_string().contains("uavs[1].energy_weight"),
                "{bad}: {err}"
            );
        }
    }
}
