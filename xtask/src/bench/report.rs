//! Analysis and output of a run: agreement between backends, per-group summaries, ratios to
//! HiGHS, the generated Markdown section, the CSV, and the merge into `docs/benchmarks.md`.

use std::collections::HashMap;
use std::fmt::Write as _;

use super::machine::Machine;
use super::record::{one_line, Measurement, Outcome};
use super::suite::{Group, Instance, Kind};
use uavflow_sim::median;

/// Relative tolerance of the agreement check on energies.
pub const AGREE_REL: f64 = 1e-6;

/// Marker lines between which `cargo xtask bench` regenerates `docs/benchmarks.md`.
pub const BEGIN: &str = "<!-- cargo xtask bench: generated section begins; edits here are lost -->";
/// See [`BEGIN`].
pub const END: &str = "<!-- cargo xtask bench: generated section ends -->";

/// Name of the HiGHS backend, the reference of the ratios.
pub const HIGHS: &str = "highs";
/// The SCIP column's name: the reference of the motion groups (the same MINLP, through
/// PySCIPOpt).
pub const SCIP: &str = "scip";

/// Everything a run measured.
#[derive(Debug, Default)]
pub struct Results {
    /// The suite, in run order.
    pub groups: Vec<Group>,
    /// Column order: compiled backends, then `scip` when it ran.
    pub backends: Vec<String>,
    /// Measurements by (instance, backend).
    pub cells: HashMap<(String, String), Measurement>,
    /// Smallest start-up memory of a measuring process, per backend, KiB.
    pub floor_kib: HashMap<String, u64>,
}

impl Results {
    fn get(&self, instance: &Instance, backend: &str) -> Option<&Measurement> {
        self.cells
            .get(&(instance.name.clone(), backend.to_string()))
    }
}

/// How the run was made, for the report's header.
#[derive(Debug, Clone)]
pub struct RunInfo {
    /// Machine and revision.
    pub machine: Machine,
    /// Cargo features of the xtask build (`default`, `default+highs`).
    pub features: String,
    /// The command that reproduces the run.
    pub command: String,
    /// `--quick` or the full suite.
    pub quick: bool,
    /// The per-solve time limits, in words.
    pub limits: String,
    /// Most runs per instance.
    pub repeats: u32,
    /// SCIP's version, or why its column was skipped.
    pub scip: Result<String, String>,
    /// Date and time the run started (UTC).
    pub date: String,
    /// Wall-clock time of the run, s.
    pub wall_s: f64,
    /// Whether Ctrl-C stopped the run early.
    pub interrupted: bool,
}

/// Relative agreement asked of SCIP on the motion groups: SCIP accepts a point that breaks a
/// constraint by its feasibility tolerance (1e-6, relative to the side), and on these MINLPs
/// that buys up to about 1e-6 of the energy (for example (infocon) met at pi_min - 1.1e-6). With
/// `numerics/feastol` 1e-9 SCIP meets the other backends' optimum to 3e-9 on such an interval,
/// but takes over 100 s.
pub const SCIP_MOTION_AGREE_REL: f64 = 1e-5;

fn agree_within(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-12)
}

/// Whether energies `a` of backend `x` and `b` of backend `y` on an instance of `g` agree.
fn agree_on(g: &Group, (x, a): (&str, f64), (y, b): (&str, f64)) -> bool {
    let scip_motion = matches!(g.kind, Kind::Motion | Kind::Mission) && (x == SCIP || y == SCIP);
    let rel = if scip_motion {
        SCIP_MOTION_AGREE_REL
    } else {
        AGREE_REL
    };
    agree_within(a, b, rel)
}

