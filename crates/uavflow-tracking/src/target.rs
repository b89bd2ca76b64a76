//! The target's truth (tmodel): the state X_0 = (x, y, v_x, v_y) moves by
//! X_0(t+1) = F_0 X_0(t) + w_0(t), w_0 ~ N(0, Q_0), with the paper's constant-velocity F_0 and
//! Q_0 as defaults.

use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};

use crate::error::TrackingError;
use crate::linalg;
use crate::rng::Rng;

/// Dimension of the target state X_0 = (x, y, v_x, v_y).
pub const STATE_DIM: usize = 4;

/// A target state or state estimate X_0 = (x, y, v_x, v_y): m, m, m/s, m/s.
pub type State = Vector4<f64>;

/// A 4 x 4 matrix over the state: F_0, Q_0, P or Q (units follow the state's).
pub type StateMatrix = Matrix4<f64>;

/// The paper's decision interval h, s (its F_0 is F_0(h) at this h).
pub const PAPER_INTERVAL_S: f64 = 1.0;

/// The diagonal of the paper's process-noise covariance Q_0: m^2, m^2, (m/s)^2, (m/s)^2.
pub const PAPER_PROCESS_NOISE_DIAG: [f64; STATE_DIM] = [2.0, 2.0, 0.04, 0.04];

/// The target's start position in the paper's simulation settings, m.
pub const PAPER_START_POSITION_M: [f64; 2] = [20.0, 20.0];

/// The target's velocity in the paper's simulation settings (v_x, v_y), m/s.
pub const PAPER_START_VELOCITY_MPS: [f64; 2] = [10.0, 15.0];

/// The paper's start state X_0(1) = (20 m, 20 m, 10 m/s, 15 m/s).
pub fn paper_start() -> State {
    State::new(
        PAPER_START_POSITION_M[0],
        PAPER_START_POSITION_M[1],
        PAPER_START_VELOCITY_MPS[0],
        PAPER_START_VELOCITY_MPS[1],
    )
}

/// The constant-velocity transition over an interval of `interval_s` = h (s),
/// F_0(h) = `[[1, 0, h, 0], [0, 1, 0, h], [0, 0, 1, 0], [0, 0, 0, 1]]`; the paper's F_0 is
/// F_0(1).
pub fn constant_velocity_transition(interval_s: f64) -> StateMatrix {
    let h = interval_s;
    #[rustfmt::skip]
    let f = StateMatrix::new(
        1.0, 0.0, h,   0.0,
        0.0, 1.0, 0.0, h,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
    );
    f
}

/// The paper's process-noise covariance Q_0 = diag(2, 2, 0.04, 0.04) (m^2 and (m/s)^2).
pub fn paper_process_noise() -> StateMatrix {
    StateMatrix::from_diagonal(&Vector4::from(PAPER_PROCESS_NOISE_DIAG))
}

/// The target's motion model (tmodel): transition F_0 and process-noise covariance Q_0 of one
/// interval. Only constructible through checked constructors.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetModel {
    transition: StateMatrix,
    process_noise: StateMatrix,
    /// L with L L^T = Q_0, to draw w_0 = L n from standard normals n.
    noise_factor: StateMatrix,
}

impl TargetModel {
    /// The paper's model: F_0(h) at h = 1 s and Q_0 = diag(2, 2, 0.04, 0.04).
    pub fn paper() -> TargetModel {
        let process_noise = paper_process_noise();
        TargetModel {
            transition: constant_velocity_transition(PAPER_INTERVAL_S),
            noise_factor: StateMatrix::from_diagonal(&process_noise.diagonal().map(f64::sqrt)),
            process_noise,
        }
    }

    /// The constant-velocity model F_0(h) over `interval_s` = h > 0 (s) with process-noise
    /// covariance `process_noise` = Q_0 per interval (m^2, m^2/s, (m/s)^2; not scaled with h).
    pub fn constant_velocity(
        interval_s: f64,
        process_noise: StateMatrix,
    ) -> Result<TargetModel, TrackingError> {
        if !(interval_s.is_finite() && interval_s > 0.0) {
            return Err(TrackingError::Invalid {
                name: "h",
                problem: format!(
                    "the interval must be a positive number of seconds, not {interval_s}"
                ),
            });
        }
        TargetModel::new(constant_velocity_transition(interval_s), process_noise)
    }

    /// A model with any finite transition `transition` = F_0 and a process-noise covariance
    /// `process_noise` = Q_0 that is either diagonal with non-negative entries (zero allowed: no
    /// noise in that coordinate) or symmetric positive definite.
    pub fn new(
        transition: StateMatrix,
        process_noise: StateMatrix,
    ) -> Result<TargetModel, TrackingError> {
        linalg::finite("F_0", transition.iter())?;
        linalg::finite("Q_0", process_noise.iter())?;
        let diagonal =
            (0..STATE_DIM).all(|i| (0..STATE_DIM).all(|j| i == j || process_noise[(i, j)] == 0.0));
        let noise_factor = if diagonal {
            if process_noise.diagonal().iter().any(|&v| v < 0.0) {
                return Err(TrackingError::NotPositiveDefinite { what: "Q_0" });
            }
            StateMatrix::from_diagonal(&process_noise.diagonal().map(f64::sqrt))
        } else {
            linalg::cholesky("Q_0", &process_noise)?.unpack()
        };
        Ok(TargetModel {
            transition,
            process_noise,
            noise_factor,
        })
    }

    /// The state transition F_0 (dimensionless and s entries).
    pub fn transition(&self) -> &StateMatrix {
        &self.transition
    }

    /// The process-noise covariance Q_0 per interval (m^2, m^2/s, (m/s)^2).
    pub fn process_noise(&self) -> &StateMatrix {
        &self.process_noise
    }

