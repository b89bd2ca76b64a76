//! The dynamic programme over subsets of the *tracked* UAVs for one data type.
//!
//! A subtree is summarised by its energy (everything spent inside it except its root's
//! transmission) and its root's outflow; everything an ancestor pays or checks grows with the
//! outflow, so per (root, node set) only the Pareto front of (energy, outflow) matters (plus the
//! root's own energy when the root is a non-sensor with a finite energy cap: a relay and an
//! aggregator with the same outflow spend differently, and the root's battery check waits until
//! its parent is known).
//!
//! Sets range over the tracked UAVs: every sensor, plus the non-sensors the caller tracks. An
//! untracked non-sensor may appear any number of times in the structure, each copy checked on
//! its own: a relaxation, whose optimum bounds the true one from below and *is* the true one
//! when no untracked UAV appears twice ([`SubsetDp::conflicts`] says which did; the caller
//! tracks them and runs again). With every UAV tracked it is the exact subset DP.
//!
//! States, built set by set in increasing order of the bit mask (every state of a set depends
//! only on states of its subsets, and on the same set for relays):
//!
//! - **tree** (u, A): root u with the tracked set A below it (u in A when tracked); the root's
//!   (bw) load and its energy so far are checked here. An untracked root with one child relays a
//!   tree on the same set: those come from a closure over the roots (`closure.rs`).
//! - **attach** (p, A): trees on A hung under parent p (a UAV or the base), over all roots,
//!   with the root's transmission and battery check included.
//! - **hang** (p, B): trees hung under p whose sets partition B, with p's inflow and whether p
//!   has one child or several (a non-sensor relays one child and aggregates several). Each
//!   partition is generated once: the part holding B's lowest bit comes first (`hang.rs`).
//!
//! The forests are the hang states of the base whose set holds every sensor. A state whose lower
//! bound (its energy, plus [`Bounds`] for what it still has to send and for the sensors outside
//! it) exceeds the threshold is dropped, so a run finds the optimum of the relaxation when it is
//! below the threshold, and proves that none is otherwise.

mod closure;
mod hang;

use super::bound::Bounds;
use super::forest::TypeData;
use super::front::Point;
use super::Budget;
use crate::costs::{Costs, NO_LINK};

/// Index meaning "none" in the arenas and slot tables.
const NONE: u32 = u32::MAX;
/// The hang entry of the empty set, shared by all parents.
const EMPTY: u32 = 0;
/// Marks a back-pointer to an attach entry that forms a one-part hang state on its own.
const SINGLE: u32 = 1 << 31;
/// Bit of an untracked UAV.
const NO_BIT: u8 = u8::MAX;
/// Most sensors a type may have (the DP over them alone is about 3^s).
pub(super) const MAX_TRACKED: usize = 18;
/// Most tracked UAVs a run handles, sensors plus the non-sensors that a relaxation used more
/// than once (the slot tables hold n 2^bits entries each: 168 MB at 20 UAVs and 20 bits).
pub(super) const MAX_RELAX_TRACKED: usize = 20;

/// Summary of a subtree without its root's transmission.
#[derive(Debug, Clone, Copy)]
struct TreeEntry {
    cost: f64,
    out: f64,
    /// The root's energy so far (sensing, processing, receiving), J.
    local: f64,
    /// Packets sent over the links of the subtree, its root's outflow included.
    sent: f64,
    /// The root's children: a hang entry, `SINGLE | attach` for one child, [`NONE`] for a leaf.
    from: u32,
}

impl Point for TreeEntry {
    fn cost(&self) -> f64 {
        self.cost
    }
    fn flow(&self) -> f64 {
        self.out
    }
    fn extra(&self) -> f64 {
        self.local
    }
    fn sent(&self) -> f64 {
        self.sent
    }
}

/// A subtree hung under a known parent, its root's transmission included.
#[derive(Debug, Clone, Copy)]
struct AttachEntry {
    cost: f64,
    out: f64,
    /// Packets sent over the links of the subtree (its tree's).
    sent: f64,
    tree: u32,
    root: u8,
}

