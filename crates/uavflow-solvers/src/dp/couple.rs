//! Coupling of the data types: they share only each UAV's bandwidth (bw) and battery, so the
//! search is a best-first branch and bound over how those are split between the types.
//!
//! A node holds constraints "the types in Y together use at most c of UAV i's load (or
//! energy)". Its relaxation solves every type exactly and independently, each within the
//! tightest cap any constraint puts on it alone, so the sum of the optima is a lower bound of
//! the node; Lagrangian prices ([`Prices`]) on the UAVs' limits strengthen the bound. If the
//! types' forests together respect every UAV's limits, the node is solved; otherwise the most
//! violated constraint (i, Y, c), with usage u_z of the most demanding type z and U of the
//! others, splits at t between c - U and u_z: "z uses at most t" or "the others use at most
//! c - t". Every plan lies in one child and the current combination in neither (the second
//! child may need further splits of its own, over fewer types), so the search is exact and
//! finite. Incumbents come from the nodes and from solving the types one after another within
//! the capacity the earlier ones left (`first_plans`).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::costs::Costs;
use super::greedy;
use super::lagrange::Prices;
use super::single::{TypeOutcome, TypeSolution, TypeSolver};
use super::split::{branch, fits, worst_violation, Resource, Split};
use super::subset::Caps;
use super::Budget;

/// Subgradient iterations at the root and at every other node.
const ROOT_ITERATIONS: usize = 12;
const NODE_ITERATIONS: usize = 3;

/// Above this many sensors in some type, the search starts with quick plans from the local
/// search (below it the exact relaxation is faster than the local search).
const QUICK_PLAN_SENSORS: usize = 10;

/// An open node: its constraints, a lower bound, the per-type solutions it starts from, and
/// its prices.
#[derive(Debug)]
struct Node {
    bound_j: f64,
    id: u64,
    splits: Vec<Split>,
    sols: Vec<TypeSolution>,
    prices: Prices,
}

impl PartialEq for Node {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Node {
    /// Smallest bound first (a max-heap of the reverse), then the oldest node.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .bound_j
            .total_cmp(&self.bound_j)
            .then(other.id.cmp(&self.id))
    }
}

/// What the coupled search ended with.
#[derive(Debug)]
pub(super) enum Coupled {
    /// Proven optimal forests, one per type.
    Optimal(Vec<TypeSolution>),
    /// Stopped by a limit with the best combination found and a lower bound (J).
    Stopped {
        /// The incumbent, if any.
        best: Option<Vec<TypeSolution>>,
        /// Proven lower bound on the optimum, J.
        bound_j: f64,
    },
    /// No combination respects every UAV's limits.
    Infeasible,
}

/// Per-type caps and weights, rebuilt for every solve.
struct Scratch {
    /// `reserve_load[z][i]`, `reserve_energy[z][i]`: the least load (bit) and energy (J) type z
    /// needs at UAV i in every forest (a sensor sends at least gamma * rate packets over its
    /// cheapest link); the other types' caps at i are lowered by it.
    reserve_load: Vec<Vec<f64>>,
    reserve_energy: Vec<Vec<f64>>,
    load: Vec<f64>,
    energy: Vec<f64>,
    weight: Vec<f64>,
    price: Vec<f64>,
}

impl Scratch {
    fn new(costs: &Costs, solvers: &[TypeSolver]) -> Scratch {
        let n = costs.n;
        let mut reserve_load = Vec::new();
        let mut reserve_energy = Vec::new();
        for s in solvers {
            let t = &s.data;
            let mut rl = vec![0.0; n];
            let mut re = vec![0.0; n];
            for i in 0..n {
                let o = t.own[i];
                if o <= 0.0 {
                    continue;
                }
                let cheapest = (0..=n)
                    .filter(|&j| j != i)
                    .map(|j| costs.tx(i, j))
                    .fold(f64::INFINITY, f64::min);
                // Leaf: sends o; aggregator: processes at least o and sends at least gamma * o.
                let least_out = o * t.gamma.min(1.0);
                rl[i] = costs.packet_bits * least_out;
                let leaf = costs.sense_pp * o + cheapest * o;
                let agg = costs.sense_pp * o + costs.process_pp * o + cheapest * least_out;
                re[i] = leaf.min(agg);
            }
            reserve_load.push(rl);
            reserve_energy.push(re);
        }
        Scratch {
            reserve_load,
            reserve_energy,
            load: vec![0.0; n],
            energy: vec![0.0; n],
            weight: vec![1.0; n],
            price: vec![0.0; n],
        }
    }

