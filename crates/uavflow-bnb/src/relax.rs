//! Node relaxations: scaling of the problem data, conversion of a node (its variable bounds)
//! into a Clarabel conic program, and the pessimistic interpretation of Clarabel's result.
//!
//! # Scaling
//! Clarabel is an interior-point method whose stopping tests are relative to the data norms and
//! whose own Ruiz equilibration is clamped to `[1e-4, 1e4]`. Energies in the intended use span
//! `1e-6 .. 1e4` J and coefficients like `1e-7 J/bit * 1e6 bit` appear, so before handing a node
//! to Clarabel the data are rescaled once (in [`RelaxModel::new`]) as `x = D y`:
//! 1. three passes of geometric-mean scaling: every *group* (a linear row, or a whole cone so that
//!    the cone geometry is preserved) is divided by `sqrt(max|a| * min|a|)` of its entries, then
//!    every **continuous** column is multiplied by the reciprocal geometric mean of its entries
//!    (integer columns are never scaled so their branching values stay exact);
//! 2. a final row equilibration: each group is divided by its max-abs coefficient, so every
//!    linear row has max-abs coefficient ~1;
//! 3. the objective is multiplied by the reciprocal of its max-abs coefficient (in `y`).
//!
//! Every factor is rounded to a power of two, so scaling and unscaling are exact in floating
//! point and a problem multiplied by a power of ten is solved on (up to a factor within
//! `[2^-1/2, 2^1/2]`) the same scaled data. Solutions are unscaled (`x = D y`, objective divided
//! by the objective factor) before anything else sees them; bounds, integrality, feasibility and
//! propagation all work in the original units.
//!
//! # Node bound and its safety margin
//! Clarabel declares `Solved` only when the primal and dual relative residuals are below
//! `tol_feas` and the duality gap `g = |p - d|` satisfies `g < tol_gap_abs` or
//! `g < tol_gap_rel * max(1, min(|p|, |d|))`, where `p`, `d` are the primal and dual objective
//! values (scaled units). The relaxation optimum lies between the two estimates up to the
//! residual errors, so the node bound is
//!
//! `min(p, d) - margin`, `margin = g + (r_prim + r_dual) * s + 1e-12 * s`, `s = max(1, |p|, |d|)`,
//!
//! i.e. one more width of the duality gap actually achieved, plus the residual-weighted
//! objective magnitude and a rounding floor. By the termination test above the margin is at
//! most `max(tol_gap_abs, tol_gap_rel * s) + 2 * tol_feas * s + 1e-12 * s`; using the achieved gap
//! instead of the tolerance matters because the tolerance (`1e-8` by default) is larger than
//! the default absolute pruning gap (`1e-9`), which would make a zero optimum unprovable.
//! For `AlmostSolved` the full reduced-accuracy tolerance is used instead:
//! `margin = reduced_tol_gap_abs + reduced_tol_gap_rel * s` (Clarabel's `5e-5` defaults).
//! The bound is converted back to original units by dividing by the objective scale and adding
//! the constant and the fixed variables' contribution.
//!
//! # Status mapping (pessimistic)
//! See [`classify`]: only `Solved`/`AlmostSolved` produce a bound, only an exact
//! `PrimalInfeasible` certificate prunes, `DualInfeasible`/`AlmostDualInfeasible` mean an
//! unbounded relaxation, and everything else is "unknown" (the node keeps its inherited bound).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

use crate::error::BnbError;
use crate::problem::{row_tol, Problem, VarKind};
use crate::settings::RelaxationSettings;

/// Bounds closer than this (relative) fix a variable; it is then substituted out of the program.
const FIX_TOL: f64 = 1e-10;

/// Relative floor of the bound margin, covering rounding in Clarabel's objective sums.
const MARGIN_FLOOR: f64 = 1e-12;

/// Column scale factors are kept within `[2^-20, 2^20]`.
const MIN_COL_SCALE: f64 = 1.0 / 1_048_576.0;

/// What a Clarabel status means for branch and bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StatusClass {
    /// A usable optimum; `reduced` when only reduced accuracy was reached.
    Solved {
        /// `AlmostSolved`: use the reduced gap tolerances for the margin.
        reduced: bool,
    },
    /// A primal infeasibility certificate at full accuracy: the node can be pruned.
    Infeasible,
    /// A (possibly reduced-accuracy) dual infeasibility certificate: the relaxation is unbounded.
    Unbounded,
    /// Nothing trustworthy: no bound, no pruning.
    Unknown,
}

