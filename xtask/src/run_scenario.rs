//! `run-scenario` and `design-gains`.

use std::path::{Path, PathBuf};

use tmav_scenario::{RunOutput, Scenario, Summary, write_tether_csv, write_trajectory_csv};

use crate::output::{OutputFolder, write_run_folder};
use crate::overrides::{Override, describe_error, overridden_text};
use crate::plots::{self, RunFile, RunRecord};
use crate::progress::{BarPolicy, run_with_bar};

/// What run-scenario writes besides each run's CSV and JSON files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Outputs {
    /// Each run's SVG plots and, with several runs, the E_RMS comparison.
    pub(crate) plots: bool,
    /// The report page of all runs.
    pub(crate) report: bool,
}

/// The paper's four flights, run when no file is given.
pub(crate) const DEFAULT_FIXTURES: [&str; 4] = [
    "fixtures/paper-free.json",
    "fixtures/paper-tethered.json",
    "fixtures/paper-free-inner-loop.json",
    "fixtures/paper-tethered-inner-loop.json",
];

pub(crate) fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Reads and validates every file before anything runs; all problems of all files are
/// reported together.
pub(crate) fn load_all(files: &[PathBuf]) -> Result<Vec<(PathBuf, Scenario)>, String> {
    load_with_overrides(files, &[])
}

/// [`load_all`], each file with `overrides` applied (in order) before validation.
pub(crate) fn load_with_overrides(
    files: &[PathBuf],
    overrides: &[Override],
) -> Result<Vec<(PathBuf, Scenario)>, String> {
    let mut problems = Vec::new();
    let mut scenarios = Vec::new();
    for file in files {
        let text = match std::fs::read_to_string(file) {
            Ok(text) => text,
            Err(e) => {
                problems.push(format!("{}: cannot read: {e}", file.display()));
                continue;
            }
        };
        let text = match overridden_text(&text, overrides) {
            Ok(text) => text,
            Err(e) => {
                problems.push(format!("{}: {e}", file.display()));
                continue;
            }
        };
        match Scenario::from_json(&text) {
            Ok(scenario) if scenario.needs_program() => {
                let message = scenario.needs_program_message().unwrap_or_default();
                problems.push(format!("{}: {message}", file.display()));
            }
            Ok(scenario) => scenarios.push((file.clone(), scenario)),
            Err(errors) => {
                problems.extend(errors.iter().map(|e| describe_error(file, e, overrides)));
            }
        }
    }
    for (i, (file, scenario)) in scenarios.iter().enumerate() {
        if let Some((other, _)) = scenarios[..i].iter().find(|(_, s)| s.name() == scenario.name()) {
            problems.push(format!(
                "{}: name: {:?} is also the name of {}; runs write to folders named after them, so names must differ",
                file.display(),
                scenario.name(),
                other.display()
            ));
        }
    }
    if problems.is_empty() {
        Ok(scenarios)
    } else {
        Err(format!("refused, nothing was run:\n  {}", problems.join("\n  ")))
    }
}

pub(crate) fn run(
    files: Vec<PathBuf>,
    out: Option<PathBuf>,
    outputs: Outputs,
    overrides: &[Override],
) -> Result<(), String> {
    let root = workspace_root();
    let files = if files.is_empty() {
        DEFAULT_FIXTURES.iter().map(|f| root.join(f)).collect()
    } else {
        files
    };
    let out = out.unwrap_or_else(|| root.join("target").join("scenarios"));
    let scenarios = load_with_overrides(&files, overrides)?;
    // Before anything runs: a file in the way, or a folder that cannot be written.
    let folder = OutputFolder::prepare(&out).map_err(|e| format!("--out {e}; nothing was run"))?;
    let result = run_all(scenarios, &out, outputs);
    folder.remove_if_unused();
    result
}

fn run_all(
    scenarios: Vec<(PathBuf, Scenario)>,
    out: &Path,
    outputs: Outputs,
) -> Result<(), String> {
    let mut finished: Vec<RunRecord> = Vec::new();
    let mut failures = Vec::new();
    let policy = BarPolicy::for_stdout();
    for (file, scenario) in scenarios {
        match run_with_bar(&scenario, policy) {
            Ok(output) => {
                let (folder, files) = write_outputs(out, &scenario, &output, outputs.plots)?;
                println!("wrote {}", folder.display());
                let tether_shapes = plots::tether_shapes_in(&files)?;
                let replay = if outputs.report {
                    let csv = files.iter().find(|(name, _)| name == "trajectory.csv");
                    let text =
                        csv.and_then(|(_, bytes)| std::str::from_utf8(bytes).ok()).unwrap_or("");
                    Some(
                        plots::replay_of(&scenario, text, tether_shapes.as_deref())?
                            .with_run_peak_tension(output.summary.max_tension),
                    )
                } else {
                    None
                };
                let column_figures = if outputs.report {
                    let csv = files.iter().find(|(name, _)| name == "trajectory.csv");
                    let text =
                        csv.and_then(|(_, bytes)| std::str::from_utf8(bytes).ok()).unwrap_or("");
                    plots::column_figures_of(&scenario, text)?
                } else {
                    Vec::new()
                };
                finished.push(RunRecord {
                    scenario,
                    samples: output.samples,
                    summary: output.summary,
                    tether_shapes,
                    replay,
                    column_figures,
                });
            }
            Err(e) => failures.push(format!("{}: {e}", file.display())),
        }
    }
    if outputs.plots
        && let Some(path) = plots::write_comparison(out, &finished)?
    {
        println!("wrote {}", path.display());
    }
    if outputs.report && !finished.is_empty() {
        println!("wrote {}", plots::write_report(out, &finished)?.display());
    }
    let summaries: Vec<Summary> = finished.into_iter().map(|r| r.summary).collect();
    println!();
    print!("{}", summary_table(&summaries));
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("runs failed (no output written for them):\n  {}", failures.join("\n  ")))
    }
}

