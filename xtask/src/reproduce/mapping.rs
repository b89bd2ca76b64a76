//! The paper's mapping experiments, whole missions with the default backend: bandwidth at
//! zeta = 0.5 (3 UAVs), overlap at B = 10 Mbit/s (3 UAVs) and at B = 20 Mbit/s (5 UAVs) under
//! both readings of gamma and both data-type rules, and the bandwidth sweep on one channel shared
//! by the fleet; the normalised energy beside what the paper states, and every mapping figure of
//! the paper with the CSV it is drawn from.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use uavflow_mapping::figures::{scene_svg, vector_field_svg, PAPER_FIELD_LINE};
use uavflow_mapping::guidance::{Line, VectorField};
use uavflow_mapping::{GammaRule, GuidanceConfig, MappingConfig, Survey, TypeRule};
use uavflow_model::BandwidthScope;
use uavflow_sim::figures::{aggregator_timeline_svg, normalised_energy_svg};
use uavflow_sim::{Outcome, Runner, StopReason, TraceRow};
use uavflow_solvers::Backend;

use super::quotes::Quotes;
use super::snapshots::revision;
use super::{sweep, Ctx};

/// One mission of the reproduction.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Case {
    uavs: usize,
    bandwidth_mbps: f64,
    zeta: f64,
    gamma: GammaRule,
    types: TypeRule,
    /// One channel shared by the fleet (`bandwidth_scope = "shared"`) instead of the paper's
    /// per-UAV (bw).
    shared: bool,
    /// A second base station at [`SECOND_BASE_M`] beside the paper's (`bases_m`).
    two_bases: bool,
}

/// The second base of the two-base runs, m: the corner where the first lanes start (the
/// survey's launch point), the farthest part of the region from the paper's central base.
const SECOND_BASE_M: [f64; 2] = [0.0, 0.0];

impl Case {
    const fn new(uavs: usize, bandwidth_mbps: f64, zeta: f64, gamma: GammaRule) -> Case {
        Case {
            uavs,
            bandwidth_mbps,
            zeta,
            gamma,
            types: TypeRule::PaperStipulated,
            shared: false,
            two_bases: false,
        }
    }

    /// The case's name in quoted values, e.g. `mapping.n3.b10.z0.5.equals_zeta`.
    fn key(&self) -> String {
        let types = match self.types {
            TypeRule::PaperStipulated => "",
            TypeRule::OverlapCliques => ".cliques",
        };
        format!(
            "mapping.n{}.b{}.z{}.{}{types}{}",
            self.uavs,
            self.bandwidth_mbps,
            self.zeta,
            self.gamma.name(),
            if self.shared { ".shared" } else { "" }
        ) + if self.two_bases { ".bases2" } else { "" }
    }

    /// The paper's statement for this case (section "Area Mapping").
    fn paper(&self) -> &'static str {
        let b = self.bandwidth_mbps;
        let half = self.zeta == 0.5;
        match self.uavs {
            _ if self.two_bases => "not in the paper: a second base",
            3 if half && b < 6.0 => "direct links only below 6 Mbit/s",
            3 if half && b == 6.0 => "saving about 20 %",
            3 if half && b == 10.0 => "saving about 35 %",
            3 if half => "no further gain over 10 Mbit/s",
            3 if self.zeta == 0.9 => "saving up to 60 %",
            3 => "saving grows with zeta",
            5 => "5 UAVs: saving grows with zeta",
            _ => "not in the paper: more than 5 UAVs",
        }
    }

    fn config(&self) -> MappingConfig {
        let mut config = MappingConfig {
            uavs: self.uavs,
            overlap_factor: self.zeta,
            gamma: self.gamma,
            data_types: self.types,
            ..MappingConfig::default()
        };
        config.radio.bandwidth_bps = self.bandwidth_mbps * 1e6;
        if self.shared {
            config.radio.bandwidth_scope = BandwidthScope::Shared;
        }
        if self.two_bases {
            config.bases_m = Some(vec![config.base_m, SECOND_BASE_M]);
        }
        config
    }

    /// The bandwidth accounting in words: `per_uav` or `shared`.
    fn scope(&self) -> &'static str {
        if self.shared {
            "shared"
        } else {
            "per_uav"
        }
    }
}

use GammaRule::{EqualsZeta, OneMinusZeta};

