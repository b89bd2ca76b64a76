//! The `[tracking]` tables of a mission file as commented TOML: every field with its unit,
//! paper symbol and the paper's value.

use crate::config::TrackingConfig;

/// A float as TOML: Rust's shortest round-trip form, which always has a `.` or an exponent.
fn f(v: f64) -> String {
    format!("{v:?}")
}

/// A list of floats as TOML.
fn list(v: &[f64]) -> String {
    format!(
        "[{}]",
        v.iter().map(|x| f(*x)).collect::<Vec<_>>().join(", ")
    )
}

impl TrackingConfig {
    /// This configuration as the `[tracking]` tables of a mission file, commented; parsing them
    /// (with serde, under a `tracking` key) gives back exactly this configuration.
    pub fn to_documented_toml(&self) -> String {
        let c = self;
        let radio = uavflow_mission::file::radio_toml(
            "tracking.radio",
            &c.radio,
            &uavflow_model::Radio::PAPER_TRACKING,
            None,
            Some("7 kbit/s; the paper also runs 5, 6, 8, 10 and 20 kbit/s"),
        );
        let uavs = c
            .uavs_m
            .iter()
            .map(|p| list(p))
            .collect::<Vec<_>>()
            .join(", ");
        let battery = match c.battery_j {
            Some(b) => format!("battery_j = {}", f(b)),
            None => "# battery_j = 10.0".into(),
        };
        format!(
            r#"[tracking]
# Start positions of the UAVs (x, y), m [(0, 100), (100, 0), (100, 100)].
uavs_m = [{uavs}]
# Base-station position, m [(0, 0)]; or bases_m = [[x0, y0], [x1, y1], ...] (one or more
# stations, exactly one of the two fields; every stream ends at some base): the snapshots then
# list `bases`.
{base}
# Initial energy e_i(0) of every UAV, J [10]; absent: no battery limit.
{battery}
# Decision intervals flown at most [60]; the run stops earlier when an interval cannot be flown.
intervals = {intervals}
# Who routes ["optimal"]: "optimal" [the optimiser chooses sensors, routing and every UAV's
# motion]; "optimal-lifetime" [the same with energy weights w_i = e_i(0) / e_i(k), initial
# over remaining battery, so it spares the UAVs that run low]; or a protocol whose UAVs fly
# the pursuit rule, every UAV in sensing range sensing:
# "direct" [straight to the base], "mte" [cheapest multi-hop paths], "leach", "leach-c",
# "pegasis". A protocol's plan that breaks a constraint is replaced by "direct" (trace column
# `fallback`).
strategy = "{strategy}"
# Cluster-head probability p of "leach" and "leach-c", in (0, 1] [absent: 1/n].
{head_probability}
# The target's start state (x, y, v_x, v_y), m and m/s [(20, 20, 10, 15)].
target_start = {start}
# Diagonal of the process-noise covariance Q_0 [(2, 2, 0.04, 0.04)], m^2 and (m/s)^2.
process_noise_diag = {q0}
# "seeded" [the truth carries w_0 ~ N(0, Q_0), drawn with run.seed] or "off" [F_0 alone].
process_noise = "{noise}"
# Sensing range r_s of (srange), m [200].
sensing_range_m = {rs}
# Noise coefficient K of R_i = K d^beta I [1e-6].
noise_coeff = {k}
# Distance exponent of R_i [2, the paper's beta].
noise_exponent = {kexp}
# Logarithm of the information contribution pi_i = tr(H^T log(R_i^-1) H): "ln" [the paper] or
# "log10".
information = "{info}"
# Minimum information contribution pi_min of (infocon) [6].
min_info = {min_info}
# Speed range [v_min, v_max] of (yawcons), m/s [(10, 30)].
speed_mps = {speed}
# Safety distance r_safe of (colcons), m [50].
safety_m = {safe}
# Communication range r_c of (colcons), m [500].
comm_range_m = {rc}
# Aggregation ratio gamma [0.7].
gamma = {gamma}
# Sensing rate lambda_bar, packets per interval [5].
sensing_rate_packets = {rate}

{radio}"#,
            base = match &c.bases_m {
                None => format!("base_m = {}", list(&c.base_m)),
                Some(b) => format!(
                    "bases_m = [{}]",
                    b.iter().map(|p| list(p)).collect::<Vec<_>>().join(", ")
                ),
            },
            intervals = c.intervals,
            strategy = c.strategy.name(),
            head_probability = match c.head_probability {
                Some(p) => format!("head_probability = {}", f(p)),
                None => "# head_probability = 0.5".into(),
            },
            start = list(&c.target_start),
            q0 = list(&c.process_noise_diag),
            noise = c.process_noise.name(),
            rs = f(c.sensing_range_m),
            k = f(c.noise_coeff),
            kexp = f(c.noise_exponent),
            info = c.information.name(),
            min_info = f(c.min_info),
            speed = list(&c.speed_mps),
            safe = f(c.safety_m),
            rc = f(c.comm_range_m),
            gamma = f(c.gamma),
            rate = f(c.sensing_rate_packets),
        )
    }
}
