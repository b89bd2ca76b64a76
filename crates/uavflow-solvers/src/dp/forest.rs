//! One data type's routing forest as parent codes, and its per-UAV load and energy computed with
//! the checker's expressions (used to test the coupling of types and to rank heuristic plans).

use uavflow_model::{Node, Routing};

use super::costs::{Costs, NO_LINK};

/// The node a parent code stands for (`None`: no link).
pub(super) fn code_to_node(code: u8, n: usize) -> Option<Node> {
    match usize::from(code) {
        _ if code == NO_LINK => None,
        c if c == n => Some(Node::Base),
        c => Some(Node::Uav(c)),
    }
}

/// Writes the parent codes of type `z` into `routing`.
pub(super) fn set_routing(routing: &mut Routing, z: usize, parent: &[u8]) {
    let n = parent.len();
    for (i, &code) in parent.iter().enumerate() {
        routing.set(i, z, code_to_node(code, n));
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
}

/// Per-UAV load and energy of one forest of one type.
#[derive(Debug, Clone, Default)]
pub(super) struct ForestCost {
    /// Bits sent plus received from UAVs, per UAV.
    pub load_bits: Vec<f64>,
    /// Energy per UAV, J.
    pub energy_j: Vec<f64>,
    /// Total energy, J.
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
            let sense = costs.sense_pp * own;
            let process = if aggregates {
                costs.process_pp * (own + inflow)
            } else {
                0.0
            };
            let receive = costs.receive_pp * inflow;
            let transmit = costs.tx(i, to) * out;
            self.energy_j[i] = sense + process + receive + transmit;
            self.load_bits[i] = costs.packet_bits * (inflow + out);
            if to < n {
                self.inflow[to] += out;
                self.pending[to] -= 1;
                if self.pending[to] == 0 {
                    self.ready.push(to);
                }
            }
        }
        let linked = parent.iter().filter(|&&p| p != NO_LINK).count();
        self.total_j = self.energy_j.iter().sum();
        done == linked
    }
}
