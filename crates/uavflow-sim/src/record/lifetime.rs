//! Network lifetime as the clustering-protocol papers measure it: the intervals at which the
//! first UAV, half the UAVs and the last UAV ran out (FND, HND, LND), and the data delivered to
//! the base until then.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::row::TraceRow;

/// When a run with finite batteries ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Until {
    /// At the first UAV out of energy (FND).
    First,
    /// When half the UAVs (rounded up) are out of energy (HND).
    Half,
    /// When every UAV is out of energy (LND), or the mission ends, whichever comes first.
    #[default]
    Last,
}

impl Until {
    /// Every value, as mission files and `--until` spell it.
    pub const NAMES: [&'static str; 3] = ["first", "half", "last"];

    /// The name used in mission files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Until::First => "first",
            Until::Half => "half",
            Until::Last => "last",
        }
    }

    /// How many of `n` UAVs must be out of energy for the run to stop.
    pub fn threshold(self, n: usize) -> usize {
        match self {
            Until::First => 1.min(n),
            Until::Half => n.div_ceil(2),
            Until::Last => n,
        }
    }
}

impl fmt::Display for Until {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Until {
    type Err = String;

    fn from_str(s: &str) -> Result<Until, String> {
        [Until::First, Until::Half, Until::Last]
            .into_iter()
            .find(|u| u.name() == s)
            .ok_or_else(|| format!("`{s}` is not one of {}", Until::NAMES.join(", ")))
    }
}

/// One UAV running out of energy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Depletion {
    /// The interval it could no longer take part in (0-based): it flew intervals before it.
    pub interval: usize,
    /// The UAV (0-based).
    pub uav: usize,
    /// The energy the interval needed from it (in the cheapest plan without battery limits,
    /// or in the mission's own decision), J.
    pub needed_j: f64,
    /// Its remaining energy, J.
    pub left_j: f64,
}

/// The lifetime of a run: FND, HND and LND with the bits delivered to the base before each.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Lifetime {
    /// Every UAV that ran out, in order.
    pub depletions: Vec<Depletion>,
    /// First node dead: the interval at which the first UAV ran out.
    pub first_depleted: Option<usize>,
    /// Half nodes dead: the interval at which half the UAVs (rounded up) had run out.
    pub half_depleted: Option<usize>,
    /// Last node dead: the interval at which every UAV had run out.
    pub last_depleted: Option<usize>,
    /// Bits delivered to the base per data type index over the whole run (in mapping the
    /// indices are those of each interval's own data types), bit.
    pub delivered_bits: Vec<f64>,
    /// Bits delivered to the base, all types, before FND, HND and LND (`None` where the run
    /// did not get there), bit.
    pub delivered_bits_before: [Option<f64>; 3],
}

impl Lifetime {
    /// The lifetime of `rows` (in interval order) of a fleet of `n` UAVs, packets of
    /// `packet_bits` bit, with the `depletions` of the run.
    pub fn new(n: usize, rows: &[TraceRow], packet_bits: f64, depletions: Vec<Depletion>) -> Self {
        let at = |count: usize| {
            (count >= 1 && count <= depletions.len()).then(|| depletions[count - 1].interval)
        };
        let first_depleted = at(1);
        let half_depleted = at(n.div_ceil(2));
        let last_depleted = at(n);
        let mut delivered_bits: Vec<f64> = Vec::new();
        let mut cumulative = Vec::with_capacity(rows.len() + 1);
        let mut sum = 0.0;
        cumulative.push(0.0);
        for r in rows {
            for l in r.links.iter().filter(|l| l.to.is_base()) {
                if delivered_bits.len() <= l.data_type {
                    delivered_bits.resize(l.data_type + 1, 0.0);
                }
                let bits = l.packets * packet_bits;
                delivered_bits[l.data_type] += bits;
                sum += bits;
            }
            cumulative.push(sum);
        }
        let before = |k: Option<usize>| k.map(|k| cumulative[k.min(rows.len())]);
        Lifetime {
            delivered_bits_before: [
                before(first_depleted),
                before(half_depleted),
                before(last_depleted),
            ],
            first_depleted,
            half_depleted,
            last_depleted,
            delivered_bits,
            depletions,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thresholds_and_names() {
        assert_eq!(Until::First.threshold(5), 1);
        assert_eq!(Until::Half.threshold(5), 3);
        assert_eq!(Until::Half.threshold(4), 2);
        assert_eq!(Until::Last.threshold(5), 5);
        for name in Until::NAMES {
            assert_eq!(name.parse::<Until>().unwrap().name(), name);
        }
        assert!("all"
            .parse::<Until>()
            .unwrap_err()
            .contains("first, half, last"));
    }
}
