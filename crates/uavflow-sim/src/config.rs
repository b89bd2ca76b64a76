//! The mission file of `uavflow simulate mapping`: run settings plus the mapping configuration,
//! as TOML or JSON, every field optional with the paper's setting as its default, unknown fields
//! rejected, and every error naming its field.

use std::path::Path;

use serde::{Deserialize, Serialize};
use uavflow_mapping::MappingConfig;
use uavflow_solvers::SolveOptions;

use crate::error::ConfigError;
use crate::runner::RunOptions;

/// Settings of the run itself (not of the mission).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunSettings {
    /// Seed handed to the application (mapping draws no random numbers).
    pub seed: u64,
    /// Stop after this many intervals; absent: run to the mission's end.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_intervals: Option<usize>,
    /// Wall-clock limit of each solve, s; absent: no limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solve_time_limit_s: Option<f64>,
}

/// A whole mapping mission file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct MappingRun {
    /// Run settings (`[run]`).
    pub run: RunSettings,
    /// The mission (`[mapping]`); defaults to the paper's setting.
    pub mapping: MappingConfig,
}

/// The parser's path and message; for a missing or repeated field the path ends in its name
/// rather than in its parent (for an unknown field the parser's path already does).
fn parse_error(path: String, message: String) -> ConfigError {
    let mut field = path;
    for prefix in ["missing field `", "duplicate field `"] {
        if let Some(rest) = message.strip_prefix(prefix) {
            if let Some(name) = rest.split('`').next() {
                field = if field == "." || field.is_empty() {
                    name.to_string()
                } else {
                    format!("{field}.{name}")
                };
            }
        }
    }
    ConfigError::Parse { field, message }
}

impl MappingRun {
    /// Parses TOML; unknown fields and wrong types are errors naming the field.
    pub fn from_toml(text: &str) -> Result<MappingRun, ConfigError> {
        let de = toml::Deserializer::parse(text).map_err(|e| ConfigError::Syntax {
            message: format!("invalid TOML: {}", e.to_string().trim_end()),
        })?;
        serde_path_to_error::deserialize(de).map_err(|e| {
            let message = e.inner().message().trim_end().to_string();
            parse_error(e.path().to_string(), message)
        })
    }

    /// Parses JSON; unknown fields and wrong types are errors naming the field.
    pub fn from_json(text: &str) -> Result<MappingRun, ConfigError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let run: MappingRun = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
            if e.inner().is_syntax() || e.inner().is_eof() {
                return ConfigError::Syntax {
                    message: format!("invalid JSON: {}", e.inner()),
                };
            }
            let message = e.inner().to_string();
            parse_error(e.path().to_string(), message)
        })?;
        de.end().map_err(|e| ConfigError::Syntax {
            message: format!("invalid JSON: unexpected content after the configuration: {e}"),
        })?;
        Ok(run)
    }

    /// Reads `path`: JSON when it ends in `.json`, TOML otherwise; validates the values.
    pub fn from_path(path: &Path) -> Result<MappingRun, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let run = if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            MappingRun::from_json(&text)?
        } else {
            MappingRun::from_toml(&text)?
        };
        run.validate()?;
        Ok(run)
    }

    /// Checks every value; the error names the field (`mapping.overlap_factor`, ...).
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.mapping.validate().map_err(|e| ConfigError::Invalid {
            field: format!("mapping.{}", e.field().unwrap_or("")),
            problem: match e {
                uavflow_mapping::MappingError::Invalid { problem, .. } => problem,
                other => other.to_string(),
            },
        })?;
        if self.run.max_intervals == Some(0) {
            return Err(ConfigError::Invalid {
                field: "run.max_intervals".into(),
                problem: "must be at least 1 interval (leave it out to run the whole mission)"
                    .into(),
            });
        }
        self.run_options().map(|_| ())
    }

    /// The runner's options: seed, interval limit, solve time limit.
    pub fn run_options(&self) -> Result<RunOptions, ConfigError> {
        let mut solve = SolveOptions::default();
        if let Some(s) = self.run.solve_time_limit_s {
            solve = solve
                .with_time_limit_s(s)
                .map_err(|e| ConfigError::Invalid {
                    field: "run.solve_time_limit_s".into(),
                    problem: match e {
                        uavflow_solvers::SolveError::InvalidOptions { problem, .. } => problem,
                        other => other.to_string(),
                    },
                })?;
        }
        Ok(RunOptions {
            seed: self.run.seed,
            max_intervals: self.run.max_intervals,
            solve,
        })
    }

    /// This configuration as a commented TOML file to edit: every field with its unit, paper
    /// symbol and the paper's value. Parsing it gives back exactly this configuration.
    pub fn to_documented_toml(&self) -> String {
        documented_toml(self)
    }
}

