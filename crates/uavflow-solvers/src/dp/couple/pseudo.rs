//! Pseudo-costs of the coupled search: how much a node's bound rose, per unit of the relative
//! excess it was split on, for every UAV resource and child side, so that the search branches
//! where splitting has paid most (product rule, as in MILP pseudo-cost branching).

use super::super::split::{Resource, Split};

/// Which branching made a node.
#[derive(Debug, Clone, Copy)]
pub(super) struct Origin {
    /// Pseudo-cost slot of the split UAV resource.
    slot: usize,
    /// 0: the most demanding type capped; 1: the other types capped.
    side: usize,
    /// Relative excess of the violated limit at the parent (excess / limit).
    excess: f64,
}

/// The bound gains observed so far, per (UAV, resource) and side.
#[derive(Debug)]
pub(super) struct PseudoCosts {
    /// Sum of gains per unit relative excess (J) and their count, per slot and side.
    gain: Vec<[(f64, u32); 2]>,
    /// Sum and count over every slot and side (the estimate of a slot not yet observed).
    total: (f64, u32),
}

/// Slot of a split's UAV resource.
fn slot(s: &Split) -> usize {
    2 * s.uav + usize::from(s.resource == Resource::Energy)
}

impl PseudoCosts {
    /// No observations for a fleet of `n` UAVs.
    pub fn new(n: usize) -> PseudoCosts {
        PseudoCosts {
            gain: vec![[(0.0, 0); 2]; 2 * n],
            total: (0.0, 0),
        }
    }

    /// The origin of child `side` of a split of `s` at relative excess `excess`.
    pub fn origin(s: &Split, side: usize, excess: f64) -> Origin {
        Origin {
            slot: slot(s),
            side,
            excess,
        }
    }

    /// Records that a node made by `origin` raised its parent's bound by `gain_j` (J).
    pub fn record(&mut self, origin: Origin, gain_j: f64) {
        let per = gain_j.max(0.0) / origin.excess.max(1e-9);
        let g = &mut self.gain[origin.slot][origin.side];
        g.0 += per;
        g.1 += 1;
        self.total.0 += per;
        self.total.1 += 1;
    }

    /// The score of splitting `s` at relative excess `excess`: the product of both children's
    /// expected gains (the mean gain per unit excess of the slot and side, or of all when not
    /// yet observed, times the excess), each at least a millionth of the mean, so that one
    /// child's gain still ranks splits whose other child has shown none. Before any
    /// observation, the excess squared (the most violated limit first).
    pub fn score(&self, s: &Split, excess: f64) -> f64 {
        let mean = if self.total.1 > 0 {
            self.total.0 / f64::from(self.total.1)
        } else {
            1.0
        };
        let floor = 1e-6 * mean.max(1e-12);
        let expected = |side: usize| {
            let (sum, count) = self.gain[slot(s)][side];
            let per = if count > 0 {
                sum / f64::from(count)
            } else {
                mean
            };
            (per * excess).max(floor)
        };
        expected(0) * expected(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(uav: usize) -> Split {
        Split {
            uav,
            resource: Resource::Load,
            types: 0b11,
            limit: 10.0,
        }
    }

    #[test]
    fn unobserved_splits_rank_by_excess() {
        let p = PseudoCosts::new(2);
        // Mean 1 before any observation: 0.3 * 0.3 = 0.09 against 0.2 * 0.2 = 0.04.
        assert!((p.score(&load(0), 0.3) - 0.09).abs() < 1e-12);
        assert!(p.score(&load(0), 0.3) > p.score(&load(1), 0.2));
    }

    #[test]
    fn observed_gains_outrank_a_larger_excess() {
        let mut p = PseudoCosts::new(2);
        // UAV 0 split at excess 0.5: children gained 0.1 and 0.2 J, i.e. 0.2 and 0.4 J per unit.
        p.record(PseudoCosts::origin(&load(0), 0, 0.5), 0.1);
        p.record(PseudoCosts::origin(&load(0), 1, 0.5), 0.2);
        // UAV 1 split at excess 0.5: children gained nothing (negative gains count as 0).
        p.record(PseudoCosts::origin(&load(1), 0, 0.5), 0.0);
        p.record(PseudoCosts::origin(&load(1), 1, 0.5), -0.1);
        // UAV 0 at excess 0.1: (0.2 * 0.1) * (0.4 * 0.1) = 8e-4. UAV 1 at excess 0.4: the mean
        // is (0.2 + 0.4 + 0 + 0) / 4 = 0.15, both sides at the floor 1.5e-7: 2.25e-14.
        assert!((p.score(&load(0), 0.1) - 8e-4).abs() < 1e-15);
        assert!((p.score(&load(1), 0.4) - 2.25e-14).abs() < 1e-20);
        // An unobserved slot (the energy of UAV 0) takes the mean: (0.15 * 0.2)^2 = 9e-4.
        let energy = Split {
            resource: Resource::Energy,
            ..load(0)
        };
        assert!((p.score(&energy, 0.2) - 9e-4).abs() < 1e-15);
    }
}
