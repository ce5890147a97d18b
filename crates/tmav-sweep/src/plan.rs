//! A validated sweep: the axes resolved against the base scenario, the run count, and each
//! run's values and scenario as pure functions of its index.

use std::collections::BTreeSet;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use tmav_scenario::{Recording, Scenario, ScenarioSpec};

use crate::draw;
use crate::error::SweepError;
use crate::field_path::{FieldPath, NumberKind};
use crate::spec::{AxisSpec, ListAxis, NormalAxis, RangeAxis, SweepSpec, UniformAxis};
use crate::table;

/// Most runs a sweep may hold, so a typo in a count is refused instead of running for years.
pub const MAX_RUNS: usize = 100_000_000;

/// Refused runs reported one by one; past this, the rest are counted.
const MAX_RUN_ERRORS: usize = 20;

/// How one axis produces its values.
#[derive(Clone, Debug, PartialEq)]
enum AxisValues {
    /// A list's values, as many as the file holds.
    List(Vec<f64>),
    /// A range's values, computed when asked for: the count comes from the file and may be
    /// absurd (1e15), so nothing is allocated by it, and the run-count limit refuses it.
    Range {
        start: f64,
        end: f64,
        count: usize,
    },
    Uniform {
        low: f64,
        high: f64,
    },
    Normal {
        mean: f64,
        std_dev: f64,
    },
}

