//! Search-tree nodes (stored as bound changes relative to the root box) and the best-bound
//! priority queue with deterministic tie-breaking.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// How a node was created from its parent, for pseudo-cost updates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BranchInfo {
    /// Branching variable.
    pub var: usize,
    /// [`crate::branch::DOWN`] or [`crate::branch::UP`].
    pub dir: usize,
    /// Distance between the parent's relaxation value and the new bound.
    pub delta: f64,
    /// Parent's relaxation objective (`None` when the parent's relaxation failed).
    pub parent_obj: Option<f64>,
    /// The gain was already recorded by strong branching.
    pub recorded: bool,
}

/// An open node.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Node {
    /// Creation index (unique, increasing).
    pub id: u64,
    /// Depth in the tree (root = 0).
    pub depth: u32,
    /// Valid lower bound on the objective in this subtree.
    pub bound: f64,
    /// `(var, lower, upper)` for every variable whose bounds differ from the root box.
    pub changes: Vec<(usize, f64, f64)>,
    /// The branching that created it (`None` at the root).
    pub branch: Option<BranchInfo>,
}

impl Node {
    /// Writes the node's box into `lb`/`ub`, starting from the root box.
    pub(crate) fn bounds_into(
        &self,
        root_lb: &[f64],
        root_ub: &[f64],
        lb: &mut Vec<f64>,
        ub: &mut Vec<f64>,
    ) {
        lb.clear();
        lb.extend_from_slice(root_lb);
        ub.clear();
        ub.extend_from_slice(root_ub);
        for &(j, l, u) in &self.changes {
            lb[j] = l;
            ub[j] = u;
        }
    }
}

/// Heap entry: smallest bound first, then deepest, then oldest.
#[derive(Debug)]
struct Entry(Node);

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: "greater" = popped first.
        other
            .0
            .bound
            .total_cmp(&self.0.bound)
            .then(self.0.depth.cmp(&other.0.depth))
            .then(other.0.id.cmp(&self.0.id))
    }
}

/// Best-bound queue of open nodes.
#[derive(Debug, Default)]
pub(crate) struct NodeQueue {
    heap: BinaryHeap<Entry>,
}

impl NodeQueue {
    /// Adds a node.
    pub(crate) fn push(&mut self, node: Node) {
        self.heap.push(Entry(node));
    }
    /// Removes the node with the smallest bound.
    pub(crate) fn pop(&mut self) -> Option<Node> {
        self.heap.pop().map(|e| e.0)
    }
    /// Smallest bound among open nodes (`+inf` when empty).
    pub(crate) fn min_bound(&self) -> f64 {
        self.heap.peek().map_or(f64::INFINITY, |e| e.0.bound)
    }
    /// Number of open nodes.
    pub(crate) fn len(&self) -> usize {
        self.heap.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(id: u64, depth: u32, bound: f64) -> Node {
        Node {
            id,
            depth,
            bound,
            changes: vec![],
            branch: None,
        }
    }

    #[test]
    fn pops_best_bound_then_deepest_then_oldest() {
        let mut q = NodeQueue::default();
        q.push(node(0, 1, 5.0));
        q.push(node(1, 1, 3.0));
        q.push(node(2, 2, 3.0));
        q.push(node(3, 2, 3.0));
        q.push(node(4, 0, f64::NEG_INFINITY));
        assert_eq!(q.min_bound(), f64::NEG_INFINITY);
        let order: Vec<u64> = std::iter::from_fn(|| q.pop().map(|n| n.id)).collect();
        assert_eq!(order, vec![4, 2, 3, 1, 0]);
        assert_eq!(q.min_bound(), f64::INFINITY);
        assert_eq!(q.len(), 0);
    }

    #[test]
    fn bounds_from_changes() {
        let n = Node {
            id: 0,
            depth: 1,
            bound: 0.0,
            changes: vec![(1, 1.0, 1.0)],
            branch: None,
        };
        let (mut lb, mut ub) = (vec![], vec![]);
        n.bounds_into(&[0.0, 0.0], &[1.0, 1.0], &mut lb, &mut ub);
        assert_eq!((lb, ub), (vec![0.0, 1.0], vec![1.0, 1.0]));
    }
}
