//! The protocols as mission strategies: on the paper's mapping mission every protocol's plan is
//! checked by the runner like a solver's (trace status `rule`), and no protocol spends less than
//! the optimiser in any interval (the survey's paths, hence every interval's problem, do not
//! depend on the plans without battery limits). In tracking at 20 kbit/s, where relaying fits
//! the bandwidth, the protocols relay and aggregate, and a plan that breaks (bw) falls back to
//! the direct one with the reason in the trace.

use uavflow_mapping::{MappingConfig, Survey};
use uavflow_mission::Mission;
use uavflow_protocols::Strategy;
use uavflow_sim::record::LinkTarget;
use uavflow_sim::{Outcome, Runner, StopReason};
use uavflow_solvers::Backend;
use uavflow_tracking::{Tracker, TrackingConfig};

fn fly(mission: &mut dyn Mission) -> Outcome {
    let solver = Backend::default_backend().solver().unwrap();
    Runner::new(mission, solver.as_ref()).run().unwrap()
}

fn mapping(strategy: Strategy) -> Outcome {
    let mut survey = Survey::new(MappingConfig {
        strategy,
        ..MappingConfig::default()
    })
    .unwrap();
    fly(&mut survey)
}

#[test]
fn no_protocol_beats_the_optimiser_in_any_interval_of_the_papers_survey() {
    let optimal = mapping(Strategy::Optimal);
    assert_eq!(optimal.summary.stop, StopReason::MissionComplete);
    for strategy in Strategy::ALL.into_iter().filter(|s| !s.is_optimal()) {
        let flown = mapping(strategy);
        assert_eq!(
            flown.summary.stop,
            StopReason::MissionComplete,
            "{strategy}"
        );
        assert_eq!(flown.rows.len(), optimal.rows.len(), "{strategy}");
        for (r, o) in flown.rows.iter().zip(&optimal.rows) {
            assert_eq!(r.status, "rule", "{strategy} interval {}", r.interval);
            assert!(
                r.energy_j >= o.energy_j * (1.0 - 1e-9),
                "{strategy} interval {}: {} J below the optimum {} J",
                r.interval,
                r.energy_j,
                o.energy_j
            );
            // The same problem: the same baseline.
            assert!((r.baseline_j - o.baseline_j).abs() <= 1e-9 * o.baseline_j);
        }
        let total = |o: &Outcome| o.rows.iter().map(|r| r.energy_j).sum::<f64>();
        assert!(total(&flown) >= total(&optimal), "{strategy}");
    }
    // Direct is the baseline itself, interval by interval.
    let direct = mapping(Strategy::Direct);
    for r in &direct.rows {
        assert!((r.energy_j - r.baseline_j).abs() <= 1e-9 * r.baseline_j);
    }
}

fn tracking(strategy: Strategy) -> Outcome {
    let mut config = TrackingConfig {
        strategy,
        intervals: 20,
        ..TrackingConfig::default()
    };
    config.radio.bandwidth_bps = 20_000.0;
    let mut tracker = Tracker::new(config).unwrap();
    fly(&mut tracker)
}

fn fallback(r: &uavflow_sim::TraceRow) -> &str {
    r.mission.get("fallback").unwrap().as_str().unwrap()
}

#[test]
fn tracking_protocols_relay_where_the_bandwidth_allows_and_fall_back_where_it_does_not() {
    for strategy in [Strategy::Mte, Strategy::Pegasis] {
        let flown = tracking(strategy);
        let relayed = flown
            .rows
            .iter()
            .filter(|r| r.links.iter().any(|l| l.to != LinkTarget::Base))
            .count();
        assert!(relayed > 0, "{strategy} never relays at 20 kbit/s");
        for r in &flown.rows {
            assert_eq!(r.status, "rule");
            if !fallback(r).is_empty() {
                assert!(r.links.iter().all(|l| l.to == LinkTarget::Base));
            }
        }
    }
    // LEACH-C with 3 UAVs and p = 1/3 elects one head; when all three sense, the head receives
    // 2 x 5120 bit and sends 0.7 x 3 x 5120 = 10752 bit: 20992 bit > B h = 20000 bit, so (bw)
    // breaks and the interval is flown direct.
    let flown = tracking(Strategy::LeachC);
    let mut all_three = 0;
    for r in &flown.rows {
        if r.uavs.iter().filter(|u| !u.sensor.is_empty()).count() == 3 {
            all_three += 1;
            let why = fallback(r);
            assert!(why.contains("(bw)") && why.contains("20992 bit"), "{why}");
            assert!(r.links.iter().all(|l| l.to == LinkTarget::Base));
        }
    }
    assert!(all_three > 0);
}

