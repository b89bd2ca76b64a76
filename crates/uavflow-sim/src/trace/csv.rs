//! The CSV form of a trace: one line per interval. The columns are fixed at the start of the run:
//! the interval's own, then every UAV's (prefixed `uav{i}_`; with its motion when the mission
//! decides it), then the mission's own columns, then the links. Numbers are written in Rust's
//! shortest round-trip form, so the CSV holds exactly the values of the JSON Lines trace; lists
//! are space separated, links `FROM>TO:TYPE:PACKETS` joined by `;` (TO is a UAV index, `base`,
//! or `base{k}` for base k of a `bases` list). A mission's text that holds a comma, a quote or a line break is quoted as RFC 4180
//! says.

use serde_json::Value;

use crate::record::{LinkTarget, RunInfo, TraceRow};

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

/// Motion columns of every UAV, after its other columns, when the mission decides motion.
const MOTION_COLUMNS: [&str; 4] = ["speed_mps", "heading_rad", "end_x_m", "end_y_m"];

/// The header line (without newline) of a run.
pub fn header(info: &RunInfo) -> String {
    let mut cols: Vec<String> = INTERVAL_COLUMNS.iter().map(|c| c.to_string()).collect();
    for i in 0..info.uavs {
        cols.extend(UAV_COLUMNS.iter().map(|c| format!("uav{i}_{c}")));
        if info.decides_motion {
            cols.extend(MOTION_COLUMNS.iter().map(|c| format!("uav{i}_{c}")));
        }
    }
    cols.extend(info.columns.iter().map(|c| quoted(&c.name)));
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

/// `text` as one CSV cell: quoted (quotes doubled) only when it holds a comma, quote or newline.
fn quoted(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// One value of a mission column as a cell: null empty, numbers in shortest round-trip form,
/// lists space separated, objects as compact JSON.
fn cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(x) => match (x.as_u64(), x.as_i64(), x.as_f64()) {
            (Some(u), _, _) => u.to_string(),
            (None, Some(i), _) => i.to_string(),
            (None, None, Some(f)) => f.to_string(),
            _ => x.to_string(),
        },
        Value::String(s) => quoted(s),
        Value::Array(items) => quoted(
            &items
                .iter()
                .map(|x| match x {
                    Value::String(s) => s.clone(),
                    other => cell(other),
                })
                .collect::<Vec<_>>()
                .join(" "),
        ),
        Value::Object(_) => quoted(&v.to_string()),
    }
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

/// The CSV line (without newline) of `row` in a run started with `info`.
pub fn line(row: &TraceRow, info: &RunInfo) -> String {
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
        if info.decides_motion {
            match &u.motion {
                Some(m) => cells.extend([
                    m.speed_mps.to_string(),
                    m.heading_rad.to_string(),
                    m.end_x_m.to_string(),
                    m.end_y_m.to_string(),
                ]),
                None => cells.extend(std::iter::repeat_n(String::new(), MOTION_COLUMNS.len())),
            }
        }
    }
    for c in &info.columns {
        cells.push(row.mission.get(&c.name).map_or_else(String::new, cell));
    }
    let links: Vec<String> = row
        .links
        .iter()
        .map(|l| {
            let to = match l.to {
                LinkTarget::Uav(j) => j.to_string(),
                LinkTarget::Base => "base".into(),
                LinkTarget::ListedBase(k) => format!("base{k}"),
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
    use uavflow_mission::Column;

    fn info(uavs: usize, decides_motion: bool, columns: &[&str]) -> RunInfo {
        RunInfo {
            application: "test".into(),
            solver: "dp".into(),
            uavs,
            planned_intervals: None,
            seed: 0,
            decides_motion,
            columns: columns.iter().map(|c| Column::new(*c, "")).collect(),
        }
    }

    #[test]
    fn header_has_one_column_per_cell() {
        assert_eq!(
            header(&info(2, false, &[])).split(',').count(),
            12 + 2 * 14 + 1
        );
        assert!(header(&info(1, false, &[])).contains("uav0_aggregator"));
        let moving = header(&info(2, true, &["lap", "note"]));
        assert_eq!(moving.split(',').count(), 12 + 2 * (14 + 4) + 2 + 1);
        assert!(moving.contains("uav1_end_y_m,lap,note,links"));
    }

    #[test]
    fn roles_in_words() {
        assert_eq!(roles(&[0, 1], &[], &[1]), "sensor(0 1) aggregator(1)");
        assert_eq!(roles(&[], &[], &[]), "idle");
    }

    #[test]
    fn mission_values_as_cells() {
        assert_eq!(cell(&Value::Null), "");
        assert_eq!(cell(&serde_json::json!(3)), "3");
        assert_eq!(cell(&serde_json::json!(0.1)), "0.1");
        assert_eq!(cell(&serde_json::json!([1, 2.5, "x"])), "1 2.5 x");
        assert_eq!(cell(&serde_json::json!("a,b")), "\"a,b\"");
        assert_eq!(cell(&serde_json::json!("say \"hi\"")), "\"say \"\"hi\"\"\"");
    }
}
