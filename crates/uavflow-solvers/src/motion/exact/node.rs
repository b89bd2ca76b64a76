//! A node of the spatial branch and bound: one structure, and the part of the continuous
//! decisions it covers (a sector of headings per UAV, a sector of directions per pair, an
//! interval of distances from the target per sensor), with how it splits into children that
//! cover it together.

use std::cmp::Ordering;
use std::f64::consts::PI;

use crate::motion::geometry::{around, Sector};
use crate::motion::scene::MAX_N;

/// Number of UAV pairs of the largest fleet.
pub(crate) const MAX_PAIRS: usize = MAX_N * (MAX_N - 1) / 2;

/// Sectors narrower than this are not split, rad.
const MIN_SECTOR_RAD: f64 = 1e-10;

/// Width of the sector centred on the relaxed direction when a whole circle is split, rad: the
/// optimum's direction is often near the relaxed one, and a narrow sector there has a close
/// chord cut (r cos(pi / 8) = 0.92 r).
const AROUND_RAD: f64 = 0.25 * PI;

/// Distance intervals narrower than this, relative to their end, are not split.
const MIN_INTERVAL: f64 = 1e-12;

/// One node: the decisions of one structure within its sectors and intervals.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Node {
    /// Index of the structure (sensor set and routing).
    pub structure: usize,
    /// A lower bound on the energy of every decision in the node, J.
    pub bound_j: f64,
    /// Number of splits from the structure's root node.
    pub depth: u32,
    /// Per UAV, the sector of its heading (all headings when `None`).
    pub heading: [Option<Sector>; MAX_N],
    /// Per pair (i, j), i < j, the sector of the direction of p_j - p_i (all when `None`).
    pub pair: [Option<Sector>; MAX_PAIRS],
    /// Per sensor, the interval [lo, hi] of max(|p_k - t|, 1 m), m.
    pub sdist: [[f64; 2]; MAX_N],
}

impl Node {
    /// The root node of structure `structure`: every decision, with the lower bound `bound_j`.
    pub fn root(structure: usize, bound_j: f64) -> Node {
        Node {
            structure,
            bound_j,
            depth: 0,
            heading: [None; MAX_N],
            pair: [None; MAX_PAIRS],
            sdist: [[1.0, f64::INFINITY]; MAX_N],
        }
    }
}

/// How a node is split.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Split {
    /// UAV `.0`'s heading, at direction `.1` (rad): a pi/4 sector centred on it and three
    /// sectors for the rest of the circle when the heading is free, else two parts of its
    /// sector.
    Heading(usize, f64),
    /// Pair `.0`'s direction at direction `.1` (rad), likewise.
    Pair(usize, f64),
    /// Sensor `.0`'s interval `.1` (the node's effective interval, m) at distance `.2` (m).
    Distance(usize, [f64; 2], f64),
}

/// The sectors that cover `sector` (the whole circle when `None`) split at direction `theta`:
/// for the whole circle a pi/4 sector centred on `theta` and three equal sectors for the rest,
/// else two parts at `theta` kept within the middle
/// 80 % of the sector; `None` when the sector is too narrow to split.
fn split_sector(sector: Option<Sector>, theta: f64) -> Option<Vec<Sector>> {
    match sector {
        None => Some(around(theta, AROUND_RAD).to_vec()),
        Some(s) if s.width < MIN_SECTOR_RAD => None,
        Some(s) => {
            let at = s.offset(theta).clamp(0.1 * s.width, 0.9 * s.width);
            Some(s.split(at).to_vec())
        }
    }
}

