//! The package's exceptions: `tmav.ScenarioError` (a `ValueError` with the field path and the
//! rule), `tmav.SimulationError` (a run stopped, with the time) and its subclass
//! `tmav.ControllerError` (the Python controller raised or returned something that is not a
//! command).

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use tmav_scenario::RunError;

pyo3::create_exception!(
    tmav,
    ScenarioError,
    PyValueError,
    "A scenario (or an environment's settings) was refused. `path` is the field path \
     (`vehicle.mass`, `reference.waypoints[2].time`; empty for the whole document), `rule` the \
     rule it broke, `errors` every (path, rule) pair found."
);

pyo3::create_exception!(
    tmav,
    SimulationError,
    PyRuntimeError,
    "A run stopped before its end: it diverged, the plant refused a command (`controller \
     returned thrust = nan at t = 3.214 s`), or the lumped tether broke. `time` is the \
     simulated time, s."
);

pyo3::create_exception!(
    tmav,
    ControllerError,
    SimulationError,
    "The Python controller raised an exception (it is the `__cause__`) or returned something \
     that is not a command. `time` is the simulated time of that step, s."
);

/// `tmav.ScenarioError` for `errors` (at least one): the message lists them all, `path` and
/// `rule` are the first's.
pub(crate) fn scenario_error(py: Python<'_>, errors: &[(String, String)]) -> PyErr {
    let message = errors
        .iter()
        .map(|(path, rule)| if path.is_empty() { rule.clone() } else { format!("{path}: {rule}") })
        .collect::<Vec<_>>()
        .join("\n");
    let (path, rule) = errors.first().cloned().unwrap_or_default();
    let error = ScenarioError::new_err(message);
    let value = error.value(py);
    let set = value
        .setattr("path", path)
        .and_then(|()| value.setattr("rule", rule))
        .and_then(|()| value.setattr("errors", errors.to_vec()));
    match set {
        Ok(()) => error,
        Err(e) => e,
    }
}

/// The simulated time at which a run stopped.
pub(crate) fn run_error_time(error: &RunError) -> f64 {
    match error {
        RunError::Diverged { time, .. }
        | RunError::Tether { time, .. }
        | RunError::Command { time, .. }
        | RunError::ControllerPanicked { time, .. } => *time,
        _ => f64::NAN,
    }
}

/// An exception of class `E` with message `message` and a `time` attribute.
pub(crate) fn timed<E: pyo3::PyTypeInfo>(py: Python<'_>, message: String, time: f64) -> PyErr {
    let error = PyErr::from_type(py.get_type::<E>(), message);
    match error.value(py).setattr("time", time) {
        Ok(()) => error,
        Err(e) => e,
    }
}

/// `tmav.SimulationError` for a run that stopped, `prefix` (the scenario) before the message.
pub(crate) fn simulation_error(py: Python<'_>, prefix: &str, error: &RunError) -> PyErr {
    timed::<SimulationError>(py, format!("{prefix}{error}"), run_error_time(error))
}
