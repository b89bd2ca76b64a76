//! Per set of one level: the relay closure (an untracked UAV with a single child relays a tree
//! on the same set, so those trees depend on each other and are found by rounds of relaxation)
//! and then the attach states of the set under every parent.

use super::{
    mark, AttachEntry, BySent, Range, Run, SubsetDp, TreeEntry, MAX_RELAX_TRACKED, NONE, NO_BIT,
    SINGLE,
};
use crate::dp::front::{insert, insert_sent, pareto, Point};

/// A candidate tree of an untracked root: an existing entry, or a relay of a source entry.
#[derive(Debug, Clone, Copy)]
struct RelayCand {
    entry: TreeEntry,
    /// Tree index of the existing entry, or of the relayed source.
    tree: u32,
    /// Root of the relayed source (unused for an existing entry).
    src_root: u8,
    /// Energy of the source with its transmission to the relay, J (the attach entry's cost).
    source_cost: f64,
    existing: bool,
}

impl Point for RelayCand {
    fn cost(&self) -> f64 {
        self.entry.cost
    }
    fn flow(&self) -> f64 {
        self.entry.out
    }
    fn extra(&self) -> f64 {
        self.entry.local
    }
    fn sent(&self) -> f64 {
        self.entry.sent
    }
    fn rank(&self) -> u32 {
        u32::from(!self.existing)
    }
}

/// Scratch space of the closure, reused across sets.
#[derive(Debug, Default)]
pub(super) struct Scratch {
    /// `(root, tree index)` of every tree on the current set, by increasing outflow (then
    /// root and index), so that a parent's attach states stop at the first tree it cannot
    /// take in.
    entries: Vec<(u8, u32)>,
    /// Per untracked UAV (by position in `untracked`): its current front and what is new in it.
    front: Vec<Vec<u32>>,
    next_fresh: Vec<Vec<u32>>,
    cands: Vec<RelayCand>,
    sources: Vec<(u8, u32)>,
}

