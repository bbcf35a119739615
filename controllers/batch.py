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

Repeated parameter sets cost one single controller: a vectorised batch only reads its singles'
checked parameters and derived settings (its internal state lives in its own arrays), so copies
with equal sets share one single, and :meth:`BatchController.stacked` stacks each distinct
single once. A :class:`LoopBatch` steps its singles' own state, so every copy gets its own.

:meth:`BatchController.take` is the batch on some of its copies, their internal state included:
a rollout drops the copies whose episodes have ended and steps only the others.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar

import numpy as np

from fuzzygym.controllers.base import Controller
from fuzzygym.controllers.registry import get_controller, make
from fuzzygym.envs.batch_perturbations import values_key
from fuzzygym.envs.tasks import TaskSpec, get_task


def take_rows(value: Any, rows: np.ndarray) -> Any:
    """``value`` on rows ``rows`` of its first axis: an array's rows, a list's entries, and
    each member of a tuple or each value of a dict taken the same way (new objects)."""
    if isinstance(value, np.ndarray):
        return value[rows]
    if isinstance(value, tuple):
        return tuple(take_rows(member, rows) for member in value)
    if isinstance(value, dict):
        return {key: take_rows(member, rows) for key, member in value.items()}
    if isinstance(value, list):
        return [value[int(i)] for i in rows]
    raise TypeError(f"cannot take rows of a {type(value).__name__}")


def parameter_key(values: Mapping[str, Any] | None) -> tuple | None:
    """A hashable key equal for parameter sets of the same values bit for bit (``None`` and
    ``{}`` alike: the paper set), or ``None`` where one cannot be made
    (:func:`~fuzzygym.envs.batch_perturbations.values_key`; ``make`` refuses what is not a
    mapping of numbers)."""
    if values is None:
        return ()
    if not isinstance(values, Mapping):
        return None
    return values_key(values)


class BatchController:
    """N copies of one controller on one task.

    Attributes:
        task: the task; ``n``: the number of copies; ``singles``: the N single controllers
            (their checked ``params`` and derived settings are what a vectorised subclass stacks;
            copies with equal parameter sets may share one).

    A vectorised subclass names in ``per_copy`` every attribute that holds one entry per copy
    along its first axis (stacked settings and internal state alike: arrays, or tuples and
    dicts of them), so that :meth:`take` can keep some copies; everything else is shared.
    ``None`` (a subclass that does not say): no :meth:`take`; a rollout then keeps acting on
    every row of it.
    """

    per_copy: ClassVar[tuple[str, ...] | None] = None

    def __init__(self, singles: Sequence[Controller]):
        if not singles:
            raise ValueError("a batch needs at least one parameter set")
        self.singles = list(singles)
        self.task: TaskSpec = self.singles[0].task
        self.n = len(self.singles)
        self.n_dof = self.task.n_dof
        # The distinct singles (by identity, in order of first appearance) and, per copy, which.
        position: dict[int, int] = {}
        which = [position.setdefault(id(single), len(position)) for single in self.singles]
        self.distinct = list({id(single): single for single in self.singles}.values())
        self.which = np.array(which, dtype=np.int64)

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

    def take(self, rows: Sequence[int] | np.ndarray) -> BatchController:
        """A batch of the copies ``rows`` (positions in this batch, increasing) only, each with
        its parameters and its internal state as they are now: acting on their observations it
        returns, row for row, what this batch would return for them. This batch is unchanged."""
        if self.per_copy is None:
            raise NotImplementedError(f"{type(self).__name__} does not name its per_copy attributes")
        rows = np.asarray(rows, dtype=np.int64)
        new = copy.copy(self)
        new.singles = [self.singles[i] for i in rows.tolist()]
        new.n = len(rows)
        new.distinct = list({id(single): single for single in new.singles}.values())
        position = {id(single): k for k, single in enumerate(new.distinct)}
        new.which = np.array([position[id(single)] for single in new.singles], dtype=np.int64)
        for name in self.per_copy:
            setattr(new, name, take_rows(getattr(self, name), rows))
        return new

    def split(self, observations: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities, reference positions and velocities, each ``(N, n_dof)`` float64."""
        d = self.n_dof
        obs = np.asarray(observations, dtype=np.float64)
        return obs[:, :d], obs[:, d : 2 * d], obs[:, 2 * d : 3 * d], obs[:, 3 * d : 4 * d]

    def stacked(self, attribute: str) -> np.ndarray:
        """``attribute`` of every single controller, stacked along a first axis of length N
        (each distinct single's value stacked once, then repeated for its copies)."""
        values = np.stack(
            [np.asarray(getattr(single, attribute), dtype=np.float64) for single in self.distinct]
        )
        return values[self.which]

    def column(self, name: str) -> np.ndarray:
        """Parameter ``name`` of every copy, ``(N,)`` float64."""
        return np.array([single.params[name] for single in self.distinct], dtype=np.float64)[self.which]


class LoopBatch(BatchController):
    """The batch as N single controllers, each acting on its own row (each copy's own single:
    its state is the single's)."""

    per_copy = ()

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
    ``loop=True`` forces :class:`LoopBatch` (the reference a vectorised batch is tested against).

    A vectorised batch builds (and checks) each distinct parameter set's single controller once
    and lets the copies with that set share it; a :class:`LoopBatch` builds one per copy."""
    spec = get_task(task) if isinstance(task, str) else task
    if isinstance(params, (int, np.integer)) and not isinstance(params, bool):
        if params < 1:
            raise ValueError(f"params = {params!r}: a batch needs at least one copy")
        params = [None] * int(params)
    if isinstance(params, (str, Mapping)) or not isinstance(params, Sequence):
        raise ValueError(f"params = {params!r}: give a list of parameter sets (one per copy) or a count")
    cls = getattr(get_controller(name), "batch_class", None)
    if loop or cls is None:
        return LoopBatch([make(name, spec, values) for values in params])
    by_identity: dict[int, Controller] = {}
    by_key: dict[tuple, Controller] = {}
    singles = []
    for values in params:
        single = by_identity.get(id(values))
        if single is None:
            key = parameter_key(values)
            single = by_key.get(key) if key is not None else None
            if single is None:
                single = make(name, spec, values)
                if key is not None:
                    by_key[key] = single
            by_identity[id(values)] = single
        singles.append(single)
    return cls(singles)
