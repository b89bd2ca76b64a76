//! The `dp` backend agrees with the `enumerate` reference (and with HiGHS when the `highs`
//! feature is on) on feasibility and on the optimal objective sum_i w_i E_i (the energy when
//! every weight is 1), to 1e-6 relative, and its bounds are bounds, on the seeded
//! instance families of the benchmark up to 8 UAVs (every family the reference accepts, the
//! shared channel's included) and on
//! random instances (against the reference only: `backend_parity.rs` covers HiGHS there); every
//! plan it returns passes the model's checker.

use proptest::prelude::*;
use uavflow::model::{evaluate, Problem};
use uavflow::solvers::{Backend, Solution, SolveError, SolveOptions, Status};
use uavflow_testkit::{
    arb_problem, arb_shared_problem, arb_weighted, seeded_problem, with_weights, BandwidthRegime,
    Family, Size, SplitMix64,
};

/// `Ok(None)` when the reference refuses the instance as too large.
fn reference(problem: &Problem) -> Option<Solution> {
    match Backend::Enumerate
        .solver()
        .unwrap()
        .solve(problem, &SolveOptions::default())
    {
        Ok(s) => Some(s),
        Err(SolveError::TooLarge { .. }) => None,
        Err(e) => panic!("enumerate failed: {e}"),
    }
}

/// Why `dp`'s answer differs from `other`'s, if it does.
fn disagreement(problem: &Problem, dp: &Solution, other: &Solution) -> Option<String> {
    let name = other.solver();
    if dp.status() != other.status() {
        return Some(format!(
            "status dp {} ({:?}) vs {name} {} ({:?})",
            dp.status(),
            dp.reason(),
            other.status(),
            other.reason()
        ));
    }
    if let (Some(b), Some(r)) = (dp.bound_j(), other.objective_j()) {
        if b > r + 1e-6 * r.abs().max(1e-12) {
            return Some(format!("dp's bound {b} J above {name}'s optimum {r} J"));
        }
    }
    if let (Some(e), Some(r)) = (dp.objective_j(), other.objective_j()) {
        if (e - r).abs() > 1e-6 * r.abs().max(1e-12) {
            return Some(format!("dp {e} J vs {name} {r} J"));
        }
        let eval = evaluate(problem, dp.plan().unwrap().plan());
        if !eval.is_feasible() {
            return Some(format!("dp plan rejected: {:?}", eval.violations));
        }
    }
    None
}

/// Compares `dp` with the reference and, when `with_highs` and compiled in, with HiGHS; `Ok(false)`
/// when the reference refuses the instance.
fn compare(problem: &Problem, with_highs: bool) -> Result<bool, String> {
    let Some(r) = reference(problem) else {
        return Ok(false);
    };
    assert!(matches!(r.status(), Status::Optimal | Status::Infeasible));
    let dp = Backend::Dp
        .solver()
        .unwrap()
        .solve(problem, &SolveOptions::default())
        .map_err(|e| format!("dp failed: {e}"))?;
    if let Some(d) = disagreement(problem, &dp, &r) {
        return Err(d);
    }
    if with_highs && Backend::Highs.is_compiled() {
        let h = Backend::Highs
            .solver()
            .unwrap()
            .solve(problem, &SolveOptions::default())
            .map_err(|e| format!("highs failed: {e}"))?;
        if let Some(d) = disagreement(problem, &dp, &h) {
            return Err(d);
        }
    }
    Ok(true)
}

fn families(uavs: usize, types: usize, sensor_choice: bool) -> Vec<Family> {
    let mut out = Vec::new();
    for bandwidth in [
        BandwidthRegime::Loose,
        BandwidthRegime::Binding,
        BandwidthRegime::Tight,
        BandwidthRegime::Shared,
    ] {
        for binding_batteries in [false, true] {
            out.push(Family {
                uavs,
                types,
                sensor_choice,
                bandwidth,
                binding_batteries,
            });
        }
    }
    out
}

