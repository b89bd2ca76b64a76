//! Single prediction and estimation steps of the information filter against values worked out
//! by hand, and the information contribution against the model's `Target::info_gain`.

use approx::assert_relative_eq;
use uavflow_model::{InfoBase, Target};
use uavflow_tracking::nalgebra::{DMatrix, DVector};
use uavflow_tracking::{
    info_contribution, InformationFilter, Observation, SensorModel, State, StateMatrix,
    TargetModel, TrackingError,
};

/// Asserts that `a` and `b` agree entry by entry within `eps`.
fn assert_close(a: &[f64], b: &[f64], eps: f64) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= eps,
            "entry {k}: {x} vs {y} (tolerance {eps})\n{a:?}\n{b:?}"
        );
    }
}

/// The paper's sensor's observation of `z` with R at distance `d_m`.
fn observation_at(d_m: f64, z: [f64; 2]) -> Observation {
    let r = SensorModel::paper().noise_covariance(d_m).unwrap();
    Observation::new(DVector::from_column_slice(&z), r).unwrap()
}

#[test]
fn paper_prediction_from_the_paper_start() {
    // P(1|0) = Q(1|0)^-1 = I. F_0 I F_0^T = F_0 F_0^T; per axis (position, velocity) F_0 is
    // [[1, 1], [0, 1]], so F_0 F_0^T = [[1 + 1, 1], [1, 1]] = [[2, 1], [1, 1]]; adding Q_0's
    // (2, 0.04) gives P(2|1) = [[4, 1], [1, 1.04]] per axis, the x and y axes uncoupled.
    // det = 4 * 1.04 - 1 = 3.16, so Q(2|1) = [[1.04, -1], [-1, 4]] / 3.16 per axis:
    // 0.329113924..., -0.316455696..., 1.265822784...; hat q(2|1) = Q(2|1) F_0 P(1|0) 0 = 0.
    let mut f = InformationFilter::paper();
    f.predict(&TargetModel::paper()).unwrap();
    let q = f.information_matrix();
    let det = 3.16;
    #[rustfmt::skip]
    let expect = StateMatrix::new(
        1.04 / det, 0.0,        -1.0 / det, 0.0,
        0.0,        1.04 / det, 0.0,        -1.0 / det,
        -1.0 / det, 0.0,        4.0 / det,  0.0,
        0.0,        -1.0 / det, 0.0,        4.0 / det,
    );
    assert_close(q.as_slice(), expect.as_slice(), 1e-14);
    assert_relative_eq!(q[(0, 0)], 0.329_113_924_050_632_9, epsilon = 1e-15);
    assert_eq!(*f.information_vector(), State::zeros());
    #[rustfmt::skip]
    let p = StateMatrix::new(
        4.0, 0.0, 1.0,  0.0,
        0.0, 4.0, 0.0,  1.0,
        1.0, 0.0, 1.04, 0.0,
        0.0, 1.0, 0.0,  1.04,
    );
    assert_close(f.covariance().as_slice(), p.as_slice(), 1e-13);
    // tr of the position block: 4 + 4.
    assert_relative_eq!(f.position_covariance_trace(), 8.0, epsilon = 1e-13);
}

#[test]
fn prediction_of_a_known_mean() {
    // hat X(1|1) = (20, 20, 10, 15), P(1|1) = I, so hat q(1|1) = hat X. F_0 hat X =
    // (30, 35, 10, 15) and P(2|1) as above. hat q(2|1) = Q(2|1) (30, 35, 10, 15):
    // x axis: (1.04 * 30 - 10, -30 + 4 * 10) / 3.16 = (21.2, 10) / 3.16 = (6.708860..., 3.164556...)
    // y axis: (1.04 * 35 - 15, -35 + 4 * 15) / 3.16 = (21.4, 25) / 3.16 = (6.772151..., 7.911392...)
    let model = TargetModel::paper();
    let mut f = InformationFilter::from_mean_covariance(
        State::new(20.0, 20.0, 10.0, 15.0),
        StateMatrix::identity(),
    )
    .unwrap();
    assert_close(
        f.information_vector().as_slice(),
        State::new(20.0, 20.0, 10.0, 15.0).as_slice(),
        1e-13,
    );
    assert_eq!(f.predicted_position_m(&model), [30.0, 35.0]);
    f.predict(&model).unwrap();
    let q = f.information_vector();
    assert_relative_eq!(q[0], 21.2 / 3.16, epsilon = 1e-12);
    assert_relative_eq!(q[1], 21.4 / 3.16, epsilon = 1e-12);
    assert_relative_eq!(q[2], 10.0 / 3.16, epsilon = 1e-12);
    assert_relative_eq!(q[3], 25.0 / 3.16, epsilon = 1e-12);
    assert_relative_eq!(q[0], 6.708_860_759_493_67, epsilon = 1e-12);
    assert_close(
        f.estimate().as_slice(),
        State::new(30.0, 35.0, 10.0, 15.0).as_slice(),
        1e-12,
    );
}

