"""What a policy sees and how often it acts: features of the observation, and action repeat.

Features. The environments give unwrapped angles (a Pendubot that has turned over once reads 2 pi more),
which a network cannot tell apart from a different state. ``trig`` features replace the
position and reference position of every joint the task wraps (``TaskSpec.wrap``) by its
cosine and sine; velocities are kept. The same :class:`FeatureMap` serves training (as a Gymnasium
wrapper) and the trained policy acting as a controller, so both see identical inputs.

Action repeat (``frame_skip``, rl-baselines3-zoo's FrameSkip). The Pendubot's control period
is 5 ms: a policy that decides every period has 2,000 decisions per episode, each with almost
no effect, which makes credit assignment slow. With ``frame_skip: k`` the policy decides every
``k`` control periods and its action is held in between (rewards summed); the environment
itself is unchanged, and the controller adapter holds the action the same way.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from fuzzygym.envs.checks import integer
from fuzzygym.envs.tasks import TaskSpec

if TYPE_CHECKING:
    from fuzzygym.envs.env import FuzzyGymEnv


class FeatureMap:
    """The features of one task: ``raw`` (the observation as float32) or ``trig``.

    The indices are worked out once here, not per call: the map runs on every environment step
    in training and on every decision of the controller.
    """

    def __init__(self, task: TaskSpec, features: str):
        if features not in ("raw", "trig"):
            raise ValueError(f"features = {features!r}; choose 'raw' or 'trig'")
        self.features = features
        d = task.n_dof
        joints = np.flatnonzero(np.asarray(task.wrap or (False,) * d, dtype=bool))
        self.angles = np.concatenate([joints, 2 * d + joints])  # wrapped positions, then references
        self.keep = np.setdiff1d(np.arange(4 * d), self.angles)

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        """Features ``(..., n_features)`` float32 of observations ``(..., 4 n_dof)``."""
        if self.features == "raw":
            return np.asarray(observation, dtype=np.float32)
        obs = np.asarray(observation, dtype=np.float64)
        angles = obs[..., self.angles]
        return np.concatenate([np.cos(angles), np.sin(angles), obs[..., self.keep]], axis=-1).astype(
            np.float32
        )

    def space(self, observation_space: spaces.Box) -> spaces.Box:
        """The feature space of the task's ``observation_space``."""
        if self.features == "raw":
            return observation_space
        high = np.concatenate([np.ones(2 * len(self.angles)), observation_space.high[self.keep]])
        return spaces.Box(-high.astype(np.float32), high.astype(np.float32), dtype=np.float32)


class PolicyFeatures(gym.ObservationWrapper):
    """The environment as the policy sees it (``features``: ``raw`` or ``trig``)."""

    def __init__(self, env: gym.Env, features: str):
        super().__init__(env)
        self.features = features
        self.map = FeatureMap(cast("FuzzyGymEnv", env.unwrapped).task, features)
        self.observation_space = self.map.space(cast(spaces.Box, env.observation_space))

    def observation(self, observation: np.ndarray) -> np.ndarray:
        return self.map(observation)


class ActionRepeat(gym.Wrapper):
    """Each action held for ``frame_skip`` control periods; rewards summed, the episode's end kept.
    A frame per decision: ``render_fps`` falls by ``frame_skip``, so that a video stays at real time."""

    def __init__(self, env: gym.Env, frame_skip: int):
        super().__init__(env)
        integer("frame_skip", frame_skip, 1)
        self.frame_skip = frame_skip
        fps = env.metadata.get("render_fps")
        if fps:
            self.metadata = {**env.metadata, "render_fps": fps / frame_skip}

    def step(self, action):
        total = 0.0
        for _ in range(self.frame_skip):
            obs, reward, terminated, truncated, info = self.env.step(action)
            total += reward
            if terminated or truncated:
                break
        return obs, total, terminated, truncated, info
