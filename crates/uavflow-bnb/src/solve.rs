//! The branch-and-bound search: incumbent seeding, node processing (propagation, relaxation,
//! heuristics, branching), node selection with dives, limits, and the [`Outcome`].
//!
//! # Bound bookkeeping
//! Every node carries a valid lower bound (its parent's, raised to its own relaxation bound once
//! solved). The proven global bound is `min(open nodes, closed nodes, incumbent)`, where
//! *closed* nodes are the ones fathomed by bound, by an integral relaxation, or left
//! unresolved after a numerical failure (only nodes proven infeasible contribute nothing). This
//! is never above the true optimum, even though nodes are pruned with a gap tolerance.
//!
//! # Pruning
//! With incumbent value `z`, a node is pruned when `bound >= z - max(abs_gap, rel_gap * |z|)`.
//! The status is `Optimal` iff `z - proven_bound <= max(abs_gap, rel_gap * |z|)`.

use std::time::{Duration, Instant};

use crate::branch::{self, Candidate, PseudoCosts, DOWN, UP};
use crate::error::BnbError;
use crate::heuristic::{round_into, Heuristic, HeuristicContext};
use crate::node::{BranchInfo, Node, NodeQueue};
use crate::problem::Problem;
use crate::propagate::{PropStatus, Propagator};
use crate::relax::{RelaxModel, RelaxWorkspace, Relaxation};
use crate::settings::{
    BranchingRule, NodeSelection, PseudoCostInit, RelaxationSettings, Settings, StopFlag,
};

/// Tightest tolerance a sharpening re-solve asks Clarabel for.
const SHARPEST: f64 = 1e-14;

/// Final status of a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Status {
    /// The incumbent is optimal within the gap tolerances.
    Optimal,
    /// A limit was hit (or numerical failures left the gap open) with an incumbent.
    Feasible,
    /// Proven infeasible (every node was infeasible).
    Infeasible,
    /// A relaxation with no finite bound was unbounded below (for MILPs with rational data and
    /// a feasible point this means the problem is unbounded; without an incumbent it may also
    /// be infeasible).
    Unbounded,
    /// A limit was hit before any feasible point was found.
    LimitNoSolution,
    /// The search finished without an incumbent, but some relaxations failed numerically, so
    /// infeasibility is not proven (the bound is still valid).
    Inconclusive,
}

/// Result of [`solve`].
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Final status.
    pub status: Status,
    /// Best feasible point found (integer entries are exact integers when that stays feasible).
    pub x: Option<Vec<f64>>,
    /// Objective `c^T x + c0` of `x`.
    pub objective: Option<f64>,
    /// Proven lower bound on the optimum (`+inf` when infeasible, `-inf` when unbounded).
    pub bound: f64,
    /// Nodes explored (propagated and/or relaxed; nodes pruned on selection are not counted).
    pub nodes: u64,
    /// Clarabel relaxations solved (including strong branching and heuristics).
    pub relaxations: u64,
    /// Nodes whose relaxation failed and that could not be branched further.
    pub unresolved_nodes: u64,
    /// Index of the initial incumbent that seeded the search, if one was feasible.
    pub seeded_from: Option<usize>,
    /// Wall-clock time of the solve.
    pub time: Duration,
}

impl Outcome {
    /// Absolute gap `objective - bound`, if an incumbent exists.
    pub fn gap(&self) -> Option<f64> {
        self.objective.map(|z| z - self.bound)
    }
}

/// Solves `problem`; `initial_incumbents` are checked and the best feasible one seeds the search.
pub fn solve(
    problem: &Problem,
    settings: &Settings,
    initial_incumbents: &[Vec<f64>],
) -> Result<Outcome, BnbError> {
    solve_with(problem, settings, initial_incumbents, None)
}

