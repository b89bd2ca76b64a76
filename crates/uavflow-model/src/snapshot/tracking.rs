//! The tracking objects of a snapshot (contract section "Tracking intervals"): `target`, the
//! tracked target whose information the sensors must gather (srange, infocon), and `motion`,
//! the limits of the UAVs' motion when it is decided with the routing (yawcons, colcons).

use serde::{Deserialize, Serialize};

use crate::error::SnapshotError;
use crate::motion::{InfoBase, MotionLimits, Target};

/// The tracked target as written in a snapshot (`target`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// Where the tracker expects the target during the interval (the filter's prediction), m.
    pub position: [f64; 2],
    /// Sensing range r_s of (srange), m.
    pub sensing_range_m: f64,
    /// Noise coefficient K of R_i = K d^kexp I (the paper's 1e-6).
    pub noise_coeff: f64,
    /// Exponent kexp of the distance in R_i (the paper's beta = 2; dimensionless).
    pub noise_exponent: f64,
    /// Coordinates the observation matrix H observes (the paper's 2).
    pub observed_dims: usize,
    /// Logarithm of pi_i: `"ln"` (the paper) or `"log10"`.
    pub information: InfoBase,
    /// Minimum information contribution pi_min of (infocon) (the paper's 6; dimensionless).
    pub min_info: f64,
}

/// The motion limits as written in a snapshot (`motion`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    /// Speed range [v_min, v_max] of (yawcons), m/s: exactly two numbers.
    pub speed_mps: Vec<f64>,
    /// Safety distance r_safe of (colcons), m.
    pub safety_m: f64,
    /// Communication range r_c of (colcons), m.
    pub comm_range_m: f64,
}

impl TargetSpec {
    /// The model's target (validated where it is used, by [`crate::Problem::with_target`]).
    pub fn to_target(&self) -> Target {
        Target {
            position: self.position,
            sensing_range_m: self.sensing_range_m,
            noise_coeff: self.noise_coeff,
            noise_exponent: self.noise_exponent,
            observed_dims: self.observed_dims,
            information: self.information,
            min_info: self.min_info,
        }
    }

    /// The snapshot form of `target`.
    pub fn from_target(target: &Target) -> TargetSpec {
        TargetSpec {
            position: target.position,
            sensing_range_m: target.sensing_range_m,
            noise_coeff: target.noise_coeff,
            noise_exponent: target.noise_exponent,
            observed_dims: target.observed_dims,
            information: target.information,
            min_info: target.min_info,
        }
    }
}

impl MotionSpec {
    /// The model's motion limits, validated; the error names the field (`motion.speed_mps`, ...).
    pub fn to_limits(&self) -> Result<MotionLimits, SnapshotError> {
        let &[v_min, v_max] = self.speed_mps.as_slice() else {
            return Err(SnapshotError::Invalid {
                field: "motion.speed_mps".into(),
                problem: format!(
                    "must be two numbers [v_min, v_max] in m/s, got {} number{}",
                    self.speed_mps.len(),
                    if self.speed_mps.len() == 1 { "" } else { "s" }
                ),
            });
        };
        let limits = MotionLimits {
            speed_mps: [v_min, v_max],
            safety_m: self.safety_m,
            comm_range_m: self.comm_range_m,
        };
        limits.validate()?;
        Ok(limits)
    }

    /// The snapshot form of `limits`.
    pub fn from_limits(limits: &MotionLimits) -> MotionSpec {
        MotionSpec {
            speed_mps: limits.speed_mps.to_vec(),
            safety_m: limits.safety_m,
            comm_range_m: limits.comm_range_m,
        }
    }
}
