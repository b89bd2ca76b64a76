//! The restricted master LP of the coupled search's column generation: a convex combination of
//! known forests per type within the shared per-UAV limits, solved by a dense simplex whose
//! duals price the next DP runs.
//!
//! The LP is small (one row per type, per UAV limit and per split over several types; a few
//! dozen columns), so a dense tableau is solved from scratch each time. Its answer only steers
//! the prices: every bound the search uses is recomputed from exact DP optima at those prices,
//! so an inexact LP weakens a bound but never makes it invalid.

/// One column: a forest of type `z` with its energy and its use of every resource row.
#[derive(Debug, Clone)]
pub(super) struct Column {
    /// The data type.
    pub z: usize,
    /// Energy of the forest, J.
    pub cost: f64,
    /// Use of each resource row (bit or J, in the rows' order).
    pub usage: Vec<f64>,
}

/// The LP's answer: column weights (a type's weights sum to less than 1 when its artificial
/// column carries the rest) and the prices of the rows.
#[derive(Debug, Clone, Default)]
pub(super) struct MasterSolution {
    /// Weight of each column (sums to 1 per type when no type falls back to its artificial).
    pub x: Vec<f64>,
    /// Price of each resource row, J per unit (at least 0).
    pub price: Vec<f64>,
}

/// Reduced costs below this (relative to the largest cost) count as negative.
const TOL: f64 = 1e-10;

/// Most pivots of one solve.
const MAX_PIVOTS: usize = 20_000;

/// Consecutive degenerate pivots after which the entering column is chosen by Bland's rule.
const DEGENERATE_SWITCH: usize = 50;

/// Solves min sum c_k x_k s.t. sum_{k of type z} x_k = 1 for every z < `types`,
/// sum_k usage_k[r] x_k <= `limits[r]` for every row r, x >= 0. Every type also has an
/// artificial column of cost `big_m` (no resource use), so the LP is always feasible when
/// every limit is at least 0. Returns `None` when a limit is negative (the rows cannot hold)
/// or the simplex fails to converge.
pub(super) fn solve(
    types: usize,
    limits: &[f64],
    columns: &[Column],
    big_m: f64,
) -> Option<MasterSolution> {
    if limits.iter().any(|&b| b < 0.0 || !b.is_finite()) {
        return None;
    }
    let nres = limits.len();
    let ncols = columns.len();
    let rows = types + nres;
    let width = ncols + nres + types + 1;
    let rhs = width - 1;
    // Rows scaled to right-hand side 1 (or by their largest coefficient when the limit is 0).
    let scale: Vec<f64> = (0..nres)
        .map(|r| {
            let big = columns
                .iter()
                .map(|c| c.usage[r].abs())
                .fold(limits[r], f64::max);
            if limits[r] > 0.0 {
                1.0 / limits[r]
            } else if big > 0.0 {
                1.0 / big
            } else {
                1.0
            }
        })
        .collect();
    let mut t = vec![0.0; rows * width];
    for (k, c) in columns.iter().enumerate() {
        t[c.z * width + k] = 1.0;
        for r in 0..nres {
            t[(types + r) * width + k] = c.usage[r] * scale[r];
        }
    }
    for r in 0..nres {
        t[(types + r) * width + ncols + r] = 1.0;
        t[(types + r) * width + rhs] = limits[r] * scale[r];
    }
    for z in 0..types {
        t[z * width + ncols + nres + z] = 1.0;
        t[z * width + rhs] = 1.0;
    }
    let cost = |j: usize| -> f64 {
        if j < ncols {
            columns[j].cost
        } else if j < ncols + nres {
            0.0
        } else {
            big_m
        }
    };
    let mut basis: Vec<usize> = (0..types)
        .map(|z| ncols + nres + z)
        .chain((0..nres).map(|r| ncols + r))
        .collect();
    // Reduced costs d_j = c_j - c_B B^-1 A_j; the basis starts as the identity.
    let mut d: Vec<f64> = (0..width - 1).map(cost).collect();
    for z in 0..types {
        for j in 0..width - 1 {
            d[j] -= big_m * t[z * width + j];
        }
    }
    let scale_cost = columns.iter().map(|c| c.cost.abs()).fold(1e-12, f64::max);
    let tol = TOL * scale_cost.max(big_m);
    let mut degenerate = 0;
    for _ in 0..MAX_PIVOTS {
        let bland = degenerate >= DEGENERATE_SWITCH;
        let mut enter = None;
        let mut best = -tol;
        for (j, &dj) in d.iter().enumerate() {
            if dj < best {
                enter = Some(j);
                if bland {
                    break;
                }
                best = dj;
            }
        }
        let Some(e) = enter else {
            return Some(answer(nres, ncols, width, &t, &basis, &d, &scale));
        };
        let mut leave = None;
        let mut ratio = f64::INFINITY;
        for i in 0..rows {
            let a = t[i * width + e];
            if a > 1e-12 {
                let q = t[i * width + rhs] / a;
                let better = q < ratio - 1e-15
                    || (q <= ratio + 1e-15 && leave.is_some_and(|l: usize| basis[i] < basis[l]));
                if better {
                    ratio = q;
                    leave = Some(i);
                }
            }
        }
        // Every column has a 1 in its type's row, so the LP is bounded.
        let l = leave?;
        degenerate = if ratio <= 1e-15 { degenerate + 1 } else { 0 };
        pivot(&mut t, width, l, e);
        let f = d[e];
        for (j, dj) in d.iter_mut().enumerate() {
            *dj -= f * t[l * width + j];
        }
        basis[l] = e;
    }
    None
}

