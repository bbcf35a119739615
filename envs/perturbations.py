"""Perturbations of the robustness suite as Gymnasium wrappers (the controller keeps its
nominal parameters; only the world it acts on changes).

Plant-parameter mismatch needs no wrapper: ``gymnasium.make(id, params={...})``.
"""

from __future__ import annotations

from collections import deque

import gymnasium as gym
import numpy as np


class InputDelay(gym.Wrapper):
    """Apply each action ``steps`` control periods late; zero torque until the first arrives."""

    def __init__(self, env: gym.Env, steps: int):
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 0:
            raise ValueError(f"delay steps = {steps!r} must be an integer >= 0")
        super().__init__(env)
        self.steps = int(steps)
        self._queue: deque = deque()

    def reset(self, **kwargs):
        zero = np.zeros(self.action_space.shape, dtype=self.action_space.dtype)
        self._queue = deque([zero] * self.steps)
        return self.env.reset(**kwargs)

    def step(self, action):
        self._queue.append(np.asarray(action, dtype=self.action_space.dtype))
        return self.env.step(self._queue.popleft())


class ObservationNoise(gym.ObservationWrapper):
    """Gaussian noise of standard deviation ``std`` (rad, rad/s) on the measured state.

    The reference part of the observation is left exact. The noise stream is seeded from the
    ``reset`` seed, so the same seed gives the same noise.
    """

    def __init__(self, env: gym.Env, std: float | np.ndarray):
        super().__init__(env)
        n_state = 2 * env.unwrapped.task.n_dof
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