/// Every disagreement between backends on one instance: optimal energies that differ by more
/// than [`AGREE_REL`], an infeasibility claim against a plan, a limit plan cheaper than a proven
/// optimum, or a lower bound above it.
pub fn disagreements(results: &Results) -> Vec<String> {
    let mut out = Vec::new();
    for g in &results.groups {
        for inst in &g.instances {
            let ms: Vec<&Measurement> = results
                .backends
                .iter()
                .filter_map(|b| results.get(inst, b))
                .collect();
            let optimal: Vec<(&str, f64)> = ms
                .iter()
                .filter(|m| m.outcome == Outcome::Optimal)
                .filter_map(|m| Some((m.backend.as_str(), m.energy_j?)))
                .collect();
            if let Some(&(b0, e0)) = optimal.first() {
                for &(b, e) in &optimal[1..] {
                    if !agree_on(g, (b0, e0), (b, e)) {
                        out.push(format!(
                            "{}: optimum {b0} {e0:.9e} J vs {b} {e:.9e} J",
                            inst.name
                        ));
                    }
                }
            }
            let infeasible: Vec<&str> = ms
                .iter()
                .filter(|m| m.outcome == Outcome::Infeasible)
                .map(|m| m.backend.as_str())
                .collect();
            let with_plan: Vec<&str> = ms
                .iter()
                .filter(|m| m.energy_j.is_some())
                .map(|m| m.backend.as_str())
                .collect();
            if !infeasible.is_empty() && !with_plan.is_empty() {
                out.push(format!(
                    "{}: {} prove(s) it infeasible, {} found a plan",
                    inst.name,
                    infeasible.join(", "),
                    with_plan.join(", ")
                ));
            }
            let Some(&(opt_b, opt)) = optimal.iter().min_by(|x, y| x.1.total_cmp(&y.1)) else {
                continue;
            };
            for m in ms.iter().filter(|m| m.outcome.at_limit()) {
                if let Some(e) = m.energy_j {
                    if e < opt && !agree_on(g, (opt_b, opt), (&m.backend, e)) {
                        out.push(format!(
                            "{}: {} has a plan of {e:.9e} J below the proven optimum {opt:.9e} J",
                            inst.name, m.backend
                        ));
                    }
                }
                if let Some(b) = m.bound_j {
                    if b > opt && !agree_on(g, (opt_b, opt), (&m.backend, b)) {
                        out.push(format!(
                            "{}: {} claims a bound of {b:.9e} J above the proven optimum {opt:.9e} J",
                            inst.name, m.backend
                        ));
                    }
                }
            }
        }
    }
    out
}

/// Every backend error (including dead or hung workers), as `instance backend: message`.
pub fn errors(results: &Results) -> Vec<String> {
    let mut out = Vec::new();
    for g in &results.groups {
        for inst in &g.instances {
            for b in &results.backends {
                if let Some(m) = results.get(inst, b).filter(|m| m.outcome == Outcome::Error) {
                    out.push(format!("{} {b}: {}", inst.name, m.note));
                }
            }
        }
    }
    out
}

/// A time, in units that suit it.
pub fn fmt_time(s: f64) -> String {
    if s < 1e-5 {
        format!("{:.1} µs", s * 1e6)
    } else if s < 1e-3 {
        format!("{:.0} µs", s * 1e6)
    } else if s < 1e-2 {
        format!("{:.2} ms", s * 1e3)
    } else if s < 1e-1 {
        format!("{:.1} ms", s * 1e3)
    } else if s < 1.0 {
        format!("{:.0} ms", s * 1e3)
    } else if s < 100.0 {
        format!("{s:.2} s")
    } else {
        format!("{s:.0} s")
    }
}

/// A ratio with two or three significant digits.
pub fn fmt_ratio(r: f64) -> String {
    if r >= 100.0 {
        format!("{r:.0}")
    } else if r >= 10.0 {
        format!("{r:.1}")
    } else if r >= 0.01 {
        format!("{r:.3}")
    } else {
        format!("{r:.1e}")
    }
}

fn fmt_mib(kib: u64) -> String {
    format!("{:.1} MiB", kib as f64 / 1024.0)
}

/// One backend over one group.
#[derive(Debug, Default)]
struct Summary {
    total: usize,
    proved: usize,
    limit: usize,
    too_large: usize,
    errors: usize,
    skipped: usize,
    times: Vec<f64>,
    nodes: Vec<f64>,
    worst_gap: Option<f64>,
    peak_kib: Option<u64>,
}

