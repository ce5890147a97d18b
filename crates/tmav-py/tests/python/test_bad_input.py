"""Bad or odd input found by trying the package as a new user: each is refused with an
exception of a sensible type whose message names the argument (or field) and the rule, or
now does what a user expects; none crashes, hangs or gives a silent wrong answer."""

import copy
import math
import pickle
import re
import warnings

import numpy as np
import pytest

import tmav

gymnasium = pytest.importorskip("gymnasium")
import tmav.gym  # noqa: E402


def free_flight(duration=1.0, external=True):
    document = tmav.Scenario.from_file("fixtures/paper-free.json").to_dict()
    if external:
        document["position_control"] = {"kind": "external"}
    document["simulation"]["duration"] = duration
    return tmav.Scenario.from_dict(document)


def hold(observation, target):
    return tmav.ThrustNormal(2.132 * 9.796, (0.0, 0.0, 1.0))


# Scenarios


def test_from_dict_of_something_that_is_not_a_dict_names_the_argument():
    for document in ([1], "abc", 3.0):
        with pytest.raises(TypeError, match=r"document must be a dict .* got (list|str|float)"):
            tmav.Scenario.from_dict(document)


def test_from_dict_refusals_give_no_position_in_text_the_user_never_wrote():
    """A dict is written out as JSON inside from_dict, so serde's "at line 1 column 476" would
    point into that text; the field path says where, and the position is left out."""
    document = tmav.Scenario.from_file("fixtures/paper-free.json").to_dict()
    document["vehicle"]["mass"] = "heavy"
    with pytest.raises(tmav.ScenarioError) as raised:
        tmav.Scenario.from_dict(document)
    assert str(raised.value) == 'vehicle.mass: invalid type: string "heavy", expected f64'
    del document["vehicle"]["mass"]
    with pytest.raises(tmav.ScenarioError, match=r"^vehicle: missing field `mass`$"):
        tmav.Scenario.from_dict(document)
    # The same text through from_json keeps its position, which is the user's own.
    with pytest.raises(tmav.ScenarioError, match=r"^<json text>: vehicle: missing field `mass` at line 1 column \d+$"):
        import json
        tmav.Scenario.from_json(json.dumps(document))


def test_with_values_refuses_a_bool_as_a_number():
    with pytest.raises(tmav.ScenarioError, match=r"vehicle.mass: must be set to a number, got True") as raised:
        free_flight().with_values({"vehicle.mass": True})
    assert raised.value.path == "vehicle.mass"


def test_a_scenario_pickles_and_copies_to_an_equal_scenario():
    scenario = tmav.Scenario.from_file("fixtures/paper-tethered.json")
    again = pickle.loads(pickle.dumps(scenario))
    assert again == scenario and again.to_json() == scenario.to_json()
    assert copy.deepcopy(scenario) == scenario and copy.copy(scenario) is scenario


# Runs


def test_run_many_takes_any_iterable_and_names_what_is_not_a_scenario():
    scenario = free_flight(external=False)
    results = tmav.run_many(s for s in [scenario])
    assert len(results) == 1 and results[0].summary == tmav.run(scenario).summary | {"wall_time_s": results[0].summary["wall_time_s"]}
    with pytest.raises(TypeError, match=r"scenarios\[1\] must be a tmav.Scenario, got int"):
        tmav.run_many([scenario, 3])


@pytest.mark.parametrize("threads", [0, -1])
def test_run_many_refuses_threads_below_one_naming_it(threads):
    with pytest.raises(ValueError, match=rf"threads must be at least 1 .* got {threads}"):
        tmav.run_many([free_flight(external=False)], threads=threads)


def test_step_with_a_negative_count_is_refused_naming_it():
    simulation = tmav.Simulation(free_flight(), controller=hold)
    with pytest.raises(ValueError, match=r"count must be .* at least 0, got -1"):
        simulation.step(-1)
    assert simulation.steps_done == 0


