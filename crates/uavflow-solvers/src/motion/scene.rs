//! The constants of one motion interval as the exact search reads them: start positions, bases,
//! target, motion limits, and the information contribution written as
//! pi(d) = c0 - kappa ln max(d, 1 m).

use uavflow_model::{InfoBase, MotionProblem, Target, REL_TOL};

use crate::motion::bound::dist;

/// Largest fleet the exact search takes (n = 6 has 245 235 routing structures before (bw)).
pub(crate) const MAX_N: usize = 6;

/// Most base stations the exact search takes: a structure's parent code of a UAV is one byte,
/// n + k for base k.
pub(crate) const MAX_BASES: usize = 64;

/// Most parent combinations the exact search enumerates (the product over the UAVs of their
/// choices: no link, a candidate base, a UAV): 8^6 = 262 144 for six UAVs and one base,
/// 10^6 for six UAVs that each have three candidate bases.
pub(crate) const MAX_CODES: usize = 1 << 20;

/// The information contribution of one sensor as pi(d) = c0 - kappa ln max(d, 1 m): c0 =
/// dims ln(1/K) / ln b, kappa = dims kexp / ln b (the model's pi_i, written with the natural
/// logarithm), and the threshold pi_min of (infocon).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct InfoModel {
    /// pi at or below 1 m, c0 (dimensionless).
    pub c0: f64,
    /// Decrease of pi per unit of ln d beyond 1 m, kappa >= 0 (dimensionless).
    pub kappa: f64,
    /// pi_min of (infocon) (dimensionless).
    pub min_info: f64,
}

impl InfoModel {
    /// The information model of `target`.
    pub fn new(target: &Target) -> InfoModel {
        let ln_b = match target.information {
            InfoBase::Ln => 1.0,
            InfoBase::Log10 => std::f64::consts::LN_10,
        };
        let dims = target.observed_dims as f64;
        InfoModel {
            c0: dims * (1.0 / target.noise_coeff).ln() / ln_b,
            kappa: dims * target.noise_exponent / ln_b,
            min_info: target.min_info,
        }
    }

    /// The relaxations' threshold: half the checker's tolerance below pi_min, and the rounding
    /// of a sum of `sensors` terms of size c0 below that.
    pub fn relaxed_min(&self, sensors: usize) -> f64 {
        let slack = 0.5 * REL_TOL * self.min_info.abs().max(1.0)
            + 1e-12 * sensors as f64 * (self.c0.abs() + self.kappa * 50.0);
        self.min_info - slack
    }

    /// The threshold an incumbent must meet: three quarters of the checker's tolerance below
    /// pi_min, below the relaxations' threshold, so that a relaxed point that meets its
    /// relaxation's (infocon) meets it.
    pub fn accepted_min(&self) -> f64 {
        self.min_info - 0.75 * REL_TOL * self.min_info.abs().max(1.0)
    }

    /// The budget Lambda of `sensors` sensors against the threshold `min_info`: (infocon) reads
    /// sum of ln max(d_k, 1) <= Lambda, Lambda = (|S| c0 - min_info) / kappa. Infinite when
    /// kappa = 0 and the sensors meet the threshold, -infinity when they do not.
    pub fn log_budget(&self, sensors: usize, min_info: f64) -> f64 {
        let spare = sensors as f64 * self.c0 - min_info;
        if self.kappa > 0.0 {
            spare / self.kappa
        } else if spare >= 0.0 {
            f64::INFINITY
        } else {
            f64::NEG_INFINITY
        }
    }
}

/// The data of a motion interval in the exact search's terms, all in m, s and J.
#[derive(Debug, Clone)]
pub(crate) struct Scene {
    /// Number of UAVs n.
    pub n: usize,
    /// Start positions q_i, m.
    pub q: Vec<[f64; 2]>,
    /// Base stations b_k, m, indexed as in the problem (at least one).
    pub bases: Vec<[f64; 2]>,
    /// The target (position t, sensing range r_s, information).
    pub target: Target,
    /// Least distance flown, h v_min, m.
    pub r_min: f64,
    /// Greatest distance flown, h v_max, m.
    pub r_max: f64,
    /// Safety distance r_safe, m.
    pub safety: f64,
    /// Communication range r_c, m.
    pub comm: f64,
    /// Path-loss exponent beta (>= 1).
    pub beta: f64,
    /// Interval h, s.
    pub h: f64,
    /// Speed limits [v_min, v_max], m/s.
    pub speeds: [f64; 2],
    /// The information model.
    pub info: InfoModel,
}

impl Scene {
    /// The scene of `problem`.
    pub fn new(problem: &MotionProblem) -> Scene {
        let limits = problem.limits();
        let h = problem.interval_s();
        let [r_min, r_max] = limits.reach_m(h);
        Scene {
            n: problem.n(),
            q: problem.start().uavs().iter().map(|u| u.position).collect(),
            bases: problem.start().bases().to_vec(),
            target: *problem.target(),
            r_min,
            r_max,
            safety: limits.safety_m,
            comm: limits.comm_range_m,
            beta: problem.start().radio().path_loss_exponent,
            h,
            speeds: limits.speed_mps,
            info: InfoModel::new(problem.target()),
        }
    }

