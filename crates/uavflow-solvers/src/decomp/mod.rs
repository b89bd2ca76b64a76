//! The `decomp` backend: fleets past the exact backends' sizes, split into parts solved exactly
//! by `dp`, with a proven lower bound from a relaxation of every part.
//!
//! 1. Parts (`parts.rs`): the UAVs grouped by nearest base, every group split by recursive
//!    bisection along its wider coordinate into a tree whose leaves hold at most `leaf_size`
//!    UAVs, the groups joined pairwise by geometry up to the root; every node of the tree is a
//!    candidate part, and any set of nodes that covers the fleet once is a partition.
//! 2. Upper bound: each part solved by `dp` as its own sub-problem (its UAVs, the sink column
//!    the distance to the nearest base), two threads over the parts, a leaf's direct plan kept
//!    when it is cheaper or `dp` found nothing. No link crosses parts and (bw) and batteries are
//!    per UAV, so the union of the part plans is a plan of the whole; it is checked by the
//!    model's evaluator on the full problem. While time remains, sibling parts are merged (up
//!    one level of the tree) and solved again; a node keeps the cheaper of its own plan and its
//!    children's. The whole fleet, when `dp` takes it, is solved too (on a thread of its own
//!    to fifteen sixteenths of the limit; with one thread, first, with half the time), and
//!    `dp`'s bound on it bounds the whole. Once the trees are done (at least the last eighth of
//!    the time is kept for it) a local search across parts (`polish.rs`) re-points single
//!    streams, so they may cross parts; its plan is checked again.
//! 3. Lower bound: the sum over a partition of LB_P, LB_P a lower bound of the relaxation R_P
//!    of part P (`relax.rs`): every stream of type z carries at least f_z packets (f_z = o_z
//!    when 2 gamma_z >= 1, else the least stream size of the recursion in
//!    `relax::least_stream`); restricting an optimal plan of the whole to P (links to outside
//!    UAVs sent to the sink, streams from outside replaced) gives a plan of R_P in which every
//!    flow and every energy of P's UAVs is at most the original, where R_P has
//!    (a) the sink column of UAV i the cheapest of its base and c(i->j) + pi_j / w_i over the
//!    UAVs j outside P, pi_j the price of the hand-over to j (`prices.rs`: a Lagrangian
//!    multiplier no larger than what the stream costs j's part, so the charges to senders
//!    are at most the credits to receivers; a UAV with a battery has it raised in R_P by the
//!    most it can be charged);
//!    (b) the sensing rate of type z lowered to r_z = o'_z = min(o_z, gamma_z (o_z + f_z)) (what
//!    a sensor that aggregates an outside stream still sends), the sensing energy
//!    sum w_i eps_s L (o_z - r_z) added back as a constant;
//!    (c) for every UAV of P that does not sense z, when gamma_z < 1, a virtual sensor of z
//!    0 m from its host, 1e9 m from the rest and from the sink as far as its host's price
//!    (attaching earns the price), standing for an outside stream that makes the host an
//!    aggregator; its energy on the sink side is subtracted. It must not send more than any
//!    stream, so it senses f_z packets while the real sensors keep r_z (the rates go to `dp`
//!    per UAV, `dp::relaxed_bound`: the model has one rate per type);
//!    (d) (bw) per UAV as in the problem, the batteries raised as in (a).
//!    LB_P is `dp`'s proven bound on R_P (its value less the gaps when solved) plus (b) minus
//!    (c), 1e-9 relative off; a part whose
//!    relaxation does not fit `dp` gets `relax::weak_bound`. A node keeps the larger of its
//!    own bound and its children's sum, so the bound is the best over the partitions tried.
//! 4. Time: 1 s when the caller gives no limit; the levels of the tree are solved bottom up
//!    while time remains, each job given its share of what is left. When the tree is done
//!    before its deadline, the time left goes to a second tree, the groups split into sectors
//!    around their base (`parts::Split::Sectors`), another set of partitions: the larger of
//!    the two bounds counts, and both plans are polished, the cheaper kept.
//!
//! `docs/decomp.md` has the derivation in full and the measured gaps.

