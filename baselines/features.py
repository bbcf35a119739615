"""What a policy sees and how often it acts: features of the observation, and action repeat.

Features. The environments give unwrapped angles (a Pendubot that has turned over once reads 2 pi more),
which a network cannot tell apart from a different state. ``trig`` features replace the
position and reference position of every joint the task wraps (``TaskSpec.wrap``) by its
cosine and sine; velocities are kept. The same function serves training (as a Gymnasium
wrapper) and the trained policy acting as a controller, so both see identical inputs.

Action repeat (``frame_skip``, rl-baselines3-zoo's FrameSkip). The Pendubot's control period
is 5 ms: a policy that decides every period has 2,000 decisions per episode, each with almost
no effect, which makes credit assignment slow. With ``frame_skip: k`` the policy decides every
``k`` control periods and its action is held in between (rewards summed); the environment
itself is unchanged, and the controller adapter holds the action the same way.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs.tasks import TaskSpec


def wrapped_joints(task: TaskSpec) -> np.ndarray:
    return np.flatnonzero(np.asarray(task.wrap or (False,) * task.n_dof, dtype=bool))


def transform(observation: np.ndarray, task: TaskSpec, features: str) -> np.ndarray:
    """Features ``(..., n_features)`` float32 of observations ``(..., 4 n_dof)``."""
    if features == "raw":
        return np.asarray(observation, dtype=np.float32)
    if features != "trig":
        raise ValueError(f"features = {features!r}; choose 'raw' or 'trig'")
    obs = np.asarray(observation, dtype=np.float64)
    d = task.n_dof
    joints = wrapped_joints(task)
    keep = np.setdiff1d(np.arange(4 * d), np.concatenate([joints, 2 * d + joints]))
    angles = np.concatenate([obs[..., joints], obs[..., 2 * d + joints]], axis=-1)
    return np.concatenate([np.cos(angles), np.sin(angles), obs[..., keep]], axis=-1).astype(np.float32)


def feature_space(task: TaskSpec, observation_space: spaces.Box, features: str) -> spaces.Box:
    if features == "raw":
        return observation_space
    joints = wrapped_joints(task)
    d = task.n_dof
    keep = np.setdiff1d(np.arange(4 * d), np.concatenate([joints, 2 * d + joints]))
    high = np.concatenate([np.ones(4 * len(joints)), observation_space.high[keep]]).astype(np.float32)
    return spaces.Box(-high, high, dtype=np.float32)


class PolicyFeatures(gym.ObservationWrapper):
    """The environment as the policy sees it (``features``: ``raw`` or ``trig``)."""

    def __init__(self, env: gym.Env, features: str):
        super().__init__(env)
        self.features = features
        self.task = env.unwrapped.task
        self.observation_space = feature_space(self.task, env.observation_space, features)

    def observation(self, observation: np.ndarray) -> np.ndarray:
        return transform(observation, self.task, self.features)


class ActionRepeat(gym.Wrapper):
    """Each action held for ``frame_skip`` control periods; rewards summed, the episode's end kept."""

    def __init__(self, env: gym.Env, frame_skip: int):
        super().__init__(env)
        if isinstance(frame_skip, bool) or not isinstance(frame_skip, int) or frame_skip < 1:
            raise ValueError(f"frame_skip = {frame_skip!r} must be an integer >= 1")
        self.frame_skip = frame_skip

    def step(self, action):
        total = 0.0
        for _ in range(self.frame_skip):
            obs, reward, terminated, truncated, info = self.env.step(action)
            total += reward
            if terminated or truncated:
                break
        return obs, total, terminated, truncated, info
