//! Memo of one type's exact unpriced solves: the optimum within caps c, using l <= c, is the
//! optimum within every caps c' with l <= c' <= c, and a lower bound of the optimum within
//! every c' <= c (tighter caps cost at least as much); "nothing below T within c" holds for
//! every c' <= c and T' <= T. The coupled search asks for many such nested caps.

use std::collections::VecDeque;

use super::single::TypeSolution;
use super::split::fits;

/// One remembered solve: the caps (load bit, energy J per UAV) and what it found.
#[derive(Debug)]
struct Entry {
    /// Which caps lie below the reference (bit i: load of UAV i, bit 32 + i: its energy).
    tight: u64,
    /// Which UAVs carry a floor (bit i).
    floored: u32,
    load: Vec<f64>,
    energy: Vec<f64>,
    /// Bits the load had to exceed per UAV.
    floor: Vec<f64>,
    /// Index of the optimal forest in the search's pool, or `None` when nothing was below
    /// `threshold`.
    found: Option<usize>,
    threshold: f64,
}

/// What the memo knows of a solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Recall {
    /// The optimum within the caps is this pooled forest.
    Optimum(usize),
    /// No forest within the caps costs less than the threshold.
    NoneBelow,
    /// Not known.
    Unknown,
}

/// Remembered solves of one type, newest last, at most [`CAPACITY`].
#[derive(Debug, Default)]
pub(super) struct Memo {
    entries: VecDeque<Entry>,
    /// The type's caps before any split (load bit, energy J per UAV): an entry tight where a
    /// query is not (below the reference where the query is at or above it) cannot hold it,
    /// which a mask test says before any comparison of values.
    reference: (Vec<f64>, Vec<f64>),
}

/// Most entries kept per type (a scan costs about 2n comparisons per entry).
const CAPACITY: usize = 4096;

fn within(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y)
}

impl Memo {
    /// An empty memo whose caps are compared with the reference (`load`, `energy`) first.
    pub fn new(load: &[f64], energy: &[f64]) -> Memo {
        Memo {
            entries: VecDeque::new(),
            reference: (load.to_vec(), energy.to_vec()),
        }
    }

    /// Bytes the entries hold (at most [`CAPACITY`] of them).
    pub fn bytes(&self) -> usize {
        // Every entry holds three vectors of one value per UAV.
        let n = self.reference.0.len();
        self.entries.len() * (size_of::<Entry>() + 3 * n * size_of::<f64>())
    }

    /// The tight and floored masks of caps (`load`, `energy`) and `floor`.
    fn masks(&self, load: &[f64], energy: &[f64], floor: &[f64]) -> (u64, u32) {
        let (rl, re) = (&self.reference.0, &self.reference.1);
        let mut tight = 0u64;
        let mut floored = 0u32;
        for i in 0..load.len() {
            if rl.get(i).is_some_and(|&r| load[i] < r) {
                tight |= 1 << i;
            }
            if re.get(i).is_some_and(|&r| energy[i] < r) {
                tight |= 1 << (32 + i);
            }
            if floor[i] > f64::NEG_INFINITY {
                floored |= 1 << i;
            }
        }
        (tight, floored)
    }

    /// What is known of the solve within caps (`load`, `energy`) and above `floor` below
    /// `threshold`; `pool` holds the forests the entries refer to.
    pub fn recall(
        &self,
        (load, energy, floor): (&[f64], &[f64], &[f64]),
        threshold: f64,
        pool: &[TypeSolution],
    ) -> Recall {
        let (tight, floored) = self.masks(load, energy, floor);
        for e in self.entries.iter().rev() {
            if e.tight & !tight != 0 || e.floored & !floored != 0 {
                continue;
            }
            if !(within(load, &e.load) && within(energy, &e.energy) && within(&e.floor, floor)) {
                continue;
            }
            match e.found {
                None if threshold <= e.threshold => return Recall::NoneBelow,
                None => {}
                Some(k) => {
                    let s = &pool[k];
                    if fits(s, load, energy, floor) {
                        return if s.energy_j < threshold {
                            Recall::Optimum(k)
                        } else {
                            Recall::NoneBelow
                        };
                    }
                    // It does not fit the tighter caps, but their optimum costs at least as much.
                    if s.energy_j >= threshold {
                        return Recall::NoneBelow;
                    }
                }
            }
        }
        Recall::Unknown
    }

