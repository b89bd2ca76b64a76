//! The overlap rule (UAVs closer than 2 r_s overlap; each maximal clique is a data type) gives
//! exactly the c_0iz values the paper lists for its four overlap figures, r_s = 100 m. The paper
//! numbers nodes from 1 and types from 0; here UAVs are 0-based, so the paper's c_0iz = 1 is the
//! pair (i - 1, z).

use proptest::prelude::*;
use uavflow_mapping::overlap::{maximal_cliques, overlap_graph, overlaps};
use uavflow_mapping::sensing::Assignment;
use uavflow_mapping::TypeRule;

const RS: f64 = 100.0;

fn ones(positions: &[[f64; 2]]) -> (usize, Vec<(usize, usize)>) {
    let a = Assignment::new(TypeRule::OverlapCliques, positions, &[true; 3], 0.5, RS);
    (a.types(), a.ones(3))
}

#[test]
fn figure_a_no_common_data() {
    // d_ij > 2 r_s for all pairs: c_010 = c_021 = c_032 = 1, z in {0, 1, 2}.
    let (m, c) = ones(&[[0.0, 0.0], [500.0, 0.0], [1000.0, 0.0]]);
    assert_eq!(m, 3);
    assert_eq!(c, vec![(0, 0), (1, 1), (2, 2)]);
}

#[test]
fn figure_b_nodes_1_and_2_share_type_0() {
    // c_010 = 1, c_011 = 0, c_020 = 1, c_021 = 0, c_030 = 0, c_031 = 1.
    let (m, c) = ones(&[[0.0, 0.0], [150.0, 0.0], [1000.0, 0.0]]);
    assert_eq!(m, 2);
    assert_eq!(c, vec![(0, 0), (1, 0), (2, 1)]);
}

#[test]
fn figure_b_variant_nodes_2_and_3_share_type_1() {
    // c_010 = 1, c_011 = 0, c_020 = 0, c_021 = 1, c_030 = 0, c_031 = 1.
    let (m, c) = ones(&[[0.0, 0.0], [800.0, 0.0], [950.0, 0.0]]);
    assert_eq!(m, 2);
    assert_eq!(c, vec![(0, 0), (1, 1), (2, 1)]);
}

#[test]
fn figure_c_node_2_shares_with_1_and_with_3() {
    // c_010 = 1, c_011 = 0, c_020 = 1, c_021 = 1, c_030 = 0, c_031 = 1.
    let (m, c) = ones(&[[0.0, 0.0], [150.0, 0.0], [300.0, 0.0]]);
    assert_eq!(m, 2);
    assert_eq!(c, vec![(0, 0), (1, 0), (1, 1), (2, 1)]);
}

#[test]
fn figure_d_all_within_two_ranges() {
    // c_010 = c_020 = c_030 = 1, one type.
    let (m, c) = ones(&[[0.0, 0.0], [120.0, 0.0], [60.0, 90.0]]);
    assert_eq!(m, 1);
    assert_eq!(c, vec![(0, 0), (1, 0), (2, 0)]);
}

#[test]
fn lanes_of_the_paper_give_the_stipulated_chain_at_zeta_half() {
    // Abreast on lanes 100 m apart: 1-2 and 2-3 overlap, 1-3 are exactly 2 r_s apart and do not.
    let (m, c) = ones(&[[0.0, 1234.5], [100.0, 1234.5], [200.0, 1234.5]]);
    assert_eq!(m, 2);
    assert_eq!(c, vec![(0, 0), (1, 0), (1, 1), (2, 1)]);
}

proptest! {
    /// The cliques are a clique cover of the overlap graph: every clique is complete and
    /// maximal, every UAV and every overlapping pair lies in some clique, none repeats.
    #[test]
    fn cliques_cover_the_overlap_graph(
        pts in prop::collection::vec((0.0f64..800.0, 0.0f64..800.0), 1..12),
    ) {
        let positions: Vec<[f64; 2]> = pts.iter().map(|&(x, y)| [x, y]).collect();
        let n = positions.len();
        let member = vec![true; n];
        let adj = overlap_graph(&positions, &member, RS);
        let cliques = maximal_cliques(&adj, (1u64 << n) - 1);
        for c in &cliques {
            for (a, &i) in c.iter().enumerate() {
                for &j in &c[a + 1..] {
                    prop_assert!(overlaps(positions[i], positions[j], RS));
                }
            }
            // Maximal: no outside UAV overlaps every member.
            for k in (0..n).filter(|k| !c.contains(k)) {
                prop_assert!(!c.iter().all(|&i| overlaps(positions[i], positions[k], RS)));
            }
        }
        for i in 0..n {
            prop_assert!(cliques.iter().any(|c| c.contains(&i)));
            for j in i + 1..n {
                if overlaps(positions[i], positions[j], RS) {
                    prop_assert!(cliques.iter().any(|c| c.contains(&i) && c.contains(&j)));
                }
            }
        }
        let mut sorted = cliques.clone();
        sorted.dedup();
        prop_assert_eq!(sorted.len(), cliques.len());
    }
}
