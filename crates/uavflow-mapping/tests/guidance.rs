//! Guidance contract: from starts on both sides of a lane and at any heading, the vector field
//! brings the UAV onto the line and keeps it there, and no heading command exceeds the
//! turn-rate limit. Paper parameters: tau = 20 m, chi = pi/3, v = 10 m/s, omega_max = 1 rad/s,
//! integration step 0.05 s.
//!
//! Stated bounds (checked below for a grid of starts and, as a property, for random ones):
//! - every turn-rate command satisfies |omega| <= omega_max;
//! - from |e0| / v + 30 s on, the cross-track error stays below 0.1 m;
//! - once the UAV has arrived (|e| < 1 m with its heading within chi of the line's course), the
//!   cross-track error stays below 10 m (below 1 m for the grid's starts beyond tau);
//! - the UAV never gets farther from the line than |e0| + 30 m (about a turn diameter beyond).

use std::f64::consts::PI;

use proptest::prelude::*;
use uavflow_mapping::guidance::{Line, VectorField};
use uavflow_mapping::kinematics::{wrap_angle, Unicycle};
use uavflow_mapping::GuidanceConfig;

const DT: f64 = 0.05;
const V: f64 = 10.0;

/// What one flight along the line showed.
struct Flight {
    /// Largest |omega| commanded, rad/s.
    max_turn_rate: f64,
    /// Last time |e| was at least 0.1 m, s.
    settled_after_s: f64,
    /// Largest |e| after arrival, m (infinite if it never arrived).
    after_arrival_m: f64,
    /// Largest |e| over the flight, m.
    max_error_m: f64,
}

fn fly(start: [f64; 2], heading: f64, seconds: f64) -> Flight {
    let g = GuidanceConfig::default();
    let field = VectorField::new(&g);
    let line = Line::new([150.0, 0.0], [150.0, 300.0]).unwrap();
    let mut uav = Unicycle {
        position: start,
        heading_rad: heading,
        speed_m_s: V,
    };
    let mut f = Flight {
        max_turn_rate: 0.0,
        settled_after_s: 0.0,
        after_arrival_m: f64::INFINITY,
        max_error_m: 0.0,
    };
    let mut arrived = false;
    let steps = (seconds / DT) as usize;
    for k in 1..=steps {
        let omega = field.turn_rate_rad_s(&line, &uav);
        f.max_turn_rate = f.max_turn_rate.max(omega.abs());
        uav.step(omega, DT);
        let e = line.cross_track_m(uav.position).abs();
        let off_course = wrap_angle(uav.heading_rad - line.course_rad()).abs();
        if !arrived && e < 1.0 && off_course < g.entry_angle_rad {
            arrived = true;
            f.after_arrival_m = e;
        }
        if arrived {
            f.after_arrival_m = f.after_arrival_m.max(e);
        }
        if e >= 0.1 {
            f.settled_after_s = k as f64 * DT;
        }
        f.max_error_m = f.max_error_m.max(e);
    }
    f
}

fn check(x0: f64, heading: f64, far_grid: bool) -> Result<(), String> {
    let e0 = (x0 - 150.0f64).abs();
    let f = fly([x0, 0.0], heading, e0 / V + 120.0);
    let at = format!("start x = {x0} m, heading {heading:.3} rad");
    if f.max_turn_rate > 1.0 + 1e-12 {
        return Err(format!("{at}: turn rate {} above 1 rad/s", f.max_turn_rate));
    }
    if f.settled_after_s > e0 / V + 30.0 {
        return Err(format!(
            "{at}: still 0.1 m off the line at {} s",
            f.settled_after_s
        ));
    }
    let bound = if far_grid && e0 > 20.0 { 1.0 } else { 10.0 };
    if f.after_arrival_m >= bound {
        return Err(format!(
            "{at}: {} m off the line after arrival",
            f.after_arrival_m
        ));
    }
    if f.max_error_m > e0 + 30.0 {
        return Err(format!("{at}: strayed {} m from the line", f.max_error_m));
    }
    Ok(())
}

#[test]
fn starts_on_both_sides_at_sixteen_headings_reach_and_hold_the_line() {
    for x0 in [
        -850.0, -350.0, 0.0, 100.0, 140.0, 149.0, 150.0, 151.0, 160.0, 200.0, 300.0, 650.0, 1150.0,
    ] {
        for h in 0..16 {
            let heading = -PI + h as f64 * PI / 8.0;
            check(x0, heading, true).unwrap();
        }
    }
}

#[test]
fn on_the_line_and_on_course_it_flies_straight() {
    let f = fly([150.0, 0.0], PI / 2.0, 60.0);
    assert!(f.max_error_m < 1e-9, "{}", f.max_error_m);
    assert!(f.max_turn_rate < 1e-9);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn any_start_and_heading_converges_within_the_turn_limit(
        x0 in -1000.0f64..1300.0,
        heading in -PI..PI,
    ) {
        prop_assert!(check(x0, heading, false).is_ok(), "{:?}", check(x0, heading, false));
    }

    #[test]
    fn heading_commands_respect_the_turn_limit_anywhere(
        x in -5000.0f64..5000.0,
        y in -5000.0f64..5000.0,
        heading in -10.0f64..10.0,
        omega_max in 0.01f64..3.0,
    ) {
        let g = GuidanceConfig { max_turn_rate_rad_s: omega_max, ..GuidanceConfig::default() };
        let field = VectorField::new(&g);
        let line = Line::new([0.0, 0.0], [30.0, 40.0]).unwrap();
        let uav = Unicycle { position: [x, y], heading_rad: heading, speed_m_s: V };
        let omega = field.turn_rate_rad_s(&line, &uav);
        prop_assert!(omega.is_finite() && omega.abs() <= omega_max);
        let chi_d = field.desired_course_rad(&line, [x, y]);
        // The field never points away from the line by more than chi_inf = pi/2.
        let off = wrap_angle(chi_d - line.course_rad()).abs();
        prop_assert!(off <= PI / 2.0 + 1e-12);
    }
}
