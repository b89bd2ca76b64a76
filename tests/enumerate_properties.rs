//! The enumerate backend is exact: on random small snapshots every plan it returns passes the
//! model's checker with the energy it reports, and no other valid plan, whether found by random
//! search or (on the tiniest instances) by trying every parent function, is cheaper or exists
//! where it says none does.

use proptest::prelude::*;
use uavflow::model::{
    baseline_plan, evaluate, DataType, Node, Plan, Problem, Radio, Routing, Sensing, SensorChoice,
    Uav,
};
use uavflow::solvers::enumerate::Enumerate;
use uavflow::solvers::report::SolutionReport;
use uavflow::solvers::{Solution, SolveOptions, Solver, Status};

/// How the sensors of a generated snapshot are given.
#[derive(Debug, Clone)]
enum SensingSpec {
    /// `masks[z]`: bit i set when UAV i senses type z (never zero).
    Fixed(Vec<u32>),
    /// Free choice of data type 0.
    Choice {
        info_gain: Vec<f64>,
        eligible: Vec<bool>,
        min_info: f64,
    },
}

/// A generated snapshot in plain numbers (shrinks well, prints readably).
#[derive(Debug, Clone)]
struct Spec {
    positions: Vec<[f64; 2]>,
    batteries: Vec<Option<f64>>,
    types: Vec<(f64, f64)>,
    sensing: SensingSpec,
    bandwidth_bps: f64,
}

impl Spec {
    fn problem(&self) -> Problem {
        let n = self.positions.len();
        let uavs = self
            .positions
            .iter()
            .zip(&self.batteries)
            .map(|(&position, &battery_j)| Uav {
                position,
                battery_j,
                energy_weight: 1.0,
            })
            .collect();
        let types = self
            .types
            .iter()
            .map(|&(gamma, sensing_rate)| DataType {
                gamma,
                sensing_rate,
            })
            .collect();
        let sensing = match &self.sensing {
            SensingSpec::Fixed(masks) => Sensing::Fixed(
                (0..n)
                    .map(|i| {
                        (0..masks.len())
                            .filter(|&z| masks[z] >> i & 1 == 1)
                            .collect()
                    })
                    .collect(),
            ),
            SensingSpec::Choice {
                info_gain,
                eligible,
                min_info,
            } => Sensing::Choice(SensorChoice {
                info_gain: info_gain.clone(),
                min_info: *min_info,
                eligible: eligible.clone(),
            }),
        };
        let radio = Radio {
            bandwidth_bps: self.bandwidth_bps,
            ..Radio::PAPER_TRACKING
        };
        Problem::new(uavs, [0.0, 0.0], types, sensing, radio).expect("generated specs are valid")
    }
}

fn gamma() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 1 => Just(1.0), 4 => 0.0..=1.0f64]
}

fn rate() -> impl Strategy<Value = f64> {
    prop_oneof![(1u32..=6).prop_map(f64::from), 0.5..6.0f64]
}

/// Loose, or tight around a few packets of 1024 bit (whole packets give exact ties).
fn bandwidth() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => Just(1e7),
        2 => (1u32..=24).prop_map(|k| f64::from(k) * 1024.0),
        2 => 1000.0..25_000.0f64,
    ]
}

/// Mostly no battery; otherwise up to 50 mJ, which binds for far or busy UAVs.
fn battery() -> impl Strategy<Value = Option<f64>> {
    prop_oneof![3 => Just(None), 1 => (0.0..0.05f64).prop_map(Some)]
}

