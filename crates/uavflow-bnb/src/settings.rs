//! Solver settings: limits, gaps, tolerances, branching and node-selection rules, the builder
//! and validation.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use crate::error::SettingsError;

/// How pseudo-costs of a variable are obtained before they are reliable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PseudoCostInit {
    /// Solve both child relaxations of up to `max_candidates` unreliable candidates per node
    /// (most fractional first) and record the observed gains.
    StrongBranching {
        /// Maximum number of unreliable candidates evaluated per node (>= 1).
        max_candidates: usize,
    },
    /// Unreliable directions use the average pseudo-cost of all observed variables; while no
    /// pseudo-cost has been observed at all, branch on the most fractional variable.
    MostFractional,
}

/// Branching-variable selection rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BranchingRule {
    /// The integer variable whose fractional part is closest to 1/2 (ties: lowest index).
    MostFractional,
    /// Pseudo-cost branching with the product score `max(g-,eps) * max(g+,eps)`.
    PseudoCost {
        /// Observations per direction after which a variable's pseudo-cost is trusted.
        reliability: u32,
        /// What to do for variables that are not reliable yet.
        init: PseudoCostInit,
    },
}

/// Order in which open nodes are processed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeSelection {
    /// Always the open node with the smallest bound (ties: deepest, then oldest).
    BestBound,
    /// Best bound, but dive depth-first (always into the child nearest to the relaxation value)
    /// while no incumbent exists, and afterwards start a dive every `period` nodes.
    BestBoundWithDives {
        /// Nodes between two dives once an incumbent exists (>= 1).
        period: u64,
    },
}

/// Tolerances handed to Clarabel for each relaxation; the node bound safety margin is derived
/// from `tol_gap_abs` / `tol_gap_rel` (see the `relax` module).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelaxationSettings {
    /// Clarabel absolute duality-gap tolerance. Default `1e-8`.
    pub tol_gap_abs: f64,
    /// Clarabel relative duality-gap tolerance. Default `1e-8`.
    pub tol_gap_rel: f64,
    /// Clarabel primal/dual feasibility tolerance. Default `1e-8`.
    pub tol_feas: f64,
    /// Clarabel absolute infeasibility-certificate tolerance. Default `1e-8`.
    pub tol_infeas_abs: f64,
    /// Clarabel relative infeasibility-certificate tolerance. Default `1e-8`.
    pub tol_infeas_rel: f64,
    /// Clarabel interior-point iteration limit per relaxation. Default `200`.
    pub max_iter: u32,
}

impl Default for RelaxationSettings {
    fn default() -> Self {
        Self {
            tol_gap_abs: 1e-8,
            tol_gap_rel: 1e-8,
            tol_feas: 1e-8,
            tol_infeas_abs: 1e-8,
            tol_infeas_rel: 1e-8,
            max_iter: 200,
        }
    }
}

/// A flag that, once raised (set to true) from another thread, ends the search as its time
/// limit would: the answer keeps the incumbent and the bound reached. Equal when it is the
/// same flag.
#[derive(Debug, Clone)]
pub struct StopFlag(pub Arc<AtomicBool>);

