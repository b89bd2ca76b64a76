//! The incumbent search over end positions: coordinate descent over each UAV's lattice of
//! candidate motions from a few starts, then a pattern search on the speeds and headings of the
//! best motion found. Every candidate whose motion keeps (colcons) and can meet (srange) and
//! (infocon) is routed exactly by the fixed-position backend at its end positions.

use std::f64::consts::PI;

use uavflow_model::{Motion, MotionProblem, Problem};

use crate::error::SolveError;
use crate::motion::bound::dist;
use crate::motion::clock::Clock;
use crate::motion::lattice::{starts, wrap, Lattice};
use crate::solution::Solution;
use crate::solver::Solver;

/// Sweeps over the fleet at most, per descent (each sweep moves every UAV once at most).
const MAX_SWEEPS: usize = 50;

/// Improving moves at most per step size of the pattern search before the step is halved.
const MAX_MOVES_PER_STEP: usize = 64;

/// The pattern search stops once its heading step is below this, rad (and its speed step below
/// this times max(1, v_max), m/s).
const STEP_TOL: f64 = 1e-9;

/// The pattern's moves as (speed, heading) multiples of the steps: axes first, then diagonals.
const AXES: [(f64, f64); 4] = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)];
const DIAGONALS: [(f64, f64); 4] = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)];

/// How a fleet motion fares, compared lexicographically: first how far it breaks (colcons),
/// then how far its end positions are from meeting (srange) and (infocon), then the energy of
/// the backend's plan there.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Score {
    /// Sum over pairs of the distance by which they break [r_safe, r_c], m.
    colcons_m: f64,
    /// Information missing to pi_min from the eligible UAVs with positive gain, plus the
    /// distance of the nearest UAV beyond r_s when none is eligible (0 when both are met).
    shortfall: f64,
    /// Energy of the backend's plan at the end positions, J (infinite without a plan).
    energy_j: f64,
}

impl Score {
    /// Whether `self` is better than `other` by more than rounding.
    fn better_than(&self, other: &Score) -> bool {
        const EPS_M: f64 = 1e-9;
        const EPS_INFO: f64 = 1e-12;
        if (self.colcons_m - other.colcons_m).abs() > EPS_M {
            return self.colcons_m < other.colcons_m;
        }
        if (self.shortfall - other.shortfall).abs() > EPS_INFO {
            return self.shortfall < other.shortfall;
        }
        if other.energy_j.is_infinite() {
            return self.energy_j.is_finite();
        }
        self.energy_j < other.energy_j - 1e-12 * other.energy_j.abs()
    }
}

/// Why the search stopped before its end.
#[derive(Debug)]
pub(crate) enum Halt {
    /// The time limit passed or a stop was requested.
    Limit,
    /// The incumbent closed the gap to the lower bound: it is optimal.
    Closed,
    /// The backend failed on a subproblem.
    Failed(SolveError),
}

impl From<SolveError> for Halt {
    fn from(e: SolveError) -> Halt {
        Halt::Failed(e)
    }
}

/// The best decision found: every UAV's motion, the interval at its end positions, and the
/// backend's (checked) solution there.
#[derive(Debug, Clone)]
pub(crate) struct Incumbent {
    /// Every UAV's motion.
    pub motion: Vec<Motion>,
    /// The interval at the end positions of `motion`.
    pub problem: Problem,
    /// The backend's solution of `problem`, with a plan.
    pub solution: Solution,
}

impl Incumbent {
    /// Objective sum_i w_i E_i of the incumbent's plan, J.
    pub fn energy_j(&self) -> f64 {
        self.solution.objective_j().unwrap_or(f64::INFINITY)
    }
}

/// The local search of one motion interval.
pub(crate) struct Search<'a> {
    solver: &'a dyn Solver,
    problem: &'a MotionProblem,
    clock: &'a Clock<'a>,
    bound_j: f64,
    /// Scratch: the end positions of the fleet being evaluated.
    ends: Vec<[f64; 2]>,
    /// Fixed-position subproblems solved.
    pub solves: u64,
    /// The best decision found so far.
    pub best: Option<Incumbent>,
}

