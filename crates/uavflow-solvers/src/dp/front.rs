//! Pareto fronts: of the candidate summaries of one state, keep those that no other candidate
//! beats in every coordinate. Every cost and every limit seen later is increasing in each
//! coordinate (energy, flow, and under the shared channel the bits sent), so a dominated
//! candidate can never be part of a better plan.

/// A candidate with a cost and a flow, both "smaller is better".
pub(super) trait Point {
    /// Energy (or penalised cost), J.
    fn cost(&self) -> f64;
    /// Flow, packets per interval.
    fn flow(&self) -> f64;
    /// A third coordinate, smaller is better, that only matters for some states (0 otherwise).
    fn extra(&self) -> f64 {
        0.0
    }
    /// Packets sent over the links of the subtree (a coordinate only under the shared
    /// channel's total cap; 0 otherwise).
    fn sent(&self) -> f64 {
        0.0
    }
    /// Tie-break among equal points: the lowest rank is kept.
    fn rank(&self) -> u32 {
        0
    }
}

/// Sorts `items` by flow, then cost, and keeps the Pareto-optimal ones in place (in increasing
/// flow, strictly decreasing cost); returns how many are kept. With `use_extra` (and
/// `use_sent`), a candidate is also kept when no kept candidate is at most it in cost, flow and
/// the third coordinate (and the sent packets). Ties keep one representative: the one of
/// lowest rank.
pub(super) fn pareto<T: Point + Copy>(items: &mut [T], use_extra: bool, use_sent: bool) -> usize {
    items.sort_unstable_by(|a, b| {
        a.flow()
            .total_cmp(&b.flow())
            .then(a.cost().total_cmp(&b.cost()))
            .then(a.extra().total_cmp(&b.extra()))
            .then(a.sent().total_cmp(&b.sent()))
            .then(a.rank().cmp(&b.rank()))
    });
    let mut kept = 0;
    let mut best_cost = f64::INFINITY;
    for k in 0..items.len() {
        let c = items[k];
        let keep = if c.cost() < best_cost {
            true
        } else if use_extra || use_sent {
            // Dominated in (flow, cost) by some kept item; kept only if every such item is
            // larger in a further coordinate. (Kept items come first in the order, so none of
            // them has a larger flow.)
            !items[..kept].iter().any(|d| {
                d.cost() <= c.cost()
                    && (!use_extra || d.extra() <= c.extra())
                    && (!use_sent || d.sent() <= c.sent())
            })
        } else {
            false
        };
        if keep {
            best_cost = best_cost.min(c.cost());
            items[kept] = c;
            kept += 1;
        }
    }
    kept
}

/// Inserts `c` into `front` (increasing flow, strictly decreasing cost) unless an entry beats
/// or equals it on both coordinates; removes the entries it beats. Returns whether it went in.
/// Equal candidates keep the one inserted first. Never allocates beyond `front`'s capacity
/// growth.
#[inline]
pub(super) fn insert<T: Point + Copy>(front: &mut Vec<T>, c: T) -> bool {
    let (flow, cost) = (c.flow(), c.cost());
    // First entry with a larger flow; the one before it is the cheapest with flow <= c's.
    let i = front.partition_point(|e| e.flow() <= flow);
    if i > 0 && front[i - 1].cost() <= cost {
        return false;
    }
    let start = if i > 0 && front[i - 1].flow() == flow {
        i - 1
    } else {
        i
    };
    let mut end = start;
    while end < front.len() && front[end].cost() >= cost {
        end += 1;
    }
    if end > start {
        front[start] = c;
        front.drain(start + 1..end);
    } else {
        front.insert(start, c);
    }
    true
}

