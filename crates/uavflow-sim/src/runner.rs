//! The mission runner: the time loop around a [`Solver`] that solves one interval at a time.
//!
//! Every interval k the runner asks the [`Mission`] for the interval at the current state (with
//! the remaining batteries), takes the mission's own decision when it makes one
//! ([`Mission::decide`], a rule flown for comparison), or else solves the interval with the
//! `&dyn Solver` it was given (a motion interval
//! through [`uavflow_solvers::solve_interval`], which hands its fixed-position subproblems to
//! that solver), re-checks the decision with the model's checker (motion constraints, then the
//! plan at the end positions), evaluates the baseline plan at the same positions, applies the
//! decision (e_i(k+1) = e_i(k) - E_i; the mission advances its own state and returns its trace
//! columns), and reports the interval's [`TraceRow`] to every [`Observer`]. It stops when the
//! mission says it is complete, when an interval cannot be flown (a battery would go below
//! zero, the interval is infeasible, a solver limit gave no plan), at the interval limit, or
//! when the stop flag is raised; the flag is checked between intervals, so the interval in
//! progress is always finished and recorded. The runner is deterministic: nothing but the
//! measured solve times depends on the machine or the clock.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use uavflow_mission::{Mission, Step};
use uavflow_model::{
    baseline_plan, evaluate, evaluate_decision, Decision, Evaluation, Interval, MotionProblem,
    Problem, Uav, Violation,
};
use uavflow_solvers::{solve_interval, IntervalSolution, SolveOptions, Solver, Status};

use crate::record::{Depletion, Lifetime, Until};

use crate::error::SimError;
use crate::observer::Observer;
use crate::record::{IntervalRecord, RunInfo, StopReason, Summary, TraceRow};

/// Settings of a run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Seed handed to [`Mission::start`].
    pub seed: u64,
    /// Stop after this many intervals (`None`: run to the mission's end).
    pub max_intervals: Option<usize>,
    /// Options of every solve (time limit, gaps).
    pub solve: SolveOptions,
    /// When the run ends as batteries run out: at the first UAV out of energy, at half of
    /// them, or (the default) at the last.
    pub until: Until,
}

/// The result of a run that ended normally.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// One row per finished interval, in order.
    pub rows: Vec<TraceRow>,
    /// The totals, with why the run stopped.
    pub summary: Summary,
}

/// A run being set up: mission, solver, options, stop flag and observers.
pub struct Runner<'a> {
    mission: &'a mut dyn Mission,
    solver: &'a dyn Solver,
    options: RunOptions,
    stop: Option<Arc<AtomicBool>>,
    observers: Vec<&'a mut dyn Observer>,
}

/// An interval's decision and the solver's answer it came from (`None`: the mission's own), or
/// why the interval cannot be flown.
type Decided = Result<(Decision, Option<IntervalSolution>), StopReason>;

/// The model's re-check of a decision ([`evaluate_decision`]): the problem it was checked
/// against (end positions for a motion interval) and the evaluation, or the violations.
fn check(
    interval: &Interval,
    decision: &Decision,
) -> Result<(Problem, Evaluation), Vec<Violation>> {
    match evaluate_decision(interval, decision) {
        Ok((problem, evaluation)) if evaluation.is_feasible() => Ok((problem, evaluation)),
        Ok((_, evaluation)) => Err(evaluation.violations),
        Err(e) => Err(vec![Violation {
            constraint: uavflow_model::Constraint::Dynamics,
            uav: None,
            data_type: None,
            amount: f64::INFINITY,
            unit: "",
            message: format!("the end positions are not a valid interval: {e}"),
        }]),
    }
}

/// The stop of a mission's own decision that breaks `violations`: a depleted battery when they
/// are all (eupdate), otherwise an infeasible interval with the checker's words.
fn rule_stop(k: usize, interval: &Interval, violations: &[Violation]) -> StopReason {
    battery_stop(k, interval, violations).unwrap_or_else(|| StopReason::Infeasible {
        interval: k,
        reason: format!(
            "the mission's own decision breaks {}",
            violations
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join("; ")
        ),
    })
}

/// The stop of a mission's own decision that breaks nothing but batteries (eupdate): the first
/// such UAV, what the decision needs from it and what it has left.
fn battery_stop(k: usize, interval: &Interval, violations: &[Violation]) -> Option<StopReason> {
    if !violations
        .iter()
        .all(|v| v.constraint == uavflow_model::Constraint::Battery)
    {
        return None;
    }
    let v = violations.first()?;
    let uav = v.uav?;
    let left_j = interval.start().uavs().get(uav)?.battery_j?;
    Some(StopReason::BatteryDepleted {
        interval: k,
        uav,
        needed_j: left_j + v.amount,
        left_j,
    })
}

