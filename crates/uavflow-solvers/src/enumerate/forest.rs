//! Enumeration of the routing forests of one data type, each evaluated in place (no allocation
//! per forest): per-UAV radio load (bit), per-UAV energy (J) and the objective sum_i w_i E_i (J).
//!
//! A routing forest of type z gives every UAV that holds data of z (it senses z or receives z)
//! exactly one outgoing link, to another UAV or the base; a UAV holding no data of z has no link;
//! there are no cycles, so every stream reaches the base. The enumerator assigns parents UAV by
//! UAV in index order and prunes as it goes: a sensor must have a link, a UAV that has been given
//! no link can never be chosen as a parent, and a link that would close a cycle is never made. A
//! non-sensor that got a link but no child is rejected when the assignment is complete.

use std::ops::ControlFlow;

use crate::costs::{Costs, NO_LINK};

impl Costs {
    /// A lower bound (J) on the objective sum_i w_i E_i of any routing forest of one type
    /// whose sensors are `sensors`, each sensing `rate` packets: every sensor senses; a sensor
    /// with a child aggregates and processes at least its own packets, one without is a leaf and
    /// sends its own packets over at least its cheapest link; and every forest has a leaf. Each
    /// of these energies is the sensor's own, so it counts with the sensor's weight w_i.
    pub fn forest_lower_bound(&self, sensors: impl Iterator<Item = usize>, rate: f64) -> f64 {
        let mut sum = 0.0;
        let mut leaf_extra = f64::INFINITY;
        for i in sensors {
            let t = self.cheapest_tx_pp[i];
            let cheaper = t.min(self.per_packet.process_j);
            let w = self.weight[i];
            sum += w * (self.per_packet.sense_j + cheaper);
            leaf_extra = leaf_extra.min(w * (t - cheaper));
        }
        if leaf_extra.is_finite() {
            rate * (sum + leaf_extra)
        } else {
            rate * sum
        }
    }

    /// Whether the bits a plan (or part of one) sends over the fleet's channel respect the
    /// shared (bw) limit (always true with the per-UAV scope).
    #[inline]
    pub fn channel_fits(&self, channel_bits: f64) -> bool {
        !self.shared_channel || channel_bits <= self.capacity_limit
    }

    /// Whether a per-UAV load (bit) and energy (J) respect UAV `i`'s (bw) and battery limits.
    #[inline]
    pub fn fits(&self, i: usize, load_bits: f64, energy_j: f64) -> bool {
        load_bits <= self.capacity_limit && energy_j <= self.battery_limit[i]
    }
}

/// The forest being visited: parent codes, per-UAV load and energy, objective.
#[derive(Debug)]
pub(super) struct Forest<'a> {
    /// Parent code of every UAV ([`NO_LINK`], a UAV index, or n for the base).
    pub parent: &'a [u8],
    /// Bits sent plus received from UAVs, per UAV, for this type.
    pub load_bits: &'a [f64],
    /// Energy per UAV for this type, J.
    pub energy_j: &'a [f64],
    /// Objective sum_i w_i E_i of this type, J (its total energy when every weight is 1).
    pub objective_j: f64,
    /// Bits this type sends over all links, bit (the type's part of the shared (bw)).
    pub channel_bits: f64,
    /// Whether every UAV's load and energy alone respect its (bw) and battery limits, and the
    /// type's channel bits alone the shared (bw).
    pub fits: bool,
}

/// Enumerates the valid routing forests of one data type with a fixed sensor set.
#[derive(Debug)]
pub(super) struct ForestEnumerator<'c> {
    costs: &'c Costs,
    sensed: Vec<bool>,
    own: Vec<f64>,
    gamma: f64,
    parent: Vec<u8>,
    children: Vec<u32>,
    pending: Vec<u32>,
    ready: Vec<usize>,
    inflow: Vec<f64>,
    load_bits: Vec<f64>,
    energy_j: Vec<f64>,
    /// Forests evaluated so far, over all calls.
    pub evaluated: u64,
}

impl<'c> ForestEnumerator<'c> {
    /// Scratch space for `costs.n` UAVs; the type is set by [`ForestEnumerator::set_type`].
    pub fn new(costs: &'c Costs) -> Self {
        let n = costs.n;
        ForestEnumerator {
            costs,
            sensed: vec![false; n],
            own: vec![0.0; n],
            gamma: 1.0,
            parent: vec![NO_LINK; n],
            children: vec![0; n],
            pending: vec![0; n],
            ready: vec![0; n],
            inflow: vec![0.0; n],
            load_bits: vec![0.0; n],
            energy_j: vec![0.0; n],
            evaluated: 0,
        }
    }

    /// Sets the data type to enumerate: `sensed(i)` says whether UAV i senses it, each sensor
    /// producing `rate` packets per interval, aggregated with ratio `gamma`.
    pub fn set_type(&mut self, sensed: impl Fn(usize) -> bool, rate: f64, gamma: f64) {
        for i in 0..self.costs.n {
            self.sensed[i] = sensed(i);
            self.own[i] = if self.sensed[i] { rate } else { 0.0 };
        }
        self.gamma = gamma;
    }