impl Point for HangEntry {
    fn cost(&self) -> f64 {
        self.cost
    }
    fn flow(&self) -> f64 {
        self.inflow
    }
    fn sent(&self) -> f64 {
        self.sent
    }
}

impl Point for AttachEntry {
    fn cost(&self) -> f64 {
        self.cost
    }
    fn flow(&self) -> f64 {
        self.out
    }
    fn sent(&self) -> f64 {
        self.sent
    }
}

/// An entry ordered by its sent packets instead of its flow: the fronts of (cost, sent) under
/// the base, where every inflow is 0, under the shared channel's total cap.
#[derive(Debug, Clone, Copy)]
struct BySent<T>(T);

impl<T: Point> Point for BySent<T> {
    fn cost(&self) -> f64 {
        self.0.cost()
    }
    fn flow(&self) -> f64 {
        self.0.sent()
    }
}

/// The subtrees hung under one parent on a set, before the parent's own costs.
#[derive(Debug, Clone, Copy)]
struct HangEntry {
    cost: f64,
    inflow: f64,
    /// Packets sent over the links of the parts.
    sent: f64,
    /// 0: sensor or base parent (or the empty set); 1: one child; 2: several children.
    class: u8,
    attach: u32,
    /// The rest of the partition: a hang entry, or `SINGLE | attach` for one more part.
    prev: u32,
}

/// A state's entries in its arena.
#[derive(Debug, Clone, Copy)]
struct Range {
    start: u32,
    len: u32,
}

impl Range {
    fn indices(self) -> std::ops::Range<u32> {
        self.start..self.start + self.len
    }
}

/// Per-UAV limits and prices of one type in one run.
///
/// The DP minimises sum_i energy_weight[i] * E_i + load_price[i] * load_i + sent_price[i] *
/// sent_i (weights >= 1, prices >= 0; 1, 0 and 0 for plain energy), which keeps every cost
/// increasing in the flows.
#[derive(Debug, Clone, Copy)]
pub(super) struct Caps<'a> {
    /// Most bits UAV i may send plus receive in this type.
    pub load_bits: &'a [f64],
    /// Bits a tracked UAV i's load must exceed (`f64::NEG_INFINITY`: none); untracked UAVs
    /// ignore it (they may appear several times, or not at all).
    pub load_floor_bits: &'a [f64],
    /// Most energy UAV i may spend in this type, J.
    pub energy_j: &'a [f64],
    /// Weight of UAV i's energy in the objective (at least 1).
    pub energy_weight: &'a [f64],
    /// Price of one bit of UAV i's load in the objective, J/bit (at least 0).
    pub load_price: &'a [f64],
    /// Most bits UAV i may send in this type (infinite: no limit); the shared channel's
    /// search splits the fleet's B*h into these.
    pub sent_bits: &'a [f64],
    /// Price of one bit UAV i sends in this type, J/bit (at least 0): the shared channel's
    /// Lagrangian price lambda on its bits.
    pub sent_price: &'a [f64],
    /// Most bits all UAVs together may send in this type (infinite: no limit); under the
    /// shared channel the DP then carries each subtree's sent packets as a further coordinate
    /// of its fronts and imposes the cap exactly.
    pub sent_total_bits: f64,
}

/// What a run found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum RunOutcome {
    /// The optimum of the relaxation (J) among structures below the threshold; read it with
    /// [`SubsetDp::parents`] after checking [`SubsetDp::conflicts`].
    Found(f64),
    /// No structure within the caps costs less than the threshold.
    NoneBelow,
    /// The budget ran out.
    Stopped,
}

/// The instance of one run.
struct Run<'a> {
    costs: &'a Costs,
    t: &'a TypeData,
    caps: Caps<'a>,
    thr: f64,
    /// Bits of the sensors.
    sensor_bits: u32,
    /// Most packets the structure may send over all its links (`Caps::sent_total_bits` / L).
    total_packets: f64,
    /// Whether the sent packets are a coordinate of the fronts (a finite total cap).
    by_sent: bool,
    /// 2^(tracked bits).
    full: usize,
}

