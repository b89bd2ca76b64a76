//! Mixed-integer second-order-cone programs with hand-computed optima.

use approx::assert_abs_diff_eq;
use uavflow_bnb::{
    solve, BranchingRule, NodeSelection, Outcome, Problem, ProblemBuilder, Settings, Status, VarId,
};

/// Proptest case count: `BNB_PROPTEST_CASES` from the environment, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("BNB_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn assert_optimal(out: &Outcome, obj: f64, tol: f64) {
    assert_eq!(out.status, Status::Optimal, "{out:?}");
    assert_abs_diff_eq!(out.objective.unwrap(), obj, epsilon = tol);
    assert!(out.bound <= out.objective.unwrap() + 1e-9);
}

fn settings_variants() -> Vec<Settings> {
    vec![
        Settings::default(),
        Settings::builder()
            .branching(BranchingRule::MostFractional)
            .node_selection(NodeSelection::BestBound)
            .build()
            .unwrap(),
        Settings::builder()
            .rounding_heuristic(false)
            .scaling(false)
            .build()
            .unwrap(),
    ]
}

/// Choose one of four candidate points; the chosen point must lie in a disk.
fn discrete_points(radius: f64) -> (Problem, Vec<VarId>) {
    let pts = [(0.0, 0.0), (3.0, 0.0), (0.0, 4.0), (2.0, 2.0)];
    let cost = [1.0, 5.0, 2.0, 3.0];
    let mut b = ProblemBuilder::new();
    let z: Vec<VarId> = (0..4).map(|k| b.add_binary(format!("pick{k}"))).collect();
    let px = b.add_continuous("px", f64::NEG_INFINITY, f64::INFINITY);
    let py = b.add_continuous("py", f64::NEG_INFINITY, f64::INFINITY);
    b.add_eq("one", z.iter().map(|&v| (v, 1.0)), 1.0);
    // px = sum_k z_k x_k, py = sum_k z_k y_k
    b.add_eq(
        "px_def",
        std::iter::once((px, 1.0)).chain(z.iter().zip(&pts).map(|(&v, p)| (v, -p.0))),
        0.0,
    );
    b.add_eq(
        "py_def",
        std::iter::once((py, 1.0)).chain(z.iter().zip(&pts).map(|(&v, p)| (v, -p.1))),
        0.0,
    );
    // || (px - 2.5, py - 0.5) || <= radius
    b.add_soc(
        "disk",
        vec![(vec![(px, 1.0)], -2.5), (vec![(py, 1.0)], -0.5)],
        (vec![], radius),
    );
    for (&v, &c) in z.iter().zip(&cost) {
        b.set_objective_coefficient(v, c);
    }
    (b.build().unwrap(), z)
}

#[test]
fn choose_one_of_several_points_in_a_disk() {
    // Distances to the centre (2.5, 0.5):
    //   (0,0): sqrt(6.25 + 0.25) = 2.550   (3,0): sqrt(0.25 + 0.25) = 0.707
    //   (0,4): sqrt(6.25 + 12.25) = 4.301  (2,2): sqrt(0.25 + 2.25) = 1.581
    // Radius 1.6: points (3,0) (cost 5) and (2,2) (cost 3) are inside -> optimum 3, pick #3.
    // Radius 1.2: only (3,0) -> optimum 5. The relaxation can mix the cheap point (0,0)
    // with (3,0), so branching is needed.
    for s in settings_variants() {
        let (p, z) = discrete_points(1.6);
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, 3.0, 1e-6);
        assert_eq!(out.x.as_ref().unwrap()[z[3].index()], 1.0);
        let (p, z) = discrete_points(1.2);
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, 5.0, 1e-6);
        assert_eq!(out.x.as_ref().unwrap()[z[1].index()], 1.0);
        // Radius 0.5: no point qualifies (closest is 0.707 away).
        let (p, _) = discrete_points(0.5);
        assert_eq!(solve(&p, &s, &[]).unwrap().status, Status::Infeasible);
    }
}

