//! The subcommands and their flags, parsed by hand (xtask takes no argument-parsing crate).
//!
//! [`COMMANDS`] describes every subcommand once: the help texts (`cargo xtask --help`,
//! `cargo xtask COMMAND --help`), the check of flags with its "did you mean" and the
//! per-command parsers all read it.

use std::path::PathBuf;

use crate::overrides::Override;
use crate::suggestion::did_you_mean;

/// A flag of a subcommand.
pub(crate) struct Flag {
    pub(crate) name: &'static str,
    /// The value it takes, as shown in the help (`DIR`), or `None` for a switch.
    pub(crate) value: Option<&'static str>,
    /// One line of help.
    pub(crate) help: &'static str,
    /// Whether the command needs it (shown without brackets in the usage).
    pub(crate) required: bool,
    /// Whether it may be given more than once (`--set`); any other flag given twice is refused
    /// rather than the last one silently winning.
    pub(crate) repeatable: bool,
}

/// A subcommand: its name, its positional arguments, what it does and its flags.
pub(crate) struct CommandHelp {
    pub(crate) name: &'static str,
    pub(crate) arguments: &'static str,
    /// What it does, a few lines.
    pub(crate) about: &'static str,
    pub(crate) flags: &'static [Flag],
}

const fn flag(name: &'static str, value: Option<&'static str>, help: &'static str) -> Flag {
    Flag { name, value, help, required: false, repeatable: false }
}

const fn required(name: &'static str, value: &'static str, help: &'static str) -> Flag {
    Flag { name, value: Some(value), help, required: true, repeatable: false }
}

const fn repeatable(name: &'static str, value: &'static str, help: &'static str) -> Flag {
    Flag { name, value: Some(value), help, required: false, repeatable: true }
}

/// Every subcommand.
pub(crate) const COMMANDS: &[CommandHelp] = &[
    CommandHelp {
        name: "run-scenario",
        arguments: "[FILE...]",
        about: "Run scenario files (default: the paper's four flights in fixtures/) and write
DIR/<name>/{trajectory.csv,summary.json,scenario.json} and the run's plots
(position.svg, path.svg, actuators.svg; tether.svg when tethered, tether-shape.svg
with a lumped tether, rotors.svg with rotors, power.svg with a power section); with
several runs also DIR/error-rms.svg, E_RMS(t) of all of them. Prints a side-by-side table
of the metrics. A run longer than a second shows a progress bar on a terminal.",
        flags: &[
            flag("--out", Some("DIR"), "the folder of the run folders (default: target/scenarios)"),
            flag(
                "--no-plots",
                None,
                "write no SVG (the CSV and JSON files are the same either way)",
            ),
            flag(
                "--report",
                None,
                "also write DIR/report.html, one page with every run (see report)",
            ),
            repeatable(
                "--set",
                "PATH=VALUE",
                "set a field of every FILE before validation (repeatable; VALUE is JSON, else a string)",
            ),
        ],
    },
    CommandHelp {
        name: "report",
        arguments: "DIR",
        about: "Write DIR/report.html from the run folders in DIR (every subfolder holding
trajectory.csv, summary.json and scenario.json, by name): parameters and summaries
side by side, each run's 3-D replay and every plot inline; self-contained, opens
without network. For a sweep's folder (holding sweep.json and runs.csv), the sweep's
page: the sweep file, the aggregates and the plots.",
        flags: &[],
    },
    CommandHelp {
        name: "replay",
        arguments: "DIR",
        about: "Write DIR/replay.html, the 3-D replays alone, of the run folder DIR or of every run
folder in DIR.",
        flags: &[],
    },
    CommandHelp {
        name: "bode",
        arguments: "[FILE]",
        about: "Bode plot of the tether's G(s) and of the closed tension loop kp G/(1+kp G) for a
tethered scenario (default: fixtures/paper-tethered.json) at its initial length:
writes DIR/{bode.svg,bode.csv,bode.json} and prints the poles and zeros.",
        flags: &[flag("--out", Some("DIR"), "the output folder (default: target/bode/<name>)")],
    },
    CommandHelp {
        name: "envelope",
        arguments: "FILE",
        about: "Steady states of a scenario's vehicle on its lumped tether over the grid of the
file's envelope section (horizontal distance, height, wind speed; the wind's direction and
shear, the power section, the limits from the file): each point feasible or named by the
limit that binds. Writes DIR/<name>/{envelope.csv,summary.csv,envelope.json} and one map
envelope-<k>.svg per wind speed, whole or not at all (docs/power.md).",
        flags: &[flag(
            "--out",
            Some("DIR"),
            "the folder of the output folder (default: target/envelope)",
        )],
    },
    CommandHelp {
        name: "design-gains",
        arguments: "",
        about: "Print the PD gains (kp = wn^2, kd = 2 zeta wn) of the second-order system with
overshoot MP and peak time TP, as JSON.",
        flags: &[
            required("--overshoot", "MP", "the overshoot, a fraction in (0, 1): 0.02 is 2 %"),
            required("--peak-time", "TP", "the time of the peak after a step, s"),
        ],
    },
    CommandHelp {
        name: "sweep",
        arguments: "SPEC.json",
        about:
            "Run a sweep file's runs in parallel and write DIR/{runs.csv,summary.json,sweep.json},
then the plots beside them (metrics-vs-<axis>.svg, histograms.svg) (docs/sweeps.md;
Slurm: docs/cluster.md).",
        flags: &[
            flag(
                "--no-plots",
                None,
                "write no SVG (runs.csv and summary.json are the same either way)",
            ),
            flag("--out", Some("DIR"), "the output folder (default: target/sweeps/<name>)"),
            flag("--threads", Some("N"), "worker threads (default: one per core)"),
            flag("--resume", None, "continue an interrupted sweep (finished runs are kept)"),
            flag("--shard", Some("K/N"), "run the K-th of N slices only (join them with merge)"),
            flag(
                "--slurm",
                Some("TASKS"),
                "submit as a Slurm job array of TASKS shards plus a merge job",
            ),
            flag("--no-submit", None, "with --slurm: write the job scripts, submit nothing"),
            flag("--wait", None, "with --slurm: wait for the merged result"),
        ],
    },
    CommandHelp {
        name: "merge",
        arguments: "SHARD_DIR...",
        about: "Join the shard folders of one sweep into DIR/{runs.csv,summary.json,sweep.json},
byte-identical to the sweep run on one machine.",
        flags: &[
            required("--out", "DIR", "the folder of the whole sweep"),
            flag(
                "--no-plots",
                None,
                "write no SVG (runs.csv and summary.json are the same either way)",
            ),
        ],
    },
    CommandHelp {
        name: "ci",
        arguments: "",
        about: "Run what CI (.ci/run) runs: cargo fmt --check, clippy -D warnings, the docs, the
benches' build, the tests, the browser test, and the Slurm sweep when Slurm is
installed (it says so when it skips it).",
        flags: &[],
    },
    CommandHelp {
        name: "help",
        arguments: "[COMMAND]",
        about: "Print the commands, or one command's flags.",
        flags: &[],
    },
];

