//! Hang states: the partitions of a set into trees under one parent, as an attach state (the
//! part with the set's lowest bit) plus the hang state of the rest; and the answers, the hang
//! states of the base that cover every sensor.

use super::{
    BySent, HangEntry, Range, Run, SubsetDp, EMPTY, MAX_RELAX_TRACKED, NONE, NO_BIT, SINGLE,
};
use crate::dp::front::{insert, insert_sent};

impl SubsetDp {
    /// Builds the hang state of `set` under UAV `p` (the base's are `build_base_hang`'s), which
    /// the caller has checked can take the least inflow of the set's sensors. With
    /// `multi_only` (an untracked parent) only partitions into two or more parts: its one-part
    /// states are its attach states, read directly where needed.
    pub(super) fn build_hang(
        &mut self,
        run: &Run<'_>,
        set: u32,
        p: usize,
        multi_only: bool,
        fronts: &mut [Vec<HangEntry>; 3],
    ) {
        let (costs, t) = (run.costs, run.t);
        debug_assert!(p < costs.n, "the base's hang states are build_base_hang's");
        let full = run.full;
        let untracked = self.uav_bit[p] == NO_BIT;
        let sensor = t.own[p] > 0.0;
        // The caller has checked that the parent can take the least inflow of the set's
        // sensors (`build_sets`).
        let intake = self.intake[p];
        let least = &self.bounds.least_in;
        let k = (set & run.sensor_bits).count_ones() as usize;
        // The parent's completion: its own data (if a sensor) plus a per-packet cost of its
        // inflow, by class after the new child; and the sensors outside the set and the parent.
        let b = &self.bounds;
        let (per_one, per_many) = (
            b.arrive[p],
            costs.per_packet.receive_j + costs.per_packet.process_j + t.gamma * b.reach[p],
        );
        let pbit = if untracked {
            0
        } else {
            1u32 << self.uav_bit[p]
        };
        let fixed = b.own_agg_lb[p] + self.rest(set | pbit);
        // When even two parts are too much, only the set as one part (the first submask).
        let one_part = intake.refuses(least.several[k]);
        let low = set & set.wrapping_neg();
        let others = set ^ low;
        fronts.iter_mut().for_each(Vec::clear);
        // The parts with the set's lowest bit that have an attach state under p, when they
        // are fewer than the submasks: the same parts in the same (decreasing) order.
        let parts = &self.attach_sets[p * MAX_RELAX_TRACKED + low.trailing_zeros() as usize];
        let sparse = !one_part && parts.len() < 1usize << others.count_ones();
        // A subset of the set is no larger than it as a number.
        let mut next = if sparse {
            parts.partition_point(|&a| a <= set)
        } else {
            0
        };
        let mut sub = others;
        loop {
            let part = if sparse {
                match parts[..next].iter().rposition(|&a| a & !set == 0) {
                    Some(i) => {
                        next = i;
                        parts[i]
                    }
                    None => break,
                }
            } else {
                low | sub
            };
            let rest = set ^ part;
            let a_slot = self.attach_slot[p * full + part as usize];
            if a_slot != NONE && !(multi_only && rest == 0) {
                let a_range = self.ranges[a_slot as usize];
                // The rest: its hang entries, and for an untracked parent its attach entries as
                // one-part states.
                let h_slot = self.hang_slot[p * full + rest as usize];
                let single = if untracked && rest != 0 {
                    self.attach_slot[p * full + rest as usize]
                } else {
                    NONE
                };
                // The rest's parts send at least their least inflow.
                let rest_k = (rest & run.sensor_bits).count_ones() as usize;
                let rest_least = self.bounds.least_in.any[rest_k];
                // Attach entries come by increasing outflow.
                for a in a_range.indices() {
                    let ae = self.attach[a as usize];
                    if intake.refuses(ae.out + rest_least) {
                        break; // every later entry sends more
                    }
                    // Returns false when the parent refuses the inflow.
                    let mut push =
                        |cost: f64, inflow: f64, sent: f64, prev_class: u8, prev: u32| {
                            let cost = ae.cost + cost;
                            let inflow = ae.out + inflow;
                            if intake.refuses(inflow) {
                                return false;
                            }
                            let sent = ae.sent + sent;
                            if sent > run.total_packets {
                                return true;
                            }
                            let class = if sensor {
                                0
                            } else if prev_class == 0 {
                                1
                            } else {
                                2
                            };
                            let per = if class == 1 { per_one } else { per_many };
                            if cost + inflow * per + fixed <= run.thr {
                                let entry = HangEntry {
                                    cost,
                                    inflow,
                                    sent,
                                    class,
                                    attach: a,
                                    prev,
                                };
                                let front = &mut fronts[usize::from(class)];
                                if run.by_sent {
                                    insert_sent(front, entry);
                                } else {
                                    insert(front, entry);
                                }
                            }
                            true
                        };
                    if h_slot != NONE {
                        // A sensor's hang entries are one class, by increasing inflow: the
                        // first refused ends them.
                        for h in self.ranges[h_slot as usize].indices() {
                            let he = self.hang[h as usize];
                            if !push(he.cost, he.inflow, he.sent, he.class, h) && sensor {
                                break;
                            }
                        }
                    }
                    if single != NONE {
                        for s in self.ranges[single as usize].indices() {
                            let se = self.attach[s as usize];
                            if !push(se.cost, se.out, se.sent, 1, SINGLE | s) {
                                break; // attach entries come by increasing outflow
                            }
                        }
                    }
                }
            }
            if sparse {
                continue;
            }
            if sub == 0 || one_part {
                break;
            }
            sub = (sub - 1) & others;
        }
        if fronts.iter().any(|f| !f.is_empty()) {
            self.store_hang(run, set, p, fronts);
        }
    }