fn spec() -> impl Strategy<Value = Spec> {
    // 1-4 UAVs with up to 3 types, or 5 UAVs with one type; sensor choice has one type.
    (1usize..=5, any::<bool>())
        .prop_flat_map(|(n, choice)| {
            let max_m: usize = if n <= 4 && !choice { 3 } else { 1 };
            (Just(n), Just(choice), 1..=max_m)
        })
        .prop_flat_map(|(n, choice, m)| {
            let sensing = if choice {
                (
                    prop::collection::vec(prop_oneof![1 => -1.0..0.0f64, 5 => 0.0..3.0f64], n),
                    prop::collection::vec(prop::bool::weighted(0.8), n),
                    -1.0..3.5f64,
                )
                    .prop_map(|(info_gain, eligible, min_info)| SensingSpec::Choice {
                        info_gain,
                        eligible,
                        min_info,
                    })
                    .boxed()
            } else {
                prop::collection::vec(1u32..(1 << n), m)
                    .prop_map(SensingSpec::Fixed)
                    .boxed()
            };
            (
                prop::collection::vec((-300.0..300.0f64, -300.0..300.0f64), n),
                prop::collection::vec(battery(), n),
                prop::collection::vec((gamma(), rate()), m),
                sensing,
                bandwidth(),
            )
        })
        .prop_map(
            |(positions, batteries, types, sensing, bandwidth_bps)| Spec {
                positions: positions.into_iter().map(|(x, y)| [x, y]).collect(),
                batteries,
                types,
                sensing,
                bandwidth_bps,
            },
        )
}

/// A small xorshift generator for the random search (seeded by proptest).
struct Rng(u64);

impl Rng {
    fn below(&mut self, k: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % k as u64) as usize
    }
}

/// The sensors of a plan: the fixed assignment, or a random subset of the eligible UAVs.
fn random_sensors(problem: &Problem, rng: &mut Rng) -> Vec<Vec<usize>> {
    match problem.sensing() {
        Sensing::Fixed(s) => s.clone(),
        Sensing::Choice(c) => c
            .eligible
            .iter()
            .map(|&e| {
                if e && rng.below(2) == 1 {
                    vec![0]
                } else {
                    Vec::new()
                }
            })
            .collect(),
    }
}

/// A random routing: every sensor of a type links to the base or another UAV, other UAVs
/// link with probability 1/2; links of non-sensors without children are then dropped until
/// none is left. Cycles are left in: the checker rejects them.
fn random_routing(problem: &Problem, sensors: &[Vec<usize>], rng: &mut Rng) -> Routing {
    let (n, m) = (problem.n(), problem.m());
    let mut routing = Routing::new(n, m);
    for z in 0..m {
        let senses = |i: usize| sensors[i].contains(&z);
        for i in 0..n {
            if senses(i) || rng.below(2) == 1 {
                let k = rng.below(n + 1);
                let to = if k == i || k == n {
                    Node::Base(0)
                } else {
                    Node::Uav(k)
                };
                routing.set(i, z, Some(to));
            }
        }
        loop {
            let parent = routing.of_type(z).to_vec();
            let idle = (0..n).find(|&i| {
                parent[i].is_some() && !senses(i) && !parent.contains(&Some(Node::Uav(i)))
            });
            match idle {
                Some(i) => routing.set(i, z, None),
                None => break,
            }
        }
    }
    routing
}

fn solve(problem: &Problem) -> Solution {
    Enumerate::default()
        .solve(problem, &SolveOptions::default())
        .expect("the enumerator accepts every generated snapshot")
}

/// The enumerator's answer is checked and self-consistent; returns its optimum (None when
/// infeasible).
fn checked_answer(problem: &Problem, solution: &Solution) -> Option<f64> {
    match solution.status() {
        Status::Optimal => {
            let plan = solution.plan().unwrap().plan();
            let eval = evaluate(problem, plan);
            assert!(eval.is_feasible(), "{:?}", eval.violations);
            let energy = solution.energy_j().unwrap();
            assert_eq!(eval.energy_j, energy);
            assert_eq!(solution.bound_j(), Some(energy));
            let report = SolutionReport::new(problem, solution);
            assert_eq!(report.energy_j, Some(energy));
            assert_eq!(report.uavs, eval.uavs);
            Some(energy)
        }
        Status::Infeasible => {
            assert!(solution.plan().is_none());
            assert!(!solution.reason().unwrap_or("").is_empty());
            None
        }
        other => panic!("no limit was set, yet the status is {other}"),
    }
}

