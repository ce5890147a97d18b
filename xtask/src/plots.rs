//! Plot files of runs, the E_RMS comparison and the report page: turning results into SVG
//! and HTML files (the drawing itself is tmav-plot's).

use std::path::{Path, PathBuf};

use tmav_plot::{Figure, Replay, ReplayScene, ReportRun, TetherSnapshot};
use tmav_scenario::{Sample, Scenario, Summary};

use crate::output::write_file;

/// Name of the lumped-mass tether's node file in a run folder (columns
/// `t,node,x,y,z,segment_tension`); when a run writes it, its shape is plotted too.
pub(crate) const TETHER_CSV: &str = "tether.csv";
/// Name of the comparison plot of several runs, in the output folder.
pub(crate) const COMPARISON_SVG: &str = "error-rms.svg";
/// Name of the report page, in the output folder.
pub(crate) const REPORT_HTML: &str = "report.html";
/// Name of the page of replays alone, in the folder given to `replay`.
pub(crate) const REPLAY_HTML: &str = "replay.html";
/// The files every run folder holds.
const RUN_FILES: [&str; 3] = ["trajectory.csv", "summary.json", "scenario.json"];
/// A file of a run folder: its name and its bytes.
pub(crate) type RunFile = (String, Vec<u8>);

/// How many instants the tether shape plot shows.
const SHAPE_INSTANTS: usize = 5;

/// What a report or a comparison needs of one run.
pub(crate) struct RunRecord {
    pub(crate) scenario: Scenario,
    pub(crate) samples: Vec<Sample>,
    pub(crate) summary: Summary,
    /// The lumped-mass tether's snapshots, when the run wrote a `tether.csv`.
    pub(crate) tether_shapes: Option<Vec<TetherSnapshot>>,
    /// Its 3-D replay, when a page will show it.
    pub(crate) replay: Option<Replay>,
    /// The plots drawn from its `trajectory.csv`'s extra columns: `rotors.svg` for a
    /// vehicle with rotors, `power.svg` for a run with power.
    pub(crate) column_figures: Vec<Figure>,
}

/// The plots of a run drawn from the text of its `trajectory.csv`'s extra columns:
/// `rotors.svg` (with rotors) and `power.svg` (with power), in that order.
pub(crate) fn column_figures_of(
    scenario: &Scenario,
    trajectory_csv: &str,
) -> Result<Vec<Figure>, String> {
    let mut figures = Vec::new();
    if scenario.config.plant.rotors.is_some() {
        figures.extend(
            tmav_plot::rotor_figure(scenario, trajectory_csv)
                .map_err(|e| format!("{}: rotors.svg: {e}", scenario.name()))?,
        );
    }
    if scenario.config.plant.power.is_some() {
        figures.extend(
            tmav_plot::power_figure(scenario, trajectory_csv)
                .map_err(|e| format!("{}: power.svg: {e}", scenario.name()))?,
        );
    }
    Ok(figures)
}

/// The replay of a run from the text of its `trajectory.csv` (read by column name, so it
/// draws whatever columns the file has) and its tether snapshots; the anchor, waypoints and
/// set point come from its scenario.
pub(crate) fn replay_of(
    scenario: &Scenario,
    trajectory_csv: &str,
    tether_shapes: Option<&[TetherSnapshot]>,
) -> Result<Replay, String> {
    tmav_plot::replay(scenario.name(), &ReplayScene::of(scenario), trajectory_csv, tether_shapes)
        .map_err(|e| format!("{}: trajectory.csv: {e}", scenario.name()))
}

/// The tether's snapshots from a run's files, if one of them is a `tether.csv`.
pub(crate) fn tether_shapes_in(files: &[RunFile]) -> Result<Option<Vec<TetherSnapshot>>, String> {
    let Some((_, bytes)) = files.iter().find(|(name, _)| name == TETHER_CSV) else {
        return Ok(None);
    };
    let text = std::str::from_utf8(bytes).map_err(|e| format!("{TETHER_CSV}: not UTF-8: {e}"))?;
    tmav_plot::parse_tether_csv(text).map(Some).map_err(|e| format!("{TETHER_CSV}: {e}"))
}

/// Every plot of one run: tmav-plot's run figures, plus the tether's shape when there are
/// snapshots of it.
pub(crate) fn figures_of(
    scenario: &Scenario,
    samples: &[Sample],
    tether_shapes: Option<&[TetherSnapshot]>,
) -> Result<Vec<Figure>, String> {
    let mut figures = tmav_plot::run_figures(scenario, samples)
        .map_err(|e| format!("{}: {e}", scenario.name()))?;
    if let Some(snapshots) = tether_shapes.filter(|s| !s.is_empty()) {
        let anchor = scenario
            .config
            .plant
            .tether
            .map_or_else(|| snapshots[0].nodes.first().copied().unwrap_or_default(), |t| t.anchor);
        figures.push(
            tmav_plot::tether_shape_figure(scenario.name(), snapshots, anchor, SHAPE_INSTANTS)
                .map_err(|e| format!("{}: {e}", scenario.name()))?,
        );
    }
    Ok(figures)
}

