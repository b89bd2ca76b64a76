//! Combination of per-type forests: a depth-first search over data types that picks one feasible
//! forest per type, keeping every UAV within its bandwidth and battery, at least total energy.
//!
//! Each type's forests are sorted by energy, so within a level the search stops at the first
//! forest whose bound (energy so far + this forest + the cheapest forest of every later type)
//! reaches the incumbent minus the gap. A forest is skipped when some UAV's load (or energy) so
//! far, plus this forest's, plus the least that UAV needs in every later type, exceeds its limit;
//! likewise when the bits sent over the fleet's shared channel (with that bandwidth scope) would.

use super::forest::Forest;
use crate::budget::Budget;
use crate::costs::Costs;

/// The forests of one data type that fit every UAV's limits on their own, sorted by energy.
#[derive(Debug, Clone)]
pub(super) struct TypeTable {
    /// The data type (0-based).
    pub data_type: usize,
    n: usize,
    energy_j: Vec<f64>,
    load_bits: Vec<f64>,
    uav_energy_j: Vec<f64>,
    parents: Vec<u8>,
    channel_bits: Vec<f64>,
    min_channel_bits: f64,
    min_load_bits: Vec<f64>,
    min_uav_energy_j: Vec<f64>,
}

impl TypeTable {
    /// An empty table of type `data_type` for `n` UAVs.
    pub fn new(data_type: usize, n: usize) -> Self {
        TypeTable {
            data_type,
            n,
            energy_j: Vec::new(),
            load_bits: Vec::new(),
            uav_energy_j: Vec::new(),
            parents: Vec::new(),
            channel_bits: Vec::new(),
            min_channel_bits: f64::INFINITY,
            min_load_bits: vec![f64::INFINITY; n],
            min_uav_energy_j: vec![f64::INFINITY; n],
        }
    }

    /// Number of forests stored.
    pub fn len(&self) -> usize {
        self.energy_j.len()
    }

    /// Whether no forest is stored.
    pub fn is_empty(&self) -> bool {
        self.energy_j.is_empty()
    }

    /// Objective sum_i w_i E_i of forest `k`, J.
    pub fn energy_of(&self, k: usize) -> f64 {
        self.energy_j[k]
    }

    /// Stores a forest that fits on its own (amortised growth, no allocation per forest).
    pub fn push(&mut self, f: &Forest<'_>) {
        self.energy_j.push(f.objective_j);
        self.load_bits.extend_from_slice(f.load_bits);
        self.uav_energy_j.extend_from_slice(f.energy_j);
        self.parents.extend_from_slice(f.parent);
        self.channel_bits.push(f.channel_bits);
        self.min_channel_bits = self.min_channel_bits.min(f.channel_bits);
        for i in 0..self.n {
            self.min_load_bits[i] = self.min_load_bits[i].min(f.load_bits[i]);
            self.min_uav_energy_j[i] = self.min_uav_energy_j[i].min(f.energy_j[i]);
        }
    }

    /// Sorts the forests by increasing objective (ties keep enumeration order).
    pub fn sort(&mut self) {
        let n = self.n;
        let mut order: Vec<usize> = (0..self.len()).collect();
        order.sort_by(|&a, &b| self.energy_j[a].total_cmp(&self.energy_j[b]));
        let pick = |v: &[f64]| -> Vec<f64> {
            order
                .iter()
                .flat_map(|&k| v[k * n..(k + 1) * n].iter().copied())
                .collect()
        };
        let load_bits = pick(&self.load_bits);
        let uav_energy_j = pick(&self.uav_energy_j);
        let parents = order
            .iter()
            .flat_map(|&k| self.parents[k * n..(k + 1) * n].iter().copied())
            .collect();
        self.energy_j = order.iter().map(|&k| self.energy_j[k]).collect();
        self.channel_bits = order.iter().map(|&k| self.channel_bits[k]).collect();
        self.load_bits = load_bits;
        self.uav_energy_j = uav_energy_j;
        self.parents = parents;
    }

    /// The least objective of a stored forest, J (infinite when the table is empty).
    pub fn min_energy_j(&self) -> f64 {
        self.energy_j.first().copied().unwrap_or(f64::INFINITY)
    }

    /// Parent codes of forest `k`.
    pub fn parents(&self, k: usize) -> &[u8] {
        &self.parents[k * self.n..(k + 1) * self.n]
    }
}

