//! Line styles and markers that stay distinct in grey print.

use plotters::style::RGBColor;

/// A marker shape drawn along a line or at a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    /// Filled disc.
    Circle,
    /// Filled square.
    Square,
    /// Filled triangle, point up.
    Triangle,
    /// Diagonal cross.
    Cross,
    /// Ring.
    HollowCircle,
    /// Square outline.
    HollowSquare,
    /// Filled diamond (a square on its corner).
    Diamond,
    /// Upright cross.
    Plus,
}

impl Marker {
    /// A shape that does not hide what lies under it, to draw around another marker: a
    /// filled shape becomes its outline (a triangle, which has no outline here, a ring);
    /// outlines and the cross stay as they are.
    #[must_use]
    pub fn hollow(self) -> Self {
        match self {
            Marker::Circle => Marker::HollowCircle,
            Marker::Square => Marker::HollowSquare,
            Marker::Triangle | Marker::Diamond => Marker::HollowCircle,
            other => other,
        }
    }
}

/// How one series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeriesStyle {
    /// Stroke and fill colour.
    pub colour: RGBColor,
    /// Stroke width, px.
    pub width: u32,
    /// Dash and gap length, px; `None` for a solid line.
    pub dash: Option<(u32, u32)>,
    /// Marker drawn every 50 px along the line (along the time axis for time series), if any.
    pub marker: Option<Marker>,
    /// Where along the spacing the first marker sits, as a fraction of it, so the markers
    /// of several runs do not sit on one another.
    pub marker_phase: f64,
}

/// Distance between two markers along a line, px.
pub(crate) const MARKER_SPACING: f64 = 50.0;

/// The Okabe-Ito colours without yellow (too pale on white), ordered so neighbours differ in
/// lightness as well as hue.
const RUN_COLOURS: [RGBColor; 6] = [
    RGBColor(0x00, 0x00, 0x00),
    RGBColor(0xE6, 0x9F, 0x00),
    RGBColor(0x00, 0x72, 0xB2),
    RGBColor(0xCC, 0x79, 0xA7),
    RGBColor(0x00, 0x9E, 0x73),
    RGBColor(0xD5, 0x5E, 0x00),
];

/// Eight shapes against six colours: up to eight series (an octocopter's rotors) each have
/// their own shape, and two series of one hue have different shapes up to 24 series.
const RUN_MARKERS: [Marker; 8] = [
    Marker::Circle,
    Marker::Triangle,
    Marker::Square,
    Marker::Cross,
    Marker::HollowCircle,
    Marker::HollowSquare,
    Marker::Diamond,
    Marker::Plus,
];

/// The dash of a line past the first six runs, whose colours are the first six's darkened:
/// solid, then long dashes, then short ones, so a line tells its hue's cycle at a glance.
const CYCLE_DASHES: [Option<(u32, u32)>; 3] = [None, Some((12, 5)), Some((4, 4))];

impl SeriesStyle {
    /// The style of the `index`-th of `count` runs on shared axes: its own colour and marker
    /// shape (eight shapes, six colours); past six runs the colours repeat darkened, so every
    /// run's colour stays unique, and lines are dashed (long dashes for runs 7 to 12, short
    /// ones from 13), so a run and the one six before it differ in more than a shade.
    #[must_use]
    pub fn run(index: usize, count: usize) -> Self {
        let base = RUN_COLOURS[index % RUN_COLOURS.len()];
        let cycle = index / RUN_COLOURS.len();
        let darken = |c: u8| (f64::from(c) * 0.8f64.powi(cycle as i32)).round() as u8;
        let colour = if cycle == 0 {
            base
        } else {
            // Black darkens to itself: lighten it instead to a distinct grey.
            let grey = (40 * cycle).min(200) as u8;
            if base == RGBColor(0, 0, 0) {
                RGBColor(grey, grey, grey)
            } else {
                RGBColor(darken(base.0), darken(base.1), darken(base.2))
            }
        };
        Self {
            colour,
            width: 2,
            dash: CYCLE_DASHES[cycle.min(CYCLE_DASHES.len() - 1)],
            marker: Some(RUN_MARKERS[index % RUN_MARKERS.len()]),
            marker_phase: index as f64 / count.max(1) as f64,
        }
    }

    /// The measured signal: solid black.
    pub(crate) const MEASURED: Self =
        Self { colour: RGBColor(0, 0, 0), width: 2, dash: None, marker: None, marker_phase: 0.0 };
    /// What the controller asked for: long orange dashes.
    pub(crate) const REFERENCE: Self = Self {
        colour: RGBColor(0xE6, 0x9F, 0x00),
        width: 2,
        dash: Some((10, 6)),
        marker: None,
        marker_phase: 0.0,
    };
    /// A second measured signal on the same axes: thin blue with rings.
    pub(crate) const SECOND: Self = Self {
        colour: RGBColor(0x00, 0x72, 0xB2),
        width: 1,
        dash: None,
        marker: Some(Marker::HollowCircle),
        marker_phase: 0.5,
    };
    /// Limits and set points: short dark-grey dashes.
    pub(crate) const BOUND: Self = Self {
        colour: RGBColor(0x55, 0x55, 0x55),
        width: 1,
        dash: Some((4, 4)),
        marker: None,
        marker_phase: 0.0,
    };
    /// Event times (waypoint switches): grey dots.
    pub(crate) const EVENT: Self = Self {
        colour: RGBColor(0x77, 0x77, 0x77),
        width: 1,
        dash: Some((3, 4)),
        marker: None,
        marker_phase: 0.0,
    };
    /// A second kind of event (the disturbance start): wine-red dashes, a colour no run uses.
    pub(crate) const SECOND_EVENT: Self = Self {
        colour: RGBColor(0x88, 0x22, 0x55),
        width: 2,
        dash: Some((8, 4)),
        marker: None,
        marker_phase: 0.0,
    };
    /// Waypoints: orange triangles.
    pub(crate) const WAYPOINT: Self = Self {
        colour: RGBColor(0xE6, 0x9F, 0x00),
        width: 1,
        dash: None,
        marker: Some(Marker::Triangle),
        marker_phase: 0.0,
    };
    /// The tether anchor: a blue square outline.
    pub(crate) const ANCHOR: Self = Self {
        colour: RGBColor(0x00, 0x72, 0xB2),
        width: 2,
        dash: None,
        marker: Some(Marker::HollowSquare),
        marker_phase: 0.0,
    };
    /// The start: a black ring.
    pub(crate) const START: Self = Self {
        colour: RGBColor(0, 0, 0),
        width: 2,
        dash: None,
        marker: Some(Marker::HollowCircle),
        marker_phase: 0.0,
    };
    /// Shaded intervals: light grey, drawn under everything.
    pub(crate) const SHADE: Self = Self {
        colour: RGBColor(0xDD, 0xDD, 0xDD),
        width: 0,
        dash: None,
        marker: None,
        marker_phase: 0.0,
    };

    /// The colour as the SVG backend writes it.
    #[must_use]
    pub fn svg_colour(&self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.colour.0, self.colour.1, self.colour.2)
    }
}
