//! Every compiled backend agrees with the exact reference on feasibility and on the optimal
//! objective sum_i w_i E_i (the energy when every weight is 1; to 1e-6 relative), its bound
//! never exceeds the reference's optimum, and every plan it returns passes the model's
//! checker. The
//! reference is `enumerate`; instances it refuses as too large are compared against the first
//! compiled backend, in `Backend::ALL` order, that proves an optimum or infeasibility.

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;
use uavflow::model::{evaluate, Problem};
use uavflow::model::{BandwidthScope, Snapshot};
use uavflow::solvers::{Backend, Solution, SolveError, SolveOptions, Status};
use uavflow_testkit::{arb_bases, arb_problem, arb_shared_problem, arb_weighted, Size};

fn run(backend: Backend, problem: &Problem) -> Option<Solution> {
    match backend
        .solver()
        .unwrap()
        .solve(problem, &SolveOptions::default())
    {
        Ok(s) => Some(s),
        Err(SolveError::TooLarge { .. }) => None,
        Err(e) => panic!(
            "{backend}: {e}\nthe problem as a snapshot: {}",
            serde_json::to_string(&Snapshot::from_problem(problem)).unwrap_or_default()
        ),
    }
}

fn compare(problem: &Problem) -> Result<(), TestCaseError> {
    let results: Vec<(Backend, Solution)> = Backend::exact()
        .into_iter()
        .filter_map(|b| run(b, problem).map(|s| (b, s)))
        .collect();
    let Some((ref_name, reference)) = results.first() else {
        return Ok(());
    };
    prop_assert!(
        matches!(reference.status(), Status::Optimal | Status::Infeasible),
        "{} returned {}",
        ref_name,
        reference.status()
    );
    for (backend, s) in &results[1..] {
        prop_assert_eq!(
            s.status(),
            reference.status(),
            "{} vs {}",
            backend,
            ref_name
        );
        if let (Some(b), Some(r)) = (s.bound_j(), reference.objective_j()) {
            prop_assert!(
                b <= r + 1e-6 * r.abs().max(1e-12),
                "{}: bound {} J above {}'s optimum {} J",
                backend,
                b,
                ref_name,
                r
            );
        }
        if let (Some(e), Some(r)) = (s.objective_j(), reference.objective_j()) {
            prop_assert!(
                (e - r).abs() <= 1e-6 * r.abs().max(1e-12),
                "{}: {} J, {}: {} J",
                backend,
                e,
                ref_name,
                r
            );
            let eval = evaluate(problem, s.plan().unwrap().plan());
            prop_assert!(eval.is_feasible(), "{:?}", eval.violations);
        }
    }
    Ok(())
}

proptest! {
    // 128 cases with HiGHS compiled in (CI's `--all-features` run), 48 without: the default
    // run repeats the same draws against fewer backends.
    #![proptest_config(ProptestConfig {
        cases: if cfg!(feature = "highs") { 128 } else { 48 },
        ..ProptestConfig::default()
    })]

    /// Up to 5 UAVs with one type (fixed sensors or sensor choice).
    #[test]
    fn backends_agree_one_type(problem in arb_problem(Size { max_uavs: 5, max_types: 1 })) {
        compare(&problem)?;
    }

    /// Up to 4 UAVs with up to 3 types, where types couple through bandwidth and battery.
    #[test]
    fn backends_agree_several_types(problem in arb_problem(Size { max_uavs: 4, max_types: 3 })) {
        compare(&problem)?;
    }

    /// Up to 5 UAVs with up to 3 types.
    #[test]
    fn backends_agree_five_uavs_three_types(problem in arb_problem(Size { max_uavs: 5, max_types: 3 })) {
        compare(&problem)?;
    }

    /// The shared channel, up to 5 UAVs with one type (fixed sensors or sensor choice): B h
    /// relative to what the fleet senses, or just below what the unlimited optimum sends.
    #[test]
    fn backends_agree_shared_one_type(problem in shared(Size { max_uavs: 5, max_types: 1 })) {
        compare(&problem)?;
    }

    /// The same with up to 4 UAVs and up to 3 types (the channel couples every type).
    #[test]
    fn backends_agree_shared_several_types(problem in shared(Size { max_uavs: 4, max_types: 3 })) {
        compare(&problem)?;
    }

    /// Energy weights w_i in [0.2, 5] (some 1): up to 5 UAVs, one type.
    #[test]
    fn backends_agree_weighted_one_type(
        problem in arb_weighted(arb_problem(Size { max_uavs: 5, max_types: 1 })),
    ) {
        compare(&problem)?;
    }

    /// Energy weights with up to 4 UAVs and up to 3 types coupled by bandwidth and battery.
    #[test]
    fn backends_agree_weighted_several_types(
        problem in arb_weighted(arb_problem(Size { max_uavs: 4, max_types: 3 })),
    ) {
        compare(&problem)?;
    }

    /// Energy weights under the shared channel, up to 4 UAVs and up to 2 types.
    #[test]
    fn backends_agree_weighted_shared(
        problem in arb_weighted(shared(Size { max_uavs: 4, max_types: 2 })),
    ) {
        compare(&problem)?;
    }
}

