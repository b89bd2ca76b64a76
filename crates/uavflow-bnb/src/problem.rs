//! Problem model: variables, ranged linear rows, second-order cones, the linear objective, the
//! validating [`ProblemBuilder`] and the point-feasibility check shared by the whole crate.

use crate::error::ProblemError;

/// Bounds whose magnitude is at least this are treated as infinite (as Clarabel does).
pub const INFINITE_BOUND: f64 = 1e20;

/// Integrality class of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarKind {
    /// 0-1 variable; bounds must lie inside `[0, 1]`.
    Binary,
    /// General integer variable; bounds may be infinite.
    Integer,
    /// Real-valued variable; bounds may be infinite.
    Continuous,
}

impl VarKind {
    /// Whether the variable must take an integer value.
    pub fn is_integral(self) -> bool {
        !matches!(self, VarKind::Continuous)
    }
}

/// Index of a variable in its [`Problem`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId(usize);

impl VarId {
    /// Wraps a raw index (validated when the problem is built).
    pub const fn new(index: usize) -> Self {
        VarId(index)
    }
    /// The raw index, usable into solution vectors.
    pub const fn index(self) -> usize {
        self.0
    }
}

/// Index of a linear row in its [`Problem`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RowId(pub usize);

/// Index of a second-order-cone constraint in its [`Problem`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ConeId(pub usize);

/// A decision variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name used in error messages and reports.
    pub name: String,
    /// Lower bound (`-inf` allowed for integer and continuous variables).
    pub lower: f64,
    /// Upper bound (`+inf` allowed for integer and continuous variables).
    pub upper: f64,
    /// Integrality class.
    pub kind: VarKind,
}

/// A ranged linear row `lower <= sum_j a_j x_j <= upper` (an equality when `lower == upper`).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearRow {
    /// Name used in error messages and reports.
    pub name: String,
    /// Sparse terms, sorted by variable, duplicates merged, zeros dropped.
    pub terms: Vec<(VarId, f64)>,
    /// Lower bound (`-inf` for none).
    pub lower: f64,
    /// Upper bound (`+inf` for none).
    pub upper: f64,
}

impl LinearRow {
    /// Whether the row is an equality.
    pub fn is_equality(&self) -> bool {
        self.lower == self.upper
    }
}

/// One affine expression `a^T x + b` (sparse), a component of a cone.
#[derive(Debug, Clone, PartialEq)]
pub struct AffineExpr {
    /// Sparse terms, sorted by variable, duplicates merged, zeros dropped.
    pub terms: Vec<(VarId, f64)>,
    /// Constant offset.
    pub constant: f64,
}

impl AffineExpr {
    /// Value of the expression at `x`.
    pub fn eval(&self, x: &[f64]) -> f64 {
        self.constant + self.terms.iter().map(|&(v, a)| a * x[v.0]).sum::<f64>()
    }
    /// `sum_j |a_j x_j| + |b|`, the magnitude used for relative tolerances.
    fn magnitude(&self, x: &[f64]) -> f64 {
        self.constant.abs()
            + self
                .terms
                .iter()
                .map(|&(v, a)| (a * x[v.0]).abs())
                .sum::<f64>()
    }
}

/// A second-order-cone constraint `|| A x + b ||_2 <= c^T x + d`, one [`AffineExpr`] per row
/// of `A x + b`.
#[derive(Debug, Clone, PartialEq)]
pub struct SocConstraint {
    /// Name used in error messages and reports.
    pub name: String,
    /// The rows of `A x + b` inside the norm.
    pub norm: Vec<AffineExpr>,
    /// The right-hand side `c^T x + d`.
    pub rhs: AffineExpr,
}

impl SocConstraint {
    /// Largest absolute coefficient in the cone (1 if it has none), the unit of its tolerance.
    pub(crate) fn coef_norm(&self) -> f64 {
        let m = self
            .norm
            .iter()
            .chain(std::iter::once(&self.rhs))
            .flat_map(|e| e.terms.iter().map(|t| t.1.abs()))
            .fold(0.0, f64::max);
        if m > 0.0 {
            m
        } else {
            1.0
        }
    }
}

