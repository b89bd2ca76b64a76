//! The comparison's figures, one of each per mission with a line per strategy, over mission
//! time: the UAVs with energy left, the cumulative energy and the cumulative data delivered to
//! the base; the data of all three in `compare_{mission}_series.csv`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use uavflow_sim::figures::{lines_svg, Axes, Corner, Series};

use super::Flown;

/// The three series of one run, per interval boundary t = k h (k = 0 ... intervals): UAVs with
/// energy left at t, energy spent before t (J), bits delivered to the base before t.
struct Curves {
    time_s: Vec<f64>,
    alive: Vec<f64>,
    energy_j: Vec<f64>,
    delivered_bits: Vec<f64>,
}

fn curves(f: &Flown) -> Curves {
    let o = &f.outcome;
    let depletions = &o.summary.lifetime.depletions;
    let (mut energy, mut bits) = (0.0, 0.0);
    let mut c = Curves {
        time_s: vec![0.0],
        alive: Vec::new(),
        energy_j: vec![0.0],
        delivered_bits: vec![0.0],
    };
    for r in &o.rows {
        energy += r.energy_j;
        bits += r
            .links
            .iter()
            .filter(|l| l.to.is_base())
            .map(|l| l.packets * f.packet_bits)
            .sum::<f64>();
        c.time_s.push((r.interval + 1) as f64 * f.interval_s);
        c.energy_j.push(energy);
        c.delivered_bits.push(bits);
    }
    // A UAV out at interval k (it could not take part in k) has energy left before k h only.
    c.alive = (0..c.time_s.len())
        .map(|k| (f.uavs - depletions.iter().filter(|d| d.interval <= k).count()) as f64)
        .collect();
    c
}

/// A step line through `(x, y)`: y holds from each x to the next.
fn steps(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let mut points = Vec::with_capacity(2 * x.len());
    for (k, (&x, &y)) in x.iter().zip(y).enumerate() {
        if k > 0 {
            points.push((x, points.last().map_or(y, |p: &(f64, f64)| p.1)));
        }
        points.push((x, y));
    }
    points
}

/// Writes `compare_{mission}_{alive,energy,delivered}.svg` and `compare_{mission}_series.csv`
/// under `dir`; the SVGs' paths.
pub fn write(dir: &Path, mission: &str, flown: &[&Flown]) -> Result<Vec<PathBuf>> {
    let all: Vec<(String, Curves)> = flown
        .iter()
        .map(|f| (f.case.strategy().name().to_string(), curves(f)))
        .collect();
    let (energy_unit, energy_per_j, data_unit, data_per_bit) = match mission {
        "mapping" => ("kJ", 1e-3, "Gbit", 1e-9),
        _ => ("J", 1.0, "Mbit", 1e-6),
    };
    let h = flown.first().map_or(1.0, |f| f.interval_s);
    let x_desc = format!("mission time t (s; decision interval h = {h} s)");
    let series = |y: &dyn Fn(&Curves) -> Vec<f64>, step: bool| -> Vec<Series> {
        all.iter()
            .map(|(label, c)| {
                let ys = y(c);
                Series {
                    label: label.clone(),
                    points: if step {
                        steps(&c.time_s, &ys)
                    } else {
                        c.time_s.iter().copied().zip(ys).collect()
                    },
                }
            })
            .collect()
    };
    let energy_desc = format!("energy spent since t = 0 ({energy_unit})");
    let data_desc = format!("data delivered to the base since t = 0 ({data_unit})");
    let figures = [
        (
            "alive",
            Axes {
                caption: &format!("{mission}: UAVs with energy left"),
                x_desc: &x_desc,
                y_desc: "UAVs with energy left",
                legend: Corner::LowerLeft,
            },
            series(&|c| c.alive.clone(), true),
        ),
        (
            "energy",
            Axes {
                caption: &format!("{mission}: cumulative energy of the fleet"),
                x_desc: &x_desc,
                y_desc: &energy_desc,
                legend: Corner::LowerRight,
            },
            series(
                &|c| c.energy_j.iter().map(|e| e * energy_per_j).collect(),
                false,
            ),
        ),
        (
            "delivered",
            Axes {
                caption: &format!("{mission}: cumulative data delivered to the base"),
                x_desc: &x_desc,
                y_desc: &data_desc,
                legend: Corner::LowerRight,
            },
            series(
                &|c| c.delivered_bits.iter().map(|b| b * data_per_bit).collect(),
                false,
            ),
        ),
    ];
    let mut paths = Vec::new();
    for (tag, axes, lines) in &figures {
        let path = dir.join(format!("compare_{mission}_{tag}.svg"));
        lines_svg(&path, axes, lines)?;
        paths.push(path);
    }
    let mut csv = String::from("strategy,time_s,alive,energy_j,delivered_bits\n");
    for (label, c) in &all {
        for k in 0..c.time_s.len() {
            let _ = writeln!(
                csv,
                "{label},{},{},{:e},{:e}",
                c.time_s[k], c.alive[k], c.energy_j[k], c.delivered_bits[k]
            );
        }
    }
    let path = dir.join(format!("compare_{mission}_series.csv"));
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    Ok(paths)
}

/// Compares every SVG of `svgs` with its copy in `docs` (with `refresh`, copies it there
/// instead); the names of the copies that are missing or differ.
pub fn compare_copies(svgs: &[PathBuf], docs: &Path, refresh: bool) -> Result<Vec<String>> {
    let mut stale = Vec::new();
    for svg in svgs {
        let name = svg.file_name().context("a figure without a file name")?;
        let copy = docs.join(name);
        let drawn = std::fs::read(svg).with_context(|| format!("reading {}", svg.display()))?;
        if std::fs::read(&copy).ok().as_deref() == Some(drawn.as_slice()) {
            continue;
        }
        if refresh {
            std::fs::write(&copy, &drawn).with_context(|| format!("writing {}", copy.display()))?;
            println!("refreshed {}", copy.display());
        } else {
            stale.push(name.to_string_lossy().into_owned());
        }
    }
    Ok(stale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_line_holds_each_value_until_the_next_time() {
        let points = steps(&[0.0, 5.0, 10.0], &[3.0, 3.0, 2.0]);
        assert_eq!(
            points,
            vec![(0.0, 3.0), (5.0, 3.0), (5.0, 3.0), (10.0, 3.0), (10.0, 2.0)]
        );
    }
}
