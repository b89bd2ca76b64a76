//! Activity-based bound propagation on linear rows (and on the linear rows implied by each
//! cone), iterated to a fixed point with a round cap; detects infeasible nodes early.
//!
//! For a row `L <= sum_j a_j x_j <= U` with minimum / maximum activities `minact`, `maxact`
//! over the current box, each term gets `a_j x_j <= U - (minact - minterm_j)` and
//! `a_j x_j >= L - (maxact - maxterm_j)`; infinite contributions are counted so that a single
//! infinite term still yields a bound on its own variable. Integer bounds are rounded
//! (`floor(u + int_tol)`, `ceil(l - int_tol)`); continuous bounds are only accepted when they
//! improve by more than `1e-3 * max(1, |old|)` (or fix the variable), which stops geometric
//! creeping. Each cone `||A x + b|| <= c^T x + d` contributes the implied rows
//! `c^T x + d >= 0` and `c^T x + d >= ±(a_i^T x + b_i)`.

use crate::problem::{bound_tol, row_tol, Problem};

/// Coefficients smaller than this (relative to the row's max-abs) never produce bounds.
const TINY_COEF: f64 = 1e-9;
/// Derived bounds beyond this magnitude are ignored as numerically meaningless.
const HUGE_BOUND: f64 = 1e15;
/// Minimal relative improvement for a continuous bound to be accepted.
const MIN_IMPROVEMENT: f64 = 1e-3;

/// Outcome of propagating a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PropStatus {
    /// No contradiction found; the bounds were tightened in place.
    Feasible,
    /// The bounds are contradictory.
    Infeasible,
}

#[derive(Debug, Clone)]
struct PRow {
    start: usize,
    end: usize,
    lo: f64,
    hi: f64,
    norm: f64,
}

/// Row storage and workspace for propagation, built once per solve.
#[derive(Debug, Clone)]
pub(crate) struct Propagator {
    rows: Vec<PRow>,
    cols: Vec<usize>,
    vals: Vec<f64>,
    var_start: Vec<usize>,
    var_rows: Vec<usize>,
    integral: Vec<bool>,
    marked: Vec<bool>,
    current: Vec<usize>,
    next: Vec<usize>,
}

impl Propagator {
    /// Collects the problem's rows and the cones' implied rows.
    pub(crate) fn new(problem: &Problem) -> Self {
        let mut rows = Vec::new();
        let mut cols = Vec::new();
        let mut vals = Vec::new();
        let mut add = |terms: &[(usize, f64)], lo: f64, hi: f64| {
            let start = cols.len();
            let mut norm: f64 = 0.0;
            for &(j, a) in terms {
                if a != 0.0 {
                    cols.push(j);
                    vals.push(a);
                    norm = norm.max(a.abs());
                }
            }
            if cols.len() > start && (lo.is_finite() || hi.is_finite()) {
                rows.push(PRow {
                    start,
                    end: cols.len(),
                    lo,
                    hi,
                    norm,
                });
            } else {
                cols.truncate(start);
                vals.truncate(start);
            }
        };
        let mut buf: Vec<(usize, f64)> = Vec::new();
        for r in problem.rows() {
            buf.clear();
            buf.extend(r.terms.iter().map(|&(v, a)| (v.index(), a)));
            add(&buf, r.lower, r.upper);
        }
        for k in problem.cones() {
            let rhs: Vec<(usize, f64)> = k.rhs.terms.iter().map(|&(v, a)| (v.index(), a)).collect();
            add(&rhs, -k.rhs.constant, f64::INFINITY);
            for e in &k.norm {
                for sign in [1.0, -1.0] {
                    // c^T x - sign * a^T x >= sign * b - d
                    buf.clear();
                    buf.extend_from_slice(&rhs);
                    buf.extend(e.terms.iter().map(|&(v, a)| (v.index(), -sign * a)));
                    buf.sort_by_key(|t| t.0);
                    let mut merged: Vec<(usize, f64)> = Vec::with_capacity(buf.len());
                    for &(j, a) in &buf {
                        match merged.last_mut() {
                            Some(l) if l.0 == j => l.1 += a,
                            _ => merged.push((j, a)),
                        }
                    }
                    add(&merged, sign * e.constant - k.rhs.constant, f64::INFINITY);
                }
            }
        }
        let n = problem.num_vars();
        let mut count = vec![0usize; n + 1];
        for &j in &cols {
            count[j + 1] += 1;
        }
        for j in 0..n {
            count[j + 1] += count[j];
        }
        let var_start = count.clone();
        let mut var_rows = vec![0usize; cols.len()];
        for (i, r) in rows.iter().enumerate() {
            for &j in &cols[r.start..r.end] {
                var_rows[count[j]] = i;
                count[j] += 1;
            }
        }
        let m = rows.len();
        Propagator {
            rows,
            cols,
            vals,
            var_start,
            var_rows,
            integral: problem
                .variables()
                .iter()
                .map(|v| v.kind.is_integral())
                .collect(),
            marked: vec![false; m],
            current: Vec::with_capacity(m),
            next: Vec::with_capacity(m),
        }
    }

