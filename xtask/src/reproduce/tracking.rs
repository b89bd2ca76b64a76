//! The paper's tracking experiments: the default mission (3 UAVs, seed 0) flown with the
//! default backend at B = 5, 6, 7, 8, 10 and 20 kbit/s under both readings of the information
//! contribution (ln, log10), and the pursuit rule (baseline (c)) at each; a table beside the
//! paper's statements, `tracking.csv`, and the figures "engobj" (normalised energy per interval
//! for every B) and "AggAssgn" (aggregator roles per interval at B = 7 kbit/s) with the CSV each
//! is drawn from. The optimised mission (ln) is flown again at each B on one channel shared by
//! the fleet (`bandwidth_scope = "shared"`).

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};
use uavflow_model::BandwidthScope;
use uavflow_sim::figures::{aggregator_timeline_svg, normalised_energy_svg, ratio_per_cycle_svg};
use uavflow_sim::record::{LinkTarget, UavRow, RULE};
use uavflow_sim::{Outcome, RunOptions, Runner, StopReason, TraceRow};
use uavflow_solvers::Backend;
use uavflow_tracking::{Information, Strategy, Tracker, TrackingConfig};

use super::quotes::Quotes;
use super::snapshots::revision;
use super::{sweep, Ctx};

/// The bandwidths flown, kbit/s (the paper's figure "engobj" shows 5 to 20 kbit/s).
pub const BANDWIDTHS_KBPS: [f64; 6] = [5.0, 6.0, 7.0, 8.0, 10.0, 20.0];

/// The aggregator timelines drawn: the paper's figure "AggAssgn" (B = 7 kbit/s, ln), and the
/// same at B = 20 kbit/s under log10, where the literal (bw) admits aggregation and two sensors
/// are needed (kbit/s, reading, file name).
pub const AGGASSGN: [(f64, Information, &str); 2] = [
    (7.0, Information::Ln, "tracking_aggassgn.svg"),
    (20.0, Information::Log10, "tracking_aggassgn_b20_log10.svg"),
];

/// The first interval of the NEES average past the start transient of hat q(1|0) = 0,
/// Q(1|0) = I.
pub const NEES_SETTLED_FROM: usize = 10;

/// The seed of every mission (target process noise and measurement noise), pinned.
pub const SEED: u64 = 0;

/// The paper's statement beside an optimised case at `b_kbps` (section "Simulation Results").
fn paper(b_kbps: f64, strategy: Strategy) -> &'static str {
    match strategy {
        Strategy::Optimal if b_kbps <= 5.0 => "no saving below 5 kbit/s (threshold)",
        Strategy::Optimal if b_kbps <= 6.0 => "saving up to 40 %",
        Strategy::Optimal => "no further gain above 6 kbit/s",
        _ => "baseline (c), not in the paper",
    }
}

/// One flown mission.
struct Flown {
    b_kbps: f64,
    information: Information,
    strategy: Strategy,
    outcome: Outcome,
    seconds: f64,
}

impl Flown {
    fn rows(&self) -> &[TraceRow] {
        &self.outcome.rows
    }

    /// A number of the tracker's summary, when the mission flew at least one interval.
    fn mission(&self, name: &str) -> Option<f64> {
        let s = &self.outcome.summary;
        (s.intervals > 0)
            .then(|| s.mission.get(name).and_then(|v| v.as_f64()))
            .flatten()
    }

    /// Intervals in which some UAV has a role `role` picks out.
    fn intervals_with(&self, role: impl Fn(&UavRow) -> bool) -> usize {
        self.rows()
            .iter()
            .filter(|r| r.uavs.iter().any(&role))
            .count()
    }

    /// Intervals with more than one sensor.
    fn multi_sensor_intervals(&self) -> usize {
        self.rows()
            .iter()
            .filter(|r| r.uavs.iter().filter(|u| !u.sensor.is_empty()).count() > 1)
            .count()
    }

