"""Gymnasium environments over tmav: importing this module registers
``tmav/TetheredHover-v0``.

The task: hold the scenario's reference point (``tethered-hover``: (6, 0, 8) m, 10 m from the
winch) in wind, turbulence and a sinusoidal disturbance, with the tether taut. Each action
holds for ``frame_skip`` plant steps of 2 ms (50 Hz by default); the plant, the scenario's
winch law and the episode's bookkeeping run in Rust.

Observation (float64, 11 entries): position error to the target (3, m), velocity (3, m/s), the
rotor normal (3, a unit vector), the measured tension over ``tension_limit``, the winch's
reel-in speed (m/s).

Action (float32 in [-1, 1], 3 entries, 4 with ``max_reel_speed``): thrust from ``thrust_min``
(-1) to ``thrust_max`` (+1); the rotor normal's horizontal part, ``sin(tilt_max)`` times
``(a[1], a[2])`` (shortened to that length), with zero heading; with ``max_reel_speed``, the
reel-in speed ``a[3] * max_reel_speed`` (the scenario's ``tension_control`` must then be
external; otherwise its winch law drives the winch).

Reward: ``1 - |e| / max_distance``, less ``slack_penalty`` while the tether is slack; the step
that terminates gets ``-termination_penalty`` instead.

Termination: ``crash`` (height below ``crash_height``), ``diverged`` (farther than
``max_distance`` from the target, or a state that is no longer finite), ``tension`` (the
tether's true tension above ``tension_limit``); ``info["termination"]`` names it. Truncation
after ``max_episode_steps`` actions.

Seeds: ``reset(seed=s)`` starts the episode's random stream (initial velocity, turbulence
seed, disturbance phase) from ``s``; later resets go on along it. The vector environment's
vehicle ``i`` is seeded ``s + i`` and autoresets on the next step (Gymnasium's ``NEXT_STEP``
mode), so it equals single environments stepped one by one.
"""

import numbers
from typing import Any, Dict, List, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.error import ClosedEnvironmentError, ResetNeeded
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

import tmav
from tmav import _core

ENV_ID = "tmav/TetheredHover-v0"

#: What each episode draws when the packaged scenario is used.
DEFAULT_VARIATIONS: Dict[str, Any] = {
    "vehicle.initial_velocity[0]": (-0.1, 0.1),
    "vehicle.initial_velocity[1]": (-0.1, 0.1),
    "vehicle.initial_velocity[2]": (-0.1, 0.1),
    "disturbance.phase_deg": (0.0, 360.0),
    "environment.wind.turbulence.seed": "seed",
}

#: The task's settings and their defaults.
DEFAULT_SETTINGS: Dict[str, Any] = {
    "frame_skip": 10,
    "max_episode_steps": 500,
    "tilt_max_deg": 30.0,
    "max_reel_speed": None,
    "max_distance": 5.0,
    "crash_height": 0.5,
    "tension_limit": 40.0,
    "slack_penalty": 0.5,
    "termination_penalty": 10.0,
}


#: Seeds are whole numbers in [0, SEED_END): the random streams take 64-bit seeds.
SEED_END = 2**64


def _task(scenario, variations, settings):
    unknown = set(settings) - set(DEFAULT_SETTINGS)
    if unknown:
        raise TypeError(
            f"unknown settings {sorted(unknown)}; the settings are {sorted(DEFAULT_SETTINGS)}"
        )
    if scenario is None:
        scenario = tmav.packaged_scenario("tethered-hover")
        if variations is None:
            variations = DEFAULT_VARIATIONS
    elif isinstance(scenario, dict):
        scenario = tmav.Scenario.from_dict(scenario)
    elif not isinstance(scenario, tmav.Scenario):
        raise TypeError(
            f"scenario must be a tmav.Scenario, its dict or None, got {type(scenario).__name__}"
        )
    if variations is not None and not isinstance(variations, dict):
        raise TypeError(
            'variations must be a dict of field path to (low, high) or "seed", '
            f"got {type(variations).__name__}"
        )
    return scenario, dict(variations or {}), {**DEFAULT_SETTINGS, **settings}


