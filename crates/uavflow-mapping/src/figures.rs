//! The vector field of the paper's figure: the path from (150, 0) to (150, 300), tau = 20 m,
//! chi = pi/3, with arrows of the desired course on a grid, the transition boundaries, and three
//! flights of the unicycle under the heading command; and the survey scene: the region, its
//! lanes, the base and the paths the UAVs flew.

use std::path::Path;

use plotters::prelude::*;

use crate::error::MappingError;
use crate::guidance::{Line, VectorField};
use crate::kinematics::Unicycle;
use crate::lanes::LanePlan;
use crate::{GuidanceConfig, Region};

/// File name of the vector-field figure in a run's output folder.
pub const VECTOR_FIELD_FILE: &str = "vector_field.svg";

/// Turns a plotting error into a [`MappingError::Figure`] for `path`.
fn drawing<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> MappingError + '_ {
    move |e| MappingError::Figure {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The path of the paper's vector-field figure: from (150, 0) to (150, 300), m.
pub const PAPER_FIELD_LINE: ([f64; 2], [f64; 2]) = ([150.0, 0.0], [150.0, 300.0]);

/// Grid spacing of the arrows, m.
const GRID_M: f64 = 15.0;

/// A flight from `start` with `heading` under the field, sampled every step for `seconds`.
fn flight(field: &VectorField, line: &Line, start: [f64; 2], heading: f64) -> Vec<(f64, f64)> {
    let mut uav = Unicycle {
        position: start,
        heading_rad: heading,
        speed_m_s: 10.0,
    };
    let mut points = vec![(start[0], start[1])];
    for _ in 0..600 {
        uav.step(field.turn_rate_rad_s(line, &uav), 0.05);
        let [x, y] = uav.position;
        if !(0.0..=300.0).contains(&x) || !(0.0..=300.0).contains(&y) {
            break;
        }
        points.push((x, y));
    }
    points
}

/// Writes the vector field of `guidance` around the paper's path to `path` (SVG).
pub fn vector_field_svg(path: &Path, guidance: &GuidanceConfig) -> Result<(), MappingError> {
    let err = drawing(path);
    let field = VectorField::new(guidance);
    let (a, b) = PAPER_FIELD_LINE;
    let line = Line::new(a, b).ok_or_else(|| MappingError::Figure {
        path: path.to_path_buf(),
        message: "degenerate path".into(),
    })?;
    let root = SVGBackend::new(path, (720, 720)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let caption = format!(
        "Vector field: path (150, 0)-(150, 300), tau = {} m, chi = {:.4} rad ({:.1} deg)",
        guidance.transition_m,
        guidance.entry_angle_rad,
        guidance.entry_angle_rad.to_degrees()
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..300.0, 0.0..300.0)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .draw()
        .map_err(&err)?;
    let tau = guidance.transition_m;
    let grey = RGBColor(150, 150, 150);
    for x in [a[0] - tau, a[0] + tau] {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x, 0.0), (x, 300.0)],
                6,
                4,
                grey.stroke_width(1),
            ))
            .map_err(&err)?;
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(a[0], a[1]), (b[0], b[1])],
            BLACK.stroke_width(2),
        )))
        .map_err(&err)?
        .label("path")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    let blue = RGBColor(40, 90, 200);
    let mut arrows = Vec::new();
    let steps = (300.0 / GRID_M) as usize;
    for i in 0..=steps {
        for j in 0..=steps {
            let p = [
                GRID_M * 0.5 + i as f64 * GRID_M,
                GRID_M * 0.5 + j as f64 * GRID_M,
            ];
            if p[0] > 300.0 || p[1] > 300.0 {
                continue;
            }
            let chi = field.desired_course_rad(&line, p);
            let len = 0.8 * GRID_M;
            let tip = (p[0] + len * chi.cos(), p[1] + len * chi.sin());
            let head = |side: f64| {
                let a = chi + std::f64::consts::PI - side * 0.45;
                (tip.0 + 0.35 * len * a.cos(), tip.1 + 0.35 * len * a.sin())
            };
            arrows.push(vec![(p[0], p[1]), tip, head(1.0), tip, head(-1.0)]);
        }
    }
    chart
        .draw_series(arrows.into_iter().map(|pts| PathElement::new(pts, blue)))
        .map_err(&err)?;
    let red = RGBColor(200, 40, 40);
    for (k, (start, heading)) in [
        ([20.0, 10.0], 0.0),
        ([290.0, 40.0], std::f64::consts::PI),
        ([60.0, 150.0], -std::f64::consts::FRAC_PI_2),
    ]
    .into_iter()
    .enumerate()
    {
        let series = chart
            .draw_series(LineSeries::new(
                flight(&field, &line, start, heading),
                red.stroke_width(2),
            ))
            .map_err(&err)?;
        if k == 0 {
            series.label("flights at 10 m/s").legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2))
            });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}

/// Line colours of the UAVs' paths in the scene, then repeated.
const UAV_COLOURS: [RGBColor; 6] = [
    RGBColor(40, 90, 200),
    RGBColor(200, 40, 40),
    RGBColor(30, 150, 60),
    RGBColor(150, 60, 170),
    RGBColor(220, 130, 20),
    RGBColor(20, 150, 160),
];

/// Writes the survey scene to `path` (SVG): the `region`, the lanes of `lanes` (dashed grey),
/// the bases at `bases_m` and, for UAV i, the path through the positions `paths[i]` (all m).
pub fn scene_svg(
    path: &Path,
    region: &Region,
    bases_m: &[[f64; 2]],
    lanes: &LanePlan,
    paths: &[Vec<[f64; 2]>],
) -> Result<(), MappingError> {
    let err = drawing(path);
    let (t, w) = (region.length_m, region.width_m);
    let pad = 0.04 * t.max(w);
    let root = SVGBackend::new(path, (760, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let caption = format!(
        "Survey: {} lanes over {t} m x {w} m, paths of {} UAVs",
        lanes.lanes().len(),
        paths.len()
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(-pad..t + pad, -pad..w + pad)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .draw()
        .map_err(&err)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (t, 0.0), (t, w), (0.0, w), (0.0, 0.0)],
            BLACK.stroke_width(1),
        )))
        .map_err(&err)?
        .label("region")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(1)));
    let grey = RGBColor(170, 170, 170);
    for (k, lane) in lanes.lanes().iter().enumerate() {
        let series = chart
            .draw_series(DashedLineSeries::new(
                vec![(lane.bottom[0], lane.bottom[1]), (lane.top[0], lane.top[1])],
                5,
                5,
                grey.stroke_width(1),
            ))
            .map_err(&err)?;
        if k == 0 {
            series.label("lanes").legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(1))
            });
        }
    }
    for (i, points) in paths.iter().enumerate() {
        let colour = UAV_COLOURS[i % UAV_COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                points.iter().map(|p| (p[0], p[1])),
                colour.stroke_width(2),
            ))
            .map_err(&err)?
            .label(format!("UAV {i}"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        if let Some(p) = points.first() {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [
                        (p[0] - pad / 4.0, p[1] - pad / 4.0),
                        (p[0] + pad / 4.0, p[1] + pad / 4.0),
                    ],
                    colour.filled(),
                )))
                .map_err(&err)?;
        }
    }
    chart
        .draw_series(
            bases_m
                .iter()
                .map(|b| TriangleMarker::new((b[0], b[1]), 9, BLACK.filled())),
        )
        .map_err(&err)?
        .label("base")
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, BLACK.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}
