//! The exact search: every routing structure (sensor set and forest) with its energy
//! C + sum of w_e |p_i - p_j|^beta, and a spatial branch and bound over the end positions of
//! each, all structures in one queue ordered by lower bound. The module doc of
//! [`crate::motion`] describes the method.

mod conic;
mod finish;
mod node;
mod polish;
mod program;

use std::collections::BinaryHeap;

use uavflow_model::{evaluate, Motion, MotionProblem, Plan, Problem};

use crate::motion::bound::dist;
use crate::motion::clock::Clock;
use crate::motion::geometry::angle;
use crate::motion::scene::{Scene, MAX_BASES, MAX_CODES, MAX_N};
use crate::motion::structure::{structures, Structure};
use conic::{Accuracy, Conic, Outcome};
use node::{children, Node, Queued, Split};
use program::{relaxation, restriction, secant_slope, Relaxed, Setting, NONE};

/// Clarabel's tolerance for relaxations (the bound allows for the gap it reaches).
const RELAX_TOL: f64 = 1e-9;

/// Clarabel's tolerance for a relaxation solved again after reaching only reduced accuracy.
const RETRY_TOL: f64 = 1e-7;

/// Clarabel's tolerance for restrictions (their answers become incumbents).
const RESTRICT_TOL: f64 = 1e-10;

/// Violations of the nonconvex constraints below this (relative) count as met.
const MET: f64 = 1e-9;

/// Relaxed points whose worst violation is below this (relative) start a local improvement.
const NEAR: f64 = 0.05;

/// Rounds of the local improvement (restriction, re-anchor, repeat).
const ROUNDS: usize = 12;

/// The local improvement stops once a round lowers the energy by less than this (relative);
/// Newton's method (`polish.rs`) settles the incumbent from there.
const SETTLED: f64 = 1e-6;

/// Below the incumbent's energy by this much (relative), a near-feasible relaxed point deep in
/// the tree is worth a local improvement.
const PROMISING: f64 = 1e-3;

/// A decision found: every UAV's motion, the interval at its end positions, and the plan the
/// model accepted there with its energy.
#[derive(Debug, Clone)]
pub(crate) struct Found {
    /// Every UAV's motion.
    pub motion: Vec<Motion>,
    /// The interval at the end positions.
    pub problem: Problem,
    /// The plan, checked by the model at the end positions.
    pub plan: Plan,
    /// Its objective sum_i w_i E_i as the model computes it, J.
    pub energy_j: f64,
}

/// What the exact search established.
#[derive(Debug, Clone)]
pub(crate) struct Answer {
    /// The best decision found.
    pub best: Option<Found>,
    /// A lower bound on the objective sum_i w_i E_i of every decision of the interval, J (at
    /// most the best one's).
    pub bound_j: f64,
    /// Whether the search ran to its end: no limit stopped it and no node was left unsolved.
    /// With `best`, its energy is then within the options' gap of `bound_j`; without, no
    /// decision exists.
    pub complete: bool,
    /// Convex programs solved.
    pub programs: u64,
    /// Number of routing structures searched.
    pub structures: usize,
}

/// Whether the exact search takes `problem`: at most [`MAX_N`] UAVs and [`MAX_BASES`] bases,
/// at most [`MAX_CODES`] parent combinations, and some motion (v_max > 0; without motion the
/// interval is a fixed-position one).
pub(crate) fn applies(problem: &MotionProblem) -> bool {
    problem.n() <= MAX_N
        && problem.start().n_bases() <= MAX_BASES
        && problem.limits().speed_mps[1] * problem.interval_s() > 0.0
        && Scene::new(problem).parent_codes() <= MAX_CODES
}

/// One violated nonconvex constraint of a relaxed point, and how to split for it.
#[derive(Debug, Clone, Copy)]
struct Violated {
    split: Split,
    /// Relative size of the violation.
    amount: f64,
    /// Whether splitting for it is likely to raise the bound (it involves the objective):
    /// such violations are split first.
    active: bool,
}

/// The state of one exact search.
struct Search<'a> {
    problem: &'a MotionProblem,
    clock: &'a Clock<'a>,
    set: Setting,
    structures: Vec<Structure>,
    conic: Conic,
    queue: BinaryHeap<Queued>,
    best: Option<Found>,
    /// Least bound of the nodes pruned against the incumbent, J.
    pruned_j: f64,
    /// Least bound of the nodes left unsolved (numerical trouble, nothing left to split), J.
    unsolved_j: f64,
    programs: u64,
}