/// `-h` and `--help`, which every command takes.
const HELP_FLAGS: [&str; 2] = ["--help", "-h"];

/// The text of `cargo xtask --help`: every command with its arguments and flags.
pub(crate) fn help() -> String {
    let mut text = String::from("cargo xtask <COMMAND>: tmav's command line\n\nCommands:\n");
    for command in COMMANDS {
        text.push_str(&format!("  {}\n", usage(command)));
        for line in command.about.lines() {
            text.push_str(&format!("      {line}\n"));
        }
    }
    text.push_str("\n`cargo xtask COMMAND --help` (or -h) lists a command's flags, one line each.");
    text
}

/// The text of `cargo xtask COMMAND --help`.
pub(crate) fn command_help(command: &CommandHelp) -> String {
    let mut text = format!("cargo xtask {}\n\n{}\n", usage(command), command.about);
    let names: Vec<String> = command
        .flags
        .iter()
        .map(|f| f.value.map_or_else(|| f.name.to_owned(), |v| format!("{} {v}", f.name)))
        .chain(["-h, --help".to_owned()])
        .collect();
    let width = names.iter().map(String::len).max().unwrap_or(0);
    text.push_str("\nFlags:\n");
    let helps = command.flags.iter().map(|f| f.help).chain(["print this help"]);
    for (name, help) in names.iter().zip(helps) {
        text.push_str(&format!("  {name:width$}  {help}\n"));
    }
    text.pop();
    text
}

fn usage(command: &CommandHelp) -> String {
    let mut usage = command.name.to_owned();
    if !command.arguments.is_empty() {
        usage.push(' ');
        usage.push_str(command.arguments);
    }
    for f in command.flags {
        let text = f.value.map_or_else(|| f.name.to_owned(), |value| format!("{} {value}", f.name));
        if f.required {
            usage.push_str(&format!(" {text}"));
        } else {
            usage.push_str(&format!(" [{text}]"));
        }
    }
    usage
}