/// Like [`solve`], with an optional [`Heuristic`] called at every fractional node.
pub fn solve_with(
    problem: &Problem,
    settings: &Settings,
    initial_incumbents: &[Vec<f64>],
    heuristic: Option<&mut dyn Heuristic>,
) -> Result<Outcome, BnbError> {
    settings.validate()?;
    for (index, x) in initial_incumbents.iter().enumerate() {
        if x.len() != problem.num_vars() {
            return Err(BnbError::IncumbentDimension {
                index,
                expected: problem.num_vars(),
                got: x.len(),
            });
        }
    }
    let mut search = Search::new(problem, settings, heuristic);
    let mut seeded_from = None;
    for (i, x) in initial_incumbents.iter().enumerate() {
        if search.offer(x) == Offer::Improved {
            seeded_from = Some(i);
        }
    }
    let mut out = search.run()?;
    out.seeded_from = seeded_from;
    Ok(out)
}

/// Result of offering a point as incumbent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Offer {
    Infeasible,
    NotBetter,
    Improved,
}

impl Offer {
    fn feasible(self) -> bool {
        self != Offer::Infeasible
    }
}

enum NodeResult {
    Closed,
    Branched {
        down: Node,
        up: Node,
        prefer_up: bool,
    },
    Unbounded,
}

/// Strong-branching evaluation of one child.
enum ChildEval {
    Infeasible,
    Solved { obj: f64, bound: f64 },
    Unknown,
}

struct Choice {
    cand: Candidate,
    child_bound: [f64; 2],
    recorded: bool,
}

enum Selection {
    Branch(Choice),
    Infeasible,
}

struct Search<'a, 'h> {
    p: &'a Problem,
    s: &'a Settings,
    model: RelaxModel,
    prop: Propagator,
    ws: RelaxWorkspace,
    integral: Vec<bool>,
    root_lb: Vec<f64>,
    root_ub: Vec<f64>,
    queue: NodeQueue,
    pc: PseudoCosts,
    incumbent: Option<(Vec<f64>, f64)>,
    closed_min: f64,
    unresolved: u64,
    nodes: u64,
    relaxations: u64,
    next_id: u64,
    start: Instant,
    heuristic: Option<&'h mut dyn Heuristic>,
    cands: Vec<Candidate>,
    scratch: Vec<f64>,
    sb_lb: Vec<f64>,
    sb_ub: Vec<f64>,
}

impl<'a, 'h> Search<'a, 'h> {
    fn new(p: &'a Problem, s: &'a Settings, heuristic: Option<&'h mut dyn Heuristic>) -> Self {
        let n = p.num_vars();
        Search {
            p,
            s,
            model: RelaxModel::new(p, s.scaling),
            prop: Propagator::new(p),
            ws: RelaxWorkspace::default(),
            integral: p.variables().iter().map(|v| v.kind.is_integral()).collect(),
            root_lb: p.variables().iter().map(|v| v.lower).collect(),
            root_ub: p.variables().iter().map(|v| v.upper).collect(),
            queue: NodeQueue::default(),
            pc: PseudoCosts::new(n),
            incumbent: None,
            closed_min: f64::INFINITY,
            unresolved: 0,
            nodes: 0,
            relaxations: 0,
            next_id: 0,
            start: Instant::now(),
            heuristic,
            cands: Vec::new(),
            scratch: Vec::new(),
            sb_lb: Vec::with_capacity(n),
            sb_ub: Vec::with_capacity(n),
        }
    }

    fn cutoff(&self) -> f64 {
        self.incumbent
            .as_ref()
            .map_or(f64::INFINITY, |(_, z)| z - self.s.gap_tolerance(*z))
    }

    fn time_left(&self) -> Option<f64> {
        self.s
            .time_limit
            .map(|t| t.saturating_sub(self.start.elapsed()).as_secs_f64())
    }

    fn out_of_time(&self) -> bool {
        self.s.time_limit.is_some_and(|t| self.start.elapsed() >= t)
            || self.s.stop.as_ref().is_some_and(StopFlag::raised)
    }

