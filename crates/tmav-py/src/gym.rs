//! The hover task's Python classes: `tmav._core.HoverEnv` (one vehicle) and
//! `tmav._core.HoverBatch` (many, stepped on Rust threads with the GIL released), wrapped as
//! Gymnasium environments by `tmav/gym.py`.

use std::sync::{Arc, Mutex};

use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::scenario_error;
use crate::hover::{
    HoverBatch, HoverEnv, HoverError, HoverTask, OBSERVATION_SIZE, Rows, Variation,
};
use crate::scenario::PyScenario;
use tmav_sim::Readable;

fn hover_error(py: Python<'_>, error: HoverError) -> PyErr {
    scenario_error(py, &[(error.path, error.rule)])
}

/// The task from the keyword arguments of `tmav/gym.py` (`variations`: a dict of path to
/// `(low, high)` or to `"seed"`).
#[allow(clippy::too_many_arguments)]
fn task(
    py: Python<'_>,
    scenario: &PyScenario,
    variations: &Bound<'_, PyDict>,
    settings: &Bound<'_, PyDict>,
) -> PyResult<Arc<HoverTask>> {
    let document = serde_json::to_value(&scenario.scenario.spec)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let mut parsed = Vec::new();
    for (path, range) in variations.iter() {
        let path: String = path.extract()?;
        if range.extract::<String>().is_ok_and(|s| s == "seed") {
            parsed.push(Variation::Seed { path });
            continue;
        }
        let (low, high): (f64, f64) = range.extract().map_err(|_| {
            scenario_error(py, &[(path.clone(), "must map to (low, high) or to \"seed\"".into())])
        })?;
        parsed.push(Variation::Uniform { path, low, high });
    }
    let whole = |name: &str| setting::<usize>(py, settings, name, "a whole number, at least 1");
    let number = |name: &str| setting::<f64>(py, settings, name, "a number");
    let tilt_max_deg = number("tilt_max_deg")?;
    if !(tilt_max_deg > 0.0 && tilt_max_deg < 90.0) {
        return Err(hover_error(
            py,
            HoverError {
                path: "tilt_max_deg".into(),
                rule: format!(
                    "must lie strictly between 0 and 90 degrees, got {}",
                    Readable(tilt_max_deg)
                ),
            },
        ));
    }
    let task = HoverTask {
        document,
        variations: parsed,
        frame_skip: whole("frame_skip")?,
        max_episode_steps: whole("max_episode_steps")?,
        tilt_max: tilt_max_deg.to_radians(),
        max_reel_speed: setting(py, settings, "max_reel_speed", "a number or None")?,
        max_distance: number("max_distance")?,
        crash_height: number("crash_height")?,
        tension_limit: number("tension_limit")?,
        slack_penalty: number("slack_penalty")?,
        termination_penalty: number("termination_penalty")?,
    };
    task.validate().map_err(|e| hover_error(py, e))?;
    Ok(Arc::new(task))
}

/// The setting `name`, which must be `kind` (a wrong type or a negative whole number is
/// refused naming the setting, as a value out of its range is by the task's validation; a
/// bool is a `TypeError`).
fn setting<'py, T: for<'a> FromPyObject<'a, 'py>>(
    py: Python<'py>,
    settings: &Bound<'py, PyDict>,
    name: &str,
    kind: &str,
) -> PyResult<T> {
    let value = settings.get_item(name)?.ok_or_else(|| {
        pyo3::exceptions::PyKeyError::new_err(format!("missing setting {name:?}"))
    })?;
    let rule = || {
        let got = value.repr().map_or_else(|_| "?".to_owned(), |r| r.to_string());
        format!("must be {kind}, got {got}")
    };
    // Every setting is a number: `frame_skip=True` is a slip, not the number 1.
    if value.is_instance_of::<pyo3::types::PyBool>() {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!("{name} {}", rule())));
    }
    value.extract().map_err(|_| hover_error(py, HoverError { path: name.into(), rule: rule() }))
}

/// One vehicle of the hover task.
#[pyclass(name = "HoverEnv", module = "tmav._core")]
pub(crate) struct PyHoverEnv {
    env: Mutex<HoverEnv>,
    action_size: usize,
}

impl PyHoverEnv {
    fn env(&mut self) -> &mut HoverEnv {
        self.env.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn observation<'py>(&mut self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let mut out = [0.0; OBSERVATION_SIZE];
        self.env().observe(&mut out);
        PyArray1::from_slice(py, &out)
    }
}

#[pymethods]
impl PyHoverEnv {
    #[new]
    fn new(
        py: Python<'_>,
        scenario: PyRef<'_, PyScenario>,
        variations: &Bound<'_, PyDict>,
        settings: &Bound<'_, PyDict>,
    ) -> PyResult<Self> {
        let task = task(py, &scenario, variations, settings)?;
        let action_size = task.action_size();
        Ok(Self { env: Mutex::new(HoverEnv::new(task)), action_size })
    }

    /// The action's length.
    #[getter]
    fn action_size(&self) -> usize {
        self.action_size
    }

