//! `tmav.Simulation`: the stepping simulation of a scenario, flying a Python controller for
//! the parts the scenario leaves to a program (`"kind": "external"`).
//!
//! The controller is any callable `f(observation, target) -> command`, or an object with
//! `command(observation, target)` and optionally `reset()`. [`PythonController`] implements
//! [`tmav_control::Controller`] around it: the simulation calls it once per control step,
//! exactly as it calls a Rust controller. An exception in it, or a return value that is not a
//! command, stops the run and is raised as `tmav.ControllerError` naming the time (the
//! original exception as its `__cause__`).

use std::sync::Mutex;

use pyo3::prelude::*;
use tmav_control::{Command, Controller, Observation, Target};
use tmav_scenario::{Recording, RunError, RunOutput, Scenario};
use tmav_sim::NoProgram;

use crate::arguments::whole_number;
use crate::errors::{ControllerError, simulation_error, timed};
use crate::interface::{PyObservation, PyTarget, command_of};
use crate::result::RunParts;
use crate::scenario::PyScenario;
use tmav_sim::Readable;

/// A Python object in the loop.
pub(crate) struct PythonController {
    /// What is called each step: the object's `command` method, or the object itself.
    command: Py<PyAny>,
    /// Its `reset` method, if it has one.
    reset: Option<Py<PyAny>>,
    /// The last target handed over, reused while it holds (one object less a step).
    target: Option<(Target, Py<PyTarget>)>,
    /// The first failure, with the time of its step; the run stops there.
    failure: Option<(f64, PyErr)>,
}

impl PythonController {
    fn new(py: Python<'_>, object: &Bound<'_, PyAny>) -> PyResult<Self> {
        let command = match object.getattr_opt("command")? {
            Some(method) if method.is_callable() => method,
            _ if object.is_callable() => object.clone(),
            _ => {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "controller must be a callable f(observation, target) -> command, or an object with a command(observation, target) method",
                ));
            }
        };
        let reset = object.getattr_opt("reset")?.filter(|r| r.is_callable()).map(Bound::unbind);
        let _ = py;
        Ok(Self { command: command.unbind(), reset, target: None, failure: None })
    }

    fn target_object(&mut self, py: Python<'_>, target: &Target) -> PyResult<Py<PyTarget>> {
        match &self.target {
            Some((cached, object)) if cached == target => Ok(object.clone_ref(py)),
            _ => {
                let object = Py::new(py, PyTarget { target: *target })?;
                self.target = Some((*target, object.clone_ref(py)));
                Ok(object)
            }
        }
    }

    fn call(
        &mut self,
        py: Python<'_>,
        observation: &Observation,
        target: &Target,
    ) -> PyResult<Command> {
        let target = self.target_object(py, target)?;
        let observation = Bound::new(py, PyObservation { observation: *observation })?;
        let returned = self.command.bind(py).call1((observation, target))?;
        command_of(&returned)
    }

    /// The failure that stopped the run, taken.
    fn take_failure(&mut self) -> Option<(f64, PyErr)> {
        self.failure.take()
    }
}

impl Controller for PythonController {
    fn command(&mut self, observation: &Observation, target: &Target) -> Command {
        if self.failure.is_some() {
            return Command::NONE;
        }
        Python::attach(|py| match self.call(py, observation, target) {
            Ok(command) => command,
            Err(error) => {
                // No command: the simulation refuses the step, and `step` raises this.
                self.failure = Some((observation.time, error));
                Command::NONE
            }
        })
    }

    fn reset(&mut self) {
        self.target = None;
        self.failure = None;
        if let Some(reset) = &self.reset {
            Python::attach(|py| {
                if let Err(error) = reset.call0(py) {
                    self.failure = Some((0.0, error));
                }
            });
        }
    }
}

/// The simulation behind a `tmav.Simulation`.
enum Stepping {
    BuiltIn(tmav_scenario::Simulation<NoProgram>),
    Program(tmav_scenario::Simulation<PythonController>),
}

impl Stepping {
    fn step(&mut self) -> Result<(), RunError> {
        match self {
            Stepping::BuiltIn(s) => s.step(),
            Stepping::Program(s) => s.step(),
        }
    }

