//! A quick plan for one type within residual caps, by local search over parent codes: start
//! with every sensor sending straight to the base, then move one UAV at a time to another
//! parent (a UAV that already holds data, or the base) or route it through an idle UAV, keeping
//! a move when it lowers energy plus a penalty on the caps it breaks. Used only for incumbents
//! (every answer is re-checked, and proofs come from the DP).

use super::forest::{ForestCost, TypeData};
use super::single::TypeSolution;
use super::subset::Caps;
use crate::costs::{Costs, NO_LINK};

/// Passes over all moves at most.
const MAX_PASSES: usize = 30;

/// Energy plus a penalty per unit of broken cap (relative to the cap), J; infinite for an
/// invalid forest.
fn score(
    costs: &Costs,
    t: &TypeData,
    caps: &Caps<'_>,
    parent: &[u8],
    eval: &mut ForestCost,
) -> f64 {
    if !eval.evaluate(costs, t, parent) {
        return f64::INFINITY;
    }
    let mut over = 0.0;
    for i in 0..costs.n {
        let l = eval.load_bits[i] - caps.load_bits[i];
        if l > 0.0 {
            over += l / costs.capacity_bits;
        }
        let sent = eval.sent_bits[i] - caps.sent_bits[i];
        if sent > 0.0 {
            over += sent / costs.capacity_bits;
        }
        // Relative to the cap, so that every step towards it counts.
        let e = eval.energy_j[i] - caps.energy_j[i];
        if e > 0.0 {
            over += e / caps.energy_j[i]
                .max(1e-9 * eval.total_j)
                .max(f64::MIN_POSITIVE);
        }
    }
    let sent = eval.sent_bits.iter().sum::<f64>() - caps.sent_total_bits;
    if sent > 0.0 {
        over += sent / costs.capacity_bits;
    }
    eval.total_j * (1.0 + 100.0 * over)
}

/// Drops the links of UAVs that hold nothing (non-sensors without a child), repeatedly.
fn prune_idle(t: &TypeData, parent: &mut [u8], children: &mut [u32]) {
    let n = parent.len();
    loop {
        children.iter_mut().for_each(|c| *c = 0);
        for &p in parent.iter() {
            if usize::from(p) < n {
                children[usize::from(p)] += 1;
            }
        }
        let mut changed = false;
        for i in 0..n {
            if parent[i] != NO_LINK && t.own[i] <= 0.0 && children[i] == 0 {
                parent[i] = NO_LINK;
                changed = true;
            }
        }
        if !changed {
            return;
        }
    }
}

/// Whether `a` is `b` or an ancestor of `b`.
fn is_ancestor(parent: &[u8], a: usize, b: usize) -> bool {
    let n = parent.len();
    let mut k = b;
    for _ in 0..=n {
        if k == a {
            return true;
        }
        let p = usize::from(parent[k]);
        if p >= n {
            return false;
        }
        k = p;
    }
    true
}

/// A forest of type `t` that respects `caps`, if the local search finds one.
pub(super) fn plan(costs: &Costs, t: &TypeData, caps: &Caps<'_>) -> Option<TypeSolution> {
    let n = costs.n;
    let base = n as u8;
    let mut parent: Vec<u8> = (0..n)
        .map(|i| if t.own[i] > 0.0 { base } else { NO_LINK })
        .collect();
    let mut eval = ForestCost::new(n);
    let mut children = vec![0u32; n];
    let mut best = score(costs, t, caps, &parent, &mut eval);
    let mut trial = parent.clone();
    for _ in 0..MAX_PASSES {
        let mut improved = false;
        for i in 0..n {
            if parent[i] == NO_LINK {
                continue;
            }
            for j in 0..=n {
                if j == i || usize::from(parent[i]) == j {
                    continue;
                }
                trial.copy_from_slice(&parent);
                if j < n {
                    if is_ancestor(&parent, i, j) {
                        continue;
                    }
                    if parent[j] == NO_LINK {
                        // Route through the idle UAV j.
                        trial[j] = parent[i];
                    }
                }
                trial[i] = j as u8;
                prune_idle(t, &mut trial, &mut children);
                let s = score(costs, t, caps, &trial, &mut eval);
                if s < best {
                    best = s;
                    parent.copy_from_slice(&trial);
                    improved = true;
                }
            }
        }
        if !improved {
            break;
        }
    }
    if !eval.evaluate(costs, t, &parent) {
        return None;
    }
    let fits = (0..n).all(|i| {
        eval.load_bits[i] <= caps.load_bits[i]
            && eval.energy_j[i] <= caps.energy_j[i]
            && eval.sent_bits[i] <= caps.sent_bits[i]
    }) && eval.sent_bits.iter().sum::<f64>() <= caps.sent_total_bits;
    fits.then(|| TypeSolution {
        energy_j: eval.total_j,
        value: eval.total_j,
        parent,
        load_bits: eval.load_bits.clone(),
        uav_energy_j: eval.energy_j.clone(),
        sent_bits: eval.sent_bits.clone(),
    })
}
