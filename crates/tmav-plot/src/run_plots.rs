//! The plots of one run, and `E_RMS(t)` of several runs on shared axes.

use std::ops::Range;

use tmav_scenario::{HOVER_WINDOW, Sample, Scenario};

use crate::chart::{Line, Marks, Panel, Scatter, Shading, draw_figure, plot_area_size};
use crate::error::PlotError;
use crate::figure::Figure;
use crate::style::SeriesStyle;

const TIME: &str = "time t [s]";

/// One component of a vector (x, y or z).
type Component = fn(glam::DVec3) -> f64;
/// A view of 3-D points on a plane: (horizontal, vertical).
type Projection = fn(glam::DVec3) -> (f64, f64);
const STACKED_PANEL_HEIGHT: u32 = 260;
const PATH_PANEL_HEIGHT: u32 = 420;
const COMPARISON_PANEL_HEIGHT: u32 = 320;

/// The plots of one run, in the order a report shows them: `position.svg` (x, y, z against
/// the reference, waypoint switches marked), `path.svg` (from above and from the side, with
/// the waypoints and the tether anchor; on a moving base the recorded reference and the base's
/// path at the winch), `actuators.svg` (thrust and tilt against `fmin`,
/// `fmax` and `phi_max`) and, when tethered, `tether.svg` (tension against its set point,
/// deployed length against the anchor distance, slack intervals shaded).
///
/// `samples` are the run's recorded samples (or those read back from its `trajectory.csv`).
pub fn run_figures(scenario: &Scenario, samples: &[Sample]) -> Result<Vec<Figure>, PlotError> {
    if samples.is_empty() {
        return Err(PlotError::NoData(format!("run {:?} recorded no samples", scenario.name())));
    }
    let mut figures = vec![
        position_figure(scenario, samples)?,
        path_figure(scenario, samples)?,
        actuator_figure(scenario, samples)?,
    ];
    if scenario.config.plant.tether.is_some() {
        figures.push(tether_figure(scenario, samples)?);
    }
    Ok(figures)
}

fn time_range(samples: &[Sample]) -> Range<f64> {
    let start = samples.first().map_or(0.0, |s| s.time);
    let end = samples.last().map_or(1.0, |s| s.time);
    if end > start { start..end } else { start..start + 1.0 }
}

fn over_time(samples: &[Sample], value: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.time, value(s))).collect()
}

/// The reference switch times after the start: the first waypoint holds from t = 0.
fn switch_marks(scenario: &Scenario) -> Marks {
    Marks {
        name: "waypoint switch".to_owned(),
        xs: scenario.config.reference.times().iter().copied().filter(|&t| t > 0.0).collect(),
        style: SeriesStyle::EVENT,
    }
}

fn disturbance_marks(starts: Vec<f64>) -> Option<Marks> {
    (!starts.is_empty()).then(|| Marks {
        name: "disturbance starts".to_owned(),
        xs: starts,
        style: SeriesStyle::SECOND_EVENT,
    })
}

pub(crate) fn horizontal(name: &str, values: &[f64], range: &Range<f64>) -> Line {
    Line {
        name: name.to_owned(),
        segments: values.iter().map(|&v| vec![(range.start, v), (range.end, v)]).collect(),
        style: SeriesStyle::BOUND,
    }
}

fn position_figure(scenario: &Scenario, samples: &[Sample]) -> Result<Figure, PlotError> {
    let axes: [(&str, Component); 3] = [("x", |v| v.x), ("y", |v| v.y), ("z", |v| v.z)];
    let panels: Vec<Panel> = axes
        .iter()
        .map(|&(axis, component)| {
            let mut marks = vec![switch_marks(scenario)];
            marks.extend(disturbance_marks(
                scenario.config.plant.disturbance.iter().map(|d| d.start_time).collect(),
            ));
            Panel {
                x_label: TIME.to_owned(),
                y_label: format!("position {axis} [m]"),
                x_range: Some(time_range(samples)),
                lines: vec![
                    Line::new(
                        format!("{axis} flown"),
                        over_time(samples, |s| component(s.position)),
                        SeriesStyle::MEASURED,
                    ),
                    Line::new(
                        format!("{axis} reference"),
                        over_time(samples, |s| component(s.reference)),
                        SeriesStyle::REFERENCE,
                    ),
                ],
                marks,
                ..Panel::default()
            }
        })
        .collect();
    draw_figure(
        "position.svg",
        &format!("{}: position against the reference", scenario.name()),
        STACKED_PANEL_HEIGHT,
        1,
        &panels,
    )
}