    /// Number of rows (including implied cone rows).
    #[cfg(test)]
    pub(crate) fn num_rows(&self) -> usize {
        self.rows.len()
    }

    /// Tightens `lb`/`ub` in place. With `seeds = None` every row is examined first; otherwise
    /// only rows containing a seed variable. Runs at most `max_rounds` rounds.
    pub(crate) fn propagate(
        &mut self,
        lb: &mut [f64],
        ub: &mut [f64],
        seeds: Option<&[usize]>,
        max_rounds: u32,
        feas_tol: f64,
        int_tol: f64,
    ) -> PropStatus {
        for j in 0..lb.len() {
            if lb[j] > ub[j] {
                return PropStatus::Infeasible;
            }
        }
        if max_rounds == 0 {
            return PropStatus::Feasible;
        }
        self.current.clear();
        match seeds {
            None => self.current.extend(0..self.rows.len()),
            Some(vars) => {
                for &j in vars {
                    for &i in &self.var_rows[self.var_start[j]..self.var_start[j + 1]] {
                        if !self.marked[i] {
                            self.marked[i] = true;
                            self.current.push(i);
                        }
                    }
                }
                self.current.sort_unstable();
                for &i in &self.current {
                    self.marked[i] = false;
                }
            }
        }
        let mut status = PropStatus::Feasible;
        let mut round = 0;
        while !self.current.is_empty() && round < max_rounds {
            round += 1;
            self.next.clear();
            for idx in 0..self.current.len() {
                let i = self.current[idx];
                if self.process_row(i, lb, ub, feas_tol, int_tol) == PropStatus::Infeasible {
                    status = PropStatus::Infeasible;
                    break;
                }
            }
            if status == PropStatus::Infeasible {
                break;
            }
            std::mem::swap(&mut self.current, &mut self.next);
            self.current.sort_unstable();
            for &i in &self.current {
                self.marked[i] = false;
            }
        }
        for &i in self.next.iter().chain(&self.current) {
            self.marked[i] = false;
        }
        status
    }

    fn process_row(
        &mut self,
        i: usize,
        lb: &mut [f64],
        ub: &mut [f64],
        feas_tol: f64,
        int_tol: f64,
    ) -> PropStatus {
        let PRow {
            start,
            end,
            lo,
            hi,
            norm,
        } = self.rows[i];
        // Activities: finite parts, counts of infinite contributions, magnitudes.
        let (mut minf, mut maxf, mut mag) = (0.0, 0.0, 0.0);
        let (mut min_inf, mut max_inf) = (0usize, 0usize);
        for k in start..end {
            let (a, j) = (self.vals[k], self.cols[k]);
            let (tmin, tmax) = if a > 0.0 {
                (a * lb[j], a * ub[j])
            } else {
                (a * ub[j], a * lb[j])
            };
            if tmin.is_finite() {
                minf += tmin;
                mag += tmin.abs();
            } else {
                min_inf += 1;
            }
            if tmax.is_finite() {
                maxf += tmax;
                mag += tmax.abs();
            } else {
                max_inf += 1;
            }
        }
        if min_inf == 0 && minf - hi > row_tol(feas_tol, norm, hi, mag) {
            return PropStatus::Infeasible;
        }
        if max_inf == 0 && lo - maxf > row_tol(feas_tol, norm, lo, mag) {
            return PropStatus::Infeasible;
        }
        let can_hi = hi.is_finite() && min_inf <= 1;
        let can_lo = lo.is_finite() && max_inf <= 1;
        if !can_hi && !can_lo {
            return PropStatus::Feasible;
        }
        for k in start..end {
            let (a, j) = (self.vals[k], self.cols[k]);
            if a.abs() < TINY_COEF * norm || lb[j] == ub[j] {
                continue;
            }
            let (tmin, tmax) = if a > 0.0 {
                (a * lb[j], a * ub[j])
            } else {
                (a * ub[j], a * lb[j])
            };
            // Residual activities of the other terms.
            let rmin = match (min_inf, tmin.is_finite()) {
                (0, _) => Some(minf - tmin),
                (1, false) => Some(minf),
                _ => None,
            };
            let rmax = match (max_inf, tmax.is_finite()) {
                (0, _) => Some(maxf - tmax),
                (1, false) => Some(maxf),
                _ => None,
            };
            let (mut new_lo, mut new_hi) = (f64::NEG_INFINITY, f64::INFINITY);
            if can_hi {
                if let Some(r) = rmin {
                    let v = (hi - r) / a; // a x <= hi - r
                    if a > 0.0 {
                        new_hi = new_hi.min(v);
                    } else {
                        new_lo = new_lo.max(v);
                    }
                }
            }
            if can_lo {
                if let Some(r) = rmax {
                    let v = (lo - r) / a; // a x >= lo - r
                    if a > 0.0 {
                        new_lo = new_lo.max(v);
                    } else {
                        new_hi = new_hi.min(v);
                    }
                }
            }
            if self.apply(j, new_lo, new_hi, lb, ub, feas_tol, int_tol) == PropStatus::Infeasible {
                return PropStatus::Infeasible;
            }
        }
        PropStatus::Feasible
    }