/// A UAV at the origin may move within `reach`; observing the target at (4, 0) (sensing
/// radius 1.5, switched by a binary with big-M 10) earns `reward`; moving costs its distance.
fn sensing_problem(reach: f64, reward: f64) -> Problem {
    let mut b = ProblemBuilder::new();
    let x = b.add_continuous("x", -10.0, 10.0);
    let y = b.add_continuous("y", -10.0, 10.0);
    let t = b.add_continuous("dist", 0.0, f64::INFINITY);
    let z = b.add_binary("observe");
    // ||(x, y)|| <= t  (epigraph of the motion cost)
    b.add_soc(
        "motion",
        vec![(vec![(x, 1.0)], 0.0), (vec![(y, 1.0)], 0.0)],
        (vec![(t, 1.0)], 0.0),
    );
    // ||(x, y)|| <= reach
    b.add_soc(
        "reach",
        vec![(vec![(x, 1.0)], 0.0), (vec![(y, 1.0)], 0.0)],
        (vec![], reach),
    );
    // ||(x - 4, y)|| <= 1.5 + 10 (1 - z)
    b.add_soc(
        "sense",
        vec![(vec![(x, 1.0)], -4.0), (vec![(y, 1.0)], 0.0)],
        (vec![(z, -10.0)], 11.5),
    );
    b.set_objective_coefficient(t, 1.0);
    b.set_objective_coefficient(z, -reward);
    b.build().unwrap()
}

#[test]
fn binary_switched_sensing_disk() {
    // z = 1: the closest point of the sensing disk to the origin is (2.5, 0), distance 2.5.
    // z = 0: stay at the origin, cost 0.
    // reach 3, reward 3: z = 1 gives 2.5 - 3 = -0.5 < 0 -> optimum -0.5 at (2.5, 0).
    //   (The relaxation is fractional: with z = 0.75 the disk radius is 4 and the origin
    //    qualifies, cost -2.25.)
    // reach 3, reward 2: 2.5 - 2 = 0.5 > 0 -> optimum 0 with z = 0.
    // reach 2, reward 3: (2.5, 0) is out of reach -> z = 0, optimum 0.
    for s in settings_variants() {
        let out = solve(&sensing_problem(3.0, 3.0), &s, &[]).unwrap();
        assert_optimal(&out, -0.5, 1e-5);
        let x = out.x.unwrap();
        assert_eq!(x[3], 1.0);
        assert_abs_diff_eq!(x[0], 2.5, epsilon = 1e-4);
        assert_abs_diff_eq!(x[1], 0.0, epsilon = 1e-4);
        let out = solve(&sensing_problem(3.0, 2.0), &s, &[]).unwrap();
        assert_optimal(&out, 0.0, 1e-5);
        assert_eq!(out.x.unwrap()[3], 0.0);
        let out = solve(&sensing_problem(2.0, 3.0), &s, &[]).unwrap();
        assert_optimal(&out, 0.0, 1e-5);
        assert_eq!(out.x.unwrap()[3], 0.0);
    }
}

#[test]
fn integer_points_in_a_rotated_ellipse_infeasible() {
    // || (x + y - 1, x - y) || <= 0.5 with integers x, y in [-5, 5]. The implied linear rows
    // |x + y - 1| <= 0.5 and |x - y| <= 0.5 force x + y = 1 and x = y for integers, which is
    // impossible (2x = 1); the continuous relaxation (x = y = 0.5) is feasible.
    let mut b = ProblemBuilder::new();
    let x = b.add_integer("x", -5.0, 5.0);
    let y = b.add_integer("y", -5.0, 5.0);
    b.add_soc(
        "ellipse",
        vec![
            (vec![(x, 1.0), (y, 1.0)], -1.0),
            (vec![(x, 1.0), (y, -1.0)], 0.0),
        ],
        (vec![], 0.5),
    );
    b.set_objective_coefficient(x, 1.0);
    let p = b.build().unwrap();
    for s in settings_variants() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_eq!(out.status, Status::Infeasible, "{out:?}");
    }
}

