//! One self-contained HTML page for a set of runs: parameters and summaries side by side,
//! each run's replay and every plot inline. No external script, style sheet, font or image:
//! it opens from a file with no network (the replay's player is inline).

use tmav_scenario::{Scenario, Summary};

use crate::figure::Figure;
use crate::replay::{REPLAY_STYLE, Replay, replay_script, replay_section};

/// One run as the report shows it.
#[derive(Clone, Copy, Debug)]
pub struct ReportRun<'a> {
    /// The scenario that was run (its spec gives the parameters table).
    pub scenario: &'a Scenario,
    /// Its metrics.
    pub summary: &'a Summary,
    /// Its plots, in the order to show them.
    pub figures: &'a [Figure],
    /// Its 3-D replay, shown above its plots, if made.
    pub replay: Option<&'a Replay>,
}

/// Escapes text for HTML element content and double- or single-quoted attribute values.
///
/// ```
/// assert_eq!(tmav_plot::escape_html(r#"<a href="x">T & 'y'</a>"#), "&lt;a href=&quot;x&quot;&gt;T &amp; &#39;y&#39;&lt;/a&gt;");
/// ```
#[must_use]
pub fn escape_html(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            other => out.push(other),
        }
    }
    out
}

pub(crate) const STYLE: &str = "
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1040px; padding: 0 1em; color: #111; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { font-size: 1.3em; margin-top: 2em; border-bottom: 1px solid #999; }
table { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: right; vertical-align: top; }
th:first-child, td:first-child, .text { text-align: left; }
thead th { background: #eee; }
td { font-variant-numeric: tabular-nums; }
td + td { white-space: nowrap; }
tr.differs td { font-weight: bold; background: #f4f4f4; }
figure.plot { margin: 1em 0; }
figure.plot svg { display: block; max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #333; }
.scroll { overflow-x: auto; }
";

fn optional(value: Option<f64>, digits: usize) -> String {
    value.map_or_else(|| "-".to_owned(), |v| format!("{v:.digits$}"))
}

/// A summary table row: the `summary.json` fields it shows, its label with unit, and how
/// to show a run's value.
type SummaryRow = (&'static [&'static str], &'static str, fn(&Summary) -> String);

fn summary_rows() -> Vec<SummaryRow> {
    vec![
        (&["rms_error"], "RMS of E_RMS over the run [m]", |s| format!("{:.4}", s.rms_error)),
        (&["rms_error_after_disturbance"], "RMS of E_RMS after the disturbance starts [m]", |s| {
            optional(s.rms_error_after_disturbance, 4)
        }),
        (&["rms_error_hover"], "RMS of E_RMS in the hover windows [m]", |s| {
            format!("{:.4}", s.rms_error_hover)
        }),
        (
            &["rms_error_hover_after_disturbance"],
            "RMS of E_RMS in the hover windows after the disturbance starts [m]",
            |s| optional(s.rms_error_hover_after_disturbance, 4),
        ),
        (&["max_error"], "largest E_RMS [m]", |s| format!("{:.4}", s.max_error)),
        (&["max_error_after_disturbance"], "largest E_RMS after the disturbance starts [m]", |s| {
            optional(s.max_error_after_disturbance, 4)
        }),
        (&["final_error"], "final E_RMS [m]", |s| format!("{:.4}", s.final_error)),
        (&["min_thrust", "max_thrust"], "thrust range [N]", |s| {
            format!("{:.2} .. {:.2}", s.min_thrust, s.max_thrust)
        }),
        (&["max_tilt_deg"], "largest tilt [deg]", |s| format!("{:.2}", s.max_tilt_deg)),
        (&["max_commanded_tilt_deg"], "largest commanded tilt [deg]", |s| {
            format!("{:.2}", s.max_commanded_tilt_deg)
        }),
        (&["min_tension", "max_tension"], "tension range [N]", |s| {
            format!("{:.2} .. {:.2}", s.min_tension, s.max_tension)
        }),
        (&["min_tension_after_taut"], "smallest tension after first taut [N]", |s| {
            optional(s.min_tension_after_taut, 2)
        }),
        (&["first_taut_time"], "first taut at [s]", |s| optional(s.first_taut_time, 3)),
        (&["slack_time"], "slack time [s]", |s| format!("{:.3}", s.slack_time)),
        (&["slack_time_after_taut"], "slack time after first taut [s]", |s| {
            format!("{:.3}", s.slack_time_after_taut)
        }),
        (&["min_tether_length", "max_tether_length"], "deployed length range [m]", |s| {
            format!("{:.3} .. {:.3}", s.min_tether_length, s.max_tether_length)
        }),
        (&["dt"], "step dt [s]", |s| format!("{}", s.dt)),
        (&["duration"], "simulated time [s]", |s| format!("{}", s.duration)),
        (&["steps"], "steps", |s| s.steps.to_string()),
        (&["samples"], "samples", |s| s.samples.to_string()),
        (&["wall_time_s"], "wall time of the simulation [ms]", |s| {
            format!("{:.1}", s.wall_time_s * 1e3)
        }),
    ]
}

/// A row of the rotor and power metrics: its label with unit, and a run's value (`None`
/// for a run without rotors or power).
type OptionalSummaryRow = (&'static [&'static str], &'static str, fn(&Summary) -> Option<String>);

/// The metrics only some runs have (rotors, a power section): a row is shown when at least
/// one run of the page has its value, with `-` for the others.
fn optional_summary_rows() -> Vec<OptionalSummaryRow> {
    vec![
        (&["min_rotor_thrust"], "smallest rotor thrust [N]", |s| {
            s.min_rotor_thrust.map(|v| format!("{v:.3}"))
        }),
        (&["max_rotor_thrust"], "largest rotor thrust [N]", |s| {
            s.max_rotor_thrust.map(|v| format!("{v:.3}"))
        }),
        (&["rotor_saturation_time"], "time with a rotor saturated [s]", |s| {
            s.rotor_saturation_time.map(|v| format!("{v:.3}"))
        }),
        (&["unallocated_torque_rms"], "RMS of the torque not allocated [N m]", |s| {
            s.unallocated_torque_rms.map(|v| format!("{v:.4}"))
        }),
        (&["max_power"], "largest power drawn [W]", |s| s.max_power.map(|v| format!("{v:.1}"))),
        (&["min_vehicle_voltage"], "lowest vehicle voltage [V]", |s| {
            s.min_vehicle_voltage.map(|v| format!("{v:.2}"))
        }),
        (&["energy"], "energy from the supply [J]", |s| s.energy.map(|v| format!("{v:.0}"))),
        (&["power_limited_time"], "time power-limited [s]", |s| {
            s.power_limited_time.map(|v| format!("{v:.3}"))
        }),
        (&["power_short_time"], "time short of power [s]", |s| {
            s.power_short_time.map(|v| format!("{v:.3}"))
        }),
        (&["min_battery_energy"], "lowest battery energy [J]", |s| {
            s.min_battery_energy.map(|v| format!("{v:.0}"))
        }),
    ]
}

/// The unit of the `summary.json` metric `field` as the run report's summary table gives
/// it (`rms_error` is in `m`, `max_tilt_deg` in `deg`); `None` for a field the table does
/// not show or shows without unit (`steps`). The wall time, shown in ms, is stored in s.
///
/// ```
/// assert_eq!(tmav_plot::metric_unit("rms_error_hover"), Some("m"));
/// assert_eq!(tmav_plot::metric_unit("max_tension"), Some("N"));
/// assert_eq!(tmav_plot::metric_unit("steps"), None);
/// ```
#[must_use]
pub fn metric_unit(field: &str) -> Option<&'static str> {
    if field == "wall_time_s" {
        return Some("s");
    }
    let label = summary_rows()
        .into_iter()
        .map(|(fields, label, _)| (fields, label))
        .chain(optional_summary_rows().into_iter().map(|(fields, label, _)| (fields, label)))
        .find(|(fields, _)| fields.contains(&field))?
        .1;
    let unit = label.strip_suffix(']')?;
    unit.rfind('[').map(|open| &unit[open + 1..])
}

/// The summary table's rows, every cell formatted: the rows every run has, then the rotor
/// and power rows that at least one of `runs` has.
fn summary_table(runs: &[ReportRun<'_>]) -> Vec<(&'static str, Vec<String>)> {
    let always = summary_rows()
        .into_iter()
        .map(|(_, label, cell)| (label, runs.iter().map(|r| cell(r.summary)).collect()));
    let some = optional_summary_rows().into_iter().filter_map(|(_, label, cell)| {
        let cells: Vec<Option<String>> = runs.iter().map(|r| cell(r.summary)).collect();
        cells.iter().any(Option::is_some).then(|| {
            (label, cells.into_iter().map(|c| c.unwrap_or_else(|| "-".to_owned())).collect())
        })
    });
    always.chain(some).collect()
}

fn header_row(html: &mut String, first: &str, runs: &[ReportRun<'_>]) {
    html.push_str(&format!("<thead><tr><th>{}</th>", escape_html(first)));
    for run in runs {
        html.push_str(&format!("<th>{}</th>", escape_html(run.scenario.name())));
    }
    html.push_str("</tr></thead>\n");
}

/// The parameter rows of every run, merged by field path (in the order first met); a run
/// without a field shows `-`.
fn parameter_table(runs: &[ReportRun<'_>]) -> Vec<(String, Vec<String>)> {
    let per_run: Vec<Vec<(String, String)>> =
        runs.iter().map(|r| r.scenario.spec.parameter_rows()).collect();
    let mut paths: Vec<String> = Vec::new();
    for rows in &per_run {
        for (path, _) in rows {
            if path != "name" && path != "description" && !paths.contains(path) {
                paths.push(path.clone());
            }
        }
    }
    paths
        .into_iter()
        .map(|path| {
            let cells = per_run
                .iter()
                .map(|rows| {
                    rows.iter()
                        .find(|(p, _)| *p == path)
                        .map_or_else(|| "-".to_owned(), |(_, v)| v.clone())
                })
                .collect();
            (path, cells)
        })
        .collect()
}

pub(crate) fn push_figure(html: &mut String, id: &str, figure: &Figure) {
    html.push_str(&format!(
        "<figure class=\"plot\" id=\"{}\" data-file=\"{}\">\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
        escape_html(id),
        escape_html(&figure.file_name),
        figure.svg,
        escape_html(&figure.title)
    ));
}

/// The id of a figure's `<figure>` element: `plot-<run>-<file stem>`, or `plot-<file stem>`
/// for a figure of all runs.
#[must_use]
pub(crate) fn figure_id(run: Option<&str>, figure: &Figure) -> String {
    let stem = figure.file_name.strip_suffix(".svg").unwrap_or(&figure.file_name);
    match run {
        Some(run) => format!("plot-{run}-{stem}"),
        None => format!("plot-{stem}"),
    }
}

/// The report page: a list of the runs, their summaries side by side, `comparison` (the
/// figure of all runs, when there is one), their parameters side by side (rows that differ
/// between runs in bold and marked `≠`) and each run's replay (when given) and plots. Every
/// plot is a
/// `<figure class="plot">` holding the SVG inline, with id `plot-<run>-<stem>` (or
/// `plot-<stem>` for the comparison).
///
/// ```
/// let text = include_str!("../../../fixtures/tension-step.json");
/// let scenario = tmav_scenario::Scenario::from_json(text).map_err(|e| format!("{e:?}"))?;
/// let output = tmav_scenario::run(&scenario)?;
/// let figures = tmav_plot::run_figures(&scenario, &output.samples)?;
/// let run = tmav_plot::ReportRun { scenario: &scenario, summary: &output.summary, figures: &figures, replay: None };
/// let html = tmav_plot::report_html("tension step", &[run], None);
/// assert_eq!(html.matches("<figure class=\"plot\"").count(), figures.len());
/// assert!(html.contains("id=\"plot-tension-step-tether\""));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn report_html(title: &str, runs: &[ReportRun<'_>], comparison: Option<&Figure>) -> String {
    let mut html = String::with_capacity(
        runs.iter().flat_map(|r| r.figures).map(|f| f.svg.len()).sum::<usize>() + 65536,
    );
    html.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n<style>{STYLE}{REPLAY_STYLE}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
        escape_html(title),
        escape_html(title)
    ));
    html.push_str("<nav><ul>\n<li><a href=\"#summary\">Summary</a></li>\n");
    if comparison.is_some() {
        html.push_str("<li><a href=\"#comparison\">E_RMS(t) of all runs</a></li>\n");
    }
    html.push_str("<li><a href=\"#parameters\">Parameters</a></li>\n");
    for run in runs {
        let name = escape_html(run.scenario.name());
        html.push_str(&format!("<li><a href=\"#run-{name}\">{name}</a></li>\n"));
    }
    html.push_str("</ul></nav>\n");

    html.push_str("<section id=\"runs\">\n<h2>Runs</h2>\n<div class=\"scroll\"><table>\n<thead><tr><th>run</th><th class=\"text\">description</th></tr></thead>\n<tbody>\n");
    for run in runs {
        html.push_str(&format!(
            "<tr><td>{}</td><td class=\"text\">{}</td></tr>\n",
            escape_html(run.scenario.name()),
            escape_html(&run.scenario.spec.description)
        ));
    }
    html.push_str("</tbody></table></div>\n</section>\n");

    html.push_str("<section id=\"summary\">\n<h2>Summary</h2>\n<div class=\"scroll\"><table>\n");
    header_row(&mut html, "metric", runs);
    html.push_str("<tbody>\n");
    for (label, cells) in summary_table(runs) {
        html.push_str(&format!("<tr><td>{}</td>", escape_html(label)));
        for cell in cells {
            html.push_str(&format!("<td>{}</td>", escape_html(&cell)));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</tbody></table></div>\n</section>\n");

    if let Some(figure) = comparison {
        html.push_str("<section id=\"comparison\">\n<h2>E_RMS(t) of all runs</h2>\n");
        push_figure(&mut html, &figure_id(None, figure), figure);
        html.push_str("</section>\n");
    }

    html.push_str("<section id=\"parameters\">\n<h2>Parameters</h2>\n<p>The scenario files' fields, by path; rows where the runs differ are in bold and marked &ne;. Units: SI, angles in degrees where the name ends in <code>_deg</code>.</p>\n<div class=\"scroll\"><table>\n");
    header_row(&mut html, "field", runs);
    html.push_str("<tbody>\n");
    for (path, cells) in parameter_table(runs) {
        let differs = cells.iter().any(|c| *c != cells[0]);
        let class = if differs { " class=\"differs\"" } else { "" };
        let mark = if differs { " &ne;" } else { "" };
        html.push_str(&format!("<tr{class}><td>{}{mark}</td>", escape_html(&path)));
        for cell in cells {
            html.push_str(&format!("<td>{}</td>", escape_html(&cell)));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</tbody></table></div>\n</section>\n");

    for run in runs {
        let name = run.scenario.name();
        html.push_str(&format!(
            "<section id=\"run-{}\" class=\"run\">\n<h2>{}</h2>\n<p>{}</p>\n",
            escape_html(name),
            escape_html(name),
            escape_html(&run.scenario.spec.description)
        ));
        if let Some(replay) = run.replay {
            html.push_str(&replay_section(replay));
        }
        for figure in run.figures {
            push_figure(&mut html, &figure_id(Some(name), figure), figure);
        }
        html.push_str("</section>\n");
    }
    if runs.iter().any(|r| r.replay.is_some()) {
        html.push_str(&replay_script(runs.iter().filter_map(|r| r.replay)));
    }
    html.push_str("</body>\n</html>\n");
    html
}
