//! `merge`: joins the shard folders of one sweep into the folder of the whole sweep.

use std::fs::{self, File};
use std::io::{BufReader, BufWriter};
use std::path::{Path, PathBuf};

use tmav_sweep::{Plan, merge_runs, summarize};

use crate::count::count;
use crate::output::{PartialFile, write_file_atomic};
use crate::sweep::{
    RECORD_FILE, RUNS_FILE, SHARD_FILE, SUMMARY_FILE, TRAJECTORIES_DIR, cannot_write,
};

/// `merge`'s arguments.
#[derive(Debug, PartialEq)]
pub(crate) struct MergeArgs {
    pub(crate) shards: Vec<PathBuf>,
    pub(crate) out: PathBuf,
    /// Whether to draw the sweep's plots beside `runs.csv` (`--no-plots` leaves them out).
    pub(crate) plots: bool,
}

pub(crate) fn parse_args(rest: &[String]) -> Result<MergeArgs, String> {
    let mut shards = Vec::new();
    let mut out = None;
    let mut plots = true;
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        match arg.as_str() {
            "--out" => out = Some(PathBuf::from(iter.next().ok_or("merge: --out needs a folder")?)),
            "--no-plots" => plots = false,
            flag if flag.starts_with("--") => return Err(format!("merge: unknown flag {flag}")),
            dir => shards.push(PathBuf::from(dir)),
        }
    }
    if shards.is_empty() {
        return Err(
            "merge: needs the shard folders, as in `cargo xtask merge DIR/shards/* --out DIR`"
                .into(),
        );
    }
    let out = out.ok_or("merge: needs --out DIR, the folder of the whole sweep")?;
    Ok(MergeArgs { shards, out, plots })
}

fn read(path: &Path) -> Result<String, String> {
    fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

pub(crate) fn run(args: MergeArgs) -> Result<(), String> {
    let record = read(&args.shards[0].join(RECORD_FILE))?;
    for shard in &args.shards[1..] {
        if read(&shard.join(RECORD_FILE))? != record {
            return Err(format!(
                "{} and {} hold different sweeps (their {RECORD_FILE} differ)",
                args.shards[0].display(),
                shard.display()
            ));
        }
    }
    let plan = Plan::from_record_json(&record).map_err(|errors| {
        let lines: Vec<String> = errors.iter().map(ToString::to_string).collect();
        format!("{}: {RECORD_FILE} is refused:\n  {}", args.shards[0].display(), lines.join("\n  "))
    })?;
    let out = &args.out;
    let created = !out.exists();
    fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let out_canonical =
        out.canonicalize().map_err(|e| format!("cannot resolve {}: {e}", out.display()))?;
    for shard in &args.shards {
        if shard.canonicalize().is_ok_and(|s| s == out_canonical) {
            return Err(format!(
                "--out {} is one of the shards: write the whole sweep elsewhere",
                out.display()
            ));
        }
    }
    if out.join(SHARD_FILE).exists() {
        return Err(format!("{} holds a shard: write the whole sweep elsewhere", out.display()));
    }
    match fs::read_to_string(out.join(RECORD_FILE)) {
        Ok(existing) if existing != record => {
            return Err(format!(
                "{} holds another sweep (its {RECORD_FILE} differs)",
                out.display()
            ));
        }
        _ => {}
    }
    let summary_path = out.join(SUMMARY_FILE);
    if summary_path.exists() {
        fs::remove_file(&summary_path)
            .map_err(|e| format!("cannot remove the stale {}: {e}", summary_path.display()))?;
    }
    let mut readers = Vec::with_capacity(args.shards.len());
    for shard in &args.shards {
        let path = shard.join(RUNS_FILE);
        let file = File::open(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        readers.push((shard.display().to_string(), BufReader::new(file)));
    }
    // The merged rows go to a hidden file renamed into place only once complete.
    let runs_path = out.join(RUNS_FILE);
    let merged = (|| {
        let partial = PartialFile::create(&runs_path).map_err(|e| cannot_write(&runs_path, &e))?;
        let mut writer = BufWriter::new(partial.file());
        merge_runs(&plan, readers, &mut writer).map_err(|e| e.to_string())?;
        writer.into_inner().map_err(|e| cannot_write(partial.path(), e.error()))?;
        let summary = summarize(&plan, || File::open(partial.path()).map(BufReader::new))
            .map_err(|e| e.to_string())?;
        Ok::<_, String>((partial, summary))
    })();
    let (partial, summary) = match merged {
        Ok(merged) => merged,
        Err(e) => {
            if created {
                // Only if still empty: nothing but the partial file was put there.
                let _ = fs::remove_dir(out);
            }
            return Err(e);
        }
    };
    let mut copied = 0;
    for shard in &args.shards {
        let dir = shard.join(TRAJECTORIES_DIR);
        let Ok(entries) = fs::read_dir(&dir) else { continue };
        let target = out.join(TRAJECTORIES_DIR);
        fs::create_dir_all(&target)
            .map_err(|e| format!("cannot create {}: {e}", target.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
            let name = entry.file_name();
            if name.to_string_lossy().starts_with('.') {
                continue;
            }
            let bytes = fs::read(entry.path())
                .map_err(|e| format!("cannot read {}: {e}", entry.path().display()))?;
            let path = target.join(&name);
            write_file_atomic(&path, &bytes).map_err(|e| cannot_write(&path, &e))?;
            copied += 1;
        }
    }
    let record_path = out.join(RECORD_FILE);
    write_file_atomic(&record_path, record.as_bytes())
        .map_err(|e| cannot_write(&record_path, &e))?;
    partial.commit().map_err(|e| cannot_write(&runs_path, &e))?;
    write_file_atomic(&summary_path, summary.as_bytes())
        .map_err(|e| cannot_write(&summary_path, &e))?;
    // After summary.json, as a sweep on one machine does.
    let plots = if args.plots { crate::sweep_plots::write_plots(out)? } else { Vec::new() };
    println!(
        "merged {}, {}, into {}{} and {}",
        count(args.shards.len(), "shard"),
        count(plan.run_count(), "run"),
        out.display(),
        if copied > 0 { format!(" ({})", count(copied, "trajectory file")) } else { String::new() },
        count(plots.len(), "plot")
    );
    Ok(())
}
