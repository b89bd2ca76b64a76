//! The exact optimum of one data type within per-UAV caps: the subset DP over the sensors,
//! re-run with every untracked UAV that its optimum used twice added to the tracked ones, until
//! the optimum is a forest (then it is the optimum of the type, since every run is a relaxation
//! of the type).
//!
//! Every solve starts again from the sensors alone: which non-sensors need tracking depends on
//! the caps and prices, and a DP over s tracked UAVs costs about 3^s, so carrying the UAVs
//! tracked by earlier solves over makes the coupled search's solves several times slower
//! (n10-t2-tightbw-nobat-s2 of the bench: 0.43 s with them carried over, 0.19 s without).

use super::forest::{ForestCost, TypeData};
use super::subset::{Caps, RunOutcome, SubsetDp, MAX_RELAX_TRACKED};
use super::Budget;
use crate::costs::Costs;

/// Factor between successive thresholds of [`TypeSolver::solve_probing`].
const PROBE_STEP: f64 = 1.03;

/// Most lower thresholds [`TypeSolver::solve_probing`] tries before the given one.
const MAX_PROBES: usize = 8;

/// One type's optimal forest within some caps, with its per-UAV load and energy.
#[derive(Debug, Clone)]
pub(super) struct TypeSolution {
    /// The forest's objective sum_i (w_i / min_j w_j) E_i (its total energy as the checker
    /// computes it when every weight is 1), J in units of the lightest weight.
    pub energy_j: f64,
    /// The objective the run minimised (weighted energy plus priced load and sent bits), J.
    pub value: f64,
    /// Parent code per UAV.
    pub parent: Vec<u8>,
    /// Bits sent plus received from UAVs, per UAV.
    pub load_bits: Vec<f64>,
    /// Energy per UAV, J.
    pub uav_energy_j: Vec<f64>,
    /// Bits sent per UAV (its part of the shared channel).
    pub sent_bits: Vec<f64>,
}

impl TypeSolution {
    /// Bytes the forest holds (its own size and its vectors' buffers).
    pub fn bytes(&self) -> usize {
        size_of::<TypeSolution>()
            + self.parent.capacity()
            + size_of::<f64>()
                * (self.load_bits.capacity()
                    + self.uav_energy_j.capacity()
                    + self.sent_bits.capacity())
    }
}

/// What the exact solve of one type found.
#[derive(Debug)]
pub(super) enum TypeOutcome {
    /// The optimum below the threshold.
    Solved(TypeSolution),
    /// No forest within the caps costs less than the threshold.
    NoneBelow,
    /// The budget ran out, or the relaxation needs more than [`MAX_RELAX_TRACKED`] tracked UAVs;
    /// with the optimum of the last relaxation solved, a lower bound on the type's optimum (J).
    Stopped(Option<f64>),
}

/// Solves one data type repeatedly (under different caps and thresholds), keeping its bounds
/// and the DP's arenas.
#[derive(Debug)]
pub(super) struct TypeSolver {
    /// The type.
    pub data: TypeData,
    /// Most bits each UAV may send in this type (infinite: no limit), applied in every solve;
    /// set by the shared channel's search.
    pub sent_cap: Vec<f64>,
    /// Most bits all UAVs together may send in this type (infinite: no limit), applied in
    /// every solve; set by the shared channel's search.
    pub sent_total_cap: f64,
    dp: SubsetDp,
    eval: ForestCost,
    parent: Vec<u8>,
    /// Scratch of [`TypeSolver::front`].
    raw_front: Vec<(f64, f64, u32)>,
}

impl TypeSolver {
    /// A solver of type `data` (its bounds computed now).
    pub fn new(costs: &Costs, data: TypeData) -> TypeSolver {
        let mut dp = SubsetDp::default();
        dp.compute_bounds(costs, &data);
        TypeSolver {
            data,
            sent_cap: vec![f64::INFINITY; costs.n],
            sent_total_cap: f64::INFINITY,
            dp,
            eval: ForestCost::new(costs.n),
            parent: vec![0; costs.n],
            raw_front: Vec::new(),
        }
    }

    /// A lower bound on every forest of the type, J.
    pub fn forest_bound(&self) -> f64 {
        self.dp.forest_bound()
    }

    /// DP entries created so far.
    pub fn entries(&self) -> u64 {
        self.dp.entries
    }

    /// [`TypeSolver::solve`] below `threshold` (J), first under lower thresholds: from
    /// `start` (J; `None`: no probing), raised by [`PROBE_STEP`] after every run that finds
    /// nothing, until a run finds the optimum or the threshold is reached. The DP prunes by
    /// the threshold, and with loose caps its work grows steeply with the threshold's
    /// distance above the optimum (n20-t2-loosebw-lowbat-s1, a type with 15 sensors and its
    /// optimum at 1.183 J: 0.35 s under 1.15 J, 1.7 s under 1.19 J, 14 s under 1.3 J, 110 s
    /// under 2.05 J), so a few runs that fail below the optimum cost less than one under a far
    /// threshold. A run that finds a forest below a lower threshold finds the same optimum.
    pub fn solve_probing(
        &mut self,
        costs: &Costs,
        caps: Caps<'_>,
        threshold: f64,
        start: Option<f64>,
        budget: &mut Budget<'_>,
    ) -> TypeOutcome {
        let Some(mut probe) = start else {
            return self.solve(costs, caps, threshold, budget);
        };
        for _ in 0..MAX_PROBES {
            // The last probe stays a step away from the threshold: a run that fails just below
            // the optimum costs nearly as much as one that finds it.
            if !(probe > 0.0 && probe < threshold / (PROBE_STEP * PROBE_STEP)) {
                break;
            }
            match self.solve(costs, caps, probe, budget) {
                TypeOutcome::NoneBelow => probe *= PROBE_STEP,
                other => return other,
            }
        }
        self.solve(costs, caps, threshold, budget)
    }