    /// Share of the solved intervals whose status is `optimal` (none for a rule).
    fn optimal_share(&self) -> Option<f64> {
        let solved: Vec<&TraceRow> = self.rows().iter().filter(|r| r.status != RULE).collect();
        (!solved.is_empty()).then(|| {
            solved.iter().filter(|r| r.status == "optimal").count() as f64 / solved.len() as f64
        })
    }

    /// Total energy of the first `k` intervals, J.
    fn energy_of_first(&self, k: usize) -> f64 {
        self.rows()
            .iter()
            .take(k)
            .fold(0.0, |total, r| total + r.energy_j)
    }

    /// Average NEES over the intervals k >= `from`, past the paper's start transient.
    fn nees_mean_from(&self, from: usize) -> Option<f64> {
        let v: Vec<f64> = self
            .rows()
            .iter()
            .skip(from)
            .filter_map(|r| r.mission.get("nees").and_then(|v| v.as_f64()))
            .collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    }
}

/// The stop reason in a few words for the table.
fn short_stop(stop: &StopReason) -> String {
    match stop {
        StopReason::MissionComplete => "complete".into(),
        StopReason::BatteryDepleted { interval, uav, .. } => {
            format!("battery UAV {uav} at {interval}")
        }
        StopReason::Infeasible { interval, .. } => format!("infeasible at {interval}"),
        StopReason::LimitReached { interval, .. } => format!("limit at {interval}"),
        StopReason::Interrupted => "interrupted".into(),
        StopReason::IntervalLimit => "interval limit".into(),
    }
}

/// `text` as one CSV field (quoted when it holds a comma, a quote or a line break).
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// An optional number for the CSV (empty when absent).
fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

