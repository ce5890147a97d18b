//! run-scenario's plots, --no-plots and --report; the report and bode subcommands.

use std::path::Path;

use crate::short_runs::{arg, read, short_fixture, xtask_ok};
use crate::temp_folder::TempFolder;
use crate::xtask;

const RUN_FILES: [&str; 3] = ["trajectory.csv", "summary.json", "scenario.json"];

/// The SVG files of a folder, by name.
pub(crate) fn svgs_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".svg"))
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

fn assert_valid_svg(path: &Path) {
    let text = String::from_utf8(read(path)).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let document =
        roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(document.root_element().tag_name().name(), "svg", "{}", path.display());
}

/// Two short runs (one tethered, one free) in `scratch`/`out`.
fn two_runs(scratch: &TempFolder, out: &str, extra: &[&str]) -> std::path::PathBuf {
    let tethered = short_fixture(scratch.path(), "paper-tethered", "tethered-short", 16.0);
    let free = short_fixture(scratch.path(), "paper-free", "free-short", 16.0);
    let out = scratch.path().join(out);
    let mut args = vec!["run-scenario", arg(&tethered), arg(&free), "--out", arg(&out)];
    args.extend_from_slice(extra);
    xtask_ok(&args);
    out
}

#[test]
fn every_run_folder_gets_its_plots_and_the_output_folder_the_comparison() {
    let scratch = TempFolder::new("plots");
    let out = two_runs(&scratch, "out", &[]);
    assert_eq!(
        svgs_in(&out.join("tethered-short")),
        ["actuators.svg", "path.svg", "position.svg", "tether.svg"]
    );
    assert_eq!(svgs_in(&out.join("free-short")), ["actuators.svg", "path.svg", "position.svg"]);
    assert_eq!(svgs_in(&out), ["error-rms.svg"]);
    for folder in ["tethered-short", "free-short"] {
        for svg in svgs_in(&out.join(folder)) {
            assert_valid_svg(&out.join(folder).join(svg));
        }
    }
    assert_valid_svg(&out.join("error-rms.svg"));
    let comparison = String::from_utf8(read(&out.join("error-rms.svg"))).unwrap_or_default();
    assert!(comparison.contains("tethered-short") && comparison.contains("free-short"));
    assert!(!out.join("report.html").exists(), "no report unless asked");
}

#[test]
fn a_single_run_gets_no_comparison() {
    let scratch = TempFolder::new("single");
    let fixture = short_fixture(scratch.path(), "tension-step", "alone", 1.0);
    let out = scratch.path().join("out");
    xtask_ok(&["run-scenario", arg(&fixture), "--out", arg(&out)]);
    assert!(!out.join("error-rms.svg").exists());
    assert_eq!(svgs_in(&out.join("alone")).len(), 4);
}

/// Plotting never changes the numbers: with plots on and off, trajectory.csv and
/// scenario.json are byte-identical, and summary.json is too once its `wall_time_s` (the
/// clock time of the simulation, the one field that differs between identical runs) is
/// removed from both.
#[test]
fn csv_and_json_are_byte_identical_with_plots_on_or_off() {
    let scratch = TempFolder::new("identical");
    let on = two_runs(&scratch, "on", &[]);
    let off = two_runs(&scratch, "off", &["--no-plots"]);
    assert!(
        svgs_in(&off).is_empty() && svgs_in(&off.join("tethered-short")).is_empty(),
        "--no-plots writes no SVG"
    );
    for folder in ["tethered-short", "free-short"] {
        for file in RUN_FILES {
            let (a, b) = (read(&on.join(folder).join(file)), read(&off.join(folder).join(file)));
            if file == "summary.json" {
                let strip = |bytes: &[u8]| {
                    let text = String::from_utf8_lossy(bytes).into_owned();
                    let kept: Vec<&str> = text
                        .lines()
                        .filter(|l| !l.trim_start().starts_with("\"wall_time_s\""))
                        .collect();
                    assert_eq!(
                        kept.len() + 1,
                        text.lines().count(),
                        "{folder}/{file}: one wall_time_s line"
                    );
                    kept.join("\n")
                };
                assert_eq!(strip(&a), strip(&b), "{folder}/{file}");
            } else {
                assert!(a == b, "{folder}/{file} differs with plots on and off");
            }
        }
    }
}

#[test]
fn report_flag_and_subcommand_write_the_same_page() {
    let scratch = TempFolder::new("report");
    let out = two_runs(&scratch, "out", &["--report"]);
    let from_run = String::from_utf8(read(&out.join("report.html"))).unwrap_or_default();
    assert_eq!(from_run.matches("<figure class=\"plot\"").count(), 4 + 3 + 1);
    // The subcommand reads the folders back (by name: free-short before tethered-short).
    std::fs::remove_file(out.join("report.html")).unwrap_or_else(|e| panic!("{e}"));
    let stdout = xtask_ok(&["report", arg(&out)]);
    assert!(stdout.contains("report.html (2 runs)"), "{stdout}");
    let from_folder = String::from_utf8(read(&out.join("report.html"))).unwrap_or_default();
    assert_eq!(from_folder.matches("<figure class=\"plot\"").count(), 8);
    let position =
        |html: &str, name: &str| html.find(&format!("id=\"run-{name}\"")).unwrap_or(usize::MAX);
    assert!(position(&from_folder, "free-short") < position(&from_folder, "tethered-short"));
    assert!(
        position(&from_run, "tethered-short") < position(&from_run, "free-short"),
        "run order kept"
    );
}

