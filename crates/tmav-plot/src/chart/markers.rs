//! Markers: their shapes and sizes, their spacing along a line, and the thinning of a
//! line to the points that change its drawn pixels.

use plotters::prelude::*;

use super::Area;
use crate::error::PlotError;
use crate::style::{MARKER_SPACING, Marker};

/// Half the size of a marker at its default size, px.
pub(crate) fn marker_half_size(marker: Marker) -> i32 {
    match marker {
        Marker::Triangle => 6,
        Marker::Diamond | Marker::Plus => 5,
        _ => 4,
    }
}

/// The indices of the points to draw: a point is left out when it falls on the same SVG
/// pixel as the point before it, or when the point before it lies exactly on the straight
/// segment from its predecessor to this one. The SVG backend writes integer pixels, so the
/// drawn line is the same pixel for pixel, with far fewer points for long runs.
pub(crate) fn thin(
    points: &[(f64, f64)],
    to_pixel: impl Fn(&(f64, f64)) -> (i32, i32),
) -> Vec<usize> {
    let mut kept: Vec<usize> = Vec::with_capacity(points.len().min(4096));
    let mut pixels: Vec<(i64, i64)> = Vec::with_capacity(points.len().min(4096));
    for (i, point) in points.iter().enumerate() {
        let (px, py) = to_pixel(point);
        let pixel = (i64::from(px), i64::from(py));
        if pixels.last() == Some(&pixel) {
            continue;
        }
        if let [.., a, b] = pixels.as_slice() {
            let (ux, uy) = (b.0 - a.0, b.1 - a.1);
            let (vx, vy) = (pixel.0 - b.0, pixel.1 - b.1);
            if ux * vy - uy * vx == 0 && ux * vx + uy * vy > 0 {
                kept.pop();
                pixels.pop();
            }
        }
        kept.push(i);
        pixels.push(pixel);
    }
    kept
}

/// Pixel positions every [`MARKER_SPACING`] px along a pixel path (or, with `along_x`, of
/// horizontal distance), starting `phase` of a spacing in.
pub(crate) fn marker_positions(path: &[(i32, i32)], phase: f64, along_x: bool) -> Vec<(i32, i32)> {
    let Some(&first) = path.first() else {
        return Vec::new();
    };
    if path.len() == 1 {
        return vec![first];
    }
    let mut positions = Vec::new();
    let mut next = MARKER_SPACING * (0.25 + 0.75 * phase.clamp(0.0, 1.0));
    let mut travelled = 0.0;
    for pair in path.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
        let length = if along_x { dx.abs() } else { dx.hypot(dy) };
        while length > 0.0 && travelled + length >= next {
            let f = (next - travelled) / length;
            positions.push((
                (f64::from(a.0) + f * dx).round() as i32,
                (f64::from(a.1) + f * dy).round() as i32,
            ));
            next += MARKER_SPACING;
        }
        travelled += length;
    }
    positions
}

/// Draws `marker` centred at `at`, fitting in a square of side `2 half_size`.
pub(crate) fn draw_marker(
    screen: &Area<'_>,
    at: (i32, i32),
    half_size: i32,
    marker: Marker,
    colour: RGBColor,
) -> Result<(), PlotError> {
    let s = half_size;
    match marker {
        Marker::Circle => screen.draw(&Circle::new(at, s, colour.filled()))?,
        Marker::HollowCircle => screen.draw(&Circle::new(at, s, colour.stroke_width(2)))?,
        Marker::Square => screen
            .draw(&Rectangle::new([(at.0 - s, at.1 - s), (at.0 + s, at.1 + s)], colour.filled()))?,
        Marker::HollowSquare => {
            screen.draw(&Rectangle::new(
                [(at.0 - s, at.1 - s), (at.0 + s, at.1 + s)],
                colour.stroke_width(2),
            ))?;
        }
        Marker::Triangle => screen.draw(&TriangleMarker::new(at, s, colour.filled()))?,
        Marker::Cross => screen.draw(&Cross::new(at, s, colour.stroke_width(2)))?,
        Marker::Diamond => screen.draw(&Polygon::new(
            vec![(at.0, at.1 - s), (at.0 + s, at.1), (at.0, at.1 + s), (at.0 - s, at.1)],
            colour.filled(),
        ))?,
        Marker::Plus => {
            let stroke = colour.stroke_width(2);
            screen.draw(&PathElement::new(vec![(at.0 - s, at.1), (at.0 + s, at.1)], stroke))?;
            screen.draw(&PathElement::new(vec![(at.0, at.1 - s), (at.0, at.1 + s)], stroke))?;
        }
    }
    Ok(())
}
