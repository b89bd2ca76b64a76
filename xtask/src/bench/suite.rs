//! The fixed benchmark suite: instance groups (fleet size x data types, sensor choice, or
//! tracking motion), each holding seeded problems in every bandwidth and battery regime (motion:
//! every bandwidth and information reading).

use anyhow::{Context, Result};
use uavflow_model::{InfoBase, Interval, Snapshot};

use crate::provenance::root;
use uavflow_testkit::{
    clustered_problem, seeded_motion_problem, seeded_problem, BandwidthRegime, ClusterFamily,
    Family, MotionFamily,
};

/// Fleet sizes of the full suite, UAVs.
pub const SIZES: [usize; 6] = [3, 5, 8, 10, 15, 20];

/// Fleet sizes of `--quick`, UAVs.
pub const QUICK_SIZES: [usize; 3] = [3, 5, 8];

/// Fleet sizes of the motion groups (full suite and `--quick`), UAVs.
pub const MOTION_SIZES: [usize; 2] = [3, 5];

/// Bandwidths of the motion groups, bit/s: the paper's 7 kbit/s (every sensor straight to the
/// base) and 20 kbit/s (a UAV can relay another's stream).
pub const MOTION_BANDWIDTHS_BPS: [f64; 2] = [7000.0, 20000.0];

/// What a group senses: fixed sensors with `m` data types, or sensor choice (one type).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Fixed sensors (mapping) with this many data types.
    Types(usize),
    /// Sensor choice with information gains (tracking), one data type.
    Choice,
    /// A tracking interval whose UAV motions are decisions too (one data type).
    Motion,
    /// Intervals of the paper's tracking missions with motion, from files.
    Mission,
    /// Fixed sensors with this many data types on one channel shared by the fleet
    /// ([`BandwidthRegime::Shared`]).
    Shared(usize),
    /// Large clustered fleets around several bases ([`clustered_problem`]), 1-3 data types,
    /// for the `decomp` backend (and `dp` where it takes the size).
    Fleet,
}

impl Kind {
    /// All kinds of the suite, in report order.
    pub const ALL: [Kind; 4] = [Kind::Types(1), Kind::Types(2), Kind::Types(3), Kind::Choice];

    /// Short tag used in instance names (`t2`, `choice`).
    pub fn tag(self) -> String {
        match self {
            Kind::Types(m) => format!("t{m}"),
            Kind::Choice => "choice".into(),
            Kind::Motion => "motion".into(),
            Kind::Mission => "mission".into(),
            Kind::Shared(m) => format!("t{m}shared"),
            Kind::Fleet => "fleet".into(),
        }
    }

    /// Words for the report (`2 types`, `sensor choice`).
    pub fn words(self) -> String {
        match self {
            Kind::Types(1) => "1 type".into(),
            Kind::Types(m) => format!("{m} types"),
            Kind::Choice => "sensor choice".into(),
            Kind::Motion => "tracking with motion".into(),
            Kind::Mission => "the paper's tracking missions".into(),
            Kind::Shared(1) => "1 type, shared channel".into(),
            Kind::Shared(m) => format!("{m} types, shared channel"),
            Kind::Fleet => "clustered fleet, 1-8 bases, 1-3 types".into(),
        }
    }

    /// Data types of the problems of this kind.
    pub fn types(self) -> usize {
        match self {
            Kind::Types(m) | Kind::Shared(m) => m,
            Kind::Choice | Kind::Motion | Kind::Mission => 1,
            // The most of the group (its instances have 1-3).
            Kind::Fleet => 3,
        }
    }
}

/// The family an instance is drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Source {
    /// A fixed-position interval ([`seeded_problem`]).
    Fixed(Family),
    /// A tracking interval with motion ([`seeded_motion_problem`]).
    Motion(MotionFamily),
    /// A snapshot file under [`MISSION_DIR`], by file stem.
    File(&'static str),
    /// A clustered fleet ([`clustered_problem`]).
    Cluster(ClusterFamily),
}

/// Folder (from the repository root) of the mission intervals' snapshot files.
pub const MISSION_DIR: &str = "benches/tracking-missions";

/// The mission intervals of the full suite (file stems in [`MISSION_DIR`]): intervals 0-50 in
/// steps of 10 and the slowest one of each mission.
const MISSION_FILES: [&str; 28] = [
    "ln-b7k-k00",
    "ln-b7k-k10",
    "ln-b7k-k20",
    "ln-b7k-k29",
    "ln-b7k-k30",
    "ln-b7k-k40",
    "ln-b7k-k50",
    "ln-b20k-k00",
    "ln-b20k-k10",
    "ln-b20k-k19",
    "ln-b20k-k20",
    "ln-b20k-k30",
    "ln-b20k-k40",
    "ln-b20k-k50",
    "log10-b7k-k00",
    "log10-b7k-k10",
    "log10-b7k-k19",
    "log10-b7k-k20",
    "log10-b7k-k30",
    "log10-b7k-k40",
    "log10-b7k-k50",
    "log10-b20k-k00",
    "log10-b20k-k10",
    "log10-b20k-k20",
    "log10-b20k-k30",
    "log10-b20k-k40",
    "log10-b20k-k50",
    "log10-b20k-k51",
];

