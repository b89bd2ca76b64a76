//! Per-problem constants in the form the search uses: energies per packet, transmit costs per
//! packet, and the (bw) and battery limits with half the checker's tolerance.

use uavflow_model::{Problem, REL_TOL};

/// Parent code of a UAV without an outgoing link (codes `0..n` are UAVs, `n` is the base).
pub(super) const NO_LINK: u8 = u8::MAX;

/// Half of the checker's slack above `limit` (`REL_TOL * max(1, |limit|)`): the search accepts
/// a little less than the checker, so rounding never makes it return a plan the checker rejects.
pub(super) fn search_limit(limit: f64) -> f64 {
    limit + 0.5 * REL_TOL * limit.abs().max(1.0)
}

/// Per-packet energies, transmit costs and limits of one problem.
#[derive(Debug, Clone)]
pub(super) struct Costs {
    /// Number of UAVs n.
    pub n: usize,
    /// Packet length L, bit.
    pub packet_bits: f64,
    /// eps_s * L, J per sensed packet.
    pub sense_pp: f64,
    /// eps_p * L, J per processed packet.
    pub process_pp: f64,
    /// eps_r * L, J per received packet.
    pub receive_pp: f64,
    /// Row-major n x (n+1): (eps_t + eps_rf d^beta) * L, J per sent packet; column n is the base.
    pub tx_pp: Vec<f64>,
    /// B*h plus half the checker's tolerance, bit: the (bw) limit the search applies.
    pub capacity_limit: f64,
    /// B*h, bit (for messages).
    pub capacity_bits: f64,
    /// Battery e_i plus half the checker's tolerance, J (infinite when the UAV has no limit).
    pub battery_limit: Vec<f64>,
}

impl Costs {
    /// Precomputes the constants of `problem` exactly as the checker multiplies them.
    pub fn new(problem: &Problem) -> Costs {
        let n = problem.n();
        let radio = problem.radio();
        let l = radio.packet_bits;
        let mut tx_pp = Vec::with_capacity(n * (n + 1));
        for i in 0..n {
            tx_pp.extend(problem.tx_row(i).iter().map(|&c| c * l));
        }
        Costs {
            n,
            packet_bits: l,
            sense_pp: radio.sense_j_per_bit * l,
            process_pp: radio.process_j_per_bit * l,
            receive_pp: radio.receive_j_per_bit * l,
            tx_pp,
            capacity_limit: search_limit(radio.capacity_bits()),
            capacity_bits: radio.capacity_bits(),
            battery_limit: problem
                .uavs()
                .iter()
                .map(|u| u.battery_j.map_or(f64::INFINITY, search_limit))
                .collect(),
        }
    }

    /// Transmit cost from UAV `i` to parent code `to` (a UAV index or n for the base), J/packet.
    #[inline]
    pub fn tx(&self, i: usize, to: usize) -> f64 {
        self.tx_pp[i * (self.n + 1) + to]
    }
}
