//! The configuration of a tracking mission (`[tracking]` of a mission file): the fleet, the
//! target, the sensor, the motion limits, the radio and the mission's length, every field with
//! the paper's value as its default (section "Simulation settings"), unknown fields rejected.

use serde::{Deserialize, Serialize};
use uavflow_model::{InfoBase, Radio};
pub use uavflow_protocols::Strategy;

use crate::error::TrackingError;

/// The logarithm of the information contribution, as written in mission files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Information {
    /// Natural logarithm, as the paper writes (infocon).
    #[default]
    Ln,
    /// Base-10 logarithm.
    Log10,
}

impl Information {
    /// The name used in mission files.
    pub fn name(self) -> &'static str {
        match self {
            Information::Ln => "ln",
            Information::Log10 => "log10",
        }
    }
}

impl ProcessNoise {
    /// The name used in mission files.
    pub fn name(self) -> &'static str {
        match self {
            ProcessNoise::Seeded => "seeded",
            ProcessNoise::Off => "off",
        }
    }
}

impl From<Information> for InfoBase {
    fn from(i: Information) -> InfoBase {
        match i {
            Information::Ln => InfoBase::Ln,
            Information::Log10 => InfoBase::Log10,
        }
    }
}

/// Whether the target's truth carries the process noise w_0 ~ N(0, Q_0) (model.md, point 13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProcessNoise {
    /// Drawn from the seeded generator (the default).
    #[default]
    Seeded,
    /// The truth moves by F_0 alone.
    Off,
}

/// A whole tracking mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackingConfig {
    /// Start positions of the UAVs, m \[(0, 100), (100, 0), (100, 100)\].
    pub uavs_m: Vec<[f64; 2]>,
    /// Base-station position, m \[(0, 0)\]; ignored when `bases_m` is given, which must then
    /// leave it at its default (a mission file must not write it at all: `uavflow simulate`
    /// refuses a file that gives both).
    pub base_m: [f64; 2],
    /// The base stations as a list, m (exclusive with `base_m`; at least one): every stream
    /// ends at some base, and the snapshots of the run write `bases`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bases_m: Option<Vec<[f64; 2]>>,
    /// Initial energy e_i(0) of every UAV, J \[10\]; absent: no battery limit.
    pub battery_j: Option<f64>,
    /// Number of decision intervals flown at most \[60\]; the run stops earlier when an interval
    /// cannot be flown (a battery, an infeasible interval).
    pub intervals: usize,
    /// Who routes, and how the UAVs move \["optimal"\]: the optimiser (routing and motion), or
    /// a protocol ([`Strategy`]) whose UAVs fly the pursuit rule ([`crate::pursuit`]).
    pub strategy: Strategy,
    /// Cluster-head probability p of `leach` and `leach-c`, in (0, 1]; absent: 1/n.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_probability: Option<f64>,
    /// The target's start state (x, y, v_x, v_y), m and m/s \[(20, 20, 10, 15)\].
    pub target_start: [f64; 4],
    /// Diagonal of the process-noise covariance Q_0 (m^2, m^2, (m/s)^2, (m/s)^2)
    /// \[(2, 2, 0.04, 0.04)\].
    pub process_noise_diag: [f64; 4],
    /// Whether the truth carries the process noise \["seeded"\].
    pub process_noise: ProcessNoise,
    /// Sensing range r_s of (srange), m \[200\].
    pub sensing_range_m: f64,
    /// Noise coefficient K of R_i = K d^beta I \[1e-6\].
    pub noise_coeff: f64,
    /// Distance exponent of R_i = K d^beta I \[2, the paper's beta\].
    pub noise_exponent: f64,
    /// The logarithm of the information contribution \["ln"\].
    pub information: Information,
    /// Minimum information contribution pi_min of (infocon) \[6\].
    pub min_info: f64,
    /// Speed range \[v_min, v_max\] of (yawcons), m/s \[(10, 30)\].
    pub speed_mps: [f64; 2],
    /// Safety distance r_safe of (colcons), m \[50\].
    pub safety_m: f64,
    /// Communication range r_c of (colcons), m \[500\].
    pub comm_range_m: f64,
    /// Aggregation ratio gamma of the target's data type \[0.7\].
    pub gamma: f64,
    /// Sensing rate lambda_bar, packets per interval \[5\].
    pub sensing_rate_packets: f64,
    /// Radio and energy constants: L = 1024 bit, B = 7 kbit/s, h = 1 s and the paper's energies;
    /// a field left out of the table keeps the paper's tracking value.
    #[serde(deserialize_with = "paper_radio_with")]
    pub radio: Radio,
}

