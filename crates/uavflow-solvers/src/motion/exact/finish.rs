//! From approximate end positions (a convex solver's answer, good to its tolerance) to motions
//! that meet every motion, sensing and information constraint of a structure strictly: speeds
//! clamped into [v_min, v_max], and small moves that mend what rounding left broken.

use uavflow_model::{Motion, REL_TOL};

use crate::motion::bound::dist;
use crate::motion::exact::program::Setting;
use crate::motion::structure::Structure;

/// Rounds of mending before giving up.
const ROUNDS: usize = 8;

/// Three quarters of the checker's slack above `limit` (the relaxations allow half of it).
fn slack(limit: f64) -> f64 {
    0.75 * REL_TOL * limit.abs().max(1.0)
}

/// Moves `p` along the line from `c` so that it ends `target` from `c` (m); from a point on
/// `c`, along `fallback`.
fn at_distance(p: [f64; 2], c: [f64; 2], target: f64, fallback: [f64; 2]) -> [f64; 2] {
    let v = [p[0] - c[0], p[1] - c[1]];
    let len = v[0].hypot(v[1]);
    let u = if len > 0.0 {
        [v[0] / len, v[1] / len]
    } else {
        let l = fallback[0].hypot(fallback[1]).max(f64::MIN_POSITIVE);
        [fallback[0] / l, fallback[1] / l]
    };
    [c[0] + target * u[0], c[1] + target * u[1]]
}

/// Every UAV's motion towards `ends` (m) for structure `st`, mended until the end positions
/// the motions reach keep (yawcons) exactly, (colcons) with three quarters of the checker's
/// slack, the battery link limits of the relaxations, (srange) exactly and (infocon) at
/// [`crate::motion::scene::InfoModel::accepted_min`] for the structure's sensors; `None` when a
/// few rounds of mending do not get there.
pub(crate) fn motions(set: &Setting, st: &Structure, ends: &[[f64; 2]]) -> Option<Vec<Motion>> {
    let scene = &set.scene;
    let n = scene.n;
    let t = scene.t();
    let [v_min, v_max] = scene.speeds;
    let mut p = ends.to_vec();
    for _ in 0..ROUNDS {
        let fleet: Vec<Motion> = (0..n)
            .map(|i| {
                let q = scene.q[i];
                let d = dist(p[i], q);
                let v = (d / scene.h).clamp(v_min, v_max);
                let psi = if d > 0.0 {
                    (p[i][1] - q[1]).atan2(p[i][0] - q[0])
                } else {
                    0.0
                };
                Motion::fly(q, v, psi, scene.h)
            })
            .collect();
        for (pi, m) in p.iter_mut().zip(&fleet) {
            *pi = m.end_position;
        }
        let mut fine = true;
        for i in 0..n {
            for j in i + 1..n {
                let d = dist(p[i], p[j]);
                let away = [scene.q[j][0] - scene.q[i][0], scene.q[j][1] - scene.q[i][1]];
                let target = if d < scene.safety - slack(scene.safety) {
                    scene.safety * (1.0 + 1e-12)
                } else if d > scene.comm + slack(scene.comm) {
                    scene.comm * (1.0 - 1e-12)
                } else {
                    continue;
                };
                fine = false;
                let mid = [0.5 * (p[i][0] + p[j][0]), 0.5 * (p[i][1] + p[j][1])];
                let pj = at_distance(p[j], mid, 0.5 * target, away);
                p[i] = [2.0 * mid[0] - pj[0], 2.0 * mid[1] - pj[1]];
                p[j] = pj;
            }
        }
        let mut info = 0.0;
        let mut sensors = 0;
        for (k, pk) in p.iter_mut().enumerate() {
            if !st.senses(k) {
                continue;
            }
            sensors += 1;
            let d = scene.target.distance_m(*pk);
            if d > scene.sensing() {
                fine = false;
                *pk = at_distance(*pk, t, scene.sensing() * (1.0 - 1e-12), [1.0, 0.0]);
            }
            info += scene.target.info_gain(scene.target.distance_m(*pk));
        }
        let short = scene.info.accepted_min() - info;
        if short > 0.0 && scene.info.kappa > 0.0 {
            fine = false;
            // Every sensor closer by the same factor makes up the shortfall (at least 1e-12).
            let factor = (-(short / (scene.info.kappa * sensors as f64)) - 1e-12).exp();
            for (k, pk) in p.iter_mut().enumerate() {
                if st.senses(k) {
                    let d = scene.target.distance_m(*pk);
                    *pk = at_distance(*pk, t, d * factor, [1.0, 0.0]);
                }
            }
        }
        for i in 0..n {
            let max = st.link_max[i];
            if !st.active(i) || !max.is_finite() {
                continue;
            }
            let to = usize::from(st.parent[i]);
            let c = if to < n { p[to] } else { scene.base_of(to) };
            if dist(p[i], c) > max {
                fine = false;
                p[i] = at_distance(p[i], c, st.link_max_kept[i], [1.0, 0.0]);
            }
        }
        if fine {
            return Some(fleet);
        }
    }
    None
}