/// The mission intervals of `--quick`: interval 20 of each mission.
const QUICK_MISSION_FILES: [&str; 4] = [
    "ln-b7k-k20",
    "ln-b20k-k20",
    "log10-b7k-k20",
    "log10-b20k-k20",
];

/// One seeded problem of the suite.
#[derive(Debug, Clone, PartialEq)]
pub struct Instance {
    /// Unique name, for example `n08-t2-tightbw-lowbat-s1` or `n05-motion-b20k-log10-s2`.
    pub name: String,
    /// The family it is drawn from.
    pub source: Source,
    /// The seed.
    pub seed: u64,
}

impl Instance {
    fn motion(family: MotionFamily, seed: u64) -> Self {
        Instance {
            name: format!(
                "n{:02}-motion-b{}k-{}-s{seed}",
                family.uavs,
                family.bandwidth_bps / 1000.0,
                family.information.name()
            ),
            source: Source::Motion(family),
            seed,
        }
    }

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
            source: Source::Fixed(family),
            seed,
        }
    }

    /// The interval (deterministic in family and seed, or read from its file).
    pub fn interval(&self) -> Result<Interval> {
        Ok(match self.source {
            Source::Fixed(f) => Interval::Fixed(seeded_problem(f, self.seed)),
            Source::Cluster(f) => Interval::Fixed(clustered_problem(f, self.seed)),
            Source::Motion(f) => Interval::Moving(seeded_motion_problem(f, self.seed)),
            Source::File(stem) => {
                let path = root().join(MISSION_DIR).join(format!("{stem}.json"));
                let text = std::fs::read_to_string(&path)
                    .with_context(|| format!("reading {}", path.display()))?;
                Snapshot::parse_interval(&text)
                    .with_context(|| format!("parsing {}", path.display()))?
            }
        })
    }

    /// `loose`, `binding`, `tight` or `shared` (the [`BandwidthRegime`]); for motion the
    /// bandwidth and the information reading, such as `7000 bit/s ln`.
    pub fn bandwidth_word(&self) -> String {
        match self.source {
            Source::Fixed(f) => match f.bandwidth {
                BandwidthRegime::Loose => "loose",
                BandwidthRegime::Binding => "binding",
                BandwidthRegime::Tight => "tight",
                BandwidthRegime::Shared => "shared",
            }
            .into(),
            Source::Motion(f) => format!("{} bit/s {}", f.bandwidth_bps, f.information.name()),
            Source::File(stem) => stem.split("-k").next().unwrap_or(stem).to_string(),
            Source::Cluster(f) => if f.tight_bandwidth { "tight" } else { "loose" }.into(),
        }
    }

    /// Whether some batteries bind (motion instances: 10 J each, never binding).
    pub fn binding_batteries(&self) -> bool {
        match self.source {
            Source::Fixed(f) => f.binding_batteries,
            Source::Cluster(f) => f.binding_batteries,
            Source::Motion(_) | Source::File(_) => false,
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
    /// The group's own per-solve time limit, s (the fleet groups: in their id), which
    /// `--time-limit` does not change.
    pub limit_s: Option<f64>,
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
                limit_s: None,
            });
        }
        if SHARED_SIZES.contains(&uavs) || (quick && uavs == QUICK_SIZES[1]) {
            groups.extend(shared_groups(uavs, quick));
        }
    }
    for uavs in MOTION_SIZES {
        groups.push(motion_group(uavs, quick));
    }
    let files: &[&'static str] = if quick {
        &QUICK_MISSION_FILES
    } else {
        &MISSION_FILES
    };
    groups.push(Group {
        id: format!("n03-{}", Kind::Mission.tag()),
        uavs: 3,
        kind: Kind::Mission,
        instances: files
            .iter()
            .map(|&stem| Instance {
                name: format!("n03-mission-{stem}"),
                source: Source::File(stem),
                seed: 0,
            })
            .collect(),
        limit_s: None,
    });
    groups
}