/// A float as TOML: Rust's shortest round-trip form, which always has a `.` or an exponent.
fn f(v: f64) -> String {
    format!("{v:?}")
}

fn optional(name: &str, v: Option<String>, example: &str) -> String {
    match v {
        Some(v) => format!("{name} = {v}"),
        None => format!("# {name} = {example}"),
    }
}

fn documented_toml(c: &MappingRun) -> String {
    let r = &c.run;
    let m = &c.mapping;
    let g = &m.guidance;
    let radio = &m.radio;
    format!(
        r#"# uavflow simulate mapping: a mission file. SI units throughout (m, s, rad, bit, bit/s, J).
# Every field may be left out; a missing field takes the paper's value (section "Area mapping",
# "Simulation Setting"), shown in brackets. The paper's communication range r_c = 500 m is not a
# parameter: the mapping problem has no range constraint and every UAV may reach every node.

[run]
# Seed handed to the application (mapping draws no random numbers).
seed = {seed}
# Stop after this many decision intervals; absent: fly the whole mission.
{max_intervals}
# Wall-clock limit of each solve, s; absent: no limit.
{time_limit}

[mapping]
# Number of UAVs n [3].
uavs = {uavs}
# Base-station position (x, y), m [(1500, 1500), the middle of the region].
base_m = [{bx}, {by}]
# Sensing range r_s, m [100].
sensing_range_m = {rs}
# Overlap factor zeta in (0, 1] [0.5]: lanes are 2 zeta r_s apart, N_l = ceil(T / (2 zeta r_s)) + 1.
overlap_factor = {zeta}
# Constant speed V_i, m/s [10].
speed_m_s = {speed}
# Packets each sensor produces per data type and interval, lambda_bar [5].
sensing_rate_packets = {rate}
# Data types c_0iz: "paper_stipulated" [the paper's simulations: the chain case for zeta < 0.75,
# one type sensed by all from 0.75 on] or "overlap_cliques" [the paper's examples: UAVs closer
# than 2 r_s overlap, each maximal clique of the overlap graph is one type].
data_types = "{types}"
# Aggregation ratio gamma: "equals_zeta" [gamma = zeta, as the paper writes it] or
# "one_minus_zeta" [gamma = 1 - zeta: more overlap (larger zeta in the paper's results), more
# reduction].
gamma = "{gamma}"
# Initial energy e_i(0) of every UAV, J; absent: no battery limit [the paper gives none].
{battery}

[mapping.region]
# Length T along x, m [3000]; lanes are spaced along this side, lane 1 at x = 0.
length_m = {t}
# Width W along y, m [3000]; every lane runs from y = 0 to y = W.
width_m = {w}

[mapping.guidance]
# Transition boundary tau, m [20]: the field meets the line at the entry angle at distance tau.
transition_m = {tau}
# Entry angle chi, rad [pi/3].
entry_angle_rad = {chi}
# Approach angle chi_inf far from the line, rad [pi/2: straight at the line].
approach_angle_rad = {chi_inf}
# Turn-rate limit omega_max, rad/s [1.0: a 10 m turn radius at 10 m/s, 45.5 degrees of bank].
max_turn_rate_rad_s = {omega}
# Sliding-mode gain kappa of the heading command, rad/s [0.5].
sliding_gain_rad_s = {kappa}
# Boundary layer epsilon of the sliding-mode term, rad [0.2].
boundary_layer_rad = {eps}
# Largest integration step of the kinematics, s [0.05]; the step used divides h.
step_s = {step}

[mapping.radio]
# Packet length L, bit/packet [1280 x 720 = 921600].
packet_bits = {l}
# Channel bandwidth B, bit/s [10 Mbit/s; the paper also runs 6 and 13 Mbit/s].
bandwidth_bps = {b}
# Decision interval h, s [5].
interval_s = {h}
# Sensing energy eps_s, J/bit [50 nJ/bit].
sense_j_per_bit = {es}
# Processing energy eps_p, J/bit [10 nJ/bit].
process_j_per_bit = {ep}
# Receiving energy eps_r, J/bit [135 nJ/bit].
receive_j_per_bit = {er}
# Distance-independent transmitting energy eps_t, J/bit [45 nJ/bit].
transmit_j_per_bit = {et}
# Amplifier energy eps_rf, J/bit/m^beta [0.1 nJ/bit/m^2].
amplifier_j_per_bit_m_beta = {erf}
# Path-loss exponent beta [2].
path_loss_exponent = {beta}
"#,
        seed = r.seed,
        max_intervals = optional(
            "max_intervals",
            r.max_intervals.map(|v| v.to_string()),
            "100"
        ),
        time_limit = optional("solve_time_limit_s", r.solve_time_limit_s.map(f), "10.0"),
        uavs = m.uavs,
        bx = f(m.base_m[0]),
        by = f(m.base_m[1]),
        rs = f(m.sensing_range_m),
        zeta = f(m.overlap_factor),
        speed = f(m.speed_m_s),
        rate = f(m.sensing_rate_packets),
        types = m.data_types.name(),
        gamma = m.gamma.name(),
        battery = optional("battery_j", m.battery_j.map(f), "5000.0"),
        t = f(m.region.length_m),
        w = f(m.region.width_m),
        tau = f(g.transition_m),
        chi = f(g.entry_angle_rad),
        chi_inf = f(g.approach_angle_rad),
        omega = f(g.max_turn_rate_rad_s),
        kappa = f(g.sliding_gain_rad_s),
        eps = f(g.boundary_layer_rad),
        step = f(g.step_s),
        l = f(radio.packet_bits),
        b = f(radio.bandwidth_bps),
        h = f(radio.interval_s),
        es = f(radio.sense_j_per_bit),
        ep = f(radio.process_j_per_bit),
        er = f(radio.receive_j_per_bit),
        et = f(radio.transmit_j_per_bit),
        erf = f(radio.amplifier_j_per_bit_m_beta),
        beta = f(radio.path_loss_exponent),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_mapping::{GammaRule, TypeRule};

    #[test]
    fn the_printed_default_parses_back_to_the_default() {
        let text = MappingRun::default().to_documented_toml();
        assert_eq!(MappingRun::from_toml(&text).unwrap(), MappingRun::default());
    }

    #[test]
    fn every_field_appears_in_the_printed_file() {
        let full = MappingRun {
            run: RunSettings {
                seed: 7,
                max_intervals: Some(3),
                solve_time_limit_s: Some(2.5),
            },
            mapping: MappingConfig {
                battery_j: Some(100.0),
                data_types: TypeRule::OverlapCliques,
                gamma: GammaRule::OneMinusZeta,
                ..MappingConfig::default()
            },
        };
        let text = full.to_documented_toml();
        assert_eq!(MappingRun::from_toml(&text).unwrap(), full);
        // The serde form has no field the printed file lacks.
        let printed: toml::Table = toml::from_str(&text).unwrap();
        let serialised: toml::Table = toml::from_str(&toml::to_string(&full).unwrap()).unwrap();
        assert_eq!(printed, serialised);
    }

    #[test]
    fn an_empty_file_is_the_papers_setting() {
        assert_eq!(MappingRun::from_toml("").unwrap(), MappingRun::default());
        assert_eq!(MappingRun::from_json("{}").unwrap(), MappingRun::default());
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            (
                "[mapping]\noverlap_factor = \"half\"\n",
                "mapping.overlap_factor",
            ),
            ("[mapping.guidance]\ntau = 20.0\n", "mapping.guidance.tau"),
            ("[run]\nseed = -1\n", "run.seed"),
            (
                "[mapping.radio]\nbandwidth_bps = true\n",
                "mapping.radio.bandwidth_bps",
            ),
        ];
        for (text, field) in cases {
            let err = MappingRun::from_toml(text).unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
        let err = MappingRun::from_json(r#"{"mapping": {"uavs": 2.5}}"#).unwrap_err();
        assert_eq!(err.field(), Some("mapping.uavs"), "{err}");
        let err = MappingRun::from_toml("[mapping\n").unwrap_err();
        assert!(err.to_string().starts_with("invalid TOML"), "{err}");
        let err = MappingRun::from_json("{\"run\": ").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
        let err = MappingRun::from_json("{} {}").unwrap_err();
        assert!(err.to_string().starts_with("invalid JSON"), "{err}");
    }

    #[test]
    fn out_of_range_values_name_the_field() {
        let cases = [
            (
                "[mapping]\noverlap_factor = 0.0\n",
                "mapping.overlap_factor",
            ),
            (
                "[mapping.radio]\nbandwidth_bps = -1.0\n",
                "mapping.radio.bandwidth_bps",
            ),
            ("[run]\nmax_intervals = 0\n", "run.max_intervals"),
            (
                "[run]\nsolve_time_limit_s = 0.0\n",
                "run.solve_time_limit_s",
            ),
            (
                "[mapping.guidance]\nentry_angle_rad = 2.0\n",
                "mapping.guidance.entry_angle_rad",
            ),
        ];
        for (text, field) in cases {
            let err = MappingRun::from_toml(text).unwrap().validate().unwrap_err();
            assert_eq!(err.field(), Some(field), "{text}: {err}");
        }
    }
}
