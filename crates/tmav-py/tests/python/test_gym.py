"""The Gymnasium environment: it passes Gymnasium's checker, seeds make it reproducible, the
vector environment equals single environments stepped one by one (autoreset included) at any
thread count, and the task can be solved (a PD law holds the point with the tether taut)."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import tmav  # noqa: E402
import tmav.gym  # noqa: E402,F401  (registers the environment)


def test_the_environment_passes_gymnasiums_checker():
    env = gymnasium.make("tmav/TetheredHover-v0")
    check_env(env.unwrapped)
    assert env.observation_space.shape == (11,)
    assert env.action_space.shape == (3,)
    assert env.action_space.dtype == np.float32


def test_the_winch_in_the_action_needs_an_external_winch_law():
    with pytest.raises(tmav.ScenarioError) as raised:
        tmav.gym.TetheredHoverEnv(max_reel_speed=1.0)
    assert raised.value.path == "tether.tension_control"
    document = tmav.packaged_scenario("tethered-hover").to_dict()
    document["tether"]["tension_control"] = {"kind": "external"}
    env = tmav.gym.TetheredHoverEnv(scenario=document, variations=tmav.gym.DEFAULT_VARIATIONS, max_reel_speed=1.0)
    assert env.action_space.shape == (4,)
    check_env(env)


def test_bad_settings_name_the_setting():
    with pytest.raises(tmav.ScenarioError) as raised:
        tmav.gym.TetheredHoverEnv(frame_skip=0)
    assert raised.value.path == "frame_skip"
    with pytest.raises(tmav.ScenarioError) as raised:
        tmav.gym.TetheredHoverEnv(variations={"vehicle.colour": (0.0, 1.0)})
    assert raised.value.path == "vehicle.colour"
    with pytest.raises(TypeError, match="unknown settings"):
        tmav.gym.TetheredHoverEnv(frameskip=2)


def roll_out(env, actions, seed):
    observations, rewards = [env.reset(seed=seed)[0]], []
    for action in actions:
        observation, reward, terminated, truncated, _ = env.step(action)
        observations.append(observation)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards)


def test_a_seed_gives_the_same_episode_and_another_seed_another():
    env = tmav.gym.TetheredHoverEnv()
    actions = np.random.default_rng(3).uniform(-0.2, 0.2, size=(50, 3)).astype(np.float32)
    first = roll_out(env, actions, seed=7)
    again = roll_out(tmav.gym.TetheredHoverEnv(), actions, seed=7)
    other = roll_out(env, actions, seed=8)
    assert np.array_equal(first[0], again[0]) and np.array_equal(first[1], again[1])
    assert not np.array_equal(first[0][1:], other[0][1:len(first[0])])


def hover_policy(observation, env_settings=tmav.gym.DEFAULT_SETTINGS):
    """The paper's tethered height law and horizontal PD law, in the action's units."""
    mass, gravity, fmin, fmax = 2.132, 9.796, 2.0, 40.0
    error, velocity, normal = observation[0:3], observation[3:6], observation[6:9]
    tension = observation[9] * env_settings["tension_limit"]
    thrust = mass / max(normal[2], 0.1) * (gravity - 6.29 * error[2] - 3.91 * velocity[2]) + tension
    thrust = min(max(thrust, fmin), fmax)
    horizontal = -mass / thrust * (2.78 * error[:2] + 2.61 * velocity[:2])
    reach = np.sin(np.radians(env_settings["tilt_max_deg"]))
    return np.array([2 * (thrust - fmin) / (fmax - fmin) - 1, *(horizontal / reach)], dtype=np.float32)


def test_a_pd_law_holds_the_point_with_the_tether_taut():
    """The paper's laws through the action hold the vehicle within a metre for the whole
    episode (they have no integral term: the wind's drag leaves an offset of decimetres) and
    keep the tether taut most of the time after the first two seconds (the paper's laws let
    it go slack in the disturbance's pushes towards the winch, about a fifth of the time at
    this seed: room for a learned policy to do better)."""
    env = tmav.gym.TetheredHoverEnv()
    observation, _ = env.reset(seed=0)
    errors, tensions = [], []
    for _ in range(500):
        observation, reward, terminated, truncated, info = env.step(hover_policy(observation))
        assert not terminated, info
        errors.append(np.linalg.norm(observation[:3]))
        tensions.append(observation[9] * 40.0)
        if truncated:
            break
    assert truncated and info["time"] == pytest.approx(10.0)
    assert max(errors[100:]) < 1.0
    taut = np.array(tensions[100:]) > 0.0
    assert taut.mean() > 0.7


def test_random_actions_end_in_a_documented_termination():
    env = tmav.gym.TetheredHoverEnv()
    env.reset(seed=1)
    env.action_space.seed(1)
    for _ in range(500):
        _, reward, terminated, truncated, info = env.step(env.action_space.sample())
        if terminated:
            assert info["termination"] in {"crash", "diverged", "tension"}
            assert reward == -10.0
            break
    assert terminated


def step_single_envs(count, seed, actions, **settings):
    """``count`` single environments seeded ``seed + i``, stepped one by one with next-step
    autoreset, as the vector environment documents."""
    envs = [tmav.gym.TetheredHoverEnv(**settings) for _ in range(count)]
    observations = [env.reset(seed=seed + i)[0] for i, env in enumerate(envs)]
    ended = [False] * count
    history = [np.array(observations)]
    outcomes = []
    for batch in actions:
        step = []
        for i, env in enumerate(envs):
            if ended[i]:
                observations[i] = env.reset()[0]
                step.append((0.0, False, False))
                ended[i] = False
            else:
                observations[i], reward, terminated, truncated, _ = env.step(batch[i])
                step.append((reward, terminated, truncated))
                ended[i] = terminated or truncated
        history.append(np.array(observations))
        outcomes.append(step)
    return history, outcomes


def test_the_vector_env_equals_single_envs_stepped_one_by_one_at_any_thread_count():
    count, seed, settings = 6, 11, {"max_episode_steps": 40, "max_distance": 1.0}
    rng = np.random.default_rng(5)
    actions = rng.uniform(-1, 1, size=(100, count, 3)).astype(np.float32)
    # Full thrust for two vehicles, so that they terminate (the winch lets the tether out and
    # they fly off past max_distance) and autoreset during the test.
    actions[:, :2, 0] = 1.0
    history, outcomes = step_single_envs(count, seed, actions, **settings)
    assert any(t for step in outcomes for _, t, _ in step), "some vehicle terminated"
    assert any(t for step in outcomes for _, _, t in step), "some vehicle was truncated"
    for threads in (1, 2):
        envs = tmav.gym.TetheredHoverVectorEnv(num_envs=count, threads=threads, **settings)
        observations, _ = envs.reset(seed=seed)
        assert np.array_equal(observations, history[0])
        for k, batch in enumerate(actions):
            observations, rewards, terminated, truncated, infos = envs.step(batch)
            assert np.array_equal(observations, history[k + 1]), (threads, k)
            assert rewards.tolist() == [r for r, _, _ in outcomes[k]]
            assert terminated.tolist() == [t for _, t, _ in outcomes[k]]
            assert truncated.tolist() == [t for _, _, t in outcomes[k]]


def test_a_larger_vector_env_equals_single_envs_in_any_piece_and_for_any_action_type():
    """37 vehicles on 1 to 3 threads: the batch steps them in runs of neighbours (a few runs per
    thread, 37 not a multiple of any), and float32 actions (widened in Rust) give what float64
    ones (widened by NumPy) and the single environments give, bit for bit."""
    count, seed, settings = 37, 3, {"max_episode_steps": 25, "max_distance": 0.3}
    rng = np.random.default_rng(8)
    actions = rng.uniform(-1, 1, size=(40, count, 3)).astype(np.float32)
    actions[:, ::5, 0] = 1.0
    history, outcomes = step_single_envs(count, seed, actions, **settings)
    assert any(t for step in outcomes for _, t, _ in step), "some vehicle terminated"
    for threads in (1, 2, 3):
        for dtype in (np.float32, np.float64):
            envs = tmav.gym.TetheredHoverVectorEnv(num_envs=count, threads=threads, **settings)
            observations, _ = envs.reset(seed=seed)
            assert np.array_equal(observations, history[0])
            for k, batch in enumerate(actions):
                observations, rewards, terminated, truncated, _ = envs.step(batch.astype(dtype))
                assert np.array_equal(observations, history[k + 1]), (threads, dtype, k)
                assert rewards.tolist() == [r for r, _, _ in outcomes[k]]
                assert terminated.tolist() == [t for _, t, _ in outcomes[k]]
                assert truncated.tolist() == [t for _, _, t in outcomes[k]]


def test_each_step_returns_new_arrays():
    """The arrays of one step are not overwritten by the next (they are written in place by the
    Rust threads, into arrays made for that step)."""
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=3, threads=2)
    first, _ = envs.reset(seed=0)
    kept = first.copy()
    second, rewards, *_ = envs.step(np.zeros((3, 3), dtype=np.float32))
    third, *_ = envs.step(np.ones((3, 3)))
    assert np.array_equal(first, kept)
    assert not np.shares_memory(second, third) and not np.array_equal(second, third)
    assert second.flags.writeable and rewards.dtype == np.float64


def test_bad_action_arrays_are_refused():
    envs = tmav.gym.TetheredHoverVectorEnv(num_envs=2, threads=1)
    envs.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2, 3\)"):
        envs._core.step(np.zeros((2, 4)))


def test_make_vec_builds_the_rust_vector_env():
    envs = gymnasium.make_vec("tmav/TetheredHover-v0", num_envs=4, vectorization_mode="vector_entry_point")
    assert isinstance(envs.unwrapped, tmav.gym.TetheredHoverVectorEnv)
    observations, _ = envs.reset(seed=0)
    assert observations.shape == (4, 11)
    observations, rewards, *_ = envs.step(envs.action_space.sample())
    assert observations.shape == (4, 11) and rewards.shape == (4,)
    assert envs.observation_space.contains(observations)
