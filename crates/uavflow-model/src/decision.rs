//! The checker of a whole interval's decision: the routing plan and, for a motion interval, the
//! motion, with every distance of the plan taken at the end positions the motion reaches.

use crate::check::{evaluate, Constraint, Evaluation, Violation};
use crate::error::SnapshotError;
use crate::motion::{Decision, Interval};
use crate::scenario::Problem;

/// Checks `decision` against `interval` and returns the problem its plan was evaluated on with
/// the evaluation (energies recomputed there, every violation listed, motion ones first).
///
/// - Fixed positions: the plan is evaluated on the problem; a motion in the decision is a
///   (shape) violation, since positions are data.
/// - Motion: a missing motion is a (shape) violation; otherwise the motion's (uavdyn),
///   (yawcons) and (colcons) violations are listed and the plan is evaluated on the interval at
///   the end positions ([`crate::MotionProblem::at`]), where (srange), (infocon), the energies,
///   the batteries and every other constraint are checked. A motion whose end positions cannot
///   make a problem (wrong count, non-finite numbers: already listed as violations) has its
///   plan evaluated at the start positions instead.
///
/// The error arises only when motion violations are absent and the end positions still give no
/// valid problem (distances so large that eps_rf d^beta overflows).
pub fn evaluate_decision(
    interval: &Interval,
    decision: &Decision,
) -> Result<(Problem, Evaluation), SnapshotError> {
    match interval {
        Interval::Fixed(problem) => {
            let mut evaluation = evaluate(problem, &decision.plan);
            if let Some(motion) = &decision.motion {
                evaluation.violations.insert(
                    0,
                    shape(format!(
                        "the interval has fixed positions, yet the decision gives {} motion{}",
                        motion.len(),
                        if motion.len() == 1 { "" } else { "s" }
                    )),
                );
            }
            Ok((problem.clone(), evaluation))
        }
        Interval::Moving(moving) => {
            let Some(motion) = &decision.motion else {
                let mut evaluation = evaluate(moving.start(), &decision.plan);
                evaluation.violations.insert(
                    0,
                    shape(format!(
                        "the interval decides the motion, yet the decision gives none (one per \
                         UAV, {} in all, is needed)",
                        moving.n()
                    )),
                );
                return Ok((moving.start().clone(), evaluation));
            };
            let motion_violations = moving.check_motion(motion);
            let ends: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
            let problem = match moving.at(&ends) {
                Ok(p) => p,
                Err(_) if !motion_violations.is_empty() => moving.start().clone(),
                Err(e) => return Err(e),
            };
            let mut evaluation = evaluate(&problem, &decision.plan);
            let plan_violations = std::mem::replace(&mut evaluation.violations, motion_violations);
            evaluation.violations.extend(plan_violations);
            Ok((problem, evaluation))
        }
    }
}

fn shape(message: String) -> Violation {
    Violation {
        constraint: Constraint::PlanShape,
        uav: None,
        data_type: None,
        amount: 1.0,
        unit: "",
        message,
    }
}
