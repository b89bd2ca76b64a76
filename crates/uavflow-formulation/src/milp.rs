//! A solver-independent mixed-integer linear program: named variables with bounds, named ranged
//! rows, a linear objective. The formulation builds one; backends and exporters read it.

/// Index of a variable in a [`Milp`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId(pub usize);

/// Whether a variable is binary or continuous.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    /// Takes the value 0 or 1.
    Binary,
    /// Takes any value within its bounds.
    Continuous,
}

/// One variable: name, kind, bounds and objective coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    /// Name, unique in the program, built from the paper's symbol (for example `c_u0_base_z1`).
    pub name: String,
    /// Binary or continuous.
    pub kind: VarKind,
    /// Lower bound (may be `-inf` for continuous variables).
    pub lower: f64,
    /// Upper bound (may be `+inf` for continuous variables).
    pub upper: f64,
    /// Objective coefficient (J per unit of the variable).
    pub cost: f64,
}

/// One ranged row `lower <= sum(coef * var) <= upper`; equalities have `lower == upper`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Name, unique in the program, starting with the paper's label (for example `bw_u2`).
    pub name: String,
    /// Sparse coefficients, each variable at most once.
    pub terms: Vec<(VarId, f64)>,
    /// Lower bound (`-inf` for none).
    pub lower: f64,
    /// Upper bound (`+inf` for none).
    pub upper: f64,
}

/// A mixed-integer linear program, minimised.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Milp {
    vars: Vec<Var>,
    rows: Vec<Row>,
    objective_constant: f64,
}

impl Milp {
    /// Adds a variable and returns its index.
    pub fn add_var(
        &mut self,
        name: String,
        kind: VarKind,
        lower: f64,
        upper: f64,
        cost: f64,
    ) -> VarId {
        self.vars.push(Var {
            name,
            kind,
            lower,
            upper,
            cost,
        });
        VarId(self.vars.len() - 1)
    }

    /// Adds `lower <= terms <= upper`; terms on one variable are merged, zeros dropped.
    pub fn add_row(&mut self, name: String, mut terms: Vec<(VarId, f64)>, lower: f64, upper: f64) {
        terms.sort_by_key(|t| t.0);
        let mut merged: Vec<(VarId, f64)> = Vec::with_capacity(terms.len());
        for (v, c) in terms {
            match merged.last_mut() {
                Some(last) if last.0 == v => last.1 += c,
                _ => merged.push((v, c)),
            }
        }
        merged.retain(|t| t.1 != 0.0);
        self.rows.push(Row {
            name,
            terms: merged,
            lower,
            upper,
        });
    }

    /// Adds `terms <= upper`.
    pub fn add_le(&mut self, name: String, terms: Vec<(VarId, f64)>, upper: f64) {
        self.add_row(name, terms, f64::NEG_INFINITY, upper);
    }

    /// Adds `terms >= lower`.
    pub fn add_ge(&mut self, name: String, terms: Vec<(VarId, f64)>, lower: f64) {
        self.add_row(name, terms, lower, f64::INFINITY);
    }

    /// Adds `terms == value`.
    pub fn add_eq(&mut self, name: String, terms: Vec<(VarId, f64)>, value: f64) {
        self.add_row(name, terms, value, value);
    }

    /// Adds `value` to the objective's constant term, J.
    pub fn add_objective_constant(&mut self, value: f64) {
        self.objective_constant += value;
    }

    /// The variables, indexed by [`VarId`].
    pub fn vars(&self) -> &[Var] {
        &self.vars
    }

    /// The rows.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// Constant term of the objective, J.
    pub fn objective_constant(&self) -> f64 {
        self.objective_constant
    }

    /// Objective value c^T x + constant at `x`, J.
    pub fn objective(&self, x: &[f64]) -> f64 {
        self.objective_constant
            + self
                .vars
                .iter()
                .zip(x)
                .map(|(v, &xv)| v.cost * xv)
                .sum::<f64>()
    }

    /// Names of the bounds and rows that `x` violates by more than `tol` (absolute), and of
    /// binaries further than `tol` from 0 or 1; empty when `x` is feasible.
    pub fn violations(&self, x: &[f64], tol: f64) -> Vec<String> {
        let mut out = Vec::new();
        for (v, &xv) in self.vars.iter().zip(x) {
            if xv < v.lower - tol || xv > v.upper + tol {
                out.push(format!("bound of {} ({xv})", v.name));
            }
            if v.kind == VarKind::Binary && (xv - xv.round()).abs() > tol {
                out.push(format!("integrality of {} ({xv})", v.name));
            }
        }
        for r in &self.rows {
            let a: f64 = r.terms.iter().map(|&(v, c)| c * x[v.0]).sum();
            if a < r.lower - tol || a > r.upper + tol {
                out.push(format!(
                    "row {} ({a} not in [{}, {}])",
                    r.name, r.lower, r.upper
                ));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_merge_repeated_terms_and_drop_zeros() {
        let mut m = Milp::default();
        let x = m.add_var("x".into(), VarKind::Continuous, 0.0, 1.0, 1.0);
        let y = m.add_var("y".into(), VarKind::Binary, 0.0, 1.0, 0.0);
        m.add_le(
            "r".into(),
            vec![(y, 1.0), (x, 2.0), (x, -1.0), (y, -1.0)],
            1.0,
        );
        assert_eq!(m.rows()[0].terms, vec![(x, 1.0)]);
        assert!(m.violations(&[0.5, 1.0], 1e-9).is_empty());
        assert_eq!(m.violations(&[1.5, 0.5], 1e-9).len(), 3);
    }
}