    /// The cheapest forest of the type within `caps` whose energy is below `threshold` (J).
    pub fn solve(
        &mut self,
        costs: &Costs,
        caps: Caps<'_>,
        threshold: f64,
        budget: &mut Budget<'_>,
    ) -> TypeOutcome {
        let mut bound = None;
        let mut tracked = self.data.sensors;
        loop {
            if tracked.count_ones() as usize > MAX_RELAX_TRACKED {
                return TypeOutcome::Stopped(bound);
            }
            match self
                .dp
                .run(costs, &self.data, caps, tracked, threshold, budget)
            {
                RunOutcome::Stopped => return TypeOutcome::Stopped(bound),
                RunOutcome::NoneBelow => return TypeOutcome::NoneBelow,
                RunOutcome::Found(value) => {
                    let c = self.dp.conflicts();
                    if c != 0 {
                        // A relaxation: its optimum bounds the type's from below.
                        bound = Some(value);
                        tracked |= c;
                        continue;
                    }
                    return match self.solution(costs, caps) {
                        Some(sol) => TypeOutcome::Solved(sol),
                        None => TypeOutcome::Stopped(bound),
                    };
                }
            }
        }
    }

    /// The front of the type's structures within `caps` with the UAVs of `tracked` (and every
    /// sensor) tracked: per point its value (J), the bits it sends over all links, its entry in
    /// the DP's arenas and the untracked UAVs it uses more than once (0: a forest), by
    /// increasing sent bits and strictly decreasing value. Needs a finite total cap on the sent
    /// bits (without one the DP keeps only the cheapest structure). False when the budget ran
    /// out or `tracked` holds more than [`MAX_RELAX_TRACKED`] UAVs.
    pub fn front(
        &mut self,
        costs: &Costs,
        caps: Caps<'_>,
        tracked: u32,
        budget: &mut Budget<'_>,
        out: &mut Vec<FrontPoint>,
    ) -> bool {
        debug_assert!(caps.sent_total_bits.is_finite());
        out.clear();
        let tracked = tracked | self.data.sensors;
        if tracked.count_ones() as usize > MAX_RELAX_TRACKED {
            return false;
        }
        match self
            .dp
            .run(costs, &self.data, caps, tracked, f64::INFINITY, budget)
        {
            RunOutcome::Stopped => return false,
            RunOutcome::NoneBelow => return true,
            RunOutcome::Found(_) => {}
        }
        let mut raw = std::mem::take(&mut self.raw_front);
        self.dp.answer_front(&mut raw);
        let bits = costs.per_packet.packet_bits;
        out.extend(raw.iter().map(|&(value, sent, entry)| {
            self.dp.select(entry);
            FrontPoint {
                value,
                sent_bits: sent * bits,
                entry,
                conflicts: self.dp.conflicts(),
            }
        }));
        self.raw_front = raw;
        true
    }

    /// The forest of `point`, a point without conflicts of the last [`TypeSolver::front`],
    /// evaluated within `caps` (the ones that run was given).
    pub fn front_solution(
        &mut self,
        costs: &Costs,
        caps: Caps<'_>,
        point: &FrontPoint,
    ) -> Option<TypeSolution> {
        debug_assert_eq!(point.conflicts, 0);
        self.dp.select(point.entry);
        self.solution(costs, caps)
    }

    /// The last run's selected structure, a forest, evaluated: its energies, loads, sent bits
    /// and its value under the weights and prices of `caps`; `None` if it is not a forest.
    fn solution(&mut self, costs: &Costs, caps: Caps<'_>) -> Option<TypeSolution> {
        self.dp.parents(&mut self.parent);
        let valid = self.eval.evaluate(costs, &self.data, &self.parent);
        debug_assert!(valid, "the DP returned a structure that is not a forest");
        if !valid {
            return None;
        }
        let value = (0..costs.n)
            .map(|i| {
                caps.energy_weight[i] * self.eval.energy_j[i]
                    + caps.load_price[i] * self.eval.load_bits[i]
                    + caps.sent_price[i] * self.eval.sent_bits[i]
            })
            .sum();
        Some(TypeSolution {
            energy_j: self.eval.total_j,
            value,
            parent: self.parent.clone(),
            load_bits: self.eval.load_bits.clone(),
            uav_energy_j: self.eval.energy_j.clone(),
            sent_bits: self.eval.sent_bits.clone(),
        })
    }
}

/// One point of a type's front of structures by sent bits ([`TypeSolver::front`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct FrontPoint {
    /// The structure's value (weighted energy plus priced load and sent bits), J.
    pub value: f64,
    /// Bits it sends over all links.
    pub sent_bits: f64,
    /// Its hang entry in the DP's arenas (valid until the type's next run).
    pub entry: u32,
    /// Untracked UAVs it uses more than once, as a mask (0: a forest).
    pub conflicts: u32,
}
