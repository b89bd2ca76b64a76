//! The information filter of the paper (after Ling 2011): the estimate is kept in information
//! form, hat q = P^-1 hat X_0 and Q = P^-1, with the prediction step and the multi-sensor
//! estimation step (es1n), (es2n).

use std::f64::consts::E;

use nalgebra::{Cholesky, DMatrix, U4};
use serde::{Deserialize, Serialize};
use uavflow_model::InfoBase;

use crate::error::TrackingError;
use crate::linalg;
use crate::sensor::Observation;
use crate::target::{State, StateMatrix, TargetModel, STATE_DIM};

/// The filter's state as plain numbers, for saving and resuming a run: hat q and Q (row-major).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilterState {
    /// The information vector hat q = P^-1 hat X_0 (1/m and s/m entries).
    pub info_vector: [f64; STATE_DIM],
    /// The information matrix Q = P^-1, row by row (1/m^2, s/m^2 and s^2/m^2 entries).
    pub info_matrix: [[f64; STATE_DIM]; STATE_DIM],
}

/// The information filter: hat q(t|t) and Q(t|t) after an estimation step, hat q(t+1|t) and
/// Q(t+1|t) after a prediction. Q is symmetric positive definite at all times; every step that
/// would break this is refused and leaves the filter as it was.
#[derive(Debug, Clone)]
pub struct InformationFilter {
    q: State,
    info: StateMatrix,
    /// The Cholesky factor of `info`, for the solves Q^-1 x.
    chol: Cholesky<f64, U4>,
}

impl PartialEq for InformationFilter {
    fn eq(&self, other: &Self) -> bool {
        self.q == other.q && self.info == other.info
    }
}

impl Default for InformationFilter {
    fn default() -> InformationFilter {
        InformationFilter::paper()
    }
}

impl InformationFilter {
    /// The paper's start: hat q(1|0) = 0 and Q(1|0) = I, an estimate at the origin with unit
    /// variances (model.md, point 12).
    pub fn paper() -> InformationFilter {
        let info = StateMatrix::identity();
        InformationFilter {
            q: State::zeros(),
            chol: Cholesky::new(info).expect("the identity is positive definite"),
            info,
        }
    }

    /// The filter with information vector `q` = hat q (1/m, s/m) and symmetric positive
    /// definite information matrix `info` = Q (1/m^2, s/m^2, s^2/m^2).
    pub fn from_information(
        q: State,
        info: StateMatrix,
    ) -> Result<InformationFilter, TrackingError> {
        linalg::finite("q", q.iter())?;
        let chol = linalg::cholesky("Q", &info)?;
        Ok(InformationFilter { q, info, chol })
    }

    /// The filter with estimate `mean` = hat X_0 (m, m, m/s, m/s) and symmetric positive
    /// definite covariance `covariance` = P (m^2, m^2/s, (m/s)^2): Q = P^-1, hat q = P^-1 hat X_0.
    pub fn from_mean_covariance(
        mean: State,
        covariance: StateMatrix,
    ) -> Result<InformationFilter, TrackingError> {
        linalg::finite("X_0", mean.iter())?;
        let p = linalg::cholesky("P", &covariance)?;
        let info = linalg::symmetrize(p.inverse());
        let q = p.solve(&mean);
        InformationFilter::from_information(q, info)
    }

    /// The filter resumed from `state` (as read by [`InformationFilter::state`]).
    pub fn from_state(state: &FilterState) -> Result<InformationFilter, TrackingError> {
        InformationFilter::from_information(
            State::from(state.info_vector),
            StateMatrix::from_fn(|i, j| state.info_matrix[i][j]),
        )
    }

    /// The filter's state as plain numbers.
    pub fn state(&self) -> FilterState {
        FilterState {
            info_vector: self.q.into(),
            info_matrix: std::array::from_fn(|i| std::array::from_fn(|j| self.info[(i, j)])),
        }
    }

    /// The information vector hat q = P^-1 hat X_0 (1/m and s/m entries).
    pub fn information_vector(&self) -> &State {
        &self.q
    }

    /// The information matrix Q = P^-1 (1/m^2, s/m^2 and s^2/m^2 entries).
    pub fn information_matrix(&self) -> &StateMatrix {
        &self.info
    }

    /// The state estimate hat X_0 = Q^-1 hat q, by a Cholesky solve (m, m, m/s, m/s).
    pub fn estimate(&self) -> State {
        self.chol.solve(&self.q)
    }

    /// The estimated position (hat x, hat y), m.
    pub fn position_m(&self) -> [f64; 2] {
        let x = self.estimate();
        [x[0], x[1]]
    }

    /// The error covariance P = Q^-1 (m^2, m^2/s, (m/s)^2).
    pub fn covariance(&self) -> StateMatrix {
        linalg::symmetrize(self.chol.inverse())
    }