mod parts;
mod polish;
mod prices;
mod relax;
#[cfg(test)]
mod tests;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use uavflow_model::{direct_plan, Node, Plan, Problem, Routing, Sensing};

use crate::dp::{Dp, RelaxedBound};
use crate::{CheckedPlan, Solution, SolveError, SolveOptions, SolveStats, Solver, Status};
use parts::{Split, Tree};

const NAME: &str = "decomp";

/// Time limit of a solve when the caller gives none, s.
pub const DEFAULT_TIME_LIMIT_S: f64 = 1.0;

/// Most UAVs `dp` takes in one sub-problem (its limit).
const DP_MAX_UAVS: usize = crate::dp::MAX_UAVS;

/// Most sensors per type `dp` takes in one sub-problem (its limit).
const DP_MAX_SENSORS: usize = 18;

/// Largest `dp` work estimate, sum_z (n + 1) 3^{s_z}, the backend hands to `dp` in one part.
const MAX_PART_WORK: f64 = 4e7;

/// What a solve did, beside its [`Solution`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DecompStats {
    /// Parts of the finest partition (the leaves of the bisection tree).
    pub parts: usize,
    /// Merged parts (above the leaves) solved by `dp` for a plan or a bound.
    pub merges: usize,
    /// Levels of the tree solved (1: the leaves only).
    pub levels: usize,
    /// Parts whose bound is `relax::weak_bound` because their relaxation did not fit `dp`.
    pub weak_parts: usize,
    /// Sub-problems `dp` stopped at its time limit.
    pub stopped: usize,
    /// Levels solved of the second tree, of sectors around the bases, which the time left
    /// after the first goes to (0: not started).
    pub sector_levels: usize,
    /// Whether the local search across parts lowered the parts' plan.
    pub polished: bool,
}

/// Large-fleet backend: bisection into parts, each solved exactly by `dp`, with a proven bound.
#[derive(Debug, Clone)]
pub struct Decomp {
    /// Most UAVs of a leaf part (the finest partition).
    pub leaf_size: usize,
    /// Threads over the parts (one of them for the whole fleet's `dp` solve when `dp` takes it).
    pub threads: usize,
}

impl Default for Decomp {
    /// Leaves of at most 4 UAVs, two threads.
    fn default() -> Self {
        Decomp {
            leaf_size: 4,
            threads: 2,
        }
    }
}

impl Solver for Decomp {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError> {
        self.solve_with_stats(problem, options).map(|(s, _)| s)
    }
}

/// A part's plan: its objective (J) and its links (UAV, type, receiving node) in fleet indices.
type PartPlan = (f64, Vec<(usize, usize, Node)>);

/// One unit of work for a thread.
#[derive(Debug, Clone, Copy)]
enum Job {
    /// The part's sub-problem, for a plan.
    Upper(usize),
    /// The part's relaxation, for a bound.
    Lower(usize),
}

/// What a job found: the part, a plan or a bound, and whether `dp` stopped at its limit. An
/// upper job also carries `dp`'s proven bound on the part's own sub-problem, which bounds the
/// whole only when the part is the whole fleet (the root).
#[derive(Debug)]
enum Found {
    Upper(usize, Option<PartPlan>, Option<f64>, bool),
    Lower(usize, Option<f64>, bool),
}

/// `dp`'s work estimate of a problem: sum_z (n + 1) 3^{s_z}, or `None` past its limits.
fn dp_work(problem: &Problem) -> Option<f64> {
    let n = problem.n();
    if n > DP_MAX_UAVS {
        return None;
    }
    let mut work = 0.0;
    for z in 0..problem.m() {
        let s = problem.max_sensors(z);
        if s > DP_MAX_SENSORS {
            return None;
        }
        work += (n + 1) as f64 * 3f64.powi(s as i32);
    }
    Some(work)
}

