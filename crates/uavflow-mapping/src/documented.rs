//! The `[mapping]` tables of a mission file as commented TOML: every field with its unit,
//! paper symbol and the paper's value.

use crate::config::MappingConfig;

/// A float as TOML: Rust's shortest round-trip form, which always has a `.` or an exponent.
fn f(v: f64) -> String {
    format!("{v:?}")
}

/// `name = value` when set, otherwise the commented example `# name = example`.
fn optional(name: &str, v: Option<String>, example: &str) -> String {
    match v {
        Some(v) => format!("{name} = {v}"),
        None => format!("# {name} = {example}"),
    }
}

impl MappingConfig {
    /// This configuration as the `[mapping]` tables of a mission file, commented; parsing them
    /// (with serde, under a `mapping` key) gives back exactly this configuration.
    pub fn to_documented_toml(&self) -> String {
        let m = self;
        let g = &m.guidance;
        let radio = uavflow_mission::file::radio_toml(
            "mapping.radio",
            &m.radio.into(),
            &crate::PAPER_RADIO,
            Some("1280 x 720 = 921600"),
            Some("10 Mbit/s; the paper also runs 6 and 13 Mbit/s"),
        );
        format!(
            r#"[mapping]
# Number of UAVs n [3].
uavs = {uavs}
# Base-station position (x, y), m [(1500, 1500), the middle of the region]; or several
# stations, bases_m = [[x0, y0], [x1, y1], ...] (exactly one of base_m and bases_m).
{base}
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
# Who routes ["optimal"]: "optimal" [the optimiser's proven least-energy plan],
# "optimal-lifetime" [the optimiser with energy weights w_i = e_i(0) / e_i(k), initial over
# remaining battery: it spares the UAVs that run low; 1 without a battery], or a protocol:
# "direct" [every sensor straight to the base], "mte" [cheapest multi-hop paths], "leach",
# "leach-c", "pegasis". A protocol's plan that breaks a constraint is replaced by "direct"
# (trace column `fallback`).
strategy = "{strategy}"
# Cluster-head probability p of "leach" and "leach-c", in (0, 1] [absent: 1/n].
{head_probability}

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

{radio}"#,
            uavs = m.uavs,
            base = match &m.bases_m {
                None => format!("base_m = [{}, {}]", f(m.base_m[0]), f(m.base_m[1])),
                Some(bases) => format!(
                    "bases_m = [{}]",
                    bases
                        .iter()
                        .map(|b| format!("[{}, {}]", f(b[0]), f(b[1])))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            },
            rs = f(m.sensing_range_m),
            zeta = f(m.overlap_factor),
            speed = f(m.speed_m_s),
            rate = f(m.sensing_rate_packets),
            types = m.data_types.name(),
            gamma = m.gamma.name(),
            battery = optional("battery_j", m.battery_j.map(f), "5000.0"),
            strategy = m.strategy.name(),
            head_probability = optional("head_probability", m.head_probability.map(f), "0.5"),
            t = f(m.region.length_m),
            w = f(m.region.width_m),
            tau = f(g.transition_m),
            chi = f(g.entry_angle_rad),
            chi_inf = f(g.approach_angle_rad),
            omega = f(g.max_turn_rate_rad_s),
            kappa = f(g.sliding_gain_rad_s),
            eps = f(g.boundary_layer_rad),
            step = f(g.step_s),
        )
    }
}
