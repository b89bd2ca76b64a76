//! The shared channel (bandwidth scope `shared`): the bits every UAV sends over every link, in
//! every type, sum to at most B*h. One resource couples every UAV and every type, so it is
//! searched by a branch and bound of its own around the per-UAV search.
//!
//! A node is a list of *sum limits* "the pairs (type, UAV) in P together send at most c bits";
//! the root has one, every pair and c = B*h. Its relaxation keeps only what the DP imposes
//! exactly: a cap on every pair's sent bits, the least of c minus the other pairs' reserves
//! (the bits they send in every forest) over the sums that hold the pair, and a cap on every
//! type's total, the least of c minus the reserves of the other types' pairs over the sums that
//! hold every pair of the type (the DP carries a subtree's sent bits as a coordinate of its
//! fronts). It is solved exactly by the per-UAV search (`couple`, or the sensor-set search)
//! with those caps. Its optimum is a lower bound of the node (every plan of the node respects
//! the caps). When it also respects every sum it is the node's optimum: with one type the root
//! always is. Otherwise the violated sum (P, c) with the fewest pairs is split. A sum of whole
//! types is split between its largest type z, which sends s_z while the others send
//! r > c - s_z, and the others, at t = (c - r) + 0.7 (s_z - (c - r)) (at least 0): "z sends at
//! most t" or "the other types of P send at most c - t", both sums of whole types again. Any
//! other sum is split the same way at its largest sender p: "p sends at most t" or "P without
//! p sends at most c - t". Every plan of the node lies in one child (if z or p sends more than
//! t the rest sends less than c - t), and the relaxation's optimum lies in neither, so the
//! plans of a node shrink strictly along every path and the search ends (there are finitely
//! many forests). A child whose caps are those of its parent inherits the parent's optimum
//! instead of solving. Best bound first; until there is an incumbent the search dives into the
//! child that caps z or p.
//! At every node a Lagrangian price per sum on its pairs' bits (`dual`, warm-started from the
//! parent's prices) raises the bound and offers the priced minima that fit as incumbents; the
//! node is then split on the priced minimum at its best prices when that breaks a sum (and
//! keeps the coupling between types), instead of on the relaxation's optimum. Such a plan too
//! lies in neither child or breaks a sum with fewer pairs there, so the search still ends.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::Budget;

/// What the relaxation of a node (per-pair and per-type caps only) gave.
pub(super) enum Relaxed<S> {
    /// Its optimum: energy (J), bits sent per pair (`z * n + i`), the solution.
    Optimal(f64, Vec<f64>, S),
    /// A limit stopped it: the best plan found within the caps (energy, sent bits, solution)
    /// and a lower bound on the relaxation, J.
    Stopped(Option<(f64, Vec<f64>, S)>, f64),
    /// No plan respects the caps.
    Infeasible,
}

/// What the priced relaxation of a node gave at one price per pair (J per sent bit): the
/// least energy plus priced sent bits within the node's per-pair caps.
pub(super) enum Priced<S> {
    /// Its minimum: the value (energy plus priced bits, J), the energy (J), the bits sent per
    /// pair (`z * n + i`), and the solution when it keeps every limit but the channel's sums.
    Solved(f64, f64, Vec<f64>, Option<S>),
    /// A limit stopped it.
    Stopped,
    /// No plan respects the caps.
    Infeasible,
}

/// What the channel's search found.
pub(super) enum Searched<S> {
    /// The optimum.
    Optimal(S),
    /// A limit stopped the search: the incumbent if any and a proven lower bound, J.
    Stopped(Option<S>, f64),
    /// No plan fits the channel (and the other limits).
    Infeasible,
}

/// "The pairs of `pairs` (per type, a mask of UAVs) together send at most `cap` bits."
#[derive(Debug, Clone)]
struct SumLimit {
    pairs: Vec<u32>,
    cap: f64,
}

