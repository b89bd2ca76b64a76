//! The constraints of the coupled search: "the types of a set together use at most so much of a
//! UAV's load (or energy)", which of them a combination of forests breaks worst, and how a
//! broken one splits into two children that both exclude the combination.

use super::single::TypeSolution;
use crate::costs::Costs;

/// Which per-UAV resource a constraint limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Resource {
    /// Bits sent plus received (bw), bit.
    Load,
    /// Energy (battery), J.
    Energy,
}

/// "The types of `types` together use at most `limit` of UAV `uav`'s `resource`."
#[derive(Debug, Clone, Copy)]
pub(super) struct Split {
    /// The UAV.
    pub uav: usize,
    /// Load or energy.
    pub resource: Resource,
    /// Bit z set for every type the split sums over.
    pub types: u32,
    /// The limit, bit or J.
    pub limit: f64,
}

/// "Type `z` puts more than `bits` on UAV `uav`'s load": the child of a split that capped the
/// other types also excludes what the split's first child (z at most `bits`) holds, so the two
/// children do not overlap. Imposed by the DP where z senses (a sensor is in every forest, once).
#[derive(Debug, Clone, Copy)]
pub(super) struct Floor {
    /// The data type.
    pub z: usize,
    /// The UAV.
    pub uav: usize,
    /// The load the type must exceed there, bit.
    pub bits: f64,
}

impl Floor {
    /// The negation of the first child of a load split, "type z at most t" (`capped`, over one
    /// type): z puts more than t there. `None` for an energy split (a UAV's energy is known
    /// only once its parent is, so the DP takes no energy floor).
    pub fn above(capped: Split) -> Option<Floor> {
        debug_assert_eq!(
            capped.types.count_ones(),
            1,
            "a split's first child caps one type"
        );
        (capped.resource == Resource::Load).then(|| Floor {
            z: capped.types.trailing_zeros() as usize,
            uav: capped.uav,
            bits: capped.limit,
        })
    }
}

/// Whether a forest respects the caps and puts more than `floor` (bit) on every UAV's load.
pub(super) fn fits(sol: &TypeSolution, load: &[f64], energy: &[f64], floor: &[f64]) -> bool {
    (0..load.len()).all(|i| {
        sol.load_bits[i] <= load[i]
            && sol.uav_energy_j[i] <= energy[i]
            && sol.load_bits[i] > floor[i]
    })
}

/// What forest `sol` uses of `resource` at UAV `i` (bit or J).
pub(super) fn used(sol: &TypeSolution, i: usize, resource: Resource) -> f64 {
    match resource {
        Resource::Load => sol.load_bits[i],
        Resource::Energy => sol.uav_energy_j[i],
    }
}

/// Usage of `resource` at UAV `i` by the types of `types`.
fn usage(sols: &[&TypeSolution], i: usize, resource: Resource, types: u32) -> f64 {
    sols.iter()
        .enumerate()
        .filter(|(z, _)| types >> z & 1 == 1)
        .map(|(_, s)| used(s, i, resource))
        .sum()
}

/// Every UAV's own limits over the `types` data types: its load (B h) and, when finite, its
/// battery.
pub(super) fn own_limits(costs: &Costs, types: usize) -> impl Iterator<Item = Split> + '_ {
    let all = (1u32 << types) - 1;
    (0..costs.n).flat_map(move |i| {
        let load = Split {
            uav: i,
            resource: Resource::Load,
            types: all,
            limit: costs.capacity_limit,
        };
        let energy = Split {
            uav: i,
            resource: Resource::Energy,
            types: all,
            limit: costs.battery_limit[i],
        };
        std::iter::once(load).chain(energy.limit.is_finite().then_some(energy))
    })
}

/// The constraint to branch on, or `None` when the combination respects every UAV's own
/// limits (then it is a plan, and when it solves a node's relaxation nothing in the node is
/// cheaper). Otherwise the most violated of the node's splits over two or more types (they
/// must be refined for the search to progress), else the most violated UAV limit.
pub(super) fn worst_violation(
    costs: &Costs,
    sols: &[&TypeSolution],
    splits: &[Split],
) -> Option<Split> {
    best_violation(costs, sols, splits, |_, excess| excess).map(|(s, _)| s)
}

