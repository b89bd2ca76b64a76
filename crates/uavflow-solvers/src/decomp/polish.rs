//! Local search across parts: one stream at a time is re-pointed to a nearby UAV (which, if it
//! carried nothing of that type, relays it to its nearest base) or to the sender's nearest
//! base, while that lowers the objective and keeps (bw) and every battery, so the plan's
//! streams may cross the parts that were solved apart.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use uavflow_model::{Node, PacketEnergy, Problem, Routing, Sensing};

/// Nearest UAVs (by transmit cost) tried as a stream's new receiver.
const CANDIDATES: usize = 10;

/// Relative margin a grown energy must keep below its battery (the checker allows 1e-9).
const MARGIN: f64 = 1e-12;

/// The flows of one data type under a routing, and each UAV's energy (J) and load (bit) in it.
struct TypeState {
    /// Receiving column of every UAV with a stream: 0..n a UAV, n its nearest base.
    next: Vec<Option<usize>>,
    /// Packets per interval each UAV sends.
    out: Vec<f64>,
    /// Energy of every UAV in this type (unweighted), J.
    energy: Vec<f64>,
    /// Radio load of every UAV in this type, bit.
    load: Vec<f64>,
}

/// Search state: every type's flows and the per-UAV totals over the types.
struct Search<'a> {
    problem: &'a Problem,
    per_packet: PacketEnergy,
    /// Sensors of each type: `sensor[z][i]`.
    sensor: Vec<Vec<bool>>,
    types: Vec<TypeState>,
    /// Raw energy per UAV over every type, J.
    total_energy: Vec<f64>,
    /// Load per UAV over every type, bit.
    total_load: Vec<f64>,
    /// Scratch for one type's recomputed flows.
    scratch: TypeState,
    /// Scratch: inputs still pending per UAV, and the ready queue.
    pending: Vec<usize>,
    queue: Vec<usize>,
    inflow: Vec<f64>,
    inputs: Vec<usize>,
}

impl TypeState {
    fn new(n: usize) -> TypeState {
        TypeState {
            next: vec![None; n],
            out: vec![0.0; n],
            energy: vec![0.0; n],
            load: vec![0.0; n],
        }
    }
}

