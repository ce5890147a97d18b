//! `sweep --slurm TASKS`: a sweep as a Slurm job array (one shard per array task, each with
//! many runs) plus a merge job that runs once every task succeeded. The scripts are written
//! to `DIR/slurm/` so they can be read, edited and resubmitted by hand (docs/cluster.md).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use tmav_sweep::{Plan, Shard};

use crate::count::count;
use crate::output::write_file_atomic;
use crate::sweep::{
    Progress, RUNS_FILE, SUMMARY_FILE, SlurmArgs, SweepArgs, cannot_write, claim_folder,
    default_out,
};

/// How often `--wait` asks the controller (SLURM.md: `sbatch --wait` polls far more coarsely).
const POLL: Duration = Duration::from_millis(500);

/// Consecutive failed `squeue` calls `--wait` tolerates (a busy controller) before giving up.
const MAX_POLL_FAILURES: usize = 20;

fn quote(text: &str) -> String {
    format!("'{}'", text.replace('\'', "'\\''"))
}

fn text_of(path: &Path) -> Result<&str, String> {
    path.to_str()
        .ok_or_else(|| format!("{} is not valid UTF-8, which the job scripts need", path.display()))
}

fn shard_dir(out: &Path, shard: Shard) -> PathBuf {
    out.join("shards").join(format!("shard-{}-of-{}", shard.index(), shard.count()))
}

pub(crate) fn submit(plan: &Plan, args: &SweepArgs, slurm: &SlurmArgs) -> Result<(), String> {
    let tasks = slurm.tasks;
    if tasks > plan.run_count() {
        return Err(format!(
            "sweep: --slurm {tasks}: the sweep has only {}; use at most that many tasks",
            count(plan.run_count(), "run")
        ));
    }
    let out = args.out.clone().unwrap_or_else(|| default_out(plan));
    claim_folder(plan, &out, args.resume)?;
    let out = out.canonicalize().map_err(|e| format!("cannot resolve {}: {e}", out.display()))?;
    let spec = args
        .spec
        .canonicalize()
        .map_err(|e| format!("cannot resolve {}: {e}", args.spec.display()))?;
    let exe = std::env::current_exe().map_err(|e| format!("cannot find the xtask binary: {e}"))?;
    let out_text = text_of(&out)?;
    if out_text.contains(|c: char| c.is_whitespace() || c == '%') {
        return Err(format!(
            "{out_text}: Slurm's #SBATCH --output cannot take a path with spaces or '%'; choose another --out"
        ));
    }
    let threads = args.threads.max(1);
    let slurm_dir = out.join("slurm");
    let logs = slurm_dir.join("logs");
    fs::create_dir_all(&logs).map_err(|e| format!("cannot create {}: {e}", logs.display()))?;
    let name = &plan.spec().name;
    let (exe, spec) = (quote(text_of(&exe)?), quote(text_of(&spec)?));
    let shards_root = quote(text_of(&out.join("shards"))?);

    let array = format!(
        "#!/bin/bash
# Written by `cargo xtask sweep ... --slurm {tasks}`: sweep {name:?}, {runs} runs, as {tasks} array
# tasks, one shard each. --resume lets a requeued or resubmitted task continue where it stopped.
#SBATCH --job-name=tmav-{name}
#SBATCH --array=1-{tasks}
#SBATCH --cpus-per-task={threads}
#SBATCH --output={out_text}/slurm/logs/shard-%a.log
#SBATCH --open-mode=append
set -euo pipefail
shard=${{SLURM_ARRAY_TASK_ID:?submit this script with sbatch}}
exec {exe} sweep {spec} \\
    --out {shards_root}/shard-\"$shard\"-of-{tasks} \\
    --shard \"$shard/{tasks}\" --threads \"${{SLURM_CPUS_PER_TASK:-{threads}}}\" --resume
",
        runs = plan.run_count()
    );
    let shard_list: Vec<String> = (1..=tasks)
        .map(|k| Shard::new(k, tasks).map(|s| shard_dir(&out, s)))
        .collect::<Result<Vec<_>, _>>()?
        .iter()
        .map(|dir| text_of(dir).map(quote))
        .collect::<Result<_, _>>()?;
    let merge = format!(
        "#!/bin/bash
# Written by `cargo xtask sweep ... --slurm {tasks}`: joins the {tasks} shards of sweep {name:?}
# into {out_text} once every array task succeeded.
#SBATCH --job-name=tmav-{name}-merge
#SBATCH --cpus-per-task=1
#SBATCH --output={out_text}/slurm/logs/merge.log
#SBATCH --open-mode=append
set -euo pipefail
exec {exe} merge \\
    {} \\
    --out {}{}
",
        shard_list.join(" \\\n    "),
        quote(out_text),
        // `sweep --slurm --no-plots`: the merge is where a Slurm sweep's plots are drawn.
        if args.plots { "" } else { " --no-plots" }
    );
    let array_path = slurm_dir.join("array.sh");
    let merge_path = slurm_dir.join("merge.sh");
    for (path, text) in [(&array_path, &array), (&merge_path, &merge)] {
        write_file_atomic(path, text.as_bytes()).map_err(|e| cannot_write(path, &e))?;
    }
    if !slurm.submit {
        println!(
            "wrote {} and {}\nsubmit them with:\n  id=$(sbatch --parsable {})\n  sbatch --dependency=afterok:${{id%%;*}} --kill-on-invalid-dep=yes {}",
            array_path.display(),
            merge_path.display(),
            array_path.display(),
            merge_path.display()
        );
        return Ok(());
    }

    let (array_text, merge_text) = (text_of(&array_path)?, text_of(&merge_path)?);
    let array_id = sbatch(&[array_text]).map_err(|reason| {
        format!(
            "sweep: --slurm: nothing was submitted: {reason}\n  the job scripts were written to {} and are kept; submit them by hand once Slurm is reachable:\n    id=$(sbatch --parsable {array_text})\n    sbatch --dependency=afterok:${{id%%;*}} --kill-on-invalid-dep=yes {merge_text}\n  or run this command again (it rewrites the same scripts)",
            slurm_dir.display()
        )
    })?;
    let dependency = format!("--dependency=afterok:{array_id}");
    let merge_id =
        sbatch(&[&dependency, "--kill-on-invalid-dep=yes", merge_text]).map_err(|reason| {
            format!(
                "sweep: --slurm: the job array {array_id} was submitted, but not the merge job: {reason}\n  submit the merge by hand:\n    sbatch {dependency} --kill-on-invalid-dep=yes {merge_text}\n  or cancel the array: scancel {array_id}"
            )
        })?;
    println!(
        "submitted sweep {name}: {} as job array {array_id} ({}, {threads} CPU each), merge job {merge_id}\n  logs: {}\n  result: {}/{{{RUNS_FILE},{SUMMARY_FILE}}}",
        count(plan.run_count(), "run"),
        count(tasks, "task"),
        logs.display(),
        out.display()
    );
    if !slurm.wait {
        println!("  watch: squeue -j {array_id},{merge_id}");
        return Ok(());
    }
    wait_for(plan, &out, tasks, &array_id, &merge_id)
}