/// Maps every Clarabel status, pessimistically. `AlmostPrimalInfeasible` does **not** prune
/// (an inaccurate certificate could cut off the optimum); dual infeasibility is never a success.
pub(crate) fn classify(status: SolverStatus) -> StatusClass {
    match status {
        SolverStatus::Solved => StatusClass::Solved { reduced: false },
        SolverStatus::AlmostSolved => StatusClass::Solved { reduced: true },
        SolverStatus::PrimalInfeasible => StatusClass::Infeasible,
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => StatusClass::Unbounded,
        SolverStatus::AlmostPrimalInfeasible
        | SolverStatus::MaxIterations
        | SolverStatus::MaxTime
        | SolverStatus::NumericalError
        | SolverStatus::InsufficientProgress
        | SolverStatus::CallbackTerminated
        | SolverStatus::Unsolved => StatusClass::Unknown,
    }
}

/// Result of one node relaxation, in original units.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Relaxation {
    /// Solved: `x` (clamped to the node bounds), its objective, and a valid lower bound.
    Optimal {
        /// Relaxation solution.
        x: Vec<f64>,
        /// `c^T x + c0` at `x`.
        obj: f64,
        /// Valid lower bound on the node's relaxation optimum (includes the safety margin).
        bound: f64,
    },
    /// Proven infeasible (by certificate or by a violated constant row/cone).
    Infeasible,
    /// The relaxation is unbounded below.
    Unbounded,
    /// Clarabel gave no usable answer; `x` is its last iterate when finite.
    Unknown {
        /// Last iterate (clamped), if finite.
        x: Option<Vec<f64>>,
    },
}

#[derive(Debug, Clone, Copy)]
struct Range {
    start: usize,
    end: usize,
}

#[derive(Debug, Clone)]
struct LinRow {
    terms: Range,
    lo: f64,
    hi: f64,
    norm: f64,
    eq: bool,
}

#[derive(Debug, Clone)]
struct ConeRows {
    /// `(terms, constant)` of `c^T y + d`, then of each norm component.
    parts: Vec<(Range, f64)>,
    norm: f64,
}

/// The problem data in scaled form, built once per solve.
#[derive(Debug, Clone)]
pub(crate) struct RelaxModel {
    n: usize,
    col_scale: Vec<f64>,
    obj_scale: f64,
    q: Vec<f64>,
    c: Vec<f64>,
    c0: f64,
    cols: Vec<usize>,
    vals: Vec<f64>,
    rows: Vec<LinRow>,
    cones: Vec<ConeRows>,
}

/// Reusable per-node buffers.
#[derive(Debug, Clone, Default)]
pub(crate) struct RelaxWorkspace {
    col_of: Vec<usize>,
    yfix: Vec<f64>,
    yl: Vec<f64>,
    yu: Vec<f64>,
    trip: [Vec<(usize, usize, f64)>; 3],
    b: [Vec<f64>; 3],
    soc_dims: Vec<usize>,
    active: Vec<usize>,
}

fn pow2(v: f64) -> f64 {
    if v.is_finite() && v > 0.0 {
        v.log2().round().clamp(-60.0, 60.0).exp2()
    } else {
        1.0
    }
}

