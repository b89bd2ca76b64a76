//! Column generation of the coupled search: the pool of every forest found, the master LP
//! over a node's known forests whose prices drive the types' DPs to a Lagrangian bound, and the
//! cheapest fitting choice of known forests as an incumbent.

use super::super::lagrange::{self, Prices};
use super::super::master::{self, Column};
use super::super::single::{TypeOutcome, TypeSolution};
use super::super::split::Split;
use super::{Halt, Node, Search, COMBINE_STEPS, KEPT_COLUMNS};

impl Search<'_, '_, '_> {
    /// The pool index of forest `sol` of type z, adding it when new; and whether it was new.
    pub(super) fn pooled(&mut self, z: usize, sol: &TypeSolution) -> (usize, bool) {
        if let Some(&k) = self.index[z].get(&sol.parent) {
            return (k, false);
        }
        let k = self.pool[z].len();
        self.pool[z].push(sol.clone());
        self.index[z].insert(sol.parent.clone(), k);
        // The pooled copy, and the index's key and value with about two words of table.
        self.pool_bytes += sol.bytes() + sol.parent.len() + 5 * size_of::<usize>();
        (k, true)
    }

    /// Raises `bound` by column generation: the master LP over the node's known forests
    /// prices the coupling rows, every type's DP at those prices gives a Lagrangian bound and
    /// a new forest, until no type finds a forest the LP has not seen (the bound is then the
    /// LP's, the best the prices can give) or `iterations` rounds. Offers every combination
    /// of priced forests, and the best combination of known forests. Returns Dead when the
    /// bound reaches the incumbent.
    pub(super) fn generate(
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
            self.scratch
                .set(self.costs, &node.splits, &node.floors, z, None);
            for &(y, k) in &node.cols {
                if y == z && self.scratch.admits(&self.pool[y][k]) {
                    active.push((y, k));
                }
            }
            let (k, _) = self.pooled(z, plain_z);
            if !active.contains(&(z, k)) {
                active.push((z, k));
            }
            // The incumbent's forest, when it fits the node: with it the master LP has a
            // feasible mix from the first round, so its prices are not the artificial's.
            // Copied only the first time it is pooled.
            let fitting = self
                .best
                .as_ref()
                .map(|(_, sols)| &sols[z])
                .filter(|sol| self.scratch.admits(sol));
            let k = match fitting.map(|sol| (self.index[z].get(&sol.parent).copied(), sol)) {
                Some((Some(k), _)) => Some(k),
                Some((None, sol)) => {
                    let sol = sol.clone();
                    Some(self.pooled(z, &sol).0)
                }
                None => None,
            };
            if let Some(k) = k.filter(|&k| !active.contains(&(z, k))) {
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
                let within = (node.splits.as_slice(), node.floors.as_slice());
                match self.solve_type(z, within, Some(&prices), threshold, None) {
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
    pub(super) fn combine(&mut self, active: &[(usize, usize)], rows: &[Split]) {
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
