//! The strategies a mission can fly: the optimiser (plain, or with lifetime weights), or one of
//! the protocols.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::ProtocolError;

/// Every strategy's name, as mission files and `--strategy` spell it.
pub const STRATEGY_NAMES: [&str; 7] = [
    "optimal",
    "optimal-lifetime",
    "direct",
    "mte",
    "leach",
    "leach-c",
    "pegasis",
];

/// How each interval's routing is decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    /// The optimiser: the proven least-energy plan of every interval.
    #[default]
    Optimal,
    /// The optimiser with energy weights w_i = e_i(0) / e_i(k) (initial over remaining
    /// battery): the proven least sum_i w_i E_i plan of every interval, which spares the UAVs
    /// whose batteries run low ([`Strategy::energy_weight`]).
    OptimalLifetime,
    /// Every sensor straight to the base.
    Direct,
    /// Minimum transmission energy multi-hop routing.
    Mte,
    /// LEACH: randomised cluster-head rotation.
    Leach,
    /// LEACH-C: centrally chosen cluster heads.
    LeachC,
    /// PEGASIS: a greedy chain with a rotating leader.
    Pegasis,
}

impl Strategy {
    /// Every strategy, in the order of [`STRATEGY_NAMES`].
    pub const ALL: [Strategy; 7] = [
        Strategy::Optimal,
        Strategy::OptimalLifetime,
        Strategy::Direct,
        Strategy::Mte,
        Strategy::Leach,
        Strategy::LeachC,
        Strategy::Pegasis,
    ];

    /// The name used in mission files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Optimal => "optimal",
            Strategy::OptimalLifetime => "optimal-lifetime",
            Strategy::Direct => "direct",
            Strategy::Mte => "mte",
            Strategy::Leach => "leach",
            Strategy::LeachC => "leach-c",
            Strategy::Pegasis => "pegasis",
        }
    }

    /// Whether the optimiser decides (no protocol): `optimal` and `optimal-lifetime`.
    pub fn is_optimal(self) -> bool {
        matches!(self, Strategy::Optimal | Strategy::OptimalLifetime)
    }

    /// The energy weight w_i (dimensionless) this strategy gives a UAV that started the mission
    /// with `initial_j` and has `remaining_j` left (J; `None`: no battery limit). Only
    /// `optimal-lifetime` weighs: w_i = e_i(0) / e_i(k). A UAV without a battery limit, or with
    /// an empty battery (it can spend nothing, so its weight does not matter), gets 1, as every
    /// UAV does under the other strategies.
    pub fn energy_weight(self, initial_j: Option<f64>, remaining_j: Option<f64>) -> f64 {
        match (self, initial_j, remaining_j) {
            (Strategy::OptimalLifetime, Some(e0), Some(e)) if e0 > 0.0 && e > 0.0 => {
                let w = e0 / e;
                if w.is_finite() && w > 0.0 {
                    w
                } else {
                    1.0
                }
            }
            _ => 1.0,
        }
    }
}

impl fmt::Display for Strategy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Strategy {
    type Err = ProtocolError;

    fn from_str(s: &str) -> Result<Strategy, ProtocolError> {
        Strategy::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| ProtocolError::UnknownStrategy { got: s.to_string() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for (s, name) in Strategy::ALL.iter().zip(STRATEGY_NAMES) {
            assert_eq!(s.name(), name);
            assert_eq!(name.parse::<Strategy>().unwrap(), *s);
        }
        let e = "leachc".parse::<Strategy>().unwrap_err().to_string();
        assert!(e.contains("leachc") && e.contains("leach-c"), "{e}");
    }

    #[test]
    fn lifetime_weights_are_initial_over_remaining() {
        let s = Strategy::OptimalLifetime;
        // 10 J at the start, 2.5 J left: 10 / 2.5 = 4; a full battery weighs 1.
        assert_eq!(s.energy_weight(Some(10.0), Some(2.5)), 4.0);
        assert_eq!(s.energy_weight(Some(10.0), Some(10.0)), 1.0);
        // No limit, or nothing left: 1.
        assert_eq!(s.energy_weight(None, None), 1.0);
        assert_eq!(s.energy_weight(Some(10.0), Some(0.0)), 1.0);
        assert_eq!(s.energy_weight(Some(10.0), None), 1.0);
        // Every other strategy weighs 1.
        for other in Strategy::ALL.into_iter().filter(|&x| x != s) {
            assert_eq!(other.energy_weight(Some(10.0), Some(2.5)), 1.0, "{other}");
        }
        assert!(s.is_optimal() && Strategy::Optimal.is_optimal());
    }
}
