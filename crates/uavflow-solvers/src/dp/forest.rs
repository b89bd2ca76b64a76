//! One data type's routing forest as parent codes, and its per-UAV load and energy computed with
//! the checker's expressions (used to test the coupling of types and to rank heuristic plans).

use uavflow_model::{Problem, Routing};

use crate::costs::{code_to_node, Costs, NO_LINK};

/// Writes the parent codes of type `z` into `routing` (code n: the sender's nearest base).
pub(super) fn set_routing(problem: &Problem, routing: &mut Routing, z: usize, parent: &[u8]) {
    for (i, &code) in parent.iter().enumerate() {
        routing.set(i, z, code_to_node(problem, i, code));
    }
}

/// One data type of a problem: per-UAV sensed packets and the aggregation ratio.
#[derive(Debug, Clone)]
pub(super) struct TypeData {
    /// Packets UAV i senses per interval (0 for a non-sensor), lambda_bar_z c_0iz.
    pub own: Vec<f64>,
    /// Aggregation ratio gamma_z.
    pub gamma: f64,
    /// Bit i set when UAV i senses the type.
    pub sensors: u32,
}

impl TypeData {
    /// The type with sensors `mask` (bit i: UAV i senses), `rate` packets each, ratio `gamma`.
    pub fn new(n: usize, mask: u32, rate: f64, gamma: f64) -> TypeData {
        TypeData {
            own: (0..n)
                .map(|i| if mask >> i & 1 == 1 { rate } else { 0.0 })
                .collect(),
            gamma,
            sensors: mask,
        }
    }

    /// The least outflow (packets) of any subtree of the type in its fleet of n: by induction on
    /// the height h, every subtree sends at least F_h, with F_0 the least sensor's own packets (a
    /// leaf) and F_h = min(F_(h-1) (a relay), gamma (o_min + F_(h-1)) (an aggregating sensor),
    /// 2 gamma F_(h-1) (an aggregator of two subtrees)); heights stay below n.
    pub fn least_outflow(&self) -> f64 {
        let o_min = self.least_own();
        if !o_min.is_finite() {
            return 0.0;
        }
        let g = self.gamma;
        let mut f = o_min;
        for _ in 0..self.own.len() {
            f = f.min(g * (o_min + f)).min(2.0 * g * f);
        }
        f
    }

    /// The fewest packets any sensor of the type senses (infinite without a sensor).
    fn least_own(&self) -> f64 {
        self.own
            .iter()
            .copied()
            .filter(|&o| o > 0.0)
            .fold(f64::INFINITY, f64::min)
    }
}

/// Least inflows of a parent, by the number of sensors below it: `any[k]` over one or more
/// parts covering k sensors, `several[k]` over two or more, packets.
#[derive(Debug, Clone, Default)]
pub(super) struct LeastInflow {
    /// One or more parts.
    pub any: Vec<f64>,
    /// Two or more parts.
    pub several: Vec<f64>,
}

impl TypeData {
    /// The least inflows for up to `k_max` sensors. A subtree with k sensors sends at least
    /// f(k): a leaf sends o (k = 1); a sensor root aggregates its own packets with parts
    /// covering k - 1 sensors, gamma (o + any[k - 1]); a non-sensor aggregates two or more
    /// parts, gamma several[k]; a relay passes a subtree's f(k) on. Parts cover sensors
    /// disjointly: any[j] = min over i <= j of f(i) + any[j - i], several[j] the same with
    /// i < j (every part holds a sensor: a tree without one has no leaf).
    pub fn least_inflows(&self, k_max: usize) -> LeastInflow {
        let o = self.least_own();
        let g = self.gamma;
        let mut f = vec![f64::INFINITY; k_max + 1];
        let mut any = vec![f64::INFINITY; k_max + 1];
        let mut several = vec![f64::INFINITY; k_max + 1];
        any[0] = 0.0;
        if !o.is_finite() {
            return LeastInflow { any, several };
        }
        for k in 1..=k_max {
            several[k] = (1..k)
                .map(|i| f[i] + any[k - i])
                .fold(f64::INFINITY, f64::min);
            f[k] = if k == 1 {
                o
            } else {
                (g * (o + any[k - 1])).min(g * several[k])
            };
            any[k] = several[k].min(f[k]);
        }
        LeastInflow { any, several }
    }
}