/// What a parent can take in: no tree of parent p within its load and energy caps has an
/// inflow above a limit, and a hang state only gains inflow as parts join it, so states that
/// would pass it are dropped when they are built.
#[derive(Debug, Clone, Copy)]
struct Intake {
    /// Most packets the parent's trees can receive (infinite for the base), with
    /// [`with_slack`].
    max_packets: f64,
}

impl Intake {
    /// The intake of parent p (n = the base, which takes anything): the inflow x at which its
    /// tree's own checks in `tree_over` fail. As an aggregator (a sensor aggregates whenever
    /// it has children) its load is L (x + gamma (o + x)) and its energy eps_s o + eps_p (o +
    /// x) + eps_r x; a non-sensor may relay one child instead, load 2 L x, energy eps_r x.
    fn of(run: &Run<'_>, p: usize) -> Intake {
        let (costs, t) = (run.costs, run.t);
        if p == costs.n {
            return Intake {
                max_packets: f64::INFINITY,
            };
        }
        let o = t.own[p];
        let (load, energy) = (run.caps.load_bits[p], run.caps.energy_j[p]);
        let (bits, g) = (costs.per_packet.packet_bits, t.gamma);
        let (rx, proc) = (costs.per_packet.receive_j, costs.per_packet.process_j);
        let aggregator = ((load / bits - g * o) / (1.0 + g))
            .min((energy - costs.per_packet.sense_j * o - proc * o) / (proc + rx));
        let relay = if o > 0.0 {
            f64::NEG_INFINITY
        } else {
            (load / (2.0 * bits)).min(energy / rx)
        };
        Intake {
            max_packets: with_slack(aggregator.max(relay)),
        }
    }

    /// Whether no tree of the parent can take an inflow of `x` packets.
    #[inline]
    fn refuses(&self, x: f64) -> bool {
        x > self.max_packets
    }
}

/// Budget units for `steps` steps of the products (parts scanned or submasks visited): one
/// per 64, at least one.
#[inline]
fn units_of(steps: u64) -> u32 {
    (steps / 64).min(u64::from(u32::MAX - 1)) as u32 + 1
}

/// Whether bit `k` of `bits` is set.
#[inline]
fn has(bits: &[u64], k: usize) -> bool {
    bits[k / 64] >> (k % 64) & 1 == 1
}

/// Sets bit `k` of `bits`.
#[inline]
fn mark(bits: &mut [u64], k: usize) {
    bits[k / 64] |= 1 << (k % 64);
}

/// A most-packets limit with a relative slack of 1e-12 against rounding (a state kept in doubt
/// is checked again by its tree).
fn with_slack(max: f64) -> f64 {
    max + 1e-12 * max.abs().max(1.0)
}

