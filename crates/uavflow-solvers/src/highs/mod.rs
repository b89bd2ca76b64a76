//! The `highs` backend: the exact interval MILP of `uavflow-formulation` solved by HiGHS.
//!
//! The objective is scaled by 1 / max|c_j| before it reaches HiGHS (energies range from 1e-6 J
//! per packet in tracking to 1e3 J in mapping, and HiGHS's absolute tolerances assume values of
//! order one), and unscaled on the way back. Statuses map exhaustively and pessimistically:
//! only `Optimal` is optimal; limits give a feasible plan with HiGHS's dual bound or no plan;
//! "unbounded or infeasible" means infeasible because every variable of the MILP is bounded.
//! When HiGHS ends with an error instead of an answer (an optimum that breaks a row by more
//! than its tolerance after postsolve), the model is solved again with 1000 times tighter
//! feasibility tolerances, then also without presolve, within the same time limit.

mod file;

use std::time::Instant;

use highs::{HighsModelStatus, HighsSolutionStatus, RowProblem, Sense};
use uavflow_formulation::{build, FormulationOptions, Milp, VarKind};
use uavflow_model::Problem;

pub use file::{solve_model_file, FileSolution};

use crate::error::SolveError;
use crate::milp_point::{infeasible_reason, solution_from_point};
use crate::options::SolveOptions;
use crate::solution::{Solution, SolveStats};
use crate::solver::Solver;

const NAME: &str = "highs";

/// Settings of the HiGHS backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct HighsSettings {
    /// The formulation to solve (delivery rows; the paper-literal option for defect 1 only).
    pub formulation: FormulationOptions,
}

/// The HiGHS backend.
#[derive(Debug, Clone, Default)]
pub struct Highs {
    /// Its settings.
    pub settings: HighsSettings,
}

/// What HiGHS answered, mapped to the trait's outcomes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mapped {
    /// Proven optimal within the gap.
    Optimal,
    /// A limit stopped the search.
    Limit,
    /// No solution exists.
    Infeasible,
    /// HiGHS failed; not an answer.
    Failed,
}

/// Maps every HiGHS model status; anything that is not a proof is not reported as one.
pub(crate) fn map_status(status: HighsModelStatus) -> Mapped {
    use HighsModelStatus as S;
    match status {
        S::Optimal => Mapped::Optimal,
        S::ReachedTimeLimit
        | S::ReachedIterationLimit
        | S::ReachedSolutionLimit
        | S::ReachedInterrupt
        | S::ReachedMemoryLimit
        | S::ObjectiveBound
        | S::ObjectiveTarget => Mapped::Limit,
        // Every variable is bounded, so an unbounded relaxation cannot occur.
        S::Infeasible | S::UnboundedOrInfeasible => Mapped::Infeasible,
        S::Unbounded
        | S::NotSet
        | S::LoadError
        | S::ModelError
        | S::PresolveError
        | S::SolveError
        | S::PostsolveError
        | S::ModelEmpty
        | S::Unknown => Mapped::Failed,
        // A status added by a later HiGHS: not a proof of anything.
        _ => Mapped::Failed,
    }
}

/// Applies the shared options to a HiGHS model.
pub(crate) fn configure(model: &mut highs::Model, options: &SolveOptions, abs_gap_scaled: f64) {
    model.make_quiet();
    model.set_option("mip_rel_gap", options.relative_gap());
    model.set_option("mip_abs_gap", abs_gap_scaled);
    model.set_option("random_seed", 0);
    model.set_option("threads", options.threads() as i32);
    if let Some(t) = options.time_limit() {
        model.set_option("time_limit", t.as_secs_f64());
    }
}

/// The objective scale 1 / max|c_j| of `milp` (1 for a zero objective).
fn objective_scale(milp: &Milp) -> f64 {
    let max_cost = milp.vars().iter().map(|v| v.cost.abs()).fold(0.0, f64::max);
    if max_cost > 0.0 {
        1.0 / max_cost
    } else {
        1.0
    }
}

/// `milp` as a HiGHS model with its objective multiplied by `scale`; binaries stay integer
/// unless `relax`.
fn to_highs(milp: &Milp, scale: f64, relax: bool) -> highs::Model {
    let mut pb = RowProblem::default();
    let cols: Vec<_> = milp
        .vars()
        .iter()
        .map(|v| {
            pb.add_column_with_integrality(
                v.cost * scale,
                v.lower..=v.upper,
                !relax && v.kind == VarKind::Binary,
            )
        })
        .collect();
    for r in milp.rows() {
        let terms: Vec<_> = r.terms.iter().map(|&(v, c)| (cols[v.0], c)).collect();
        pb.add_row(r.lower..=r.upper, &terms);
    }
    pb.optimise(Sense::Minimise)
}

