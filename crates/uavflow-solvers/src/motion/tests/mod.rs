//! The motion search against hand-worked optima, an independent random sampler of motions and
//! plans, and infeasible intervals.

use std::f64::consts::{PI, TAU};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use uavflow_model::{
    evaluate, evaluate_decision, DataType, InfoBase, Interval, Motion, MotionLimits, MotionProblem,
    Node, Problem, Radio, Sensing, SensorChoice, Target, Uav,
};
use uavflow_testkit::{motion_with_bases, plan_from_choices, SplitMix64};

mod exact;
mod reference;

use super::bound::{lower_bound, relaxation, Relaxed};
use super::clock::Clock;
use super::solve;
use crate::dp::Dp;
use crate::enumerate::Enumerate;
use crate::{IntervalSolution, SolveOptions, Solver, Status};

/// The paper's target model at `position` with range `sensing_range_m` and pi_min `min_info`:
/// K = 1e-6, kexp = 2, 2 observed dims, natural logarithm.
fn target(position: [f64; 2], sensing_range_m: f64, min_info: f64) -> Target {
    Target {
        position,
        sensing_range_m,
        noise_coeff: 1e-6,
        noise_exponent: 2.0,
        observed_dims: 2,
        information: InfoBase::Ln,
        min_info,
    }
}

/// A motion interval: UAVs starting at `starts` (no batteries), base at (0, 0), one data type
/// (gamma 0.7, 5 packets), `radio`, `target`, `limits`.
fn interval(
    starts: &[[f64; 2]],
    radio: Radio,
    target: Target,
    limits: MotionLimits,
) -> MotionProblem {
    let n = starts.len();
    let start = Problem::new(
        starts
            .iter()
            .map(|&position| Uav {
                position,
                battery_j: None,
                energy_weight: 1.0,
            })
            .collect(),
        [0.0, 0.0],
        vec![DataType {
            gamma: 0.7,
            sensing_rate: 5.0,
        }],
        Sensing::Choice(SensorChoice {
            info_gain: vec![0.0; n],
            min_info: target.min_info,
            eligible: vec![false; n],
        }),
        radio,
    )
    .unwrap();
    MotionProblem::new(start, target, limits).unwrap()
}

/// The paper's speeds, safety distance and communication range: v in [10, 30] m/s,
/// r_safe = 50 m, r_c = 500 m.
const PAPER_LIMITS: MotionLimits = MotionLimits {
    speed_mps: [10.0, 30.0],
    safety_m: 50.0,
    comm_range_m: 500.0,
};

/// Asserts that the answer's decision passes the model's checker on the interval, with the
/// energy the answer reports.
fn assert_checked(problem: &MotionProblem, answer: &IntervalSolution) {
    let decision = answer.decision().expect("a plan");
    let (_, e) = evaluate_decision(&Interval::Moving(problem.clone()), &decision).unwrap();
    assert!(e.is_feasible(), "{:?}", e.violations);
    let energy = answer.solution().energy_j().unwrap();
    assert!((e.energy_j - energy).abs() <= 1e-15 * energy.max(1.0));
}