impl AxisValues {
    /// The number of grid values; `None` for a random axis.
    fn grid_len(&self) -> Option<usize> {
        match self {
            AxisValues::List(values) => Some(values.len()),
            AxisValues::Range { count, .. } => Some(*count),
            AxisValues::Uniform { .. } | AxisValues::Normal { .. } => None,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Axis {
    path: FieldPath,
    kind: NumberKind,
    values: AxisValues,
}

/// One run's place in the sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct RunPoint {
    /// The run's index, `0..run_count`.
    pub index: usize,
    /// Which repeat of its grid point, `0..repeats`.
    pub repeat: usize,
    /// The value of each axis, in the order of the sweep file's `axes`.
    pub values: Vec<f64>,
}

/// A sweep checked against its base scenario, ready to run: every axis path names a number
/// of the base scenario, and every run's scenario is valid.
///
/// Runs are numbered `0..run_count()`: grid axes vary in the order of the sweep file, the
/// last fastest (row-major), and the repeats of one grid point are consecutive.
#[derive(Clone, Debug)]
pub struct Plan {
    spec: SweepSpec,
    base: Value,
    axes: Vec<Axis>,
    run_count: usize,
    metric_names: Vec<String>,
    group_by: Vec<usize>,
    saved: BTreeSet<usize>,
}

/// What `sweep.json` in an output folder holds: everything needed to rebuild the plan, so
/// `--resume` and `merge` can tell that folders belong to the same sweep.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Record {
    sweep: SweepSpec,
    base_scenario: Value,
}

impl Plan {
    /// Validates a sweep against the text of its base scenario. Every broken rule is
    /// returned, each with its path; every run's scenario is built and validated, so a sweep
    /// that would fail part way is refused before anything runs (in parallel on the current
    /// rayon pool; [`Plan::on_threads`] chooses the threads).
    pub fn new(spec: SweepSpec, base_scenario: Value) -> Result<Self, Vec<SweepError>> {
        let mut errors = Vec::new();
        let mut fail = |path: String, rule: String| errors.push(SweepError::new(path, rule));

        if spec.name.is_empty()
            || spec.name.starts_with('.')
            || !spec.name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
        {
            fail(
                "name".into(),
                format!(
                    "must be a non-empty folder name of letters, digits, '-', '_' and '.', not starting with '.', got {:?}",
                    spec.name
                ),
            );
        }
        match serde_path_to_error::deserialize::<_, ScenarioSpec>(base_scenario.clone()) {
            Err(e) => fail(
                format!("base_scenario ({})", spec.base_scenario),
                format!("{}: {}", e.path(), e.inner()),
            ),
            Ok(scenario) => {
                if let Err(problems) = Scenario::from_spec(scenario) {
                    for problem in problems {
                        fail(
                            format!("base_scenario ({})", spec.base_scenario),
                            problem.to_string(),
                        );
                    }
                }
            }
        }

        let mut axes = Vec::with_capacity(spec.axes.len());
        let mut run_count: Option<usize> = Some(1);
        // The field that first takes the product past MAX_RUNS (or past usize), to name it.
        let mut too_many: Option<(String, String)> = None;
        let mut empty = false;
        for (position, axis) in spec.axes.iter().enumerate() {
            let at = |field: &str| format!("axes[{position}].{field}");
            let path = match FieldPath::parse(axis.path()) {
                Ok(path) => path,
                Err(rule) => {
                    fail(at("path"), rule);
                    continue;
                }
            };
            if let Some(earlier) =
                spec.axes[..position].iter().position(|a| a.path() == axis.path())
            {
                fail(
                    at("path"),
                    format!(
                        "`{path}` is already swept by axes[{earlier}]; each field may be swept by one axis"
                    ),
                );
            }
            let kind = match path.number_kind(&base_scenario) {
                Ok(kind) => kind,
                Err(rule) => {
                    fail(at("path"), rule);
                    NumberKind::Real
                }
            };
            let values = match axis {
                AxisSpec::List(ListAxis { values, .. }) => {
                    if values.is_empty() {
                        empty = true;
                        fail(
                            at("values"),
                            "is empty, so the product of the axes holds no run".into(),
                        );
                    }
                    for (i, value) in values.iter().enumerate() {
                        if !value.is_finite() {
                            fail(
                                at(&format!("values[{i}]")),
                                format!("must be a finite number, got {value}"),
                            );
                        }
                    }
                    AxisValues::List(values.clone())
                }
                AxisSpec::Range(RangeAxis { start, end, count, .. }) => {
                    if *count == 0 {
                        empty = true;
                        fail(at("count"), "is 0, so the product of the axes holds no run".into());
                    } else if *count == 1 {
                        fail(at("count"), "must be at least 2 (a range includes both ends); for one value use a list".into());
                    }
                    if !start.is_finite() || !end.is_finite() {
                        fail(
                            at("start"),
                            format!(
                                "start and end must be finite numbers, got start = {start}, end = {end}"
                            ),
                        );
                    } else if start == end {
                        fail(
                            at("end"),
                            format!("must differ from start, got start = end = {start}"),
                        );
                    }
                    AxisValues::Range { start: *start, end: *end, count: *count }
                }
                AxisSpec::Uniform(UniformAxis { low, high, .. }) => {
                    if !(low.is_finite() && high.is_finite() && low < high) {
                        fail(
                            at("high"),
                            format!(
                                "must be above low, both finite, got low = {low}, high = {high}"
                            ),
                        );
                    }
                    AxisValues::Uniform { low: *low, high: *high }
                }
                AxisSpec::Normal(NormalAxis { mean, std_dev, .. }) => {
                    if !mean.is_finite() {
                        fail(at("mean"), format!("must be a finite number, got {mean}"));
                    }
                    if !(std_dev.is_finite() && *std_dev > 0.0) {
                        fail(at("std_dev"), format!("must be positive and finite, got {std_dev}"));
                    }
                    AxisValues::Normal { mean: *mean, std_dev: *std_dev }
                }
            };
            if let Some(len) = values.grid_len() {
                run_count = run_count.and_then(|n| n.checked_mul(len));
                let field = if matches!(axis, AxisSpec::Range(_)) { "count" } else { "values" };
                note_too_many(&mut too_many, run_count, at(field), len);
            }
            axes.push(Axis { path, kind, values });
        }
        if spec.repeats == 0 {
            empty = true;
            fail("repeats".into(), "is 0, so the product of the axes holds no run".into());
        }
        let run_count = run_count.and_then(|n| n.checked_mul(spec.repeats));
        note_too_many(&mut too_many, run_count, "repeats".into(), spec.repeats);
        if let Some((path, rule)) = too_many {
            fail(path, rule);
        }
        let run_count = run_count.unwrap_or(0);
        if !empty {
            for (i, &index) in spec.save_trajectories.iter().enumerate() {
                if index >= run_count {
                    fail(
                        format!("save_trajectories[{i}]"),
                        format!(
                            "run {index} does not exist: the sweep has {run_count} runs, 0..={}",
                            run_count.saturating_sub(1)
                        ),
                    );
                } else if spec.save_trajectories[..i].contains(&index) {
                    fail(format!("save_trajectories[{i}]"), format!("run {index} is listed twice"));
                }
            }
        }
        let percentiles = &spec.summary.percentiles;
        for (i, &p) in percentiles.iter().enumerate() {
            if !(0.0..=100.0).contains(&p) {
                fail(
                    format!("summary.percentiles[{i}]"),
                    format!("must lie in [0, 100] (percent), got {p}"),
                );
            } else if i > 0 && p <= percentiles[i - 1] {
                fail(
                    format!("summary.percentiles[{i}]"),
                    format!(
                        "percentiles must increase strictly, got {p} after {}",
                        percentiles[i - 1]
                    ),
                );
            }
        }
        let mut group_by = Vec::new();
        for (i, path) in spec.summary.group_by.iter().enumerate() {
            match spec.axes.iter().position(|a| a.path() == path) {
                None => fail(
                    format!("summary.group_by[{i}]"),
                    format!("`{path}` is not the path of any axis"),
                ),
                Some(position) if spec.axes[position].is_random() => fail(
                    format!("summary.group_by[{i}]"),
                    format!(
                        "`{path}` is drawn at random for every run, so no two runs share a value; group by list or range axes"
                    ),
                ),
                Some(position) if group_by.contains(&position) => {
                    fail(format!("summary.group_by[{i}]"), format!("`{path}` is listed twice"));
                }
                Some(position) => group_by.push(position),
            }
        }
        if !errors.is_empty() {
            return Err(errors);
        }

        let metric_names = match probe_metric_names(&base_scenario) {
            Ok(names) => names,
            Err(rule) => {
                return Err(vec![SweepError::new(
                    format!("base_scenario ({})", spec.base_scenario),
                    rule,
                )]);
            }
        };
        let saved = spec.save_trajectories.iter().copied().collect();
        let plan =
            Plan { spec, base: base_scenario, axes, run_count, metric_names, group_by, saved };
        plan.check_every_run()?;
        Ok(plan)
    }