/// Why a point is not feasible for a [`Problem`] (see [`Problem::check_point`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Violation {
    /// The point has the wrong number of entries.
    #[error("point has {got} entries, problem has {expected} variables")]
    Dimension {
        /// Number of problem variables.
        expected: usize,
        /// Length of the point.
        got: usize,
    },
    /// An entry is NaN or infinite.
    #[error("variable `{var}` has non-finite value {value}")]
    NotFinite {
        /// Variable name.
        var: String,
        /// The value.
        value: f64,
    },
    /// A variable is outside its bounds.
    #[error("variable `{var}` = {value} outside [{lower}, {upper}]")]
    Bound {
        /// Variable name.
        var: String,
        /// The value.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// An integer variable is fractional.
    #[error("integer variable `{var}` = {value} is fractional")]
    Integrality {
        /// Variable name.
        var: String,
        /// The value.
        value: f64,
    },
    /// A linear row is violated.
    #[error("row `{row}`: activity {activity} outside [{lower}, {upper}]")]
    Row {
        /// Row name.
        row: String,
        /// `a^T x`.
        activity: f64,
        /// Row lower bound.
        lower: f64,
        /// Row upper bound.
        upper: f64,
    },
    /// A cone constraint is violated.
    #[error("cone `{cone}`: norm {norm} exceeds right-hand side {rhs}")]
    Cone {
        /// Cone name.
        cone: String,
        /// `||A x + b||`.
        norm: f64,
        /// `c^T x + d`.
        rhs: f64,
    },
}

/// Tolerance on a bound `x <= u` (or `x >= l`): `tol * max(1, |u|)`.
pub(crate) fn bound_tol(tol: f64, bound: f64) -> f64 {
    tol * bound.abs().max(1.0)
}

/// Tolerance on a linear row side: `tol * max(row_norm, |rhs|, sum_j |a_j x_j|)`, i.e. relative to
/// the magnitudes involved, so it is invariant under multiplying the row by a positive constant.
pub(crate) fn row_tol(tol: f64, row_norm: f64, rhs: f64, magnitude: f64) -> f64 {
    tol * row_norm.max(rhs.abs()).max(magnitude)
}

/// A validated mixed-integer linear / second-order-cone program: minimise `c^T x + c0` subject to
/// variable bounds, ranged linear rows and second-order cones. Build it with [`ProblemBuilder`].
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    vars: Vec<Variable>,
    rows: Vec<LinearRow>,
    row_norms: Vec<f64>,
    cones: Vec<SocConstraint>,
    objective: Vec<f64>,
    objective_constant: f64,
}