/// Waypoints at the same place share one marker with the labels joined (`1, 5`).
fn waypoint_markers(
    positions: &[glam::DVec3],
    project: impl Fn(glam::DVec3) -> (f64, f64),
) -> Scatter {
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut labels: Vec<String> = Vec::new();
    for (i, &position) in positions.iter().enumerate() {
        let point = project(position);
        match points.iter().position(|p| *p == point) {
            Some(existing) => labels[existing].push_str(&format!(", {}", i + 1)),
            None => {
                points.push(point);
                labels.push(format!("{}", i + 1));
            }
        }
    }
    Scatter {
        name: "waypoints (in order)".to_owned(),
        points,
        labels,
        style: SeriesStyle::WAYPOINT,
    }
}

/// What the path plot draws besides the flown path, in inertial coordinates.
struct PathGeometry {
    /// The reference path: the waypoints in order, or on a moving base (whose waypoints are
    /// in its frame) the recorded reference.
    reference: Vec<glam::DVec3>,
    /// The waypoints to mark: none on a moving base.
    waypoints: Vec<glam::DVec3>,
    /// The winch at the start.
    anchor: Option<glam::DVec3>,
    /// The winch's path on a moving base (the base's path, at the winch), else empty.
    winch_path: Vec<glam::DVec3>,
}

fn path_geometry(scenario: &Scenario, samples: &[Sample]) -> PathGeometry {
    let plant = &scenario.config.plant;
    let waypoints = scenario.config.reference.positions().to_vec();
    let offset = plant.tether.map(|t| t.anchor);
    if plant.base.is_fixed() {
        return PathGeometry {
            reference: waypoints.clone(),
            waypoints,
            anchor: offset,
            winch_path: Vec::new(),
        };
    }
    // The base's path drawn where the winch rides on it (its reference point without a tether).
    let winch = offset.unwrap_or_default();
    PathGeometry {
        reference: samples.iter().map(|s| s.reference).collect(),
        waypoints: Vec::new(),
        anchor: offset.map(|o| plant.base.point_at(0.0, o).position),
        winch_path: samples.iter().map(|s| plant.base.point_at(s.time, winch).position).collect(),
    }
}

fn path_figure(scenario: &Scenario, samples: &[Sample]) -> Result<Figure, PlotError> {
    let geometry = path_geometry(scenario, samples);
    let start = scenario.config.plant.initial_body.position;
    let anchor = geometry.anchor;
    // The extent of what is drawn: finite coordinates only, clamped as the panels clamp them.
    let drawable = |p: glam::DVec3| {
        Some(glam::DVec3::new(
            crate::chart::drawable(p.x)?,
            crate::chart::drawable(p.y)?,
            crate::chart::drawable(p.z)?,
        ))
    };
    let mut extent = samples
        .iter()
        .map(|s| s.position)
        .chain(geometry.reference.iter().copied())
        .chain(geometry.winch_path.iter().copied())
        .chain([start])
        .chain(anchor)
        .filter_map(drawable);
    let first = extent.next().unwrap_or_default();
    let (lo, hi) = extent.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p)));
    // One scale (m per pixel) for both views and both axes, so distances and angles are true.
    let (width, height) = plot_area_size(PATH_PANEL_HEIGHT);
    let span = (hi - lo).max(glam::DVec3::splat(1e-3)) * 1.12;
    let scale = (span.x / width).max(span.y / height).max(span.z / height);
    let centre = (lo + hi) * 0.5;
    let range = |c: f64, pixels: f64| (c - 0.5 * scale * pixels)..(c + 0.5 * scale * pixels);
    let views: [(&str, &str, Projection, f64); 2] = [
        ("from above", "y [m]", |v| (v.x, v.y), centre.y),
        ("from the side", "height z [m]", |v| (v.x, v.z), centre.z),
    ];
    let panels: Vec<Panel> = views
        .iter()
        .map(|&(view, y_label, project, vertical_centre)| Panel {
            x_label: format!("x [m], seen {view}"),
            y_label: y_label.to_owned(),
            x_range: Some(range(centre.x, width)),
            y_range: Some(range(vertical_centre, height)),
            lines: path_lines(samples, &geometry, project),
            scatters: path_scatters(&geometry, start, project),
            ..Panel::default()
        })
        .collect();
    draw_figure(
        "path.svg",
        &format!("{}: path from above and from the side", scenario.name()),
        PATH_PANEL_HEIGHT,
        1,
        &panels,
    )
}