    /// Verifies `x` (integers snapped first when that stays feasible) and keeps it if better.
    fn offer(&mut self, x: &[f64]) -> Offer {
        let (ft, it) = (self.s.feasibility_tol, self.s.integrality_tol);
        let mut snapped = x.to_vec();
        for (v, &int) in snapped.iter_mut().zip(&self.integral) {
            if int && (*v - v.round()).abs() <= it {
                *v = v.round();
            }
        }
        let point = if self.p.check_point(&snapped, ft, it).is_ok() {
            snapped
        } else if self.p.check_point(x, ft, it).is_ok() {
            x.to_vec()
        } else {
            return Offer::Infeasible;
        };
        let z = self.p.objective_value(&point);
        if self.incumbent.as_ref().is_some_and(|(_, best)| z >= *best) {
            return Offer::NotBetter;
        }
        if self.s.verbose {
            eprintln!("[bnb] node {:>7}  new incumbent {z:.10e}", self.nodes);
        }
        self.incumbent = Some((point, z));
        Offer::Improved
    }

    fn relax(&mut self, lb: &[f64], ub: &[f64]) -> Result<Relaxation, BnbError> {
        self.relaxations += 1;
        let tl = self.time_left();
        self.model.solve(
            &mut self.ws,
            lb,
            ub,
            &self.s.relaxation,
            self.s.feasibility_tol,
            tl,
        )
    }

    /// When only the relaxation's accuracy keeps `bound` below the cutoff (its primal objective
    /// `obj` is above it), re-solves once with 100x tighter tolerances and keeps the better bound.
    fn sharpen(
        &mut self,
        lb: &[f64],
        ub: &[f64],
        bound: &mut f64,
        obj: f64,
    ) -> Result<(), BnbError> {
        let cutoff = self.cutoff();
        if *bound >= cutoff || obj < cutoff || self.out_of_time() {
            return Ok(());
        }
        let r = self.s.relaxation;
        let tight = RelaxationSettings {
            tol_gap_abs: (r.tol_gap_abs * 1e-2).max(SHARPEST),
            tol_gap_rel: (r.tol_gap_rel * 1e-2).max(SHARPEST),
            tol_feas: (r.tol_feas * 1e-1).max(SHARPEST),
            max_iter: r.max_iter.saturating_mul(2),
            ..r
        };
        self.relaxations += 1;
        let tl = self.time_left();
        if let Relaxation::Optimal { bound: b, .. } =
            self.model
                .solve(&mut self.ws, lb, ub, &tight, self.s.feasibility_tol, tl)?
        {
            *bound = bound.max(b);
        }
        Ok(())
    }

    fn propagate(&mut self, lb: &mut [f64], ub: &mut [f64], seeds: Option<&[usize]>) -> PropStatus {
        let s = self.s;
        self.prop.propagate(
            lb,
            ub,
            seeds,
            s.propagation_rounds,
            s.feasibility_tol,
            s.integrality_tol,
        )
    }

    /// Fixes the integers of `x` (rounded) and solves the remaining continuous relaxation.
    fn fix_and_resolve(&mut self, x: &[f64], lb: &[f64], ub: &[f64]) -> Result<bool, BnbError> {
        let mut flb = lb.to_vec();
        let mut fub = ub.to_vec();
        let mut seeds = Vec::new();
        for j in 0..x.len() {
            if self.integral[j] {
                let v = x[j].round().clamp(lb[j], ub[j]);
                flb[j] = v;
                fub[j] = v;
                seeds.push(j);
            }
        }
        if self.propagate(&mut flb, &mut fub, Some(&seeds)) == PropStatus::Infeasible {
            return Ok(false);
        }
        match self.relax(&flb, &fub)? {
            Relaxation::Optimal { x, .. } | Relaxation::Unknown { x: Some(x) } => {
                Ok(self.offer(&x).feasible())
            }
            _ => Ok(false),
        }
    }

