//! Newton's method on the optimality conditions of one structure's continuous problem, with
//! the constraints that bind at a nearly optimal point held as equalities: it takes that point
//! to the local optimum to rounding, which a convex solver reaches only to its tolerance. The
//! active set is adjusted while a multiplier has the wrong sign or a dropped constraint breaks.

use crate::motion::exact::program::Setting;
use crate::motion::structure::Structure;

/// A point of a constraint: a variable position (index among the variable UAVs) or a fixed
/// point, scaled.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pt {
    Var(usize),
    Fixed([f64; 2]),
}

/// One constraint g(x) <= 0 (or = 0 when `eq`), scaled to be dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// (|a - b|^2 - L^2) / L^2.
    Within(Pt, Pt, f64),
    /// (L^2 - |a - b|^2) / L^2.
    Beyond(Pt, Pt, f64),
    /// (pi_min - sum of pi(d_k)) / max(1, |pi_min|), d_k > 1 m.
    Info,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Con {
    kind: Kind,
    /// Always held with a free multiplier (v_min = v_max makes the speed an equality).
    eq: bool,
}

/// Newton iterations per active set.
const ITERATIONS: usize = 40;

/// Active sets tried.
const ROUNDS: usize = 8;

/// The problem of one structure around a point.
struct Local<'a> {
    set: &'a Setting,
    st: &'a Structure,
    /// The UAVs whose positions vary (those with a link), in order.
    vars: Vec<usize>,
    /// The position of every UAV (scaled): the variable ones at the start point.
    fixed: Vec<[f64; 2]>,
    cons: Vec<Con>,
    /// Scaled objective weight of each UAV's link.
    weight: Vec<f64>,
    /// Sensors as variable indices, and the target (scaled).
    sensors: Vec<usize>,
    target: [f64; 2],
    /// kappa / max(1, |pi_min|) and the threshold's constant part: (infocon) reads
    /// (pi_min' - |S| c0) / s + kappa / s * sum ln(|y_k - t| unit) <= 0.
    info_scale: f64,
    info_const: f64,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

impl Local<'_> {
    fn nv(&self) -> usize {
        2 * self.vars.len()
    }

    fn pos(&self, x: &[f64], p: Pt) -> [f64; 2] {
        match p {
            Pt::Var(v) => [x[2 * v], x[2 * v + 1]],
            Pt::Fixed(q) => q,
        }
    }

    /// The point of UAV `i` (its variable, or where it is fixed).
    fn of(&self, i: usize) -> Pt {
        match self.vars.iter().position(|&k| k == i) {
            Some(v) => Pt::Var(v),
            None => Pt::Fixed(self.fixed[i]),
        }
    }

    /// The end of UAV `i`'s link (its parent's point or its base).
    fn parent(&self, i: usize) -> Pt {
        let n = self.set.scene.n;
        let p = usize::from(self.st.parent[i]);
        if p < n {
            self.of(p)
        } else {
            Pt::Fixed(self.set.frame.to(self.set.scene.base_of(p)))
        }
    }

    /// Objective value, gradient (into `g`) and Hessian (into `h`, nv x nv row-major).
    fn objective(&self, x: &[f64], g: &mut [f64], h: &mut [f64]) -> f64 {
        let nv = self.nv();
        let beta = self.set.scene.beta;
        let mut f = 0.0;
        for (v, &i) in self.vars.iter().enumerate() {
            let w = self.weight[v];
            if w <= 0.0 {
                continue;
            }
            let a = Pt::Var(v);
            let b = self.parent(i);
            let d = sub(self.pos(x, a), self.pos(x, b));
            let len2 = d[0] * d[0] + d[1] * d[1];
            let len = len2.sqrt();
            f += w * len.powf(beta);
            // grad = w beta |d|^(beta - 2) d; Hessian = w beta |d|^(beta - 2) (I + (beta - 2)
            // d d' / |d|^2).
            let c = if beta == 2.0 {
                2.0 * w
            } else {
                w * beta * len.powf(beta - 2.0)
            };
            let e = if beta == 2.0 {
                0.0
            } else {
                (beta - 2.0) / len2
            };
            let block = [
                c * (1.0 + e * d[0] * d[0]),
                c * e * d[0] * d[1],
                c * e * d[0] * d[1],
                c * (1.0 + e * d[1] * d[1]),
            ];
            add_pair(g, h, nv, a, b, [c * d[0], c * d[1]], block, 1.0);
        }
        f
    }

    /// g(x) of `con`, with its gradient and Hessian times `mult` added into `g` and `h`.
    fn constraint(&self, con: &Kind, x: &[f64], mult: f64, g: &mut [f64], h: &mut [f64]) -> f64 {
        let nv = self.nv();
        match *con {
            Kind::Within(a, b, l) | Kind::Beyond(a, b, l) => {
                let sign = if matches!(con, Kind::Within(..)) {
                    1.0
                } else {
                    -1.0
                };
                let d = sub(self.pos(x, a), self.pos(x, b));
                let s = d[0] * d[0] + d[1] * d[1];
                let k = sign / (l * l);
                if mult != 0.0 {
                    let c = mult * k * 2.0;
                    add_pair(g, h, nv, a, b, [c * d[0], c * d[1]], [c, 0.0, 0.0, c], 1.0);
                }
                k * (s - l * l)
            }
            Kind::Info => {
                let mut value = self.info_const;
                for &v in &self.sensors {
                    let d = sub(self.pos(x, Pt::Var(v)), self.target);
                    let r2 = d[0] * d[0] + d[1] * d[1];
                    value += 0.5 * self.info_scale * r2.ln();
                    if mult != 0.0 {
                        let c = mult * self.info_scale;
                        g[2 * v] += c * d[0] / r2;
                        g[2 * v + 1] += c * d[1] / r2;
                        let r4 = r2 * r2;
                        let block = [
                            c * (1.0 / r2 - 2.0 * d[0] * d[0] / r4),
                            -c * 2.0 * d[0] * d[1] / r4,
                            -c * 2.0 * d[0] * d[1] / r4,
                            c * (1.0 / r2 - 2.0 * d[1] * d[1] / r4),
                        ];
                        for (r, row) in [2 * v, 2 * v + 1].into_iter().enumerate() {
                            for (c2, col) in [2 * v, 2 * v + 1].into_iter().enumerate() {
                                h[row * nv + col] += block[2 * r + c2];
                            }
                        }
                    }
                }
                value
            }
        }
    }
}

