"""What every seed's figures share: the figure registry, the cached seeded closed-loop episode,
the numbers read off a step response, and the drawing helpers.

Figures are drawn on :class:`matplotlib.figure.Figure` objects, not through ``pyplot``: no
backend has to be chosen and no global figure state is left behind between figures.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from fuzzygym import controllers, envs  # noqa: F401  (envs registers the fuzzygym ids)
from fuzzygym.controllers import EpisodeTrace
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.perturbations import InputDelay
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.evaluation import metrics

SEED = 0

# --------------------------------------------------------------------------------------------
# The figure registry
# --------------------------------------------------------------------------------------------

FigureFunction = Callable[[Path], dict[str, Any]]


@dataclass(frozen=True)
class SeedFigure:
    """One seed figure: ``function(out)`` draws ``out/<name>.png`` and returns its numbers."""

    name: str
    title: str
    function: FigureFunction


FIGURES: dict[str, SeedFigure] = {}
"""Every figure by name, in the order the seed modules register them."""


def figure(name: str, title: str) -> Callable[[FigureFunction], FigureFunction]:
    """Register the decorated function as figure ``name`` (titled ``title`` when drawn)."""

    def register(function: FigureFunction) -> FigureFunction:
        if name in FIGURES:
            raise ValueError(f"figure {name!r} is registered twice")
        FIGURES[name] = SeedFigure(name, title, function)
        return function

    return register


# --------------------------------------------------------------------------------------------
# Running episodes
# --------------------------------------------------------------------------------------------


@dataclass
class Episode(EpisodeTrace):
    """A trace with what the figures also need: the task as run (for the metrics' wrapping and
    windows) and what a switching controller decided (pendubot-fuzzy: ``mode``,
    ``catch_time``)."""

    task: TaskSpec
    controller_state: dict[str, Any]


def make_environment(
    task: str, env: Mapping[str, Any] | None = None, plant: Mapping[str, Any] | None = None, delay: int = 0
) -> gym.Env:
    """``gymnasium.make`` of ``task`` with ``env`` overrides and ``plant`` parameters.

    ``delay`` control periods of input delay go through :class:`~envs.perturbations.InputDelay`,
    which delays the normalised actions. That equals delaying the controller's torques because
    the torque-to-action scaling (divide by the limit, clip to +-1) is memoryless and maps zero
    torque to zero action.
    """
    env_kwargs = dict(env or {})
    if plant:
        env_kwargs["params"] = dict(plant)
    environment = gym.make(get_task(task).env_id, **env_kwargs)
    return InputDelay(environment, delay) if delay else environment


def _freeze(mapping: Mapping[str, Any] | None) -> tuple:
    """A hashable key for ``mapping`` (lists become tuples)."""
    items = (mapping or {}).items()
    return tuple(sorted((key, tuple(value) if isinstance(value, list) else value) for key, value in items))


@functools.cache
def _simulate(
    controller: str, task: str, ctrl: tuple, env: tuple, plant: tuple, delay: int, seed: int
) -> Episode:
    controller_object = controllers.make(controller, task, **dict(ctrl))
    environment = make_environment(task, dict(env), dict(plant), delay)
    trace = controllers.run_episode(controller_object, environment, seed=seed)
    decided = {
        key: getattr(controller_object, key)
        for key in ("mode", "catch_time")
        if hasattr(controller_object, key)
    }
    as_run = cast(FuzzyGymEnv, environment.unwrapped).task
    return Episode(
        **{field.name: getattr(trace, field.name) for field in fields(trace)},
        task=as_run,
        controller_state=decided,
    )


def simulate(
    controller: str,
    task: str,
    ctrl: Mapping[str, Any] | None = None,
    env: Mapping[str, Any] | None = None,
    plant: Mapping[str, Any] | None = None,
    delay: int = 0,
    seed: int = SEED,
) -> Episode:
    """One seeded closed-loop episode (cached: figures that share a run compute it once).

    ``ctrl``: controller parameter overrides; ``env``: ``gymnasium.make`` overrides (horizon,
    initial_state, ...); ``plant``: plant ``params`` overrides; ``delay``: input delay in
    control periods; ``seed``: the reset seed (matters only where the task draws its start).
    """
    return _simulate(controller, task, _freeze(ctrl), _freeze(env), _freeze(plant), int(delay), int(seed))


# --------------------------------------------------------------------------------------------
# Numbers read off a trace
# --------------------------------------------------------------------------------------------


def steady_state_window(trace: EpisodeTrace) -> slice:
    """The samples :func:`leaderboard.metrics.steady_state_error` averages over (the last 10 %
    of the horizon), so that *final* and *sse* describe the same window."""
    samples = max(1, round(metrics.STEADY_STATE_FRACTION * (len(trace.time) - 1)))
    return slice(-samples, None)


def step_metrics(episode: Episode, joint: int = 0) -> dict[str, Any]:
    """The step-response numbers of one joint.

    Overshoot, rise (10-90 %), settling (2 % band) and the steady-state error (mean ``|e|`` over
    the last 10 % of the horizon) are :mod:`leaderboard.metrics`' definitions. Read off here only
    for the figures: *final* (mean position over the steady-state window), *t90* (first time at
    90 % of the step) and the oscillation left at the end (*late_p2p*, *p2p_ratio*).
    """
    time = episode.time
    position = episode.state[:, joint]
    start, target = float(position[0]), float(episode.reference[-1, joint])
    progress = (position - start) / (target - start)
    at_90 = np.flatnonzero(progress >= metrics.RISE_HIGH)
    task = episode.task
    # Peak-to-peak over the last 20 % of the horizon, and its ratio to the 20 % before
    # (< 1: still decaying; about 1: a sustained limit cycle).
    n = len(time)
    late, before = position[int(0.8 * n) :], position[int(0.6 * n) : int(0.8 * n)]
    return {
        "final": float(np.mean(position[steady_state_window(episode)])),
        "sse": float(metrics.steady_state_error(episode, task)[joint]),
        "diverged": bool(episode.diverged),
        "success": bool(episode.success),
        "overshoot_pct": float(metrics.overshoot(episode)[joint]),
        "rise_s": float(metrics.rise_time(episode)[joint]),
        "t90_s": float(time[at_90[0]]) if at_90.size else float("nan"),
        "settling_s": float(metrics.settling_time(episode, task)[joint]),
        "late_p2p": float(np.ptp(late)),
        "p2p_ratio": float(np.ptp(late) / np.ptp(before)) if np.ptp(before) > 1e-6 else float("nan"),
        "peak_torque": float(metrics.peak_torque(episode)[joint]),  # the step tasks actuate every joint
    }


# --------------------------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------------------------


def new_figure(
    rows: int = 1, cols: int = 1, width: float = 7.0, height: float = 4.0
) -> tuple[Figure, np.ndarray]:
    """A figure and its ``(rows, cols)`` array of axes (2-D even for one panel)."""
    fig = Figure(figsize=(width, height))
    return fig, fig.subplots(rows, cols, squeeze=False)


def plot_response(ax: Axes, trace: EpisodeTrace, label: str, joint: int = 0, **style: Any) -> None:
    ax.plot(trace.time, trace.state[:, joint], label=label, **style)


def plot_reference(ax: Axes, trace: EpisodeTrace, joint: int = 0) -> None:
    ax.plot(trace.time, trace.reference[:, joint], color="0.5", lw=0.8, ls=":", label="reference")


def time_axes(ax: Axes, ylabel: str = "angle (rad)", title: str = "") -> None:
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, lw=0.4)
    if title:
        ax.set_title(title, fontsize=9)


def finish(fig: Figure, axes: Axes | np.ndarray, out: Path, name: str) -> Path:
    """Legends, the registered title, and ``out/<name>.png``."""
    for ax in [axes] if isinstance(axes, Axes) else np.ravel(axes):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
        ax.tick_params(labelsize=8)
    fig.suptitle(FIGURES[name].title, fontsize=10)
    fig.tight_layout()
    path = out / f"{name}.png"
    fig.savefig(path, dpi=110)
    return path
