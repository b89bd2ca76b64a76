//! Per-type caps of the coupled search: every UAV's limits, lowered by the other types'
//! reserves (what they must use there in every forest) and by the node's splits, and the
//! weights of the prices.

use super::super::lagrange::Prices;
use super::super::single::{TypeSolution, TypeSolver};
use super::super::split::{fits, Floor, Resource, Split};
use super::super::subset::Caps;
use crate::costs::Costs;

/// Per-type caps and weights, rebuilt for every solve.
pub(in crate::dp) struct Scratch {
    /// `reserve_load[z][i]`, `reserve_energy[z][i]`: the least load (bit) and energy (J) type z
    /// needs at UAV i in every forest (a sensor is a leaf, or aggregates at least one child's
    /// least outflow with its own data, and sends over its cheapest link); the other types'
    /// caps at i are lowered by it.
    pub(super) reserve_load: Vec<Vec<f64>>,
    pub(super) reserve_energy: Vec<Vec<f64>>,
    /// Bit i set when UAV i senses type z, per type (floors are imposed there only).
    sensors: Vec<u32>,
    pub(super) load: Vec<f64>,
    pub(super) energy: Vec<f64>,
    /// Bits the type's load must exceed per UAV (`f64::NEG_INFINITY`: none).
    pub(super) floor: Vec<f64>,
    pub(super) weight: Vec<f64>,
    pub(super) price: Vec<f64>,
    /// Per type, most bits each UAV may send (the solvers' `sent_cap`, fixed for the search).
    sent: Vec<Vec<f64>>,
    /// Per type, most bits all UAVs may send together (the solvers' `sent_total_cap`).
    sent_total: Vec<f64>,
    /// Zero per UAV: the coupled search does not price sent bits.
    no_sent_price: Vec<f64>,
    /// The type whose caps were set last.
    current: usize,
}

impl Scratch {
    /// Whether forest `sol` respects the caps and floors last set ([`Scratch::set`]).
    pub(super) fn admits(&self, sol: &TypeSolution) -> bool {
        fits(sol, &self.load, &self.energy, &self.floor)
    }

    pub(in crate::dp) fn new(costs: &Costs, solvers: &[TypeSolver]) -> Scratch {
        let n = costs.n;
        let mut reserve_load = Vec::new();
        let mut reserve_energy = Vec::new();
        for s in solvers {
            let t = &s.data;
            let floor = t.least_outflow();
            let mut rl = vec![0.0; n];
            let mut re = vec![0.0; n];
            for i in 0..n {
                let o = t.own[i];
                if o <= 0.0 {
                    continue;
                }
                let cheapest = costs.cheapest_tx_pp[i];
                // A sensor is a leaf (sends o) or, with a child (at least `floor` packets in),
                // an aggregator (sends gamma (o + in)).
                let agg_out = t.gamma * (o + floor);
                let leaf = costs.per_packet.type_energy(o, 0.0, o, cheapest, false);
                let agg = costs
                    .per_packet
                    .type_energy(o, floor, agg_out, cheapest, true);
                rl[i] = leaf.load_bits.min(agg.load_bits);
                re[i] = leaf.energy_j.min(agg.energy_j);
            }
            reserve_load.push(rl);
            reserve_energy.push(re);
        }
        Scratch {
            reserve_load,
            reserve_energy,
            sensors: solvers.iter().map(|s| s.data.sensors).collect(),
            load: vec![0.0; n],
            energy: vec![0.0; n],
            floor: vec![f64::NEG_INFINITY; n],
            weight: vec![1.0; n],
            price: vec![0.0; n],
            sent: solvers.iter().map(|s| s.sent_cap.clone()).collect(),
            sent_total: solvers.iter().map(|s| s.sent_total_cap).collect(),
            no_sent_price: vec![0.0; n],
            current: 0,
        }
    }

    pub(in crate::dp) fn caps(&self) -> Caps<'_> {
        Caps {
            load_bits: &self.load,
            load_floor_bits: &self.floor,
            energy_j: &self.energy,
            energy_weight: &self.weight,
            load_price: &self.price,
            sent_bits: &self.sent[self.current],
            sent_price: &self.no_sent_price,
            sent_total_bits: self.sent_total[self.current],
        }
    }

    /// The caps of type z under `splits`: the UAVs' limits, lowered by every split that
    /// contains z; its `floors` where z senses; and the weights of `prices` (none when `None`).
    pub(in crate::dp) fn set(
        &mut self,
        costs: &Costs,
        splits: &[Split],
        floors: &[Floor],
        z: usize,
        prices: Option<&Prices>,
    ) {
        self.current = z;
        self.floor.iter_mut().for_each(|f| *f = f64::NEG_INFINITY);
        let sensors = self.sensors[z];
        for f in floors
            .iter()
            .filter(|f| f.z == z && sensors >> f.uav & 1 == 1)
        {
            self.floor[f.uav] = self.floor[f.uav].max(f.bits);
        }
        self.load.iter_mut().for_each(|c| *c = costs.capacity_limit);
        self.energy.copy_from_slice(&costs.battery_limit);
        for (y, (rl, re)) in self
            .reserve_load
            .iter()
            .zip(&self.reserve_energy)
            .enumerate()
        {
            if y != z {
                for i in 0..self.load.len() {
                    self.load[i] -= rl[i];
                    self.energy[i] -= re[i];
                }
            }
        }
        for s in splits.iter().filter(|s| s.types >> z & 1 == 1) {
            // The split's other types need their reserves too.
            let others = s.types & !(1 << z);
            let reserved: f64 = (0..self.reserve_load.len())
                .filter(|&y| others >> y & 1 == 1)
                .map(|y| match s.resource {
                    Resource::Load => self.reserve_load[y][s.uav],
                    Resource::Energy => self.reserve_energy[y][s.uav],
                })
                .sum();
            let cap = match s.resource {
                Resource::Load => &mut self.load[s.uav],
                Resource::Energy => &mut self.energy[s.uav],
            };
            *cap = cap.min(s.limit - reserved);
        }
        match prices {
            Some(p) => p.weights(z, &costs.unit_weight, &mut self.weight, &mut self.price),
            None => {
                self.weight.copy_from_slice(&costs.unit_weight);
                self.price.iter_mut().for_each(|p| *p = 0.0);
            }
        }
    }
}