fn summary(results: &Results, g: &Group, backend: &str) -> Summary {
    let mut s = Summary::default();
    for inst in &g.instances {
        let Some(m) = results.get(inst, backend) else {
            continue;
        };
        s.total += 1;
        s.peak_kib = s.peak_kib.max(m.peak_rss_kib);
        match m.outcome {
            o if o.proved() => {
                s.proved += 1;
                s.times.push(m.median_s);
                if let Some(n) = m.nodes {
                    s.nodes.push(n as f64);
                }
            }
            o if o.at_limit() => {
                s.limit += 1;
                let gap = m.gap().unwrap_or(f64::INFINITY);
                s.worst_gap = Some(s.worst_gap.map_or(gap, |w: f64| w.max(gap)));
            }
            Outcome::TooLarge => s.too_large += 1,
            Outcome::Skipped => s.skipped += 1,
            _ => s.errors += 1,
        }
    }
    s
}

fn fmt_gap(gap: f64) -> String {
    if gap.is_finite() {
        format!("gap {:.2}%", 100.0 * gap)
    } else {
        "no plan".into()
    }
}

/// Median and worst time over the proved instances, with the count when some did not prove.
fn time_cell(s: &Summary) -> String {
    if s.total == 0 {
        return "—".into();
    }
    let worst = s.times.iter().copied().fold(0.0, f64::max);
    let mut cell = if s.times.is_empty() {
        String::new()
    } else {
        format!("{} · {}", fmt_time(median(&s.times)), fmt_time(worst))
    };
    let mut rest = Vec::new();
    if s.proved < s.total {
        rest.push(format!("{}/{} proved", s.proved, s.total));
    }
    if s.limit > 0 {
        rest.push(format!(
            "{} limit, worst {}",
            s.limit,
            fmt_gap(s.worst_gap.unwrap_or(f64::INFINITY))
        ));
    }
    if s.too_large > 0 {
        rest.push(format!("{} too large", s.too_large));
    }
    if s.errors > 0 {
        rest.push(format!("{} errors", s.errors));
    }
    if s.skipped > 0 {
        rest.push(format!("{} skipped", s.skipped));
    }
    if !rest.is_empty() {
        if !cell.is_empty() {
            cell.push(' ');
        }
        let _ = write!(cell, "({})", rest.join("; "));
    }
    cell
}

/// Ratios of `backend`'s time to a reference backend's over a group.
#[derive(Debug, Default)]
struct Ratios {
    /// Both proved: t / t_reference.
    exact: Vec<f64>,
    /// The reference stopped at the limit, `backend` proved: the ratio is below these.
    below: Vec<f64>,
    /// `backend` stopped at the limit, the reference proved: the ratio is above these.
    above: Vec<f64>,
}

fn ratios(results: &Results, g: &Group, backend: &str, reference: &str) -> Ratios {
    let mut r = Ratios::default();
    for inst in &g.instances {
        let (Some(m), Some(h)) = (results.get(inst, backend), results.get(inst, reference)) else {
            continue;
        };
        if h.median_s <= 0.0 || m.median_s <= 0.0 {
            continue;
        }
        let ratio = m.median_s / h.median_s;
        match (m.outcome.proved(), h.outcome.proved()) {
            (true, true) => r.exact.push(ratio),
            (true, false) if h.outcome.at_limit() => r.below.push(ratio),
            (false, true) if m.outcome.at_limit() => r.above.push(ratio),
            _ => {}
        }
    }
    r
}

fn ratio_cell(r: &Ratios, instances: usize, reference: &str) -> String {
    let mut parts = Vec::new();
    if !r.exact.is_empty() {
        let worst = r.exact.iter().copied().fold(0.0, f64::max);
        let mut p = format!("{} · {}", fmt_ratio(median(&r.exact)), fmt_ratio(worst));
        if r.exact.len() < instances {
            let _ = write!(p, " ({} of {})", r.exact.len(), instances);
        }
        parts.push(p);
    }
    if !r.below.is_empty() {
        let max = r.below.iter().copied().fold(0.0, f64::max);
        parts.push(format!(
            "{reference} at limit on {}: < {}",
            r.below.len(),
            fmt_ratio(max)
        ));
    }
    if !r.above.is_empty() {
        let min = r.above.iter().copied().fold(f64::INFINITY, f64::min);
        parts.push(format!(
            "own limit on {}: > {}",
            r.above.len(),
            fmt_ratio(min)
        ));
    }
    if parts.is_empty() {
        "—".into()
    } else {
        parts.join("; ")
    }
}

