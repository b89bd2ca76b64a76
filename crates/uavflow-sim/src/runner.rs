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
    baseline_plan, evaluate, evaluate_decision, Decision, Evaluation, Interval, Link, Motion,
    MotionProblem, Plan, Problem, Uav, Violation,
};
use uavflow_solvers::{solve_interval, IntervalSolution, SolveOptions, Solver, Status};

use crate::record::{Depletion, Lifetime, Until};

use crate::error::SimError;
use crate::observer::Observer;
use crate::record::{IntervalRecord, RunInfo, StopReason, Summary, TraceRow};
use crate::trace::first_difference;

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
    /// The rows of a stopped run to fly again before solving ([`Runner::resume`]).
    replay: Vec<TraceRow>,
}

/// Where an interval's decision came from.
enum Chosen {
    /// The mission's own (a rule or a protocol).
    Own(Decision),
    /// The solver's answer.
    Solved(Decision, Box<IntervalSolution>),
    /// The trace of the run being resumed.
    Recorded(Decision),
}

/// An interval's decision, or why the interval cannot be flown.
type Decided = Result<Chosen, StopReason>;

/// The decision a trace row records: sensors, links with their flows and aggregators, and the
/// motion to the recorded end positions.
fn recorded_decision(row: &TraceRow) -> Decision {
    let plan = Plan {
        sensors: row.uavs.iter().map(|u| u.sensor.clone()).collect(),
        links: row
            .links
            .iter()
            .map(|l| Link {
                from: l.from,
                to: l.to.node(),
                data_type: l.data_type,
                packets: l.packets,
            })
            .collect(),
        aggregators: row.uavs.iter().map(|u| u.aggregator.clone()).collect(),
    };
    let motion = row
        .uavs
        .iter()
        .map(|u| {
            u.motion.map(|m| Motion {
                speed_mps: m.speed_mps,
                heading_rad: m.heading_rad,
                end_position: [m.end_x_m, m.end_y_m],
            })
        })
        .collect::<Option<Vec<Motion>>>()
        .filter(|m| !m.is_empty());
    Decision { plan, motion }
}

/// Checks that `row`, flown again, is the `recorded` one. Its solve time (and, when the decision
/// came from the record, its status, solver, bound and nodes) are taken from the record first.
fn same_row(row: &mut TraceRow, recorded: &TraceRow, from_record: bool) -> Result<(), SimError> {
    row.solve_s = recorded.solve_s;
    if from_record {
        row.status.clone_from(&recorded.status);
        row.solver.clone_from(&recorded.solver);
        row.bound_j = recorded.bound_j;
        row.nodes = recorded.nodes;
    }
    if row == recorded {
        return Ok(());
    }
    let json = |r: &TraceRow| serde_json::to_value(r).unwrap_or(serde_json::Value::Null);
    let (field, was, now) = first_difference(&json(recorded), &json(row)).unwrap_or_else(|| {
        (
            "row".into(),
            serde_json::Value::Null,
            serde_json::Value::Null,
        )
    });
    Err(SimError::ResumeMismatch {
        interval: row.interval,
        field,
        recorded: was.to_string(),
        got: now.to_string(),
    })
}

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
    let relaxed = start
        .rebuilt(
            unlimited,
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
            replay: Vec::new(),
        }
    }

    /// Resumes a run that stopped after writing `rows` (its trace, [`crate::TraceWriter::resume`]):
    /// the run starts from the beginning, but each recorded interval takes its recorded decision
    /// (plan, motion, and the UAVs found out of energy) instead of a solve; the mission's own
    /// decisions are made again. Every interval flown again must give its recorded row (solve
    /// time, status, bound and nodes of a solved interval are taken from the record), else the
    /// run fails with [`SimError::ResumeMismatch`]; after the last recorded row the run solves
    /// on as usual. So the mission's whole state (positions, filters, generators, protocol
    /// rounds, batteries) is rebuilt from the decisions, and the finished trace is the one an
    /// uninterrupted run writes.
    pub fn resume(mut self, rows: Vec<TraceRow>) -> Self {
        self.replay = rows;
        self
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
            let (decision, answer, from_record) = match self.decide(k, &interval, &depletions)? {
                Ok(Chosen::Own(d)) => (d, None, false),
                Ok(Chosen::Solved(d, a)) => (d, Some(*a), false),
                Ok(Chosen::Recorded(d)) => (d, None, true),
                Err(stop) => match self.deplete(stop, &mut batteries, &mut depletions) {
                    Some(stop) => break stop,
                    None => continue,
                },
            };
            let solution = answer.as_ref().map(|a| a.solution());
            let (problem, evaluation) = match check(&interval, &decision) {
                Ok(checked) => checked,
                Err(violations) if from_record => {
                    return Err(SimError::ResumeMismatch {
                        interval: k,
                        field: "decision".into(),
                        recorded: "a decision the checker accepted".into(),
                        got: violations
                            .iter()
                            .map(|v| v.to_string())
                            .collect::<Vec<_>>()
                            .join("; "),
                    })
                }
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
            let mut row = TraceRow::new(IntervalRecord {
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
            row.depleted = depletions
                .iter()
                .filter(|d| d.interval == k)
                .cloned()
                .collect();
            if let Some(recorded) = self.replay.get(k) {
                same_row(&mut row, recorded, from_record)?;
            }
            time_s += interval_s;
            for o in &mut self.observers {
                o.interval(&row)?;
            }
            rows.push(row);
        };
        if rows.len() < self.replay.len() {
            return Err(SimError::ResumeMismatch {
                interval: rows.len(),
                field: "interval".into(),
                recorded: format!("a row (the trace has {} intervals)", self.replay.len()),
                got: format!("the end of the run ({})", stop.describe()),
            });
        }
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
    /// A recorded interval of a resumed run (`k` < the rows given to [`Runner::resume`]) makes
    /// the mission's own decision again (a protocol's state moves on as in the recorded run),
    /// or else takes the next UAV the record found out of energy (as a stop, applied as the
    /// solver's diagnosis was; `depletions` are those applied so far), or the recorded decision.
    fn decide(
        &mut self,
        k: usize,
        interval: &Interval,
        depletions: &[Depletion],
    ) -> Result<Decided, SimError> {
        let own = self
            .mission
            .decide(interval)
            .map_err(|source| SimError::Mission {
                interval: k,
                source,
            })?;
        if let Some(d) = own {
            return Ok(Ok(Chosen::Own(d)));
        }
        if let Some(recorded) = self.replay.get(k) {
            let applied = depletions.iter().filter(|d| d.interval == k).count();
            return Ok(match recorded.depleted.get(applied) {
                Some(d) => Err(StopReason::BatteryDepleted {
                    interval: k,
                    uav: d.uav,
                    needed_j: d.needed_j,
                    left_j: d.left_j,
                }),
                None => Ok(Chosen::Recorded(recorded_decision(recorded))),
            });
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
                Some(d) => Ok(Chosen::Solved(d, Box::new(answer))),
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