#[test]
fn estimation_with_one_and_two_sensors() {
    // One sensor at 100 m: R = 1e-6 * 100^2 I = 0.01 I, R^-1 = 100 I. From hat q(1|0) = 0,
    // Q(1|0) = I and Z = (21, 19):
    // (es2) Q(1|1) = I + diag(100, 100, 0, 0) = diag(101, 101, 1, 1);
    // (es1) hat q(1|1) = 0 + 100 (21, 19, 0, 0) = (2100, 1900, 0, 0);
    // hat X = (2100 / 101, 1900 / 101, 0, 0) = (20.792079..., 18.811881..., 0, 0).
    let prior = InformationFilter::paper();
    let one = prior.fused(&[observation_at(100.0, [21.0, 19.0])]).unwrap();
    assert_close(
        one.information_matrix().as_slice(),
        StateMatrix::from_diagonal(&State::new(101.0, 101.0, 1.0, 1.0)).as_slice(),
        1e-12,
    );
    assert_close(
        one.information_vector().as_slice(),
        State::new(2100.0, 1900.0, 0.0, 0.0).as_slice(),
        1e-10,
    );
    assert_relative_eq!(one.estimate()[0], 20.792_079_207_920_79, epsilon = 1e-12);
    assert_relative_eq!(one.estimate()[1], 18.811_881_188_118_81, epsilon = 1e-12);
    // P_xx + P_yy = 2 / 101.
    assert_relative_eq!(
        one.position_covariance_trace(),
        2.0 / 101.0,
        epsilon = 1e-15
    );

    // A second sensor at 200 m: R = 1e-6 * 200^2 I = 0.04 I, R^-1 = 25 I, Z = (22, 18).
    // (es2n) Q = diag(1 + 100 + 25, ..) = diag(126, 126, 1, 1);
    // (es1n) hat q = (2100 + 25 * 22, 1900 + 25 * 18, 0, 0) = (2650, 2350, 0, 0);
    // hat X = (2650 / 126, 2350 / 126) = (21.031746..., 18.650793...).
    let both = [
        observation_at(100.0, [21.0, 19.0]),
        observation_at(200.0, [22.0, 18.0]),
    ];
    let two = prior.fused(&both).unwrap();
    assert_close(
        two.information_matrix().as_slice(),
        StateMatrix::from_diagonal(&State::new(126.0, 126.0, 1.0, 1.0)).as_slice(),
        1e-12,
    );
    assert_close(
        two.information_vector().as_slice(),
        State::new(2650.0, 2350.0, 0.0, 0.0).as_slice(),
        1e-10,
    );
    assert_relative_eq!(two.estimate()[0], 21.031_746_031_746_03, epsilon = 1e-12);
    assert_relative_eq!(two.estimate()[1], 18.650_793_650_793_65, epsilon = 1e-12);
    // Fusing both at once or one after the other is the same sum of informations.
    let sequential = one.fused(&both[1..]).unwrap();
    assert_close(
        sequential.information_matrix().as_slice(),
        two.information_matrix().as_slice(),
        1e-12,
    );
    assert_close(
        sequential.information_vector().as_slice(),
        two.information_vector().as_slice(),
        1e-10,
    );
}

#[test]
fn no_sensor_leaves_the_prediction() {
    let mut f = InformationFilter::paper();
    f.predict(&TargetModel::paper()).unwrap();
    let before = f.clone();
    f.fuse(&[]).unwrap();
    assert_eq!(f, before);
}

#[test]
fn nees_by_hand() {
    // hat X = 0, P = diag(1, 1, 4, 4): for X = (1, 2, 2, 0) the NEES is
    // 1^2 / 1 + 2^2 / 1 + 2^2 / 4 + 0 = 1 + 4 + 1 = 6.
    let f = InformationFilter::from_mean_covariance(
        State::zeros(),
        StateMatrix::from_diagonal(&State::new(1.0, 1.0, 4.0, 4.0)),
    )
    .unwrap();
    assert_relative_eq!(
        f.nees(&State::new(1.0, 2.0, 2.0, 0.0)),
        6.0,
        epsilon = 1e-14
    );
    assert_eq!(f.nees(&State::zeros()), 0.0);
}

