//! `sweep`: runs a sweep file into an output folder that survives being killed (`--resume`),
//! runs one shard of it (`--shard K/N`), or hands it to Slurm (`--slurm`, in `slurm.rs`).
//!
//! The folder: `sweep.json` (the sweep and its base scenario, written first; it identifies
//! the sweep), `runs.csv` (a header, then one whole row per run, appended in index order as
//! runs finish), `summary.json` (the aggregates, written last, only for a whole sweep),
//! `shard.json` (which shard, for a shard), and `trajectories/` for the runs asked for.

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufReader, IsTerminal, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use tmav_scenario::{Sample, Scenario, write_trajectory_csv};
use tmav_sweep::{
    Plan, RunSink, Shard, execute, parse_sweep, resume_point, runs_header, summarize,
};

use crate::count::count;
use crate::output::write_file_atomic;
use crate::run_scenario::workspace_root;

/// The files of an output folder.
pub(crate) const RUNS_FILE: &str = "runs.csv";
pub(crate) const SUMMARY_FILE: &str = "summary.json";
pub(crate) const RECORD_FILE: &str = "sweep.json";
pub(crate) const SHARD_FILE: &str = "shard.json";
pub(crate) const TRAJECTORIES_DIR: &str = "trajectories";

/// `sweep`'s arguments.
#[derive(Debug, PartialEq)]
pub(crate) struct SweepArgs {
    pub(crate) spec: PathBuf,
    pub(crate) out: Option<PathBuf>,
    /// Worker threads; 0 for one per core.
    pub(crate) threads: usize,
    pub(crate) resume: bool,
    pub(crate) shard: Shard,
    pub(crate) slurm: Option<SlurmArgs>,
    /// Whether a complete sweep gets its plots beside `runs.csv` (`--no-plots`: none).
    pub(crate) plots: bool,
}

/// `--slurm TASKS [--no-submit] [--wait]`.
#[derive(Debug, PartialEq)]
pub(crate) struct SlurmArgs {
    pub(crate) tasks: usize,
    pub(crate) submit: bool,
    pub(crate) wait: bool,
}

pub(crate) fn parse_args(rest: &[String]) -> Result<SweepArgs, String> {
    let mut spec = None;
    let mut out = None;
    let mut threads = 0;
    let mut resume = false;
    let mut shard = None;
    let mut tasks = None;
    let mut no_submit = false;
    let mut wait = false;
    let mut plots = true;
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        let mut value =
            |what: &str| iter.next().ok_or_else(|| format!("sweep: {arg} needs {what}"));
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(value("a folder")?)),
            "--threads" => {
                let text = value("a number of threads")?;
                threads = match text.parse() {
                    Ok(n) if n >= 1 => n,
                    _ => {
                        return Err(format!(
                            "sweep: --threads needs a whole number >= 1, got {text:?}"
                        ));
                    }
                };
            }
            "--resume" => resume = true,
            "--shard" => {
                shard =
                    Some(Shard::parse(value("K/N")?).map_err(|e| format!("sweep: --shard: {e}"))?)
            }
            "--slurm" => {
                let text = value("the number of array tasks")?;
                tasks = match text.parse() {
                    Ok(n) if n >= 1 => Some(n),
                    _ => {
                        return Err(format!(
                            "sweep: --slurm needs the number of array tasks (>= 1), got {text:?}"
                        ));
                    }
                };
            }
            "--no-submit" => no_submit = true,
            "--wait" => wait = true,
            "--no-plots" => plots = false,
            flag if flag.starts_with("--") => return Err(format!("sweep: unknown flag {flag}")),
            file if spec.is_none() => spec = Some(PathBuf::from(file)),
            extra => {
                return Err(format!("sweep: one sweep file at a time, got a second one: {extra}"));
            }
        }
    }
    let spec = spec
        .ok_or("sweep: needs a sweep file, as in `cargo xtask sweep fixtures/sweeps/FILE.json`")?;
    let slurm = match tasks {
        Some(tasks) => {
            if shard.is_some() {
                return Err("sweep: --slurm makes the shards itself; leave out --shard".into());
            }
            if no_submit && wait {
                return Err("sweep: --wait needs a submitted job; leave out --no-submit".into());
            }
            Some(SlurmArgs { tasks, submit: !no_submit, wait })
        }
        None if no_submit || wait => {
            return Err("sweep: --no-submit and --wait go with --slurm TASKS".into());
        }
        None => None,
    };
    Ok(SweepArgs { spec, out, threads, resume, shard: shard.unwrap_or(Shard::WHOLE), slurm, plots })
}