fn path_lines(samples: &[Sample], geometry: &PathGeometry, project: Projection) -> Vec<Line> {
    let mut lines = vec![
        Line::new(
            "flown path",
            samples.iter().map(|s| project(s.position)).collect(),
            SeriesStyle::MEASURED,
        ),
        Line::new(
            "reference path",
            geometry.reference.iter().map(|&w| project(w)).collect(),
            SeriesStyle::REFERENCE,
        ),
    ];
    if !geometry.winch_path.is_empty() {
        lines.push(Line::new(
            "the base's path (at the winch)",
            geometry.winch_path.iter().map(|&p| project(p)).collect(),
            SeriesStyle::SECOND,
        ));
    }
    lines
}

fn path_scatters(geometry: &PathGeometry, start: glam::DVec3, project: Projection) -> Vec<Scatter> {
    let mut scatters = Vec::new();
    if !geometry.waypoints.is_empty() {
        scatters.push(waypoint_markers(&geometry.waypoints, project));
    }
    scatters.push(Scatter {
        name: "start".to_owned(),
        points: vec![project(start)],
        labels: Vec::new(),
        style: SeriesStyle::START,
    });
    if let Some(anchor) = geometry.anchor {
        scatters.push(Scatter {
            name: "tether anchor".to_owned(),
            points: vec![project(anchor)],
            labels: Vec::new(),
            style: SeriesStyle::ANCHOR,
        });
    }
    scatters
}

fn actuator_figure(scenario: &Scenario, samples: &[Sample]) -> Result<Figure, PlotError> {
    let range = scenario.thrust_range();
    let time = time_range(samples);
    let thrust = Panel {
        x_label: TIME.to_owned(),
        y_label: "thrust f [N]".to_owned(),
        x_range: Some(time.clone()),
        lines: vec![
            Line::new(
                "thrust f (applied)",
                over_time(samples, |s| s.thrust),
                SeriesStyle::MEASURED,
            ),
            horizontal("bounds fmin, fmax", &[range.min, range.max], &time),
        ],
        marks: vec![switch_marks(scenario)],
        ..Panel::default()
    };
    let mut tilt_lines = vec![
        Line::new("tilt φ", over_time(samples, |s| s.tilt.to_degrees()), SeriesStyle::MEASURED),
        Line::new(
            "commanded tilt",
            over_time(samples, |s| s.commanded_tilt.to_degrees()),
            SeriesStyle::SECOND,
        ),
    ];
    // A program's tilt is its own business: only a built-in law has a bound to draw.
    if let Some(tilt_max) = scenario.tilt_max() {
        tilt_lines.push(horizontal("bound φ_max", &[tilt_max.to_degrees()], &time));
    }
    let tilt = Panel {
        x_label: TIME.to_owned(),
        y_label: "tilt φ [deg]".to_owned(),
        x_range: Some(time.clone()),
        lines: tilt_lines,
        marks: vec![switch_marks(scenario)],
        ..Panel::default()
    };
    draw_figure(
        "actuators.svg",
        &format!("{}: thrust and tilt against their bounds", scenario.name()),
        STACKED_PANEL_HEIGHT,
        1,
        &[thrust, tilt],
    )
}

/// Intervals `[start, end)` during which the tether was slack, from the sampled flags: an
/// interval runs from its first slack sample to the next taut sample (or the end).
pub(crate) fn slack_intervals(samples: &[Sample]) -> Vec<(f64, f64)> {
    let mut intervals = Vec::new();
    let mut open: Option<f64> = None;
    for s in samples {
        match (s.slack, open) {
            (true, None) => open = Some(s.time),
            (false, Some(start)) => {
                intervals.push((start, s.time));
                open = None;
            }
            _ => {}
        }
    }
    if let (Some(start), Some(last)) = (open, samples.last()) {
        intervals.push((start, last.time));
    }
    intervals
}

