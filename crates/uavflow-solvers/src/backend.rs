//! Run-time choice of a backend by name among those compiled in.

use std::fmt;
use std::str::FromStr;

use crate::error::BackendError;
use crate::solver::Solver;

/// Every backend uavflow knows, whether or not this build includes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Backend {
    /// Exact enumeration of routing forests ([`crate::enumerate::Enumerate`]); always compiled.
    Enumerate,
    /// Exact dynamic programming over sensor subsets ([`crate::dp::Dp`]); always compiled, the
    /// default.
    Dp,
    /// Large fleets split into parts solved by `dp`, with a proven bound
    /// ([`crate::decomp::Decomp`]); always compiled.
    Decomp,
    /// The interval MILP solved by HiGHS (feature `highs`).
    Highs,
    /// The interval MILP solved by the pure-Rust branch and bound on Clarabel (feature
    /// `clarabel`, on by default).
    Bnb,
}

impl Backend {
    /// All backends, compiled in or not.
    pub const ALL: &'static [Backend] = &[
        Backend::Enumerate,
        Backend::Dp,
        Backend::Decomp,
        Backend::Highs,
        Backend::Bnb,
    ];

    /// The name accepted by `--solver`.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Enumerate => "enumerate",
            Backend::Dp => "dp",
            Backend::Decomp => "decomp",
            Backend::Highs => "highs",
            Backend::Bnb => "bnb",
        }
    }

    /// The cargo feature that compiles the backend in (`None`: always compiled).
    pub fn feature(self) -> Option<&'static str> {
        match self {
            Backend::Enumerate | Backend::Dp | Backend::Decomp => None,
            Backend::Highs => Some("highs"),
            Backend::Bnb => Some("clarabel"),
        }
    }

    /// Whether this build includes the backend.
    pub fn is_compiled(self) -> bool {
        match self {
            Backend::Enumerate | Backend::Dp | Backend::Decomp => true,
            Backend::Highs => cfg!(feature = "highs"),
            Backend::Bnb => cfg!(feature = "clarabel"),
        }
    }

    /// The backends this build includes.
    pub fn compiled() -> Vec<Backend> {
        Backend::ALL
            .iter()
            .copied()
            .filter(|b| b.is_compiled())
            .collect()
    }

    /// Whether the backend proves optima (every backend but `decomp`, which gives a plan and a
    /// proven bound with a gap).
    pub fn is_exact(self) -> bool {
        self != Backend::Decomp
    }

    /// The exact backends this build includes (those the parity checks compare).
    pub fn exact() -> Vec<Backend> {
        Backend::compiled()
            .into_iter()
            .filter(|b| b.is_exact())
            .collect()
    }

    /// The default backend of the command line.
    pub fn default_backend() -> Backend {
        Backend::Dp
    }

    /// A solver of this backend with its default settings, or the feature to enable.
    pub fn solver(self) -> Result<Box<dyn Solver>, BackendError> {
        match self {
            Backend::Enumerate => Ok(Box::new(crate::enumerate::Enumerate::default())),
            Backend::Dp => Ok(Box::new(crate::dp::Dp::default())),
            Backend::Decomp => Ok(Box::new(crate::decomp::Decomp::default())),
            #[cfg(feature = "highs")]
            Backend::Highs => Ok(Box::new(crate::highs::Highs::default())),
            #[cfg(not(feature = "highs"))]
            Backend::Highs => Err(BackendError::NotCompiled {
                name: "highs",
                feature: "highs",
            }),
            #[cfg(feature = "clarabel")]
            Backend::Bnb => Ok(Box::new(crate::bnb::Bnb::default())),
            #[cfg(not(feature = "clarabel"))]
            Backend::Bnb => Err(BackendError::NotCompiled {
                name: "bnb",
                feature: "clarabel",
            }),
        }
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Backend {
    type Err = BackendError;

    fn from_str(name: &str) -> Result<Backend, BackendError> {
        match Backend::ALL.iter().find(|b| b.name() == name) {
            Some(&b) if b.is_compiled() => Ok(b),
            Some(&b) => Err(BackendError::NotCompiled {
                name: b.name(),
                feature: b.feature().unwrap_or("default"),
            }),
            None => Err(BackendError::Unknown {
                name: name.to_string(),
                available: Backend::compiled()
                    .iter()
                    .map(|b| b.name())
                    .collect::<Vec<_>>()
                    .join(", "),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for &b in Backend::ALL {
            if b.is_compiled() {
                assert_eq!(b.name().parse::<Backend>(), Ok(b));
            }
        }
    }

    #[test]
    fn backend_not_compiled_in_names_its_feature() {
        for &b in Backend::ALL.iter().filter(|b| !b.is_compiled()) {
            let err = b.name().parse::<Backend>().unwrap_err();
            assert!(err.to_string().contains("--features"), "{err}");
            assert!(b.solver().is_err());
        }
    }

    #[test]
    fn unknown_name_lists_available() {
        let err = "scip".parse::<Backend>().unwrap_err();
        assert!(err.to_string().contains("enumerate"), "{err}");
    }
}