/// Reads and validates a sweep file and its base scenario (every run's scenario on `threads`
/// threads).
pub(crate) fn load_plan(spec_path: &Path, threads: usize) -> Result<Plan, String> {
    let text = fs::read_to_string(spec_path)
        .map_err(|e| format!("{}: cannot read: {e}", spec_path.display()))?;
    let spec = parse_sweep(&text).map_err(|e| format!("{}: {e}", spec_path.display()))?;
    let base_path = spec_path.parent().unwrap_or(Path::new(".")).join(&spec.base_scenario);
    let base_text = fs::read_to_string(&base_path).map_err(|e| {
        format!("{}: base_scenario: cannot read {}: {e}", spec_path.display(), base_path.display())
    })?;
    let base = serde_json::from_str(&base_text).map_err(|e| {
        format!("{}: base_scenario: {} is not JSON: {e}", spec_path.display(), base_path.display())
    })?;
    let plan = Plan::on_threads(spec, base, threads).map_err(|errors| {
        let lines: Vec<String> = errors.iter().map(ToString::to_string).collect();
        format!("{}: refused, nothing was run:\n  {}", spec_path.display(), lines.join("\n  "))
    })?;
    let first = plan.scenario(0).map_err(|e| format!("{}: {e}", spec_path.display()))?;
    if let Some(message) = first.needs_program_message() {
        return Err(format!(
            "{}: base_scenario ({}): {message}; tmav_sweep::execute_with sweeps it from code",
            spec_path.display(),
            base_path.display()
        ));
    }
    Ok(plan)
}

/// `threads`, with 0 meaning one per core.
pub(crate) fn thread_count(threads: usize) -> usize {
    if threads > 0 { threads } else { std::thread::available_parallelism().map_or(1, usize::from) }
}

pub(crate) fn default_out(plan: &Plan) -> PathBuf {
    workspace_root().join("target").join("sweeps").join(&plan.spec().name)
}