/// The interval without battery limits, to tell a depleted battery from other infeasibility;
/// a UAV out of energy (0 J left) stays at 0 J, so that the relaxed plan leaves it out too.
fn without_batteries(interval: &Interval) -> Option<Interval> {
    let start = interval.start();
    let unlimited: Vec<Uav> = start
        .uavs()
        .iter()
        .map(|u| Uav {
            battery_j: u.battery_j.filter(|&b| b <= 0.0),
            ..*u
        })
        .collect();
    let relaxed = Problem::new(
        unlimited,
        start.base(),
        start.data_types().to_vec(),
        start.sensing().clone(),
        *start.radio(),
    )
    .ok()?;
    Some(match interval {
        Interval::Fixed(_) => Interval::Fixed(relaxed),
        Interval::Moving(m) => {
            Interval::Moving(MotionProblem::new(relaxed, *m.target(), *m.limits()).ok()?)
        }
    })
}

impl<'a> Runner<'a> {
    /// A run of `mission` with `solver`, default options, no stop flag and no observers.
    pub fn new(mission: &'a mut dyn Mission, solver: &'a dyn Solver) -> Runner<'a> {
        Runner {
            mission,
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

    /// Runs the mission to its end; an `Err` is a failure (solver error, rejected plan, I/O,
    /// a mission's own error), every normal end is an [`Outcome`] whose summary says why it
    /// stopped.
    pub fn run(mut self) -> Result<Outcome, SimError> {
        let n = self.mission.fleet_size();
        let planned = self.mission.planned_intervals();
        let columns = self.mission.columns();
        let info = RunInfo {
            application: self.mission.name().to_string(),
            solver: self.solver.name().to_string(),
            uavs: n,
            planned_intervals: match (planned, self.options.max_intervals) {
                (Some(p), Some(m)) => Some(p.min(m)),
                (p, None) => p,
                (None, Some(_)) => None,
            },
            seed: self.options.seed,
            decides_motion: self.mission.decides_motion(),
            columns: columns.clone(),
        };
        self.mission
            .start(self.options.seed)
            .map_err(|source| SimError::Mission {
                interval: 0,
                source,
            })?;
        for o in &mut self.observers {
            o.start(&info)?;
        }
        let mut batteries = self.mission.initial_batteries_j();
        batteries.resize(n, None);
        let mut rows: Vec<TraceRow> = Vec::new();
        let mut time_s = 0.0;
        let mut interval_s = 0.0;
        let mut packet_bits = 0.0;
        let mut depletions: Vec<Depletion> = Vec::new();
        let stop = loop {
            let k = rows.len();
            if self.stop_requested() {
                break StopReason::Interrupted;
            }
            if self.options.max_intervals.is_some_and(|m| k >= m) {
                break StopReason::IntervalLimit;
            }
            let interval = match self.mission.interval(&batteries) {
                Ok(Some(p)) => p,
                Ok(None) => break StopReason::MissionComplete,
                Err(source) => {
                    return Err(SimError::Mission {
                        interval: k,
                        source,
                    })
                }
            };
            if interval.n() != n {
                return Err(SimError::FleetChanged {
                    interval: k,
                    expected: n,
                    got: interval.n(),
                });
            }
            if matches!(interval, Interval::Moving(_)) && !info.decides_motion {
                return Err(SimError::MotionUndeclared { interval: k });
            }
            for o in &mut self.observers {
                o.question(k, &interval)?;
            }
            packet_bits = interval.start().radio().packet_bits;
            let (decision, answer) = match self.decide(k, &interval)? {
                Ok(decided) => decided,
                Err(stop) => match self.deplete(stop, &mut batteries, &mut depletions) {
                    Some(stop) => break stop,
                    None => continue,
                },
            };
            let solution = answer.as_ref().map(|a| a.solution());
            let (problem, evaluation) = match check(&interval, &decision) {
                Ok(checked) => checked,
                // A mission's own rule that breaks a constraint ends the run with the reason;
                // a solver's plan that does is a bug of the solver.
                Err(violations) if solution.is_none() => {
                    let stop = rule_stop(k, &interval, &violations);
                    match self.deplete(stop, &mut batteries, &mut depletions) {
                        Some(stop) => break stop,
                        None => continue,
                    }
                }
                Err(violations) => {
                    return Err(SimError::PlanRejected {
                        interval: k,
                        solver: self.solver.name(),
                        violations,
                    })
                }
            };
            let baseline = evaluate(&problem, &baseline_plan(&problem));
            for (b, e) in batteries.iter_mut().zip(&evaluation.uavs) {
                if let Some(left) = b {
                    // The checker allows E_i to exceed e_i by its tolerance; a battery never
                    // goes below zero.
                    *left = (*left - e.energy_j).max(0.0);
                }
            }
            interval_s = problem.radio().interval_s;
            let start: Vec<[f64; 2]> = interval.start().uavs().iter().map(|u| u.position).collect();
            let step = Step {
                interval: k,
                decision: &decision,
                problem: &problem,
                evaluation: &evaluation,
            };
            let record = self
                .mission
                .advance(&step)
                .map_err(|source| SimError::Mission {
                    interval: k,
                    source,
                })?;
            let declared: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
            if !record.names().eq(declared.iter().copied()) {
                return Err(SimError::ColumnsMismatch {
                    interval: k,
                    declared: declared.join(", "),
                    got: record.names().collect::<Vec<_>>().join(", "),
                });
            }
            let row = TraceRow::new(IntervalRecord {
                interval: k,
                time_s,
                start: &start,
                problem: &problem,
                motion: decision.motion.as_deref(),
                mission: record,
                plan: &decision.plan,
                evaluation: &evaluation,
                baseline: &baseline,
                solution,
                batteries_after_j: &batteries,
            });
            time_s += interval_s;
            for o in &mut self.observers {
                o.interval(&row)?;
            }
            rows.push(row);
        };
        let lifetime = Lifetime::new(n, &rows, packet_bits, depletions);
        let summary = Summary::new(
            info,
            stop,
            &rows,
            interval_s,
            self.mission.summary(),
            lifetime,
        );
        for o in &mut self.observers {
            o.finish(&summary)?;
        }
        Ok(Outcome { rows, summary })
    }

    /// The decision of interval `k`: the mission's own, or the solver's answer (with the answer);
    /// `Err(stop)` inside when the interval cannot be flown (infeasible, a limit without plan).
    fn decide(&mut self, k: usize, interval: &Interval) -> Result<Decided, SimError> {
        let own = self
            .mission
            .decide(interval)
            .map_err(|source| SimError::Mission {
                interval: k,
                source,
            })?;
        if let Some(d) = own {
            return Ok(Ok((d, None)));
        }
        let answer =
            solve_interval(self.solver, interval, &self.options.solve).map_err(|source| {
                SimError::Solver {
                    interval: k,
                    source,
                }
            })?;
        let solution = answer.solution();
        let limit = || StopReason::LimitReached {
            interval: k,
            reason: solution.reason().unwrap_or("no plan").to_string(),
        };
        Ok(match solution.status() {
            Status::Optimal | Status::Feasible => match answer.decision() {
                Some(d) => Ok((d, Some(answer))),
                None => Err(limit()),
            },
            Status::Infeasible => Err(self.diagnose(k, interval, solution.reason())?),
            Status::LimitReached => Err(limit()),
        })
    }

    /// What a stop means for the run: a UAV out of energy is recorded, its battery set to 0 J
    /// (the missions then leave it out: it no longer senses or relays) and the interval tried
    /// again (`None`), unless that makes [`RunOptions::until`]'s count, or the UAV had already
    /// run out (the mission still needs it), or the stop is not a battery's: `Some(stop)`.
    fn deplete(
        &self,
        stop: StopReason,
        batteries: &mut [Option<f64>],
        depletions: &mut Vec<Depletion>,
    ) -> Option<StopReason> {
        let StopReason::BatteryDepleted {
            interval,
            uav,
            needed_j,
            left_j,
        } = stop
        else {
            return Some(stop);
        };
        if depletions.iter().any(|d| d.uav == uav) || uav >= batteries.len() {
            return Some(stop);
        }
        depletions.push(Depletion {
            interval,
            uav,
            needed_j,
            left_j,
        });
        batteries[uav] = Some(0.0);
        (depletions.len() >= self.options.until.threshold(batteries.len())).then_some(stop)
    }

    /// The stop reason of an infeasible interval: a battery, when the interval is feasible
    /// without battery limits (the UAV named is one that the cheapest unlimited plan
    /// overdraws), otherwise the solver's reason.
    fn diagnose(
        &self,
        k: usize,
        interval: &Interval,
        reason: Option<&str>,
    ) -> Result<StopReason, SimError> {
        let infeasible = StopReason::Infeasible {
            interval: k,
            reason: reason.unwrap_or("no reason given").to_string(),
        };
        let start = interval.start();
        if start.uavs().iter().all(|u| u.battery_j.is_none()) {
            return Ok(infeasible);
        }
        let Some(relaxed) = without_batteries(interval) else {
            return Ok(infeasible);
        };
        let answer =
            solve_interval(self.solver, &relaxed, &self.options.solve).map_err(|source| {
                SimError::Solver {
                    interval: k,
                    source,
                }
            })?;
        let Some(plan) = answer.solution().plan() else {
            return Ok(infeasible);
        };
        let overdrawn = plan
            .evaluation()
            .uavs
            .iter()
            .zip(start.uavs())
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
