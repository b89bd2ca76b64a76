//! LEACH and LEACH-C cluster heads (Heinzelman, Chandrakasan and Balakrishnan 2000, 2002).
//!
//! **LEACH**: the rounds fall into epochs of 1/p rounds (1/p rounded to whole rounds); in round
//! r every UAV n that has not been a head yet in r's epoch (the set G, which every UAV joins again
//! when an epoch starts) draws u uniform in [0, 1) and becomes a head when u < T(n) = p / (1 - p
//! (r mod 1/p)); outside G, T(n) = 0. So every UAV heads exactly once per epoch, in a random
//! round of it. The draws are a hash of (seed, r, n), so a round's heads depend on nothing but
//! the seed, the round and which UAVs headed before in the epoch. UAVs
//! without energy left never head.
//!
//! **LEACH-C**: the base chooses k = max(1, round(p n_alive)) heads among the UAVs whose
//! remaining energy is at least the average over the UAVs with energy left (all of them when no
//! battery is limited): the head set whose round costs the least total transmit energy E^t
//! (every UAV's (o5), from the model's evaluation of the round's plan), over every k-subset when
//! there are at most [`EXHAUSTIVE_SUBSETS`], otherwise grown greedily one head at a time.
//!
//! In both, every head sends to the base and every other UAV to its nearest head; the heads
//! aggregate by (ai). With no head in a round, every UAV sends straight to the base.

use uavflow_model::{evaluate, Plan, Problem};

use crate::error::ProtocolError;
use crate::topology::{alive, clusters, plan_along};
use crate::Protocol;

/// Most k-subsets LEACH-C tries one by one; beyond it the heads are chosen greedily.
pub const EXHAUSTIVE_SUBSETS: usize = 20_000;

/// The cluster-head probability p: the given one, or 1/n (one head per round on average).
fn head_probability(p: Option<f64>, n: usize) -> f64 {
    p.unwrap_or(1.0 / n.max(1) as f64)
}

/// Checks a cluster-head probability.
pub fn check_head_probability(p: f64) -> Result<f64, ProtocolError> {
    if p.is_finite() && p > 0.0 && p <= 1.0 {
        Ok(p)
    } else {
        Err(ProtocolError::HeadProbability(p))
    }
}

/// A uniform number in [0, 1) from (seed, round, uav): SplitMix64's finaliser on their mix.
fn draw(seed: u64, round: usize, uav: usize) -> f64 {
    let mut z = seed
        ^ (round as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (uav as u64).wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// LEACH's randomised head rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct Leach {
    p: Option<f64>,
    seed: u64,
    /// The last round each UAV was a head.
    last_head: Vec<Option<usize>>,
}

impl Leach {
    /// LEACH with head probability `p` (`None`: 1/n) and the seed of its draws.
    pub fn new(p: Option<f64>, seed: u64) -> Result<Leach, ProtocolError> {
        p.map(check_head_probability).transpose()?;
        Ok(Leach {
            p,
            seed,
            last_head: Vec::new(),
        })
    }

    /// The heads of round `round` (and records them).
    pub fn heads(&mut self, round: usize, problem: &Problem) -> Vec<usize> {
        let n = problem.n();
        self.last_head.resize(n, None);
        let p = head_probability(self.p, n);
        let period = (1.0 / p).round().max(1.0) as usize;
        let threshold = p / (1.0 - p * (round % period) as f64);
        let heads: Vec<usize> = (0..n)
            .filter(|&i| alive(problem, i))
            .filter(|&i| self.last_head[i].is_none_or(|r| r / period < round / period))
            .filter(|&i| draw(self.seed, round, i) < threshold)
            .collect();
        for &h in &heads {
            self.last_head[h] = Some(round);
        }
        heads
    }
}

impl Protocol for Leach {
    fn name(&self) -> &'static str {
        "leach"
    }

    fn plan(&mut self, round: usize, problem: &Problem) -> Plan {
        let heads = self.heads(round, problem);
        plan_along(problem, &clusters(problem, &heads))
    }
}

/// LEACH-C's central head choice.
#[derive(Debug, Clone, PartialEq)]
pub struct LeachC {
    p: Option<f64>,
}

impl LeachC {
    /// LEACH-C with head probability `p` (`None`: 1/n).
    pub fn new(p: Option<f64>) -> Result<LeachC, ProtocolError> {
        p.map(check_head_probability).transpose()?;
        Ok(LeachC { p })
    }

