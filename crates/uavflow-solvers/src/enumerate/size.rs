//! The size guard: upper bounds on the work of an instance, the limits the backend accepts, and
//! the [`SolveError::TooLarge`] message.

use uavflow_model::{Problem, Sensing};

use crate::sensor_sets::admissible_sets;
use crate::SolveError;

/// Most routing forests (summed over data types, and over sensor sets in sensor choice) the
/// backend evaluates: 8 UAVs with one data type need at most 7.0e6, 9 UAVs 1.5e8.
pub const MAX_FORESTS: f64 = 1.0e7;

/// Most combinations of one valid forest per type (the product over two or more data types of
/// each type's number of valid forests) the backend may have to search, at about 10 ns each:
/// 4 UAVs with 3 types need at most 2.0e6 (every UAV sensing every type), 5 UAVs with 2 types
/// 1.7e6; 5 UAVs with 3 types (up to 2.2e9) and 6 UAVs with 2 types (2.8e8) are refused
/// unless few UAVs sense each type.
pub const MAX_COMBINATIONS: f64 = 1.0e8;

/// Largest fleet for which sensor sets are counted one by one (beyond it the count ignores
/// min_info, an upper bound).
const MAX_N_COUNTED_SUBSETS: usize = 20;

/// Upper bounds on the work the enumeration of one instance needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstanceSize {
    /// Routing forests to evaluate, summed over data types (and admissible sensor sets).
    pub forests: f64,
    /// Combinations of one valid forest per type to search (0 with a single data type).
    pub combinations: f64,
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |c, i| c * (n - i) as f64 / (i + 1) as f64)
}

/// Upper bound on the routing forests of one type with `s` >= 1 sensors among `n` UAVs: the
/// UAVs with a link are the sensors plus some k of the n - s others, and a set of a UAVs has
/// (a+1)^(a-1) rooted forests whose roots link to the base (Cayley).
pub(super) fn forests_with_sensors(n: usize, s: usize) -> f64 {
    if s == 0 {
        return 0.0;
    }
    (0..=n - s)
        .map(|k| {
            let a = s + k;
            binomial(n - s, k) * ((a + 1) as f64).powi(a as i32 - 1)
        })
        .sum()
}

/// The exact number of valid routing forests of one type with `s` sensors among `n` UAVs (a
/// non-sensor is never a leaf). On a UAVs plus the base, Pruefer codes give (a+1-y)^(a-1) trees
/// rooted at the base in which y given UAVs are leaves; inclusion-exclusion over the a - s
/// non-sensors among the a linked UAVs removes those with a non-sensor leaf. Beyond 16 UAVs
/// the alternating sum loses precision in f64 and the upper bound
/// [`forests_with_sensors`] is returned instead.
pub(super) fn valid_forests_with_sensors(n: usize, s: usize) -> f64 {
    if s == 0 {
        return 0.0;
    }
    if n > 16 {
        return forests_with_sensors(n, s);
    }
    (0..=n - s)
        .map(|k| {
            let a = s + k;
            let with_leafless_non_sensors: f64 = (0..=k)
                .map(|y| {
                    let sign = if y % 2 == 0 { 1.0 } else { -1.0 };
                    sign * binomial(k, y) * ((a + 1 - y) as f64).powi(a as i32 - 1)
                })
                .sum();
            binomial(n - s, k) * with_leafless_non_sensors
        })
        .sum()
}

impl InstanceSize {
    /// The work bounds of `problem`, computed without enumerating anything but sensor sets.
    pub fn of(problem: &Problem) -> InstanceSize {
        let n = problem.n();
        match problem.sensing() {
            Sensing::Fixed(_) => {
                let sensors: Vec<usize> =
                    (0..problem.m()).map(|z| problem.max_sensors(z)).collect();
                InstanceSize {
                    forests: sensors.iter().map(|&s| forests_with_sensors(n, s)).sum(),
                    combinations: if sensors.len() > 1 {
                        sensors
                            .iter()
                            .map(|&s| valid_forests_with_sensors(n, s))
                            .product()
                    } else {
                        0.0
                    },
                }
            }
            Sensing::Choice(c) => {
                let eligible: Vec<usize> = (0..n).filter(|&i| c.eligible[i]).collect();
                let forests = if n <= MAX_N_COUNTED_SUBSETS {
                    admissible_sets(c)
                        .map(|mask| forests_with_sensors(n, mask.count_ones() as usize))
                        .sum()
                } else {
                    (1..=eligible.len())
                        .map(|s| binomial(eligible.len(), s) * forests_with_sensors(n, s))
                        .sum()
                };
                InstanceSize {
                    forests,
                    combinations: 0.0,
                }
            }
        }
    }

    /// Whether the backend accepts an instance of this size.
    pub fn accepted(&self) -> bool {
        self.forests <= MAX_FORESTS && self.combinations <= MAX_COMBINATIONS
    }

    /// `Ok` when accepted, else the [`SolveError::TooLarge`] that says why.
    pub(super) fn check(&self, problem: &Problem, solver: &'static str) -> Result<(), SolveError> {
        if self.accepted() {
            return Ok(());
        }
        let choice = matches!(problem.sensing(), Sensing::Choice(_));
        let mut message = format!(
            "{} UAVs and {} data type(s){} need up to {:.3e} routing forests",
            problem.n(),
            problem.m(),
            if choice { " with sensor choice" } else { "" },
            self.forests,
        );
        if self.combinations > 0.0 {
            message += &format!(
                " and up to {:.3e} combinations of one forest per type",
                self.combinations
            );
        }
        message += &format!(
            "; this backend handles at most {MAX_FORESTS:.0e} forests and {MAX_COMBINATIONS:.0e} \
             combinations (for example 8 UAVs with one data type, 6 UAVs with sensor choice, \
             or 5 UAVs with 2 and 4 UAVs with 3 data types that every UAV senses)"
        );
        Err(SolveError::TooLarge { solver, message })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forest_counts_match_cayley() {
        // All sensing: (n+1)^(n-1).
        assert_eq!(forests_with_sensors(4, 4), 125.0);
        assert_eq!(forests_with_sensors(7, 7), 262_144.0);
        // One sensor among 3: a = 1 (1 way), a = 2 (2 sets x 3), a = 3 (16): 23.
        assert_eq!(forests_with_sensors(3, 1), 23.0);
    }

    #[test]
    fn valid_forest_counts() {
        // One sensor among 3 (see forest.rs): 0 -> base, via 1, via 2, via 1 then 2, via 2
        // then 1.
        assert_eq!(valid_forests_with_sensors(3, 1), 5.0);
        // Two UAVs, one sensor: direct or relayed.
        assert_eq!(valid_forests_with_sensors(2, 1), 2.0);
        for n in 1..=8 {
            let all = ((n + 1) as f64).powi(n as i32 - 1);
            assert_eq!(valid_forests_with_sensors(n, n), all);
            for s in 1..=n {
                assert!(valid_forests_with_sensors(n, s) <= forests_with_sensors(n, s));
            }
        }
    }
}
