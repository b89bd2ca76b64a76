//! Seeded tracking intervals with motion: the paper's tracking constants around a random
//! target, for the benchmark suite and cross-backend tests of the motion search.

use uavflow_model::{
    DataType, InfoBase, MotionLimits, MotionProblem, Problem, Radio, Sensing, Target, Uav,
};

use crate::SplitMix64;

/// One family of seeded motion intervals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionFamily {
    /// Fleet size n.
    pub uavs: usize,
    /// Bandwidth B, bit/s (7000 in the paper; 20000 lets a UAV relay another's stream).
    pub bandwidth_bps: f64,
    /// The logarithm of the information contribution pi_i.
    pub information: InfoBase,
}

/// Starts closer than this are drawn again (up to 1000 draws), m: r_safe = 50 m plus a margin,
/// so that (colcons) can hold from the start.
const MIN_START_GAP_M: f64 = 60.0;

/// The motion interval of `family` drawn with `seed`: the base at (0, 0), the predicted target
/// 30-250 m from it in a uniform direction, every UAV 40-260 m from the target (some beyond
/// r_s = 200 m) and at least 60 m from the others; the paper's tracking constants (speeds
/// 10-30 m/s, r_safe = 50 m, r_c = 500 m, K = 1e-6, beta = 2, two observed coordinates,
/// pi_min = 6, gamma = 0.7, 5 packets of 1024 bit, h = 1 s, 10 J per UAV).
pub fn seeded_motion_problem(family: MotionFamily, seed: u64) -> MotionProblem {
    let mut rng = SplitMix64::new(seed ^ 0x0707_7A46_0000_0000);
    let n = family.uavs.max(1);
    let polar = |rng: &mut SplitMix64, centre: [f64; 2], lo: f64, hi: f64| {
        let (r, a) = (rng.uniform(lo, hi), rng.uniform(0.0, std::f64::consts::TAU));
        [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
    };
    let target = polar(&mut rng, [0.0, 0.0], 30.0, 250.0);
    let mut positions: Vec<[f64; 2]> = Vec::with_capacity(n);
    for _ in 0..n {
        let mut p = polar(&mut rng, target, 40.0, 260.0);
        for _ in 0..1000 {
            let clear = positions
                .iter()
                .all(|q| (p[0] - q[0]).hypot(p[1] - q[1]) >= MIN_START_GAP_M);
            if clear {
                break;
            }
            p = polar(&mut rng, target, 40.0, 260.0);
        }
        positions.push(p);
    }
    let uavs = positions
        .iter()
        .map(|&position| Uav {
            position,
            battery_j: Some(10.0),
            energy_weight: 1.0,
        })
        .collect();
    let target = Target {
        position: target,
        sensing_range_m: 200.0,
        noise_coeff: 1e-6,
        noise_exponent: 2.0,
        observed_dims: 2,
        information: family.information,
        min_info: 6.0,
    };
    let start = Problem::new(
        uavs,
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Choice(target.sensor_choice(&positions)),
        Radio {
            bandwidth_bps: family.bandwidth_bps,
            ..Radio::PAPER_TRACKING
        },
    )
    .expect("seeded motion intervals are valid");
    let limits = MotionLimits {
        speed_mps: [10.0, 30.0],
        safety_m: 50.0,
        comm_range_m: 500.0,
    };
    MotionProblem::new(start, target, limits).expect("seeded motion intervals are valid")
}

/// The motion interval `p` with its bases replaced by `bases` (m; at least one): the same
/// fleet, data type, radio, target and limits.
pub fn motion_with_bases(p: &MotionProblem, bases: Vec<[f64; 2]>) -> MotionProblem {
    let s = p.start();
    let start = Problem::new_with_bases(
        s.uavs().to_vec(),
        bases,
        s.data_types().to_vec(),
        s.sensing().clone(),
        *s.radio(),
    )
    .expect("the interval with finite bases is valid");
    MotionProblem::new(start, *p.target(), *p.limits()).expect("still a motion interval")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_interval_and_the_geometry_is_as_stated() {
        let f = MotionFamily {
            uavs: 5,
            bandwidth_bps: 7000.0,
            information: InfoBase::Ln,
        };
        assert_eq!(seeded_motion_problem(f, 3), seeded_motion_problem(f, 3));
        assert_ne!(seeded_motion_problem(f, 3), seeded_motion_problem(f, 4));
        for seed in 0..50 {
            let p = seeded_motion_problem(f, seed);
            let t = p.target().position;
            let d = t[0].hypot(t[1]);
            assert!((30.0..=250.0).contains(&d), "target {d} m from the base");
            let ps: Vec<[f64; 2]> = p.start().uavs().iter().map(|u| u.position).collect();
            for (i, a) in ps.iter().enumerate() {
                let dt = (a[0] - t[0]).hypot(a[1] - t[1]);
                assert!((40.0 - 1e-9..=260.0 + 1e-9).contains(&dt));
                for b in &ps[i + 1..] {
                    assert!((a[0] - b[0]).hypot(a[1] - b[1]) >= MIN_START_GAP_M);
                }
            }
        }
    }
}