#[test]
fn direct_tracking_runs_out_uav_by_uav_and_each_stops_sensing() {
    // The pursuit mission at 7 kbit/s with 10 J each: every UAV in range senses and sends
    // straight to the base, the farthest-flying UAVs drain first; after each runs out the others
    // still meet pi_min, until the last.
    let config = TrackingConfig {
        strategy: Strategy::Direct,
        ..TrackingConfig::default()
    };
    let mut tracker = Tracker::new(config).unwrap();
    let flown = fly(&mut tracker);
    let l = &flown.summary.lifetime;
    assert_eq!(l.depletions.len(), 3, "{l:?}");
    let order: Vec<usize> = l.depletions.iter().map(|d| d.uav).collect();
    let mut distinct = order.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct, vec![0, 1, 2]);
    assert!(l
        .depletions
        .windows(2)
        .all(|w| w[0].interval < w[1].interval));
    assert_eq!(l.half_depleted, Some(l.depletions[1].interval));
    assert_eq!(l.last_depleted, Some(l.depletions[2].interval));
    assert!(matches!(
        flown.summary.stop,
        StopReason::BatteryDepleted { .. }
    ));
    for d in &l.depletions {
        assert!(d.needed_j > d.left_j);
        for r in flown.rows.iter().filter(|r| r.interval >= d.interval) {
            assert!(r.uavs[d.uav].sensor.is_empty(), "interval {}", r.interval);
            assert_eq!(r.uavs[d.uav].energy_j, 0.0);
        }
    }
    // --until first stops at FND, with the same first depletion.
    let mut tracker = Tracker::new(TrackingConfig {
        strategy: Strategy::Direct,
        ..TrackingConfig::default()
    })
    .unwrap();
    let solver = Backend::default_backend().solver().unwrap();
    let first = Runner::new(&mut tracker, solver.as_ref())
        .options(uavflow_sim::RunOptions {
            until: uavflow_sim::Until::First,
            ..Default::default()
        })
        .run()
        .unwrap();
    assert_eq!(first.rows.len(), l.depletions[0].interval);
    assert_eq!(
        first.summary.lifetime.depletions,
        l.depletions[..1].to_vec()
    );
}

/// Per-UAV energy (J) of `o` summed over its first `intervals` intervals.
fn spent_by(o: &Outcome, uav: usize, intervals: usize) -> f64 {
    o.rows
        .iter()
        .take(intervals)
        .map(|r| r.uavs[uav].energy_j)
        .sum()
}

/// The paper's survey with every UAV's battery at 60 % of what the busiest UAV spends on the
/// whole survey without a limit: under `optimal` some UAV runs low and out first;
/// `optimal-lifetime` weighs each UAV's energy by e(0) / e(k) as it drains, so over the
/// intervals before `optimal`'s first depletion it spends less of that UAV's energy, and its
/// own first depletion comes no earlier. The trace's `energy` stays the plain sum over the UAVs.
#[test]
fn optimal_lifetime_spares_the_uav_whose_battery_runs_low() {
    let free = mapping(Strategy::Optimal);
    let n = free.rows[0].uavs.len();
    let total = |u: usize| spent_by(&free, u, free.rows.len());
    let busiest = (0..n)
        .max_by(|&a, &b| total(a).total_cmp(&total(b)))
        .unwrap();
    let battery_j = 0.6 * total(busiest);
    let fly_with = |strategy| {
        let mut survey = Survey::new(MappingConfig {
            strategy,
            battery_j: Some(battery_j),
            ..MappingConfig::default()
        })
        .unwrap();
        fly(&mut survey)
    };
    let optimal = fly_with(Strategy::Optimal);
    let lifetime = fly_with(Strategy::OptimalLifetime);
    let fnd = optimal
        .summary
        .lifetime
        .first_depleted
        .expect("optimal runs a UAV out");
    let first = optimal.summary.lifetime.depletions[0].uav;
    // Intervals 0..fnd are flown in full by both runs (none is out before fnd under optimal).
    let (a, b) = (
        spent_by(&lifetime, first, fnd),
        spent_by(&optimal, first, fnd),
    );
    assert!(
        a < b,
        "UAV {first}: {a} J under optimal-lifetime, {b} J under optimal"
    );
    eprintln!(
        "battery {battery_j} J; UAV {first} out at interval {fnd} under optimal; before it {b} J \
         under optimal, {a} J under optimal-lifetime; FND {:?} under optimal-lifetime",
        lifetime.summary.lifetime.first_depleted
    );
    let later = lifetime
        .summary
        .lifetime
        .first_depleted
        .unwrap_or(usize::MAX);
    assert!(
        later >= fnd,
        "FND {later} under optimal-lifetime, {fnd} under optimal"
    );
    for r in &lifetime.rows {
        let plain: f64 = r.uavs.iter().map(|u| u.energy_j).sum();
        assert!((r.energy_j - plain).abs() <= 1e-9 * plain.max(1e-12));
    }
}
