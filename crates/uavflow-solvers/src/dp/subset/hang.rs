//! Hang states: the partitions of a set into trees under one parent, as an attach state (the
//! part with the set's lowest bit) plus the hang state of the rest; and the answers, the hang
//! states of the base that cover every sensor.

use super::{has, mark, units_of};
use super::{
    BySent, HangEntry, Range, Run, SubsetDp, EMPTY, MAX_RELAX_TRACKED, NONE, NO_BIT, SINGLE,
};
use crate::budget::Budget;
use crate::dp::front::{insert, insert_sent};

impl SubsetDp {
    /// Builds the hang state of `set` under UAV `p` (the base's are `base_hang_of`'s), which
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
        debug_assert!(p < costs.n, "the base's hang states are base_hang_of's");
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
        // Work for the budget: the parts scanned (or the submasks visited).
        self.steps += if sparse {
            next as u64
        } else if one_part {
            1
        } else {
            1 << others.count_ones()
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
            // The rest: its hang entries, and for an untracked parent its attach entries as
            // one-part states; looked up first (most rests have neither), in the bitmaps.
            let (rest_k, part_k) = (p * full + rest as usize, p * full + part as usize);
            let h_slot = if has(&self.hang_bits, rest_k) {
                self.hang_slot[rest_k]
            } else {
                NONE
            };
            let single = if untracked && rest != 0 && has(&self.attach_bits, rest_k) {
                self.attach_slot[rest_k]
            } else {
                NONE
            };
            if (h_slot != NONE || single != NONE)
                && !(multi_only && rest == 0)
                && has(&self.attach_bits, part_k)
            {
                let a_range = self.ranges[self.attach_slot[part_k] as usize];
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

    /// Finds the run's answer without a total cap on the sent packets: the cheapest split of a
    /// set holding every sensor into trees under the base, over the base's hang states, each
    /// the cheapest split of its set into the part with the set's lowest bit (its cheapest
    /// attach entry) and the rest (its hang state). Those states are built on first use, from
    /// the complete sets down (`base_hang_of`), so only the rests that some split of a complete
    /// set reaches are built; in increasing order of the complete sets, the first of equal
    /// costs is kept. False when the budget ran out (the run's answer is then unknown).
    pub(super) fn build_base_answers(&mut self, run: &Run<'_>, budget: &mut Budget<'_>) -> bool {
        let extra = (run.full as u32 - 1) & !run.sensor_bits;
        let mut sub = 0u32;
        self.out_of_budget = false;
        loop {
            let set = run.sensor_bits | sub;
            let cost = self.base_hang_of(run, set, budget);
            if self.out_of_budget {
                return false;
            }
            if cost < f64::INFINITY && self.best.is_none_or(|(b, _)| cost < b) {
                self.best = Some((cost, self.base_hang[set as usize].1));
            }
            if sub == extra {
                return true;
            }
            sub = (sub.wrapping_sub(extra)) & extra; // the next submask in increasing order
        }
    }

    /// The base's hang state of `set`: its cost (infinite when there is none, or when even the
    /// sensors outside the set would take it past the threshold) and its entry, built from the
    /// dense per-set values on first use (NaN marks a state not built yet). A min-plus product:
    /// the parts with the set's lowest bit either from every submask or, when they are fewer,
    /// from the list of sets with that bit that have an attach state, in decreasing order; a
    /// part is skipped when its cost plus the least the rest's sensors spend is no better than
    /// the best split so far, since the first of equal costs is kept. Once the budget has run
    /// out (`out_of_budget`) every state reads as infinite and the run is abandoned.
    fn base_hang_of(&mut self, run: &Run<'_>, set: u32, budget: &mut Budget<'_>) -> f64 {
        let known = self.base_hang[set as usize].0;
        if !known.is_nan() {
            return known;
        }
        if self.out_of_budget {
            return f64::INFINITY;
        }
        let all = run.full as u32 - 1;
        let low = set & set.wrapping_neg();
        let others = set ^ low;
        let l = low.trailing_zeros() as usize;
        let mut best = f64::INFINITY;
        let mut best_part = 0;
        let sparse = self.base_attach_sets[l].len() < 1usize << others.count_ones();
        // A subset of the set is no larger than it as a number.
        let end = if sparse {
            self.base_attach_sets[l].partition_point(|&a| a <= set)
        } else {
            0
        };
        // This state's own steps (the states below count theirs): the list scanned or the
        // submasks visited, and the rests looked up.
        let mut own: u64 = if sparse {
            end as u64
        } else {
            1 << others.count_ones()
        };
        let mut try_part = |dp: &mut Self, part: u32| {
            let attach = dp.base_attach[part as usize].0;
            let rest = set ^ part;
            // The rest's sensors spend at least what the sensors outside its complement do.
            if attach == f64::INFINITY || attach + dp.rest(all & !rest) >= best {
                return;
            }
            own += 1;
            let cost = attach + dp.base_hang_of(run, rest, budget);
            if cost < best {
                best = cost;
                best_part = part;
            }
        };
        if sparse {
            for i in (0..end).rev() {
                let part = self.base_attach_sets[l][i];
                if part & !set == 0 {
                    try_part(self, part);
                }
            }
        } else {
            let mut sub = others;
            loop {
                try_part(self, low | sub); // submasks in decreasing order
                if sub == 0 {
                    break;
                }
                sub = (sub - 1) & others;
            }
        }
        self.steps += own;
        if budget.tick_many(units_of(own)) {
            self.out_of_budget = true;
        }
        if best == f64::INFINITY || best + self.rest(set) > run.thr {
            self.base_hang[set as usize] = (f64::INFINITY, NONE);
            return f64::INFINITY;
        }
        let (a, h) = (
            self.base_attach[best_part as usize].1,
            self.base_hang[(set ^ best_part) as usize].1,
        );
        let entry = HangEntry {
            cost: best,
            inflow: 0.0,
            sent: self.attach[a as usize].sent + self.hang[h as usize].sent,
            class: 0,
            attach: a,
            prev: h,
        };
        self.base_hang[set as usize] = (best, self.hang.len() as u32);
        self.hang.push(entry);
        best
    }

    /// The hang state of `set` under the base under a total cap on the sent packets: the front
    /// of (cost, sent packets) over the splits into the part with the set's lowest bit (its
    /// attach front) and the rest (its hang front), entries above the cap dropped (the sent
    /// packets only grow as parts join). At the set of every sensor the cheapest entry is the
    /// answer.
    pub(super) fn build_base_hang_by_sent(&mut self, run: &Run<'_>, set: u32) {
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
                // A complete forest (see `build_base_answers`): the front's last entry, the most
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
        mark(&mut self.hang_bits, k);
        self.touched_hang.push(k as u32);
        self.ranges.push(Range { start, len });
        if self.uav_bit[p] != NO_BIT {
            // A tracked parent is outside the set: the root of a tree on the set with its bit.
            let bit = 1u32 << self.uav_bit[p];
            self.root_ready[(set | bit) as usize] |= bit;
        }
        debug_assert!(start != EMPTY);
    }
}
