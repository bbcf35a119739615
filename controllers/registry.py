"""Controllers by name, and how a named parameter set becomes checked values."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from fuzzygym.controllers.base import Controller, load_parameter_file
from fuzzygym.envs.tasks import TaskSpec

CONTROLLERS: dict[str, type[Controller]] = {}


def register(cls: type[Controller]) -> type[Controller]:
    """Class decorator: make ``cls`` available to :func:`make` under ``cls.name``."""
    if cls.name in CONTROLLERS:
        raise ValueError(f"controller name {cls.name!r} registered twice")
    CONTROLLERS[cls.name] = cls
    return cls


def get_controller(name: str) -> type[Controller]:
    try:
        return CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"unknown controller {name!r}; choose one of {sorted(CONTROLLERS)}") from None


def make(
    name: str,
    task: TaskSpec | str,
    params: str | Path | Mapping[str, Any] | None = None,
    **overrides: Any,
) -> Controller:
    """Build controller ``name`` for ``task``.

    Args:
        params: ``None`` or ``"paper"`` (the seed's printed values), a path to a saved YAML/JSON
            parameter set (e.g. one written by the tuner), or a mapping of values.
        **overrides: individual parameter values applied on top.
    """
    cls = get_controller(name)
    if params is None or (isinstance(params, str) and params == "paper"):
        values: dict[str, Any] = {}
    elif isinstance(params, Mapping):
        values = dict(params)
    elif isinstance(params, (str, Path)):
        values = load_parameter_file(params)
    else:
        raise ValueError(f"params = {params!r}: give 'paper', a file path or a dict")
    return cls(task, {**values, **overrides})


def supported(name: str) -> tuple[str, ...]:
    return get_controller(name).supported_tasks
