//! Vector-field path following for straight lines, after Nelson, Barber, McLain and Beard,
//! "Vector field path following for miniature air vehicles" (IEEE T-RO, 2007).
//!
//! **The field.** For a line with course chi_q and signed cross-track error e (m, positive on the
//! left of the direction of travel), the desired course is the standard straight-line field
//!
//! ```text
//! chi_d(e) = chi_q - chi_inf (2/pi) atan(k e)
//! ```
//!
//! The paper describes it by two parameters: far from the line the UAV heads towards it, and at
//! the transition boundary tau it enters with entry angle chi. We map them onto the field as
//! follows: chi_inf = pi/2 by default (far away the field points straight at the line), and
//! k = tan(chi pi / (2 chi_inf)) / tau, so that the field meets the line at exactly the entry
//! angle on the transition boundary, |chi_d(+-tau) - chi_q| = chi, steeper outside and flatter
//! inside. With the paper's tau = 20 m and chi = pi/3, k = tan(pi/3) / 20 = 0.0866 /m.
//!
//! **The heading command.** As in Nelson et al., the turn rate follows the field along the
//! trajectory and slides onto it:
//!
//! ```text
//! omega = d(chi_d)/dt - kappa sat((psi - chi_d) / epsilon),
//! d(chi_d)/dt = -chi_inf (2/pi) k / (1 + (k e)^2) * v sin(psi - chi_q)
//! ```
//!
//! clamped to the turn-rate limit |omega| <= omega_max. With omega_max = 1 rad/s, the field's
//! sharpest turn k v = 0.87 rad/s at 10 m/s is flyable.

use std::f64::consts::PI;

use crate::config::GuidanceConfig;
use crate::kinematics::{wrap_angle, Unicycle};

/// A directed straight line from `start` to `end`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    start: [f64; 2],
    dir: [f64; 2],
    length_m: f64,
}

impl Line {
    /// The line from `start` to `end` (m); `None` when the two points coincide.
    pub fn new(start: [f64; 2], end: [f64; 2]) -> Option<Line> {
        let d = [end[0] - start[0], end[1] - start[1]];
        let length_m = d[0].hypot(d[1]);
        (length_m > 0.0 && length_m.is_finite()).then(|| Line {
            start,
            dir: [d[0] / length_m, d[1] / length_m],
            length_m,
        })
    }

    /// Course chi_q of the line, rad, counterclockwise from the x axis.
    pub fn course_rad(&self) -> f64 {
        self.dir[1].atan2(self.dir[0])
    }

    /// Length from start to end, m.
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// Signed cross-track error e of point `p`, m: positive on the left of the direction.
    pub fn cross_track_m(&self, p: [f64; 2]) -> f64 {
        -self.dir[1] * (p[0] - self.start[0]) + self.dir[0] * (p[1] - self.start[1])
    }

    /// Progress of point `p` along the line from its start, m (negative before the start).
    pub fn along_track_m(&self, p: [f64; 2]) -> f64 {
        self.dir[0] * (p[0] - self.start[0]) + self.dir[1] * (p[1] - self.start[1])
    }
}

/// The straight-line vector field and its heading command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VectorField {
    approach_rad: f64,
    gain_per_m: f64,
    sliding_gain_rad_s: f64,
    boundary_layer_rad: f64,
    max_turn_rate_rad_s: f64,
}

impl VectorField {
    /// The field of a validated [`GuidanceConfig`] (tau, chi, chi_inf, kappa, epsilon, omega_max).
    pub fn new(g: &GuidanceConfig) -> VectorField {
        let gain_per_m =
            (g.entry_angle_rad * PI / (2.0 * g.approach_angle_rad)).tan() / g.transition_m;
        VectorField {
            approach_rad: g.approach_angle_rad,
            gain_per_m,
            sliding_gain_rad_s: g.sliding_gain_rad_s,
            boundary_layer_rad: g.boundary_layer_rad,
            max_turn_rate_rad_s: g.max_turn_rate_rad_s,
        }
    }