/// Why a backend has no ratio on a group: its own outcomes, or the reference's.
fn no_ratio_reason(results: &Results, g: &Group, backend: &str, reference: &str) -> String {
    let why = |s: &Summary| {
        if s.total == 0 {
            "not run"
        } else if s.too_large == s.total {
            "too large"
        } else if s.skipped == s.total {
            "skipped"
        } else if s.proved == 0 {
            "none proved"
        } else {
            ""
        }
    };
    let own = why(&summary(results, g, backend));
    let theirs = why(&summary(results, g, reference));
    let name = display(reference);
    match (own, theirs) {
        ("", "") => "—".into(),
        ("", h) => format!("— ({name}: {h})"),
        (o, "") => format!("— ({o})"),
        (o, h) if o == h => format!("— (both: {o})"),
        (o, h) => format!("— ({o}; {name}: {h})"),
    }
}

/// How a reference backend is named in the report (`HiGHS`, `SCIP`).
fn display(reference: &str) -> &str {
    match reference {
        HIGHS => "HiGHS",
        SCIP => "SCIP",
        other => other,
    }
}

/// The ratio cell of `backend` on `g` against `reference`, or why there is none.
fn ratio_or_reason(results: &Results, g: &Group, backend: &str, reference: &str) -> String {
    let cell = ratio_cell(
        &ratios(results, g, backend, reference),
        g.instances.len(),
        display(reference),
    );
    if cell == "—" {
        no_ratio_reason(results, g, backend, reference)
    } else {
        cell
    }
}

fn instance_cell(m: Option<&Measurement>) -> String {
    let Some(m) = m else {
        return "—".into();
    };
    let nodes = m.nodes.map_or(String::new(), |n| format!(" · {n} nodes"));
    match m.outcome {
        Outcome::Optimal => format!("{}{nodes}", fmt_time(m.median_s)),
        Outcome::Infeasible => format!("infeasible, {}{nodes}", fmt_time(m.median_s)),
        Outcome::Feasible | Outcome::LimitReached => {
            format!(
                "limit ({}){nodes}",
                fmt_gap(m.gap().unwrap_or(f64::INFINITY))
            )
        }
        Outcome::TooLarge => "too large".into(),
        Outcome::Skipped => "skipped".into(),
        Outcome::Error => {
            let short: String = m.note.chars().take(60).collect();
            format!("error: {}", short.replace('|', "/"))
        }
    }
}

fn highs_compiled(results: &Results) -> bool {
    results.backends.iter().any(|b| b == HIGHS)
}

/// The headline tables (ratios to HiGHS, then times), as Markdown.
pub fn headline(results: &Results) -> String {
    let mut s = String::new();
    let others: Vec<&String> = results.backends.iter().filter(|b| *b != HIGHS).collect();
    s += "### Time against HiGHS (ratio t / t_HiGHS on the same instance: median · worst)\n\n";
    if highs_compiled(results) {
        s += "| group | instances |";
        for b in &others {
            let _ = write!(s, " {b} |");
        }
        s += "\n|---|---|";
        s += &"---|".repeat(others.len());
        s += "\n";
        for g in &results.groups {
            let _ = write!(s, "| {} | {} |", g.title(), g.instances.len());
            for b in &others {
                let _ = write!(s, " {} |", ratio_or_reason(results, g, b, HIGHS));
            }
            s += "\n";
        }
    } else {
        s += "HiGHS was not compiled in, so there are no ratios: run \
              `cargo run -p xtask --release --features highs -- bench` for them.\n";
    }
    let motion: Vec<&Group> = results
        .groups
        .iter()
        .filter(|g| matches!(g.kind, Kind::Motion | Kind::Mission))
        .collect();
    if !motion.is_empty() {
        s += "\n### Tracking intervals with motion against SCIP (ratio t / t_SCIP on the same \
              MINLP: median · worst)\n\n";
        if results.backends.iter().any(|b| b == SCIP) {
            let ours: Vec<&String> = results.backends.iter().filter(|b| *b != SCIP).collect();
            s += "| group | instances |";
            for b in &ours {
                let _ = write!(s, " {b} |");
            }
            s += "\n|---|---|";
            s += &"---|".repeat(ours.len());
            s += "\n";
            for g in motion {
                let _ = write!(s, "| {} | {} |", g.title(), g.instances.len());
                for b in &ours {
                    let _ = write!(s, " {} |", ratio_or_reason(results, g, b, SCIP));
                }
                s += "\n";
            }
        } else {
            s += "SCIP did not run (PySCIPOpt not importable, or `--quick`), so there are no \
                  ratios.\n";
        }
    }
    s += "\n### Time to proven optimum (median · worst over the group's proved instances)\n\n";
    s += "| group | instances |";
    for b in &results.backends {
        let _ = write!(s, " {b} |");
    }
    s += "\n|---|---|";
    s += &"---|".repeat(results.backends.len());
    s += "\n";
    for g in &results.groups {
        let _ = write!(s, "| {} | {} |", g.title(), g.instances.len());
        for b in &results.backends {
            let _ = write!(s, " {} |", time_cell(&summary(results, g, b)));
        }
        s += "\n";
    }
    s
}