/// Arenas and slot tables of the DP, reused from run to run (no allocation once warm).
#[derive(Debug, Default)]
pub(super) struct SubsetDp {
    bounds: Bounds,
    bit_uav: Vec<u8>,
    uav_bit: Vec<u8>,
    untracked: Vec<u8>,
    /// Per UAV, its position in `untracked` ([`NO_BIT`] when tracked).
    untracked_pos: Vec<u8>,
    rest_lo: Vec<f64>,
    rest_hi: Vec<f64>,
    half: u32,
    trees: Vec<TreeEntry>,
    attach: Vec<AttachEntry>,
    hang: Vec<HangEntry>,
    /// `attach_slot[p * full + set]`, `hang_slot[..]` for UAV parents p: the state's range
    /// index, or NONE.
    attach_slot: Vec<u32>,
    hang_slot: Vec<u32>,
    /// One bit per slot of `attach_slot` and `hang_slot`: set when the slot holds a state (a
    /// 64th of the tables' size, so the product's lookups of absent states stay in cache).
    attach_bits: Vec<u64>,
    hang_bits: Vec<u64>,
    /// Slots written by the last run (reset at the start of the next one, instead of the whole
    /// tables, when the table size is unchanged).
    touched_attach: Vec<u32>,
    touched_hang: Vec<u32>,
    ranges: Vec<Range>,
    /// Trees on the current set: `(root, range)`.
    set_trees: Vec<(u8, Range)>,
    tree_cands: Vec<TreeEntry>,
    hang_fronts: [Vec<HangEntry>; 3],
    closure: closure::Scratch,
    /// What each parent can take in under the current run's caps (the base last).
    intake: Vec<Intake>,
    /// Per count k of sensors, the UAVs (a mask) whose intake takes the least inflow of k
    /// sensors in any number of parts, and in two or more.
    takes_any: Vec<u32>,
    takes_several: Vec<u32>,
    /// The untracked UAVs of the run, as a mask.
    untracked_mask: u32,
    /// Per tracked bit b, the UAVs (a mask) with an attach state on some set whose lowest bit
    /// is b.
    attach_ready: Vec<u32>,
    /// Per set, the tracked bits b (a mask) whose UAV has a hang state on the set less b: the
    /// roots of the set's trees over hang states.
    root_ready: Vec<u32>,
    /// Most packets each untracked UAV (by position in `untracked`) can relay within its caps
    /// (load 2 L x, energy eps_r x), with [`with_slack`].
    relay_max: Vec<f64>,
    /// Under the base every state has inflow 0, so it is one number: per set, the cheapest
    /// attach entry and the hang entry, as (cost J, entry index); infinite when there is none.
    base_attach: Vec<(f64, u32)>,
    base_hang: Vec<(f64, u32)>,
    /// Per tracked bit b, the sets with lowest bit b that have a base attach state, in
    /// increasing order: when a set's submasks outnumber them, the base's hang state of the set
    /// is the product over these instead of over every submask.
    base_attach_sets: Vec<Vec<u32>>,
    /// `attach_sets[p * MAX_RELAX_TRACKED + b]`: the sets with lowest bit b that have an attach
    /// state under UAV p, in increasing order (the parts `build_hang` takes when they are fewer
    /// than a set's submasks).
    attach_sets: Vec<Vec<u32>>,
    /// Under a total cap on the sent packets the base's states are fronts of (cost, sent):
    /// per set, the range of its attach (in `attach`) and hang (in `hang`) entries.
    base_attach_front: Vec<Range>,
    base_hang_front: Vec<Range>,
    /// Scratch of the fronts by sent packets (the base's) and of attach fronts.
    sent_attach: Vec<BySent<AttachEntry>>,
    sent_hang: Vec<BySent<HangEntry>>,
    attach_front: Vec<AttachEntry>,
    best: Option<(f64, u32)>,
    /// Under a total cap on the sent packets, the hang entries of every complete structure
    /// (a base state over every sensor) of the last run.
    answers: Vec<u32>,
    uses: Vec<u8>,
    /// Entries created over all runs (the search-node count reported in the statistics).
    pub entries: u64,
    /// Steps of the products over all runs (parts scanned or submasks visited), counted
    /// against the budget.
    steps: u64,
    /// Whether the budget ran out while the base's hang states were built.
    out_of_budget: bool,
}

impl SubsetDp {
    /// A lower bound on every forest of the type last given to [`SubsetDp::compute_bounds`]:
    /// what its sensors spend at least on their own data, J.
    pub fn forest_bound(&self) -> f64 {
        self.bounds.own_lb.iter().sum()
    }

    /// Computes the bounds of type `t`; needed before [`SubsetDp::run`] on that type.
    pub fn compute_bounds(&mut self, costs: &Costs, t: &TypeData) {
        self.bounds.compute(costs, t);
    }

    /// Least energy (J) the sensors outside the tracked-bit set `set` still need.
    #[inline]
    fn rest(&self, set: u32) -> f64 {
        let lo = (set & ((1u32 << self.half) - 1)) as usize;
        self.rest_lo[lo] + self.rest_hi[(set >> self.half) as usize]
    }