impl Problem {
    /// Number of variables.
    pub fn num_vars(&self) -> usize {
        self.vars.len()
    }
    /// Number of linear rows.
    pub fn num_rows(&self) -> usize {
        self.rows.len()
    }
    /// Number of second-order-cone constraints.
    pub fn num_cones(&self) -> usize {
        self.cones.len()
    }
    /// The variables, indexed by [`VarId::index`].
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }
    /// The linear rows, indexed by [`RowId`].
    pub fn rows(&self) -> &[LinearRow] {
        &self.rows
    }
    /// The cone constraints, indexed by [`ConeId`].
    pub fn cones(&self) -> &[SocConstraint] {
        &self.cones
    }
    /// Dense objective coefficients `c`.
    pub fn objective(&self) -> &[f64] {
        &self.objective
    }
    /// Objective constant `c0`.
    pub fn objective_constant(&self) -> f64 {
        self.objective_constant
    }
    /// Whether any variable is binary or integer.
    pub fn has_integers(&self) -> bool {
        self.vars.iter().any(|v| v.kind.is_integral())
    }
    /// Objective value `c^T x + c0` at `x` (which must have `num_vars` entries).
    pub fn objective_value(&self, x: &[f64]) -> f64 {
        self.objective_constant
            + self
                .objective
                .iter()
                .zip(x)
                .map(|(c, v)| c * v)
                .sum::<f64>()
    }

    /// Checks `x` against bounds, integrality, rows and cones.
    ///
    /// Tolerances (`feas_tol`, `int_tol`):
    /// * bounds: `l - feas_tol*max(1,|l|) <= x <= u + feas_tol*max(1,|u|)`;
    /// * integrality: `|x - round(x)| <= int_tol`;
    /// * rows: violation `<= feas_tol * max(max_j |a_j|, |rhs|, sum_j |a_j x_j|)`;
    /// * cones: `||Ax+b|| - (c^T x + d) <= feas_tol * max(max|coef|, ||Ax+b||, sum |terms of c^T x + d|)`.
    pub fn check_point(&self, x: &[f64], feas_tol: f64, int_tol: f64) -> Result<(), Violation> {
        if x.len() != self.vars.len() {
            return Err(Violation::Dimension {
                expected: self.vars.len(),
                got: x.len(),
            });
        }
        for (v, &xj) in self.vars.iter().zip(x) {
            if !xj.is_finite() {
                return Err(Violation::NotFinite {
                    var: v.name.clone(),
                    value: xj,
                });
            }
            if xj < v.lower - bound_tol(feas_tol, v.lower)
                || xj > v.upper + bound_tol(feas_tol, v.upper)
            {
                return Err(Violation::Bound {
                    var: v.name.clone(),
                    value: xj,
                    lower: v.lower,
                    upper: v.upper,
                });
            }
            if v.kind.is_integral() && (xj - xj.round()).abs() > int_tol {
                return Err(Violation::Integrality {
                    var: v.name.clone(),
                    value: xj,
                });
            }
        }
        for (r, &norm) in self.rows.iter().zip(&self.row_norms) {
            let (mut act, mut mag) = (0.0, 0.0);
            for &(v, a) in &r.terms {
                act += a * x[v.0];
                mag += (a * x[v.0]).abs();
            }
            let bad_hi = act - r.upper > row_tol(feas_tol, norm, r.upper, mag);
            let bad_lo = r.lower - act > row_tol(feas_tol, norm, r.lower, mag);
            if bad_hi || bad_lo {
                return Err(Violation::Row {
                    row: r.name.clone(),
                    activity: act,
                    lower: r.lower,
                    upper: r.upper,
                });
            }
        }
        for k in &self.cones {
            let norm = k.norm.iter().map(|e| e.eval(x).powi(2)).sum::<f64>().sqrt();
            let rhs = k.rhs.eval(x);
            let scale = k.coef_norm().max(norm).max(k.rhs.magnitude(x));
            if norm - rhs > feas_tol * scale {
                return Err(Violation::Cone {
                    cone: k.name.clone(),
                    norm,
                    rhs,
                });
            }
        }
        Ok(())
    }
}

/// Incremental, validating constructor of a [`Problem`]. Adding never fails; [`Self::build`]
/// reports the first modelling error, naming the variable, row or cone.
#[derive(Debug, Clone, Default)]
pub struct ProblemBuilder {
    vars: Vec<Variable>,
    rows: Vec<LinearRow>,
    cones: Vec<SocConstraint>,
    objective: Vec<(VarId, f64)>,
    objective_constant: f64,
}