    #[allow(clippy::too_many_arguments)]
    fn apply(
        &mut self,
        j: usize,
        mut new_lo: f64,
        mut new_hi: f64,
        lb: &mut [f64],
        ub: &mut [f64],
        feas_tol: f64,
        int_tol: f64,
    ) -> PropStatus {
        if new_lo.abs() > HUGE_BOUND || new_lo.is_nan() {
            new_lo = f64::NEG_INFINITY;
        }
        if new_hi.abs() > HUGE_BOUND || new_hi.is_nan() {
            new_hi = f64::INFINITY;
        }
        let (old_lo, old_hi) = (lb[j], ub[j]);
        let mut changed = false;
        if self.integral[j] {
            let l = (new_lo - int_tol).ceil();
            let u = (new_hi + int_tol).floor();
            if l > lb[j] {
                lb[j] = l;
                changed = true;
            }
            if u < ub[j] {
                ub[j] = u;
                changed = true;
            }
            if lb[j] > ub[j] {
                return PropStatus::Infeasible;
            }
        } else {
            if new_lo > ub[j] {
                if new_lo - ub[j] > bound_tol(feas_tol, ub[j]) {
                    return PropStatus::Infeasible;
                }
                new_lo = ub[j];
            }
            if new_hi < lb[j] {
                if lb[j] - new_hi > bound_tol(feas_tol, lb[j]) {
                    return PropStatus::Infeasible;
                }
                new_hi = lb[j];
            }
            if new_lo > lb[j] && (new_lo == ub[j] || improves(lb[j], new_lo)) {
                lb[j] = new_lo;
                changed = true;
            }
            if new_hi < ub[j] && (new_hi == lb[j] || improves(ub[j], new_hi)) {
                ub[j] = new_hi;
                changed = true;
            }
            if lb[j] > ub[j] {
                // Both sides moved within tolerance of each other: fix at the midpoint.
                let m = 0.5 * (lb[j] + ub[j]);
                lb[j] = m;
                ub[j] = m;
            }
        }
        if changed && (lb[j] != old_lo || ub[j] != old_hi) {
            for &r in &self.var_rows[self.var_start[j]..self.var_start[j + 1]] {
                if !self.marked[r] {
                    self.marked[r] = true;
                    self.next.push(r);
                }
            }
        }
        PropStatus::Feasible
    }
}

