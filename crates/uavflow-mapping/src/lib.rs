//! The area-mapping mission of uavflow (paper section "Area mapping"): a fleet surveys the
//! rectangle [0, T] x [0, W] along lawn-mower lanes, and at the start of every decision interval
//! the overlap of the UAVs' footprints fixes the data types and sensors c_0iz (sensorAss) of the
//! interval's [`Problem`](uavflow_model::Problem).
//!
//! - [`lanes`]: N_l = ceil(T / (2 zeta r_s)) + 1 lanes 2 zeta r_s apart, lane 1 at x = 0; UAV i
//!   flies lanes i, i + n, i + 2n, ... in alternating directions.
//! - [`guidance`]: the straight-line vector field of Nelson et al. (2007) with the paper's
//!   transition boundary tau and entry angle chi, and its heading command.
//! - [`kinematics`]: unicycle at constant speed with a turn-rate limit, integrated exactly.
//! - [`overlap`] and [`sensing`]: data types from maximal cliques of the overlap graph, or the
//!   paper's stipulated chain / all-overlap cases; gamma = zeta or 1 - zeta ([`GammaRule`]).
//! - [`Survey`]: the state between intervals; [`Survey::problem`] builds the interval,
//!   [`Survey::advance`] flies it. It implements [`uavflow_mission::Mission`], so the simulation
//!   runner (`uavflow-sim`) flies it with any solver; the survey never solves anything.
//! - [`figures`]: the vector field of the paper's figure, as SVG.
//!
//! ```
//! use uavflow_mapping::{MappingConfig, Survey};
//! let mut mission = Survey::new(MappingConfig::default())?;
//! // The paper's setting: 31 lanes 100 m apart, UAVs at the bottom of lanes 1-3.
//! assert_eq!(mission.lanes().lanes().len(), 31);
//! let problem = mission.problem(&[])?.expect("the mission has just started");
//! assert_eq!(problem.uavs()[1].position, [100.0, 0.0]);
//! assert_eq!(problem.m(), 2); // the chain case for zeta = 0.5
//! mission.advance();
//! assert_eq!(mission.time_s(), 5.0);
//! # Ok::<(), uavflow_mapping::MappingError>(())
//! ```

mod config;
mod documented;
mod error;
pub mod figures;
pub mod guidance;
pub mod kinematics;
pub mod lanes;
mod mission;
pub mod overlap;
mod radio;
pub mod sensing;
mod survey;

pub use config::{
    GammaRule, GuidanceConfig, MappingConfig, Region, Strategy, TypeRule, MAX_FLIGHT_S, MAX_LANES,
    MAX_UAVS,
};
pub use error::MappingError;
pub use radio::{RadioConfig, PAPER_RADIO};
pub use survey::Survey;
