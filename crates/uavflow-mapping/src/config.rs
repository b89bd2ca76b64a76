//! The mapping mission's configuration, with the paper's simulation setting (section "Area
//! mapping", "Simulation Setting") as the documented default of every field, and its validation.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};
use uavflow_model::{DataType, Problem, Sensing, Uav};
pub use uavflow_protocols::Strategy;

use crate::error::MappingError;
use crate::radio::RadioConfig;

/// The surveyed rectangle [0, T] x [0, W], m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Region {
    /// Length T along x, m (paper 3000); the lanes are spaced along this side.
    pub length_m: f64,
    /// Width W along y, m (paper 3000); every lane runs along this side.
    pub width_m: f64,
}

impl Default for Region {
    fn default() -> Self {
        Region {
            length_m: 3000.0,
            width_m: 3000.0,
        }
    }
}

/// How the data types c_0iz of an interval are determined (model.md, point 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TypeRule {
    /// The paper's simulations: the chain case (UAV i shares one type with UAV i-1 and one
    /// with UAV i+1) for zeta < 0.75, one type sensed by all for zeta >= 0.75.
    #[default]
    PaperStipulated,
    /// The paper's examples: UAVs closer than 2 r_s overlap, each maximal clique of the
    /// overlap graph is one type, and a UAV senses every type of its cliques.
    OverlapCliques,
}

/// How the aggregation ratio gamma follows from the overlap factor zeta (model.md, point 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum GammaRule {
    /// gamma = zeta, as the paper writes it.
    #[default]
    EqualsZeta,
    /// gamma = 1 - zeta: the paper's results treat a larger zeta as more overlap and more
    /// reduction, which needs gamma to fall as zeta grows.
    OneMinusZeta,
}

impl TypeRule {
    /// The rule's name as written in a configuration file (`paper_stipulated`, ...).
    pub fn name(self) -> &'static str {
        match self {
            TypeRule::PaperStipulated => "paper_stipulated",
            TypeRule::OverlapCliques => "overlap_cliques",
        }
    }
}

impl GammaRule {
    /// The rule's name as written in a configuration file (`equals_zeta`, ...).
    pub fn name(self) -> &'static str {
        match self {
            GammaRule::EqualsZeta => "equals_zeta",
            GammaRule::OneMinusZeta => "one_minus_zeta",
        }
    }

    /// The aggregation ratio gamma for overlap factor `zeta` (dimensionless).
    pub fn gamma(self, zeta: f64) -> f64 {
        match self {
            GammaRule::EqualsZeta => zeta,
            GammaRule::OneMinusZeta => 1.0 - zeta,
        }
    }
}

/// Vector-field guidance and kinematics (see [`crate::guidance`] for the field).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GuidanceConfig {
    /// Transition boundary tau, m (paper 20): at this cross-track distance the field meets the
    /// line at the entry angle.
    pub transition_m: f64,
    /// Entry angle chi, rad (paper pi/3): the field's angle to the line at distance tau.
    pub entry_angle_rad: f64,
    /// Approach angle chi_inf far from the line, rad (pi/2: fly straight at the line).
    pub approach_angle_rad: f64,
    /// Turn-rate limit |psi_dot| <= omega_max, rad/s (1.0: a 10 m turn radius at 10 m/s, a
    /// bank angle of atan(10 * 1.0 / 9.81) = 45.5 degrees).
    pub max_turn_rate_rad_s: f64,
    /// Sliding-mode gain kappa of the heading command, rad/s (0.5).
    pub sliding_gain_rad_s: f64,
    /// Boundary layer epsilon of the sliding-mode term, rad (0.2).
    pub boundary_layer_rad: f64,
    /// Largest integration step of the unicycle kinematics, s (0.05); the step used is the
    /// largest one not above it that divides h.
    pub step_s: f64,
}

impl Default for GuidanceConfig {
    fn default() -> Self {
        GuidanceConfig {
            transition_m: 20.0,
            entry_angle_rad: PI / 3.0,
            approach_angle_rad: PI / 2.0,
            max_turn_rate_rad_s: 1.0,
            sliding_gain_rad_s: 0.5,
            boundary_layer_rad: 0.2,
            step_s: 0.05,
        }
    }
}

