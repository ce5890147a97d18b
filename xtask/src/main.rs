//! `cargo xtask`: tmav's command line. Parses arguments, reads scenario files, writes results.
//! All simulation lives in the library crates.

// A command line prints by design.
#![allow(clippy::print_stdout, clippy::print_stderr)]

mod bode;
mod ci;
mod count;
mod envelope;
mod flags;
mod merge;
mod output;
mod overrides;
mod plots;
mod progress;
mod run_scenario;
mod slurm;
mod suggestion;
mod sweep;
mod sweep_plots;

use std::process::ExitCode;

fn main() -> ExitCode {
    exit_quietly_on_a_closed_pipe();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = match flags::parse(&args) {
        Ok(command) => command,
        Err(error) => {
            eprintln!("error: {}", error.explained());
            return ExitCode::from(2);
        }
    };
    let result = match command {
        flags::Command::Help => {
            println!("{}", flags::help());
            Ok(())
        }
        flags::Command::HelpFor(name) => {
            let command = flags::COMMANDS.iter().find(|c| c.name == name);
            command.map_or_else(
                || println!("{}", flags::help()),
                |c| {
                    println!("{}", flags::command_help(c));
                },
            );
            Ok(())
        }
        flags::Command::RunScenario { files, out, plots, report, overrides } => {
            run_scenario::run(files, out, run_scenario::Outputs { plots, report }, &overrides)
        }
        flags::Command::Report { dir } => plots::report_from_folder(&dir),
        flags::Command::Replay { dir } => plots::replay_from_folder(&dir),
        flags::Command::Bode { file, out } => bode::run(file, out),
        flags::Command::Envelope { file, out } => envelope::run(file, out),
        flags::Command::DesignGains { overshoot, peak_time } => {
            run_scenario::design_gains(overshoot, peak_time)
        }
        flags::Command::Sweep(args) => sweep::run(args),
        flags::Command::Merge(args) => merge::run(args),
        flags::Command::Ci => ci::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// `cargo xtask ... | head` closes stdout early; Rust ignores SIGPIPE, so the next `println!`
/// panics ("failed printing to stdout: Broken pipe"). Exit as a program killed by SIGPIPE
/// would (status 141, no message) instead, like other command-line tools; any other failure
/// to print is an error message, not a panic.
fn exit_quietly_on_a_closed_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let message = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if let Some(reason) = message.strip_prefix("failed printing to stdout: ") {
            if reason.to_lowercase().contains("broken pipe") {
                std::process::exit(141);
            }
            eprintln!("error: cannot write to stdout: {reason}");
            std::process::exit(1);
        }
        default(info);
    }));
}