    /// The heads of a round at `problem`'s positions and batteries.
    pub fn heads(&self, problem: &Problem) -> Vec<usize> {
        let n = problem.n();
        let living: Vec<usize> = (0..n).filter(|&i| alive(problem, i)).collect();
        if living.is_empty() {
            return Vec::new();
        }
        let energy = |i: usize| problem.uavs()[i].battery_j.unwrap_or(f64::INFINITY);
        let limited: Vec<f64> = living
            .iter()
            .filter_map(|&i| problem.uavs()[i].battery_j)
            .collect();
        let candidates: Vec<usize> = if limited.len() < living.len() || limited.is_empty() {
            // Some UAV has no limit: the average is unbounded, only unlimited UAVs qualify.
            living
                .iter()
                .copied()
                .filter(|&i| energy(i).is_infinite())
                .collect()
        } else {
            let average = limited.iter().sum::<f64>() / limited.len() as f64;
            living
                .iter()
                .copied()
                .filter(|&i| energy(i) >= average * (1.0 - 1e-12))
                .collect()
        };
        let p = head_probability(self.p, n);
        let k = ((p * living.len() as f64).round() as usize)
            .max(1)
            .min(candidates.len());
        let cost = |heads: &[usize]| -> f64 {
            let plan = plan_along(problem, &clusters(problem, heads));
            evaluate(problem, &plan)
                .uavs
                .iter()
                .map(|u| u.transmit_j)
                .sum()
        };
        if binomial(candidates.len(), k) <= EXHAUSTIVE_SUBSETS {
            let mut best: Option<(f64, Vec<usize>)> = None;
            let mut pick: Vec<usize> = (0..k).collect();
            loop {
                let heads: Vec<usize> = pick.iter().map(|&c| candidates[c]).collect();
                let c = cost(&heads);
                if best.as_ref().is_none_or(|(b, _)| c < *b) {
                    best = Some((c, heads));
                }
                if !next_combination(&mut pick, candidates.len()) {
                    break;
                }
            }
            best.map(|(_, h)| h).unwrap_or_default()
        } else {
            let mut heads: Vec<usize> = Vec::with_capacity(k);
            let mut trial: Vec<usize> = Vec::with_capacity(k);
            for _ in 0..k {
                let mut best: Option<(f64, usize)> = None;
                for &c in candidates.iter().filter(|c| !heads.contains(c)) {
                    trial.clear();
                    trial.extend_from_slice(&heads);
                    trial.push(c);
                    let t = cost(&trial);
                    if best.is_none_or(|(b, _)| t < b) {
                        best = Some((t, c));
                    }
                }
                heads.extend(best.map(|(_, c)| c));
            }
            heads.sort_unstable();
            heads
        }
    }
}

impl Protocol for LeachC {
    fn name(&self) -> &'static str {
        "leach-c"
    }

    fn plan(&mut self, _round: usize, problem: &Problem) -> Plan {
        let heads = self.heads(problem);
        plan_along(problem, &clusters(problem, &heads))
    }
}

/// n choose k, saturating.
fn binomial(n: usize, k: usize) -> usize {
    let k = k.min(n - k.min(n));
    (0..k).fold(1usize, |acc, i| acc.saturating_mul(n - i) / (i + 1))
}

/// Advances `pick` (k increasing indices below `n`) to the next k-subset in lexicographic
/// order; false after the last.
fn next_combination(pick: &mut [usize], n: usize) -> bool {
    let k = pick.len();
    for i in (0..k).rev() {
        if pick[i] < n - k + i {
            pick[i] += 1;
            for j in i + 1..k {
                pick[j] = pick[j - 1] + 1;
            }
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combinations_and_binomials() {
        assert_eq!(binomial(5, 2), 10);
        assert_eq!(binomial(10, 3), 120);
        assert_eq!(binomial(4, 0), 1);
        let mut pick = vec![0, 1];
        let mut seen = vec![pick.clone()];
        while next_combination(&mut pick, 4) {
            seen.push(pick.clone());
        }
        assert_eq!(seen, vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]);
    }

    #[test]
    fn draws_are_uniform_enough_and_deterministic() {
        let n = 100_000;
        let mean = (0..n).map(|r| draw(7, r, 3)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.01, "{mean}");
        assert_eq!(draw(7, 11, 2), draw(7, 11, 2));
        assert_ne!(draw(7, 11, 2), draw(8, 11, 2));
    }
}