/// Compares on `seeds` seeds of every family of the sizes given (with energy weights drawn
/// from [0.2, 5] by the seed when `weighted`); returns how many instances the reference
/// accepted.
fn seeded(sizes: &[(usize, usize, bool)], seeds: u64, weighted: bool) -> usize {
    let mut compared = 0;
    for &(n, m, choice) in sizes {
        for f in families(n, m, choice) {
            for seed in 0..seeds {
                let mut p = seeded_problem(f, seed);
                if weighted {
                    let mut rng = SplitMix64::new(seed ^ 0x5EED_F00D);
                    let w: Vec<f64> = (0..p.n()).map(|_| rng.uniform(0.2, 5.0)).collect();
                    p = with_weights(&p, &w);
                }
                match compare(&p, true) {
                    Ok(true) => compared += 1,
                    Ok(false) => {}
                    Err(e) => panic!("{f:?} seed {seed}: {e}"),
                }
            }
        }
    }
    compared
}

#[test]
fn one_type_fixed_sensors_up_to_8_uavs() {
    let sizes: Vec<_> = (1..=8).map(|n| (n, 1, false)).collect();
    let seeds = if Backend::Highs.is_compiled() { 3 } else { 8 };
    assert!(seeded(&sizes, seeds, false) > 0);
}

#[test]
fn sensor_choice_up_to_8_uavs() {
    let sizes: Vec<_> = (1..=8).map(|n| (n, 1, true)).collect();
    let seeds = if Backend::Highs.is_compiled() { 3 } else { 8 };
    assert!(seeded(&sizes, seeds, false) > 0);
}

/// The families with energy weights, one and two types, fixed sensors and sensor choice.
#[test]
fn weighted_families_up_to_7_uavs() {
    let sizes: Vec<_> = (1..=7)
        .flat_map(|n| [(n, 1, false), (n, 1, true), (n, 2, false)])
        .collect();
    let seeds = if Backend::Highs.is_compiled() { 2 } else { 4 };
    assert!(seeded(&sizes, seeds, true) > 0);
}

#[test]
fn several_types_where_the_reference_can_go() {
    let sizes: Vec<_> = (1..=8)
        .flat_map(|n| [(n, 2, false), (n, 3, false)])
        .collect();
    let seeds = if Backend::Highs.is_compiled() { 3 } else { 8 };
    assert!(seeded(&sizes, seeds, false) > 0);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    /// Random instances of up to 6 UAVs with one type (fixed sensors or sensor choice).
    #[test]
    fn dp_agrees_one_type(problem in arb_problem(Size { max_uavs: 6, max_types: 1 })) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// Random instances of up to 4 UAVs with up to 3 types, coupled by bandwidth and battery.
    #[test]
    fn dp_agrees_several_types(problem in arb_problem(Size { max_uavs: 4, max_types: 3 })) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// The shared channel: up to 6 UAVs with one type (fixed sensors or sensor choice).
    #[test]
    fn dp_agrees_shared_one_type(problem in arb_shared_problem(Size { max_uavs: 6, max_types: 1 })) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// The shared channel: up to 4 UAVs with up to 3 types, every type on the one channel.
    #[test]
    fn dp_agrees_shared_several_types(
        problem in arb_shared_problem(Size { max_uavs: 4, max_types: 3 })
    ) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// Energy weights in [0.2, 5] (some 1): up to 6 UAVs with one type.
    #[test]
    fn dp_agrees_weighted_one_type(
        problem in arb_weighted(arb_problem(Size { max_uavs: 6, max_types: 1 }))
    ) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// Energy weights: up to 4 UAVs with up to 3 types, coupled by bandwidth and battery.
    #[test]
    fn dp_agrees_weighted_several_types(
        problem in arb_weighted(arb_problem(Size { max_uavs: 4, max_types: 3 }))
    ) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }

    /// Energy weights on the shared channel: up to 5 UAVs with up to 2 types.
    #[test]
    fn dp_agrees_weighted_shared(
        problem in arb_weighted(arb_shared_problem(Size { max_uavs: 5, max_types: 2 }))
    ) {
        compare(&problem, false).map_err(TestCaseError::fail)?;
    }
}