/// A run folder holding a lumped-mass tether's `tether.csv` gets its shape plot in the report.
#[test]
fn report_draws_the_tether_shape_when_a_run_folder_has_a_tether_csv() {
    let scratch = TempFolder::new("shape-report");
    let out = two_runs(&scratch, "out", &["--no-plots"]);
    let rows = "t,node,x,y,z,segment_tension\n0,0,0,0,0,5\n0,1,2,2,4,5\n0,2,4.24,4.24,8,\n";
    std::fs::write(out.join("tethered-short").join("tether.csv"), rows)
        .unwrap_or_else(|e| panic!("{e}"));
    xtask_ok(&["report", arg(&out)]);
    let html = String::from_utf8(read(&out.join("report.html"))).unwrap_or_default();
    assert!(html.contains("id=\"plot-tethered-short-tether-shape\""));
    assert!(!html.contains("id=\"plot-free-short-tether-shape\""));
}

/// `replay DIR` writes the replay page alone: of a run folder, or of every run folder in
/// a folder; a folder without runs is refused.
#[test]
fn replay_writes_the_replay_page_of_one_run_or_of_every_run() {
    let scratch = TempFolder::new("replay");
    let out = two_runs(&scratch, "out", &["--no-plots"]);
    let stdout = xtask_ok(&["replay", arg(&out)]);
    assert!(stdout.contains("replay.html (2 runs,"), "{stdout}");
    let html = String::from_utf8(read(&out.join("replay.html"))).unwrap_or_default();
    assert_eq!(html.matches("<canvas class=\"replay-canvas\"").count(), 2);
    assert!(!html.contains("<figure"), "the replays alone, no plot");
    let one = out.join("tethered-short");
    let stdout = xtask_ok(&["replay", arg(&one)]);
    assert!(stdout.contains("replay.html (1 run,"), "{stdout}");
    let html = String::from_utf8(read(&one.join("replay.html"))).unwrap_or_default();
    assert!(html.contains("id=\"replay-tethered-short\"") && !html.contains("replay-free-short"));
    let empty = scratch.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap_or_else(|e| panic!("{e}"));
    let output = xtask(&["replay", arg(&empty)]);
    assert!(
        !output.status.success()
            && String::from_utf8_lossy(&output.stderr).contains("no run folder")
    );
    assert!(!empty.join("replay.html").exists());
}

#[test]
fn report_of_a_folder_without_runs_is_refused() {
    let scratch = TempFolder::new("empty-report");
    let output = xtask(&["report", arg(scratch.path())]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success() && stderr.contains("no run folder"), "{stderr}");
    assert!(!scratch.path().join("report.html").exists());
}

#[test]
fn report_names_the_file_of_a_broken_run_folder_and_writes_nothing() {
    let scratch = TempFolder::new("broken-report");
    let out = two_runs(&scratch, "out", &["--no-plots"]);
    let csv = out.join("free-short").join("trajectory.csv");
    let text = String::from_utf8(read(&csv)).unwrap_or_default();
    std::fs::write(&csv, text.replacen("\n0,", "\nzero,", 1)).unwrap_or_else(|e| panic!("{e}"));
    let output = xtask(&["report", arg(&out)]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "{stderr}");
    assert!(stderr.contains("trajectory.csv: line 2: column t: expected a number"), "{stderr}");
    assert!(!out.join("report.html").exists());
}

/// With stdout not a terminal (captured here) nothing but the lines of text is printed:
/// no carriage return or escape sequence of a progress bar.
#[test]
fn no_progress_bar_when_stdout_is_not_a_terminal() {
    let scratch = TempFolder::new("quiet");
    let fixture = short_fixture(scratch.path(), "paper-tethered", "quiet", 70.0);
    let output = xtask(&[
        "run-scenario",
        arg(&fixture),
        "--no-plots",
        "--out",
        arg(&scratch.path().join("out")),
    ]);
    assert!(output.status.success());
    for stream in [&output.stdout, &output.stderr] {
        assert!(
            !stream.iter().any(|&b| b == b'\r' || b == 0x1b),
            "{}",
            String::from_utf8_lossy(stream)
        );
    }
}

