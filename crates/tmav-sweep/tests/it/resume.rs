//! A sweep killed at any point resumes to the same bytes: rows are whole, in order, and a
//! partial last row is dropped and run again.

use tmav_sweep::{Shard, resume_point, runs_header};

use crate::support::{full_runs_csv, mixed_sweep, runs_csv};

/// Cuts the finished file at `cut` bytes (a kill while writing), resumes, and compares.
#[test]
fn resuming_after_a_kill_at_any_point_gives_the_uninterrupted_file() {
    let plan = mixed_sweep();
    let full = full_runs_csv(&plan, 2);
    let header = runs_header(&plan).len();
    let row_ends: Vec<usize> = full.match_indices('\n').map(|(i, _)| i + 1).collect();
    // Every kind of place: nothing written, inside the header, after it, inside a row, at a
    // row's end, one byte before the end, and after everything.
    let cuts = [
        0,
        7,
        header - 1,
        header,
        header + 5,
        row_ends[1] - 1,
        row_ends[1],
        row_ends[4] + 30,
        full.len() - 1,
        full.len(),
    ];
    for cut in cuts {
        let written = &full[..cut];
        let point = resume_point(&plan, 0..plan.run_count(), written)
            .unwrap_or_else(|e| panic!("cut at {cut}: {e}"));
        let mut resumed = if point.has_header {
            written[..point.valid_bytes].to_owned()
        } else {
            runs_header(&plan)
        };
        let rest = runs_csv(&plan, point.next_index..plan.run_count(), 3);
        resumed.push_str(&rest[header..]);
        assert_eq!(resumed, full, "cut at byte {cut}");
        let expected_done = row_ends.iter().filter(|&&end| end <= cut).count().saturating_sub(1);
        assert_eq!(point.next_index, expected_done, "cut at byte {cut}");
    }
}

#[test]
fn a_shard_resumes_within_its_own_runs() {
    let plan = mixed_sweep();
    let shard = Shard::new(2, 3).unwrap_or_else(|e| panic!("{e}"));
    let runs = shard.runs(plan.run_count());
    let full = runs_csv(&plan, runs.clone(), 2);
    let cut = full.match_indices('\n').nth(1).map_or(0, |(i, _)| i + 1);
    let point = resume_point(&plan, runs.clone(), &full[..cut]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(point.next_index, runs.start + 1);
    // The rows of another shard are not this shard's.
    let other = runs_csv(&plan, 0..runs.start, 1);
    let error = resume_point(&plan, runs, &other).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("runs.csv line 2: holds run 0"), "{error}");
}

#[test]
fn a_file_of_another_sweep_is_refused() {
    let plan = mixed_sweep();
    let full = full_runs_csv(&plan, 2);
    let foreign = full.replacen("index,repeat", "index,rep", 1);
    let error =
        resume_point(&plan, 0..8, &foreign).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.starts_with("runs.csv line 1: is not the header this sweep writes"), "{error}");
    // A row missing in the middle: not a file this sweep wrote.
    let mut lines: Vec<&str> = full.lines().collect();
    lines.remove(3);
    let gapped = lines.join("\n") + "\n";
    let error = resume_point(&plan, 0..8, &gapped).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(
        error.contains("line 4: holds run 3, where this sweep (runs 0..8) writes run 2"),
        "{error}"
    );
    // A damaged complete row.
    let damaged = full.replacen(",ok,", ",fine,", 1);
    let error =
        resume_point(&plan, 0..8, &damaged).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("line 2: status \"fine\""), "{error}");
}

/// A complete row with a damaged number, or with another run's axis values, was once kept by
/// `--resume`, which ran every run left and only then failed in `summary.json`. It is now
/// refused before anything runs, naming the line and the column.
#[test]
fn a_kept_row_must_hold_this_sweeps_values_and_numbers() {
    let plan = mixed_sweep();
    let full = full_runs_csv(&plan, 2);
    let header = runs_header(&plan).len();
    let row_ends: Vec<usize> = full.match_indices('\n').map(|(i, _)| i + 1).collect();
    // Row 1 (line 3): its first metric, rms_error, made text.
    let line3 = &full[row_ends[1]..row_ends[2]];
    let ok_at = line3.find(",ok,").map_or(0, |i| i + 4);
    let damaged = format!("{}{}x{}", &full[..row_ends[1]], &line3[..ok_at], &line3[ok_at + 1..]);
    let error =
        resume_point(&plan, 0..8, &damaged).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.starts_with("runs.csv line 3: rms_error = \"x"), "{error}");
    // Run 0's row with run 1's repeat and draw (the uniform mass is the second axis column).
    let mut lines: Vec<String> = full[header..].lines().map(str::to_owned).collect();
    let mut cells: Vec<String> = lines[0].split(',').map(str::to_owned).collect();
    let run1: Vec<&str> = lines[1].split(',').collect();
    cells[3] = run1[3].to_owned();
    lines[0] = cells.join(",");
    let swapped = format!("{}{}\n", &full[..header], lines.join("\n"));
    let error =
        resume_point(&plan, 0..8, &swapped).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(
        error.starts_with("runs.csv line 2: vehicle.mass = ")
            && error.contains("the row is not this sweep's"),
        "{error}"
    );
    // The untouched file is still accepted whole.
    let point = resume_point(&plan, 0..8, &full).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(point.next_index, 8);
}