impl RelaxModel {
    /// Scales the problem (when `scaling`) and stores it in row-wise form.
    pub(crate) fn new(problem: &Problem, scaling: bool) -> Self {
        let n = problem.num_vars();
        // Every entry as (group, column, coefficient); groups are rows, then cones.
        let mut entries: Vec<(usize, usize, f64)> = Vec::new();
        for (i, r) in problem.rows().iter().enumerate() {
            entries.extend(r.terms.iter().map(|&(v, a)| (i, v.index(), a)));
        }
        let ng = problem.num_rows() + problem.num_cones();
        for (k, cone) in problem.cones().iter().enumerate() {
            let g = problem.num_rows() + k;
            for e in std::iter::once(&cone.rhs).chain(&cone.norm) {
                entries.extend(e.terms.iter().map(|&(v, a)| (g, v.index(), a)));
            }
        }
        let mut r = vec![1.0; ng];
        let mut d = vec![1.0; n];
        if scaling {
            let continuous: Vec<bool> = problem
                .variables()
                .iter()
                .map(|v| v.kind == VarKind::Continuous)
                .collect();
            let (mut mx, mut mn) = (Vec::new(), Vec::new());
            for _ in 0..3 {
                extremes(&entries, &r, &d, true, ng, &mut mx, &mut mn);
                for g in 0..ng {
                    if mx[g] > 0.0 {
                        r[g] *= pow2(1.0 / (mx[g] * mn[g]).sqrt());
                    }
                }
                extremes(&entries, &r, &d, false, n, &mut mx, &mut mn);
                for j in 0..n {
                    if continuous[j] && mx[j] > 0.0 {
                        d[j] = (d[j] * pow2(1.0 / (mx[j] * mn[j]).sqrt()))
                            .clamp(MIN_COL_SCALE, 1.0 / MIN_COL_SCALE);
                    }
                }
            }
            // Final equilibration: max-abs coefficient of each group ~ 1.
            mx.clear();
            mx.resize(ng, 0.0);
            for &(g, j, a) in &entries {
                mx[g] = f64::max(mx[g], (a * r[g] * d[j]).abs());
            }
            for g in 0..ng {
                if mx[g] > 0.0 {
                    r[g] *= pow2(1.0 / mx[g]);
                }
            }
        }
        let c = problem.objective().to_vec();
        let cmax = c
            .iter()
            .zip(&d)
            .map(|(c, d)| (c * d).abs())
            .fold(0.0, f64::max);
        let obj_scale = if scaling && cmax > 0.0 {
            pow2(1.0 / cmax)
        } else {
            1.0
        };
        let q = c.iter().zip(&d).map(|(c, d)| c * d * obj_scale).collect();

        let mut cols = Vec::with_capacity(entries.len());
        let mut vals = Vec::with_capacity(entries.len());
        let mut push = |terms: &[(crate::VarId, f64)], s: f64| {
            let start = cols.len();
            for &(v, a) in terms {
                cols.push(v.index());
                vals.push(a * s * d[v.index()]);
            }
            Range {
                start,
                end: cols.len(),
            }
        };
        let mut rows = Vec::with_capacity(problem.num_rows());
        for (i, row) in problem.rows().iter().enumerate() {
            let s = r[i];
            let terms = push(&row.terms, s);
            rows.push(LinRow {
                terms,
                lo: row.lower * s,
                hi: row.upper * s,
                norm: 0.0,
                eq: row.is_equality(),
            });
        }
        let mut cones = Vec::with_capacity(problem.num_cones());
        for (k, cone) in problem.cones().iter().enumerate() {
            let s = r[problem.num_rows() + k];
            let parts = std::iter::once(&cone.rhs)
                .chain(&cone.norm)
                .map(|e| (push(&e.terms, s), e.constant * s))
                .collect();
            cones.push(ConeRows { parts, norm: 0.0 });
        }
        let mut model = RelaxModel {
            n,
            col_scale: d,
            obj_scale,
            q,
            c,
            c0: problem.objective_constant(),
            cols,
            vals,
            rows,
            cones,
        };
        for i in 0..model.rows.len() {
            model.rows[i].norm = model.max_abs(model.rows[i].terms).max(f64::MIN_POSITIVE);
        }
        for k in 0..model.cones.len() {
            let m = model.cones[k]
                .parts
                .iter()
                .map(|p| model.max_abs(p.0))
                .fold(0.0, f64::max);
            model.cones[k].norm = if m > 0.0 { m } else { 1.0 };
        }
        model
    }

