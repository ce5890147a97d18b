//! A sweep folder's pictures and page: the plots written beside `runs.csv` once a sweep is
//! complete (by `sweep` and `merge`), and `report.html` (`cargo xtask report SWEEP_DIR`)
//! with the sweep file, the aggregates of `summary.json`, the plots and the replays of the
//! saved trajectories. Reading only: `runs.csv`, `summary.json` and `sweep.json` are never
//! written here.

use std::path::{Path, PathBuf};

use serde_json::Value;
use tmav_plot::{AggregateTable, AxisSampling, Figure, Replay, SweepAxis, SweepReport, SweepRuns};
use tmav_scenario::Scenario;
use tmav_sweep::SweepSpec;

use crate::count::count;
use crate::output::write_file;
use crate::plots::REPORT_HTML;
use crate::sweep::{RECORD_FILE, RUNS_FILE, SUMMARY_FILE, TRAJECTORIES_DIR};

/// Whether `dir` is a sweep's output folder (it holds `sweep.json` and `runs.csv`).
pub(crate) fn is_sweep_folder(dir: &Path) -> bool {
    dir.join(RECORD_FILE).is_file() && dir.join(RUNS_FILE).is_file()
}

fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))
}

/// The sweep file recorded in `sweep.json`.
fn recorded_sweep(dir: &Path) -> Result<SweepSpec, String> {
    let path = dir.join(RECORD_FILE);
    let record: Value = serde_json::from_str(&read_text(&path)?)
        .map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    serde_json::from_value(record["sweep"].clone())
        .map_err(|e| format!("{}: sweep: {e}", path.display()))
}

fn runs_of(dir: &Path) -> Result<SweepRuns, String> {
    let runs_path = dir.join(RUNS_FILE);
    tmav_plot::parse_runs_csv(&read_text(&runs_path)?)
        .map_err(|e| format!("{}: {e}", runs_path.display()))
}

/// The plots of the sweep, from its `runs.csv` rows and the axes of its `sweep.json`.
fn figures(runs: &SweepRuns, spec: &SweepSpec) -> Result<Vec<Figure>, String> {
    let axes: Vec<SweepAxis> = spec
        .axes
        .iter()
        .map(|a| SweepAxis {
            path: a.path().to_owned(),
            sampling: if a.is_random() { AxisSampling::Random } else { AxisSampling::Grid },
        })
        .collect();
    tmav_plot::sweep_figures(&spec.name, runs, &axes).map_err(|e| format!("{RUNS_FILE}: {e}"))
}