/// As [`worst_violation`], but among the violated UAV limits the one of highest
/// `score(limit, relative excess)`; with the relative excess (excess / limit) of the one chosen.
pub(super) fn best_violation(
    costs: &Costs,
    sols: &[&TypeSolution],
    splits: &[Split],
    score: impl Fn(&Split, f64) -> f64,
) -> Option<(Split, f64)> {
    let pick = |list: &mut dyn Iterator<Item = Split>, score: &dyn Fn(&Split, f64) -> f64| {
        let mut best: Option<(f64, Split, f64)> = None;
        for s in list {
            if !s.limit.is_finite() {
                continue;
            }
            let u = usage(sols, s.uav, s.resource, s.types);
            if u <= s.limit {
                continue;
            }
            let excess = (u - s.limit) / s.limit.abs().max(f64::MIN_POSITIVE);
            let v = score(&s, excess);
            if best.is_none_or(|(b, _, _)| v > b) {
                best = Some((v, s, excess));
            }
        }
        best.map(|(_, s, excess)| (s, excess))
    };
    let limit = pick(&mut own_limits(costs, sols.len()), &score)?;
    let mut multi = splits.iter().copied().filter(|s| s.types.count_ones() > 1);
    Some(pick(&mut multi, &|_, excess| excess).unwrap_or(limit))
}

/// Where between limit - (others' usage) (0) and z's usage (1) a violated split is cut.
/// Measured on the bench's coupled tight-bandwidth instances at 8 and 10 UAVs (n10-t3-tightbw-
/// nobat-s2, time by split point: 0.1 14.9 s, 0.3 5.1 s, 0.5 7.7 s, 0.7 1.3 s, 0.9 1.8 s): closer
/// to z's usage, so the child that caps z stays near its forest and the other child is tight.
const SPLIT_AT: f64 = 0.7;

