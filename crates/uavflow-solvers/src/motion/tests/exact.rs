//! Hand-worked optima where a nonconvex constraint of the motion binds (v_min, r_safe between
//! two sensors, (infocon) with two sensors), and a time limit that leaves a valid bound.

use super::*;

/// The paper's radio; speeds [v_min, v_max], safety r_safe, r_c = 500 m.
fn limits(v: [f64; 2], safety_m: f64) -> MotionLimits {
    MotionLimits {
        speed_mps: v,
        safety_m,
        comm_range_m: 500.0,
    }
}

/// Energy of a sensor sending its 5 packets (5120 bit) straight to the base from `d` m with
/// the paper's constants: 5120 * (50 + 45 + 0.1 d^2) nJ.
fn direct_j(d: f64) -> f64 {
    5120.0 * (95e-9 + 0.1e-9 * d * d)
}

#[test]
fn v_min_binds_near_the_base() {
    // One UAV 10 m from the base at q = (6, 8) must fly 20..30 m (v in [20, 30] m/s, h = 1 s).
    // It senses (the target at (0, 50), r_s = 200 m, is within reach of every end position)
    // and sends to the base, so it wants to end at the base, 10 m from q: inside the inner
    // circle. The nearest point of the annulus to the base is on the inner circle, on the ray
    // from q through the base: p* = q + 20 (b - q) / |b - q| = (6, 8) - 20 (0.6, 0.8) =
    // (-6, -8), 10 m from the base, at 20 m/s and heading atan2(-0.8, -0.6) = -2.2143 rad.
    // There pi = 2 ln(1 / (1e-6 |(-6, -58)|^2)) = 2 ln(1e6 / 3400) = 11.36 >= 6, and
    //   E* = 5120 * (95 + 0.1 * 100) nJ = 5120 * 105 nJ = 5.376e-4 J.
    let p = interval(
        &[[6.0, 8.0]],
        Radio::PAPER_TRACKING,
        target([0.0, 50.0], 200.0, 6.0),
        limits([20.0, 30.0], 50.0),
    );
    let expected = direct_j(10.0);
    assert!((expected - 5.376e-4).abs() < 1e-15);
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Optimal);
    let energy = answer.solution().energy_j().unwrap();
    assert!((energy - expected).abs() <= 1e-9 * expected, "{energy}");
    let m = answer.motion().unwrap()[0];
    assert!((m.speed_mps - 20.0).abs() < 1e-6, "{m:?}");
    assert!(
        (m.heading_rad - (-0.8f64).atan2(-0.6)).abs() < 1e-6,
        "{m:?}"
    );
    assert!((m.end_position[0] + 6.0).abs() < 1e-6 && (m.end_position[1] + 8.0).abs() < 1e-6);
    assert_checked(&p, &answer);
}

#[test]
fn r_safe_binds_between_two_sensors() {
    // Two UAVs at (-20, 0) and (20, 0), base (0, 0), reach 30 m (v in [0, 30] m/s), r_safe =
    // 50 m. The target at (0, 60) asks pi_min = 15 of the ln model: one sensor would need
    // 2 ln(1e6 / d^2) >= 15, d <= 1000 e^(-3.75) = 23.5 m from it, and neither UAV gets
    // nearer than |(20, 60)| - 30 = 33.2 m; so both sense, each sending 5120 bit to the base
    // (B h = 7000 bit allows no relaying). The energy is
    //   2 * 5120 * 95 nJ + 5120 * 0.1 nJ (|p0|^2 + |p1|^2),
    // and |p0|^2 + |p1|^2 >= |p0 - p1|^2 / 2 >= 50^2 / 2 = 1250 m^2, with equality exactly
    // for p1 = -p0, |p0| = 25 m. Such points are reachable: p0 = 25 u is within 30 m of
    // (-20, 0) when 625 + 400 + 1000 u_x <= 900, u_x <= -0.125 (and p1 = -25 u likewise).
    // (infocon) holds there: with both sensing it reads ln(d0 d1) <= (4 ln 1e6 - 15) / 4,
    // d0 d1 <= 23 518 m^2, and d0^2 d1^2 = (4225 - 3000 u_y)(4225 + 3000 u_y) <= 4225^2.
    //   E* = 2 * 5120 * 95e-9 + 5120 * 0.1e-9 * 1250 = 9.728e-4 + 6.4e-4 = 1.6128e-3 J.
    let p = interval(
        &[[-20.0, 0.0], [20.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([0.0, 60.0], 200.0, 15.0),
        limits([0.0, 30.0], 50.0),
    );
    let expected: f64 = 2.0 * 5120.0 * 95e-9 + 5120.0 * 0.1e-9 * 1250.0;
    assert!((expected - 1.6128e-3).abs() < 1e-15);
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Optimal);
    let energy = answer.solution().energy_j().unwrap();
    assert!((energy - expected).abs() <= 1e-9 * expected, "{energy}");
    let m = answer.motion().unwrap();
    let (a, b) = (m[0].end_position, m[1].end_position);
    // 50 m apart, on either side of the base.
    assert!(
        ((a[0] - b[0]).hypot(a[1] - b[1]) - 50.0).abs() < 1e-6,
        "{m:?}"
    );
    assert!(
        (a[0] + b[0]).abs() < 1e-4 && (a[1] + b[1]).abs() < 1e-4,
        "{m:?}"
    );
    assert_checked(&p, &answer);
}

#[test]
fn infocon_binds_with_two_sensors() {
    // Two UAVs at (-20, 60) and (20, 60), base (0, 0), target t = (0, 100), reach 30 m
    // (v in [0, 30] m/s), no safety distance. With pi_min = 4 ln(1e6 / 3600) = 22.507 both must
    // sense: one alone would need 2 ln(1e6 / d^2) >= 22.507, d <= 60^2 / 1000 = 3.6 m, and
    // neither gets nearer than |(20, 40)| - 30 = 14.7 m. Both sensing, (infocon) reads
    // 2 ln(1e6 / d0^2) + 2 ln(1e6 / d1^2) >= 4 ln(1e6 / 3600), i.e. d0 d1 <= 3600 m^2. Each sends
    // 5120 bit to the base, so the energy is 2 * 5120 * 95 nJ + 5120 * 0.1 nJ (|p0|^2 + |p1|^2);
    // at distance d_k from t the nearest point to the base is on the segment from t to b,
    // |p_k| = 100 - d_k, and (100 - d0)^2 + (100 - d1)^2 on d0 d1 = 3600 has its only critical
    // point at d0 = d1 = 60 (others would need d0 + d1 = 100 and d0 d1 = 3600, which have no
    // real solution), a minimum since 2 sqrt(3600) = 120 > 100. So both end at (0, 40), 28.28 m
    // from their starts (within reach), 40 m from the base:
    //   E* = 2 * 5120 * (95 + 0.1 * 1600) nJ = 2 * 5120 * 255 nJ = 2.6112e-3 J.
    let min_info = 4.0 * (1e6f64 / 3600.0).ln();
    assert!((min_info - 22.507).abs() < 1e-3);
    let p = interval(
        &[[-20.0, 60.0], [20.0, 60.0]],
        Radio::PAPER_TRACKING,
        target([0.0, 100.0], 200.0, min_info),
        limits([0.0, 30.0], 0.0),
    );
    let expected = 2.0 * direct_j(40.0);
    assert!((expected - 2.6112e-3).abs() < 1e-15);
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Optimal);
    let energy = answer.solution().energy_j().unwrap();
    assert!((energy - expected).abs() <= 1e-9 * expected, "{energy}");
    for m in answer.motion().unwrap() {
        assert!(m.end_position[0].abs() < 1e-4, "{m:?}");
        assert!((m.end_position[1] - 40.0).abs() < 1e-4, "{m:?}");
    }
    let info = answer.problem().sensing();
    let Sensing::Choice(choice) = info else {
        panic!("a sensor choice")
    };
    let pi = choice.information(&answer.solution().plan().unwrap().plan().sensors);
    assert!((pi - min_info).abs() < 1e-6 * min_info, "{pi}");
    assert_checked(&p, &answer);
}