/// Whether moving a continuous bound from `old` to `new` is worth it (always from infinity).
fn improves(old: f64, new: f64) -> bool {
    !old.is_finite() || (new - old).abs() > MIN_IMPROVEMENT * old.abs().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ProblemBuilder, VarKind};

    fn bounds(p: &Problem) -> (Vec<f64>, Vec<f64>) {
        (
            p.variables().iter().map(|v| v.lower).collect(),
            p.variables().iter().map(|v| v.upper).collect(),
        )
    }

    #[test]
    fn big_m_link_off_forces_flow_to_zero() {
        // flow - 1e4 * link <= 0, link fixed to 0  =>  flow <= 0
        let mut b = ProblemBuilder::new();
        let flow = b.add_continuous("flow", 0.0, 1e4);
        let link = b.add_binary("link");
        b.add_le("bigM", [(flow, 1.0), (link, -1e4)], 0.0);
        let p = b.build().unwrap();
        let mut pr = Propagator::new(&p);
        let (mut lb, mut ub) = bounds(&p);
        ub[link.index()] = 0.0;
        assert_eq!(
            pr.propagate(&mut lb, &mut ub, Some(&[link.index()]), 20, 1e-6, 1e-6),
            PropStatus::Feasible
        );
        assert_eq!(ub[flow.index()], 0.0);
    }

    #[test]
    fn aggregator_needs_two_in_links() {
        // 2*agg - (l1 + l2 + l3) <= 0 with l2 = l3 = 0 fixed  =>  agg <= 1/2  =>  agg = 0
        let mut b = ProblemBuilder::new();
        let agg = b.add_binary("agg");
        let l: Vec<_> = (0..3).map(|i| b.add_binary(format!("l{i}"))).collect();
        b.add_le(
            "deg",
            [(agg, 2.0), (l[0], -1.0), (l[1], -1.0), (l[2], -1.0)],
            0.0,
        );
        let p = b.build().unwrap();
        let mut pr = Propagator::new(&p);
        let (mut lb, mut ub) = bounds(&p);
        ub[l[1].index()] = 0.0;
        ub[l[2].index()] = 0.0;
        assert_eq!(
            pr.propagate(&mut lb, &mut ub, None, 20, 1e-6, 1e-6),
            PropStatus::Feasible
        );
        assert_eq!((lb[agg.index()], ub[agg.index()]), (0.0, 0.0));
    }

    #[test]
    fn chain_reaches_fixed_point_and_detects_infeasibility() {
        // x1 >= x0 + 1, x2 >= x1 + 1, x2 <= 1, x0 >= 0 integer -> infeasible after 2 steps
        let mut b = ProblemBuilder::new();
        let x: Vec<_> = (0..3)
            .map(|i| b.add_var(format!("x{i}"), VarKind::Integer, 0.0, 10.0))
            .collect();
        b.add_ge("a", [(x[1], 1.0), (x[0], -1.0)], 1.0);
        b.add_ge("b", [(x[2], 1.0), (x[1], -1.0)], 1.0);
        let p = b.build().unwrap();
        let mut pr = Propagator::new(&p);
        let (mut lb, mut ub) = bounds(&p);
        assert_eq!(
            pr.propagate(&mut lb, &mut ub, None, 20, 1e-6, 1e-6),
            PropStatus::Feasible
        );
        assert_eq!((lb, ub), (vec![0.0, 1.0, 2.0], vec![8.0, 9.0, 10.0]));
        let (mut lb, mut ub) = bounds(&p);
        ub[2] = 1.0;
        assert_eq!(
            pr.propagate(&mut lb, &mut ub, Some(&[2]), 20, 1e-6, 1e-6),
            PropStatus::Infeasible
        );
    }

    #[test]
    fn single_infinite_term_gets_bounded_and_cone_rows_bound_positions() {
        // x + y <= 4 with x in [1, inf), y free  =>  y <= 3
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 1.0, f64::INFINITY);
        let y = b.add_continuous("y", f64::NEG_INFINITY, f64::INFINITY);
        b.add_le("r", [(x, 1.0), (y, 1.0)], 4.0);
        // ||p - 2|| <= 1 implies 1 <= p <= 3
        let pz = b.add_continuous("p", f64::NEG_INFINITY, f64::INFINITY);
        b.add_soc("reach", vec![(vec![(pz, 1.0)], -2.0)], (vec![], 1.0));
        let p = b.build().unwrap();
        let mut pr = Propagator::new(&p);
        assert_eq!(pr.num_rows(), 1 + 2); // rhs >= 0 has no variables, so it is dropped
        let (mut lb, mut ub) = bounds(&p);
        assert_eq!(
            pr.propagate(&mut lb, &mut ub, None, 20, 1e-6, 1e-6),
            PropStatus::Feasible
        );
        assert_eq!(ub[y.index()], 3.0);
        assert_eq!((lb[pz.index()], ub[pz.index()]), (1.0, 3.0));
    }
}
