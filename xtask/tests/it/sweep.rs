//! `cargo xtask sweep` and `merge` end to end: the folder, refusing to overwrite, resuming
//! after a real kill, shards and their merge, refusals that write nothing, Slurm scripts.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use crate::temp_folder::TempFolder;
use crate::{fixture, stderr, stdout, xtask};

/// Writes a sweep of `runs` runs (phases over a full turn) of the paper's tethered flight cut
/// to `duration` s, and its base scenario, into `dir`; returns the sweep file.
pub(crate) fn write_sweep(dir: &Path, runs: usize, duration: f64) -> PathBuf {
    let mut base: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(fixture("paper-tethered")).expect("fixture"))
            .expect("fixture is JSON");
    base["simulation"]["duration"] = serde_json::json!(duration);
    base["disturbance"]["start_time"] = serde_json::json!(duration / 4.0);
    fs::write(dir.join("base.json"), base.to_string()).expect("base written");
    let spec = serde_json::json!({
        "name": "e2e",
        "description": "end-to-end test",
        "base_scenario": "base.json",
        "seed": 3,
        "axes": [
            {"kind": "range", "path": "disturbance.phase_deg", "start": 0.0, "end": 350.0, "count": runs / 2},
            {"kind": "uniform", "path": "vehicle.mass", "low": 2.0, "high": 2.2}
        ],
        "repeats": 2,
        "save_trajectories": [1],
        "summary": {"percentiles": [50], "group_by": ["disturbance.phase_deg"]}
    });
    let path = dir.join("sweep.json");
    fs::write(&path, spec.to_string()).expect("sweep written");
    path
}

fn run_ok(args: &[&str]) {
    let output = xtask(args);
    assert!(
        output.status.success(),
        "xtask {args:?} failed:\n{}{}",
        stdout(&output),
        stderr(&output)
    );
}

fn run_refused(args: &[&str]) -> String {
    let output = xtask(args);
    assert!(!output.status.success(), "xtask {args:?} should have failed");
    stderr(&output)
}

fn text(path: &Path) -> &'static str {
    String::leak(fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())))
}

fn s(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}

/// The three files of a whole sweep, byte for byte.
fn assert_same_sweep(a: &Path, b: &Path) {
    for file in ["runs.csv", "summary.json", "sweep.json", "trajectories/run-1.csv"] {
        assert_eq!(text(&a.join(file)), text(&b.join(file)), "{file} differs");
    }
}

#[test]
fn a_sweep_writes_its_folder_and_refuses_to_overwrite_it() {
    let scratch = TempFolder::new("folder");
    let spec = write_sweep(scratch.path(), 6, 0.5);
    let out = scratch.path().join("out");
    run_ok(&["sweep", s(&spec), "--out", s(&out), "--threads", "2"]);
    let runs = text(&out.join("runs.csv"));
    assert_eq!(runs.lines().count(), 1 + 6);
    assert!(runs.starts_with("index,repeat,disturbance.phase_deg,vehicle.mass,status,rms_error,"));
    let summary: serde_json::Value =
        serde_json::from_str(text(&out.join("summary.json"))).expect("JSON");
    assert_eq!(
        (summary["runs"].clone(), summary["groups"].as_array().map(Vec::len)),
        (serde_json::json!(6), Some(3))
    );
    // The saved trajectory: 0.5 s sampled every 0.01 s, both ends, plus the header.
    assert_eq!(text(&out.join("trajectories/run-1.csv")).lines().count(), 52);
    assert!(out.join("trajectories/run-1.scenario.json").exists());
    let error = run_refused(&["sweep", s(&spec), "--out", s(&out)]);
    assert!(error.contains("exists: pass --resume to continue that sweep"), "{error}");
    // Resuming a finished sweep runs nothing and changes nothing.
    run_ok(&["sweep", s(&spec), "--out", s(&out), "--resume"]);
    assert_eq!(text(&out.join("runs.csv")), runs);
    // Another sweep may not write into this folder, even with --resume.
    let other = write_sweep(scratch.path(), 8, 0.5);
    let error = run_refused(&["sweep", s(&other), "--out", s(&out), "--resume"]);
    assert!(error.contains("holds another sweep"), "{error}");
}