impl SubsetDp {
    /// Fills `closure.entries` with every tree on `set`: those of `set_trees`, with the
    /// untracked roots' fronts extended by relays (chains of up to one relay per untracked UAV).
    pub(super) fn close(&mut self, run: &Run<'_>, set: u32, s: &mut Scratch) {
        let (costs, caps) = (run.costs, run.caps);
        let w_count = self.untracked.len();
        s.front.resize_with(w_count, Vec::new);
        s.next_fresh.resize_with(w_count, Vec::new);
        for wi in 0..w_count {
            s.front[wi].clear();
        }
        s.entries.clear();
        // Tracked roots are final; an untracked root's several-children trees seed its front.
        // Round 0's sources are all of them.
        let mut sources = std::mem::take(&mut s.sources);
        sources.clear();
        for &(owner, range) in &self.set_trees {
            let wi = self.untracked_pos[usize::from(owner)];
            for ti in range.indices() {
                sources.push((owner, ti));
                if wi == NO_BIT {
                    s.entries.push((owner, ti));
                } else {
                    s.front[usize::from(wi)].push(ti);
                }
            }
        }
        let rest = self.rest(set);
        // Every tree on the set sends at least the least inflow of its sensors: an untracked
        // UAV whose caps cannot relay that much relays nothing here.
        let k = (set & run.sensor_bits).count_ones() as usize;
        let least = self.bounds.least_in.any[k];
        let relays = |wi: usize| self.relay_max[wi] >= least;
        if !(0..w_count).any(relays) {
            sources.clear();
        }
        for _round in 0..w_count {
            if sources.is_empty() {
                break;
            }
            for wi in 0..w_count {
                s.next_fresh[wi].clear();
            }
            for wi in 0..w_count {
                if !relays(wi) {
                    continue;
                }
                let w = usize::from(self.untracked[wi]);
                let (lcap, ecap) = (caps.load_bits[w], caps.energy_j[w]);
                let (weight, price) = (caps.energy_weight[w], caps.load_price[w]);
                let reach = self.bounds.reach[w];
                s.cands.clear();
                for &ti in &s.front[wi] {
                    s.cands.push(RelayCand {
                        entry: self.trees[ti as usize],
                        tree: ti,
                        src_root: 0,
                        source_cost: 0.0,
                        existing: true,
                    });
                }
                for &(r, ti) in &sources {
                    let r = usize::from(r);
                    if r == w {
                        continue;
                    }
                    let e = self.trees[ti as usize];
                    let send = costs.tx(r, w) * e.out;
                    let source_cost = e.cost + caps.energy_weight[r] * send;
                    let x = e.out;
                    let sent_packets = e.sent + x;
                    // A relay: senses nothing, receives x and sends x.
                    let local = costs.per_packet.local_j(0.0, x, false);
                    let load = costs.per_packet.load_bits(x, x);
                    let cost = source_cost
                        + weight * local
                        + price * load
                        + caps.sent_price[w] * x * costs.per_packet.packet_bits;
                    if e.local + send > caps.energy_j[r]
                        || load > lcap
                        || x * costs.per_packet.packet_bits > caps.sent_bits[w]
                        || sent_packets > run.total_packets
                        || local > ecap
                        || cost + x * reach + rest > run.thr
                    {
                        continue;
                    }
                    s.cands.push(RelayCand {
                        entry: TreeEntry {
                            cost,
                            out: x,
                            local,
                            sent: sent_packets,
                            from: NONE,
                        },
                        tree: ti,
                        src_root: r as u8,
                        source_cost,
                        existing: false,
                    });
                }
                let kept = pareto(&mut s.cands, ecap.is_finite(), run.by_sent);
                s.front[wi].clear();
                for c in &s.cands[..kept] {
                    if c.existing {
                        s.front[wi].push(c.tree);
                        continue;
                    }
                    let a = self.attach.len() as u32;
                    self.attach.push(AttachEntry {
                        cost: c.source_cost,
                        out: c.entry.out,
                        sent: self.trees[c.tree as usize].sent,
                        tree: c.tree,
                        root: c.src_root,
                    });
                    let ti = self.trees.len() as u32;
                    self.trees.push(TreeEntry {
                        from: SINGLE | a,
                        ..c.entry
                    });
                    s.front[wi].push(ti);
                    s.next_fresh[wi].push(ti);
                }
            }
            sources.clear();
            for wi in 0..w_count {
                for &ti in &s.next_fresh[wi] {
                    sources.push((self.untracked[wi], ti));
                }
            }
        }
        for wi in 0..w_count {
            for &ti in &s.front[wi] {
                s.entries.push((self.untracked[wi], ti));
            }
        }
        let trees = &self.trees;
        s.entries.sort_unstable_by(|a, b| {
            trees[a.1 as usize]
                .out
                .total_cmp(&trees[b.1 as usize].out)
                .then(a.cmp(b))
        });
        s.sources = sources;
    }

    /// The attach state of `set` under the base: its states all have inflow 0, so only the
    /// cheapest tree with its transmission counts (`base_attach`, read by `base_hang_of`).
    fn attach_base(&mut self, run: &Run<'_>, set: u32, s: &Scratch) {
        if run.by_sent {
            self.attach_base_by_sent(run, set, s);
            return;
        }
        let (costs, caps) = (run.costs, run.caps);
        let n = costs.n;
        let fixed = self.rest(set);
        let mut best: Option<AttachEntry> = None;
        for &(u, ti) in &s.entries {
            let u = usize::from(u);
            let e = self.trees[ti as usize];
            let send = costs.tx(u, n) * e.out;
            let cost = e.cost + caps.energy_weight[u] * send;
            if best.is_some_and(|b| cost >= b.cost)
                || e.local + send > caps.energy_j[u]
                || cost + fixed > run.thr
            {
                continue;
            }
            best = Some(AttachEntry {
                cost,
                out: e.out,
                sent: e.sent,
                tree: ti,
                root: u as u8,
            });
        }
        if let Some(b) = best {
            self.base_attach[set as usize] = (b.cost, self.attach.len() as u32);
            self.base_attach_sets[set.trailing_zeros() as usize].push(set);
            self.attach.push(b);
        }
    }

