//! Random decision intervals and random valid routings for property tests.
//!
//! [`arb_problem`] draws small problems across the regimes that matter: fixed sensors and sensor
//! choice, loose and tight bandwidth, batteries that bind or not. [`routing_from_choices`] turns
//! a vector of random numbers into a sensor set and a routing, or `None` when the draw is not a
//! delivering forest, so that a random search over valid plans is one `filter_map` away.

mod clustered;
mod motion;
mod seeded;

pub use clustered::{clustered_problem, ClusterFamily};

pub use motion::{motion_with_bases, seeded_motion_problem, MotionFamily};
pub use seeded::{seeded_problem, BandwidthRegime, Family, SplitMix64};

use proptest::prelude::*;
use uavflow_model::{
    BandwidthScope, DataType, Node, Plan, Problem, Radio, Routing, Sensing, SensorChoice, Snapshot,
    Uav,
};

/// Shape of the random problems: fleet size and number of data types.
#[derive(Debug, Clone, Copy)]
pub struct Size {
    /// Largest fleet, UAVs.
    pub max_uavs: usize,
    /// Most data types (sensor-choice problems always have one).
    pub max_types: usize,
}

/// Paper-like radio constants with bandwidth `bandwidth_bps`.
fn radio(bandwidth_bps: f64) -> Radio {
    Radio {
        bandwidth_bps,
        ..Radio::PAPER_TRACKING
    }
}

/// Random problems of at most `size`: positions within 400 m of the base, gamma in [0, 1],
/// 1-6 packets per interval, bandwidth from "barely one stream" to loose, batteries absent or
/// between 1 and 30 mJ (which binds at these distances).
pub fn arb_problem(size: Size) -> impl Strategy<Value = Problem> {
    let Size {
        max_uavs,
        max_types,
    } = size;
    (1..=max_uavs, 1..=max_types, any::<bool>()).prop_flat_map(move |(n, m, choice)| {
        let m = if choice { 1 } else { m };
        (
            prop::collection::vec(((-400.0..400.0f64), (-400.0..400.0f64)), n),
            prop::collection::vec(((0.0..=1.0f64), (1u32..=6)), m),
            prop::collection::vec(prop::collection::vec(any::<bool>(), m), n),
            prop::collection::vec((0.5..10.0f64, any::<bool>()), n),
            prop::collection::vec(prop::option::weighted(0.3, 1e-3..30e-3f64), n),
            (1.0..12.0f64, 0.0..15.0f64),
        )
            .prop_map(
                move |(pos, types, sense, gains, batteries, (bw_streams, min_info))| {
                    let data_types: Vec<DataType> = types
                        .iter()
                        .map(|&(gamma, rate)| DataType {
                            gamma: (gamma * 20.0).round() / 20.0,
                            sensing_rate: f64::from(rate),
                        })
                        .collect();
                    let sensing = if choice {
                        Sensing::Choice(SensorChoice {
                            info_gain: gains.iter().map(|g| g.0).collect(),
                            min_info,
                            eligible: gains.iter().map(|g| g.1).collect(),
                        })
                    } else {
                        let mut s: Vec<Vec<usize>> = sense
                            .iter()
                            .map(|row| (0..m).filter(|&z| row[z]).collect())
                            .collect();
                        // (c1): every type needs a sensor; give orphan types to UAV z % n.
                        for z in 0..m {
                            if !s.iter().any(|l| l.contains(&z)) {
                                s[z % n].push(z);
                                s[z % n].sort_unstable();
                            }
                        }
                        Sensing::Fixed(s)
                    };
                    let uavs = pos
                        .iter()
                        .zip(&batteries)
                        .map(|(&(x, y), &b)| Uav {
                            position: [x, y],
                            battery_j: b,
                            energy_weight: 1.0,
                        })
                        .collect();
                    // Bandwidth in units of the largest stream: from ~1 stream to ~12 streams.
                    let stream = data_types
                        .iter()
                        .map(|t| t.sensing_rate)
                        .fold(0.0, f64::max)
                        * Radio::PAPER_TRACKING.packet_bits;
                    Problem::new(
                        uavs,
                        [0.0, 0.0],
                        data_types,
                        sensing,
                        radio(bw_streams * stream),
                    )
                    .expect("generated problems are valid")
                },
            )
    })
}

/// Random problems of at most `size` under the shared bandwidth scope, with B*h between 0.3 and
/// 1.3 times the bits the fleet senses per interval (every sensor's own packets, every eligible
/// UAV's in sensor choice): below 1 the channel forbids sending everything straight to the
/// base, so it binds on most draws and makes some infeasible.
pub fn arb_shared_problem(size: Size) -> impl Strategy<Value = Problem> {
    (arb_problem(size), 0.3..1.3f64).prop_map(|(p, factor)| {
        let l = p.radio().packet_bits;
        let sensed: f64 = (0..p.n())
            .flat_map(|i| (0..p.m()).map(move |z| (i, z)))
            .filter(|&(i, z)| p.may_sense(i, z))
            .map(|(_, z)| p.data_types()[z].sensing_rate * l)
            .sum();
        let mut snapshot = Snapshot::from_problem(&p);
        snapshot.radio.bandwidth_scope = BandwidthScope::Shared;
        snapshot.radio.bandwidth_bps = (factor * sensed).max(0.5 * l) / snapshot.radio.interval_s;
        snapshot
            .into_problem()
            .expect("a valid problem with another bandwidth is valid")
    })
}

