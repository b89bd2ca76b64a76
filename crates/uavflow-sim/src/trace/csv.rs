//! The CSV form of a trace: one line per interval, fixed columns for a fleet of n UAVs. Numbers
//! are written in Rust's shortest round-trip form, so the CSV holds exactly the values of the
//! JSON Lines trace; lists of data types are space separated, links `FROM>TO:TYPE:PACKETS`
//! joined by `;` (TO is a UAV index or `base`). No field contains a comma or a quote.

use crate::trace::row::{LinkTarget, TraceRow};

/// Per-interval columns, before the per-UAV ones.
const INTERVAL_COLUMNS: [&str; 12] = [
    "interval",
    "time_s",
    "status",
    "solver",
    "data_types",
    "energy_j",
    "baseline_j",
    "normalised",
    "baseline_feasible",
    "bound_j",
    "solve_s",
    "nodes",
];

/// Columns of every UAV, prefixed `uav{i}_`.
const UAV_COLUMNS: [&str; 14] = [
    "x_m",
    "y_m",
    "battery_j",
    "energy_j",
    "sense_j",
    "process_j",
    "receive_j",
    "transmit_j",
    "load_bits",
    "baseline_j",
    "sensor",
    "relay",
    "aggregator",
    "roles",
];

/// The header line (without newline) for a fleet of `n` UAVs.
pub fn header(n: usize) -> String {
    let mut cols: Vec<String> = INTERVAL_COLUMNS.iter().map(|c| c.to_string()).collect();
    for i in 0..n {
        cols.extend(UAV_COLUMNS.iter().map(|c| format!("uav{i}_{c}")));
    }
    cols.push("links".into());
    cols.join(",")
}

fn list(types: &[usize]) -> String {
    types
        .iter()
        .map(|z| z.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| x.to_string())
}

/// Roles in words without commas: `sensor(0 1) aggregator(0)`, or `idle`.
fn roles(sensor: &[usize], relay: &[usize], aggregator: &[usize]) -> String {
    let parts: Vec<String> = [
        ("sensor", sensor),
        ("relay", relay),
        ("aggregator", aggregator),
    ]
    .iter()
    .filter(|(_, t)| !t.is_empty())
    .map(|(name, t)| format!("{name}({})", list(t)))
    .collect();
    if parts.is_empty() {
        "idle".into()
    } else {
        parts.join(" ")
    }
}

/// The CSV line (without newline) of `row`.
pub fn line(row: &TraceRow) -> String {
    let mut cells = vec![
        row.interval.to_string(),
        row.time_s.to_string(),
        row.status.clone(),
        row.solver.clone(),
        row.data_types.to_string(),
        row.energy_j.to_string(),
        row.baseline_j.to_string(),
        row.normalised.to_string(),
        row.baseline_feasible.to_string(),
        opt(row.bound_j),
        row.solve_s.to_string(),
        row.nodes.to_string(),
    ];
    for u in &row.uavs {
        cells.extend([
            u.x_m.to_string(),
            u.y_m.to_string(),
            opt(u.battery_j),
            u.energy_j.to_string(),
            u.sense_j.to_string(),
            u.process_j.to_string(),
            u.receive_j.to_string(),
            u.transmit_j.to_string(),
            u.load_bits.to_string(),
            u.baseline_j.to_string(),
            list(&u.sensor),
            list(&u.relay),
            list(&u.aggregator),
            roles(&u.sensor, &u.relay, &u.aggregator),
        ]);
    }
    let links: Vec<String> = row
        .links
        .iter()
        .map(|l| {
            let to = match l.to {
                LinkTarget::Uav(j) => j.to_string(),
                LinkTarget::Base => "base".into(),
            };
            format!("{}>{to}:{}:{}", l.from, l.data_type, l.packets)
        })
        .collect();
    cells.push(links.join(";"));
    cells.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_has_one_column_per_cell() {
        assert_eq!(header(2).split(',').count(), 12 + 2 * 14 + 1);
        assert!(header(1).contains("uav0_aggregator"));
    }

    #[test]
    fn roles_in_words() {
        assert_eq!(roles(&[0, 1], &[], &[1]), "sensor(0 1) aggregator(1)");
        assert_eq!(roles(&[], &[], &[]), "idle");
    }
}