/// Everything that defines a mapping mission; `Default` is the paper's setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MappingConfig {
    /// Number of UAVs n (paper 3).
    pub uavs: usize,
    /// The surveyed region (paper 3000 m x 3000 m).
    pub region: Region,
    /// Base-station position, m (paper (1500, 1500), the middle of the region); ignored when
    /// `bases_m` is given, which must then leave it at its default (a mission file must not
    /// write it at all: `uavflow simulate` refuses a file that gives both).
    pub base_m: [f64; 2],
    /// Several base stations, m (exclusive with `base_m`; at least one): every stream ends at
    /// some base, and the snapshots of the run list them as `bases`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bases_m: Option<Vec<[f64; 2]>>,
    /// Sensing range r_s, m (paper 100).
    pub sensing_range_m: f64,
    /// Overlap factor zeta in (0, 1] (paper 0.5 for the bandwidth runs); lanes are
    /// 2 zeta r_s apart.
    pub overlap_factor: f64,
    /// Constant speed V_i, m/s (paper 10).
    pub speed_m_s: f64,
    /// Packets each sensor produces per type and interval, lambda_bar (paper 5).
    pub sensing_rate_packets: f64,
    /// How the data types are determined.
    pub data_types: TypeRule,
    /// How gamma follows from zeta.
    pub gamma: GammaRule,
    /// Initial energy e_i(0) of every UAV, J; absent: no battery limit (the paper gives none
    /// for mapping).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub battery_j: Option<f64>,
    /// Who routes \["optimal"\]: the optimiser, or a protocol ([`Strategy`]).
    pub strategy: Strategy,
    /// Cluster-head probability p of `leach` and `leach-c`, in (0, 1]; absent: 1/n.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_probability: Option<f64>,
    /// Guidance and kinematics.
    pub guidance: GuidanceConfig,
    /// Radio and energy constants, SI units (paper: [`crate::PAPER_RADIO`]).
    pub radio: RadioConfig,
}

impl Default for MappingConfig {
    fn default() -> Self {
        MappingConfig {
            uavs: 3,
            region: Region::default(),
            base_m: [1500.0, 1500.0],
            bases_m: None,
            sensing_range_m: 100.0,
            overlap_factor: 0.5,
            speed_m_s: 10.0,
            sensing_rate_packets: 5.0,
            data_types: TypeRule::default(),
            gamma: GammaRule::default(),
            battery_j: None,
            strategy: Strategy::Optimal,
            head_probability: None,
            guidance: GuidanceConfig::default(),
            radio: RadioConfig::default(),
        }
    }
}

/// Most UAVs a mission may have (the overlap graph uses 64-bit sets).
pub const MAX_UAVS: usize = 64;

/// Most lanes a mission may have (guards against a tiny zeta r_s).
pub const MAX_LANES: usize = 100_000;

/// Longest straight-line flight of one UAV a mission may need, s (about 11.6 days).
pub const MAX_FLIGHT_S: f64 = 1e6;

fn positive(field: &str, v: f64, unit: &str) -> Result<(), MappingError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(MappingError::invalid(
            field,
            format!("must be a finite number greater than zero ({unit}), got {v}"),
        ))
    }
}

impl MappingConfig {
    /// The aggregation ratio gamma of every data type (dimensionless).
    pub fn gamma_value(&self) -> f64 {
        self.gamma.gamma(self.overlap_factor)
    }

