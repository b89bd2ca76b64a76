//! Coupling of the data types: they share only each UAV's bandwidth (bw) and battery, so the
//! search is a best-first branch and bound over how those are split between the types.
//!
//! A node holds constraints "the types in Y together use at most c of UAV i's load (or
//! energy)". Its relaxation solves every type exactly and independently, each within the
//! tightest cap any constraint puts on it alone, lowered by what the other types must use
//! there in every forest (their reserve, `scratch.rs`), so the sum of the optima is a lower
//! bound of the node; at the root, column generation (`columns.rs`, over the dense simplex of
//! `master.rs`) raises it to the Lagrangian dual of the UAVs' limits. If the types' forests
//! together respect every UAV's limits, the node is solved; otherwise a violated constraint
//! (i, Y, c) (the most violated of the node's splits over several types, else the UAV limit
//! whose splits have raised the bounds most: pseudo-costs, `pseudo.rs`), with usage u_z of the
//! most demanding type z and U of the others, splits at t between c - U and u_z: "z uses at
//! most t" or "the others use at most c - t" (for a load, also "z more than t", a floor the DP
//! imposes where z senses, so that the children do not overlap).
//! Every plan lies in one child and the current combination in neither (the second child may
//! need further splits of its own, over fewer types), so the search is exact and finite.
//! Incumbents (`plans.rs`, `columns.rs`) come from the nodes, from solving the types one after
//! another within the capacity the earlier ones left, from the best fitting combination of
//! known forests, and from polishing each new one type by type.

mod columns;
mod plans;
mod pseudo;
pub(super) mod scratch;

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

use super::lagrange::Prices;
use super::memo::{Memo, Recall};
use super::single::{TypeOutcome, TypeSolution, TypeSolver};
use super::split::{best_violation, branch, worst_violation, Floor, Split};
use super::Budget;
use crate::costs::Costs;
use pseudo::{Origin, PseudoCosts};
use scratch::Scratch;

/// Most column-generation rounds (master LP, then one priced DP per type) at the root and at
/// every other node.
const ROOT_ITERATIONS: usize = 20;
/// None below the root: measured on the bench's coupled instances, every round costs more DP
/// time than the nodes its bound closes (n10-t2-tightbw-nobat-s2: 0 rounds 0.44 s, 1 round
/// 1.1 s, 8 rounds 2.3 s); the nodes still search their known columns for plans.
const NODE_ITERATIONS: usize = 0;

/// Most columns per type a node hands to its children.
const KEPT_COLUMNS: usize = 40;

/// Most partial combinations the search over known columns visits per call.
const COMBINE_STEPS: usize = 20_000;

/// Above this many sensors in some type, the search starts with quick plans from the local
/// search (below it the exact relaxation is faster than the local search).
const QUICK_PLAN_SENSORS: usize = 10;

/// The first threshold a probing solve tries, relative to the incumbent's forest of the type
/// (or to the solve's threshold, if less).
const PROBE_START: f64 = 0.85;

/// Relative slack above the incumbent's forest of a type when that caps the threshold of the
/// type's solve (so that the forest itself stays below it).
const OWN_SLACK: f64 = 1e-9;

/// An open node: its constraints, a lower bound, the per-type solutions it starts from (its
/// parent's), and the columns (type, index into the pool) its master LP starts from.
#[derive(Debug)]
struct Node {
    bound_j: f64,
    id: u64,
    /// The branching that made the node (none at the root).
    origin: Option<Origin>,
    /// Loads the types must exceed (from the splits that capped the other types).
    floors: Vec<Floor>,
    splits: Vec<Split>,
    sols: Vec<TypeSolution>,
    cols: Vec<(usize, usize)>,
}

impl Node {
    /// Bytes the node holds (its own size and its vectors' buffers), for the memory budget.
    fn bytes(&self) -> usize {
        size_of::<Node>()
            + self.floors.capacity() * size_of::<Floor>()
            + self.splits.capacity() * size_of::<Split>()
            + self.cols.capacity() * size_of::<(usize, usize)>()
            + self.sols.iter().map(TypeSolution::bytes).sum::<usize>()
    }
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
    /// Bytes held by the pool and its index.
    pool_bytes: usize,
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