#[test]
fn a_killed_sweep_resumes_to_the_uninterrupted_bytes() {
    let scratch = TempFolder::new("kill");
    let spec = write_sweep(scratch.path(), 200, 4.0);
    let whole = scratch.path().join("whole");
    run_ok(&["sweep", s(&spec), "--out", s(&whole)]);

    let killed = scratch.path().join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["sweep", s(&spec), "--out", s(&killed), "--threads", "1"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("xtask starts");
    let runs_path = killed.join("runs.csv");
    let started = Instant::now();
    while fs::read_to_string(&runs_path).map_or(0, |t| t.lines().count()) < 4
        && started.elapsed() < Duration::from_secs(60)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().expect("kill");
    child.wait().expect("reaped");
    let left = text(&runs_path);
    assert!(left.lines().count() < 201, "the sweep finished before the kill; make it longer");
    assert!(!killed.join("summary.json").exists(), "a killed sweep has no summary");
    // As if the kill had hit while a row was being written.
    fs::write(&runs_path, format!("{left}12,0,33")).expect("partial row appended");
    run_ok(&["sweep", s(&spec), "--out", s(&killed), "--resume"]);
    assert_same_sweep(&whole, &killed);
}

#[test]
fn shards_merge_into_the_single_machine_sweep() {
    let scratch = TempFolder::new("shards");
    let spec = write_sweep(scratch.path(), 10, 0.5);
    let whole = scratch.path().join("whole");
    run_ok(&["sweep", s(&spec), "--out", s(&whole), "--threads", "2"]);
    let mut shards = Vec::new();
    for k in 1..=3 {
        let dir = scratch.path().join(format!("shard-{k}"));
        run_ok(&[
            "sweep",
            s(&spec),
            "--out",
            s(&dir),
            "--shard",
            &format!("{k}/3"),
            "--threads",
            "1",
        ]);
        assert!(!dir.join("summary.json").exists(), "a shard writes no summary");
        shards.push(dir);
    }
    let merged = scratch.path().join("merged");
    let mut args = vec!["merge"];
    args.extend(shards.iter().rev().map(|d| s(d)));
    args.extend(["--out", s(&merged)]);
    run_ok(&args);
    assert_same_sweep(&whole, &merged);
    // `merge --no-plots`, as `sweep --no-plots`: the same numbers, no SVG (it was an unknown flag).
    let unplotted = scratch.path().join("unplotted");
    let mut args = vec!["merge", "--no-plots"];
    args.extend(shards.iter().map(|d| s(d)));
    args.extend(["--out", s(&unplotted)]);
    run_ok(&args);
    assert_same_sweep(&whole, &unplotted);
    let svgs = fs::read_dir(&unplotted)
        .map(|dir| {
            dir.filter_map(Result::ok)
                .filter(|e| e.path().extension().is_some_and(|x| x == "svg"))
                .count()
        })
        .unwrap_or(usize::MAX);
    assert_eq!(svgs, 0);
    // A missing shard is named, and nothing is written.
    let partial = scratch.path().join("partial");
    let error = run_refused(&["merge", s(&shards[0]), s(&shards[2]), "--out", s(&partial)]);
    assert!(error.contains("runs are in no shard (3..=5)"), "{error}");
    assert!(!partial.exists());
    // A shard folder is tied to its shard.
    let error =
        run_refused(&["sweep", s(&spec), "--out", s(&shards[0]), "--shard", "2/3", "--resume"]);
    assert!(error.contains("holds the output of another shard"), "{error}");
}

#[test]
fn a_refused_sweep_writes_nothing() {
    let scratch = TempFolder::new("refused");
    let spec = write_sweep(scratch.path(), 4, 0.5);
    let broken = text(&spec).replace("disturbance.phase_deg", "disturbance.phase");
    fs::write(&spec, broken).expect("written");
    let out = scratch.path().join("out");
    let error = run_refused(&["sweep", s(&spec), "--out", s(&out)]);
    assert!(error.contains("refused, nothing was run"), "{error}");
    assert!(error.contains("axes[0].path: `disturbance` has no field `phase`"), "{error}");
    assert!(!out.exists());
    let error = run_refused(&["sweep", s(&spec), "--shard", "4/3"]);
    assert!(error.contains("--shard: shard 4/3 does not exist"), "{error}");
}

#[test]
fn slurm_scripts_are_written_and_parse_without_submitting() {
    let scratch = TempFolder::new("slurm");
    let spec = write_sweep(scratch.path(), 8, 0.5);
    let out = scratch.path().join("out");
    run_ok(&["sweep", s(&spec), "--out", s(&out), "--slurm", "4", "--threads", "2", "--no-submit"]);
    let array = text(&out.join("slurm/array.sh"));
    assert!(array.contains("#SBATCH --array=1-4\n#SBATCH --cpus-per-task=2\n"), "{array}");
    assert!(array.contains("--shard \"$shard/4\""), "{array}");
    let merge = text(&out.join("slurm/merge.sh"));
    assert_eq!(merge.matches("/shards/shard-").count(), 4, "{merge}");
    assert!(!merge.contains("--no-plots"), "{merge}");
    // `--no-plots` reaches the merge job, where a Slurm sweep's plots are drawn.
    let unplotted = scratch.path().join("unplotted");
    run_ok(&[
        "sweep",
        s(&spec),
        "--out",
        s(&unplotted),
        "--slurm",
        "4",
        "--no-plots",
        "--no-submit",
    ]);
    let merge_unplotted = text(&unplotted.join("slurm/merge.sh"));
    assert!(merge_unplotted.contains(" --no-plots\n"), "{merge_unplotted}");
    for script in ["array.sh", "merge.sh"] {
        let status = Command::new("bash")
            .arg("-n")
            .arg(out.join("slurm").join(script))
            .status()
            .expect("bash runs");
        assert!(status.success(), "{script} is not valid bash");
    }
    let error = run_refused(&[
        "sweep",
        s(&spec),
        "--slurm",
        "9",
        "--no-submit",
        "--out",
        s(&out),
        "--resume",
    ]);
    assert!(error.contains("the sweep has only 8 runs"), "{error}");
}

/// Writes an executable `sbatch` into `bin` that runs `body` (a bash script).
fn sbatch_stub(bin: &Path, body: &str) {
    use std::os::unix::fs::PermissionsExt;
    fs::create_dir_all(bin).expect("bin folder");
    let path = bin.join("sbatch");
    fs::write(&path, format!("#!/bin/bash\n{body}\n")).expect("stub written");
    fs::set_permissions(&path, fs::Permissions::from_mode(0o755)).expect("stub executable");
}

/// Runs `xtask args` with `bin` first on PATH; returns its stderr, and asserts it failed.
fn refused_with_path(bin: &Path, args: &[&str]) -> String {
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());
    let output = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .env("PATH", path)
        .output()
        .expect("runs");
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    stderr(&output)
}