    fn caps(&self) -> Caps<'_> {
        Caps {
            load_bits: &self.load,
            energy_j: &self.energy,
            energy_weight: &self.weight,
            load_price: &self.price,
        }
    }

    /// The caps of type z under `splits`: the UAVs' limits, lowered by every split that
    /// contains z; and the weights of `prices` (none when `None`).
    fn set(&mut self, costs: &Costs, splits: &[Split], z: usize, prices: Option<&Prices>) {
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
            Some(p) => p.weights(&mut self.weight, &mut self.price),
            None => {
                self.weight.iter_mut().for_each(|w| *w = 1.0);
                self.price.iter_mut().for_each(|p| *p = 0.0);
            }
        }
    }
}

/// The search in progress.
struct Search<'a, 'b, 'o> {
    costs: &'a Costs,
    solvers: &'a mut [TypeSolver],
    budget: &'b mut Budget<'o>,
    scratch: Scratch,
    best: Option<(f64, Vec<TypeSolution>)>,
}

/// Why a node's evaluation ended early.
enum Halt {
    /// Pruned or infeasible.
    Dead,
    /// Budget exhausted (or a type beyond the DP's tracking limit), with a lower bound on the
    /// node when one is known, J.
    Stopped(Option<f64>),
}

impl Search<'_, '_, '_> {
    /// Largest value a node may have and still hold a better plan.
    fn target(&self) -> f64 {
        self.best
            .as_ref()
            .map_or(f64::INFINITY, |(e, _)| self.budget.prune_at(*e))
    }

    /// Offers a combination: kept as the incumbent when it respects every UAV's limits and is
    /// cheaper.
    fn offer(&mut self, sols: &[&TypeSolution]) {
        if worst_violation(self.costs, sols, &[]).is_some() {
            return;
        }
        let e: f64 = sols.iter().map(|s| s.energy_j).sum();
        if self.best.as_ref().is_none_or(|(b, _)| e < *b) {
            self.best = Some((e, sols.iter().map(|&s| s.clone()).collect()));
        }
    }

    /// Solves type z within `splits` (priced by `prices`) below `threshold`.
    fn solve_type(
        &mut self,
        z: usize,
        splits: &[Split],
        prices: Option<&Prices>,
        threshold: f64,
    ) -> TypeOutcome {
        self.scratch.set(self.costs, splits, z, prices);
        let caps = self.scratch.caps();
        self.solvers[z].solve(self.costs, caps, threshold, self.budget)
    }

    /// The node's plain relaxation: every type within its caps (a parent's forest is kept when
    /// it fits them). Returns the solutions or why the node ended.
    fn relax(&mut self, node: &Node) -> Result<Vec<TypeSolution>, Halt> {
        let m = self.solvers.len();
        let mut sols: Vec<TypeSolution> = node.sols.clone();
        for z in 0..m {
            self.scratch.set(self.costs, &node.splits, z, None);
            if sols
                .get(z)
                .is_some_and(|s| fits(s, &self.scratch.load, &self.scratch.energy))
            {
                continue;
            }
            let others: f64 = (0..m)
                .filter(|&y| y != z)
                .filter_map(|y| sols.get(y).map(|s| s.energy_j))
                .sum();
            let threshold = self.target() - others;
            match self.solve_type(z, &node.splits, None, threshold) {
                TypeOutcome::Solved(sol) => {
                    if z < sols.len() {
                        sols[z] = sol;
                    } else {
                        sols.push(sol);
                    }
                }
                TypeOutcome::NoneBelow => return Err(Halt::Dead),
                TypeOutcome::Stopped(bound) => {
                    // Every other type costs at least its parent's forest or its own bound.
                    let known = bound.map(|b| {
                        let others: f64 = (0..m)
                            .filter(|&y| y != z)
                            .map(|y| {
                                sols.get(y)
                                    .map_or(self.solvers[y].forest_bound(), |s| s.energy_j)
                            })
                            .sum();
                        b + others
                    });
                    return Err(Halt::Stopped(known));
                }
            }
        }
        Ok(sols)
    }

    /// Raises `bound` by subgradient steps on the node's prices; offers every combination the
    /// priced DPs produce. Returns Dead when the bound reaches the incumbent.
    fn price(
        &mut self,
        node: &mut Node,
        plain: &[TypeSolution],
        bound: &mut f64,
        iterations: usize,
    ) -> Result<(), Halt> {
        let m = self.solvers.len();
        let plain_sum: f64 = plain.iter().map(|s| s.energy_j).sum();
        let mut stalls = 0;
        for _ in 0..iterations {
            let charge = node.prices.charge(self.costs);
            let target = self.target();
            let mut values = Vec::with_capacity(m);
            let mut priced = Vec::with_capacity(m);
            for (z, plain_z) in plain.iter().enumerate() {
                // The other types' priced values are at least their plain optima.
                let others = plain_sum - plain_z.energy_j;
                let threshold = target + charge - others;
                let prices = node.prices.clone();
                match self.solve_type(z, &node.splits, Some(&prices), threshold) {
                    TypeOutcome::Solved(sol) => {
                        values.push(sol.value);
                        priced.push(sol);
                    }
                    TypeOutcome::NoneBelow => values.push(threshold),
                    TypeOutcome::Stopped(_) => return Err(Halt::Stopped(None)),
                }
            }
            let lagrangian = values.iter().sum::<f64>() - charge;
            if lagrangian > *bound {
                *bound = lagrangian;
                stalls = 0;
            } else {
                stalls += 1;
                if stalls >= 2 {
                    node.prices.step *= 0.5;
                    stalls = 0;
                }
            }
            if *bound >= self.target() {
                return Err(Halt::Dead);
            }
            if priced.len() < m {
                return Ok(());
            }
            let refs: Vec<&TypeSolution> = priced.iter().collect();
            self.offer(&refs);
            let estimate = self
                .best
                .as_ref()
                .map_or(1.05 * bound.max(plain_sum), |(e, _)| *e);
            node.prices.update(self.costs, &refs, lagrangian, estimate);
        }
        Ok(())
    }

    /// Plans from solving the types one after another, each within the load and energy the
    /// earlier ones left, in every order (or m cyclic orders beyond three types): exactly by the
    /// DP (priced by `prices`), or with `quick` by the local search of [`greedy`].
    fn first_plans(&mut self, prices: Option<&Prices>, quick: bool) -> Result<(), Halt> {
        let m = self.solvers.len();
        let orders: Vec<Vec<usize>> = if m <= 3 {
            permutations(m)
        } else {
            (0..m)
                .map(|s| (0..m).map(|k| (s + k) % m).collect())
                .collect()
        };
        let n = self.costs.n;
        for order in orders {
            let mut used_load = vec![0.0; n];
            let mut used_energy = vec![0.0; n];
            let mut sols: Vec<Option<TypeSolution>> = vec![None; m];
            for (k, &z) in order.iter().enumerate() {
                self.scratch.set(self.costs, &[], z, prices);
                for &y in &order[..k] {
                    for i in 0..n {
                        // Solved types count with what they use, not with their reserve.
                        self.scratch.load[i] += self.scratch.reserve_load[y][i];
                        self.scratch.energy[i] += self.scratch.reserve_energy[y][i];
                    }
                }
                for i in 0..n {
                    self.scratch.load[i] -= used_load[i];
                    self.scratch.energy[i] -= used_energy[i];
                }
                let caps = self.scratch.caps();
                let outcome = if quick {
                    match greedy::plan(self.costs, &self.solvers[z].data, &caps) {
                        Some(sol) => TypeOutcome::Solved(sol),
                        None => TypeOutcome::NoneBelow,
                    }
                } else {
                    self.solvers[z].solve(self.costs, caps, f64::INFINITY, self.budget)
                };
                match outcome {
                    TypeOutcome::Solved(sol) => {
                        for i in 0..n {
                            used_load[i] += sol.load_bits[i];
                            used_energy[i] += sol.uav_energy_j[i];
                        }
                        sols[z] = Some(sol);
                    }
                    TypeOutcome::NoneBelow => break,
                    TypeOutcome::Stopped(_) => return Err(Halt::Stopped(None)),
                }
            }
            if sols.iter().all(Option::is_some) {
                let refs: Vec<&TypeSolution> = sols.iter().flatten().collect();
                self.offer(&refs);
            }
        }
        Ok(())
    }
}