/// The bandwidths of the bandwidth sweep at zeta = 0.5, Mbit/s (the paper's figure
/// "mappingbwagents" shows 6, 10 and 13; the lower ones test "direct links only below 6").
const BANDWIDTHS_MBPS: [f64; 9] = [1.8, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 13.0];
/// The bandwidths drawn in "mappingbwagents", Mbit/s.
const BW_FIGURE_MBPS: [f64; 3] = [6.0, 10.0, 13.0];
/// The bandwidths of "mappingaggagents", Mbit/s.
const AGG_FIGURE_MBPS: [f64; 2] = [6.0, 10.0];
/// The bandwidths of the sweep on one channel shared by the fleet, Mbit/s.
const SHARED_BANDWIDTHS_MBPS: [f64; 8] = [2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 13.0];
/// The overlap factors of "zetaEffect" and "a5-nf".
const ZETAS: [f64; 4] = [0.3, 0.5, 0.7, 0.9];

/// Every case, in the order of the table.
fn cases() -> Vec<Case> {
    let mut cases: Vec<Case> = BANDWIDTHS_MBPS
        .iter()
        .map(|&b| Case::new(3, b, 0.5, EqualsZeta))
        .collect();
    for (uavs, b) in [(3, 10.0), (5, 20.0)] {
        for gamma in [EqualsZeta, OneMinusZeta] {
            for z in ZETAS {
                let case = Case::new(uavs, b, z, gamma);
                if !cases.contains(&case) {
                    cases.push(case);
                }
            }
        }
    }
    for gamma in [EqualsZeta, OneMinusZeta] {
        for z in ZETAS {
            cases.push(Case {
                types: TypeRule::OverlapCliques,
                ..Case::new(3, 10.0, z, gamma)
            });
        }
    }
    for b in SHARED_BANDWIDTHS_MBPS {
        cases.push(Case {
            shared: true,
            ..Case::new(3, b, 0.5, EqualsZeta)
        });
    }
    // Beyond the paper: the 5-UAV survey at 20 Mbit/s with a second base (the one-base
    // reference is the 5-UAV zeta sweep's case at zeta = 0.5), and the 10-UAV survey with one
    // and with two bases.
    cases.push(Case {
        two_bases: true,
        ..Case::new(5, 20.0, 0.5, EqualsZeta)
    });
    cases.push(Case::new(10, 20.0, 0.5, EqualsZeta));
    cases.push(Case {
        two_bases: true,
        ..Case::new(10, 20.0, 0.5, EqualsZeta)
    });
    cases
}

/// A flown case.
struct Flown {
    case: Case,
    outcome: Outcome,
}

impl Flown {
    fn rows(&self) -> &[TraceRow] {
        &self.outcome.rows
    }
}

fn fly(backend: Backend, case: &Case) -> Result<Flown> {
    let solver = backend.solver()?;
    let mut mission = Survey::new(case.config()).context("building the mission")?;
    let outcome = Runner::new(&mut mission, solver.as_ref())
        .run()
        .with_context(|| format!("mapping {}", case.key()))?;
    Ok(Flown {
        case: *case,
        outcome,
    })
}

