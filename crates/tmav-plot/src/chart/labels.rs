//! Placing the text label of a marker where it hides nothing: beside the marker, on the
//! side that crosses no other marker, label or drawn line, inside the plot area.
//!
//! A label's box is estimated from its length (the SVG is drawn without font metrics): each
//! character at most 0.62 em wide, as for digits and lower case in the usual sans-serif
//! fonts (DejaVu Sans digits are 0.636 em, Liberation Sans 0.556 em), plus a pixel either
//! side; 1.05 em high.

use crate::figure::DrawnMarker;

/// A box in SVG pixels, `[left, top, right, bottom]`.
pub(crate) type PixelBox = [i32; 4];

/// What labels must not cover: markers, drawn lines (as pixel polylines) and the labels
/// placed so far.
#[derive(Default)]
pub(crate) struct Obstacles {
    /// Markers and the series (index in the panel) that drew them.
    pub(crate) markers: Vec<(usize, DrawnMarker)>,
    /// Pixel polylines of drawn lines and marks.
    pub(crate) lines: Vec<Vec<(i32, i32)>>,
    /// Boxes of labels already placed.
    pub(crate) labels: Vec<PixelBox>,
}

/// The widest a character is taken to be, em.
pub(crate) const CHAR_WIDTH_EM: f64 = 0.62;

/// The estimated box of `text` drawn at `font_px` with its top-left corner at `(x, y)`.
pub(crate) fn text_box(text: &str, font_px: f64, (x, y): (i32, i32)) -> PixelBox {
    let width = (text.chars().count() as f64 * CHAR_WIDTH_EM * font_px).ceil() as i32 + 2;
    let height = (1.05 * font_px).ceil() as i32;
    [x - 1, y, x - 1 + width, y + height]
}

fn overlaps(a: &PixelBox, b: &PixelBox) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// The box a marker covers, with a pixel of stroke either side.
pub(crate) fn marker_box(marker: &DrawnMarker) -> PixelBox {
    let half = marker.half_size + 1;
    [marker.x - half, marker.y - half, marker.x + half, marker.y + half]
}

/// Whether the segment from `a` to `b` crosses the box (or lies in it).
fn segment_hits(a: (i32, i32), b: (i32, i32), area: &PixelBox) -> bool {
    let inside =
        |p: (i32, i32)| (area[0]..=area[2]).contains(&p.0) && (area[1]..=area[3]).contains(&p.1);
    if inside(a) || inside(b) {
        return true;
    }
    if a.0.max(b.0) < area[0]
        || a.0.min(b.0) > area[2]
        || a.1.max(b.1) < area[1]
        || a.1.min(b.1) > area[3]
    {
        return false;
    }
    // Both ends outside: the segment crosses the box iff the box's corners are not all on
    // one side of its line.
    let side = |c: (i32, i32)| {
        let cross = i64::from(b.0 - a.0) * i64::from(c.1 - a.1)
            - i64::from(b.1 - a.1) * i64::from(c.0 - a.0);
        cross.signum()
    };
    let corners = [(area[0], area[1]), (area[2], area[1]), (area[0], area[3]), (area[2], area[3])];
    let signs: Vec<i64> = corners.iter().map(|&c| side(c)).collect();
    !(signs.iter().all(|&s| s > 0) || signs.iter().all(|&s| s < 0))
}

/// How bad a label box is: outside the plot area is worst, then covering another series'
/// marker or another label, then each crossing of a drawn line.
fn cost(candidate: &PixelBox, series: usize, plot_area: &PixelBox, obstacles: &Obstacles) -> u64 {
    let mut cost = 0;
    if candidate[0] < plot_area[0]
        || candidate[1] < plot_area[1]
        || candidate[2] > plot_area[2]
        || candidate[3] > plot_area[3]
    {
        cost += 1_000_000;
    }
    for (owner, marker) in &obstacles.markers {
        if *owner != series && overlaps(candidate, &marker_box(marker)) {
            cost += 10_000;
        }
    }
    for placed in &obstacles.labels {
        if overlaps(candidate, placed) {
            cost += 10_000;
        }
    }
    for line in &obstacles.lines {
        cost += line.windows(2).filter(|w| segment_hits(w[0], w[1], candidate)).count() as u64;
    }
    cost
}

/// The top-left corner for the label `text` of the marker `marker` of series `series`:
/// the first of the candidate spots around it (right above, right below, left above, ...,
/// then the same further out) that hides nothing, or else the least bad one.
pub(crate) fn place_label(
    text: &str,
    font_px: f64,
    marker: &DrawnMarker,
    series: usize,
    plot_area: &PixelBox,
    obstacles: &Obstacles,
) -> PixelBox {
    let probe = text_box(text, font_px, (0, 0));
    let (width, height) = (probe[2] - probe[0], probe[3] - probe[1]);
    let mut best: Option<(u64, PixelBox)> = None;
    for distance in [3, 10, 20, 34] {
        let gap = marker.half_size + distance;
        let (x, y) = (marker.x, marker.y);
        let corners = [
            (x + gap, y - gap - height),
            (x + gap, y + gap),
            (x - gap - width, y - gap - height),
            (x - gap - width, y + gap),
            (x - width / 2, y - gap - height),
            (x - width / 2, y + gap),
            (x + gap, y - height / 2),
            (x - gap - width, y - height / 2),
        ];
        for corner in corners {
            let candidate = text_box(text, font_px, (corner.0 + 1, corner.1));
            let c = cost(&candidate, series, plot_area, obstacles);
            if c == 0 {
                return candidate;
            }
            if best.is_none_or(|(b, _)| c < b) {
                best = Some((c, candidate));
            }
        }
    }
    best.map_or_else(|| text_box(text, font_px, (marker.x, marker.y)), |(_, b)| b)
}