    /// Solves type z within `splits` and above `floors` (priced by `prices`) below
    /// `threshold`, probing lower thresholds from `probe` first when given
    /// (`TypeSolver::solve_probing`).
    fn solve_type(
        &mut self,
        z: usize,
        (splits, floors): (&[Split], &[Floor]),
        prices: Option<&Prices>,
        threshold: f64,
        probe: Option<f64>,
    ) -> TypeOutcome {
        self.scratch.set(self.costs, splits, floors, z, prices);
        let caps = self.scratch.caps();
        self.solvers[z].solve_probing(self.costs, caps, threshold, probe, self.budget)
    }

    /// Where the relaxation's solve of type z starts probing (`TypeSolver::solve_probing`):
    /// at the root [`Search::probe_from`], below it none (a node's caps differ little from its
    /// parent's, whose forest and the memo answer most solves).
    fn probe_start(&self, z: usize, node: &Node, threshold: f64) -> Option<f64> {
        if node.id != 0 {
            return None;
        }
        self.probe_from(z, threshold)
    }

    /// Where a solve of type z below `threshold` (J) starts probing: [`PROBE_START`] times the
    /// threshold or the incumbent's forest of the type, whichever is less; none when the type
    /// has at most [`QUICK_PLAN_SENSORS`] sensors (its DP is fast under any threshold) or
    /// there is no incumbent.
    fn probe_from(&self, z: usize, threshold: f64) -> Option<f64> {
        if self.solvers[z].data.sensors.count_ones() as usize <= QUICK_PLAN_SENSORS {
            return None;
        }
        let (_, sols) = self.best.as_ref()?;
        Some(PROBE_START * sols[z].energy_j.min(threshold))
    }

    /// The node's plain relaxation: every type within its caps (a parent's forest is kept when
    /// it fits them). Returns the solutions or why the node ended.
    fn relax(&mut self, node: &Node) -> Result<Vec<TypeSolution>, Halt> {
        let m = self.solvers.len();
        let mut sols: Vec<Option<TypeSolution>> =
            (0..m).map(|z| node.sols.get(z).cloned()).collect();
        // Types with fewer sensors first: their DPs are cheap, and their optima tighten the
        // threshold of the larger types' solves.
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by_key(|&z| self.solvers[z].data.sensors.count_ones());
        for z in order {
            self.scratch
                .set(self.costs, &node.splits, &node.floors, z, None);
            if sols[z].as_ref().is_some_and(|s| self.scratch.admits(s)) {
                continue;
            }
            // Every other type costs at least its parent's forest (optimal within looser
            // caps) or, not yet solved, its own bound.
            let others = self.others_at_least(&sols, z);
            let threshold = self.target() - others;
            // The incumbent's forest of z, when it fits the node, bounds z's optimum there:
            // the DP needs no threshold above it.
            let own = self.best.as_ref().map(|(_, b)| &b[z]);
            let capped = own
                .filter(|f| self.scratch.admits(f))
                .map(|f| f.energy_j * (1.0 + OWN_SLACK))
                .filter(|&c| c < threshold);
            let recalled = self.memo[z].recall(
                (
                    &self.scratch.load,
                    &self.scratch.energy,
                    &self.scratch.floor,
                ),
                threshold,
                &self.pool[z],
            );
            let outcome = match recalled {
                Recall::Optimum(k) => TypeOutcome::Solved(self.pool[z][k].clone()),
                Recall::NoneBelow => TypeOutcome::NoneBelow,
                Recall::Unknown => {
                    let at = capped.unwrap_or(threshold);
                    let probe = self.probe_start(z, node, at);
                    let within = (&node.splits[..], &node.floors[..]);
                    let mut outcome = self.solve_type(z, within, None, at, probe);
                    if capped.is_some() && matches!(outcome, TypeOutcome::NoneBelow) {
                        // Only rounding can hide the incumbent's own forest: solve again
                        // below the node's own threshold.
                        outcome = self.solve_type(z, within, None, threshold, None);
                    }
                    let found = match &outcome {
                        TypeOutcome::Solved(sol) => Some(Some(self.pooled(z, sol).0)),
                        TypeOutcome::NoneBelow => Some(None),
                        TypeOutcome::Stopped(_) => None,
                    };
                    if let Some(found) = found {
                        // solve_type left the node's caps for z in the scratch.
                        let sc = &self.scratch;
                        let used = if found.is_none() { threshold } else { at };
                        self.memo[z].remember((&sc.load, &sc.energy, &sc.floor), used, found);
                    }
                    outcome
                }
            };
            match outcome {
                TypeOutcome::Solved(sol) => sols[z] = Some(sol),
                TypeOutcome::NoneBelow => return Err(Halt::Dead),
                TypeOutcome::Stopped(bound) => {
                    let known = bound.map(|b| b + others);
                    return Err(Halt::Stopped(known));
                }
            }
        }
        Ok(sols.into_iter().flatten().collect())
    }