    /// [`Plan::new`] with every run's scenario checked on a pool of `threads` threads (0: one
    /// per core) rather than on the current rayon pool.
    pub fn on_threads(
        spec: SweepSpec,
        base_scenario: Value,
        threads: usize,
    ) -> Result<Self, Vec<SweepError>> {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| {
            vec![SweepError::new("", format!("cannot start the worker threads: {e}"))]
        })?;
        pool.install(|| Plan::new(spec, base_scenario))
    }

    /// Rebuilds the plan from the text of an output folder's `sweep.json`
    /// ([`Plan::record_json`]).
    pub fn from_record_json(text: &str) -> Result<Self, Vec<SweepError>> {
        let deserializer = &mut serde_json::Deserializer::from_str(text);
        let record: Record = serde_path_to_error::deserialize(deserializer).map_err(|e| {
            vec![SweepError::new(format!("sweep.json: {}", e.path()), e.into_inner().to_string())]
        })?;
        Plan::new(record.sweep, record.base_scenario)
    }

    /// The text of `sweep.json`: the sweep file and the base scenario as read, pretty-printed,
    /// with a trailing newline. Equal texts mean equal sweeps.
    #[must_use]
    pub fn record_json(&self) -> String {
        let record = Record { sweep: self.spec.clone(), base_scenario: self.base.clone() };
        let mut text = serde_json::to_string_pretty(&record)
            .unwrap_or_else(|e| format!("{{\"error\": \"cannot serialise the sweep: {e}\"}}"));
        text.push('\n');
        text
    }

    /// The sweep file as read.
    #[must_use]
    pub fn spec(&self) -> &SweepSpec {
        &self.spec
    }

    /// The number of runs.
    #[must_use]
    pub fn run_count(&self) -> usize {
        self.run_count
    }

    /// The axes' paths, in the sweep file's order (the swept columns of `runs.csv`).
    pub fn axis_paths(&self) -> impl Iterator<Item = &str> {
        self.axes.iter().map(|a| a.path.as_str())
    }

    /// The summary metrics recorded per run (the metric columns of `runs.csv`), in the order
    /// of `summary.json` of a single run.
    #[must_use]
    pub fn metric_names(&self) -> &[String] {
        &self.metric_names
    }

    /// Positions (in `axes`) of the axes to group by.
    pub(crate) fn group_by(&self) -> &[usize] {
        &self.group_by
    }

    /// Whether run `index` records and saves its trajectory.
    #[must_use]
    pub fn saves_trajectory(&self, index: usize) -> bool {
        self.saved.contains(&index)
    }

    /// Run `index`'s place and values.
    ///
    /// # Panics
    /// If `index >= run_count()`.
    #[must_use]
    pub fn point(&self, index: usize) -> RunPoint {
        assert!(index < self.run_count, "run {index} of a sweep of {} runs", self.run_count);
        let repeat = index % self.spec.repeats;
        let mut grid_rest = index / self.spec.repeats;
        let mut values = vec![0.0; self.axes.len()];
        for (position, axis) in self.axes.iter().enumerate().rev() {
            values[position] = match &axis.values {
                AxisValues::List(grid) => {
                    let value = grid[grid_rest % grid.len()];
                    grid_rest /= grid.len();
                    value
                }
                &AxisValues::Range { start, end, count } => {
                    let value = evenly_spaced(start, end, count, grid_rest % count);
                    grid_rest /= count;
                    value
                }
                AxisValues::Uniform { low, high } => {
                    draw::uniform(self.spec.seed, position, index, *low, *high)
                }
                AxisValues::Normal { mean, std_dev } => {
                    draw::normal(self.spec.seed, position, index, *mean, *std_dev)
                }
            };
        }
        RunPoint { index, repeat, values }
    }

    /// Run `index`'s scenario: the base scenario with each axis' value put at its path, then
    /// validated like a scenario file.
    pub fn scenario(&self, index: usize) -> Result<Scenario, SweepError> {
        let point = self.point(index);
        self.scenario_at(&point)
    }

