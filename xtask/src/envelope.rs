//! `cargo xtask envelope FILE [--out DIR]`: the steady states of a scenario's vehicle on its
//! lumped tether over the grid of its `envelope` section (issue 16, docs/power.md), written
//! to `DIR/<name>/` whole or not at all: `envelope.csv` (every point), `summary.csv` and
//! `envelope.json` (per wind speed), and `envelope-<k>.svg` (the map at the k-th wind speed).

use std::path::{Path, PathBuf};

use tmav_scenario::tmav_envelope::{
    Envelope, EnvelopePoint, WindSummary, summarize, write_points_csv, write_summary_csv,
};

use crate::output::{OutputFolder, write_run_folder};
use crate::run_scenario::{load_all, workspace_root};

pub(crate) fn run(file: PathBuf, out: Option<PathBuf>) -> Result<(), String> {
    let (_, scenario) = load_all(std::slice::from_ref(&file))?.remove(0);
    let envelope = scenario.envelope().map_err(|errors| {
        let lines: Vec<String> =
            errors.iter().map(|e| format!("{}: {e}", file.display())).collect();
        lines.join("\n")
    })?;
    let dir = out.unwrap_or_else(|| workspace_root().join("target").join("envelope"));
    // Before the grid is computed: a file in the way, or a folder that cannot be written.
    let folder =
        OutputFolder::prepare(&dir).map_err(|e| format!("--out {e}; nothing was computed"))?;
    let result = compute_and_write(&envelope, scenario.name(), &dir);
    folder.remove_if_unused();
    result
}

/// Computes the grid and writes `dir/<name>/` whole.
fn compute_and_write(envelope: &Envelope, name: &str, dir: &Path) -> Result<(), String> {
    let points = envelope.compute();
    let summaries = summarize(&points);
    let mut points_csv = Vec::new();
    write_points_csv(&points, &mut points_csv).map_err(|e| e.to_string())?;
    let mut summary_csv = Vec::new();
    write_summary_csv(&summaries, &mut summary_csv).map_err(|e| e.to_string())?;
    let json = summary_json(name, &points, &summaries)?;
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("envelope.csv".to_owned(), points_csv),
        ("summary.csv".to_owned(), summary_csv),
        ("envelope.json".to_owned(), json.into_bytes()),
    ];
    for (k, summary) in summaries.iter().enumerate() {
        let figure = tmav_plot::envelope_map_figure(name, k, summary.wind_speed, &points)
            .map_err(|e| format!("envelope-{k}.svg: {e}"))?;
        files.push((figure.file_name, figure.svg.into_bytes()));
    }
    let borrowed: Vec<(&str, &[u8])> =
        files.iter().map(|(name, bytes)| (name.as_str(), bytes.as_slice())).collect();
    let folder = write_run_folder(dir, name, &borrowed)?;
    for s in &summaries {
        let highest = s.max_height.map_or("none".to_owned(), |(h, d)| format!("{h} m ({d} m out)"));
        println!(
            "{}: wind {} m/s: {} of {} feasible, highest {highest}",
            name,
            s.wind_speed,
            s.feasible,
            crate::count::count(s.points, "point")
        );
    }
    println!("wrote {}", folder.display());
    Ok(())
}

/// `envelope.json`: the grid's size and, per wind speed, the summary (the highest and
/// farthest feasible points, how many points each limit binds, the largest demand and the
/// lowest vehicle voltage where power is modelled).
fn summary_json(
    name: &str,
    points: &[EnvelopePoint],
    summaries: &[WindSummary],
) -> Result<String, String> {
    let per_wind: Vec<serde_json::Value> = summaries
        .iter()
        .map(|s| {
            let at = |d: f64, h: f64| serde_json::json!({"horizontal_distance": d, "height": h});
            let binding: serde_json::Map<String, serde_json::Value> = s
                .binding_counts
                .iter()
                .map(|(limit, count)| (limit.name().to_owned(), serde_json::json!(count)))
                .collect();
            serde_json::json!({
                "wind_speed": s.wind_speed,
                "points": s.points,
                "feasible": s.feasible,
                "highest_feasible": s.max_height.map(|(h, d)| at(d, h)),
                "farthest_feasible": s.max_distance.map(|(d, h)| at(d, h)),
                "infeasible_by_binding_limit": binding,
                "max_power": s.max_power,
                "min_vehicle_voltage": s.min_vehicle_voltage,
            })
        })
        .collect();
    let json = serde_json::json!({
        "scenario": name,
        "points": points.len(),
        "feasible": points.iter().filter(|p| p.feasible).count(),
        "wind_speeds": per_wind,
        "units": "m, m/s, W, V",
    });
    let mut text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}