    /// What the types other than z cost at least, J: their forest in `sols` (a parent's
    /// forest is optimal within looser caps) or, without one, their own bound.
    fn others_at_least(&self, sols: &[Option<TypeSolution>], z: usize) -> f64 {
        sols.iter()
            .enumerate()
            .filter(|&(y, _)| y != z)
            .map(|(y, s)| {
                s.as_ref()
                    .map_or(self.solvers[y].forest_bound(), |s| s.energy_j)
            })
            .sum()
    }
}

/// The coupled search over `solvers` (one per type). `nodes` counts branch-and-bound nodes.
pub(super) fn solve(
    costs: &Costs,
    solvers: &mut [TypeSolver],
    budget: &mut Budget<'_>,
    nodes: &mut u64,
) -> Coupled {
    let solvers_len = solvers.len();
    let mut scratch = Scratch::new(costs, solvers);
    let memo = (0..solvers_len)
        .map(|z| {
            scratch.set(costs, &[], &[], z, None);
            Memo::new(&scratch.load, &scratch.energy)
        })
        .collect();
    let mut search = Search {
        costs,
        solvers,
        budget,
        scratch,
        best: None,
        pool: vec![Vec::new(); solvers_len],
        index: vec![HashMap::new(); solvers_len],
        memo,
        pool_bytes: 0,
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
    let root = Node {
        bound_j: search.solvers.iter().map(TypeSolver::forest_bound).sum(),
        id: 0,
        origin: None,
        floors: Vec::new(),
        splits: Vec::new(),
        sols: Vec::new(),
        cols: Vec::new(),
    };
    let mut open_bytes = root.bytes();
    heap.push(root);
    let mut next_id = 0u64;
    let mut pseudo = PseudoCosts::new(costs.n);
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
        open_bytes = open_bytes.saturating_sub(node.bytes());
        if node.bound_j >= search.target() {
            continue;
        }
        *nodes += 1;
        let root = node.id == 0;
        let plain = match search.relax(&node) {
            Ok(s) => s,
            Err(Halt::Dead) => {
                // Dead: the child's bound reached the target (twice its parent's bound
                // stands in before there is an incumbent).
                if let Some(origin) = node.origin {
                    let reached = search.target().min(2.0 * node.bound_j);
                    pseudo.record(origin, reached - node.bound_j);
                }
                continue;
            }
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
        if let Some(origin) = node.origin {
            pseudo.record(origin, bound - node.bound_j);
        }
        let refs: Vec<&TypeSolution> = plain.iter().collect();
        let chosen = best_violation(costs, &refs, &node.splits, |s, excess| {
            pseudo.score(s, excess)
        });
        let Some((split, excess)) = chosen else {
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
            // The exact sequential plans only when the quick ones found none: the root's
            // column generation offers its priced forests too, and on the bench's 20-UAV
            // instances the exact plans cost more time than their incumbents save. A stop
            // that is not the budget's is a type beyond the tracking limit: the plans of this
            // heuristic are skipped, the search goes on.
            let halted = search.best.is_none() && search.first_plans(None, false).is_err();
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
        let children = branch(&refs, split);
        for (k, child) in children.into_iter().enumerate() {
            let mut splits = node.splits.clone();
            let mut floors = node.floors.clone();
            if k == 1 {
                // The children do not overlap: the second excludes what the first holds.
                floors.extend(Floor::above(children[0]));
            }
            splits.push(child);
            next_id += 1;
            let child = Node {
                bound_j: bound,
                id: next_id,
                origin: Some(PseudoCosts::origin(&split, k, excess)),
                floors,
                splits,
                sols: plain.clone(),
                cols: node.cols.clone(),
            };
            open_bytes += child.bytes();
            if diving && k == first {
                dive = Some(child);
            } else {
                heap.push(child);
            }
        }
        // Past the memory budget the search stops as at the time limit: the open nodes'
        // least bound is still a bound on every plan not yet excluded.
        let held =
            open_bytes + search.pool_bytes + search.memo.iter().map(Memo::bytes).sum::<usize>();
        search.budget.hold_bytes(held);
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
