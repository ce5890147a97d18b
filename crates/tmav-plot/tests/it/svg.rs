//! Reading plotters' SVG back: polylines, rects and texts, and checking a figure against
//! its recorded layout.

use tmav_plot::{Figure, PanelLayout, SeriesKind};

/// A `<polyline>`: stroke colour, width and points.
#[derive(Debug)]
pub(crate) struct Polyline {
    pub(crate) stroke: String,
    pub(crate) width: u32,
    pub(crate) points: Vec<(i32, i32)>,
}

/// What the tests look at in an SVG document.
#[derive(Debug, Default)]
pub(crate) struct Parsed {
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) polylines: Vec<Polyline>,
    /// Filled rects: fill colour and `[x0, y0, x1, y1]`.
    pub(crate) rects: Vec<(String, [i32; 4])>,
    pub(crate) texts: Vec<String>,
    /// The font size of each of `texts`, px.
    pub(crate) text_sizes: Vec<f64>,
}

fn number<T: std::str::FromStr>(node: roxmltree::Node<'_, '_>, name: &str) -> T {
    let text = node
        .attribute(name)
        .unwrap_or_else(|| panic!("<{}> has no {name}", node.tag_name().name()));
    text.parse()
        .unwrap_or_else(|_| panic!("<{}> {name}={text:?} is not a number", node.tag_name().name()))
}

/// Parses an SVG document, failing the test if it is not well-formed XML with an `<svg>` root.
pub(crate) fn parse(svg: &str) -> Parsed {
    let document =
        roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not well-formed XML: {e}"));
    let root = document.root_element();
    assert_eq!(root.tag_name().name(), "svg", "the root element must be <svg>");
    let mut parsed = Parsed {
        width: number(root, "width"),
        height: number(root, "height"),
        ..Parsed::default()
    };
    for node in root.descendants().filter(roxmltree::Node::is_element) {
        match node.tag_name().name() {
            "polyline" => {
                let points = node
                    .attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .map(|pair| {
                        let (x, y) =
                            pair.split_once(',').unwrap_or_else(|| panic!("bad point {pair:?}"));
                        (
                            x.parse().unwrap_or_else(|_| panic!("bad x in {pair:?}")),
                            y.parse().unwrap_or_else(|_| panic!("bad y in {pair:?}")),
                        )
                    })
                    .collect();
                parsed.polylines.push(Polyline {
                    stroke: node.attribute("stroke").unwrap_or("").to_owned(),
                    width: number(node, "stroke-width"),
                    points,
                });
            }
            "rect" if node.attribute("fill").is_some_and(|f| f != "none") => {
                let (x, y): (i32, i32) = (number(node, "x"), number(node, "y"));
                let (w, h): (i32, i32) = (number(node, "width"), number(node, "height"));
                parsed
                    .rects
                    .push((node.attribute("fill").unwrap_or("").to_owned(), [x, y, x + w, y + h]));
            }
            "text" => {
                parsed.texts.push(node.text().unwrap_or("").trim().to_owned());
                parsed.text_sizes.push(number(node, "font-size"));
            }
            _ => {}
        }
    }
    parsed
}

/// The title's width, estimated as the labels' are (0.62 em a character, generous for
/// sans-serif fonts), leaves at least 10 px either side of the document.
fn check_title_fits(figure: &Figure, parsed: &Parsed) {
    let index = parsed.texts.iter().position(|t| *t == figure.title);
    let index = index.unwrap_or_else(|| panic!("{}: no title text", figure.file_name));
    let width = figure.title.chars().count() as f64 * 0.62 * parsed.text_sizes[index];
    assert!(
        width <= f64::from(parsed.width) - 20.0,
        "{}: title {:?} about {width:.0} px wide in a {} px document",
        figure.file_name,
        figure.title,
        parsed.width
    );
}

fn inside(area: &[i32; 4], (x, y): (i32, i32)) -> bool {
    (area[0]..=area[2]).contains(&x) && (area[1]..=area[3]).contains(&y)
}

fn polylines_in<'a>(
    parsed: &'a Parsed,
    panel: &'a PanelLayout,
    colour: &'a str,
    width: u32,
) -> impl Iterator<Item = &'a Polyline> + 'a {
    parsed.polylines.iter().filter(move |p| {
        p.stroke == colour
            && p.width == width
            && !p.points.is_empty()
            && p.points.iter().all(|&q| inside(&panel.plot_area, q))
    })
}

