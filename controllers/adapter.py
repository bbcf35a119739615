"""One adapter runs any controller in any environment: torque -> normalised action.

Controllers speak the task's physical units; the environments take ``Box(-1, 1)`` actions
scaled to the torque limit. :func:`run_episode` closes the loop and records what the metrics,
the tuners and the plots need.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, cast

import gymnasium as gym
import numpy as np

if TYPE_CHECKING:
    from fuzzygym.envs.env import FuzzyGymEnv
    from fuzzygym.envs.tasks import TaskSpec


class ControllerLike(Protocol):
    """What :func:`run_episode` uses of a controller: its ``task``, ``reset`` and ``act`` (every
    :class:`~fuzzygym.controllers.base.Controller`, or an object that wraps one)."""

    @property
    def task(self) -> TaskSpec: ...

    def reset(self, seed: int | None = None) -> None: ...

    def act(self, observation: np.ndarray) -> np.ndarray: ...


def torque_to_action(torque: np.ndarray, torque_limit: np.ndarray) -> np.ndarray:
    """The normalised action for ``torque``; torques beyond the limit saturate at ±1."""
    return np.clip(np.asarray(torque, dtype=np.float64) / torque_limit, -1.0, 1.0).astype(np.float32)


@dataclass
class EpisodeTrace:
    """One closed-loop episode. ``time`` ``(T+1,)`` s; ``state`` ``(T+1, 2 n_dof)``;
    ``reference`` ``(T+1, n_dof)`` rad; ``torque`` ``(T, n_actuated)`` as applied (after the
    limit); ``reward`` ``(T,)``. ``diverged`` or ``left_region``: the episode ended before the
    horizon (the simulation blew up, or the state left the task's region)."""

    time: np.ndarray
    state: np.ndarray
    reference: np.ndarray
    torque: np.ndarray
    reward: np.ndarray
    success: bool
    diverged: bool
    left_region: bool

    @property
    def error(self) -> np.ndarray:
        """Position minus reference per joint, ``(T+1, n_dof)`` rad."""
        return self.state[:, : self.reference.shape[1]] - self.reference


def run_episode(
    controller: ControllerLike,
    env: gym.Env | None = None,
    seed: int | None = 0,
    options: dict | None = None,
    on_checkpoint: Callable[[EpisodeTrace, int], None] | None = None,
    checkpoints: int = 10,
) -> EpisodeTrace:
    """Run ``controller`` for one episode of ``env`` (by default a fresh env of its task).

    ``on_checkpoint(partial_trace, k)`` is called ``checkpoints`` times, evenly through the
    horizon (a tuner reports intermediate costs there and may raise to stop the episode).
    """
    if env is None:
        env = gym.make(controller.task.env_id)
    task = cast("FuzzyGymEnv", env.unwrapped).task
    limit = np.asarray(task.torque_limit, dtype=np.float64)
    n_dof = task.n_dof
    controller.reset(seed)
    obs, info = env.reset(seed=seed, options=options)
    times, states, refs = [info["time"]], [info["state"]], [obs[2 * n_dof : 3 * n_dof]]
    torques, rewards = [], []
    terminated = truncated = False
    every = max(1, task.horizon_steps // max(1, checkpoints))
    step = 0
    while not (terminated or truncated):
        action = torque_to_action(controller.act(obs), limit)
        obs, reward, terminated, truncated, info = env.step(action)
        times.append(info["time"])
        states.append(info["state"])
        refs.append(obs[2 * n_dof : 3 * n_dof])
        torques.append(info["torque"])
        rewards.append(reward)
        step += 1
        if on_checkpoint is not None and step % every == 0 and not (terminated or truncated):
            on_checkpoint(_trace(times, states, refs, torques, rewards, info), step // every)
    return _trace(times, states, refs, torques, rewards, info)


def _trace(times, states, refs, torques, rewards, info) -> EpisodeTrace:
    return EpisodeTrace(
        time=np.array(times),
        state=np.array(states),
        reference=np.array(refs, dtype=np.float64),
        torque=np.array(torques),
        reward=np.array(rewards),
        success=bool(info.get("is_success", False)),
        diverged=bool(info["diverged"]),
        left_region=bool(info.get("left_region", False)),
    )
