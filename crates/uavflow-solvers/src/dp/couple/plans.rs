//! Incumbents of the coupled search: the types solved one after another within what the
//! earlier ones left (exactly, or by the local search), and each new incumbent polished type by
//! type.

use super::super::greedy;
use super::super::lagrange::Prices;
use super::super::single::{TypeOutcome, TypeSolution};
use super::{Halt, Search};

impl Search<'_, '_, '_> {
    /// Improves the incumbent type by type: each type re-solved exactly within what the other
    /// types' forests leave of every UAV's limits, until no type improves.
    pub(super) fn polish(&mut self) -> Result<(), Halt> {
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
            self.scratch.set(self.costs, &[], &[], z, None);
            self.scratch.load.copy_from_slice(&load);
            self.scratch.energy.copy_from_slice(&energy);
            // No probing: the type's own forest fits these caps, so their optimum is at
            // most `current`, the threshold, and runs below it mostly find nothing.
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
    pub(super) fn first_plans(&mut self, prices: Option<&Prices>, quick: bool) -> Result<(), Halt> {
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
                self.scratch.set(self.costs, &[], &[], z, prices);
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
                } else if prices.is_none() {
                    // Only a plan below the incumbent is worth finding: the types solved so
                    // far count with their forests, the rest with their bounds.
                    let rest: f64 = order[k + 1..]
                        .iter()
                        .map(|&y| self.solvers[y].forest_bound())
                        .sum();
                    let done: f64 = sols.iter().flatten().map(|s| s.energy_j).sum();
                    let threshold = self.target() - done - rest;
                    let probe = self.probe_from(z, threshold);
                    self.solvers[z].solve_probing(self.costs, caps, threshold, probe, self.budget)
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

/// Every order of the types 0..m.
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
