//! What a plot is once drawn: the SVG and a record of what is where in it.

use std::ops::Range;

use crate::style::Marker;

/// One plot: an SVG document and the layout of its panels.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The file name it is written under (`position.svg`).
    pub file_name: String,
    /// The caption, for people.
    pub title: String,
    /// The SVG document.
    pub svg: String,
    /// Its panels, top to bottom, left to right.
    pub panels: Vec<PanelLayout>,
}

/// Where one panel's axes are and what was drawn in them.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelLayout {
    /// Horizontal axis name with its unit.
    pub x_label: String,
    /// Vertical axis name with its unit.
    pub y_label: String,
    /// Horizontal axis range, in data units (for a logarithmic axis, the values, not their
    /// logarithms).
    pub x_range: Range<f64>,
    /// Vertical axis range, in data units.
    pub y_range: Range<f64>,
    /// Whether the horizontal axis is logarithmic.
    pub x_log: bool,
    /// The plot area in SVG pixels, `[left, top, right, bottom]`, inclusive.
    pub plot_area: [i32; 4],
    /// The series, in legend order.
    pub series: Vec<SeriesLayout>,
    /// Whether the panel has a legend column (its series' names are drawn there); a panel
    /// without one is explained by the figure's title.
    pub legend_shown: bool,
}

/// How a series is drawn, which says how to find it in the SVG.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeriesKind {
    /// One `<polyline>` in the plot area per segment, in the series' stroke colour and width.
    Line,
    /// A dashed line: each dash is a two-point `<polyline>`.
    DashedLine,
    /// Markers only (waypoints, the anchor), one per point.
    Markers,
    /// Dashed vertical lines across the plot, one per time.
    VerticalMarks,
    /// Filled `<rect>`s across the plot, one per interval.
    Shading,
    /// Filled `<rect>`s standing on zero, one per bar (histograms).
    Bars,
    /// Box plots: per box a hollow `<rect>` (quartiles), a median line and two whiskers.
    Boxes,
}

/// A marker as drawn, in SVG pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawnMarker {
    /// Centre, px from the left.
    pub x: i32,
    /// Centre, px from the top.
    pub y: i32,
    /// Half its width and height, px (the shape fits in the square of side `2 half_size`).
    pub half_size: i32,
}

/// A text label beside a marker, as drawn.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DrawnLabel {
    /// The text.
    pub text: String,
    /// The box it covers in SVG pixels, `[left, top, right, bottom]`: an estimate from its
    /// length (at most 0.62 em per character, 1.05 em high), generous for sans-serif fonts.
    pub bounds: [i32; 4],
}

/// One series as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesLayout {
    /// Legend text.
    pub name: String,
    /// How it is drawn.
    pub kind: SeriesKind,
    /// Its colour as the SVG writes it, `#RRGGBB`.
    pub colour: String,
    /// Stroke width, px.
    pub stroke_width: u32,
    /// The marker shape drawn along it or at its points, if any (a marker that would hide
    /// another series' is drawn larger and hollow around it).
    pub marker: Option<Marker>,
    /// Its dash and gap lengths, px; `None` when solid.
    pub dash: Option<(u32, u32)>,
    /// Pieces (lines, after clipping to the axes), points (markers), times (marks),
    /// intervals (shading), bars or boxes drawn.
    pub elements: usize,
    /// Smallest and largest horizontal data value drawn; `None` when nothing was drawn.
    pub x_data: Option<(f64, f64)>,
    /// Smallest and largest vertical data value drawn; `None` for marks and shading, which
    /// span the axis.
    pub y_data: Option<(f64, f64)>,
    /// Points left out because a coordinate was not a finite number (the line breaks there;
    /// the legend says how many).
    pub skipped: usize,
    /// Every marker drawn for the series (along a line, or at its points).
    pub markers: Vec<DrawnMarker>,
    /// Its text labels.
    pub labels: Vec<DrawnLabel>,
}