/// Runs `sbatch --parsable ARGS` and returns the job id, or why it failed in a line.
fn sbatch(args: &[&str]) -> Result<String, String> {
    let output = Command::new("sbatch").arg("--parsable").args(args).output().map_err(|e| {
        format!(
            "cannot run sbatch: {e} (is Slurm's client installed, and SLURM_CONF set if needed?)"
        )
    })?;
    if !output.status.success() {
        return Err(sbatch_failure(&String::from_utf8_lossy(&output.stderr)));
    }
    // `--parsable` prints `ID` or `ID;CLUSTER`.
    let text = String::from_utf8_lossy(&output.stdout);
    let id = text.trim().split(';').next().unwrap_or("").to_owned();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(format!("sbatch printed no job id: {:?}", text.trim()));
    }
    Ok(id)
}

/// sbatch's error in one line: its last line, which says what failed (the lines before it
/// are the steps that led there, such as each DNS lookup tried), with a hint when sbatch
/// found no cluster at all.
fn sbatch_failure(stderr: &str) -> String {
    let last = stderr.lines().map(str::trim).rfind(|line| !line.is_empty()).unwrap_or("");
    let last = last.strip_prefix("sbatch: ").unwrap_or(last);
    let reason =
        last.strip_prefix("fatal: ").or_else(|| last.strip_prefix("error: ")).unwrap_or(last);
    let reason = if reason.is_empty() { "no message" } else { reason };
    if reason.contains("configuration source") || stderr.contains("DNS SRV lookup failed") {
        format!(
            "sbatch failed: {reason} (no Slurm cluster is reachable from here: no slurm.conf and no DNS record of a controller; submit from the cluster's login node, or set SLURM_CONF)"
        )
    } else {
        format!("sbatch failed: {reason}")
    }
}