impl ProblemBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a variable; infinite bounds are allowed except for binaries.
    pub fn add_var(
        &mut self,
        name: impl Into<String>,
        kind: VarKind,
        lower: f64,
        upper: f64,
    ) -> VarId {
        self.vars.push(Variable {
            name: name.into(),
            lower,
            upper,
            kind,
        });
        VarId(self.vars.len() - 1)
    }
    /// Adds a binary variable with bounds `[0, 1]`.
    pub fn add_binary(&mut self, name: impl Into<String>) -> VarId {
        self.add_var(name, VarKind::Binary, 0.0, 1.0)
    }
    /// Adds a general integer variable.
    pub fn add_integer(&mut self, name: impl Into<String>, lower: f64, upper: f64) -> VarId {
        self.add_var(name, VarKind::Integer, lower, upper)
    }
    /// Adds a continuous variable.
    pub fn add_continuous(&mut self, name: impl Into<String>, lower: f64, upper: f64) -> VarId {
        self.add_var(name, VarKind::Continuous, lower, upper)
    }

    /// Sets the objective coefficient of `var` (replacing earlier terms of that variable).
    pub fn set_objective_coefficient(&mut self, var: VarId, coef: f64) {
        self.objective.retain(|t| t.0 != var);
        self.objective.push((var, coef));
    }
    /// Adds `coef * var` to the objective (accumulating).
    pub fn add_objective_term(&mut self, var: VarId, coef: f64) {
        self.objective.push((var, coef));
    }
    /// Sets the objective constant.
    pub fn set_objective_constant(&mut self, constant: f64) {
        self.objective_constant = constant;
    }

    /// Adds the ranged row `lower <= terms <= upper` (use `±inf` for a missing side).
    pub fn add_row(
        &mut self,
        name: impl Into<String>,
        terms: impl IntoIterator<Item = (VarId, f64)>,
        lower: f64,
        upper: f64,
    ) -> RowId {
        self.rows.push(LinearRow {
            name: name.into(),
            terms: terms.into_iter().collect(),
            lower,
            upper,
        });
        RowId(self.rows.len() - 1)
    }
    /// Adds `terms <= rhs`.
    pub fn add_le(
        &mut self,
        name: impl Into<String>,
        terms: impl IntoIterator<Item = (VarId, f64)>,
        rhs: f64,
    ) -> RowId {
        self.add_row(name, terms, f64::NEG_INFINITY, rhs)
    }
    /// Adds `terms >= rhs`.
    pub fn add_ge(
        &mut self,
        name: impl Into<String>,
        terms: impl IntoIterator<Item = (VarId, f64)>,
        rhs: f64,
    ) -> RowId {
        self.add_row(name, terms, rhs, f64::INFINITY)
    }
    /// Adds `terms == rhs`.
    pub fn add_eq(
        &mut self,
        name: impl Into<String>,
        terms: impl IntoIterator<Item = (VarId, f64)>,
        rhs: f64,
    ) -> RowId {
        self.add_row(name, terms, rhs, rhs)
    }

    /// Adds `|| (a_i^T x + b_i)_i ||_2 <= c^T x + d`; `norm` lists `(a_i, b_i)`, `rhs` is `(c, d)`.
    pub fn add_soc(
        &mut self,
        name: impl Into<String>,
        norm: Vec<(Vec<(VarId, f64)>, f64)>,
        rhs: (Vec<(VarId, f64)>, f64),
    ) -> ConeId {
        self.cones.push(SocConstraint {
            name: name.into(),
            norm: norm
                .into_iter()
                .map(|(terms, constant)| AffineExpr { terms, constant })
                .collect(),
            rhs: AffineExpr {
                terms: rhs.0,
                constant: rhs.1,
            },
        });
        ConeId(self.cones.len() - 1)
    }

    /// Number of variables added so far.
    pub fn num_vars(&self) -> usize {
        self.vars.len()
    }

    /// Validates and freezes the problem: merges duplicate terms, drops zero coefficients,
    /// maps `|bound| >= 1e20` to infinity and rounds integer bounds inward.
    pub fn build(self) -> Result<Problem, ProblemError> {
        let ProblemBuilder {
            mut vars,
            mut rows,
            mut cones,
            objective,
            objective_constant,
        } = self;
        for v in &mut vars {
            normalize_var(v)?;
        }
        let n = vars.len();
        let mut obj = vec![0.0; n];
        for &(id, c) in &objective {
            check_term(&vars, "objective", id, c)?;
            obj[id.0] += c;
        }
        if let Some(j) = obj.iter().position(|c| !c.is_finite()) {
            return Err(ProblemError::NonFiniteCoefficient {
                context: "objective".into(),
                var: vars[j].name.clone(),
                value: obj[j],
            });
        }
        if !objective_constant.is_finite() {
            return Err(ProblemError::NonFiniteConstant {
                context: "objective".into(),
                value: objective_constant,
            });
        }
        for r in &mut rows {
            let context = format!("row `{}`", r.name);
            r.terms = normalize_terms(&vars, &context, &r.terms)?;
            let (lo, hi) = (infinite_cut(r.lower), infinite_cut(r.upper));
            if lo.is_nan()
                || hi.is_nan()
                || lo > hi
                || lo == f64::INFINITY
                || hi == f64::NEG_INFINITY
            {
                return Err(ProblemError::InvalidRowBounds {
                    row: r.name.clone(),
                    lower: r.lower,
                    upper: r.upper,
                });
            }
            r.lower = lo;
            r.upper = hi;
        }
        for k in &mut cones {
            let context = format!("cone `{}`", k.name);
            for e in k.norm.iter_mut().chain(std::iter::once(&mut k.rhs)) {
                e.terms = normalize_terms(&vars, &context, &e.terms)?;
                if !e.constant.is_finite() {
                    return Err(ProblemError::NonFiniteConstant {
                        context: context.clone(),
                        value: e.constant,
                    });
                }
            }
        }
        let row_norms = rows
            .iter()
            .map(|r| {
                let m = r.terms.iter().map(|t| t.1.abs()).fold(0.0, f64::max);
                if m > 0.0 {
                    m
                } else {
                    1.0
                }
            })
            .collect();
        Ok(Problem {
            vars,
            rows,
            row_norms,
            cones,
            objective: obj,
            objective_constant,
        })
    }
}