    fn max_abs(&self, r: Range) -> f64 {
        self.vals[r.start..r.end]
            .iter()
            .fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Column scale factors (`x = D y`).
    #[cfg(test)]
    pub(crate) fn col_scale(&self) -> &[f64] {
        &self.col_scale
    }

    /// Objective scale factor.
    #[cfg(test)]
    pub(crate) fn obj_scale(&self) -> f64 {
        self.obj_scale
    }

    /// `sum a_j y_j` over fixed columns, and whether the range has an active column.
    fn fixed_part(&self, ws: &RelaxWorkspace, r: Range) -> (f64, f64, bool) {
        let (mut s, mut mag, mut any) = (0.0, 0.0, false);
        for k in r.start..r.end {
            let j = self.cols[k];
            if ws.col_of[j] == usize::MAX {
                s += self.vals[k] * ws.yfix[j];
                mag += (self.vals[k] * ws.yfix[j]).abs();
            } else {
                any = true;
            }
        }
        (s, mag, any)
    }

    /// Min and max of `sum a_j y_j` over the active columns of `r` (±inf when unbounded).
    fn active_range(&self, ws: &RelaxWorkspace, r: Range) -> (f64, f64) {
        let (mut lo, mut hi) = (0.0, 0.0);
        for k in r.start..r.end {
            let j = self.cols[k];
            if ws.col_of[j] != usize::MAX {
                let a = self.vals[k];
                let (l, u) = (ws.yl[j], ws.yu[j]);
                if a > 0.0 {
                    lo += a * l;
                    hi += a * u;
                } else {
                    lo += a * u;
                    hi += a * l;
                }
            }
        }
        (lo, hi)
    }

    fn push_terms(&self, ws: &mut RelaxWorkspace, group: usize, row: usize, r: Range, sign: f64) {
        for k in r.start..r.end {
            let j = self.cols[k];
            let c = ws.col_of[j];
            if c != usize::MAX {
                ws.trip[group].push((row, c, sign * self.vals[k]));
            }
        }
    }

    /// Solves the relaxation of the node with bounds `lb..ub` (original units).
    pub(crate) fn solve(
        &self,
        ws: &mut RelaxWorkspace,
        lb: &[f64],
        ub: &[f64],
        rs: &RelaxationSettings,
        feas_tol: f64,
        time_left: Option<f64>,
    ) -> Result<Relaxation, BnbError> {
        let n = self.n;
        ws.col_of.clear();
        ws.col_of.resize(n, usize::MAX);
        ws.yfix.clear();
        ws.yfix.resize(n, 0.0);
        ws.yl.clear();
        ws.yu.clear();
        ws.active.clear();
        for t in ws.trip.iter_mut() {
            t.clear();
        }
        for b in ws.b.iter_mut() {
            b.clear();
        }
        ws.soc_dims.clear();
        let mut fixed_obj = 0.0;
        for j in 0..n {
            let d = self.col_scale[j];
            ws.yl.push(lb[j] / d);
            ws.yu.push(ub[j] / d);
            if lb[j].is_finite() && ub[j] - lb[j] <= FIX_TOL * lb[j].abs().max(1.0) {
                let v = 0.5 * (lb[j] + ub[j]);
                ws.yfix[j] = v / d;
                fixed_obj += self.c[j] * v;
            } else {
                ws.col_of[j] = ws.active.len();
                ws.active.push(j);
            }
        }
        let na = ws.active.len();
        // Linear rows.
        for row in &self.rows {
            let (fs, mag, any) = self.fixed_part(ws, row.terms);
            if !any {
                let hi_bad = fs - row.hi > row_tol(feas_tol, row.norm, row.hi, mag);
                let lo_bad = row.lo - fs > row_tol(feas_tol, row.norm, row.lo, mag);
                if hi_bad || lo_bad {
                    return Ok(Relaxation::Infeasible);
                }
                continue;
            }
            if row.eq {
                let i = ws.b[0].len();
                ws.b[0].push(row.hi - fs);
                self.push_terms(ws, 0, i, row.terms, 1.0);
                continue;
            }
            let (amin, amax) = self.active_range(ws, row.terms);
            // A side implied by the bounds is dropped (activities never are NaN).
            let (implied_hi, implied_lo) = (amax + fs <= row.hi, amin + fs >= row.lo);
            if row.hi.is_finite() && !implied_hi {
                let i = ws.b[1].len();
                ws.b[1].push(row.hi - fs);
                self.push_terms(ws, 1, i, row.terms, 1.0);
            }
            if row.lo.is_finite() && !implied_lo {
                let i = ws.b[1].len();
                ws.b[1].push(fs - row.lo);
                self.push_terms(ws, 1, i, row.terms, -1.0);
            }
        }
        // Variable bounds of active columns.
        for c in 0..na {
            let j = ws.active[c];
            if ws.yl[j].is_finite() {
                let i = ws.b[1].len();
                ws.b[1].push(-ws.yl[j]);
                ws.trip[1].push((i, c, -1.0));
            }
            if ws.yu[j].is_finite() {
                let i = ws.b[1].len();
                ws.b[1].push(ws.yu[j]);
                ws.trip[1].push((i, c, 1.0));
            }
        }
        // Cones: s = (c^T y + d, A y + b) in SOC, i.e. rows -[c; A] y + s = [d; b].
        for cone in &self.cones {
            let mut any_active = false;
            let mut consts = Vec::with_capacity(cone.parts.len());
            let mut mags = 0.0;
            for &(r, k0) in &cone.parts {
                let (fs, mag, any) = self.fixed_part(ws, r);
                any_active |= any;
                consts.push(k0 + fs);
                mags += mag;
            }
            if !any_active {
                let t = consts[0];
                let nrm = consts[1..].iter().map(|v| v * v).sum::<f64>().sqrt();
                if nrm - t > feas_tol * cone.norm.max(nrm).max(mags) {
                    return Ok(Relaxation::Infeasible);
                }
                continue;
            }
            if cone.parts.len() == 1 {
                let i = ws.b[1].len();
                ws.b[1].push(consts[0]);
                self.push_terms(ws, 1, i, cone.parts[0].0, -1.0);
                continue;
            }
            for (p, &(r, _)) in cone.parts.iter().enumerate() {
                let i = ws.b[2].len();
                ws.b[2].push(consts[p]);
                self.push_terms(ws, 2, i, r, -1.0);
            }
            ws.soc_dims.push(cone.parts.len());
        }
        let m: usize = ws.b.iter().map(Vec::len).sum();
        let const_obj = fixed_obj + self.c0;
        let unscale = |ws: &RelaxWorkspace, y: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|j| match ws.col_of[j] {
                    usize::MAX => ws.yfix[j] * self.col_scale[j],
                    c => (y[c] * self.col_scale[j]).clamp(lb[j], ub[j]),
                })
                .collect()
        };
        if na == 0 || m == 0 {
            // Nothing for Clarabel to do: either all variables are fixed, or the active columns
            // are free and unconstrained (optimum 0 unless a cost is nonzero: unbounded).
            if ws.active.iter().any(|&j| self.q[j] != 0.0) {
                return Ok(Relaxation::Unbounded);
            }
            let x = unscale(ws, &vec![0.0; na]);
            let obj = self.objective(&x);
            return Ok(Relaxation::Optimal { x, obj, bound: obj });
        }
        // Assemble A in CSC (rows are generated in increasing order per group, and groups are
        // laid out in order, so a stable counting sort by column keeps rows sorted).
        let offs = [0, ws.b[0].len(), ws.b[0].len() + ws.b[1].len()];
        let nnz: usize = ws.trip.iter().map(Vec::len).sum();
        let mut colptr = vec![0usize; na + 1];
        for t in ws.trip.iter().flatten() {
            colptr[t.1 + 1] += 1;
        }
        for c in 0..na {
            colptr[c + 1] += colptr[c];
        }
        let mut next = colptr.clone();
        let mut rowval = vec![0usize; nnz];
        let mut nzval = vec![0.0; nnz];
        for (g, trips) in ws.trip.iter().enumerate() {
            for &(i, c, v) in trips {
                let p = next[c];
                rowval[p] = offs[g] + i;
                nzval[p] = v;
                next[c] += 1;
            }
        }
        let a = CscMatrix::new(m, na, colptr, rowval, nzval);
        let p = CscMatrix::<f64>::zeros((na, na));
        let q: Vec<f64> = ws.active.iter().map(|&j| self.q[j]).collect();
        let mut b = Vec::with_capacity(m);
        for g in &ws.b {
            b.extend_from_slice(g);
        }
        let mut cones = Vec::with_capacity(2 + ws.soc_dims.len());
        if !ws.b[0].is_empty() {
            cones.push(SupportedConeT::ZeroConeT(ws.b[0].len()));
        }
        if !ws.b[1].is_empty() {
            cones.push(SupportedConeT::NonnegativeConeT(ws.b[1].len()));
        }
        cones.extend(
            ws.soc_dims
                .iter()
                .map(|&k| SupportedConeT::SecondOrderConeT(k)),
        );