/// The tension lines of the tether plot: the controllers' tension and, when the tether's
/// ends pull differently (a tether with mass), the tensions at either end. A line equal to
/// another at every sample is not drawn twice, which would hide one under the other: the
/// drawn one's name says it stands for both.
fn tension_lines(samples: &[Sample]) -> Vec<Line> {
    let same = |a: fn(&Sample) -> f64, b: fn(&Sample) -> f64| {
        samples.iter().all(|s| a(s).to_bits() == b(s).to_bits())
    };
    let mut lines = Vec::new();
    if same(|s| s.tension_winch, |s| s.tension_vehicle) {
        lines.push(Line::new(
            "tension T",
            over_time(samples, |s| s.tension),
            SeriesStyle::MEASURED,
        ));
        return lines;
    }
    let at_winch = same(|s| s.tension, |s| s.tension_winch);
    let at_vehicle = same(|s| s.tension, |s| s.tension_vehicle);
    let name = match (at_winch, at_vehicle) {
        (true, _) => "tension T (= at the winch)",
        (false, true) => "tension T (= at the vehicle)",
        (false, false) => "tension T",
    };
    lines.push(Line::new(name, over_time(samples, |s| s.tension), SeriesStyle::MEASURED));
    if !at_winch {
        lines.push(Line::new(
            "tension at the winch",
            over_time(samples, |s| s.tension_winch),
            SeriesStyle::SECOND,
        ));
    }
    if !at_vehicle {
        lines.push(Line::new(
            "tension at the vehicle",
            over_time(samples, |s| s.tension_vehicle),
            SeriesStyle { marker: Some(crate::style::Marker::Cross), ..SeriesStyle::run(4, 6) },
        ));
    }
    lines
}

/// The top of the zoomed tension panel: room for twice the set point and the 95th
/// percentile of the taut tensions, or `None` when that would clip nothing worth clipping
/// (the peaks stay below 1.25 times it).
fn tension_zoom_top(samples: &[Sample], setpoint: f64) -> Option<f64> {
    let mut taut: Vec<f64> =
        samples.iter().map(|s| s.tension).filter(|t| t.is_finite() && *t > 0.0).collect();
    taut.sort_by(f64::total_cmp);
    let p95 = taut.get((taut.len() * 95 / 100).min(taut.len().saturating_sub(1))).copied()?;
    let peak = taut.last().copied()?;
    let top = 1.15 * (2.0 * setpoint).max(p95);
    (top > 0.0 && peak > 1.25 * top).then_some(top)
}

fn tether_figure(scenario: &Scenario, samples: &[Sample]) -> Result<Figure, PlotError> {
    let time = time_range(samples);
    let slack = || Shading {
        name: "tether slack".to_owned(),
        intervals: slack_intervals(samples),
        style: SeriesStyle::SHADE,
    };
    let setpoint = scenario.tension_setpoint();
    let with_setpoint = || {
        let mut lines = tension_lines(samples);
        if let Some(setpoint) = setpoint {
            lines.push(horizontal("set point T*", &[setpoint], &time));
        }
        lines
    };
    let mut panels = vec![Panel {
        x_label: TIME.to_owned(),
        y_label: "tension T [N]".to_owned(),
        x_range: Some(time.clone()),
        lines: with_setpoint(),
        shading: vec![slack()],
        ..Panel::default()
    }];
    if let Some(top) = setpoint.and_then(|setpoint| tension_zoom_top(samples, setpoint)) {
        panels.push(Panel {
            x_label: TIME.to_owned(),
            y_label: "T near T* [N] (peaks cut)".to_owned(),
            x_range: Some(time.clone()),
            y_range: Some(0.0..top),
            lines: with_setpoint(),
            shading: vec![slack()],
            ..Panel::default()
        });
    }
    panels.push(Panel {
        x_label: TIME.to_owned(),
        y_label: "length [m]".to_owned(),
        x_range: Some(time),
        lines: vec![
            Line::new(
                "deployed length L",
                over_time(samples, |s| s.tether_length),
                SeriesStyle::MEASURED,
            ),
            Line::new(
                "anchor distance d",
                over_time(samples, |s| s.anchor_distance),
                SeriesStyle::SECOND,
            ),
        ],
        shading: vec![slack()],
        ..Panel::default()
    });
    draw_figure(
        "tether.svg",
        &format!("{}: tether tension and length", scenario.name()),
        STACKED_PANEL_HEIGHT,
        1,
        &panels,
    )
}