/// A node: its sum limits, the bound inherited from its parent, and the parent's optimum
/// when the node's caps are the parent's.
struct Node<S> {
    bound_j: f64,
    id: u64,
    sums: Vec<SumLimit>,
    /// Per sum, the price (J/bit) its Lagrangian dual starts from: the parent's, 0 for the sum
    /// the split added.
    lambdas: Vec<f64>,
    inherited: Option<(Vec<f64>, f64, Vec<f64>, S)>,
}

impl<S> PartialEq for Node<S> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl<S> Eq for Node<S> {}
impl<S> PartialOrd for Node<S> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl<S> Ord for Node<S> {
    /// The heap pops the least bound first, the oldest node among equal bounds.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .bound_j
            .total_cmp(&self.bound_j)
            .then(other.id.cmp(&self.id))
    }
}

/// Fraction of the way from the least split point to the sender's use (as in `split.rs`).
const SPLIT_AT: f64 = 0.7;

/// The shared channel's constants: `n` UAVs, `m` types, the limit (B*h with the search's
/// slack, bit) and per pair the bits it sends in every plan (`z * n + i`).
pub(super) struct Channel<'a> {
    pub n: usize,
    pub m: usize,
    pub limit_bits: f64,
    pub reserve_bits: &'a [f64],
}

/// Most priced minima the root's Lagrangian dual solves.
const ROOT_DUAL_STEPS: usize = 12;

/// Most priced minima the Lagrangian dual of a node below the root solves.
const NODE_DUAL_STEPS: usize = 3;

/// Rounds of coordinate ascent over a node's sums.
const DUAL_ROUNDS: usize = 2;

/// Relative slack taken off every Lagrangian bound, so that rounding in the DP's sums never
/// makes a bound exceed the true minimum.
const DUAL_SLACK: f64 = 1e-9;

/// What a node's Lagrangian dual ended with.
enum Dual {
    /// A proven lower bound on the node (J), the prices per sum (J/bit) that gave it, and the
    /// bits sent per pair by a priced minimum that breaks one of the node's sums, if any.
    Bound(f64, Vec<f64>, Option<Vec<f64>>),
    /// No plan respects the node's caps.
    Infeasible,
    /// A limit stopped it, with the best bound found (J; minus infinity: none).
    Stopped(f64),
}

