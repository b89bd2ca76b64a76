//! `cargo xtask compare`: the network lifetime of every strategy. The paper's survey and its
//! tracking mission (as `cargo xtask reproduce`'s strategies part flies them) with finite
//! batteries under every strategy of [`Strategy::ALL`], each flown until its last UAV is out of
//! energy (LND) or the mission ends; the table (energy, FND, HND, LND, the data delivered to the
//! base before each, the tracking RMSE) as `compare.csv` and markdown, the figures (UAVs alive,
//! cumulative energy, data delivered, over mission time) and the values `docs/strategies.md`
//! quotes (`compare.*`), checked with `--check` as the reproduction checks its own.

mod figures;
mod table;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use uavflow_mapping::Survey;
use uavflow_mission::Mission;
use uavflow_protocols::Strategy;
use uavflow_sim::{Outcome, RunOptions, Until};
use uavflow_solvers::Backend;
use uavflow_tracking::Tracker;

use crate::provenance::revision;
use crate::reproduce::quotes::{self, Quotes};
use crate::reproduce::strategies::{fly_mission, mapping_config, tracking_config, Case};
use crate::reproduce::{sweep, Ctx};

/// Initial energy e_i(0) of every UAV in the survey, J: about 106 intervals of the mean UAV's
/// direct-transmission energy (docs/strategies.md), so that under every strategy the fleet runs
/// out well before the 719-interval survey ends.
pub const MAPPING_BATTERY_J: f64 = 100_000.0;

/// Initial energy e_i(0) of every UAV in tracking, J: the paper's own value.
pub const TRACKING_BATTERY_J: f64 = 10.0;

/// Most intervals a tracking run may fly, h each (the paper's mission flies 60): the target
/// keeps moving and the UAVs keep following it until LND.
pub const TRACKING_MAX_INTERVALS: usize = 2000;

/// The missions, in the order they are flown and printed.
pub const MISSIONS: [&str; 2] = ["mapping", "tracking"];

const USAGE: &str =
    "cargo xtask compare [--out DIR] [--only mapping|tracking] [--jobs N] [--check | --refresh]";

/// One flight of the comparison: a mission with a strategy, with the finite batteries of the
/// comparison, or (the reference) without a battery limit over the paper's mission length.
#[derive(Debug, Clone, Copy)]
struct Run {
    case: Case,
    finite: bool,
}

/// What a flight gives, with the constants its numbers need.
pub struct Flown {
    /// The mission and strategy.
    pub case: Case,
    /// The runner's outcome.
    pub outcome: Outcome,
    /// Fleet size n.
    pub uavs: usize,
    /// Packet size L, bit.
    pub packet_bits: f64,
    /// Decision interval h, s.
    pub interval_s: f64,
    /// Packets every sensor senses per type and interval, lambda_bar.
    pub sensing_rate_packets: f64,
    /// Initial energy of every UAV, J (`None`: no limit).
    pub battery_j: Option<f64>,
}

