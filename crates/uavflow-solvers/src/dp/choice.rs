//! Sensor choice (tracking, one data type): the admissible sensor sets (non-empty, meeting
//! min_info exactly as the checker decides) in increasing order of a lower bound valid for every
//! set, each solved exactly with the incumbent as threshold, until the bound reaches the
//! incumbent.

use uavflow_model::SensorChoice;

use super::bound::universal_own_lb;
use super::forest::TypeData;
use super::single::{TypeOutcome, TypeSolution, TypeSolver};
use super::subset::Caps;
use super::Budget;
use crate::costs::Costs;
use crate::sensor_sets::admissible_sets;

/// Most eligible UAVs whose subsets are enumerated.
pub(super) const MAX_ELIGIBLE: usize = 20;

/// What the search over sensor sets ended with.
#[derive(Debug)]
pub(super) enum Chosen {
    /// The optimal sensor mask and forest.
    Optimal(u32, TypeSolution),
    /// Stopped by a limit: the incumbent (mask, forest) if any and a lower bound, J.
    Stopped(Option<(u32, TypeSolution)>, f64),
    /// No admissible set has a plan.
    Infeasible,
    /// No non-empty set of eligible UAVs meets min_info.
    NoAdmissibleSet,
}

/// Searches the admissible sensor sets of `choice` for type 0 (`rate` packets per sensor,
/// aggregation ratio `gamma`). `nodes` counts the sets solved.
#[allow(clippy::too_many_arguments)]
pub(super) fn solve(
    costs: &Costs,
    choice: &SensorChoice,
    rate: f64,
    gamma: f64,
    caps: Caps<'_>,
    budget: &mut Budget<'_>,
    nodes: &mut u64,
    entries: &mut u64,
) -> Chosen {
    let n = costs.n;
    let own_lb = universal_own_lb(costs, rate, gamma);
    let mut sets: Vec<(f64, u32)> = Vec::new();
    for mask in admissible_sets(choice) {
        // Fleets have at most MAX_UAVS = 32 UAVs (the size guard).
        let mask = mask as u32;
        let mut lb = 0.0;
        for (i, &own) in own_lb.iter().enumerate() {
            if mask >> i & 1 == 1 {
                lb += own;
            }
        }
        sets.push((lb, mask));
    }
    if sets.is_empty() {
        return Chosen::NoAdmissibleSet;
    }
    sets.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut best: Option<(u32, TypeSolution)> = None;
    for (k, &(lb, mask)) in sets.iter().enumerate() {
        let threshold = best
            .as_ref()
            .map_or(f64::INFINITY, |(_, s)| budget.prune_at(s.energy_j));
        if lb >= threshold {
            break;
        }
        *nodes += 1;
        let mut solver = TypeSolver::new(costs, TypeData::new(n, mask, rate, gamma));
        let outcome = solver.solve(costs, caps, threshold, budget);
        *entries += solver.entries();
        match outcome {
            TypeOutcome::Solved(sol) => best = Some((mask, sol)),
            TypeOutcome::NoneBelow => {}
            TypeOutcome::Stopped(relaxed) => {
                // This set costs at least its bound and its relaxation; the later sets at least
                // the next bound in the order; and the optimum at most the incumbent.
                let this = relaxed.map_or(lb, |r| r.max(lb));
                let later = sets.get(k + 1).map_or(f64::INFINITY, |&(next, _)| next);
                let incumbent = best.as_ref().map_or(f64::INFINITY, |(_, s)| s.energy_j);
                let bound = this.min(later).min(incumbent);
                return Chosen::Stopped(best, bound);
            }
        }
        if budget.exhausted() {
            let bound = best.as_ref().map_or(lb, |(_, s)| lb.min(s.energy_j));
            return Chosen::Stopped(best, bound);
        }
    }
    match best {
        Some((mask, sol)) => Chosen::Optimal(mask, sol),
        None => Chosen::Infeasible,
    }
}
