//! Properties of the estimation step (es1n), (es2n): the order in which sensors are fused does
//! not matter, fusing them one by one equals fusing them at once, and adding a sensor never
//! increases the trace of P.

use proptest::prelude::*;
use uavflow_tracking::nalgebra::{DMatrix, DVector};
use uavflow_tracking::{InformationFilter, Observation, State, StateMatrix};

/// A symmetric positive definite n x n matrix A A^T + floor I from the entries `a` (row-major,
/// at least n * n of them).
fn spd(n: usize, a: &[f64], floor: f64) -> DMatrix<f64> {
    let a = DMatrix::from_row_slice(n, n, &a[..n * n]);
    &a * a.transpose() + DMatrix::identity(n, n) * floor
}

/// A prior with any mean and an SPD covariance.
fn prior() -> impl Strategy<Value = InformationFilter> {
    (
        prop::array::uniform4(-500.0..500.0f64),
        prop::collection::vec(-3.0..3.0f64, 16),
    )
        .prop_map(|(mean, a)| {
            let p = spd(4, &a, 0.1);
            InformationFilter::from_mean_covariance(
                State::from(mean),
                StateMatrix::from_fn(|i, j| p[(i, j)]),
            )
            .unwrap()
        })
}

/// One observation of the first 1 to 4 coordinates with an SPD noise covariance.
fn observation() -> impl Strategy<Value = Observation> {
    (
        1..=4usize,
        prop::collection::vec(-500.0..500.0f64, 4),
        prop::collection::vec(-1.0..1.0f64, 16),
        1e-4..1.0f64,
    )
        .prop_map(|(m, z, a, floor)| {
            Observation::new(DVector::from_column_slice(&z[..m]), spd(m, &a, floor)).unwrap()
        })
}

/// The largest entry of |a - b| relative to the largest entry of |b| (or 1).
fn rel_gap(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

proptest! {
    #[test]
    fn fusion_order_does_not_matter(
        prior in prior(),
        (observations, shuffled) in prop::collection::vec(observation(), 1..6)
            .prop_flat_map(|v| (Just(v.clone()), Just(v).prop_shuffle())),
    ) {
        let a = prior.fused(&observations).unwrap();
        let b = prior.fused(&shuffled).unwrap();
        prop_assert!(rel_gap(a.information_matrix().as_slice(), b.information_matrix().as_slice()) < 1e-12);
        prop_assert!(rel_gap(a.information_vector().as_slice(), b.information_vector().as_slice()) < 1e-12);
        prop_assert!(rel_gap(a.estimate().as_slice(), b.estimate().as_slice()) < 1e-9);
        // One by one, in the shuffled order, is the same as all at once.
        let mut seq = prior.clone();
        for o in &shuffled {
            seq.fuse(std::slice::from_ref(o)).unwrap();
        }
        prop_assert!(rel_gap(seq.information_matrix().as_slice(), a.information_matrix().as_slice()) < 1e-12);
        prop_assert!(rel_gap(seq.estimate().as_slice(), a.estimate().as_slice()) < 1e-9);
    }

    #[test]
    fn adding_a_sensor_never_increases_the_trace_of_p(
        prior in prior(),
        observations in prop::collection::vec(observation(), 1..6),
    ) {
        // P(t|t) = (Q + sum H^T R^-1 H)^-1 decreases in the Loewner order with every added
        // positive semidefinite term, so its trace (and its position block's) cannot grow.
        let mut before = prior.clone();
        for k in 1..=observations.len() {
            let after = prior.fused(&observations[..k]).unwrap();
            let (tb, ta) = (before.covariance().trace(), after.covariance().trace());
            prop_assert!(ta <= tb * (1.0 + 1e-10), "trace grew from {} to {}", tb, ta);
            let (pb, pa) = (before.position_covariance_trace(), after.position_covariance_trace());
            prop_assert!(pa <= pb * (1.0 + 1e-10), "position trace grew from {} to {}", pb, pa);
            before = after;
        }
    }
}