    fn run(mut self) -> Result<Outcome, BnbError> {
        let mut lb = self.root_lb.clone();
        let mut ub = self.root_ub.clone();
        let root_ok = self.propagate(&mut lb, &mut ub, None) == PropStatus::Feasible;
        self.root_lb = lb;
        self.root_ub = ub;
        let dives = matches!(
            self.s.node_selection,
            NodeSelection::BestBoundWithDives { .. }
        );
        let period = match self.s.node_selection {
            NodeSelection::BestBoundWithDives { period } => period,
            NodeSelection::BestBound => u64::MAX,
        };
        let mut limit_hit = false;
        let mut dive_next: Option<Node> = None;
        if root_ok {
            self.nodes_push_root();
        }
        let (mut in_dive, mut since_dive) = (false, 0u64);
        loop {
            if self.out_of_time() || self.s.node_limit.is_some_and(|l| self.nodes >= l) {
                limit_hit = true;
                break;
            }
            let node = match dive_next.take() {
                Some(n) => n,
                None => match self.queue.pop() {
                    Some(n) => {
                        since_dive += 1;
                        n
                    }
                    None => break,
                },
            };
            if node.bound >= self.cutoff() {
                self.closed_min = self.closed_min.min(node.bound);
                in_dive = false;
                continue;
            }
            self.nodes += 1;
            if self.s.verbose && self.nodes % 100 == 0 {
                eprintln!(
                    "[bnb] node {:>7}  open {:>6}  bound {:.10e}  incumbent {:?}",
                    self.nodes,
                    self.queue.len(),
                    self.queue.min_bound().min(node.bound),
                    self.incumbent.as_ref().map(|i| i.1)
                );
            }
            match self.process(node)? {
                NodeResult::Unbounded => {
                    return Ok(self.finish(Status::Unbounded, f64::NEG_INFINITY))
                }
                NodeResult::Closed => in_dive = false,
                NodeResult::Branched {
                    down,
                    up,
                    prefer_up,
                } => {
                    let dive =
                        dives && (self.incumbent.is_none() || in_dive || since_dive >= period);
                    let (first, second) = if prefer_up { (up, down) } else { (down, up) };
                    if dive {
                        in_dive = true;
                        since_dive = 0;
                        self.queue.push(second);
                        dive_next = Some(first);
                    } else {
                        self.queue.push(first);
                        self.queue.push(second);
                    }
                }
            }
        }
        if let Some(n) = dive_next {
            self.queue.push(n);
        }
        let open_min = self.queue.min_bound();
        let inc = self.incumbent.as_ref().map_or(f64::INFINITY, |i| i.1);
        let bound = open_min.min(self.closed_min).min(inc);
        let status = match &self.incumbent {
            Some((_, z)) if *z - bound <= self.s.gap_tolerance(*z) => Status::Optimal,
            Some(_) => Status::Feasible,
            None if limit_hit && self.queue.len() > 0 => Status::LimitNoSolution,
            None if self.unresolved > 0 => Status::Inconclusive,
            None => Status::Infeasible,
        };
        Ok(self.finish(status, bound))
    }

    fn nodes_push_root(&mut self) {
        let id = self.next_id;
        self.next_id += 1;
        self.queue.push(Node {
            id,
            depth: 0,
            bound: f64::NEG_INFINITY,
            changes: Vec::new(),
            branch: None,
        });
    }

    fn finish(self, status: Status, bound: f64) -> Outcome {
        let (x, objective) = match self.incumbent {
            Some((x, z)) => (Some(x), Some(z)),
            None => (None, None),
        };
        Outcome {
            status,
            x,
            objective,
            bound,
            nodes: self.nodes,
            relaxations: self.relaxations,
            unresolved_nodes: self.unresolved,
            seeded_from: None,
            time: self.start.elapsed(),
        }
    }