impl StopFlag {
    /// Whether the flag has been raised.
    pub fn raised(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

impl PartialEq for StopFlag {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Branch-and-bound settings. Construct with [`Settings::default`] or [`Settings::builder`];
/// [`crate::solve`] calls [`Settings::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Wall-clock limit for the whole search. Default `None` (unlimited).
    pub time_limit: Option<Duration>,
    /// Maximum number of explored nodes. Default `None` (unlimited).
    pub node_limit: Option<u64>,
    /// Stop request, checked wherever the time limit is. Default `None`.
    pub stop: Option<StopFlag>,
    /// Relative gap: a node is pruned when `bound >= incumbent - max(abs_gap, rel_gap*|incumbent|)`.
    /// Default `1e-6`.
    pub rel_gap: f64,
    /// Absolute gap, see `rel_gap`. Default `1e-9`.
    pub abs_gap: f64,
    /// An integer variable is integral when `|x - round(x)| <= integrality_tol`, in `(0, 0.5)`.
    /// Default `1e-6`.
    pub integrality_tol: f64,
    /// Feasibility tolerance of candidate points and of propagation (relative, see
    /// [`crate::Problem::check_point`]). Default `1e-6`.
    pub feasibility_tol: f64,
    /// Clarabel tolerances. Default [`RelaxationSettings::default`].
    pub relaxation: RelaxationSettings,
    /// Branching rule. Default pseudo-cost, reliability 4, strong-branching init with 8 candidates.
    pub branching: BranchingRule,
    /// Node selection. Default best bound, diving until an incumbent exists and then every
    /// 1000 nodes (on routing-like MILPs frequent dives cost up to 2.5x more nodes).
    pub node_selection: NodeSelection,
    /// Maximum rounds of bound propagation per node (0 disables it). Default `20`.
    pub propagation_rounds: u32,
    /// Scale objective, rows and continuous columns before calling Clarabel. Default `true`.
    pub scaling: bool,
    /// Try nearest-integer rounding at every node and a fix-and-resolve repair at the root.
    /// Default `true`.
    pub rounding_heuristic: bool,
    /// Print progress to standard error. Default `false`.
    pub verbose: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            time_limit: None,
            node_limit: None,
            stop: None,
            rel_gap: 1e-6,
            abs_gap: 1e-9,
            integrality_tol: 1e-6,
            feasibility_tol: 1e-6,
            relaxation: RelaxationSettings::default(),
            branching: BranchingRule::PseudoCost {
                reliability: 4,
                init: PseudoCostInit::StrongBranching { max_candidates: 8 },
            },
            node_selection: NodeSelection::BestBoundWithDives { period: 1000 },
            propagation_rounds: 20,
            scaling: true,
            rounding_heuristic: true,
            verbose: false,
        }
    }
}

fn nonneg(field: &'static str, v: f64) -> Result<(), SettingsError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(SettingsError::OutOfRange {
            field,
            value: v,
            expected: "finite and >= 0",
        })
    }
}

fn positive_small(
    field: &'static str,
    v: f64,
    max: f64,
    expected: &'static str,
) -> Result<(), SettingsError> {
    if v.is_finite() && v > 0.0 && v < max {
        Ok(())
    } else {
        Err(SettingsError::OutOfRange {
            field,
            value: v,
            expected,
        })
    }
}

impl Settings {
    /// A builder starting from the defaults.
    pub fn builder() -> SettingsBuilder {
        SettingsBuilder {
            s: Settings::default(),
        }
    }

    /// The pruning tolerance `max(abs_gap, rel_gap * |incumbent|)`.
    pub fn gap_tolerance(&self, incumbent: f64) -> f64 {
        self.abs_gap.max(self.rel_gap * incumbent.abs())
    }

    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), SettingsError> {
        nonneg("rel_gap", self.rel_gap)?;
        nonneg("abs_gap", self.abs_gap)?;
        positive_small("integrality_tol", self.integrality_tol, 0.5, "in (0, 0.5)")?;
        positive_small("feasibility_tol", self.feasibility_tol, 1.0, "in (0, 1)")?;
        let r = &self.relaxation;
        for (f, v) in [
            ("relaxation.tol_gap_abs", r.tol_gap_abs),
            ("relaxation.tol_gap_rel", r.tol_gap_rel),
            ("relaxation.tol_feas", r.tol_feas),
            ("relaxation.tol_infeas_abs", r.tol_infeas_abs),
            ("relaxation.tol_infeas_rel", r.tol_infeas_rel),
        ] {
            positive_small(f, v, 1.0, "in (0, 1)")?;
        }
        if r.max_iter == 0 {
            return Err(SettingsError::ZeroCount {
                field: "relaxation.max_iter",
            });
        }
        if let BranchingRule::PseudoCost {
            init: PseudoCostInit::StrongBranching { max_candidates: 0 },
            ..
        } = self.branching
        {
            return Err(SettingsError::ZeroCount {
                field: "branching.max_candidates",
            });
        }
        if let NodeSelection::BestBoundWithDives { period: 0 } = self.node_selection {
            return Err(SettingsError::ZeroCount {
                field: "node_selection.period",
            });
        }
        Ok(())
    }
}

/// Fluent builder for [`Settings`]; [`SettingsBuilder::build`] validates.
#[derive(Debug, Clone)]
pub struct SettingsBuilder {
    s: Settings,
}