impl Default for TrackingConfig {
    fn default() -> TrackingConfig {
        TrackingConfig {
            uavs_m: vec![[0.0, 100.0], [100.0, 0.0], [100.0, 100.0]],
            base_m: [0.0, 0.0],
            bases_m: None,
            battery_j: Some(10.0),
            intervals: 60,
            strategy: Strategy::Optimal,
            head_probability: None,
            target_start: [20.0, 20.0, 10.0, 15.0],
            process_noise_diag: [2.0, 2.0, 0.04, 0.04],
            process_noise: ProcessNoise::Seeded,
            sensing_range_m: 200.0,
            noise_coeff: 1e-6,
            noise_exponent: 2.0,
            information: Information::Ln,
            min_info: 6.0,
            speed_mps: [10.0, 30.0],
            safety_m: 50.0,
            comm_range_m: 500.0,
            gamma: 0.7,
            sensing_rate_packets: 5.0,
            radio: Radio::PAPER_TRACKING,
        }
    }
}

/// The radio table of a mission file: every field optional.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RadioTable {
    packet_bits: Option<f64>,
    bandwidth_bps: Option<f64>,
    interval_s: Option<f64>,
    sense_j_per_bit: Option<f64>,
    process_j_per_bit: Option<f64>,
    receive_j_per_bit: Option<f64>,
    transmit_j_per_bit: Option<f64>,
    amplifier_j_per_bit_m_beta: Option<f64>,
    path_loss_exponent: Option<f64>,
    bandwidth_scope: Option<uavflow_model::BandwidthScope>,
}

/// The paper's tracking radio ([`Radio::PAPER_TRACKING`]) with the fields the table gives.
fn paper_radio_with<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Radio, D::Error> {
    let t = RadioTable::deserialize(d)?;
    let p = Radio::PAPER_TRACKING;
    Ok(Radio {
        packet_bits: t.packet_bits.unwrap_or(p.packet_bits),
        bandwidth_bps: t.bandwidth_bps.unwrap_or(p.bandwidth_bps),
        interval_s: t.interval_s.unwrap_or(p.interval_s),
        sense_j_per_bit: t.sense_j_per_bit.unwrap_or(p.sense_j_per_bit),
        process_j_per_bit: t.process_j_per_bit.unwrap_or(p.process_j_per_bit),
        receive_j_per_bit: t.receive_j_per_bit.unwrap_or(p.receive_j_per_bit),
        transmit_j_per_bit: t.transmit_j_per_bit.unwrap_or(p.transmit_j_per_bit),
        amplifier_j_per_bit_m_beta: t
            .amplifier_j_per_bit_m_beta
            .unwrap_or(p.amplifier_j_per_bit_m_beta),
        path_loss_exponent: t.path_loss_exponent.unwrap_or(p.path_loss_exponent),
        bandwidth_scope: t.bandwidth_scope.unwrap_or(p.bandwidth_scope),
    })
}

impl TrackingConfig {
    /// The mission's base stations, m: `bases_m`, or `base_m` alone.
    pub fn base_positions(&self) -> Vec<[f64; 2]> {
        self.bases_m.clone().unwrap_or_else(|| vec![self.base_m])
    }
}