/// Runs the exact search on `problem` within `clock`.
pub(crate) fn search(problem: &MotionProblem, clock: &Clock<'_>) -> Answer {
    let scene = Scene::new(problem);
    let structures = structures(&scene, problem.start());
    let mut s = Search {
        problem,
        clock,
        set: Setting::new(scene),
        queue: BinaryHeap::new(),
        structures,
        conic: Conic::default(),
        best: None,
        pruned_j: f64::INFINITY,
        unsolved_j: f64::INFINITY,
        programs: 0,
    };
    let mut open_j = f64::INFINITY;
    let mut limited = false;
    // The structures' roots come sorted by bound, so they join the queue one at a time, as
    // the next one would be popped: the queue holds the nodes split so far and never every
    // root (hundreds of thousands of nodes with six UAVs).
    let mut next_root = 0;
    while let Some(Queued(node)) = s.next_node(&mut next_root) {
        if s.closes(node.bound_j) {
            open_j = node.bound_j;
            break;
        }
        if clock.expired() {
            open_j = node.bound_j;
            limited = true;
            break;
        }
        s.process(node);
    }
    let mut bound_j = open_j.min(s.pruned_j).min(s.unsolved_j);
    if let Some(b) = &s.best {
        bound_j = bound_j.min(b.energy_j);
    }
    Answer {
        structures: s.structures.len(),
        complete: !limited && s.unsolved_j == f64::INFINITY,
        best: s.best,
        bound_j,
        programs: s.programs,
    }
}