/// The two children of a violated split: the most demanding type z at most t, or the others
/// at most limit - t, with t at [`SPLIT_AT`] between limit - (others' usage) and z's usage.
pub(super) fn branch(sols: &[&TypeSolution], s: Split) -> [Split; 2] {
    let mut z = 0;
    let mut uz = f64::NEG_INFINITY;
    for y in 0..sols.len() {
        if s.types >> y & 1 == 1 {
            let u = usage(sols, s.uav, s.resource, 1 << y);
            if u > uz {
                uz = u;
                z = y;
            }
        }
    }
    let others = s.types & !(1 << z);
    let rest = usage(sols, s.uav, s.resource, others);
    // Between limit - rest and uz, and never negative (no type uses less than nothing).
    let t = ((s.limit - rest) + SPLIT_AT * (uz - (s.limit - rest))).max(0.0);
    [
        Split {
            types: 1 << z,
            limit: t,
            ..s
        },
        Split {
            types: others,
            limit: s.limit - t,
            ..s
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sol(load0: f64) -> TypeSolution {
        TypeSolution {
            energy_j: 1.0,
            value: 1.0,
            parent: vec![0],
            load_bits: vec![load0],
            uav_energy_j: vec![0.0],
            sent_bits: vec![0.0; 1],
        }
    }

    #[test]
    fn both_children_exclude_the_combination() {
        // Loads 6 and 5 bit against a limit of 10: z = 0 (the larger); 10 - 5 = 5, so
        // t = 5 + 0.7 * (6 - 5) = 5.7: type 0 at most 5.7, or type 1 at most 4.3; neither child
        // admits (6, 5).
        let (a, b) = (sol(6.0), sol(5.0));
        let s = Split {
            uav: 0,
            resource: Resource::Load,
            types: 0b11,
            limit: 10.0,
        };
        let [first, second] = branch(&[&a, &b], s);
        assert_eq!(first.types, 0b01);
        assert!((first.limit - 5.7).abs() < 1e-12, "{}", first.limit);
        assert_eq!(second.types, 0b10);
        assert!((second.limit - 4.3).abs() < 1e-12, "{}", second.limit);
        // The second child also has type 0 above 5.7 bit there; an energy split has no floor.
        let f = Floor::above(first).unwrap();
        assert_eq!((f.z, f.uav), (0, 0));
        assert!((f.bits - 5.7).abs() < 1e-12, "{}", f.bits);
        let energy = Split {
            resource: Resource::Energy,
            ..first
        };
        assert!(Floor::above(energy).is_none());
    }

    #[test]
    fn split_never_goes_negative() {
        // Five types using 2 bit each against a limit of 0: z = 0, the others use 8, and
        // 0.3 * (0 - 8) + 0.7 * 2 = -1 is below zero, so type 0 gets at most 0 and the four
        // others together at most 0.
        let sols: Vec<TypeSolution> = (0..5).map(|_| sol(2.0)).collect();
        let refs: Vec<&TypeSolution> = sols.iter().collect();
        let s = Split {
            uav: 0,
            resource: Resource::Load,
            types: 0b11111,
            limit: 0.0,
        };
        let [first, second] = branch(&refs, s);
        assert_eq!((first.types, first.limit), (0b00001, 0.0));
        assert_eq!((second.types, second.limit), (0b11110, 0.0));
    }

    /// `n` UAVs 1 m from the base sensing every one of `m` types (gamma 1, 1 packet), with
    /// B h = 10 bit.
    fn problem(n: usize, m: usize) -> uavflow_model::Problem {
        uavflow_model::Problem::new(
            vec![
                uavflow_model::Uav {
                    position: [1.0, 0.0],
                    battery_j: None,
                    energy_weight: 1.0,
                };
                n
            ],
            [0.0, 0.0],
            vec![
                uavflow_model::DataType {
                    gamma: 1.0,
                    sensing_rate: 1.0,
                };
                m
            ],
            uavflow_model::Sensing::Fixed(vec![(0..m).collect(); n]),
            uavflow_model::Radio {
                bandwidth_bps: 10.0,
                ..uavflow_model::Radio::PAPER_TRACKING
            },
        )
        .unwrap()
    }

    #[test]
    fn the_worst_violation_prefers_the_node_splits() {
        let costs_limit = |sols: &[&TypeSolution], splits: &[Split]| {
            let p = problem(1, 3);
            worst_violation(&Costs::new(&p), sols, splits)
        };
        let (a, b, c) = (sol(3.0), sol(3.0), sol(3.0));
        // 9 bit of 10: no violation.
        assert!(costs_limit(&[&a, &b, &c], &[]).is_none());
        let d = sol(5.0);
        // 11 bit of 10: the UAV's own limit, unless a split over two types is broken too.
        let own = costs_limit(&[&a, &b, &d], &[]).unwrap();
        assert_eq!(own.types, 0b111);
        let pair = Split {
            uav: 0,
            resource: Resource::Load,
            types: 0b110,
            limit: 6.0,
        };
        assert_eq!(costs_limit(&[&a, &b, &d], &[pair]).unwrap().types, 0b110);
    }

    #[test]
    fn the_score_picks_among_violated_limits() {
        let p = problem(2, 2);
        let costs = Costs::new(&p);
        let two = |l0: f64, l1: f64| TypeSolution {
            energy_j: 1.0,
            value: 1.0,
            parent: vec![0, 0],
            load_bits: vec![l0, l1],
            uav_energy_j: vec![0.0, 0.0],
            sent_bits: vec![0.0; 2],
        };
        // UAV 0 carries 14 bit of 10 (excess 0.4), UAV 1 12 of 10 (0.2).
        let (a, b) = (two(7.0, 6.0), two(7.0, 6.0));
        let (most, ex) = best_violation(&costs, &[&a, &b], &[], |_, e| e).unwrap();
        assert_eq!(most.uav, 0);
        assert!((ex - 0.4).abs() < 1e-6, "{ex}");
        // A score that favours UAV 1 picks it, with its own excess.
        let (s, ex) = best_violation(&costs, &[&a, &b], &[], |s, e| e + s.uav as f64).unwrap();
        assert_eq!(s.uav, 1);
        assert!((ex - 0.2).abs() < 1e-6, "{ex}");
    }
}
