//! NEES consistency of the information filter on the paper's truth: 50 seeded runs of 40
//! intervals, process noise on, two sensors 100 m from the target.

use uavflow_tracking::target::paper_process_noise;
use uavflow_tracking::{
    target::paper_start, InformationFilter, Rng, SensorModel, TargetModel, TargetTruth, TruthNoise,
};

const RUNS: usize = 50;
const STEPS: usize = 40;

/// The sensors' offsets from the true target position, each 100 m long (m).
const OFFSETS: [[f64; 2]; 2] = [[80.0, 60.0], [-60.0, 80.0]];

/// Per step, the NEES of every run; and per run, its NEES averaged over the steps.
fn nees_table() -> (Vec<[f64; RUNS]>, [f64; RUNS]) {
    let model = TargetModel::paper();
    let sensor = SensorModel::paper();
    let mut per_step = vec![[0.0; RUNS]; STEPS];
    let mut per_run = [0.0; RUNS];
    for run in 0..RUNS {
        let mut rng = Rng::seed_from_u64(0x5EED_0000 + run as u64);
        // The filter knows X_0(0) = (20, 20, 10, 15) exactly: its start X_hat(1|0) = F_0 X_0(0)
        // with P(1|0) = Q_0 is exactly the distribution of X_0(1) = F_0 X_0(0) + w_0(0).
        let x0 = paper_start();
        let mut filter =
            InformationFilter::from_mean_covariance(model.transition() * x0, paper_process_noise())
                .unwrap();
        let mut truth = TargetTruth::new(x0, TruthNoise::Sampled).unwrap();
        truth.advance(&model, &mut rng);
        for row in per_step.iter_mut() {
            let p = truth.position_m();
            let expected = filter.position_m();
            let observations: Vec<_> = OFFSETS
                .iter()
                .map(|o| {
                    let at = [p[0] + o[0], p[1] + o[1]];
                    let z = sensor.measure(at, truth.state(), &mut rng).unwrap();
                    // The filter weighs with R at the distance to its own prediction.
                    sensor.observation(z, at, expected).unwrap()
                })
                .collect();
            filter.fuse(&observations).unwrap();
            let nees = filter.nees(truth.state());
            row[run] = nees;
            per_run[run] += nees / STEPS as f64;
            filter.predict(&model).unwrap();
            truth.advance(&model, &mut rng);
        }
    }
    (per_step, per_run)
}

#[test]
fn average_nees_lies_in_the_chi_square_band() {
    let (per_step, per_run) = nees_table();
    // At each step the 50 runs are independent and a consistent filter's NEES is chi2(4), so
    // the sum over runs is chi2(200): its 2.5 % and 97.5 % quantiles are 162.73 and 241.06
    // (Wilson-Hilferty: 200 (1 - 2/1800 -+ 1.95996 sqrt(2/1800))^3), and the run average lies
    // in [162.73 / 50, 241.06 / 50] = [3.2546, 4.8212] with probability 95 %.
    // Measured with these seeds: 39 of the 40 step averages inside (3.19 at step 13 is below),
    // the averages ranging from 3.19 to 4.62. The 95 %-of-steps criterion is tight by nature:
    // a consistent filter leaves on average 2 of 40 steps outside, and with independent steps
    // at most 2 outside happens with probability 0.68 (binomial(40, 0.05)), so a change of the
    // random streams alone can fail this check; the overall test below is the robust one.
    let (lo, hi) = (162.73 / RUNS as f64, 241.06 / RUNS as f64);
    let averages: Vec<f64> = per_step
        .iter()
        .map(|r| r.iter().sum::<f64>() / RUNS as f64)
        .collect();
    let inside = averages.iter().filter(|&&a| lo <= a && a <= hi).count();
    eprintln!("per-step average NEES: {averages:.3?}");
    eprintln!("{inside} of {STEPS} steps inside [{lo:.4}, {hi:.4}]");
    assert!(
        inside * 100 >= 95 * STEPS,
        "only {inside} of {STEPS} per-step averages inside [{lo}, {hi}]: {averages:?}"
    );

    // Over all runs and steps: 2000 values of mean 4. Were the steps independent, the total
    // would be chi2(8000), quantiles 7753.98 and 8249.81 (8000 (1 - 2/72000 -+ 1.95996
    // sqrt(2/72000))^3), a band [3.8770, 4.1248] for the average. Steps of one run are
    // correlated (the velocity error decays over about sqrt(2 / 0.04) = 7 intervals), so the
    // sound band uses the 50 independent run averages: mean +- t(49, 0.975) s / sqrt(50),
    // t = 2.0096, must contain 4. Measured: overall average 3.979, run averages' sd 0.937
    // (independent steps would give sqrt(8 / 40) = 0.447), interval [3.713, 4.245]; the
    // average also lies in the independent-steps band.
    let overall = per_run.iter().sum::<f64>() / RUNS as f64;
    let s2 = per_run.iter().map(|a| (a - overall).powi(2)).sum::<f64>() / (RUNS - 1) as f64;
    let half = 2.0096 * (s2 / RUNS as f64).sqrt();
    eprintln!(
        "overall average NEES {overall:.4}; run-average sd {:.4}; 95 % interval [{:.4}, {:.4}]; \
         independent-steps band [3.8770, 4.1248]",
        s2.sqrt(),
        overall - half,
        overall + half
    );
    assert!(
        (overall - 4.0).abs() <= half,
        "overall average NEES {overall} is not consistent with 4 (+- {half})"
    );
}
