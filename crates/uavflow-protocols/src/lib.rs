//! Routing protocols from the sensor-network literature, as a UAV team would run them instead of
//! uavflow's optimiser, on the same energy model: every interval (a protocol's *round*) each
//! gives a [`Plan`] that the model's checker then judges like any solver's plan.
//!
//! - [`Strategy::Direct`]: every sensor sends its own data straight to the base (the paper's
//!   baseline).
//! - [`Strategy::Mte`]: minimum transmission energy routing: each stream follows the cheapest
//!   multi-hop path to the base, the cost of a hop i -> j per bit being eps_t + eps_rf d_ij^beta,
//!   plus eps_r when j is a UAV ([`mte`]).
//! - [`Strategy::Leach`]: LEACH (Heinzelman, Chandrakasan and Balakrishnan 2000): randomised
//!   cluster-head rotation with probability p and threshold T(n) ([`leach`]).
//! - [`Strategy::LeachC`]: LEACH-C (Heinzelman et al. 2002): heads chosen centrally among the
//!   UAVs with at least the average remaining energy, by the least total transmit distance
//!   ([`leach`]).
//! - [`Strategy::Pegasis`]: PEGASIS (Lindsey and Raghavendra 2002): a greedy chain from the UAV
//!   farthest from the base, data passed and fused along it, the leader rotating every round
//!   ([`pegasis`]).
//!
//! Each protocol fixes a *topology* (every UAV's next hop); every sensed stream follows it to
//! the base ([`topology`]), and the model's (3a) and (ai) do the rest: a UAV where two or more
//! streams of a type meet (its own counted) aggregates them with gamma_z, as the clustering
//! protocols' heads and PEGASIS's chain do; so in `mte` too, streams whose cheapest paths meet
//! are aggregated there (the model has no relay that merges without aggregating). A UAV with
//! no energy left (a remaining battery of 0 J) is never a head or a relay.
//!
//! [`Ruled`] wraps a protocol with the fallback every strategy shares: a plan that breaks a
//! constraint ((bw), a battery) is replaced by the direct plan, and the reason is kept for the
//! trace.
//!
//! ```
//! use uavflow_model::{evaluate, Snapshot};
//! use uavflow_protocols::{Ruled, Strategy};
//!
//! let problem = Snapshot::parse_problem(r#"{
//!   "uavs": [ { "position": [400.0, 0.0] }, { "position": [200.0, 0.0] } ],
//!   "base": [0.0, 0.0],
//!   "data_types": [ { "gamma": 0.7, "sensing_rate": 5.0 } ],
//!   "sensors": [ [0], [0] ],
//!   "radio": { "packet_bits": 1024, "bandwidth_bps": 20000.0, "interval_s": 1.0,
//!     "sense_j_per_bit": 5e-8, "process_j_per_bit": 1e-8, "receive_j_per_bit": 1.35e-7,
//!     "transmit_j_per_bit": 4.5e-8, "amplifier_j_per_bit_m_beta": 1e-10,
//!     "path_loss_exponent": 2.0 } }"#)?;
//! let mut pegasis = Ruled::new("pegasis".parse::<Strategy>()?, 7)?;
//! let ruled = pegasis.plan(0, &problem);
//! // The chain runs from the far UAV 0 to UAV 1; round 0's leader is the chain's first UAV.
//! assert!(evaluate(&problem, &ruled.plan).is_feasible());
//! assert!(ruled.fallback.is_none());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
pub mod leach;
pub mod mte;
pub mod pegasis;
mod ruled;
mod strategy;
pub mod topology;

pub use error::ProtocolError;
pub use ruled::{Ruled, RuledPlan};
pub use strategy::{Strategy, STRATEGY_NAMES};

use uavflow_model::{Plan, Problem};

/// A routing protocol: the plan of each round from the round's problem (positions and the
/// remaining batteries at its start).
pub trait Protocol {
    /// The protocol's name, as the strategy is spelt (`leach-c`).
    fn name(&self) -> &'static str;

    /// The plan of round `round` (0, 1, ...) for `problem`; it may break (bw) or a battery,
    /// which the caller checks.
    fn plan(&mut self, round: usize, problem: &Problem) -> Plan;
}
