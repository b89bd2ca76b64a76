//! Free-format MPS writer.

use std::io::{self, Write};

use super::{num, OBJ_CONSTANT};
use crate::milp::{Milp, VarKind};

/// Writes `milp` as free MPS named `name`: ranged rows become `RANGES`, binaries are marked
/// integer with `BV` bounds.
pub fn write_mps(milp: &Milp, name: &str, out: &mut impl Write) -> io::Result<()> {
    let rows: Vec<_> = milp
        .rows()
        .iter()
        .filter(|r| r.lower.is_finite() || r.upper.is_finite())
        .collect();
    writeln!(out, "NAME {name}")?;
    writeln!(out, "ROWS")?;
    writeln!(out, " N obj")?;
    for r in &rows {
        let kind = match (r.lower.is_finite(), r.upper.is_finite()) {
            (true, true) if r.lower == r.upper => 'E',
            (_, true) => 'L',
            _ => 'G',
        };
        writeln!(out, " {kind} {}", r.name)?;
    }
    // Column-major coefficients, built in one pass over the rows.
    let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); milp.vars().len()];
    for (k, r) in rows.iter().enumerate() {
        for &(v, c) in &r.terms {
            cols[v.0].push((k, c));
        }
    }
    writeln!(out, "COLUMNS")?;
    let mut in_int = false;
    for (v, var) in milp.vars().iter().enumerate() {
        let int = var.kind == VarKind::Binary;
        if int != in_int {
            let tag = if int { "INTORG" } else { "INTEND" };
            writeln!(out, "    MARKER 'MARKER' '{tag}'")?;
            in_int = int;
        }
        if var.cost != 0.0 || cols[v].is_empty() {
            writeln!(out, "    {} obj {}", var.name, num(var.cost))?;
        }
        for &(k, c) in &cols[v] {
            writeln!(out, "    {} {} {}", var.name, rows[k].name, num(c))?;
        }
    }
    if in_int {
        writeln!(out, "    MARKER 'MARKER' 'INTEND'")?;
    }
    writeln!(
        out,
        "    {OBJ_CONSTANT} obj {}",
        num(milp.objective_constant())
    )?;
    writeln!(out, "RHS")?;
    for r in &rows {
        let rhs = if r.upper.is_finite() {
            r.upper
        } else {
            r.lower
        };
        if rhs != 0.0 {
            writeln!(out, "    RHS {} {}", r.name, num(rhs))?;
        }
    }
    let ranged: Vec<_> = rows
        .iter()
        .filter(|r| r.lower.is_finite() && r.upper.is_finite() && r.lower != r.upper)
        .collect();
    if !ranged.is_empty() {
        writeln!(out, "RANGES")?;
        for r in ranged {
            writeln!(out, "    RNG {} {}", r.name, num(r.upper - r.lower))?;
        }
    }
    writeln!(out, "BOUNDS")?;
    for var in milp.vars() {
        let (lo, up) = (var.lower, var.upper);
        if var.kind == VarKind::Binary && lo == 0.0 && up == 1.0 {
            writeln!(out, " BV BND {}", var.name)?;
            continue;
        }
        if lo == up {
            writeln!(out, " FX BND {} {}", var.name, num(lo))?;
            continue;
        }
        match (lo.is_finite(), up.is_finite()) {
            (false, false) => writeln!(out, " FR BND {}", var.name)?,
            (false, true) => {
                writeln!(out, " MI BND {}", var.name)?;
                writeln!(out, " UP BND {} {}", var.name, num(up))?;
            }
            (true, _) => {
                if lo != 0.0 || var.kind == VarKind::Binary {
                    writeln!(out, " LO BND {} {}", var.name, num(lo))?;
                }
                if up.is_finite() {
                    writeln!(out, " UP BND {} {}", var.name, num(up))?;
                }
            }
        }
    }
    writeln!(out, " FX BND {OBJ_CONSTANT} 1")?;
    writeln!(out, "ENDATA")?;
    Ok(())
}