fn invalid(field: &str, problem: impl Into<String>) -> TrackingError {
    TrackingError::Config {
        field: field.to_string(),
        problem: problem.into(),
    }
}

fn positive(field: &str, v: f64) -> Result<(), TrackingError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be a finite number above 0, got {v}"),
        ))
    }
}

impl TrackingConfig {
    /// Checks the values the interval's own validation does not see; the error names the field
    /// (the rest, such as the radio, is checked with the first interval and named there).
    pub fn validate(&self) -> Result<(), TrackingError> {
        if let Some(p) = self.head_probability {
            uavflow_protocols::leach::check_head_probability(p)
                .map_err(|e| invalid("head_probability", e.to_string()))?;
        }
        if self.uavs_m.is_empty() {
            return Err(invalid("uavs_m", "give at least one UAV position"));
        }
        for (i, p) in self.uavs_m.iter().enumerate() {
            if !p.iter().all(|c| c.is_finite()) {
                return Err(invalid(
                    &format!("uavs_m[{i}]"),
                    "must be finite numbers, m",
                ));
            }
        }
        if let Some(bases) = &self.bases_m {
            if self.base_m != TrackingConfig::default().base_m {
                return Err(invalid(
                    "bases_m",
                    "both `base_m` and `bases_m` are given: keep exactly one",
                ));
            }
            if bases.is_empty() {
                return Err(invalid(
                    "bases_m",
                    "the list is empty: give at least one base station, such as [[0.0, 0.0]]",
                ));
            }
            for (k, b) in bases.iter().enumerate() {
                if !b.iter().all(|c| c.is_finite()) {
                    return Err(invalid(
                        &format!("bases_m[{k}]"),
                        "must be finite numbers, m",
                    ));
                }
            }
        }
        if self.intervals == 0 {
            return Err(invalid("intervals", "must be at least 1 interval"));
        }
        if let Some(b) = self.battery_j {
            if !(b.is_finite() && b >= 0.0) {
                return Err(invalid(
                    "battery_j",
                    format!("must be 0 J or more, got {b}"),
                ));
            }
        }
        if !self.target_start.iter().all(|c| c.is_finite()) {
            return Err(invalid(
                "target_start",
                "must be finite numbers (m, m, m/s, m/s)",
            ));
        }
        for (k, q) in self.process_noise_diag.iter().enumerate() {
            if !(q.is_finite() && *q >= 0.0) {
                return Err(invalid(
                    &format!("process_noise_diag[{k}]"),
                    format!("must be a variance of 0 or more, got {q}"),
                ));
            }
        }
        positive("sensing_range_m", self.sensing_range_m)?;
        positive("noise_coeff", self.noise_coeff)?;
        if !(self.noise_exponent.is_finite() && self.noise_exponent >= 0.0) {
            return Err(invalid("noise_exponent", "must be 0 or more"));
        }
        if !self.min_info.is_finite() {
            return Err(invalid("min_info", "must be a finite number"));
        }
        let [lo, hi] = self.speed_mps;
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi) {
            return Err(invalid(
                "speed_mps",
                format!("must be [v_min, v_max] with 0 <= v_min <= v_max, m/s; got [{lo}, {hi}]"),
            ));
        }
        if !(self.safety_m.is_finite() && self.safety_m >= 0.0) {
            return Err(invalid("safety_m", "must be 0 m or more"));
        }
        if !(self.comm_range_m.is_finite() && self.comm_range_m > self.safety_m) {
            return Err(invalid(
                "comm_range_m",
                format!(
                    "must be above the safety distance {} m, got {}",
                    self.safety_m, self.comm_range_m
                ),
            ));
        }
        if !(0.0..=1.0).contains(&self.gamma) {
            return Err(invalid(
                "gamma",
                format!("must be in [0, 1], got {}", self.gamma),
            ));
        }
        positive("sensing_rate_packets", self.sensing_rate_packets)
    }
}