    pub(crate) fn scenario_at(&self, point: &RunPoint) -> Result<Scenario, SweepError> {
        let refuse = |rule: String| {
            let values: Vec<String> = self
                .axes
                .iter()
                .zip(&point.values)
                .map(|(a, &v)| format!("{} = {}", a.path, tmav_sim::Readable(v)))
                .collect();
            SweepError::new(
                format!("run {}", point.index),
                format!("({}): {rule}", values.join(", ")),
            )
        };
        let mut document = self.base.clone();
        for (axis, &value) in self.axes.iter().zip(&point.values) {
            axis.path.set(&mut document, value, axis.kind).map_err(refuse)?;
        }
        let spec: ScenarioSpec = serde_path_to_error::deserialize(document)
            .map_err(|e| refuse(format!("{}: {}", e.path(), e.inner())))?;
        Scenario::from_spec(spec).map_err(|problems| {
            let rules: Vec<String> = problems.iter().map(ToString::to_string).collect();
            refuse(rules.join("; "))
        })
    }

    /// Builds every run's scenario, on the current rayon pool (a scenario takes some 30 us to
    /// build, so 100 million take 50 min on one core), a block of indices at a time so that
    /// memory stays flat; the first [`MAX_RUN_ERRORS`] refusals are kept in index order.
    fn check_every_run(&self) -> Result<(), Vec<SweepError>> {
        use rayon::iter::{IntoParallelIterator, ParallelIterator};
        const BLOCK: usize = 1 << 16;
        let mut errors = Vec::new();
        let mut refused = 0usize;
        for block_start in (0..self.run_count).step_by(BLOCK) {
            let block = block_start..(block_start + BLOCK).min(self.run_count);
            let block_errors: Vec<SweepError> =
                block.into_par_iter().filter_map(|index| self.scenario(index).err()).collect();
            refused += block_errors.len();
            let room = MAX_RUN_ERRORS - errors.len();
            errors.extend(block_errors.into_iter().take(room));
        }
        if refused > errors.len() {
            errors.push(SweepError::new(
                "",
                format!(
                    "... {} more runs refused ({refused} of {} in all)",
                    refused - errors.len(),
                    self.run_count
                ),
            ));
        }
        if errors.is_empty() { Ok(()) } else { Err(errors) }
    }
}

/// Records the first field whose factor `len` takes the product of the grid (`product`, `None`
/// past `usize`) beyond [`MAX_RUNS`]: nothing is sized by the product before this check.
fn note_too_many(
    too_many: &mut Option<(String, String)>,
    product: Option<usize>,
    path: String,
    len: usize,
) {
    if too_many.is_none() && product.is_none_or(|n| n > MAX_RUNS) {
        *too_many = Some((
            path,
            format!(
                "{len}: the product of the axes times the repeats is then more than {MAX_RUNS} runs, the most a sweep may hold"
            ),
        ));
    }
}

/// Value `i` of `count` (at least 2) evenly spaced from `start` to `end`, both ends exact.
fn evenly_spaced(start: f64, end: f64, count: usize, i: usize) -> f64 {
    if i + 1 == count { end } else { start + (end - start) * (i as f64 / (count - 1) as f64) }
}

/// The metric names of a run's summary: taken from the base scenario's simulation stopped
/// after one step, so they follow the `Summary` type without a second list to keep in step.
/// The scenario keeps its duration: cutting it to one step would refuse every field that must
/// lie within the run (a rotor failure's time, its detection delay).
fn probe_metric_names(base: &Value) -> Result<Vec<String>, String> {
    let spec: ScenarioSpec = serde_json::from_value(base.clone()).map_err(|e| e.to_string())?;
    let scenario = Scenario::from_spec(spec).map_err(|problems| {
        let rules: Vec<String> = problems.iter().map(ToString::to_string).collect();
        format!("is refused: {}", rules.join("; "))
    })?;
    // A scenario that leaves a part to a program is not stepped here (there is no program to
    // fly it): its simulation, built with a stand-in never called, and finished at once, has
    // the same metrics (the rotor and power ones follow the plant, not the steps).
    let summary = if scenario.needs_program() {
        scenario
            .simulation_with(tmav_scenario::NoProgram, Recording::SummaryOnly)
            .map_err(|e| format!("cannot be simulated: {e}"))?
            .finish()
            .summary
    } else {
        let mut simulation = scenario
            .simulation(Recording::SummaryOnly)
            .map_err(|e| format!("cannot be simulated: {e}"))?;
        simulation.step().map_err(|e| format!("fails in its first step: {e}"))?;
        simulation.finish().summary
    };
    Ok(table::metric_fields(&summary)?.into_iter().map(|(name, _)| name).collect())
}