/// What the combination search found.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Combination {
    /// The search finished: the optimum's forest index per table (within the gaps), or `None`
    /// when no combination fits every UAV.
    Complete(Option<Vec<usize>>),
    /// A limit stopped the search: the best combination so far, if any, and a proven lower
    /// bound (J) on the optimum.
    Stopped {
        /// Forest index per table of the incumbent.
        best: Option<Vec<usize>>,
        /// Lower bound on the optimal energy, J.
        bound_j: f64,
    },
}

/// Searches the combinations of one forest per table. `nodes` counts the search nodes.
pub(super) fn combine(
    tables: &[TypeTable],
    costs: &Costs,
    budget: &mut Budget<'_>,
    nodes: &mut u64,
) -> Combination {
    let m = tables.len();
    let n = costs.n;
    if tables.iter().any(TypeTable::is_empty) {
        return Combination::Complete(None);
    }
    // Suffix sums over levels d..m: least energy, least load and energy per UAV.
    let mut rest_energy = vec![0.0; m + 1];
    let mut rest_channel = vec![0.0; m + 1];
    let mut rest_load = vec![0.0; (m + 1) * n];
    let mut rest_uav_energy = vec![0.0; (m + 1) * n];
    for d in (0..m).rev() {
        rest_energy[d] = rest_energy[d + 1] + tables[d].min_energy_j();
        rest_channel[d] = rest_channel[d + 1] + tables[d].min_channel_bits;
        for i in 0..n {
            rest_load[d * n + i] = rest_load[(d + 1) * n + i] + tables[d].min_load_bits[i];
            rest_uav_energy[d * n + i] =
                rest_uav_energy[(d + 1) * n + i] + tables[d].min_uav_energy_j[i];
        }
    }
    // Search state per level d: the forest index tried, and the sums of levels before d.
    let mut index = vec![0usize; m];
    let mut energy_before = vec![0.0; m + 1];
    let mut channel_before = vec![0.0; m + 1];
    let mut load_before = vec![0.0; (m + 1) * n];
    let mut uav_energy_before = vec![0.0; (m + 1) * n];
    let mut best: Option<f64> = None;
    let mut best_index = vec![0usize; m];
    let mut prune_at = f64::INFINITY;
    let mut d = 0;
    loop {
        let t = &tables[d];
        let k = index[d];
        let bound = energy_before[d]
            + t.energy_j.get(k).copied().unwrap_or(f64::INFINITY)
            + rest_energy[d + 1];
        if k >= t.len() || (best.is_some() && bound >= prune_at) {
            // Level exhausted: back up.
            if d == 0 {
                return Combination::Complete(best.map(|_| best_index));
            }
            d -= 1;
            index[d] += 1;
            continue;
        }
        *nodes += 1;
        if budget.tick() {
            // Unexplored: index[d].. at level d, and index[e] + 1.. at every level e < d.
            let mut bound_j = if best.is_some() {
                prune_at
            } else {
                f64::INFINITY
            };
            bound_j = bound_j.min(bound);
            for e in 0..d {
                if let Some(&next) = tables[e].energy_j.get(index[e] + 1) {
                    bound_j = bound_j.min(energy_before[e] + next + rest_energy[e + 1]);
                }
            }
            return Combination::Stopped {
                best: best.map(|_| best_index),
                bound_j,
            };
        }
        let row = k * n;
        let channel = channel_before[d] + t.channel_bits[k];
        let fits = costs.channel_fits(channel + rest_channel[d + 1])
            && (0..n).all(|i| {
                let load = load_before[d * n + i] + t.load_bits[row + i];
                let energy = uav_energy_before[d * n + i] + t.uav_energy_j[row + i];
                costs.fits(
                    i,
                    load + rest_load[(d + 1) * n + i],
                    energy + rest_uav_energy[(d + 1) * n + i],
                )
            });
        if !fits {
            index[d] += 1;
            continue;
        }
        let energy = energy_before[d] + t.energy_j[k];
        if d + 1 == m {
            if best.is_none_or(|e| energy.total_cmp(&e).is_lt()) {
                prune_at = budget.prune_at(energy);
                best = Some(energy);
                best_index.copy_from_slice(&index);
            }
            index[d] += 1;
            continue;
        }
        energy_before[d + 1] = energy;
        channel_before[d + 1] = channel;
        for i in 0..n {
            load_before[(d + 1) * n + i] = load_before[d * n + i] + t.load_bits[row + i];
            uav_energy_before[(d + 1) * n + i] =
                uav_energy_before[d * n + i] + t.uav_energy_j[row + i];
        }
        d += 1;
        index[d] = 0;
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::AtomicBool;
    use std::sync::Arc;
    use std::time::Instant;

    use uavflow_model::{DataType, Problem, Radio, Sensing, Uav};

    use super::*;
    use crate::costs::NO_LINK;
    use crate::SolveOptions;

    /// Two UAVs with B*h = 29 bit (the loads below are abstract bits).
    fn costs() -> Costs {
        let uav = Uav {
            position: [1.0, 0.0],
            battery_j: None,
            energy_weight: 1.0,
        };
        let p = Problem::new(
            vec![uav; 2],
            [0.0, 0.0],
            vec![DataType {
                gamma: 1.0,
                sensing_rate: 1.0,
            }],
            Sensing::Fixed(vec![vec![0], vec![0]]),
            Radio {
                bandwidth_bps: 29.0,
                ..Radio::PAPER_TRACKING
            },
        )
        .unwrap();
        Costs::new(&p)
    }

    /// Three types of 20 forests each: forest k loads UAV 0 with k bit and UAV 1 with 19 - k,
    /// at energy 20.5 - k J. A combination fits iff its k sum to s = 28 or 29 (UAV 0: s <= 29,
    /// UAV 1: 57 - s <= 29), so the cheap combinations (large k) do not fit, and the per-UAV
    /// bounds only see it at the last level: a long search with an incumbent found early
    /// (the optimum is 61.5 - 29 = 32.5 J).
    fn tables() -> Vec<TypeTable> {
        (0..3)
            .map(|z| {
                let mut t = TypeTable::new(z, 2);
                for k in 0..20 {
                    let load = [k as f64, 19.0 - k as f64];
                    let energy = [(20 - k) as f64, 0.5];
                    t.push(&Forest {
                        parent: &[NO_LINK; 2],
                        load_bits: &load,
                        energy_j: &energy,
                        objective_j: energy[0] + energy[1],
                        channel_bits: 0.0,
                        fits: true,
                    });
                }
                t.sort();
                t
            })
            .collect()
    }

    fn brute_force(tables: &[TypeTable]) -> f64 {
        let mut best = f64::INFINITY;
        for a in 0..20 {
            for b in 0..20 {
                for c in 0..20 {
                    let ks = [a, b, c];
                    let load0: f64 = (0..3).map(|d| tables[d].load_bits[ks[d] * 2]).sum();
                    let load1: f64 = (0..3).map(|d| tables[d].load_bits[ks[d] * 2 + 1]).sum();
                    if load0 <= 29.0 && load1 <= 29.0 {
                        let e: f64 = (0..3).map(|d| tables[d].energy_of(ks[d])).sum();
                        best = best.min(e);
                    }
                }
            }
        }
        best
    }

    #[test]
    fn complete_search_matches_brute_force() {
        let (costs, tables) = (costs(), tables());
        let optimum = brute_force(&tables);
        assert!(optimum.is_finite());
        let options = SolveOptions::default();
        let mut budget = Budget::new(&options, Instant::now());
        let mut nodes = 0;
        let Combination::Complete(Some(best)) = combine(&tables, &costs, &mut budget, &mut nodes)
        else {
            panic!("the search must complete with a plan");
        };
        let energy: f64 = best.iter().zip(&tables).map(|(&k, t)| t.energy_of(k)).sum();
        assert_eq!(energy, optimum);
        assert!(
            nodes > 2048,
            "the stop test below needs a long search, got {nodes}"
        );
    }

    #[test]
    fn stopped_search_bounds_the_optimum() {
        let (costs, tables) = (costs(), tables());
        let optimum = brute_force(&tables);
        let options = SolveOptions::default().with_stop_flag(Arc::new(AtomicBool::new(true)));
        let mut budget = Budget::new(&options, Instant::now());
        let mut nodes = 0;
        let Combination::Stopped { best, bound_j } =
            combine(&tables, &costs, &mut budget, &mut nodes)
        else {
            panic!("the stop flag must stop the search");
        };
        assert!(
            bound_j <= optimum,
            "bound {bound_j} above the optimum {optimum}"
        );
        if let Some(best) = best {
            let energy: f64 = best.iter().zip(&tables).map(|(&k, t)| t.energy_of(k)).sum();
            assert!(energy >= optimum && bound_j <= energy);
        }
    }

    #[test]
    fn an_empty_table_has_no_combination() {
        let (costs, mut tables) = (costs(), tables());
        tables[1] = TypeTable::new(1, 2);
        let options = SolveOptions::default();
        let mut budget = Budget::new(&options, Instant::now());
        let outcome = combine(&tables, &costs, &mut budget, &mut 0);
        assert_eq!(outcome, Combination::Complete(None));
    }
}
