//! The human-readable answer of `uavflow solve` (`--format text`): a header, a table of UAVs
//! with roles, energies and loads, the links, for a motion interval every UAV's motion, and the
//! total against the single-hop baseline (with the information of a tracking interval).

use std::fmt::Write;
use std::path::Path;

use uavflow_model::{
    baseline_plan, evaluate, Interval, Motion, MotionLimits, Node, Problem, Sensing, Target,
    UavEnergy,
};
use uavflow_solvers::{IntervalSolution, Solution, Status};

/// What a tracking interval adds to the text.
#[derive(Debug, Clone, Copy)]
struct Tracking<'a> {
    /// The tracked target.
    target: &'a Target,
    /// For a motion interval: its limits, the start positions (m) and the chosen motions.
    motion: Option<MotionView<'a>>,
}

/// The motion part of a motion interval's answer.
#[derive(Debug, Clone, Copy)]
struct MotionView<'a> {
    /// Speed range and distances of (yawcons) and (colcons).
    limits: &'a MotionLimits,
    /// The interval at its start positions.
    start: &'a Problem,
    /// Every UAV's motion, when there is a plan.
    motions: Option<&'a [Motion]>,
}

/// An energy unit for display: its name and how many of it make one joule.
#[derive(Debug, Clone, Copy, PartialEq)]
struct EnergyUnit {
    /// Name printed after values and in headers, such as `mJ`.
    name: &'static str,
    /// Units per joule, such as 1000 for mJ.
    per_joule: f64,
}

/// J, mJ or µJ, whichever shows `largest_j` (J) with one to four digits before the point.
fn energy_unit(largest_j: f64) -> EnergyUnit {
    if largest_j >= 1.0 {
        EnergyUnit {
            name: "J",
            per_joule: 1.0,
        }
    } else if largest_j >= 1e-3 || largest_j == 0.0 || !largest_j.is_finite() {
        EnergyUnit {
            name: "mJ",
            per_joule: 1e3,
        }
    } else {
        EnergyUnit {
            name: "µJ",
            per_joule: 1e6,
        }
    }
}

/// `x` with four significant digits (no exponent): 5.683, 0.2560, 11.37, 1234; zero as `0`.
pub fn sig4(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    let digits_before = |v: f64| v.abs().log10().floor() as i32;
    let decimals = (3 - digits_before(x)).max(0) as usize;
    let s = format!("{x:.decimals$}");
    // Rounding may add a digit (9.9996 -> 10.000); drop one decimal then.
    match s.parse::<f64>() {
        Ok(r) if decimals > 0 && digits_before(r) > digits_before(x) => {
            format!("{x:.prec$}", prec = decimals - 1)
        }
        _ => s,
    }
}

/// A duration in s, as µs, ms or s with four significant digits.
fn duration(seconds: f64) -> String {
    if seconds < 1e-3 {
        format!("{} µs", sig4(seconds * 1e6))
    } else if seconds < 1.0 {
        format!("{} ms", sig4(seconds * 1e3))
    } else {
        format!("{} s", sig4(seconds))
    }
}