proptest! {
    // Few cases: these instances are as large as the ones above, and CI is near its budget.
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    /// Two or three bases (a `bases` list), up to 6 UAVs with one type: `dp`, `enumerate` and
    /// the protocols' reduction to each sender's nearest base against `bnb` and HiGHS, which
    /// solve the formulation with one link per base.
    #[test]
    fn backends_agree_bases_one_type(
        problem in arb_bases(arb_problem(Size { max_uavs: 6, max_types: 1 })),
    ) {
        compare(&problem)?;
    }

    /// Several bases, up to 4 UAVs and up to 3 types.
    #[test]
    fn backends_agree_bases_several_types(
        problem in arb_bases(arb_problem(Size { max_uavs: 4, max_types: 3 })),
    ) {
        compare(&problem)?;
    }

    /// Several bases under the shared channel, up to 5 UAVs and up to 2 types.
    #[test]
    fn backends_agree_bases_shared(
        problem in arb_bases(shared(Size { max_uavs: 5, max_types: 2 })),
    ) {
        compare(&problem)?;
    }

    /// Several bases with energy weights, up to 5 UAVs and one type.
    #[test]
    fn backends_agree_bases_weighted_one_type(
        problem in arb_weighted(arb_bases(arb_problem(Size { max_uavs: 5, max_types: 1 }))),
    ) {
        compare(&problem)?;
    }

    /// Several bases with energy weights, up to 4 UAVs and up to 2 types.
    #[test]
    fn backends_agree_bases_weighted_several_types(
        problem in arb_weighted(arb_bases(arb_problem(Size { max_uavs: 4, max_types: 2 }))),
    ) {
        compare(&problem)?;
    }
}

/// Both shared-channel generators, equally often.
fn shared(size: Size) -> impl Strategy<Value = Problem> {
    prop_oneof![arb_shared_problem(size), binding_shared(size)]
}

/// Random problems under the shared scope with B h between what the optimum without a
/// bandwidth limit sends (found by `enumerate`) and halfway down to a lower bound on what any
/// plan sends (`least_channel_bits`), so that the channel binds.
fn binding_shared(size: Size) -> impl Strategy<Value = Problem> {
    (arb_problem(size), 0.0..0.5f64).prop_map(|(p, factor)| {
        let free = unlimited(&p);
        let sent = run(Backend::Enumerate, &free)
            .and_then(|s| s.plan().map(|plan| plan.evaluation().channel_bits))
            .unwrap_or(p.radio().capacity_bits());
        let least = uavflow::model::least_channel_bits(&p);
        let mut s = Snapshot::from_problem(&p);
        s.radio.bandwidth_scope = BandwidthScope::Shared;
        let bits = sent - factor * (sent - least.min(sent));
        s.radio.bandwidth_bps = bits.max(1.0) / s.radio.interval_s;
        s.into_problem().unwrap()
    })
}

/// The same problem without a bandwidth limit (the per-UAV scope with B h far above any load).
fn unlimited(problem: &Problem) -> Problem {
    let mut s = Snapshot::from_problem(problem);
    s.radio.bandwidth_scope = BandwidthScope::PerUav;
    s.radio.bandwidth_bps = 1e15;
    s.into_problem().unwrap()
}

/// The binding generator makes the channel bind: on a good part of their draws the
/// reference's answer differs from the answer without a bandwidth limit (infeasible, or on some
/// draws a higher optimum), so the parity tests above cover binding channels.
#[test]
fn the_shared_generator_binds_the_channel() {
    let mut runner = TestRunner::deterministic();
    let size = Size {
        max_uavs: 4,
        max_types: 2,
    };
    let strategy = binding_shared(size);
    let (mut binding, mut total, mut infeasible) = (0, 0, 0);
    for _ in 0..60 {
        let problem = strategy.new_tree(&mut runner).unwrap().current();
        let (Some(shared), Some(loose)) = (
            run(Backend::Enumerate, &problem),
            run(Backend::Enumerate, &unlimited(&problem)),
        ) else {
            continue;
        };
        total += 1;
        let changed = match (shared.energy_j(), loose.energy_j()) {
            (Some(a), Some(b)) => a > b * (1.0 + 1e-9),
            (None, Some(_)) => {
                infeasible += 1;
                true
            }
            _ => false,
        };
        binding += usize::from(changed);
    }
    assert!(total >= 50, "{total} draws solved");
    assert!(
        binding * 3 >= total && binding - infeasible >= 3,
        "the channel binds on {binding} of {total} draws, {infeasible} of them infeasible"
    );
}
