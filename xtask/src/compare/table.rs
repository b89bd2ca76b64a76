//! The comparison's table of one mission: per strategy the energy, FND, HND and LND, the data
//! delivered to the base before each (per data type) and, in tracking, the RMSE of the target
//! estimate; printed, as markdown (a generated block of docs/strategies.md), as CSV rows, and
//! as quoted values.

use std::fmt::Write as _;

use uavflow_sim::{Outcome, StopReason};

use super::Flown;
use crate::reproduce::quotes::Quotes;
use crate::reproduce::strategies::fallbacks;

/// The header of `compare.csv`; the `*_bits` fields list the bits per data type index (as each
/// interval numbers its types), separated by `;`.
pub const CSV_HEADER: &str =
    "mission,strategy,battery_j,intervals,stop,energy_j,fallbacks,fnd,hnd,lnd,\
before_fnd_bits,before_hnd_bits,before_lnd_bits,delivered_bits,sensed_bits,position_rmse_m\n";

/// Pairs of strategies whose lifetimes the documents compare (a over b), as the protocol papers
/// state their gains.
const RATIOS: [(&str, &str); 5] = [
    ("pegasis", "leach"),
    ("leach", "direct"),
    ("leach", "mte"),
    ("pegasis", "direct"),
    ("optimal", "direct"),
];

/// How a mission's energies and data are shown.
struct Units {
    energy: &'static str,
    energy_per_j: f64,
    data: &'static str,
    data_per_bit: f64,
}

fn units(mission: &str) -> Units {
    match mission {
        "mapping" => Units {
            energy: "kJ",
            energy_per_j: 1e-3,
            data: "Gbit",
            data_per_bit: 1e-9,
        },
        _ => Units {
            energy: "J",
            energy_per_j: 1.0,
            data: "Mbit",
            data_per_bit: 1e-6,
        },
    }
}

/// Bits delivered to the base per data type index in the intervals before `k` (all of them for
/// `None`), bit.
pub fn delivered_before(outcome: &Outcome, packet_bits: f64, k: Option<usize>) -> Vec<f64> {
    let mut bits: Vec<f64> = Vec::new();
    for r in outcome
        .rows
        .iter()
        .filter(|r| k.is_none_or(|k| r.interval < k))
    {
        for l in r.links.iter().filter(|l| l.to.is_base()) {
            if bits.len() <= l.data_type {
                bits.resize(l.data_type + 1, 0.0);
            }
            bits[l.data_type] += l.packets * packet_bits;
        }
    }
    bits
}

/// Bits the fleet sensed over the whole run (every stream of every sensor, before any
/// aggregation: the data the delivered bits stand for), bit.
pub fn sensed(f: &Flown) -> f64 {
    let streams: usize = f
        .outcome
        .rows
        .iter()
        .flat_map(|r| r.uavs.iter().map(|u| u.sensor.len()))
        .sum();
    streams as f64 * f.sensing_rate_packets * f.packet_bits
}

/// Why a run stopped, in a few words.
pub fn stop_words(o: &Outcome) -> String {
    match &o.summary.stop {
        StopReason::MissionComplete => "mission complete".into(),
        StopReason::BatteryDepleted { .. } if o.summary.lifetime.last_depleted.is_some() => {
            "every UAV out".into()
        }
        StopReason::BatteryDepleted { interval, .. } => format!("battery at {interval}"),
        StopReason::Infeasible { interval, .. } => format!("infeasible at {interval}"),
        StopReason::LimitReached { interval, .. } => format!("solver limit at {interval}"),
        StopReason::Interrupted => "interrupted".into(),
        StopReason::IntervalLimit => "interval limit".into(),
    }
}

/// Widths of the printed table's columns, in the order of the markdown table's.
const WIDTHS: [usize; 14] = [9, 9, 18, 12, 9, 5, 5, 5, 22, 22, 22, 22, 14, 9];

/// One row of the printed table: the first column left-aligned, the rest right-aligned.
fn text_row(cells: &[String]) -> String {
    let mut line = String::new();
    for (k, (c, w)) in cells.iter().zip(WIDTHS).enumerate() {
        let _ = match k {
            0 | 2 => write!(line, "{c:<w$} "),
            _ => write!(line, "{c:>w$} "),
        };
    }
    line.trim_end().to_string() + "\n"
}