/// With no cluster reachable, `--slurm` says nothing was submitted and why (sbatch's last
/// line, not its four lines of DNS lookups), keeps the scripts and gives the commands to
/// submit them by hand; when only the merge job fails, it names the submitted array. Tested
/// with an `sbatch` stub that fails as Slurm 23's does without slurm.conf.
#[test]
fn a_failed_slurm_submission_says_what_was_written_and_how_to_submit_it() {
    let scratch = TempFolder::new("sbatch-fails");
    let spec = write_sweep(scratch.path(), 8, 0.5);
    let out = scratch.path().join("out");
    let bin = scratch.path().join("bin");
    sbatch_stub(
        &bin,
        "echo 'sbatch: error: resolve_ctls_from_dns_srv: res_nsearch error: Unknown host' >&2
echo 'sbatch: error: fetch_config: DNS SRV lookup failed' >&2
echo 'sbatch: fatal: Could not establish a configuration source' >&2
exit 1",
    );
    let error = refused_with_path(&bin, &["sweep", s(&spec), "--out", s(&out), "--slurm", "4"]);
    assert!(
        error.contains("sweep: --slurm: nothing was submitted: sbatch failed: Could not establish a configuration source (no Slurm cluster is reachable"),
        "{error}"
    );
    assert!(!error.contains("res_nsearch"), "{error}");
    let slurm = out.canonicalize().expect("out exists").join("slurm");
    assert!(error.contains(&format!("written to {} and are kept", slurm.display())), "{error}");
    let array = slurm.join("array.sh");
    assert!(error.contains(&format!("id=$(sbatch --parsable {})", array.display())), "{error}");
    assert!(array.exists() && slurm.join("merge.sh").exists());
    // The array goes in, the merge job does not.
    sbatch_stub(
        &bin,
        "if [[ $* == *--dependency* ]]; then echo 'sbatch: error: Batch job submission failed: Job dependency problem' >&2; exit 1; fi
echo 41",
    );
    let error = refused_with_path(&bin, &["sweep", s(&spec), "--out", s(&out), "--slurm", "4"]);
    assert!(
        error.contains("the job array 41 was submitted, but not the merge job: sbatch failed: Batch job submission failed: Job dependency problem"),
        "{error}"
    );
    assert!(error.contains("sbatch --dependency=afterok:41 --kill-on-invalid-dep=yes"), "{error}");
    assert!(error.contains("scancel 41"), "{error}");
}