#[test]
fn refused_steps_leave_the_filter_unchanged() {
    // F = 0 and Q_0 = 0 give P(t+1|t) = 0, which is not positive definite.
    let degenerate = TargetModel::new(StateMatrix::zeros(), StateMatrix::zeros()).unwrap();
    let mut f = InformationFilter::paper();
    let before = f.clone();
    assert!(matches!(
        f.predict(&degenerate),
        Err(TrackingError::NotPositiveDefinite { .. })
    ));
    assert_eq!(f, before);
    // Priors that are not positive definite are refused.
    assert!(InformationFilter::from_information(State::zeros(), StateMatrix::zeros()).is_err());
    let mut asym = StateMatrix::identity();
    asym[(0, 1)] = 0.5;
    assert!(InformationFilter::from_mean_covariance(State::zeros(), asym).is_err());
    assert!(InformationFilter::from_information(
        State::new(f64::NAN, 0.0, 0.0, 0.0),
        StateMatrix::identity()
    )
    .is_err());
}

#[test]
fn state_round_trips_through_json() {
    let mut f = InformationFilter::paper();
    f.fuse(&[observation_at(150.0, [20.5, 19.5])]).unwrap();
    f.predict(&TargetModel::paper()).unwrap();
    let json = serde_json::to_string(&f.state()).unwrap();
    let back = InformationFilter::from_state(&serde_json::from_str(&json).unwrap()).unwrap();
    assert_eq!(back, f);
    assert_eq!(back.estimate(), f.estimate());
}

/// The model's view of the paper's target with the logarithm `base`.
fn model_target(base: InfoBase) -> Target {
    Target {
        position: [0.0, 0.0],
        sensing_range_m: 200.0,
        noise_coeff: 1e-6,
        noise_exponent: 2.0,
        observed_dims: 2,
        information: base,
        min_info: 6.0,
    }
}

#[test]
fn info_contribution_matches_the_model() {
    let sensor = SensorModel::paper();
    for base in [InfoBase::Ln, InfoBase::Log10] {
        let target = model_target(base);
        for d in [0.0, 0.5, 1.0, 7.3, 100.0, 223.13, 500.0, 5000.0] {
            let r = sensor.noise_covariance(d).unwrap();
            let ours = info_contribution(&r, base).unwrap();
            assert_relative_eq!(
                ours,
                target.info_gain(d),
                max_relative = 1e-12,
                epsilon = 1e-12
            );
        }
    }
    // By hand: at 100 m R = 0.01 I, tr log(R^-1) = 2 ln 100 = 9.2103...; base 10: 2 * 2 = 4.
    let r = sensor.noise_covariance(100.0).unwrap();
    assert_relative_eq!(
        info_contribution(&r, InfoBase::Ln).unwrap(),
        9.210_340_371_976_184,
        epsilon = 1e-12
    );
    assert_relative_eq!(
        info_contribution(&r, InfoBase::Log10).unwrap(),
        4.0,
        epsilon = 1e-12
    );
}

#[test]
fn info_contribution_of_a_general_covariance() {
    // R = [[2, 1], [1, 2]] has eigenvalues 3 and 1: tr log(R^-1) = -(ln 3 + ln 1) = -ln 3.
    let r = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 2.0]);
    assert_relative_eq!(
        info_contribution(&r, InfoBase::Ln).unwrap(),
        -(3f64.ln()),
        epsilon = 1e-14
    );
    // R = diag(0.5, 0.25, 0.1): -ln(0.5 * 0.25 * 0.1) = ln 80.
    let r = DMatrix::from_diagonal(&DVector::from_vec(vec![0.5, 0.25, 0.1]));
    assert_relative_eq!(
        info_contribution(&r, InfoBase::Ln).unwrap(),
        80f64.ln(),
        epsilon = 1e-14
    );
    assert!(info_contribution(&DMatrix::zeros(2, 2), InfoBase::Ln).is_err());
    assert!(info_contribution(&DMatrix::identity(2, 3), InfoBase::Ln).is_err());
    assert!(info_contribution(&DMatrix::identity(5, 5), InfoBase::Ln).is_err());
}
