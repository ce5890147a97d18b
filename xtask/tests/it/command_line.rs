//! The command line as a user meets it, through the built binary: help for every command,
//! suggestions for typos, `--set`, and `--out` checked before anything runs.

use std::fs;

use crate::short_runs::{arg, short_fixture, xtask_ok};
use crate::temp_folder::TempFolder;
use crate::{fixture, stderr, stdout, xtask};

const COMMANDS: [&str; 10] = [
    "run-scenario",
    "report",
    "replay",
    "bode",
    "envelope",
    "design-gains",
    "sweep",
    "merge",
    "ci",
    "help",
];

/// `cargo xtask --help`, `-h` and no arguments list every command; `COMMAND --help` and `-h`
/// exit 0 and list each of the command's flags on a line of its own.
#[test]
fn every_command_explains_itself() {
    for args in [&["--help"][..], &["-h"], &[]] {
        let output = xtask(args);
        assert!(output.status.success(), "{args:?}");
        for command in COMMANDS {
            assert!(stdout(&output).contains(&format!("\n  {command}")), "{args:?}: {command}");
        }
    }
    let flags_of = |command: &str| -> &[&str] {
        match command {
            "run-scenario" => &["--out DIR", "--no-plots", "--report", "--set PATH=VALUE"],
            "bode" | "envelope" | "merge" => &["--out DIR"],
            "design-gains" => &["--overshoot MP", "--peak-time TP"],
            "sweep" => &["--out DIR", "--threads N", "--resume", "--shard K/N", "--slurm TASKS"],
            _ => &[],
        }
    };
    for command in COMMANDS {
        for help in ["--help", "-h"] {
            let output = xtask(&[command, help]);
            assert!(output.status.success(), "{command} {help}: {}", stderr(&output));
            let text = stdout(&output);
            assert!(text.starts_with(&format!("cargo xtask {command}")), "{text}");
            for flag in flags_of(command).iter().chain(&["-h, --help"]) {
                let lines = text.lines().filter(|l| l.trim_start().starts_with(flag)).count();
                assert_eq!(lines, 1, "{command} {help}: {flag} on {lines} lines in\n{text}");
            }
        }
    }
}