/// One row of a markdown table.
fn markdown_row(cells: &[String]) -> String {
    format!("| {} |\n", cells.join(" | "))
}

/// The tracking run's RMSE of the target's position estimate over the whole run, m.
fn rmse_m(o: &Outcome) -> Option<f64> {
    o.summary
        .mission
        .get("position_rmse_m")
        .and_then(|v| v.as_f64())
}

/// The table of `mission`'s runs `flown` (one per strategy) and its `reference` (direct
/// without a battery limit): printed text returned, markdown recorded as the block
/// `compare.{mission}.table`, rows appended to `csv`, values recorded in `q`.
pub fn report(
    mission: &str,
    flown: &[&Flown],
    reference: &Flown,
    q: &mut Quotes,
    csv: &mut String,
) -> String {
    let u = units(mission);
    let prefix = format!("compare.{mission}");
    let r = &reference.outcome.summary;
    let direct_mean_j = r.energy_j / (r.intervals.max(1) * reference.uavs.max(1)) as f64;
    let battery_j = flown.first().and_then(|f| f.battery_j).unwrap_or(f64::NAN);
    q.value(format!("{prefix}.battery_j"), battery_j);
    q.value(format!("{prefix}.battery_kj"), battery_j / 1000.0);
    q.value(format!("{prefix}.reference_intervals"), r.intervals as f64);
    q.value(format!("{prefix}.direct_mean_j"), direct_mean_j);
    q.value(
        format!("{prefix}.battery_direct_intervals"),
        battery_j / direct_mean_j,
    );
    let h = flown.first().map_or(1.0, |f| f.interval_s);
    q.value(format!("{prefix}.interval_s"), h);
    let tracking = mission == "tracking";
    let mut text = format!(
        "{mission}: {battery_j} J per UAV, {:.4} J per UAV and interval of direct transmission \
         without limit ({} intervals), so a battery lasts {:.1} such intervals\n",
        direct_mean_j,
        r.intervals,
        battery_j / direct_mean_j
    );
    let mut head: Vec<String> = [
        "strategy",
        "intervals",
        "stop",
        &format!("energy ({})", u.energy),
        "fallbacks",
        "FND",
        "HND",
        "LND",
        &format!("data before FND ({})", u.data),
        &format!("before HND ({})", u.data),
        &format!("before LND ({})", u.data),
        &format!("whole run ({})", u.data),
        &format!("sensed ({})", u.data),
    ]
    .map(String::from)
    .to_vec();
    if tracking {
        head.push("RMSE (m)".into());
    }
    let mut md = markdown_row(&head);
    md.push_str(&markdown_row(&vec!["---".to_string(); head.len()]));
    text.push_str(&text_row(&head));
    let mark = |k: Option<usize>| k.map_or("-".to_string(), |k| k.to_string());
    let per_type = |bits: &[f64]| -> String {
        bits.iter()
            .map(|b| format!("{:.4}", b * u.data_per_bit))
            .collect::<Vec<_>>()
            .join(" + ")
    };
    let listed = |bits: &[f64]| -> String {
        bits.iter()
            .map(|b| format!("{b:e}"))
            .collect::<Vec<_>>()
            .join(";")
    };
    for f in flown {
        let o = &f.outcome;
        let s = &o.summary;
        let l = &s.lifetime;
        let name = f.case.strategy().name();
        let marks = [l.first_depleted, l.half_depleted, l.last_depleted];
        let before: Vec<Option<Vec<f64>>> = marks
            .iter()
            .map(|k| k.map(|k| delivered_before(o, f.packet_bits, Some(k))))
            .collect();
        let all = delivered_before(o, f.packet_bits, None);
        let sensed_data = sensed(f) * u.data_per_bit;
        let shown = |b: &Option<Vec<f64>>| b.as_deref().map_or("-".to_string(), per_type);
        let rmse = if tracking { rmse_m(o) } else { None };
        let stop = stop_words(o);
        let fb = fallbacks(o);
        let energy = s.energy_j * u.energy_per_j;
        let mut cells = vec![
            name.to_string(),
            s.intervals.to_string(),
            stop.clone(),
            format!("{energy:.4}"),
            fb.to_string(),
            mark(marks[0]),
            mark(marks[1]),
            mark(marks[2]),
            shown(&before[0]),
            shown(&before[1]),
            shown(&before[2]),
            per_type(&all),
            format!("{sensed_data:.4}"),
        ];
        cells.extend(rmse.map(|r| format!("{r:.3}")));
        text.push_str(&text_row(&cells));
        md.push_str(&markdown_row(&cells));
        let _ = writeln!(
            csv,
            "{mission},{name},{},{},\"{}\",{:e},{fb},{},{},{},{},{},{},{},{:e},{}",
            f.battery_j.map_or(String::new(), |b| b.to_string()),
            s.intervals,
            s.stop.describe().replace('"', "'"),
            s.energy_j,
            marks[0].map_or(String::new(), |k| k.to_string()),
            marks[1].map_or(String::new(), |k| k.to_string()),
            marks[2].map_or(String::new(), |k| k.to_string()),
            before[0].as_deref().map_or(String::new(), listed),
            before[1].as_deref().map_or(String::new(), listed),
            before[2].as_deref().map_or(String::new(), listed),
            listed(&all),
            sensed(f),
            rmse.map_or(String::new(), |r| format!("{r:e}")),
        );
        let out: Vec<String> = l
            .depletions
            .iter()
            .map(|d| format!("UAV {} at {}", d.uav, d.interval))
            .collect();
        let aggregating: Vec<String> = s
            .uavs
            .iter()
            .map(|u| u.aggregator_intervals.to_string())
            .collect();
        let _ = writeln!(
            text,
            "          out: {}; intervals aggregating per UAV: {}",
            out.join(", "),
            aggregating.join(", ")
        );
        let v = format!("{prefix}.{name}");
        q.value(format!("{v}.intervals"), s.intervals as f64);
        q.value(format!("{v}.energy_{}", u.energy.to_lowercase()), energy);
        q.value(
            format!("{v}.energy_per_interval_j"),
            s.energy_j / s.intervals.max(1) as f64,
        );
        q.value(format!("{v}.fallbacks"), fb as f64);
        for (tag, (k, b)) in ["fnd", "hnd", "lnd"].iter().zip(marks.iter().zip(&before)) {
            if let (Some(k), Some(b)) = (k, b) {
                q.value(format!("{v}.{tag}"), *k as f64);
                q.value(format!("{v}.{tag}_s"), *k as f64 * f.interval_s);
                q.value(
                    format!("{v}.before_{tag}_{}", u.data.to_lowercase()),
                    b.iter().sum::<f64>() * u.data_per_bit,
                );
            }
        }
        q.value(
            format!("{v}.delivered_{}", u.data.to_lowercase()),
            all.iter().sum::<f64>() * u.data_per_bit,
        );
        q.value(format!("{v}.sensed_{}", u.data.to_lowercase()), sensed_data);
        if let Some(r) = rmse {
            q.value(format!("{v}.rmse_m"), r);
        }
    }
    let lifetime = |name: &str| {
        flown
            .iter()
            .find(|f| f.case.strategy().name() == name)
            .map(|f| &f.outcome.summary.lifetime)
    };
    for (a, b) in RATIOS {
        let (Some(la), Some(lb)) = (lifetime(a), lifetime(b)) else {
            continue;
        };
        for (tag, ka, kb) in [
            ("fnd", la.first_depleted, lb.first_depleted),
            ("hnd", la.half_depleted, lb.half_depleted),
            ("lnd", la.last_depleted, lb.last_depleted),
        ] {
            if let (Some(ka), Some(kb)) = (ka, kb) {
                if kb > 0 {
                    q.value(
                        format!("{prefix}.{a}_over_{b}_{tag}"),
                        ka as f64 / kb as f64,
                    );
                }
            }
        }
    }
    q.block(format!("{prefix}.table"), md);
    text
}
