//! Memo of one type's priced minima for the shared channel's duals: the least energy plus
//! priced sent bits within per-UAV caps on the sent bits and a cap on their total, at per-UAV
//! prices.
//!
//! A minimum found within caps c at prices p is the minimum within any tighter caps c' <= c at
//! the same prices when it sends at most c' at every UAV and in total: the forests within c'
//! are among those within c, and it is one of them. Branch-and-bound children tighten one pair's cap at a time
//! and start from their parent's prices, so their first priced minima are mostly their
//! parent's.

use super::single::TypeSolution;

/// Most minima kept per type (newest first).
const CAPACITY: usize = 64;

/// One minimum: the caps on the sent bits (bit per UAV, then the total), the prices (J/bit per
/// UAV) and the forest.
#[derive(Debug)]
struct Entry {
    caps: Vec<f64>,
    prices: Vec<f64>,
    solution: TypeSolution,
}

/// The priced minima of every type.
#[derive(Debug)]
pub(super) struct PricedMemo {
    types: Vec<Vec<Entry>>,
}

impl PricedMemo {
    /// An empty memo for `m` types.
    pub fn new(m: usize) -> PricedMemo {
        PricedMemo {
            types: (0..m).map(|_| Vec::new()).collect(),
        }
    }

    /// Type `z`'s minimum within `caps` (bit per UAV) and `total` (bit) at `prices` (J/bit per
    /// UAV), if a stored minimum at the same prices within caps at least as loose sends within
    /// `caps` and `total`.
    pub fn recall(
        &mut self,
        z: usize,
        caps: &[f64],
        total: f64,
        prices: &[f64],
    ) -> Option<TypeSolution> {
        self.types[z]
            .iter()
            .find(|e| {
                let sent = &e.solution.sent_bits;
                e.prices == prices
                    && e.caps
                        .iter()
                        .zip(caps.iter().chain([&total]))
                        .all(|(a, b)| a >= b)
                    && sent.iter().zip(caps).all(|(s, c)| s <= c)
                    && sent.iter().sum::<f64>() <= total
            })
            .map(|e| e.solution.clone())
    }

    /// Stores type `z`'s minimum `solution` within `caps` (bit per UAV) and `total` (bit) at
    /// `prices`.
    pub fn store(
        &mut self,
        z: usize,
        caps: &[f64],
        total: f64,
        prices: &[f64],
        solution: &TypeSolution,
    ) {
        let entries = &mut self.types[z];
        if entries.len() == CAPACITY {
            entries.pop();
        }
        entries.insert(
            0,
            Entry {
                caps: caps.iter().copied().chain([total]).collect(),
                prices: prices.to_vec(),
                solution: solution.clone(),
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn forest(sent: &[f64], energy_j: f64) -> TypeSolution {
        TypeSolution {
            energy_j,
            value: energy_j,
            parent: vec![0; sent.len()],
            load_bits: sent.to_vec(),
            uav_energy_j: vec![energy_j / sent.len() as f64; sent.len()],
            sent_bits: sent.to_vec(),
        }
    }

    #[test]
    fn recalls_within_tighter_caps_only_when_the_forest_fits() {
        let mut memo = PricedMemo::new(1);
        memo.store(
            0,
            &[10.0, 10.0],
            20.0,
            &[1.0, 1.0],
            &forest(&[4.0, 6.0], 2.0),
        );
        // Tighter caps that the forest keeps: the same minimum.
        let hit = memo.recall(0, &[5.0, 6.0], 10.0, &[1.0, 1.0]);
        assert_eq!(hit.map(|s| s.energy_j), Some(2.0));
        // A cap below what the forest sends there: unknown.
        assert!(memo.recall(0, &[5.0, 5.5], 20.0, &[1.0, 1.0]).is_none());
        // A total below what the forest sends (4 + 6 bits): unknown.
        assert!(memo.recall(0, &[10.0, 10.0], 9.5, &[1.0, 1.0]).is_none());
        // Looser caps than stored: unknown (a cheaper forest may send more).
        assert!(memo.recall(0, &[11.0, 10.0], 20.0, &[1.0, 1.0]).is_none());
        assert!(memo.recall(0, &[10.0, 10.0], 21.0, &[1.0, 1.0]).is_none());
        // Other prices: unknown.
        assert!(memo.recall(0, &[10.0, 10.0], 20.0, &[1.0, 0.5]).is_none());
    }

    #[test]
    fn keeps_the_newest_entries() {
        let mut memo = PricedMemo::new(1);
        for k in 0..=CAPACITY {
            memo.store(0, &[10.0], 10.0, &[k as f64], &forest(&[1.0], k as f64));
        }
        assert!(memo.recall(0, &[10.0], 10.0, &[0.0]).is_none());
        let newest = memo.recall(0, &[10.0], 10.0, &[CAPACITY as f64]);
        assert_eq!(newest.map(|s| s.energy_j), Some(CAPACITY as f64));
    }
}