def test_a_finished_simulation_still_shows_where_it_ended():
    simulation = tmav.Simulation(free_flight(), controller=hold)
    simulation.step(10)
    live = simulation.observation.position
    result = simulation.finish()
    assert simulation.time == pytest.approx(0.02) and simulation.steps_done == 10
    assert simulation.observation.position == live
    assert result.summary["steps"] == 10 and "finished" in repr(simulation)
    with pytest.raises(RuntimeError, match="call reset"):
        simulation.step()
    simulation.reset()
    assert simulation.time == 0.0 and "finished" not in repr(simulation)


# Model functions


def test_tension_of_nan_is_nan_not_the_slack_zero():
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    assert math.isnan(c.tension(float("nan")))
    out = c.tension(np.array([0.001, np.nan, -1.0]))
    assert out[0] == c.kb * 0.001 and math.isnan(out[1]) and out[2] == 0.0
    with pytest.raises(ValueError, match="inner must be finite"):
        c.tension(0.001, inner=float("nan"))


def test_tension_takes_lists_integer_arrays_and_any_shape():
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    assert c.tension([0.001, 0.002]).tolist() == [c.kb * 0.001, c.kb * 0.002]
    assert c.tension(np.array([1, 2])).tolist() == [c.kb * 1.0, c.kb * 2.0]
    assert c.tension(np.full((2, 3), 0.001)).shape == (2, 3)
    assert c.frequency_response([1.0]).tolist() == c.frequency_response(np.array([1.0])).tolist()


def test_g_at_its_poles_and_at_non_finite_s_is_refused():
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    for pole in c.poles():
        with pytest.raises(ValueError, match=r"s = .* is a pole of G\(s\)"):
            c.transfer_function(pole)
    with pytest.raises(ValueError, match=r"angular_frequency\[1\] .* is a pole of G"):
        c.frequency_response(np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="s must be finite"):
        c.transfer_function(complex(float("nan"), 1.0))
    with pytest.raises(ValueError, match=r"angular_frequency\[0\] .* must be finite"):
        c.frequency_response(np.array([np.inf]))


def test_g_at_a_huge_frequency_is_its_limit_kb_over_s_not_nan():
    """The direct formula overflows near |s| = 1e154; G there is kb / s to within
    kb / (da |s|) relative, far below 1e-15 at these frequencies."""
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    for w in (1e160, 1e300):
        g = c.transfer_function(1j * w)
        assert g == pytest.approx(c.kb / (1j * w), rel=1e-15)
    loop = c.tension_loop(0.01)
    assert loop.transfer_function(1e300j) == pytest.approx(0.01 * c.kb / 1e300j, rel=1e-15)
    # At G's pole the closed loop is its limit, 1.
    assert loop.transfer_function(0.0) == 1.0


# The Gymnasium environments


def refused(error_type, pattern, f, *args, **kwargs):
    with pytest.raises(error_type, match=pattern) as raised:
        f(*args, **kwargs)
    return raised.value


@pytest.mark.parametrize(
    "name, value, rule",
    [
        ("frame_skip", -1, "must be a whole number, at least 1, got -1"),
        ("frame_skip", 2.5, "must be a whole number, at least 1, got 2.5"),
        ("max_episode_steps", None, "must be a whole number, at least 1, got None"),
        ("tilt_max_deg", "x", "must be a number, got 'x'"),
        ("tilt_max_deg", 0.0, "must lie strictly between 0 and 90 degrees, got 0"),
        ("tilt_max_deg", 95.0, "must lie strictly between 0 and 90 degrees, got 95"),
        ("max_reel_speed", "a", "must be a number or None, got 'a'"),
    ],
)
def test_a_setting_of_the_wrong_type_or_range_names_the_setting(name, value, rule):
    error = refused(tmav.ScenarioError, name, tmav.gym.TetheredHoverEnv, **{name: value})
    assert (error.path, error.rule) == (name, rule)