/// Rows written so far by the shards, read incrementally (only the bytes added since the
/// last look), so watching a large sweep costs little.
struct ShardRows {
    files: Vec<(PathBuf, u64, usize)>,
}

impl ShardRows {
    fn count(&mut self) -> usize {
        use std::io::{Read, Seek, SeekFrom};
        let mut total = 0;
        for (path, offset, lines) in &mut self.files {
            if let Ok(mut file) = fs::File::open(&*path) {
                let len = file.metadata().map_or(0, |m| m.len());
                if len < *offset {
                    // Cut back by a resumed task: count again.
                    (*offset, *lines) = (0, 0);
                }
                let mut added = Vec::new();
                if file.seek(SeekFrom::Start(*offset)).is_ok()
                    && file.read_to_end(&mut added).is_ok()
                {
                    *offset += added.len() as u64;
                    *lines += added.iter().filter(|&&b| b == b'\n').count();
                }
            }
            // The first line is the header.
            total += lines.saturating_sub(1);
        }
        total
    }
}

/// Polls `squeue` until both jobs left the queue, showing the rows written, then checks
/// that the merge produced the summary; on failure, names the failed tasks and their logs.
fn wait_for(
    plan: &Plan,
    out: &Path,
    tasks: usize,
    array_id: &str,
    merge_id: &str,
) -> Result<(), String> {
    let mut rows = ShardRows {
        files: (1..=tasks)
            .filter_map(|k| Shard::new(k, tasks).ok())
            .map(|s| (shard_dir(out, s).join(RUNS_FILE), 0, 0))
            .collect(),
    };
    let mut progress = Progress::new(plan.run_count(), 0);
    let started = Instant::now();
    let mut failures = 0;
    loop {
        let output = Command::new("squeue")
            .args(["-h", "-j", &format!("{array_id},{merge_id}"), "-o", "%i %T"])
            .output();
        match output {
            Ok(o) if o.status.success() => {
                failures = 0;
                if String::from_utf8_lossy(&o.stdout).trim().is_empty() {
                    break;
                }
            }
            // Jobs purged from the controller's memory are reported as invalid: they are done.
            Ok(o) if String::from_utf8_lossy(&o.stderr).contains("Invalid job id") => break,
            other => {
                failures += 1;
                if failures > MAX_POLL_FAILURES {
                    let reason = match other {
                        Ok(o) => String::from_utf8_lossy(&o.stderr).trim().to_owned(),
                        Err(e) => e.to_string(),
                    };
                    return Err(format!(
                        "squeue keeps failing ({reason}); the jobs may still run: squeue -j {array_id},{merge_id}"
                    ));
                }
            }
        }
        progress.set(rows.count());
        std::thread::sleep(POLL);
    }
    progress.set(rows.count());
    progress.finish();
    let seconds = started.elapsed().as_secs_f64();
    if out.join(SUMMARY_FILE).exists() {
        println!("done in {seconds:.1} s: {}/{RUNS_FILE} and {SUMMARY_FILE}", out.display());
        return Ok(());
    }
    let mut problems = Vec::new();
    for id in [array_id, merge_id] {
        if let Ok(o) = Command::new("scontrol").args(["-o", "show", "job", id]).output() {
            for line in String::from_utf8_lossy(&o.stdout).lines() {
                let field = |key: &str| {
                    line.split_whitespace()
                        .find_map(|f| f.strip_prefix(key))
                        .unwrap_or("?")
                        .to_owned()
                };
                let state = field("JobState=");
                if state != "COMPLETED" {
                    let task = field("ArrayTaskId=");
                    let log = if id == merge_id {
                        "merge.log".to_owned()
                    } else {
                        format!("shard-{task}.log")
                    };
                    problems.push(format!(
                        "job {id}{}: {state} (exit code {}), log {}/slurm/logs/{log}",
                        if id == merge_id { String::new() } else { format!(" task {task}") },
                        field("ExitCode="),
                        out.display()
                    ));
                }
            }
        }
    }
    if problems.is_empty() {
        problems.push(format!("see the logs in {}/slurm/logs", out.display()));
    }
    Err(format!(
        "the sweep did not complete ({seconds:.1} s): no {SUMMARY_FILE} was written\n  {}",
        problems.join("\n  ")
    ))
}
