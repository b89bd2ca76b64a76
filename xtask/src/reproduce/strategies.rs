//! The protocols beside the optimiser: the paper's survey (B = 10 Mbit/s, zeta = 0.5) and its
//! tracking mission at 20 kbit/s (where relaying fits the bandwidth), flown with every strategy
//! and the default backend; the table, `strategies.csv` and the quoted values (`strategies.*`).

use anyhow::{Context, Result};
use uavflow_mapping::{MappingConfig, Survey};
use uavflow_mission::Mission;
use uavflow_protocols::Strategy;
use uavflow_sim::{Outcome, RunOptions, Runner};
use uavflow_solvers::Backend;
use uavflow_tracking::{Tracker, TrackingConfig};

use super::quotes::Quotes;
use super::{sweep, Ctx};
use crate::provenance::revision;

/// The tracking bandwidth of the comparison, bit/s.
pub(crate) const TRACKING_BPS: f64 = 20_000.0;

/// One mission of the comparison.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Case {
    /// The survey flown with a strategy.
    Mapping(Strategy),
    /// The tracking mission flown with a strategy.
    Tracking(Strategy),
}

impl Case {
    /// The mission's name: `mapping` or `tracking`.
    pub(crate) fn mission(self) -> &'static str {
        match self {
            Case::Mapping(_) => "mapping",
            Case::Tracking(_) => "tracking",
        }
    }

    /// The strategy flown.
    pub(crate) fn strategy(self) -> Strategy {
        match self {
            Case::Mapping(s) | Case::Tracking(s) => s,
        }
    }
}

/// The paper's survey as this part flies it (B = 10 Mbit/s, zeta = 0.5, no battery limit),
/// with `strategy`.
pub(crate) fn mapping_config(strategy: Strategy) -> MappingConfig {
    MappingConfig {
        strategy,
        ..MappingConfig::default()
    }
}

/// The paper's tracking mission as this part flies it (10 J per UAV, 60 intervals, B =
/// [`TRACKING_BPS`]), with `strategy`.
pub(crate) fn tracking_config(strategy: Strategy) -> TrackingConfig {
    let mut config = TrackingConfig {
        strategy,
        ..TrackingConfig::default()
    };
    config.radio.bandwidth_bps = TRACKING_BPS;
    config
}

/// Flies `mission` with `backend`'s solver and `options`; errors name `case`.
pub(crate) fn fly_mission(
    backend: Backend,
    mission: &mut dyn Mission,
    options: RunOptions,
    case: Case,
) -> Result<Outcome> {
    let solver = backend.solver()?;
    Runner::new(mission, solver.as_ref())
        .options(options)
        .run()
        .with_context(|| format!("{} with {}", case.mission(), case.strategy()))
}

fn fly(backend: Backend, case: Case) -> Result<Outcome> {
    let mut mission: Box<dyn Mission> = match case {
        Case::Mapping(strategy) => Box::new(Survey::new(mapping_config(strategy))?),
        Case::Tracking(strategy) => Box::new(Tracker::new(tracking_config(strategy))?),
    };
    fly_mission(backend, mission.as_mut(), RunOptions::default(), case)
}

/// Intervals whose protocol plan was replaced by the direct one (the trace's `fallback`).
pub(crate) fn fallbacks(o: &Outcome) -> usize {
    o.rows
        .iter()
        .filter(|r| {
            r.mission
                .get("fallback")
                .and_then(|v| v.as_str())
                .is_some_and(|f| !f.is_empty())
        })
        .count()
}

/// Flies every case on `ctx.jobs` threads, prints the table, writes `strategies.csv` and
/// records the quoted values.
pub fn run(ctx: &Ctx, q: &mut Quotes) -> Result<()> {
    let backend = Backend::default_backend();
    println!(
        "\nstrategies: the paper's survey (10 Mbit/s, zeta = 0.5) and tracking mission \
         ({} kbit/s) with every strategy (solver {backend} for `optimal`):\n",
        TRACKING_BPS / 1000.0
    );
    let cases: Vec<Case> = Strategy::ALL
        .into_iter()
        .map(Case::Mapping)
        .chain(Strategy::ALL.into_iter().map(Case::Tracking))
        .collect();
    let flown = sweep::map("strategies", &cases, ctx.jobs, |&c| fly(backend, c))?;
    let direct = |mission: &str| {
        cases
            .iter()
            .zip(&flown)
            .find(|(c, _)| c.mission() == mission && c.strategy() == Strategy::Direct)
            .map(|(_, o)| o.summary.energy_j)
            .unwrap_or(f64::NAN)
    };
    println!(
        "{:<9} {:<16} {:>9} {:<28} {:>14} {:>12} {:>9} {:>10} {:>5} {:>5} {:>5}",
        "mission",
        "strategy",
        "intervals",
        "stop",
        "energy (J)",
        "J/interval",
        "of direct",
        "fallbacks",
        "FND",
        "HND",
        "LND"
    );
    let rev = revision(ctx.root);
    let mark = |k: Option<usize>| k.map_or("-".to_string(), |k| k.to_string());
    let mut csv = String::from(
        "revision,solver,mission,strategy,intervals,stop,energy_j,direct_j,share_of_direct,fallbacks,fnd,hnd,lnd\n",
    );
    for (case, o) in cases.iter().zip(&flown) {
        let s = &o.summary;
        let d = direct(case.mission());
        let share = s.energy_j / d;
        let per_interval = s.energy_j / s.intervals.max(1) as f64;
        let fallbacks = fallbacks(o);
        let stop = s.stop.describe();
        let stop: String = stop.chars().take(28).collect();
        println!(
            "{:<9} {:<16} {:>9} {:<28} {:>14.4} {:>12.5} {:>9.3} {:>10} {:>5} {:>5} {:>5}",
            case.mission(),
            case.strategy().name(),
            s.intervals,
            stop,
            s.energy_j,
            per_interval,
            share,
            fallbacks,
            mark(s.lifetime.first_depleted),
            mark(s.lifetime.half_depleted),
            mark(s.lifetime.last_depleted),
        );
        csv.push_str(&format!(
            "{rev},{backend},{},{},{},\"{}\",{:e},{:e},{:e},{fallbacks},{},{},{}\n",
            case.mission(),
            case.strategy().name(),
            s.intervals,
            s.stop.describe().replace('"', "'"),
            s.energy_j,
            d,
            share,
            s.lifetime
                .first_depleted
                .map_or(String::new(), |k| k.to_string()),
            s.lifetime
                .half_depleted
                .map_or(String::new(), |k| k.to_string()),
            s.lifetime
                .last_depleted
                .map_or(String::new(), |k| k.to_string()),
        ));
        let name = format!("strategies.{}.{}", case.mission(), case.strategy().name());
        match case {
            Case::Mapping(_) => q.value(format!("{name}_kj"), s.energy_j / 1000.0),
            Case::Tracking(_) => q.value(format!("{name}_j"), s.energy_j),
        }
        q.value(format!("{name}_share"), share);
        q.value(format!("{name}_per_interval_j"), per_interval);
        q.value(format!("{name}_intervals"), s.intervals as f64);
        q.value(format!("{name}_fallbacks"), fallbacks as f64);
        let l = &s.lifetime;
        for (tag, k) in [
            ("fnd", l.first_depleted),
            ("hnd", l.half_depleted),
            ("lnd", l.last_depleted),
        ] {
            if let Some(k) = k {
                q.value(format!("{name}_{tag}"), k as f64);
            }
        }
    }
    let path = ctx.out_dir.join("strategies.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}