def test_a_uniform_draw_on_a_whole_number_field_is_refused_when_the_env_is_made():
    scenario = tmav.packaged_scenario("tethered-hover")
    path = "environment.wind.turbulence.seed"
    error = refused(tmav.ScenarioError, path, tmav.gym.TetheredHoverEnv, scenario=scenario, variations={path: (0, 10)})
    assert error.path == path and "whole-number field" in error.rule and '"seed"' in error.rule


def test_the_scenario_and_variations_arguments_must_have_their_types():
    refused(TypeError, r"scenario must be a tmav.Scenario, its dict or None, got str", tmav.gym.TetheredHoverEnv, scenario="x.json")
    refused(TypeError, r"variations must be a dict .* got list", tmav.gym.TetheredHoverEnv, variations=[1, 2])


@pytest.mark.parametrize("make", [tmav.gym.TetheredHoverEnv, lambda **k: tmav.gym.TetheredHoverVectorEnv(num_envs=2, **k)])
def test_a_render_mode_is_refused_as_the_environments_do_not_render(make):
    refused(ValueError, r"render_mode must be None.*got 'human'", make, render_mode="human")


def test_a_single_environment_refuses_actions_of_the_wrong_shape_or_type():
    env = tmav.gym.TetheredHoverEnv()
    env.reset(seed=0)
    refused(ValueError, r"actions must have shape \(3,\), got \(1, 3\)", env.step, np.zeros((1, 3)))
    refused(ValueError, r"actions must have shape \(3,\), got \(5,\)", env.step, np.zeros(5))
    refused(TypeError, r"actions must be real numbers, got dtype complex128", env.step, np.zeros(3, complex))
    refused(TypeError, r"actions must be real numbers, got dtype object", env.step, None)
    # Lists, ints and float32 are numbers of the right shape.
    for action in ([0, 0, 0], np.zeros(3, int), np.zeros(3, np.float32)):
        env.step(action)


def test_stepping_outside_an_episode_raises_gymnasiums_reset_needed():
    env = tmav.gym.TetheredHoverEnv(max_episode_steps=2)
    refused(gymnasium.error.ResetNeeded, r"call reset\(\) before step\(\)", env.step, np.zeros(3))
    env.reset(seed=0)
    env.step(np.zeros(3))
    assert env.step(np.zeros(3))[3]  # truncated
    refused(gymnasium.error.ResetNeeded, r"the episode has ended: call reset\(\)", env.step, np.zeros(3))
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=2, threads=1)
    refused(gymnasium.error.ResetNeeded, r"call reset\(\) before step\(\)", envs.step, np.zeros((2, 3)))


def test_seeds_outside_the_64_bit_range_are_refused_naming_the_seed():
    env = tmav.gym.TetheredHoverEnv()
    refused(ValueError, r"seed must lie in \[0, 2\*\*64\), got 18446744073709551616", env.reset, seed=2**64)
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=1)
    refused(ValueError, r"seed\[1\] must lie in \[0, 2\*\*64\), got -1", envs.reset, seed=[0, -1, 2])
    refused(ValueError, r"seed \+ num_envs - 1 must lie", envs.reset, seed=2**64 - 2)
    refused(TypeError, r"seed must be a whole number, a list of num_envs seeds or None, got float", envs.reset, seed=1.5)


def test_a_numpy_integer_seeds_the_vector_env_as_the_same_python_int():
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=1)
    first, _ = envs.reset(seed=np.int64(4))
    again, _ = envs.reset(seed=4)
    assert np.array_equal(first, again)


@pytest.mark.parametrize("name, value, error_type", [("num_envs", 0, tmav.ScenarioError), ("num_envs", -1, tmav.ScenarioError), ("num_envs", 2.0, TypeError), ("threads", -1, tmav.ScenarioError)])
def test_num_envs_and_threads_are_whole_numbers_at_least_one(name, value, error_type):
    arguments = {"num_envs": 2, name: value}
    error = refused(error_type, rf"{name}", tmav.gym.TetheredHoverVectorEnv, **arguments)
    assert str(value) in str(error) or type(value).__name__ in str(error)


