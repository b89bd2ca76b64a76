//! The pursuit rule a team would fly without the optimiser (the mission's baseline (c)): each
//! UAV heads for the point at the stand-off distance from the target's predicted position on
//! its own bearing, as fast as it may, and circles the target at v_min once it is there; the
//! fleet's motions are then made to keep the safety and communication distances
//! ([`pursue_fleet`]).

use uavflow_model::Motion;

/// Stand-off distance of the rule, as a fraction of the sensing range r_s (dimensionless).
pub const STANDOFF_OF_RANGE: f64 = 0.5;

/// The motion of a UAV at `start` (m) for one interval of `h_s` (s) towards the stand-off
/// point `standoff_m` (m) from `target` (m), with speeds in `speed_mps` = [v_min, v_max] (m/s):
/// the point is at `standoff_m` from the target on the UAV's bearing from it; a UAV farther
/// than h v_min from it flies straight at it at min(distance / h, v_max); a nearer one circles
/// the target counter-clockwise at v_min.
pub fn pursue(
    start: [f64; 2],
    target: [f64; 2],
    standoff_m: f64,
    speed_mps: [f64; 2],
    h_s: f64,
) -> Motion {
    let (bx, by) = (start[0] - target[0], start[1] - target[1]);
    let r = bx.hypot(by);
    let (ux, uy) = if r > 0.0 {
        (bx / r, by / r)
    } else {
        (1.0, 0.0)
    };
    let aim = [target[0] + standoff_m * ux, target[1] + standoff_m * uy];
    let (dx, dy) = (aim[0] - start[0], aim[1] - start[1]);
    let gap = dx.hypot(dy);
    let [v_min, v_max] = speed_mps;
    if gap >= h_s * v_min && gap > 0.0 {
        Motion::fly(start, (gap / h_s).min(v_max), dy.atan2(dx), h_s)
    } else {
        // Tangent to the circle around the target, counter-clockwise.
        Motion::fly(
            start,
            v_min,
            uy.atan2(ux) + std::f64::consts::FRAC_PI_2,
            h_s,
        )
    }
}

/// Heading step of the separation repair, rad (15 degrees).
pub const REPAIR_STEP_RAD: f64 = std::f64::consts::PI / 12.0;

/// The pursuit motions of a fleet at `starts` (m): [`pursue`] for each UAV in index order, and
/// when a UAV's end position would be nearer than `safety_m` to, or farther than `comm_range_m`
/// from, a UAV moved before it, its heading turns by [`REPAIR_STEP_RAD`] steps, alternately left
/// and right, up to half a turn, keeping its speed; the first heading that keeps both is flown
/// (the unrepaired one when none does, so that the checker reports the breach).
pub fn pursue_fleet(
    starts: &[[f64; 2]],
    target: [f64; 2],
    standoff_m: f64,
    speed_mps: [f64; 2],
    h_s: f64,
    safety_m: f64,
    comm_range_m: f64,
) -> Vec<Motion> {
    let mut out: Vec<Motion> = Vec::with_capacity(starts.len());
    for &q in starts {
        let first = pursue(q, target, standoff_m, speed_mps, h_s);
        let keeps = |m: &Motion| {
            out.iter().all(|o| {
                let d = (o.end_position[0] - m.end_position[0])
                    .hypot(o.end_position[1] - m.end_position[1]);
                d >= safety_m && d <= comm_range_m
            })
        };
        let steps = (std::f64::consts::PI / REPAIR_STEP_RAD).round() as usize;
        let chosen = (0..=2 * steps)
            .map(|k| {
                let turn = (k.div_ceil(2)) as f64 * REPAIR_STEP_RAD;
                let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
                Motion::fly(q, first.speed_mps, first.heading_rad + sign * turn, h_s)
            })
            .find(|m| keeps(m))
            .unwrap_or(first);
        out.push(chosen);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flies_at_the_standoff_point_and_then_circles() {
        // 300 m east of the target, stand-off 100 m: 200 m to go, at 30 m/s for 1 s.
        let m = pursue([300.0, 0.0], [0.0, 0.0], 100.0, [10.0, 30.0], 1.0);
        assert!((m.speed_mps - 30.0).abs() < 1e-12);
        assert!((m.end_position[0] - 270.0).abs() < 1e-9 && m.end_position[1].abs() < 1e-9);
        // 115 m east: 15 m to go, between h v_min and h v_max: 15 m/s, straight at it.
        let m = pursue([115.0, 0.0], [0.0, 0.0], 100.0, [10.0, 30.0], 1.0);
        assert!((m.speed_mps - 15.0).abs() < 1e-12);
        assert!((m.end_position[0] - 100.0).abs() < 1e-9);
        // At the stand-off point: circle at v_min, heading north (pi/2 from the bearing east).
        let m = pursue([100.0, 0.0], [0.0, 0.0], 100.0, [10.0, 30.0], 1.0);
        assert!((m.speed_mps - 10.0).abs() < 1e-12);
        assert!((m.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((m.end_position[0] - 100.0).abs() < 1e-9);
        assert!((m.end_position[1] - 10.0).abs() < 1e-9);
    }

    #[test]
    fn the_fleet_keeps_its_distances() {
        // Two UAVs 20 m apart both head west at 30 m/s towards a target 300 m away: the second
        // would end 20 m from the first; turning by 15 degrees left (north-west) moves its end
        // by 2 * 30 * sin(7.5 deg) = 7.8 m, not enough; the repair keeps turning until 50 m.
        let starts = [[300.0, 0.0], [300.0, 20.0]];
        let m = pursue_fleet(&starts, [0.0, 0.0], 100.0, [10.0, 30.0], 1.0, 50.0, 500.0);
        let d = (m[0].end_position[0] - m[1].end_position[0])
            .hypot(m[0].end_position[1] - m[1].end_position[1]);
        assert!(d >= 50.0, "{d}");
        assert!((m[1].speed_mps - 30.0).abs() < 1e-12);
        // The first UAV flies the plain rule.
        assert_eq!(
            m[0],
            pursue(starts[0], [0.0, 0.0], 100.0, [10.0, 30.0], 1.0)
        );
    }
}