    /// Checks every field; the error names the first offending one.
    pub fn validate(&self) -> Result<(), MappingError> {
        if let Some(p) = self.head_probability {
            uavflow_protocols::leach::check_head_probability(p)
                .map_err(|e| MappingError::invalid("head_probability", e.to_string()))?;
        }
        if !(1..=MAX_UAVS).contains(&self.uavs) {
            return Err(MappingError::invalid(
                "uavs",
                format!("must be between 1 and {MAX_UAVS} UAVs, got {}", self.uavs),
            ));
        }
        positive("region.length_m", self.region.length_m, "m")?;
        positive("region.width_m", self.region.width_m, "m")?;
        for (k, v) in self.base_m.iter().enumerate() {
            if !v.is_finite() {
                return Err(MappingError::invalid(
                    format!("base_m[{k}]"),
                    format!("must be a finite coordinate (m), got {v}"),
                ));
            }
        }
        if let Some(bases) = &self.bases_m {
            if self.base_m != MappingConfig::default().base_m {
                return Err(MappingError::invalid(
                    "bases_m",
                    "both `base_m` and `bases_m` are given: keep exactly one",
                ));
            }
            if bases.is_empty() {
                return Err(MappingError::invalid(
                    "bases_m",
                    "the list is empty: give at least one base station, such as [[1500.0, 1500.0]]",
                ));
            }
            for (k, b) in bases.iter().enumerate() {
                for (c, v) in b.iter().enumerate() {
                    if !v.is_finite() {
                        return Err(MappingError::invalid(
                            format!("bases_m[{k}][{c}]"),
                            format!("must be a finite coordinate (m), got {v}"),
                        ));
                    }
                }
            }
        }
        positive("sensing_range_m", self.sensing_range_m, "m")?;
        let zeta = self.overlap_factor;
        if !(zeta.is_finite() && zeta > 0.0 && zeta <= 1.0) {
            return Err(MappingError::invalid(
                "overlap_factor",
                format!("the overlap factor zeta must lie in (0, 1], got {zeta}"),
            ));
        }
        positive("speed_m_s", self.speed_m_s, "m/s")?;
        positive(
            "sensing_rate_packets",
            self.sensing_rate_packets,
            "packets per interval",
        )?;
        if let Some(b) = self.battery_j {
            if !(b.is_finite() && b >= 0.0) {
                return Err(MappingError::invalid(
                    "battery_j",
                    format!("must be a finite energy of zero or more (J), got {b}"),
                ));
            }
        }
        self.validate_guidance()?;
        self.validate_radio()?;
        let lanes = crate::lanes::lane_count(self.region.length_m, self.lane_spacing_m());
        if lanes > MAX_LANES {
            return Err(MappingError::invalid(
                "overlap_factor",
                format!(
                    "gives {lanes} lanes of {} m spacing over {} m; at most {MAX_LANES} are \
                     allowed (raise zeta or sensing_range_m)",
                    self.lane_spacing_m(),
                    self.region.length_m
                ),
            ));
        }
        let lanes_per_uav = lanes.div_ceil(self.uavs) as f64;
        let flight_s = lanes_per_uav
            * (self.region.width_m + self.uavs as f64 * self.lane_spacing_m())
            / self.speed_m_s;
        if flight_s > MAX_FLIGHT_S {
            return Err(MappingError::invalid(
                "region",
                format!(
                    "a UAV would fly {lanes_per_uav} lanes of {} m, about {flight_s:.3e} s; at \
                     most {MAX_FLIGHT_S:e} s are allowed (shrink the region or add UAVs)",
                    self.region.width_m
                ),
            ));
        }
        Ok(())
    }

    /// Lane spacing 2 zeta r_s, m (model.md, point 8).
    pub fn lane_spacing_m(&self) -> f64 {
        2.0 * self.overlap_factor * self.sensing_range_m
    }

    fn validate_guidance(&self) -> Result<(), MappingError> {
        let g = &self.guidance;
        positive("guidance.transition_m", g.transition_m, "m")?;
        if !(g.approach_angle_rad.is_finite()
            && g.approach_angle_rad > 0.0
            && g.approach_angle_rad <= PI / 2.0)
        {
            return Err(MappingError::invalid(
                "guidance.approach_angle_rad",
                format!(
                    "the approach angle chi_inf must lie in (0, pi/2] rad, got {}",
                    g.approach_angle_rad
                ),
            ));
        }
        if !(g.entry_angle_rad.is_finite()
            && g.entry_angle_rad > 0.0
            && g.entry_angle_rad < g.approach_angle_rad)
        {
            return Err(MappingError::invalid(
                "guidance.entry_angle_rad",
                format!(
                    "the entry angle chi must lie in (0, chi_inf) = (0, {}) rad, got {}",
                    g.approach_angle_rad, g.entry_angle_rad
                ),
            ));
        }
        positive(
            "guidance.max_turn_rate_rad_s",
            g.max_turn_rate_rad_s,
            "rad/s",
        )?;
        positive("guidance.sliding_gain_rad_s", g.sliding_gain_rad_s, "rad/s")?;
        positive("guidance.boundary_layer_rad", g.boundary_layer_rad, "rad")?;
        positive("guidance.step_s", g.step_s, "s")?;
        if g.step_s > self.radio.interval_s {
            return Err(MappingError::invalid(
                "guidance.step_s",
                format!(
                    "the integration step must not exceed the decision interval h = {} s, got {}",
                    self.radio.interval_s, g.step_s
                ),
            ));
        }
        if self.radio.interval_s / g.step_s > 1e6 {
            return Err(MappingError::invalid(
                "guidance.step_s",
                format!(
                    "gives more than a million steps per interval of {} s, got {}",
                    self.radio.interval_s, g.step_s
                ),
            ));
        }
        Ok(())
    }

    /// The base stations of the mission, m: `bases_m`, or the one `base_m`.
    pub fn base_positions(&self) -> Vec<[f64; 2]> {
        self.bases_m.clone().unwrap_or_else(|| vec![self.base_m])
    }

