//! Primal-heuristic hook: a caller-supplied callback that, given a node's relaxation solution,
//! may propose a point; the search verifies every proposal before it becomes the incumbent.

use crate::problem::Problem;

/// What a [`Heuristic`] sees at a node whose relaxation was solved and is fractional.
#[derive(Debug, Clone, Copy)]
pub struct HeuristicContext<'a> {
    /// The problem being solved.
    pub problem: &'a Problem,
    /// The node's relaxation solution (original units, within the node bounds).
    pub relaxation: &'a [f64],
    /// The node's lower bounds after propagation.
    pub lower: &'a [f64],
    /// The node's upper bounds after propagation.
    pub upper: &'a [f64],
    /// Depth of the node (root = 0).
    pub depth: u32,
    /// Number of nodes explored so far, including this one.
    pub node: u64,
    /// Objective of the current incumbent, if any.
    pub incumbent: Option<f64>,
}

/// A rounding / repair heuristic. Proposals are checked for bounds, rows, cones and integrality
/// (within the settings' tolerances); infeasible or worse proposals are ignored.
pub trait Heuristic {
    /// Proposes a full-length point, or `None`.
    fn propose(&mut self, ctx: &HeuristicContext<'_>) -> Option<Vec<f64>>;
}

impl<F> Heuristic for F
where
    F: FnMut(&HeuristicContext<'_>) -> Option<Vec<f64>>,
{
    fn propose(&mut self, ctx: &HeuristicContext<'_>) -> Option<Vec<f64>> {
        self(ctx)
    }
}

/// Rounds integer entries of `x` to the nearest integer inside `[lb, ub]` (into `out`).
pub(crate) fn round_into(x: &[f64], integral: &[bool], lb: &[f64], ub: &[f64], out: &mut Vec<f64>) {
    out.clear();
    out.extend(x.iter().enumerate().map(|(j, &v)| {
        if integral[j] {
            v.round().clamp(lb[j], ub[j])
        } else {
            v
        }
    }));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_respects_bounds_and_kinds() {
        let mut out = Vec::new();
        round_into(
            &[0.6, 0.6, 2.4],
            &[true, false, true],
            &[0.0, 0.0, 3.0],
            &[1.0, 1.0, 5.0],
            &mut out,
        );
        assert_eq!(out, vec![1.0, 0.6, 3.0]);
    }
}