fn group_section(results: &Results, g: &Group, limit_s: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "### {} (`{}`, {} instances, limit {limit_s} s)\n",
        g.title(),
        g.id,
        g.instances.len()
    );
    s += "| backend | proved | at limit (worst gap) | too large | skipped | errors | median time | worst time | median nodes | peak memory | ratio to HiGHS (median · worst) |\n";
    s += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for b in &results.backends {
        let x = summary(results, g, b);
        let (med, worst) = if x.times.is_empty() {
            ("—".to_string(), "—".to_string())
        } else {
            (
                fmt_time(median(&x.times)),
                fmt_time(x.times.iter().copied().fold(0.0, f64::max)),
            )
        };
        let limit = if x.limit == 0 {
            "0".to_string()
        } else {
            format!(
                "{} ({})",
                x.limit,
                fmt_gap(x.worst_gap.unwrap_or(f64::INFINITY))
            )
        };
        let nodes = if x.nodes.is_empty() {
            "—".into()
        } else {
            format!("{:.0}", median(&x.nodes))
        };
        let ratio = if b == HIGHS {
            "1".into()
        } else if highs_compiled(results) {
            ratio_or_reason(results, g, b, HIGHS)
        } else {
            "HiGHS not compiled in".into()
        };
        let _ = writeln!(
            s,
            "| {b} | {}/{} | {limit} | {} | {} | {} | {med} | {worst} | {nodes} | {} | {ratio} |",
            x.proved,
            x.total,
            x.too_large,
            x.skipped,
            x.errors,
            x.peak_kib.map_or("—".into(), fmt_mib),
        );
    }
    if g.kind == Kind::Fleet {
        s += &fleet_gaps(results, g);
    }
    s += "\n<details><summary>per instance</summary>\n\n| instance |";
    for b in &results.backends {
        let _ = write!(s, " {b} |");
    }
    s += " optimum (mJ) |\n|---|";
    s += &"---|".repeat(results.backends.len() + 1);
    s += "\n";
    for inst in &g.instances {
        let _ = write!(s, "| `{}` |", inst.name);
        let mut optimum = None;
        let mut infeasible = false;
        for b in &results.backends {
            let m = results.get(inst, b);
            if let Some(m) = m {
                if m.outcome == Outcome::Optimal && optimum.is_none() {
                    optimum = m.energy_j;
                }
                infeasible |= m.outcome == Outcome::Infeasible;
            }
            let _ = write!(s, " {} |", instance_cell(m));
        }
        let opt = match (optimum, infeasible) {
            (Some(e), _) => format!("{:.6}", e * 1e3),
            (None, true) => "infeasible".into(),
            _ => "—".into(),
        };
        let _ = writeln!(s, " {opt} |");
    }
    s += "\n</details>\n\n";
    s
}