    /// The interval problem of these parts at the mission's bases (a `bases` list when the
    /// configuration gives `bases_m`).
    pub fn problem(
        &self,
        uavs: Vec<Uav>,
        data_types: Vec<DataType>,
        sensing: Sensing,
    ) -> Result<Problem, uavflow_model::SnapshotError> {
        let radio = self.radio.into();
        match &self.bases_m {
            Some(bases) => Problem::new_with_bases(uavs, bases.clone(), data_types, sensing, radio),
            None => Problem::new(uavs, self.base_m, data_types, sensing, radio),
        }
    }

    /// The radio is validated by the model itself, on a one-UAV interval, so that its rules
    /// live in one place; the field names are the model's (`radio.bandwidth_bps`, ...).
    fn validate_radio(&self) -> Result<(), MappingError> {
        Problem::new(
            vec![Uav {
                position: self.base_m,
                battery_j: None,
                energy_weight: 1.0,
            }],
            self.base_m,
            vec![DataType {
                gamma: self.gamma_value(),
                sensing_rate: self.sensing_rate_packets,
            }],
            Sensing::Fixed(vec![vec![0]]),
            self.radio.into(),
        )
        .map(|_| ())
        .map_err(|e| MappingError::invalid(e.field().to_string(), problem_text(&e)))
    }
}

/// The message of a model error without its `field ...:` prefix.
fn problem_text(e: &uavflow_model::SnapshotError) -> String {
    match e {
        uavflow_model::SnapshotError::Invalid { problem, .. } => problem.clone(),
        uavflow_model::SnapshotError::Parse { message, .. } => message.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_papers_setting_and_valid() {
        let c = MappingConfig::default();
        c.validate().unwrap();
        assert_eq!(c.radio.packet_bits, 921_600.0);
        assert_eq!(c.lane_spacing_m(), 100.0);
        assert_eq!(c.gamma_value(), 0.5);
    }

    #[test]
    fn bad_values_name_their_field() {
        type Change = fn(&mut MappingConfig);
        let cases: Vec<(&str, Change)> = vec![
            ("uavs", |c| c.uavs = 0),
            ("overlap_factor", |c| c.overlap_factor = 0.0),
            ("overlap_factor", |c| c.overlap_factor = 1.5),
            ("region.width_m", |c| c.region.width_m = f64::NAN),
            ("base_m[1]", |c| c.base_m[1] = f64::INFINITY),
            ("bases_m", |c| c.bases_m = Some(Vec::new())),
            ("bases_m", |c| {
                c.base_m = [0.0, 0.0];
                c.bases_m = Some(vec![[1.0, 1.0]]);
            }),
            ("bases_m[1][0]", |c| {
                c.bases_m = Some(vec![[1.0, 1.0], [f64::NAN, 0.0]])
            }),
            ("battery_j", |c| c.battery_j = Some(-1.0)),
            ("guidance.entry_angle_rad", |c| {
                c.guidance.entry_angle_rad = 2.0
            }),
            ("guidance.step_s", |c| c.guidance.step_s = 6.0),
            ("radio.bandwidth_bps", |c| c.radio.bandwidth_bps = 0.0),
            ("overlap_factor", |c| {
                c.overlap_factor = 1e-6;
                c.sensing_range_m = 1e-3;
            }),
        ];
        for (field, change) in cases {
            let mut c = MappingConfig::default();
            change(&mut c);
            let err = c.validate().unwrap_err();
            assert_eq!(err.field(), Some(field), "{err}");
        }
    }

    #[test]
    fn rule_names_are_their_serde_names() {
        for r in [TypeRule::PaperStipulated, TypeRule::OverlapCliques] {
            let v: TypeRule = serde::Deserialize::deserialize(serde::de::value::StrDeserializer::<
                serde::de::value::Error,
            >::new(r.name()))
            .unwrap();
            assert_eq!(v, r);
        }
        for r in [GammaRule::EqualsZeta, GammaRule::OneMinusZeta] {
            let v: GammaRule =
                serde::Deserialize::deserialize(serde::de::value::StrDeserializer::<
                    serde::de::value::Error,
                >::new(r.name()))
                .unwrap();
            assert_eq!(v, r);
        }
    }

    #[test]
    fn gamma_readings() {
        assert_eq!(GammaRule::EqualsZeta.gamma(0.9), 0.9);
        assert!((GammaRule::OneMinusZeta.gamma(0.9) - 0.1).abs() < 1e-12);
    }
}