    /// One draw of the process noise w_0 ~ N(0, Q_0) as L n, L L^T = Q_0, n four standard
    /// normals from `rng` (m, m, m/s, m/s).
    pub fn sample_noise(&self, rng: &mut Rng) -> State {
        let n = State::from_fn(|_, _| rng.normal());
        self.noise_factor * n
    }
}

/// Whether the truth carries the process noise (model.md, point 13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TruthNoise {
    /// X_0(t+1) = F_0 X_0(t) + w_0(t), w_0 drawn from the seeded generator (`"sampled"`).
    #[default]
    Sampled,
    /// X_0(t+1) = F_0 X_0(t): the truth is deterministic and draws nothing (`"off"`).
    Off,
}

/// The true target: its state X_0(t) and whether it moves with process noise.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetTruth {
    state: State,
    noise: TruthNoise,
}

impl TargetTruth {
    /// The truth starting at `state` = X_0 (m, m, m/s, m/s); refused if not finite.
    pub fn new(state: State, noise: TruthNoise) -> Result<TargetTruth, TrackingError> {
        linalg::finite("X_0", state.iter())?;
        Ok(TargetTruth { state, noise })
    }

    /// The truth at the paper's start (20 m, 20 m, 10 m/s, 15 m/s).
    pub fn paper(noise: TruthNoise) -> TargetTruth {
        TargetTruth {
            state: paper_start(),
            noise,
        }
    }

    /// The true state X_0(t) (m, m, m/s, m/s).
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The true position (x, y), m.
    pub fn position_m(&self) -> [f64; 2] {
        [self.state[0], self.state[1]]
    }

    /// The true velocity (v_x, v_y), m/s.
    pub fn velocity_mps(&self) -> [f64; 2] {
        [self.state[2], self.state[3]]
    }

    /// Whether the truth moves with process noise.
    pub fn noise(&self) -> TruthNoise {
        self.noise
    }

    /// One interval of (tmodel): X_0(t+1) = F_0 X_0(t) + w_0(t); w_0 is drawn from `rng` only
    /// with [`TruthNoise::Sampled`]. Returns the new state (m, m, m/s, m/s).
    pub fn advance(&mut self, model: &TargetModel, rng: &mut Rng) -> State {
        let mut next = model.transition() * self.state;
        if self.noise == TruthNoise::Sampled {
            next += model.sample_noise(rng);
        }
        self.state = next;
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_free_truth_moves_at_constant_velocity() {
        let model = TargetModel::paper();
        let mut truth = TargetTruth::paper(TruthNoise::Off);
        let mut rng = Rng::seed_from_u64(1);
        let before = rng.state();
        for _ in 0..3 {
            truth.advance(&model, &mut rng);
        }
        // Three seconds at (10, 15) m/s from (20, 20): (50, 65).
        assert_eq!(truth.position_m(), [50.0, 65.0]);
        assert_eq!(truth.velocity_mps(), [10.0, 15.0]);
        assert_eq!(rng.state(), before, "the noise-free truth draws nothing");
    }

    #[test]
    fn transition_at_another_interval() {
        // h = 0.5 s: (20, 20) + 0.5 (10, 15) = (25, 27.5).
        let f = constant_velocity_transition(0.5);
        let x = f * paper_start();
        assert_eq!(x, State::new(25.0, 27.5, 10.0, 15.0));
    }

    #[test]
    fn sampled_noise_has_the_covariance_q0() {
        // A full SPD Q_0 (Cholesky branch): [[4, 2, 0, 0], [2, 3, 0, 0], [0, 0, 1, 0.5],
        // [0, 0, 0.5, 1]]. The sample covariance of N draws has entries with standard deviation
        // sqrt((Q_ij^2 + Q_ii Q_jj) / N); for N = 200 000 the largest, for Q_00 = 4, is
        // sqrt(32 / 2e5) = 0.0126, so 6 sigma is 0.076; use 0.08 for every entry.
        #[rustfmt::skip]
        let q0 = StateMatrix::new(
            4.0, 2.0, 0.0, 0.0,
            2.0, 3.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.5,
            0.0, 0.0, 0.5, 1.0,
        );
        let model = TargetModel::new(StateMatrix::identity(), q0).unwrap();
        let mut rng = Rng::seed_from_u64(99);
        let n = 200_000;
        let mut sum = StateMatrix::zeros();
        for _ in 0..n {
            let w = model.sample_noise(&mut rng);
            sum += w * w.transpose();
        }
        let cov = sum / n as f64;
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (cov[(i, j)] - q0[(i, j)]).abs() < 0.08,
                    "({i},{j}): {}",
                    cov[(i, j)]
                );
            }
        }
    }

    #[test]
    fn bad_models_are_refused() {
        let mut q0 = paper_process_noise();
        q0[(0, 0)] = -1.0;
        assert!(TargetModel::constant_velocity(1.0, q0).is_err());
        assert!(TargetModel::constant_velocity(0.0, paper_process_noise()).is_err());
        assert!(TargetModel::constant_velocity(f64::NAN, paper_process_noise()).is_err());
        let mut asym = paper_process_noise();
        asym[(0, 1)] = 0.5;
        assert_eq!(
            TargetModel::new(StateMatrix::identity(), asym),
            Err(TrackingError::NotPositiveDefinite { what: "Q_0" })
        );
        // Zero noise is a valid (noise-free) model.
        assert!(TargetModel::new(StateMatrix::identity(), StateMatrix::zeros()).is_ok());
        assert!(
            TargetTruth::new(State::new(f64::INFINITY, 0.0, 0.0, 0.0), TruthNoise::Off).is_err()
        );
    }
}