/// Per-UAV load and energy of one forest of one type.
#[derive(Debug, Clone, Default)]
pub(super) struct ForestCost {
    /// Bits sent plus received from UAVs, per UAV.
    pub load_bits: Vec<f64>,
    /// Energy per UAV, J.
    pub energy_j: Vec<f64>,
    /// Bits sent per UAV (its outflow times L).
    pub sent_bits: Vec<f64>,
    /// The backend's objective sum_i (w_i / min_j w_j) E_i (`Costs::unit_objective`), J in
    /// units of the lightest weight: the total energy when every weight is 1.
    pub total_j: f64,
    inflow: Vec<f64>,
    children: Vec<u32>,
    pending: Vec<u32>,
    ready: Vec<usize>,
}

impl ForestCost {
    /// Scratch space for `n` UAVs.
    pub fn new(n: usize) -> ForestCost {
        ForestCost {
            load_bits: vec![0.0; n],
            energy_j: vec![0.0; n],
            sent_bits: vec![0.0; n],
            total_j: 0.0,
            inflow: vec![0.0; n],
            children: vec![0; n],
            pending: vec![0; n],
            ready: Vec::with_capacity(n),
        }
    }

    /// Evaluates the forest `parent` of type `t` leaves first, with the checker's expressions;
    /// returns false (and leaves the values undefined) if it is not a valid delivering forest.
    pub fn evaluate(&mut self, costs: &Costs, t: &TypeData, parent: &[u8]) -> bool {
        let n = costs.n;
        self.children.iter_mut().for_each(|c| *c = 0);
        for &p in parent {
            if usize::from(p) < n {
                self.children[usize::from(p)] += 1;
            }
        }
        self.ready.clear();
        self.inflow.iter_mut().for_each(|v| *v = 0.0);
        self.load_bits.iter_mut().for_each(|v| *v = 0.0);
        self.energy_j.iter_mut().for_each(|v| *v = 0.0);
        self.sent_bits.iter_mut().for_each(|v| *v = 0.0);
        self.pending.copy_from_slice(&self.children);
        for (i, &p) in parent.iter().enumerate() {
            let holds = t.own[i] > 0.0 || self.children[i] > 0;
            if holds != (p != NO_LINK) {
                return false;
            }
            if holds && self.children[i] == 0 {
                self.ready.push(i);
            }
        }
        let mut done = 0;
        while let Some(i) = self.ready.pop() {
            done += 1;
            let own = t.own[i];
            let inflow = self.inflow[i];
            let aggregates = u32::from(own > 0.0) + self.children[i] > 1;
            let g = if aggregates { t.gamma } else { 1.0 };
            let out = g * (own + inflow);
            let to = usize::from(parent[i]);
            let e = costs.uav_energy(i, to, own, inflow, out, aggregates);
            self.energy_j[i] = e.energy_j;
            self.load_bits[i] = e.load_bits;
            self.sent_bits[i] = costs.per_packet.packet_bits * out;
            if to < n {
                self.inflow[to] += out;
                self.pending[to] -= 1;
                if self.pending[to] == 0 {
                    self.ready.push(to);
                }
            }
        }
        let linked = parent.iter().filter(|&&p| p != NO_LINK).count();
        self.total_j = costs.unit_objective(&self.energy_j);
        done == linked
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use uavflow_model::{evaluate, Node, Plan};
    use uavflow_testkit::{arb_problem, routing_from_choices, Size};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        /// The forest evaluation (the model's `PacketEnergy::type_energy` through `Costs`),
        /// summed over the types in index order, is the checker's energy and load of every UAV
        /// to the last bit on random delivering routings; with one type, so is the total.
        #[test]
        fn forest_costs_are_the_checkers_to_the_bit(
            problem in arb_problem(Size { max_uavs: 6, max_types: 3 }),
            choices in prop::collection::vec(any::<u32>(), 1..64),
        ) {
            let (n, m) = (problem.n(), problem.m());
            let (sensors, routing) = routing_from_choices(&problem, &choices);
            let eval = evaluate(&problem, &Plan::from_routing(&problem, sensors.clone(), &routing));
            let costs = Costs::new(&problem);
            let mut forest = ForestCost::new(n);
            let (mut energy_j, mut load_bits) = (vec![0.0; n], vec![0.0; n]);
            for z in 0..m {
                let t = problem.data_types()[z];
                let mask = (0..n)
                    .filter(|&i| sensors[i].contains(&z))
                    .fold(0u32, |mask, i| mask | 1 << i);
                let parent: Vec<u8> = (0..n)
                    .map(|i| match routing.get(i, z) {
                        None => NO_LINK,
                        Some(Node::Base(_)) => n as u8,
                        Some(Node::Uav(j)) => j as u8,
                    })
                    .collect();
                let data = TypeData::new(n, mask, t.sensing_rate, t.gamma);
                prop_assert!(forest.evaluate(&costs, &data, &parent));
                for i in 0..n {
                    energy_j[i] += forest.energy_j[i];
                    load_bits[i] += forest.load_bits[i];
                }
                if m == 1 {
                    prop_assert_eq!(forest.total_j, eval.energy_j);
                }
            }
            for i in 0..n {
                prop_assert_eq!(energy_j[i], eval.uavs[i].energy_j, "UAV {}", i);
                prop_assert_eq!(load_bits[i], eval.uavs[i].load_bits, "UAV {}", i);
            }
        }
    }

