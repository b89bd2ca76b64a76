//! Criterion benchmark of every compiled backend on seeded snapshots: 3, 5, 8 and 10 UAVs with
//! 1, 2 and 3 data types (`BandwidthRegime::Tight`, free batteries, seed 1; the instances named
//! `nNN-tM-tightbw-nobat-s1` in `cargo xtask bench`), one benchmark group per snapshot with one
//! member per backend.
//!
//! Each backend first solves each snapshot once with a 2 s limit; a refusal (`TooLarge`), an
//! error, or a solve that is not proven within 2 s skips that member, with the reason printed.
//! The probe's status, time and node count are printed too, so the output shows nodes beside
//! the times. Run with `cargo bench -p uavflow-solvers --features highs --bench backends`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode};
use uavflow_solvers::{Backend, SolveError, SolveOptions, Status};
use uavflow_testkit::{seeded_problem, BandwidthRegime, Family};

/// Fleet sizes, UAVs.
const SIZES: [usize; 4] = [3, 5, 8, 10];
/// Numbers of data types.
const TYPES: [usize; 3] = [1, 2, 3];
/// Longest probe solve, s, for a backend to be measured on a snapshot.
const MAX_SECONDS: f64 = 2.0;

fn backends(c: &mut Criterion) {
    let options = SolveOptions::default()
        .with_threads(1)
        .and_then(|o| o.with_time_limit_s(MAX_SECONDS))
        .expect("one thread and a 2 s limit are valid options");
    for n in SIZES {
        for m in TYPES {
            let family = Family {
                uavs: n,
                types: m,
                sensor_choice: false,
                bandwidth: BandwidthRegime::Tight,
                binding_batteries: false,
            };
            let problem = seeded_problem(family, 1);
            let id = format!("n{n:02}-t{m}-tightbw-nobat-s1");
            let mut group = c.benchmark_group(&id);
            group
                .sampling_mode(SamplingMode::Flat)
                .sample_size(10)
                .warm_up_time(Duration::from_millis(200))
                .measurement_time(Duration::from_secs(1));
            for backend in Backend::exact() {
                let solver = match backend.solver() {
                    Ok(s) => s,
                    Err(e) => {
                        eprintln!("{id} {backend}: skipped ({e})");
                        continue;
                    }
                };
                let start = Instant::now();
                let probe = solver.solve(&problem, &options);
                let seconds = start.elapsed().as_secs_f64();
                match probe {
                    Err(SolveError::TooLarge { message, .. }) => {
                        eprintln!("{id} {backend}: skipped, too large ({message})");
                        continue;
                    }
                    Err(e) => {
                        eprintln!("{id} {backend}: skipped, error ({e})");
                        continue;
                    }
                    Ok(s)
                        if !matches!(s.status(), Status::Optimal | Status::Infeasible)
                            || seconds > MAX_SECONDS =>
                    {
                        eprintln!(
                            "{id} {backend}: skipped, not proven within {MAX_SECONDS} s ({} after {seconds:.2} s)",
                            s.status()
                        );
                        continue;
                    }
                    Ok(s) => eprintln!(
                        "{id} {backend}: {} in {:.3} ms, {} nodes",
                        s.status(),
                        seconds * 1e3,
                        s.stats().nodes
                    ),
                }
                group.bench_with_input(
                    BenchmarkId::from_parameter(backend.name()),
                    &problem,
                    |b, p| b.iter(|| solver.solve(black_box(p), &options)),
                );
            }
            group.finish();
        }
    }
}

criterion_group!(benches, backends);
criterion_main!(benches);