    /// Finds the cheapest structure of type `t` within `caps` below `threshold` (J) in which
    /// the UAVs of `tracked` (a mask, extended by every sensor; at most [`MAX_RELAX_TRACKED`] UAVs)
    /// appear at most once.
    pub fn run(
        &mut self,
        costs: &Costs,
        t: &TypeData,
        caps: Caps<'_>,
        tracked: u32,
        threshold: f64,
        budget: &mut Budget<'_>,
    ) -> RunOutcome {
        let n = costs.n;
        let tracked = tracked | t.sensors;
        self.bit_uav.clear();
        self.uav_bit.clear();
        self.untracked.clear();
        self.untracked_pos.clear();
        let mut sensor_bits = 0u32;
        for i in 0..n {
            if tracked >> i & 1 == 1 {
                if t.sensors >> i & 1 == 1 {
                    sensor_bits |= 1 << self.bit_uav.len();
                }
                self.uav_bit.push(self.bit_uav.len() as u8);
                self.untracked_pos.push(NO_BIT);
                self.bit_uav.push(i as u8);
            } else {
                self.uav_bit.push(NO_BIT);
                self.untracked_pos.push(self.untracked.len() as u8);
                self.untracked.push(i as u8);
            }
        }
        let bits = self.bit_uav.len();
        debug_assert!(bits <= MAX_RELAX_TRACKED);
        let full = 1usize << bits;
        self.rest_tables(bits);
        self.trees.clear();
        self.attach.clear();
        self.hang.clear();
        self.ranges.clear();
        self.best = None;
        self.answers.clear();
        // UAV parents only: the base's states are `base_attach` and `base_hang`.
        let size = n * full;
        if self.attach_slot.len() == size {
            for &k in &self.touched_attach {
                self.attach_slot[k as usize] = NONE;
                self.attach_bits[k as usize / 64] = 0;
            }
            for &k in &self.touched_hang {
                self.hang_slot[k as usize] = NONE;
                self.hang_bits[k as usize / 64] = 0;
            }
        } else {
            self.attach_slot.clear();
            self.attach_slot.resize(size, NONE);
            self.hang_slot.clear();
            self.hang_slot.resize(size, NONE);
            let words = size.div_ceil(64);
            self.attach_bits.clear();
            self.attach_bits.resize(words, 0);
            self.hang_bits.clear();
            self.hang_bits.resize(words, 0);
        }
        self.touched_attach.clear();
        self.touched_hang.clear();
        self.hang.push(HangEntry {
            cost: 0.0,
            inflow: 0.0,
            sent: 0.0,
            class: 0,
            attach: NONE,
            prev: NONE,
        });
        self.ranges.push(Range {
            start: EMPTY,
            len: 1,
        });
        self.base_attach.clear();
        self.base_attach.resize(full, (f64::INFINITY, NONE));
        self.base_hang.clear();
        // NaN: not built yet (`base_hang_of`).
        self.base_hang.resize(full, (f64::NAN, NONE));
        self.base_hang[0] = (0.0, EMPTY);
        self.base_attach_sets
            .resize_with(MAX_RELAX_TRACKED, Vec::new);
        self.base_attach_sets.iter_mut().for_each(Vec::clear);
        self.attach_sets
            .resize_with(n * MAX_RELAX_TRACKED, Vec::new);
        self.attach_sets.iter_mut().for_each(Vec::clear);
        let total_packets = caps.sent_total_bits / costs.per_packet.packet_bits;
        let by_sent = total_packets.is_finite();
        if by_sent {
            let none = Range { start: 0, len: 0 };
            self.base_attach_front.clear();
            self.base_attach_front.resize(full, none);
            self.base_hang_front.clear();
            self.base_hang_front.resize(full, none);
            self.base_hang_front[0] = Range {
                start: EMPTY,
                len: 1,
            };
        }
        for p in 0..n {
            self.hang_slot[p * full] = 0;
            mark(&mut self.hang_bits, p * full);
            self.touched_hang.push((p * full) as u32);
        }
        let run = Run {
            costs,
            t,
            caps,
            // Slack so that a structure whose bound is rounded differently is never lost.
            thr: threshold + 1e-12 * threshold.abs(),
            sensor_bits,
            total_packets,
            by_sent,
            full,
        };
        self.intake.clear();
        self.intake.extend((0..=n).map(|p| Intake::of(&run, p)));
        // Per count k of sensors, the UAVs that can take their least inflow in any number of
        // parts (in two or more).
        let least = &self.bounds.least_in;
        let takes = |x: f64| {
            (0..n)
                .filter(|&p| !self.intake[p].refuses(x))
                .fold(0u32, |m, p| m | 1 << p)
        };
        let (mut takes_any, mut takes_several) = (
            std::mem::take(&mut self.takes_any),
            std::mem::take(&mut self.takes_several),
        );
        takes_any.clear();
        takes_any.extend(least.any.iter().map(|&x| takes(x)));
        takes_several.clear();
        takes_several.extend(least.several.iter().map(|&x| takes(x)));
        (self.takes_any, self.takes_several) = (takes_any, takes_several);
        self.untracked_mask = self.untracked.iter().fold(0, |m, &w| m | 1 << w);
        self.attach_ready.clear();
        self.attach_ready.resize(MAX_RELAX_TRACKED, 0);
        self.root_ready.clear();
        self.root_ready.resize(full, 0);
        self.relay_max.clear();
        self.relay_max.extend(self.untracked.iter().map(|&w| {
            let w = usize::from(w);
            with_slack(
                (caps.load_bits[w] / (2.0 * costs.per_packet.packet_bits))
                    .min(caps.energy_j[w] / costs.per_packet.receive_j),
            )
        }));
        // The scratch of the per-set steps, out of `self` for the whole run.
        let mut closure = std::mem::take(&mut self.closure);
        let mut fronts = std::mem::take(&mut self.hang_fronts);
        let finished = self.build_sets(&run, &mut closure, &mut fronts, budget);
        self.closure = closure;
        self.hang_fronts = fronts;
        if !finished {
            return RunOutcome::Stopped;
        }
        if !run.by_sent && !self.build_base_answers(&run, budget) {
            return RunOutcome::Stopped;
        }
        self.entries += (self.trees.len() + self.attach.len() + self.hang.len()) as u64;
        match self.best {
            Some((e, _)) => RunOutcome::Found(e),
            None => RunOutcome::NoneBelow,
        }
    }