fn permutations(m: usize) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for k in 0..m {
        let mut next = Vec::new();
        for p in &out {
            for pos in 0..=k {
                let mut q = p.clone();
                q.insert(pos, k);
                next.push(q);
            }
        }
        out = next;
    }
    out.sort();
    out
}

/// The coupled search over `solvers` (one per type). `nodes` counts branch-and-bound nodes.
pub(super) fn solve(
    costs: &Costs,
    solvers: &mut [TypeSolver],
    budget: &mut Budget<'_>,
    nodes: &mut u64,
) -> Coupled {
    let n = costs.n;
    let scratch = Scratch::new(costs, solvers);
    let mut search = Search {
        costs,
        solvers,
        budget,
        scratch,
        best: None,
    };
    // A quick incumbent before any exact work when that work may be long, and a bound that
    // holds before any DP finishes.
    let quick_first = search
        .solvers
        .iter()
        .any(|s| s.data.sensors.count_ones() as usize > QUICK_PLAN_SENSORS);
    if quick_first {
        let _ = search.first_plans(None, true);
    }
    let bound_j = search.solvers.iter().map(TypeSolver::forest_bound).sum();
    let mut heap = BinaryHeap::new();
    heap.push(Node {
        bound_j,
        id: 0,
        splits: Vec::new(),
        sols: Vec::new(),
        prices: Prices::zero(n),
    });
    let mut next_id = 0u64;
    while let Some(mut node) = heap.pop() {
        if node.bound_j >= search.target() {
            continue;
        }
        *nodes += 1;
        let root = node.id == 0;
        let plain = match search.relax(&node) {
            Ok(s) => s,
            Err(Halt::Dead) => continue,
            Err(Halt::Stopped(known)) => {
                let b = known.map_or(node.bound_j, |k| k.max(node.bound_j));
                return stopped(search.best, &heap, b);
            }
        };
        let mut bound = node.bound_j.max(plain.iter().map(|s| s.energy_j).sum());
        let refs: Vec<&TypeSolution> = plain.iter().collect();
        let Some(split) = worst_violation(costs, &refs, &node.splits) else {
            // The plain relaxation's combination is a plan: the node is solved.
            search.offer(&refs);
            continue;
        };
        if root && !quick_first {
            // The independent optima conflict: quick plans too (they often fit where the
            // exact sequential ones do not).
            let _ = search.first_plans(None, true);
        }
        if root {
            if let Err(Halt::Stopped(_)) = search.first_plans(None, false) {
                return stopped(search.best, &heap, bound);
            }
        }
        if bound >= search.target() {
            continue;
        }
        let iterations = if root {
            ROOT_ITERATIONS
        } else {
            NODE_ITERATIONS
        };
        match search.price(&mut node, &plain, &mut bound, iterations) {
            Ok(()) => {}
            Err(Halt::Dead) => continue,
            Err(Halt::Stopped(_)) => return stopped(search.best, &heap, bound),
        }
        if root {
            let prices = node.prices.clone();
            if let Err(Halt::Stopped(_)) = search.first_plans(Some(&prices), false) {
                return stopped(search.best, &heap, bound);
            }
            if bound >= search.target() {
                continue;
            }
        }
        for child in branch(&refs, split) {
            let mut splits = node.splits.clone();
            splits.push(child);
            next_id += 1;
            heap.push(Node {
                bound_j: bound,
                id: next_id,
                splits,
                sols: plain.clone(),
                prices: node.prices.clone(),
            });
        }
        if search.budget.exhausted() {
            return stopped(search.best, &heap, f64::INFINITY);
        }
    }
    match search.best {
        Some((_, sols)) => Coupled::Optimal(sols),
        None => Coupled::Infeasible,
    }
}

/// The outcome at a limit: the incumbent and the least bound of the open nodes (and of the
/// node being evaluated, `current_j`).
fn stopped(
    best: Option<(f64, Vec<TypeSolution>)>,
    heap: &BinaryHeap<Node>,
    current_j: f64,
) -> Coupled {
    let open = heap.iter().map(|n| n.bound_j).fold(current_j, f64::min);
    let bound_j = best.as_ref().map_or(open, |(e, _)| open.min(*e));
    Coupled::Stopped {
        best: best.map(|(_, sols)| sols),
        bound_j,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutations_of_three() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![0, 1, 2]);
        assert_eq!(p[5], vec![2, 1, 0]);
    }
}
