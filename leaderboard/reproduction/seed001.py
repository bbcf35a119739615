"""Seed 001 — Gerber 1993: the adaptive fuzzy controller (Figs. 14-19).

Every figure but Fig. 17 (DR-106) runs ``vpend-gerber``: start (2.0 rad, -1.0 rad/s), target
1.0 rad, 0.01 s period, 10 s.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes

from fuzzygym.leaderboard.reproduction.common import (
    figure,
    finish,
    new_figure,
    plot_reference,
    plot_response,
    simulate,
    step_metrics,
    time_axes,
)

GERBER = "vpend-gerber"

# The adaptive controller's names (controllers/adaptive.py) for the two parameters the thesis
# varies: the forgetting factor of the running sums and the velocity penalty.
LAMBDA = "lambda_"
GAMMA = "gamma"


def _clip_to_thesis_axes(ax: Axes) -> None:
    """At most the thesis's -4 .. 6 rad, so a run that turns the pendulum over does not flatten
    the others."""
    low, high = ax.get_ylim()
    ax.set_ylim(max(low, -4.0), min(high, 6.0))


@figure(
    "001-fig14", "Seed 001 Fig. 14: adaptive fuzzy controller, vertical pendulum from (2.0 rad, -1.0 rad/s)"
)
def fig_14(out: Path) -> dict[str, Any]:
    fig, axes = new_figure()
    ax = axes[0, 0]
    adaptive = simulate("adaptive", GERBER)
    fpd = simulate("fpd", GERBER)
    plot_response(ax, adaptive, "adaptive fuzzy (lambda 0.5, gamma 50)")
    plot_response(ax, fpd, "non-adaptive FPD (for comparison)", ls="--", lw=0.8)
    plot_reference(ax, adaptive)
    time_axes(ax, "angle (rad)")
    finish(fig, ax, out, "001-fig14")
    return {"adaptive": step_metrics(adaptive), "fpd": step_metrics(fpd)}


@figure(
    "001-fig15",
    "Seed 001 Fig. 15: adaptive controller, lambda varied (left, gamma 50), gamma (right, lambda 0.5)",
)
def fig_15(out: Path) -> dict[str, Any]:
    fig, axes = new_figure(3, 2, width=10.0, height=8.5)
    result: dict[str, Any] = {}
    left = (0.0, 0.5, 0.85)
    right = (1.0, 100.0, 1000.0)  # the scan prints "10" for the first: read as 1.0 (see docs)
    for row in range(3):
        for col, (value_lam, value_gam) in enumerate(((left[row], 50.0), (0.5, right[row]))):
            ax = axes[row, col]
            trace = simulate("adaptive", GERBER, ctrl={LAMBDA: value_lam, GAMMA: value_gam})
            result[f"lambda={value_lam:g},gamma={value_gam:g}"] = step_metrics(trace)
            plot_response(ax, trace, f"lambda = {value_lam:g}, gamma = {value_gam:g}")
            plot_reference(ax, trace)
            time_axes(ax, "angle (rad)")
    # The limits the text states: unstable for lambda > 0.85 or gamma < 1.0.
    for value_lam, value_gam, ax in ((0.95, 50.0, axes[2, 0]), (0.5, 0.2, axes[0, 1])):
        trace = simulate("adaptive", GERBER, ctrl={LAMBDA: value_lam, GAMMA: value_gam})
        result[f"lambda={value_lam:g},gamma={value_gam:g}"] = step_metrics(trace)
        plot_response(
            ax,
            trace,
            f"lambda = {value_lam:g}, gamma = {value_gam:g} (beyond the stated limit)",
            lw=0.7,
            alpha=0.6,
            color="C3",
        )
    # The scan's "10" in the top-right panel may be gamma = 10 rather than 1.0: draw both.
    trace = simulate("adaptive", GERBER, ctrl={LAMBDA: 0.5, GAMMA: 10.0})
    result["lambda=0.5,gamma=10"] = step_metrics(trace)
    plot_response(axes[0, 1], trace, "lambda = 0.5, gamma = 10 (the other reading)", ls="--", lw=0.9)
    for ax in np.ravel(axes):
        _clip_to_thesis_axes(ax)
    finish(fig, axes, out, "001-fig15")
    # Where this model's stability limits lie (not drawn): residual oscillation per setting.
    scan = {}
    for label, parameter, values in (
        ("lambda", LAMBDA, (0.9, 0.92, 0.95)),
        ("gamma", GAMMA, (0.5, 0.3, 0.2)),
    ):
        for value in values:
            numbers = step_metrics(simulate("adaptive", GERBER, ctrl={parameter: value}))
            scan[f"{label}={value:g}"] = {"sse": numbers["sse"], "late_p2p": numbers["late_p2p"]}
    result["limit_scan"] = scan
    return result


@figure("001-fig17", "Seed 001 Fig. 17: adaptive fuzzy controller on the DR-106 (steps 1, 1, -1 rad)")
def fig_17(out: Path) -> dict[str, Any]:
    trace = simulate("adaptive", "dr106-step")
    fig, axes = new_figure()
    ax = axes[0, 0]
    result = {}
    for joint in range(3):
        plot_response(ax, trace, f"joint {joint + 1}", joint=joint)
        result[f"joint{joint + 1}"] = step_metrics(trace, joint)
    for joint in range(3):
        ax.plot(trace.time, trace.reference[:, joint], color="0.5", lw=0.8, ls=":")
    time_axes(ax, "angle (rad)")
    finish(fig, ax, out, "001-fig17")
    return result


INERTIA_SCHEDULES = {
    "switch": "inertia 2.0 -> 0.5 at 3 s",
    "oscillate": "inertia oscillating between 2.0 and 0.2 at 1 Hz",
    "angle": "inertia depending on the angle, 1.1 + 0.9 cos(2 th)",
}


@figure("001-fig18", "Seed 001 Fig. 18: adaptive controller with time-varying inertia")
def fig_18(out: Path) -> dict[str, Any]:
    fig, axes = new_figure(3, 1, width=7.0, height=8.0)
    result: dict[str, Any] = {}
    for row, (schedule, title) in enumerate(INERTIA_SCHEDULES.items()):
        trace = simulate("adaptive", GERBER, plant={"inertia_schedule": schedule})
        result[schedule] = step_metrics(trace)
        plot_response(axes[row, 0], trace, f"adaptive, {schedule}")
        plot_reference(axes[row, 0], trace)
        time_axes(axes[row, 0], "angle (rad)", title)
    finish(fig, axes, out, "001-fig18")
    # The thesis changed gamma for the oscillating case (value not printed): does any help here?
    result["oscillate_gamma_scan"] = {
        f"gamma={value:g}": step_metrics(
            simulate("adaptive", GERBER, ctrl={GAMMA: value}, plant={"inertia_schedule": "oscillate"})
        )["late_p2p"]
        for value in (5.0, 20.0, 200.0, 1000.0)
    }
    return result


@figure("001-fig19", "Seed 001 Fig. 19: adaptive controller on the vertical pendulum with input delays")
def fig_19(out: Path) -> dict[str, Any]:
    fig, axes = new_figure(width=8.0, height=4.5)
    ax = axes[0, 0]
    result = {}
    for delay in (0, 2, 4, 6, 8, 10, 12):
        trace = simulate("adaptive", GERBER, delay=delay)
        result[f"delay={delay}"] = step_metrics(trace)
        plot_response(ax, trace, f"{delay} steps ({delay * 10} ms)", lw=0.9)
    plot_reference(ax, trace)
    time_axes(ax, "angle (rad)")
    _clip_to_thesis_axes(ax)
    finish(fig, ax, out, "001-fig19")
    return result