/// Writes a run's folder; returns it and the files written. Plots are made from the same
/// samples after the CSV and JSON texts are complete, so they cannot change them.
fn write_outputs(
    out: &Path,
    scenario: &Scenario,
    output: &RunOutput,
    with_plots: bool,
) -> Result<(PathBuf, Vec<RunFile>), String> {
    let mut csv = Vec::with_capacity(output.samples.len() * 256);
    write_trajectory_csv(&output.samples, &output.extra_columns, &mut csv)
        .map_err(|e| e.to_string())?;
    let summary = tmav_scenario::summary_to_json(&output.summary);
    let mut spec = serde_json::to_string_pretty(&scenario.spec).map_err(|e| e.to_string())?;
    spec.push('\n');
    let mut files: Vec<RunFile> = vec![
        ("trajectory.csv".to_owned(), csv),
        ("summary.json".to_owned(), summary.into_bytes()),
        ("scenario.json".to_owned(), spec.into_bytes()),
    ];
    if !output.tether.is_empty() {
        // A lumped-mass tether's shape, one row per node per sample (before the plots, which
        // draw it).
        let mut shape =
            Vec::with_capacity(output.tether.len() * output.tether[0].positions.len() * 64);
        write_tether_csv(&output.tether, &mut shape).map_err(|e| e.to_string())?;
        files.push((plots::TETHER_CSV.to_owned(), shape));
    }
    if with_plots {
        let svgs = plots::plot_files(scenario, &output.samples, &files)?;
        files.extend(svgs);
    }
    let borrowed: Vec<(&str, &[u8])> =
        files.iter().map(|(name, bytes)| (name.as_str(), bytes.as_slice())).collect();
    let folder = write_run_folder(out, scenario.name(), &borrowed)?;
    Ok((folder, files))
}

fn optional(value: Option<f64>, digits: usize) -> String {
    value.map_or_else(|| "-".to_owned(), |v| format!("{v:.digits$}"))
}

/// A row of the table: its label and how to format one run's cell.
type TableRow = (&'static str, fn(&Summary) -> String);

/// The side-by-side table: one column per run.
pub(crate) fn summary_table(summaries: &[Summary]) -> String {
    let rows: [TableRow; 13] = [
        ("RMS error [m]", |s| format!("{:.4}", s.rms_error)),
        ("RMS error after disturbance [m]", |s| optional(s.rms_error_after_disturbance, 4)),
        ("RMS error in hover windows [m]", |s| format!("{:.4}", s.rms_error_hover)),
        ("peak error after disturbance [m]", |s| optional(s.max_error_after_disturbance, 4)),
        ("final error [m]", |s| format!("{:.4}", s.final_error)),
        ("thrust range [N]", |s| format!("{:.2} .. {:.2}", s.min_thrust, s.max_thrust)),
        ("max tilt [deg]", |s| format!("{:.2}", s.max_tilt_deg)),
        ("tension range [N]", |s| format!("{:.2} .. {:.2}", s.min_tension, s.max_tension)),
        ("tension range after taut [N]", |s| {
            s.min_tension_after_taut
                .map_or_else(|| "-".to_owned(), |min| format!("{min:.2} .. {:.2}", s.max_tension))
        }),
        ("slack time [s]", |s| format!("{:.3}", s.slack_time)),
        ("slack time after taut [s]", |s| format!("{:.3}", s.slack_time_after_taut)),
        ("steps", |s| s.steps.to_string()),
        ("wall time [ms]", |s| format!("{:.2}", s.wall_time_s * 1e3)),
    ];
    let label_width = rows.iter().map(|(label, _)| label.len()).max().unwrap_or(0);
    let cells: Vec<Vec<String>> =
        summaries.iter().map(|s| rows.iter().map(|(_, cell)| cell(s)).collect()).collect();
    let widths: Vec<usize> = summaries
        .iter()
        .zip(&cells)
        .map(|(s, column)| column.iter().map(String::len).chain([s.name.len()]).max().unwrap_or(0))
        .collect();
    let mut table = format!("{:label_width$}", "");
    for (s, width) in summaries.iter().zip(&widths) {
        table.push_str(&format!("  {:>width$}", s.name));
    }
    table.push('\n');
    for (row, (label, _)) in rows.iter().enumerate() {
        table.push_str(&format!("{label:label_width$}"));
        for (column, width) in cells.iter().zip(&widths) {
            table.push_str(&format!("  {:>width$}", column[row]));
        }
        table.push('\n');
    }
    table
}

pub(crate) fn design_gains(overshoot: f64, peak_time: f64) -> Result<(), String> {
    let design =
        tmav_control::design_second_order(overshoot, peak_time).map_err(|e| e.to_string())?;
    let json = serde_json::json!({
        "overshoot": design.overshoot,
        "peak_time": design.peak_time,
        "zeta": design.damping_ratio,
        "wn": design.natural_frequency,
        "kp": design.stiffness_gain,
        "kd": design.damping_gain,
    });
    println!("{}", serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?);
    Ok(())
}
