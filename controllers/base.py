"""The one interface every controller has: fuzzy, classical and learned alike.

A controller is built for one task. It reads the environment's observation (the physical
state followed by the reference positions and velocities, see ``docs/TASKS.md``) and returns
torques in the task's physical units. Its tunable numbers are declared as a parameter space —
name, default (the ``paper`` value, as printed in the seeds), bounds, log scale, meaning — so a
tuner can search any subset of them and the leaderboard can show "as printed" beside "tuned".
"""

from __future__ import annotations

import json
import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from fuzzygym.envs.tasks import TaskSpec, get_task


@dataclass(frozen=True)
class Parameter:
    """One tunable number: its ``paper`` default, search bounds and meaning (with the unit)."""

    name: str
    default: float
    low: float
    high: float
    meaning: str
    log: bool = False

    def __post_init__(self) -> None:
        if not (self.low <= self.default <= self.high):
            raise ValueError(f"{self.name}: default {self.default} outside [{self.low}, {self.high}]")
        if self.log and self.low <= 0:
            raise ValueError(f"{self.name}: a log-scale parameter needs low > 0, got {self.low}")

    def check(self, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise ValueError(f"{self.name} = {value!r} must be a number in [{self.low}, {self.high}]")
        value = float(value)
        if not math.isfinite(value) or not (self.low <= value <= self.high):
            raise ValueError(
                f"{self.name} = {value!r} is outside its range [{self.low}, {self.high}] ({self.meaning})"
            )
        return value


def load_parameter_file(path: str | Path) -> dict[str, float]:
    """A saved parameter set: a YAML or JSON mapping of names to numbers.

    A file written by the tuner may nest the values under ``params`` beside other keys
    (task, controller, cost); both layouts load.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"parameter file {str(path)!r} does not exist")
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"parameter file {str(path)!r} cannot be read: {error}") from None
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(text)
        else:
            import yaml

            data = yaml.safe_load(text)
    except Exception as error:  # any parse failure is the same user error
        raise ValueError(
            f"parameter file {str(path)!r} is not valid YAML/JSON: {parse_error(error)}"
        ) from None
    if isinstance(data, Mapping) and isinstance(data.get("params"), Mapping):
        data = data["params"]
    if not isinstance(data, Mapping):
        raise ValueError(f"parameter file {str(path)!r} must hold a mapping of parameter names to numbers")
    for key in data:
        if not isinstance(key, str):
            raise ValueError(
                f"parameter file {str(path)!r}: key {key!r} is not a parameter name (a name is text, "
                "e.g. Tmax: 15.0)"
            )
    return dict(data)


def parse_error(error: Exception) -> str:
    """One line for a YAML or JSON parse error: where (line and column, when the parser says) and
    what, not the parser's multi-line excerpt of the file."""
    mark = getattr(error, "problem_mark", None)
    if mark is not None:  # yaml.MarkedYAMLError
        what = ", ".join(
            part for part in (getattr(error, "context", None), getattr(error, "problem", None)) if part
        )
        return f"line {mark.line + 1}, column {mark.column + 1}: {what or type(error).__name__}"
    if isinstance(error, json.JSONDecodeError):
        return f"line {error.lineno}, column {error.colno}: {error.msg}"
    text = " ".join(str(error).split())
    return text or type(error).__name__


class Controller(ABC):
    """Base of every controller.

    Subclasses set ``name`` and ``supported_tasks`` and implement :meth:`parameter_space`,
    :meth:`reset` and :meth:`act`. ``self.params`` holds the checked values by name,
    ``self.task`` the task (horizon, control period, torque limits, reference).
    """

    name: ClassVar[str]
    supported_tasks: ClassVar[tuple[str, ...]]

    def __init__(self, task: TaskSpec | str, params: Mapping[str, Any] | None = None):
        if not isinstance(task, (str, TaskSpec)):
            raise ValueError(
                f"task = {task!r}: give a task's name (e.g. {self.supported_tasks[0]!r}) or a TaskSpec"
            )
        self.task = get_task(task) if isinstance(task, str) else task
        if self.task.name not in self.supported_tasks:
            raise ValueError(
                f"controller {self.name!r} does not support task {self.task.name!r}; "
                f"it supports {list(self.supported_tasks)}"
            )
        space = {p.name: p for p in self.parameter_space(self.task)}
        values = {name: p.default for name, p in space.items()}
        if params is not None and not isinstance(params, Mapping):
            raise ValueError(f"params = {params!r} must be a mapping of parameter names to numbers")
        for key in params or {}:
            if not isinstance(key, str):
                raise ValueError(
                    f"parameter name {key!r} of controller {self.name!r} is not text; allowed: {list(space)}"
                )
        unknown = sorted(set(params or {}) - set(space))
        if unknown:
            raise ValueError(
                f"unknown parameter(s) {unknown} for controller {self.name!r} on {self.task.name}; "
                f"allowed: {list(space)}"
            )
        for name, value in (params or {}).items():
            values[name] = space[name].check(value)
        self.params: dict[str, float] = values
        self.dt = self.task.control_period
        self.n_dof = self.task.n_dof

    @classmethod
    @abstractmethod
    def parameter_space(cls, task: TaskSpec) -> tuple[Parameter, ...]:
        """The tunable parameters on ``task``, with their paper defaults and search bounds."""

    @classmethod
    def default_search(cls, task: TaskSpec) -> tuple[str, ...] | None:
        """The parameters a tuner searches when asked for none in particular (``None``: all).

        A controller overrides this when its seed names the numbers that were tuned by hand.
        """
        return None

    def reset(self, seed: int | None = None) -> None:  # noqa: B027 - stateless controllers keep this
        """Forget the internal state (past errors, integrals, adaptation) before an episode."""

    @abstractmethod
    def act(self, observation: np.ndarray) -> np.ndarray:
        """Torques ``(n_actuated,)`` in the task's units for one observation ``(4 n_dof,)``."""

    # Helpers for reading the observation layout [positions, velocities, ref pos, ref vel].
    def split(self, observation: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        d = self.n_dof
        obs = np.asarray(observation, dtype=np.float64)
        return obs[:d], obs[d : 2 * d], obs[2 * d : 3 * d], obs[3 * d : 4 * d]

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.task.name!r}, {self.params})"
