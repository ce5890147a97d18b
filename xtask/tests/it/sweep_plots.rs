//! A sweep's pictures and page: the plots beside `runs.csv` (which they leave byte for
//! byte as it was), the same from merged shards, and `report SWEEP_DIR`.

use crate::plots_and_report::svgs_in;
use crate::short_runs::{arg, read, xtask_ok};
use crate::sweep::write_sweep;
use crate::temp_folder::TempFolder;

/// The sweep of `write_sweep`: a grid axis (the disturbance phase) and a random one (the
/// mass). Plots are written after `summary.json` from the finished files: `runs.csv` and
/// `summary.json` are byte-identical with `--no-plots`; each axis gets its figure and the
/// random axis the histograms; merged shards give the same bytes of every plot.
#[test]
fn sweep_plots_sit_beside_runs_csv_and_change_no_number() {
    let scratch = TempFolder::new("sweep-plots");
    let spec = write_sweep(scratch.path(), 8, 0.5);
    let (with, without) = (scratch.path().join("with"), scratch.path().join("without"));
    let stdout = xtask_ok(&["sweep", arg(&spec), "--out", arg(&with), "--threads", "2"]);
    assert!(stdout.contains("wrote 3 plots beside runs.csv"), "{stdout}");
    xtask_ok(&["sweep", arg(&spec), "--out", arg(&without), "--no-plots"]);
    for file in ["runs.csv", "summary.json", "sweep.json"] {
        assert!(read(&with.join(file)) == read(&without.join(file)), "{file} differs with plots");
    }
    assert!(svgs_in(&without).is_empty());
    let expected =
        ["histograms.svg", "metrics-vs-disturbance-phase_deg.svg", "metrics-vs-vehicle-mass.svg"];
    assert_eq!(svgs_in(&with), expected);
    for name in expected {
        let text = String::from_utf8(read(&with.join(name))).unwrap_or_default();
        let document = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(document.root_element().tag_name().name(), "svg");
        assert!(
            text.contains("rms_error") && text.contains("max_tension"),
            "{name}: metric panels"
        );
    }
    let mut shards = Vec::new();
    for k in 1..=2 {
        let dir = scratch.path().join(format!("shard-{k}"));
        xtask_ok(&["sweep", arg(&spec), "--out", arg(&dir), "--shard", &format!("{k}/2")]);
        assert!(svgs_in(&dir).is_empty(), "an unfinished shard gets no plots");
        shards.push(dir);
    }
    let merged = scratch.path().join("merged");
    xtask_ok(&["merge", arg(&shards[0]), arg(&shards[1]), "--out", arg(&merged)]);
    for name in expected {
        assert!(read(&with.join(name)) == read(&merged.join(name)), "{name}: merged differs");
    }
}

/// `report SWEEP_DIR` recognises a sweep folder and writes its page: the sweep file, the
/// aggregates (whole sweep and each group, metrics in `runs.csv` order), every plot and the
/// replay of the saved run.
#[test]
fn report_of_a_sweep_folder_has_the_sweep_file_aggregates_plots_and_saved_runs() {
    let scratch = TempFolder::new("sweep-report");
    let spec = write_sweep(scratch.path(), 6, 0.5);
    let out = scratch.path().join("out");
    xtask_ok(&["sweep", arg(&spec), "--out", arg(&out), "--no-plots"]);
    let stdout = xtask_ok(&["report", arg(&out)]);
    assert!(stdout.contains("sweep e2e: 3 plots, 1 saved run,"), "{stdout}");
    let html = String::from_utf8(read(&out.join("report.html"))).unwrap_or_default();
    assert!(
        html.contains("<pre class=\"sweep-file\">") && html.contains("&quot;vehicle.mass&quot;")
    );
    // Three groups of the phase plus the whole sweep.
    assert_eq!(
        html.matches("<h3>").count(),
        4 + 1,
        "four aggregate tables and the saved run's replay"
    );
    assert!(html.contains("<h3>all runs (6 runs, 6 ok, 0 diverged)</h3>"), "{html}");
    assert!(html.contains("<thead><tr><th>metric</th><th>count</th><th>mean</th><th>std</th><th>min</th><th>p50</th><th>max</th></tr></thead>"));
    // Metric names with the run report's units; numbers kept on one line.
    let rms = html.find("<tr><td>rms_error [m]</td>").unwrap_or(usize::MAX);
    let tension = html.find("<tr><td>max_tension [N]</td>").unwrap_or(0);
    assert!(rms < tension, "metrics in runs.csv order");
    assert!(html.contains("<tr><td>max_tilt_deg [deg]</td>"), "{html}");
    assert!(html.contains("td + td { white-space: nowrap; }"));
    for id in
        ["plot-histograms", "plot-metrics-vs-disturbance-phase_deg", "plot-metrics-vs-vehicle-mass"]
    {
        assert!(html.contains(&format!("id=\"{id}\"")), "{id}");
    }
    assert!(html.contains("<section class=\"replay\" id=\"replay-run-1\">"));
    assert!(!out.join("metrics-vs-vehicle-mass.svg").exists(), "the report writes no plot file");
}