#[test]
fn a_time_limit_leaves_a_valid_bound() {
    // Three UAVs within 10 m of the base must end 50 m apart while each flies at most 30 m,
    // and the sensor wants to stay near the base: a packing the search takes long to prove.
    // Stopped after 0.2 s, the answer has a plan and a bound below its own energy and below
    // a feasible decision worked out by hand.
    let p = interval(
        &[[4.7, 2.2], [-5.8, -0.2], [-2.2, 8.8]],
        Radio {
            bandwidth_bps: 18000.0,
            ..Radio::PAPER_TRACKING
        },
        target([36.0, 10.4], 200.0, 6.0),
        limits([10.0, 30.0], 50.0),
    );
    let options = SolveOptions::default().with_time_limit_s(0.2).unwrap();
    let answer = solve(&Dp::default(), &p, &options).unwrap();
    let status = answer.solution().status();
    // On a loaded machine the limit can come before the first plan: then there is no plan
    // to check, and whatever bound was proven must still be a bound.
    assert!(
        matches!(
            status,
            Status::Feasible | Status::Optimal | Status::LimitReached
        ),
        "{status}"
    );
    let bound = answer.solution().bound_j().unwrap_or(f64::NEG_INFINITY);
    if let Some(energy) = answer.solution().energy_j() {
        assert!(bound <= energy);
        assert_checked(&p, &answer);
    }
    // By hand: UAV 0 flies 30 m along (1, 1) / sqrt 2 to (25.91, 23.41), UAV 1 20 m along
    // (0, -1) to (-5.8, -20.2), UAV 2 30 m along (-0.8, 0.6) to (-26.2, 26.8). They end 53.92
    // (0-1), 52.22 (0-2) and 51.24 m (1-2) apart. UAV 1, 21.02 m from the base and 51.8 m from
    // the target, senses and sends straight to the base (the nearest to it; relaying only
    // adds energy).
    let h = 1.0;
    let motion = vec![
        Motion::fly([4.7, 2.2], 30.0, std::f64::consts::FRAC_PI_4, h),
        Motion::fly([-5.8, -0.2], 20.0, -std::f64::consts::FRAC_PI_2, h),
        Motion::fly([-2.2, 8.8], 30.0, 0.6f64.atan2(-0.8), h),
    ];
    assert!(
        p.check_motion(&motion).is_empty(),
        "{:?}",
        p.check_motion(&motion)
    );
    let ends: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
    let at = p.at(&ends).unwrap();
    let by_hand = Enumerate::default()
        .solve(&at, &SolveOptions::default())
        .unwrap()
        .energy_j()
        .unwrap();
    // One sensor 21.016 m from the base: 5120 * (95 + 0.1 * 441.68) nJ = 7.1254e-4 J.
    assert!((by_hand - 7.1254e-4).abs() < 1e-8, "{by_hand}");
    assert!(
        (by_hand - direct_j(5.8f64.hypot(20.2))).abs() < 1e-15,
        "{by_hand}"
    );
    assert!(
        bound <= by_hand,
        "bound {bound} J above a decision of {by_hand} J"
    );
}