/// Refuses what the backend does not take, with the reason.
fn check_scope(problem: &Problem) -> Result<(), SolveError> {
    let unsupported = |message: &str| SolveError::Unsupported {
        solver: NAME,
        message: message.into(),
    };
    if !matches!(problem.sensing(), Sensing::Fixed(_)) {
        return Err(unsupported(
            "it takes fixed sensors only (`sensors`), not sensor choice (`sensor_choice`): \
             use `dp` (up to 18 eligible UAVs) or a MILP backend",
        ));
    }
    if problem.target().is_some() {
        return Err(unsupported(
            "it takes fixed sensors only, not a tracked `target`: use `dp` or a MILP backend",
        ));
    }
    if problem.radio().shared_channel() {
        return Err(unsupported(
            "the shared channel (`radio.bandwidth_scope = \"shared\"`) couples every part of \
             the fleet; this backend takes the per-UAV (bw) only: use `dp` for up to 32 UAVs",
        ));
    }
    Ok(())
}

impl Decomp {
    /// Solves `problem` and also says how: parts, merges, levels. The time limit is
    /// `options`' or [`DEFAULT_TIME_LIMIT_S`]; the stop flag is honoured.
    pub fn solve_with_stats(
        &self,
        problem: &Problem,
        options: &SolveOptions,
    ) -> Result<(Solution, DecompStats), SolveError> {
        let start = Instant::now();
        check_scope(problem)?;
        let limit = options
            .time_limit()
            .unwrap_or(Duration::from_secs_f64(DEFAULT_TIME_LIMIT_S));
        // Kept back for the local search across parts, then for checking the plan.
        let check = Duration::from_millis(5).min(limit / 20);
        let deadline = start + limit.saturating_sub(check + limit / 8);
        let polish_deadline = start + limit.saturating_sub(check);
        let whole_deadline = start + limit.saturating_sub(check + limit / 16);
        let tree = Tree::build(problem, |i| relax::group_of(problem, i), self.leaf_size);
        let least = relax::least_stream(problem);
        let prices = prices::prices(problem, &tree.leaf_of(problem.n()), &least);
        let relax_in = RelaxIn {
            least: &least,
            prices: &prices,
        };
        let mut search = Search::new(problem, &tree, &least);
        let mut second: Option<(Tree, Search)> = None;
        let mut polished = None;
        let whole = if tree.root_height() == 0 || !fits_dp(problem, &tree.parts[tree.root].uavs) {
            Whole::AtItsLevel
        } else if self.threads >= 2 {
            Whole::Alone
        } else {
            Whole::FirstJob
        };
        // Raised when the whole fleet is proved, the parts close the gap, or the caller stops:
        // every `dp` solve inside polls it.
        let halt = Arc::new(AtomicBool::new(options.stop_requested()));
        let inner = options.clone().with_stop_flag(Arc::clone(&halt));
        let finished = AtomicBool::new(false);
        std::thread::scope(|scope| {
            if let Some(stop) = options.stop_flag() {
                scope.spawn(|| relay_stop(stop, &halt, &finished));
            }
            let alone = (whole == Whole::Alone && !halt.load(Ordering::Relaxed)).then(|| {
                scope.spawn(|| {
                    // Nearly to the end (the parts' plans are polished beside it), less a
                    // sixteenth of the limit for `dp`'s own overrun past its limit.
                    let left = whole_deadline.saturating_duration_since(Instant::now());
                    let f = run_job(
                        problem,
                        &tree,
                        &relax_in,
                        Job::Upper(tree.root),
                        left,
                        &inner,
                    );
                    if matches!(f, Found::Upper(_, Some(_), _, false)) {
                        halt.store(true, Ordering::Relaxed);
                    }
                    f
                })
            });
            let threads = if whole == Whole::Alone {
                self.threads - 1
            } else {
                self.threads
            };
            let mut closed = climb(
                problem,
                &tree,
                &relax_in,
                &mut search,
                (threads, whole, deadline),
                &inner,
                (f64::INFINITY, 0.0),
            );
            // Time left: the sectors' tree, another partition (its bound is valid too, so the
            // larger one counts), without the whole fleet's job, which the first tree had.
            if !closed && Instant::now() < deadline && !halt.load(Ordering::Relaxed) {
                let (ub, lb) = combine(&tree, tree.root, &search.upper, &search.lower);
                let known = (ub.map_or(f64::INFINITY, |u| u.0), lb.unwrap_or(0.0));
                let sectors = Tree::build_split(
                    problem,
                    |i| relax::group_of(problem, i),
                    self.leaf_size,
                    Split::Sectors,
                );
                let prices = prices::prices(problem, &sectors.leaf_of(problem.n()), &least);
                let relax_in = RelaxIn {
                    least: &least,
                    prices: &prices,
                };
                let mut other = Search::new(problem, &sectors, &least);
                closed = climb(
                    problem,
                    &sectors,
                    &relax_in,
                    &mut other,
                    (threads, Whole::Alone, deadline),
                    &inner,
                    known,
                );
                second = Some((sectors, other));
            }
            if closed {
                // The parts proved the answer: the whole fleet's solve ends.
                halt.store(true, Ordering::Relaxed);
            }
            // The parts' plans polished, while the whole fleet's solve goes on.
            let mut trees = vec![(&tree, &search)];
            trees.extend(second.as_ref().map(|(t, s)| (t, s)));
            polished = Some(polish_parts(
                problem,
                &trees,
                options,
                polish_deadline,
                &halt,
            ));
            if let Some(h) = alone {
                let f = h.join().expect("the whole fleet's solve does not panic");
                search.record(f, tree.root_height());
            }
            finished.store(true, Ordering::Relaxed);
        });
        let (mut checked, polished_any) = polished.expect("the scope polished the plans")?;
        let Search {
            upper,
            lower,
            mut stats,
            mut nodes,
            ..
        } = search;
        stats.polished = polished_any;
        // The first tree again: its root may hold the whole fleet's own plan and bound now.
        let (best, bound) = combine(&tree, tree.root, &upper, &lower);
        let mut bound = bound.unwrap_or(0.0);
        if let Some((sectors, other)) = &second {
            bound = bound.max(
                combine(sectors, sectors.root, &other.upper, &other.lower)
                    .1
                    .unwrap_or(0.0),
            );
            stats.sector_levels = other.stats.levels;
            nodes += other.nodes;
            stats.merges += other.stats.merges;
            stats.stopped += other.stats.stopped;
        }
        // The first tree's best (the whole fleet's own plan, when it is cheaper) replaces the
        // polished parts' plan.
        if let Some((_, links)) =
            best.filter(|b| checked.as_ref().is_none_or(|c| b.0 < c.objective_j()))
        {
            let routing = whole_routing(problem, &links);
            checked = Some(CheckedPlan::check(
                NAME,
                problem,
                plan_of(problem, &routing),
            )?);
        }
        let Some(checked) = checked else {
            let seconds = start.elapsed().as_secs_f64();
            return Ok((
                Solution::limit_reached(
                    NAME,
                    Some(bound),
                    "no part plan of some part: neither `dp` within the time limit nor the \
                     direct plan to the nearest base fits that part's (bw) and batteries"
                        .into(),
                    SolveStats { seconds, nodes },
                ),
                stats,
            ));
        };
        let seconds = start.elapsed().as_secs_f64();
        let solve_stats = SolveStats { seconds, nodes };
        let objective = checked.objective_j();
        let solution = if options.gap_closed(objective, bound) {
            Solution::optimal_checked(NAME, checked, solve_stats)
        } else {
            Solution::feasible_checked(NAME, checked, bound.min(objective), solve_stats)?
        };
        Ok((solution, stats))
    }
}

