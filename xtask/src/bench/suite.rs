//! The fixed benchmark suite: instance groups (fleet size x data types or sensor choice), each
//! holding seeded problems in every bandwidth and battery regime.

use uavflow_model::Problem;
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

/// Fleet sizes of the full suite, UAVs.
pub const SIZES: [usize; 6] = [3, 5, 8, 10, 15, 20];

/// Fleet sizes of `--quick`, UAVs.
pub const QUICK_SIZES: [usize; 3] = [3, 5, 8];

/// What a group senses: fixed sensors with `m` data types, or sensor choice (one type).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Fixed sensors (mapping) with this many data types.
    Types(usize),
    /// Sensor choice with information gains (tracking), one data type.
    Choice,
    /// Fixed sensors with this many data types on one channel shared by the fleet
    /// ([`BandwidthRegime::Shared`]).
    Shared(usize),
}

impl Kind {
    /// All kinds of the suite, in report order.
    pub const ALL: [Kind; 4] = [Kind::Types(1), Kind::Types(2), Kind::Types(3), Kind::Choice];

    /// Short tag used in instance names (`t2`, `choice`).
    pub fn tag(self) -> String {
        match self {
            Kind::Types(m) => format!("t{m}"),
            Kind::Choice => "choice".into(),
            Kind::Shared(m) => format!("t{m}shared"),
        }
    }

    /// Words for the report (`2 types`, `sensor choice`).
    pub fn words(self) -> String {
        match self {
            Kind::Types(1) => "1 type".into(),
            Kind::Types(m) => format!("{m} types"),
            Kind::Choice => "sensor choice".into(),
            Kind::Shared(1) => "1 type, shared channel".into(),
            Kind::Shared(m) => format!("{m} types, shared channel"),
        }
    }

    /// Data types of the problems of this kind.
    pub fn types(self) -> usize {
        match self {
            Kind::Types(m) | Kind::Shared(m) => m,
            Kind::Choice => 1,
        }
    }
}

/// One seeded problem of the suite.
#[derive(Debug, Clone, PartialEq)]
pub struct Instance {
    /// Unique name, for example `n08-t2-tightbw-lowbat-s1`.
    pub name: String,
    /// The family it is drawn from.
    pub family: Family,
    /// The seed.
    pub seed: u64,
}

impl Instance {
    fn new(family: Family, kind: Kind, seed: u64) -> Self {
        let bw = match family.bandwidth {
            BandwidthRegime::Loose => "loosebw",
            BandwidthRegime::Binding => "bindingbw",
            BandwidthRegime::Tight => "tightbw",
            BandwidthRegime::Shared => "sharedbw",
        };
        let bat = if family.binding_batteries {
            "lowbat"
        } else {
            "nobat"
        };
        Instance {
            name: format!("n{:02}-{}-{bw}-{bat}-s{seed}", family.uavs, kind.tag()),
            family,
            seed,
        }
    }

    /// The problem (deterministic in family and seed).
    pub fn problem(&self) -> Problem {
        seeded_problem(self.family, self.seed)
    }

    /// `loose`, `binding`, `tight` or `shared` (the [`BandwidthRegime`]).
    pub fn bandwidth_word(&self) -> &'static str {
        match self.family.bandwidth {
            BandwidthRegime::Loose => "loose",
            BandwidthRegime::Binding => "binding",
            BandwidthRegime::Tight => "tight",
            BandwidthRegime::Shared => "shared",
        }
    }
}

/// A size/kind group: the unit of the report's tables and of one worker process per backend.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// Identifier, for example `n08-t2`.
    pub id: String,
    /// Fleet size, UAVs.
    pub uavs: usize,
    /// Fixed sensors with m types, or sensor choice.
    pub kind: Kind,
    /// Its instances.
    pub instances: Vec<Instance>,
}

impl Group {
    /// Words for the report (`8 UAVs, 2 types`).
    pub fn title(&self) -> String {
        format!("{} UAVs, {}", self.uavs, self.kind.words())
    }
}