/// Adds the gradient `grad` (with respect to a - b) and the Hessian `block` (2x2, row-major,
/// with respect to a - b) of a function of a - b, times `scale`, into `g` and `h`.
#[allow(clippy::too_many_arguments)]
fn add_pair(
    g: &mut [f64],
    h: &mut [f64],
    nv: usize,
    a: Pt,
    b: Pt,
    grad: [f64; 2],
    block: [f64; 4],
    scale: f64,
) {
    let ends = [(a, 1.0), (b, -1.0)];
    for &(p, sp) in &ends {
        if let Pt::Var(v) = p {
            g[2 * v] += scale * sp * grad[0];
            g[2 * v + 1] += scale * sp * grad[1];
            for &(q, sq) in &ends {
                if let Pt::Var(w) = q {
                    for r in 0..2 {
                        for c in 0..2 {
                            h[(2 * v + r) * nv + 2 * w + c] += scale * sp * sq * block[2 * r + c];
                        }
                    }
                }
            }
        }
    }
}

/// Solves the dense system `a` x = `b` (m x m, row-major) in place by Gaussian elimination
/// with partial pivoting; `false` when it is singular to working precision.
fn solve_dense(a: &mut [f64], b: &mut [f64], m: usize) -> bool {
    let scale = a
        .iter()
        .fold(0.0f64, |s, v| s.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    for col in 0..m {
        let (piv, best) = (col..m)
            .map(|r| (r, a[r * m + col].abs()))
            .fold((col, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        if best.is_nan() || best <= 1e-14 * scale {
            return false;
        }
        if piv != col {
            for c in 0..m {
                a.swap(col * m + c, piv * m + c);
            }
            b.swap(col, piv);
        }
        let d = a[col * m + col];
        for r in col + 1..m {
            let f = a[r * m + col] / d;
            if f == 0.0 {
                continue;
            }
            for c in col..m {
                a[r * m + c] -= f * a[col * m + c];
            }
            b[r] -= f * b[col];
        }
    }
    for col in (0..m).rev() {
        let mut s = b[col];
        for c in col + 1..m {
            s -= a[col * m + c] * b[c];
        }
        b[col] = s / a[col * m + col];
    }
    b.iter().all(|v| v.is_finite())
}

/// The local optimum of structure `st` near `start` (end positions, m), or `None` when
/// Newton's method does not settle: the UAVs without a link stay where they are.
pub(crate) fn polish(set: &Setting, st: &Structure, start: &[[f64; 2]]) -> Option<Vec<[f64; 2]>> {
    let scene = &set.scene;
    let frame = &set.frame;
    let n = scene.n;
    let u = frame.unit;
    let vars: Vec<usize> = (0..n).filter(|&i| st.active(i)).collect();
    let fixed: Vec<[f64; 2]> = start.iter().map(|&p| frame.to(p)).collect();
    let mut x0 = Vec::with_capacity(2 * vars.len());
    for &i in &vars {
        x0.extend_from_slice(&fixed[i]);
    }
    let energy_unit = set.energy_unit(st);
    let weight: Vec<f64> = vars
        .iter()
        .map(|&i| st.weight[i] * u.powf(scene.beta) / energy_unit)
        .collect();
    let count = st.sensor_count();
    let min = scene.info.min_info;
    let info_scale = scene.info.kappa / min.abs().max(1.0);
    let mut local = Local {
        set,
        st,
        sensors: vars
            .iter()
            .enumerate()
            .filter(|&(_, &i)| st.senses(i))
            .map(|(v, _)| v)
            .collect(),
        target: frame.to(scene.t()),
        // pi_min - sum (c0 - kappa ln d), with ln d = ln |y - t| + ln unit.
        info_const: (min - count as f64 * (scene.info.c0 - scene.info.kappa * u.ln()))
            / min.abs().max(1.0),
        info_scale,
        vars,
        fixed,
        cons: Vec::new(),
        weight,
    };
    let fixed_speed = scene.r_min >= scene.r_max * (1.0 - 1e-12);
    let mut cons = Vec::new();
    for (v, &i) in local.vars.iter().enumerate() {
        let q = Pt::Fixed(frame.to(scene.q[i]));
        cons.push(Con {
            kind: Kind::Within(Pt::Var(v), q, scene.r_max / u),
            eq: fixed_speed,
        });
        if scene.r_min > 0.0 && !fixed_speed {
            cons.push(Con {
                kind: Kind::Beyond(Pt::Var(v), q, scene.r_min / u),
                eq: false,
            });
        }
        if st.senses(i) {
            cons.push(Con {
                kind: Kind::Within(Pt::Var(v), Pt::Fixed(local.target), scene.sensing() / u),
                eq: false,
            });
        }
        let max = st.link_max_kept[i];
        if max.is_finite() {
            cons.push(Con {
                kind: Kind::Within(Pt::Var(v), local.parent(i), max / u),
                eq: false,
            });
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            if !(st.active(i) || st.active(j)) {
                continue;
            }
            let (a, b) = (local.of(i), local.of(j));
            cons.push(Con {
                kind: Kind::Within(a, b, scene.comm / u),
                eq: false,
            });
            if scene.safety > 0.0 {
                cons.push(Con {
                    kind: Kind::Beyond(a, b, scene.safety / u),
                    eq: false,
                });
            }
        }
    }
    if count > 0 && scene.info.kappa > 0.0 {
        cons.push(Con {
            kind: Kind::Info,
            eq: false,
        });
    }
    local.cons = cons;
    // Info is smooth only beyond the 1 m clip.
    let clipped = local.sensors.iter().any(|&v| {
        let d = sub([x0[2 * v], x0[2 * v + 1]], local.target);
        d[0].hypot(d[1]) * u <= 1.0 + 1e-9
    });
    let nv = local.nv();
    let mut scratch_g = vec![0.0; nv];
    let mut scratch_h = vec![0.0; nv * nv];
    let value = |local: &Local<'_>, c: &Con, x: &[f64], g: &mut [f64], h: &mut [f64]| {
        local.constraint(&c.kind, x, 0.0, g, h)
    };
    let mut active: Vec<usize> = (0..local.cons.len())
        .filter(|&k| {
            let c = &local.cons[k];
            if clipped && c.kind == Kind::Info {
                return false;
            }
            c.eq || value(&local, c, &x0, &mut scratch_g, &mut scratch_h) >= -1e-6
        })
        .collect();
    for _ in 0..ROUNDS {
        let (x, lambda) = newton(&local, &x0, &active)?;
        // A multiplier of the wrong sign: that constraint does not bind; drop it.
        let wrong = active
            .iter()
            .zip(&lambda)
            .filter(|&(&k, _)| !local.cons[k].eq)
            .map(|(&k, &l)| (k, l))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((k, l)) = wrong {
            let scale = lambda.iter().fold(1e-300f64, |s, v| s.max(v.abs()));
            if l < -1e-9 * scale {
                active.retain(|&a| a != k);
                continue;
            }
        }
        // A constraint left out that breaks: hold it too.
        let broken = (0..local.cons.len())
            .filter(|k| !active.contains(k))
            .map(|k| {
                (
                    k,
                    value(&local, &local.cons[k], &x, &mut scratch_g, &mut scratch_h),
                )
            })
            .filter(|&(k, g)| g > 1e-12 && !(clipped && local.cons[k].kind == Kind::Info))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((k, _)) = broken {
            active.push(k);
            continue;
        }
        let mut out: Vec<[f64; 2]> = start.to_vec();
        for (v, &i) in local.vars.iter().enumerate() {
            out[i] = frame.from([x[2 * v], x[2 * v + 1]]);
        }
        return Some(out);
    }
    None
}

/// Newton's method on grad f + sum lambda_k grad g_k = 0, g_k = 0 (k in `active`) from `x0`
/// with zero multipliers; the point and multipliers once the residual is at rounding level.
fn newton(local: &Local<'_>, x0: &[f64], active: &[usize]) -> Option<(Vec<f64>, Vec<f64>)> {
    let nv = local.nv();
    let na = active.len();
    let m = nv + na;
    let mut x = x0.to_vec();
    let mut lambda = vec![0.0; na];
    let mut grad = vec![0.0; nv];
    let mut hess = vec![0.0; nv * nv];
    let mut rows = vec![0.0; na * nv];
    let mut values = vec![0.0; na];
    let mut kkt = vec![0.0; m * m];
    let mut rhs = vec![0.0; m];
    let mut scratch_h = vec![0.0; nv * nv];
    for _ in 0..ITERATIONS {
        grad.iter_mut().for_each(|v| *v = 0.0);
        hess.iter_mut().for_each(|v| *v = 0.0);
        local.objective(&x, &mut grad, &mut hess);
        let fscale = grad.iter().fold(1.0f64, |s, v| s.max(v.abs()));
        for (a, &k) in active.iter().enumerate() {
            // Its gradient alone (for the Jacobian row), then lambda times its Hessian.
            let row = &mut rows[a * nv..(a + 1) * nv];
            row.iter_mut().for_each(|v| *v = 0.0);
            scratch_h.iter_mut().for_each(|v| *v = 0.0);
            values[a] = local.constraint(&local.cons[k].kind, &x, 1.0, row, &mut scratch_h);
            for (h, s) in hess.iter_mut().zip(&scratch_h) {
                *h += lambda[a] * s;
            }
            for (g, r) in grad.iter_mut().zip(row.iter()) {
                *g += lambda[a] * r;
            }
        }
        let r1 = grad.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        let r2 = values.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        if r1 <= 1e-13 * fscale && r2 <= 1e-14 {
            return Some((x, lambda));
        }
        let hscale = (0..nv).fold(1.0f64, |s, i| s.max(hess[i * nv + i].abs()));
        kkt.iter_mut().for_each(|v| *v = 0.0);
        for r in 0..nv {
            for c in 0..nv {
                kkt[r * m + c] = hess[r * nv + c];
            }
            kkt[r * m + r] += 1e-10 * hscale;
            rhs[r] = -grad[r];
        }
        for a in 0..na {
            for c in 0..nv {
                kkt[(nv + a) * m + c] = rows[a * nv + c];
                kkt[c * m + nv + a] = rows[a * nv + c];
            }
            rhs[nv + a] = -values[a];
        }
        if !solve_dense(&mut kkt, &mut rhs, m) {
            return None;
        }
        let step = rhs[..nv].iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for (xi, d) in x.iter_mut().zip(&rhs[..nv]) {
            *xi += d;
        }
        for (l, d) in lambda.iter_mut().zip(&rhs[nv..]) {
            *l += d;
        }
        if !x.iter().all(|v| v.is_finite()) || step > 1e3 {
            return None;
        }
        if step <= 1e-15 * x.iter().fold(1.0f64, |s, v| s.max(v.abs())) {
            return Some((x, lambda));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_solve_by_hand() {
        // [2 1; 1 3] x = [3; 5]: x = (4/5, 7/5).
        let mut a = vec![2.0, 1.0, 1.0, 3.0];
        let mut b = vec![3.0, 5.0];
        assert!(solve_dense(&mut a, &mut b, 2));
        assert!((b[0] - 0.8).abs() < 1e-15 && (b[1] - 1.4).abs() < 1e-15);
        // A singular matrix is refused.
        let mut a = vec![1.0, 2.0, 2.0, 4.0];
        let mut b = vec![1.0, 2.0];
        assert!(!solve_dense(&mut a, &mut b, 2));
    }
}
