//! Lagrangian prices for the coupled search: a price per bit of each UAV's load and a weight on
//! each UAV's energy make the types' DPs avoid the UAVs they would overload together; for any
//! prices, the sum of the priced optima minus the priced limits bounds the optimum from below.

use super::costs::Costs;
use super::single::TypeSolution;

/// Prices of one node: per UAV, J per bit of load and extra weight per J of energy.
#[derive(Debug, Clone)]
pub(super) struct Prices {
    /// Price of a bit of UAV i's load, J/bit (at least 0).
    pub load: Vec<f64>,
    /// Extra weight of a joule of UAV i's energy (at least 0; the DP's weight is 1 + this).
    pub energy: Vec<f64>,
    /// Polyak step factor, halved when the bound stops improving.
    pub step: f64,
}

impl Prices {
    /// No prices for `n` UAVs.
    pub fn zero(n: usize) -> Prices {
        Prices {
            load: vec![0.0; n],
            energy: vec![0.0; n],
            step: 1.0,
        }
    }

    /// What the prices subtract from the bound: sum_i load_i * B h + energy_i * e_i, J.
    pub fn charge(&self, costs: &Costs) -> f64 {
        let mut c = 0.0;
        for i in 0..costs.n {
            c += self.load[i] * costs.capacity_limit;
            if costs.battery_limit[i].is_finite() {
                c += self.energy[i] * costs.battery_limit[i];
            }
        }
        c
    }

    /// Writes the DP weights (1 + energy price) and load prices.
    pub fn weights(&self, weight: &mut [f64], price: &mut [f64]) {
        for i in 0..weight.len() {
            weight[i] = 1.0 + self.energy[i];
            price[i] = self.load[i];
        }
    }

    /// One subgradient step from the types' forests `sols` with bound `bound_j` towards the
    /// target `target_j` (an upper bound estimate), J.
    pub fn update(&mut self, costs: &Costs, sols: &[&TypeSolution], bound_j: f64, target_j: f64) {
        let n = costs.n;
        let gap = (target_j - bound_j).max(1e-9 * target_j.abs());
        let mut g_load = vec![0.0; n];
        let mut g_energy = vec![0.0; n];
        for s in sols {
            for i in 0..n {
                g_load[i] += s.load_bits[i];
                g_energy[i] += s.uav_energy_j[i];
            }
        }
        let mut norm_load = 0.0;
        let mut norm_energy = 0.0;
        for i in 0..n {
            g_load[i] -= costs.capacity_limit;
            // A non-negative price with a slack limit can only fall.
            if self.load[i] <= 0.0 && g_load[i] < 0.0 {
                g_load[i] = 0.0;
            }
            norm_load += g_load[i] * g_load[i];
            if costs.battery_limit[i].is_finite() {
                g_energy[i] -= costs.battery_limit[i];
                if self.energy[i] <= 0.0 && g_energy[i] < 0.0 {
                    g_energy[i] = 0.0;
                }
            } else {
                g_energy[i] = 0.0;
            }
            norm_energy += g_energy[i] * g_energy[i];
        }
        for i in 0..n {
            if norm_load > 0.0 {
                self.load[i] = (self.load[i] + self.step * gap * g_load[i] / norm_load).max(0.0);
            }
            if norm_energy > 0.0 {
                self.energy[i] =
                    (self.energy[i] + self.step * gap * g_energy[i] / norm_energy).max(0.0);
            }
        }
    }
}
