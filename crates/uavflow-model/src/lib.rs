//! The decision-interval model of uavflow: who senses, which links carry which data type, who
//! aggregates, and what it costs.
//!
//! A [`Problem`] is one validated interval (usually parsed from a [`Snapshot`] file). A [`Plan`]
//! is a solver's answer; [`evaluate`] recomputes every flow from the plan's links alone, the
//! energy of every UAV (sensing, processing (o3), receiving (o4), transmitting (o5)), and checks
//! (sensorAss) or (srange)/(infocon), (c1)-(c4), (c7), (ai), (3a), (bw) (per UAV, or for the fleet's shared channel), the battery (eupdate)
//! and delivery: every sensed packet must reach the base station (no cycles). See
//! `docs/model.md` for the formulation equation by equation.
//!
//! A tracking interval may decide the UAVs' motion too: [`Snapshot::into_interval`] gives an
//! [`Interval`], either fixed positions or a [`MotionProblem`] (speed and heading per UAV,
//! (uavdyn), (yawcons), (colcons), every distance taken at the end positions), and
//! [`evaluate_decision`] checks a [`Decision`] (plan and motion) against it.
//!
//! ```
//! use uavflow_model::{baseline_plan, evaluate, Snapshot};
//! let json = r#"{
//!   "uavs": [ { "position": [0.0, 100.0] } ],
//!   "base": [0.0, 0.0],
//!   "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
//!   "sensors": [ [0] ],
//!   "radio": { "packet_bits": 1024, "bandwidth_bps": 7000.0, "interval_s": 1.0,
//!              "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
//!              "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
//!              "path_loss_exponent": 2.0 }
//! }"#;
//! let problem = Snapshot::parse_problem(json)?;
//! let eval = evaluate(&problem, &baseline_plan(&problem));
//! assert!(eval.is_feasible());
//! // 5 packets * 1024 bit * (50 nJ sensing + 45 nJ + 0.1 nJ * 100^2 transmitting) per bit
//! // = 5120 bit * 1095 nJ/bit = 5.6064 mJ
//! assert!((eval.energy_j - 5.6064e-3).abs() < 1e-12);
//! # Ok::<(), uavflow_model::SnapshotError>(())
//! ```

mod baseline;
mod check;
mod decision;
mod diagnose;
mod energy;
mod error;
mod flow;
mod motion;
mod plan;
mod radio;
mod scenario;
mod snapshot;

pub use baseline::{baseline_plan, baseline_sensors, direct_plan};
pub use check::{
    evaluate, evaluate_with, CheckOptions, Constraint, DeliveryRule, Evaluation, Violation, REL_TOL,
};
pub use decision::evaluate_decision;
pub use diagnose::{infeasibility_reason, least_channel_bits};
pub use energy::{PacketEnergy, UavEnergy};
pub use error::SnapshotError;
pub use flow::TypeFlows;
pub use motion::{
    Decision, InfoBase, Interval, Motion, MotionLimits, MotionProblem, Target, INFO_CLIP_M,
};
pub use plan::{Link, Plan, Roles, Routing};
pub use radio::{BandwidthScope, Radio};
pub use scenario::{DataType, Node, Problem, Sensing, SensorChoice, Uav};
pub use snapshot::{DataTypeSpec, MotionSpec, SensorChoiceSpec, Snapshot, TargetSpec, UavSpec};