def _refused(path: str, rule: str) -> tmav.ScenarioError:
    """``tmav.ScenarioError`` for ``path``, with its ``path``, ``rule`` and ``errors``."""
    error = tmav.ScenarioError(f"{path}: {rule}")
    error.path, error.rule, error.errors = path, rule, [(path, rule)]
    return error


def _check_render_mode(render_mode) -> None:
    if render_mode is not None:
        raise ValueError(
            f"render_mode must be None: the environment does not render (its metadata's "
            f"render_modes is empty), got {render_mode!r}"
        )


def _whole(name: str, value, minimum: int) -> int:
    """``value`` as a whole number of at least ``minimum``, or the error naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a whole number, got {type(value).__name__}")
    if not minimum <= value:
        raise _refused(name, f"must be at least {minimum}, got {value}")
    return int(value)


def _seed(name: str, value) -> Optional[int]:
    """A seed as the Rust streams take it: None, or a whole number in [0, 2**64)."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a whole number or None, got {type(value).__name__}")
    if not 0 <= value < SEED_END:
        raise ValueError(f"{name} must lie in [0, 2**64), got {value}")
    return int(value)


def _real_actions(actions, shape) -> np.ndarray:
    """``actions`` as an array of real numbers of ``shape`` (its own dtype), or the error."""
    actions = np.asarray(actions)
    if actions.dtype.kind not in "biuf":
        raise TypeError(f"actions must be real numbers, got dtype {actions.dtype}")
    if actions.shape != shape:
        raise ValueError(f"actions must have shape {shape}, got {actions.shape}")
    return actions


def _observation_space() -> spaces.Box:
    return spaces.Box(-np.inf, np.inf, shape=(_core.OBSERVATION_SIZE,), dtype=np.float64)


def _action_space(size: int) -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(size,), dtype=np.float32)


class TetheredHoverEnv(gymnasium.Env):
    """One vehicle of ``tmav/TetheredHover-v0`` (see the module's documentation).

    Args:
        scenario: a ``tmav.Scenario`` (or its dict) with ``position_control`` external;
            ``None`` for the packaged ``tethered-hover``.
        variations: field path to ``(low, high)`` (uniform) or ``"seed"``, drawn each
            episode; ``None`` for ``DEFAULT_VARIATIONS`` with the packaged scenario.
        **settings: any of ``DEFAULT_SETTINGS``.
    """

    metadata = {"render_modes": [], "render_fps": 50}

    def __init__(self, scenario=None, variations=None, render_mode=None, **settings):
        _check_render_mode(render_mode)
        scenario, variations, settings = _task(scenario, variations, settings)
        self._core = _core.HoverEnv(scenario, variations, settings)
        self.observation_space = _observation_space()
        self.action_space = _action_space(self._core.action_size)
        self.render_mode = render_mode
        self._seeded = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        _seed("seed", seed)
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63))
        if seed is not None:
            self._seeded = True
        observation = self._core.reset(seed)
        return observation, {"time": 0.0}

    def step(self, action):
        action = _real_actions(action, self.action_space.shape)
        action = np.ascontiguousarray(action, dtype=np.float64)
        try:
            observation, reward, terminated, truncated, reason, time = self._core.step(action)
        except tmav.ScenarioError as error:
            if error.path:  # the action
                raise
            raise ResetNeeded(str(error)) from None  # before the first reset, after the end
        info = {"time": time}
        if reason:
            info["termination"] = reason
        return observation, reward, terminated, truncated, info


