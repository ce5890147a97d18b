//! tmav for Python: the extension module `tmav._core`, built by maturin into the `tmav`
//! package (`pip install ./crates/tmav-py`; docs/python.md walks through it).
//!
//! - `scenario`: `tmav.Scenario` (files, JSON, dicts, `with_values` by field path) and
//!   `tmav.ScenarioError` with the path and the rule (`errors`).
//! - `run`: `tmav.run` and `tmav.run_many` (GIL released, Rust threads), their records as
//!   NumPy arrays (`result`).
//! - `simulation`: `tmav.Simulation`, the stepping simulation flying a Python controller
//!   through `tmav_control::Controller`; `interface`: the observation and command classes.
//! - `arguments`: whole-number arguments, refused naming the argument and the rule.
//! - `model`: the tether's coefficients and tension, `G(s)`, the tension loop, gain design.
//! - Huge and tiny numbers in reprs and messages are written with an exponent (`1e300`) by
//!   `tmav_sim::Readable`, as the simulation's own messages are.
//! - [`hover`]: the Gymnasium task in plain Rust (one vehicle, and a batch on a thread pool);
//!   `gym`: its Python classes, wrapped by `tmav/gym.py`.

pub mod hover;

mod arguments;
mod errors;
mod gym;
mod interface;
mod model;
mod result;
mod run;
mod scenario;
mod simulation;

use pyo3::prelude::*;

/// The extension module `tmav._core`; `tmav/__init__.py` re-exports it.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("ScenarioError", py.get_type::<errors::ScenarioError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    m.add("ControllerError", py.get_type::<errors::ControllerError>())?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<simulation::PySimulation>()?;
    m.add_class::<interface::PyObservation>()?;
    m.add_class::<interface::PyTetherObservation>()?;
    m.add_class::<interface::PyBaseObservation>()?;
    m.add_class::<interface::PyRotorsObservation>()?;
    m.add_class::<interface::PyTarget>()?;
    m.add_class::<interface::ThrustNormal>()?;
    m.add_class::<interface::ThrustAttitude>()?;
    m.add_class::<interface::ThrustTorque>()?;
    m.add_class::<interface::RotorThrusts>()?;
    m.add_class::<interface::Winch>()?;
    m.add_class::<model::PyTetherMaterial>()?;
    m.add_class::<model::PyTetherCoefficients>()?;
    m.add_class::<model::PyTensionLoop>()?;
    m.add_class::<model::PyGainDesign>()?;
    m.add_class::<gym::PyHoverEnv>()?;
    m.add_class::<gym::PyHoverBatch>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::run_many, m)?)?;
    m.add_function(wrap_pyfunction!(model::design_gains, m)?)?;
    m.add("TRAJECTORY_COLUMNS", tmav_scenario::TRAJECTORY_COLUMNS.to_vec())?;
    m.add("OBSERVATION_SIZE", hover::OBSERVATION_SIZE)?;
    Ok(())
}
