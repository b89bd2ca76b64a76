//! Coupling of the data types: they share only each UAV's bandwidth (bw) and battery, so the
//! search is a best-first branch and bound over how those are split between the types.
//!
//! A node holds constraints "the types in Y together use at most c of UAV i's load (or
//! energy)". Its relaxation solves every type exactly and independently, each within the
//! tightest cap any constraint puts on it alone, lowered by what the other types must use
//! there in every forest (their reserve), so the sum of the optima is a lower bound of the
//! node; at the root, column generation ([`master`], [`Prices`]) raises it to the Lagrangian
//! dual of the UAVs' limits. If the types' forests together respect every UAV's limits, the
//! node is solved; otherwise the most violated constraint (i, Y, c), with usage u_z of the most
//! demanding type z and U of the others, splits at t between c - U and u_z: "z uses at most t"
//! or "the others use at most c - t". Every plan lies in one child and the current combination
//! in neither (the second child may need further splits of its own, over fewer types), so the
//! search is exact and finite. Incumbents come from the nodes, from solving the types one after
//! another within the capacity the earlier ones left (`first_plans`), from the best fitting
//! combination of known forests (`combine`), and from polishing each new one type by type.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

use super::costs::Costs;
use super::forest::TypeData;
use super::greedy;
use super::lagrange::{self, Prices};
use super::master::{self, Column};
use super::memo::{Memo, Recall};
use super::single::{TypeOutcome, TypeSolution, TypeSolver};
use super::split::{branch, fits, worst_violation, Resource, Split};
use super::subset::Caps;
use super::Budget;

/// Most column-generation rounds (master LP, then one priced DP per type) at the root and at
/// every other node.
const ROOT_ITERATIONS: usize = 20;
/// None below the root: measured on the bench's coupled instances, every round cost more DP
/// time than the nodes its bound closed (n10-t2-tightbw-nobat-s2: 0 rounds 0.44 s, 1 round
/// 1.1 s, 8 rounds 2.3 s); the nodes still search their known columns for plans.
const NODE_ITERATIONS: usize = 0;

/// Most columns per type a node hands to its children.
const KEPT_COLUMNS: usize = 40;

/// Most partial combinations the search over known columns visits per call.
const COMBINE_STEPS: usize = 20_000;

/// Above this many sensors in some type, the search starts with quick plans from the local
/// search (below it the exact relaxation is faster than the local search).
const QUICK_PLAN_SENSORS: usize = 10;