    /// Starts an episode (`seed`: the random stream anew) and returns its first observation.
    #[pyo3(signature = (seed = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.env().reset(seed).map_err(|e| hover_error(py, e))?;
        Ok(self.observation(py))
    }

    /// One action: `(observation, reward, terminated, truncated, reason, time)`.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, f64, bool, bool, &'static str, f64)> {
        let action = action.as_slice()?;
        let outcome = self.env().step(action).map_err(|e| hover_error(py, e))?;
        let time = self.env().time();
        Ok((
            self.observation(py),
            outcome.reward,
            outcome.terminated,
            outcome.truncated,
            outcome.reason.name(),
            time,
        ))
    }

    /// The simulated time of the episode, s.
    #[getter]
    fn time(&mut self) -> f64 {
        self.env().time()
    }
}

/// Many vehicles of the hover task, stepped in Rust on a thread pool with next-step
/// autoreset.
#[pyclass(name = "HoverBatch", module = "tmav._core")]
pub(crate) struct PyHoverBatch {
    batch: Mutex<HoverBatch>,
    count: usize,
    action_size: usize,
    /// The actions of the step, copied from Python's array (kept between steps, so a step
    /// allocates nothing here).
    actions: Vec<f64>,
}

type Arrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// A step's actions as Python hands them: the action space's float32, or float64.
#[derive(FromPyObject)]
enum Actions<'py> {
    Single(PyReadonlyArray2<'py, f32>),
    Double(PyReadonlyArray2<'py, f64>),
}

impl Actions<'_> {
    fn shape(&self) -> &[usize] {
        match self {
            Actions::Single(a) => a.shape(),
            Actions::Double(a) => a.shape(),
        }
    }

    /// Copies the actions into `out` as f64 (exact from f32, as NumPy converts them for a
    /// single environment): Python threads may write to the array while the GIL is released.
    fn copy_to(&self, out: &mut Vec<f64>) -> PyResult<()> {
        out.clear();
        match self {
            Actions::Single(a) => out.extend(a.as_slice()?.iter().map(|&x| f64::from(x))),
            Actions::Double(a) => out.extend_from_slice(a.as_slice()?),
        }
        Ok(())
    }
}

/// New arrays for every vehicle's results (new each step: Gymnasium's vector environments
/// hand out arrays that the next step does not overwrite), and a batch step that writes
/// into them.
fn step_arrays<'py>(
    py: Python<'py>,
    count: usize,
    fill: impl FnOnce(Rows<'_>) -> Result<(), HoverError> + Send,
) -> PyResult<Arrays<'py>> {
    let observations = PyArray2::<f64>::zeros(py, [count, OBSERVATION_SIZE], false);
    let rewards = PyArray1::<f64>::zeros(py, count, false);
    let terminated = PyArray1::<bool>::zeros(py, count, false);
    let truncated = PyArray1::<bool>::zeros(py, count, false);
    {
        let (mut o, mut r) = (observations.readwrite(), rewards.readwrite());
        let (mut te, mut tr) = (terminated.readwrite(), truncated.readwrite());
        let rows = Rows {
            observations: o.as_slice_mut()?,
            rewards: r.as_slice_mut()?,
            terminated: te.as_slice_mut()?,
            truncated: tr.as_slice_mut()?,
        };
        // The arrays are new and no Python code holds them yet, so nothing else touches
        // them while the GIL is released.
        py.detach(|| fill(rows)).map_err(|e| hover_error(py, e))?;
    }
    Ok((observations, rewards, terminated, truncated))
}

impl PyHoverBatch {
    fn batch(&mut self) -> &mut HoverBatch {
        self.batch.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

#[pymethods]
impl PyHoverBatch {
    #[new]
    #[pyo3(signature = (scenario, variations, settings, count, threads = None))]
    fn new(
        py: Python<'_>,
        scenario: PyRef<'_, PyScenario>,
        variations: &Bound<'_, PyDict>,
        settings: &Bound<'_, PyDict>,
        count: usize,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        let task = task(py, &scenario, variations, settings)?;
        let action_size = task.action_size();
        let batch = HoverBatch::new(task, count, threads).map_err(|e| hover_error(py, e))?;
        let actions = Vec::with_capacity(count * action_size);
        Ok(Self { batch: Mutex::new(batch), count, action_size, actions })
    }

    /// Vehicles.
    #[getter]
    fn count(&self) -> usize {
        self.count
    }

    /// Resets every vehicle (`seeds[i]` for vehicle `i`, `None` to go on), or those whose
    /// `mask` entry is true, and returns the observations (the others' current ones).
    #[pyo3(signature = (seeds, mask = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Vec<Option<u64>>,
        mask: Option<Vec<bool>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (count, batch) = (self.count, self.batch());
        Ok(step_arrays(py, count, |rows| batch.reset(&seeds, mask.as_deref(), rows))?.0)
    }

    /// One step of every vehicle (`actions`: float32 or float64, shape
    /// `(count, action_size)`): observations, rewards, terminations, truncations.
    fn step<'py>(&mut self, py: Python<'py>, actions: Actions<'py>) -> PyResult<Arrays<'py>> {
        let shape = actions.shape();
        if shape != [self.count, self.action_size] {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "actions must have shape ({}, {}), got {shape:?}",
                self.count, self.action_size
            )));
        }
        actions.copy_to(&mut self.actions)?;
        let Self { batch, actions, count, .. } = self;
        let batch = batch.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner);
        step_arrays(py, *count, |rows| batch.step(actions, rows))
    }

    /// Each vehicle's simulated time in its episode, s.
    #[getter]
    fn times<'py>(&mut self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.batch().envs().iter().map(HoverEnv::time).collect::<Vec<_>>().into_pyarray(py)
    }
}