def test_vector_actions_of_another_shape_are_refused_with_their_real_shape():
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=1)
    envs.reset(seed=0)
    for shape in [(9,), (3, 1, 3), (2, 3), (3, 4)]:
        refused(ValueError, rf"actions must have shape \(3, 3\), got {re_shape(shape)}", envs.step, np.zeros(shape))
    refused(TypeError, "actions must be real numbers", envs.step, np.zeros((3, 3), complex))


def re_shape(shape):
    return str(shape).replace("(", r"\(").replace(")", r"\)")


def test_reset_mask_resets_only_the_masked_vehicles():
    """As Gymnasium's own vector environments do: the masked vehicles start anew (with their
    seeds), the others go on where they were."""
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=2)
    start, _ = envs.reset(seed=10)
    for _ in range(5):
        moved, *_ = envs.step(np.full((3, 3), 0.3, np.float32))
    mask = np.array([True, False, True])
    after, _ = envs.reset(seed=10, options={"reset_mask": mask})
    assert np.array_equal(after[[0, 2]], start[[0, 2]])
    assert np.array_equal(after[1], moved[1])
    refused(ValueError, r"options\['reset_mask'\] must have shape \(3,\)", envs.reset, options={"reset_mask": np.array([True])})
    refused(TypeError, r"options\['reset_mask'\] must be a NumPy array of dtype bool", envs.reset, options={"reset_mask": [True] * 3})
    refused(ValueError, r"at least one True", envs.reset, options={"reset_mask": np.zeros(3, bool)})
    fresh = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=1)
    refused(tmav.ScenarioError, r"reset_mask\[1\]: is false for an environment that was never reset", fresh.reset, options={"reset_mask": mask})


# Whole-number arguments: a float or a bool is refused naming the argument and the rule (not
# PyO3's "'float' object cannot be interpreted as an integer", not True taken as 1).


@pytest.mark.parametrize("threads", [2.0, 1.5, True, "2"])
def test_run_many_refuses_threads_that_are_not_whole_numbers_naming_it(threads):
    refused(TypeError, rf"threads must be at least 1 \(a whole number, or None for one per core\), got {re.escape(repr(threads))}$", tmav.run_many, [free_flight(external=False)], threads=threads)


def test_run_many_takes_numpy_integers_as_threads():
    scenario = free_flight(external=False)
    assert tmav.run_many([scenario], threads=np.int64(1))[0].summary["steps"] == scenario.n_steps


@pytest.mark.parametrize("count", [1.5, 2.0, False, "3"])
def test_step_refuses_a_count_that_is_not_a_whole_number_naming_it(count):
    simulation = tmav.Simulation(free_flight(), controller=hold)
    refused(TypeError, r"count must be a whole number of steps, at least 0, got ", simulation.step, count)
    assert simulation.steps_done == 0
    simulation.step(np.int32(3))
    simulation.step()
    assert simulation.steps_done == 4


def test_points_per_decade_is_a_whole_number_from_1_to_10000():
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    rule = r"points_per_decade must be a whole number from 1 to 10,000, got "
    refused(TypeError, rule + r"2\.0", c.tension_loop, 0.01, 2.0)
    refused(TypeError, rule + "True", c.tension_loop, 0.01, points_per_decade=True)
    refused(ValueError, rule + "0", c.tension_loop, 0.01, 0)
    refused(ValueError, rule + "1000000000000", c.tension_loop, 0.01, 10**12)
    assert len(c.tension_loop(0.01, 2).angular_frequency) < len(c.tension_loop(0.01).angular_frequency)


@pytest.mark.parametrize("name", ["frame_skip", "max_episode_steps", "tilt_max_deg", "max_reel_speed", "tension_limit"])
def test_a_bool_for_a_setting_is_a_type_error_naming_it(name):
    refused(TypeError, rf"^{name} must be .*, got True$", tmav.gym.TetheredHoverEnv, **{name: True})
    refused(TypeError, rf"^{name} must be .*, got False$", tmav.gym.TetheredHoverVectorEnv, num_envs=1, **{name: False})