    fn process(&mut self, node: Node) -> Result<NodeResult, BnbError> {
        let (mut lb, mut ub) = (Vec::new(), Vec::new());
        node.bounds_into(&self.root_lb, &self.root_ub, &mut lb, &mut ub);
        if let Some(b) = node.branch {
            if self.propagate(&mut lb, &mut ub, Some(&[b.var])) == PropStatus::Infeasible {
                return Ok(NodeResult::Closed);
            }
        }
        let (x, obj, mut node_bound) = match self.relax(&lb, &ub)? {
            Relaxation::Infeasible => return Ok(NodeResult::Closed),
            Relaxation::Unbounded if node.bound == f64::NEG_INFINITY => {
                return Ok(NodeResult::Unbounded)
            }
            // An unbounded child of a bounded parent is a numerical contradiction: unknown.
            Relaxation::Unbounded => return self.unknown(&node, None, &lb, &ub),
            Relaxation::Unknown { x } => return self.unknown(&node, x, &lb, &ub),
            Relaxation::Optimal { x, obj, bound } => (x, obj, node.bound.max(bound)),
        };
        if let Some(b) = node.branch.filter(|b| !b.recorded) {
            if let Some(parent_obj) = b.parent_obj {
                self.pc.record(b.var, b.dir, b.delta, obj - parent_obj);
            }
        }
        self.sharpen(&lb, &ub, &mut node_bound, obj)?;
        if node_bound >= self.cutoff() {
            self.closed_min = self.closed_min.min(node_bound);
            return Ok(NodeResult::Closed);
        }
        let mut cands = std::mem::take(&mut self.cands);
        branch::fractional_candidates(&x, &self.integral, self.s.integrality_tol, &mut cands);
        if cands.is_empty() {
            self.cands = cands;
            let accepted = self.offer(&x).feasible() || self.fix_and_resolve(&x, &lb, &ub)?;
            if !accepted {
                self.unresolved += 1;
            }
            self.sharpen(&lb, &ub, &mut node_bound, obj)?;
            self.closed_min = self.closed_min.min(node_bound);
            return Ok(NodeResult::Closed);
        }
        self.heuristics(&node, &x, &lb, &ub)?;
        self.sharpen(&lb, &ub, &mut node_bound, obj)?;
        if node_bound >= self.cutoff() {
            self.cands = cands;
            self.closed_min = self.closed_min.min(node_bound);
            return Ok(NodeResult::Closed);
        }
        let sel = self.select(&cands, obj, node_bound, &lb, &ub)?;
        self.cands = cands;
        let choice = match sel {
            Selection::Infeasible => return Ok(NodeResult::Closed),
            Selection::Branch(c) => c,
        };
        Ok(self.branch_on(&node, &lb, &ub, choice, Some(obj)))
    }

    fn heuristics(
        &mut self,
        node: &Node,
        x: &[f64],
        lb: &[f64],
        ub: &[f64],
    ) -> Result<(), BnbError> {
        if self.s.rounding_heuristic {
            let mut r = std::mem::take(&mut self.scratch);
            round_into(x, &self.integral, lb, ub, &mut r);
            self.offer(&r);
            self.scratch = r;
            if node.depth == 0 && self.incumbent.is_none() {
                self.fix_and_resolve(x, lb, ub)?;
            }
        }
        if let Some(h) = self.heuristic.take() {
            let ctx = HeuristicContext {
                problem: self.p,
                relaxation: x,
                lower: lb,
                upper: ub,
                depth: node.depth,
                node: self.nodes,
                incumbent: self.incumbent.as_ref().map(|i| i.1),
            };
            let proposal = h.propose(&ctx);
            self.heuristic = Some(h);
            if let Some(p) = proposal {
                if p.len() == self.p.num_vars() {
                    self.offer(&p);
                }
            }
        }
        Ok(())
    }