fn infinite_cut(v: f64) -> f64 {
    if v >= INFINITE_BOUND {
        f64::INFINITY
    } else if v <= -INFINITE_BOUND {
        f64::NEG_INFINITY
    } else {
        v
    }
}

fn normalize_var(v: &mut Variable) -> Result<(), ProblemError> {
    let (lo, hi) = (infinite_cut(v.lower), infinite_cut(v.upper));
    if lo.is_nan() || hi.is_nan() || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
        return Err(ProblemError::InvalidBound {
            var: v.name.clone(),
            lower: v.lower,
            upper: v.upper,
        });
    }
    if lo > hi {
        return Err(ProblemError::LowerAboveUpper {
            var: v.name.clone(),
            lower: v.lower,
            upper: v.upper,
        });
    }
    if v.kind == VarKind::Binary && (lo < 0.0 || hi > 1.0) {
        return Err(ProblemError::BinaryBoundsOutsideUnit {
            var: v.name.clone(),
            lower: v.lower,
            upper: v.upper,
        });
    }
    let (lo, hi) = if v.kind.is_integral() {
        (lo.ceil(), hi.floor())
    } else {
        (lo, hi)
    };
    if lo > hi {
        return Err(ProblemError::EmptyIntegerDomain {
            var: v.name.clone(),
            lower: v.lower,
            upper: v.upper,
        });
    }
    v.lower = lo;
    v.upper = hi;
    Ok(())
}

fn check_term(vars: &[Variable], context: &str, id: VarId, c: f64) -> Result<(), ProblemError> {
    if id.0 >= vars.len() {
        return Err(ProblemError::UnknownVariable {
            context: context.into(),
            index: id.0,
            num_vars: vars.len(),
        });
    }
    if !c.is_finite() {
        return Err(ProblemError::NonFiniteCoefficient {
            context: context.into(),
            var: vars[id.0].name.clone(),
            value: c,
        });
    }
    Ok(())
}

