//! A small conic program (a diagonal quadratic and a linear objective; linear, second-order
//! cone and power cone constraints) solved by Clarabel, with a lower bound on its optimum that
//! allows for Clarabel's tolerances.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// One affine expression sum of coef * x_var + constant.
pub(crate) type Affine<'a> = (&'a [(usize, f64)], f64);

/// Relative floor of the bound's margin, for rounding in Clarabel's objective sums.
const MARGIN_FLOOR: f64 = 1e-12;

/// Factor on the measured margin of an answer at Clarabel's reduced accuracy.
const REDUCED_FACTOR: f64 = 2.0;

/// The rows of one cone type: each row is s = b - a x with its terms in `terms`.
#[derive(Debug, Clone, Default)]
struct Rows {
    /// Per row, the end of its terms in `terms` (the start is the previous row's end).
    ends: Vec<usize>,
    terms: Vec<(usize, f64)>,
    b: Vec<f64>,
}

impl Rows {
    fn clear(&mut self) {
        self.ends.clear();
        self.terms.clear();
        self.b.clear();
    }

    /// Adds the row s = value of `expr`: s = b - a x with b = constant, a = -coefficients.
    fn push_value(&mut self, (terms, constant): Affine<'_>) {
        self.terms.extend(terms.iter().map(|&(j, a)| (j, -a)));
        self.ends.push(self.terms.len());
        self.b.push(constant);
    }

    fn len(&self) -> usize {
        self.b.len()
    }
}

/// A conic program: minimise 1/2 sum P_jj x_j^2 + sum q_j x_j subject to its rows.
#[derive(Debug, Clone, Default)]
pub(crate) struct Conic {
    nvar: usize,
    quad: Vec<(usize, f64)>,
    lin: Vec<f64>,
    nonneg: Rows,
    soc: Rows,
    soc_dims: Vec<usize>,
    pow: Rows,
    pow_alpha: Vec<f64>,
}

/// What Clarabel found.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Outcome {
    /// An optimum `x`, its objective value, and a lower bound on the program's optimum that
    /// allows for the duality gap and residuals Clarabel reached.
    Solved {
        /// The solution.
        x: Vec<f64>,
        /// Objective at `x`.
        value: f64,
        /// A lower bound on the optimum.
        bound: f64,
        /// Whether Clarabel reached only its reduced accuracy (`AlmostSolved`), so that the
        /// bound allows for the reduced tolerances.
        reduced: bool,
    },
    /// Clarabel's certificate at full accuracy: no point meets the constraints.
    Infeasible,
    /// Nothing trustworthy (iteration or time limit, numerical trouble, reduced accuracy
    /// infeasibility, non-finite data).
    Unknown,
}

/// Accuracy asked of Clarabel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Accuracy {
    /// Absolute and relative duality gap, and feasibility tolerance (Clarabel's `tol_gap_abs`,
    /// `tol_gap_rel`, `tol_feas`).
    pub tol: f64,
    /// Seconds Clarabel may take (infinite: no limit).
    pub time_limit_s: f64,
}

impl Conic {
    /// Empties the program, keeping its buffers.
    pub fn clear(&mut self) {
        self.nvar = 0;
        self.quad.clear();
        self.lin.clear();
        self.nonneg.clear();
        self.soc.clear();
        self.soc_dims.clear();
        self.pow.clear();
        self.pow_alpha.clear();
    }

    /// A new variable (free), its index.
    pub fn var(&mut self) -> usize {
        self.lin.push(0.0);
        self.nvar += 1;
        self.nvar - 1
    }

    /// Adds `coef * x_j` to the objective.
    pub fn linear(&mut self, j: usize, coef: f64) {
        self.lin[j] += coef;
    }

    /// Adds `coef / 2 * x_j^2` to the objective (coef >= 0).
    pub fn square(&mut self, j: usize, coef: f64) {
        self.quad.push((j, coef));
    }

    /// The constraint `expr <= 0`.
    pub fn le0(&mut self, (terms, constant): Affine<'_>) {
        // s = -expr >= 0: push the value of -expr.
        self.nonneg.terms.extend(terms.iter().copied());
        self.nonneg.ends.push(self.nonneg.terms.len());
        self.nonneg.b.push(-constant);
    }

    /// The constraint `expr >= 0`.
    pub fn ge0(&mut self, expr: Affine<'_>) {
        self.nonneg.push_value(expr);
    }

