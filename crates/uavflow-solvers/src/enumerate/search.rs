//! The three searches of the backend: one data type with fixed sensors, sensor choice, and
//! several data types (per-type tables, then the combination search); each turns its outcome
//! into a checked [`Solution`].

use std::ops::ControlFlow;

use uavflow_model::{Plan, Problem, Routing, SensorChoice};

use super::combine::{combine, Combination, TypeTable};
use super::forest::ForestEnumerator;
use super::reason::{explain, Minima};
use super::NAME;
use crate::budget::Budget;
use crate::costs::{code_to_node, Costs};
use crate::reason::{beyond_limits, choice_precondition};
use crate::sensor_sets::{admissible_sets, chosen_sensors};
use crate::{Solution, SolveError, SolveStats};

/// The cheapest fitting forest found so far by a one-type search.
#[derive(Debug)]
struct Best {
    /// Its objective sum_i w_i E_i, J.
    energy_j: Option<f64>,
    parent: Vec<u8>,
}

/// One solve in progress.
pub(super) struct Search<'a> {
    problem: &'a Problem,
    costs: &'a Costs,
    budget: Budget<'a>,
    nodes: u64,
}

impl<'a> Search<'a> {
    /// A search of `problem` with precomputed `costs` within `budget`.
    pub fn new(problem: &'a Problem, costs: &'a Costs, budget: Budget<'a>) -> Self {
        Search {
            problem,
            costs,
            budget,
            nodes: 0,
        }
    }

    fn stats(&self, forests: &ForestEnumerator<'_>) -> SolveStats {
        SolveStats {
            seconds: self.budget.seconds(),
            nodes: forests.evaluated + self.nodes,
        }
    }

