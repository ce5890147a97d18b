"""A Python controller flies the rotors one by one (``tmav.RotorThrusts``) and reads them
(``observation.rotors``), on the octocopter of ``paper-free-octocopter`` with its position and
attitude control external.

The checks are independent of the simulator's own laws: a hover at ``m g / 8`` a rotor must
stay put; a step to ``1.1 m g / 8`` a rotor must climb as the closed form of D17's first-order
motor (speed ``w_c - (w_c - w_0) exp(-t / tau_up)``, thrust ``k w**2``) integrated twice. (The
replay of the built-in allocation to the same bits, ``k w**2`` of the observed speeds against
the recorded thrusts, a detected failure and the refusals are in ``test_rotors.py``.)
"""

import math

import numpy as np
import pytest

import tmav
from conftest import FIXTURES
from test_rotors import rotor_level


def rotor_scenario():
    """``paper-free-octocopter`` with the rotors flown by the program, at hover speed at t = 0."""
    document = tmav.Scenario.from_file(FIXTURES / "paper-free-octocopter.json").to_dict()
    document["vehicle"]["rotors"]["initial_speed"] = "hover"
    document["simulation"]["duration"] = 2.0
    return rotor_level(tmav.Scenario.from_dict(document))


def vehicle_constants(scenario):
    document = scenario.to_dict()
    rotor = document["vehicle"]["rotors"]["rotor"]
    return (
        document["vehicle"]["mass"],
        document["environment"]["gravity"],
        rotor["thrust_coefficient"],
        rotor["time_constant_up"],
    )


def constant_thrusts(thrust):
    return lambda observation, target: tmav.RotorThrusts([thrust] * 8)


def test_eight_equal_thrusts_of_m_g_over_8_hold_the_hover():
    """Tolerance 1e-9 m over 2 s: the thrusts sum to ``m g`` up to rounding (1e-15 N), which
    moves the vehicle by 1e-14 m; any real imbalance (a wrong rotor order, a lost command)
    moves it by metres."""
    scenario = rotor_scenario()
    mass, gravity, _, _ = vehicle_constants(scenario)
    hover = mass * gravity / 8.0
    result = tmav.Simulation(scenario, controller=constant_thrusts(hover)).run()
    for axis in ("x", "y", "z"):
        assert np.max(np.abs(result[axis])) < 1e-9, axis
    for k in range(1, 9):
        assert np.all(result[f"rotor_{k}_command"] == hover)
        np.testing.assert_allclose(result[f"rotor_{k}_thrust"], hover, rtol=1e-12, atol=0)


def climb_closed_form(t, mass, gravity, k, tau, w0, wc):
    """Height of a body lifted by eight rotors whose speed follows ``w_c - d exp(-t/tau)``,
    ``d = w_c - w_0``, from rest at z = 0: ``z'' = 8 k w**2 / m - g`` integrated twice."""
    d = wc - w0
    e1 = tau * (t - tau * (1.0 - np.exp(-t / tau)))
    e2 = (tau / 2.0) * (t - (tau / 2.0) * (1.0 - np.exp(-2.0 * t / tau)))
    lift = wc**2 * t**2 / 2.0 - 2.0 * wc * d * e1 + d**2 * e2
    return 8.0 * k / mass * lift - gravity * t**2 / 2.0


def test_a_step_in_the_rotor_thrusts_climbs_as_the_first_order_motors_closed_form():
    """Tolerance 1e-7 m over 2 s (the climb reaches 1.9 m): RK4 at 2 ms integrates the motors'
    exponential forcing (time constant 20 ms) with an error measured at 1.2e-9 m; a wrong lag
    (the down constant of 40 ms, or none) misses by 4 cm."""
    scenario = rotor_scenario()
    mass, gravity, k, tau = vehicle_constants(scenario)
    hover = mass * gravity / 8.0
    result = tmav.Simulation(scenario, controller=constant_thrusts(1.1 * hover)).run()
    t = result["t"]
    expected = climb_closed_form(t, mass, gravity, k, tau, math.sqrt(hover / k), math.sqrt(1.1 * hover / k))
    assert expected[-1] > 1.5
    assert np.max(np.abs(result["z"] - expected)) < 1e-7
    assert np.max(np.abs(result["x"])) < 1e-9 and np.max(np.abs(result["y"])) < 1e-9


def test_rotor_commands_on_a_vehicle_without_rotors_are_refused():
    """The count and the limit of 16 are ``test_rotors.py``'s; here, a vehicle modelled by its
    total thrust has no rotors to observe or to command."""
    free = tmav.Scenario.from_file(FIXTURES / "paper-free.json").to_dict()
    free["position_control"] = {"kind": "external"}
    seen = []

    def rotors_on_a_plain_vehicle(observation, target):
        seen.append(observation.rotors)
        return tmav.RotorThrusts([2.6] * 8)

    plain = tmav.Simulation(tmav.Scenario.from_dict(free), controller=rotors_on_a_plain_vehicle)
    with pytest.raises(tmav.SimulationError):
        plain.run()
    assert seen == [None]
