//! `tmav.run` and `tmav.run_many`: scenarios with their built-in laws, run to the end without
//! the GIL (many at once on Rust threads), their records as NumPy arrays.

use pyo3::prelude::*;
use rayon::prelude::*;
use tmav_scenario::{RunError, Scenario};

use crate::arguments::whole_number;
use crate::errors::simulation_error;
use crate::result::RunParts;
use crate::scenario::PyScenario;

/// Why one run gave no records.
enum Failure {
    /// The scenario leaves a part to a program.
    NeedsController(String),
    /// The run stopped.
    Stopped(RunError),
}

fn run_one(scenario: &Scenario) -> Result<RunParts, Failure> {
    if scenario.needs_program() {
        return Err(Failure::NeedsController(format!(
            "scenario {:?} leaves {} to a program: fly it with tmav.Simulation(scenario, controller=...)",
            scenario.name(),
            scenario.program_parts().join(" and ")
        )));
    }
    tmav_scenario::run(scenario).map(|output| RunParts::of(&output)).map_err(Failure::Stopped)
}

fn raise(py: Python<'_>, prefix: &str, failure: Failure) -> PyErr {
    match failure {
        Failure::NeedsController(message) => {
            pyo3::exceptions::PyValueError::new_err(format!("{prefix}{message}"))
        }
        Failure::Stopped(error) => simulation_error(py, prefix, &error),
    }
}

/// Runs `scenario` to its end with its built-in laws and returns a `tmav.RunResult`. The GIL
/// is released while it runs. A run that stops raises `tmav.SimulationError`.
#[pyfunction]
pub(crate) fn run(py: Python<'_>, scenario: PyRef<'_, PyScenario>) -> PyResult<Py<PyAny>> {
    let scenario = &scenario.scenario;
    let parts = py.detach(|| run_one(scenario));
    parts.map_err(|failure| raise(py, "", failure))?.into_python(py)
}

/// Runs every scenario of `scenarios` on `threads` Rust threads (`None`: one per core) with
/// the GIL released, and returns their `tmav.RunResult`s in input order. Each run is
/// independent and deterministic, so the results are the same bits at any thread count. The
/// first run (in input order) that stops raises `tmav.SimulationError` naming its index.
#[pyfunction]
#[pyo3(signature = (scenarios, threads = None))]
pub(crate) fn run_many(
    py: Python<'_>,
    scenarios: &Bound<'_, PyAny>,
    threads: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let threads = threads
        .map(|n| {
            whole_number(
                n,
                "threads",
                1..=usize::MAX,
                "at least 1 (a whole number, or None for one per core)",
            )
        })
        .transpose()?;
    let pool = crate::hover::thread_pool(threads)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    // Any iterable of scenarios (a list, a generator).
    let scenarios = scenarios
        .try_iter()?
        .enumerate()
        .map(|(index, item)| {
            let item = item?;
            item.extract::<PyRef<'_, PyScenario>>().map_err(|_| {
                let kind = item.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string());
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "scenarios[{index}] must be a tmav.Scenario, got {kind}"
                ))
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    let borrowed: Vec<&Scenario> = scenarios.iter().map(|s| &s.scenario).collect();
    let outcomes: Vec<Result<RunParts, Failure>> =
        py.detach(|| pool.install(|| borrowed.par_iter().map(|s| run_one(s)).collect()));
    outcomes
        .into_iter()
        .enumerate()
        .map(|(index, outcome)| {
            let prefix = format!("scenario {index} ({:?}): ", borrowed[index].name());
            outcome.map_err(|failure| raise(py, &prefix, failure))?.into_python(py)
        })
        .collect()
}