/// Checks a figure against its layout:
/// - the SVG parses, and every panel's plot area lies inside the document;
/// - every series' name is a text of the SVG (its legend entry), when the panel has a legend;
/// - a solid line is exactly as many polylines in its colour and width inside the panel's
///   plot area as it has segments (colours are unique within a panel, so this finds the
///   series and no other), a dashed line at least one, vertical marks one dashed column per
///   time, shading one filled rect per interval;
/// - no polyline of a line's style pokes out of the plot area (so the axes contain what
///   was drawn, to the pixel);
/// - the axis ranges contain each series' recorded data bounds;
/// - the title fits in the document, with 10 px either side.
pub(crate) fn check_figure(figure: &Figure) -> Parsed {
    let parsed = parse(&figure.svg);
    assert!(!figure.panels.is_empty(), "{}: no panel", figure.file_name);
    check_title_fits(figure, &parsed);
    for panel in &figure.panels {
        let [x0, y0, x1, y1] = panel.plot_area;
        assert!(
            0 <= x0
                && x0 < x1
                && x1 <= parsed.width as i32
                && 0 <= y0
                && y0 < y1
                && y1 <= parsed.height as i32,
            "{}: plot area {:?} outside the {}x{} document",
            figure.file_name,
            panel.plot_area,
            parsed.width,
            parsed.height
        );
        let named = |label: &String| label.is_empty() || parsed.texts.contains(label);
        assert!(
            named(&panel.x_label) && named(&panel.y_label),
            "{}: axis names {:?}, {:?} missing",
            figure.file_name,
            panel.x_label,
            panel.y_label
        );
        let mut styles = std::collections::HashSet::new();
        for series in &panel.series {
            let context = format!("{} / {} / {}", figure.file_name, panel.y_label, series.name);
            if panel.legend_shown {
                assert!(parsed.texts.contains(&series.name), "{context}: no legend text");
            }
            if matches!(
                series.kind,
                SeriesKind::Line | SeriesKind::DashedLine | SeriesKind::VerticalMarks
            ) {
                assert!(
                    styles.insert((series.colour.clone(), series.stroke_width)),
                    "{context}: two series of one panel share a style"
                );
            }
            let found: Vec<&Polyline> =
                polylines_in(&parsed, panel, &series.colour, series.stroke_width).collect();
            match series.kind {
                SeriesKind::Line => {
                    assert_eq!(
                        found.len(),
                        series.elements,
                        "{context}: expected {} polyline(s) in the plot area",
                        series.elements
                    );
                    let escaping = parsed
                        .polylines
                        .iter()
                        .filter(|p| {
                            p.stroke == series.colour
                                && p.width == series.stroke_width
                                && p.points.len() > 2
                                && p.points.iter().any(|&q| !inside(&panel.plot_area, q))
                                && p.points.iter().any(|&q| inside(&panel.plot_area, q))
                        })
                        .count();
                    assert_eq!(escaping, 0, "{context}: a polyline leaves the plot area");
                }
                SeriesKind::DashedLine => {
                    assert!(!found.is_empty(), "{context}: no dash in the plot area")
                }
                SeriesKind::VerticalMarks => {
                    let mut columns: Vec<i32> = found
                        .iter()
                        .filter(|p| p.points.iter().all(|q| q.0 == p.points[0].0))
                        .map(|p| p.points[0].0)
                        .collect();
                    columns.sort_unstable();
                    columns.dedup();
                    assert_eq!(
                        columns.len(),
                        series.elements,
                        "{context}: expected one dashed column per mark"
                    );
                }
                SeriesKind::Shading | SeriesKind::Bars => {
                    let rects = parsed
                        .rects
                        .iter()
                        .filter(|(fill, r)| {
                            *fill == series.colour
                                && inside(&panel.plot_area, (r[0], r[1]))
                                && inside(&panel.plot_area, (r[2], r[3]))
                        })
                        .count();
                    assert_eq!(
                        rects, series.elements,
                        "{context}: expected one rect per interval or bar"
                    );
                }
                SeriesKind::Boxes => {
                    // Two whiskers per box in the series' stroke (the median line is one
                    // pixel wider).
                    assert!(
                        found.len() >= 2 * series.elements,
                        "{context}: {} whiskers for {} boxes",
                        found.len(),
                        series.elements
                    );
                }
                SeriesKind::Markers => {}
            }
            let (xr, yr) = (&panel.x_range, &panel.y_range);
            if let Some((lo, hi)) = series.x_data {
                let slack = 1e-9 * (xr.end - xr.start).abs();
                assert!(
                    xr.start - slack <= lo && hi <= xr.end + slack,
                    "{context}: x data {lo}..{hi} outside the axis {xr:?}"
                );
            }
            if let Some((lo, hi)) = series.y_data {
                assert!(
                    yr.start <= lo && hi <= yr.end,
                    "{context}: y data {lo}..{hi} outside the axis {yr:?}"
                );
            }
        }
    }
    parsed
}

/// Whether `range` contains every value.
pub(crate) fn contains_all(
    range: &std::ops::Range<f64>,
    values: impl IntoIterator<Item = f64>,
) -> bool {
    values.into_iter().all(|v| range.start <= v && v <= range.end)
}
