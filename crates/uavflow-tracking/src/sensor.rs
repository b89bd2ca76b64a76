//! The sensor model (smodel): Z_i = H X_0 + nu_i, H the first `observed_dims` coordinates,
//! nu_i ~ N(0, R_i), R_i = K d_i^beta I with d_i the sensor's distance to the target, clipped
//! at [`INFO_CLIP_M`].
//!
//! Measurements are drawn at the true distance ([`SensorModel::measure`]); the filter weighs
//! them with R_i at the distance it can compute, sensor to estimate
//! ([`SensorModel::observation`]; model.md, point 11).

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
pub use uavflow_model::INFO_CLIP_M;

use crate::error::TrackingError;
use crate::linalg;
use crate::rng::Rng;
use crate::target::{State, StateMatrix, STATE_DIM};

/// The paper's distance-independent noise coefficient K(t) = 1e-6 I (the scalar k of K = k I;
/// m^(2 - beta), so that R is in m^2).
pub const PAPER_NOISE_COEFF: f64 = 1e-6;

/// The paper's distance exponent beta of R_i = K d^beta (dimensionless).
pub const PAPER_NOISE_EXPONENT: f64 = 2.0;

/// The number of state coordinates the paper's H observes: the position (x, y).
pub const PAPER_OBSERVED_DIMS: usize = 2;

/// Euclidean distance between two points `a` and `b` of the plane, m.
pub fn distance_m(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// A range-dependent sensor (smodel): H = [I_m 0] observes the first m = `observed_dims`
/// state coordinates with noise covariance R_i = K max(d_i, 1 m)^beta I_m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SensorModel {
    /// The scalar k of K = k I (the paper's K(t)), m^(2 - beta); positive.
    pub noise_coeff: f64,
    /// The distance exponent beta (dimensionless).
    pub noise_exponent: f64,
    /// The number m of leading state coordinates H observes, 1..=4.
    pub observed_dims: usize,
}

impl Default for SensorModel {
    fn default() -> SensorModel {
        SensorModel::paper()
    }
}

impl SensorModel {
    /// The paper's sensor: K = 1e-6 I, beta = 2, H observes (x, y).
    pub fn paper() -> SensorModel {
        SensorModel {
            noise_coeff: PAPER_NOISE_COEFF,
            noise_exponent: PAPER_NOISE_EXPONENT,
            observed_dims: PAPER_OBSERVED_DIMS,
        }
    }

    /// `Ok` if k is positive and finite, beta finite and 1 <= m <= 4.
    pub fn validate(&self) -> Result<(), TrackingError> {
        if !(self.noise_coeff.is_finite() && self.noise_coeff > 0.0) {
            return Err(TrackingError::Invalid {
                name: "K",
                problem: format!(
                    "the noise coefficient must be positive, not {}",
                    self.noise_coeff
                ),
            });
        }
        if !self.noise_exponent.is_finite() {
            return Err(TrackingError::Invalid {
                name: "beta",
                problem: format!(
                    "the distance exponent must be finite, not {}",
                    self.noise_exponent
                ),
            });
        }
        if !(1..=STATE_DIM).contains(&self.observed_dims) {
            return Err(TrackingError::Invalid {
                name: "observed_dims",
                problem: format!(
                    "H observes between 1 and {STATE_DIM} coordinates, not {}",
                    self.observed_dims
                ),
            });
        }
        Ok(())
    }

    /// The observation matrix H = [I_m 0] (m x 4, dimensionless).
    pub fn observation_matrix(&self) -> Result<DMatrix<f64>, TrackingError> {
        self.validate()?;
        Ok(DMatrix::identity(self.observed_dims, STATE_DIM))
    }

    /// The measurement noise covariance R = K max(d, 1 m)^beta I_m at distance `d_m` (m) from
    /// the target (m^2 for positions).
    pub fn noise_covariance(&self, d_m: f64) -> Result<DMatrix<f64>, TrackingError> {
        self.validate()?;
        if !(d_m.is_finite() && d_m >= 0.0) {
            return Err(TrackingError::Invalid {
                name: "d_i",
                problem: format!("a distance must be a non-negative number of metres, not {d_m}"),
            });
        }
        let variance = self.noise_coeff * d_m.max(INFO_CLIP_M).powf(self.noise_exponent);
        if !(variance.is_finite() && variance > 0.0) {
            return Err(TrackingError::NotPositiveDefinite { what: "R_i" });
        }
        Ok(DMatrix::from_diagonal_element(
            self.observed_dims,
            self.observed_dims,
            variance,
        ))
    }

