//! An independent reference for small motion intervals: every fleet motion of a lattice of
//! speeds and headings, then a pattern search on speeds and headings from the best lattice
//! points. At every fleet motion the plan is the fixed-position optimum of the `enumerate`
//! backend at the end positions, and the decision counts only when the model's checker accepts
//! it and (colcons) and (infocon) hold without the checker's tolerance. It shares no code with
//! the motion search.

use std::f64::consts::{PI, TAU};

use uavflow_model::{evaluate_decision, Decision, Interval, Motion, MotionProblem, Sensing};

use crate::enumerate::Enumerate;
use crate::{SolveOptions, Solver};

/// The best decision the reference found: its objective (J) and every UAV's (speed, heading).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Reference {
    /// Objective sum_i w_i E_i of the decision as the model's checker computes it (its energy
    /// when every weight is 1), J.
    pub energy_j: f64,
    /// Per UAV, (speed m/s, heading rad).
    pub controls: Vec<(f64, f64)>,
}

/// Objective sum_i w_i E_i of the best plan at the fleet motion `controls` ((speed, heading) per UAV), or
/// `None` when the motion or every plan breaks a constraint.
fn energy(p: &MotionProblem, controls: &[(f64, f64)]) -> Option<f64> {
    let h = p.interval_s();
    let motion: Vec<Motion> = p
        .start()
        .uavs()
        .iter()
        .zip(controls)
        .map(|(u, &(v, psi))| Motion::fly(u.position, v, psi, h))
        .collect();
    let limits = p.limits();
    for (i, a) in motion.iter().enumerate() {
        for b in &motion[i + 1..] {
            let d = (a.end_position[0] - b.end_position[0])
                .hypot(a.end_position[1] - b.end_position[1]);
            if d < limits.safety_m || d > limits.comm_range_m {
                return None;
            }
        }
    }
    let ends: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
    let at = p.at(&ends).ok()?;
    let solution = Enumerate::default()
        .solve(&at, &SolveOptions::default())
        .ok()?;
    let plan = solution.plan()?.plan().clone();
    if let Sensing::Choice(choice) = at.sensing() {
        if choice.information(&plan.sensors) < choice.min_info {
            return None;
        }
    }
    let decision = Decision {
        plan,
        motion: Some(motion),
    };
    let (_, evaluation) = evaluate_decision(&Interval::Moving(p.clone()), &decision).ok()?;
    evaluation.is_feasible().then_some(evaluation.objective_j)
}

/// The pattern search from `start` (energy `e`): moves one UAV's speed and heading by the
/// steps (along each axis and diagonally), keeps what lowers the energy, halves the steps
/// when nothing does, down to 1e-11 rad.
fn refine(
    p: &MotionProblem,
    mut at: Vec<(f64, f64)>,
    mut e: f64,
    dv0: f64,
    dpsi0: f64,
) -> (Vec<(f64, f64)>, f64) {
    let [v_min, v_max] = p.limits().speed_mps;
    let (mut dv, mut dpsi) = (dv0, dpsi0);
    let moves = [
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
        (0.0, -1.0),
        (1.0, 1.0),
        (1.0, -1.0),
        (-1.0, 1.0),
        (-1.0, -1.0),
    ];
    while dpsi > 1e-11 {
        for _ in 0..200 {
            let mut improved = false;
            for i in 0..at.len() {
                for &(a, b) in &moves {
                    let mut next = at.clone();
                    next[i].0 = (at[i].0 + a * dv).clamp(v_min, v_max);
                    next[i].1 = at[i].1 + b * dpsi;
                    if next[i] == at[i] {
                        continue;
                    }
                    if let Some(f) = energy(p, &next) {
                        if f < e {
                            at = next;
                            e = f;
                            improved = true;
                        }
                    }
                }
            }
            if !improved {
                break;
            }
        }
        dv *= 0.5;
        dpsi *= 0.5;
    }
    (at, e)
}

/// The reference's best decision over the lattice of `speeds` speeds (v_min to v_max evenly)
/// and `headings` headings (2 pi / headings apart) per UAV, refined from its `starts` best
/// points; `None` when no lattice point is feasible.
pub(super) fn reference(
    p: &MotionProblem,
    speeds: usize,
    headings: usize,
    starts: usize,
) -> Option<Reference> {
    let [v_min, v_max] = p.limits().speed_mps;
    let per_uav: Vec<(f64, f64)> = (0..speeds)
        .flat_map(|a| {
            let v = if speeds == 1 {
                v_max
            } else {
                v_min + (v_max - v_min) * a as f64 / (speeds - 1) as f64
            };
            (0..headings).map(move |b| (v, TAU * b as f64 / headings as f64))
        })
        .collect();
    let n = p.n();
    let mut index = vec![0usize; n];
    let mut best: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
    loop {
        let controls: Vec<(f64, f64)> = index.iter().map(|&k| per_uav[k]).collect();
        if let Some(e) = energy(p, &controls) {
            best.push((e, controls));
            best.sort_by(|a, b| a.0.total_cmp(&b.0));
            best.truncate(starts);
        }
        // The next lattice point, like an odometer.
        let mut k = 0;
        loop {
            if k == n {
                return finish(p, best, speeds, headings);
            }
            index[k] += 1;
            if index[k] < per_uav.len() {
                break;
            }
            index[k] = 0;
            k += 1;
        }
    }
}

/// Refines each of the `best` lattice points and keeps the lowest result.
fn finish(
    p: &MotionProblem,
    best: Vec<(f64, Vec<(f64, f64)>)>,
    speeds: usize,
    headings: usize,
) -> Option<Reference> {
    let [v_min, v_max] = p.limits().speed_mps;
    let dv = (v_max - v_min) / (2.0 * speeds.max(2) as f64 - 2.0);
    let dpsi = PI / headings as f64;
    best.into_iter()
        .map(|(e, controls)| refine(p, controls, e, dv, dpsi))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(controls, energy_j)| Reference { energy_j, controls })
}
