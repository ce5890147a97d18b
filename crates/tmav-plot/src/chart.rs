//! Drawing one panel (axes, shading, event marks, bars, box plots, lines, markers with their
//! labels, and a legend beside it) and recording what went where in a [`PanelLayout`].
//!
//! Any numbers can be drawn: points that are not finite are left out (the line breaks
//! there and the legend counts them), extreme values are clamped and axis ranges guarded
//! (module `clip`), lines are clipped to the axes, and labels are placed where they cover
//! no marker, label or line of the panel when such a spot exists (module `labels`).

mod clip;
mod labels;
mod legend;
mod markers;

use std::collections::BTreeMap;
use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::PlotError;
use crate::figure::{DrawnLabel, DrawnMarker, Figure, PanelLayout, SeriesKind, SeriesLayout};
use crate::style::{Marker, SeriesStyle};
pub(crate) use clip::drawable;
use clip::{ClipBox, Point, bounds, drawable_point, drawable_range, finite_pieces, padded};
use labels::{CHAR_WIDTH_EM, Obstacles, place_label};
use markers::{draw_marker, marker_half_size};
pub(crate) use markers::{marker_positions, thin};

/// A drawing area in pixel coordinates.
pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// A panel's chart: data coordinates on both axes.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

pub(crate) const FONT: &str = "sans-serif";
// plotters writes `font-size = size / 1.24`: these give 19, 15, 13.7 and 13.7 px text.
const TITLE_SIZE: f64 = 24.0;
const AXIS_NAME_SIZE: f64 = 19.0;
const TICK_SIZE: f64 = 17.0;
pub(crate) const LEGEND_SIZE: f64 = 17.0;
/// The label text's height in SVG pixels (what plotters writes for [`LEGEND_SIZE`]).
const LABEL_FONT_PX: f64 = LEGEND_SIZE / 1.24;
/// Width of the legend column right of each panel, px.
const LEGEND_WIDTH: u32 = 270;
/// Width of every figure, px: fits a laptop browser window at 100 % zoom.
pub(crate) const FIGURE_WIDTH: u32 = 1000;
const TITLE_HEIGHT: u32 = 40;
/// Room left free either side of the title, px.
const TITLE_MARGIN: u32 = 24;
const MARGIN_TOP: u32 = 14;
const MARGIN_RIGHT: u32 = 18;
const MARGIN_LEFT: u32 = 8;
const X_LABEL_AREA: u32 = 54;
const Y_LABEL_AREA: u32 = 84;

/// A line through data points, possibly in several pieces.
pub(crate) struct Line {
    pub(crate) name: String,
    pub(crate) segments: Vec<Vec<(f64, f64)>>,
    pub(crate) style: SeriesStyle,
}

/// Markers at points, each with an optional text label beside it.
pub(crate) struct Scatter {
    pub(crate) name: String,
    pub(crate) points: Vec<(f64, f64)>,
    pub(crate) labels: Vec<String>,
    pub(crate) style: SeriesStyle,
}

/// Vertical dashed lines across the panel at given horizontal values.
pub(crate) struct Marks {
    pub(crate) name: String,
    pub(crate) xs: Vec<f64>,
    pub(crate) style: SeriesStyle,
}

/// Shaded horizontal intervals across the panel.
pub(crate) struct Shading {
    pub(crate) name: String,
    pub(crate) intervals: Vec<(f64, f64)>,
    pub(crate) style: SeriesStyle,
}

/// Bars standing on zero: `(left, right, height)` each (a histogram).
pub(crate) struct Bars {
    pub(crate) name: String,
    pub(crate) bars: Vec<(f64, f64, f64)>,
    pub(crate) style: SeriesStyle,
}

/// The five numbers of one box plot, at a horizontal position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BoxStats {
    pub(crate) x: f64,
    pub(crate) min: f64,
    pub(crate) lower_quartile: f64,
    pub(crate) median: f64,
    pub(crate) upper_quartile: f64,
    pub(crate) max: f64,
}

/// Box plots: a box from the lower to the upper quartile, a line at the median, whiskers
/// to the smallest and largest value.
pub(crate) struct Boxes {
    pub(crate) name: String,
    pub(crate) boxes: Vec<BoxStats>,
    pub(crate) style: SeriesStyle,
}