/// A parsed command line.
#[derive(Debug, PartialEq)]
pub(crate) enum Command {
    /// The list of commands.
    Help,
    /// One command's flags.
    HelpFor(&'static str),
    RunScenario {
        files: Vec<PathBuf>,
        out: Option<PathBuf>,
        plots: bool,
        report: bool,
        overrides: Vec<Override>,
    },
    Replay {
        dir: PathBuf,
    },
    Report {
        dir: PathBuf,
    },
    Bode {
        file: Option<PathBuf>,
        out: Option<PathBuf>,
    },
    Envelope {
        file: PathBuf,
        out: Option<PathBuf>,
    },
    DesignGains {
        overshoot: f64,
        peak_time: f64,
    },
    Sweep(crate::sweep::SweepArgs),
    Merge(crate::merge::MergeArgs),
    Ci,
}

/// A refused command line, and the command it was for (to point at its help).
#[derive(Debug, PartialEq)]
pub(crate) struct UsageError {
    pub(crate) message: String,
    pub(crate) command: Option<&'static str>,
}

impl UsageError {
    /// The message and where to read more.
    pub(crate) fn explained(&self) -> String {
        match self.command {
            Some(name) => {
                format!("{}\n\n`cargo xtask {name} --help` lists its flags.", self.message)
            }
            None => format!("{}\n\n`cargo xtask --help` lists the commands.", self.message),
        }
    }
}

pub(crate) fn parse(args: &[String]) -> Result<Command, UsageError> {
    let Some((name, rest)) = args.split_first() else {
        return Ok(Command::Help);
    };
    if name == "help" || HELP_FLAGS.contains(&name.as_str()) {
        return match rest {
            [] => Ok(Command::Help),
            [topic] if HELP_FLAGS.contains(&topic.as_str()) => Ok(Command::HelpFor("help")),
            [topic] => find(topic).map(|c| Command::HelpFor(c.name)),
            _ => Err(UsageError {
                message: format!("help takes one command, got {}", rest.join(" ")),
                command: Some("help"),
            }),
        };
    }
    let command = find(name)?;
    let error = |message: String| UsageError { message, command: Some(command.name) };
    if wants_help(command, rest) {
        return Ok(Command::HelpFor(command.name));
    }
    check_flags(command, rest).map_err(error)?;
    parse_command(command.name, rest).map_err(error)
}

fn find(name: &str) -> Result<&'static CommandHelp, UsageError> {
    COMMANDS.iter().find(|c| c.name == name).ok_or_else(|| UsageError {
        message: format!(
            "unknown command {name:?}{}",
            did_you_mean(name, COMMANDS.iter().map(|c| c.name))
        ),
        command: None,
    })
}

/// Whether `--help` or `-h` appears where a flag may (not as the value of another flag).
fn wants_help(command: &CommandHelp, rest: &[String]) -> bool {
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        if HELP_FLAGS.contains(&arg.as_str()) {
            return true;
        }
        if command.flags.iter().any(|f| f.name == arg && f.value.is_some()) {
            iter.next();
        }
    }
    false
}

/// Refuses flags the command does not have, suggesting the closest one, and a flag given
/// twice that is not repeatable (which of the two the user meant is not ours to guess).
fn check_flags(command: &CommandHelp, rest: &[String]) -> Result<(), String> {
    let mut seen: Vec<(&str, Option<&str>)> = Vec::new();
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        match command.flags.iter().find(|f| f.name == arg) {
            Some(f) => {
                let value = if f.value.is_some() { iter.next().map(String::as_str) } else { None };
                if let Some((_, first)) = seen.iter().find(|(name, _)| *name == f.name) {
                    let values = match (first, value) {
                        (Some(first), Some(second)) => format!(" ({first}, then {second})"),
                        _ => String::new(),
                    };
                    return Err(format!(
                        "{}: {} given twice{values}: give it once",
                        command.name, f.name
                    ));
                }
                if !f.repeatable {
                    seen.push((f.name, value));
                }
            }
            None if arg.starts_with('-') && arg.parse::<f64>().is_err() => {
                let names = command.flags.iter().map(|f| f.name).chain(HELP_FLAGS);
                let hint = did_you_mean(arg, names);
                return Err(if command.flags.is_empty() {
                    format!("{}: unknown flag {arg}: it takes no flags{hint}", command.name)
                } else {
                    format!("{}: unknown flag {arg}{hint}", command.name)
                });
            }
            None => {}
        }
    }
    Ok(())
}

