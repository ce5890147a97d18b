//! The sweep file schema: plain serde types, validated into a [`crate::Plan`].
//!
//! The conventions are the scenario file's: every field is required (no serde defaults),
//! unknown fields are refused, and alternatives are tagged enums with a `"kind"` field.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::error::SweepError;

/// A whole sweep file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Name of the sweep; also its default output folder name (letters, digits, `-`, `_`, `.`).
    pub name: String,
    /// What the sweep asks, for people.
    pub description: String,
    /// The scenario file every run starts from, relative to the sweep file's folder.
    pub base_scenario: String,
    /// Seed of the random axes. Each run's draws depend only on this seed, the run's index
    /// and the axis' position in `axes`.
    #[serde(deserialize_with = "seed_number")]
    pub seed: u64,
    /// The axes. Grid axes (`list`, `range`) multiply the number of runs; random axes
    /// (`uniform`, `normal`) are drawn anew for every run and add no runs.
    pub axes: Vec<AxisSpec>,
    /// Runs per grid point (Monte Carlo samples when random axes are present), at least 1.
    pub repeats: usize,
    /// Run indices whose trajectories are recorded and saved; every other run keeps only
    /// its summary metrics.
    pub save_trajectories: Vec<usize>,
    /// What `summary.json` aggregates.
    pub summary: SummarySpec,
}

/// One axis: a numeric field of the base scenario, named by its path in the scenario file
/// (`tether.tension_control.setpoint`, `disturbance.amplitude[0]`,
/// `reference.waypoints[1].time`), and the values it takes. Written with its `"kind"` and the
/// fields of that kind's struct.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AxisSpec {
    /// The given values, in order.
    List(ListAxis),
    /// Evenly spaced values.
    Range(RangeAxis),
    /// A uniform draw for every run.
    Uniform(UniformAxis),
    /// A normal (Gaussian) draw for every run.
    Normal(NormalAxis),
}

/// `{"kind": "list"}`: the given values, in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListAxis {
    /// Field path in the scenario file.
    pub path: String,
    /// The values, at least one.
    pub values: Vec<f64>,
}

/// `{"kind": "range"}`: `count` evenly spaced values from `start` to `end`, both included.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeAxis {
    /// Field path in the scenario file.
    pub path: String,
    /// First value.
    pub start: f64,
    /// Last value, different from `start`.
    pub end: f64,
    /// Number of values, at least 2.
    pub count: usize,
}

/// `{"kind": "uniform"}`: a uniform draw in `[low, high)` for every run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformAxis {
    /// Field path in the scenario file.
    pub path: String,
    /// Lower bound (included).
    pub low: f64,
    /// Upper bound (excluded), above `low`.
    pub high: f64,
}

/// `{"kind": "normal"}`: a normal (Gaussian) draw for every run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NormalAxis {
    /// Field path in the scenario file.
    pub path: String,
    /// Mean.
    pub mean: f64,
    /// Standard deviation, positive.
    pub std_dev: f64,
}

impl AxisSpec {
    /// The field path the axis sets.
    #[must_use]
    pub fn path(&self) -> &str {
        match self {
            AxisSpec::List(ListAxis { path, .. })
            | AxisSpec::Range(RangeAxis { path, .. })
            | AxisSpec::Uniform(UniformAxis { path, .. })
            | AxisSpec::Normal(NormalAxis { path, .. }) => path,
        }
    }

    /// Whether the axis is drawn at random per run (rather than a grid of values).
    #[must_use]
    pub fn is_random(&self) -> bool {
        matches!(self, AxisSpec::Uniform(_) | AxisSpec::Normal(_))
    }
}

/// The aggregates of `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SummarySpec {
    /// Percentiles of each metric, in percent (`[5, 50, 95]`), strictly increasing, in `[0, 100]`.
    pub percentiles: Vec<f64>,
    /// Paths of grid axes to group the runs by (each distinct combination of their values is
    /// a group, aggregated on its own besides the whole sweep); empty for no groups.
    pub group_by: Vec<String>,
}

/// Parses a sweep file's text. Errors name the field path and the rule; the caller adds the
/// file name.
pub fn parse_sweep(text: &str) -> Result<SweepSpec, SweepError> {
    let deserializer = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(deserializer).map_err(|e| {
        let path = e.path().to_string();
        let mut rule = e.into_inner().to_string();
        // serde_path_to_error says `.` for the document itself and `?` where the text stops
        // being JSON before any field: neither names a field.
        if path == "?" {
            rule = format!("is not JSON: {rule}");
        }
        let path = if path == "." || path == "?" { String::new() } else { path };
        error_inside_axis(text, &path).unwrap_or_else(|| SweepError::new(path, rule))
    })
}

/// The seed, refused with its rule when it is not a `u64`: serde's own message for 2^64 (read
/// as a float) says "invalid type: floating point", which hides that the number is too big.
fn seed_number<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<u64, D::Error> {
    struct SeedVisitor;
    impl serde::de::Visitor<'_> for SeedVisitor {
        type Value = u64;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            write!(f, "a whole number in 0..={} (an unsigned 64-bit integer)", u64::MAX)
        }
        fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<u64, E> {
            Ok(v)
        }
        fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<u64, E> {
            u64::try_from(v).map_err(|_| E::custom(format!("must be {}, got {v}", Expected)))
        }
        fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<u64, E> {
            Err(E::custom(format!("must be {}, got {v:e}", Expected)))
        }
    }
    /// The rule, in the words of [`SeedVisitor::expecting`].
    struct Expected;
    impl std::fmt::Display for Expected {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            serde::de::Visitor::expecting(&SeedVisitor, f)
        }
    }
    deserializer.deserialize_u64(SeedVisitor)
}

/// serde reads a kind-tagged axis from a buffer of its entries, so an error inside one names
/// only the axis (`axes[1]`); read that axis again as its kind's struct to name the field
/// (`axes[1].count`). `None` when that finds nothing more precise.
fn error_inside_axis(text: &str, path: &str) -> Option<SweepError> {
    fn located<T: serde::de::DeserializeOwned>(body: Value) -> Option<(String, String)> {
        let e = serde_path_to_error::deserialize::<_, T>(body).err()?;
        Some((e.path().to_string(), e.into_inner().to_string()))
    }
    let index: usize = path.strip_prefix("axes[")?.strip_suffix(']')?.parse().ok()?;
    let document: Value = serde_json::from_str(text).ok()?;
    let mut axis = document.get("axes")?.get(index)?.as_object()?.clone();
    let kind = axis.remove("kind")?;
    let body = Value::Object(axis);
    let (field, rule) = match kind.as_str()? {
        "list" => located::<ListAxis>(body),
        "range" => located::<RangeAxis>(body),
        "uniform" => located::<UniformAxis>(body),
        "normal" => located::<NormalAxis>(body),
        _ => None,
    }?;
    let field = if field == "." { String::new() } else { format!(".{field}") };
    Some(SweepError::new(format!("{path}{field}"), rule))
}