impl SettingsBuilder {
    /// Sets [`Settings::time_limit`].
    pub fn time_limit(mut self, limit: Duration) -> Self {
        self.s.time_limit = Some(limit);
        self
    }
    /// Sets [`Settings::stop`].
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> Self {
        self.s.stop = Some(StopFlag(flag));
        self
    }
    /// Sets [`Settings::node_limit`].
    pub fn node_limit(mut self, limit: u64) -> Self {
        self.s.node_limit = Some(limit);
        self
    }
    /// Sets [`Settings::rel_gap`].
    pub fn rel_gap(mut self, v: f64) -> Self {
        self.s.rel_gap = v;
        self
    }
    /// Sets [`Settings::abs_gap`].
    pub fn abs_gap(mut self, v: f64) -> Self {
        self.s.abs_gap = v;
        self
    }
    /// Sets [`Settings::integrality_tol`].
    pub fn integrality_tol(mut self, v: f64) -> Self {
        self.s.integrality_tol = v;
        self
    }
    /// Sets [`Settings::feasibility_tol`].
    pub fn feasibility_tol(mut self, v: f64) -> Self {
        self.s.feasibility_tol = v;
        self
    }
    /// Sets [`Settings::relaxation`].
    pub fn relaxation(mut self, v: RelaxationSettings) -> Self {
        self.s.relaxation = v;
        self
    }
    /// Sets [`Settings::branching`].
    pub fn branching(mut self, v: BranchingRule) -> Self {
        self.s.branching = v;
        self
    }
    /// Sets [`Settings::node_selection`].
    pub fn node_selection(mut self, v: NodeSelection) -> Self {
        self.s.node_selection = v;
        self
    }
    /// Sets [`Settings::propagation_rounds`].
    pub fn propagation_rounds(mut self, v: u32) -> Self {
        self.s.propagation_rounds = v;
        self
    }
    /// Sets [`Settings::scaling`].
    pub fn scaling(mut self, v: bool) -> Self {
        self.s.scaling = v;
        self
    }
    /// Sets [`Settings::rounding_heuristic`].
    pub fn rounding_heuristic(mut self, v: bool) -> Self {
        self.s.rounding_heuristic = v;
        self
    }
    /// Sets [`Settings::verbose`].
    pub fn verbose(mut self, v: bool) -> Self {
        self.s.verbose = v;
        self
    }
    /// Validates and returns the settings.
    pub fn build(self) -> Result<Settings, SettingsError> {
        self.s.validate()?;
        Ok(self.s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate() {
        assert!(Settings::default().validate().is_ok());
        assert_eq!(Settings::default().rel_gap, 1e-6);
        assert_eq!(Settings::default().abs_gap, 1e-9);
        assert_eq!(Settings::default().integrality_tol, 1e-6);
        assert!(!Settings::default().verbose);
    }

    #[test]
    fn rejects_bad_values() {
        assert!(matches!(
            Settings::builder().rel_gap(f64::NAN).build(),
            Err(SettingsError::OutOfRange {
                field: "rel_gap",
                ..
            })
        ));
        assert!(Settings::builder().integrality_tol(0.5).build().is_err());
        assert!(Settings::builder().feasibility_tol(0.0).build().is_err());
        assert!(Settings::builder()
            .node_selection(NodeSelection::BestBoundWithDives { period: 0 })
            .build()
            .is_err());
        let r = RelaxationSettings {
            max_iter: 0,
            ..Default::default()
        };
        assert!(matches!(
            Settings::builder().relaxation(r).build(),
            Err(SettingsError::ZeroCount {
                field: "relaxation.max_iter"
            })
        ));
        let b = BranchingRule::PseudoCost {
            reliability: 1,
            init: PseudoCostInit::StrongBranching { max_candidates: 0 },
        };
        assert!(Settings::builder().branching(b).build().is_err());
    }

    #[test]
    fn gap_tolerance_is_max_of_abs_and_rel() {
        let s = Settings::default();
        assert_eq!(s.gap_tolerance(0.0), 1e-9);
        assert_eq!(s.gap_tolerance(-1e4), 1e-2);
    }
}