    /// One measurement (smodel) Z_i = H X_0 + nu_i of the true state `truth` by a sensor at
    /// `sensor_m` (m): nu_i ~ N(0, R_i) with R_i at the true distance, drawn from `rng`
    /// (m for positions).
    pub fn measure(
        &self,
        sensor_m: [f64; 2],
        truth: &State,
        rng: &mut Rng,
    ) -> Result<DVector<f64>, TrackingError> {
        linalg::finite("sensor position", sensor_m.iter())?;
        linalg::finite("X_0", truth.iter())?;
        let d = distance_m(sensor_m, [truth[0], truth[1]]);
        let r = self.noise_covariance(d)?;
        let sd = r[(0, 0)].sqrt();
        Ok(DVector::from_fn(self.observed_dims, |i, _| {
            truth[i] + sd * rng.normal()
        }))
    }

    /// The observation the filter fuses for the measurement `z` = Z_i of a sensor at
    /// `sensor_m` (m), weighted with R_i at the sensor's distance to `estimate_m` (m), the
    /// position the filter expects the target at.
    pub fn observation(
        &self,
        z: DVector<f64>,
        sensor_m: [f64; 2],
        estimate_m: [f64; 2],
    ) -> Result<Observation, TrackingError> {
        linalg::finite("sensor position", sensor_m.iter())?;
        linalg::finite("estimated position", estimate_m.iter())?;
        let r = self.noise_covariance(distance_m(sensor_m, estimate_m))?;
        Observation::new(z, r)
    }
}

/// One sensor's contribution to the estimation step (es1n), (es2n): the measurement Z_i with
/// its covariance R_i, stored as H^T R_i^-1 Z_i and H^T R_i^-1 H. H = [I_m 0], m the length of
/// Z_i. Only constructible through [`Observation::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    z: DVector<f64>,
    noise: DMatrix<f64>,
    info_vector: State,
    info_matrix: StateMatrix,
}

impl Observation {
    /// The observation of the first m = len(`z`) state coordinates, `z` = Z_i (m for
    /// positions), with symmetric positive definite m x m noise covariance `noise` = R_i
    /// (m^2 for positions).
    pub fn new(z: DVector<f64>, noise: DMatrix<f64>) -> Result<Observation, TrackingError> {
        let m = z.len();
        if !(1..=STATE_DIM).contains(&m) {
            return Err(TrackingError::Dimension {
                what: "Z_i",
                expected: format!("1 to {STATE_DIM} entries"),
                got: m.to_string(),
            });
        }
        if noise.shape() != (m, m) {
            return Err(TrackingError::Dimension {
                what: "R_i",
                expected: format!("{m} x {m} (as Z_i)"),
                got: format!("{} x {}", noise.nrows(), noise.ncols()),
            });
        }
        linalg::finite("Z_i", z.iter())?;
        let chol = linalg::cholesky("R_i", &noise)?;
        let r_inv = linalg::symmetrize(chol.inverse());
        let r_inv_z = chol.solve(&z);
        linalg::finite("R_i^-1", r_inv.iter())?;
        linalg::finite("R_i^-1 Z_i", r_inv_z.iter())?;
        let mut info_vector = State::zeros();
        let mut info_matrix = StateMatrix::zeros();
        for i in 0..m {
            info_vector[i] = r_inv_z[i];
            for j in 0..m {
                info_matrix[(i, j)] = r_inv[(i, j)];
            }
        }
        Ok(Observation {
            z,
            noise,
            info_vector,
            info_matrix,
        })
    }

    /// The measurement Z_i (m for positions).
    pub fn z(&self) -> &DVector<f64> {
        &self.z
    }

    /// The noise covariance R_i (m^2 for positions).
    pub fn noise(&self) -> &DMatrix<f64> {
        &self.noise
    }

    /// The number m of observed coordinates.
    pub fn dims(&self) -> usize {
        self.z.len()
    }

    /// The information vector H^T R_i^-1 Z_i this observation adds in (es1n) (1/m for
    /// positions).
    pub fn info_vector(&self) -> &State {
        &self.info_vector
    }