    /// The second-order cone `|(tail_1, tail_2, ...)| <= head`.
    pub fn soc(&mut self, head: Affine<'_>, tail: &[Affine<'_>]) {
        self.soc.push_value(head);
        for &t in tail {
            self.soc.push_value(t);
        }
        self.soc_dims.push(1 + tail.len());
    }

    /// The power cone `x^alpha y^(1 - alpha) >= |z|`, x, y >= 0 (0 < alpha < 1).
    pub fn pow(&mut self, alpha: f64, [x, y, z]: [Affine<'_>; 3]) {
        self.pow.push_value(x);
        self.pow.push_value(y);
        self.pow.push_value(z);
        self.pow_alpha.push(alpha);
    }

    /// Value of the objective at `x`.
    pub fn objective(&self, x: &[f64]) -> f64 {
        let lin: f64 = self.lin.iter().zip(x).map(|(c, v)| c * v).sum();
        let quad: f64 = self.quad.iter().map(|&(j, c)| 0.5 * c * x[j] * x[j]).sum();
        lin + quad
    }

    /// Solves the program with Clarabel at `accuracy`.
    pub fn solve(&self, accuracy: Accuracy) -> Outcome {
        let n = self.nvar;
        let groups = [&self.nonneg, &self.soc, &self.pow];
        let m: usize = groups.iter().map(|g| g.len()).sum();
        let finite = groups
            .iter()
            .all(|g| g.b.iter().all(|v| v.is_finite()) && g.terms.iter().all(|t| t.1.is_finite()))
            && self.lin.iter().all(|v| v.is_finite())
            && self.quad.iter().all(|t| t.1.is_finite() && t.1 >= 0.0);
        if !finite || n == 0 || m == 0 {
            return Outcome::Unknown;
        }
        let nnz: usize = groups.iter().map(|g| g.terms.len()).sum();
        let (mut ri, mut ci, mut vi) = (
            Vec::with_capacity(nnz),
            Vec::with_capacity(nnz),
            Vec::with_capacity(nnz),
        );
        let mut b = Vec::with_capacity(m);
        let mut row = 0;
        for g in groups {
            let mut start = 0;
            for (k, &end) in g.ends.iter().enumerate() {
                for &(j, a) in &g.terms[start..end] {
                    ri.push(row);
                    ci.push(j);
                    vi.push(a);
                }
                b.push(g.b[k]);
                start = end;
                row += 1;
            }
        }
        let a = CscMatrix::new_from_triplets(m, n, ri, ci, vi);
        let (pi, pv): (Vec<usize>, Vec<f64>) = self.quad.iter().copied().unzip();
        let p = CscMatrix::new_from_triplets(n, n, pi.clone(), pi, pv);
        let mut cones = Vec::with_capacity(1 + self.soc_dims.len() + self.pow_alpha.len());
        if self.nonneg.len() > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(self.nonneg.len()));
        }
        cones.extend(
            self.soc_dims
                .iter()
                .map(|&d| SupportedConeT::SecondOrderConeT(d)),
        );
        cones.extend(
            self.pow_alpha
                .iter()
                .map(|&alpha| SupportedConeT::PowerConeT(alpha)),
        );
        let Ok(settings) = DefaultSettingsBuilder::<f64>::default()
            .verbose(false)
            .max_iter(200)
            .time_limit(accuracy.time_limit_s.max(0.0))
            .tol_gap_abs(accuracy.tol)
            .tol_gap_rel(accuracy.tol)
            .tol_feas(accuracy.tol)
            .presolve_enable(false)
            .max_threads(1)
            .build()
        else {
            return Outcome::Unknown;
        };
        let (red_abs, red_rel) = (settings.reduced_tol_gap_abs, settings.reduced_tol_gap_rel);
        let Ok(mut solver) = DefaultSolver::new(&p, &self.lin, &a, &b, &cones, settings) else {
            return Outcome::Unknown;
        };
        solver.solve();
        let sol = &solver.solution;
        if !sol.x.iter().all(|v| v.is_finite()) {
            return Outcome::Unknown;
        }
        let reduced = match sol.status {
            SolverStatus::Solved => false,
            SolverStatus::AlmostSolved => true,
            SolverStatus::PrimalInfeasible => return Outcome::Infeasible,
            _ => return Outcome::Unknown,
        };
        let tols = if reduced {
            (red_abs, red_rel)
        } else {
            (accuracy.tol, accuracy.tol)
        };
        let Some(bound) = lower_bound(
            sol.obj_val,
            sol.obj_val_dual,
            sol.r_prim,
            sol.r_dual,
            tols,
            reduced,
        ) else {
            return Outcome::Unknown;
        };
        Outcome::Solved {
            value: self.objective(&sol.x),
            x: sol.x.clone(),
            bound,
            reduced,
        }
    }
}

