"""Terms a training adds to the environment's reward (the task's own reward is unchanged; the
board scores a policy on the task's metrics, not on what it was trained with).

``action_rate`` (hyperparameter key): a penalty on the change of the action from one decision to
the next, ``action_rate * dt * sum_k (a_k - a_k,prev)^2`` per decision of ``dt`` seconds (the
previous action 0 at an episode's start), the smoothness term of legged-robot RL (e.g. Rudin et
al., "Learning to walk in minutes using massively parallel deep reinforcement learning", 2021).
Without it PPO's balancing policies chatter at the goal (bang-bang torques between decisions, the
velocity past the goal's tolerance), and a chattering policy fails what any measurement noise or
lag adds. Per second, as the task's reward: the same weight means the same at any frame skip.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from fuzzygym.envs.checks import is_real


class ActionRatePenalty(VecEnvWrapper):
    """``venv``'s rewards less ``weight * dt * ||a - a_prev||^2`` per decision of ``dt`` seconds
    (module docstring); the actions as the environment applies them, clipped to ``[-1, 1]``.

    ``dt`` by default is read off the copies, as rl-zoo3's ``vec_env_wrapper`` builds it: the
    task's control period times the ``frame_skip`` of their
    :class:`~fuzzygym.baselines.features.ActionRepeat` (1 without one)."""

    def __init__(self, venv: VecEnv, weight: float, dt: float | None = None):
        if not is_real(weight) or not np.isfinite(weight) or weight < 0:
            raise ValueError(f"action_rate = {weight!r} must be a number >= 0 (a penalty per second)")
        if dt is None:
            try:
                skip = venv.get_attr("frame_skip")[0]
            except AttributeError:
                skip = 1
            dt = venv.get_attr("task")[0].control_period * skip
        super().__init__(venv)
        self.scale = float(weight) * float(dt)
        shape = venv.action_space.shape or ()
        self.previous = np.zeros((venv.num_envs, *shape), dtype=np.float64)
        self._actions = self.previous.copy()

    def reset(self) -> VecEnvObs:
        self.previous[:] = 0.0
        return self.venv.reset()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.clip(np.asarray(actions, dtype=np.float64), -1.0, 1.0)
        self.venv.step_async(actions)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        change = (self._actions - self.previous).reshape(self.num_envs, -1)
        rewards = (rewards - self.scale * np.sum(change**2, axis=1)).astype(np.float32)
        self.previous = np.where(np.asarray(dones)[:, None], 0.0, self._actions)
        return obs, rewards, dones, infos
