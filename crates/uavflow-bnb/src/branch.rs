//! Branching: fractional candidates, most-fractional choice and pseudo-cost bookkeeping and
//! scoring (the strong-branching evaluations themselves are driven by the search in `solve`).

/// Floor of the product-score factors, so a zero gain on one side does not erase the other.
const SCORE_EPS: f64 = 1e-6;

/// An integer variable with a fractional relaxation value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Candidate {
    /// Variable index.
    pub var: usize,
    /// Relaxation value.
    pub value: f64,
    /// `value - floor(value)`, in `(int_tol, 1 - int_tol)`.
    pub frac: f64,
}

/// Collects the fractional integer variables of `x` in index order.
pub(crate) fn fractional_candidates(
    x: &[f64],
    integral: &[bool],
    int_tol: f64,
    out: &mut Vec<Candidate>,
) {
    out.clear();
    for (j, (&v, &int)) in x.iter().zip(integral).enumerate() {
        if int {
            let frac = v - v.floor();
            if frac > int_tol && frac < 1.0 - int_tol {
                out.push(Candidate {
                    var: j,
                    value: v,
                    frac,
                });
            }
        }
    }
}

/// The candidate whose fractional part is closest to 1/2 (ties: first in index order).
pub(crate) fn most_fractional(cands: &[Candidate]) -> Option<Candidate> {
    let mut best: Option<Candidate> = None;
    for &c in cands {
        let s = c.frac.min(1.0 - c.frac);
        if best.is_none_or(|b| s > b.frac.min(1.0 - b.frac)) {
            best = Some(c);
        }
    }
    best
}

/// Candidates sorted by decreasing fractionality (stable, so ties keep index order).
pub(crate) fn by_fractionality(cands: &mut [Candidate]) {
    cands.sort_by(|a, b| {
        let (fa, fb) = (a.frac.min(1.0 - a.frac), b.frac.min(1.0 - b.frac));
        fb.total_cmp(&fa)
    });
}

/// Product score of two (per-unit gain × distance) estimates.
pub(crate) fn product_score(down: f64, up: f64) -> f64 {
    down.max(SCORE_EPS) * up.max(SCORE_EPS)
}

/// Per-variable average objective gain per unit of bound change, for each direction.
#[derive(Debug, Clone)]
pub(crate) struct PseudoCosts {
    sum: [Vec<f64>; 2],
    count: [Vec<u32>; 2],
    total_sum: [f64; 2],
    total_count: [u64; 2],
}

/// Branch direction index: 0 = down (`x <= floor`), 1 = up (`x >= ceil`).
pub(crate) const DOWN: usize = 0;
/// See [`DOWN`].
pub(crate) const UP: usize = 1;

impl PseudoCosts {
    /// Empty pseudo-costs for `n` variables.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            sum: [vec![0.0; n], vec![0.0; n]],
            count: [vec![0; n], vec![0; n]],
            total_sum: [0.0; 2],
            total_count: [0; 2],
        }
    }

    /// Records that moving `var` by `delta` in direction `dir` raised the objective by `gain`.
    pub(crate) fn record(&mut self, var: usize, dir: usize, delta: f64, gain: f64) {
        if delta.is_nan() || delta <= 0.0 || !gain.is_finite() {
            return;
        }
        let g = gain.max(0.0) / delta;
        self.sum[dir][var] += g;
        self.count[dir][var] += 1;
        self.total_sum[dir] += g;
        self.total_count[dir] += 1;
    }

    /// Whether both directions of `var` have at least `reliability` observations.
    pub(crate) fn is_reliable(&self, var: usize, reliability: u32) -> bool {
        self.count[DOWN][var] >= reliability && self.count[UP][var] >= reliability
    }

    /// Whether anything has been observed at all.
    pub(crate) fn any_observed(&self) -> bool {
        self.total_count[DOWN] + self.total_count[UP] > 0
    }

    /// Per-unit gain estimate for `var` in `dir`: its own average, else the global average,
    /// else 1.
    pub(crate) fn estimate(&self, var: usize, dir: usize) -> f64 {
        if self.count[dir][var] > 0 {
            self.sum[dir][var] / f64::from(self.count[dir][var])
        } else if self.total_count[dir] > 0 {
            self.total_sum[dir] / self.total_count[dir] as f64
        } else {
            1.0
        }
    }

    /// Product score of a candidate from the pseudo-cost estimates.
    pub(crate) fn score(&self, c: &Candidate) -> f64 {
        product_score(
            self.estimate(c.var, DOWN) * c.frac,
            self.estimate(c.var, UP) * (1.0 - c.frac),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn candidates_and_most_fractional() {
        let mut c = Vec::new();
        fractional_candidates(
            &[0.5, 0.25, 2.0000001, 0.75, 4.5],
            &[true, true, true, true, false],
            1e-6,
            &mut c,
        );
        assert_eq!(c.iter().map(|c| c.var).collect::<Vec<_>>(), vec![0, 1, 3]);
        assert_eq!(most_fractional(&c).unwrap().var, 0);
        // 0.25 and 0.75 tie: the first wins
        assert_eq!(most_fractional(&c[1..]).unwrap().var, 1);
        by_fractionality(&mut c);
        assert_eq!(c.iter().map(|c| c.var).collect::<Vec<_>>(), vec![0, 1, 3]);
        assert!(most_fractional(&[]).is_none());
    }

    #[test]
    fn pseudocost_estimates() {
        let mut pc = PseudoCosts::new(3);
        assert!(!pc.any_observed());
        assert_eq!(pc.estimate(0, UP), 1.0);
        pc.record(0, UP, 0.5, 2.0); // 4 per unit
        pc.record(0, UP, 0.25, 0.25); // 1 per unit
        pc.record(1, DOWN, 0.5, -1.0); // clipped to 0
        pc.record(2, DOWN, 0.0, 1.0); // ignored: no movement
        assert_eq!(pc.estimate(0, UP), 2.5);
        assert_eq!(pc.estimate(2, UP), 2.5); // global average
        assert_eq!(pc.estimate(1, DOWN), 0.0);
        assert!(!pc.is_reliable(0, 1));
        pc.record(0, DOWN, 1.0, 1.0);
        assert!(pc.is_reliable(0, 1) && !pc.is_reliable(0, 2));
        let c = Candidate {
            var: 0,
            value: 0.5,
            frac: 0.5,
        };
        assert!((pc.score(&c) - 0.5 * 1.25).abs() < 1e-12);
    }
}
