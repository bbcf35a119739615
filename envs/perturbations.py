"""Perturbations of the robustness suite as Gymnasium wrappers (the controller keeps its
nominal parameters; only the world it acts on changes).

Plant-parameter mismatch needs no wrapper: ``gymnasium.make(id, params={...})``.
"""

from __future__ import annotations

import math
from collections import deque
from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from fuzzygym.envs import checks

if TYPE_CHECKING:
    from fuzzygym.envs.env import FuzzyGymEnv
    from fuzzygym.envs.tasks import TaskSpec


class InputDelay(gym.Wrapper):
    """Apply each action ``steps`` control periods late; zero torque until the first arrives."""

    def __init__(self, env: gym.Env, steps: int):
        steps = checks.integer("delay steps", steps, 0)
        super().__init__(env)
        self.steps = steps
        self._queue: deque = deque()

    def reset(self, **kwargs):
        zero = np.zeros(self.action_space.shape, dtype=self.action_space.dtype)
        self._queue = deque([zero] * self.steps)
        return self.env.reset(**kwargs)

    def step(self, action):
        self._queue.append(checks.action(action, self.action_space.shape).astype(self.action_space.dtype))
        return self.env.step(self._queue.popleft())


class ObservationNoise(gym.ObservationWrapper):
    """Gaussian noise of standard deviation ``std`` (rad, rad/s) on the measured state.

    The reference part of the observation is left exact. The noise stream is seeded from the
    ``reset`` seed, so the same seed gives the same noise.
    """

    def __init__(self, env: gym.Env, std: float | np.ndarray):
        super().__init__(env)
        n_state = 2 * _task(env).n_dof
        std = np.broadcast_to(np.asarray(std, dtype=np.float64), (n_state,)).copy()
        if not np.all(np.isfinite(std)) or np.any(std < 0):
            raise ValueError(f"noise std = {std.tolist()} must be finite and >= 0")
        self.std = std
        self._rng = np.random.default_rng()

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng([seed, 7919])
        return super().reset(seed=seed, options=options)

    def observation(self, observation):
        noisy = np.array(observation, dtype=np.float64)
        noisy[: self.std.shape[0]] += self._rng.normal(0.0, 1.0, self.std.shape[0]) * self.std
        return noisy.astype(np.float32)


# --- helpers -------------------------------------------------------------------------------


def _task(env: gym.Env) -> TaskSpec:
    """The task of the FuzzyGym environment under ``env``'s wrappers."""
    return cast("FuzzyGymEnv", env.unwrapped).task


def _action_shape(env: gym.Env) -> tuple[int, ...]:
    """The shape of ``env``'s action space (a ``Box``, as every FuzzyGym environment's)."""
    return cast(spaces.Box, env.action_space).shape