/// `value` of `samples` at `time`, linear between samples; `None` outside them.
fn interpolated(samples: &[Sample], time: f64, value: impl Fn(&Sample) -> f64) -> Option<f64> {
    let after = samples.partition_point(|s| s.time < time);
    let b = samples.get(after)?;
    if b.time == time {
        return Some(value(b));
    }
    let a = samples.get(after.checked_sub(1)?)?;
    let f = (time - a.time) / (b.time - a.time);
    Some(value(a) + f * (value(b) - value(a)))
}

/// The hover windows of a scenario's reference over `[0, end]`: the last [`HOVER_WINDOW`]
/// seconds of each waypoint's interval (the whole interval when shorter), as the summary's
/// `rms_error_hover` counts them.
fn hover_windows(scenario: &Scenario, end: f64) -> Vec<(f64, f64)> {
    let times = scenario.config.reference.times();
    times
        .iter()
        .enumerate()
        .filter_map(|(i, &start)| {
            let stop = times.get(i + 1).copied().unwrap_or(end).min(end);
            (stop > start).then(|| ((stop - HOVER_WINDOW).max(start), stop))
        })
        .collect()
}

/// `E_RMS(t)` (eq. 27) of several runs, the paper's Figure 5, written as `error-rms.svg`:
/// every run on the same axes, each with its own colour and marker shape, the disturbance
/// start times marked; under it, each run's difference to the first free flight (the first
/// run without a tether, or the first run), which shows what the curves on top of each
/// other hide; and the hover windows (shaded) with the vertical axis zoomed to the errors
/// inside them, the waypoint transitions cut.
pub fn error_rms_figure(runs: &[(&Scenario, &[Sample])]) -> Result<Figure, PlotError> {
    if runs.iter().all(|(_, samples)| samples.is_empty()) {
        return Err(PlotError::NoData("no run recorded samples".to_owned()));
    }
    let end = runs.iter().filter_map(|(_, s)| s.last()).map(|s| s.time).fold(0.0, f64::max);
    let time = 0.0..if end > 0.0 { end } else { 1.0 };
    let style = |i: usize| SeriesStyle::run(i, runs.len());
    let all_runs = || -> Vec<Line> {
        runs.iter()
            .enumerate()
            .map(|(i, (scenario, samples))| {
                Line::new(scenario.name(), over_time(samples, |s| s.error_rms), style(i))
            })
            .collect()
    };
    let mut starts: Vec<f64> =
        runs.iter().filter_map(|(s, _)| s.config.plant.disturbance.map(|d| d.start_time)).collect();
    starts.sort_by(f64::total_cmp);
    starts.dedup();
    let mut panels = vec![Panel {
        x_label: TIME.to_owned(),
        y_label: "E_RMS [m]".to_owned(),
        x_range: Some(time.clone()),
        lines: all_runs(),
        marks: disturbance_marks(starts.clone()).into_iter().collect(),
        ..Panel::default()
    }];
    let reference = runs.iter().position(|(s, _)| s.config.plant.tether.is_none()).unwrap_or(0);
    if runs.len() > 1 {
        let (reference_scenario, reference_samples) = runs[reference];
        let mut lines: Vec<Line> = runs
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != reference)
            .map(|(i, (scenario, samples))| {
                let points = samples
                    .iter()
                    .filter_map(|s| {
                        let base = interpolated(reference_samples, s.time, |r| r.error_rms)?;
                        Some((s.time, s.error_rms - base))
                    })
                    .collect();
                Line::new(scenario.name(), points, style(i))
            })
            .collect();
        lines.push(horizontal("no difference", &[0.0], &time));
        panels.push(Panel {
            x_label: TIME.to_owned(),
            y_label: format!("E_RMS - that of {} [m]", reference_scenario.name()),
            x_range: Some(time.clone()),
            lines,
            marks: disturbance_marks(starts.clone()).into_iter().collect(),
            ..Panel::default()
        });
    }
    let windows = hover_windows(runs[reference].0, end);
    // As the summary counts them: a window ends where the next waypoint's interval starts,
    // except the last, which holds the run's final instant.
    let in_window =
        |t: f64| windows.iter().any(|&(a, b)| a <= t && (t < b || (b >= end && t <= b)));
    let hover_peak = runs
        .iter()
        .flat_map(|(_, samples)| samples.iter())
        .filter(|s| in_window(s.time) && s.error_rms.is_finite())
        .map(|s| s.error_rms)
        .fold(0.0, f64::max);
    panels.push(Panel {
        x_label: TIME.to_owned(),
        y_label: "E_RMS, hover windows [m]".to_owned(),
        x_range: Some(time),
        y_range: Some(0.0..if hover_peak > 0.0 { 1.1 * hover_peak } else { 1.0 }),
        lines: all_runs(),
        shading: vec![Shading {
            name: "hover windows".to_owned(),
            intervals: windows,
            style: SeriesStyle::SHADE,
        }],
        ..Panel::default()
    });
    draw_figure(
        "error-rms.svg",
        "Position error E_RMS(t) of every run (eq. 27)",
        COMPARISON_PANEL_HEIGHT,
        1,
        &panels,
    )
}