/// The cheapest plan of the `trees`' parts (each tree's best union, checked), each polished
/// by the local search with an equal share of the time to `deadline` unless its gap to the
/// trees' best bound is closed or `halt` is raised; also whether the search lowered a plan.
fn polish_parts(
    problem: &Problem,
    trees: &[(&Tree, &Search)],
    options: &SolveOptions,
    deadline: Instant,
    halt: &AtomicBool,
) -> Result<(Option<CheckedPlan>, bool), SolveError> {
    let mut bound: f64 = 0.0;
    let mut plans: Vec<PartPlan> = Vec::new();
    for (tree, search) in trees {
        let (b, l) = combine(tree, tree.root, &search.upper, &search.lower);
        bound = bound.max(l.unwrap_or(0.0));
        plans.extend(b.filter(|b| plans.iter().all(|a| a.1 != b.1)));
    }
    plans.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut best, mut lowered): (Option<CheckedPlan>, bool) = (None, false);
    for (k, (_, links)) in plans.iter().enumerate() {
        let routing = whole_routing(problem, links);
        let mut candidate = CheckedPlan::check(NAME, problem, plan_of(problem, &routing))?;
        if !options.gap_closed(candidate.objective_j(), bound) && !halt.load(Ordering::Relaxed) {
            // Each plan left gets an equal share of the time left.
            let now = Instant::now();
            let share = deadline.saturating_duration_since(now) / (plans.len() - k) as u32;
            // A polished plan that the checker refused would leave the parts' plan standing.
            let polished = polish::polish(problem, &routing, now + share, halt)
                .and_then(|r| CheckedPlan::check(NAME, problem, plan_of(problem, &r)).ok());
            if let Some(p) = polished.filter(|p| p.objective_j() < candidate.objective_j()) {
                lowered = true;
                candidate = p;
            }
        }
        if best
            .as_ref()
            .is_none_or(|c| candidate.objective_j() < c.objective_j())
        {
            best = Some(candidate);
        }
    }
    Ok((best, lowered))
}

