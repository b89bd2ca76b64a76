//! The big-M values and variable bounds of the formulation, derived in one place.
//!
//! All flows are in packets per interval. With delivery required, each type's links form a
//! forest rooted at the base, and the flow a UAV sends or holds of type z never exceeds what the
//! sensors in its subtree sensed (gamma_z <= 1). Hence, with G_z the possible sensors of z
//! (`Problem::max_sensors`) and K = B h / L the packets one UAV may move per interval (bw):
//!
//! - link flow: lambda_ijz <= U_z = min(|G_z| lambda_bar_z, K) (the (c7) bound, tightened by (bw));
//! - data entering UAV i, T_iz = own_iz + sum_k lambda_kiz <= M_iz = min(|G_z| lambda_bar_z,
//!   own_max_iz + K), the big-M of the aggregator product w_iz = a_iz T_iz, where own_max_iz is
//!   lambda_bar_z if i may sense z and 0 otherwise.
//!
//! With the paper's literal constraints (cycles allowed) a cycle can hold more than was sensed:
//! there the bounds are U_z = min(|G_z| lambda_bar_z, K) per link, as (c7) states, and
//! M_iz = own_max_iz + min((n-1) U_z, K), since UAV i receives on at most n-1 links and (bw)
//! limits what it receives to K.

use uavflow_model::Problem;

/// Bounds of one data type at one UAV, packets per interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowBounds {
    /// Upper bound U_z on any link flow lambda_ijz of this type out of the UAV.
    pub link: f64,
    /// Upper bound M_iz on the data T_iz entering the UAV (own sensing included).
    pub entering: f64,
}

/// The bounds of data type `z` at UAV `i`; `literal` selects the paper's cycle-admitting model.
pub fn flow_bounds(problem: &Problem, i: usize, z: usize, literal: bool) -> FlowBounds {
    let t = problem.data_types()[z];
    let radio = problem.radio();
    let k = radio.capacity_bits() / radio.packet_bits;
    let sensed_total = problem.max_sensors(z) as f64 * t.sensing_rate;
    let own_max = if problem.may_sense(i, z) {
        t.sensing_rate
    } else {
        0.0
    };
    let link = sensed_total.min(k);
    let entering = if literal {
        own_max + ((problem.n().saturating_sub(1)) as f64 * link).min(k)
    } else {
        sensed_total.min(own_max + k)
    };
    FlowBounds { link, entering }
}