/// `rotors.svg` for a run whose `trajectory.csv` (the text `trajectory_csv`) records rotors:
/// every rotor's actual thrust against its limits, and the body torque the rotors produce
/// beside the torque asked of them. `None` without rotor columns.
pub fn rotor_figure(
    scenario: &Scenario,
    trajectory_csv: &str,
) -> Result<Option<Figure>, PlotError> {
    let wanted =
        |name: &str| name == "t" || name.starts_with("rotor_") || name.starts_with("torque_");
    let columns = crate::replay::columns::Columns::parse(trajectory_csv, wanted)?;
    let count = columns.rotor_count();
    if columns.get("t").is_none() || count == 0 {
        return Ok(None);
    }
    let series = |name: &str| columns.against_time(name);
    let range = columns.time_range();
    let mut thrust_lines: Vec<Line> = (1..=count)
        .map(|k| {
            Line::new(
                format!("rotor {k}"),
                series(&format!("rotor_{k}_thrust")),
                SeriesStyle::run(k - 1, count),
            )
        })
        .collect();
    if let Some(rotors) = &scenario.config.plant.rotors {
        let mut limits: Vec<f64> =
            rotors.airframe.rotors().iter().flat_map(|r| r.properties.thrust_range()).collect();
        limits.sort_by(f64::total_cmp);
        limits.dedup();
        thrust_lines.push(horizontal("rotor limits", &limits, &range));
    }
    let thrusts = Panel {
        x_label: TIME.to_owned(),
        y_label: "rotor thrust [N]".to_owned(),
        x_range: Some(range.clone()),
        lines: thrust_lines,
        marks: vec![switch_marks(scenario)],
        ..Panel::default()
    };
    let torques: Vec<Panel> = ["x", "y", "z"]
        .iter()
        .map(|axis| Panel {
            x_label: TIME.to_owned(),
            y_label: format!("torque {axis} [N m]"),
            x_range: Some(range.clone()),
            lines: vec![
                Line::new(
                    format!("torque {axis} (rotors)"),
                    series(&format!("torque_{axis}")),
                    SeriesStyle::MEASURED,
                ),
                Line::new(
                    format!("torque {axis} (asked)"),
                    series(&format!("torque_cmd_{axis}")),
                    SeriesStyle::SECOND,
                ),
            ],
            ..Panel::default()
        })
        .collect();
    let panels: Vec<Panel> = std::iter::once(thrusts).chain(torques).collect();
    draw_figure(
        "rotors.svg",
        &format!("{}: rotor thrusts and body torques", scenario.name()),
        STACKED_PANEL_HEIGHT,
        1,
        &panels,
    )
    .map(Some)
}