impl Channel<'_> {
    /// The root's caps (as [`Channel::caps`] gives them for its one sum, every pair within
    /// the limit): per pair (`z * n + i`), then per type on its total (`n * m + z`).
    pub(super) fn root_caps(&self, caps: &mut Vec<f64>) {
        let root = SumLimit {
            pairs: vec![self.all(); self.m],
            cap: self.limit_bits,
        };
        self.caps(std::slice::from_ref(&root), caps);
    }

    /// Bits the pairs of `sum` send under `sent`.
    fn used(&self, sum: &SumLimit, sent: &[f64]) -> f64 {
        (0..self.m)
            .flat_map(|z| (0..self.n).map(move |i| (z, i)))
            .filter(|&(z, i)| self.holds(sum, z, i))
            .map(|(z, i)| sent[z * self.n + i])
            .sum()
    }

    fn holds(&self, sum: &SumLimit, z: usize, i: usize) -> bool {
        sum.pairs[z] >> i & 1 == 1
    }

    /// Whether `sum` holds every pair of type z (all its UAVs).
    fn whole(&self, sum: &SumLimit, z: usize) -> bool {
        sum.pairs[z] == self.all()
    }

    /// The mask of every UAV.
    fn all(&self) -> u32 {
        ((1u64 << self.n) - 1) as u32
    }

    /// Caps of a node: per pair (`z * n + i`), for each sum holding the pair, its limit less
    /// the other pairs' reserves, the least of those; then per type (`n * m + z`) on its total,
    /// for each sum holding the whole type, its limit less the reserves of its pairs of other
    /// types, the least of those (infinite when no sum holds the whole type). The DP imposes
    /// both kinds exactly.
    fn caps(&self, sums: &[SumLimit], caps: &mut Vec<f64>) {
        let (n, m) = (self.n, self.m);
        caps.clear();
        caps.resize(n * m + m, f64::INFINITY);
        for sum in sums {
            let mut reserved = 0.0;
            for z in 0..m {
                for i in 0..n {
                    if self.holds(sum, z, i) {
                        reserved += self.reserve_bits[z * n + i];
                    }
                }
            }
            for z in 0..m {
                for i in 0..n {
                    if self.holds(sum, z, i) {
                        let k = z * n + i;
                        caps[k] = caps[k].min(sum.cap - (reserved - self.reserve_bits[k]));
                    }
                }
                if self.whole(sum, z) {
                    let own: f64 = self.reserve_bits[z * n..(z + 1) * n].iter().sum();
                    let k = n * m + z;
                    caps[k] = caps[k].min(sum.cap - (reserved - own));
                }
            }
        }
    }

    /// The violated sum of a node under `sent` (bits per pair) with the fewest pairs, the most
    /// violated among those, with its use and size, if any. The fewest pairs, so that a child
    /// that inherits its parent's optimum refines the sum its parent's split created.
    fn violated(&self, sums: &[SumLimit], sent: &[f64]) -> Option<(usize, f64, u32)> {
        let mut worst: Option<(usize, f64, f64, u32)> = None;
        for (k, sum) in sums.iter().enumerate() {
            let used = self.used(sum, sent);
            let excess = used - sum.cap;
            let size: u32 = sum.pairs.iter().map(|p| p.count_ones()).sum();
            let better = |w: &(usize, f64, f64, u32)| size < w.3 || (size == w.3 && excess > w.2);
            if excess > 0.0 && worst.as_ref().is_none_or(better) {
                worst = Some((k, used, excess, size));
            }
        }
        worst.map(|(k, used, _, size)| (k, used, size))
    }

    /// The children of a node whose relaxation sends `sent` and breaks sum `k` (using `used`).
    /// A sum of whole types (two or more) is split between its largest type and the others,
    /// which the DP imposes exactly on both sides; any other sum at its largest pair.
    fn split(&self, sums: &[SumLimit], k: usize, used: f64, sent: &[f64]) -> [Vec<SumLimit>; 2] {
        let n = self.n;
        let sum = &sums[k];
        let types = (0..self.m).filter(|&z| sum.pairs[z] != 0).count();
        if types >= 2 && (0..self.m).all(|z| sum.pairs[z] == 0 || self.whole(sum, z)) {
            let total = |z: usize| sent[z * n..(z + 1) * n].iter().sum::<f64>();
            let mut z_max = 0;
            let mut s_z = f64::NEG_INFINITY;
            for z in (0..self.m).filter(|&z| sum.pairs[z] != 0) {
                if total(z) > s_z {
                    (z_max, s_z) = (z, total(z));
                }
            }
            // As below with type z_max for the pair: it sends s_z > c - r, the others r.
            let mut alone = vec![0u32; self.m];
            alone[z_max] = self.all();
            let mut rest = sum.pairs.clone();
            rest[z_max] = 0;
            return split_at(sums, sum, used, s_z, alone, rest);
        }
        let mut p = (0, 0);
        let mut s_p = f64::NEG_INFINITY;
        for z in 0..self.m {
            for i in 0..n {
                if self.holds(sum, z, i) && sent[z * n + i] > s_p {
                    (p, s_p) = ((z, i), sent[z * n + i]);
                }
            }
        }
        let mut alone = vec![0u32; self.m];
        alone[p.0] = 1 << p.1;
        let mut rest = sum.pairs.clone();
        rest[p.0] &= !(1 << p.1);
        split_at(sums, sum, used, s_p, alone, rest)
    }
}