/// Flies every case on `ctx.jobs` threads, prints the table, writes `out_dir/mapping.csv` and
/// the figures under `out_dir/figures/`, and records the quoted values (`mapping.*`) in `q`.
pub fn run(ctx: &Ctx, q: &mut Quotes) -> Result<()> {
    let backend = Backend::default_backend();
    let rev = revision(ctx.root);
    println!(
        "\nmapping missions (3000 m x 3000 m, the paper's constants, 3 UAVs unless stated; \
         solver {backend}):\n"
    );
    let cases = cases();
    let flown = sweep::map("mapping", &cases, ctx.jobs, |c| fly(backend, c))?;
    println!(
        "{:>2} {:>9} {:<7} {:>5} {:<20} {:<16} {:>9} {:>16} {:>8} {:>8}  paper",
        "n",
        "B (Mb/s)",
        "(bw)",
        "zeta",
        "gamma",
        "types",
        "intervals",
        "energy/baseline",
        "saving",
        "best"
    );
    let mut csv = String::from(
        "revision,solver,uavs,bandwidth_bps,bandwidth_scope,zeta,gamma_rule,gamma,data_types,intervals,stop,energy_j,baseline_j,normalised,best_interval_normalised,paper,bases\n",
    );
    for f in &flown {
        let case = &f.case;
        let gamma = case.gamma.gamma(case.zeta);
        let s = &f.outcome.summary;
        let best = f
            .rows()
            .iter()
            .filter(|r| r.baseline_j > 0.0)
            .map(|r| r.energy_j / r.baseline_j)
            .fold(f64::INFINITY, f64::min);
        let stop = match &s.stop {
            StopReason::MissionComplete => "complete".to_string(),
            StopReason::Infeasible { interval, .. } => format!("infeasible at {interval}"),
            other => other.describe(),
        };
        let flew = s.intervals > 0;
        println!(
            "{:>2} {:>9} {:<7} {:>5} {:<20} {:<16} {:>9} {:>16} {:>7} {:>8}  {}{}",
            case.uavs,
            case.bandwidth_mbps,
            case.scope(),
            case.zeta,
            format!("{} ({gamma:.1})", case.gamma.name()),
            case.types.name(),
            s.intervals,
            if flew {
                format!("{:.4}", s.normalised)
            } else {
                "-".into()
            },
            if flew {
                format!("{:.1}%", 100.0 * s.saving)
            } else {
                "-".into()
            },
            if flew {
                format!("{best:.3}")
            } else {
                "-".into()
            },
            case.paper(),
            if flew {
                String::new()
            } else {
                format!(" ({stop})")
            }
        );
        let _ = writeln!(
            csv,
            "{rev},{backend},{},{},{},{},{},{gamma},{},{},\"{}\",{},{},{},{},{},{}",
            case.uavs,
            case.bandwidth_mbps * 1e6,
            case.scope(),
            case.zeta,
            case.gamma.name(),
            case.types.name(),
            s.intervals,
            stop.replace('"', "'"),
            s.energy_j,
            s.baseline_j,
            if flew {
                s.normalised.to_string()
            } else {
                String::new()
            },
            if flew {
                best.to_string()
            } else {
                String::new()
            },
            case.paper(),
            if case.two_bases { 2 } else { 1 }
        );
        let key = case.key();
        q.value(format!("{key}.intervals"), s.intervals as f64);
        q.value(format!("{key}.energy_j"), s.energy_j);
        q.value(format!("{key}.baseline_j"), s.baseline_j);
        if flew {
            q.value(format!("{key}.normalised"), s.normalised);
            q.value(format!("{key}.saving_pct"), 100.0 * s.saving);
            q.value(format!("{key}.best_normalised"), best);
            q.value(format!("{key}.best_saving_pct"), 100.0 * (1.0 - best));
            // The share of intervals with some aggregator (the "mappingaggagents" figure).
            let agg = f
                .rows()
                .iter()
                .filter(|r| r.uavs.iter().any(|u| !u.aggregator.is_empty()))
                .count();
            q.value(format!("{key}.aggregator_intervals"), agg as f64);
        }
    }
    let path = ctx.out_dir.join("mapping.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "\nwrote {} (docs/mapping.md discusses the differences)",
        path.display()
    );
    figures(ctx.out_dir, &flown)
}

/// The flown case with the paper's per-UAV (bw) that matches `pick` (the figures are drawn
/// under the paper's reading).
fn find(flown: &[Flown], pick: impl Fn(&Case) -> bool) -> Result<&Flown> {
    flown
        .iter()
        .find(|f| !f.case.shared && pick(&f.case))
        .context("a figure's mission is not among the cases")
}

/// Writes `rows` of several runs as `label,interval,energy_j,baseline_j,normalised` to `path`.
fn energy_csv(path: &Path, runs: &[(String, &Flown)]) -> Result<()> {
    let mut csv = String::from("run,interval,energy_j,baseline_j,normalised\n");
    for (label, f) in runs {
        for r in f.rows() {
            let _ = writeln!(
                csv,
                "{label},{},{},{},{}",
                r.interval, r.energy_j, r.baseline_j, r.normalised
            );
        }
    }
    std::fs::write(path, csv).with_context(|| format!("writing {}", path.display()))
}

/// Draws the normalised energy of `runs` to `dir/NAME.svg` with its data in `dir/NAME.csv`.
fn energy_figure(dir: &Path, name: &str, runs: &[(String, &Flown)]) -> Result<()> {
    energy_csv(&dir.join(format!("{name}.csv")), runs)?;
    let path = dir.join(format!("{name}.svg"));
    let series: Vec<(&str, &[TraceRow])> =
        runs.iter().map(|(l, f)| (l.as_str(), f.rows())).collect();
    normalised_energy_svg(&path, &series).with_context(|| format!("drawing {}", path.display()))?;
    println!("wrote {} and .csv", path.display());
    Ok(())
}