    /// The attach state of `set` under the base under a total cap on the sent packets: every
    /// inflow there is 0, so the front of (cost, sent packets) over its trees
    /// (`base_attach_front`, read by `build_base_hang_by_sent`).
    fn attach_base_by_sent(&mut self, run: &Run<'_>, set: u32, s: &Scratch) {
        let (costs, caps) = (run.costs, run.caps);
        let n = costs.n;
        let fixed = self.rest(set);
        let mut front = std::mem::take(&mut self.sent_attach);
        front.clear();
        for &(u, ti) in &s.entries {
            let u = usize::from(u);
            let e = self.trees[ti as usize];
            let send = costs.tx(u, n) * e.out;
            let cost = e.cost + caps.energy_weight[u] * send;
            if e.local + send > caps.energy_j[u] || cost + fixed > run.thr {
                continue;
            }
            let entry = AttachEntry {
                cost,
                out: e.out,
                sent: e.sent,
                tree: ti,
                root: u as u8,
            };
            insert(&mut front, BySent(entry));
        }
        if !front.is_empty() {
            let start = self.attach.len() as u32;
            self.attach.extend(front.iter().map(|b| b.0));
            self.base_attach_front[set as usize] = Range {
                start,
                len: front.len() as u32,
            };
        }
        self.sent_attach = front;
    }

    /// The attach states of `set` under every parent, from `closure.entries`.
    pub(super) fn attach_set(&mut self, run: &Run<'_>, set: u32, s: &Scratch) {
        let (costs, caps) = (run.costs, run.caps);
        let n = costs.n;
        self.attach_base(run, set, s);
        // The trees come by increasing outflow: a parent that cannot take the first takes none.
        let Some(least) = s
            .entries
            .first()
            .map(|&(_, ti)| self.trees[ti as usize].out)
        else {
            return;
        };
        for p in 0..n {
            let bit = self.uav_bit[p];
            if (bit != NO_BIT && set >> bit & 1 == 1) || self.intake[p].refuses(least) {
                continue;
            }
            // What the parent still spends on this flow and on its own data, and the rest.
            let pbit = if bit == NO_BIT { 0 } else { 1u32 << bit };
            let per_packet = self.bounds.arrive[p];
            let fixed = self.bounds.own_agg_lb[p] + self.rest(set | pbit);
            let intake = self.intake[p];
            // Trees come by increasing outflow, so the front (increasing outflow, decreasing
            // cost) is built as they come: a tree costing at least the last kept one is beaten
            // by it, one with the same outflow and a lower cost replaces it.
            let start = self.attach.len();
            let mut last_cost = f64::INFINITY;
            // Under a total cap on the sent packets the front has three coordinates, built by
            // insertion (by increasing outflow too, as the loops over it expect).
            self.attach_front.clear();
            for &(u, ti) in &s.entries {
                let u = usize::from(u);
                if u == p {
                    continue;
                }
                let e = self.trees[ti as usize];
                if intake.refuses(e.out) {
                    // Every later tree sends at least as much.
                    break;
                }
                let send = costs.tx(u, p) * e.out;
                let cost = e.cost + caps.energy_weight[u] * send;
                if (cost >= last_cost && !run.by_sent)
                    || e.local + send > caps.energy_j[u]
                    || cost + e.out * per_packet + fixed > run.thr
                {
                    continue;
                }
                let entry = AttachEntry {
                    cost,
                    out: e.out,
                    sent: e.sent,
                    tree: ti,
                    root: u as u8,
                };
                if run.by_sent {
                    insert_sent(&mut self.attach_front, entry);
                    continue;
                }
                if self.attach.len() > start && self.attach[self.attach.len() - 1].out == e.out {
                    self.attach.pop();
                }
                last_cost = cost;
                self.attach.push(entry);
            }
            self.attach.extend_from_slice(&self.attach_front);
            let kept = self.attach.len() - start;
            if kept == 0 {
                continue;
            }
            let k = p * run.full + set as usize;
            self.attach_slot[k] = self.ranges.len() as u32;
            mark(&mut self.attach_bits, k);
            self.touched_attach.push(k as u32);
            let low = set.trailing_zeros() as usize;
            self.attach_sets[p * MAX_RELAX_TRACKED + low].push(set);
            self.attach_ready[low] |= 1 << p;
            self.ranges.push(Range {
                start: start as u32,
                len: kept as u32,
            });
        }
    }
}