/// Feasibility tolerances (`mip_feasibility_tolerance` and `primal_feasibility_tolerance`) of
/// the attempts on one model: HiGHS's defaults, then 1000 times tighter. HiGHS ends with an
/// error, not an answer, when the optimum it found breaks a row of the original model by more
/// than its tolerance after postsolve ("solver claims optimality, but with primal
/// infeasibilities"), and advises a smaller tolerance; the second attempt follows that advice,
/// the third also turns presolve off.
const ATTEMPTS: [(Option<f64>, bool); 3] = [(None, true), (Some(1e-9), true), (Some(1e-9), false)];

/// `milp` as a HiGHS model (see [`to_highs`]) with `options` and one attempt's settings of
/// [`ATTEMPTS`]: a feasibility tolerance (HiGHS's default if `None`) and whether to presolve.
fn attempt_model(
    milp: &Milp,
    scale: f64,
    relax: bool,
    options: &SolveOptions,
    abs_gap_scaled: f64,
    (tolerance, presolve): (Option<f64>, bool),
) -> highs::Model {
    let mut model = to_highs(milp, scale, relax);
    configure(&mut model, options, abs_gap_scaled);
    if let Some(t) = tolerance {
        model.set_option("mip_feasibility_tolerance", t);
        model.set_option("primal_feasibility_tolerance", t);
    }
    if !presolve {
        model.set_option("presolve", "off");
    }
    model
}

/// Why every attempt of [`run`] failed.
#[derive(Debug, Clone, Copy)]
struct RunFailure {
    /// HiGHS's status of the last attempt.
    last: highs::HighsStatus,
    /// Whether the time limit ran out before the attempts did (the last one may have been
    /// cut short by it).
    out_of_time: bool,
}

/// Solves `milp` (objective times `scale`; binaries relaxed if `relax`) with HiGHS, retrying
/// with the tighter settings of [`ATTEMPTS`] while HiGHS ends with an error and time remains
/// before `options`' limit, counted from `start`; the last error if every attempt fails.
fn run(
    milp: &Milp,
    scale: f64,
    relax: bool,
    options: &SolveOptions,
    abs_gap_scaled: f64,
    start: Instant,
) -> Result<highs::SolvedModel, RunFailure> {
    let mut last = highs::HighsStatus::Error;
    let time_left = || {
        options
            .time_limit()
            .map(|limit| limit.saturating_sub(start.elapsed()))
    };
    for attempt in ATTEMPTS {
        let mut model = attempt_model(milp, scale, relax, options, abs_gap_scaled, attempt);
        if let Some(left) = time_left() {
            if left.is_zero() {
                break;
            }
            model.set_option("time_limit", left.as_secs_f64());
        }
        match model.try_solve() {
            Ok(solved) => return Ok(solved),
            Err(e) => last = e,
        }
    }
    Err(RunFailure {
        last,
        out_of_time: time_left().is_some_and(|left| left.is_zero()),
    })
}

/// Optimum of the linear relaxation of `milp` (binaries in [0, 1]), J: the root bound that a
/// branch and bound starts from. `None` if HiGHS does not prove an optimum.
pub fn solve_relaxation(milp: &Milp) -> Option<f64> {
    let scale = objective_scale(milp);
    let solved = run(
        milp,
        scale,
        true,
        &SolveOptions::default(),
        0.0,
        Instant::now(),
    )
    .ok()?;
    (solved.status() == HighsModelStatus::Optimal)
        .then(|| solved.objective_value() / scale + milp.objective_constant())
}

/// The answer when every attempt of [`run`] failed after `seconds`: `limit_reached` when the
/// time limit cut them short (HiGHS may end a run it stops early with an error status, which
/// is no failure of the backend), else the backend's error.
fn failure_answer(failure: RunFailure, seconds: f64) -> Result<Solution, SolveError> {
    let RunFailure { last, out_of_time } = failure;
    if out_of_time {
        let stats = SolveStats { seconds, nodes: 0 };
        return Ok(Solution::limit_reached(
            NAME,
            None,
            format!(
                "the time limit ended HiGHS's attempts before it found a plan (the last ended \
                 with {last:?})"
            ),
            stats,
        ));
    }
    Err(SolveError::Backend {
        solver: NAME,
        message: format!(
            "HiGHS ended with an error ({last:?}) at every feasibility tolerance tried"
        ),
    })
}