    /// Target position t, m.
    pub fn t(&self) -> [f64; 2] {
        self.target.position
    }

    /// Sensing range r_s, m.
    pub fn sensing(&self) -> f64 {
        self.target.sensing_range_m
    }

    /// Number of UAV pairs, n (n - 1) / 2.
    #[cfg(test)]
    pub fn pairs(&self) -> usize {
        self.n * (self.n - 1) / 2
    }

    /// The base station that parent code `code` (n + k for base k, see `Structure::parent`)
    /// stands for, m.
    pub fn base_of(&self, code: usize) -> [f64; 2] {
        self.bases[code - self.n]
    }

    /// The bases UAV `i` may send to in some optimal decision, as parent codes n + k: every
    /// base but those that some other base beats from every reachable end position
    /// (|q_i - b_j| + h v_max < |q_i - b_k| - h v_max: b_j is then nearer wherever the UAV
    /// ends, and a base link costs its sender eps_t + eps_rf d^beta and nothing else, so
    /// sending to b_j instead costs no more and keeps every constraint).
    pub fn base_codes(&self, i: usize) -> Vec<u8> {
        let d: Vec<f64> = self.bases.iter().map(|&b| dist(self.q[i], b)).collect();
        let nearest_far = d.iter().fold(f64::INFINITY, |m, &x| m.min(x + self.r_max));
        // 1e-12 relative keeps a base whose margin rounding could have made.
        (0..self.bases.len())
            .filter(|&k| nearest_far >= (d[k] - self.r_max) * (1.0 - 1e-12))
            .map(|k| (self.n + k) as u8)
            .collect()
    }

    /// Number of parent combinations of the structure enumeration: the product over the UAVs
    /// of 1 + (candidate bases) + n, saturating.
    pub fn parent_codes(&self) -> usize {
        (0..self.n)
            .map(|i| 1 + self.base_codes(i).len() + self.n)
            .fold(1usize, usize::saturating_mul)
    }

    /// Index of the pair (i, j), i < j, among the pairs in lexicographic order.
    pub fn pair_index(&self, i: usize, j: usize) -> usize {
        debug_assert!(i < j && j < self.n);
        i * (2 * self.n - i - 1) / 2 + (j - i - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_information_model_agrees_with_the_target() {
        // K = 1e-6, kexp = 2, 2 dims: ln gives c0 = 2 ln 1e6 = 27.631, kappa = 4; log10 gives
        // c0 = 2 * 6 = 12, kappa = 4 / ln 10 = 1.7372.
        for (information, c0, kappa) in [
            (InfoBase::Ln, 2.0 * 1e6f64.ln(), 4.0),
            (InfoBase::Log10, 12.0, 4.0 / 10f64.ln()),
        ] {
            let target = Target {
                position: [0.0, 0.0],
                sensing_range_m: 200.0,
                noise_coeff: 1e-6,
                noise_exponent: 2.0,
                observed_dims: 2,
                information,
                min_info: 6.0,
            };
            let m = InfoModel::new(&target);
            assert!((m.c0 - c0).abs() < 1e-12 && (m.kappa - kappa).abs() < 1e-12);
            for d in [0.5, 1.0, 37.0, 223.0] {
                let by_model = m.c0 - m.kappa * f64::max(d, 1.0).ln();
                assert!((by_model - target.info_gain(d)).abs() < 1e-12);
            }
            // Two sensors, pi_min = 6: sum of ln d_k <= (2 c0 - 6) / kappa.
            assert!((m.log_budget(2, 6.0) - (2.0 * c0 - 6.0) / kappa).abs() < 1e-12);
        }
    }

    #[test]
    fn pairs_are_indexed_in_lexicographic_order() {
        let target = Target {
            position: [0.0, 0.0],
            sensing_range_m: 1.0,
            noise_coeff: 1.0,
            noise_exponent: 0.0,
            observed_dims: 1,
            information: InfoBase::Ln,
            min_info: 0.0,
        };
        let scene = Scene {
            n: 4,
            q: vec![[0.0; 2]; 4],
            bases: vec![[0.0; 2]],
            target,
            r_min: 0.0,
            r_max: 1.0,
            safety: 0.0,
            comm: 1.0,
            beta: 2.0,
            h: 1.0,
            speeds: [0.0, 1.0],
            info: InfoModel::new(&target),
        };
        let mut k = 0;
        for i in 0..4 {
            for j in i + 1..4 {
                assert_eq!(scene.pair_index(i, j), k);
                k += 1;
            }
        }
        assert_eq!(k, scene.pairs());
    }
}
