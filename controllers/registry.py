"""Controllers by name, and how a named parameter set becomes checked values."""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

from fuzzygym.controllers.base import Controller, load_parameter_file
from fuzzygym.envs.tasks import TaskSpec

CONTROLLERS: dict[str, type[Controller]] = {}

_C = TypeVar("_C", bound=Controller)

# The learned controllers (one per SB3 algorithm, fuzzygym.baselines.hyperparams.ALGORITHMS) are
# registered by the module that defines them, imported on first use: torch and SB3 load only
# when a learned controller is asked for, and neither this package nor the leaderboard needs to
# import the baselines up front (whose optimiser imports the tuners, which import the leaderboard:
# an import cycle waiting to close).
LAZY_CONTROLLERS: dict[str, str] = {
    "ppo": "fuzzygym.baselines.policy",
    "sac": "fuzzygym.baselines.policy",
    "td3": "fuzzygym.baselines.policy",
    "a2c": "fuzzygym.baselines.policy",
    "sac-lqr": "fuzzygym.baselines.catch",  # a SAC swing-up caught by LQR (RealAIGym's design)
}


def register(cls: type[_C]) -> type[_C]:
    """Class decorator: make ``cls`` available to :func:`make` under ``cls.name``."""
    if cls.name in CONTROLLERS:
        raise ValueError(f"controller name {cls.name!r} registered twice")
    CONTROLLERS[cls.name] = cls
    return cls


def get_controller(name: str) -> type[Controller]:
    """The controller class ``name``: a registered name, or ``"package.module:ClassName"``
    (Gymnasium's ``module:`` convention), a :class:`Controller` subclass of the user's own,
    imported and registered under that very string (so that a study, a leaderboard row and every
    worker process find it by it)."""
    if not isinstance(name, str):
        raise ValueError(f"controller = {name!r}: give a controller's name, one of {names()}")
    if name not in CONTROLLERS and name in LAZY_CONTROLLERS:
        importlib.import_module(LAZY_CONTROLLERS[name])
    if name not in CONTROLLERS and ":" in name:
        CONTROLLERS[name] = _import_controller(name)
    try:
        return CONTROLLERS[name]
    except KeyError:
        raise ValueError(
            f"unknown controller {name!r}; choose one of {names()},"
            " or give your own as 'package.module:ClassName'"
        ) from None


def _import_controller(spec: str) -> type[Controller]:
    module_name, _, class_name = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as error:
        raise ValueError(f"controller {spec!r}: cannot import module {module_name!r} ({error})") from None
    cls = getattr(module, class_name, None)
    if not (isinstance(cls, type) and issubclass(cls, Controller)):
        raise ValueError(
            f"controller {spec!r}: {module_name}.{class_name} is not a"
            " fuzzygym.controllers.Controller subclass"
        )
    return cls


def file_stem(name: str) -> str:
    """A controller's name as a file name: a user's ``package.module:ClassName`` with its colon
    as a dot (``package.module.ClassName``), every registered name as it is."""
    return name.replace(":", ".")


def names() -> list[str]:
    """Every controller's name, the learned ones included (without importing them)."""
    return sorted(set(CONTROLLERS) | set(LAZY_CONTROLLERS))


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
