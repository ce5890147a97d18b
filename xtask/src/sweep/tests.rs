//! `sweep` and `merge` flags.

use std::path::PathBuf;

use tmav_sweep::Shard;

use super::{SlurmArgs, SweepArgs, parse_args};

fn args(text: &str) -> Vec<String> {
    text.split_whitespace().map(str::to_owned).collect()
}

#[test]
fn a_sweep_file_alone_takes_the_defaults() {
    assert_eq!(
        parse_args(&args("s.json")),
        Ok(SweepArgs {
            spec: PathBuf::from("s.json"),
            out: None,
            threads: 0,
            resume: false,
            shard: Shard::WHOLE,
            slurm: None,
            plots: true,
        })
    );
}

#[test]
fn every_flag_is_read() {
    let shard = Shard::new(2, 5).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        parse_args(&args("--threads 3 s.json --resume --out o --shard 2/5 --no-plots")),
        Ok(SweepArgs {
            spec: PathBuf::from("s.json"),
            out: Some(PathBuf::from("o")),
            threads: 3,
            resume: true,
            shard,
            slurm: None,
            plots: false,
        })
    );
    let slurm = parse_args(&args("s.json --slurm 8 --wait")).map(|a| a.slurm);
    assert_eq!(slurm, Ok(Some(SlurmArgs { tasks: 8, submit: true, wait: true })));
    let slurm = parse_args(&args("s.json --slurm 8 --no-submit")).map(|a| a.slurm);
    assert_eq!(slurm, Ok(Some(SlurmArgs { tasks: 8, submit: false, wait: false })));
}

#[test]
fn contradictory_or_malformed_flags_are_refused_with_the_reason() {
    let refused = |text: &str| parse_args(&args(text)).err().unwrap_or_default();
    assert!(refused("").contains("needs a sweep file"));
    assert!(refused("a.json b.json").contains("one sweep file at a time"));
    assert!(refused("s.json --threads 0").contains("--threads needs a whole number >= 1"));
    assert!(refused("s.json --threads").contains("--threads needs a number of threads"));
    assert!(refused("s.json --shard 0/2").contains("--shard: shard 0/2 does not exist"));
    assert!(refused("s.json --slurm 0").contains("--slurm needs the number of array tasks"));
    assert!(refused("s.json --slurm 4 --shard 1/4").contains("leave out --shard"));
    assert!(
        refused("s.json --slurm 4 --no-submit --wait").contains("--wait needs a submitted job")
    );
    assert!(refused("s.json --wait").contains("go with --slurm TASKS"));
    assert!(refused("s.json --fast").contains("unknown flag --fast"));
}

#[test]
fn merge_needs_shards_and_an_output_folder() {
    let parsed = crate::merge::parse_args(&args("a b --out c"));
    assert_eq!(
        parsed,
        Ok(crate::merge::MergeArgs {
            shards: vec![PathBuf::from("a"), PathBuf::from("b")],
            out: PathBuf::from("c"),
            plots: true
        })
    );
    assert!(
        crate::merge::parse_args(&args("--out c"))
            .is_err_and(|e| e.contains("needs the shard folders"))
    );
    assert!(crate::merge::parse_args(&args("a b")).is_err_and(|e| e.contains("needs --out DIR")));
}