/// Lays out rows of cells in columns, indented by two spaces and two spaces apart: the first
/// `left` columns aligned left, the rest right.
fn table(rows: &[Vec<String>], left: usize) -> String {
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for row in rows {
        let mut line = String::from("  ");
        for (c, cell) in row.iter().enumerate() {
            let pad = " ".repeat(widths[c].saturating_sub(cell.chars().count()));
            if c > 0 {
                line.push_str("  ");
            }
            if c < left {
                line.push_str(cell);
                line.push_str(&pad);
            } else {
                line.push_str(&pad);
                line.push_str(cell);
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Plural `s` for a count.
fn plural(count: usize) -> &'static str {
    if count == 1 {
        ""
    } else {
        "s"
    }
}

/// Renders the answer for `problem` read from `file` as the text `uavflow solve` prints.
pub fn render(file: &Path, problem: &Problem, solution: &Solution) -> String {
    let tracking = problem.target().map(|target| Tracking {
        target,
        motion: None,
    });
    render_with(file, problem, solution, tracking)
}

/// Renders `answer` for `interval` read from `file`: energies, links and baseline at the
/// problem the plan was checked on (the end positions of a motion interval), and every UAV's
/// motion.
pub fn render_interval(file: &Path, interval: &Interval, answer: &IntervalSolution) -> String {
    match interval {
        Interval::Fixed(_) => render(file, answer.problem(), answer.solution()),
        Interval::Moving(m) => {
            let tracking = Tracking {
                target: m.target(),
                motion: Some(MotionView {
                    limits: m.limits(),
                    start: m.start(),
                    motions: answer.motion(),
                }),
            };
            render_with(file, answer.problem(), answer.solution(), Some(tracking))
        }
    }
}

/// Degrees in `rad` radians.
fn degrees(rad: f64) -> f64 {
    rad.to_degrees()
}

/// Renders the answer, with what a tracking interval adds when `tracking` is given.
fn render_with(
    file: &Path,
    problem: &Problem,
    solution: &Solution,
    tracking: Option<Tracking<'_>>,
) -> String {
    let mut out = String::new();
    let motion = tracking.and_then(|t| t.motion);
    // Writing into a String cannot fail; the results of `writeln!` are ignored below.
    let radio = problem.radio();
    let capacity_bits = radio.capacity_bits();
    let baseline = evaluate(problem, &baseline_plan(problem));
    let energy_j = solution.energy_j();
    // With energy weights the search minimises sum_i w_i E_i: saving, bound and gap are on it.
    let weighted = problem.is_weighted();
    let objective_j = solution.objective_j();
    let bound_j = solution.bound_j();
    let largest = [
        Some(baseline.energy_j),
        Some(baseline.objective_j),
        energy_j,
        objective_j,
        bound_j,
    ]
    .into_iter()
    .flatten()
    .filter(|v| v.is_finite())
    .fold(0.0_f64, f64::max);
    let unit = energy_unit(largest);
    let show = |j: f64| format!("{} {}", sig4(j * unit.per_joule), unit.name);
    let stats = solution.stats();

    let status_note = match solution.status() {
        Status::Optimal => "proven within the solver's optimality gap",
        Status::Feasible if motion.is_some() => {
            "the motion search is local: the plan is feasible, the lower bound is the optimum at \
             the closest reachable positions; see the gap"
        }
        Status::Feasible => "a limit stopped the search; the plan is feasible, see the gap",
        Status::Infeasible => "no plan exists",
        Status::LimitReached => "a limit stopped the search before any plan was found",
    };
    let _ = writeln!(out, "file:        {}", file.display());
    let _ = writeln!(out, "solver:      {}", solution.solver());
    let _ = writeln!(out, "status:      {} ({status_note})", solution.status());
    let _ = writeln!(
        out,
        "solve time:  {} ({} node{})",
        duration(stats.seconds),
        stats.nodes,
        plural(stats.nodes as usize)
    );
    let sensing = match (problem.sensing(), tracking) {
        (Sensing::Fixed(_), _) => "fixed sensors",
        (Sensing::Choice(_), Some(_)) => "sensors chosen against the target",
        (Sensing::Choice(_), None) => "sensor choice",
    };
    let _ = writeln!(
        out,
        "instance:    {} UAV{}, {} data type{}, {sensing}; L = {} bit, B*h = {} bit \
         (B = {} bit/s, h = {} s){}",
        problem.n(),
        plural(problem.n()),
        problem.m(),
        plural(problem.m()),
        radio.packet_bits,
        capacity_bits,
        radio.bandwidth_bps,
        radio.interval_s,
        if radio.shared_channel() {
            ", one channel shared by the fleet"
        } else {
            ""
        }
    );
    if let Some(t) = tracking {
        let target = t.target;
        let _ = writeln!(
            out,
            "target:      at ({}, {}) m, r_s = {} m, pi_min = {} ({}, K = {:e}, kexp = {}, {} \
             observed dims)",
            target.position[0],
            target.position[1],
            target.sensing_range_m,
            target.min_info,
            target.information.name(),
            target.noise_coeff,
            target.noise_exponent,
            target.observed_dims
        );
    }
    if let Some(m) = motion {
        let _ = writeln!(
            out,
            "motion:      decided with the routing: v in [{}, {}] m/s, r_safe = {} m, r_c = {} \
             m; every distance below is at the end positions",
            m.limits.speed_mps[0], m.limits.speed_mps[1], m.limits.safety_m, m.limits.comm_range_m
        );
    }
    out.push('\n');

    if let Some(checked) = solution.plan() {
        let plan = checked.plan();
        let evaluation = checked.evaluation();
        let roles = plan.roles(problem.n(), problem.m());
        let e = |j: f64| sig4(j * unit.per_joule);
        let u = unit.name;
        let mut rows = vec![vec![
            "UAV".to_string(),
            "roles".to_string(),
            format!("sense {u}"),
            format!("process {u}"),
            format!("receive {u}"),
            format!("transmit {u}"),
            format!("total {u}"),
            "load kbit".to_string(),
            "load % B*h".to_string(),
        ]];
        let mut sum = UavEnergy::default();
        for (i, energy) in evaluation.uavs.iter().enumerate() {
            let role = roles.get(i).map(ToString::to_string).unwrap_or_default();
            rows.push(vec![
                i.to_string(),
                role,
                e(energy.sense_j),
                e(energy.process_j),
                e(energy.receive_j),
                e(energy.transmit_j),
                e(energy.energy_j),
                format!("{:.3}", energy.load_bits / 1e3),
                format!("{:.1}", 100.0 * energy.load_bits / capacity_bits),
            ]);
            sum.sense_j += energy.sense_j;
            sum.process_j += energy.process_j;
            sum.receive_j += energy.receive_j;
            sum.transmit_j += energy.transmit_j;
            sum.energy_j += energy.energy_j;
        }
        rows.push(vec![
            "all".to_string(),
            String::new(),
            e(sum.sense_j),
            e(sum.process_j),
            e(sum.receive_j),
            e(sum.transmit_j),
            e(sum.energy_j),
        ]);
        out.push_str(&table(&rows, 2));
        out.push('\n');

        let _ = writeln!(out, "links (packets per interval, distance):");
        if plan.links.is_empty() {
            let _ = writeln!(out, "  (none)");
        }
        let mut links: Vec<_> = plan.links.iter().collect();
        links.sort_by_key(|l| (l.data_type, l.from));
        let mut link_rows = Vec::new();
        for link in links {
            // The plan has passed the checker, so its indices exist; stay defensive anyway.
            let in_range = link.from < problem.n()
                && match link.to {
                    Node::Base(k) => k < problem.n_bases(),
                    Node::Uav(j) => j < problem.n(),
                };
            // The file's spelling: "base" for the one `base`, "base k" in a `bases` list.
            let to = match link.to {
                Node::Base(_) if !problem.lists_bases() => "base".to_string(),
                to => to.to_string(),
            };
            let distance = if in_range {
                format!("({:.1} m)", problem.distance_m(link.from, link.to))
            } else {
                String::new()
            };
            link_rows.push(vec![
                format!("UAV {} -> {to}", link.from),
                format!("type {}", link.data_type),
                format!("{:.3} packets", link.packets),
                distance,
            ]);
        }
        out.push_str(&table(&link_rows, 2));
        out.push('\n');
    }

    if let Some(MotionView {
        start,
        motions: Some(motions),
        ..
    }) = motion
    {
        let _ = writeln!(
            out,
            "motion (constant speed and heading over h = {} s):",
            radio.interval_s
        );
        let mut rows = vec![vec![
            "UAV".to_string(),
            "speed m/s".to_string(),
            "heading rad".to_string(),
            "heading deg".to_string(),
            "start m".to_string(),
            "end m".to_string(),
        ]];
        for (i, (m, u)) in motions.iter().zip(start.uavs()).enumerate() {
            rows.push(vec![
                i.to_string(),
                format!("{:.3}", m.speed_mps),
                format!("{:.4}", m.heading_rad),
                format!("{:.1}", degrees(m.heading_rad)),
                format!("({:.1}, {:.1})", u.position[0], u.position[1]),
                format!("({:.1}, {:.1})", m.end_position[0], m.end_position[1]),
            ]);
        }
        out.push_str(&table(&rows, 1));
        out.push('\n');
    }

    if let Some(reason) = solution.reason() {
        let _ = writeln!(out, "reason:           {reason}");
    }
    if let Some(total) = energy_j {
        let _ = writeln!(out, "total energy:     {}", show(total));
    }
    if let (true, Some(objective)) = (weighted, objective_j) {
        let _ = writeln!(
            out,
            "objective:        {} (sum_i w_i E_i with the snapshot's energy weights)",
            show(objective)
        );
    }
    if let (true, Some(checked)) = (radio.shared_channel(), solution.plan()) {
        let sent = checked.evaluation().channel_bits;
        let _ = writeln!(
            out,
            "shared channel:   {} kbit sent of B*h = {} kbit ({:.1} %)",
            sig4(sent / 1e3),
            sig4(capacity_bits / 1e3),
            100.0 * sent / capacity_bits
        );
    }
    if let (Some(t), Sensing::Choice(choice), Some(checked)) =
        (tracking, problem.sensing(), solution.plan())
    {
        let _ = writeln!(
            out,
            "information:      {} (the sensors' pi_i summed; pi_min = {})",
            sig4(choice.information(&checked.plan().sensors)),
            t.target.min_info
        );
    }
    let who = match (problem.sensing(), tracking, motion) {
        (Sensing::Fixed(_), _, _) => "every sensor sends its own data",
        (Sensing::Choice(_), Some(_), Some(m)) if m.motions.is_some() => {
            "every UAV within sensing range at the end positions senses and sends"
        }
        (Sensing::Choice(_), Some(_), Some(_)) => {
            "every UAV within sensing range at the start positions senses and sends"
        }
        (Sensing::Choice(_), Some(_), None) => "every UAV within sensing range senses and sends",
        (Sensing::Choice(_), None, _) => "every eligible UAV senses and sends",
    };
    // With several bases the baseline sends to each sender's nearest one.
    let to = if problem.n_bases() > 1 {
        "its nearest base"
    } else {
        "the base"
    };
    let baseline_note = format!("{who} straight to {to}");
    let baseline_violates: Vec<&str> = {
        let mut labels: Vec<&str> = baseline
            .violations
            .iter()
            .map(|v| v.constraint.label())
            .collect();
        labels.dedup();
        labels
    };
    let violates = if baseline_violates.is_empty() {
        String::new()
    } else {
        format!(
            "; that plan itself violates {}",
            baseline_violates.join(", ")
        )
    };
    let _ = writeln!(
        out,
        "baseline energy:  {} ({baseline_note}{violates})",
        show(baseline.energy_j)
    );
    if weighted {
        let _ = writeln!(out, "baseline obj.:    {}", show(baseline.objective_j));
    }
    let (compared, base, of) = if weighted {
        (objective_j, baseline.objective_j, " objective")
    } else {
        (energy_j, baseline.energy_j, "")
    };
    if let Some(total) = compared {
        let saving = if base > 0.0 {
            format!("{:.2} % of the baseline{of}", 100.0 * (base - total) / base)
        } else {
            "n/a (the baseline uses no energy)".to_string()
        };
        let _ = writeln!(out, "saving:           {saving}");
    }
    if solution.status() != Status::Optimal {
        if let Some(bound) = bound_j {
            let _ = writeln!(out, "lower bound:      {}", show(bound));
            if let Some(total) = compared {
                let gap = if total > 0.0 {
                    format!("{} %", sig4(100.0 * (total - bound).max(0.0) / total))
                } else {
                    "0 %".to_string()
                };
                let what = if weighted {
                    "objective"
                } else {
                    "total energy"
                };
                let _ = writeln!(
                    out,
                    "gap:              {gap} ({what} above the lower bound)"
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavflow_model::{baseline_plan, Snapshot};
    use uavflow_solvers::SolveStats;

    const CONTRACT: &str = include_str!("../../../tests/snapshots/valid/contract_example.json");
    const STATS: SolveStats = SolveStats {
        seconds: 0.0004,
        nodes: 3,
    };

    fn contract() -> Problem {
        Snapshot::parse_problem(CONTRACT).expect("the contract example is valid")
    }

    #[test]
    fn optimal_plan_shows_table_links_and_saving() {
        let problem = contract();
        let plan = baseline_plan(&problem);
        let solution = Solution::optimal("test", &problem, plan, STATS).expect("feasible");
        let text = render(Path::new("x.json"), &problem, &solution);
        for needle in [
            "file:        x.json",
            "solver:      test",
            "status:      optimal",
            "solve time:  400.0 µs (3 nodes)",
            "B*h = 7000 bit",
            "sense mJ",
            "transmit mJ",
            "load kbit",
            "load % B*h",
            "sensor(0)",
            "idle",
            "5.606",
            "73.1",
            "UAV 0 -> base  type 0  5.000 packets  (100.0 m)",
            "UAV 1 -> base  type 0  5.000 packets  (100.0 m)",
            "total energy:     11.21 mJ",
            "baseline energy:  11.21 mJ (every sensor sends its own data straight to the base)",
            "saving:           0.00 % of the baseline",
        ] {
            assert!(text.contains(needle), "missing {needle:?} in\n{text}");
        }
        assert!(!text.contains("gap:"), "{text}");
    }

    #[test]
    fn feasible_plan_shows_bound_and_gap() {
        let problem = contract();
        let plan = baseline_plan(&problem);
        let energy = evaluate(&problem, &plan).energy_j;
        let solution =
            Solution::feasible("test", &problem, plan, 0.9 * energy, STATS).expect("feasible");
        let text = render(Path::new("x.json"), &problem, &solution);
        assert!(text.contains("status:      feasible"), "{text}");
        assert!(text.contains("lower bound:      10.09 mJ"), "{text}");
        assert!(text.contains("gap:              10.00 %"), "{text}");
    }

    #[test]
    fn infeasible_and_limit_reached_show_the_reason() {
        let problem = contract();
        let solution = Solution::infeasible("test", "(bw): UAV 1 cannot fit".into(), STATS);
        let text = render(Path::new("x.json"), &problem, &solution);
        assert!(text.contains("status:      infeasible"), "{text}");
        assert!(
            text.contains("reason:           (bw): UAV 1 cannot fit"),
            "{text}"
        );
        assert!(text.contains("baseline energy:"), "{text}");
        assert!(!text.contains("total energy:"), "{text}");
        assert!(!text.contains("links"), "{text}");

        let solution =
            Solution::limit_reached("test", Some(5e-3), "time limit of 1 s".into(), STATS);
        let text = render(Path::new("x.json"), &problem, &solution);
        assert!(text.contains("status:      limit_reached"), "{text}");
        assert!(
            text.contains("reason:           time limit of 1 s"),
            "{text}"
        );
        assert!(text.contains("lower bound:      5.000 mJ"), "{text}");
    }

    /// The interval of the snapshot `text` and its answer by `dp`.
    fn tracking_answer(text: &str) -> (Interval, IntervalSolution) {
        let interval = Snapshot::parse_interval(text).expect("the fixture is valid");
        let solver = uavflow_solvers::Backend::Dp
            .solver()
            .expect("dp is compiled");
        let answer =
            uavflow_solvers::solve_interval(solver.as_ref(), &interval, &Default::default())
                .expect("dp solves it");
        (interval, answer)
    }

    #[test]
    fn a_motion_answer_shows_every_uavs_motion_and_the_information() {
        let (interval, answer) = tracking_answer(include_str!(
            "../../../tests/snapshots/tracking/contract_example.json"
        ));
        let text = render_interval(Path::new("t.json"), &interval, &answer);
        for needle in [
            "sensors chosen against the target",
            "motion:      decided with the routing",
            "motion (constant speed and heading over h = 1 s):",
            "UAV  speed m/s  heading rad  heading deg",
            "(0.0, 100.0)",
            "(100.0, 100.0)",
            "information:      ",
            "within sensing range at the end positions",
        ] {
            assert!(text.contains(needle), "missing {needle:?} in\n{text}");
        }
    }

    #[test]
    fn a_motion_answer_without_a_plan_has_its_baseline_at_the_start() {
        let (interval, answer) = tracking_answer(include_str!(
            "../../../tests/snapshots/tracking/target_out_of_reach.json"
        ));
        let text = render_interval(Path::new("t.json"), &interval, &answer);
        assert!(text.contains("status:      infeasible"), "{text}");
        assert!(text.contains("at the start positions"), "{text}");
        assert!(!text.contains("motion (constant"), "{text}");
        assert!(!text.contains("information:"), "{text}");
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(5.6832), "5.683");
        assert_eq!(sig4(0.256), "0.2560");
        assert_eq!(sig4(11.2128), "11.21");
        assert_eq!(sig4(1234.4), "1234");
        assert_eq!(sig4(123456.0), "123456");
        assert_eq!(sig4(9.9996), "10.00");
        assert_eq!(sig4(-0.5), "-0.5000");
        assert_eq!(sig4(0.0), "0");
        assert_eq!(sig4(f64::INFINITY), "inf");
    }

    #[test]
    fn units_keep_values_readable() {
        assert_eq!(energy_unit(11.2e-3).name, "mJ");
        assert_eq!(energy_unit(2.5).name, "J");
        assert_eq!(energy_unit(3e-5).name, "µJ");
        assert_eq!(energy_unit(0.0).name, "mJ");
    }

    #[test]
    fn durations_pick_a_unit() {
        assert_eq!(duration(0.0004), "400.0 µs");
        assert_eq!(duration(0.0123), "12.30 ms");
        assert_eq!(duration(2.0), "2.000 s");
    }

    #[test]
    fn table_aligns_columns() {
        let rows = vec![
            vec!["a".to_string(), "1".to_string()],
            vec!["bbb".to_string(), "22".to_string()],
        ];
        assert_eq!(table(&rows, 1), "  a     1\n  bbb  22\n");
    }
}