/// Writes the sweep's plots beside its `runs.csv`; returns their paths.
pub(crate) fn write_plots(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let spec = recorded_sweep(dir)?;
    let mut written = Vec::new();
    for figure in figures(&runs_of(dir)?, &spec)? {
        let path = dir.join(&figure.file_name);
        write_file(&path, figure.svg.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

/// A number for a table cell: whole numbers as such, four decimals in the usual range, else
/// four significant digits in exponent form; `-` for null.
fn cell(value: &Value) -> String {
    if let Some(n) = value.as_u64() {
        return n.to_string();
    }
    match value.as_f64() {
        Some(v) if v == 0.0 || (1e-3..1e6).contains(&v.abs()) => format!("{v:.4}"),
        Some(v) => format!("{v:.3e}"),
        None => "-".to_owned(),
    }
}

/// One table of `metrics` (the `metrics` object of `summary.json` or of a group): a row per
/// metric in `names` order (`serde_json`'s map sorts keys, the file's order is the
/// metrics' own), a column per statistic in `fields` order.
fn metric_table(
    title: String,
    metrics: &Value,
    names: &[String],
    fields: &[String],
) -> AggregateTable {
    let mut header = vec!["metric".to_owned()];
    header.extend(fields.iter().cloned());
    let rows = names
        .iter()
        .filter(|name| metrics.get(name.as_str()).is_some())
        .map(|name| {
            // With the unit the run report's summary table gives it.
            let label = tmav_plot::metric_unit(name)
                .map_or_else(|| name.clone(), |unit| format!("{name} [{unit}]"));
            let mut row = vec![label];
            row.extend(fields.iter().map(|field| cell(&metrics[name.as_str()][field.as_str()])));
            row
        })
        .collect();
    AggregateTable { title, header, rows }
}

/// The aggregate tables of `summary.json`: the whole sweep, then each group; metrics in
/// the order of `runs.csv`'s columns.
fn aggregates(summary: &Value, names: &[String]) -> Vec<AggregateTable> {
    let mut fields: Vec<String> = ["count", "mean", "std", "min"].map(str::to_owned).to_vec();
    for p in summary["percentiles"].as_array().into_iter().flatten().filter_map(Value::as_f64) {
        fields.push(format!("p{p}"));
    }
    fields.push("max".to_owned());
    let counts = |v: &Value| {
        let runs = v["runs"]
            .as_u64()
            .map_or_else(|| format!("{} runs", v["runs"]), |n| count(n as usize, "run"));
        format!("{runs}, {} ok, {} diverged", v["ok"], v["diverged"])
    };
    let mut tables = vec![metric_table(
        format!("all runs ({})", counts(summary)),
        &summary["metrics"],
        names,
        &fields,
    )];
    for group in summary["groups"].as_array().into_iter().flatten() {
        let values: Vec<String> = group["values"]
            .as_object()
            .map(|m| m.iter().map(|(path, v)| format!("{path} = {v}")).collect())
            .unwrap_or_default();
        let title = format!("{} ({})", values.join(", "), counts(group));
        tables.push(metric_table(title, &group["metrics"], names, &fields));
    }
    tables
}

/// Replays of the runs the sweep saved (`trajectories/run-N.csv` with its scenario), by index.
fn saved_replays(dir: &Path) -> Result<Vec<Replay>, String> {
    let folder = dir.join(TRAJECTORIES_DIR);
    let Ok(entries) = std::fs::read_dir(&folder) else { return Ok(Vec::new()) };
    let mut indices: Vec<usize> = entries
        .filter_map(Result::ok)
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_prefix("run-")?.strip_suffix(".csv")?.parse().ok()
        })
        .collect();
    indices.sort_unstable();
    let mut replays = Vec::new();
    for index in indices {
        let spec_path = folder.join(format!("run-{index}.scenario.json"));
        let csv_path = folder.join(format!("run-{index}.csv"));
        let scenario = Scenario::from_json(&read_text(&spec_path)?).map_err(|errors| {
            let lines: Vec<String> =
                errors.iter().map(|e| format!("{}: {e}", spec_path.display())).collect();
            lines.join("\n  ")
        })?;
        let replay = tmav_plot::replay(
            &format!("run-{index}"),
            &tmav_plot::ReplayScene::of(&scenario),
            &read_text(&csv_path)?,
            None,
        )
        .map_err(|e| format!("{}: {e}", csv_path.display()))?;
        replays.push(replay);
    }
    Ok(replays)
}

/// `cargo xtask report SWEEP_DIR`: `SWEEP_DIR/report.html`.
pub(crate) fn report(dir: &Path) -> Result<(), String> {
    let spec = recorded_sweep(dir)?;
    let runs = runs_of(dir)?;
    let summary_path = dir.join(SUMMARY_FILE);
    let tables = if summary_path.is_file() {
        let summary: Value = serde_json::from_str(&read_text(&summary_path)?)
            .map_err(|e| format!("{}: not JSON: {e}", summary_path.display()))?;
        aggregates(&summary, &runs.metrics)
    } else {
        vec![AggregateTable {
            title: "no summary.json: the sweep is not complete (resume it with --resume, or merge its shards)".to_owned(),
            header: Vec::new(),
            rows: Vec::new(),
        }]
    };
    let sweep_file = serde_json::to_string_pretty(&spec).map_err(|e| e.to_string())?;
    let figures = figures(&runs, &spec)?;
    let replays = saved_replays(dir)?;
    let html = tmav_plot::sweep_report_html(&SweepReport {
        name: &spec.name,
        description: &spec.description,
        sweep_file: &sweep_file,
        aggregates: &tables,
        figures: &figures,
        replays: &replays,
    });
    let path = dir.join(REPORT_HTML);
    write_file(&path, html.as_bytes())?;
    println!(
        "wrote {} (sweep {}: {}, {}, {:.2} MB)",
        path.display(),
        spec.name,
        count(figures.len(), "plot"),
        count(replays.len(), "saved run"),
        html.len() as f64 / 1e6
    );
    Ok(())
}
