"""An SB3 ``VecEnv`` over the natively batched environment: one compiled call steps every copy.

:class:`BatchedVecEnv` is, step for step, SB3's ``DummyVecEnv`` of the single environments as
:func:`fuzzygym.baselines.train.make_vec_env` builds them::

    DummyVecEnv([Monitor(ActionRepeat(PolicyFeatures(FuzzyGymEnv(task), features), frame_skip)), ...])

seeded ``seed, seed + 1, ...`` by ``venv.seed(seed)``: the same observations (the policy's
features), rewards (summed over the held control periods, float32 as DummyVecEnv stores them),
dones, ``infos`` (the single environment's ``state``, ``torque``, ``time``, ``diverged``, ``left_region``,
``in_goal``, ``is_success`` at an episode's end, Monitor's ``episode`` when ``monitor`` is set,
``TimeLimit.truncated`` and ``terminal_observation``) and ``reset_infos``, to the last bit
(``tests/test_vec_env.py``; Monitor's ``episode["t"]`` is wall time).

It drives the task's :class:`~fuzzygym.envs.core.TaskSimulator` (``vec.sim`` of
:class:`~fuzzygym.envs.vector.FuzzyGymVectorEnv`, which ``gymnasium.make_vec(...,
vectorization_mode="vector_entry_point")`` builds) directly, with SB3's autoreset: a copy whose
episode ended is reset in the same step from its own generator (copy ``i`` seeded ``s + i``
draws its start states as a single environment seeded ``s + i`` does), its last observation
in ``infos[i]["terminal_observation"]``. Action repeat steps only the copies still running
(the simulator's ``active`` mask), as :class:`~fuzzygym.baselines.features.ActionRepeat` stops
a single environment at its episode's end.

Domain randomisation (``worlds``): each copy runs every episode in a world of the robustness
suite's kinds drawn for it at its reset (:mod:`fuzzygym.envs.batch_perturbations`: the
batched layers, one per kind, each copy at its own step and restarted alone), so the copies
still step in one compiled call. Copy ``i`` draws from its own list ``worlds[i]`` (one chain of
wrappers, e.g. one category of the suite, or ``[None]``: the nominal plant) with its
generator: the world, then the episode's seed ``s``; the episode is then, to the last bit, the
one of ``ActionRepeat(PolicyFeatures(world.make_env(task)))`` reset with seed ``s`` (its
start drawn from ``s`` as a single environment's, the world's seeded perturbations too), which
``episode_worlds`` and ``episode_seeds`` record. A world's own ``info`` entries (the encoder's
``measured_state``, a pulse's ``disturbance``) are not given.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Sequence
from typing import Any, cast

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.running_mean_std import RunningMeanStd
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices, VecEnvObs, VecEnvStepReturn

from fuzzygym.baselines.features import ActionRepeat, FeatureMap, PolicyFeatures
from fuzzygym.controllers.rollout import plant_arrays
from fuzzygym.envs import checks
from fuzzygym.envs.batch_perturbations import BatchPerturbations, SuiteEntry, batch_from_suite, suite_chains
from fuzzygym.envs.env import _FLOATS, render_copy
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.envs.vector import FuzzyGymVectorEnv


class BatchedVecEnv(VecEnv):
    """``num_envs`` copies of ``task`` as one SB3 ``VecEnv``.

    Args:
        task: task name, Gymnasium id or :class:`~fuzzygym.envs.tasks.TaskSpec`.
        num_envs: copies.
        features: what the policy sees, ``"raw"`` or ``"trig"`` (:class:`PolicyFeatures`).
        frame_skip: control periods each action is held for (:class:`ActionRepeat`).
        monitor: add SB3 Monitor's ``episode`` info (``r``, ``l``, ``t``) at episodes' ends.
        info_keywords: the info keys Monitor copies into ``episode`` (e.g. ``("is_success",)``).
        render_mode: ``None`` or ``"rgb_array"``.
        worlds: per copy, the worlds its episodes are drawn from (module docstring): suite
            entries (``fuzzygym.evaluation.robustness.Perturbation``) of one chain of wrappers
            and no engine of their own, or ``None`` for the nominal plant; ``None``: every copy
            on the nominal plant, as a single environment.
        **overrides: the task's ``gymnasium.make`` keyword arguments (``horizon``, ``params``, ...).
    """

    def __init__(
        self,
        task: TaskSpec | str,
        num_envs: int,
        features: str = "raw",
        frame_skip: int = 1,
        monitor: bool = False,
        info_keywords: tuple[str, ...] = (),
        render_mode: str | None = None,
        worlds: Sequence[Sequence[SuiteEntry | None]] | None = None,
        **overrides: Any,
    ):
        if overrides.get("observation", "state") != "state":
            # The copies are reset and observed through the simulator's state observation (the
            # policy's features are applied here); the rl observation is not built on this path.
            raise ValueError(
                f"observation = {overrides['observation']!r}: BatchedVecEnv serves the state"
                " observation only (choose the policy's features with features='raw' or 'trig')"
            )
        spec = task if isinstance(task, TaskSpec) else get_task(task)
        self.vec = FuzzyGymVectorEnv(num_envs, spec, render_mode=render_mode, **overrides)
        self.sim = self.vec.sim
        self.task = self.vec.task
        self.features = features
        self.map = FeatureMap(self.task, features)
        self.frame_skip = checks.integer("frame_skip", frame_skip, 1)
        self.monitor = monitor
        self.info_keywords = tuple(info_keywords)
        self.num_envs = n = self.vec.num_envs  # get_attr needs it in VecEnv.__init__
        single = cast(spaces.Box, self.vec.single_observation_space)
        super().__init__(n, self.map.space(single), self.vec.single_action_space)
        fps: Any = min(60, round(1 / self.task.control_period))
        self.metadata = {**self.metadata, "render_fps": fps}
        self._wrappers: tuple[type[gym.Wrapper], ...] = (PolicyFeatures,)
        if self.frame_skip > 1:
            self._wrappers += (ActionRepeat,)
        if monitor:
            self._wrappers += (Monitor,)
        # A single environment draws its generator on its first unseeded reset; these are drawn now.
        self._generators = [seeding.np_random(None)[0] for _ in range(n)]
        self._actions = np.zeros((n, self.sim.plant.n_actuated))
        self._all = np.arange(n)
        self.actions: np.ndarray = self._actions
        # Monitor's per-episode records: each decision's reward (summed as Monitor sums its list).
        decisions = math.ceil(self.task.horizon_steps / self.frame_skip) + 1
        self._rewards = np.zeros((decisions, n))
        self._lengths = np.zeros(n, dtype=np.int64)
        self.t_start = time.time()
        self.worlds = None if worlds is None else _checked_worlds(worlds, n)
        self.perturbations: BatchPerturbations | None = None  # the copies' worlds, from the first reset
        self.episode_worlds: list[SuiteEntry | None] = [None] * n  # each copy's world and seed now
        self.episode_seeds = np.zeros(n, dtype=np.int64)
        self._observed = self.sim.obs.copy()  # with worlds: the observations as they give them
        self.simulated_periods = 0  # control periods stepped, every copy's, since construction

    # -- the VecEnv step -------------------------------------------------------------------------

    def reset(self) -> VecEnvObs:
        """Every copy restarted, seeded by :meth:`seed` and set by :meth:`set_options` (once);
        with ``worlds``, each in a world drawn for it."""
        given: dict[int, np.ndarray] = {}
        for i in range(self.num_envs):
            seed = checks.seed(self._seeds[i])
            if seed is not None:
                self._generators[i] = seeding.np_random(seed)[0]
            options = self._options[i] or {}
            unknown = sorted(set(options) - {"state"})
            if unknown:
                raise ValueError(f"unknown reset option(s) {unknown}; allowed: ['state']")
            if "state" in options:
                given[i] = self.sim.check_state(options["state"])
        states = np.zeros_like(self.sim.state)
        drawn = np.array([i for i in range(self.num_envs) if i not in given], dtype=np.int64)
        if self.worlds is None:
            for i in drawn.tolist():
                states[i] = self.sim.sample_initial_state(self._generators[i])
        else:
            self._draw_worlds(self._all)
            self.perturbations = batch_from_suite(self.episode_worlds, self.task)
            self.perturbations.reset(self.episode_seeds.tolist(), self.task.horizon_steps)
            self._apply_worlds(self._all)
            states = self._world_starts(drawn, states)
        for i, state in given.items():
            states[i] = state
        self.sim.set_state(self._all, states)
        self._first_observations(self._all)
        self._lengths[:] = 0
        self.reset_infos = self._infos(self._all)
        self._reset_seeds()
        self._reset_options()
        return self._observe()

    # -- the copies' worlds ----------------------------------------------------------------------

    def _draw_worlds(self, copies: np.ndarray) -> None:
        """Each of ``copies`` draws its next episode's world and seed from its generator."""
        assert self.worlds is not None
        for i in copies.tolist():
            choices, generator = self.worlds[i], self._generators[i]
            self.episode_worlds[i] = (
                choices[int(generator.integers(len(choices)))] if len(choices) > 1 else choices[0]
            )
            self.episode_seeds[i] = int(generator.integers(2**31))

    def _world_starts(self, copies: np.ndarray, states: np.ndarray) -> np.ndarray:
        """``states`` with the starts of ``copies`` drawn as their worlds' single environments
        draw them: from the episode's seed, then the worlds' start-side perturbations."""
        pert, sim = self.perturbations, self.sim
        assert pert is not None
        if copies.size:
            for i in copies.tolist():
                states[i] = sim.sample_initial_state(seeding.np_random(int(self.episode_seeds[i]))[0])
            states = pert.start(states, copies)
            for i in pert.spread_rows:
                states[i] = sim.check_state(states[i])  # as the environment checks options["state"]
        return states

    def _apply_worlds(self, copies: np.ndarray) -> None:
        """The plant parameters and torque limits of ``copies``' worlds into the simulator."""
        pert, sim = self.perturbations, self.sim
        assert pert is not None
        sim.params[copies] = plant_arrays(self.task, [pert.params[i] for i in copies.tolist()])
        default = np.tile(np.asarray(self.task.torque_limit, dtype=np.float64), (self.num_envs, 1))
        sim.torque_limits[copies] = pert.torque_limits(default)[copies]

    def _first_observations(self, copies: np.ndarray) -> None:
        """The observations of ``copies`` just (re)started, through their worlds."""
        if self.perturbations is None:
            return
        observed = self.perturbations.observe(self.sim.obs, self.sim.state, self.sim.steps, copies)
        self._observed[copies] = observed[copies]

    def step_async(self, actions: np.ndarray) -> None:
        self.actions = actions

    def step_wait(self) -> VecEnvStepReturn:
        sim, pert = self.sim, self.perturbations
        actions = self._checked(self.actions)
        self._period(actions, None)
        reward = sim.reward.copy()
        if self.frame_skip > 1:  # ActionRepeat: the running copies only, rewards summed
            running = ~(sim.diverged | sim.left_region | sim.truncated)
            for _ in range(self.frame_skip - 1):
                if not running.any():
                    break
                self._period(actions, running)
                reward[running] += sim.reward[running]
                running &= ~(sim.diverged | sim.left_region | sim.truncated)
        terminated, truncated = sim.diverged | sim.left_region, sim.truncated.copy()
        dones = terminated | truncated
        obs = self._observe()
        infos = self._infos(self._all)
        if self.monitor:
            self._rewards[self._lengths, self._all] = reward
            self._lengths += 1
        ended = np.flatnonzero(dones)
        for i, success in zip(ended.tolist(), sim.success[ended].tolist()):
            info = infos[i]
            info["is_success"] = success
            if self.monitor:
                length = int(self._lengths[i])
                episode: dict[str, Any] = {
                    "r": round(sum(self._rewards[:length, i].tolist()), 6),
                    "l": length,
                    "t": round(time.time() - self.t_start, 6),
                }
                for key in self.info_keywords:
                    episode[key] = info[key]
                info["episode"] = episode
        for info, limit in zip(infos, (truncated & ~terminated).tolist()):
            info["TimeLimit.truncated"] = limit
        if ended.size:
            for i in ended.tolist():
                infos[i]["terminal_observation"] = obs[i].copy()
            if pert is None:
                starts = np.array([sim.sample_initial_state(self._generators[i]) for i in ended.tolist()])
            else:
                self._draw_worlds(ended)
                pert.restart(
                    ended,
                    [self.episode_worlds[i] for i in ended.tolist()],
                    self.episode_seeds[ended].tolist(),
                    self.task.horizon_steps,
                )
                self._apply_worlds(ended)
                starts = self._world_starts(ended, sim.state.copy())[ended]
            sim.set_state(ended, starts)
            self._first_observations(ended)
            obs[ended] = self.map((sim.obs if pert is None else self._observed)[ended])
            self._lengths[ended] = 0
            for i, info in zip(ended.tolist(), self._infos(ended)):
                self.reset_infos[i] = info
        return obs, reward.astype(np.float32), dones, infos

    def _period(self, actions: np.ndarray, running: np.ndarray | None) -> None:
        """One control period of the copies ``running`` (all: ``None``) under ``actions``, through
        their worlds' action- and observation-side layers, each copy at its own step (the
        others' layers see the period too: a copy that ended is restarted before it acts again)."""
        sim, pert = self.sim, self.perturbations
        self.simulated_periods += self.num_envs if running is None else int(np.count_nonzero(running))
        if pert is None:
            sim.step(actions, running)
            return
        sim.step(pert.act(actions, sim.steps.copy()), running)
        observed = pert.observe(sim.obs, sim.state, sim.steps)
        if running is None:
            self._observed[:] = observed
        else:
            self._observed[running] = observed[running]

    def _checked(self, actions: object) -> np.ndarray:
        """``(num_envs, n_actuated)`` real actions as the kernel reads them, or ``ValueError``."""
        shape = self._actions.shape
        if type(actions) is np.ndarray and actions.shape == shape and actions.dtype in _FLOATS:
            return actions
        array = checks.real_array(actions)
        if array is None or array.shape != shape:
            raise ValueError(
                f"actions must have shape {shape} (one row per environment); got {checks.given(actions)}"
            )
        self._actions[:] = array
        return self._actions

    def _observe(self) -> np.ndarray:
        # A C-ordered copy (for raw features too): the trig features come out in Fortran order, and
        # numpy reduces the two layouts in different orders (VecNormalize's running mean would differ).
        observed = self.sim.obs if self.perturbations is None else self._observed
        return np.array(self.map(observed), dtype=np.float32, order="C")

    def _infos(self, rows: np.ndarray) -> list[dict[str, Any]]:
        """The single environment's info of copies ``rows``, as its ``step`` (before an episode's
        end adds ``is_success``) or ``reset`` gives it; the arrays are copies."""
        sim = self.sim
        return [
            {"state": s, "torque": q, "time": t, "diverged": d, "left_region": r, "in_goal": g}
            for s, q, t, d, r, g in zip(
                sim.state[rows],
                sim.torque[rows],
                sim.time[rows].tolist(),
                sim.diverged[rows].tolist(),
                sim.left_region[rows].tolist(),
                sim.in_goal[rows].tolist(),
            )
        ]

    def close(self) -> None:
        self.vec.close()

    # -- rendering -------------------------------------------------------------------------------

    def get_images(self) -> Sequence[np.ndarray | None]:
        if self.render_mode != "rgb_array":
            warnings.warn(
                f"The render mode is {self.render_mode}, but this method assumes it is `rgb_array`"
                " to obtain images.",
                stacklevel=2,
            )
            return [None] * self.num_envs
        return [render_copy(self.sim, i) for i in range(self.num_envs)]

    # -- attributes: every copy shares the task, so an attribute is the batch's -----------------

    def _indices(self, indices: VecEnvIndices) -> list[int]:
        chosen = list(self._get_indices(indices))
        for i in chosen:
            if not 0 <= i < self.num_envs:
                raise IndexError(f"environment index {i} outside 0..{self.num_envs - 1}")
        return chosen

    def _attribute(self, name: str) -> Any:
        """An attribute as a wrapped single environment's ``get_wrapper_attr`` finds it: the
        wrappers' (``features``, ``frame_skip``, ``map``) and the policy's spaces, then the
        environment's (``task``, ``sim``, ``render_mode``, ...)."""
        if name in ("features", "frame_skip", "map", "observation_space", "action_space"):
            return getattr(self, name)
        try:
            return getattr(self.vec, name)
        except AttributeError:
            raise AttributeError(f"the environments of {self.task.name} have no attribute {name!r}") from None

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return [self._attribute(attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """The copies share one simulator: an attribute is set for all of them or none."""
        if sorted(self._indices(indices)) != list(range(self.num_envs)):
            raise ValueError(
                f"{attr_name!r} can only be set for all {self.num_envs} batched environments at once"
            )
        setattr(self.vec, attr_name, value)

    def env_method(
        self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs
    ) -> list[Any]:
        """``render`` per copy; the batch has no other per-copy methods."""
        chosen = self._indices(indices)
        if method_name == "render":
            images = self.get_images()
            return [images[i] for i in chosen]
        raise AttributeError(
            f"{type(self).__name__} calls no per-environment method {method_name!r} (only 'render')"
        )

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        """Whether the equivalent single environments carry ``wrapper_class``: PolicyFeatures,
        ActionRepeat (``frame_skip > 1``), Monitor (``monitor``)."""
        wrapped = any(issubclass(w, wrapper_class) for w in self._wrappers)
        return [wrapped] * len(self._indices(indices))


def _checked_worlds(worlds: Sequence[Sequence[SuiteEntry | None]], n: int) -> list[list[SuiteEntry | None]]:
    """``worlds`` as lists, one per copy, or ``ValueError``: each copy's worlds non-empty, of one
    chain of wrappers (a copy stays in its batched layers from episode to episode), on the
    task's own engine (the batch steps every copy in one compiled call)."""
    if isinstance(worlds, (str, bytes)) or len(worlds) != n:
        raise ValueError(f"worlds must give each of the {n} copies its list of worlds; got {worlds!r:.200}")
    lists = []
    for i, choices in enumerate(worlds):
        choices = list(choices)
        if not choices:
            raise ValueError(f"copy {i} has no worlds to draw from (give [None] for the nominal plant)")
        chains, _, engines = suite_chains(choices)
        kinds = {tuple(name for name, _ in chain) for chain in chains}
        if len(kinds) > 1:
            raise ValueError(
                f"copy {i} draws from worlds of different wrappers {sorted(kinds)}; give each copy"
                " worlds of one kind (e.g. one category of the suite)"
            )
        if any(engine for engine in engines):
            raise ValueError(f"copy {i} has a world on another engine; the batch runs the task's own")
        lists.append(choices)
    return lists


class CountedPeriods(gym.Wrapper):
    """Counts the control periods an environment simulates (``simulated_periods``, since it
    was made): a training's cost in the leaderboard's unit."""

    def __init__(self, env: gym.Env):
        super().__init__(env)
        self.simulated_periods = 0

    def step(self, action):
        self.simulated_periods += 1
        return self.env.step(action)


def simulated_periods(venv: VecEnv) -> int:
    """The control periods the copies of ``venv`` (under any VecEnv wrappers) have simulated:
    a :class:`BatchedVecEnv`'s count, or the sum of its environments' :class:`CountedPeriods`."""
    from stable_baselines3.common.vec_env import VecEnvWrapper

    while isinstance(venv, VecEnvWrapper):
        venv = venv.venv
    if isinstance(venv, BatchedVecEnv):
        return int(venv.simulated_periods)
    return int(sum(venv.get_attr("simulated_periods")))


class FrozenStatistics(RunningMeanStd):
    """A VecNormalize observation statistic that does not learn (``update`` does nothing): a
    warm start's (:func:`fuzzygym.baselines.train.train` with ``init_from``), the loaded policy's."""

    def __init__(self, mean: np.ndarray, var: np.ndarray, count: float):
        super().__init__(shape=mean.shape)
        self.mean, self.var, self.count = mean, var, count

    def update(self, arr: np.ndarray) -> None:
        pass