#[test]
fn one_uav_ends_where_the_sensing_range_meets_its_reach() {
    // One UAV from q = (100, 0), base b = (0, 0), target t = (100, 100) with r_s = 80 m; v in
    // [10, 30] m/s for h = 1 s, so p lies in the annulus 10 <= |p - q| <= 30. It is the only
    // UAV, so it senses: |p - t| <= 80 (pi at 80 m = 2 ln(1 / (1e-6 * 6400)) = 10.10 >= 6), and
    // sends 5 packets * 1024 bit = 5120 bit straight to the base. With beta = 2 the energy is
    //   5120 * (50e-9 + 45e-9 + 0.1e-9 |p - b|^2) J,
    // least where |p| is least over the lens |p - q| <= 30, |p - t| <= 80. The point of the
    // reach disk nearest the base, (70, 0), is 104.4 m from t; the point of the sensing disk
    // nearest the base, t (1 - 80 / 141.42) = (43.4, 43.4), is 71.3 m from q: neither is in
    // the lens, so the optimum is a corner of the lens, where the circles |p - q| = 30 and
    // |p - t| = 80 cross. The centres are 100 m apart (vertical), so the corner lies
    //   a = (30^2 - 80^2 + 100^2) / (2 * 100) = 22.5 m above q, and
    //   sqrt(30^2 - 22.5^2) = sqrt(393.75) = 19.843 m to either side;
    // the nearer one is p* = (100 - sqrt(393.75), 22.5) = (80.157, 22.5), 30 m from q (in the
    // annulus), with |p*|^2 = (100 - sqrt(393.75))^2 + 22.5^2 = 10900 - 200 sqrt(393.75)
    // = 6931.37 m^2, speed 30 m/s and heading pi - atan(22.5 / 19.843) = 2.2935 rad:
    //   E* = 5120 * (95e-9 + 0.1e-9 * 6931.37) = 4.0353e-3 J.
    let p = interval(
        &[[100.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([100.0, 100.0], 80.0, 6.0),
        PAPER_LIMITS,
    );
    let d2 = 10900.0 - 200.0 * 393.75f64.sqrt();
    let expected = 5120.0 * (95e-9 + 0.1e-9 * d2);
    assert!((expected - 4.0353e-3).abs() < 1e-7);
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    let energy = answer.solution().energy_j().expect("a plan");
    assert!(
        (energy - expected).abs() <= 1e-6 * expected,
        "energy {energy} J, by hand {expected} J"
    );
    // No better point was missed: the search's answer is not below the optimum.
    assert!(energy >= expected * (1.0 - 1e-12));
    let m = answer.motion().unwrap()[0];
    assert!((m.speed_mps - 30.0).abs() < 1e-6, "{m:?}");
    assert!((m.heading_rad - (PI - (22.5 / 393.75f64.sqrt()).atan())).abs() < 1e-4);
    assert!((m.heading_rad - 2.2935).abs() < 1e-4);
    // The exact search proves it: the structure's relaxation is the lens itself (the reach
    // disk and the sensing disk, both convex), so its bound meets the plan.
    assert_eq!(answer.solution().status(), Status::Optimal);
    assert_eq!(answer.solution().bound_j(), Some(energy));
    assert_checked(&p, &answer);
}

#[test]
fn one_uav_sends_to_the_base_its_motion_makes_nearest() {
    // The interval of `one_uav_ends_where_the_sensing_range_meets_its_reach` (q = (100, 0),
    // target (100, 100), r_s = 80 m, reach 10..30 m) with a second base b1 = (100, 110) beside
    // b0 = (0, 0). At the start b0 is the nearer (100 m against 110 m), but the motion may
    // change that: over the lens |p - q| <= 30, |p - t| <= 80, the nearest point to b0 is
    // p0 = (80.157, 22.5), 83.25 m away (that test), and the nearest point to b1 is the
    // reach disk's point on the segment from q to b1, (100, 30), 80 m from b1 and 70 m from t
    // (inside the sensing disk; pi = 2 ln(1 / (1e-6 * 4900)) = 10.63 >= 6). So the UAV flies
    // north at 30 m/s (heading pi/2) and sends to b1 from 80 m:
    //   E* = 5120 * (95e-9 + 0.1e-9 * 6400) = 5120 * 735e-9 = 3.7632e-3 J,
    // against 4.0353e-3 J with b0 alone. Both bases stay candidates (100 + 30 > 110 - 30),
    // and the relaxation of the structure that sends to b1 is the lens, so the search proves
    // the optimum.
    let one = interval(
        &[[100.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([100.0, 100.0], 80.0, 6.0),
        PAPER_LIMITS,
    );
    let p = motion_with_bases(&one, vec![[0.0, 0.0], [100.0, 110.0]]);
    let expected = 5120.0 * 735e-9;
    for backend in [&Dp::default() as &dyn Solver, &Enumerate::default()] {
        let answer = solve(backend, &p, &SolveOptions::default()).unwrap();
        assert_eq!(answer.solution().status(), Status::Optimal);
        let energy = answer.solution().energy_j().unwrap();
        assert!(
            (energy - expected).abs() <= 1e-9 * expected,
            "{}: energy {energy} J, by hand {expected} J",
            backend.name()
        );
        let m = answer.motion().unwrap()[0];
        assert!((m.end_position[0] - 100.0).abs() < 1e-6, "{m:?}");
        assert!((m.end_position[1] - 30.0).abs() < 1e-6, "{m:?}");
        let decision = answer.decision().unwrap();
        let links = &decision.plan.links;
        assert!(
            links.len() == 1 && links[0].to == Node::Base(1),
            "{links:?}"
        );
        assert_checked(&p, &answer);
    }
    // With b1 far away (100 + 30 < 1000 - 30) only b0 is a candidate: the answer of the
    // single-base interval.
    let far = motion_with_bases(&one, vec![[0.0, 0.0], [100.0, 1000.0]]);
    let answer = solve(&Dp::default(), &far, &SolveOptions::default()).unwrap();
    let energy = answer.solution().energy_j().unwrap();
    let single = 5120.0 * (95e-9 + 0.1e-9 * (10900.0 - 200.0 * 393.75f64.sqrt()));
    assert!((energy - single).abs() <= 1e-6 * single, "{energy}");
}

/// Eight bases at one point are the one base there: with six UAVs every base is a candidate
/// of every UAV, (1 + 8 + 6)^6 = 11.4 million link combinations, past what the exact search
/// enumerates, so the local search answers, with a checked plan no cheaper than the one-base
/// interval's proven optimum and a bound no higher.
#[cfg(feature = "clarabel")]
#[test]
fn too_many_candidate_bases_leave_the_interval_to_the_local_search() {
    let one = interval(
        &[
            [0.0, 100.0],
            [100.0, 0.0],
            [100.0, 100.0],
            [-100.0, 0.0],
            [0.0, -100.0],
            [-100.0, -100.0],
        ],
        Radio::PAPER_TRACKING,
        target([30.0, 35.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    let eight = motion_with_bases(&one, vec![[0.0, 0.0]; 8]);
    assert!(super::exact::applies(&one));
    assert!(!super::exact::applies(&eight));
    let proved = solve(&Dp::default(), &one, &SolveOptions::default()).unwrap();
    assert_eq!(proved.solution().status(), Status::Optimal);
    let optimum = proved.solution().energy_j().unwrap();
    let answer = solve(&Dp::default(), &eight, &SolveOptions::default()).unwrap();
    assert_checked(&eight, &answer);
    let energy = answer.solution().energy_j().unwrap();
    let bound = answer.solution().bound_j().unwrap();
    assert!(energy >= optimum * (1.0 - 1e-9), "{energy} < {optimum}");
    assert!(bound <= optimum * (1.0 + 1e-9), "{bound} > {optimum}");
}

#[test]
fn a_tight_relaxation_proves_the_optimum() {
    // One UAV from q = (100, 0) with the target at (80, 0), r_s = 200 m: flying straight at the
    // base at v_max it ends at (70, 0), within range, 70 m from the base; no reachable point is
    // nearer. The relaxation puts the base max(0, 100 - 30) = 70 m away too, so bound and plan
    // agree: E = 5120 * (95e-9 + 0.1e-9 * 70^2) = 5120 * 585e-9 = 2.9952e-3 J, proven optimal.
    let p = interval(
        &[[100.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([80.0, 0.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Optimal);
    let energy = answer.solution().energy_j().unwrap();
    assert!((energy - 2.9952e-3).abs() < 1e-15, "{energy}");
    let m = answer.motion().unwrap()[0];
    assert!((m.end_position[0] - 70.0).abs() < 1e-9 && m.end_position[1].abs() < 1e-9);
    assert_checked(&p, &answer);
}

#[test]
fn without_an_amplifier_term_motion_cannot_change_the_cost() {
    // eps_rf = 0: every link costs eps_t per bit wherever the UAVs are, so the relaxation's
    // optimum is reached by any feasible motion with the same sensors. The contract's fleet:
    // UAVs at (0, 100), (100, 0), (100, 100), target (30, 35). One sensor suffices (pi at
    // <= 100 m is >= 2 ln 100 = 9.2 >= 6), B*h = 7000 bit admits no relaying or aggregation
    // (a relay would carry 10240 bit), so the optimum is one sensor sending straight to the
    // base: 5120 * (50e-9 + 45e-9) = 4.864e-4 J.
    let radio = Radio {
        amplifier_j_per_bit_m_beta: 0.0,
        ..Radio::PAPER_TRACKING
    };
    let p = interval(
        &[[0.0, 100.0], [100.0, 0.0], [100.0, 100.0]],
        radio,
        target([30.0, 35.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    for backend in [&Dp::default() as &dyn Solver, &Enumerate::default()] {
        let answer = solve(backend, &p, &SolveOptions::default()).unwrap();
        assert_eq!(
            answer.solution().status(),
            Status::Optimal,
            "{}",
            backend.name()
        );
        let energy = answer.solution().energy_j().unwrap();
        assert!((energy - 4.864e-4).abs() < 1e-15, "{energy}");
        assert_checked(&p, &answer);
    }
}

#[test]
fn a_target_out_of_reach_is_infeasible() {
    // The target is 1000 m away, r_s = 200 m, and the UAV flies at most 30 m: it ends at least
    // 970 m from it, so no UAV may sense.
    let p = interval(
        &[[0.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([1000.0, 0.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Infeasible);
    let reason = answer.solution().reason().unwrap();
    assert!(
        reason.starts_with("even at the closest reachable positions: "),
        "{reason}"
    );
    assert!(answer.motion().is_none() && answer.decision().is_none());
}

#[test]
fn an_unreachable_information_minimum_is_infeasible() {
    // pi is largest at the 1 m clip: 2 ln(1 / 1e-6) = 27.63; two UAVs give at most 55.3 < 60.
    let p = interval(
        &[[0.0, 100.0], [100.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([30.0, 35.0], 200.0, 60.0),
        PAPER_LIMITS,
    );
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Infeasible);
    let reason = answer.solution().reason().unwrap();
    assert!(reason.contains("closest reachable positions"), "{reason}");
    assert!(
        reason.contains("(infocon)") || reason.contains("min_info"),
        "{reason}"
    );
}

#[test]
fn pairs_that_cannot_keep_colcons_are_infeasible() {
    // 2000 m apart, each flying at most 30 m: at least 1940 m apart, beyond r_c = 500 m.
    let far = interval(
        &[[0.0, 0.0], [2000.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([30.0, 35.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    let answer = solve(&Dp::default(), &far, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Infeasible);
    let reason = answer.solution().reason().unwrap();
    assert!(
        reason.contains("(colcons)") && reason.contains("UAVs 0 and 1"),
        "{reason}"
    );
    assert!(reason.contains("1940.000 m"), "{reason}");
    // 10 m apart, each flying at most 15 m: at most 40 m apart, below r_safe = 50 m.
    let near = interval(
        &[[0.0, 0.0], [10.0, 0.0]],
        Radio::PAPER_TRACKING,
        target([30.0, 35.0], 200.0, 6.0),
        MotionLimits {
            speed_mps: [10.0, 15.0],
            ..PAPER_LIMITS
        },
    );
    let answer = solve(&Dp::default(), &near, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Infeasible);
    let reason = answer.solution().reason().unwrap();
    assert!(
        reason.contains("40.000 m") && reason.contains("safety"),
        "{reason}"
    );
}

#[test]
fn an_infeasibility_only_the_motion_shows_is_proven() {
    // The UAV starts on the target with r_s = 5 m but must fly at least 10 m: it always ends
    // outside the sensing range. The relaxation at the closest reachable positions (which
    // drops v_min) has a plan; the exact search sees that no end position within 5 m of the
    // target is reachable (the annulus 10..30 m round the start is at least 10 m from it),
    // so no sensor set exists.
    let p = interval(
        &[[50.0, 50.0]],
        Radio::PAPER_TRACKING,
        target([50.0, 50.0], 5.0, 6.0),
        PAPER_LIMITS,
    );
    let answer = solve(&Dp::default(), &p, &SolveOptions::default()).unwrap();
    assert_eq!(answer.solution().status(), Status::Infeasible);
    let reason = answer.solution().reason().unwrap();
    assert!(reason.contains("(srange)"), "{reason}");
    assert!(answer.motion().is_none() && answer.decision().is_none());
}

#[test]
fn a_raised_stop_flag_stops_the_search() {
    let p = interval(
        &[[0.0, 100.0], [100.0, 0.0], [100.0, 100.0]],
        Radio::PAPER_TRACKING,
        target([30.0, 35.0], 200.0, 6.0),
        PAPER_LIMITS,
    );
    let options = SolveOptions::default().with_stop_flag(Arc::new(AtomicBool::new(true)));
    let answer = solve(&Dp::default(), &p, &options).unwrap();
    assert_eq!(answer.solution().status(), Status::LimitReached);
    assert!(answer.solution().reason().unwrap().contains("limit"));
}

/// A random small motion interval: 2 or 3 UAVs within 120 m of a point within 200 m of the
/// base, a target within 100 m of that point, r_s in [40, 250] m, pi_min in [0, 14] (ln or
/// log10), speeds from hovering to 45 m/s, safety up to 60 m, r_c from 250 m, bandwidth from one
/// stream to loose, batteries that may bind.
fn random_interval(rng: &mut SplitMix64) -> MotionProblem {
    let n = 2 + (rng.next_u64() % 2) as usize;
    let centre = [rng.uniform(-200.0, 200.0), rng.uniform(-200.0, 200.0)];
    let near = |rng: &mut SplitMix64, r: f64| {
        [
            centre[0] + rng.uniform(-r, r),
            centre[1] + rng.uniform(-r, r),
        ]
    };
    let uavs: Vec<Uav> = (0..n)
        .map(|_| Uav {
            position: near(rng, 120.0),
            battery_j: (rng.uniform(0.0, 1.0) < 0.3).then(|| rng.uniform(2e-3, 20e-3)),
            energy_weight: 1.0,
        })
        .collect();
    let radio = Radio {
        bandwidth_bps: rng.uniform(5500.0, 40000.0),
        ..Radio::PAPER_TRACKING
    };
    let information = if rng.uniform(0.0, 1.0) < 0.5 {
        InfoBase::Ln
    } else {
        InfoBase::Log10
    };
    let t = Target {
        information,
        ..target(
            near(rng, 100.0),
            rng.uniform(40.0, 250.0),
            rng.uniform(0.0, 14.0),
        )
    };
    let v_min = rng.uniform(0.0, 15.0);
    let safety_m = rng.uniform(0.0, 60.0);
    let limits = MotionLimits {
        speed_mps: [v_min, v_min + rng.uniform(0.0, 30.0)],
        safety_m,
        comm_range_m: safety_m + rng.uniform(250.0, 500.0),
    };
    let start = Problem::new(
        uavs,
        [0.0, 0.0],
        vec![DataType {
            gamma: rng.uniform(0.0, 1.0),
            sensing_rate: 5.0,
        }],
        Sensing::Choice(SensorChoice {
            info_gain: vec![0.0; n],
            min_info: t.min_info,
            eligible: vec![false; n],
        }),
        radio,
    )
    .unwrap();
    MotionProblem::new(start, t, limits).unwrap()
}

/// A uniformly random motion of every UAV: speed in [v_min, v_max], heading in [0, 2 pi).
fn random_motion(rng: &mut SplitMix64, p: &MotionProblem) -> Vec<Motion> {
    let [v_min, v_max] = p.limits().speed_mps;
    p.start()
        .uavs()
        .iter()
        .map(|u| {
            Motion::fly(
                u.position,
                rng.uniform(v_min, v_max),
                rng.uniform(0.0, TAU),
                p.interval_s(),
            )
        })
        .collect()
}

/// Solves `cases` intervals drawn by `draw` and checks the relaxation's bound and the reported
/// bound against 150 random motions each (the backend's optimum and 20 random plans at every
/// motion that keeps the motion limits); returns (feasible samples, intervals with one).
fn bound_never_exceeds_samples(
    rng: &mut SplitMix64,
    cases: usize,
    mut draw: impl FnMut(&mut SplitMix64) -> MotionProblem,
) -> (usize, usize) {
    let options = SolveOptions::default();
    let reference = Enumerate::default();
    let (mut feasible_samples, mut intervals_with_samples) = (0, 0);
    for case in 0..cases {
        let p = draw(rng);
        let relaxed = relaxation(&p).unwrap();
        let clock = Clock::new(&options, std::time::Instant::now());
        let bound = lower_bound(&reference, &relaxed, &clock, &mut 0).unwrap();
        let answer = solve(&Dp::default(), &p, &options).unwrap();
        let reported = answer.solution().bound_j();
        let mut found = false;
        let mut best_sample = f64::INFINITY;
        for _ in 0..150 {
            let motion = random_motion(rng, &p);
            if !p.check_motion(&motion).is_empty() {
                continue;
            }
            let ends: Vec<[f64; 2]> = motion.iter().map(|m| m.end_position).collect();
            let at = p.at(&ends).unwrap();
            // The backend's optimum at the sampled end positions, and random plans there
            // judged by the model's checker alone.
            let mut energies = Vec::new();
            if let Some(e) = reference.solve(&at, &options).unwrap().energy_j() {
                energies.push(e);
            }
            for _ in 0..20 {
                let choices: Vec<u32> = (0..3 * p.n()).map(|_| rng.next_u64() as u32).collect();
                let plan = plan_from_choices(&at, &choices);
                let e = evaluate(&at, &plan);
                if e.is_feasible() {
                    energies.push(e.energy_j);
                }
            }
            for e in energies {
                found = true;
                best_sample = best_sample.min(e);
                feasible_samples += 1;
                let Relaxed::Bound(b) = bound else {
                    panic!(
                        "case {case}: relaxation infeasible, yet a sampled decision costs {e} J"
                    );
                };
                assert!(
                    b <= e * (1.0 + 1e-12),
                    "case {case}: bound {b} J > sample {e} J"
                );
                let r = reported.expect("a feasible interval has a bound");
                assert!(
                    r <= e * (1.0 + 1e-12),
                    "case {case}: reported {r} J > {e} J"
                );
                assert_ne!(
                    answer.solution().status(),
                    Status::Infeasible,
                    "case {case}"
                );
            }
        }
        intervals_with_samples += usize::from(found);
        // Not a theorem (the search is local), but on these seeds it is never beaten by the
        // sampler's 150 random motions: a guard against the search getting worse.
        if found {
            let e = answer
                .solution()
                .energy_j()
                .expect("the search finds a plan too");
            assert!(
                e <= best_sample * (1.0 + 1e-9),
                "case {case}: {e} J > {best_sample} J"
            );
        }
        if answer.solution().plan().is_some() {
            assert_checked(&p, &answer);
        }
    }
    (feasible_samples, intervals_with_samples)
}

#[test]
fn the_bound_never_exceeds_a_sampled_feasible_decision() {
    let mut rng = SplitMix64::new(0x6d6f_7469_6f6e);
    let (feasible_samples, intervals_with_samples) =
        bound_never_exceeds_samples(&mut rng, 40, random_interval);
    // The sampler is not vacuous.
    assert!(
        intervals_with_samples >= 20,
        "{intervals_with_samples} of 40"
    );
    assert!(feasible_samples >= 5000, "{feasible_samples}");
}

/// A random interval of [`random_interval`] with 2 or 3 bases: b0 at (0, 0) and the others
/// within 250 m of UAV 0's start, so that which base is nearest can depend on the motion.
fn random_interval_with_bases(rng: &mut SplitMix64) -> MotionProblem {
    let p = random_interval(rng);
    let q = p.start().uavs()[0].position;
    let extra = 1 + (rng.next_u64() % 2) as usize;
    let bases = std::iter::once([0.0, 0.0])
        .chain((0..extra).map(|_| {
            [
                q[0] + rng.uniform(-250.0, 250.0),
                q[1] + rng.uniform(-250.0, 250.0),
            ]
        }))
        .collect();
    motion_with_bases(&p, bases)
}

#[test]
fn with_several_bases_the_bound_never_exceeds_a_sampled_feasible_decision() {
    let mut rng = SplitMix64::new(0x6261_7365_7331);
    let (feasible_samples, intervals_with_samples) =
        bound_never_exceeds_samples(&mut rng, 24, random_interval_with_bases);
    assert!(
        intervals_with_samples >= 12,
        "{intervals_with_samples} of 24"
    );
    assert!(feasible_samples >= 3000, "{feasible_samples}");
}

/// Solves `cases` intervals drawn by `draw` exactly and checks that neither the objective
/// sum_i w_i E_i of the answer (its energy when every weight is 1) nor its bound is beaten by
/// the reference's grid of motions; returns how many intervals the reference could compare.
fn never_beaten_by_the_reference(
    rng: &mut SplitMix64,
    cases: usize,
    mut draw: impl FnMut(&mut SplitMix64) -> MotionProblem,
) -> usize {
    let options = SolveOptions::default();
    let mut compared = 0;
    for case in 0..cases {
        let p = draw(rng);
        let (speeds, headings) = if p.n() == 2 { (4, 32) } else { (3, 10) };
        let reference = reference::reference(&p, speeds, headings, 2);
        let answer = solve(&Dp::default(), &p, &options).unwrap();
        let status = answer.solution().status();
        eprintln!(
            "case {case}: n {} status {status} objective {:?} bound {:?} reference {:?}",
            p.n(),
            answer.solution().objective_j(),
            answer.solution().bound_j(),
            reference.as_ref().map(|r| r.energy_j)
        );
        if answer.solution().plan().is_some() {
            assert_checked(&p, &answer);
        }
        let Some(r) = reference else {
            continue;
        };
        compared += 1;
        assert_ne!(status, Status::Infeasible, "case {case}: {r:?}");
        let e = answer.solution().objective_j().expect("a plan");
        assert!(
            e <= r.energy_j * (1.0 + 1e-9),
            "case {case}: {e} J > reference {} J at {:?}",
            r.energy_j,
            r.controls
        );
        let b = answer.solution().bound_j().unwrap();
        assert!(b <= r.energy_j * (1.0 + 1e-9), "case {case}: bound {b} J");
    }
    compared
}

#[test]
fn the_exact_search_is_never_beaten_by_the_reference() {
    let mut rng = SplitMix64::new(0x7265_6665_7265_6e63);
    let compared = never_beaten_by_the_reference(&mut rng, 24, random_interval);
    assert!(compared >= 12, "{compared} of 24");
}

#[test]
fn with_several_bases_the_exact_search_is_never_beaten_by_the_reference() {
    let mut rng = SplitMix64::new(0x6261_7365_7332);
    let compared = never_beaten_by_the_reference(&mut rng, 24, random_interval_with_bases);
    assert!(compared >= 12, "{compared} of 24");
}

/// `p` with every UAV's energy weight drawn from [0.2, 5].
fn weighted(p: MotionProblem, rng: &mut SplitMix64) -> MotionProblem {
    let w: Vec<f64> = (0..p.n()).map(|_| rng.uniform(0.2, 5.0)).collect();
    let start = uavflow_testkit::with_weights(p.start(), &w);
    MotionProblem::new(start, *p.target(), *p.limits()).unwrap()
}

/// As above with energy weights: the exact search minimises sum_i w_i E_i.
#[test]
fn the_exact_search_is_never_beaten_by_the_reference_with_energy_weights() {
    let mut rng = SplitMix64::new(0x7765_6967_6874);
    let compared = never_beaten_by_the_reference(&mut rng, 12, |rng| {
        let p = random_interval(rng);
        weighted(p, rng)
    });
    assert!(compared >= 6, "{compared} of 12");
}