pub(crate) fn run(args: SweepArgs) -> Result<(), String> {
    let threads = thread_count(args.threads);
    let plan = load_plan(&args.spec, threads)?;
    if let Some(slurm) = &args.slurm {
        return crate::slurm::submit(&plan, &args, slurm);
    }
    let out = args.out.clone().unwrap_or_else(|| {
        let whole = default_out(&plan);
        if args.shard == Shard::WHOLE {
            whole
        } else {
            whole.join("shards").join(format!(
                "shard-{}-of-{}",
                args.shard.index(),
                args.shard.count()
            ))
        }
    });
    let runs = args.shard.runs(plan.run_count());
    claim_folder(&plan, &out, args.resume)?;
    let shard_record = format!(
        "{{\n  \"shard\": \"{}\",\n  \"runs\": [{}, {}]\n}}\n",
        args.shard, runs.start, runs.end
    );
    let shard_path = out.join(SHARD_FILE);
    match fs::read_to_string(&shard_path) {
        Ok(existing) if existing != shard_record || args.shard == Shard::WHOLE => {
            return Err(format!(
                "{} holds the output of another shard ({}), not of shard {}: choose another --out",
                out.display(),
                shard_path.display(),
                args.shard
            ));
        }
        Ok(_) => {}
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            if args.shard != Shard::WHOLE {
                write_file_atomic(&shard_path, shard_record.as_bytes())
                    .map_err(|e| cannot_write(&shard_path, &e))?;
            }
        }
        Err(e) => return Err(format!("cannot read {}: {e}", shard_path.display())),
    }

    let runs_path = out.join(RUNS_FILE);
    let (file, next) = open_runs(&plan, &runs_path, runs.clone())?;
    let started = Instant::now();
    let what = if args.shard == Shard::WHOLE {
        String::new()
    } else {
        format!(", shard {} (runs {}..{})", args.shard, runs.start, runs.end)
    };
    println!(
        "sweep {}: {}{what} on {} -> {}",
        plan.spec().name,
        count(plan.run_count(), "run"),
        count(threads, "thread"),
        out.display()
    );
    if next > runs.start {
        println!("resuming: {} of {} already written", next - runs.start, count(runs.len(), "run"));
    }
    let mut sink =
        FolderSink { file, out: &out, progress: Progress::new(runs.len(), next - runs.start) };
    let report = execute(&plan, next..runs.end, threads, &mut sink)
        .map_err(|e| format!("{}: {e}", runs_path.display()))?;
    sink.progress.finish();
    sink.file.sync_all().map_err(|e| cannot_write(&runs_path, &e))?;
    let seconds = started.elapsed().as_secs_f64();
    let done = report.finished + report.diverged;
    println!(
        "{} in {seconds:.2} s ({:.0} runs/s): {} finished, {} diverged",
        count(done, "run"),
        done as f64 / seconds.max(1e-9),
        report.finished,
        report.diverged
    );
    if args.shard == Shard::WHOLE {
        let summary_path = out.join(SUMMARY_FILE);
        let summary = summarize(&plan, || File::open(&runs_path).map(BufReader::new))
            .map_err(|e| format!("{}: {e}", out.display()))?;
        write_file_atomic(&summary_path, summary.as_bytes())
            .map_err(|e| cannot_write(&summary_path, &e))?;
        println!("wrote {} and {}", runs_path.display(), summary_path.display());
        if args.plots {
            // After summary.json: the plots read the finished files and cannot change them.
            let written = crate::sweep_plots::write_plots(&out)?;
            println!("wrote {} beside {RUNS_FILE}", count(written.len(), "plot"));
        }
    } else {
        println!(
            "wrote {}; join the shards with `cargo xtask merge SHARD_DIR... --out DIR`",
            runs_path.display()
        );
    }
    Ok(())
}

/// Makes `out` this sweep's folder: refuses a folder of another sweep, and a finished or
/// interrupted one unless resuming; removes a stale `summary.json`; writes `sweep.json`.
pub(crate) fn claim_folder(plan: &Plan, out: &Path, resume: bool) -> Result<(), String> {
    fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let record = plan.record_json();
    let record_path = out.join(RECORD_FILE);
    match fs::read_to_string(&record_path) {
        Ok(existing) if existing != record => {
            return Err(format!(
                "{} holds another sweep (its {RECORD_FILE} differs from this one's): choose another --out, or delete that folder",
                out.display()
            ));
        }
        Ok(_) => {}
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(format!("cannot read {}: {e}", record_path.display())),
    }
    let runs_path = out.join(RUNS_FILE);
    if runs_path.exists() && !resume {
        return Err(format!(
            "{} exists: pass --resume to continue that sweep (finished runs are kept), or choose another --out",
            runs_path.display()
        ));
    }
    let summary_path = out.join(SUMMARY_FILE);
    match fs::remove_file(&summary_path) {
        Ok(()) => {}
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(format!("cannot remove the stale {}: {e}", summary_path.display())),
    }
    write_file_atomic(&record_path, record.as_bytes()).map_err(|e| cannot_write(&record_path, &e))
}