fn normalize_terms(
    vars: &[Variable],
    context: &str,
    terms: &[(VarId, f64)],
) -> Result<Vec<(VarId, f64)>, ProblemError> {
    for &(id, c) in terms {
        check_term(vars, context, id, c)?;
    }
    let mut t = terms.to_vec();
    t.sort_by_key(|a| a.0);
    let mut out: Vec<(VarId, f64)> = Vec::with_capacity(t.len());
    for (id, c) in t {
        match out.last_mut() {
            Some(last) if last.0 == id => last.1 += c,
            _ => out.push((id, c)),
        }
    }
    if let Some(&(id, c)) = out.iter().find(|t| !t.1.is_finite()) {
        return Err(ProblemError::NonFiniteCoefficient {
            context: context.into(),
            var: vars[id.0].name.clone(),
            value: c,
        });
    }
    out.retain(|t| t.1 != 0.0);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_coefficient_names_row_and_var() {
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("flow", 0.0, 1.0);
        b.add_le("cap", [(x, f64::NAN)], 1.0);
        let e = b.build().unwrap_err();
        assert!(
            matches!(&e, ProblemError::NonFiniteCoefficient { context, var, .. }
            if context == "row `cap`" && var == "flow")
        );
        assert!(e.to_string().contains("flow"));
    }

    #[test]
    fn lower_above_upper() {
        let mut b = ProblemBuilder::new();
        b.add_continuous("e", 2.0, 1.0);
        assert!(matches!(b.build(), Err(ProblemError::LowerAboveUpper { var, .. }) if var == "e"));
    }

    #[test]
    fn binary_outside_unit() {
        let mut b = ProblemBuilder::new();
        b.add_var("link", VarKind::Binary, 0.0, 2.0);
        assert!(
            matches!(b.build(), Err(ProblemError::BinaryBoundsOutsideUnit { var, .. }) if var == "link")
        );
    }

    #[test]
    fn unknown_variable_in_cone_and_objective() {
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 0.0, 1.0);
        b.add_soc(
            "range",
            vec![(vec![(VarId::new(7), 1.0)], 0.0)],
            (vec![(x, 1.0)], 0.0),
        );
        assert!(
            matches!(b.build(), Err(ProblemError::UnknownVariable { context, index: 7, .. })
            if context == "cone `range`")
        );
        let mut b = ProblemBuilder::new();
        b.add_objective_term(VarId::new(0), 1.0);
        assert!(
            matches!(b.build(), Err(ProblemError::UnknownVariable { context, .. }) if context == "objective")
        );
    }

    #[test]
    fn bad_row_bounds_and_empty_integer_domain() {
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 0.0, 1.0);
        b.add_row("r", [(x, 1.0)], 2.0, 1.0);
        assert!(matches!(b.build(), Err(ProblemError::InvalidRowBounds { row, .. }) if row == "r"));
        let mut b = ProblemBuilder::new();
        b.add_integer("k", 0.2, 0.8);
        assert!(
            matches!(b.build(), Err(ProblemError::EmptyIntegerDomain { var, .. }) if var == "k")
        );
        let mut b = ProblemBuilder::new();
        b.add_continuous("z", f64::INFINITY, f64::INFINITY);
        assert!(matches!(b.build(), Err(ProblemError::InvalidBound { var, .. }) if var == "z"));
    }

    #[test]
    fn terms_are_merged_sorted_and_bounds_normalised() {
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", -1e30, 1e25);
        let k = b.add_integer("k", -2.5, 3.7);
        b.add_row("r", [(k, 1.0), (x, 2.0), (k, -1.0), (x, 1.0)], 0.0, 1.0);
        let p = b.build().unwrap();
        assert_eq!(p.rows()[0].terms, vec![(x, 3.0)]);
        assert_eq!(p.variables()[0].lower, f64::NEG_INFINITY);
        assert_eq!(p.variables()[0].upper, f64::INFINITY);
        assert_eq!(
            (p.variables()[1].lower, p.variables()[1].upper),
            (-2.0, 3.0)
        );
    }

    #[test]
    fn check_point_reports_each_violation_kind() {
        let mut b = ProblemBuilder::new();
        let x = b.add_continuous("x", 0.0, 10.0);
        let y = b.add_integer("y", 0.0, 5.0);
        b.add_le("sum", [(x, 1.0), (y, 1.0)], 6.0);
        b.add_soc("disk", vec![(vec![(x, 1.0)], -1.0)], (vec![], 2.0));
        let p = b.build().unwrap();
        assert!(p.check_point(&[1.0, 2.0], 1e-6, 1e-6).is_ok());
        assert!(matches!(
            p.check_point(&[1.0], 1e-6, 1e-6),
            Err(Violation::Dimension { .. })
        ));
        assert!(matches!(
            p.check_point(&[-1.0, 2.0], 1e-6, 1e-6),
            Err(Violation::Bound { .. })
        ));
        assert!(matches!(
            p.check_point(&[1.0, 2.5], 1e-6, 1e-6),
            Err(Violation::Integrality { .. })
        ));
        assert!(matches!(
            p.check_point(&[2.5, 4.0], 1e-6, 1e-6),
            Err(Violation::Row { .. })
        ));
        assert!(matches!(
            p.check_point(&[3.5, 0.0], 1e-6, 1e-6),
            Err(Violation::Cone { .. })
        ));
        assert!(matches!(
            p.check_point(&[f64::NAN, 0.0], 1e-6, 1e-6),
            Err(Violation::NotFinite { .. })
        ));
    }
}