/// The gap distribution of every backend over a fleet group: median, worst and best of
/// (objective - bound) / objective over the instances with a plan (0 when proved), and the
/// median and worst time of those instances.
fn fleet_gaps(results: &Results, g: &Group) -> String {
    let mut s = String::from("\n| backend | with a plan | gap median | gap worst | gap best | time median · worst |\n|---|---|---|---|---|---|\n");
    for b in &results.backends {
        let mut gaps = Vec::new();
        let mut times = Vec::new();
        for inst in &g.instances {
            if let Some(m) = results.get(inst, b) {
                if let Some(gap) = m.gap() {
                    gaps.push(gap);
                    times.push(m.median_s);
                }
            }
        }
        if gaps.is_empty() {
            continue;
        }
        gaps.sort_by(f64::total_cmp);
        let worst_t = times.iter().copied().fold(0.0, f64::max);
        let _ = writeln!(
            s,
            "| {b} | {}/{} | {:.2}% | {:.2}% | {:.2}% | {} · {} |",
            gaps.len(),
            g.instances.len(),
            100.0 * median(&gaps),
            100.0 * gaps[gaps.len() - 1],
            100.0 * gaps[0],
            fmt_time(median(&times)),
            fmt_time(worst_t)
        );
    }
    s
}

/// The generated section of `docs/benchmarks.md` (between the markers, markers excluded).
pub fn generated(
    results: &Results,
    info: &RunInfo,
    disagreements: &[String],
    limit_s: impl Fn(&Group) -> f64,
) -> String {
    let m = &info.machine;
    let mut s = String::new();
    s += "## The run\n\n| | |\n|---|---|\n";
    let memory = m
        .memory_gib
        .map_or("unknown memory".into(), |g| format!("{g:.1} GiB memory"));
    let _ = writeln!(
        s,
        "| machine | {}, {} logical CPUs, {memory}, Linux {} (host `{}`) |",
        m.cpu, m.cores, m.kernel, m.host
    );
    let _ = writeln!(s, "| revision | `{}` |", m.revision);
    let _ = writeln!(s, "| features | `{}` |", info.features);
    let _ = writeln!(s, "| compiler | {} |", m.rustc);
    let _ = writeln!(s, "| command | `{}` |", info.command);
    let _ = writeln!(s, "| started | {} |", info.date);
    let mode = if info.quick {
        "`--quick` subset"
    } else {
        "full"
    };
    let instances: usize = results.groups.iter().map(|g| g.instances.len()).sum();
    let _ = writeln!(
        s,
        "| suite | {mode}: {} groups, {instances} instances |",
        results.groups.len()
    );
    let _ = writeln!(
        s,
        "| backends | {} |",
        results
            .backends
            .iter()
            .map(|b| format!("`{b}`"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let scip = match &info.scip {
        Ok(v) => format!("{v}, one run per instance"),
        Err(why) => format!("column skipped: {why}"),
    };
    let _ = writeln!(s, "| SCIP | {scip} |");
    let _ = writeln!(
        s,
        "| limits | one thread per solve (decomp: two); per solve {}; up to {} runs per instance |",
        info.limits, info.repeats
    );
    let floor: Vec<String> = results
        .backends
        .iter()
        .filter_map(|b| Some(format!("{b} {}", fmt_mib(*results.floor_kib.get(b)?))))
        .collect();
    if !floor.is_empty() {
        let _ = writeln!(
            s,
            "| memory floor | a measuring process before its first solve: {} |",
            floor.join(", ")
        );
    }
    let _ = writeln!(s, "| wall time | {} |", fmt_duration(info.wall_s));
    let verdict = if disagreements.is_empty() {
        "every backend agrees with every other on every instance".to_string()
    } else {
        format!("**{} disagreements** (listed below)", disagreements.len())
    };
    let _ = writeln!(s, "| agreement | {verdict} |");
    let errors_count = errors(results).len();
    if errors_count > 0 {
        let _ = writeln!(s, "| **errors** | {errors_count} (listed below) |");
    }
    if info.interrupted {
        s += "| **interrupted** | Ctrl-C stopped the run; only what finished is shown |\n";
    }
    s += "\n## Headline\n\n";
    s += &headline(results);
    if !disagreements.is_empty() {
        s += "\n## Disagreements\n\n";
        for d in disagreements {
            let _ = writeln!(s, "- {d}");
        }
    }
    let errors = errors(results);
    if !errors.is_empty() {
        s += "\n## Errors\n\n";
        for e in &errors {
            let _ = writeln!(s, "- {e}");
        }
    }
    s += "\n## Per group\n\n";
    for g in &results.groups {
        s += &group_section(results, g, limit_s(g));
    }
    s
}

/// `h min s` for a duration in seconds.
pub fn fmt_duration(s: f64) -> String {
    let total = s.round() as u64;
    if total >= 60 {
        format!("{} min {} s", total / 60, total % 60)
    } else {
        format!("{s:.1} s")
    }
}

/// The first version of `docs/benchmarks.md`: the text around the generated section, which
/// later runs keep.
const TEMPLATE_HEAD: &str = include_str!("template_head.md");
const TEMPLATE_TAIL: &str = include_str!("template_tail.md");

/// `existing` (the current file, if any) with its generated section replaced by `section`;
/// without markers, the section is inserted before "## Where the time goes" (or appended).
pub fn merge(existing: Option<&str>, section: &str) -> String {
    let block = format!("{BEGIN}\n\n{section}\n{END}\n");
    let Some(text) = existing else {
        return format!("{TEMPLATE_HEAD}\n{block}\n{TEMPLATE_TAIL}");
    };
    if let (Some(b), Some(e)) = (text.find(BEGIN), text.find(END)) {
        if b < e {
            let after = &text[e + END.len()..];
            let after = after.strip_prefix('\n').unwrap_or(after);
            return format!("{}{block}{after}", &text[..b]);
        }
    }
    match text.find("\n## Where the time goes") {
        Some(i) => format!("{}\n\n{block}{}", text[..i].trim_end(), &text[i..]),
        None => format!("{}\n\n{block}", text.trim_end()),
    }
}

/// The CSV header.
pub const CSV_HEADER: &str = "revision,host,features,mode,group,instance,uavs,types,\
sensor_choice,bandwidth,binding_batteries,seed,backend,status,energy_j,bound_j,gap,median_s,\
worst_s,runs,nodes,peak_rss_kib,time_limit_s,note";

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// One CSV row (without newline) for `m` on `inst` of `g`.
pub fn csv_row(
    info: &RunInfo,
    g: &Group,
    inst: &Instance,
    m: &Measurement,
    limit_s: f64,
) -> String {
    let o = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
    [
        csv_field(&info.machine.revision),
        csv_field(&info.machine.host),
        csv_field(&info.features),
        if info.quick { "quick" } else { "full" }.to_string(),
        g.id.clone(),
        inst.name.clone(),
        g.uavs.to_string(),
        g.kind.types().to_string(),
        matches!(g.kind, Kind::Choice | Kind::Motion | Kind::Mission).to_string(),
        csv_field(&inst.bandwidth_word()),
        inst.binding_batteries().to_string(),
        inst.seed.to_string(),
        csv_field(&m.backend),
        m.outcome.to_string(),
        o(m.energy_j),
        o(m.bound_j),
        o(m.gap()),
        format!("{:e}", m.median_s),
        format!("{:e}", m.worst_s),
        m.runs.to_string(),
        m.nodes.map_or(String::new(), |n| n.to_string()),
        m.peak_rss_kib.map_or(String::new(), |n| n.to_string()),
        limit_s.to_string(),
        csv_field(&one_line(&m.note)),
    ]
    .join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_keeps_text_outside_the_markers() {
        let first = merge(None, "TABLE 1");
        assert!(first.contains("TABLE 1") && first.contains("## Where the time goes"));
        let edited = first.replace(
            "## Where the time goes\n",
            "## Where the time goes\n\nProfiles say: forests.\n",
        );
        let second = merge(Some(&edited), "TABLE 2");
        assert!(second.contains("TABLE 2") && !second.contains("TABLE 1"));
        assert!(second.contains("Profiles say: forests."));
        assert_eq!(merge(Some(&second), "TABLE 2"), second);
        let bare = merge(Some("# B\n\n## Where the time goes\n\nx\n"), "T");
        assert!(bare.find("T\n").unwrap() < bare.find("## Where").unwrap());
    }

    #[test]
    fn formats() {
        assert_eq!(fmt_time(0.0123), "12.3 ms");
        assert_eq!(fmt_time(2.5), "2.50 s");
        assert_eq!(fmt_ratio(0.00042), "4.2e-4");
        assert_eq!(fmt_ratio(0.5), "0.500");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
    }
}