/// The two children of splitting `sum` (using `used`) between the pairs `alone`, which send
/// `s` > c - r, and the pairs `rest`: a cap t on `alone` (between c - r and s, at
/// `SPLIT_AT`) in one, c - t on `rest` in the other. Every plan within `sum` sends at most
/// t from `alone` or at most c - t from `rest`, so the children cover the node.
fn split_at(
    sums: &[SumLimit],
    sum: &SumLimit,
    used: f64,
    s: f64,
    alone: Vec<u32>,
    rest: Vec<u32>,
) -> [Vec<SumLimit>; 2] {
    let least = sum.cap - (used - s);
    let t = (least + SPLIT_AT * (s - least)).max(0.0);
    let mut capped = sums.to_vec();
    capped.push(SumLimit {
        pairs: alone,
        cap: t,
    });
    let mut others = sums.to_vec();
    others.push(SumLimit {
        pairs: rest,
        cap: sum.cap - t,
    });
    [capped, others]
}

/// One priced minimum of a node: the Lagrangian bound it gives (J), its value (energy plus
/// priced bits, J) and the bits sent per pair.
struct PricedAt {
    bound: f64,
    value: f64,
    sent: Vec<f64>,
    coupled: bool,
}

/// The priced minimum within `caps` at the prices `lambdas` (J/bit, one per sum of `sums`; a
/// pair's price is the sum of the prices of the sums that hold it). For any prices >= 0 its
/// value less sum_k lambda_k c_k is a lower bound on the node's optimum (weak duality: every
/// plan of the node keeps every sum, so its priced bits are at most sum_k lambda_k c_k); a
/// relative [`DUAL_SLACK`] is taken off against rounding. A minimum that keeps every sum and
/// the coupling between types is offered as a plan (`best`).
#[allow(clippy::too_many_arguments)]
fn priced_at<S>(
    channel: &Channel<'_>,
    sums: &[SumLimit],
    lambdas: &[f64],
    caps: &[f64],
    prices: &mut [f64],
    budget: &mut Budget<'_>,
    best: &mut Option<(f64, S)>,
    price: &mut impl FnMut(&[f64], &[f64], &mut Budget<'_>) -> Priced<S>,
) -> Result<PricedAt, Dual> {
    let n = channel.n;
    prices.fill(0.0);
    let mut charged = 0.0;
    for (sum, &lambda) in sums.iter().zip(lambdas) {
        if lambda > 0.0 {
            charged += lambda * sum.cap;
            for (z, &mask) in sum.pairs.iter().enumerate() {
                for i in 0..n {
                    if mask >> i & 1 == 1 {
                        prices[z * n + i] += lambda;
                    }
                }
            }
        }
    }
    let (value, energy, sent, plan) = match price(caps, prices, budget) {
        Priced::Stopped => return Err(Dual::Stopped(f64::NEG_INFINITY)),
        Priced::Infeasible => return Err(Dual::Infeasible),
        Priced::Solved(v, e, sent, plan) => (v, e, sent, plan),
    };
    let coupled = plan.is_some();
    if let Some(plan) = plan {
        let fits = channel.violated(sums, &sent).is_none();
        if fits && best.as_ref().is_none_or(|(e, _)| energy < *e) {
            *best = Some((energy, plan));
        }
    }
    let bound = value - charged - DUAL_SLACK * (value.abs() + charged);
    Ok(PricedAt {
        bound,
        value,
        sent,
        coupled,
    })
}

/// The Lagrangian dual of a node: prices lambda_k >= 0 on its sums (J/bit), raised by
/// coordinate ascent from `start` (the parent's prices). Along sum k, with the other prices
/// fixed, every priced minimum f gives a line value_f + (mu - lambda_k) u_f in the price mu
/// (u_f: the bits f sends in the sum), the dual along k is the least of those lines less mu c_k,
/// and its maximum lies where a line with u > c_k meets one with u <= c_k. A sum broken by
/// the current minimum has its price raised (from the minimum's energy per bit, fourfold until
/// some minimum keeps the sum), a sum with slack and a positive price has it lowered (to 0
/// first); then secant steps meet the two lines until the minimum at their meeting lies on
/// both, or `steps` priced minima in all. Every bound is recomputed from a priced minimum
/// (`priced_at`), so the steps only choose prices and never affect validity. `plain`: the
/// relaxation's (energy, bits per pair), the minimum at prices 0 when `start` is all 0 and
/// there is one type (the plain and the priced relaxation then coincide). The dual stops
/// early once its bound reaches `prune_at` of the incumbent.
#[allow(clippy::too_many_arguments)]
fn dual<S>(
    channel: &Channel<'_>,
    sums: &[SumLimit],
    caps: &[f64],
    start: &[f64],
    plain: Option<(f64, &[f64])>,
    steps: usize,
    budget: &mut Budget<'_>,
    best: &mut Option<(f64, S)>,
    price: &mut impl FnMut(&[f64], &[f64], &mut Budget<'_>) -> Priced<S>,
) -> Dual {
    let (n, m) = (channel.n, channel.m);
    let mut prices = vec![0.0; n * m];
    let mut lambdas = start.to_vec();
    let mut solves = 0;
    let mut top = f64::NEG_INFINITY;
    let mut top_lambdas = lambdas.clone();
    let mut top_sent: Option<Vec<f64>> = None;
    let mut breaking: Option<Vec<f64>> = None;
    let mut top_coupled = false;
    let target = |best: &Option<(f64, S)>, budget: &Budget<'_>| {
        best.as_ref()
            .map_or(f64::INFINITY, |(e, _)| budget.prune_at(*e))
    };
    let plain = plain.filter(|_| m == 1 && start.iter().all(|&l| l == 0.0));
    // The current minimum: (value, bits per pair) at `lambdas`.
    let mut current: (f64, Vec<f64>) = match plain {
        Some((e, sent)) => (e, sent.to_vec()),
        None => {
            solves += 1;
            match priced_at(
                channel,
                sums,
                &lambdas,
                caps,
                &mut prices,
                budget,
                best,
                price,
            ) {
                Ok(at) => {
                    top = at.bound;
                    top_coupled = at.coupled;
                    top_sent = Some(at.sent.clone());
                    (at.value, at.sent)
                }
                Err(Dual::Stopped(_)) => return Dual::Stopped(top),
                Err(other) => return other,
            }
        }
    };
    if channel.violated(sums, &current.1).is_some() && (top_coupled || plain.is_some()) {
        breaking = Some(current.1.clone());
    }
    'rounds: for _ in 0..DUAL_ROUNDS {
        let mut moved = false;
        // Newest sum first: the one the split added has price 0.
        for k in (0..sums.len()).rev() {
            if solves >= steps || top >= target(best, budget) {
                break 'rounds;
            }
            let c = sums[k].cap;
            let u = channel.used(&sums[k], &current.1);
            if !(u > c || (u < c && lambdas[k] > 0.0)) {
                continue;
            }
            let mu0 = lambdas[k];
            // Lines (value at mu = 0 along k, bits in sum k): `a` breaks the sum, `b` keeps it.
            let line0 = (current.0 - mu0 * u, u);
            let (mut a, mut b) = if u > c {
                (Some(line0), None)
            } else {
                (None, Some(line0))
            };
            let mut mu = mu0;
            let mut last = f64::NAN;
            while solves < steps {
                mu = match (a, b) {
                    (Some(a), Some(b)) => ((b.0 - a.0) / (a.1 - b.1)).max(0.0),
                    (Some(a), None) if mu == 0.0 => {
                        (a.0 + 0.0).max(f64::MIN_POSITIVE) / a.1.max(f64::MIN_POSITIVE)
                    }
                    (Some(_), None) => mu * 4.0,
                    _ => 0.0,
                };
                if mu == last || !mu.is_finite() {
                    break;
                }
                last = mu;
                lambdas[k] = mu;
                solves += 1;
                let at = match priced_at(
                    channel,
                    sums,
                    &lambdas,
                    caps,
                    &mut prices,
                    budget,
                    best,
                    price,
                ) {
                    Ok(at) => at,
                    Err(Dual::Stopped(_)) => {
                        if budget.exhausted() {
                            return Dual::Stopped(top);
                        }
                        break 'rounds;
                    }
                    Err(other) => return other,
                };
                let u = channel.used(&sums[k], &at.sent);
                if at.coupled && channel.violated(sums, &at.sent).is_some() {
                    breaking = Some(at.sent.clone());
                }
                if at.bound > top {
                    (top, top_lambdas) = (at.bound, lambdas.clone());
                    top_sent = Some(at.sent.clone());
                    top_coupled = at.coupled;
                    moved = true;
                }
                let line = (at.value - mu * u, u);
                let on_both = a.is_some_and(|a| {
                    let on_a = a.0 + mu * a.1;
                    b.is_some() && at.value >= on_a - DUAL_SLACK * on_a.abs()
                });
                current = (at.value, at.sent);
                if on_both || top >= target(best, budget) {
                    break;
                }
                if u > c {
                    a = Some(line);
                } else {
                    b = Some(line);
                }
            }
            // Continue from the best prices found.
            if lambdas != top_lambdas {
                lambdas.clone_from(&top_lambdas);
                if let Some(sent) = &top_sent {
                    // The value at the best prices: its bound plus the charged limits.
                    let charged: f64 = sums.iter().zip(&lambdas).map(|(s, l)| l * s.cap).sum();
                    current = (top + charged, sent.clone());
                }
            }
        }
        if !moved {
            break;
        }
    }
    let branch = top_sent
        .filter(|sent| channel.violated(sums, sent).is_some())
        .filter(|_| top_coupled)
        .or(breaking);
    Dual::Bound(top, top_lambdas, branch)
}

