//! On a static target the information filter is batch weighted least squares: with F = I,
//! Q_0 = 0 and a vague prior, the estimate after all measurements is
//! (sum R_i^-1)^-1 sum R_i^-1 z_i.

use uavflow_tracking::{
    distance_m, InformationFilter, Rng, SensorModel, State, StateMatrix, TargetModel, TargetTruth,
    TruthNoise,
};

#[test]
fn static_target_filter_equals_weighted_least_squares() {
    // The truth stands still (F = I, Q_0 = 0, noise-free) at (120, -40) m.
    let model = TargetModel::new(StateMatrix::identity(), StateMatrix::zeros()).unwrap();
    let mut truth = TargetTruth::new(State::new(120.0, -40.0, 0.0, 0.0), TruthNoise::Off).unwrap();
    let sensor = SensorModel::paper();
    // Five sensors 30 m to about 420 m away; R_i = 1e-6 d_i^2 I ranges from 9e-4 to 0.18 m^2.
    let sensors = [
        [150.0, -40.0],
        [120.0, 60.0],
        [-100.0, 100.0],
        [400.0, 250.0],
        [0.0, 0.0],
    ];
    // Vague prior: hat q(1|0) = 0, Q(1|0) = eps I. After the measurements the position block
    // is Q = eps I + W I, W = sum_i 1 / r_i, and hat q = sum_i z_i / r_i, so
    // hat x = sum_i z_i / r_i / (eps + W) = hat x_wls * W / (eps + W): the relative gap to
    // least squares is eps / (eps + W) < eps / W. With 60 steps of 1 to 5 sensors,
    // W > 60 / 0.18 = 333 1/m^2, so eps = 1e-12 gives a gap below 3e-15, far under 1e-9; the
    // predictions (F = I, Q_0 = 0) leave P unchanged, P(t+1|t) = P(t|t).
    let eps = 1e-12;
    let mut filter =
        InformationFilter::from_information(State::zeros(), StateMatrix::identity() * eps).unwrap();
    let mut rng = Rng::seed_from_u64(31);
    let (mut w_sum, mut wz_sum) = (0.0, [0.0, 0.0]);
    for step in 0..60 {
        // A changing subset: sensors step % 5, ..., (step % 5) + k, k = 1 + step % 5.
        let count = 1 + step % 5;
        let mut observations = Vec::new();
        for k in 0..count {
            let at = sensors[(step + k) % sensors.len()];
            let z = sensor.measure(at, truth.state(), &mut rng).unwrap();
            // The known R at the true distance.
            let d = distance_m(at, truth.position_m());
            let r = 1e-6 * d * d;
            w_sum += 1.0 / r;
            wz_sum[0] += z[0] / r;
            wz_sum[1] += z[1] / r;
            observations.push(
                uavflow_tracking::Observation::new(z, sensor.noise_covariance(d).unwrap()).unwrap(),
            );
        }
        filter.fuse(&observations).unwrap();
        let before = *filter.information_matrix();
        filter.predict(&model).unwrap();
        truth.advance(&model, &mut rng);
        // The identity prediction: Q(t+1|t) = Q(t|t) to rounding.
        let after = filter.information_matrix();
        for i in 0..4 {
            assert!((after[(i, i)] - before[(i, i)]).abs() <= 1e-12 * before[(i, i)]);
        }
    }
    let wls = [wz_sum[0] / w_sum, wz_sum[1] / w_sum];
    let est = filter.position_m();
    for axis in 0..2 {
        let rel = (est[axis] - wls[axis]).abs() / wls[axis].abs();
        assert!(
            rel < 1e-9,
            "axis {axis}: filter {} vs WLS {} (rel {rel:e})",
            est[axis],
            wls[axis]
        );
    }
    // The WLS variance 1 / W per axis is the filter's position variance.
    let p = filter.covariance();
    assert!((p[(0, 0)] * w_sum - 1.0).abs() < 1e-9 && (p[(1, 1)] * w_sum - 1.0).abs() < 1e-9);
    // The velocity is never observed: its estimate stays the prior's 0 with variance 1 / eps.
    assert!(filter.estimate()[2].abs() < 1e-9 && (p[(2, 2)] * eps - 1.0).abs() < 1e-9);
    // And the estimate is close to the truth: 1 / sqrt(W) is at most 0.055 m per axis.
    assert!(distance_m(est, truth.position_m()) < 5.0 / w_sum.sqrt());
}
