//! The parts of the decomposition: UAVs grouped by nearest base, each group split by recursive
//! bisection along its wider coordinate (or into sectors around its base) into a tree whose
//! leaves hold at most `leaf_size` UAVs.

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

/// How a group of UAVs is split into parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Split {
    /// At the median of the wider coordinate (x or y extent of the set).
    Bisect,
    /// At the median angle around the group's base: sectors, which cut fewer of the streams
    /// that run towards the base.
    Sectors,
}

/// The bisection tree of a fleet: `parts[root]` holds every UAV; below it the groups of UAVs
/// with the same nearest base are joined pairwise by geometry, and every group is bisected.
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
        Tree::build_split(problem, group_of, leaf_size, Split::Bisect)
    }

    /// [`Tree::build`] with every group split by `split`; group k's base is base k (a group
    /// past the bases is bisected).
    pub fn build_split(
        problem: &Problem,
        group_of: impl Fn(usize) -> usize,
        leaf_size: usize,
        split: Split,
    ) -> Tree {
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
            .enumerate()
            .filter(|(_, g)| !g.is_empty())
            .map(|(k, mut g)| {
                if split == Split::Sectors && k < problem.n_bases() {
                    let c = problem.bases()[k];
                    let angle = |i: usize| {
                        let q = problem.uavs()[i].position;
                        (q[1] - c[1]).atan2(q[0] - c[0])
                    };
                    g.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)).then(a.cmp(&b)));
                    tree.halve(g, leaf_size)
                } else {
                    tree.bisect(problem, g, leaf_size)
                }
            })
            .collect();
        tree.root = tree.join(problem, tops);
        tree
    }

    /// One node over the subtrees `tops`: the groups bisected like UAVs, at the
    /// median of the wider coordinate of their centroids, so that neighbouring groups meet in
    /// a part of their own below the root.
    fn join(&mut self, problem: &Problem, tops: Vec<usize>) -> usize {
        let mut placed: Vec<(usize, [f64; 2])> = tops
            .into_iter()
            .map(|p| {
                let uavs = &self.parts[p].uavs;
                let mean = |c: usize| {
                    uavs.iter()
                        .map(|&i| problem.uavs()[i].position[c])
                        .sum::<f64>()
                        / uavs.len() as f64
                };
                (p, [mean(0), mean(1)])
            })
            .collect();
        self.join_placed(&mut placed)
    }

    /// [`Tree::join`] over subtrees with their centroids, m.
    fn join_placed(&mut self, placed: &mut [(usize, [f64; 2])]) -> usize {
        match placed {
            [] => return self.push(Vec::new()),
            [(only, _)] => return *only,
            _ => {}
        }
        let extent = |c: usize| {
            let (lo, hi) = placed
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (_, x)| {
                    (l.min(x[c]), h.max(x[c]))
                });
            hi - lo
        };
        let axis = if extent(0) >= extent(1) { 0 } else { 1 };
        placed.sort_by(|a, b| a.1[axis].total_cmp(&b.1[axis]).then(a.0.cmp(&b.0)));
        let (lower, upper) = placed.split_at_mut(placed.len() / 2);
        let a = self.join_placed(lower);
        let b = self.join_placed(upper);
        self.push(vec![a, b])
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
            return self.leaf(uavs);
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

    /// The subtree of `uavs` in their order (by angle: contiguous sectors): halves of the
    /// sequence until a part holds at most `leaf_size` UAVs.
    fn halve(&mut self, mut uavs: Vec<usize>, leaf_size: usize) -> usize {
        if uavs.len() <= leaf_size {
            return self.leaf(uavs);
        }
        let upper = uavs.split_off(uavs.len() / 2);
        let a = self.halve(uavs, leaf_size);
        let b = self.halve(upper, leaf_size);
        self.push(vec![a, b])
    }

    /// A leaf holding `uavs`.
    fn leaf(&mut self, mut uavs: Vec<usize>) -> usize {
        uavs.sort_unstable();
        self.parts.push(Part {
            uavs,
            children: Vec::new(),
            height: 0,
        });
        self.parts.len() - 1
    }

    /// The leaves (the finest partition), in tree order.
    pub fn leaves(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.parts.len()).filter(|&p| self.parts[p].children.is_empty())
    }

    /// Height of the root (0 when the whole fleet is one leaf).
    pub fn root_height(&self) -> usize {
        self.parts[self.root].height
    }

    /// The leaf of every UAV of a fleet of `n` (index into `parts`).
    pub fn leaf_of(&self, n: usize) -> Vec<usize> {
        let mut leaf = vec![0; n];
        for p in self.leaves() {
            for &i in &self.parts[p].uavs {
                leaf[i] = p;
            }
        }
        leaf
    }
}
