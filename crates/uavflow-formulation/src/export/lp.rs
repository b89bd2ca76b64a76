//! CPLEX LP writer.

use std::io::{self, Write};

use super::{num, OBJ_CONSTANT};
use crate::milp::{Milp, VarId, VarKind};

/// Terms per line, to stay far below the line-length limits of LP readers.
const TERMS_PER_LINE: usize = 6;

fn write_terms(out: &mut impl Write, milp: &Milp, terms: &[(VarId, f64)]) -> io::Result<()> {
    if terms.is_empty() {
        // An empty left side: write 0 times the constant carrier, which every reader accepts.
        return write!(out, " 0 {OBJ_CONSTANT}");
    }
    for (k, &(v, c)) in terms.iter().enumerate() {
        if k > 0 && k % TERMS_PER_LINE == 0 {
            write!(out, "\n   ")?;
        }
        let sign = if c < 0.0 { '-' } else { '+' };
        write!(out, " {sign} {} {}", num(c.abs()), milp.vars()[v.0].name)?;
    }
    Ok(())
}

/// Writes `milp` as a CPLEX LP file; a ranged row becomes two rows `NAME_lo` and `NAME_hi`.
pub fn write_lp(milp: &Milp, name: &str, out: &mut impl Write) -> io::Result<()> {
    writeln!(out, "\\ {name}: uavflow interval MILP, energy in J")?;
    writeln!(out, "Minimize")?;
    write!(out, " obj:")?;
    let mut objective: Vec<(VarId, f64)> = milp
        .vars()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.cost != 0.0)
        .map(|(k, v)| (VarId(k), v.cost))
        .collect();
    if objective.is_empty() {
        objective.push((VarId(0), 0.0));
    }
    write_terms(out, milp, &objective)?;
    writeln!(out, " + {} {OBJ_CONSTANT}", num(milp.objective_constant()))?;
    writeln!(out, "Subject To")?;
    for r in milp.rows() {
        let (lo, up) = (r.lower, r.upper);
        let mut row = |suffix: &str, op: &str, rhs: f64| -> io::Result<()> {
            write!(out, " {}{suffix}:", r.name)?;
            write_terms(out, milp, &r.terms)?;
            writeln!(out, " {op} {}", num(rhs))
        };
        match (lo.is_finite(), up.is_finite()) {
            (true, true) if lo == up => row("", "=", lo)?,
            (true, true) => {
                row("_lo", ">=", lo)?;
                row("_hi", "<=", up)?;
            }
            (false, true) => row("", "<=", up)?,
            (true, false) => row("", ">=", lo)?,
            (false, false) => {}
        }
    }
    writeln!(out, "Bounds")?;
    for var in milp.vars() {
        let (lo, up) = (var.lower, var.upper);
        if lo == up {
            writeln!(out, " {} = {}", var.name, num(lo))?;
            continue;
        }
        match (lo.is_finite(), up.is_finite()) {
            (false, false) => writeln!(out, " {} free", var.name)?,
            (false, true) => writeln!(out, " -inf <= {} <= {}", var.name, num(up))?,
            (true, false) => writeln!(out, " {} >= {}", var.name, num(lo))?,
            (true, true) => writeln!(out, " {} <= {} <= {}", num(lo), var.name, num(up))?,
        }
    }
    writeln!(out, " {OBJ_CONSTANT} = 1")?;
    let binaries: Vec<&str> = milp
        .vars()
        .iter()
        .filter(|v| v.kind == VarKind::Binary)
        .map(|v| v.name.as_str())
        .collect();
    if !binaries.is_empty() {
        writeln!(out, "Binaries")?;
        for chunk in binaries.chunks(TERMS_PER_LINE) {
            writeln!(out, " {}", chunk.join(" "))?;
        }
    }
    writeln!(out, "End")?;
    Ok(())
}
