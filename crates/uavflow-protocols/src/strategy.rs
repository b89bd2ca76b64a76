//! The strategies a mission can fly: the optimiser, or one of the protocols.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::ProtocolError;

/// Every strategy's name, as mission files and `--strategy` spell it.
pub const STRATEGY_NAMES: [&str; 6] = ["optimal", "direct", "mte", "leach", "leach-c", "pegasis"];

/// How each interval's routing is decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    /// The optimiser: the proven least-energy plan of every interval.
    #[default]
    Optimal,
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
    pub const ALL: [Strategy; 6] = [
        Strategy::Optimal,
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
            Strategy::Direct => "direct",
            Strategy::Mte => "mte",
            Strategy::Leach => "leach",
            Strategy::LeachC => "leach-c",
            Strategy::Pegasis => "pegasis",
        }
    }

    /// Whether the optimiser decides (no protocol).
    pub fn is_optimal(self) -> bool {
        self == Strategy::Optimal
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
}