/// Writes every mapping figure of the paper and its CSV under `out_dir/figures/`.
fn figures(out_dir: &Path, flown: &[Flown]) -> Result<()> {
    let dir = out_dir.join("figures");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let stipulated = |c: &Case| c.types == TypeRule::PaperStipulated;

    // "scene": the lanes and the paths flown at B = 10 Mbit/s, zeta = 0.5.
    let scene = find(flown, |c| {
        stipulated(c) && c.uavs == 3 && c.bandwidth_mbps == 10.0 && c.zeta == 0.5
    })?;
    let config = scene.case.config();
    let survey = Survey::new(config.clone()).context("building the mission")?;
    let uavs = scene.outcome.summary.info.uavs;
    let mut paths: Vec<Vec<[f64; 2]>> = vec![Vec::new(); uavs];
    let mut csv = String::from("uav,interval,x_m,y_m\n");
    for r in scene.rows() {
        for (i, u) in r.uavs.iter().enumerate() {
            paths[i].push([u.x_m, u.y_m]);
            let _ = writeln!(csv, "{i},{},{},{}", r.interval, u.x_m, u.y_m);
        }
    }
    std::fs::write(dir.join("mapping_scene.csv"), csv).context("writing mapping_scene.csv")?;
    let path = dir.join("mapping_scene.svg");
    scene_svg(
        &path,
        &config.region,
        &config.base_positions(),
        survey.lanes(),
        &paths,
    )
    .with_context(|| format!("drawing {}", path.display()))?;
    println!("wrote {} and .csv", path.display());

    // "vectorfield": the desired course on a grid around the paper's path.
    let guidance = GuidanceConfig::default();
    let path = dir.join("mapping_vectorfield.svg");
    vector_field_svg(&path, &guidance).with_context(|| format!("drawing {}", path.display()))?;
    let field = VectorField::new(&guidance);
    let (a, b) = PAPER_FIELD_LINE;
    let line = Line::new(a, b).context("the paper's path")?;
    let mut csv = String::from("x_m,y_m,desired_course_rad\n");
    for i in 0..20 {
        for j in 0..20 {
            let p = [7.5 + 15.0 * f64::from(i), 7.5 + 15.0 * f64::from(j)];
            let _ = writeln!(
                csv,
                "{},{},{}",
                p[0],
                p[1],
                field.desired_course_rad(&line, p)
            );
        }
    }
    std::fs::write(dir.join("mapping_vectorfield.csv"), csv)
        .context("writing mapping_vectorfield.csv")?;
    println!("wrote {} and .csv", path.display());

    // "mappingbwagents": B = 6, 10, 13 Mbit/s at zeta = 0.5.
    let runs = BW_FIGURE_MBPS
        .iter()
        .map(|&b| {
            find(flown, |c| {
                stipulated(c) && c.uavs == 3 && c.zeta == 0.5 && c.bandwidth_mbps == b
            })
            .map(|f| (format!("B = {b} Mbit/s"), f))
        })
        .collect::<Result<Vec<_>>>()?;
    energy_figure(&dir, "mapping_bwagents", &runs)?;

    // "mappingaggagents": aggregator roles at B = 6 and 10 Mbit/s.
    let mut csv = String::from("bandwidth_bps,interval,uav,aggregator\n");
    for b in AGG_FIGURE_MBPS {
        let f = find(flown, |c| {
            stipulated(c) && c.uavs == 3 && c.zeta == 0.5 && c.bandwidth_mbps == b
        })?;
        for r in f.rows() {
            for (i, u) in r.uavs.iter().enumerate() {
                let _ = writeln!(
                    csv,
                    "{},{},{i},{}",
                    b * 1e6,
                    r.interval,
                    u8::from(!u.aggregator.is_empty())
                );
            }
        }
        let path = dir.join(format!("mapping_aggagents_b{b}.svg"));
        aggregator_timeline_svg(&path, f.rows(), f.outcome.summary.info.uavs)
            .with_context(|| format!("drawing {}", path.display()))?;
        println!("wrote {}", path.display());
    }
    std::fs::write(dir.join("mapping_aggagents.csv"), csv)
        .context("writing mapping_aggagents.csv")?;

    // "zetaEffect" (3 UAVs, 10 Mbit/s) and "a5-nf" (5 UAVs, 20 Mbit/s), both gamma readings.
    for (uavs, b, name) in [(3, 10.0, "mapping_zetaeffect"), (5, 20.0, "mapping_a5nf")] {
        for (gamma, suffix) in [(EqualsZeta, ""), (OneMinusZeta, "_one_minus_zeta")] {
            let runs = ZETAS
                .iter()
                .map(|&z| {
                    find(flown, |c| {
                        stipulated(c)
                            && c.uavs == uavs
                            && c.bandwidth_mbps == b
                            && c.zeta == z
                            && c.gamma.gamma(z) == gamma.gamma(z)
                    })
                    .map(|f| (format!("zeta = {z}, gamma = {:.1}", gamma.gamma(z)), f))
                })
                .collect::<Result<Vec<_>>>()?;
            energy_figure(&dir, &format!("{name}{suffix}"), &runs)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_is_flown_once_and_named_uniquely() {
        let cases = cases();
        let mut keys: Vec<String> = cases.iter().map(Case::key).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), cases.len());
        assert!(keys.contains(&"mapping.n3.b10.z0.5.equals_zeta".to_string()));
        assert!(keys.contains(&"mapping.n5.b20.z0.9.one_minus_zeta".to_string()));
    }
}
