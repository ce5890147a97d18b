//! `tmav.Scenario`: a validated scenario file, from a file, JSON text or a dict, and varied
//! by field path (`with_values`) as a sweep's axes vary it.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::Value;
use tmav_scenario::Scenario;

use crate::errors::scenario_error;
use crate::model::PyTetherMaterial;
use tmav_sim::Readable;

/// A validated scenario: every field of the file, checked. Build one with `from_file`,
/// `from_json` or `from_dict`; bad input raises `tmav.ScenarioError` with the field path.
#[pyclass(name = "Scenario", module = "tmav", frozen)]
pub(crate) struct PyScenario {
    pub(crate) scenario: Scenario,
}

impl PyScenario {
    /// The scenario in `text`; a refusal's message starts with `source` (the file's name, or
    /// `<json text>`) when there is one.
    fn parse(py: Python<'_>, text: &str, source: Option<&str>) -> PyResult<Self> {
        Scenario::from_json(text).map(|scenario| Self { scenario }).map_err(|errors| {
            let pairs: Vec<(String, String)> =
                errors.iter().map(|e| located(e, source.is_some())).collect();
            let error = scenario_error(py, &pairs);
            let Some(source) = source else { return error };
            let value = error.value(py);
            let message = format!("{source}: {value}");
            // Keep the class and the attributes; name the source in the message.
            match value.setattr("args", (message,)) {
                Ok(()) => error,
                Err(e) => e,
            }
        })
    }

    /// The file's document, as `to_dict` gives it.
    fn document(&self) -> PyResult<Value> {
        serde_json::to_value(&self.scenario.spec)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }
}