/// Opens `runs.csv` for appending: a new file with its header, or an interrupted one cut
/// back to its last whole row. Returns the file and the first run still to do.
fn open_runs(
    plan: &Plan,
    path: &Path,
    runs: std::ops::Range<usize>,
) -> Result<(File, usize), String> {
    let header = runs_header(plan);
    if !path.exists() {
        let mut file = File::create(path).map_err(|e| cannot_write(path, &e))?;
        file.write_all(header.as_bytes()).map_err(|e| cannot_write(path, &e))?;
        return Ok((file, runs.start));
    }
    let text =
        fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let point = resume_point(plan, runs, &text).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut file = OpenOptions::new().write(true).open(path).map_err(|e| cannot_write(path, &e))?;
    let result = (|| -> io::Result<()> {
        // A row cut short by the kill is dropped and run again.
        file.set_len(point.valid_bytes as u64)?;
        file.seek(SeekFrom::End(0))?;
        if !point.has_header {
            file.write_all(header.as_bytes())?;
        }
        Ok(())
    })();
    result.map_err(|e| cannot_write(path, &e))?;
    Ok((file, point.next_index))
}

struct FolderSink<'a> {
    file: File,
    out: &'a Path,
    progress: Progress,
}

impl RunSink for FolderSink<'_> {
    fn trajectory(
        &mut self,
        index: usize,
        scenario: &Scenario,
        samples: &[Sample],
    ) -> io::Result<()> {
        let dir = self.out.join(TRAJECTORIES_DIR);
        fs::create_dir_all(&dir)?;
        let mut csv = Vec::with_capacity(samples.len() * 256);
        // Sweeps fly the built-in laws only, which record no extra columns.
        write_trajectory_csv(samples, &tmav_scenario::ExtraColumns::none(), &mut csv)?;
        write_file_atomic(&dir.join(format!("run-{index}.csv")), &csv)?;
        let mut spec = serde_json::to_string_pretty(&scenario.spec).map_err(io::Error::other)?;
        spec.push('\n');
        write_file_atomic(&dir.join(format!("run-{index}.scenario.json")), spec.as_bytes())
    }

    fn row(&mut self, _index: usize, line: &str) -> io::Result<()> {
        // One write of the whole row: no user-space buffer holds a finished run back.
        self.file.write_all(line.as_bytes())?;
        self.progress.advance();
        Ok(())
    }
}

/// A progress bar with the time left when stdout is a terminal; otherwise a line per tenth.
pub(crate) struct Progress {
    bar: Option<ProgressBar>,
    total: usize,
    done: usize,
    started: Instant,
    at_start: usize,
    next_tenth: usize,
}

impl Progress {
    pub(crate) fn new(total: usize, done: usize) -> Self {
        let bar = std::io::stdout().is_terminal().then(|| {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stdout());
            bar.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{wide_bar}] {pos}/{len} runs, {rate} runs/s, {eta} left",
                )
                .map(|style| {
                    style.with_key("rate", |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                        let _ = write!(w, "{:.0}", state.per_sec());
                    })
                })
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar.set_position(done as u64);
            bar.reset_eta();
            bar
        });
        let next_tenth = (done * 10 / total.max(1)) + 1;
        Self { bar, total, done, started: Instant::now(), at_start: done, next_tenth }
    }

    pub(crate) fn set(&mut self, done: usize) {
        self.done = done.min(self.total);
        if let Some(bar) = &self.bar {
            bar.set_position(self.done as u64);
        } else if self.total > 0 && self.done * 10 >= self.next_tenth * self.total {
            self.next_tenth = self.done * 10 / self.total + 1;
            let elapsed = self.started.elapsed().as_secs_f64();
            let rate = (self.done - self.at_start) as f64 / elapsed.max(1e-9);
            let left = (self.total - self.done) as f64 / rate.max(1e-9);
            println!(
                "  {:3.0} % ({}/{} runs, {elapsed:.1} s, about {left:.0} s left)",
                100.0 * self.done as f64 / self.total as f64,
                self.done,
                self.total
            );
        }
    }

    fn advance(&mut self) {
        self.set(self.done + 1);
    }

    pub(crate) fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
    }
}

pub(crate) fn cannot_write(path: &Path, e: &io::Error) -> String {
    format!("cannot write {}: {e}", path.display())
}

#[cfg(test)]
mod tests;