/// Where a panel's legend goes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum Legend {
    /// A column right of the plot, one row per series.
    #[default]
    Right,
    /// None: the figure's title explains the series (small panels in a grid).
    Hidden,
}

/// Everything one panel shows. Ranges left `None` are taken from the drawn data, with 5 %
/// room either side.
#[derive(Default)]
pub(crate) struct Panel {
    /// A caption above the plot (small panels in a grid name their quantity here rather
    /// than in a long rotated axis name).
    pub(crate) caption: Option<String>,
    pub(crate) x_label: String,
    pub(crate) y_label: String,
    pub(crate) x_range: Option<Range<f64>>,
    pub(crate) y_range: Option<Range<f64>>,
    pub(crate) x_log: bool,
    pub(crate) lines: Vec<Line>,
    pub(crate) scatters: Vec<Scatter>,
    pub(crate) marks: Vec<Marks>,
    pub(crate) shading: Vec<Shading>,
    pub(crate) bars: Vec<Bars>,
    pub(crate) boxes: Vec<Boxes>,
    pub(crate) legend: Legend,
}

impl Line {
    pub(crate) fn new(
        name: impl Into<String>,
        points: Vec<(f64, f64)>,
        style: SeriesStyle,
    ) -> Self {
        Self { name: name.into(), segments: vec![points], style }
    }
}