    /// Builds the states of every set in increasing order of the mask; false when the budget
    /// ran out.
    fn build_sets(
        &mut self,
        run: &Run<'_>,
        closure: &mut closure::Scratch,
        fronts: &mut [Vec<HangEntry>; 3],
        budget: &mut Budget<'_>,
    ) -> bool {
        for set in 1..run.full as u32 {
            let steps = self.steps;
            // The parts below a parent cover the set's k sensors: a parent that cannot take
            // their least inflow (two or more parts for an untracked parent) has no state here
            // (`takes_any`, `takes_several`), nor one without an attach state on a set with the
            // set's lowest bit (`attach_ready`).
            let k = (set & run.sensor_bits).count_ones() as usize;
            let low = set.trailing_zeros() as usize;
            let hung = self.attach_ready[low] & self.untracked_mask & self.takes_several[k];
            let mut hang_under = hung;
            while hang_under != 0 {
                let w = hang_under.trailing_zeros() as usize;
                hang_under &= hang_under - 1;
                self.build_hang(run, set, w, true, fronts);
            }
            self.build_trees(run, set, hung);
            if !self.set_trees.is_empty() {
                self.close(run, set, closure);
                self.attach_set(run, set, closure);
            }
            // Untracked: several parts above, one part = its attach state. The masks only
            // filter: a parent they keep may still have no part that is a subset of the set.
            let mut hang_under = self.attach_ready[low] & !self.untracked_mask & self.takes_any[k];
            while hang_under != 0 {
                let p = hang_under.trailing_zeros() as usize;
                hang_under &= hang_under - 1;
                if set >> self.uav_bit[p] & 1 == 0 {
                    self.build_hang(run, set, p, false, fronts);
                }
            }
            if run.by_sent {
                self.build_base_hang_by_sent(run, set);
            }
            if budget.tick_many(units_of(self.steps - steps)) {
                return false;
            }
        }
        true
    }

    /// The rest-bound tables over the two halves of the tracked bits.
    fn rest_tables(&mut self, bits: usize) {
        let half = (bits as u32).div_ceil(2);
        self.half = half;
        let own = &self.bounds.own_lb;
        let bit_uav = &self.bit_uav;
        let table = |lo: usize, width: u32, out: &mut Vec<f64>| {
            out.clear();
            out.extend((0..1usize << width).map(|m| {
                (0..width as usize)
                    .filter(|&b| m >> b & 1 == 0)
                    .map(|b| own[usize::from(bit_uav[lo + b])])
                    .sum::<f64>()
            }));
        };
        table(0, half, &mut self.rest_lo);
        table(half as usize, bits as u32 - half, &mut self.rest_hi);
    }