    /// The information matrix H^T R_i^-1 H this observation adds in (es2n) (1/m^2 for
    /// positions).
    pub fn info_matrix(&self) -> &StateMatrix {
        &self.info_matrix
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_covariance_by_hand() {
        let s = SensorModel::paper();
        // 1e-6 * 100^2 = 1e-2 m^2 at 100 m; 1e-6 * 1^2 below the 1 m clip.
        let r = s.noise_covariance(100.0).unwrap();
        assert_eq!(r.shape(), (2, 2));
        assert!((r[(0, 0)] - 1e-2).abs() < 1e-15 && r[(0, 1)] == 0.0);
        assert_eq!(s.noise_covariance(0.25).unwrap()[(1, 1)], 1e-6);
        assert!(s.noise_covariance(-1.0).is_err());
        assert!(s.noise_covariance(f64::NAN).is_err());
        let h = s.observation_matrix().unwrap();
        assert_eq!(
            h,
            DMatrix::from_row_slice(2, 4, &[1., 0., 0., 0., 0., 1., 0., 0.])
        );
    }

    #[test]
    fn bad_sensor_models_are_refused() {
        let bad = [
            SensorModel {
                noise_coeff: 0.0,
                ..SensorModel::paper()
            },
            SensorModel {
                noise_exponent: f64::NAN,
                ..SensorModel::paper()
            },
            SensorModel {
                observed_dims: 0,
                ..SensorModel::paper()
            },
            SensorModel {
                observed_dims: 5,
                ..SensorModel::paper()
            },
        ];
        for s in bad {
            assert!(s.validate().is_err(), "{s:?}");
            assert!(s.noise_covariance(10.0).is_err());
        }
    }

    #[test]
    fn measurements_scatter_with_r_at_the_true_distance() {
        // Sensor 300 m from the truth: R = 1e-6 * 9e4 = 0.09 m^2, sd 0.3 m. The sample mean of
        // N = 20 000 draws has sd 0.3 / sqrt(N) = 2.12e-3 m (5 sigma: 1.06e-2 m); the sample
        // variance has sd 0.09 sqrt(2 / N) = 9.0e-4 m^2 (5 sigma: 4.5e-3 m^2).
        let s = SensorModel::paper();
        let truth = State::new(20.0, 20.0, 10.0, 15.0);
        let mut rng = Rng::seed_from_u64(5);
        let n = 20_000;
        let zs: Vec<DVector<f64>> = (0..n)
            .map(|_| s.measure([320.0, 20.0], &truth, &mut rng).unwrap())
            .collect();
        for axis in 0..2 {
            let mean = zs.iter().map(|z| z[axis]).sum::<f64>() / n as f64;
            let var = zs.iter().map(|z| (z[axis] - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            assert!((mean - 20.0).abs() < 1.06e-2, "axis {axis} mean {mean}");
            assert!((var - 0.09).abs() < 4.5e-3, "axis {axis} variance {var}");
        }
    }

    #[test]
    fn observation_information_by_hand() {
        // R = [[2, 1], [1, 2]]: R^-1 = [[2, -1], [-1, 2]] / 3; Z = (3, 6):
        // R^-1 Z = ((6 - 6) / 3, (-3 + 12) / 3) = (0, 3).
        let o = Observation::new(
            DVector::from_vec(vec![3.0, 6.0]),
            DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 2.0]),
        )
        .unwrap();
        let m = o.info_matrix();
        let expect = [[2.0 / 3.0, -1.0 / 3.0], [-1.0 / 3.0, 2.0 / 3.0]];
        for (i, row) in expect.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                assert!((m[(i, j)] - e).abs() < 1e-15);
            }
        }
        // H^T R^-1 H is zero outside the position block.
        assert_eq!(m.fixed_view::<2, 2>(2, 0).amax(), 0.0);
        assert_eq!(m.fixed_view::<4, 2>(0, 2).amax(), 0.0);
        assert!(o.info_vector()[0].abs() < 1e-15 && (o.info_vector()[1] - 3.0).abs() < 1e-15);
        assert_eq!(o.info_vector()[2], 0.0);
    }

    #[test]
    fn bad_observations_are_refused() {
        let z = DVector::from_vec(vec![1.0, 2.0]);
        let bad_r = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]); // eigenvalues 3, -1
        assert_eq!(
            Observation::new(z.clone(), bad_r),
            Err(TrackingError::NotPositiveDefinite { what: "R_i" })
        );
        assert!(Observation::new(z.clone(), DMatrix::identity(3, 3)).is_err());
        assert!(Observation::new(DVector::zeros(5), DMatrix::identity(5, 5)).is_err());
        assert!(Observation::new(DVector::zeros(0), DMatrix::identity(0, 0)).is_err());
        let nan = DVector::from_vec(vec![f64::NAN, 0.0]);
        assert!(Observation::new(nan, DMatrix::identity(2, 2)).is_err());
    }
}