/// The problems of `inner` with 2 or 3 base stations (a `bases` list) instead of their one:
/// the first base stays where it was (the origin of [`arb_problem`]), the others are drawn
/// within 400 m of it, so UAVs differ in which base is nearest.
pub fn arb_bases<S: Strategy<Value = Problem>>(inner: S) -> impl Strategy<Value = Problem> {
    (
        inner,
        prop::collection::vec(((-400.0..400.0f64), (-400.0..400.0f64)), 1..=2),
    )
        .prop_map(|(p, extra)| with_bases(&p, &extra))
}

/// `problem` with its bases given as a `bases` list: its own base or bases, then `extra` (m),
/// everything else unchanged.
pub fn with_bases(problem: &Problem, extra: &[(f64, f64)]) -> Problem {
    let mut snapshot = Snapshot::from_problem(problem);
    let mut bases = problem.bases().to_vec();
    bases.extend(extra.iter().map(|&(x, y)| [x, y]));
    snapshot.base = None;
    snapshot.bases = Some(bases);
    snapshot
        .into_problem()
        .expect("a valid problem with more finite bases is valid")
}

/// The problems of `inner` with random energy weights w_i: each UAV's weight is 1 with
/// probability 0.3, otherwise drawn from [0.2, 5] (so weights below and above 1 both occur).
pub fn arb_weighted<S: Strategy<Value = Problem>>(inner: S) -> impl Strategy<Value = Problem> {
    (
        inner,
        prop::collection::vec(prop::option::weighted(0.7, 0.2..5.0f64), 32),
    )
        .prop_map(|(p, draws)| {
            let weights: Vec<f64> = draws.iter().map(|w| w.unwrap_or(1.0)).collect();
            with_weights(&p, &weights)
        })
}

/// `problem` with UAV i's energy weight set to `weights[i]` (dimensionless, > 0; `weights`
/// at least as long as the fleet), everything else unchanged.
pub fn with_weights(problem: &Problem, weights: &[f64]) -> Problem {
    let mut snapshot = Snapshot::from_problem(problem);
    for (u, &w) in snapshot.uavs.iter_mut().zip(weights) {
        u.energy_weight = Some(w);
    }
    snapshot
        .into_problem()
        .expect("a valid problem with positive weights is valid")
}

/// Interprets `choices` (any length, reused cyclically) as a sensor set and a delivering
/// routing of `problem`: per type, a random order of the UAVs in which each UAV may link only to
/// a base (drawn too when there are several) or to a UAV earlier in the order (so no cycles), then, from the last UAV to the
/// first, holders without a link send to the base and UAVs holding nothing drop their link.
/// Every delivering forest has such an order, so every one can be drawn.
pub fn routing_from_choices(problem: &Problem, choices: &[u32]) -> (Vec<Vec<usize>>, Routing) {
    let (n, m, nb) = (problem.n(), problem.m(), problem.n_bases());
    let mut next = choices.iter().cycle();
    let mut draw = move || *next.next().unwrap_or(&0) as usize;
    let sensors: Vec<Vec<usize>> = match problem.sensing() {
        Sensing::Fixed(s) => s.clone(),
        Sensing::Choice(c) => (0..n)
            .map(|i| {
                if c.eligible[i] && draw() % 2 == 1 {
                    vec![0]
                } else {
                    Vec::new()
                }
            })
            .collect(),
    };
    let mut routing = Routing::new(n, m);
    let mut order: Vec<usize> = (0..n).collect();
    let mut children = vec![0usize; n];
    for z in 0..m {
        for k in (1..n).rev() {
            order.swap(k, draw() % (k + 1));
        }
        let mut parent = vec![None; n];
        for (pos, &i) in order.iter().enumerate() {
            // None, the base, or one of the `pos` UAVs earlier in the order.
            parent[i] = match draw() % (pos + 2) {
                0 => None,
                1 => Some(Node::Base(if nb > 1 { draw() % nb } else { 0 })),
                e => Some(Node::Uav(order[e - 2])),
            };
        }
        children.iter_mut().for_each(|c| *c = 0);
        for &i in order.iter().rev() {
            let holds = sensors[i].contains(&z) || children[i] > 0;
            if !holds {
                parent[i] = None;
            } else if parent[i].is_none() {
                parent[i] = Some(Node::Base(if nb > 1 { draw() % nb } else { 0 }));
            }
            if let Some(Node::Uav(j)) = parent[i] {
                children[j] += 1;
            }
            routing.set(i, z, parent[i]);
        }
    }
    (sensors, routing)
}

/// The plan of the random delivering routing that `choices` draws.
pub fn plan_from_choices(problem: &Problem, choices: &[u32]) -> Plan {
    let (s, r) = routing_from_choices(problem, choices);
    Plan::from_routing(problem, s, &r)
}