impl Solver for Highs {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&self, problem: &Problem, options: &SolveOptions) -> Result<Solution, SolveError> {
        let start = Instant::now();
        let f = build(problem, &self.settings.formulation);
        let scale = objective_scale(&f.milp);
        let abs_gap = options.absolute_gap_j() * scale;
        let solved = match run(&f.milp, scale, false, options, abs_gap, start) {
            Ok(solved) => solved,
            Err(failure) => return failure_answer(failure, start.elapsed().as_secs_f64()),
        };
        let status = solved.status();
        let constant = f.milp.objective_constant();
        let bound = solved
            .double_info_value(c"mip_dual_bound")
            .ok()
            .filter(|b| b.is_finite())
            .map(|b| b / scale + constant);
        let nodes = file::mip_node_count(&solved);
        let stats = SolveStats {
            seconds: start.elapsed().as_secs_f64(),
            nodes,
        };
        let has_point = solved.primal_solution_status() == HighsSolutionStatus::Feasible;
        match map_status(status) {
            Mapped::Optimal => {
                let x = solved.get_solution().columns().to_vec();
                solution_from_point(NAME, problem, &f, &x, None, stats)
            }
            Mapped::Limit if has_point => {
                let x = solved.get_solution().columns().to_vec();
                let b = bound.unwrap_or(f64::NEG_INFINITY).max(0.0);
                solution_from_point(NAME, problem, &f, &x, Some(b), stats)
            }
            Mapped::Limit => Ok(Solution::limit_reached(
                NAME,
                bound,
                format!("HiGHS stopped ({status:?}) before finding a plan"),
                stats,
            )),
            Mapped::Infeasible => Ok(Solution::infeasible(
                NAME,
                infeasible_reason(problem, "HiGHS"),
                stats,
            )),
            Mapped::Failed => Err(SolveError::Backend {
                solver: NAME,
                message: format!("HiGHS ended with status {status:?}"),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use highs::HighsModelStatus as S;

    /// Every attempt's settings are accepted by HiGHS and reach the optimum that `dp` (a
    /// different method) proves, on seeded 4-UAV, 2-type intervals.
    #[test]
    fn every_attempt_reaches_dp_optimum() {
        use crate::solver::Solver as _;
        use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};
        let family = Family {
            uavs: 4,
            types: 2,
            sensor_choice: false,
            bandwidth: BandwidthRegime::Tight,
            binding_batteries: true,
        };
        let mut feasible = 0;
        for seed in 1..=3 {
            let problem = seeded_problem(family, seed);
            let reference = crate::dp::Dp::default()
                .solve(&problem, &SolveOptions::default())
                .unwrap();
            let f = build(&problem, &FormulationOptions::default());
            let scale = objective_scale(&f.milp);
            for attempt in ATTEMPTS {
                let options = SolveOptions::default();
                let model = attempt_model(&f.milp, scale, false, &options, 0.0, attempt);
                let solved = model.try_solve().unwrap();
                match reference.objective_j() {
                    Some(r) => {
                        feasible += 1;
                        assert_eq!(solved.status(), HighsModelStatus::Optimal, "seed {seed}");
                        let e = solved.objective_value() / scale + f.milp.objective_constant();
                        assert!((e - r).abs() <= 1e-6 * r, "seed {seed}: {e} J vs dp {r} J");
                    }
                    None => assert_ne!(solved.status(), HighsModelStatus::Optimal, "seed {seed}"),
                }
            }
        }
        assert!(feasible > 0, "no feasible draw: the test compares nothing");
    }

    #[test]
    fn only_optimal_is_optimal() {
        let all = [
            S::NotSet,
            S::LoadError,
            S::ModelError,
            S::PresolveError,
            S::SolveError,
            S::PostsolveError,
            S::ModelEmpty,
            S::Infeasible,
            S::UnboundedOrInfeasible,
            S::Unbounded,
            S::Optimal,
            S::ObjectiveBound,
            S::ObjectiveTarget,
            S::ReachedTimeLimit,
            S::ReachedIterationLimit,
            S::Unknown,
            S::ReachedSolutionLimit,
            S::ReachedInterrupt,
            S::ReachedMemoryLimit,
        ];
        for s in all {
            let mapped = map_status(s);
            assert_eq!(mapped == Mapped::Optimal, s == S::Optimal, "{s:?}");
        }
        assert_eq!(map_status(S::Unbounded), Mapped::Failed);
        assert_eq!(map_status(S::UnboundedOrInfeasible), Mapped::Infeasible);
        assert_eq!(map_status(S::ReachedTimeLimit), Mapped::Limit);
        assert_eq!(map_status(S::SolveError), Mapped::Failed);
    }

    #[test]
    fn attempts_cut_short_by_the_limit_reach_it_and_others_fail() {
        let cut = RunFailure {
            last: highs::HighsStatus::Error,
            out_of_time: true,
        };
        let s = failure_answer(cut, 1.0).unwrap();
        assert_eq!(s.status(), crate::Status::LimitReached);
        assert!(
            s.reason().unwrap().contains("time limit"),
            "{:?}",
            s.reason()
        );
        let failed = RunFailure {
            out_of_time: false,
            ..cut
        };
        assert!(matches!(
            failure_answer(failed, 1.0),
            Err(SolveError::Backend { .. })
        ));
    }
}
