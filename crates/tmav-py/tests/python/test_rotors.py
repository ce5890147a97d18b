"""Rotor-level control from Python: a controller returning ``tmav.RotorThrusts``, the rotors in
the observation (``observation.rotors``) and the simulation's rotor records
(``Simulation.rotor_commands``, ``Simulation.rotor_thrusts``).

Checked against the built-in laws: a Python controller that commands, step by step, the rotor
thrusts that the built-in inner loop and allocation commanded flies the same flight, bit for
bit (the plant sees the same commands, so nothing but the route the commands take differs);
and the observed rotor speeds give the recorded rotor thrusts by the rotor law
``T = effectiveness kT w^2`` (D18), computed here from the scenario's own coefficients.
"""

import math

import numpy as np
import pytest

import tmav
from conftest import FIXTURES

#: Columns that only the built-in laws fill (the setpoints they aimed for); a rotor-level
#: program has none.
SETPOINT_COLUMNS = {"commanded_tilt_deg", "torque_cmd_x", "torque_cmd_y", "torque_cmd_z"}


def fixture(name, **values):
    scenario = tmav.Scenario.from_file(FIXTURES / f"{name}.json")
    return scenario.with_values(values) if values else scenario


def rotor_level(scenario):
    """The same scenario with position and attitude left to the program."""
    document = scenario.to_dict()
    document["position_control"] = {"kind": "external"}
    document["attitude_control"] = {"kind": "external"}
    return tmav.Scenario.from_dict(document)


def built_in_commands(scenario, count):
    """The rotor commands of the built-in laws at the first ``count`` steps' starts, stepped
    from Python. Flown two steps longer than the scenario: after its last step a simulation
    also applies the end time's command (for the last record), so the record of the last
    step's own command is gone by then."""
    dt = scenario.to_dict()["simulation"]["dt"]
    duration = scenario.to_dict()["simulation"]["duration"]
    simulation = tmav.Simulation(scenario.with_values({"simulation.duration": duration + 2 * dt}))
    commands = []
    while len(commands) < count:
        simulation.step()
        commands.append(simulation.rotor_commands)
    return commands


class Replay:
    """Commands, at each step, the rotor thrusts the built-in laws commanded at that step."""

    def __init__(self, commands, dt):
        self.commands, self.dt = commands, dt

    def command(self, observation, target):
        return tmav.RotorThrusts(self.commands[round(observation.time / self.dt)])


@pytest.mark.parametrize(
    "name, duration",
    [("paper-free-octocopter", 12.0), ("hover-free-octocopter-rotor-fail", 22.0)],
)
def test_python_rotor_thrusts_fly_the_built_in_flight_bit_for_bit(name, duration):
    """Through the step response (paper-free-octocopter) and through a rotor failure and the
    reallocation without it (rotor 1 off at 20 s, known at 20.1 s): every column the plant
    writes is identical; only the built-in laws' setpoints are missing."""
    scenario = fixture(name, **{"simulation.duration": duration})
    expected = tmav.run(scenario)
    # One command per step and one at the end time (for the last record).
    commands = built_in_commands(scenario, scenario.n_steps + 1)
    assert all(len(c) == 8 for c in commands)
    dt = scenario.to_dict()["simulation"]["dt"]
    result = tmav.Simulation(rotor_level(scenario), controller=Replay(commands, dt)).run()
    compared = [c for c in expected.columns if c not in SETPOINT_COLUMNS]
    assert len(compared) > 40
    for column in compared:
        assert np.array_equal(result.columns[column], expected.columns[column], equal_nan=True), column
    # The summary's flight metrics too; the built-in laws' own (the commanded tilt, the torque
    # the allocation could not give) and the wall time are theirs alone.
    own = {"wall_time_s", "max_commanded_tilt_deg", "unallocated_torque_rms"}
    differing = {k for k in expected.summary if result.summary[k] != expected.summary[k]}
    assert differing <= own, differing
    assert result.summary["rms_error"] == expected.summary["rms_error"] > 0


def test_observed_rotor_speeds_give_the_recorded_thrusts_by_the_rotor_law():
    """``kT w^2`` of each observed speed is the thrust recorded for the step that starts there,
    to 1e-12 relative (the same product, the rounding of one multiplication apart); a failed
    rotor shows effectiveness 0 only after the detection delay, and its thrust is 0 from the
    failure on."""
    scenario = fixture("hover-free-octocopter-rotor-fail", **{"simulation.duration": 20.3})
    document = scenario.to_dict()
    kt = document["vehicle"]["rotors"]["rotor"]["thrust_coefficient"]
    simulation = tmav.Simulation(scenario)
    assert simulation.rotor_commands == [0.0] * 8
    checked = 0
    while not simulation.done:
        rotors = simulation.observation.rotors
        time = simulation.observation.time
        simulation.step()
        if simulation.done:
            # The end time's command is applied too (for the last record): its thrusts are
            # those of the speeds at the end.
            rotors, time = simulation.observation.rotors, simulation.observation.time
        assert rotors.count == 8 and len(rotors.speeds) == 8
        assert rotors.stuck == [False] * 8
        known_failed = time >= 20.1 - 1e-9
        assert rotors.effectiveness == [0.0 if known_failed else 1.0] + [1.0] * 7, time
        for k, (speed, thrust) in enumerate(zip(rotors.speeds, simulation.rotor_thrusts)):
            effectiveness = 0.0 if (k == 0 and time >= 20.0 - 1e-9) else 1.0
            assert math.isclose(thrust, effectiveness * kt * speed**2, rel_tol=1e-12, abs_tol=1e-15)
            checked += 1
    assert checked == 8 * scenario.n_steps and time == pytest.approx(20.3)


def test_a_vehicle_without_rotors_has_none():
    simulation = tmav.Simulation(fixture("paper-free"))
    assert simulation.observation.rotors is None
    simulation.step()
    assert simulation.rotor_commands is None and simulation.rotor_thrusts is None


def test_wrong_rotor_commands_are_refused_with_the_rule():
    scenario = rotor_level(fixture("paper-free-octocopter", **{"simulation.duration": 0.1}))
    with pytest.raises(tmav.SimulationError, match=r"one thrust per rotor \(8\), got 3"):
        tmav.Simulation(scenario, controller=lambda o, t: tmav.RotorThrusts([1.0, 1.0, 1.0])).run()
    with pytest.raises(ValueError, match="at most 16 rotors, got 17"):
        tmav.RotorThrusts([1.0] * 17)
    # With a built-in attitude loop the program commands a normal or an attitude, not rotors.
    document = fixture("paper-free-octocopter", **{"simulation.duration": 0.1}).to_dict()
    document["position_control"] = {"kind": "external"}
    inner_loop = tmav.Scenario.from_dict(document)
    with pytest.raises(tmav.SimulationError, match="not rotor thrusts"):
        tmav.Simulation(inner_loop, controller=lambda o, t: tmav.RotorThrusts([2.6] * 8)).run()
