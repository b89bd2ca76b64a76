//! Infeasibility reasons in words, from the model's necessary conditions first, then from the
//! least load and energy each UAV needs over everything the enumeration saw.

use uavflow_model::Problem;

use super::forest::Forest;
use crate::costs::Costs;

/// The least load (bit) and energy (J) of every UAV over the forests observed.
#[derive(Debug, Clone)]
pub(super) struct Minima {
    /// Least bits sent plus received, per UAV.
    pub load_bits: Vec<f64>,
    /// Least energy, per UAV, J.
    pub energy_j: Vec<f64>,
}

impl Minima {
    /// No forest observed yet: every minimum is infinite.
    pub fn new(n: usize) -> Self {
        Minima {
            load_bits: vec![f64::INFINITY; n],
            energy_j: vec![f64::INFINITY; n],
        }
    }

    /// Lowers the minima to those of forest `f`.
    #[inline]
    pub fn observe(&mut self, f: &Forest<'_>) {
        for (m, &v) in self.load_bits.iter_mut().zip(f.load_bits) {
            *m = m.min(v);
        }
        for (m, &v) in self.energy_j.iter_mut().zip(f.energy_j) {
            *m = m.min(v);
        }
    }

    /// Adds the minima of another data type (both are per-type lower bounds, so the sum is a
    /// lower bound over all types).
    pub fn add(&mut self, other: &Minima) {
        for (a, b) in self.load_bits.iter_mut().zip(&other.load_bits) {
            *a += b;
        }
        for (a, b) in self.energy_j.iter_mut().zip(&other.energy_j) {
            *a += b;
        }
    }

    /// Zero for every UAV: the neutral element of [`Minima::add`].
    pub fn zero(n: usize) -> Self {
        Minima {
            load_bits: vec![0.0; n],
            energy_j: vec![0.0; n],
        }
    }
}

/// Why no plan exists: the model's own reason if it has one, else a UAV whose least load or
/// energy over every routing `scope` (such as " of data type 1") exceeds its limit, else
/// `fallback`.
pub(super) fn explain(
    problem: &Problem,
    costs: &Costs,
    least: &Minima,
    scope: &str,
    fallback: String,
) -> String {
    if let Some(reason) = uavflow_model::infeasibility_reason(problem) {
        return reason;
    }
    for (i, &bits) in least.load_bits.iter().enumerate() {
        if !costs.shared_channel && bits > costs.capacity_limit {
            return format!(
                "(bw): UAV {i} must send and receive at least {bits:.0} bit per interval in every \
                 routing{scope}, B*h = {:.0} bit",
                costs.capacity_bits
            );
        }
    }
    for (i, &energy) in least.energy_j.iter().enumerate() {
        if energy > costs.battery_limit[i] {
            let battery = problem.uavs()[i].battery_j.unwrap_or(f64::INFINITY);
            return format!(
                "(eupdate): UAV {i} needs at least {energy:.6e} J per interval in every \
                 routing{scope}, its battery holds {battery:.6e} J"
            );
        }
    }
    fallback
}
