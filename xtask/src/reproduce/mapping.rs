//! The paper's mapping experiments: bandwidth at zeta = 0.5 and overlap at B = 10 Mbit/s, whole
//! missions with the default backend, normalised energy beside what the paper states.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use uavflow_mapping::{GammaRule, MappingConfig, Survey};
use uavflow_sim::Runner;
use uavflow_solvers::Backend;

use super::snapshots::revision;

/// One mission of the reproduction and the paper's statement for it.
struct Case {
    bandwidth_mbps: f64,
    zeta: f64,
    gamma: GammaRule,
    paper: &'static str,
}

const CASES: &[Case] = &[
    Case {
        bandwidth_mbps: 6.0,
        zeta: 0.5,
        gamma: GammaRule::EqualsZeta,
        paper: "saving about 20 %",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.5,
        gamma: GammaRule::EqualsZeta,
        paper: "saving about 35 %",
    },
    Case {
        bandwidth_mbps: 13.0,
        zeta: 0.5,
        gamma: GammaRule::EqualsZeta,
        paper: "no further gain over 10 Mbit/s",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.3,
        gamma: GammaRule::EqualsZeta,
        paper: "saving grows with zeta",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.7,
        gamma: GammaRule::EqualsZeta,
        paper: "saving grows with zeta",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.9,
        gamma: GammaRule::EqualsZeta,
        paper: "saving up to 60 %",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.3,
        gamma: GammaRule::OneMinusZeta,
        paper: "saving grows with zeta",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.5,
        gamma: GammaRule::OneMinusZeta,
        paper: "saving about 35 %",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.7,
        gamma: GammaRule::OneMinusZeta,
        paper: "saving grows with zeta",
    },
    Case {
        bandwidth_mbps: 10.0,
        zeta: 0.9,
        gamma: GammaRule::OneMinusZeta,
        paper: "saving up to 60 %",
    },
];

/// Flies every case, prints the table and writes `out_dir/mapping.csv`.
pub fn run(root: &Path, out_dir: &Path) -> Result<()> {
    let backend = Backend::default_backend();
    let solver = backend.solver()?;
    let rev = revision(root);
    println!(
        "\nmapping missions (3 UAVs, 3000 m x 3000 m, the paper's constants; solver {backend}):\n"
    );
    println!(
        "{:>9} {:>5} {:<20} {:>9} {:>16} {:>8} {:>8}  paper",
        "B (Mb/s)", "zeta", "gamma", "intervals", "energy/baseline", "saving", "best"
    );
    let mut csv = String::from(
        "revision,solver,bandwidth_bps,zeta,gamma_rule,gamma,intervals,energy_j,baseline_j,normalised,best_interval_normalised,paper\n",
    );
    for case in CASES {
        let mut config = MappingConfig {
            overlap_factor: case.zeta,
            gamma: case.gamma,
            ..MappingConfig::default()
        };
        config.radio.bandwidth_bps = case.bandwidth_mbps * 1e6;
        let gamma = config.gamma_value();
        let mut mission = Survey::new(config).context("building the mission")?;
        let outcome = Runner::new(&mut mission, solver.as_ref())
            .run()
            .with_context(|| format!("B = {} Mbit/s, zeta = {}", case.bandwidth_mbps, case.zeta))?;
        let s = &outcome.summary;
        let best = outcome
            .rows
            .iter()
            .filter(|r| r.baseline_j > 0.0)
            .map(|r| r.energy_j / r.baseline_j)
            .fold(f64::INFINITY, f64::min);
        println!(
            "{:>9} {:>5} {:<20} {:>9} {:>16.4} {:>7.1}% {:>8.3}  {}",
            case.bandwidth_mbps,
            case.zeta,
            format!("{} ({gamma:.1})", case.gamma.name()),
            s.intervals,
            s.normalised,
            100.0 * s.saving,
            best,
            case.paper
        );
        let _ = writeln!(
            csv,
            "{rev},{backend},{},{},{},{gamma},{},{},{},{},{best},{}",
            case.bandwidth_mbps * 1e6,
            case.zeta,
            case.gamma.name(),
            s.intervals,
            s.energy_j,
            s.baseline_j,
            s.normalised,
            case.paper
        );
    }
    let path = out_dir.join("mapping.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "\nwrote {} (docs/mapping.md discusses the differences)",
        path.display()
    );
    Ok(())
}