@pytest.mark.parametrize("name", ["num_envs", "threads"])
def test_a_bool_for_num_envs_or_threads_is_a_type_error_naming_it(name):
    refused(TypeError, rf"^{name} must be a whole number, got bool$", tmav.gym.TetheredHoverVectorEnv, **{"num_envs": 1, name: True})


# The controller's reset()


class ResetFails:
    """Holds the vehicle, and fails in reset() once told to."""

    def __init__(self):
        self.fail = False

    def command(self, observation, target):
        return hold(observation, target)

    def reset(self):
        if self.fail:
            raise KeyError("gains")


def test_an_exception_in_the_controllers_reset_is_a_controller_error_with_it_as_cause():
    controller = ResetFails()
    simulation = tmav.Simulation(free_flight(), controller=controller)
    simulation.step(5)
    controller.fail = True
    for finished in (False, True):  # reset of a running and of a finished simulation
        if finished:
            simulation.finish()
        error = refused(tmav.ControllerError, r"^paper-free: the controller's reset\(\) failed: KeyError\('gains'\)$", simulation.reset)
        assert isinstance(error, tmav.SimulationError) and isinstance(error.__cause__, KeyError)
        assert error.time == 0.0
    # Fixed, the next reset flies again from t = 0.
    controller.fail = False
    simulation.reset()
    simulation.step(3)
    assert simulation.steps_done == 3


def test_ctrl_c_in_the_controllers_reset_passes_through_as_it_is():
    class Interrupted(ResetFails):
        def reset(self):
            raise KeyboardInterrupt

    simulation = tmav.Simulation(free_flight(), controller=Interrupted())
    with pytest.raises(KeyboardInterrupt):
        simulation.reset()


def test_a_closed_vector_env_refuses_step_and_reset_and_closes_twice():
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=2, threads=1)
    envs.reset(seed=0)
    envs.step(np.zeros((2, 3), np.float32))
    envs.close()
    assert envs.closed
    envs.close()
    pattern = r"^TetheredHoverVectorEnv is closed: step\(\) and reset\(\) need a new environment$"
    refused(gymnasium.error.ClosedEnvironmentError, pattern, envs.step, np.zeros((2, 3), np.float32))
    refused(gymnasium.error.ClosedEnvironmentError, pattern, envs.reset, seed=0)
    # Through gymnasium.make_vec (its wrappers pass close on) the same.
    made = gymnasium.make_vec(tmav.gym.ENV_ID, num_envs=2, vectorization_mode="vector_entry_point", threads=1)
    made.reset(seed=0)
    made.close()
    refused(gymnasium.error.ClosedEnvironmentError, "is closed", made.step, np.zeros((2, 3), np.float32))


# Complex numbers where the model takes real ones


@pytest.mark.parametrize("elongation", [np.array([0.001 + 1e-3j]), [0.001j, 0.002], 1e-3j, np.complex128(1e-3)])
def test_tension_refuses_complex_elongations_instead_of_dropping_the_imaginary_part(elongation):
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # not NumPy's ComplexWarning either
        refused(TypeError, r"^elongation must be real numbers, got dtype complex128$", c.tension, elongation)


def test_frequency_response_refuses_complex_frequencies():
    """The float32 elongation is 0.001 to float32's precision, 6e-8 relative."""
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        refused(TypeError, r"^angular_frequency must be real numbers, got dtype complex128$", c.frequency_response, np.array([1.0 + 0j]))
        # Real numbers of every NumPy kind still go in.
        for w in ([1.0], np.array([1], np.int8), np.array([1.0], np.float32)):
            assert c.frequency_response(w).tolist() == c.frequency_response([1.0]).tolist()
        assert c.tension(np.float32(0.001)) == pytest.approx(c.kb * 0.001, rel=1e-7)
        assert c.tension([0.001]).tolist() == [c.kb * 0.001]