/// Inserts `c` into `front` (increasing flow) unless an entry is at most it in cost, flow and
/// sent packets; removes the entries it is at most in all three. Returns whether it went in.
/// Equal candidates keep the one inserted first. The front of three coordinates under the
/// shared channel's total cap, where [`insert`]'s staircase does not apply.
pub(super) fn insert_sent<T: Point + Copy>(front: &mut Vec<T>, c: T) -> bool {
    let (flow, cost, sent) = (c.flow(), c.cost(), c.sent());
    // Entries before `i` have a flow at most c's: the only ones that can beat it.
    let i = front.partition_point(|e| e.flow() <= flow);
    if front[..i]
        .iter()
        .any(|e| e.cost() <= cost && e.sent() <= sent)
    {
        return false;
    }
    // Entries from `j` on have a flow at least c's: the only ones it can beat.
    let j = front.partition_point(|e| e.flow() < flow);
    let mut kept = j;
    for k in j..front.len() {
        let e = front[k];
        if !(e.cost() >= cost && e.sent() >= sent) {
            front[kept] = e;
            kept += 1;
        }
    }
    front.truncate(kept);
    let at = front.partition_point(|e| e.flow() <= flow);
    front.insert(at, c);
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, Copy, PartialEq)]
    struct P(f64, f64, f64);

    impl Point for P {
        fn cost(&self) -> f64 {
            self.0
        }
        fn flow(&self) -> f64 {
            self.1
        }
        fn extra(&self) -> f64 {
            self.2
        }
    }

    #[test]
    fn keeps_the_staircase() {
        let mut v = vec![
            P(5.0, 1.0, 0.0),
            P(3.0, 2.0, 0.0),
            P(4.0, 3.0, 0.0), // beaten by (3, 2)
            P(1.0, 4.0, 0.0),
            P(3.0, 2.0, 0.0), // duplicate
            P(6.0, 1.0, 0.0), // beaten by (5, 1)
        ];
        let k = pareto(&mut v, false, false);
        assert_eq!(
            &v[..k],
            &[P(5.0, 1.0, 0.0), P(3.0, 2.0, 0.0), P(1.0, 4.0, 0.0)]
        );
    }

    #[test]
    fn third_coordinate_keeps_otherwise_dominated_points() {
        let mut v = vec![P(1.0, 1.0, 5.0), P(2.0, 2.0, 1.0), P(3.0, 3.0, 2.0)];
        let k = pareto(&mut v, true, false);
        // (2, 2, 1) survives through its third coordinate; (3, 3, 2) is beaten by it.
        assert_eq!(&v[..k], &[P(1.0, 1.0, 5.0), P(2.0, 2.0, 1.0)]);
        let k = pareto(&mut v[..2], false, false);
        assert_eq!(k, 1);
    }

    #[test]
    fn insertion_builds_the_same_front_as_sorting() {
        // A small deterministic sequence with ties, dominated points and replacements.
        let pts: Vec<P> = (0..200u32)
            .map(|k| {
                let a = (k * 37 + 11) % 23;
                let b = (k * 53 + 7) % 19;
                P(f64::from(a), f64::from(b), 0.0)
            })
            .collect();
        let mut front = Vec::new();
        for &p in &pts {
            insert(&mut front, p);
            assert!(front.windows(2).all(|w| w[0].1 < w[1].1 && w[0].0 > w[1].0));
        }
        let mut sorted = pts.clone();
        let k = pareto(&mut sorted, false, false);
        assert_eq!(front, sorted[..k].to_vec());
    }

    #[test]
    fn insertion_rejects_equal_and_dominated() {
        let mut front = vec![P(5.0, 1.0, 0.0), P(2.0, 3.0, 0.0)];
        assert!(!insert(&mut front, P(5.0, 1.0, 0.0)));
        assert!(!insert(&mut front, P(6.0, 2.0, 0.0)));
        assert!(insert(&mut front, P(1.0, 1.0, 0.0)));
        assert_eq!(front, vec![P(1.0, 1.0, 0.0)]);
    }

    /// (cost, flow, sent).
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct S(f64, f64, f64);

    impl Point for S {
        fn cost(&self) -> f64 {
            self.0
        }
        fn flow(&self) -> f64 {
            self.1
        }
        fn sent(&self) -> f64 {
            self.2
        }
    }

    #[test]
    fn insertion_with_sent_keeps_exactly_the_undominated_points() {
        let pts: Vec<S> = (0..300u32)
            .map(|k| {
                let a = (k * 37 + 11) % 17;
                let b = (k * 53 + 7) % 13;
                let c = (k * 29 + 3) % 11;
                S(f64::from(a), f64::from(b), f64::from(c))
            })
            .collect();
        let mut front = Vec::new();
        for &p in &pts {
            insert_sent(&mut front, p);
            assert!(front.windows(2).all(|w| w[0].1 <= w[1].1));
        }
        // Brute force: the distinct points that no other point is at most in all three.
        let at_most = |d: &S, c: &S| d.0 <= c.0 && d.1 <= c.1 && d.2 <= c.2;
        let mut expected: Vec<S> = Vec::new();
        for p in &pts {
            if !pts.iter().any(|d| at_most(d, p) && d != p) && !expected.contains(p) {
                expected.push(*p);
            }
        }
        assert_eq!(front.len(), expected.len());
        assert!(expected.iter().all(|p| front.contains(p)));
    }

    #[test]
    fn insertion_with_sent_keeps_a_dearer_point_that_sends_less() {
        let mut front = vec![S(1.0, 2.0, 5.0)];
        // Dearer and more flow, but fewer bits: kept beside.
        assert!(insert_sent(&mut front, S(2.0, 3.0, 4.0)));
        // Beaten by the first in all three.
        assert!(!insert_sent(&mut front, S(1.0, 2.0, 6.0)));
        // Beats both.
        assert!(insert_sent(&mut front, S(1.0, 1.0, 4.0)));
        assert_eq!(front, vec![S(1.0, 1.0, 4.0)]);
    }

    #[test]
    fn empty_and_single() {
        let mut v: Vec<P> = Vec::new();
        assert_eq!(pareto(&mut v, false, false), 0);
        let mut v = vec![P(1.0, 1.0, 0.0)];
        assert_eq!(pareto(&mut v, true, false), 1);
    }
}
