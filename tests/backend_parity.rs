//! Every compiled backend agrees with the exact reference on feasibility and on the optimal
//! energy (to 1e-6 relative), and every plan it returns passes the model's checker. The
//! reference is `enumerate`; instances it refuses as too large are compared against the first
//! compiled backend, in `Backend::ALL` order, that proves an optimum or infeasibility.

use proptest::prelude::*;
use uavflow::model::{evaluate, Problem};
use uavflow::solvers::{Backend, Solution, SolveError, SolveOptions, Status};
use uavflow_testkit::{arb_problem, Size};

fn run(backend: Backend, problem: &Problem) -> Option<Solution> {
    match backend
        .solver()
        .unwrap()
        .solve(problem, &SolveOptions::default())
    {
        Ok(s) => Some(s),
        Err(SolveError::TooLarge { .. }) => None,
        Err(e) => panic!("{backend}: {e}"),
    }
}

fn compare(problem: &Problem) -> Result<(), TestCaseError> {
    let results: Vec<(Backend, Solution)> = Backend::compiled()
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
        if let (Some(e), Some(r)) = (s.energy_j(), reference.energy_j()) {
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
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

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
}