/// Where the whole fleet's own `dp` solve runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Whole {
    /// On a thread of its own to fifteen sixteenths of the limit, beside the trees and the
    /// local search (`dp` takes the fleet, two threads or more): its plan and bound are the
    /// answer itself, and the parts only stand in for it until it proves.
    Alone,
    /// As the first job of the leaves' level with half the time left, and again at its own
    /// level (`dp` takes the fleet, one thread).
    FirstJob,
    /// At its own level only (the whole fleet is one leaf, or `dp` does not take it).
    AtItsLevel,
}

/// Solves the tree's levels bottom up on `threads` threads until `deadline`, the stop flag,
/// or a closed gap (then it returns true), with the whole fleet's job where `whole` says; the
/// gap is that of the tree's own plan and bound with `known_ub` and `known_lb` (J) found
/// elsewhere.
fn climb(
    problem: &Problem,
    tree: &Tree,
    relax_in: &RelaxIn,
    search: &mut Search,
    (threads, whole, deadline): (usize, Whole, Instant),
    options: &SolveOptions,
    (known_ub, known_lb): (f64, f64),
) -> bool {
    let top = tree.parts.iter().map(|p| p.height).max().unwrap_or(0);
    for height in 0..=top {
        if Instant::now() >= deadline || options.stop_requested() {
            return false;
        }
        let mut jobs = Vec::new();
        for (p, part) in tree.parts.iter().enumerate() {
            if part.height != height {
                continue;
            }
            let root = p == tree.root;
            let sub = relax::sub_problem(problem, &part.uavs);
            let sub_work = sub.problem.as_ref().map_or(Some(0.0), dp_work);
            // A part some child of which has no plan is tried at any size dp takes.
            let needed = part
                .children
                .iter()
                .any(|&c| combine(tree, c, &search.upper, &search.lower).0.is_none());
            // The whole fleet, when dp takes it, is solved for a plan and a bound.
            if !(root && whole == Whole::Alone)
                && sub_work.is_some_and(|w| w <= MAX_PART_WORK || needed || root)
            {
                jobs.push(Job::Upper(p));
            }
            if part.uavs.len() <= DP_MAX_SENSORS {
                jobs.push(Job::Lower(p));
            }
        }
        // The parts' relaxations may take long, and the whole fleet is the answer itself.
        if height == 0 && whole == Whole::FirstJob {
            jobs.push(Job::Upper(tree.root));
        }
        if jobs.is_empty() {
            return false;
        }
        search.stats.levels = height + 1;
        let found = run_jobs(problem, tree, relax_in, jobs, threads, deadline, options);
        for f in found {
            search.record(f, height);
        }
        let (ub, lb) = combine(tree, tree.root, &search.upper, &search.lower);
        let ub = ub.map_or(known_ub, |u| u.0.min(known_ub));
        if options.gap_closed(ub, lb.unwrap_or(0.0).max(known_lb)) {
            return true;
        }
    }
    false
}