#[test]
fn typos_get_a_suggestion_and_no_page_of_usage() {
    let output = xtask(&["run-scenaro", "x.json"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(message.contains("did you mean run-scenario?"), "{message}");
    assert!(message.lines().count() <= 3, "{message}");
    let output = xtask(&["sweep", "s.json", "--resum"]);
    assert!(stderr(&output).contains("unknown flag --resum; did you mean --resume?"));
    let output = xtask(&["design-gains", "0.02", "2"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("cargo xtask design-gains --overshoot 0.02 --peak-time 2"));
}

/// A flag given twice is refused, naming it and both values, rather than the last one winning
/// silently; `--set` alone repeats (it sets a different field each time).
#[test]
fn a_flag_given_twice_is_refused_but_set_repeats() {
    let output =
        xtask(&["design-gains", "--overshoot", "0.02", "--peak-time", "2", "--overshoot", "0.03"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("design-gains: --overshoot given twice (0.02, then 0.03): give it once"),
        "{message}"
    );
    let output = xtask(&["sweep", "s.json", "--resume", "--resume"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("sweep: --resume given twice: give it once"));
    let output = xtask(&["run-scenario", "--out", "a", "--out", "b"]);
    assert!(stderr(&output).contains("run-scenario: --out given twice (a, then b)"));
    // Two --set are not refused as a repeat (the run then fails on the missing file).
    let output = xtask(&["run-scenario", "missing.json", "--set", "a=1", "--set", "b=2"]);
    assert!(!stderr(&output).contains("given twice"), "{}", stderr(&output));
}

/// `--set` changes the run (the written scenario.json and the summary hold the new values),
/// is equal to editing the file, and a bad value is refused naming the path and the --set.
#[test]
fn set_overrides_fields_before_validation_and_is_recorded() {
    let scratch = TempFolder::new("set");
    let file = short_fixture(scratch.path(), "height-step", "base", 2.0);
    let out = scratch.path().join("out");
    xtask_ok(&[
        "run-scenario",
        arg(&file),
        "--no-plots",
        "--out",
        arg(&out),
        "--set",
        "vehicle.mass=2.5",
        "--set",
        "reference.waypoints[1].position=[0.5, 0, 1.5]",
        "--set",
        "name=heavier",
    ]);
    let written = fs::read_to_string(out.join("heavier/scenario.json")).unwrap_or_default();
    let written: serde_json::Value = serde_json::from_str(&written).unwrap_or_default();
    assert_eq!(written["vehicle"]["mass"], 2.5);
    assert_eq!(
        written["reference"]["waypoints"][1]["position"],
        serde_json::json!([0.5, 0.0, 1.5])
    );
    // The same values edited into a file give the same trajectory.
    let edited = scratch.path().join("edited.json");
    fs::write(&edited, written.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let again = scratch.path().join("again");
    xtask_ok(&["run-scenario", arg(&edited), "--no-plots", "--out", arg(&again)]);
    let csv =
        |dir: &std::path::Path| fs::read(dir.join("heavier/trajectory.csv")).unwrap_or_default();
    assert!(csv(&out) == csv(&again), "--set and an edited file differ");

    let refused = scratch.path().join("refused");
    for (set, expected) in [
        (
            "vehicle.mass=-1",
            "vehicle.mass: must be positive and finite, got -1 (the value came from --set vehicle.mass=-1)",
        ),
        ("vehicle.mass=heavy", "(the value came from --set vehicle.mass=heavy)"),
        ("vehicle.mas=1", "--set vehicle.mas=1: `vehicle` has no field `mas`"),
        ("tether={\"kind\": \"rope\"}", "(the value came from --set tether="),
    ] {
        let output = xtask(&["run-scenario", arg(&file), "--out", arg(&refused), "--set", set]);
        assert_eq!(output.status.code(), Some(1), "{set}");
        let message = stderr(&output);
        assert!(message.contains(expected), "{set}: {message}");
        assert!(message.contains(arg(&file)), "{set}: the file is named: {message}");
        assert!(!refused.exists(), "{set}: nothing written");
    }
}

/// `--out` at a file, or below one, is refused before the simulation: no run is reported
/// and the file is untouched.
#[test]
fn an_output_folder_that_cannot_be_one_is_refused_before_running() {
    let scratch = TempFolder::new("out-check");
    let file = short_fixture(scratch.path(), "height-step", "h", 1.0);
    let in_the_way = scratch.path().join("in-the-way");
    fs::write(&in_the_way, "a file").unwrap_or_else(|e| panic!("{e}"));
    for (out, expected) in [
        (in_the_way.clone(), "is a file, not a folder"),
        (in_the_way.join("below"), "cannot create the folder"),
    ] {
        let output = xtask(&["run-scenario", arg(&file), "--out", arg(&out)]);
        assert_eq!(output.status.code(), Some(1));
        let message = stderr(&output);
        assert!(message.contains(expected) && message.contains("nothing was run"), "{message}");
        assert_eq!(stdout(&output), "", "nothing ran, so nothing is reported");
    }
    assert_eq!(fs::read_to_string(&in_the_way).unwrap_or_default(), "a file");
}

/// `envelope` and `bode` check `--out` as `run-scenario` does: a file in the way, or a folder
/// below a file, is refused by `--out` with the rule, before the grid is computed or a plot
/// written (they said "cannot create /x: File exists" before, naming neither `--out` nor the
/// file in the way).
#[test]
fn envelope_and_bode_refuse_an_output_folder_that_cannot_be_one() {
    let scratch = TempFolder::new("out-check-envelope-bode");
    let in_the_way = scratch.path().join("in-the-way");
    fs::write(&in_the_way, "a file").unwrap_or_else(|e| panic!("{e}"));
    let envelope = fixture("envelopes/envelope-lumped-48v");
    let bode = fixture("paper-tethered");
    for (command, file, nothing) in
        [("envelope", &envelope, "nothing was computed"), ("bode", &bode, "nothing was written")]
    {
        for (out, expected) in [
            (in_the_way.clone(), "is a file, not a folder"),
            (in_the_way.join("below"), "cannot create the folder"),
        ] {
            let output = xtask(&[command, arg(file), "--out", arg(&out)]);
            assert_eq!(output.status.code(), Some(1), "{command}");
            let message = stderr(&output);
            let named = format!("--out {}: {expected}", out.display());
            assert!(message.contains(&named) && message.contains(nothing), "{command}: {message}");
            assert_eq!(stdout(&output), "", "{command}: nothing is reported");
        }
    }
    assert_eq!(fs::read_to_string(&in_the_way).unwrap_or_default(), "a file");
}

/// `cargo xtask run-scenario | head` closes stdout before xtask prints its table: that ends
/// xtask quietly with status 141 (as SIGPIPE would), not with a panic. The pipe is closed
/// before xtask has validated, run and written anything, so its first print meets it closed.
#[test]
fn a_closed_stdout_ends_quietly_not_with_a_panic() {
    let scratch = TempFolder::new("closed-pipe");
    let file = short_fixture(scratch.path(), "height-step", "piped", 1.0);
    let out = scratch.path().join("out");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["run-scenario", arg(&file), "--no-plots", "--out", arg(&out)])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{e}"));
    drop(child.stdout.take());
    let output = child.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(141), "{message}");
    assert!(!message.contains("panicked"), "{message}");
    assert!(out.join("piped/trajectory.csv").exists(), "the run itself was written");
}

/// The `--flag`s written in `text` (not a table's `---`).
fn flags_in(text: &str) -> std::collections::BTreeSet<String> {
    text.split("--")
        .skip(1)
        .map(|piece| {
            piece.chars().take_while(|c| c.is_ascii_lowercase() || *c == '-').collect::<String>()
        })
        .filter(|flag| flag.starts_with(|c: char| c.is_ascii_lowercase()))
        .map(|flag| format!("--{flag}"))
        .collect()
}

/// The README's command line stays true: every `cargo xtask COMMAND` it names is a command,
/// and every `--flag` it writes is a flag of some command (or of cargo, for the few cargo
/// command lines it quotes).
#[test]
fn the_readme_names_only_commands_and_flags_that_exist() {
    let readme = fs::read_to_string(crate::workspace_file("README.md")).unwrap_or_default();
    for mention in readme.split("cargo xtask ").skip(1) {
        let word: String =
            mention.chars().take_while(|c| c.is_ascii_lowercase() || *c == '-').collect();
        if !word.is_empty() && !word.starts_with('-') {
            assert!(COMMANDS.contains(&word.as_str()), "README names `cargo xtask {word}`");
        }
    }
    let helps: String = COMMANDS.iter().map(|c| stdout(&xtask(&[c, "--help"]))).collect();
    let known = flags_in(&helps);
    const CARGO_FLAGS: [&str; 7] =
        ["--workspace", "--check", "--doc", "--test", "--ignored", "--release", "--example"];
    for flag in flags_in(&readme) {
        assert!(
            known.contains(&flag) || CARGO_FLAGS.contains(&flag.as_str()),
            "README writes {flag}, which no command has"
        );
    }
}