    /// Builds the hang state of `set` under the base: the cheapest split into the part with
    /// the set's lowest bit (its cheapest attach entry) and the rest (its hang entry), a
    /// min-plus product over the dense per-set values.
    pub(super) fn build_base_hang(&mut self, run: &Run<'_>, set: u32) {
        if run.by_sent {
            self.build_base_hang_by_sent(run, set);
            return;
        }
        let low = set & set.wrapping_neg();
        let others = set ^ low;
        let (attach, hang) = (&self.base_attach, &self.base_hang);
        let mut best = f64::INFINITY;
        let mut best_sub = 0;
        let parts = &self.base_attach_sets[low.trailing_zeros() as usize];
        if parts.len() < 1usize << others.count_ones() {
            // The parts that have an attach state, in decreasing order as below: only they
            // can give a finite cost.
            // A subset of the set is no larger than it as a number.
            let end = parts.partition_point(|&a| a <= set);
            for &part in parts[..end].iter().rev() {
                if part & !set != 0 {
                    continue;
                }
                let cost = attach[part as usize].0 + hang[(set ^ part) as usize].0;
                if cost < best {
                    best = cost;
                    best_sub = part ^ low;
                }
            }
        } else {
            let mut sub = others;
            loop {
                // Submasks in decreasing order; the first of equal costs is kept.
                let cost = attach[(low | sub) as usize].0 + hang[(others & !sub) as usize].0;
                if cost < best {
                    best = cost;
                    best_sub = sub;
                }
                if sub == 0 {
                    break;
                }
                sub = (sub - 1) & others;
            }
        }
        if best == f64::INFINITY || best + self.rest(set) > run.thr {
            return;
        }
        let (a, h) = (
            attach[(low | best_sub) as usize].1,
            hang[(others & !best_sub) as usize].1,
        );
        let entry = HangEntry {
            cost: best,
            inflow: 0.0,
            sent: self.attach[a as usize].sent + self.hang[h as usize].sent,
            class: 0,
            attach: a,
            prev: h,
        };
        let start = self.hang.len() as u32;
        self.hang.push(entry);
        if set & run.sensor_bits == run.sensor_bits {
            // A complete forest: nothing can be added to it (a tree without a sensor has no
            // leaf), so it is an answer, not a state.
            if self.best.is_none_or(|(b, _)| best < b) {
                self.best = Some((best, start));
            }
        } else {
            self.base_hang[set as usize] = (best, start);
        }
    }

    /// The hang state of `set` under the base under a total cap on the sent packets: the front
    /// of (cost, sent packets) over the splits into the part with the set's lowest bit (its
    /// attach front) and the rest (its hang front), entries above the cap dropped (the sent
    /// packets only grow as parts join). At the set of every sensor the cheapest entry is the
    /// answer.
    fn build_base_hang_by_sent(&mut self, run: &Run<'_>, set: u32) {
        let low = set & set.wrapping_neg();
        let others = set ^ low;
        let rest_bound = self.rest(set);
        let mut front = std::mem::take(&mut self.sent_hang);
        front.clear();
        let mut sub = others;
        loop {
            let part = self.base_attach_front[(low | sub) as usize];
            let rest = self.base_hang_front[(others & !sub) as usize];
            for a in part.indices() {
                let ae = self.attach[a as usize];
                for h in rest.indices() {
                    let he = self.hang[h as usize];
                    let (cost, sent) = (ae.cost + he.cost, ae.sent + he.sent);
                    if sent > run.total_packets || cost + rest_bound > run.thr {
                        continue;
                    }
                    let entry = HangEntry {
                        cost,
                        inflow: 0.0,
                        sent,
                        class: 0,
                        attach: a,
                        prev: h,
                    };
                    insert(&mut front, BySent(entry));
                }
            }
            if sub == 0 {
                break;
            }
            sub = (sub - 1) & others;
        }
        if !front.is_empty() {
            let start = self.hang.len() as u32;
            self.hang.extend(front.iter().map(|b| b.0));
            if set & run.sensor_bits == run.sensor_bits {
                // A complete forest (see `build_base_hang`): the front's last entry, the most
                // packets and the least cost, is the answer.
                let last = start + front.len() as u32 - 1;
                self.answers.extend(start..=last);
                let cost = self.hang[last as usize].cost;
                if self.best.is_none_or(|(b, _)| cost < b) {
                    self.best = Some((cost, last));
                }
            } else {
                self.base_hang_front[set as usize] = Range {
                    start,
                    len: front.len() as u32,
                };
            }
        }
        self.sent_hang = front;
    }

    /// Stores the fronts of each class as the hang state of (p, set).
    fn store_hang(&mut self, run: &Run<'_>, set: u32, p: usize, fronts: &[Vec<HangEntry>; 3]) {
        let start = self.hang.len() as u32;
        for f in fronts {
            self.hang.extend_from_slice(f);
        }
        let len = self.hang.len() as u32 - start;
        let k = p * run.full + set as usize;
        self.hang_slot[k] = self.ranges.len() as u32;
        self.touched_hang.push(k as u32);
        self.ranges.push(Range { start, len });
        debug_assert!(start != EMPTY);
    }
}