#[test]
fn integer_point_nearest_to_target() {
    // min t s.t. ||(x - 1.4, y - 2.6)|| <= t, x, y integers in [0, 5].
    // Nearest integer point is (1, 3): distance sqrt(0.16 + 0.16) = 0.565685...
    let mut b = ProblemBuilder::new();
    let x = b.add_integer("x", 0.0, 5.0);
    let y = b.add_integer("y", 0.0, 5.0);
    let t = b.add_continuous("t", 0.0, f64::INFINITY);
    b.add_soc(
        "dist",
        vec![(vec![(x, 1.0)], -1.4), (vec![(y, 1.0)], -2.6)],
        (vec![(t, 1.0)], 0.0),
    );
    b.set_objective_coefficient(t, 1.0);
    let p = b.build().unwrap();
    for s in settings_variants() {
        let out = solve(&p, &s, &[]).unwrap();
        assert_optimal(&out, 0.32f64.sqrt(), 1e-6);
        assert_eq!(&out.x.unwrap()[..2], &[1.0, 3.0]);
    }
}

#[test]
fn determinism_misocp() {
    let p = sensing_problem(3.0, 3.0);
    let a = solve(&p, &Settings::default(), &[]).unwrap();
    let b = solve(&p, &Settings::default(), &[]).unwrap();
    assert_eq!(
        (a.status, &a.x, a.objective, a.bound, a.nodes),
        (b.status, &b.x, b.objective, b.bound, b.nodes)
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: cases(32), ..Default::default() })]

    /// Random "pick one point inside a disk" problems against the closed-form answer.
    #[test]
    fn random_point_selection_matches_enumeration(
        pts in proptest::collection::vec((-50i32..50, -50i32..50, 1u32..20), 2..7),
        centre in (-30i32..30, -30i32..30),
        radius in 5u32..60,
    ) {
        let mut b = ProblemBuilder::new();
        let z: Vec<VarId> = (0..pts.len()).map(|k| b.add_binary(format!("pick{k}"))).collect();
        let px = b.add_continuous("px", f64::NEG_INFINITY, f64::INFINITY);
        let py = b.add_continuous("py", f64::NEG_INFINITY, f64::INFINITY);
        b.add_eq("one", z.iter().map(|&v| (v, 1.0)), 1.0);
        let coords = |k: usize| (f64::from(pts[k].0) / 10.0, f64::from(pts[k].1) / 10.0);
        b.add_eq("px_def", std::iter::once((px, 1.0)).chain((0..pts.len()).map(|k| (z[k], -coords(k).0))), 0.0);
        b.add_eq("py_def", std::iter::once((py, 1.0)).chain((0..pts.len()).map(|k| (z[k], -coords(k).1))), 0.0);
        let (cx, cy, r) = (f64::from(centre.0) / 10.0, f64::from(centre.1) / 10.0, f64::from(radius) / 10.0);
        b.add_soc("disk", vec![(vec![(px, 1.0)], -cx), (vec![(py, 1.0)], -cy)], (vec![], r));
        for (k, &v) in z.iter().enumerate() {
            b.set_objective_coefficient(v, f64::from(pts[k].2));
        }
        let p = b.build().unwrap();
        // Points within 1e-3 of the circle are ambiguous under tolerances; skip those cases.
        let dist = |k: usize| ((coords(k).0 - cx).powi(2) + (coords(k).1 - cy).powi(2)).sqrt();
        proptest::prop_assume!((0..pts.len()).all(|k| (dist(k) - r).abs() > 1e-3));
        let best = (0..pts.len()).filter(|&k| dist(k) <= r).map(|k| f64::from(pts[k].2)).reduce(f64::min);
        let out = solve(&p, &Settings::default(), &[]).unwrap();
        match best {
            None => proptest::prop_assert_eq!(out.status, Status::Infeasible),
            Some(best) => {
                proptest::prop_assert_eq!(out.status, Status::Optimal);
                proptest::prop_assert!((out.objective.unwrap() - best).abs() < 1e-6, "{:?} vs {}", out.objective, best);
            }
        }
    }
}
