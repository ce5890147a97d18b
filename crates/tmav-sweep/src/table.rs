//! The `runs.csv` format: one header line, then one line per run in index order.
//!
//! Columns: `index`, `repeat`, one column per axis (named by its path), `status` (`ok` or
//! `diverged`), one column per summary metric (empty where the metric is null or the run
//! diverged), and `failure` (the divergence message, quoted; empty for `ok`). Numbers are
//! written in Rust's shortest round-trip form, so equal results give equal bytes and read
//! back to the same `f64`. Wall-clock times are not written: the file depends only on the
//! sweep, never on the machine, the thread count or the shard.

use serde::de::{Deserializer, MapAccess, Visitor};
use serde_json::Value;
use tmav_scenario::{RunError, Summary};

use crate::error::SweepError;
use crate::plan::{Plan, RunPoint};

/// Fields of [`Summary`] that are not per-run results: the name is the base scenario's,
/// the step counts follow from the scenario, and the wall time differs between identical
/// runs (keeping it would break byte-identical output).
const NOT_METRICS: [&str; 6] = ["name", "dt", "duration", "steps", "samples", "wall_time_s"];

/// The run outcomes `status` can hold.
pub(crate) const STATUS_OK: &str = "ok";
pub(crate) const STATUS_DIVERGED: &str = "diverged";

/// A summary's metric fields in declaration order (numbers, booleans as 0/1, and nulls).
pub(crate) fn metric_fields(summary: &Summary) -> Result<Vec<(String, Value)>, String> {
    struct Fields(Vec<(String, Value)>);
    struct FieldsVisitor;
    impl<'de> Visitor<'de> for FieldsVisitor {
        type Value = Fields;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("a summary object")
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Fields, A::Error> {
            let mut fields = Vec::new();
            while let Some(entry) = map.next_entry::<String, Value>()? {
                fields.push(entry);
            }
            Ok(Fields(fields))
        }
    }
    impl<'de> serde::Deserialize<'de> for Fields {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            deserializer.deserialize_map(FieldsVisitor)
        }
    }
    // Through text, because serde_json's `Value` map sorts its keys and the struct order reads better.
    let text = serde_json::to_string(summary).map_err(|e| e.to_string())?;
    let Fields(fields) = serde_json::from_str(&text).map_err(|e| e.to_string())?;
    Ok(fields
        .into_iter()
        .filter(|(name, value)| {
            !NOT_METRICS.contains(&name.as_str())
                && matches!(value, Value::Number(_) | Value::Null | Value::Bool(_))
        })
        .collect())
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Outcome {
    Finished(Box<Summary>),
    Diverged(RunError),
}

/// The header line of `runs.csv`, with its newline.
#[must_use]
pub fn runs_header(plan: &Plan) -> String {
    let mut line = String::from("index,repeat");
    for path in plan.axis_paths() {
        line.push(',');
        line.push_str(path);
    }
    line.push_str(",status");
    for name in plan.metric_names() {
        line.push(',');
        line.push_str(name);
    }
    line.push_str(",failure\n");
    line
}

/// Columns before `failure`.
fn fixed_columns(plan: &Plan) -> usize {
    3 + plan.axis_paths().count() + plan.metric_names().len()
}

/// One run's line, with its newline.
pub(crate) fn format_row(
    plan: &Plan,
    point: &RunPoint,
    outcome: &Outcome,
) -> Result<String, String> {
    use std::fmt::Write;
    let mut line = String::with_capacity(512);
    let _ = write!(line, "{},{}", point.index, point.repeat);
    for value in &point.values {
        let _ = write!(line, ",{value}");
    }
    match outcome {
        Outcome::Finished(summary) => {
            line.push_str(",ok");
            let fields = metric_fields(summary)?;
            if fields.len() != plan.metric_names().len()
                || fields.iter().zip(plan.metric_names()).any(|((a, _), b)| a != b)
            {
                return Err("a run's summary has other metrics than the base scenario's".into());
            }
            for (_, value) in &fields {
                line.push(',');
                match value {
                    Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
                        (Some(u), _, _) => {
                            let _ = write!(line, "{u}");
                        }
                        (None, Some(i), _) => {
                            let _ = write!(line, "{i}");
                        }
                        (None, None, Some(f)) => {
                            let _ = write!(line, "{f}");
                        }
                        (None, None, None) => {}
                    },
                    Value::Bool(b) => line.push(if *b { '1' } else { '0' }),
                    _ => {}
                }
            }
            line.push_str(",\n");
        }
        Outcome::Diverged(error) => {
            line.push_str(",diverged");
            for _ in plan.metric_names() {
                line.push(',');
            }
            line.push_str(",\"");
            // RFC 4180 quoting; a line break would split the row, so none is kept.
            line.push_str(&error.to_string().replace('"', "\"\"").replace(['\n', '\r'], " "));
            line.push_str("\"\n");
        }
    }
    Ok(line)
}