#[test]
fn bode_writes_svg_csv_and_json_and_prints_poles_and_zeros() {
    let scratch = TempFolder::new("bode");
    let out = scratch.path().join("bode");
    let stdout = xtask_ok(&["bode", "--out", arg(&out)]);
    assert!(stdout.contains("zeros [-2.0208] rad/s, poles [0.0000, -7.6771] rad/s"), "{stdout}");
    assert!(stdout.contains("poles [-1.7752, -48.5490] rad/s"), "{stdout}");
    assert_valid_svg(&out.join("bode.svg"));
    let csv = String::from_utf8(read(&out.join("bode.csv"))).unwrap_or_default();
    assert_eq!(csv.lines().count(), 1 + 4 * 50 + 1);
    let json: serde_json::Value =
        serde_json::from_slice(&read(&out.join("bode.json"))).unwrap_or_default();
    let poles = json["closed_loop"]["poles"]
        .as_array()
        .map(|p| p.iter().filter_map(serde_json::Value::as_f64).collect::<Vec<_>>());
    let (ka, kb, da, kp) = (
        json["ka"].as_f64().unwrap_or(0.0),
        json["kb"].as_f64().unwrap_or(0.0),
        json["da"].as_f64().unwrap_or(0.0),
        0.01,
    );
    let poles = poles.unwrap_or_default();
    assert_eq!(poles.len(), 2);
    // The written poles solve da s^2 + (ka + kb + kp da kb) s + kp ka kb = 0, to 1e-9 of
    // the size of its terms (f64 round-off of a quadratic with well-separated roots).
    for s in poles {
        let terms = [da * s * s, (ka + kb + kp * da * kb) * s, kp * ka * kb];
        let size: f64 = terms.iter().map(|t| t.abs()).sum();
        let residual: f64 = terms.iter().sum();
        assert!(residual.abs() < 1e-9 * size, "pole {s}: residual {residual} of {size}");
    }
}

#[test]
fn bode_of_a_free_flight_is_refused_naming_the_tether() {
    let free = crate::fixture("paper-free");
    let output = xtask(&["bode", arg(&free), "--out", "/nonexistent/never"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        !output.status.success()
            && stderr.contains("paper-free.json: tether: the scenario has no tether"),
        "{stderr}"
    );
}

#[test]
fn new_flags_are_parsed_and_unknown_ones_refused() {
    for (args, expected) in [
        (&["report"][..], "report needs the folder"),
        (&["report", "a", "b"][..], "report takes one folder"),
        (&["replay"][..], "replay needs a run folder"),
        (&["replay", "a", "b"][..], "replay takes one folder"),
        (&["bode", "a.json", "b.json"][..], "bode takes one scenario file"),
        (&["bode", "--nope"][..], "bode: unknown flag --nope"),
        (&["run-scenario", "--plots"][..], "run-scenario: unknown flag --plots"),
    ] {
        let output = xtask(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.code() == Some(2) && stderr.contains(expected), "{args:?}: {stderr}");
    }
}

/// `envelope` writes the study's folder whole: every grid point in `envelope.csv`, one
/// summary row and one map per wind speed, and `envelope.json` whose counts are the CSV's.
#[test]
fn envelope_writes_its_csv_json_and_one_map_per_wind_speed() {
    let scratch = TempFolder::new("envelope");
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fixtures/envelopes/envelope-lumped-48v.json");
    let stdout = xtask_ok(&["envelope", arg(&file), "--out", arg(scratch.path())]);
    assert!(
        stdout.contains("wind 0 m/s: 93 of 330 points feasible, highest 13 m (0 m out)"),
        "{stdout}"
    );
    let folder = scratch.path().join("envelope-lumped-48v");
    let csv = String::from_utf8(read(&folder.join("envelope.csv"))).unwrap_or_default();
    assert_eq!(csv.lines().count(), 1 + 11 * 30 * 3);
    let feasible = csv.lines().skip(1).filter(|l| l.split(',').nth(4) == Some("1")).count();
    let summary = String::from_utf8(read(&folder.join("summary.csv"))).unwrap_or_default();
    assert_eq!(summary.lines().count(), 1 + 3);
    let json: serde_json::Value =
        serde_json::from_slice(&read(&folder.join("envelope.json"))).unwrap_or_default();
    assert_eq!(json["points"].as_u64(), Some(990));
    assert_eq!(json["feasible"].as_u64(), Some(feasible as u64), "{json}");
    for k in 0..3 {
        assert_valid_svg(&folder.join(format!("envelope-{k}.svg")));
    }
}

/// A scenario without an envelope grid is refused naming the section, and nothing is written.
#[test]
fn envelope_of_a_file_without_a_grid_is_refused_and_writes_nothing() {
    let scratch = TempFolder::new("no-envelope");
    let output = xtask(&[
        "envelope",
        arg(&crate::fixture("tethered-aware-lumped")),
        "--out",
        arg(scratch.path()),
    ]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        !output.status.success()
            && stderr.contains("tethered-aware-lumped.json: envelope: must be a grid"),
        "{stderr}"
    );
    assert!(!scratch.path().join("tethered-aware-lumped").exists());
}