class TetheredHoverVectorEnv(VectorEnv):
    """``num_envs`` vehicles of ``tmav/TetheredHover-v0`` stepped together in Rust on
    ``threads`` threads (``None``: one per core) with the GIL released; next-step autoreset.
    The other arguments are ``TetheredHoverEnv``'s. ``infos`` are empty dicts. ``close()``
    frees the vehicles and the threads; ``step`` and ``reset`` then raise Gymnasium's
    ``ClosedEnvironmentError``, as its own vector environments do.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int = 1,
        threads: Optional[int] = None,
        scenario=None,
        variations=None,
        render_mode=None,
        **settings,
    ):
        _check_render_mode(render_mode)
        num_envs = _whole("num_envs", num_envs, 1)
        if threads is not None:
            threads = _whole("threads", threads, 1)
        scenario, variations, settings = _task(scenario, variations, settings)
        self._core = _core.HoverBatch(scenario, variations, settings, num_envs, threads)
        self.num_envs = num_envs
        self.render_mode = render_mode
        action_size = 4 if settings["max_reel_speed"] is not None else 3
        self.single_observation_space = _observation_space()
        self.single_action_space = _action_space(action_size)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._seeded = False

    def reset(
        self,
        *,
        seed: Optional[Union[int, Sequence[Optional[int]]]] = None,
        options: Optional[dict] = None,
    ):
        self._check_open()
        seeds: List[Optional[int]]
        one_seed = isinstance(seed, numbers.Integral) and not isinstance(seed, bool)
        if one_seed:
            _seed("seed", seed)
            _seed("seed + num_envs - 1", seed + self.num_envs - 1)
        elif seed is not None:
            if not isinstance(seed, (Sequence, np.ndarray)):
                raise TypeError(
                    f"seed must be a whole number, a list of num_envs seeds or None, got {type(seed).__name__}"
                )
            seeds = [_seed(f"seed[{i}]", s) for i, s in enumerate(seed)]
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must hold num_envs = {self.num_envs} seeds, got {len(seeds)}")
        mask = self._reset_mask(options)
        super().reset(seed=int(seed) if one_seed else None)
        if seed is None:
            if self._seeded:
                seeds = [None] * self.num_envs
            else:
                seeds = [int(s) for s in self.np_random.integers(0, 2**63, size=self.num_envs)]
        elif one_seed:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        observations = self._core.reset(seeds, mask)
        self._seeded = True
        return observations, {}

    def _reset_mask(self, options: Optional[dict]) -> Optional[List[bool]]:
        """``options["reset_mask"]`` checked as Gymnasium's own vector environments check it
        (other options are ignored, as the single environment ignores them)."""
        if not options or "reset_mask" not in options:
            return None
        mask = options["reset_mask"]
        if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_:
            raise TypeError(
                "options['reset_mask'] must be a NumPy array of dtype bool, got "
                f"{type(mask).__name__}{'' if not isinstance(mask, np.ndarray) else ' of ' + str(mask.dtype)}"
            )
        if mask.shape != (self.num_envs,):
            raise ValueError(
                f"options['reset_mask'] must have shape ({self.num_envs},), got {mask.shape}"
            )
        if not mask.any():
            raise ValueError("options['reset_mask'] must have at least one True entry")
        return mask.tolist()

    def step(self, actions):
        self._check_open()
        # float32 (the action space's type) goes to Rust as it is and is widened there, like
        # any other type here: exactly, as a single environment's step widens it.
        actions = _real_actions(actions, self.action_space.shape)
        if actions.dtype != np.float32:
            actions = actions.astype(np.float64, copy=False)
        actions = np.ascontiguousarray(actions)
        try:
            observations, rewards, terminations, truncations = self._core.step(actions)
        except tmav.ScenarioError as error:
            if error.path:  # an action
                raise
            raise ResetNeeded(str(error)) from None  # before the first reset
        return observations, rewards, terminations, truncations, {}

    def close_extras(self, **kwargs) -> None:
        """Frees the vehicles and their thread pool (``close()`` calls it once)."""
        self._core = None

    def _check_open(self) -> None:
        if self.closed:
            raise ClosedEnvironmentError(
                f"{type(self).__name__} is closed: step() and reset() need a new environment"
            )


def register() -> None:
    """Registers ``tmav/TetheredHover-v0`` (done on import; repeated calls do nothing)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point="tmav.gym:TetheredHoverEnv",
            vector_entry_point="tmav.gym:TetheredHoverVectorEnv",
        )


register()