#[pymethods]
impl PyScenario {
    /// The scenario in the file at `path` (a scenario file, as `cargo xtask run-scenario`
    /// reads them).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let text = read_text(&path)?;
        Self::parse(py, &text, Some(&path.display().to_string()))
    }

    /// The scenario in the JSON text `text` (a refusal's message starts `<json text>: `).
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Self> {
        Self::parse(py, text, Some(JSON_TEXT))
    }

    /// The scenario in `document`, a dict shaped like the file (as `to_dict` returns it);
    /// NumPy numbers and arrays in it are taken as the numbers and lists they hold.
    #[staticmethod]
    fn from_dict(py: Python<'_>, document: &Bound<'_, PyAny>) -> PyResult<Self> {
        if !document.is_instance_of::<PyDict>() {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "document must be a dict shaped like the scenario file (as to_dict() returns it), got {}",
                document.get_type().name()?
            )));
        }
        let json = py.import("json")?;
        let kwargs = pyo3::types::PyDict::new(py);
        kwargs.set_item("default", py.import("tmav._convert")?.getattr("json_default")?)?;
        let text: String = json.call_method("dumps", (document,), Some(&kwargs))?.extract()?;
        Self::parse(py, &text, None)
    }

    /// The scenario as a dict shaped like the file (every field, as validated).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.call_method1("loads", (self.to_json()?,))
    }

    /// The scenario as the JSON text of a scenario file.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.scenario.spec)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    /// A copy with numeric fields set by their path, as a sweep's axes set them:
    /// `{"tether.tension_control.setpoint": 3.0, "reference.waypoints[1].position[2]": 6.0}`.
    /// A path that names no number, or a value that breaks a rule, raises `ScenarioError`.
    fn with_values(&self, py: Python<'_>, values: &Bound<'_, PyDict>) -> PyResult<Self> {
        let mut document = self.document()?;
        for (path, value) in values.iter() {
            let path: String = path.extract()?;
            // A bool is an int to Python but not a number to a scenario file.
            let number = if value.is_instance_of::<pyo3::types::PyBool>() {
                None
            } else {
                value.extract::<f64>().ok()
            };
            let number = number.ok_or_else(|| {
                scenario_error(
                    py,
                    &[(path.clone(), format!("must be set to a number, got {value}"))],
                )
            })?;
            tmav_sweep::set_field(&mut document, &path, number)
                .map_err(|rule| scenario_error(py, &[(path.clone(), rule)]))?;
        }
        let text = serde_json::to_string(&document)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Self::parse(py, &text, None)
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> &str {
        self.scenario.name()
    }

    /// What the scenario shows.
    #[getter]
    fn description(&self) -> &str {
        &self.scenario.spec.description
    }

    /// Simulated duration, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.scenario.duration()
    }

    /// The control and integration step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.scenario.dt()
    }

    /// Steps over the duration.
    #[getter]
    fn n_steps(&self) -> usize {
        self.scenario.n_steps()
    }

    /// The fields left to a program (`"kind": "external"`), in file order.
    #[getter]
    fn program_parts(&self) -> Vec<&'static str> {
        self.scenario.program_parts()
    }

    /// Whether the scenario needs a controller from code (`tmav.Simulation(scenario,
    /// controller=...)`).
    #[getter]
    fn needs_controller(&self) -> bool {
        self.scenario.needs_program()
    }

    /// The tether's material (`None` in free flight).
    #[getter]
    fn tether_material(&self) -> Option<PyTetherMaterial> {
        self.scenario.config.plant.tether.map(|t| PyTetherMaterial { material: t.material })
    }

    /// The built-in winch law's tension set point, N (`None` without one).
    #[getter]
    fn tension_setpoint(&self) -> Option<f64> {
        self.scenario.tension_setpoint()
    }

    /// Pickles as its JSON text (`Scenario.from_json` rebuilds it), so that a scenario goes
    /// to `multiprocessing` workers and into `copy.deepcopy`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((py.get_type::<Self>().getattr("from_json")?, (self.to_json()?,)))
    }

    /// The scenario itself: it is immutable.
    fn __copy__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    /// The scenario itself: it is immutable.
    fn __deepcopy__(slf: Py<Self>, _memo: &Bound<'_, PyAny>) -> Py<Self> {
        slf
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.scenario.spec == other.scenario.spec
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, duration={} s, dt={} s{})",
            self.scenario.name(),
            Readable(self.scenario.duration()),
            Readable(self.scenario.dt()),
            if self.scenario.needs_program() {
                format!(", external={:?}", self.scenario.program_parts())
            } else {
                String::new()
            }
        )
    }
}

/// Where `Scenario.from_json`'s text came from, for its messages (a file's are its name).
const JSON_TEXT: &str = "<json text>";

/// A refusal's path and rule as a message shows them. A syntax error has no field path
/// (serde's `?` stands for the key it could not read), and its position leads:
/// `line 1 column 2: key must be a string` rather than `?: key must be a string at line 1
/// column 2`. Without `user_text` (a dict, written out as JSON here) positions point into text
/// the user never saw, so they are left out: the field path says where.
fn located(error: &tmav_scenario::ScenarioError, user_text: bool) -> (String, String) {
    let unread = error.path.strip_suffix('?');
    let path = unread.map_or(error.path.as_str(), |p| p.trim_end_matches('.'));
    let position = error.rule.rfind(" at line ");
    let rule = match position {
        Some(at) if !user_text => error.rule[..at].to_owned(),
        Some(at) if unread.is_some() || path.is_empty() => {
            format!("{}: {}", &error.rule[at + 4..], &error.rule[..at])
        }
        _ => error.rule.clone(),
    };
    (path.to_owned(), rule)
}

/// Reads `path` as text (`FileNotFoundError` or `OSError` naming the file when it cannot).
fn read_text(path: &std::path::Path) -> PyResult<String> {
    std::fs::read_to_string(path).map_err(|e| {
        let message = format!("cannot read the scenario file {}: {e}", path.display());
        match e.kind() {
            std::io::ErrorKind::NotFound => pyo3::exceptions::PyFileNotFoundError::new_err(message),
            _ => pyo3::exceptions::PyOSError::new_err(message),
        }
    })
}