fn parse_command(name: &str, rest: &[String]) -> Result<Command, String> {
    match name {
        "run-scenario" => parse_run_scenario(rest),
        "report" => match rest {
            [dir] => Ok(Command::Report { dir: PathBuf::from(dir) }),
            [] => Err("report needs the folder of the runs: cargo xtask report DIR".to_owned()),
            _ => Err(format!("report takes one folder, got {}", rest.join(" "))),
        },
        "replay" => {
            match rest {
                [dir] => Ok(Command::Replay { dir: PathBuf::from(dir) }),
                [] => Err("replay needs a run folder or a folder of runs: cargo xtask replay DIR"
                    .to_owned()),
                _ => Err(format!("replay takes one folder, got {}", rest.join(" "))),
            }
        }
        "bode" => {
            let mut file = None;
            let mut out = None;
            let mut iter = rest.iter();
            while let Some(arg) = iter.next() {
                match arg.as_str() {
                    "--out" => {
                        out = Some(PathBuf::from(iter.next().ok_or("--out needs a folder")?))
                    }
                    path if file.is_none() => file = Some(PathBuf::from(path)),
                    extra => {
                        return Err(format!("bode takes one scenario file, got a second: {extra}"));
                    }
                }
            }
            Ok(Command::Bode { file, out })
        }
        "envelope" => parse_envelope(rest),
        "design-gains" => parse_design_gains(rest),
        "sweep" => crate::sweep::parse_args(rest).map(Command::Sweep),
        "merge" => crate::merge::parse_args(rest).map(Command::Merge),
        "ci" => match rest.first() {
            Some(extra) => Err(format!("ci takes no arguments, got {extra}")),
            None => Ok(Command::Ci),
        },
        other => Err(format!("{other} has no parser")),
    }
}

fn parse_run_scenario(rest: &[String]) -> Result<Command, String> {
    let mut files = Vec::new();
    let mut out = None;
    let (mut plots, mut report) = (true, false);
    let mut overrides = Vec::new();
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        match arg.as_str() {
            "--out" => {
                let dir = iter.next().ok_or("--out needs a folder")?;
                out = Some(PathBuf::from(dir));
            }
            "--no-plots" => plots = false,
            "--report" => report = true,
            "--set" => {
                let assignment = iter.next().ok_or(
                    "--set needs PATH=VALUE, as in --set vehicle.mass=2.5 or --set name=heavy",
                )?;
                overrides.push(Override::parse(assignment)?);
            }
            file => files.push(PathBuf::from(file)),
        }
    }
    Ok(Command::RunScenario { files, out, plots, report, overrides })
}

fn parse_design_gains(rest: &[String]) -> Result<Command, String> {
    let mut overshoot = None;
    let mut peak_time = None;
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        let slot = match arg.as_str() {
            "--overshoot" => &mut overshoot,
            "--peak-time" => &mut peak_time,
            _ => {
                let numbers: Vec<&str> = rest.iter().map(String::as_str).collect();
                let example = match numbers.as_slice() {
                    [mp, tp] => format!("--overshoot {mp} --peak-time {tp}"),
                    _ => "--overshoot 0.02 --peak-time 2".to_owned(),
                };
                return Err(format!(
                    "design-gains takes its numbers after flags, not by position (got {arg:?}): cargo xtask design-gains {example}"
                ));
            }
        };
        let value = iter.next().ok_or_else(|| format!("{arg} needs a number"))?;
        let number: f64 =
            value.parse().map_err(|_| format!("{arg} needs a number, got {value:?}"))?;
        *slot = Some(number);
    }
    Ok(Command::DesignGains {
        overshoot: overshoot.ok_or("design-gains needs --overshoot MP (and --peak-time TP)")?,
        peak_time: peak_time.ok_or("design-gains needs --peak-time TP (and --overshoot MP)")?,
    })
}

#[cfg(test)]
mod tests;

/// `envelope FILE [--out DIR]`: exactly one scenario file.
fn parse_envelope(rest: &[String]) -> Result<Command, String> {
    let mut file = None;
    let mut out = None;
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(iter.next().ok_or("--out needs a folder")?)),
            path if file.is_none() => file = Some(PathBuf::from(path)),
            extra => {
                return Err(format!("envelope takes one scenario file, got a second: {extra}"));
            }
        }
    }
    let file = file.ok_or("envelope needs a scenario file with an envelope section")?;
    Ok(Command::Envelope { file, out })
}