    /// Remembers a solve within (`load`, `energy`) and above `floor` below `threshold` that
    /// found pooled forest `found` (or nothing).
    pub fn remember(
        &mut self,
        (load, energy, floor): (&[f64], &[f64], &[f64]),
        threshold: f64,
        found: Option<usize>,
    ) {
        if self.entries.len() >= CAPACITY {
            self.entries.pop_front();
        }
        let (tight, floored) = self.masks(load, energy, floor);
        self.entries.push_back(Entry {
            tight,
            floored,
            load: load.to_vec(),
            energy: energy.to_vec(),
            floor: floor.to_vec(),
            found,
            threshold,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No floor on the one UAV.
    const NONE: [f64; 1] = [f64::NEG_INFINITY];

    fn forest(load: f64, energy_j: f64) -> TypeSolution {
        TypeSolution {
            energy_j,
            value: energy_j,
            parent: vec![0],
            load_bits: vec![load],
            uav_energy_j: vec![energy_j],
            sent_bits: vec![0.0; 1],
        }
    }

    #[test]
    fn an_optimum_holds_between_its_use_and_its_caps() {
        let pool = [forest(4.0, 1.0)];
        let mut memo = Memo::default();
        memo.remember((&[10.0], &[5.0], &NONE), f64::INFINITY, Some(0));
        // Caps 6 >= use 4 and <= 10: the same forest, also under a lower threshold above 1.
        assert_eq!(
            memo.recall((&[6.0], &[5.0], &NONE), 2.0, &pool),
            Recall::Optimum(0)
        );
        // Below its energy: nothing cheaper than the threshold.
        assert_eq!(
            memo.recall((&[6.0], &[5.0], &NONE), 1.0, &pool),
            Recall::NoneBelow
        );
        // Caps 3 < use 4, or looser than the solve's: not known.
        assert_eq!(
            memo.recall((&[3.0], &[5.0], &NONE), 2.0, &pool),
            Recall::Unknown
        );
        // But within caps 3 nothing costs less than the optimum within 10: nothing below 1.
        assert_eq!(
            memo.recall((&[3.0], &[5.0], &NONE), 1.0, &pool),
            Recall::NoneBelow
        );
        assert_eq!(
            memo.recall((&[11.0], &[5.0], &NONE), 2.0, &pool),
            Recall::Unknown
        );
    }

    #[test]
    fn nothing_below_holds_for_tighter_caps_and_lower_thresholds() {
        let mut memo = Memo::default();
        memo.remember((&[10.0], &[5.0], &NONE), 3.0, None);
        assert_eq!(
            memo.recall((&[8.0], &[5.0], &NONE), 2.5, &[]),
            Recall::NoneBelow
        );
        assert_eq!(
            memo.recall((&[8.0], &[5.0], &NONE), 3.5, &[]),
            Recall::Unknown
        );
        assert_eq!(
            memo.recall((&[12.0], &[5.0], &NONE), 2.5, &[]),
            Recall::Unknown
        );
    }

    #[test]
    fn the_mask_test_keeps_every_answer() {
        // Reference caps 10 bit, 5 J. A solve within 6 (below the reference) found a forest
        // using 4: it holds for caps 5 (tight too), and says nothing of caps 10 (looser).
        let pool = [forest(4.0, 1.0)];
        let mut memo = Memo::new(&[10.0], &[5.0]);
        memo.remember((&[6.0], &[5.0], &NONE), f64::INFINITY, Some(0));
        assert_eq!(
            memo.recall((&[5.0], &[5.0], &NONE), 2.0, &pool),
            Recall::Optimum(0)
        );
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &NONE), 2.0, &pool),
            Recall::Unknown
        );
        // A solve at the reference holds for tighter caps, with or without a floor; a solve
        // above a floor holds only for queries with one.
        memo.remember((&[10.0], &[5.0], &NONE), 0.5, None);
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[1.0]), 0.4, &pool),
            Recall::NoneBelow
        );
        let mut memo = Memo::new(&[10.0], &[5.0]);
        memo.remember((&[10.0], &[5.0], &[1.0]), 0.5, None);
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[2.0]), 0.4, &[]),
            Recall::NoneBelow
        );
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &NONE), 0.4, &[]),
            Recall::Unknown
        );
    }

    #[test]
    fn floors_tighten_the_problem() {
        // A solve within 10 with no floor found a forest using 4.
        let pool = [forest(4.0, 1.0)];
        let mut memo = Memo::default();
        memo.remember((&[10.0], &[5.0], &NONE), f64::INFINITY, Some(0));
        // Above a floor of 3 the forest still qualifies: the optimum.
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[3.0]), 2.0, &pool),
            Recall::Optimum(0)
        );
        // Above a floor of 4 (the load must exceed 4) it does not: a tighter problem whose
        // optimum costs at least 1, so nothing below 1, and not known below 2.
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[4.0]), 1.0, &pool),
            Recall::NoneBelow
        );
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[4.0]), 2.0, &pool),
            Recall::Unknown
        );
        // A solve above a floor says nothing of a problem without it.
        let mut memo = Memo::default();
        memo.remember((&[10.0], &[5.0], &[3.0]), 3.0, None);
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &[3.0]), 2.0, &[]),
            Recall::NoneBelow
        );
        assert_eq!(
            memo.recall((&[10.0], &[5.0], &NONE), 2.0, &[]),
            Recall::Unknown
        );
    }
}
