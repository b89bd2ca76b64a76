//! Errors of the protocols crate.

/// A strategy name or a protocol parameter that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProtocolError {
    /// The strategy is not one of [`crate::STRATEGY_NAMES`].
    #[error("unknown strategy `{got}`: use one of {}", crate::STRATEGY_NAMES.join(", "))]
    UnknownStrategy {
        /// The name given.
        got: String,
    },
    /// The strategy is decided by the optimiser, not by a protocol.
    #[error("strategy `{0}` is the optimiser's, not a protocol's")]
    NotAProtocol(&'static str),
    /// The cluster-head probability p is not in (0, 1].
    #[error("the cluster-head probability p must lie in (0, 1], got {0}")]
    HeadProbability(f64),
}