/// One parsed line of `runs.csv`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Row<'a> {
    pub(crate) index: usize,
    /// Every column before `failure`, as text.
    pub(crate) cells: Vec<&'a str>,
}

/// Parses one line (without its newline). Checks the column count, the index and the
/// status; the numbers are read where they are used.
pub(crate) fn parse_row<'a>(plan: &Plan, line: &'a str) -> Result<Row<'a>, String> {
    let fixed = fixed_columns(plan);
    // `failure` is last and the only column that may hold commas (quoted): split off the rest.
    let cells: Vec<&str> = line.splitn(fixed + 1, ',').collect();
    if cells.len() != fixed + 1 {
        return Err(format!("has {} columns, the header {}", cells.len(), fixed + 1));
    }
    let failure = cells[fixed];
    if failure.contains(',') && !(failure.starts_with('"') && failure.ends_with('"')) {
        return Err(format!("has more than {} columns", fixed + 1));
    }
    let index =
        cells[0].parse().map_err(|_| format!("index {:?} is not a whole number", cells[0]))?;
    let status = cells[2 + plan.axis_paths().count()];
    if status != STATUS_OK && status != STATUS_DIVERGED {
        return Err(format!("status {status:?} is neither {STATUS_OK:?} nor {STATUS_DIVERGED:?}"));
    }
    let mut cells = cells;
    cells.truncate(fixed);
    Ok(Row { index, cells })
}

/// Where a `runs.csv` left by an interrupted run stops being trustworthy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ResumePoint {
    /// Bytes of the file to keep: the header and every complete row. A partial last line
    /// (the process was killed while writing it) lies beyond and is to be cut off.
    pub valid_bytes: usize,
    /// Whether the header is complete (if not, `valid_bytes` is 0 and it is to be rewritten).
    pub has_header: bool,
    /// The first run index not yet written.
    pub next_index: usize,
}

/// Reads the `runs.csv` of an interrupted run of `plan` over `runs` (the shard's range).
/// Rows must be exactly the first runs of the range in order, as [`crate::execute()`] writes
/// them; anything else means the file belongs to another sweep and is refused.
pub fn resume_point(
    plan: &Plan,
    runs: std::ops::Range<usize>,
    text: &str,
) -> Result<ResumePoint, SweepError> {
    let header = runs_header(plan);
    if !text.starts_with(&header) {
        if header.starts_with(text) {
            return Ok(ResumePoint { valid_bytes: 0, has_header: false, next_index: runs.start });
        }
        let found = text.lines().next().unwrap_or("");
        return Err(SweepError::new(
            "runs.csv line 1",
            format!(
                "is not the header this sweep writes, so the file belongs to another sweep: expected {:?}, found {found:?}",
                header.trim_end()
            ),
        ));
    }
    let mut valid_bytes = header.len();
    let mut next_index = runs.start;
    let mut rest = &text[header.len()..];
    let mut line_number = 1;
    while let Some(end) = rest.find('\n') {
        line_number += 1;
        let line = &rest[..end];
        let at = || format!("runs.csv line {line_number}");
        let row = parse_row(plan, line).map_err(|rule| SweepError::new(at(), rule))?;
        if row.index != next_index || next_index >= runs.end {
            return Err(SweepError::new(
                at(),
                format!(
                    "holds run {}, where this sweep (runs {}..{}) writes run {next_index}",
                    row.index, runs.start, runs.end
                ),
            ));
        }
        check_kept_row(plan, &row).map_err(|rule| SweepError::new(at(), rule))?;
        next_index += 1;
        valid_bytes += end + 1;
        rest = &rest[end + 1..];
    }
    Ok(ResumePoint { valid_bytes, has_header: true, next_index })
}

/// A row `--resume` keeps must be one this sweep wrote: its repeat and axis values those of
/// the run (to the byte), and every metric a number or empty. Checked before anything runs,
/// so a damaged file is refused at once rather than by `summary.json` after the rest ran.
fn check_kept_row(plan: &Plan, row: &Row<'_>) -> Result<(), String> {
    let point = plan.point(row.index);
    let repeat = point.repeat.to_string();
    let expected = std::iter::once(("repeat", repeat))
        .chain(plan.axis_paths().zip(point.values.iter().map(f64::to_string)));
    for ((name, value), cell) in expected.zip(&row.cells[1..]) {
        if *cell != value {
            return Err(format!(
                "{name} = {cell:?}, where this sweep's run {} has {value}: the row is not this sweep's",
                row.index
            ));
        }
    }
    let metrics = plan.metric_names().iter().zip(&row.cells[3 + plan.axis_paths().count()..]);
    for (name, cell) in metrics {
        if !cell.is_empty() && cell.parse::<f64>().is_err() {
            return Err(format!("{name} = {cell:?} is not a number"));
        }
    }
    Ok(())
}