        let settings = DefaultSettingsBuilder::<f64>::default()
            .verbose(false)
            .max_iter(rs.max_iter)
            .time_limit(time_left.unwrap_or(f64::INFINITY).max(0.0))
            .tol_gap_abs(rs.tol_gap_abs)
            .tol_gap_rel(rs.tol_gap_rel)
            .tol_feas(rs.tol_feas)
            .tol_infeas_abs(rs.tol_infeas_abs)
            .tol_infeas_rel(rs.tol_infeas_rel)
            .presolve_enable(false)
            .max_threads(1)
            .build()
            .map_err(|e| BnbError::Relaxation(e.to_string()))?;
        let (red_abs, red_rel) = (settings.reduced_tol_gap_abs, settings.reduced_tol_gap_rel);
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
            .map_err(|e| BnbError::Relaxation(e.to_string()))?;
        solver.solve();
        let sol = &solver.solution;
        let finite_x = sol.x.iter().all(|v| v.is_finite());
        Ok(match classify(sol.status) {
            StatusClass::Solved { reduced } if finite_x => {
                let tols = if reduced {
                    (red_abs, red_rel)
                } else {
                    (rs.tol_gap_abs, rs.tol_gap_rel)
                };
                let x = unscale(ws, &sol.x);
                let obj = self.objective(&x);
                let Some(lowest) = scaled_lower_bound(
                    sol.obj_val,
                    sol.obj_val_dual,
                    sol.r_prim,
                    sol.r_dual,
                    tols,
                    reduced,
                ) else {
                    return Ok(Relaxation::Unknown { x: Some(x) });
                };
                let bound = lowest / self.obj_scale + const_obj;
                Relaxation::Optimal { x, obj, bound }
            }
            StatusClass::Solved { .. } => Relaxation::Unknown { x: None },
            StatusClass::Infeasible => Relaxation::Infeasible,
            StatusClass::Unbounded => Relaxation::Unbounded,
            StatusClass::Unknown => {
                let usable = finite_x && sol.status != SolverStatus::AlmostPrimalInfeasible;
                Relaxation::Unknown {
                    x: usable.then(|| unscale(ws, &sol.x)),
                }
            }
        })
    }

    fn objective(&self, x: &[f64]) -> f64 {
        self.c0 + self.c.iter().zip(x).map(|(c, v)| c * v).sum::<f64>()
    }
}