/// What the search holds: every node's plan and bound, and its counts.
struct Search {
    /// The cheapest plan found per node of the tree.
    upper: Vec<Option<PartPlan>>,
    /// The best bound per node of the tree, J.
    lower: Vec<f64>,
    /// The counts reported in [`DecompStats`].
    stats: DecompStats,
    /// `dp` relaxation solves run.
    nodes: u64,
    /// The root of the tree (the whole fleet).
    root: usize,
}

impl Search {
    /// Every leaf with its direct plan and its weak bound, so every leaf has both.
    fn new(problem: &Problem, tree: &Tree, least: &[f64]) -> Search {
        let count = tree.parts.len();
        let mut search = Search {
            upper: vec![None; count],
            lower: vec![0.0; count],
            stats: DecompStats {
                parts: tree.leaves().count(),
                ..DecompStats::default()
            },
            nodes: 0,
            root: tree.root,
        };
        for p in tree.leaves() {
            let part = &tree.parts[p].uavs;
            search.lower[p] = relax::weak_bound(problem, part, least);
            search.upper[p] = direct_part_plan(problem, part);
        }
        search
    }

    /// Takes what a job at tree level `height` found.
    fn record(&mut self, found: Found, height: usize) {
        match found {
            Found::Upper(p, plan, bound, stopped) => {
                self.stats.stopped += usize::from(stopped);
                // The root's sub-problem is the whole interval (links into the nearest base:
                // an exact reduction), so dp's bound on it bounds the whole.
                if let Some(b) = bound.filter(|_| p == self.root) {
                    self.lower[p] = self.lower[p].max(b);
                }
                self.stats.merges += usize::from(height > 0 && plan.is_some());
                if let Some(plan) = plan {
                    if self.upper[p].as_ref().is_none_or(|u| plan.0 < u.0) {
                        self.upper[p] = Some(plan);
                    }
                }
            }
            Found::Lower(p, bound, stopped) => {
                self.stats.stopped += usize::from(stopped);
                self.nodes += 1;
                match bound {
                    Some(b) => {
                        self.stats.merges += usize::from(height > 0);
                        self.lower[p] = self.lower[p].max(b);
                    }
                    None if height == 0 => self.stats.weak_parts += 1,
                    None => {}
                }
            }
        }
    }
}

/// Whether `dp` takes the sub-problem of `part` (its sizes within dp's limits).
fn fits_dp(problem: &Problem, part: &[usize]) -> bool {
    let sub = relax::sub_problem(problem, part);
    sub.problem.as_ref().is_some_and(|p| dp_work(p).is_some())
}