# Where a refused scenario's text came from


@pytest.mark.parametrize(
    "text, path, rule",
    [
        ("{not json", "", "line 1 column 2: key must be a string"),
        ("", "", "line 1 column 0: EOF while parsing a value"),
        ('{"name": 3}', "name", "invalid type: integer `3`, expected a string at line 1 column 10"),
    ],
)
def test_from_json_names_the_json_text_and_a_syntax_errors_position(tmp_path, text, path, rule):
    shown = f"{path}: {rule}" if path else rule
    error = refused(tmav.ScenarioError, rf"^<json text>: {re.escape(shown)}$", tmav.Scenario.from_json, text)
    assert (error.path, error.rule, error.errors) == (path, rule, [(path, rule)])
    # A file's message is the same after its name.
    file = tmp_path / "bad.json"
    file.write_text(text)
    error = refused(tmav.ScenarioError, rf"^{re.escape(str(file))}: {re.escape(shown)}$", tmav.Scenario.from_file, file)
    assert (error.path, error.rule) == (path, rule)


def test_a_syntax_error_inside_a_section_names_the_section():
    error = refused(tmav.ScenarioError, r"^<json text>: vehicle: line 1 column 14: key must be a string$", tmav.Scenario.from_json, '{"vehicle": {x')
    assert error.path == "vehicle"


# Huge and tiny numbers in reprs and messages: with an exponent, not hundreds of digits


def test_reprs_and_messages_write_huge_and_tiny_numbers_with_an_exponent():
    design = tmav.design_gains(0.02, 1e300)
    assert repr(design) == (
        "GainDesign(overshoot=0.02, peak_time=1e300, damping_ratio=0.7797032674120722, "
        "natural_frequency=5.017322831559519e-300, stiffness_gain=0, damping_gain=7.824046010856293e-300)"
    )
    material = tmav.TetherMaterial(10e-3, 1e200, 1e200, 1e200)
    assert repr(material) == "TetherMaterial(diameter=0.01, parallel_modulus=1e200, series_modulus=1e200, viscosity=1e200)"
    assert repr(tmav.TetherCoefficients(1e300, 1e-300, 5.0)) == "TetherCoefficients(ka=1e300, kb=1e-300, da=5)"
    # Ordinary numbers read as before.
    assert repr(tmav.TetherMaterial.paper()) == "TetherMaterial(diameter=0.01, parallel_modulus=194000000, series_modulus=543000000, viscosity=96000000)"
    c = tmav.TetherMaterial.paper().coefficients(10.0)
    refused(ValueError, r"^gain must be positive and finite, got -1e300$", c.tension_loop, -1e300)
    refused(ValueError, r"^length must be positive and finite, got -1e300$", tmav.TetherMaterial.paper().coefficients, -1e300)
    error = refused(tmav.ScenarioError, "tilt_max_deg", tmav.gym.TetheredHoverEnv, tilt_max_deg=1e300)
    assert error.rule == "must lie strictly between 0 and 90 degrees, got 1e300"
    assert repr(tmav.ThrustNormal(1e300, (0.0, 0.0, 1.0))).startswith("ThrustNormal(thrust=1e300, ")


def test_tether_nodes_takes_a_whole_sample_index_and_names_it():
    scenario = tmav.Scenario.from_file("fixtures/paper-tethered-lumped-octocopter.json").with_values({"simulation.duration": 0.1})
    result = tmav.run(scenario)
    samples = len(np.unique(result.tether["t"]))
    assert np.array_equal(result.tether_nodes(-1), result.tether_nodes(samples - 1))
    assert np.array_equal(result.tether_nodes(np.int64(0)), result.tether_nodes(0))
    refused(TypeError, r"^sample must be a whole number, got bool$", result.tether_nodes, True)
    refused(TypeError, r"^sample must be a whole number, got float$", result.tether_nodes, 1.0)
    refused(IndexError, rf"^sample must lie in \[-{samples}, {samples}\), got {samples}$", result.tether_nodes, samples)