/// Node lower bound in scaled units from Clarabel's primal / dual objectives `p`, `d` and
/// relative residuals (see the module docs): `min(p, d) - (|p - d| + (r_prim + r_dual) * s +
/// 1e-12 * s)` with `s = max(1, |p|, |d|)`; when `reduced` (AlmostSolved) or only one estimate is
/// finite, the margin is the full tolerance `tols.0 + tols.1 * s` instead. `None` when nothing
/// finite is available.
fn scaled_lower_bound(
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
    let margin = if reduced || !exact {
        tols.0 + tols.1 * s
    } else {
        (p - d).abs() + (r_prim.max(0.0) + r_dual.max(0.0)) * s + MARGIN_FLOOR * s
    };
    Some(lowest - margin)
}

/// Per-group (`by_group`) or per-column max and min of `|a * r_g * d_j|` over nonzero entries.
fn extremes(
    entries: &[(usize, usize, f64)],
    r: &[f64],
    d: &[f64],
    by_group: bool,
    len: usize,
    mx: &mut Vec<f64>,
    mn: &mut Vec<f64>,
) {
    mx.clear();
    mx.resize(len, 0.0);
    mn.clear();
    mn.resize(len, f64::INFINITY);
    for &(g, j, a) in entries {
        let v = (a * r[g] * d[j]).abs();
        let i = if by_group { g } else { j };
        if v > 0.0 {
            mx[i] = mx[i].max(v);
            mn[i] = mn[i].min(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ProblemBuilder;

    #[test]
    fn classify_every_status() {
        use SolverStatus::*;
        assert_eq!(classify(Solved), StatusClass::Solved { reduced: false });
        assert_eq!(
            classify(AlmostSolved),
            StatusClass::Solved { reduced: true }
        );
        assert_eq!(classify(PrimalInfeasible), StatusClass::Infeasible);
        assert_eq!(classify(DualInfeasible), StatusClass::Unbounded);
        assert_eq!(classify(AlmostDualInfeasible), StatusClass::Unbounded);
        for s in [
            AlmostPrimalInfeasible,
            MaxIterations,
            MaxTime,
            NumericalError,
            InsufficientProgress,
            CallbackTerminated,
            Unsolved,
        ] {
            assert_eq!(classify(s), StatusClass::Unknown, "{s:?}");
        }
    }

    fn lp(scale_obj: f64) -> Problem {
        // min -x - 2y  s.t.  x + y <= 4, x <= 3, 0 <= y <= 2.5   -> x = 1.5, y = 2.5, obj = -6.5
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 0.0, 3.0);
        let y = b.add_continuous("y", 0.0, 2.5);
        b.add_le("c", [(x, 1.0), (y, 1.0)], 4.0);
        b.set_objective_coefficient(x, -scale_obj);
        b.set_objective_coefficient(y, -2.0 * scale_obj);
        b.build().unwrap()
    }

    fn run(p: &Problem, scaling: bool, lb: &[f64], ub: &[f64]) -> Relaxation {
        let m = RelaxModel::new(p, scaling);
        let mut ws = RelaxWorkspace::default();
        m.solve(&mut ws, lb, ub, &RelaxationSettings::default(), 1e-6, None)
            .unwrap()
    }

    #[test]
    fn solved_lp_bound_is_below_and_close_to_optimum() {
        let p = lp(1.0);
        for scaling in [false, true] {
            match run(&p, scaling, &[0.0, 0.0], &[3.0, 2.5]) {
                Relaxation::Optimal { x, obj, bound, .. } => {
                    assert!(
                        (x[0] - 1.5).abs() < 1e-6 && (x[1] - 2.5).abs() < 1e-6,
                        "{x:?}"
                    );
                    assert!((obj + 6.5).abs() < 1e-6);
                    assert!(bound <= -6.5 && bound > -6.5 - 1e-6, "{bound}");
                }
                r => panic!("{r:?}"),
            }
        }
    }

    #[test]
    fn infeasible_and_unbounded_and_fixed() {
        let p = lp(1.0);
        // x >= 2 and y >= 2.5 violates x + y <= 4.
        assert_eq!(
            run(&p, true, &[2.0, 2.5], &[3.0, 2.5]),
            Relaxation::Infeasible
        );
        // All fixed: evaluated directly.
        match run(&p, true, &[1.0, 2.0], &[1.0, 2.0]) {
            Relaxation::Optimal { obj, bound, .. } => assert_eq!((obj, bound), (-5.0, -5.0)),
            r => panic!("{r:?}"),
        }
        assert_eq!(
            run(&p, true, &[3.0, 2.0], &[3.0, 2.0]),
            Relaxation::Infeasible
        );
        // Unbounded: min -x, x >= 0, with a row that does not cap x.
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 0.0, f64::INFINITY);
        let y = b.add_continuous("y", 0.0, 1.0);
        b.add_ge("r", [(x, 1.0), (y, 1.0)], 1.0);
        b.set_objective_coefficient(x, -1.0);
        let p = b.build().unwrap();
        assert_eq!(
            run(&p, true, &[0.0, 0.0], &[f64::INFINITY, 1.0]),
            Relaxation::Unbounded
        );
    }

    #[test]
    fn max_iterations_is_unknown() {
        let p = lp(1.0);
        let m = RelaxModel::new(&p, true);
        let mut ws = RelaxWorkspace::default();
        let rs = RelaxationSettings {
            max_iter: 1,
            ..Default::default()
        };
        let r = m
            .solve(&mut ws, &[0.0, 0.0], &[3.0, 2.5], &rs, 1e-6, None)
            .unwrap();
        assert!(matches!(r, Relaxation::Unknown { .. }), "{r:?}");
    }

    #[test]
    fn margin_formula_per_case() {
        let t = (1e-8, 1e-8);
        // Solved: one more achieved gap plus residuals and the floor below min(p, d).
        let b = scaled_lower_bound(2.0, 1.999, 1e-9, 2e-9, t, false).unwrap();
        let expect = 1.999 - (1e-3 + 3e-9 * 2.0 + 1e-12 * 2.0);
        assert!((b - expect).abs() < 1e-15, "{b} vs {expect}");
        // AlmostSolved: the reduced tolerances, even when the achieved gap is tiny.
        let b = scaled_lower_bound(-3.0, -3.0, 0.0, 0.0, (5e-5, 5e-5), true).unwrap();
        assert!((b - (-3.0 - 5e-5 - 5e-5 * 3.0)).abs() < 1e-15);
        // One estimate NaN: the full tolerance around the other.
        let b = scaled_lower_bound(f64::NAN, 0.5, 0.0, 0.0, t, false).unwrap();
        assert!((b - (0.5 - 2e-8)).abs() < 1e-15);
        let b = scaled_lower_bound(0.5, 0.5, f64::NAN, 0.0, t, false).unwrap();
        assert!((b - (0.5 - 2e-8)).abs() < 1e-15);
        assert_eq!(
            scaled_lower_bound(f64::NAN, f64::NAN, 0.0, 0.0, t, false),
            None
        );
    }

    #[test]
    fn zero_time_is_max_time_and_unknown() {
        let p = lp(1.0);
        let m = RelaxModel::new(&p, true);
        let mut ws = RelaxWorkspace::default();
        let r = m
            .solve(
                &mut ws,
                &[0.0, 0.0],
                &[3.0, 2.5],
                &RelaxationSettings::default(),
                1e-6,
                Some(0.0),
            )
            .unwrap();
        assert!(matches!(r, Relaxation::Unknown { .. }), "{r:?}");
    }

    #[test]
    fn scale_factors_are_powers_of_two_and_equilibrate() {
        // E - 1e-7 * bits = 0 ; bits <= 1e6 ; min 1e4 * E
        let mut b = ProblemBuilder::new();
        let e = b.add_continuous("E", 0.0, f64::INFINITY);
        let bits = b.add_continuous("bits", 0.0, 1e6);
        b.add_eq("energy", [(e, 1.0), (bits, -1e-7)], 0.0);
        b.add_ge("demand", [(bits, 1.0)], 5e5);
        b.set_objective_coefficient(e, 1e4);
        let p = b.build().unwrap();
        let m = RelaxModel::new(&p, true);
        for &d in m.col_scale().iter().chain(std::iter::once(&m.obj_scale())) {
            assert_eq!(d, d.log2().round().exp2());
        }
        for r in &m.rows {
            assert!(r.norm > 0.7 && r.norm < 1.42, "{}", r.norm);
        }
        match run(&p, true, &[0.0, 0.0], &[f64::INFINITY, 1e6]) {
            Relaxation::Optimal { x, obj, .. } => {
                assert!(
                    (x[1] - 5e5).abs() < 1e-3 && (x[0] - 0.05).abs() < 1e-9,
                    "{x:?}"
                );
                assert!((obj - 500.0).abs() < 1e-4, "{obj}");
            }
            r => panic!("{r:?}"),
        }
    }

    #[test]
    fn cone_relaxation() {
        // min -x - y s.t. ||(x, y)|| <= 1 -> x = y = 1/sqrt(2), obj = -sqrt(2)
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", f64::NEG_INFINITY, f64::INFINITY);
        let y = b.add_continuous("y", f64::NEG_INFINITY, f64::INFINITY);
        b.add_soc(
            "disk",
            vec![(vec![(x, 1.0)], 0.0), (vec![(y, 1.0)], 0.0)],
            (vec![], 1.0),
        );
        b.set_objective_coefficient(x, -1.0);
        b.set_objective_coefficient(y, -1.0);
        let p = b.build().unwrap();
        let inf = f64::INFINITY;
        match run(&p, true, &[-inf, -inf], &[inf, inf]) {
            Relaxation::Optimal { obj, bound, x, .. } => {
                assert!((obj + 2f64.sqrt()).abs() < 1e-6, "{obj} {x:?}");
                assert!(bound <= -2f64.sqrt());
            }
            r => panic!("{r:?}"),
        }
    }
}