/// Searches the plans within the shared channel, starting from a lower bound `floor_j` (J; 0
/// or less: none); `relax` solves a node's relaxation exactly
/// under per-pair caps (bits, `z * n + i`) and per-type caps on the total (bits, `n * m + z`),
/// and `price`, when given, the least energy plus priced sent bits under those caps and
/// per-pair prices (J/bit, `z * n + i`) for the nodes' duals.
pub(super) fn search<S: Clone, P>(
    channel: &Channel<'_>,
    floor_j: f64,
    budget: &mut Budget<'_>,
    mut relax: impl FnMut(&[f64], &mut Budget<'_>) -> Relaxed<S>,
    mut price: Option<P>,
) -> Searched<S>
where
    P: FnMut(&[f64], &[f64], &mut Budget<'_>) -> Priced<S>,
{
    let (n, m) = (channel.n, channel.m);
    let all = ((1u64 << n) - 1) as u32;
    let mut heap = BinaryHeap::new();
    let mut dive = Some(Node {
        bound_j: floor_j.max(0.0),
        id: 0,
        sums: vec![SumLimit {
            pairs: vec![all; m],
            cap: channel.limit_bits,
        }],
        lambdas: vec![0.0],
        inherited: None,
    });
    let mut next_id = 1u64;
    let mut best: Option<(f64, S)> = None;
    let mut unresolved = f64::INFINITY;
    let mut caps = Vec::new();
    let target = |best: &Option<(f64, S)>, budget: &Budget<'_>| {
        best.as_ref()
            .map_or(f64::INFINITY, |(e, _)| budget.prune_at(*e))
    };
    while let Some(node) = dive.take().or_else(|| heap.pop()) {
        if node.bound_j >= target(&best, budget) {
            continue;
        }
        channel.caps(&node.sums, &mut caps);
        let relaxed = match node.inherited {
            Some((parent_caps, e, sent, sol)) if parent_caps == caps => {
                Relaxed::Optimal(e, sent, sol)
            }
            _ => relax(&caps, budget),
        };
        let (energy, sent, sol) = match relaxed {
            Relaxed::Infeasible => continue,
            Relaxed::Stopped(found, bound_j) => {
                if let Some((e, sent, sol)) = found {
                    let fits = channel.violated(&node.sums, &sent).is_none();
                    if fits && best.as_ref().is_none_or(|(b, _)| e < *b) {
                        best = Some((e, sol));
                    }
                }
                let bound_j = bound_j.max(node.bound_j);
                if budget.exhausted() {
                    let open = heap.iter().map(|x| x.bound_j).fold(bound_j, f64::min);
                    let bound = open.min(unresolved);
                    let bound = best.as_ref().map_or(bound, |(e, _)| bound.min(*e));
                    return Searched::Stopped(best.map(|(_, s)| s), bound);
                }
                // Beyond the DP's tracking limit: the node stays open with its bound.
                unresolved = unresolved.min(bound_j);
                continue;
            }
            Relaxed::Optimal(e, sent, sol) => (e, sent, sol),
        };
        if energy >= target(&best, budget) {
            continue;
        }
        let Some(mut violated) = channel.violated(&node.sums, &sent) else {
            best = Some((energy, sol));
            continue;
        };
        if violated.2 < 2 {
            // The relaxation imposes every one-pair limit; one broken would be rounding at the
            // cap. The node stays open with its bound rather than being split without progress.
            unresolved = unresolved.min(energy);
            continue;
        }
        let mut bound_j = energy.max(node.bound_j);
        let mut lambdas = node.lambdas.clone();
        let mut branch_sent = None;
        if let Some(price) = price.as_mut() {
            let steps = if node.id == 0 {
                ROOT_DUAL_STEPS
            } else {
                NODE_DUAL_STEPS
            };
            let plain = Some((energy, sent.as_slice()));
            match dual(
                channel,
                &node.sums,
                &caps,
                &node.lambdas,
                plain,
                steps,
                budget,
                &mut best,
                price,
            ) {
                Dual::Infeasible => continue,
                Dual::Bound(b, at, branch) => {
                    bound_j = bound_j.max(b);
                    lambdas = at;
                    branch_sent = branch;
                }
                Dual::Stopped(b) => {
                    bound_j = bound_j.max(b);
                    if budget.exhausted() {
                        let open = heap.iter().map(|x| x.bound_j).fold(bound_j, f64::min);
                        let bound = open.min(unresolved);
                        let bound = best.as_ref().map_or(bound, |(e, _)| bound.min(*e));
                        return Searched::Stopped(best.map(|(_, s)| s), bound);
                    }
                    // Beyond the DP's tracking limit: the node is split on its relaxation.
                }
            }
            if bound_j >= target(&best, budget) {
                continue;
            }
        }
        // Split on a priced minimum that breaks a sum of two or more pairs when the dual found
        // one (the minimum the node's prices cannot yet exclude), else on the relaxation.
        let mut split_sent = &sent;
        if let Some(priced) = &branch_sent {
            if let Some(v) = channel.violated(&node.sums, priced).filter(|v| v.2 >= 2) {
                (violated, split_sent) = (v, priced);
            }
        }
        let (k, used, _) = violated;
        let [capped, others] = channel.split(&node.sums, k, used, split_sent);
        lambdas.push(0.0);
        let child = |sums, id, lambdas, inherited| Node {
            bound_j,
            id,
            sums,
            lambdas,
            inherited,
        };
        let first = child(capped, next_id, lambdas.clone(), None);
        let second = child(
            others,
            next_id + 1,
            lambdas,
            Some((caps.clone(), energy, sent, sol)),
        );
        next_id += 2;
        heap.push(second);
        if best.is_none() {
            dive = Some(first);
        } else {
            heap.push(first);
        }
    }
    if unresolved < target(&best, budget) {
        let bound = best
            .as_ref()
            .map_or(unresolved, |(e, _)| unresolved.min(*e));
        return Searched::Stopped(best.map(|(_, s)| s), bound);
    }
    match best {
        Some((_, s)) => Searched::Optimal(s),
        None => Searched::Infeasible,
    }
}