    /// The field's gain k, 1/m.
    pub fn gain_per_m(&self) -> f64 {
        self.gain_per_m
    }

    /// Turn-rate limit omega_max, rad/s.
    pub fn max_turn_rate_rad_s(&self) -> f64 {
        self.max_turn_rate_rad_s
    }

    /// Angle between the field and the line at cross-track error `e_m`, chi_inf (2/pi) atan(k e),
    /// rad (positive: the field turns clockwise, towards a line on the right).
    pub fn angle_to_line_rad(&self, e_m: f64) -> f64 {
        self.approach_rad * (2.0 / PI) * (self.gain_per_m * e_m).atan()
    }

    /// Desired course chi_d at point `p` for `line`, rad.
    pub fn desired_course_rad(&self, line: &Line, p: [f64; 2]) -> f64 {
        wrap_angle(line.course_rad() - self.angle_to_line_rad(line.cross_track_m(p)))
    }

    /// Turn-rate command omega for a UAV in state `uav` following `line`, rad/s, within
    /// [-omega_max, omega_max].
    pub fn turn_rate_rad_s(&self, line: &Line, uav: &Unicycle) -> f64 {
        let e = line.cross_track_m(uav.position);
        let chi_q = line.course_rad();
        let ke = self.gain_per_m * e;
        let chi_d = chi_q - self.approach_rad * (2.0 / PI) * ke.atan();
        let e_dot = uav.speed_m_s * (uav.heading_rad - chi_q).sin();
        let chi_d_dot = -self.approach_rad * (2.0 / PI) * self.gain_per_m / (1.0 + ke * ke) * e_dot;
        let error = wrap_angle(uav.heading_rad - chi_d);
        let slide = (error / self.boundary_layer_rad).clamp(-1.0, 1.0);
        let omega = chi_d_dot - self.sliding_gain_rad_s * slide;
        omega.clamp(-self.max_turn_rate_rad_s, self.max_turn_rate_rad_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn paper_field() -> VectorField {
        VectorField::new(&GuidanceConfig::default())
    }

    #[test]
    fn gain_puts_the_entry_angle_on_the_transition_boundary() {
        let f = paper_field();
        assert_abs_diff_eq!(f.gain_per_m(), 3f64.sqrt() / 20.0, epsilon = 1e-12);
        assert_abs_diff_eq!(f.angle_to_line_rad(20.0), PI / 3.0, epsilon = 1e-12);
        assert_abs_diff_eq!(f.angle_to_line_rad(-20.0), -PI / 3.0, epsilon = 1e-12);
        // Far away the field points almost straight at the line.
        assert!(f.angle_to_line_rad(1000.0) > 0.49 * PI);
    }

    #[test]
    fn the_field_points_towards_the_line_from_both_sides() {
        let f = paper_field();
        let line = Line::new([150.0, 0.0], [150.0, 300.0]).unwrap();
        // Left of a line going +y is x < 150: the field turns right, towards +x.
        let left = f.desired_course_rad(&line, [100.0, 50.0]);
        assert!(left.cos() > 0.0 && left.sin() > 0.0, "{left}");
        let right = f.desired_course_rad(&line, [200.0, 50.0]);
        assert!(right.cos() < 0.0 && right.sin() > 0.0, "{right}");
        assert_abs_diff_eq!(
            f.desired_course_rad(&line, [150.0, 10.0]),
            PI / 2.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn cross_and_along_track() {
        let line = Line::new([0.0, 0.0], [0.0, 100.0]).unwrap();
        assert_abs_diff_eq!(line.cross_track_m([-3.0, 7.0]), 3.0, epsilon = 1e-12);
        assert_abs_diff_eq!(line.along_track_m([-3.0, 7.0]), 7.0, epsilon = 1e-12);
        assert!(Line::new([1.0, 1.0], [1.0, 1.0]).is_none());
    }
}