    #[test]
    fn least_outflow_by_hand() {
        // Sensors send 5 packets. gamma = 0.6: an aggregating sensor sends at least
        // 0.6 * (5 + 5) = 6 and an aggregator of two subtrees 2 * 0.6 * 5 = 6, both above a
        // leaf's 5, so 5 at every height.
        let t = TypeData::new(10, 0b1011, 5.0, 0.6);
        assert!((t.least_outflow() - 5.0).abs() < 1e-12);
        // gamma = 0.4: two subtrees of 5 aggregate to 0.8 * 5 = 4 (below 0.4 * (5 + 5) = 4 too),
        // and every further height multiplies by 0.8 (0.8 f < 0.4 (5 + f) while f < 5): with 3
        // UAVs, 5 * 0.8^3 = 2.56.
        let t = TypeData::new(3, 0b111, 5.0, 0.4);
        assert!((t.least_outflow() - 2.56).abs() < 1e-12);
        // No sensor: nothing flows.
        assert_eq!(TypeData::new(3, 0, 5.0, 0.4).least_outflow(), 0.0);
    }

    #[test]
    fn least_inflows_by_hand() {
        // 5 packets, gamma 0.6. f(1) = 5; f(2) = 0.6 (5 + 5) = 6 (a sensor over a leaf, or a
        // non-sensor over two leaves); any(2) = min(6, 5 + 5) = 6, several(2) = 10.
        // f(3) = min(0.6 (5 + 6), 0.6 several(3)) with several(3) = min(f1 + any2, f2 + any1)
        // = 11: 6.6; any(3) = 6.6.
        let t = TypeData::new(4, 0b1111, 5.0, 0.6);
        let l = t.least_inflows(3);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(l.any[1], 5.0) && l.several[1].is_infinite());
        assert!(close(l.any[2], 6.0) && close(l.several[2], 10.0));
        assert!(close(l.several[3], 11.0) && close(l.any[3], 6.6));
        // gamma 1 (no reduction): k sensors send 5 k whatever the structure.
        let l = TypeData::new(4, 0b1111, 5.0, 1.0).least_inflows(4);
        assert!((1..=4).all(|k| close(l.any[k], 5.0 * k as f64)));
    }
}
