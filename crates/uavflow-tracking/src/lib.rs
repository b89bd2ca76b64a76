//! The target-tracking layer of uavflow (paper section "Target Tracking"): the target's motion
//! (tmodel), the range-dependent sensor (smodel) and the information filter with multi-sensor
//! fusion (es1n), (es2n), with the paper's values as defaults.
//!
//! - [`rng`]: a seeded xoshiro256** generator with uniform and normal samples and a restorable
//!   state, so that runs can be resumed exactly.
//! - [`target`]: the truth X_0(t+1) = F_0(h) X_0(t) + w_0(t), w_0 ~ N(0, Q_0), seeded or
//!   noise-free ([`TruthNoise`]); the paper's h = 1 s, Q_0 = diag(2, 2, 0.04, 0.04) and start
//!   (20 m, 20 m, 10 m/s, 15 m/s).
//! - [`sensor`]: Z_i = H X_0 + nu_i with R_i = K d_i^beta I (K = 1e-6, beta = 2), drawn at the
//!   true distance and weighed by the filter at the distance to its estimate.
//! - [`filter`]: the information filter in information form (hat q, Q), its prediction and
//!   estimation steps, NEES, and the information contribution tr{H^T log(R^-1) H} of (infocon).
//! - [`Tracker`]: the paper's tracking mission as a `uavflow_mission::Mission` (the optimiser
//!   chooses sensors, routing and motion every interval against the filter's prediction), with
//!   its [`TrackingConfig`] (the paper's setting by default) and the [`pursuit`] rule a team
//!   would fly without the optimiser.
//! - [`History`]: what the tracker keeps of every finished interval ([`Tracker::history`]),
//!   and [`figures`] drawn from it (trajectories, position error, batteries).
//!
//! One estimation and one prediction with the paper's matrices, from the paper's start
//! hat q(1|0) = 0, Q(1|0) = I:
//!
//! ```
//! use uavflow_tracking::{InformationFilter, Rng, SensorModel, TargetModel, TargetTruth, TruthNoise};
//!
//! let model = TargetModel::paper();
//! let sensor = SensorModel::paper();
//! let mut truth = TargetTruth::paper(TruthNoise::Off); // at (20, 20) m, moving at (10, 15) m/s
//! let mut rng = Rng::seed_from_u64(7);
//! let mut filter = InformationFilter::paper(); // estimate at the origin, P = I
//!
//! // t = 1: a UAV at (0, 100) m measures the target 82.5 m away (noise sd 1e-3 * 82.5 m).
//! // The filter weighs it with R at the distance to its own estimate, (0, 100) to (0, 0):
//! // R = 1e-6 * 100^2 I = 0.01 I, so (es2) gives Q(1|1) = diag(101, 101, 1, 1) and (es1)
//! // hat x = 100 z / 101, about 0.99 * 20 = 19.8 m.
//! let uav = [0.0, 100.0];
//! let z = sensor.measure(uav, truth.state(), &mut rng)?;
//! let observation = sensor.observation(z, uav, filter.position_m())?;
//! filter.fuse(&[observation])?;
//! assert!((filter.position_m()[0] - 19.8).abs() < 0.5);
//! assert!((filter.position_covariance_trace() - 2.0 / 101.0).abs() < 1e-12);
//!
//! // Prediction to t = 2: the velocity is still the prior's 0 m/s, so the predicted position
//! // stays put, and P_xx(2|1) = 1/101 + 1 + 2 (estimate, velocity and Q_0 variances).
//! filter.predict(&model)?;
//! truth.advance(&model, &mut rng);
//! assert!((filter.position_m()[0] - 19.8).abs() < 0.5);
//! assert!((filter.covariance()[(0, 0)] - (1.0 / 101.0 + 3.0)).abs() < 1e-12);
//! assert_eq!(truth.position_m(), [30.0, 35.0]);
//! # Ok::<(), uavflow_tracking::TrackingError>(())
//! ```

mod config;
mod documented;
mod error;
pub mod figures;
pub mod filter;
mod history;
mod linalg;
mod mission;
pub mod pursuit;
pub mod rng;
pub mod sensor;
pub mod target;

pub use config::{Information, ProcessNoise, Strategy, TrackingConfig};
pub use error::TrackingError;
pub use filter::{info_contribution, FilterState, InformationFilter};
pub use history::{History, IntervalHistory};
pub use mission::{nees_band, Tracker};
/// The linear-algebra crate of the public types ([`State`], [`StateMatrix`], R_i and Z_i).
pub use nalgebra;
pub use rng::Rng;
pub use sensor::{distance_m, Observation, SensorModel, INFO_CLIP_M};
pub use target::{State, StateMatrix, TargetModel, TargetTruth, TruthNoise, STATE_DIM};