/// The plot files to add to a run folder whose other files are `files`: the run figures,
/// and `tether-shape.svg` when `files` holds a `tether.csv` (the lumped-mass tether's).
pub(crate) fn plot_files(
    scenario: &Scenario,
    samples: &[Sample],
    files: &[RunFile],
) -> Result<Vec<RunFile>, String> {
    let shapes = tether_shapes_in(files)?;
    let csv = files.iter().find(|(name, _)| name == "trajectory.csv");
    let text = csv.and_then(|(_, bytes)| std::str::from_utf8(bytes).ok()).unwrap_or("");
    let column_figures = column_figures_of(scenario, text)?;
    Ok(figures_of(scenario, samples, shapes.as_deref())?
        .into_iter()
        .chain(column_figures)
        .map(|f| (f.file_name, f.svg.into_bytes()))
        .collect())
}

fn comparison(runs: &[RunRecord]) -> Result<Option<Figure>, String> {
    if runs.len() < 2 {
        return Ok(None);
    }
    let pairs: Vec<(&Scenario, &[Sample])> =
        runs.iter().map(|r| (&r.scenario, r.samples.as_slice())).collect();
    tmav_plot::error_rms_figure(&pairs).map(Some).map_err(|e| format!("{COMPARISON_SVG}: {e}"))
}

/// Writes `out/error-rms.svg` when there are two runs or more; returns its path if written.
pub(crate) fn write_comparison(out: &Path, runs: &[RunRecord]) -> Result<Option<PathBuf>, String> {
    let Some(figure) = comparison(runs)? else { return Ok(None) };
    let path = out.join(COMPARISON_SVG);
    write_file(&path, figure.svg.as_bytes())?;
    Ok(Some(path))
}

/// Writes `out/report.html` for `runs`, in their order.
pub(crate) fn write_report(out: &Path, runs: &[RunRecord]) -> Result<PathBuf, String> {
    let figures: Vec<Vec<Figure>> = runs
        .iter()
        .map(|r| {
            let mut figures = figures_of(&r.scenario, &r.samples, r.tether_shapes.as_deref())?;
            figures.extend(r.column_figures.iter().cloned());
            Ok::<_, String>(figures)
        })
        .collect::<Result<_, _>>()?;
    let comparison = comparison(runs)?;
    let report_runs: Vec<ReportRun<'_>> = runs
        .iter()
        .zip(&figures)
        .map(|(r, figures)| ReportRun {
            scenario: &r.scenario,
            summary: &r.summary,
            figures,
            replay: r.replay.as_ref(),
        })
        .collect();
    let names: Vec<&str> = runs.iter().map(|r| r.scenario.name()).collect();
    let html = tmav_plot::report_html(
        &format!("tmav report: {}", names.join(", ")),
        &report_runs,
        comparison.as_ref(),
    );
    let path = out.join(REPORT_HTML);
    write_file(&path, html.as_bytes())?;
    Ok(path)
}

fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))
}

/// Reads one run folder written by run-scenario.
pub(crate) fn read_run_folder(folder: &Path) -> Result<RunRecord, String> {
    let spec_path = folder.join("scenario.json");
    let scenario = Scenario::from_json(&read_text(&spec_path)?).map_err(|errors| {
        let lines: Vec<String> =
            errors.iter().map(|e| format!("{}: {e}", spec_path.display())).collect();
        lines.join("\n  ")
    })?;
    let summary_path = folder.join("summary.json");
    let summary = tmav_scenario::summary_from_json(&read_text(&summary_path)?)
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let csv_path = folder.join("trajectory.csv");
    let csv_text = read_text(&csv_path)?;
    let samples = tmav_scenario::read_trajectory_csv(&csv_text)
        .map_err(|e| format!("{}: {e}", csv_path.display()))?;
    let tether_path = folder.join(TETHER_CSV);
    let tether_shapes = if tether_path.exists() {
        Some(
            tmav_plot::parse_tether_csv(&read_text(&tether_path)?)
                .map_err(|e| format!("{}: {e}", tether_path.display()))?,
        )
    } else {
        None
    };
    let replay = tmav_plot::replay(
        scenario.name(),
        &ReplayScene::of(&scenario),
        &csv_text,
        tether_shapes.as_deref(),
    )
    .map_err(|e| format!("{}: {e}", csv_path.display()))?
    .with_run_peak_tension(summary.max_tension);
    let column_figures = column_figures_of(&scenario, &csv_text)?;
    Ok(RunRecord {
        scenario,
        samples,
        summary,
        tether_shapes,
        replay: Some(replay),
        column_figures,
    })
}