/// A valid plan found some other way must not beat the optimum, nor exist when the enumerator
/// says none does.
fn assert_not_better(optimum: Option<f64>, problem: &Problem, plan: &Plan, how: &str) {
    let eval = evaluate(problem, plan);
    if !eval.is_feasible() {
        return;
    }
    match optimum {
        None => panic!(
            "enumerator says infeasible, {how} found {plan:?} at {} J",
            eval.energy_j
        ),
        Some(opt) => assert!(
            eval.energy_j >= opt - 1e-9 * opt.abs(),
            "{how} found {} J below the optimum {opt} J: {plan:?}",
            eval.energy_j
        ),
    }
}

/// Every combination of parent functions (no link, base, or another UAV per UAV and type) and,
/// in sensor choice, every subset of the eligible UAVs; `None` when there are more than `max`.
fn every_plan(problem: &Problem, max: usize) -> Option<Vec<Plan>> {
    let (n, m) = (problem.n(), problem.m());
    let per_uav = n + 1;
    let functions = per_uav.checked_pow((n * m) as u32)?;
    let sensor_sets: Vec<Vec<Vec<usize>>> = match problem.sensing() {
        Sensing::Fixed(s) => vec![s.clone()],
        Sensing::Choice(c) => (0u32..1 << n)
            .filter(|mask| (0..n).all(|i| c.eligible[i] || mask >> i & 1 == 0))
            .map(|mask| {
                (0..n)
                    .map(|i| {
                        if mask >> i & 1 == 1 {
                            vec![0]
                        } else {
                            Vec::new()
                        }
                    })
                    .collect()
            })
            .collect(),
    };
    if functions.checked_mul(sensor_sets.len())? > max {
        return None;
    }
    let mut plans = Vec::new();
    for sensors in &sensor_sets {
        for code in 0..functions {
            let mut routing = Routing::new(n, m);
            let mut c = code;
            for slot in 0..n * m {
                let (i, z) = (slot % n, slot / n);
                let choice = c % per_uav;
                c /= per_uav;
                let to = match choice {
                    0 => None,
                    k if k - 1 == i => Some(Node::Base(0)),
                    k => Some(Node::Uav(k - 1)),
                };
                routing.set(i, z, to);
            }
            plans.push(Plan::from_routing(problem, sensors.clone(), &routing));
        }
    }
    Some(plans)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn no_valid_plan_beats_the_enumerator(spec in spec(), seed in any::<u64>()) {
        let problem = spec.problem();
        let solution = solve(&problem);
        let optimum = checked_answer(&problem, &solution);
        assert_not_better(optimum, &problem, &baseline_plan(&problem), "the baseline");
        let mut rng = Rng(seed | 1);
        for _ in 0..500 {
            let sensors = random_sensors(&problem, &mut rng);
            let routing = random_routing(&problem, &sensors, &mut rng);
            let plan = Plan::from_routing(&problem, sensors, &routing);
            assert_not_better(optimum, &problem, &plan, "random search");
        }
    }

    #[test]
    fn tiny_instances_match_exhaustive_search(spec in spec()) {
        let problem = spec.problem();
        let Some(plans) = every_plan(&problem, 4096) else {
            return Ok(());
        };
        let solution = solve(&problem);
        let optimum = checked_answer(&problem, &solution);
        let best = plans
            .iter()
            .map(|p| evaluate(&problem, p))
            .filter(|e| e.is_feasible())
            .map(|e| e.energy_j)
            .fold(None, |b: Option<f64>, e| Some(b.map_or(e, |b| b.min(e))));
        match (optimum, best) {
            (None, None) => {}
            (Some(opt), Some(best)) => prop_assert!(
                (opt - best).abs() <= 1e-9 * best.abs().max(1e-12),
                "enumerator {opt} J, exhaustive search {best} J"
            ),
            (opt, best) => prop_assert!(false, "enumerator {opt:?} J, exhaustive search {best:?} J"),
        }
    }
}