    /// Enumerates the current type of `forests`, keeping the cheapest fitting forest in `best`
    /// and the least load and energy of every UAV in `least`; breaks on a limit.
    fn cheapest(
        &mut self,
        forests: &mut ForestEnumerator<'_>,
        best: &mut Best,
        least: &mut Minima,
    ) -> ControlFlow<()> {
        let budget = &mut self.budget;
        forests.for_each(|f| {
            least.observe(f);
            if f.fits
                && best
                    .energy_j
                    .is_none_or(|e| f.objective_j.total_cmp(&e).is_lt())
            {
                best.energy_j = Some(f.objective_j);
                best.parent.copy_from_slice(f.parent);
            }
            if budget.tick() {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
    }

    /// The answer of a one-type search: optimal when it completed, else the incumbent with
    /// `bound_j`, or infeasible with `reason` when it completed without a plan.
    fn one_type_answer(
        &self,
        forests: &ForestEnumerator<'_>,
        best: &Best,
        sensors: Vec<Vec<usize>>,
        bound_j: Option<f64>,
        reason: impl FnOnce() -> String,
    ) -> Result<Solution, SolveError> {
        let n = self.problem.n();
        let stats = self.stats(forests);
        let Some(energy_j) = best.energy_j else {
            return Ok(match bound_j {
                Some(b) => Solution::limit_reached(NAME, Some(b), limit_text(), stats),
                None => Solution::infeasible(NAME, reason(), stats),
            });
        };
        let mut routing = Routing::new(n, 1);
        for (i, &code) in best.parent.iter().enumerate() {
            routing.set(i, 0, code_to_node(self.problem, i, code));
        }
        let plan = Plan::from_routing(self.problem, sensors, &routing);
        match bound_j {
            Some(b) if !self.budget.options().gap_closed(energy_j, b) => {
                Solution::feasible(NAME, self.problem, plan, b.min(energy_j), stats)
            }
            _ => Solution::optimal(NAME, self.problem, plan, stats),
        }
    }

    /// Fixed sensors, one data type: the cheapest fitting forest.
    pub fn single(&mut self, types: &[Vec<usize>]) -> Result<Solution, SolveError> {
        let (n, t) = (self.problem.n(), self.problem.data_types()[0]);
        let costs = self.costs;
        let mut forests = ForestEnumerator::new(costs);
        forests.set_type(|i| self.problem.may_sense(i, 0), t.sensing_rate, t.gamma);
        let mut best = Best {
            energy_j: None,
            parent: vec![0; n],
        };
        let mut least = Minima::new(n);
        let bound_j = match self.cheapest(&mut forests, &mut best, &mut least) {
            ControlFlow::Continue(()) => None,
            ControlFlow::Break(()) => {
                let sensors = (0..n).filter(|&i| self.problem.may_sense(i, 0));
                let lb = costs.forest_lower_bound(sensors, t.sensing_rate);
                Some(best.energy_j.map_or(lb, |e| lb.min(e)))
            }
        };
        let fallback = beyond_limits("no routing", costs);
        let reason = || explain(self.problem, costs, &least, "", fallback);
        self.one_type_answer(&forests, &best, types.to_vec(), bound_j, reason)
    }

    /// Sensor choice (one data type): every admissible sensor set, cheapest bound first.
    pub fn choice(&mut self, choice: &SensorChoice) -> Result<Solution, SolveError> {
        let (n, t) = (self.problem.n(), self.problem.data_types()[0]);
        let costs = self.costs;
        // Admissible sets (non-empty, meeting min_info) with a lower bound on their energy.
        let mut sets: Vec<(f64, u64)> = Vec::new();
        for mask in admissible_sets(choice) {
            let members = (0..n).filter(|&i| mask >> i & 1 == 1);
            sets.push((costs.forest_lower_bound(members, t.sensing_rate), mask));
        }
        sets.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut forests = ForestEnumerator::new(costs);
        let mut best = Best {
            energy_j: None,
            parent: vec![0; n],
        };
        let mut best_mask = 0u64;
        let mut least = Minima::new(n);
        let mut bound_j = None;
        for &(lb, mask) in &sets {
            if best.energy_j.is_some_and(|e| lb >= self.budget.prune_at(e)) {
                break;
            }
            forests.set_type(|i| mask >> i & 1 == 1, t.sensing_rate, t.gamma);
            let before = best.energy_j;
            let flow = self.cheapest(&mut forests, &mut best, &mut least);
            if best.energy_j != before {
                best_mask = mask;
            }
            if flow.is_break() {
                bound_j = Some(best.energy_j.map_or(lb, |e| lb.min(e)));
                break;
            }
        }
        let sensors = chosen_sensors(n, best_mask);
        let reason = || {
            if let Some(reason) = choice_precondition(self.problem, choice, !sets.is_empty()) {
                return reason;
            }
            let fallback =
                beyond_limits("no admissible choice of sensors has a routing that", costs);
            explain(
                self.problem,
                costs,
                &least,
                " and every admissible choice of sensors",
                fallback,
            )
        };
        self.one_type_answer(&forests, &best, sensors, bound_j, reason)
    }

    /// Fixed sensors, several data types: per-type tables, then the combination search.
    pub fn multi(&mut self, types: &[Vec<usize>]) -> Result<Solution, SolveError> {
        let (n, m) = (self.problem.n(), self.problem.m());
        let costs = self.costs;
        let mut forests = ForestEnumerator::new(costs);
        let mut tables = Vec::with_capacity(m);
        let mut least_sum = Minima::zero(n);
        for z in 0..m {
            let t = self.problem.data_types()[z];
            forests.set_type(|i| self.problem.may_sense(i, z), t.sensing_rate, t.gamma);
            let mut table = TypeTable::new(z, n);
            let mut least = Minima::new(n);
            let budget = &mut self.budget;
            let flow = forests.for_each(|f| {
                least.observe(f);
                if f.fits {
                    table.push(f);
                }
                if budget.tick() {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            });
            if flow.is_break() {
                // Done types contribute their least energy, the others a per-type bound.
                let done: f64 = tables.iter().map(TypeTable::min_energy_j).sum();
                let rest: f64 = (z..m)
                    .map(|y| {
                        let ty = self.problem.data_types()[y];
                        let sensors = (0..n).filter(|&i| self.problem.may_sense(i, y));
                        costs.forest_lower_bound(sensors, ty.sensing_rate)
                    })
                    .sum();
                let stats = self.stats(&forests);
                return Ok(Solution::limit_reached(
                    NAME,
                    Some(done + rest),
                    limit_text(),
                    stats,
                ));
            }
            if table.is_empty() {
                let fallback = beyond_limits(&format!("no routing of data type {z}"), costs);
                let scope = format!(" of data type {z}");
                let reason = explain(self.problem, costs, &least, &scope, fallback);
                return Ok(Solution::infeasible(NAME, reason, self.stats(&forests)));
            }
            table.sort();
            tables.push(table);
            least_sum.add(&least);
        }
        // Fewest forests first: the smallest branching near the root.
        tables.sort_by_key(TypeTable::len);
        let outcome = combine(&tables, costs, &mut self.budget, &mut self.nodes);
        let stats = self.stats(&forests);
        let (best, bound_j) = match outcome {
            Combination::Complete(best) => (best, None),
            Combination::Stopped { best, bound_j } => (best, Some(bound_j)),
        };
        let Some(best) = best else {
            return Ok(match bound_j {
                Some(b) => {
                    let bound = Some(b).filter(|b| b.is_finite());
                    Solution::limit_reached(NAME, bound, limit_text(), stats)
                }
                None => {
                    let what = format!("no combination of routings of the {m} data types");
                    let fallback = format!(
                        "{}, although each type alone can be routed",
                        beyond_limits(&what, costs)
                    );
                    let reason = explain(self.problem, costs, &least_sum, "", fallback);
                    Solution::infeasible(NAME, reason, stats)
                }
            });
        };
        let mut routing = Routing::new(n, m);
        let mut energy_j = 0.0;
        for (table, &k) in tables.iter().zip(&best) {
            energy_j += table.energy_of(k);
            for (i, &code) in table.parents(k).iter().enumerate() {
                routing.set(i, table.data_type, code_to_node(self.problem, i, code));
            }
        }
        let plan = Plan::from_routing(self.problem, types.to_vec(), &routing);
        match bound_j {
            Some(b) if !self.budget.options().gap_closed(energy_j, b) => {
                Solution::feasible(NAME, self.problem, plan, b.min(energy_j), stats)
            }
            _ => Solution::optimal(NAME, self.problem, plan, stats),
        }
    }
}

fn limit_text() -> String {
    "the time limit or a stop request ended the search before it finished".to_string()
}
