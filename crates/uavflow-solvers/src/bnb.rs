//! The `bnb` backend: the interval MILP of `uavflow-formulation` solved by the pure-Rust branch
//! and bound of `uavflow-bnb`, whose relaxations Clarabel solves.
//!
//! Numerical care lives in the engine (`uavflow_bnb`): rows and continuous columns are
//! equilibrated by powers of two and the objective divided by its largest coefficient, so
//! energies from 1e-6 J (tracking, per packet) to 1e3 J (mapping) reach Clarabel as numbers of
//! order one; node bounds subtract the duality gap Clarabel actually reached, so a pruned node
//! never hid a better plan; integrality and feasibility are checked in the original units.
//! The search is seeded with the baseline and a greedy plan when the checker accepts them.

use std::time::Instant;

use uavflow_bnb::{ProblemBuilder, Settings, Status as BnbStatus, VarKind as BnbKind};
use uavflow_formulation::{build, encode, FormulationOptions, IntervalMilp, VarKind};
use uavflow_model::{baseline_plan, evaluate, Problem};

use crate::error::SolveError;
use crate::greedy::greedy_plan;
use crate::milp_point::{infeasible_reason, solution_from_point};
use crate::options::SolveOptions;
use crate::solution::{Solution, SolveStats};
use crate::solver::Solver;

const NAME: &str = "bnb";

/// Largest fleet the backend takes, UAVs. Past it the first factorization of a relaxation
/// (Clarabel's, which no time limit interrupts) takes seconds to minutes: on clustered fleets
/// around 3 bases with a 1-s limit, 32 UAVs answer in 1.1-1.5 s (1-3 types), 40 UAVs in
/// 1.5-2.3 s, 50 UAVs (2 types) in 9 s and 100 UAVs in 225 s.
pub const MAX_UAVS: usize = 32;

/// Settings of the branch-and-bound backend.
#[derive(Debug, Clone, Default)]
pub struct BnbSettings {
    /// The formulation to solve.
    pub formulation: FormulationOptions,
    /// Node limit of the search (`None`: unlimited).
    pub node_limit: Option<u64>,
}

/// The branch-and-bound backend.
#[derive(Debug, Clone, Default)]
pub struct Bnb {
    /// Its settings.
    pub settings: BnbSettings,
}

/// The engine's problem for `f`, variable for variable.
fn to_engine(f: &IntervalMilp) -> Result<uavflow_bnb::Problem, SolveError> {
    let mut pb = ProblemBuilder::new();
    let mut ids = Vec::with_capacity(f.milp.vars().len());
    for v in f.milp.vars() {
        let kind = match v.kind {
            VarKind::Binary => BnbKind::Binary,
            VarKind::Continuous => BnbKind::Continuous,
        };
        let id = pb.add_var(v.name.clone(), kind, v.lower, v.upper);
        if v.cost != 0.0 {
            pb.set_objective_coefficient(id, v.cost);
        }
        ids.push(id);
    }
    pb.set_objective_constant(f.milp.objective_constant());
    for r in f.milp.rows() {
        let terms = r.terms.iter().map(|&(v, c)| (ids[v.0], c));
        pb.add_row(r.name.clone(), terms, r.lower, r.upper);
    }
    pb.build().map_err(|e| SolveError::Backend {
        solver: NAME,
        message: format!("the engine rejected the formulation: {e}"),
    })
}

impl Solver for Bnb {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError> {
        let start = Instant::now();
        if problem.n() > MAX_UAVS {
            return Err(SolveError::TooLarge {
                solver: NAME,
                message: format!(
                    "the fleet has {} UAVs and this backend handles at most {MAX_UAVS}: past \
                     that the first factorization of its relaxations alone takes seconds to \
                     minutes and cannot be interrupted; use `decomp` (any fleet: a checked \
                     plan with a proven gap within the time limit)",
                    problem.n()
                ),
            });
        }
        let f = build(problem, &self.settings.formulation);
        let engine = to_engine(&f)?;
        let mut seeds = Vec::new();
        let baseline = baseline_plan(problem);
        if evaluate(problem, &baseline).is_feasible() {
            seeds.push(encode(problem, &f, &baseline));
        }
        if let Some(g) = greedy_plan(problem) {
            seeds.push(encode(problem, &f, &g));
        }
        let settings = Settings {
            time_limit: options
                .time_limit()
                .map(|t| t.saturating_sub(start.elapsed())),
            node_limit: self.settings.node_limit,
            stop: options.stop_flag().cloned().map(uavflow_bnb::StopFlag),
            rel_gap: options.relative_gap(),
            abs_gap: options.absolute_gap_j(),
            ..Settings::default()
        };
        let out =
            uavflow_bnb::solve(&engine, &settings, &seeds).map_err(|e| SolveError::Backend {
                solver: NAME,
                message: e.to_string(),
            })?;
        let stats = SolveStats {
            seconds: start.elapsed().as_secs_f64(),
            nodes: out.nodes,
        };
        let bound = out.bound.is_finite().then_some(out.bound.max(0.0));
        match (out.status, out.x.as_deref()) {
            (BnbStatus::Optimal, Some(x)) => solution_from_point(NAME, problem, &f, x, None, stats),
            (BnbStatus::Feasible, Some(x)) => {
                solution_from_point(NAME, problem, &f, x, Some(bound.unwrap_or(0.0)), stats)
            }
            (BnbStatus::Infeasible, _) => Ok(Solution::infeasible(
                NAME,
                infeasible_reason(problem, "the branch and bound"),
                stats,
            )),
            (BnbStatus::LimitNoSolution, _) => Ok(Solution::limit_reached(
                NAME,
                bound,
                "a limit stopped the branch and bound before it found a plan".into(),
                stats,
            )),
            (BnbStatus::Optimal | BnbStatus::Feasible, None) => Err(SolveError::Backend {
                solver: NAME,
                message: "the engine reported a solution without a point".into(),
            }),
            // Every variable is bounded, so an unbounded relaxation is a numerical failure.
            (BnbStatus::Unbounded, _) => Err(SolveError::Backend {
                solver: NAME,
                message: "the engine reported an unbounded relaxation of a bounded MILP".into(),
            }),
            (BnbStatus::Inconclusive, _) => Err(SolveError::Backend {
                solver: NAME,
                message: format!(
                    "the search ended without a plan and {} relaxations failed numerically, so \
                     infeasibility is not proven",
                    out.unresolved_nodes
                ),
            }),
        }
    }
}