    /// Calls `visit` on every valid forest of the current type, in a fixed order, until it
    /// breaks.
    pub fn for_each<F>(&mut self, mut visit: F) -> ControlFlow<()>
    where
        F: FnMut(&Forest<'_>) -> ControlFlow<()>,
    {
        self.children.fill(0);
        let sensors = self.sensed.iter().filter(|&&s| s).count();
        self.assign(0, 0, sensors, &mut visit)
    }

    fn closes_cycle(&self, i: usize, j: usize) -> bool {
        let n = self.costs.n;
        let mut k = j;
        loop {
            if k == i {
                return true;
            }
            // UAVs after i have no parent yet; codes >= n are the base or no link.
            if k > i || usize::from(self.parent[k]) >= n {
                return false;
            }
            k = usize::from(self.parent[k]);
        }
    }

    /// Assigns the parent of UAV `i` in every admissible way and recurses.
    ///
    /// `needy` counts the UAVs before `i` that are linked non-sensors without a child yet;
    /// `supply` counts the UAVs from `i` on that sense or already have a child. Walking down from
    /// a needy UAV through unassigned UAVs (its child must be one) ends at an unassigned UAV all
    /// of whose children are assigned already: a leaf, so a sensor, or a UAV with a child now,
    /// so a supply. The walk never passes an assigned UAV, so different needy UAVs end at
    /// different supplies: `needy <= supply` is necessary for completing the forest.
    fn assign<F>(&mut self, i: usize, needy: usize, supply: usize, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(&Forest<'_>) -> ControlFlow<()>,
    {
        let n = self.costs.n;
        if i == n {
            return self.complete(visit);
        }
        let sensor = self.sensed[i];
        let childless = self.children[i] == 0;
        // UAV i leaves the unassigned UAVs; linked, it is needy if it neither senses nor has a
        // child.
        let supply = supply - usize::from(sensor || !childless);
        let needy_if_linked = needy + usize::from(!sensor && childless);
        if !sensor && childless && needy <= supply {
            self.parent[i] = NO_LINK;
            self.assign(i + 1, needy, supply, visit)?;
        }
        if needy_if_linked <= supply {
            // n <= u8::MAX - 1 is guaranteed by the size guard.
            self.parent[i] = n as u8;
            self.assign(i + 1, needy_if_linked, supply, visit)?;
        }
        for j in 0..n {
            if j == i || (j < i && self.parent[j] == NO_LINK) || self.closes_cycle(i, j) {
                continue;
            }
            let target_idle = !self.sensed[j] && self.children[j] == 0;
            let (needy, supply) = if j < i {
                // Linking to a needy UAV gives it its child.
                (needy_if_linked - usize::from(target_idle), supply)
            } else {
                // An unassigned UAV with a child becomes a supply.
                (needy_if_linked, supply + usize::from(target_idle))
            };
            if needy > supply {
                continue;
            }
            self.parent[i] = j as u8;
            self.children[j] += 1;
            let flow = self.assign(i + 1, needy, supply, visit);
            self.children[j] -= 1;
            flow?;
        }
        ControlFlow::Continue(())
    }

    /// Checks the complete assignment, evaluates it leaves first, and visits it.
    fn complete<F>(&mut self, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(&Forest<'_>) -> ControlFlow<()>,
    {
        let n = self.costs.n;
        let mut top = 0;
        for i in 0..n {
            let linked = self.parent[i] != NO_LINK;
            if linked && !self.sensed[i] && self.children[i] == 0 {
                // A link that carries nothing (c7).
                return ControlFlow::Continue(());
            }
            self.pending[i] = self.children[i];
            self.inflow[i] = 0.0;
            self.load_bits[i] = 0.0;
            self.energy_j[i] = 0.0;
            if linked && self.children[i] == 0 {
                self.ready[top] = i;
                top += 1;
            }
        }
        self.evaluated += 1;
        let c = self.costs;
        let mut fits = true;
        let mut channel_bits = 0.0;
        while top > 0 {
            top -= 1;
            let i = self.ready[top];
            let own = self.own[i];
            let inflow = self.inflow[i];
            let aggregates = u32::from(self.sensed[i]) + self.children[i] > 1;
            let g = if aggregates { self.gamma } else { 1.0 };
            let out = g * (own + inflow);
            let to = usize::from(self.parent[i]);
            // The checker's expression (`PacketEnergy::type_energy`), so the same bits.
            let e = c.uav_energy(i, to, own, inflow, out, aggregates);
            self.energy_j[i] = e.energy_j;
            self.load_bits[i] = e.load_bits;
            fits &= c.fits(i, e.load_bits, e.energy_j);
            channel_bits += c.per_packet.packet_bits * out;
            if to < n {
                self.inflow[to] += out;
                self.pending[to] -= 1;
                if self.pending[to] == 0 {
                    self.ready[top] = to;
                    top += 1;
                }
            }
        }
        let objective_j = c.objective(&self.energy_j);
        visit(&Forest {
            parent: &self.parent,
            load_bits: &self.load_bits,
            energy_j: &self.energy_j,
            objective_j,
            channel_bits,
            fits: fits && c.channel_fits(channel_bits),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costs::code_to_node;
    use proptest::prelude::*;
    use uavflow_model::{evaluate, DataType, Plan, Problem, Radio, Routing, Sensing, Uav};
    use uavflow_testkit::{arb_problem, arb_weighted, Size};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

        /// Every forest the enumerator visits carries the checker's energy and load of every
        /// UAV and the checker's objective sum_i w_i E_i, to the last bit (both use the
        /// model's `PacketEnergy::type_energy` and weigh and sum in the same order).
        #[test]
        fn every_forest_costs_what_the_checker_says(
            problem in prop_oneof![
                arb_problem(Size { max_uavs: 4, max_types: 1 }),
                arb_weighted(arb_problem(Size { max_uavs: 4, max_types: 1 })),
            ],
        ) {
            let n = problem.n();
            let t = problem.data_types()[0];
            let sensors: Vec<Vec<usize>> = (0..n)
                .map(|i| if problem.may_sense(i, 0) { vec![0] } else { Vec::new() })
                .collect();
            let costs = Costs::new(&problem);
            let mut forests = ForestEnumerator::new(&costs);
            forests.set_type(|i| problem.may_sense(i, 0), t.sensing_rate, t.gamma);
            let mut mismatch = None;
            let _ = forests.for_each(|f| {
                let mut routing = Routing::new(n, 1);
                for (i, &code) in f.parent.iter().enumerate() {
                    routing.set(i, 0, code_to_node(&problem, i, code));
                }
                let plan = Plan::from_routing(&problem, sensors.clone(), &routing);
                let eval = evaluate(&problem, &plan);
                let same = f.objective_j == eval.objective_j
                    && (0..n).all(|i| {
                        f.energy_j[i] == eval.uavs[i].energy_j
                            && f.load_bits[i] == eval.uavs[i].load_bits
                    });
                if same {
                    ControlFlow::Continue(())
                } else {
                    mismatch = Some(format!("{:?}: {:?} vs {:?}", f.parent, f.energy_j, eval.uavs));
                    ControlFlow::Break(())
                }
            });
            prop_assert!(mismatch.is_none(), "{:?}", mismatch);
        }
    }

    fn problem(n: usize, sensors: Vec<Vec<usize>>) -> Problem {
        let uavs = (0..n)
            .map(|i| Uav {
                position: [100.0 * (i as f64 + 1.0), 0.0],
                battery_j: None,
                energy_weight: 1.0,
            })
            .collect();
        let types = DataType {
            gamma: 0.5,
            sensing_rate: 4.0,
        };
        Problem::new(
            uavs,
            [0.0, 0.0],
            vec![types],
            Sensing::Fixed(sensors),
            Radio::PAPER_TRACKING,
        )
        .unwrap()
    }

    fn count(p: &Problem) -> u64 {
        let costs = Costs::new(p);
        let mut e = ForestEnumerator::new(&costs);
        e.set_type(|i| p.may_sense(i, 0), 4.0, 0.5);
        let mut seen = 0;
        let _ = e.for_each(|_| {
            seen += 1;
            ControlFlow::Continue(())
        });
        assert_eq!(seen, e.evaluated);
        seen
    }

    #[test]
    fn all_sensors_give_every_rooted_forest() {
        // With every UAV a sensor, the forests are the rooted forests of n labelled nodes whose
        // roots link to the base: (n+1)^(n-1) by Cayley's formula (3, 16, 125 for n = 2, 3, 4).
        assert_eq!(count(&problem(2, vec![vec![0], vec![0]])), 3);
        assert_eq!(count(&problem(3, vec![vec![0]; 3])), 16);
        assert_eq!(count(&problem(4, vec![vec![0]; 4])), 125);
    }

    #[test]
    fn counts_match_the_closed_formula() {
        use crate::enumerate::size::valid_forests_with_sensors;
        for n in 1..=6 {
            for s in 1..=n {
                // The sensors are the last s UAVs, so that non-sensors come first.
                let sensors = (0..n).map(|i| if i >= n - s { vec![0] } else { vec![] });
                let p = problem(n, sensors.collect());
                assert_eq!(
                    count(&p) as f64,
                    valid_forests_with_sensors(n, s),
                    "n {n}, s {s}"
                );
            }
        }
    }

    #[test]
    fn non_sensors_only_relay() {
        // Sensor 0, non-sensors 1 and 2. Forests: 0->base; 0->1->base; 0->2->base;
        // 0->1->2->base; 0->2->1->base. A non-sensor never ends a branch.
        assert_eq!(count(&problem(3, vec![vec![0], vec![], vec![]])), 5);
    }
}