/// The children of `node` by `split`, with the parent's bound; `None` when the split would not
/// narrow anything.
pub(crate) fn children(node: &Node, split: Split) -> Option<Vec<Node>> {
    let child = |f: &dyn Fn(&mut Node)| {
        let mut c = node.clone();
        c.depth += 1;
        f(&mut c);
        c
    };
    match split {
        Split::Heading(i, theta) => Some(
            split_sector(node.heading[i], theta)?
                .into_iter()
                .map(|s| child(&|c: &mut Node| c.heading[i] = Some(s)))
                .collect(),
        ),
        Split::Pair(k, theta) => Some(
            split_sector(node.pair[k], theta)?
                .into_iter()
                .map(|s| child(&|c: &mut Node| c.pair[k] = Some(s)))
                .collect(),
        ),
        Split::Distance(k, [lo, hi], at) => {
            if hi - lo <= MIN_INTERVAL * hi {
                return None;
            }
            let at = at.clamp(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
            Some(vec![
                child(&|c: &mut Node| c.sdist[k] = [lo, at]),
                child(&|c: &mut Node| c.sdist[k] = [at, hi]),
            ])
        }
    }
}

/// A node in the queue: the least bound first.
#[derive(Debug, Clone)]
pub(crate) struct Queued(pub Node);

impl PartialEq for Queued {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Queued {}

impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Queued {
    /// Reversed for `BinaryHeap` (a max-heap): the smaller bound is the greater; on a tie the
    /// deeper node, then the lower structure index.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .0
            .bound_j
            .total_cmp(&self.0.bound_j)
            .then(self.0.depth.cmp(&other.0.depth))
            .then(other.0.structure.cmp(&self.0.structure))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BinaryHeap;
    use std::f64::consts::{FRAC_PI_2, TAU};

    #[test]
    fn splits_cover_the_parent() {
        let root = Node::root(0, 1.0);
        // The free heading of UAV 1 split at 0.3 rad: [0.3 - pi/8, 0.3 + pi/8] first, then the
        // remaining 7 pi / 4 in three sectors of 7 pi / 12 each, end to end.
        let kids = children(&root, Split::Heading(1, 0.3)).unwrap();
        assert_eq!(kids.len(), 4);
        let total: f64 = kids.iter().map(|c| c.heading[1].unwrap().width).sum();
        assert!((total - TAU).abs() < 1e-12);
        let first = kids[0].heading[1].unwrap();
        assert!((first.lo - (0.3 - PI / 8.0)).abs() < 1e-15);
        assert!((first.width - PI / 4.0).abs() < 1e-15);
        assert!(first.contains(0.3));
        for pair in kids.windows(2) {
            let (a, b) = (pair[0].heading[1].unwrap(), pair[1].heading[1].unwrap());
            assert!((a.lo + a.width - b.lo).abs() < 1e-12);
        }
        assert!(kids[1..]
            .iter()
            .all(|c| (c.heading[1].unwrap().width - 7.0 * PI / 12.0).abs() < 1e-12));
        assert!(kids.iter().all(|c| c.depth == 1 && c.bound_j == 1.0));
        // A quarter from 0 split at 0.01 rad: at 10 % of its width instead, 0.157 rad.
        let q = kids[0].clone();
        let q = Node {
            heading: [
                None,
                Some(Sector {
                    lo: 0.0,
                    width: FRAC_PI_2,
                }),
                None,
                None,
                None,
                None,
            ],
            ..q
        };
        let two = children(&q, Split::Heading(1, 0.01)).unwrap();
        assert!((two[0].heading[1].unwrap().width - 0.1 * FRAC_PI_2).abs() < 1e-15);
        // An interval [1, 100] split at 50: [1, 50] and [50, 100].
        let d = children(&root, Split::Distance(2, [1.0, 100.0], 50.0)).unwrap();
        assert_eq!(d[0].sdist[2], [1.0, 50.0]);
        assert_eq!(d[1].sdist[2], [50.0, 100.0]);
        // A point interval does not split.
        assert!(children(&root, Split::Distance(2, [5.0, 5.0], 5.0)).is_none());
    }

    #[test]
    fn the_queue_pops_the_least_bound() {
        let mut heap = BinaryHeap::new();
        for (k, b) in [3.0, 1.0, 2.0].into_iter().enumerate() {
            heap.push(Queued(Node::root(k, b)));
        }
        let order: Vec<f64> = std::iter::from_fn(|| heap.pop().map(|q| q.0.bound_j)).collect();
        assert_eq!(order, vec![1.0, 2.0, 3.0]);
    }
}