    /// The trace of the position block of P, P_xx + P_yy, m^2.
    pub fn position_covariance_trace(&self) -> f64 {
        let p = self.covariance();
        p[(0, 0)] + p[(1, 1)]
    }

    /// The normalised estimation error squared of the true state `truth` (m, m, m/s, m/s):
    /// (X_0 - hat X_0)^T P^-1 (X_0 - hat X_0) = e^T Q e (dimensionless; chi-square with 4
    /// degrees of freedom for a consistent filter).
    pub fn nees(&self, truth: &State) -> f64 {
        let e = truth - self.estimate();
        e.dot(&(self.info * e))
    }

    /// The position the filter expects for the next interval: the position part of
    /// F_0 hat X_0 under `model`, m.
    pub fn predicted_position_m(&self, model: &TargetModel) -> [f64; 2] {
        let x = model.transition() * self.estimate();
        [x[0], x[1]]
    }

    /// The prediction under `model`, leaving `self` as it is:
    /// Q(t+1|t) = (F_0 Q^-1(t|t) F_0^T + Q_0)^-1 and
    /// hat q(t+1|t) = Q(t+1|t) F_0 Q^-1(t|t) hat q(t|t).
    pub fn predicted(&self, model: &TargetModel) -> Result<InformationFilter, TrackingError> {
        let f = model.transition();
        // P(t|t) F_0^T = Q^-1(t|t) F_0^T by a solve, then P(t+1|t) = F_0 P(t|t) F_0^T + Q_0.
        let p_ft = self.chol.solve(&f.transpose());
        let p_pred = linalg::symmetrize(f * p_ft + model.process_noise());
        let chol_pred = linalg::cholesky("P(t+1|t) = F_0 Q^-1(t|t) F_0^T + Q_0", &p_pred)?;
        let info = linalg::symmetrize(chol_pred.inverse());
        // hat q(t+1|t) = Q(t+1|t) (F_0 hat X_0(t|t)) = P(t+1|t)^-1 (F_0 hat X_0(t|t)).
        let q = chol_pred.solve(&(f * self.estimate()));
        linalg::finite("q(t+1|t)", q.iter())?;
        let chol = linalg::cholesky("Q(t+1|t)", &info)?;
        Ok(InformationFilter { q, info, chol })
    }

    /// The prediction step under `model`, in place (see [`InformationFilter::predicted`]); on
    /// error the filter is unchanged.
    pub fn predict(&mut self, model: &TargetModel) -> Result<(), TrackingError> {
        *self = self.predicted(model)?;
        Ok(())
    }

    /// The estimation step with the sensors `observations` = S, leaving `self` as it is:
    /// (es1n) hat q(t|t) = hat q(t|t-1) + sum_{i in S} H_i^T R_i^-1 Z_i and
    /// (es2n) Q(t|t) = Q(t|t-1) + sum_{i in S} H_i^T R_i^-1 H_i; with one sensor these are
    /// (es1) and (es2), with none the estimate is the prediction.
    pub fn fused(&self, observations: &[Observation]) -> Result<InformationFilter, TrackingError> {
        let mut q = self.q;
        let mut info = self.info;
        for o in observations {
            q += o.info_vector();
            info += o.info_matrix();
        }
        linalg::finite("q(t|t)", q.iter())?;
        let chol = linalg::cholesky("Q(t|t)", &info)?;
        Ok(InformationFilter { q, info, chol })
    }

    /// The estimation step (es1n), (es2n) in place (see [`InformationFilter::fused`]); on error
    /// the filter is unchanged.
    pub fn fuse(&mut self, observations: &[Observation]) -> Result<(), TrackingError> {
        *self = self.fused(observations)?;
        Ok(())
    }
}

/// The information contribution of one sensor in (infocon), tr{H^T log(R^-1) H}, for the
/// symmetric positive definite m x m noise covariance `noise` = R (m^2) and H = [I_m 0]: the
/// trace of the matrix logarithm of R^-1, which is -log_b det R, computed from the Cholesky
/// factor of R as -2 sum_k log_b L_kk (dimensionless; `base` is the logarithm's base b).
pub fn info_contribution(noise: &DMatrix<f64>, base: InfoBase) -> Result<f64, TrackingError> {
    let m = noise.nrows();
    if !(1..=STATE_DIM).contains(&m) || noise.ncols() != m {
        return Err(TrackingError::Dimension {
            what: "R_i",
            expected: format!("square, 1 x 1 to {STATE_DIM} x {STATE_DIM}"),
            got: format!("{} x {}", noise.nrows(), noise.ncols()),
        });
    }
    let chol = linalg::cholesky("R_i", noise)?;
    let l = chol.l_dirty();
    let ln_det_r = 2.0 * (0..m).map(|k| l[(k, k)].ln()).sum::<f64>();
    Ok(-ln_det_r * base.log(E))
}