    /// A node without a usable relaxation keeps its inherited bound and is split on some
    /// unfixed integer variable; with none left it stays unresolved.
    fn unknown(
        &mut self,
        node: &Node,
        x: Option<Vec<f64>>,
        lb: &[f64],
        ub: &[f64],
    ) -> Result<NodeResult, BnbError> {
        let mut cand = None;
        if let Some(x) = &x {
            self.heuristics(node, x, lb, ub)?;
            let mut cands = std::mem::take(&mut self.cands);
            branch::fractional_candidates(x, &self.integral, self.s.integrality_tol, &mut cands);
            cand = branch::most_fractional(&cands);
            self.cands = cands;
        }
        if cand.is_none() {
            cand = (0..lb.len())
                .find(|&j| self.integral[j] && lb[j] < ub[j])
                .map(|j| {
                    let split = match (lb[j].is_finite(), ub[j].is_finite()) {
                        (true, true) => ((lb[j] + ub[j]) / 2.0).floor(),
                        (true, false) => lb[j],
                        (false, true) => ub[j] - 1.0,
                        (false, false) => 0.0,
                    };
                    Candidate {
                        var: j,
                        value: split + 0.5,
                        frac: 0.5,
                    }
                });
        }
        match cand {
            Some(cand) => {
                let choice = Choice {
                    cand,
                    child_bound: [node.bound; 2],
                    recorded: true,
                };
                Ok(self.branch_on(node, lb, ub, choice, None))
            }
            None => {
                self.unresolved += 1;
                self.closed_min = self.closed_min.min(node.bound);
                Ok(NodeResult::Closed)
            }
        }
    }

    fn branch_on(
        &mut self,
        node: &Node,
        lb: &[f64],
        ub: &[f64],
        choice: Choice,
        obj: Option<f64>,
    ) -> NodeResult {
        let Choice {
            cand,
            child_bound,
            recorded,
        } = choice;
        let j = cand.var;
        let make = |dir: usize, this: &mut Self| {
            let (mut l, mut u) = (lb[j], ub[j]);
            if dir == DOWN {
                u = cand.value.floor().max(l);
            } else {
                l = cand.value.ceil().min(u);
            }
            let mut changes = Vec::new();
            for k in 0..lb.len() {
                let (nl, nu) = if k == j { (l, u) } else { (lb[k], ub[k]) };
                if nl != this.root_lb[k] || nu != this.root_ub[k] {
                    changes.push((k, nl, nu));
                }
            }
            let id = this.next_id;
            this.next_id += 1;
            let delta = if dir == DOWN {
                cand.frac
            } else {
                1.0 - cand.frac
            };
            Node {
                id,
                depth: node.depth + 1,
                bound: child_bound[dir].max(node.bound),
                changes,
                branch: Some(BranchInfo {
                    var: j,
                    dir,
                    delta,
                    parent_obj: obj,
                    recorded,
                }),
            }
        };
        let down = make(DOWN, self);
        let up = make(UP, self);
        NodeResult::Branched {
            down,
            up,
            prefer_up: cand.frac >= 0.5,
        }
    }

    /// Propagates and solves one strong-branching child (`dir` sets the bound of `var` to
    /// `value`); integral child solutions are offered as incumbents.
    fn strong_child(
        &mut self,
        lb: &[f64],
        ub: &[f64],
        var: usize,
        dir: usize,
        value: f64,
    ) -> Result<ChildEval, BnbError> {
        let (mut l, mut u) = (
            std::mem::take(&mut self.sb_lb),
            std::mem::take(&mut self.sb_ub),
        );
        l.clear();
        l.extend_from_slice(lb);
        u.clear();
        u.extend_from_slice(ub);
        if dir == DOWN {
            u[var] = value;
        } else {
            l[var] = value;
        }
        let eval = if self.propagate(&mut l, &mut u, Some(&[var])) == PropStatus::Infeasible {
            Ok(ChildEval::Infeasible)
        } else {
            self.relax(&l, &u).map(|r| match r {
                Relaxation::Infeasible => ChildEval::Infeasible,
                Relaxation::Optimal { x, obj, bound } => {
                    let mut fr = std::mem::take(&mut self.cands);
                    branch::fractional_candidates(
                        &x,
                        &self.integral,
                        self.s.integrality_tol,
                        &mut fr,
                    );
                    if fr.is_empty() {
                        self.offer(&x);
                    }
                    self.cands = fr;
                    ChildEval::Solved { obj, bound }
                }
                Relaxation::Unbounded | Relaxation::Unknown { .. } => ChildEval::Unknown,
            })
        };
        self.sb_lb = l;
        self.sb_ub = u;
        eval
    }

