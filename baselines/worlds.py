"""The worlds a policy trains in: the nominal plant, or domain randomisation over the robustness
suite's kinds (the world distribution the robust fuzzy studies are tuned on).

    worlds = TrainingWorlds("suite", nominal_share=0.25, seed=0)
    worlds.per_copy(task, 64)  # BatchedVecEnv(task, 64, worlds=...): one category per copy
    RandomizedWorlds(task, worlds.pool(task))  # a single environment drawing a world per episode

``suite``: a pool of :func:`fuzzygym.evaluation.robustness.drawn_suite` worlds (``pool`` of them,
drawn from ``seed``, a share ``ends`` at the ends of the suite's spans: mismatch, delay, noise,
encoder, torque noise, actuator, disturbance, initial spread, each at a level drawn within the
suite's span of it), from which every training episode draws one; a share ``nominal_share`` of
the episodes runs the nominal plant. The robust studies draw their 48 worlds from seed 0 (the
first 48 of a pool from seed 0 are those worlds); the choice among checkpoints uses other draws
(:mod:`fuzzygym.baselines.validation`).

On the batched environment each copy keeps one category (its batched layer) and draws the
world of each episode among the pool's worlds of it: ``round(nominal_share * n)`` copies run the
nominal plant and the others take the categories in turn, so every batch of transitions holds
each category in the same proportion (a stratified draw of the same distribution).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym

from fuzzygym.envs import checks
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.evaluation.robustness import DRAWN_CATEGORIES, Perturbation, drawn_suite

KINDS = ("nominal", "suite")


@dataclass(frozen=True)
class TrainingWorlds:
    """What a training's episodes run in (module docstring).

    Args:
        kind: ``"nominal"`` (the task's plant, every episode) or ``"suite"``.
        pool: the number of drawn worlds episodes choose from.
        seed: the seed of their draw.
        ends: the share of them at the ends of the suite's spans (``drawn_suite``'s ``ends``).
        nominal_share: the share of episodes (of copies, on the batched environment) on the
            nominal plant.
    """

    kind: str = "nominal"
    pool: int = 256
    seed: int = 0
    ends: float = 0.0
    nominal_share: float = 0.25

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"worlds = {self.kind!r}; choose one of {list(KINDS)}")
        checks.integer("world pool", self.pool, 1)
        checks.integer("worlds seed", self.seed, 0)
        for name, value in (("world ends", self.ends), ("nominal share", self.nominal_share)):
            if not checks.is_real(value) or not 0.0 <= float(value) <= 1.0:
                raise ValueError(f"{name} = {value!r} must be a share in [0, 1]")

    @property
    def randomized(self) -> bool:
        return self.kind != "nominal"

    def pool_of(self, task: TaskSpec | str) -> list[Perturbation]:
        """The drawn worlds (empty for ``nominal``)."""
        if not self.randomized:
            return []
        return drawn_suite(get_task(task) if isinstance(task, str) else task, self.pool, self.seed, self.ends)

    def per_copy(self, task: TaskSpec | str, n: int) -> list[list[Perturbation | None]] | None:
        """Each of ``n`` batched copies' worlds (``None`` for ``nominal``): the nominal plant on
        ``round(nominal_share * n)`` copies, on the others one category each, in turn."""
        if not self.randomized:
            return None
        pool = self.pool_of(task)
        categories = [c for c in DRAWN_CATEGORIES if any(w.category == c for w in pool)]
        nominal = round(self.nominal_share * n)
        if nominal < n and n - nominal < len(categories):
            raise ValueError(
                f"{n} training copies with a nominal share of {self.nominal_share:g} leave {n - nominal}"
                f" for the {len(categories)} categories of the suite: train on at least"
                f" {nominal + len(categories)} copies (n_envs) or change the share"
            )
        by_category = {c: [w for w in pool if w.category == c] for c in categories}
        out: list[list[Perturbation | None]] = [[None] for _ in range(nominal)]
        out += [list(by_category[categories[k % len(categories)]]) for k in range(n - nominal)]
        return out

    def as_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "pool": self.pool,
            "seed": self.seed,
            "ends": self.ends,
            "nominal_share": self.nominal_share,
        }


class RandomizedWorlds(gym.Env):
    """A task whose every episode runs in a world drawn for it: with chance ``nominal_share``
    the nominal plant, else one of ``worlds``, and the episode's seed, both from the
    environment's generator (seeded by ``reset(seed=...)``). The episode is that world's single
    environment (``world.make_env(task)``) reset with that seed: the episodes of
    :class:`fuzzygym.baselines.vec_env.BatchedVecEnv` with ``worlds``, one environment at a time
    (the off-policy algorithms' DummyVecEnv). ``world`` and ``episode_seed``: the episode's."""

    metadata = FuzzyGymEnv.metadata

    def __init__(self, task: TaskSpec | str, worlds: Sequence[Perturbation], nominal_share: float = 0.0):
        self.task = get_task(task) if isinstance(task, str) else task
        self.worlds = list(worlds)
        if not self.worlds and nominal_share < 1.0:
            raise ValueError("no worlds to draw from (give nominal_share=1 for the nominal plant)")
        self.nominal_share = float(nominal_share)
        self._env: gym.Env = FuzzyGymEnv(self.task)
        self.observation_space, self.action_space = self._env.observation_space, self._env.action_space
        self.world: Perturbation | None = None
        self.episode_seed = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        rng = self.np_random
        nominal = not self.worlds or rng.random() < self.nominal_share
        self.world = None if nominal else self.worlds[int(rng.integers(len(self.worlds)))]
        self.episode_seed = int(rng.integers(2**31))
        self._env = FuzzyGymEnv(self.task) if self.world is None else self.world.make_env(self.task)
        return self._env.reset(seed=self.episode_seed, options=options)

    def step(self, action):
        return self._env.step(action)