def _finite_nonneg(name: str, value, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` broadcast to ``shape`` as float64, or ``ValueError`` naming it."""
    try:
        array = np.broadcast_to(np.asarray(value, dtype=np.float64), shape).copy()
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} must be a number or {shape[0]} numbers") from None
    if not np.all(np.isfinite(array)) or np.any(array < 0):
        raise ValueError(f"{name} = {value!r} must be finite and >= 0")
    return array


def _seconds(name: str, value) -> float:
    if not checks.is_real(value):
        raise ValueError(f"{name} = {value!r} must be a number of seconds")
    value = float(value)
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} = {value!r} must be a finite number of seconds > 0")
    return value


class _SeededWrapper(gym.Wrapper):
    """A wrapper with its own random stream, re-seeded by ``reset(seed=...)`` (same seed, same
    perturbation; no seed continues the stream)."""

    _salt = 0

    def __init__(self, env: gym.Env):
        super().__init__(env)
        self._rng = np.random.default_rng()

    def _reseed(self, seed) -> None:
        if seed is not None:
            self._rng = np.random.default_rng([int(seed), self._salt])


def _applied(wrapper: gym.Wrapper, action) -> np.ndarray:
    """The action as float64, checked as the environment checks it (exactly its shape)."""
    return checks.action(action, _action_shape(wrapper)).astype(np.float64)


# --- measurement ---------------------------------------------------------------------------


class EncoderQuantization(gym.Wrapper):
    """Incremental encoders on every joint (seed 002 §7.2).

    Measured angles are floor-quantised to multiples of ``2 pi / counts_per_rev``; measured
    velocities are the finite differences of successive quantised angles over the control
    period, averaged over the last ``velocity_window`` differences (fewer right after ``reset``;
    zero at ``reset``, when there is a single sample). Only the state part of the observation
    changes; ``info["measured_state"]`` holds the measured state in float64.
    """

    def __init__(self, env: gym.Env, counts_per_rev: int = 1250, velocity_window: int = 3):
        counts_per_rev = checks.integer("counts_per_rev", counts_per_rev, 1)
        velocity_window = checks.integer("velocity_window", velocity_window, 1)
        super().__init__(env)
        self.counts_per_rev = counts_per_rev
        self.velocity_window = velocity_window
        self.resolution = 2.0 * np.pi / self.counts_per_rev
        self.n_dof = _task(env).n_dof
        self.dt = float(_task(env).control_period)
        self._angles: deque = deque(maxlen=self.velocity_window + 1)

    def quantise(self, angles: np.ndarray) -> np.ndarray:
        return np.floor(np.asarray(angles, dtype=np.float64) / self.resolution) * self.resolution

    def _measure(self, observation, info):
        state = np.asarray(info["state"], dtype=np.float64)
        self._angles.append(self.quantise(state[: self.n_dof]))
        angles = np.asarray(self._angles)
        if len(angles) > 1:
            velocity = np.mean(np.diff(angles, axis=0) / self.dt, axis=0)
        else:
            velocity = np.zeros(self.n_dof)
        measured = np.concatenate([angles[-1], velocity])
        obs = np.array(observation, dtype=np.float32)
        obs[: 2 * self.n_dof] = measured
        info = {**info, "measured_state": measured}
        return obs, info

    def reset(self, **kwargs):
        observation, info = self.env.reset(**kwargs)
        self._angles.clear()
        return self._measure(observation, info)

    def step(self, action):
        observation, reward, terminated, truncated, info = self.env.step(action)
        observation, info = self._measure(observation, info)
        return observation, reward, terminated, truncated, info


# --- actuator ------------------------------------------------------------------------------


class TorqueNoise(_SeededWrapper):
    """Gaussian noise of standard deviation ``std`` (a fraction of the torque limit, i.e. in
    action units) added to the action; the sum is clipped to ``[-1, 1]``."""

    _salt = 6007

    def __init__(self, env: gym.Env, std: float | np.ndarray):
        std = _finite_nonneg("torque noise std", std, _action_shape(env))
        super().__init__(env)
        self.std = std

    def reset(self, *, seed=None, options=None):
        self._reseed(seed)
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        noisy = _applied(self, action) + self._rng.normal(0.0, 1.0, self.std.shape) * self.std
        return self.env.step(np.clip(noisy, -1.0, 1.0))


class FirstOrderActuator(gym.Wrapper):
    """A first-order torque response: ``applied = previous + k (commanded - previous)`` per
    control period, ``0 < k <= 1`` (``k = 1`` is the ideal actuator); ``previous`` is 0 after
    ``reset``."""

    def __init__(self, env: gym.Env, k: float):
        if not checks.is_real(k):
            raise ValueError(f"actuator k = {k!r} must be a number in (0, 1]")
        if not (0.0 < float(k) <= 1.0):
            raise ValueError(f"actuator k = {k!r} must be in (0, 1]")
        super().__init__(env)
        self.k = float(k)
        self._previous = np.zeros(_action_shape(env))

    def reset(self, **kwargs):
        self._previous = np.zeros(self.action_space.shape)
        return self.env.reset(**kwargs)

    def step(self, action):
        commanded = np.clip(_applied(self, action), -1.0, 1.0)
        self._previous = self._previous + self.k * (commanded - self._previous)
        return self.env.step(self._previous.copy())


# --- disturbance ---------------------------------------------------------------------------


class DisturbancePulses(_SeededWrapper):
    """Torque pulses on the actuated joints: ``magnitude`` (action units, i.e. a fraction of the
    torque limit; may be negative) added to the action for ``duration`` seconds every ``period``
    seconds, the first starting at a random phase in ``[0, period)`` drawn from the ``reset``
    seed. Times are whole control periods (``duration`` and ``period`` are rounded to them); the
    sum is clipped to ``[-1, 1]``. ``info["disturbance"]`` is the pulse of the step.
    """

    _salt = 8111

    def __init__(self, env: gym.Env, magnitude: float, duration: float, period: float):
        if not checks.is_real(magnitude) or not math.isfinite(magnitude):
            raise ValueError(f"disturbance magnitude = {magnitude!r} must be a finite number")
        duration = _seconds("disturbance duration", duration)
        period = _seconds("disturbance period", period)
        dt = float(_task(env).control_period)
        duration_steps = round(duration / dt)
        period_steps = round(period / dt)
        if duration_steps < 1:
            raise ValueError(f"disturbance duration = {duration!r} is shorter than the control period {dt}")
        if period_steps <= duration_steps:
            raise ValueError(f"disturbance period = {period!r} must be longer than duration = {duration!r}")
        super().__init__(env)
        self.magnitude = float(magnitude)
        self.duration, self.period = duration, period
        self.duration_steps, self.period_steps = duration_steps, period_steps
        self.phase_steps = 0
        self._step = 0

    def reset(self, *, seed=None, options=None):
        self._reseed(seed)
        self.phase_steps = int(self._rng.integers(0, self.period_steps))
        self._step = 0
        return self.env.reset(seed=seed, options=options)

    def pulse(self, step: int) -> float:
        """The disturbance (action units) during control period ``step`` (0 = first)."""
        since = step - self.phase_steps
        return self.magnitude if since >= 0 and since % self.period_steps < self.duration_steps else 0.0

    def step(self, action):
        pulse = self.pulse(self._step)
        self._step += 1
        observation, reward, terminated, truncated, info = self.env.step(
            np.clip(_applied(self, action) + pulse, -1.0, 1.0)
        )
        return observation, reward, terminated, truncated, {**info, "disturbance": pulse}


# --- initial conditions --------------------------------------------------------------------


class InitialSpread(_SeededWrapper):
    """``reset`` starts at the task's nominal ``initial_state`` plus ``uniform(-spread, spread)``
    per state entry (instead of the task's own spread), drawn from the ``reset`` seed;
    ``options["state"]`` still sets the state exactly."""

    _salt = 9173

    def __init__(self, env: gym.Env, spread: float | np.ndarray):
        nominal = np.asarray(_task(env).initial_state, dtype=np.float64)
        spread = _finite_nonneg("initial spread", spread, nominal.shape)
        super().__init__(env)
        self.nominal = nominal
        self.spread = spread

    def reset(self, *, seed=None, options=None):
        self._reseed(seed)
        options = dict(options or {})
        if "state" not in options:
            options["state"] = self.nominal + self._rng.uniform(-1.0, 1.0, self.spread.shape) * self.spread
        return self.env.reset(seed=seed, options=options)