    /// The trees on `set` before relaying, into `set_trees`: a leaf (a sensor alone), tracked
    /// roots over their hang states of the set without them, untracked roots over their
    /// several-part hang states of the set (built for the untracked UAVs of `hung`, a mask).
    fn build_trees(&mut self, run: &Run<'_>, set: u32, hung: u32) {
        let (costs, t, caps) = (run.costs, run.t, run.caps);
        self.set_trees.clear();
        if set.is_power_of_two() {
            let s = usize::from(self.bit_uav[set.trailing_zeros() as usize]);
            let o = t.own[s];
            // A leaf: senses o, receives nothing, sends o.
            let local = costs.per_packet.local_j(o, 0.0, false);
            let load = costs.per_packet.load_bits(0.0, o);
            let cost = caps.energy_weight[s] * local
                + caps.load_price[s] * load
                + caps.sent_price[s] * o * costs.per_packet.packet_bits;
            if o > 0.0
                && load <= caps.load_bits[s]
                && o * costs.per_packet.packet_bits <= caps.sent_bits[s]
                && o <= run.total_packets
                && load > caps.load_floor_bits[s]
                && local <= caps.energy_j[s]
                && cost + o * self.bounds.reach[s] + self.rest(set) <= run.thr
            {
                let start = self.trees.len() as u32;
                self.trees.push(TreeEntry {
                    cost,
                    out: o,
                    local,
                    sent: o,
                    from: NONE,
                });
                self.set_trees.push((s as u8, Range { start, len: 1 }));
            }
        }
        // Tracked roots with a hang state on the set less their bit, by increasing bit.
        let mut roots = self.root_ready[set as usize];
        while roots != 0 {
            let b = roots.trailing_zeros();
            roots &= roots - 1;
            let v = usize::from(self.bit_uav[b as usize]);
            let slot = self.hang_slot[v * run.full + (set & !(1 << b)) as usize];
            self.tree_over(run, v, set, slot);
        }
        // Untracked roots, by increasing index, among those a hang state was tried for.
        let mut roots = hung;
        while roots != 0 {
            let w = roots.trailing_zeros() as usize;
            roots &= roots - 1;
            let k = w * run.full + set as usize;
            if has(&self.hang_bits, k) {
                self.tree_over(run, w, set, self.hang_slot[k]);
            }
        }
    }

    /// Adds the tree of root `v` on `set` over its hang state (range index `slot`) of the set
    /// below it, if any entry survives.
    fn tree_over(&mut self, run: &Run<'_>, v: usize, set: u32, slot: u32) {
        let (costs, t, caps) = (run.costs, run.t, run.caps);
        let o = t.own[v];
        let sensor = o > 0.0;
        let (lcap, ecap) = (caps.load_bits[v], caps.energy_j[v]);
        let (scap, bits) = (caps.sent_bits[v], costs.per_packet.packet_bits);
        let lfloor = if self.uav_bit[v] == NO_BIT {
            f64::NEG_INFINITY
        } else {
            caps.load_floor_bits[v]
        };
        let (weight, price) = (caps.energy_weight[v], caps.load_price[v]);
        let sent_price = caps.sent_price[v] * bits;
        let rest = self.rest(set);
        let reach = self.bounds.reach[v];
        // A sensor's hang entries (one class), or an untracked root's (several parts only),
        // come by increasing inflow, so by increasing outflow: without a third coordinate
        // the front is built as they come (as in `attach_set`), otherwise sorted after.
        let extra = !sensor && ecap.is_finite();
        let in_order = !extra && !run.by_sent && (sensor || self.uav_bit[v] == NO_BIT);
        let start = self.trees.len();
        let mut last_cost = f64::INFINITY;
        self.tree_cands.clear();
        for h in self.ranges[slot as usize].indices() {
            let he = self.hang[h as usize];
            let x = he.inflow;
            let agg = sensor || he.class == 2;
            let out = if agg { t.gamma * (o + x) } else { o + x };
            let local = costs.per_packet.local_j(o, x, agg);
            let load = costs.per_packet.load_bits(x, out);
            let cost = he.cost + weight * local + price * load + sent_price * out;
            let sent = he.sent + out;
            if load > lcap
                || out * bits > scap
                || sent > run.total_packets
                || load <= lfloor
                || local > ecap
                || cost + out * reach + rest > run.thr
            {
                continue;
            }
            let entry = TreeEntry {
                cost,
                out,
                local,
                sent,
                from: h,
            };
            if !in_order {
                self.tree_cands.push(entry);
                continue;
            }
            if cost >= last_cost {
                continue;
            }
            if self.trees.len() > start && self.trees[self.trees.len() - 1].out == out {
                self.trees.pop();
            }
            last_cost = cost;
            self.trees.push(entry);
        }
        if !in_order {
            let kept = super::front::pareto(&mut self.tree_cands, extra, run.by_sent);
            self.trees.extend_from_slice(&self.tree_cands[..kept]);
        }
        let kept = self.trees.len() - start;
        if kept > 0 {
            self.set_trees.push((
                v as u8,
                Range {
                    start: start as u32,
                    len: kept as u32,
                },
            ));
        }
    }