impl Search<'_> {
    /// The next node to process: the queue's best, or the root of structure `*next_root`
    /// when it comes first in the queue's order (it is then consumed); `None` when both are
    /// exhausted.
    fn next_node(&mut self, next_root: &mut usize) -> Option<Queued> {
        let root = self
            .structures
            .get(*next_root)
            .map(|st| Queued(Node::root(*next_root, st.cheap_j)));
        match (root, self.queue.peek()) {
            (Some(root), Some(top)) if root <= *top => self.queue.pop(),
            (Some(root), _) => {
                *next_root += 1;
                Some(root)
            }
            (None, _) => self.queue.pop(),
        }
    }

    /// Whether a node bounded by `bound_j` cannot hold a decision better than the incumbent by
    /// more than the options' gap.
    fn closes(&self, bound_j: f64) -> bool {
        self.best
            .as_ref()
            .is_some_and(|b| self.clock.options().gap_closed(b.energy_j, bound_j))
    }

    /// Solves `node`'s relaxation; prunes it, improves the incumbent from it, or splits it.
    fn process(&mut self, node: Node) {
        let st = &self.structures[node.structure];
        let Some(relaxed) = relaxation(&self.set, st, &node, &mut self.conic) else {
            return;
        };
        self.programs += 1;
        let mut outcome = self.conic.solve(Accuracy {
            tol: RELAX_TOL,
            time_limit_s: self.clock.remaining_s(),
        });
        let wide = match &outcome {
            Outcome::Solved {
                reduced: true,
                value,
                bound,
                ..
            } => value - bound > RETRY_TOL * value.abs().max(1.0),
            Outcome::Unknown => true,
            _ => false,
        };
        if wide {
            // Clarabel's reduced accuracy can leave a wide margin: a looser full accuracy often
            // gives a closer bound.
            self.programs += 1;
            let retry = self.conic.solve(Accuracy {
                tol: RETRY_TOL,
                time_limit_s: self.clock.remaining_s(),
            });
            let better = match (&retry, &outcome) {
                (Outcome::Solved { bound: b, .. }, Outcome::Solved { bound: a, .. }) => b > a,
                (Outcome::Solved { .. } | Outcome::Infeasible, Outcome::Unknown) => true,
                _ => false,
            };
            if better {
                outcome = retry;
            }
        }
        let (x, bound, value) = match outcome {
            Outcome::Infeasible => return,
            Outcome::Unknown => {
                self.unsolved_j = self.unsolved_j.min(node.bound_j);
                return;
            }
            Outcome::Solved {
                x, bound, value, ..
            } => (x, bound, value),
        };
        let bound_j = self.set.energy(st, bound).max(node.bound_j);
        let value_j = self.set.energy(st, value);
        if self.closes(bound_j) {
            self.pruned_j = self.pruned_j.min(bound_j);
            return;
        }
        let ends = self.positions(&x);
        let violated = self.violations(st, &node, &relaxed, &ends, &x);
        let worst = violated.iter().map(|v| v.amount).fold(0.0, f64::max);
        if worst <= MET {
            self.offer(node.structure, &ends);
        }
        // The local improvement only makes incumbents (pruning never relies on it): at the
        // roots, without an incumbent, and from near-feasible points clearly below the
        // incumbent. Deeper near-feasible points mostly lead back to the incumbent, and the
        // restrictions would cost more than the relaxations themselves.
        let promising = self
            .best
            .as_ref()
            .is_some_and(|b| value_j < b.energy_j - PROMISING * b.energy_j.abs());
        if self.best.is_none() || node.depth == 0 || (worst <= NEAR && promising) {
            self.improve(node.structure, &ends);
        }
        if self.closes(bound_j) {
            self.pruned_j = self.pruned_j.min(bound_j);
            return;
        }
        let node = Node { bound_j, ..node };
        // Split for the worst violation that involves the objective, else the worst one.
        let mut order: Vec<Violated> = violated.into_iter().filter(|v| v.amount > MET).collect();
        order.sort_by(|a, b| b.active.cmp(&a.active).then(b.amount.total_cmp(&a.amount)));
        for v in &order {
            if let Some(kids) = children(&node, v.split) {
                self.queue.extend(kids.into_iter().map(Queued));
                return;
            }
        }
        // The relaxed point meets every constraint, yet its bound (Clarabel's margin) does not
        // close the node: split it anyway, so that smaller relaxations bound it more closely.
        if order.is_empty() {
            let st = &self.structures[node.structure];
            if let Some(split) = self.any_split(st, &node, &relaxed, &ends) {
                if let Some(kids) = children(&node, split) {
                    self.queue.extend(kids.into_iter().map(Queued));
                    return;
                }
            }
        }
        // Nothing left to split (or the relaxed point meets everything and still no
        // incumbent closes it): the node stays unsolved, with its bound.
        self.unsolved_j = self.unsolved_j.min(bound_j);
    }

    /// The end positions (m) of a program's solution `x`.
    fn positions(&self, x: &[f64]) -> Vec<[f64; 2]> {
        (0..self.set.scene.n)
            .map(|i| self.set.frame.from([x[2 * i], x[2 * i + 1]]))
            .collect()
    }

    /// The nonconvex constraints the relaxed point (`ends`, program solution `x`) breaks:
    /// v_min, r_safe, and (infocon) with two or more sensors.
    fn violations(
        &self,
        st: &Structure,
        node: &Node,
        relaxed: &Relaxed,
        ends: &[[f64; 2]],
        x: &[f64],
    ) -> Vec<Violated> {
        let scene = &self.set.scene;
        let n = scene.n;
        let mut out = Vec::new();
        if scene.r_min > 0.0 {
            for (i, (e, q)) in ends.iter().zip(&scene.q).enumerate() {
                let v = [e[0] - q[0], e[1] - q[1]];
                let amount = (scene.r_min - v[0].hypot(v[1])) / scene.r_min;
                if amount > 0.0 {
                    let theta = if v[0].hypot(v[1]) > 1e-12 * scene.r_max {
                        angle(v)
                    } else {
                        node.heading[i].map_or(0.0, |s| s.mid())
                    };
                    out.push(Violated {
                        split: Split::Heading(i, theta),
                        amount,
                        active: st.active(i),
                    });
                }
            }
        }
        if scene.safety > 0.0 {
            for i in 0..n {
                for j in i + 1..n {
                    let k = scene.pair_index(i, j);
                    let v = [ends[j][0] - ends[i][0], ends[j][1] - ends[i][1]];
                    let amount = (scene.safety - v[0].hypot(v[1])) / scene.safety;
                    if amount > 0.0 {
                        let theta = if v[0].hypot(v[1]) > 1e-12 * scene.safety {
                            angle(v)
                        } else {
                            node.pair[k].map_or_else(
                                || {
                                    angle([
                                        scene.q[j][0] - scene.q[i][0],
                                        scene.q[j][1] - scene.q[i][1],
                                    ])
                                },
                                |s| s.mid(),
                            )
                        };
                        // Splitting for r_safe raises the bound only when both UAVs have links and
                        // no link joins them: a UAV without a link is not in the objective, and a
                        // link i -> j already costs at least r_safe in the relaxation (its length
                        // variable is at least r_safe), so a relaxed point with the two closer
                        // costs what one r_safe apart would. The others are split last.
                        let linked =
                            usize::from(st.parent[i]) == j || usize::from(st.parent[j]) == i;
                        out.push(Violated {
                            split: Split::Pair(k, theta),
                            amount,
                            active: st.active(i) && st.active(j) && !linked,
                        });
                    }
                }
            }
        }
        if relaxed.layout.sdist.iter().any(|&s| s != NONE) {
            let info: f64 = (0..n)
                .filter(|&k| st.senses(k))
                .map(|k| scene.target.info_gain(dist(ends[k], scene.t())))
                .sum();
            if info < scene.info.accepted_min() {
                for k in 0..n {
                    let var = relaxed.layout.sdist[k];
                    if var == NONE {
                        continue;
                    }
                    let [lo, hi] = relaxed.sdist[k];
                    let s = (x[var] * self.set.frame.unit).clamp(lo, hi);
                    let secant = lo.ln() + secant_slope(lo, hi) * (s - lo);
                    out.push(Violated {
                        split: Split::Distance(k, [lo, hi], s),
                        amount: s.ln() - secant,
                        active: true,
                    });
                }
            }
        }
        out
    }

    /// A split of `node` when no constraint is broken: the widest distance interval of a
    /// sensor (at its middle), else the heading of a UAV with a link at its relaxed direction.
    fn any_split(
        &self,
        st: &Structure,
        node: &Node,
        relaxed: &Relaxed,
        ends: &[[f64; 2]],
    ) -> Option<Split> {
        let scene = &self.set.scene;
        let widest = (0..scene.n)
            .filter(|&k| relaxed.layout.sdist[k] != NONE)
            .map(|k| (k, relaxed.sdist[k]))
            .max_by(|a, b| (a.1[1] / a.1[0]).total_cmp(&(b.1[1] / b.1[0])));
        if let Some((k, [lo, hi])) = widest {
            if hi > lo * (1.0 + 1e-9) {
                return Some(Split::Distance(k, [lo, hi], 0.5 * (lo + hi)));
            }
        }
        (0..scene.n)
            .filter(|&i| st.active(i))
            .max_by(|&a, &b| {
                let w = |i: usize| node.heading[i].map_or(std::f64::consts::TAU, |s| s.width);
                w(a).total_cmp(&w(b))
            })
            .map(|i| {
                let v = [ends[i][0] - scene.q[i][0], ends[i][1] - scene.q[i][1]];
                Split::Heading(i, angle(v))
            })
    }

    /// Local improvement from `ends` for structure `k`: solve the restriction anchored there,
    /// re-anchor at its answer, repeat while the energy falls; each answer is offered.
    fn improve(&mut self, k: usize, ends: &[[f64; 2]]) {
        let mut anchor = ends.to_vec();
        let mut last = f64::INFINITY;
        for _ in 0..ROUNDS {
            if self.clock.expired() {
                return;
            }
            let st = &self.structures[k];
            restriction(&self.set, st, &anchor, &mut self.conic);
            self.programs += 1;
            let Outcome::Solved { x, value, .. } = self.conic.solve(Accuracy {
                tol: RESTRICT_TOL,
                time_limit_s: self.clock.remaining_s(),
            }) else {
                return;
            };
            anchor = self.positions(&x);
            let energy = self.set.energy(st, value);
            if self.best.as_ref().is_none_or(|b| energy < b.energy_j) {
                self.offer(k, &anchor);
            }
            if energy >= last - SETTLED * last.abs() {
                return;
            }
            last = energy;
        }
    }

    /// Makes motions of structure `k` towards the local optimum Newton's method finds from
    /// `ends` (every constraint met exactly), or when that fails towards `ends` itself, and
    /// keeps them as the incumbent when the model accepts them and their plan beats it.
    fn offer(&mut self, k: usize, ends: &[[f64; 2]]) {
        if let Some(polished) = polish::polish(&self.set, &self.structures[k], ends) {
            if self.consider(k, &polished) {
                return;
            }
        }
        self.consider(k, ends);
    }

    /// Keeps the motions of structure `k` towards `ends` as the incumbent when the model
    /// accepts them and their plan beats it; whether the model accepted them.
    fn consider(&mut self, k: usize, ends: &[[f64; 2]]) -> bool {
        let st = &self.structures[k];
        let Some(motion) = finish::motions(&self.set, st, ends) else {
            return false;
        };
        if !self.problem.check_motion(&motion).is_empty() {
            return false;
        }
        let at: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
        let Ok(problem) = self.problem.at(&at) else {
            return false;
        };
        let (sensors, routing) = st.plan_parts(self.set.scene.n);
        let plan = Plan::from_routing(&problem, sensors, &routing);
        let evaluation = evaluate(&problem, &plan);
        if !evaluation.is_feasible() {
            return false;
        }
        let energy_j = evaluation.objective_j;
        if self.best.as_ref().is_none_or(|b| energy_j < b.energy_j) {
            self.best = Some(Found {
                motion,
                problem,
                plan,
                energy_j,
            });
        }
        true
    }
}