    fn is_done(&self) -> bool {
        match self {
            Stepping::BuiltIn(s) => s.is_done(),
            Stepping::Program(s) => s.is_done(),
        }
    }

    fn observation(&self) -> &Observation {
        match self {
            Stepping::BuiltIn(s) => s.observation(),
            Stepping::Program(s) => s.observation(),
        }
    }

    fn plant(&self) -> &tmav_sim::Plant {
        match self {
            Stepping::BuiltIn(s) => s.plant(),
            Stepping::Program(s) => s.plant(),
        }
    }

    fn steps_done(&self) -> usize {
        self.plant().steps_done()
    }

    fn reset(&mut self) {
        match self {
            Stepping::BuiltIn(s) => s.reset(),
            Stepping::Program(s) => s.reset(),
        }
    }

    fn finish(self) -> RunOutput {
        match self {
            Stepping::BuiltIn(s) => s.finish(),
            Stepping::Program(s) => s.finish(),
        }
    }
}

/// What a `tmav.Simulation` holds.
struct State {
    scenario: Scenario,
    controller: Option<Py<PyAny>>,
    recording: Recording,
    /// `None` once finished (until `reset`).
    stepping: Option<Stepping>,
    /// What could be read when it finished (`Some` exactly while `stepping` is `None`).
    ended: Option<Ended>,
    result: Option<Py<PyAny>>,
}

/// What a finished simulation still shows: its state at the end.
struct Ended {
    observation: Observation,
    steps_done: usize,
    rotor_commands: Option<Vec<f64>>,
    rotor_thrusts: Option<Vec<f64>>,
}

impl Ended {
    fn of(stepping: &Stepping) -> Self {
        let record = stepping.plant().rotor_record();
        Self {
            observation: *stepping.observation(),
            steps_done: stepping.steps_done(),
            rotor_commands: record.map(|(commanded, _, _)| commanded.to_vec()),
            rotor_thrusts: record.map(|(_, thrusts, _)| thrusts.to_vec()),
        }
    }
}

/// Steps between two checks for Ctrl-C in `run` (a few milliseconds of flight).
const SIGNAL_CHECK_INTERVAL: usize = 4096;

/// A scenario's simulation, one 2-ms control step at a time, with a Python controller for the
/// parts the scenario leaves to a program. `step` until `done`, then `finish()` for the same
/// `tmav.RunResult` that `tmav.run` returns; `run()` does both.
#[pyclass(name = "Simulation", module = "tmav")]
pub(crate) struct PySimulation {
    // Only ever used through `&mut self`: the lock makes the class shareable between Python
    // threads, and `get_mut` never blocks (a controller calling back into its own simulation
    // is refused by PyO3's borrow check instead of deadlocking).
    state: Mutex<State>,
}

fn build(py: Python<'_>, state: &State) -> PyResult<Stepping> {
    let mismatch = |e: tmav_sim::ProgramMismatch| pyo3::exceptions::PyValueError::new_err(e.0);
    match &state.controller {
        None if state.scenario.needs_program() => {
            Err(pyo3::exceptions::PyValueError::new_err(format!(
                "scenario {:?} leaves {} to a program: pass controller=...",
                state.scenario.name(),
                state.scenario.program_parts().join(" and ")
            )))
        }
        None => {
            Ok(Stepping::BuiltIn(state.scenario.simulation(state.recording).map_err(mismatch)?))
        }
        Some(object) => {
            let controller = PythonController::new(py, object.bind(py))?;
            if !state.scenario.needs_program() {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "scenario {:?} has built-in laws for every part, so the controller would never fly: set position_control (and, as needed, attitude_control, tether.tension_control) to {{\"kind\": \"external\"}}, e.g. scenario.to_dict() edited and Scenario.from_dict",
                    state.scenario.name()
                )));
            }
            let simulation =
                state.scenario.simulation_with(controller, state.recording).map_err(mismatch)?;
            Ok(Stepping::Program(simulation))
        }
    }
}