/// An open node: its constraints, a lower bound, the per-type solutions it starts from (its
/// parent's), and the columns (type, index into the pool) its master LP starts from.
#[derive(Debug)]
struct Node {
    bound_j: f64,
    id: u64,
    splits: Vec<Split>,
    sols: Vec<TypeSolution>,
    cols: Vec<(usize, usize)>,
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

/// The least outflow (packets) of any subtree of type `t` in a fleet of `n`: by induction on
/// the height h, every subtree sends at least F_h, with F_0 the least sensor's own packets (a
/// leaf) and F_h = min(F_(h-1) (a relay), gamma (o_min + F_(h-1)) (an aggregating sensor),
/// 2 gamma F_(h-1) (an aggregator of two subtrees)); heights stay below n.
fn least_outflow(t: &TypeData, n: usize) -> f64 {
    let o_min = t
        .own
        .iter()
        .copied()
        .filter(|&o| o > 0.0)
        .fold(f64::INFINITY, f64::min);
    if !o_min.is_finite() {
        return 0.0;
    }
    let g = t.gamma;
    let mut f = o_min;
    for _ in 0..n {
        f = f.min(g * (o_min + f)).min(2.0 * g * f);
    }
    f
}

/// Per-type caps and weights, rebuilt for every solve.
struct Scratch {
    /// `reserve_load[z][i]`, `reserve_energy[z][i]`: the least load (bit) and energy (J) type z
    /// needs at UAV i in every forest (a sensor is a leaf, or aggregates at least one child's
    /// least outflow with its own data, and sends over its cheapest link); the other types'
    /// caps at i are lowered by it.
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
            let floor = least_outflow(t, n);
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
                // A sensor is a leaf (sends o) or, with a child (at least `floor` packets in),
                // an aggregator (sends gamma (o + in)).
                let agg_out = t.gamma * (o + floor);
                rl[i] = costs.packet_bits * o.min(floor + agg_out);
                let leaf = costs.sense_pp * o + cheapest * o;
                let agg = costs.sense_pp * o
                    + costs.process_pp * (o + floor)
                    + costs.receive_pp * floor
                    + cheapest * agg_out;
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
            Some(p) => p.weights(z, &mut self.weight, &mut self.price),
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
    /// Every forest the search has produced, per type (the columns of the master LPs).
    pool: Vec<Vec<TypeSolution>>,
    /// Index of each pooled forest by its parent codes, per type.
    index: Vec<HashMap<Vec<u8>, usize>>,
    /// The unpriced solves so far, per type.
    memo: Vec<Memo>,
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
            let recalled = self.memo[z].recall(
                &self.scratch.load,
                &self.scratch.energy,
                threshold,
                &self.pool[z],
            );
            let outcome = match recalled {
                Recall::Optimum(k) => TypeOutcome::Solved(self.pool[z][k].clone()),
                Recall::NoneBelow => TypeOutcome::NoneBelow,
                Recall::Unknown => {
                    let outcome = self.solve_type(z, &node.splits, None, threshold);
                    let found = match &outcome {
                        TypeOutcome::Solved(sol) => Some(Some(self.pooled(z, sol).0)),
                        TypeOutcome::NoneBelow => Some(None),
                        TypeOutcome::Stopped(_) => None,
                    };
                    if let Some(found) = found {
                        // solve_type left the node's caps for z in the scratch.
                        self.memo[z].remember(
                            &self.scratch.load,
                            &self.scratch.energy,
                            threshold,
                            found,
                        );
                    }
                    outcome
                }
            };
            match outcome {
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

    /// The pool index of forest `sol` of type z, adding it when new; and whether it was new.
    fn pooled(&mut self, z: usize, sol: &TypeSolution) -> (usize, bool) {
        if let Some(&k) = self.index[z].get(&sol.parent) {
            return (k, false);
        }
        let k = self.pool[z].len();
        self.pool[z].push(sol.clone());
        self.index[z].insert(sol.parent.clone(), k);
        (k, true)
    }

    /// Raises `bound` by column generation: the master LP over the node's known forests
    /// prices the coupling rows, every type's DP at those prices gives a Lagrangian bound and
    /// a new forest, until no type finds a forest the LP has not seen (the bound is then the
    /// LP's, the best the prices can give) or `iterations` rounds. Offers every combination
    /// of priced forests, and the best combination of known forests. Returns Dead when the
    /// bound reaches the incumbent.
    fn generate(
        &mut self,
        node: &mut Node,
        plain: &[TypeSolution],
        bound: &mut f64,
        iterations: usize,
    ) -> Result<(), Halt> {
        let m = self.solvers.len();
        let rows = lagrange::rows(self.costs, m, &node.splits);
        let limits: Vec<f64> = rows.iter().map(|r| r.limit).collect();
        // The node's columns: the inherited ones that fit its caps, and its plain optima.
        let mut active: Vec<(usize, usize)> = Vec::new();
        for (z, plain_z) in plain.iter().enumerate() {
            self.scratch.set(self.costs, &node.splits, z, None);
            for &(y, k) in &node.cols {
                let fit = fits(&self.pool[y][k], &self.scratch.load, &self.scratch.energy);
                if y == z && fit {
                    active.push((y, k));
                }
            }
            let (k, _) = self.pooled(z, plain_z);
            if !active.contains(&(z, k)) {
                active.push((z, k));
            }
        }
        let plain_sum: f64 = plain.iter().map(|s| s.energy_j).sum();
        let big_m = 1e3 * plain_sum.max(1e-9);
        let mut columns: Vec<Column> = Vec::new();
        let mut weights = Vec::new();
        for _ in 0..iterations {
            columns.clear();
            columns.extend(active.iter().map(|&(z, k)| {
                let sol = &self.pool[z][k];
                Column {
                    z,
                    cost: sol.energy_j,
                    usage: rows.iter().map(|r| lagrange::usage(sol, r)).collect(),
                }
            }));
            let Some(lp) = master::solve(m, &limits, &columns, big_m) else {
                break;
            };
            weights.clone_from(&lp.x);
            let prices = Prices {
                rows: rows.clone(),
                price: lp.price,
            };
            let charge = prices.charge();
            let target = self.target();
            let mut values = 0.0;
            let mut priced = Vec::with_capacity(m);
            for (z, plain_z) in plain.iter().enumerate() {
                // The other types' priced values are at least their plain optima.
                let others = plain_sum - plain_z.energy_j;
                let threshold = target + charge - others;
                match self.solve_type(z, &node.splits, Some(&prices), threshold) {
                    TypeOutcome::Solved(sol) => {
                        values += sol.value;
                        priced.push(sol);
                    }
                    // No priced forest below the threshold: the bound reaches the target.
                    TypeOutcome::NoneBelow => return Err(Halt::Dead),
                    TypeOutcome::Stopped(_) => return Err(Halt::Stopped(None)),
                }
            }
            let lagrangian = values - charge;
            *bound = bound.max(lagrangian);
            if *bound >= self.target() {
                return Err(Halt::Dead);
            }
            let refs: Vec<&TypeSolution> = priced.iter().collect();
            self.offer(&refs);
            let mut new = false;
            for (z, sol) in priced.iter().enumerate() {
                let (k, fresh) = self.pooled(z, sol);
                if !active.contains(&(z, k)) {
                    active.push((z, k));
                    new = true;
                }
                new |= fresh;
            }
            if !new {
                break;
            }
        }
        self.combine(&active, &rows);
        if *bound >= self.target() {
            return Err(Halt::Dead);
        }
        // Hand on the columns the last LP used, then the newest, at most KEPT_COLUMNS per type.
        let mut kept: Vec<(usize, usize)> = Vec::new();
        for z in 0..m {
            let mut of_z: Vec<(usize, usize)> = active
                .iter()
                .enumerate()
                .filter(|(_, c)| c.0 == z)
                .map(|(j, &c)| (j, c))
                .filter(|(j, _)| weights.get(*j).is_some_and(|&x| x > 1e-9))
                .map(|(_, c)| c)
                .collect();
            for &c in active.iter().rev().filter(|c| c.0 == z) {
                if of_z.len() >= KEPT_COLUMNS {
                    break;
                }
                if !of_z.contains(&c) {
                    of_z.push(c);
                }
            }
            kept.extend(of_z);
        }
        node.cols = kept;
        Ok(())
    }

    /// The cheapest choice of one known forest per type among `active` that respects the
    /// UAVs' limits and the node's `rows`, offered as an incumbent (a depth-first search in
    /// order of energy, at most [`COMBINE_STEPS`] steps).
    fn combine(&mut self, active: &[(usize, usize)], rows: &[Split]) {
        let m = self.solvers.len();
        let mut by_type: Vec<Vec<usize>> = vec![Vec::new(); m];
        for &(z, k) in active {
            by_type[z].push(k);
        }
        for (z, ks) in by_type.iter_mut().enumerate() {
            ks.sort_by(|&a, &b| {
                self.pool[z][a]
                    .energy_j
                    .total_cmp(&self.pool[z][b].energy_j)
            });
        }
        if by_type.iter().any(Vec::is_empty) {
            return;
        }
        // Least energy of the types after z.
        let mut rest = vec![0.0; m + 1];
        for z in (0..m).rev() {
            rest[z] = rest[z + 1] + self.pool[z][by_type[z][0]].energy_j;
        }
        let mut used = vec![0.0; rows.len()];
        let mut pick = vec![0usize; m];
        let mut best: Option<(f64, Vec<usize>)> = None;
        let target = self.best.as_ref().map_or(f64::INFINITY, |(e, _)| *e);
        let mut steps = 0;
        combine_from(
            &self.pool, &by_type, rows, &rest, 0, 0.0, &mut used, &mut pick, &mut best, target,
            &mut steps,
        );
        if let Some((_, pick)) = best {
            let sols: Vec<TypeSolution> = pick
                .iter()
                .enumerate()
                .map(|(z, &k)| self.pool[z][k].clone())
                .collect();
            let refs: Vec<&TypeSolution> = sols.iter().collect();
            self.offer(&refs);
        }
    }

    /// Improves the incumbent type by type: each type re-solved exactly within what the other
    /// types' forests leave of every UAV's limits, until no type improves.
    fn polish(&mut self) -> Result<(), Halt> {
        let (m, n) = (self.solvers.len(), self.costs.n);
        let mut stale = 0;
        let mut z = 0;
        while stale < m {
            let Some((_, sols)) = self.best.as_ref() else {
                return Ok(());
            };
            let current = sols[z].energy_j;
            let mut load = vec![self.costs.capacity_limit; n];
            let mut energy = self.costs.battery_limit.clone();
            for (y, s) in sols.iter().enumerate() {
                if y != z {
                    for i in 0..n {
                        load[i] -= s.load_bits[i];
                        energy[i] -= s.uav_energy_j[i];
                    }
                }
            }
            self.scratch.set(self.costs, &[], z, None);
            self.scratch.load.copy_from_slice(&load);
            self.scratch.energy.copy_from_slice(&energy);
            let caps = self.scratch.caps();
            match self.solvers[z].solve(self.costs, caps, current, self.budget) {
                TypeOutcome::Solved(sol) if sol.energy_j < current => {
                    let mut next: Vec<TypeSolution> =
                        self.best.as_ref().map(|b| b.1.clone()).unwrap_or_default();
                    next[z] = sol;
                    let refs: Vec<&TypeSolution> = next.iter().collect();
                    self.offer(&refs);
                    stale = 0;
                }
                TypeOutcome::Stopped(_) => return Err(Halt::Stopped(None)),
                _ => stale += 1,
            }
            z = (z + 1) % m;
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

/// The depth-first search of [`Search::combine`] from type `z` with energy `spent` so far.
#[allow(clippy::too_many_arguments)]
fn combine_from(
    pool: &[Vec<TypeSolution>],
    by_type: &[Vec<usize>],
    rows: &[Split],
    rest: &[f64],
    z: usize,
    spent: f64,
    used: &mut [f64],
    pick: &mut [usize],
    best: &mut Option<(f64, Vec<usize>)>,
    target: f64,
    steps: &mut usize,
) {
    if z == by_type.len() {
        if best.as_ref().is_none_or(|(b, _)| spent < *b) {
            *best = Some((spent, pick.to_vec()));
        }
        return;
    }
    for &k in &by_type[z] {
        *steps += 1;
        if *steps > COMBINE_STEPS {
            return;
        }
        let sol = &pool[z][k];
        let limit = best.as_ref().map_or(target, |(b, _)| b.min(target));
        // Sorted by energy: no later forest of this type does better.
        if spent + sol.energy_j + rest[z + 1] >= limit {
            return;
        }
        let fits = rows
            .iter()
            .zip(used.iter())
            .all(|(r, &u)| r.types >> z & 1 == 0 || u + lagrange::usage(sol, r) <= r.limit);
        if !fits {
            continue;
        }
        for (r, u) in rows.iter().zip(used.iter_mut()) {
            if r.types >> z & 1 == 1 {
                *u += lagrange::usage(sol, r);
            }
        }
        pick[z] = k;
        combine_from(
            pool,
            by_type,
            rows,
            rest,
            z + 1,
            spent + sol.energy_j,
            used,
            pick,
            best,
            target,
            steps,
        );
        for (r, u) in rows.iter().zip(used.iter_mut()) {
            if r.types >> z & 1 == 1 {
                *u -= lagrange::usage(sol, r);
            }
        }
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
    let solvers_len = solvers.len();
    let scratch = Scratch::new(costs, solvers);
    let mut search = Search {
        costs,
        solvers,
        budget,
        scratch,
        best: None,
        pool: vec![Vec::new(); solvers_len],
        index: vec![HashMap::new(); solvers_len],
        memo: (0..solvers_len).map(|_| Memo::default()).collect(),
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
    let mut heap = BinaryHeap::new();
    heap.push(Node {
        bound_j: search.solvers.iter().map(TypeSolver::forest_bound).sum(),
        id: 0,
        splits: Vec::new(),
        sols: Vec::new(),
        cols: Vec::new(),
    });
    let mut next_id = 0u64;
    // Least bound of the nodes that could not be evaluated (a type beyond the tracking limit).
    let mut unresolved = f64::INFINITY;
    // Best first; a node is evaluated when it is taken from the heap (children inherit their
    // parent's bound), so that a better incumbent found meanwhile prunes it unevaluated.
    // Until there is an incumbent the search dives: one child of every node is taken next.
    let mut dive: Option<Node> = None;
    let mut dives = 0usize;
    while let Some(mut node) = dive.take().or_else(|| {
        dives += 1;
        heap.pop()
    }) {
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
                if search.budget.exhausted() {
                    return stopped(search.best, &heap, b.min(unresolved));
                }
                // A type beyond the DP's tracking limit: the node keeps its bound and the
                // search goes on with the others.
                unresolved = unresolved.min(b);
                continue;
            }
        };
        let mut bound = node.bound_j.max(plain.iter().map(|s| s.energy_j).sum());
        let refs: Vec<&TypeSolution> = plain.iter().collect();
        let Some(split) = worst_violation(costs, &refs, &node.splits) else {
            // The plain relaxation's combination is a plan: the node is solved.
            search.offer(&refs);
            continue;
        };
        if root {
            if !quick_first {
                // The independent optima conflict: quick plans too (they often fit where the
                // exact sequential ones do not).
                let _ = search.first_plans(None, true);
            }
            // A stop that is not the budget's is a type beyond the tracking limit: the plans
            // of this heuristic are skipped, the search goes on.
            let halted = search.first_plans(None, false).is_err();
            if halted && search.budget.exhausted() {
                return stopped(search.best, &heap, bound);
            }
        }
        let before = search.best.as_ref().map(|b| b.0);
        let iterations = if root {
            ROOT_ITERATIONS
        } else {
            NODE_ITERATIONS
        };
        match search.generate(&mut node, &plain, &mut bound, iterations) {
            Ok(()) => {}
            Err(Halt::Dead) => continue,
            Err(Halt::Stopped(_)) if search.budget.exhausted() => {
                return stopped(search.best, &heap, bound.min(unresolved))
            }
            // Beyond the tracking limit while pricing: the bound reached so far stands.
            Err(Halt::Stopped(_)) => {}
        }
        if search.best.as_ref().map(|b| b.0) != before {
            let halted = search.polish().is_err();
            if halted && search.budget.exhausted() {
                return stopped(search.best, &heap, bound.min(unresolved));
            }
        }
        let diving = search.best.is_none();
        // Dives alternate which child they follow (they often end in a dead child).
        let first = dives % 2;
        for (k, child) in branch(&refs, split).into_iter().enumerate() {
            let mut splits = node.splits.clone();
            splits.push(child);
            next_id += 1;
            let child = Node {
                bound_j: bound,
                id: next_id,
                splits,
                sols: plain.clone(),
                cols: node.cols.clone(),
            };
            if diving && k == first {
                dive = Some(child);
            } else {
                heap.push(child);
            }
        }
        if search.budget.exhausted() {
            let diving_j = dive.as_ref().map_or(f64::INFINITY, |d| d.bound_j);
            return stopped(search.best, &heap, unresolved.min(diving_j));
        }
    }
    if unresolved < search.target() {
        return stopped(search.best, &heap, unresolved);
    }
    finished(search.best)
}

/// The outcome of a search that closed every node: the incumbent is optimal, or there is no
/// plan.
fn finished(best: Option<(f64, Vec<TypeSolution>)>) -> Coupled {
    match best {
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
    fn least_outflow_by_hand() {
        // Sensors send 5 packets. gamma = 0.6: an aggregating sensor sends at least
        // 0.6 * (5 + 5) = 6 and an aggregator of two subtrees 2 * 0.6 * 5 = 6, both above a
        // leaf's 5, so 5 at every height.
        let t = TypeData::new(10, 0b1011, 5.0, 0.6);
        assert!((least_outflow(&t, 10) - 5.0).abs() < 1e-12);
        // gamma = 0.4: two subtrees of 5 aggregate to 0.8 * 5 = 4 (below 0.4 * (5 + 5) = 4 too),
        // and every further height multiplies by 0.8 (0.8 f < 0.4 (5 + f) while f < 5): with 3
        // UAVs, 5 * 0.8^3 = 2.56.
        let t = TypeData::new(3, 0b111, 5.0, 0.4);
        assert!((least_outflow(&t, 3) - 2.56).abs() < 1e-12);
        // No sensor: nothing flows.
        assert_eq!(least_outflow(&TypeData::new(3, 0, 5.0, 0.4), 3), 0.0);
    }

    #[test]
    fn permutations_of_three() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![0, 1, 2]);
        assert_eq!(p[5], vec![2, 1, 0]);
    }
}