/// Runs the task; `args` may hold `--out DIR`, `--only MISSION`, `--jobs N`, `--check` and
/// `--refresh`.
pub fn run(args: &[String]) -> Result<()> {
    let started = Instant::now();
    let root = crate::provenance::root();
    let mut out_dir = root.join("target/compare");
    let mut only: Option<String> = None;
    let mut jobs = sweep::default_jobs();
    let mut check = false;
    let mut refresh = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => out_dir = PathBuf::from(it.next().context("--out needs a directory")?),
            "--only" => {
                let m = it.next().context("--only needs a mission")?;
                if !MISSIONS.contains(&m.as_str()) {
                    bail!(
                        "unknown mission `{m}` for --only (one of {})",
                        MISSIONS.join(", ")
                    );
                }
                only = Some(m.clone());
            }
            "--jobs" => jobs = sweep::parse_jobs(it.next())?,
            "--check" => check = true,
            "--refresh" => refresh = true,
            other => bail!("unknown option `{other}`\nusage: {USAGE}"),
        }
    }
    let missions: Vec<&str> = MISSIONS
        .into_iter()
        .filter(|m| only.as_deref().is_none_or(|o| o == *m))
        .collect();
    let mut q = Quotes::default();
    let ctx = Ctx {
        root: &root,
        out_dir: &out_dir,
        jobs,
    };
    let svgs = flights(&ctx, &missions, &mut q)?;
    let path = out_dir.join("quoted.json");
    q.write(&path)?;
    if check || refresh {
        let prefixes: Vec<String> = missions.iter().map(|m| format!("compare.{m}.")).collect();
        let prefixes: Vec<&str> = prefixes.iter().map(String::as_str).collect();
        let docs_figures = root.join("docs/figures");
        let stale = figures::compare_copies(&svgs, &docs_figures, refresh)?;
        let quoted = quotes::check(&root, &q, &prefixes, refresh);
        if !stale.is_empty() {
            bail!(
                "{} figures in docs/figures differ from what the code draws (`cargo xtask \
                 compare --refresh` copies them): {}{}",
                stale.len(),
                stale.join(", "),
                quoted.err().map_or(String::new(), |e| format!("\n{e:#}"))
            );
        }
        quoted?;
    }
    println!(
        "compare: {:.1} s with {jobs} threads",
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The comparison as a part of `cargo xtask reproduce`: every mission, its values in `q`, its
/// files under `ctx.out_dir`.
pub fn part(ctx: &Ctx, q: &mut Quotes) -> Result<()> {
    flights(ctx, &MISSIONS, q).map(|_| ())
}

/// Flies every strategy of `missions` (and each mission's reference) on `ctx.jobs` threads,
/// prints the tables, writes `compare.csv` and the figures under `ctx.out_dir`, records the
/// values in `q`; the figures' paths.
fn flights(ctx: &Ctx, missions: &[&str], q: &mut Quotes) -> Result<Vec<PathBuf>> {
    let figures_dir = ctx.out_dir.join("figures");
    std::fs::create_dir_all(&figures_dir)
        .with_context(|| format!("creating {}", figures_dir.display()))?;
    let backend = Backend::default_backend();
    let runs: Vec<Run> = missions
        .iter()
        .flat_map(|&m| {
            let case = move |s| match m {
                "mapping" => Case::Mapping(s),
                _ => Case::Tracking(s),
            };
            Strategy::ALL
                .into_iter()
                .map(move |s| Run {
                    case: case(s),
                    finite: true,
                })
                .chain(std::iter::once(Run {
                    case: case(Strategy::Direct),
                    finite: false,
                }))
        })
        .collect();
    println!(
        "\ncompare: {} missions ({}) with every strategy ({}), finite batteries, until the last \
         UAV is out (solver {backend} for `optimal`), on {} threads",
        runs.len(),
        missions.join(", "),
        Strategy::ALL.map(Strategy::name).join(", "),
        ctx.jobs,
    );
    let flown = sweep::map("compare", &runs, ctx.jobs, |&r| fly(backend, r))?;
    let mut svgs = Vec::new();
    let mut csv = format!("revision,solver,{}", table::CSV_HEADER);
    let rev = revision(ctx.root);
    for mission in missions {
        let of = |finite: bool| {
            runs.iter()
                .zip(&flown)
                .filter(move |(r, _)| r.case.mission() == *mission && r.finite == finite)
                .map(|(_, f)| f)
        };
        let finite: Vec<&Flown> = of(true).collect();
        let reference = of(false).next().context("the reference run is missing")?;
        let mut rows = String::new();
        let text = table::report(mission, &finite, reference, q, &mut rows);
        for row in rows.lines() {
            csv.push_str(&format!("{rev},{backend},{row}\n"));
        }
        println!("\n{text}");
        svgs.extend(figures::write(&figures_dir, mission, &finite)?);
    }
    let path = ctx.out_dir.join("compare.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "wrote {} and {} figures with their CSVs in {}",
        path.display(),
        svgs.len(),
        figures_dir.display()
    );
    Ok(svgs)
}

/// Flies one run with `backend`.
fn fly(backend: Backend, run: Run) -> Result<Flown> {
    let options = RunOptions {
        until: Until::Last,
        ..RunOptions::default()
    };
    #[allow(clippy::type_complexity)]
    let (mut mission, uavs, packet_bits, interval_s, battery_j, sensing_rate_packets): (
        Box<dyn Mission>,
        _,
        _,
        _,
        _,
        _,
    ) = match run.case {
        Case::Mapping(s) => {
            let mut c = mapping_config(s);
            c.battery_j = run.finite.then_some(MAPPING_BATTERY_J);
            let (n, l, h, b) = (c.uavs, c.radio.packet_bits, c.radio.interval_s, c.battery_j);
            let rate = c.sensing_rate_packets;
            (Box::new(Survey::new(c)?), n, l, h, b, rate)
        }
        Case::Tracking(s) => {
            let mut c = tracking_config(s);
            if run.finite {
                c.battery_j = Some(TRACKING_BATTERY_J);
                c.intervals = TRACKING_MAX_INTERVALS;
            } else {
                c.battery_j = None;
            }
            let (n, l, h, b) = (
                c.uavs_m.len(),
                c.radio.packet_bits,
                c.radio.interval_s,
                c.battery_j,
            );
            let rate = c.sensing_rate_packets;
            (Box::new(Tracker::new(c)?), n, l, h, b, rate)
        }
    };
    let outcome = fly_mission(backend, mission.as_mut(), options, run.case)?;
    Ok(Flown {
        case: run.case,
        outcome,
        uavs,
        packet_bits,
        interval_s,
        sensing_rate_packets,
        battery_j,
    })
}