    fn select(
        &mut self,
        cands: &[Candidate],
        obj: f64,
        node_bound: f64,
        lb: &[f64],
        ub: &[f64],
    ) -> Result<Selection, BnbError> {
        let plain = |c: Candidate| {
            Selection::Branch(Choice {
                cand: c,
                child_bound: [node_bound; 2],
                recorded: false,
            })
        };
        let most_frac = || {
            branch::most_fractional(cands)
                .map(plain)
                .unwrap_or(Selection::Infeasible)
        };
        let (reliability, init) = match self.s.branching {
            BranchingRule::MostFractional => return Ok(most_frac()),
            BranchingRule::PseudoCost { reliability, init } => (reliability, init),
        };
        let max_sb = match init {
            PseudoCostInit::MostFractional => {
                if !self.pc.any_observed() {
                    return Ok(most_frac());
                }
                0
            }
            PseudoCostInit::StrongBranching { max_candidates } => max_candidates,
        };
        // Unreliable candidates to evaluate by strong branching: the most fractional ones.
        let mut order = cands.to_vec();
        branch::by_fractionality(&mut order);
        let mut strong: Vec<usize> = order
            .iter()
            .filter(|c| !self.pc.is_reliable(c.var, reliability))
            .take(max_sb)
            .map(|c| c.var)
            .collect();
        strong.sort_unstable();
        let mut best: Option<(f64, Choice)> = None;
        for &c in cands {
            let (score, choice) = if strong.binary_search(&c.var).is_ok() && !self.out_of_time() {
                let mut gains = [0.0; 2];
                let mut child_bound = [node_bound; 2];
                let mut infeasible = [false; 2];
                for dir in [DOWN, UP] {
                    let delta = if dir == DOWN { c.frac } else { 1.0 - c.frac };
                    let bound_change = if dir == DOWN {
                        c.value.floor()
                    } else {
                        c.value.ceil()
                    };
                    match self.strong_child(lb, ub, c.var, dir, bound_change)? {
                        ChildEval::Infeasible => infeasible[dir] = true,
                        ChildEval::Solved {
                            obj: child_obj,
                            bound,
                        } => {
                            gains[dir] = (child_obj - obj).max(0.0);
                            self.pc.record(c.var, dir, delta, child_obj - obj);
                            child_bound[dir] = bound.max(node_bound);
                        }
                        ChildEval::Unknown => gains[dir] = self.pc.estimate(c.var, dir) * delta,
                    }
                }
                if infeasible[DOWN] && infeasible[UP] {
                    return Ok(Selection::Infeasible);
                }
                let choice = Choice {
                    cand: c,
                    child_bound,
                    recorded: true,
                };
                if infeasible[DOWN] || infeasible[UP] {
                    // One side is empty: branching here just tightens the variable.
                    return Ok(Selection::Branch(choice));
                }
                (branch::product_score(gains[DOWN], gains[UP]), choice)
            } else {
                (
                    self.pc.score(&c),
                    Choice {
                        cand: c,
                        child_bound: [node_bound; 2],
                        recorded: false,
                    },
                )
            };
            if best.as_ref().is_none_or(|(s, _)| score > *s) {
                best = Some((score, choice));
            }
        }
        Ok(best.map_or(Selection::Infeasible, |(_, c)| Selection::Branch(c)))
    }
}