/// The (bandwidth, battery) regimes of a group and the seeds of each.
///
/// Tight bandwidth is [`BandwidthRegime::Tight`] (1.5 streams above the busiest sensor's own
/// data), so that every sensor can send what it senses.
///
/// Full suite: up to 5 UAVs every regime (loose or tight bandwidth, free or low batteries) with
/// seeds 1 and 2; at 8 and 10 UAVs the two binding regimes (tight bandwidth with free
/// batteries, loose bandwidth with low batteries) with seeds 1 and 2; at 15 and 20 UAVs those
/// two regimes with seed 1, because there every MILP backend runs into the time limit and each
/// instance costs a full limit. `--quick`: up to 5 UAVs the two binding regimes, at 8 UAVs tight
/// bandwidth only, seed 1.
fn regimes(uavs: usize, quick: bool) -> Vec<((BandwidthRegime, bool), Vec<u64>)> {
    use BandwidthRegime::{Loose, Tight};
    let binding = [(Tight, false), (Loose, true)];
    let all = [(Loose, false), (Tight, false), (Loose, true), (Tight, true)];
    let with = |regimes: &[(BandwidthRegime, bool)], seeds: &[u64]| {
        regimes.iter().map(|&r| (r, seeds.to_vec())).collect()
    };
    match (quick, uavs) {
        (true, ..=5) => with(&binding, &[1]),
        (true, _) => with(&binding[..1], &[1]),
        (false, ..=5) => with(&all, &[1, 2]),
        (false, ..=10) => with(&binding, &[1, 2]),
        (false, _) => with(&binding, &[1]),
    }
}

/// The suite: the full one, or the `--quick` subset (3-8 UAVs, one seed per regime).
///
/// Groups come in order of fleet size, so that a backend that reached the time limit on every
/// instance of a group can be skipped on the larger groups of the same kind.
pub fn suite(quick: bool) -> Vec<Group> {
    let sizes: &[usize] = if quick { &QUICK_SIZES } else { &SIZES };
    let mut groups = Vec::new();
    for &uavs in sizes {
        for kind in Kind::ALL {
            let mut instances = Vec::new();
            for ((bandwidth, binding_batteries), seeds) in regimes(uavs, quick) {
                let family = Family {
                    uavs,
                    types: kind.types(),
                    sensor_choice: kind == Kind::Choice,
                    bandwidth,
                    binding_batteries,
                };
                for seed in seeds {
                    instances.push(Instance::new(family, kind, seed));
                }
            }
            groups.push(Group {
                id: format!("n{uavs:02}-{}", kind.tag()),
                uavs,
                kind,
                instances,
            });
        }
        if SHARED_SIZES.contains(&uavs) || (quick && uavs == QUICK_SIZES[1]) {
            groups.extend(shared_groups(uavs, quick));
        }
    }
    groups
}

/// Fleet sizes of the shared-channel groups of the full suite (`--quick` has them at 5 UAVs).
pub const SHARED_SIZES: [usize; 2] = [5, 10];

/// The shared-channel groups of one fleet size, 1-3 types: free and low batteries, seeds 1 and
/// 2 (`--quick`: seed 1).
fn shared_groups(uavs: usize, quick: bool) -> Vec<Group> {
    let seeds: &[u64] = if quick { &[1] } else { &[1, 2] };
    (1..=3)
        .map(|m| {
            let kind = Kind::Shared(m);
            let instances = [false, true]
                .iter()
                .flat_map(|&binding_batteries| {
                    let family = Family {
                        uavs,
                        types: m,
                        sensor_choice: false,
                        bandwidth: BandwidthRegime::Shared,
                        binding_batteries,
                    };
                    seeds.iter().map(move |&s| Instance::new(family, kind, s))
                })
                .collect();
            Group {
                id: format!("n{uavs:02}-{}", kind.tag()),
                uavs,
                kind,
                instances,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_quick_is_a_subset() {
        let full = suite(false);
        let mut names: Vec<&str> = full
            .iter()
            .flat_map(|g| g.instances.iter().map(|i| i.name.as_str()))
            .collect();
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count);
        for g in suite(true) {
            for i in &g.instances {
                assert!(names.binary_search(&i.name.as_str()).is_ok(), "{}", i.name);
            }
        }
    }
}