impl<'a> Search<'a> {
    /// A search of `problem` with `solver`, within `clock`, against the lower bound `bound_j`.
    pub fn new(
        solver: &'a dyn Solver,
        problem: &'a MotionProblem,
        clock: &'a Clock<'a>,
        bound_j: f64,
    ) -> Search<'a> {
        Search {
            solver,
            problem,
            clock,
            bound_j,
            ends: Vec::with_capacity(problem.n()),
            solves: 0,
            best: None,
        }
    }

    /// Runs the descent from every start, then refines the best motion found.
    pub fn run(&mut self) -> Result<(), Halt> {
        let lattice = Lattice::new(self.problem);
        for mut fleet in starts(self.problem) {
            let mut score = self.evaluate(&fleet)?;
            self.descend(&mut fleet, &mut score, &lattice)?;
        }
        if let Some(best) = &self.best {
            let mut fleet = best.motion.clone();
            let mut score = Score {
                colcons_m: 0.0,
                shortfall: 0.0,
                energy_j: best.energy_j(),
            };
            self.refine(&mut fleet, &mut score)?;
        }
        Ok(())
    }

    /// The motion of UAV `i` at `speed_mps` and `heading_rad` (wrapped into (-pi, pi]).
    fn fly(&self, i: usize, speed_mps: f64, heading_rad: f64) -> Motion {
        Motion::fly(
            self.problem.start().uavs()[i].position,
            speed_mps,
            wrap(heading_rad),
            self.problem.interval_s(),
        )
    }

    /// Coordinate descent: one UAV at a time moves to its best lattice candidate with the
    /// others fixed; sweeps repeat while some UAV improves.
    fn descend(
        &mut self,
        fleet: &mut [Motion],
        score: &mut Score,
        lattice: &Lattice,
    ) -> Result<(), Halt> {
        for _ in 0..MAX_SWEEPS {
            let mut improved = false;
            for i in 0..fleet.len() {
                let kept = fleet[i];
                let mut best = (kept, *score);
                for &(v, psi) in lattice.of(i) {
                    if v == kept.speed_mps && psi == kept.heading_rad {
                        continue;
                    }
                    fleet[i] = self.fly(i, v, psi);
                    let s = self.evaluate(fleet)?;
                    if s.better_than(&best.1) {
                        best = (fleet[i], s);
                    }
                }
                fleet[i] = best.0;
                if best.1.better_than(score) {
                    *score = best.1;
                    improved = true;
                }
            }
            if !improved {
                break;
            }
        }
        Ok(())
    }

    /// Pattern search on every UAV's speed and heading: try a step up and down in each (then
    /// diagonally), keep what improves, halve the steps when nothing does.
    fn refine(&mut self, fleet: &mut [Motion], score: &mut Score) -> Result<(), Halt> {
        let [v_min, v_max] = self.problem.limits().speed_mps;
        let mut dv = (v_max - v_min) / 4.0;
        let mut dpsi = PI / 16.0;
        let v_tol = STEP_TOL * v_max.max(1.0);
        while dv > v_tol || dpsi > STEP_TOL {
            let mut moves = 0;
            loop {
                let mut improved = false;
                for pattern in [&AXES, &DIAGONALS] {
                    for i in 0..fleet.len() {
                        for &(a, b) in pattern {
                            let kept = fleet[i];
                            let v = (kept.speed_mps + a * dv).clamp(v_min, v_max);
                            if v == kept.speed_mps && b == 0.0 {
                                continue;
                            }
                            fleet[i] = self.fly(i, v, kept.heading_rad + b * dpsi);
                            let s = self.evaluate(fleet)?;
                            if s.better_than(score) {
                                *score = s;
                                improved = true;
                            } else {
                                fleet[i] = kept;
                            }
                        }
                    }
                    if improved {
                        break;
                    }
                }
                moves += 1;
                if !improved || moves >= MAX_MOVES_PER_STEP {
                    break;
                }
            }
            dv /= 2.0;
            dpsi /= 2.0;
        }
        Ok(())
    }

    /// Scores the fleet motion `fleet`; when it keeps (colcons) and its end positions can meet
    /// (srange) and (infocon), solves the interval there with the backend and keeps the answer
    /// if it is the best so far.
    fn evaluate(&mut self, fleet: &[Motion]) -> Result<Score, Halt> {
        let limits = self.problem.limits();
        let mut colcons_m = 0.0;
        for (i, a) in fleet.iter().enumerate() {
            for b in &fleet[i + 1..] {
                let d = dist(a.end_position, b.end_position);
                colcons_m += (limits.safety_m - d).max(0.0) + (d - limits.comm_range_m).max(0.0);
            }
        }
        let target = self.problem.target();
        let (mut info, mut eligible, mut nearest) = (0.0, false, f64::INFINITY);
        for m in fleet {
            let d = target.distance_m(m.end_position);
            if d <= target.sensing_range_m {
                eligible = true;
                info += target.info_gain(d).max(0.0);
            } else {
                nearest = nearest.min(d - target.sensing_range_m);
            }
        }
        let shortfall = (target.min_info - info).max(0.0) + if eligible { 0.0 } else { nearest };
        let mut score = Score {
            colcons_m,
            shortfall,
            energy_j: f64::INFINITY,
        };
        if colcons_m > 0.0 || shortfall > 0.0 {
            return Ok(score);
        }
        let options = self.clock.options();
        let Some(options) = self.clock.limited(options)? else {
            return Err(Halt::Limit);
        };
        self.ends.clear();
        self.ends.extend(fleet.iter().map(|m| m.end_position));
        // End positions too far apart for f64 energies make no problem: no plan there.
        let Ok(problem) = self.problem.at(&self.ends) else {
            return Ok(score);
        };
        self.solves += 1;
        let solution = self.solver.solve(&problem, &options)?;
        let Some(energy_j) = solution.objective_j() else {
            return Ok(score);
        };
        score.energy_j = energy_j;
        if self.best.as_ref().is_none_or(|b| energy_j < b.energy_j()) {
            self.best = Some(Incumbent {
                motion: fleet.to_vec(),
                problem,
                solution,
            });
            if options.gap_closed(energy_j, self.bound_j) {
                return Err(Halt::Closed);
            }
        }
        Ok(score)
    }
}