    /// Untracked UAVs that appear more than once in the best structure of the last run, as a
    /// mask (0: the structure is a forest).
    pub fn conflicts(&mut self) -> u32 {
        let n = self.uav_bit.len();
        let mut uses = std::mem::take(&mut self.uses);
        uses.clear();
        uses.resize(n, 0);
        self.walk(|root, _| uses[root] = uses[root].saturating_add(1));
        let mask = (0..n)
            .filter(|&i| uses[i] > 1)
            .fold(0u32, |m, i| m | 1 << i);
        self.uses = uses;
        mask
    }

    /// The front of the last run's complete structures under a total cap on the sent packets:
    /// `(cost J, sent packets, entry)` by increasing sent packets and strictly decreasing
    /// cost, so for every number of packets the cheapest structure sending at most that many
    /// is on it. Empty without a total cap (the run then keeps only the cheapest structure).
    pub fn answer_front(&self, out: &mut Vec<(f64, f64, u32)>) {
        out.clear();
        out.extend(self.answers.iter().map(|&k| {
            let e = &self.hang[k as usize];
            (e.cost, e.sent, k)
        }));
        out.sort_unstable_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
        let mut least = f64::INFINITY;
        out.retain(|&(cost, _, _)| {
            let keep = cost < least;
            least = least.min(cost);
            keep
        });
    }

    /// Makes `entry` (one of [`SubsetDp::answer_front`]'s) the structure that
    /// [`SubsetDp::conflicts`] and [`SubsetDp::parents`] describe.
    pub fn select(&mut self, entry: u32) {
        self.best = Some((self.hang[entry as usize].cost, entry));
    }

    /// Parent codes of the best structure of the last run (a forest when
    /// [`SubsetDp::conflicts`] is 0).
    pub fn parents(&self, parent: &mut [u8]) {
        parent.iter_mut().for_each(|c| *c = NO_LINK);
        self.walk(|root, owner| parent[root] = owner);
    }

    /// Calls `visit(root, parent code)` for every tree of the best structure.
    fn walk(&self, mut visit: impl FnMut(usize, u8)) {
        let Some((_, top)) = self.best else {
            return;
        };
        let n = self.uav_bit.len();
        let mut stack = vec![(top, n as u8)];
        while let Some((mut link, owner)) = stack.pop() {
            // `link` is a hang entry or SINGLE | attach; each names one part (an attach entry).
            while link != EMPTY && link != NONE {
                let (a, next) = if link & SINGLE != 0 {
                    (link & !SINGLE, NONE)
                } else {
                    let e = self.hang[link as usize];
                    (e.attach, e.prev)
                };
                let a = self.attach[a as usize];
                visit(usize::from(a.root), owner);
                let tree = self.trees[a.tree as usize];
                if tree.from != NONE {
                    stack.push((tree.from, a.root));
                }
                link = next;
            }
        }
    }
}