/// Raises `halt` when the caller's `stop` is raised, polling every millisecond until
/// `finished`.
fn relay_stop(stop: &AtomicBool, halt: &AtomicBool, finished: &AtomicBool) {
    while !finished.load(Ordering::Relaxed) {
        if stop.load(Ordering::Relaxed) {
            halt.store(true, Ordering::Relaxed);
            return;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// Runs `jobs` on `threads` threads, each `dp` solve given its share of the time left before
/// `deadline`.
fn run_jobs(
    problem: &Problem,
    tree: &Tree,
    relax_in: &RelaxIn,
    jobs: Vec<Job>,
    threads: usize,
    deadline: Instant,
    options: &SolveOptions,
) -> Vec<Found> {
    let threads = threads.max(1).min(jobs.len());
    let queue = Mutex::new(jobs);
    let found = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let (job, left) = {
                    let mut q = queue.lock().expect("no thread panics holding the queue");
                    let left = q.len();
                    match q.pop() {
                        Some(j) => (j, left),
                        None => break,
                    }
                };
                let now = Instant::now();
                if now >= deadline || options.stop_requested() {
                    continue;
                }
                let left_s = deadline - now;
                let share = if matches!(job, Job::Upper(p) if p == tree.root) {
                    left_s / 2
                } else {
                    left_s.mul_f64(threads as f64 / left as f64).min(left_s)
                };
                let f = run_job(problem, tree, relax_in, job, share, options);
                found
                    .lock()
                    .expect("no thread panics holding the results")
                    .push(f);
            });
        }
    });
    found.into_inner().expect("threads joined")
}

/// What every part's relaxation is built from: the least stream sizes f_z and the prices.
struct RelaxIn<'a> {
    /// f_z per type, packets per interval (`relax::least_stream`).
    least: &'a [f64],
    /// The stream prices between parts (`prices::prices`).
    prices: &'a prices::Prices,
}

/// Options of one `dp` solve: `limit`, the caller's stop flag and gaps.
fn sub_options(limit: Duration, options: &SolveOptions) -> Option<SolveOptions> {
    let mut o = SolveOptions::default()
        .with_time_limit_s(limit.as_secs_f64().max(1e-3))
        .ok()?;
    if let Some(stop) = options.stop_flag() {
        o = o.with_stop_flag(stop.clone());
    }
    Some(o)
}

/// Solves one job with `dp` within `limit`.
fn run_job(
    problem: &Problem,
    tree: &Tree,
    relax_in: &RelaxIn,
    job: Job,
    limit: Duration,
    options: &SolveOptions,
) -> Found {
    let Some(o) = sub_options(limit, options) else {
        return match job {
            Job::Upper(p) => Found::Upper(p, None, None, true),
            Job::Lower(p) => Found::Lower(p, None, true),
        };
    };
    match job {
        Job::Upper(p) => {
            let part = &tree.parts[p].uavs;
            let sub = relax::sub_problem(problem, part);
            let Some(sub_problem) = &sub.problem else {
                return Found::Upper(p, Some((0.0, Vec::new())), Some(0.0), false);
            };
            match Dp::default().solve(sub_problem, &o) {
                Ok(s) => {
                    let stopped = matches!(s.status(), Status::Feasible | Status::LimitReached);
                    let plan = s
                        .plan()
                        .map(|c| (c.objective_j(), part_links(problem, part, &sub, c)));
                    let bound = match s.status() {
                        Status::Infeasible => None,
                        _ => s.bound_j(),
                    };
                    Found::Upper(p, plan, bound, stopped)
                }
                Err(_) => Found::Upper(p, None, None, false),
            }
        }
        Job::Lower(p) => {
            let part = &tree.parts[p].uavs;
            let Some(r) =
                relax::relaxation(problem, part, relax_in.least, relax_in.prices, DP_MAX_UAVS)
            else {
                return Found::Lower(p, None, false);
            };
            match crate::dp::relaxed_bound(&r.problem, &r.own, &o) {
                Ok(outcome) => {
                    // An infeasible relaxation would prove the whole infeasible; the backend
                    // does not claim that and keeps the part's other bound.
                    let (b, stopped) = match outcome {
                        RelaxedBound::Optimal(b) => (Some(b), false),
                        RelaxedBound::Stopped(b) => (Some(b), true),
                        RelaxedBound::Infeasible => (None, false),
                    };
                    Found::Lower(p, b.map(|b| relax::part_bound(&r, b)), stopped)
                }
                Err(_) => Found::Lower(p, None, false),
            }
        }
    }
}