/// A lower bound on the optimum from Clarabel's primal and dual objectives `p`, `d` and relative
/// residuals: min(p, d) less |p - d| + (r_prim + r_dual) s + 1e-12 s with s = max(1, |p|, |d|),
/// that margin doubled at reduced accuracy; without both estimates and both residuals, less the
/// full tolerance `tols.0 + tols.1 s` instead. `None` when neither estimate is finite.
///
/// At reduced accuracy the margin is still the measured one: Clarabel reports the objectives
/// and residuals of the iterate it returns (when it stops for insufficient progress it steps
/// back to the previous iterate together with its objectives and residuals), so they measure
/// that iterate exactly as at full accuracy; the factor 2 allows for a stalled iterate.
fn lower_bound(
    p: f64,
    d: f64,
    r_prim: f64,
    r_dual: f64,
    tols: (f64, f64),
    reduced: bool,
) -> Option<f64> {
    let lowest = match (p.is_finite(), d.is_finite()) {
        (true, true) => p.min(d),
        (true, false) => p,
        (false, true) => d,
        (false, false) => return None,
    };
    let s = p.abs().max(d.abs()).max(1.0);
    let exact = p.is_finite() && d.is_finite() && r_prim.is_finite() && r_dual.is_finite();
    let margin = if exact {
        let measured = (p - d).abs() + (r_prim.max(0.0) + r_dual.max(0.0)) * s + MARGIN_FLOOR * s;
        if reduced {
            REDUCED_FACTOR * measured
        } else {
            measured
        }
    } else {
        tols.0 + tols.1 * s
    };
    Some(lowest - margin)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ACCURATE: Accuracy = Accuracy {
        tol: 1e-10,
        time_limit_s: f64::INFINITY,
    };

    #[test]
    fn a_projection_onto_a_disk() {
        // Minimise |x - (3, 4)|^2 = x1^2 + x2^2 - 6 x1 - 8 x2 + 25 over |x| <= 1: the optimum is
        // (0.6, 0.8) with value 16, so the program (without the constant 25) has -9.
        let mut c = Conic::default();
        let x1 = c.var();
        let x2 = c.var();
        c.square(x1, 2.0);
        c.square(x2, 2.0);
        c.linear(x1, -6.0);
        c.linear(x2, -8.0);
        c.soc((&[], 1.0), &[(&[(x1, 1.0)], 0.0), (&[(x2, 1.0)], 0.0)]);
        let Outcome::Solved {
            x, value, bound, ..
        } = c.solve(ACCURATE)
        else {
            panic!("not solved");
        };
        assert!(
            (x[0] - 0.6).abs() < 1e-7 && (x[1] - 0.8).abs() < 1e-7,
            "{x:?}"
        );
        assert!((value + 9.0).abs() < 1e-8);
        assert!(bound <= -9.0 && bound > -9.0 - 1e-8, "{bound}");
    }

    #[test]
    fn linear_rows_and_infeasibility() {
        // Minimise x subject to x >= 2 and x <= 5: 2. Then x >= 6 as well: infeasible.
        let mut c = Conic::default();
        let x = c.var();
        c.linear(x, 1.0);
        c.ge0((&[(x, 1.0)], -2.0));
        c.le0((&[(x, 1.0)], -5.0));
        let Outcome::Solved { value, bound, .. } = c.solve(ACCURATE) else {
            panic!("not solved");
        };
        assert!((value - 2.0).abs() < 1e-8 && bound <= 2.0);
        c.ge0((&[(x, 1.0)], -6.0));
        assert_eq!(c.solve(ACCURATE), Outcome::Infeasible);
    }

    #[test]
    fn margins_of_the_bound() {
        // p = 1, d = 0.999999, r_prim = 1e-9, r_dual = 1e-10: s = 1, the measured margin is
        // 1e-6 + 1.1e-9 + 1e-12 = 1.001101e-6 below min(p, d) = 0.999999.
        let full = lower_bound(1.0, 0.999_999, 1e-9, 1e-10, (1e-9, 1e-9), false).unwrap();
        assert!((full - 0.999_997_998_899).abs() < 1e-15, "{full}");
        // At reduced accuracy the same numbers give twice the margin: 0.999999 - 2.002202e-6.
        let reduced = lower_bound(1.0, 0.999_999, 1e-9, 1e-10, (5e-5, 5e-5), true).unwrap();
        assert!((reduced - 0.999_996_997_798).abs() < 1e-15, "{reduced}");
        // Without the residuals, the whole tolerance: 0.999999 - (5e-5 + 5e-5 * 1).
        let blind = lower_bound(1.0, 0.999_999, f64::NAN, 1e-10, (5e-5, 5e-5), true).unwrap();
        assert!((blind - 0.999_899).abs() < 1e-15, "{blind}");
        // Only the dual estimate: d = 2 with s = 2 gives 2 - (1e-9 + 1e-9 * 2).
        let dual = lower_bound(f64::NAN, 2.0, 0.0, 0.0, (1e-9, 1e-9), false).unwrap();
        assert!((dual - (2.0 - 3e-9)).abs() < 1e-15, "{dual}");
        assert!(lower_bound(f64::NAN, f64::NAN, 0.0, 0.0, (1e-9, 1e-9), false).is_none());
    }

    #[test]
    fn a_power_cone_epigraph() {
        // t >= d^3 through (t, 1, d) in K_pow(1/3), d >= 2: minimise t gives 8.
        let mut c = Conic::default();
        let t = c.var();
        let d = c.var();
        c.linear(t, 1.0);
        c.ge0((&[(d, 1.0)], -2.0));
        c.pow(
            1.0 / 3.0,
            [(&[(t, 1.0)], 0.0), (&[], 1.0), (&[(d, 1.0)], 0.0)],
        );
        let Outcome::Solved { value, bound, .. } = c.solve(ACCURATE) else {
            panic!("not solved");
        };
        assert!((value - 8.0).abs() < 1e-6, "{value}");
        assert!(bound <= 8.0 + 1e-12, "{bound}");
    }
}
