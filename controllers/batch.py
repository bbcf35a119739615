"""Controllers on a batch: N copies of one controller, each with its own parameter set and its
own internal state (integrators, error memories, adaptation, catch switches, held actions).

A :class:`BatchController` acts on observations ``(N, 4 n_dof)`` and returns torques
``(N, n_actuated)`` in the task's units, copy ``i`` exactly as a single controller built with
``params[i]`` would (the test of every controller). N candidate parameter sets can so share one
rollout (:func:`fuzzygym.controllers.rollout.run_batch`).

:func:`make_batch` builds one. A controller class that can act on a whole batch at once names
its vectorised class in ``batch_class``; any other runs as :class:`LoopBatch`, its N single
controllers called one after the other (correct by construction, no faster than N episodes).
Either way the parameter sets are checked by the single controllers' own checks, so a bad value
is refused with the same message.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from fuzzygym.controllers.base import Controller
from fuzzygym.controllers.registry import get_controller, make
from fuzzygym.envs.tasks import TaskSpec, get_task


class BatchController:
    """N copies of one controller on one task.

    Attributes:
        task: the task; ``n``: the number of copies; ``singles``: the N single controllers
            (their checked ``params`` and derived settings are what a vectorised subclass stacks).
    """

    def __init__(self, singles: Sequence[Controller]):
        if not singles:
            raise ValueError("a batch needs at least one parameter set")
        self.singles = list(singles)
        self.task: TaskSpec = self.singles[0].task
        self.n = len(self.singles)
        self.n_dof = self.task.n_dof

    @property
    def params(self) -> list[dict[str, float]]:
        return [single.params for single in self.singles]

    def reset(self, seeds: Sequence[int | None] | None = None) -> None:
        """Forget every copy's internal state (``seeds``: one per copy, as ``Controller.reset``)."""
        for single, seed in zip(self.singles, seeds if seeds is not None else [None] * self.n):
            single.reset(seed)

    def act(self, observations: np.ndarray) -> np.ndarray:
        """Torques ``(N, n_actuated)`` for observations ``(N, 4 n_dof)``, row ``i`` for copy ``i``."""
        raise NotImplementedError

    def split(self, observations: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities, reference positions and velocities, each ``(N, n_dof)`` float64."""
        d = self.n_dof
        obs = np.asarray(observations, dtype=np.float64)
        return obs[:, :d], obs[:, d : 2 * d], obs[:, 2 * d : 3 * d], obs[:, 3 * d : 4 * d]

    def stacked(self, attribute: str) -> np.ndarray:
        """``attribute`` of every single controller, stacked along a first axis of length N."""
        return np.stack([np.asarray(getattr(single, attribute), dtype=np.float64) for single in self.singles])


class LoopBatch(BatchController):
    """The batch as N single controllers, each acting on its own row."""

    def act(self, observations: np.ndarray) -> np.ndarray:
        return np.stack(
            [np.asarray(single.act(row), dtype=np.float64) for single, row in zip(self.singles, observations)]
        )


def make_batch(
    name: str,
    task: TaskSpec | str,
    params: Sequence[Mapping[str, Any] | None] | int,
    loop: bool = False,
) -> BatchController:
    """A batch of controller ``name`` on ``task``: one copy per parameter set in ``params`` (a
    mapping of values, or ``None`` for the paper set), or ``params`` copies of the paper set.
    ``loop=True`` forces :class:`LoopBatch` (the reference a vectorised batch is tested against)."""
    spec = get_task(task) if isinstance(task, str) else task
    if isinstance(params, (int, np.integer)) and not isinstance(params, bool):
        if params < 1:
            raise ValueError(f"params = {params!r}: a batch needs at least one copy")
        params = [None] * int(params)
    if isinstance(params, (str, Mapping)) or not isinstance(params, Sequence):
        raise ValueError(f"params = {params!r}: give a list of parameter sets (one per copy) or a count")
    singles = [make(name, spec, values) for values in params]
    cls = getattr(get_controller(name), "batch_class", None)
    return LoopBatch(singles) if loop or cls is None else cls(singles)
