//! The parts of the decomposition: UAVs grouped by nearest base, each group split by recursive
//! bisection along its wider coordinate into a tree whose leaves hold at most `leaf_size` UAVs.

use uavflow_model::Problem;

/// One node of the bisection tree: a set of UAVs and the nodes it was split into.
#[derive(Debug, Clone)]
pub(crate) struct Part {
    /// The UAVs of the part (indices into the fleet, sorted).
    pub uavs: Vec<usize>,
    /// Indices of the parts this one was split into (empty for a leaf).
    pub children: Vec<usize>,
    /// Height in the tree: 0 for a leaf, one more than the highest child otherwise.
    pub height: usize,
}

/// The bisection tree of a fleet: `parts[root]` holds every UAV; its children are the groups
/// of UAVs with the same nearest base (one group per base, or the group itself with one base).
#[derive(Debug, Clone)]
pub(crate) struct Tree {
    /// Every node, children before their parent.
    pub parts: Vec<Part>,
    /// Index of the node holding the whole fleet.
    pub root: usize,
}

impl Tree {
    /// Groups the UAVs by `group_of` (their nearest base) and bisects every group until its
    /// leaves hold at most `leaf_size` UAVs (at least 1).
    pub fn build(problem: &Problem, group_of: impl Fn(usize) -> usize, leaf_size: usize) -> Tree {
        let leaf_size = leaf_size.max(1);
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for i in 0..problem.n() {
            let g = group_of(i);
            if groups.len() <= g {
                groups.resize(g + 1, Vec::new());
            }
            groups[g].push(i);
        }
        let mut tree = Tree {
            parts: Vec::new(),
            root: 0,
        };
        let tops: Vec<usize> = groups
            .into_iter()
            .filter(|g| !g.is_empty())
            .map(|g| tree.bisect(problem, g, leaf_size))
            .collect();
        tree.root = if tops.len() == 1 {
            tops[0]
        } else {
            tree.push(tops)
        };
        tree
    }

    /// A node over the union of `children`'s UAVs.
    fn push(&mut self, children: Vec<usize>) -> usize {
        let mut uavs: Vec<usize> = children
            .iter()
            .flat_map(|&c| self.parts[c].uavs.iter().copied())
            .collect();
        uavs.sort_unstable();
        let height = children
            .iter()
            .map(|&c| self.parts[c].height + 1)
            .max()
            .unwrap_or(0);
        self.parts.push(Part {
            uavs,
            children,
            height,
        });
        self.parts.len() - 1
    }

    /// The subtree of `uavs`: a leaf when small enough, else two halves split at the median of
    /// the wider coordinate (x or y extent of the set).
    fn bisect(&mut self, problem: &Problem, mut uavs: Vec<usize>, leaf_size: usize) -> usize {
        if uavs.len() <= leaf_size {
            uavs.sort_unstable();
            self.parts.push(Part {
                uavs,
                children: Vec::new(),
                height: 0,
            });
            return self.parts.len() - 1;
        }
        let pos = |i: usize, c: usize| problem.uavs()[i].position[c];
        let extent = |c: usize| {
            let (lo, hi) = uavs
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &i| {
                    (l.min(pos(i, c)), h.max(pos(i, c)))
                });
            hi - lo
        };
        let axis = if extent(0) >= extent(1) { 0 } else { 1 };
        uavs.sort_by(|&a, &b| pos(a, axis).total_cmp(&pos(b, axis)).then(a.cmp(&b)));
        let upper = uavs.split_off(uavs.len() / 2);
        let a = self.bisect(problem, uavs, leaf_size);
        let b = self.bisect(problem, upper, leaf_size);
        self.push(vec![a, b])
    }

    /// The leaves (the finest partition), in tree order.
    pub fn leaves(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.parts.len()).filter(|&p| self.parts[p].children.is_empty())
    }
}