/// The motion group of `uavs` UAVs: every bandwidth of [`MOTION_BANDWIDTHS_BPS`] under both
/// information readings, seeds 1-4 (`--quick`: 7 kbit/s with ln and 20 kbit/s with log10,
/// seed 1).
fn motion_group(uavs: usize, quick: bool) -> Group {
    let mut instances = Vec::new();
    for bandwidth_bps in MOTION_BANDWIDTHS_BPS {
        for information in [InfoBase::Ln, InfoBase::Log10] {
            let wanted = !quick || (bandwidth_bps < 10_000.0) == (information == InfoBase::Ln);
            let seeds: &[u64] = if quick { &[1] } else { &[1, 2, 3, 4] };
            for &seed in seeds.iter().filter(|_| wanted) {
                let family = MotionFamily {
                    uavs,
                    bandwidth_bps,
                    information,
                };
                instances.push(Instance::motion(family, seed));
            }
        }
    }
    Group {
        id: format!("n{uavs:02}-{}", Kind::Motion.tag()),
        uavs,
        kind: Kind::Motion,
        instances,
        limit_s: None,
    }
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
                limit_s: None,
            }
        })
        .collect()
}

/// Fleet sizes of the fleet groups, UAVs.
pub const FLEET_SIZES: [usize; 4] = [20, 50, 100, 200];

/// Per-solve time limits of the fleet groups, s (the id's suffix: `fleet050-5s`).
pub const FLEET_LIMITS_S: [u32; 3] = [1, 5, 30];

/// The fleet groups, opt-in by name (`--groups fleet050-1s`; `--groups fleet` is all twelve),
/// never part of the default suite: [`clustered_problem`] with 1, 3 and 8 bases and 1-3 types,
/// each with loose bandwidth and free batteries and with tight bandwidth and low batteries,
/// seed 1 (18 instances); at 30 s only 3 and 8 bases with loose bandwidth and free batteries,
/// 1 and 3 types (4 instances), so that a 30 s group takes minutes.
pub fn fleet_groups() -> Vec<Group> {
    let mut groups = Vec::new();
    for uavs in FLEET_SIZES {
        for limit in FLEET_LIMITS_S {
            let long = limit >= 30;
            let bases: &[usize] = if long { &[3, 8] } else { &[1, 3, 8] };
            let types: &[usize] = if long { &[1, 3] } else { &[1, 2, 3] };
            let regimes: &[(bool, bool)] = if long {
                &[(false, false)]
            } else {
                &[(false, false), (true, true)]
            };
            let mut instances = Vec::new();
            for &m in types {
                for &b in bases {
                    for &(tight_bandwidth, binding_batteries) in regimes {
                        let family = ClusterFamily {
                            uavs,
                            bases: b,
                            types: m,
                            tight_bandwidth,
                            binding_batteries,
                        };
                        let seed = 1;
                        instances.push(Instance {
                            name: format!(
                                "f{uavs:03}-b{b}-t{m}-{}-{}-s{seed}-{limit}s",
                                if tight_bandwidth {
                                    "tightbw"
                                } else {
                                    "loosebw"
                                },
                                if binding_batteries { "lowbat" } else { "nobat" }
                            ),
                            source: Source::Cluster(family),
                            seed,
                        });
                    }
                }
            }
            groups.push(Group {
                id: format!("fleet{uavs:03}-{limit}s"),
                uavs,
                kind: Kind::Fleet,
                instances,
                limit_s: Some(f64::from(limit)),
            });
        }
    }
    groups
}

/// The group `id` of the suite (full or `--quick`) or of the fleet groups.
pub fn find_group(id: &str, quick: bool) -> Option<Group> {
    suite(quick)
        .into_iter()
        .chain(fleet_groups())
        .find(|g| g.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_mission_file_reads_as_a_motion_interval() {
        let files: Vec<Instance> = suite(false)
            .into_iter()
            .flat_map(|g| g.instances)
            .filter(|i| matches!(i.source, Source::File(_)))
            .collect();
        assert_eq!(files.len(), MISSION_FILES.len());
        for i in files {
            let interval = i.interval().unwrap();
            assert!(matches!(interval, Interval::Moving(_)), "{}", i.name);
            assert_eq!(interval.n(), 3);
        }
    }

    #[test]
    fn fleet_groups_are_opt_in_with_their_limit_in_the_id() {
        let fleet = fleet_groups();
        assert_eq!(fleet.len(), FLEET_SIZES.len() * FLEET_LIMITS_S.len());
        for g in &fleet {
            let limit = g.limit_s.unwrap();
            assert!(g.id.ends_with(&format!("-{limit}s")), "{}", g.id);
            assert!(!suite(false).iter().any(|s| s.id == g.id));
            assert_eq!(find_group(&g.id, false).as_ref(), Some(g));
        }
        let g = find_group("fleet050-1s", false).unwrap();
        assert_eq!(g.instances.len(), 18);
        let Source::Cluster(f) = g.instances[0].source else {
            panic!("a fleet group holds clustered fleets");
        };
        assert_eq!((f.uavs, f.bases, f.types), (50, 1, 1));
        assert_eq!(
            find_group("fleet200-30s", false).unwrap().instances.len(),
            4
        );
    }

    #[test]
    fn names_are_unique_and_quick_is_a_subset() {
        let full: Vec<Group> = suite(false).into_iter().chain(fleet_groups()).collect();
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