/// Draws a figure of `rows x columns` panels under a title and returns it with its layout.
pub(crate) fn draw_figure(
    file_name: &str,
    title: &str,
    panel_height: u32,
    columns: usize,
    panels: &[Panel],
) -> Result<Figure, PlotError> {
    let rows = panels.len().div_ceil(columns.max(1)).max(1);
    let height = TITLE_HEIGHT + panel_height * rows as u32;
    let mut svg = String::new();
    let mut layouts = Vec::with_capacity(panels.len());
    {
        let root = SVGBackend::with_string(&mut svg, (FIGURE_WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let body = root.titled(title, (FONT, title_size(title)))?;
        let cells = body.split_evenly((rows, columns.max(1)));
        for (panel, cell) in panels.iter().zip(&cells) {
            layouts.push(draw_panel(cell, panel, columns == 1)?);
        }
        root.present()?;
    }
    Ok(Figure { file_name: file_name.to_owned(), title: title.to_owned(), svg, panels: layouts })
}

/// The title's font size: [`TITLE_SIZE`], or smaller for a long title (a long scenario
/// name), so that it fits between the margins at the labels' generous width estimate;
/// never below [`LEGEND_SIZE`].
fn title_size(title: &str) -> f64 {
    let room = f64::from(FIGURE_WIDTH - 2 * TITLE_MARGIN);
    let characters = title.chars().count().max(1) as f64;
    // plotters draws `size / 1.24` px text.
    (1.24 * room / (CHAR_WIDTH_EM * characters)).clamp(LEGEND_SIZE, TITLE_SIZE)
}

/// The plot area of a one-column panel of `panel_height` px, `(width, height)` in px, as
/// the margins and label areas of [`draw_figure`] leave it (to within a pixel or two).
pub(crate) fn plot_area_size(panel_height: u32) -> (f64, f64) {
    plot_area_size_in(1, Legend::Right, panel_height)
}

/// The plot area of a panel in a figure of `columns` columns, `(width, height)` in px.
pub(crate) fn plot_area_size_in(columns: usize, legend: Legend, panel_height: u32) -> (f64, f64) {
    let legend_width = if legend == Legend::Right { LEGEND_WIDTH } else { 0 };
    let cell = FIGURE_WIDTH / columns.max(1) as u32;
    let width = cell.saturating_sub(legend_width + MARGIN_LEFT + MARGIN_RIGHT + Y_LABEL_AREA);
    let height = panel_height.saturating_sub(MARGIN_TOP + X_LABEL_AREA);
    (f64::from(width), f64::from(height))
}

fn decade_label(exponent: f64) -> String {
    let value = 10f64.powf(exponent);
    if (-4.0..=5.0).contains(&exponent) { format!("{value}") } else { format!("1e{exponent}") }
}

/// A panel's data in axis units (logarithms on a logarithmic axis), made drawable.
struct Prepared {
    lines: Vec<(Vec<Vec<Point>>, usize)>,
    scatters: Vec<(Vec<(Point, String)>, usize)>,
}

fn prepare(panel: &Panel) -> Prepared {
    let to_axis = |p: Point| if panel.x_log { (p.0.log10(), p.1) } else { p };
    let lines = panel
        .lines
        .iter()
        .map(|line| {
            let mut pieces = Vec::new();
            let mut skipped = 0;
            for segment in &line.segments {
                // Branch once per segment, not per point: the compiler may otherwise
                // compute the logarithm of every point and select.
                let (more, lost) = if panel.x_log {
                    let axis: Vec<Point> = segment.iter().map(|&(x, y)| (x.log10(), y)).collect();
                    finite_pieces(&axis)
                } else {
                    finite_pieces(segment)
                };
                pieces.extend(more);
                skipped += lost;
            }
            (pieces, skipped)
        })
        .collect();
    let scatters = panel
        .scatters
        .iter()
        .map(|scatter| {
            let mut kept = Vec::new();
            for (i, &p) in scatter.points.iter().enumerate() {
                if let Some(p) = drawable_point(to_axis(p)) {
                    kept.push((p, scatter.labels.get(i).cloned().unwrap_or_default()));
                }
            }
            let skipped = scatter.points.len() - kept.len();
            (kept, skipped)
        })
        .collect();
    Prepared { lines, scatters }
}

/// The axis ranges: the panel's own, or the drawn data's padded.
fn axis_ranges(panel: &Panel, data: &Prepared) -> (Range<f64>, Range<f64>) {
    let to_axis = |x: f64| if panel.x_log { x.log10() } else { x };
    let points = || {
        data.lines
            .iter()
            .flat_map(|(pieces, _)| pieces.iter().flatten().copied())
            .chain(data.scatters.iter().flat_map(|(points, _)| points.iter().map(|(p, _)| *p)))
            .chain(panel.bars.iter().flat_map(|b| {
                b.bars.iter().flat_map(|&(l, r, h)| [(to_axis(l), 0.0), (to_axis(r), h)])
            }))
            .chain(panel.boxes.iter().flat_map(|b| {
                b.boxes.iter().flat_map(|s| [(to_axis(s.x), s.min), (to_axis(s.x), s.max)])
            }))
            .filter_map(drawable_point)
    };
    // A panel with no finite point is drawn empty on a unit range (its legend counts
    // what was left out) rather than failing the figure.
    let auto = |values: Option<(f64, f64)>| values.map_or(0.0..1.0, padded);
    let x_axis = match &panel.x_range {
        Some(range) => drawable_range(to_axis(range.start)..to_axis(range.end)),
        None => auto(bounds(points().map(|p| p.0))),
    };
    let y_axis = match &panel.y_range {
        Some(range) => drawable_range(range.clone()),
        None => auto(bounds(points().map(|p| p.1))),
    };
    (x_axis, y_axis)
}

fn draw_panel(area: &Area<'_>, panel: &Panel, wide: bool) -> Result<PanelLayout, PlotError> {
    let data = prepare(panel);
    let (x_axis, y_axis) = axis_ranges(panel, &data);
    let width = area.dim_in_pixel().0;
    let legend_width = match panel.legend {
        Legend::Right => LEGEND_WIDTH,
        Legend::Hidden => 0,
    };
    let (plot, legend) = area.split_horizontally(width.saturating_sub(legend_width));
    let mut builder = ChartBuilder::on(&plot);
    if let Some(caption) = &panel.caption {
        builder.caption(caption, (FONT, AXIS_NAME_SIZE));
    }
    let mut chart = builder
        .margin_top(MARGIN_TOP)
        .margin_right(MARGIN_RIGHT)
        .margin_left(MARGIN_LEFT)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x_axis.clone(), y_axis.clone())?;
    let log_label = |v: &f64| {
        let rounded = v.round();
        if (v - rounded).abs() < 1e-9 { decade_label(rounded) } else { String::new() }
    };
    {
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(panel.x_label.as_str())
            .y_desc(panel.y_label.as_str())
            .label_style((FONT, TICK_SIZE))
            .axis_desc_style((FONT, AXIS_NAME_SIZE))
            .light_line_style(TRANSPARENT)
            .bold_line_style(BLACK.mix(0.15))
            .x_labels(if wide { 10 } else { 6 })
            .y_labels(6);
        if panel.x_log {
            mesh.x_label_formatter(&log_label);
        }
        mesh.draw()?;
    }
    let clip = ClipBox::of(&x_axis, &y_axis);
    let mut drawing = PanelDrawing {
        x_log: panel.x_log,
        clip,
        series: Vec::new(),
        obstacles: Obstacles::default(),
        marker_cells: BTreeMap::new(),
    };
    drawing.shading(&mut chart, &panel.shading)?;
    drawing.marks(&mut chart, &panel.marks)?;
    drawing.bars(&mut chart, &panel.bars)?;
    drawing.boxes(&mut chart, &panel.boxes)?;
    drawing.lines(&mut chart, &panel.lines, &data.lines)?;
    drawing.scatters(&chart, &panel.scatters, &data.scatters)?;

    let styles: Vec<SeriesStyle> = panel
        .shading
        .iter()
        .map(|s| s.style)
        .chain(panel.marks.iter().map(|m| m.style))
        .chain(panel.bars.iter().map(|b| b.style))
        .chain(panel.boxes.iter().map(|b| b.style))
        .chain(panel.lines.iter().map(|l| l.style))
        .chain(panel.scatters.iter().map(|s| s.style))
        .collect();
    if panel.legend == Legend::Right {
        legend::draw_legend(&legend, &drawing.series, &styles)?;
    }
    let (px, py) = chart.plotting_area().get_pixel_range();
    let from_axis = |x: f64| if panel.x_log { 10f64.powf(x) } else { x };
    Ok(PanelLayout {
        x_label: panel.x_label.clone(),
        y_label: panel.y_label.clone(),
        x_range: from_axis(x_axis.start)..from_axis(x_axis.end),
        y_range: y_axis,
        x_log: panel.x_log,
        plot_area: [px.start, py.start, px.end, py.end],
        series: drawing.series,
        legend_shown: panel.legend == Legend::Right,
    })
}

/// What has been drawn in a panel so far: the series' layouts and what labels must avoid.
struct PanelDrawing {
    x_log: bool,
    clip: ClipBox,
    series: Vec<SeriesLayout>,
    obstacles: Obstacles,
    /// The drawn markers and their series by 4-px cell, to find a marker under a new one
    /// without a search through all of them (a sweep's scatter has thousands).
    marker_cells: BTreeMap<(i32, i32), Vec<(usize, DrawnMarker)>>,
}

/// Side of the cells of `PanelDrawing::marker_cells`, px.
const MARKER_CELL: i32 = 4;

impl PanelDrawing {
    fn data_x(&self, x: f64) -> f64 {
        if self.x_log { 10f64.powf(x) } else { x }
    }

    fn axis_x(&self, x: f64) -> f64 {
        if self.x_log { x.log10() } else { x }
    }

    /// The layout of marks, shading, bars or boxes.
    fn layout(
        &self,
        name: &str,
        kind: SeriesKind,
        style: &SeriesStyle,
        elements: usize,
        axis_xs: impl Iterator<Item = f64>,
        ys: Option<(f64, f64)>,
    ) -> SeriesLayout {
        SeriesLayout {
            name: name.to_owned(),
            kind,
            colour: style.svg_colour(),
            stroke_width: style.width,
            marker: style.marker,
            dash: style.dash,
            elements,
            x_data: bounds(axis_xs.map(|x| self.data_x(x))),
            y_data: ys,
            skipped: 0,
            markers: Vec::new(),
            labels: Vec::new(),
        }
    }

    fn shading(&mut self, chart: &mut Chart<'_, '_>, shading: &[Shading]) -> Result<(), PlotError> {
        let (x_lo, x_hi) = self.clip.x;
        let (y_lo, y_hi) = self.clip.y;
        for shade in shading {
            let colour = shade.style.colour;
            let drawn: Vec<(f64, f64)> = shade
                .intervals
                .iter()
                .filter_map(|&(a, b)| Some((drawable(self.axis_x(a))?, drawable(self.axis_x(b))?)))
                .map(|(a, b)| (a.max(x_lo), b.min(x_hi)))
                .filter(|(a, b)| b > a)
                .collect();
            chart.draw_series(
                drawn.iter().map(|&(a, b)| {
                    Rectangle::new([(a, y_lo), (b, y_hi)], colour.mix(0.8).filled())
                }),
            )?;
            let layout = self.layout(
                &shade.name,
                SeriesKind::Shading,
                &shade.style,
                drawn.len(),
                drawn.iter().flat_map(|&(a, b)| [a, b]),
                None,
            );
            self.series.push(layout);
        }
        Ok(())
    }

    fn marks(&mut self, chart: &mut Chart<'_, '_>, marks: &[Marks]) -> Result<(), PlotError> {
        let (x_lo, x_hi) = self.clip.x;
        let (y_lo, y_hi) = self.clip.y;
        for mark in marks {
            let style = mark.style.colour.stroke_width(mark.style.width);
            let (dash, gap) = mark.style.dash.unwrap_or((4, 4));
            let xs: Vec<f64> = mark
                .xs
                .iter()
                .filter_map(|&x| drawable(self.axis_x(x)))
                .filter(|x| (x_lo..=x_hi).contains(x))
                .collect();
            for &x in &xs {
                chart.draw_series(DashedLineSeries::new(
                    [(x, y_lo), (x, y_hi)],
                    dash as i32,
                    gap as i32,
                    style,
                ))?;
                self.obstacles
                    .lines
                    .push(vec![chart.backend_coord(&(x, y_lo)), chart.backend_coord(&(x, y_hi))]);
            }
            let layout = self.layout(
                &mark.name,
                SeriesKind::VerticalMarks,
                &mark.style,
                xs.len(),
                xs.iter().copied(),
                None,
            );
            self.series.push(layout);
        }
        Ok(())
    }

    fn bars(&mut self, chart: &mut Chart<'_, '_>, bars: &[Bars]) -> Result<(), PlotError> {
        for series in bars {
            let colour = series.style.colour;
            let mut drawn = Vec::new();
            for &(left, right, height) in &series.bars {
                let (Some(l), Some(r), Some(h)) =
                    (drawable(self.axis_x(left)), drawable(self.axis_x(right)), drawable(height))
                else {
                    continue;
                };
                let (l, r) = (l.max(self.clip.x.0), r.min(self.clip.x.1));
                let (bottom, top) = (
                    0f64.clamp(self.clip.y.0, self.clip.y.1),
                    h.clamp(self.clip.y.0, self.clip.y.1),
                );
                if r > l && top != bottom {
                    drawn.push((l, r, bottom.min(top), bottom.max(top)));
                }
            }
            chart.draw_series(drawn.iter().map(|&(l, r, b, t)| {
                Rectangle::new([(l, b), (r, t)], colour.mix(0.75).filled())
            }))?;
            let y = bounds(drawn.iter().flat_map(|&(_, _, b, t)| [b, t]));
            let layout = self.layout(
                &series.name,
                SeriesKind::Bars,
                &series.style,
                drawn.len(),
                drawn.iter().flat_map(|&(l, r, _, _)| [l, r]),
                y,
            );
            self.series.push(layout);
        }
        Ok(())
    }

    fn boxes(&mut self, chart: &mut Chart<'_, '_>, boxes: &[Boxes]) -> Result<(), PlotError> {
        for series in boxes {
            let colour = series.style.colour;
            let stroke = colour.stroke_width(series.style.width.max(1));
            let clamp_y = |v: f64| drawable(v).map(|v| v.clamp(self.clip.y.0, self.clip.y.1));
            let mut drawn: Vec<BoxStats> = Vec::new();
            for stats in &series.boxes {
                let x = drawable(self.axis_x(stats.x))
                    .filter(|x| (self.clip.x.0..=self.clip.x.1).contains(x));
                let ys = [
                    stats.min,
                    stats.lower_quartile,
                    stats.median,
                    stats.upper_quartile,
                    stats.max,
                ]
                .map(clamp_y);
                if let (Some(x), [Some(min), Some(q1), Some(median), Some(q3), Some(max)]) = (x, ys)
                {
                    drawn.push(BoxStats {
                        x,
                        min,
                        lower_quartile: q1,
                        median,
                        upper_quartile: q3,
                        max,
                    });
                }
            }
            let pixels: Vec<i32> =
                drawn.iter().map(|b| chart.backend_coord(&(b.x, 0.0)).0).collect();
            let spacing = pixels
                .windows(2)
                .map(|w| (w[1] - w[0]).abs())
                .filter(|&d| d > 0)
                .min()
                .unwrap_or(60);
            let half = (spacing / 3).clamp(2, 14);
            let screen = chart.plotting_area().use_screen_coord();
            for b in &drawn {
                let at = |y: f64| chart.backend_coord(&(b.x, y));
                let (x, low, q1, median, q3, high) = (
                    at(0.0).0,
                    at(b.min).1,
                    at(b.lower_quartile).1,
                    at(b.median).1,
                    at(b.upper_quartile).1,
                    at(b.max).1,
                );
                screen.draw(&PathElement::new(vec![(x, low), (x, q1)], stroke))?;
                screen.draw(&PathElement::new(vec![(x, q3), (x, high)], stroke))?;
                screen.draw(&Rectangle::new([(x - half, q3), (x + half, q1)], stroke))?;
                screen.draw(&PathElement::new(
                    vec![(x - half, median), (x + half, median)],
                    colour.stroke_width(series.style.width.max(1) + 1),
                ))?;
                self.obstacles.lines.push(vec![(x, low), (x, high)]);
            }
            let y = bounds(drawn.iter().flat_map(|b| [b.min, b.max]));
            let layout = self.layout(
                &series.name,
                SeriesKind::Boxes,
                &series.style,
                drawn.len(),
                drawn.iter().map(|b| b.x),
                y,
            );
            self.series.push(layout);
        }
        Ok(())
    }

    fn lines(
        &mut self,
        chart: &mut Chart<'_, '_>,
        lines: &[Line],
        prepared: &[(Vec<Vec<Point>>, usize)],
    ) -> Result<(), PlotError> {
        let screen = chart.plotting_area().use_screen_coord();
        for (line, (pieces, skipped)) in lines.iter().zip(prepared) {
            let style = line.style.colour.stroke_width(line.style.width);
            let mut drawn: Vec<Vec<Point>> = Vec::new();
            let mut markers = Vec::new();
            for piece in pieces {
                for clipped in self.clip.polyline(piece) {
                    let kept = thin(&clipped, |p| chart.backend_coord(p));
                    let kept_points: Vec<Point> = kept.iter().map(|&i| clipped[i]).collect();
                    match line.style.dash {
                        None => {
                            chart
                                .draw_series(LineSeries::new(kept_points.iter().copied(), style))?;
                        }
                        Some((dash, gap)) => {
                            chart.draw_series(DashedLineSeries::new(
                                kept_points.iter().copied(),
                                dash as i32,
                                gap as i32,
                                style,
                            ))?;
                        }
                    }
                    let pixels: Vec<(i32, i32)> =
                        kept_points.iter().map(|p| chart.backend_coord(p)).collect();
                    if let Some(marker) = line.style.marker {
                        // Along time, space markers evenly in time: along the path they would
                        // crowd on steep edges and vanish on flat stretches.
                        let along_x = clipped.windows(2).all(|w| w[1].0 >= w[0].0);
                        for at in marker_positions(&pixels, line.style.marker_phase, along_x) {
                            let half_size = marker_half_size(marker);
                            draw_marker(&screen, at, half_size, marker, line.style.colour)?;
                            markers.push(DrawnMarker { x: at.0, y: at.1, half_size });
                        }
                    }
                    self.obstacles.lines.push(pixels);
                    drawn.push(clipped);
                }
            }
            let index = self.series.len();
            for &m in &markers {
                self.add_marker(index, m);
            }
            self.series.push(SeriesLayout {
                name: line.name.clone(),
                kind: if line.style.dash.is_some() {
                    SeriesKind::DashedLine
                } else {
                    SeriesKind::Line
                },
                colour: line.style.svg_colour(),
                stroke_width: line.style.width,
                marker: line.style.marker,
                dash: line.style.dash,
                elements: drawn.len(),
                x_data: bounds(drawn.iter().flatten().map(|p| self.data_x(p.0))),
                y_data: bounds(drawn.iter().flatten().map(|p| p.1)),
                skipped: *skipped,
                markers,
                labels: Vec::new(),
            });
        }
        Ok(())
    }

    /// Records a drawn marker of series `owner`, for the labels to avoid and the markers to
    /// draw around.
    fn add_marker(&mut self, owner: usize, marker: DrawnMarker) {
        self.obstacles.markers.push((owner, marker));
        let cell = (marker.x.div_euclid(MARKER_CELL), marker.y.div_euclid(MARKER_CELL));
        self.marker_cells.entry(cell).or_default().push((owner, marker));
    }

    /// The half size of the largest marker of another series than `owner` within 2 px of
    /// `at`, if any (searching the cells around it only).
    fn marker_under(&self, owner: usize, at: (i32, i32)) -> Option<i32> {
        let (cx, cy) = (at.0.div_euclid(MARKER_CELL), at.1.div_euclid(MARKER_CELL));
        let mut largest = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for (other, m) in self.marker_cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if *other != owner && (m.x - at.0).abs() <= 2 && (m.y - at.1).abs() <= 2 {
                        largest = largest.max(Some(m.half_size));
                    }
                }
            }
        }
        largest
    }

    /// Every scatter's markers, then their labels, so a label avoids the markers of series
    /// drawn after its own. A marker on the spot of another series' marker is drawn larger
    /// (and hollow) around it, so both stay visible.
    fn scatters(
        &mut self,
        chart: &Chart<'_, '_>,
        scatters: &[Scatter],
        prepared: &[(Vec<(Point, String)>, usize)],
    ) -> Result<(), PlotError> {
        let mut labels: Vec<(usize, DrawnMarker, String)> = Vec::new();
        for (scatter, (points, skipped)) in scatters.iter().zip(prepared) {
            labels.extend(self.scatter_markers(chart, scatter, points, *skipped)?);
        }
        self.scatter_labels(chart, labels)
    }

    /// Draws one scatter's markers and records its layout; returns its labels to place.
    fn scatter_markers(
        &mut self,
        chart: &Chart<'_, '_>,
        scatter: &Scatter,
        points: &[(Point, String)],
        skipped: usize,
    ) -> Result<Vec<(usize, DrawnMarker, String)>, PlotError> {
        let screen = chart.plotting_area().use_screen_coord();
        let index = self.series.len();
        let marker = scatter.style.marker.unwrap_or(Marker::Circle);
        let (mut drawn, mut data, mut labels) = (Vec::new(), Vec::new(), Vec::new());
        let clip = self.clip;
        for (point, label) in points.iter().filter(|(p, _)| clip.contains(*p)) {
            let at = chart.backend_coord(point);
            let (half_size, shape) = match self.marker_under(index, at) {
                Some(inner) => (inner + 4, marker.hollow()),
                None => (marker_half_size(marker), marker),
            };
            draw_marker(&screen, at, half_size, shape, scatter.style.colour)?;
            let drawn_marker = DrawnMarker { x: at.0, y: at.1, half_size };
            self.add_marker(index, drawn_marker);
            drawn.push(drawn_marker);
            data.push(*point);
            if !label.is_empty() {
                labels.push((index, drawn_marker, label.clone()));
            }
        }
        self.series.push(SeriesLayout {
            name: scatter.name.clone(),
            kind: SeriesKind::Markers,
            colour: scatter.style.svg_colour(),
            stroke_width: scatter.style.width,
            marker: Some(marker),
            dash: None,
            elements: drawn.len(),
            x_data: bounds(data.iter().map(|p| self.data_x(p.0))),
            y_data: bounds(data.iter().map(|p| p.1)),
            skipped,
            markers: drawn,
            labels: Vec::new(),
        });
        Ok(labels)
    }

    /// Places and draws the labels, each where it hides nothing drawn so far.
    fn scatter_labels(
        &mut self,
        chart: &Chart<'_, '_>,
        labels: Vec<(usize, DrawnMarker, String)>,
    ) -> Result<(), PlotError> {
        let screen = chart.plotting_area().use_screen_coord();
        let (px, py) = chart.plotting_area().get_pixel_range();
        let plot_area = [px.start, py.start, px.end, py.end];
        let style =
            TextStyle::from((FONT, LEGEND_SIZE).into_font()).pos(Pos::new(HPos::Left, VPos::Top));
        for (index, marker, text) in labels {
            let bounds =
                place_label(&text, LABEL_FONT_PX, &marker, index, &plot_area, &self.obstacles);
            screen.draw(&Text::new(text.clone(), (bounds[0] + 1, bounds[1]), style.clone()))?;
            self.obstacles.labels.push(bounds);
            self.series[index].labels.push(DrawnLabel { text, bounds });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
