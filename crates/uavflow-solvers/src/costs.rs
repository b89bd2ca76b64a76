//! Per-problem constants in the form the exact searches (`dp`, `enumerate`) use: energies per
//! packet, transmit costs per packet, and the (bw) and battery limits with half the checker's
//! tolerance; and the parent codes their forests are written in.

use uavflow_model::{Node, PacketEnergy, Problem, UavEnergy, REL_TOL};

/// Parent code of a UAV without an outgoing link (codes `0..n` are UAVs, `n` is the sender's
/// nearest base).
pub(crate) const NO_LINK: u8 = u8::MAX;

/// The node parent code `code` of UAV `i` stands for (`None`: no link): code `n` is the
/// sender's nearest base, where some optimal plan sends every base link (see [`Problem`]).
pub(crate) fn code_to_node(problem: &Problem, i: usize, code: u8) -> Option<Node> {
    (code != NO_LINK).then(|| problem.node_of_column(i, usize::from(code)))
}

/// Half of the checker's slack above `limit` (`REL_TOL * max(1, |limit|)`): the searches accept
/// a little less than the checker, so rounding never makes them return a plan it rejects.
fn search_limit(limit: f64) -> f64 {
    limit + 0.5 * REL_TOL * limit.abs().max(1.0)
}

/// Per-packet energies, transmit costs and limits of one problem.
#[derive(Debug, Clone)]
pub(crate) struct Costs {
    /// Number of UAVs n.
    pub n: usize,
    /// eps L per sensed, processed and received packet (J) and L (bit): the model's constants.
    pub per_packet: PacketEnergy,
    /// Row-major n x (n+1): (eps_t + eps_rf d^beta) * L, J per sent packet; column n is the base.
    pub tx_pp: Vec<f64>,
    /// Cheapest transmit cost of each UAV to any other node, J per packet.
    pub cheapest_tx_pp: Vec<f64>,
    /// B*h plus half the checker's tolerance, bit: the (bw) limit the search applies.
    pub capacity_limit: f64,
    /// B*h, bit (for messages).
    pub capacity_bits: f64,
    /// True when B*h limits the bits the whole fleet sends (the shared bandwidth scope) rather
    /// than each UAV's load.
    pub shared_channel: bool,
    /// Battery e_i plus half the checker's tolerance, J (infinite when the UAV has no limit).
    pub battery_limit: Vec<f64>,
    /// Energy weight w_i of each UAV in the objective sum_i w_i E_i (dimensionless).
    pub weight: Vec<f64>,
    /// The lightest weight min_i w_i: the unit of the `dp` backend's objective (dimensionless).
    pub weight_unit: f64,
    /// w_i / min_j w_j (at least 1, exactly 1 for the lightest UAV): the `dp` backend minimises
    /// sum_i unit_weight_i E_i = objective / `weight_unit`, so that its bounds on plain energy
    /// stay bounds (dimensionless).
    pub unit_weight: Vec<f64>,
}

impl Costs {
    /// Precomputes the constants of `problem` exactly as the checker multiplies them.
    pub fn new(problem: &Problem) -> Costs {
        let n = problem.n();
        let radio = problem.radio();
        let per_packet = PacketEnergy::new(radio);
        let l = per_packet.packet_bits;
        let mut tx_pp = Vec::with_capacity(n * (n + 1));
        let mut cheapest_tx_pp = Vec::with_capacity(n);
        for i in 0..n {
            let row = problem.tx_row(i);
            tx_pp.extend(row.iter().map(|&c| c * l));
            let cheapest = row
                .iter()
                .enumerate()
                .filter(|&(k, _)| k != i)
                .map(|(_, &c)| c * l)
                .fold(f64::INFINITY, f64::min);
            cheapest_tx_pp.push(cheapest);
        }
        let weight: Vec<f64> = (0..n).map(|i| problem.energy_weight(i)).collect();
        let weight_unit = weight.iter().copied().fold(f64::INFINITY, f64::min);
        let unit_weight = weight.iter().map(|&w| w / weight_unit).collect();
        Costs {
            n,
            weight,
            weight_unit,
            unit_weight,
            per_packet,
            tx_pp,
            cheapest_tx_pp,
            capacity_limit: search_limit(radio.capacity_bits()),
            capacity_bits: radio.capacity_bits(),
            shared_channel: radio.shared_channel(),
            battery_limit: problem
                .uavs()
                .iter()
                .map(|u| u.battery_j.map_or(f64::INFINITY, search_limit))
                .collect(),
        }
    }

    /// The objective sum_i w_i E_i of per-UAV energies `energy_j` (J), summed in index order
    /// (the checker's `objective_j` bit for bit when the energies are the checker's).
    #[inline]
    pub fn objective(&self, energy_j: &[f64]) -> f64 {
        self.weight.iter().zip(energy_j).map(|(w, e)| w * e).sum()
    }

    /// The `dp` backend's objective sum_i (w_i / min_j w_j) E_i of per-UAV energies
    /// `energy_j` (J in units of the lightest weight; the plain sum when every weight is 1).
    #[inline]
    pub fn unit_objective(&self, energy_j: &[f64]) -> f64 {
        self.unit_weight
            .iter()
            .zip(energy_j)
            .map(|(w, e)| w * e)
            .sum()
    }

    /// Transmit cost from UAV `i` to parent code `to` (a UAV index or n for the base), J/packet.
    #[inline]
    pub fn tx(&self, i: usize, to: usize) -> f64 {
        self.tx_pp[i * (self.n + 1) + to]
    }

    /// Energy (J) and load (bit) of UAV `i` for one type when it senses `own`, receives `inflow`
    /// and sends `out` packets to parent code `to`: the model's [`PacketEnergy::type_energy`].
    #[inline]
    pub fn uav_energy(
        &self,
        i: usize,
        to: usize,
        own: f64,
        inflow: f64,
        out: f64,
        aggregates: bool,
    ) -> UavEnergy {
        self.per_packet
            .type_energy(own, inflow, out, self.tx(i, to), aggregates)
    }
}