/// The direct plan of a part (every sensor straight to its nearest base), if it passes the
/// checker on the part's sub-problem.
fn direct_part_plan(problem: &Problem, part: &[usize]) -> Option<PartPlan> {
    let sub = relax::sub_problem(problem, part);
    let Some(sub_problem) = &sub.problem else {
        return Some((0.0, Vec::new()));
    };
    let Sensing::Fixed(types) = sub_problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    let plan = direct_plan(sub_problem, types.clone());
    let checked = CheckedPlan::check(NAME, sub_problem, plan).ok()?;
    Some((
        checked.objective_j(),
        part_links(problem, part, &sub, &checked),
    ))
}

/// The links of a part's checked plan in fleet indices (the part's sink is the nearest base).
fn part_links(
    problem: &Problem,
    part: &[usize],
    sub: &relax::SubProblem,
    plan: &CheckedPlan,
) -> Vec<(usize, usize, Node)> {
    let routing = plan.plan().routing(part.len(), sub.types.len());
    let mut links = Vec::new();
    for (a, &i) in part.iter().enumerate() {
        for (y, &z) in sub.types.iter().enumerate() {
            match routing.get(a, y) {
                Some(Node::Uav(b)) => links.push((i, z, Node::Uav(part[b]))),
                Some(Node::Base(_)) => links.push((i, z, relax::sink_of(problem, i))),
                None => {}
            }
        }
    }
    links
}

/// The routing of the whole fleet from the union of the parts' links.
fn whole_routing(problem: &Problem, links: &[(usize, usize, Node)]) -> Routing {
    let mut routing = Routing::new(problem.n(), problem.m());
    for &(i, z, to) in links {
        routing.set(i, z, Some(to));
    }
    routing
}

/// The plan of the whole fleet under `routing` (its fixed sensors).
fn plan_of(problem: &Problem, routing: &Routing) -> Plan {
    let Sensing::Fixed(types) = problem.sensing() else {
        unreachable!("the decomposition takes fixed sensing only")
    };
    Plan::from_routing(problem, types.clone(), routing)
}

/// The best plan and bound of node `p`: the cheaper of its own plan and its children's union,
/// the larger of its own bound and its children's sum (`None` when some part has none).
fn combine(
    tree: &Tree,
    p: usize,
    upper: &[Option<PartPlan>],
    lower: &[f64],
) -> (Option<PartPlan>, Option<f64>) {
    let part = &tree.parts[p];
    if part.children.is_empty() {
        return (upper[p].clone(), Some(lower[p]));
    }
    let mut plan: Option<PartPlan> = Some((0.0, Vec::new()));
    let mut bound = 0.0;
    for &c in &part.children {
        let (u, l) = combine(tree, c, upper, lower);
        plan = match (plan, u) {
            (Some((e, mut links)), Some((ec, lc))) => {
                links.extend(lc);
                Some((e + ec, links))
            }
            _ => None,
        };
        bound += l.unwrap_or(0.0);
    }
    let plan = match (plan, &upper[p]) {
        (Some(a), Some(b)) => Some(if b.0 < a.0 { b.clone() } else { a }),
        (a, b) => a.or_else(|| b.clone()),
    };
    (plan, Some(bound.max(lower[p])))
}