/// Pivots the tableau on (row `l`, column `e`).
fn pivot(t: &mut [f64], width: usize, l: usize, e: usize) {
    let p = t[l * width + e];
    for v in &mut t[l * width..(l + 1) * width] {
        *v /= p;
    }
    let (before, rest) = t.split_at_mut(l * width);
    let (row_l, after) = rest.split_at_mut(width);
    for row in before
        .chunks_exact_mut(width)
        .chain(after.chunks_exact_mut(width))
    {
        let f = row[e];
        if f != 0.0 {
            for (v, &w) in row.iter_mut().zip(row_l.iter()) {
                *v -= f * w;
            }
        }
    }
}

/// Reads weights and prices off an optimal tableau.
#[allow(clippy::too_many_arguments)]
fn answer(
    nres: usize,
    ncols: usize,
    width: usize,
    t: &[f64],
    basis: &[usize],
    d: &[f64],
    scale: &[f64],
) -> MasterSolution {
    let rhs = width - 1;
    let mut x = vec![0.0; ncols];
    for (i, &b) in basis.iter().enumerate() {
        if b < ncols {
            x[b] = t[i * width + rhs].max(0.0);
        }
    }
    // The reduced cost of row r's slack is -y_r of the scaled row; the row's price is
    // -y_r * scale_r, at least 0 at an optimum.
    let price = (0..nres)
        .map(|r| (d[ncols + r] * scale[r]).max(0.0))
        .collect();
    MasterSolution { x, price }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn col(z: usize, cost: f64, usage: &[f64]) -> Column {
        Column {
            z,
            cost,
            usage: usage.to_vec(),
        }
    }

    #[test]
    fn the_cheapest_fitting_mix_and_its_price() {
        // One type, one row with limit 1: column A costs 1 and uses 2, column B costs 3 and
        // uses 0. The LP mixes them: x_A = 1/2, x_B = 1/2, cost 2. Dual: moving one unit of
        // limit shifts x_A by 1/2 and the cost by (1 - 3)/2 = -1, so the row's price is 1.
        let cols = [col(0, 1.0, &[2.0]), col(0, 3.0, &[0.0])];
        let s = solve(1, &[1.0], &cols, 1e3).unwrap();
        assert!((s.x[0] - 0.5).abs() < 1e-12 && (s.x[1] - 0.5).abs() < 1e-12);
        assert!((s.price[0] - 1.0).abs() < 1e-12, "{:?}", s.price);
    }

    #[test]
    fn two_types_share_a_row() {
        // Types 0 and 1, one shared row with limit 2.5. Type 0: cost 1 using 2 (a1), or cost 2
        // using 1 (a2). Type 1: cost 1 using 2 (b1), or cost 4 using 0 (b2). With a2 = 1 - a1,
        // b2 = 1 - b1 the cost is 6 - a1 - 3 b1 under a1 + 2 b1 <= 1.5: b1 saves 1.5 J per unit
        // of the row, a1 only 1 J, so a1 = 0, b1 = 0.75: cost 3.75, and one more unit of limit
        // saves 1.5 J (b1 grows by 1/2), so the price is 1.5 J per unit.
        let cols = [
            col(0, 1.0, &[2.0]),
            col(0, 2.0, &[1.0]),
            col(1, 1.0, &[2.0]),
            col(1, 4.0, &[0.0]),
        ];
        let s = solve(2, &[2.5], &cols, 1e3).unwrap();
        let value: f64 = cols.iter().zip(&s.x).map(|(c, x)| c.cost * x).sum();
        assert!((value - 3.75).abs() < 1e-12, "{:?}", s.x);
        assert!((s.x[2] - 0.75).abs() < 1e-12, "{:?}", s.x);
        assert!((s.price[0] - 1.5).abs() < 1e-12, "{:?}", s.price);
    }

    #[test]
    fn no_fitting_column_uses_the_artificial() {
        let cols = [col(0, 1.0, &[5.0])];
        let s = solve(1, &[1.0], &cols, 1e3).unwrap();
        assert!((s.x[0] - 0.2).abs() < 1e-12, "{:?}", s.x);
        // Mixing 1/5 of the column with 4/5 of the artificial: price (1e3 - 1) / 5 per unit.
        assert!(
            (s.price[0] - (1e3 - 1.0) / 5.0).abs() < 1e-9,
            "{:?}",
            s.price
        );
    }

    #[test]
    fn a_negative_limit_is_refused() {
        assert!(solve(1, &[-1.0], &[col(0, 1.0, &[0.0])], 1e3).is_none());
    }
}