impl PySimulation {
    fn state(&mut self) -> &mut State {
        self.state.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl State {
    /// What it ended in, once finished.
    fn ended(&self) -> PyResult<&Ended> {
        self.ended.as_ref().ok_or_else(|| {
            pyo3::exceptions::PyRuntimeError::new_err("the simulation has neither run nor ended")
        })
    }

    fn stepping(&mut self) -> PyResult<&mut Stepping> {
        self.stepping.as_mut().ok_or_else(|| {
            pyo3::exceptions::PyRuntimeError::new_err(
                "the simulation is finished: call reset() to fly it again",
            )
        })
    }

    /// Up to `count` steps, fewer at the end; a stop raises.
    fn advance(&mut self, py: Python<'_>, count: usize) -> PyResult<()> {
        let name = self.scenario.name().to_owned();
        let stepping = self.stepping()?;
        for k in 0..count {
            if stepping.is_done() {
                break;
            }
            if let Err(error) = stepping.step() {
                return Err(stop_error(py, &name, stepping, &error));
            }
            if k % SIGNAL_CHECK_INTERVAL == SIGNAL_CHECK_INTERVAL - 1 {
                py.check_signals()?;
            }
        }
        Ok(())
    }
}

/// The exception for a run that stopped: the controller's own, if it failed.
fn stop_error(py: Python<'_>, name: &str, stepping: &mut Stepping, error: &RunError) -> PyErr {
    let failure = match stepping {
        Stepping::Program(simulation) => {
            simulation.program_mut().and_then(PythonController::take_failure)
        }
        Stepping::BuiltIn(_) => None,
    };
    let Some((time, cause)) = failure else {
        return simulation_error(py, &format!("{name}: "), error);
    };
    controller_error(py, &format!("{name}: the controller failed at t = {time:.3} s"), time, cause)
}

/// `tmav.ControllerError` reading `{what}: {cause!r}` at `time`, `cause` as its `__cause__`;
/// Ctrl-C and SystemExit pass through as they are.
fn controller_error(py: Python<'_>, what: &str, time: f64, cause: PyErr) -> PyErr {
    if !cause.is_instance_of::<pyo3::exceptions::PyException>(py) {
        return cause;
    }
    let shown = cause.value(py).repr().map_or_else(|_| cause.to_string(), |r| r.to_string());
    let raised = timed::<ControllerError>(py, format!("{what}: {shown}"), time);
    raised.set_cause(py, Some(cause));
    raised
}

#[pymethods]
impl PySimulation {
    /// The simulation of `scenario` flying `controller` for the parts the scenario leaves to
    /// a program (`None` when it has built-in laws for every part). `record=False` keeps the
    /// metrics only (the result's columns are then empty).
    #[new]
    #[pyo3(signature = (scenario, controller = None, record = true))]
    fn new(
        py: Python<'_>,
        scenario: PyRef<'_, PyScenario>,
        controller: Option<Py<PyAny>>,
        record: bool,
    ) -> PyResult<Self> {
        let recording = if record { Recording::Samples } else { Recording::SummaryOnly };
        let mut state = State {
            scenario: scenario.scenario.clone(),
            controller,
            recording,
            stepping: None,
            ended: None,
            result: None,
        };
        state.stepping = Some(build(py, &state)?);
        Ok(Self { state: Mutex::new(state) })
    }

    /// One control step (or `count` of them, fewer at the end). A run that stops raises
    /// `tmav.SimulationError` (`tmav.ControllerError` when the controller failed).
    #[pyo3(signature = (count = None), text_signature = "($self, count=1)")]
    fn step(&mut self, py: Python<'_>, count: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let rule = "a whole number of steps, at least 0";
        let count = count.map_or(Ok(1), |n| whole_number(n, "count", 0..=usize::MAX, rule))?;
        self.state().advance(py, count)
    }

    /// Steps to the end and returns `finish()`.
    fn run(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.state().advance(py, usize::MAX)?;
        self.finish(py)
    }

    /// The records and the summary as a `tmav.RunResult` (of the steps done so far if the run
    /// is not done). The simulation is then finished: `reset()` flies it again.
    fn finish(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let state = self.state();
        let Some(stepping) = state.stepping.take() else {
            return state.result.as_ref().map(|r| r.clone_ref(py)).ok_or_else(|| {
                pyo3::exceptions::PyRuntimeError::new_err("the simulation is finished")
            });
        };
        state.ended = Some(Ended::of(&stepping));
        let result = RunParts::of(&stepping.finish()).into_python(py)?;
        state.result = Some(result.clone_ref(py));
        Ok(result)
    }

    /// The result once finished (`None` before).
    #[getter]
    fn result(&mut self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.state().result.as_ref().map(|r| r.clone_ref(py))
    }

    /// Back to t = 0: the plant rebuilt, the built-in laws and the controller reset (its
    /// `reset()` called), the records cleared. An exception in the controller's `reset()`
    /// raises `tmav.ControllerError` (the original as its `__cause__`, `time` 0).
    fn reset(&mut self, py: Python<'_>) -> PyResult<()> {
        let state = self.state();
        state.result = None;
        state.ended = None;
        match &mut state.stepping {
            Some(stepping) => stepping.reset(),
            None => {
                let mut stepping = build(py, state)?;
                stepping.reset();
                state.stepping = Some(stepping);
            }
        }
        if let Some(Stepping::Program(simulation)) = &mut state.stepping
            && let Some((time, cause)) =
                simulation.program_mut().and_then(PythonController::take_failure)
        {
            let what = format!("{}: the controller's reset() failed", state.scenario.name());
            return Err(controller_error(py, &what, time, cause));
        }
        Ok(())
    }

    /// The current time, s (once finished, the time it ended at).
    #[getter]
    fn time(&mut self) -> PyResult<f64> {
        let state = self.state();
        match &state.stepping {
            Some(stepping) => Ok(stepping.observation().time),
            None => Ok(state.ended()?.observation.time),
        }
    }

    /// Whether the run has reached its end (or stopped, or is finished).
    #[getter]
    fn done(&mut self) -> bool {
        self.state().stepping.as_ref().is_none_or(Stepping::is_done)
    }

    /// Steps done.
    #[getter]
    fn steps_done(&mut self) -> PyResult<usize> {
        let state = self.state();
        match &state.stepping {
            Some(stepping) => Ok(stepping.steps_done()),
            None => Ok(state.ended()?.steps_done),
        }
    }

    /// Steps to run in all.
    #[getter]
    fn n_steps(&mut self) -> usize {
        self.state().scenario.n_steps()
    }

    /// The rotors' thrust commands of the last step (N, one per rotor, as the plant took
    /// them: after the allocation for a built-in attitude loop, the program's own for
    /// `RotorThrusts`); zeros before the first step, `None` without rotors.
    #[getter]
    fn rotor_commands(&mut self) -> PyResult<Option<Vec<f64>>> {
        let state = self.state();
        match &state.stepping {
            Some(stepping) => {
                Ok(stepping.plant().rotor_record().map(|(commanded, _, _)| commanded.to_vec()))
            }
            None => Ok(state.ended()?.rotor_commands.clone()),
        }
    }

    /// The rotors' actual thrusts at the start of the last step (N, `effectiveness kT w^2`
    /// at the motors' speeds then, the speeds the observation before that step showed);
    /// `None` without rotors.
    #[getter]
    fn rotor_thrusts(&mut self) -> PyResult<Option<Vec<f64>>> {
        let state = self.state();
        match &state.stepping {
            Some(stepping) => {
                Ok(stepping.plant().rotor_record().map(|(_, thrusts, _)| thrusts.to_vec()))
            }
            None => Ok(state.ended()?.rotor_thrusts.clone()),
        }
    }

    /// What the controllers see now.
    #[getter]
    fn observation(&mut self) -> PyResult<PyObservation> {
        let state = self.state();
        let observation = match &state.stepping {
            Some(stepping) => *stepping.observation(),
            None => state.ended()?.observation,
        };
        Ok(PyObservation { observation })
    }

    fn __repr__(&mut self) -> String {
        let state = self.state();
        let (time, finished) = match (&state.stepping, &state.ended) {
            (Some(stepping), _) => (stepping.observation().time, ""),
            (None, ended) => {
                (ended.as_ref().map_or(f64::NAN, |e| e.observation.time), ", finished")
            }
        };
        format!(
            "Simulation({:?}, time={} s, n_steps={}{finished})",
            state.scenario.name(),
            Readable(time),
            state.scenario.n_steps()
        )
    }
}
