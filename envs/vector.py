"""The natively batched environment: ``gymnasium.make_vec(id, num_envs=N,
vectorization_mode="vector_entry_point")``.

Every sub-environment is the single environment of :mod:`fuzzygym.envs.env` run on the same compiled
core; sub-environment ``i`` reset with seed ``s`` follows exactly the trajectory of a single
environment reset with seed ``s + i``. Finished sub-environments are reset on the next step
(Gymnasium's ``NEXT_STEP`` autoreset): that step returns their first observation, reward 0 and
``terminated = truncated = False``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from fuzzygym.envs import checks
from fuzzygym.envs.core import TaskSimulator
from fuzzygym.envs.env import _FLOATS, _check_render_mode, _spaces, render_copy
from fuzzygym.envs.observation import RLObservation, check_observation
from fuzzygym.envs.tasks import TaskSpec, configure


class FuzzyGymVectorEnv(VectorEnv):
    """``num_envs`` copies of a task stepped together.

    Observations are ``(num_envs, 4 n_dof)`` float32 (state and reference) or, with
    ``observation="rl"``, the single environment's rl observation per row
    (:mod:`fuzzygym.envs.observation`); actions ``(num_envs, n_actuated)`` in ``[-1, 1]``.
    ``info`` holds batched ``state`` (the physical state, in both observation modes),
    ``torque``, ``time``, ``diverged``, ``left_region``, ``in_goal`` and, for sub-environments whose episode
    ended this step, ``is_success`` (each with Gymnasium's ``_key`` mask).

    ``step`` takes exactly ``(num_envs, n_actuated)`` real numbers (no scalar or row broadcast);
    ``reset`` takes ``seed`` as ``None``, an integer >= 0 (Python or numpy; copy ``i`` gets
    ``seed + i``) or a list of ``num_envs`` of them, and ``options={"state": s}`` with ``s`` one
    state for every copy or one row per copy; anything else is a ``ValueError`` naming it.
    """

    # Gymnasium declares metadata an instance attribute of VectorEnv: a ClassVar would contradict it
    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": AutoresetMode.NEXT_STEP}  # noqa: RUF012

    def __init__(
        self,
        num_envs: int = 1,
        task: TaskSpec | str = "pendubot-swingup",
        render_mode: str | None = None,
        observation: str = "state",
        max_episode_steps: int | None = None,
        **overrides: Any,
    ):
        self.observation = check_observation(observation)
        self.task = configure(task, **overrides)
        # gymnasium.make_vec passes the id's max_episode_steps (or the caller's): the copies
        # truncate there when it comes first, as a TimeLimit around a single environment would
        if max_episode_steps is not None and max_episode_steps != -1:
            steps = checks.integer("max_episode_steps", max_episode_steps, 1)
            if steps < self.task.horizon_steps:
                self.task = configure(self.task, horizon=steps * self.task.control_period)
        self.render_mode = _check_render_mode(render_mode, self.metadata["render_modes"])
        self.sim = TaskSimulator(self.task, num_envs)
        self.num_envs = num_envs = self.sim.num_envs
        self._rl = RLObservation(self.sim) if observation == "rl" else None
        self.single_observation_space, self.single_action_space = _spaces(self.sim, self._rl)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._generators = [seeding.np_random(None)[0] for _ in range(num_envs)]
        self._actions = np.zeros((num_envs, self.sim.plant.n_actuated))
        self._autoreset = np.zeros(num_envs, dtype=np.bool_)
        self._all = np.ones(num_envs, dtype=np.bool_)

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ):
        seeds = self._seeds(seed)
        super().reset(seed=seeds[0] if checks.is_integer(seed) else None)
        options = options or {}
        unknown = sorted(set(options) - {"state"})
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; allowed: ['state']")
        states = self._states(options["state"]) if "state" in options else None
        if seed is not None:
            self._generators = [seeding.np_random(s)[0] for s in seeds]
        if states is None:
            states = [self.sim.sample_initial_state(g) for g in self._generators]
        self.sim.set_state(np.arange(self.num_envs), np.array(states))
        self._autoreset[:] = False
        return self._observation(), self._info(None)

    def _seeds(self, seed: object) -> list[int | None]:
        """One seed per sub-environment: ``seed + i`` for an integer (Python or numpy), ``None``
        for ``None``, or a list of ``num_envs`` integers / ``None``; else ``ValueError``."""
        if seed is None:
            return [None] * self.num_envs
        if checks.is_integer(seed):
            first = checks.seed(seed)
            assert first is not None  # an integer seed checks to an int
            return [first + i for i in range(self.num_envs)]
        if isinstance(seed, (str, bytes)) or not hasattr(seed, "__len__"):
            raise ValueError(
                f"seed = {seed!r} must be None, an integer >= 0 (sub-environment i gets seed + i)"
                f" or a list of {self.num_envs} integers / None"
            )
        seeds = [checks.seed(s, "seed entry") for s in seed]  # type: ignore[attr-defined]
        if len(seeds) != self.num_envs:
            raise ValueError(f"{len(seeds)} seeds given for {self.num_envs} environments")
        return seeds

    def _states(self, state: object) -> list[np.ndarray]:
        """The start states of ``options["state"]``: one state for every sub-environment, or one
        per sub-environment ``(num_envs, n_state)``; each checked like a single environment's."""
        n_state = self.sim.plant.n_state
        raw = checks.real_array(state)
        if raw is None:
            raise ValueError(f"state = {state!r} is not a vector of numbers (nor one per environment)")
        if raw.ndim <= 1:  # one state for all (check_state names a wrong length)
            return [self.sim.check_state(raw)] * self.num_envs
        if raw.ndim == 2 and raw.shape[1] == n_state:
            if raw.shape[0] != self.num_envs:
                raise ValueError(f"{raw.shape[0]} states given for {self.num_envs} environments")
            return [self.sim.check_state(row) for row in raw]
        raise ValueError(
            f"state has shape {raw.shape}; give one state ({n_state},) for every environment or"
            f" one per environment ({self.num_envs}, {n_state})"
        )

    def step(self, actions: np.ndarray):
        if not (
            type(actions) is np.ndarray and actions.shape == self._actions.shape and actions.dtype in _FLOATS
        ):  # the kernel reads float32 and float64 batches as they are; anything else is checked and copied
            array = checks.real_array(actions)
            if array is None or array.shape != self._actions.shape:
                raise ValueError(
                    f"actions must have shape {self._actions.shape} (one row of"
                    f" {self._actions.shape[1]} real numbers per environment, no broadcasting);"
                    f" got {checks.given(actions)}"
                )
            self._actions[:] = array
            actions = self._actions
        sim = self.sim
        if self._autoreset.any():
            sim.step(actions, ~self._autoreset)
            restarting = np.flatnonzero(self._autoreset)
            starts = [sim.sample_initial_state(self._generators[i]) for i in restarting]
            sim.set_state(restarting, np.array(starts))
            sim.reward[restarting] = 0.0
        else:
            sim.step(actions)
        terminated = sim.diverged | sim.left_region
        truncated = sim.truncated.copy()
        done = terminated | truncated
        self._autoreset = done
        return self._observation(), sim.reward.copy(), terminated, truncated, self._info(done)

    def _observation(self) -> np.ndarray:
        return self.sim.obs.copy() if self._rl is None else self._rl.fill().copy()

    def _info(self, done: np.ndarray | None) -> dict[str, Any]:
        sim = self.sim
        info: dict[str, Any] = {
            "state": sim.state.copy(),
            "torque": sim.torque.copy(),
            "time": sim.time.copy(),
            "diverged": sim.diverged.copy(),
            "left_region": sim.left_region.copy(),
            "in_goal": sim.in_goal.copy(),
        }
        for key in list(info):
            info[f"_{key}"] = self._all
        if done is not None and done.any():
            info["is_success"] = sim.success & done
            info["_is_success"] = done
        return info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return tuple(render_copy(self.sim, i) for i in range(self.num_envs))
