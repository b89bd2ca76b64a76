//! The mission runner: the time loop around a [`Solver`] that solves one interval at a time.
//!
//! Every interval k the runner asks the [`Application`] for the problem at the current state
//! (with the remaining batteries), solves it with the `&dyn Solver` it was given, re-checks the
//! plan with `uavflow_model::evaluate`, evaluates the baseline plan at the same state, applies
//! the plan (e_i(k+1) = e_i(k) - E_i; the application advances the positions), and reports the
//! interval's [`TraceRow`] to every [`Observer`]. It stops when the application says the
//! mission is complete, when an interval cannot be flown (a battery would go below zero, the
//! interval is infeasible, a solver limit gave no plan), at the interval limit, or when the stop
//! flag is raised; the flag is checked between intervals, so the interval in progress is always
//! finished and recorded. The runner is deterministic: nothing but the measured solve times
//! depends on the machine or the clock.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use uavflow_model::{baseline_plan, evaluate, Problem, Uav};
use uavflow_solvers::{SolveOptions, Solver, Status};

use crate::application::Application;
use crate::error::SimError;
use crate::observer::{Observer, RunInfo};
use crate::summary::{StopReason, Summary};
use crate::trace::{IntervalRecord, TraceRow};

/// Settings of a run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Seed handed to [`Application::start`].
    pub seed: u64,
    /// Stop after this many intervals (`None`: run to the mission's end).
    pub max_intervals: Option<usize>,
    /// Options of every solve (time limit, gaps).
    pub solve: SolveOptions,
}

/// The result of a run that ended normally.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// One row per finished interval, in order.
    pub rows: Vec<TraceRow>,
    /// The totals, with why the run stopped.
    pub summary: Summary,
}

/// A run being set up: application, solver, options, stop flag and observers.
pub struct Runner<'a> {
    app: &'a mut dyn Application,
    solver: &'a dyn Solver,
    options: RunOptions,
    stop: Option<Arc<AtomicBool>>,
    observers: Vec<&'a mut dyn Observer>,
}

