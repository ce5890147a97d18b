"""tmav for Python: tethered-multirotor scenarios, runs as NumPy arrays, your controller in
the loop, the tether's model functions, and (``tmav.gym``) a Gymnasium environment.

>>> import tmav
>>> scenario = tmav.Scenario.from_file("fixtures/paper-free.json")  # doctest: +SKIP
>>> result = tmav.run(scenario)                                      # doctest: +SKIP
>>> result.columns["z"][-1], result.summary["rms_error"]            # doctest: +SKIP

See docs/python.md in the repository for the walk-through.
"""

from importlib import resources as _resources

from tmav._core import (
    TRAJECTORY_COLUMNS,
    BaseObservation,
    ControllerError,
    GainDesign,
    Observation,
    RotorsObservation,
    RotorThrusts,
    Scenario,
    ScenarioError,
    Simulation,
    SimulationError,
    Target,
    TensionLoop,
    TetherCoefficients,
    TetherMaterial,
    TetherObservation,
    ThrustAttitude,
    ThrustNormal,
    ThrustTorque,
    Winch,
    design_gains,
    run,
    run_many,
)
from tmav._result import RunResult

__version__ = "0.1.0"

__all__ = [
    "TRAJECTORY_COLUMNS",
    "BaseObservation",
    "ControllerError",
    "GainDesign",
    "Observation",
    "RotorThrusts",
    "RotorsObservation",
    "RunResult",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "SimulationError",
    "Target",
    "TensionLoop",
    "TetherCoefficients",
    "TetherMaterial",
    "TetherObservation",
    "ThrustAttitude",
    "ThrustNormal",
    "ThrustTorque",
    "Winch",
    "design_gains",
    "packaged_scenario",
    "run",
    "run_many",
]


def packaged_scenario(name: str) -> Scenario:
    """A scenario shipped with the package: ``"tethered-hover"`` (the Gymnasium task's)."""
    path = _resources.files("tmav") / "data" / f"{name}.json"
    if not path.is_file():
        shipped = sorted(p.name[: -len(".json")] for p in (_resources.files("tmav") / "data").iterdir())
        raise ValueError(f"no packaged scenario {name!r}; there are: {', '.join(shipped)}")
    return Scenario.from_json(path.read_text())