impl<'a> Search<'a> {
    fn new(problem: &'a Problem, routing: &Routing) -> Option<Search<'a>> {
        let Sensing::Fixed(sensed) = problem.sensing() else {
            return None;
        };
        let (n, m) = (problem.n(), problem.m());
        let sensor: Vec<Vec<bool>> = (0..m)
            .map(|z| (0..n).map(|i| sensed[i].contains(&z)).collect())
            .collect();
        let mut search = Search {
            problem,
            per_packet: PacketEnergy::new(problem.radio()),
            sensor,
            types: (0..m).map(|_| TypeState::new(n)).collect(),
            total_energy: vec![0.0; n],
            total_load: vec![0.0; n],
            scratch: TypeState::new(n),
            pending: vec![0; n],
            queue: Vec::with_capacity(n),
            inflow: vec![0.0; n],
            inputs: vec![0; n],
        };
        for z in 0..m {
            for (i, to) in routing.of_type(z).iter().enumerate() {
                search.scratch.next[i] = match to {
                    Some(Node::Uav(k)) => Some(*k),
                    Some(Node::Base(_)) => Some(n),
                    None => None,
                };
            }
            if !search.flows(z) {
                return None;
            }
            std::mem::swap(&mut search.types[z], &mut search.scratch);
        }
        for z in 0..m {
            for i in 0..n {
                search.total_energy[i] += search.types[z].energy[i];
                search.total_load[i] += search.types[z].load[i];
            }
        }
        Some(search)
    }

    /// Recomputes type `z`'s flows, energies and loads into `scratch` from `scratch.next`;
    /// false when some stream never reaches a base (a cycle). A UAV with no stream keeps no
    /// link.
    fn flows(&mut self, z: usize) -> bool {
        let n = self.problem.n();
        let t = self.problem.data_types()[z];
        let s = &mut self.scratch;
        self.pending.iter_mut().for_each(|p| *p = 0);
        self.inputs.iter_mut().for_each(|p| *p = 0);
        self.inflow.iter_mut().for_each(|p| *p = 0.0);
        for i in 0..n {
            if let Some(k) = s.next[i].filter(|&k| k < n) {
                self.pending[k] += 1;
            }
        }
        self.queue.clear();
        self.queue.extend((0..n).filter(|&i| self.pending[i] == 0));
        let mut done = 0;
        while let Some(i) = self.queue.pop() {
            done += 1;
            let own = if self.sensor[z][i] {
                t.sensing_rate
            } else {
                0.0
            };
            let has = own > 0.0 || self.inputs[i] > 0;
            let parts = usize::from(own > 0.0) + self.inputs[i];
            let aggregates = parts > 1;
            let inflow = self.inflow[i];
            let out = if !has {
                0.0
            } else if aggregates {
                t.gamma * (own + inflow)
            } else {
                own + inflow
            };
            let column = if has { s.next[i] } else { None };
            if has && column.is_none() {
                return false;
            }
            let tx =
                column.map_or(0.0, |c| self.problem.tx_row(i)[c]) * self.per_packet.packet_bits;
            let e = self
                .per_packet
                .type_energy(own, inflow, out, tx, aggregates);
            s.out[i] = out;
            s.energy[i] = e.energy_j;
            s.load[i] = e.load_bits;
            if let Some(k) = s.next[i].filter(|&k| k < n) {
                if has {
                    self.inputs[k] += 1;
                    self.inflow[k] += out;
                }
                self.pending[k] -= 1;
                if self.pending[k] == 0 {
                    self.queue.push(k);
                }
            }
            if !has {
                s.next[i] = None;
            }
        }
        done == n
    }

    /// The weighted objective change if type `z`'s UAV energies were `scratch`'s, and whether
    /// (bw) and every battery still hold for every UAV whose load or energy grows.
    fn assess(&self, z: usize) -> (f64, bool) {
        let problem = self.problem;
        let capacity = problem.radio().capacity_bits();
        let mut delta = 0.0;
        for i in 0..problem.n() {
            let (old, new) = (self.types[z].energy[i], self.scratch.energy[i]);
            if old == new && self.types[z].load[i] == self.scratch.load[i] {
                continue;
            }
            delta += problem.energy_weight(i) * (new - old);
            // A UAV whose load or energy does not grow keeps what held before.
            let (old_load, new_load) = (self.types[z].load[i], self.scratch.load[i]);
            if new_load > old_load && self.total_load[i] - old_load + new_load > capacity {
                return (delta, false);
            }
            if let Some(b) = problem.uavs()[i].battery_j {
                if new > old && self.total_energy[i] - old + new > b * (1.0 - MARGIN) {
                    return (delta, false);
                }
            }
        }
        (delta, true)
    }

    /// Keeps `scratch` as type `z`'s state.
    fn accept(&mut self, z: usize) {
        for i in 0..self.problem.n() {
            self.total_energy[i] += self.scratch.energy[i] - self.types[z].energy[i];
            self.total_load[i] += self.scratch.load[i] - self.types[z].load[i];
        }
        std::mem::swap(&mut self.types[z], &mut self.scratch);
    }

    /// Whether `k` sends, following the links, into `i` (so `i -> k` would close a cycle).
    fn reaches(&self, z: usize, mut k: usize, i: usize) -> bool {
        let n = self.problem.n();
        for _ in 0..=n {
            if k == i {
                return true;
            }
            match self.types[z].next[k] {
                Some(c) if c < n => k = c,
                _ => return false,
            }
        }
        true
    }
}

/// Improves `routing` (a plan of `problem` that passes the checker) by single re-pointed
/// streams until no move lowers the objective, `deadline` passes or `stop` is raised; the moves
/// tried for a stream are its sender's nearest base and the `CANDIDATES` nearest UAVs (first
/// improvement).
/// Returns the improved routing, or `None` when no move was taken.
pub(crate) fn polish(
    problem: &Problem,
    routing: &Routing,
    deadline: Instant,
    stop: &AtomicBool,
) -> Option<Routing> {
    let (n, m) = (problem.n(), problem.m());
    let mut search = Search::new(problem, routing)?;
    let near: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            let row = problem.tx_row(i);
            let mut ks: Vec<usize> = (0..n).filter(|&k| k != i).collect();
            ks.sort_by(|&a, &b| row[a].total_cmp(&row[b]));
            ks.truncate(CANDIDATES);
            ks
        })
        .collect();
    let mut moved = false;
    let mut targets: Vec<usize> = Vec::with_capacity(CANDIDATES + 1);
    loop {
        let mut improved = false;
        // A move must gain more than rounding: 1e-12 of the fleet's energy.
        let least_gain = 1e-12 * search.total_energy.iter().sum::<f64>();
        for z in 0..m {
            for (i, near_i) in near.iter().enumerate() {
                if Instant::now() >= deadline || stop.load(Ordering::Relaxed) {
                    return moved.then(|| to_routing(problem, &search));
                }
                let Some(current) = search.types[z].next[i] else {
                    continue;
                };
                targets.clear();
                targets.push(n);
                targets.extend(near_i.iter().copied().filter(|&k| !search.reaches(z, k, i)));
                for &c in targets.iter().filter(|&&c| c != current) {
                    search.scratch.next.clone_from(&search.types[z].next);
                    search.scratch.next[i] = Some(c);
                    // A UAV that carried nothing of z becomes a relay to its nearest base.
                    if c < n && search.scratch.next[c].is_none() {
                        search.scratch.next[c] = Some(n);
                    }
                    if !search.flows(z) {
                        continue;
                    }
                    let (delta, fits) = search.assess(z);
                    if fits && delta < -least_gain {
                        search.accept(z);
                        improved = true;
                        moved = true;
                        break;
                    }
                }
            }
        }
        if !improved {
            return moved.then(|| to_routing(problem, &search));
        }
    }
}

/// The routing of the search's state (base links to each sender's nearest base).
fn to_routing(problem: &Problem, search: &Search) -> Routing {
    let (n, m) = (problem.n(), problem.m());
    let mut routing = Routing::new(n, m);
    for z in 0..m {
        for i in 0..n {
            let to = search.types[z].next[i].map(|c| problem.node_of_column(i, c));
            routing.set(i, z, to);
        }
    }
    routing
}
