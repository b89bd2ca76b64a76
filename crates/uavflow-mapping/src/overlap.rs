//! Data types from geometry (model.md, point 7): UAVs whose footprints overlap sense related
//! data. Two UAVs overlap when they are closer than 2 r_s; each maximal clique of this overlap
//! graph is one data type, and a UAV senses every type whose clique it belongs to. A UAV that
//! overlaps nobody is a clique of its own, with a type of its own.
//!
//! Cliques are found with the Bron-Kerbosch algorithm with pivoting on 64-bit vertex sets, and
//! numbered in lexicographic order of their sorted member lists, which reproduces the type
//! numbers of the paper's four overlap figures.

/// Relative margin of the overlap test: d < 2 r_s (1 - 1e-9). UAVs exactly 2 r_s apart (such as
/// lanes 1 and 3 at zeta = 0.5) do not overlap, whatever the rounding of their positions.
pub const OVERLAP_MARGIN: f64 = 1e-9;

/// Whether points `a` and `b` (m) are closer than 2 `sensing_range_m` (with [`OVERLAP_MARGIN`]).
pub fn overlaps(a: [f64; 2], b: [f64; 2], sensing_range_m: f64) -> bool {
    (a[0] - b[0]).hypot(a[1] - b[1]) < 2.0 * sensing_range_m * (1.0 - OVERLAP_MARGIN)
}

/// Adjacency of the overlap graph of the UAVs with `member[i]` true, as bit sets (bit j of
/// entry i: UAVs i and j overlap); at most 64 UAVs.
pub fn overlap_graph(positions: &[[f64; 2]], member: &[bool], sensing_range_m: f64) -> Vec<u64> {
    let n = positions.len().min(64);
    let mut adj = vec![0u64; n];
    for i in 0..n {
        for j in i + 1..n {
            if member[i] && member[j] && overlaps(positions[i], positions[j], sensing_range_m) {
                adj[i] |= 1 << j;
                adj[j] |= 1 << i;
            }
        }
    }
    adj
}

/// All maximal cliques among the vertices of `vertices` (a bit set) of the graph `adj`, each as
/// a sorted list of vertices, in lexicographic order.
pub fn maximal_cliques(adj: &[u64], vertices: u64) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    bron_kerbosch(adj, 0, vertices, 0, &mut out);
    let mut cliques: Vec<Vec<usize>> = out
        .into_iter()
        .map(|set| (0..64).filter(|&v| set & (1 << v) != 0).collect())
        .collect();
    cliques.sort();
    cliques
}

/// Bron-Kerbosch with pivoting: `r` the clique so far, `p` the candidates, `x` the excluded.
fn bron_kerbosch(adj: &[u64], r: u64, mut p: u64, mut x: u64, out: &mut Vec<u64>) {
    if p == 0 {
        if x == 0 && r != 0 {
            out.push(r);
        }
        return;
    }
    // Pivot: the vertex of P or X with the most neighbours in P.
    let pivot = bits(p | x)
        .max_by_key(|&u| (adj[u] & p).count_ones())
        .unwrap_or(0);
    for v in bits(p & !adj[pivot]) {
        let bit = 1u64 << v;
        bron_kerbosch(adj, r | bit, p & adj[v], x & adj[v], out);
        p &= !bit;
        x |= bit;
    }
}

/// The vertices of a bit set, in increasing order.
fn bits(set: u64) -> impl Iterator<Item = usize> {
    (0..64).filter(move |&v| set & (1u64 << v) != 0)
}

/// The data types of an interval by the clique rule: type z is the z-th maximal clique among
/// the sensing UAVs (`member[i]`), as the list of its members.
pub fn clique_types(
    positions: &[[f64; 2]],
    member: &[bool],
    sensing_range_m: f64,
) -> Vec<Vec<usize>> {
    let adj = overlap_graph(positions, member, sensing_range_m);
    let vertices = (0..adj.len())
        .filter(|&i| member[i])
        .fold(0u64, |s, i| s | (1 << i));
    maximal_cliques(&adj, vertices)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_with_a_tail() {
        // 0-1-2 triangle, 2-3 edge, 4 isolated.
        let mut adj = vec![0u64; 5];
        for (a, b) in [(0, 1), (1, 2), (0, 2), (2, 3)] {
            adj[a] |= 1 << b;
            adj[b] |= 1 << a;
        }
        assert_eq!(
            maximal_cliques(&adj, 0b11111),
            vec![vec![0, 1, 2], vec![2, 3], vec![4]]
        );
    }

    #[test]
    fn exactly_two_ranges_apart_is_no_overlap() {
        assert!(!overlaps([0.0, 0.0], [200.0, 0.0], 100.0));
        assert!(!overlaps([0.0, 0.0], [199.999_999_9, 0.0], 100.0));
        assert!(overlaps([0.0, 0.0], [199.9, 0.0], 100.0));
    }

    #[test]
    fn non_members_are_left_out() {
        let pos = [[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]];
        assert_eq!(
            clique_types(&pos, &[true, false, true], 100.0),
            vec![vec![0, 2]]
        );
        assert!(clique_types(&pos, &[false, false, false], 100.0).is_empty());
    }
}