impl<'a> Runner<'a> {
    /// A run of `app` with `solver`, default options, no stop flag and no observers.
    pub fn new(app: &'a mut dyn Application, solver: &'a dyn Solver) -> Runner<'a> {
        Runner {
            app,
            solver,
            options: RunOptions::default(),
            stop: None,
            observers: Vec::new(),
        }
    }

    /// Sets the run's options.
    pub fn options(mut self, options: RunOptions) -> Self {
        self.options = options;
        self
    }

    /// Sets a flag that, once true, stops the run after the interval in progress.
    pub fn stop_flag(mut self, stop: Arc<AtomicBool>) -> Self {
        self.stop = Some(stop);
        self
    }

    /// Adds an observer (progress display, trace writer).
    pub fn observer(mut self, observer: &'a mut dyn Observer) -> Self {
        self.observers.push(observer);
        self
    }

    fn stop_requested(&self) -> bool {
        self.stop.as_ref().is_some_and(|s| s.load(Ordering::SeqCst))
    }

    /// Runs the mission to its end; an `Err` is a failure (solver error, rejected plan, I/O),
    /// every normal end is an [`Outcome`] whose summary says why it stopped.
    pub fn run(mut self) -> Result<Outcome, SimError> {
        let n = self.app.fleet_size();
        let planned = self.app.planned_intervals();
        let info = RunInfo {
            application: self.app.name().to_string(),
            solver: self.solver.name().to_string(),
            uavs: n,
            planned_intervals: match (planned, self.options.max_intervals) {
                (Some(p), Some(m)) => Some(p.min(m)),
                (p, None) => p,
                (None, Some(_)) => None,
            },
            seed: self.options.seed,
        };
        self.app
            .start(self.options.seed)
            .map_err(|source| SimError::Application {
                interval: 0,
                source,
            })?;
        for o in &mut self.observers {
            o.start(&info)?;
        }
        let mut batteries = self.app.initial_batteries_j();
        batteries.resize(n, None);
        let mut rows: Vec<TraceRow> = Vec::new();
        let mut time_s = 0.0;
        let mut interval_s = 0.0;
        let stop = loop {
            let k = rows.len();
            if self.stop_requested() {
                break StopReason::Interrupted;
            }
            if self.options.max_intervals.is_some_and(|m| k >= m) {
                break StopReason::IntervalLimit;
            }
            let problem = match self.app.problem(&batteries) {
                Ok(Some(p)) => p,
                Ok(None) => break StopReason::MissionComplete,
                Err(source) => {
                    return Err(SimError::Application {
                        interval: k,
                        source,
                    })
                }
            };
            if problem.n() != n {
                return Err(SimError::FleetChanged {
                    interval: k,
                    expected: n,
                    got: problem.n(),
                });
            }
            let solution = self
                .solver
                .solve(&problem, &self.options.solve)
                .map_err(|source| SimError::Solver {
                    interval: k,
                    source,
                })?;
            let limit = || StopReason::LimitReached {
                interval: k,
                reason: solution.reason().unwrap_or("no plan").to_string(),
            };
            let checked = match solution.status() {
                Status::Optimal | Status::Feasible => match solution.plan() {
                    Some(p) => p,
                    None => break limit(),
                },
                Status::Infeasible => break self.diagnose(k, &problem, solution.reason())?,
                Status::LimitReached => break limit(),
            };
            let plan = checked.plan();
            let evaluation = evaluate(&problem, plan);
            if !evaluation.is_feasible() {
                return Err(SimError::PlanRejected {
                    interval: k,
                    solver: self.solver.name(),
                    violations: evaluation.violations,
                });
            }
            let baseline = evaluate(&problem, &baseline_plan(&problem));
            for (b, e) in batteries.iter_mut().zip(&evaluation.uavs) {
                if let Some(left) = b {
                    // The checker allows E_i to exceed e_i by its tolerance; a battery never
                    // goes below zero.
                    *left = (*left - e.energy_j).max(0.0);
                }
            }
            interval_s = problem.radio().interval_s;
            let row = TraceRow::new(IntervalRecord {
                interval: k,
                time_s,
                problem: &problem,
                plan,
                evaluation: &evaluation,
                baseline: &baseline,
                solution: &solution,
                batteries_after_j: &batteries,
            });
            self.app
                .advance(plan)
                .map_err(|source| SimError::Application {
                    interval: k,
                    source,
                })?;
            time_s += interval_s;
            for o in &mut self.observers {
                o.interval(&row)?;
            }
            rows.push(row);
        };
        let summary = Summary::new(info, stop, &rows, interval_s);
        for o in &mut self.observers {
            o.finish(&summary)?;
        }
        Ok(Outcome { rows, summary })
    }

    /// The stop reason of an infeasible interval: a battery, when the interval is feasible
    /// without battery limits (the UAV named is one that the cheapest unlimited plan
    /// overdraws), otherwise the solver's reason.
    fn diagnose(
        &self,
        k: usize,
        problem: &Problem,
        reason: Option<&str>,
    ) -> Result<StopReason, SimError> {
        let infeasible = StopReason::Infeasible {
            interval: k,
            reason: reason.unwrap_or("no reason given").to_string(),
        };
        if problem.uavs().iter().all(|u| u.battery_j.is_none()) {
            return Ok(infeasible);
        }
        let unlimited: Vec<Uav> = problem
            .uavs()
            .iter()
            .map(|u| Uav {
                battery_j: None,
                ..*u
            })
            .collect();
        let Ok(relaxed) = Problem::new(
            unlimited,
            problem.base(),
            problem.data_types().to_vec(),
            problem.sensing().clone(),
            *problem.radio(),
        ) else {
            return Ok(infeasible);
        };
        let solution = self
            .solver
            .solve(&relaxed, &self.options.solve)
            .map_err(|source| SimError::Solver {
                interval: k,
                source,
            })?;
        let Some(plan) = solution.plan() else {
            return Ok(infeasible);
        };
        let overdrawn = plan
            .evaluation()
            .uavs
            .iter()
            .zip(problem.uavs())
            .enumerate()
            .find_map(|(i, (e, u))| {
                u.battery_j
                    .filter(|&left| e.energy_j > left)
                    .map(|left| (i, e.energy_j, left))
            });
        Ok(match overdrawn {
            Some((uav, needed_j, left_j)) => StopReason::BatteryDepleted {
                interval: k,
                uav,
                needed_j,
                left_j,
            },
            None => infeasible,
        })
    }
}