/// An optional number for the table, with `digits` decimals (`-` when absent).
fn show(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// Flies the default mission at `b_kbps` with `information` and `strategy`, the bandwidth
/// counted per `scope`, at the paper's base or at `bases_m`.
fn fly(
    backend: Backend,
    b_kbps: f64,
    information: Information,
    strategy: Strategy,
    scope: BandwidthScope,
    bases_m: Option<Vec<[f64; 2]>>,
) -> Result<Flown> {
    let solver = backend.solver()?;
    let mut config = TrackingConfig {
        information,
        strategy,
        bases_m,
        ..TrackingConfig::default()
    };
    config.radio.bandwidth_bps = b_kbps * 1e3;
    config.radio.bandwidth_scope = scope;
    let mut tracker = Tracker::new(config).context("building the tracking mission")?;
    let start = Instant::now();
    let outcome = Runner::new(&mut tracker, solver.as_ref())
        .options(RunOptions {
            seed: SEED,
            ..RunOptions::default()
        })
        .run()
        .with_context(|| {
            format!(
                "tracking at B = {b_kbps} kbit/s, {}, {}",
                information.name(),
                strategy.name()
            )
        })?;
    Ok(Flown {
        b_kbps,
        information,
        strategy,
        outcome,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The name of a reading in quoted values.
fn key(information: Information) -> &'static str {
    information.name()
}

/// Flies every case on `ctx.jobs` threads, prints the table, writes `out_dir/tracking.csv` and
/// the figures with their CSVs under `out_dir/figures/`, and records the quoted values
/// (`tracking.*`) in `q`.
pub fn run(ctx: &Ctx, q: &mut Quotes) -> Result<()> {
    let (root, out_dir) = (ctx.root, ctx.out_dir);
    let started = Instant::now();
    let backend = Backend::default_backend();
    let rev = revision(root);
    println!(
        "\ntracking missions (the paper's setting: 3 UAVs, 60 intervals of 1 s, 10 J each, \
         pi_min = 6, literal (bw); seed {SEED}; solver {backend}):\n"
    );
    let mut table = String::new();
    let _ = writeln!(
        table,
        "{:>8} {:<5} {:<9} {:>4} {:<22} {:>8} {:>6} {:>6} {:>6} {:>4} {:>4} {:>4} {:>5} {:>5} {:>7} {:>7} {:>7}  paper",
        "B (kb/s)",
        "info",
        "strategy",
        "k",
        "stopped",
        "E (J)",
        "E/(a)",
        "E/(b)",
        "E/(c)",
        "agg",
        "rel",
        "2+s",
        "opt",
        "met",
        "RMSE m",
        "NEES",
        format!("NEES{NEES_SETTLED_FROM}")
    );
    let mut csv = format!(
        "revision,solver,seed,bandwidth_bps,information,strategy,intervals,stop,energy_j,\
         baseline_a_j,normalised_a,baseline_b_j,normalised_b,pursuit_energy_j,normalised_c,\
         aggregator_intervals,relay_intervals,multi_sensor_intervals,optimal_share,\
         position_rmse_m,nees_mean,nees_mean_from_{NEES_SETTLED_FROM},met_min_info_share,seconds,paper\n",
    );
    let cases: Vec<(Information, f64, Strategy)> = [Information::Ln, Information::Log10]
        .into_iter()
        .flat_map(|i| BANDWIDTHS_KBPS.map(|b| (i, b)))
        .flat_map(|(i, b)| [(i, b, Strategy::Optimal), (i, b, Strategy::Direct)])
        .collect();
    let flown = sweep::map("tracking", &cases, ctx.jobs, |&(i, b, s)| {
        fly(backend, b, i, s, BandwidthScope::PerUav, None)
    })?;
    for pair in flown.chunks(2) {
        let [optimised, pursuit] = pair else {
            unreachable!("cases come in pairs")
        };
        {
            for f in [optimised, pursuit] {
                let s = &f.outcome.summary;
                let (pursuit_j, c) = match f.strategy {
                    Strategy::Optimal => {
                        // (c) over the intervals both missions flew.
                        let k = s.intervals.min(pursuit.outcome.summary.intervals);
                        let p = pursuit.energy_of_first(k);
                        let e = f.energy_of_first(k);
                        ((k > 0).then_some(p), (k > 0 && p > 0.0).then(|| e / p))
                    }
                    _ => (None, None),
                };
                let any = s.intervals > 0;
                let norm_a = any.then_some(s.normalised);
                let baseline_b = f.mission("baseline_b_j");
                let norm_b = f.mission("normalised_b");
                let agg = f.intervals_with(|u| !u.aggregator.is_empty());
                let rel = f.intervals_with(|u| !u.relay.is_empty());
                let multi = f.multi_sensor_intervals();
                let optimal = f.optimal_share();
                let rmse = f.mission("position_rmse_m");
                let nees = f.mission("nees_mean");
                let met = f.mission("met_min_info_share");
                let nees_settled = f.nees_mean_from(NEES_SETTLED_FROM);
                let statement = paper(f.b_kbps, f.strategy);
                if f.strategy == Strategy::Optimal {
                    let name = format!("tracking.{}.b{}", key(f.information), f.b_kbps);
                    for (what, v) in [
                        ("normalised_a", norm_a),
                        ("normalised_b", norm_b),
                        ("normalised_c", c),
                        ("energy_j", any.then_some(s.energy_j)),
                    ] {
                        if let Some(v) = v {
                            q.value(format!("{name}.{what}"), v);
                            if let Some(base) = what.strip_prefix("normalised_") {
                                q.value(format!("{name}.saving_{base}_pct"), 100.0 * (1.0 - v));
                            }
                        }
                    }
                    q.value(format!("{name}.intervals"), s.intervals as f64);
                    q.value(format!("{name}.aggregator_intervals"), agg as f64);
                    q.value(format!("{name}.relay_intervals"), rel as f64);
                    q.value(format!("{name}.multi_sensor_intervals"), multi as f64);
                    if let Some(r) = rmse {
                        q.value(format!("{name}.position_rmse_m"), r);
                    }
                } else {
                    q.value(
                        format!("tracking.pursuit.b{}.intervals", f.b_kbps),
                        s.intervals as f64,
                    );
                }
                let _ = writeln!(
                    table,
                    "{:>8} {:<5} {:<9} {:>4} {:<22} {:>8.4} {:>6} {:>6} {:>6} {:>4} {:>4} {:>4} {:>5} {:>5} {:>7} {:>7} {:>7}  {}",
                    f.b_kbps,
                    f.information.name(),
                    f.strategy.name(),
                    s.intervals,
                    short_stop(&s.stop),
                    s.energy_j,
                    show(norm_a, 3),
                    show(norm_b, 3),
                    show(c, 3),
                    agg,
                    rel,
                    multi,
                    show(optimal, 2),
                    show(met, 2),
                    show(rmse, 3),
                    show(nees, 2),
                    show(nees_settled, 2),
                    statement
                );
                let _ = writeln!(
                    csv,
                    "{rev},{backend},{SEED},{},{},{},{},{},{},{},{},{},{},{},{},{agg},{rel},{multi},{},{},{},{},{},{},{}",
                    f.b_kbps * 1e3,
                    f.information.name(),
                    f.strategy.name(),
                    s.intervals,
                    csv_field(&s.stop.describe()),
                    s.energy_j,
                    s.baseline_j,
                    opt(norm_a),
                    opt(baseline_b),
                    opt(norm_b),
                    opt(pursuit_j),
                    opt(c),
                    opt(optimal),
                    opt(rmse),
                    opt(nees),
                    opt(nees_settled),
                    opt(met),
                    f.seconds,
                    csv_field(statement)
                );
            }
        }
    }
    print!("{table}");
    q.block("tracking.table", format!("```text\n{table}```\n"));
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let path = out_dir.join("tracking.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "\n(a): every UAV within sensing range at the same end positions, straight to the base; \
         (b): the plan's own sensors straight to the base; (c): the pursuit mission's energy over \
         the intervals both flew.\nk: intervals flown; agg, rel: intervals with an aggregator, a \
         relay; 2+s: intervals with two or more sensors; opt: share of intervals the motion \
         search proved optimal; met: share meeting pi_min; NEES{NEES_SETTLED_FROM}: average NEES over \
         k >= {NEES_SETTLED_FROM}.\nB = 5 kbit/s: one sensor's 5 x 1024 bit exceed B h = 5000 bit, \
         so (bw) admits no plan from the first interval."
    );
    let solved: Vec<&TraceRow> = flown
        .iter()
        .filter(|f| f.strategy == Strategy::Optimal)
        .flat_map(|f| f.rows())
        .collect();
    let optimal = solved.iter().filter(|r| r.status == "optimal").count();
    println!(
        "optimised intervals proven optimal: {optimal} of {} ({:.1} %); the rest `feasible` with a bound",
        solved.len(),
        100.0 * optimal as f64 / solved.len().max(1) as f64
    );
    q.value("tracking.optimal_intervals", optimal as f64);
    q.value("tracking.solved_intervals", solved.len() as f64);
    println!("wrote {}", path.display());
    figures(out_dir, &flown)?;
    shared(ctx, backend, &flown, q)?;
    second_base(backend, &flown, q)?;
    println!(
        "tracking: {} missions in {:.1} s (docs/tracking.md discusses the differences)",
        flown.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Flies the optimised mission (ln) at every B of [`BANDWIDTHS_KBPS`] on one channel shared by
/// the fleet, prints it beside the per-UAV mission of `flown`, and records
/// `tracking.ln.b*.shared.*` in `q`.
fn shared(ctx: &Ctx, backend: Backend, flown: &[Flown], q: &mut Quotes) -> Result<()> {
    let flown_shared = sweep::map("tracking shared", &BANDWIDTHS_KBPS, ctx.jobs, |&b| {
        fly(
            backend,
            b,
            Information::Ln,
            Strategy::Optimal,
            BandwidthScope::Shared,
            None,
        )
    })?;
    println!(
        "\none channel shared by the fleet (ln, optimised; per UAV beside it):\n{:>8} {:>4} {:>6} {:>4} {:>4} {:>6} {:>6}",
        "B (kb/s)", "k", "E/(a)", "agg", "rel", "k/uav", "E/(a)"
    );
    for f in &flown_shared {
        let s = &f.outcome.summary;
        let name = format!("tracking.ln.b{}.shared", f.b_kbps);
        let norm = (s.intervals > 0).then_some(s.normalised);
        let agg = f.intervals_with(|u| !u.aggregator.is_empty());
        let rel = f.intervals_with(|u| !u.relay.is_empty());
        q.value(format!("{name}.intervals"), s.intervals as f64);
        q.value(format!("{name}.aggregator_intervals"), agg as f64);
        q.value(format!("{name}.relay_intervals"), rel as f64);
        if let Some(v) = norm {
            q.value(format!("{name}.normalised_a"), v);
        }
        let per_uav = flown.iter().find(|p| {
            p.b_kbps == f.b_kbps
                && p.information == Information::Ln
                && p.strategy == Strategy::Optimal
        });
        let (k, n) = per_uav.map_or((None, None), |p| {
            let s = &p.outcome.summary;
            (Some(s.intervals), (s.intervals > 0).then_some(s.normalised))
        });
        println!(
            "{:>8} {:>4} {:>6} {:>4} {:>4} {:>6} {:>6}",
            f.b_kbps,
            s.intervals,
            show(norm, 4),
            agg,
            rel,
            k.map_or("-".into(), |k| k.to_string()),
            show(n, 4)
        );
    }
    Ok(())
}

/// The second base station of the extra run, m: on the target's way, which it passes about
/// 28 s into the mission.
pub const SECOND_BASE_M: [f64; 2] = [300.0, 450.0];

/// Flies the optimised mission (ln, 20 kbit/s, per UAV) with a second base at
/// [`SECOND_BASE_M`], prints it beside the one-base mission of `flown`, and records
/// `tracking.ln.b20.bases2.*` in `q`.
fn second_base(backend: Backend, flown: &[Flown], q: &mut Quotes) -> Result<()> {
    let f = fly(
        backend,
        20.0,
        Information::Ln,
        Strategy::Optimal,
        BandwidthScope::PerUav,
        Some(vec![[0.0, 0.0], SECOND_BASE_M]),
    )?;
    let s = &f.outcome.summary;
    let optimal = f.rows().iter().filter(|r| r.status == "optimal").count();
    let second = f
        .rows()
        .iter()
        .filter(|r| r.links.iter().any(|l| l.to == LinkTarget::ListedBase(1)))
        .count();
    let name = "tracking.ln.b20.bases2";
    q.value(format!("{name}.intervals"), s.intervals as f64);
    q.value(format!("{name}.optimal_intervals"), optimal as f64);
    q.value(format!("{name}.second_base_intervals"), second as f64);
    if s.intervals > 0 {
        q.value(format!("{name}.energy_j"), s.energy_j);
    }
    let one = flown.iter().find(|p| {
        p.b_kbps == 20.0 && p.information == Information::Ln && p.strategy == Strategy::Optimal
    });
    println!(
        "
a second base at ({}, {}) m (ln, optimised, 20 kbit/s): {} intervals, {optimal} proven optimal, {second} with a link into it; E = {:.4} J against {} J with one base",
        SECOND_BASE_M[0],
        SECOND_BASE_M[1],
        s.intervals,
        s.energy_j,
        one.map_or("-".into(), |p| format!("{:.4}", p.outcome.summary.energy_j)),
    );
    Ok(())
}

/// The label of an optimised mission in the "engobj" figure.
fn label(f: &Flown) -> String {
    let s = &f.outcome.summary;
    if s.intervals == 0 {
        format!("B = {} kbit/s: {}", f.b_kbps, short_stop(&s.stop))
    } else {
        format!("B = {} kbit/s", f.b_kbps)
    }
}

/// Writes `figures/tracking_engobj.svg` (ln) and `figures/tracking_engobj_log10.svg` with
/// `tracking_engobj.csv`, and the [`AGGASSGN`] timelines with `tracking_aggassgn.csv`.
fn figures(out_dir: &Path, flown: &[Flown]) -> Result<()> {
    let dir = out_dir.join("figures");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let optimised = |i: Information| {
        flown
            .iter()
            .filter(move |f| f.strategy == Strategy::Optimal && f.information == i)
    };
    let mut csv = String::from(
        "information,bandwidth_bps,interval,energy_j,baseline_j,normalised,baseline_b_j\n",
    );
    for f in flown.iter().filter(|f| f.strategy == Strategy::Optimal) {
        for r in f.rows() {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{}",
                f.information.name(),
                f.b_kbps * 1e3,
                r.interval,
                r.energy_j,
                r.baseline_j,
                r.normalised,
                r.mission
                    .get("baseline_b_j")
                    .and_then(|v| v.as_f64())
                    .unwrap_or(f64::NAN)
            );
        }
    }
    let path = dir.join("tracking_engobj.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    for (information, file) in [
        (Information::Ln, "tracking_engobj.svg"),
        (Information::Log10, "tracking_engobj_log10.svg"),
    ] {
        let labels: Vec<(String, &Flown)> = optimised(information).map(|f| (label(f), f)).collect();
        let runs: Vec<(&str, &[TraceRow])> =
            labels.iter().map(|(l, f)| (l.as_str(), f.rows())).collect();
        let path = dir.join(file);
        normalised_energy_svg(&path, &runs)
            .with_context(|| format!("drawing {}", path.display()))?;
        println!("wrote {} ({} reading)", path.display(), information.name());
    }
    // The same figure against baseline (b), the plan's own sensors straight to the base: what
    // relaying and aggregation save, without the part that comes from choosing fewer sensors.
    let against_b: Vec<(String, Vec<(usize, f64)>)> = optimised(Information::Ln)
        .map(|f| {
            let points = f
                .rows()
                .iter()
                .map(|r| {
                    let b = r
                        .mission
                        .get("baseline_b_j")
                        .and_then(|v| v.as_f64())
                        .unwrap_or(f64::NAN);
                    (r.interval, r.energy_j / b)
                })
                .collect();
            (label(f), points)
        })
        .collect();
    let series: Vec<(&str, Vec<(usize, f64)>)> = against_b
        .iter()
        .map(|(l, p)| (l.as_str(), p.clone()))
        .collect();
    let path = dir.join("tracking_engobj_b.svg");
    ratio_per_cycle_svg(
        &path,
        "Total energy per decision cycle against baseline (b), the plan's sensors direct",
        "energy / baseline (b)",
        &series,
    )
    .with_context(|| format!("drawing {}", path.display()))?;
    println!("wrote {} (ln reading, baseline (b))", path.display());
    let mut csv = String::from("information,bandwidth_bps,interval,uav,aggregator,relay,sensor\n");
    for (b_kbps, information, file) in AGGASSGN {
        let Some(agg) = optimised(information).find(|f| f.b_kbps == b_kbps) else {
            continue;
        };
        for r in agg.rows() {
            for (i, u) in r.uavs.iter().enumerate() {
                let _ = writeln!(
                    csv,
                    "{},{},{},{i},{},{},{}",
                    information.name(),
                    b_kbps * 1e3,
                    r.interval,
                    u8::from(!u.aggregator.is_empty()),
                    u8::from(!u.relay.is_empty()),
                    u8::from(!u.sensor.is_empty())
                );
            }
        }
        let path = dir.join(file);
        aggregator_timeline_svg(&path, agg.rows(), agg.outcome.summary.info.uavs)
            .with_context(|| format!("drawing {}", path.display()))?;
        println!(
            "wrote {} (B = {b_kbps} kbit/s, {}; {} intervals with an aggregator)",
            path.display(),
            information.name(),
            agg.intervals_with(|u| !u.aggregator.is_empty())
        );
    }
    let path = dir.join("tracking_aggassgn.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "wrote {} and {} (the data of the figures)",
        dir.join("tracking_engobj.csv").display(),
        path.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_are_quoted_when_needed() {
        assert_eq!(csv_field("mission complete"), "mission complete");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }

    #[test]
    fn the_papers_statements_follow_the_bandwidth() {
        assert_eq!(
            paper(5.0, Strategy::Optimal),
            "no saving below 5 kbit/s (threshold)"
        );
        assert_eq!(paper(6.0, Strategy::Optimal), "saving up to 40 %");
        assert_eq!(
            paper(20.0, Strategy::Optimal),
            "no further gain above 6 kbit/s"
        );
        assert_eq!(
            paper(7.0, Strategy::Direct),
            "baseline (c), not in the paper"
        );
    }
}
