//! Unicycle kinematics at constant speed, (uavdyn): x' = v cos psi, y' = v sin psi, psi' = omega,
//! integrated exactly for a turn rate held constant over each step (an arc of a circle).

use std::f64::consts::PI;

/// Wraps an angle to (-pi, pi], rad.
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

/// A UAV's planar state: position, heading and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unicycle {
    /// Position phi_i = (x_i, y_i), m.
    pub position: [f64; 2],
    /// Heading psi_i, rad, counterclockwise from the x axis, in (-pi, pi].
    pub heading_rad: f64,
    /// Speed v_i, m/s.
    pub speed_m_s: f64,
}

/// Below this |omega dt| (rad) a step is integrated as a straight line.
const STRAIGHT: f64 = 1e-9;

impl Unicycle {
    /// Advances the state by `dt_s` seconds with turn rate `omega_rad_s` held constant: the
    /// exact arc, so the result does not depend on how a constant-rate turn is split into steps.
    pub fn step(&mut self, omega_rad_s: f64, dt_s: f64) {
        let v = self.speed_m_s;
        let psi = self.heading_rad;
        let turn = omega_rad_s * dt_s;
        if turn.abs() < STRAIGHT {
            let mid = psi + 0.5 * turn;
            self.position[0] += v * dt_s * mid.cos();
            self.position[1] += v * dt_s * mid.sin();
        } else {
            let r = v / omega_rad_s;
            self.position[0] += r * ((psi + turn).sin() - psi.sin());
            self.position[1] += r * (psi.cos() - (psi + turn).cos());
        }
        self.heading_rad = wrap_angle(psi + turn);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn straight_flight_covers_v_dt() {
        let mut u = Unicycle {
            position: [0.0, 0.0],
            heading_rad: PI / 2.0,
            speed_m_s: 10.0,
        };
        u.step(0.0, 5.0);
        assert_abs_diff_eq!(u.position[0], 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!(u.position[1], 50.0, epsilon = 1e-12);
    }

    #[test]
    fn a_full_turn_closes_the_circle_whatever_the_step() {
        for steps in [1usize, 7, 100] {
            let mut u = Unicycle {
                position: [3.0, 4.0],
                heading_rad: 0.3,
                speed_m_s: 10.0,
            };
            let total = 2.0 * PI / 0.5;
            for _ in 0..steps {
                u.step(0.5, total / steps as f64);
            }
            assert_abs_diff_eq!(u.position[0], 3.0, epsilon = 1e-9);
            assert_abs_diff_eq!(u.position[1], 4.0, epsilon = 1e-9);
            assert_abs_diff_eq!(u.heading_rad, 0.3, epsilon = 1e-9);
        }
    }

    #[test]
    fn half_turn_to_the_left_ends_one_diameter_over() {
        let mut u = Unicycle {
            position: [0.0, 0.0],
            heading_rad: 0.0,
            speed_m_s: 10.0,
        };
        u.step(1.0, PI);
        // Radius v / omega = 10 m: a half turn to the left ends at (0, 20) heading -x.
        assert_abs_diff_eq!(u.position[0], 0.0, epsilon = 1e-9);
        assert_abs_diff_eq!(u.position[1], 20.0, epsilon = 1e-9);
        assert_abs_diff_eq!(u.heading_rad.abs(), PI, epsilon = 1e-9);
    }

    #[test]
    fn wrap_stays_in_range() {
        for a in [-7.0, -PI, 0.0, PI, 3.5, 10.0] {
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            let turns = (a - w) / (2.0 * PI);
            assert_abs_diff_eq!(turns, turns.round(), epsilon = 1e-9);
        }
    }
}