/// Whether `path` is a run folder: not hidden, and holding the files of a run.
fn is_run_folder(path: &Path) -> bool {
    let hidden = path.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.'));
    !hidden && RUN_FILES.iter().all(|f| path.join(f).is_file())
}

/// The run folders in `dir`, by name; refused when there is none.
fn run_folders(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("{}: cannot list: {e}", dir.display()))?;
    let mut folders: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|entry| entry.path())
        .filter(|p| is_run_folder(p))
        .collect();
    folders.sort();
    if folders.is_empty() {
        return Err(format!(
            "{}: no run folder (a subfolder holding trajectory.csv, summary.json and scenario.json); run `cargo xtask run-scenario --out {}` first",
            dir.display(),
            dir.display()
        ));
    }
    Ok(folders)
}

/// Reads every folder, all problems reported together.
fn read_all(folders: &[PathBuf]) -> Result<Vec<RunRecord>, String> {
    let mut runs = Vec::new();
    let mut problems = Vec::new();
    for folder in folders {
        match read_run_folder(folder) {
            Ok(run) => runs.push(run),
            Err(e) => problems.push(e),
        }
    }
    if problems.is_empty() {
        Ok(runs)
    } else {
        Err(format!("refused, nothing written:\n  {}", problems.join("\n  ")))
    }
}

/// `cargo xtask replay DIR`: the replay page alone, `DIR/replay.html`, of the run folder
/// DIR or of every run folder in DIR.
pub(crate) fn replay_from_folder(dir: &Path) -> Result<(), String> {
    let folders = if is_run_folder(dir) { vec![dir.to_path_buf()] } else { run_folders(dir)? };
    let runs = read_all(&folders)?;
    let replays: Vec<Replay> = runs.into_iter().filter_map(|r| r.replay).collect();
    let names: Vec<&str> = replays.iter().map(|r| r.name.as_str()).collect();
    let html = tmav_plot::replay_page(&format!("tmav replay: {}", names.join(", ")), &replays);
    let path = dir.join(REPLAY_HTML);
    write_file(&path, html.as_bytes())?;
    println!(
        "wrote {} ({}, {:.2} MB)",
        path.display(),
        crate::count::count(replays.len(), "run"),
        html.len() as f64 / 1e6
    );
    Ok(())
}

/// `cargo xtask report DIR`: every subfolder of DIR holding the three files of a run, by
/// name, into DIR/report.html; a sweep's folder (see `sweep_plots`) gets the sweep's page.
pub(crate) fn report_from_folder(dir: &Path) -> Result<(), String> {
    if crate::sweep_plots::is_sweep_folder(dir) {
        return crate::sweep_plots::report(dir);
    }
    let runs = read_all(&run_folders(dir)?)?;
    let path = write_report(dir, &runs)?;
    println!("wrote {} ({})", path.display(), crate::count::count(runs.len(), "run"));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tension_step() -> (Scenario, Vec<Sample>) {
        let text = include_str!("../../fixtures/tension-step.json");
        let scenario = Scenario::from_json(text).unwrap_or_else(|e| panic!("{e:?}"));
        let samples = tmav_scenario::run(&scenario).unwrap_or_else(|e| panic!("{e}")).samples;
        (scenario, samples)
    }

    const TETHER_ROWS: &str = "t,node,x,y,z,segment_tension\n0,0,0,0,0,5\n0,1,0.5,0,4,5\n0,2,1,0,8,\n1,0,0,0,0,5\n1,1,0.6,0,3.8,5\n1,2,1.2,0,8,\n";

    /// The hook for the lumped-mass tether: a run whose files include a `tether.csv` gets a
    /// `tether-shape.svg` beside its other plots; one without gets none.
    #[test]
    fn a_tether_csv_among_the_run_files_adds_the_shape_plot() {
        let (scenario, samples) = tension_step();
        let plain = plot_files(&scenario, &samples, &[]).unwrap_or_else(|e| panic!("{e}"));
        let names = |files: &[RunFile]| files.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
        assert!(!names(&plain).contains(&"tether-shape.svg".to_owned()));
        let with_nodes = [(TETHER_CSV.to_owned(), TETHER_ROWS.as_bytes().to_vec())];
        let files = plot_files(&scenario, &samples, &with_nodes).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(names(&files).last().map(String::as_str), Some("tether-shape.svg"));
        assert_eq!(files.len(), plain.len() + 1);
    }

    #[test]
    fn a_bad_tether_csv_is_refused_naming_the_file() {
        let (scenario, samples) = tension_step();
        let bad = [(TETHER_CSV.to_owned(), b"t,node,x\n".to_vec())];
        let error = plot_files(&scenario, &samples, &bad).err().unwrap_or_default();
        assert!(error.starts_with("tether.csv: line 1: the header has no column"), "{error}");
    }
}
