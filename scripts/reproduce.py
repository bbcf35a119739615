"""Regenerate the seeds' experiments as PNG plots (docs/figures/), one function per figure.

    python scripts/reproduce.py                      # every figure into docs/figures/
    python scripts/reproduce.py --only 000-fig4.5    # one figure (comma-separate for several)
    python scripts/reproduce.py --out /tmp/figs --metrics /tmp/figs/metrics.json
    python scripts/reproduce.py --list               # the figure names

Each function runs the closed loop through the project's own pieces (``gymnasium.make`` on a
task of ``envs/tasks.py``, a controller from ``controllers.make`` with its paper defaults,
``controllers.run_episode``), draws the seed's figure and returns the numbers read off the
traces (final value, overshoot, steady-state error, catch or not, ...); ``--metrics`` writes
them to JSON and the run ends with a table of them. docs/REPRODUCTION.md compares them with the
theses.

Everything is deterministic: every episode is reset with ``seed=0`` and the plants and
controllers are deterministic given their start. A figure whose controller is not registered
(``controllers.CONTROLLERS``) is skipped with a message; a figure whose comparison baseline is
missing is drawn without it and says so.

Input delays (seed 000 Figs. 4.11-4.12, seed 001 Fig. 19) are a FIFO of torques between the
controller and the environment, kept local to this script (:class:`DelayedController`): the
torque applied at step ``k`` is the one the controller computed at step ``k - n``, zero before.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

ROOT = Path(__file__).resolve().parents[1]

import gymnasium as gym  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from tqdm import tqdm  # noqa: E402

from fuzzygym import controllers, envs  # noqa: E402,F401  (envs registers the fuzzygym ids)
from fuzzygym.controllers import EpisodeTrace  # noqa: E402
from fuzzygym.envs.tasks import get_task  # noqa: E402

DEFAULT_OUT = ROOT / "docs" / "figures"
SEED = 0

# Seed 000 Table 4.1 (the FPD unit step, rows every 0.1 s): the readable (QE, QCEA) pairs.
TABLE_4_1 = np.array(
    [
        (-5.7, 0.0),
        (-5.4, 1.6),
        (-4.7, 3.3),
        (-3.8, 3.9),
        (-2.8, 4.1),
        (-1.8, 4.0),
        (-1.0, 3.6),
        (-0.4, 3.2),
        (0.3, 2.5),
    ]
)


class SkipFigure(Exception):
    """Raised by a figure function whose controller has not been registered."""


# --------------------------------------------------------------------------------------------
# Running episodes
# --------------------------------------------------------------------------------------------


class DelayedController:
    """``controller`` whose torques reach the plant ``delay`` control periods late (a FIFO).

    The controller still sees every observation when it is taken; the torque it returns is
    queued and the one from ``delay`` steps earlier is applied (zero torque before that).
    """

    def __init__(self, controller: controllers.Controller, delay: int):
        self.inner = controller
        self.task = controller.task
        self.delay = int(delay)
        self.queue: deque[np.ndarray] = deque()

    def reset(self, seed: int | None = None) -> None:
        self.inner.reset(seed)
        n_act = self.task.plant_model.n_actuated
        self.queue = deque(np.zeros(n_act) for _ in range(self.delay))

    def act(self, observation: np.ndarray) -> np.ndarray:
        self.queue.append(np.asarray(self.inner.act(observation), dtype=np.float64))
        return self.queue.popleft()


def _freeze(mapping: dict | None) -> tuple:
    return tuple(sorted((mapping or {}).items()))


def require(*names: str) -> None:
    """Skip the figure unless every controller in ``names`` is registered."""
    missing = [name for name in names if name not in controllers.CONTROLLERS]
    if missing:
        raise SkipFigure(f"controller(s) {missing} not registered yet")


def available(name: str) -> bool:
    return name in controllers.CONTROLLERS


@functools.cache
def _simulate(
    controller: str, task: str, ctrl: tuple, env: tuple, plant: tuple, delay: int, seed: int
) -> EpisodeTrace:
    ctrl_obj = controllers.make(controller, task, **dict(ctrl))
    env_kwargs = dict(env)
    if plant:
        env_kwargs["params"] = dict(plant)
    environment = gym.make(get_task(task).env_id, **env_kwargs)
    runner = DelayedController(ctrl_obj, delay) if delay else ctrl_obj
    trace = controllers.run_episode(runner, environment, seed=seed)
    # What a switching controller decided (pendubot-fuzzy: mode, catch_time), for the figures.
    trace.controller_state = {
        key: getattr(ctrl_obj, key) for key in ("mode", "catch_time") if hasattr(ctrl_obj, key)
    }
    return trace


def simulate(
    controller: str,
    task: str,
    ctrl: dict | None = None,
    env: dict | None = None,
    plant: dict | None = None,
    delay: int = 0,
    seed: int = SEED,
) -> EpisodeTrace:
    """One seeded closed-loop episode (cached: figures that share a run compute it once).

    ``ctrl``: controller parameter overrides; ``env``: ``gymnasium.make`` overrides (horizon,
    initial_state, ...); ``plant``: plant ``params`` overrides; ``delay``: input delay in
    control periods; ``seed``: the reset seed (matters only where the task draws its start).
    """
    env = dict(env or {})
    for key, value in list(env.items()):
        if isinstance(value, list):
            env[key] = tuple(value)
    return _simulate(controller, task, _freeze(ctrl), _freeze(env), _freeze(plant), int(delay), int(seed))


# --------------------------------------------------------------------------------------------
# Numbers read off a trace
# --------------------------------------------------------------------------------------------


def step_metrics(trace: EpisodeTrace, joint: int = 0) -> dict[str, Any]:
    """Final value, overshoot, steady-state error, rise and settling time of one joint's step.

    Overshoot is the largest excursion past the reference in the direction of the step, in %
    of the step size; the steady-state error is the mean ``|e|`` over the last 10 % of the
    horizon; rise is 10-90 % of the step (``t90_s``: first time at 90 %); settling is entry
    into (and staying in) a 2 % band of the step size.
    """
    t = trace.time
    x = trace.state[:, joint]
    r = trace.reference[:, joint]
    x0, target = float(x[0]), float(r[-1])
    size = target - x0
    tail = slice(int(0.9 * len(t)), None)
    out: dict[str, Any] = {
        "final": float(np.mean(x[tail])),
        "sse": float(np.mean(np.abs(x[tail] - r[tail]))),
        "diverged": bool(trace.diverged),
        "success": bool(trace.success),
    }
    if abs(size) > 1e-9:
        direction = math.copysign(1.0, size)
        progress = (x - x0) / size
        out["overshoot_pct"] = float(max(0.0, 100.0 * (np.max(direction * (x - target)) / abs(size))))
        t10 = t[np.argmax(progress >= 0.1)] if np.any(progress >= 0.1) else math.nan
        t90 = t[np.argmax(progress >= 0.9)] if np.any(progress >= 0.9) else math.nan
        out["rise_s"] = float(t90 - t10)
        out["t90_s"] = float(t90)
        outside = np.abs(x - target) > 0.02 * abs(size)
        if not outside[-1]:
            last_out = np.nonzero(outside)[0]
            out["settling_s"] = float(t[last_out[-1] + 1]) if len(last_out) else 0.0
        else:
            out["settling_s"] = math.nan
    # Oscillation left at the end: peak-to-peak over the last 20 % of the horizon, and its
    # ratio to the 20 % before (< 1: still decaying; about 1: a sustained limit cycle).
    n = len(t)
    late, before = x[int(0.8 * n) :], x[int(0.6 * n) : int(0.8 * n)]
    out["late_p2p"] = float(np.ptp(late))
    out["p2p_ratio"] = float(np.ptp(late) / np.ptp(before)) if np.ptp(before) > 1e-6 else math.nan
    if trace.torque.size:
        out["peak_torque"] = float(np.max(np.abs(trace.torque[:, min(joint, trace.torque.shape[1] - 1)])))
    return out


def quantised_phase(trace: EpisodeTrace, joint: int = 0, emax: float = 60.0, ceamax: float = 90.0):
    """``(QE, QCEA)`` along a trace with the FPD's quantisation (CONTROLLERS.md §A)."""
    e = trace.error[:, joint]
    dt = float(trace.time[1] - trace.time[0])
    cea = np.zeros_like(e)
    cea[1:] = np.arctan2(np.diff(e), dt)
    qe = np.clip(6.0 * np.degrees(e) / emax, -6.0, 6.0)
    qcea = np.clip(6.0 * np.degrees(cea) / ceamax, -6.0, 6.0)
    return qe, qcea


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


# --------------------------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------------------------


def new_figure(rows: int = 1, cols: int = 1, width: float = 7.0, height: float = 4.0):
    fig, axes = plt.subplots(rows, cols, figsize=(width, height), squeeze=False)
    return fig, axes


def plot_response(ax, trace: EpisodeTrace, label: str, joint: int = 0, **style) -> None:
    ax.plot(trace.time, trace.state[:, joint], label=label, **style)


def plot_reference(ax, trace: EpisodeTrace, joint: int = 0) -> None:
    ax.plot(trace.time, trace.reference[:, joint], color="0.5", lw=0.8, ls=":", label="reference")


def phase_axes(ax, title: str = "") -> None:
    ax.set_xlim(-6.5, 6.5)
    ax.set_ylim(-6.5, 6.5)
    ax.set_xticks(range(-6, 7, 2))
    ax.set_yticks(range(-6, 7, 2))
    ax.grid(True, lw=0.4)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.set_xlabel("quantised error QE")
    ax.set_ylabel("quantised CEA  QCEA")
    if title:
        ax.set_title(title, fontsize=9)


def finish(fig, ax_or_axes, out: Path, name: str, title: str) -> Path:
    for ax in np.ravel(ax_or_axes):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
        ax.tick_params(labelsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = out / f"{name}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def time_axes(ax, ylabel: str = "angle (rad)", title: str = "") -> None:
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, lw=0.4)
    if title:
        ax.set_title(title, fontsize=9)


# --------------------------------------------------------------------------------------------
# The figure registry
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Figure:
    name: str
    title: str
    function: Callable[[Path], dict[str, Any]]


FIGURES: dict[str, Figure] = {}


def figure(name: str, title: str):
    def register(function: Callable[[Path], dict[str, Any]]):
        FIGURES[name] = Figure(name, title, function)
        return function

    return register


# ============================================================================================
# Seed 000 — Stanley 1992: FPD / FPID on the pendulums and the DR-106
# ============================================================================================

HPEND = "hpend-step"


def _classical_vs_fuzzy(
    out: Path, name: str, task: str, classical: str, classical_label: str, fuzzy: str, fuzzy_label: str
) -> dict[str, Any]:
    """A classical baseline (drawn dashed, omitted with a note if not registered) beside a fuzzy
    controller on one step task: Figs. 4.5 and 4.16."""
    require(fuzzy)
    fig, ax = new_figure()
    ax = ax[0, 0]
    result: dict[str, Any] = {}
    fuzzy_trace = simulate(fuzzy, task)
    if available(classical):
        classical_trace = simulate(classical, task)
        plot_response(ax, classical_trace, classical_label, ls="--")
        result[classical] = step_metrics(classical_trace)
    else:
        result["note"] = f"{classical.upper()} omitted: controller '{classical}' not registered"
        print(f"  {name}: {result['note']}")
    plot_response(ax, fuzzy_trace, fuzzy_label)
    plot_reference(ax, fuzzy_trace)
    result[fuzzy] = step_metrics(fuzzy_trace)
    time_axes(ax, "position (rad)")
    finish(fig, ax, out, name, FIGURES[name].title)
    return result


@figure("000-fig4.5", "Seed 000 Fig. 4.5: PD vs FPD unit step of the horizontal pendulum (15 in-oz)")
def fig_000_4_5(out: Path) -> dict[str, Any]:
    return _classical_vs_fuzzy(
        out,
        "000-fig4.5",
        HPEND,
        "pd",
        "PD (natural control, 15 in-oz)",
        "fpd",
        "FPD (49 rules, Tmax 15 in-oz)",
    )


@figure("000-fig4.8", "Seed 000 Fig. 4.8: phase portrait (QE vs QCEA) of the FPD step response")
def fig_000_4_8(out: Path) -> dict[str, Any]:
    require("fpd")
    trace = simulate("fpd", HPEND)
    qe, qcea = quantised_phase(trace)
    fig, ax = new_figure(width=5.5, height=5.0)
    ax = ax[0, 0]
    ax.plot(qe, qcea, ".-", ms=3, lw=0.8, label="this model (every 0.05 s sample)")
    ax.plot(
        qe[::2][: len(TABLE_4_1)],
        qcea[::2][: len(TABLE_4_1)],
        "o",
        mfc="none",
        ms=7,
        label="this model, every 0.1 s (first 9)",
    )
    ax.plot(TABLE_4_1[:, 0], TABLE_4_1[:, 1], "x", color="C3", ms=7, label="thesis Table 4.1 (0.1 s rows)")
    phase_axes(ax)
    finish(fig, ax, out, "000-fig4.8", FIGURES["000-fig4.8"].title)
    rows = min(len(TABLE_4_1), len(qe[::2]))
    ours = np.column_stack([qe[::2][:rows], qcea[::2][:rows]])
    return {
        "peak_qcea": float(np.max(qcea)),
        "table_4_1_rms_diff": float(np.sqrt(np.mean(np.sum((ours - TABLE_4_1[:rows]) ** 2, axis=1)))),
        "ours_every_0.1s": np.round(ours, 2).tolist(),
    }


@figure("000-fig4.9", "Seed 000 Fig. 4.9: FPD with Tmax = 2.5 / 15 / 80 in-oz: responses and phase portraits")
def fig_000_4_9(out: Path) -> dict[str, Any]:
    require("fpd")
    fig, axes = new_figure(3, 2, width=9.0, height=10.0)
    result = {}
    for row, tmax in enumerate((2.5, 15.0, 80.0)):
        trace = simulate("fpd", HPEND, ctrl={"Tmax": tmax})
        plot_response(axes[row, 0], trace, f"FPD, Tmax = {tmax:g} in-oz")
        plot_reference(axes[row, 0], trace)
        time_axes(axes[row, 0], "position (rad)", f"({'ace'[row]}) time response, Tmax = {tmax:g}")
        qe, qcea = quantised_phase(trace)
        axes[row, 1].plot(qe, qcea, ".-", ms=2, lw=0.7)
        phase_axes(axes[row, 1], f"({'bdf'[row]}) phase portrait, Tmax = {tmax:g}")
        result[f"Tmax={tmax:g}"] = step_metrics(trace)
    finish(fig, axes, out, "000-fig4.9", FIGURES["000-fig4.9"].title)
    return result


@figure("000-fig4.10", "Seed 000 Fig. 4.10: PD and FPD (tuned for J = 1) as the end-point mass grows")
def fig_000_4_10(out: Path) -> dict[str, Any]:
    require("fpd")
    have_pd = available("pd")
    fig, axes = new_figure(1, 3, width=12.0, height=3.8)
    result: dict[str, Any] = {}
    for col, inertia in enumerate((1.0, 6.58, 12.58)):
        ax = axes[0, col]
        plant = {"J": inertia}
        fpd = simulate("fpd", HPEND, plant=plant)
        if have_pd:
            pd = simulate("pd", HPEND, plant=plant)
            plot_response(ax, pd, "PD", ls="--")
            result[f"J={inertia:g}/pd"] = step_metrics(pd)
        plot_response(ax, fpd, "FPD")
        plot_reference(ax, fpd)
        result[f"J={inertia:g}/fpd"] = step_metrics(fpd)
        time_axes(ax, "position (rad)", f"I = J = {inertia:g}" + (" (nominal)" if inertia == 1.0 else ""))
    if not have_pd:
        result["note"] = "PD omitted: controller 'pd' not registered"
        print(f"  000-fig4.10: {result['note']}")
    finish(fig, axes, out, "000-fig4.10", FIGURES["000-fig4.10"].title)
    return result


DELAY_HORIZON = 25.0  # the thesis plots Figs. 4.11-4.12 over 25 s


def _delay_figure(out: Path, name: str, delays: tuple[int, ...]) -> dict[str, Any]:
    require("fpd")
    have_pd = available("pd")
    fig, axes = new_figure(len(delays), 1, width=7.0, height=2.6 * len(delays))
    result: dict[str, Any] = {}
    words = (
        "Without time delays",
        "One step behind",
        "Two steps behind",
        "Three steps behind",
        "Four steps behind",
        "Five steps behind",
    )
    for row, delay in enumerate(delays):
        ax = axes[row, 0]
        env = {"horizon": DELAY_HORIZON}
        fpd = simulate("fpd", HPEND, env=env, delay=delay)
        if have_pd:
            pd = simulate("pd", HPEND, env=env, delay=delay)
            plot_response(ax, pd, "PD", ls="--")
            result[f"delay={delay}/pd"] = step_metrics(pd)
        plot_response(ax, fpd, "FPD")
        plot_reference(ax, fpd)
        result[f"delay={delay}/fpd"] = step_metrics(fpd)
        time_axes(ax, "position (rad)", f"{words[delay]} ({delay} x 0.05 s)")
        ax.set_ylim(-2.2, 4.2)  # the thesis's axes
        for label, trace in (("PD", pd if have_pd else None), ("FPD", fpd)):
            if trace is not None and (trace.state[:, 0].max() > 4.2 or trace.state[:, 0].min() < -2.2):
                lo, hi = trace.state[:, 0].min(), trace.state[:, 0].max()
                ax.text(
                    0.01,
                    0.96,
                    f"{label} leaves the thesis's axes: it swings {lo:.1f} .. {hi:.1f} rad",
                    transform=ax.transAxes,
                    fontsize=7,
                    color="C3",
                    va="top",
                    bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85},
                )
    if not have_pd:
        result["note"] = "PD omitted: controller 'pd' not registered"
        print(f"  {name}: {result['note']}")
    finish(fig, axes, out, name, FIGURES[name].title)
    return result


@figure("000-fig4.11", "Seed 000 Fig. 4.11: PD and FPD with input delays of 0, 1, 2 control periods")
def fig_000_4_11(out: Path) -> dict[str, Any]:
    return _delay_figure(out, "000-fig4.11", (0, 1, 2))


@figure("000-fig4.12", "Seed 000 Fig. 4.12: PD and FPD with input delays of 3, 4, 5 control periods")
def fig_000_4_12(out: Path) -> dict[str, Any]:
    return _delay_figure(out, "000-fig4.12", (3, 4, 5))


@figure("000-fig4.13", "Seed 000 Fig. 4.13: FPD on the vertical pendulum, coarse grid vs capture method")
def fig_000_4_13(out: Path) -> dict[str, Any]:
    require("fpd", "fpd-capture")
    fig, ax = new_figure()
    ax = ax[0, 0]
    coarse = simulate("fpd", "vpend-step")
    capture = simulate("fpd-capture", "vpend-step")
    plot_response(ax, coarse, "COARSE (fpd, Emax 60 deg)")
    plot_response(ax, capture, "capture (fpd-capture: 60 -> 30 -> 15 deg)", ls="--")
    plot_reference(ax, coarse)
    time_axes(ax, "position (rad)")
    ax.axhline(0.425, color="C3", lw=0.6, ls="-.", label="thesis: coarse settles at ~0.425")
    finish(fig, ax, out, "000-fig4.13", FIGURES["000-fig4.13"].title)
    return {"coarse": step_metrics(coarse), "capture": step_metrics(capture)}


@figure("000-fig4.16", "Seed 000 Fig. 4.16: PID vs FPID unit step of the vertical pendulum")
def fig_000_4_16(out: Path) -> dict[str, Any]:
    return _classical_vs_fuzzy(
        out, "000-fig4.16", "vpend-step", "pid", "PID (natural control)", "fpid", "FPID (FPD + integral)"
    )


def _dr106_figure(out: Path, name: str, joint: int) -> dict[str, Any]:
    require("fpid")
    fig, ax = new_figure()
    ax = ax[0, 0]
    result: dict[str, Any] = {}
    fpid = simulate("fpid", "dr106-step")
    if available("pid"):
        pid = simulate("pid", "dr106-step")
        plot_response(ax, pid, "PID on robot (natural control)", joint=joint, ls="--")
        result["pid"] = step_metrics(pid, joint)
    else:
        result["note"] = "PID omitted: controller 'pid' not registered"
        print(f"  {name}: {result['note']}")
    plot_response(ax, fpid, "FPID on robot", joint=joint)
    plot_reference(ax, fpid, joint)
    result["fpid"] = step_metrics(fpid, joint)
    time_axes(ax, f"link {joint + 1} position (rad)")
    finish(fig, ax, out, name, FIGURES[name].title)
    return result


@figure("000-fig5.4", "Seed 000 Fig. 5.4: DR-106 link 1 step, PID vs FPID")
def fig_000_5_4(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.4", 0)


@figure("000-fig5.5", "Seed 000 Fig. 5.5: DR-106 link 2 step, PID vs FPID")
def fig_000_5_5(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.5", 1)


@figure("000-fig5.6", "Seed 000 Fig. 5.6: DR-106 link 3 negative step, PID vs FPID")
def fig_000_5_6(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.6", 2)


# ============================================================================================
# Seed 001 — Gerber 1993: the adaptive fuzzy controller
# ============================================================================================

GERBER = "vpend-gerber"


def adaptive_names() -> tuple[str, str]:
    """The adaptive controller's names for the forgetting factor and the velocity penalty."""
    space = [p.name for p in controllers.get_controller("adaptive").parameter_space(get_task(GERBER))]
    lam = next(n for n in space if n.lower().startswith("lam") or n.lower() == "forgetting")
    gam = next(n for n in space if n.lower().startswith("gam") or n.lower() == "velocity_penalty")
    return lam, gam


@figure(
    "001-fig14", "Seed 001 Fig. 14: adaptive fuzzy controller, vertical pendulum from (2.0 rad, -1.0 rad/s)"
)
def fig_001_14(out: Path) -> dict[str, Any]:
    require("adaptive")
    fig, ax = new_figure()
    ax = ax[0, 0]
    trace = simulate("adaptive", GERBER)
    result: dict[str, Any] = {"adaptive": step_metrics(trace)}
    plot_response(ax, trace, "adaptive fuzzy (lambda 0.5, gamma 50)")
    if available("fpd"):
        fpd = simulate("fpd", GERBER)
        plot_response(ax, fpd, "non-adaptive FPD (for comparison)", ls="--", lw=0.8)
        result["fpd"] = step_metrics(fpd)
    plot_reference(ax, trace)
    time_axes(ax, "angle (rad)")
    finish(fig, ax, out, "001-fig14", FIGURES["001-fig14"].title)
    return result


@figure(
    "001-fig15",
    "Seed 001 Fig. 15: adaptive controller, lambda varied (left, gamma 50), gamma (right, lambda 0.5)",
)
def fig_001_15(out: Path) -> dict[str, Any]:
    require("adaptive")
    lam, gam = adaptive_names()
    fig, axes = new_figure(3, 2, width=10.0, height=8.5)
    result: dict[str, Any] = {}
    left = (0.0, 0.5, 0.85)
    right = (1.0, 100.0, 1000.0)  # the scan prints "10" for the first: read as 1.0 (see docs)
    for row in range(3):
        for col, (value_lam, value_gam) in enumerate(((left[row], 50.0), (0.5, right[row]))):
            ax = axes[row, col]
            trace = simulate("adaptive", GERBER, ctrl={lam: value_lam, gam: value_gam})
            key = f"lambda={value_lam:g},gamma={value_gam:g}"
            result[key] = step_metrics(trace)
            plot_response(ax, trace, f"lambda = {value_lam:g}, gamma = {value_gam:g}")
            plot_reference(ax, trace)
            time_axes(ax, "angle (rad)")
    # The limits the text states: unstable for lambda > 0.85 or gamma < 1.0.
    for value_lam, value_gam, ax in ((0.95, 50.0, axes[2, 0]), (0.5, 0.2, axes[0, 1])):
        trace = simulate("adaptive", GERBER, ctrl={lam: value_lam, gam: value_gam})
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
    trace = simulate("adaptive", GERBER, ctrl={lam: 0.5, gam: 10.0})
    result["lambda=0.5,gamma=10"] = step_metrics(trace)
    plot_response(axes[0, 1], trace, "lambda = 0.5, gamma = 10 (the other reading)", ls="--", lw=0.9)
    for ax in np.ravel(axes):
        lo, hi = ax.get_ylim()
        ax.set_ylim(max(lo, -4.0), min(hi, 6.0))
    finish(fig, axes, out, "001-fig15", FIGURES["001-fig15"].title)
    # Where this model's stability limits lie (not drawn): residual oscillation per setting.
    scan = {}
    for value_lam in (0.9, 0.92, 0.95):
        m = step_metrics(simulate("adaptive", GERBER, ctrl={lam: value_lam}))
        scan[f"lambda={value_lam:g}"] = {"sse": m["sse"], "late_p2p": m["late_p2p"]}
    for value_gam in (0.5, 0.3, 0.2):
        m = step_metrics(simulate("adaptive", GERBER, ctrl={gam: value_gam}))
        scan[f"gamma={value_gam:g}"] = {"sse": m["sse"], "late_p2p": m["late_p2p"]}
    result["limit_scan"] = scan
    return result


@figure("001-fig17", "Seed 001 Fig. 17: adaptive fuzzy controller on the DR-106 (steps 1, 1, -1 rad)")
def fig_001_17(out: Path) -> dict[str, Any]:
    require("adaptive")
    trace = simulate("adaptive", "dr106-step")
    fig, ax = new_figure()
    ax = ax[0, 0]
    result = {}
    for joint in range(3):
        plot_response(ax, trace, f"joint {joint + 1}", joint=joint)
        result[f"joint{joint + 1}"] = step_metrics(trace, joint)
    for joint in range(3):
        ax.plot(trace.time, trace.reference[:, joint], color="0.5", lw=0.8, ls=":")
    time_axes(ax, "angle (rad)")
    finish(fig, ax, out, "001-fig17", FIGURES["001-fig17"].title)
    return result


@figure("001-fig18", "Seed 001 Fig. 18: adaptive controller with time-varying inertia")
def fig_001_18(out: Path) -> dict[str, Any]:
    require("adaptive")
    fig, axes = new_figure(3, 1, width=7.0, height=8.0)
    result = {}
    titles = {
        "switch": "inertia 2.0 -> 0.5 at 3 s",
        "oscillate": "inertia oscillating between 2.0 and 0.2 at 1 Hz",
        "angle": "inertia depending on the angle, 1.1 + 0.9 cos(2 th)",
    }
    for row, schedule in enumerate(titles):
        trace = simulate("adaptive", GERBER, plant={"inertia_schedule": schedule})
        result[schedule] = step_metrics(trace)
        plot_response(axes[row, 0], trace, f"adaptive, {schedule}")
        plot_reference(axes[row, 0], trace)
        time_axes(axes[row, 0], "angle (rad)", titles[schedule])
    finish(fig, axes, out, "001-fig18", FIGURES["001-fig18"].title)
    # The thesis changed gamma for the oscillating case (value not printed): does any help here?
    _, gam = adaptive_names()
    result["oscillate_gamma_scan"] = {
        f"gamma={g:g}": step_metrics(
            simulate("adaptive", GERBER, ctrl={gam: g}, plant={"inertia_schedule": "oscillate"})
        )["late_p2p"]
        for g in (5.0, 20.0, 200.0, 1000.0)
    }
    return result


@figure("001-fig19", "Seed 001 Fig. 19: adaptive controller on the vertical pendulum with input delays")
def fig_001_19(out: Path) -> dict[str, Any]:
    require("adaptive")
    fig, ax = new_figure(width=8.0, height=4.5)
    ax = ax[0, 0]
    result = {}
    for delay in (0, 2, 4, 6, 8, 10, 12):
        trace = simulate("adaptive", GERBER, delay=delay)
        result[f"delay={delay}"] = step_metrics(trace)
        plot_response(ax, trace, f"{delay} steps ({delay * 10} ms)", lw=0.9)
    plot_reference(ax, trace)
    time_axes(ax, "angle (rad)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(max(lo, -4.0), min(hi, 6.0))
    finish(fig, ax, out, "001-fig19", FIGURES["001-fig19"].title)
    return result


# ============================================================================================
# Seed 002 — Ma: Pendubot fuzzy swing-up, balancing, T-S tracking
# ============================================================================================


def _wrapped_angle(angle: np.ndarray, centre: float) -> np.ndarray:
    """``angle`` taken modulo 2 pi into ``[centre - pi, centre + pi)``, NaN at the jumps (so a
    turning link draws as a sawtooth without vertical lines)."""
    wrapped = centre + (angle - centre + np.pi) % (2 * np.pi) - np.pi
    jumps = np.abs(np.diff(wrapped)) > np.pi
    wrapped = wrapped.copy()
    wrapped[1:][jumps] = np.nan
    return wrapped


def _pendubot_panels(traces: dict[str, EpisodeTrace], title_q1: str = "q1") -> tuple:
    """q1, q2 (each modulo 2 pi about its goal) and the torque of each trace."""
    fig, axes = new_figure(3, 1, width=7.5, height=8.0)
    for label, trace in traces.items():
        axes[0, 0].plot(trace.time, _wrapped_angle(trace.state[:, 0], np.pi / 2), label=label)
        axes[1, 0].plot(trace.time, _wrapped_angle(trace.state[:, 1], 0.0), label=label)
        axes[2, 0].plot(trace.time[:-1], trace.torque[:, 0], lw=0.7, label=label)
    first = next(iter(traces.values()))
    axes[0, 0].plot(first.time, first.reference[:, 0], color="0.5", ls=":", lw=0.8, label="reference")
    axes[1, 0].plot(first.time, first.reference[:, 1], color="0.5", ls=":", lw=0.8, label="reference")
    time_axes(axes[0, 0], "q1 mod 2 pi (rad)", title_q1)
    time_axes(axes[1, 0], "q2 mod 2 pi (rad)")
    time_axes(axes[2, 0], "torque (V)")
    return fig, axes


def _wrapped_goal_error(trace: EpisodeTrace) -> np.ndarray:
    e = trace.error
    return (e + np.pi) % (2 * np.pi) - np.pi


def _swing_summary(trace: EpisodeTrace) -> dict[str, Any]:
    err = _wrapped_goal_error(trace)
    inside = (np.abs(err[:, 0]) < 0.1) & (np.abs(err[:, 1]) < 0.2)
    tail = slice(int(0.9 * len(trace.time)), None)
    state = getattr(trace, "controller_state", {})
    return {
        "success": bool(trace.success),
        "diverged": bool(trace.diverged),
        "caught": state.get("catch_time") is not None if "catch_time" in state else None,
        "catch_time_s": state.get("catch_time"),
        "first_in_catch_window_s": float(trace.time[np.argmax(inside)]) if inside.any() else None,
        "elbow_turns": float((trace.state[-1, 1] - trace.state[0, 1]) / (2 * np.pi)),
        "final_abs_err_q1": float(np.mean(np.abs(err[tail, 0]))),
        "final_abs_err_q2": float(np.mean(np.abs(err[tail, 1]))),
        "peak_torque": float(np.max(np.abs(trace.torque))),
    }


@figure("002-swingup", "Seed 002 Figs. 8.18-8.20: fuzzy swing-up + catch + balance with the printed values")
def fig_002_swingup(out: Path) -> dict[str, Any]:
    require("pendubot-fuzzy")
    task = "pendubot-swingup"
    traces = {"pendubot-fuzzy (paper set)": simulate("pendubot-fuzzy", task)}
    if available("energy-lqr"):
        traces["energy-lqr (classical baseline)"] = simulate("energy-lqr", task)
    fig, axes = _pendubot_panels(traces, "q1 (goal pi/2), q2 (goal 0), both modulo 2 pi")
    axes[2, 0].axhline(9.95, color="0.6", lw=0.6)
    axes[2, 0].axhline(-9.95, color="0.6", lw=0.6)
    result = {label: _swing_summary(trace) for label, trace in traces.items()}
    for row, (label, summary) in enumerate(result.items()):
        if summary.get("catch_time_s") is not None:
            for ax in axes[:, 0]:
                ax.axvline(summary["catch_time_s"], color=f"C{row}", lw=0.6, ls="--")
        if summary.get("catch_time_s") is not None:
            words = f"caught at {summary['catch_time_s']:.2f} s"
        else:
            words = f"never caught; elbow turned over {abs(summary['elbow_turns']):.0f} times"
        axes[1, 0].text(
            0.01,
            0.93 - 0.08 * row,
            f"{label}: {words}",
            transform=axes[1, 0].transAxes,
            fontsize=7,
            color=f"C{row}",
            va="top",
            bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85},
        )
    finish(fig, axes, out, "002-swingup", FIGURES["002-swingup"].title)
    # The printed ranges: lambda 0.55-0.9 (not printed exactly), G "about 31-36", with the
    # 9.95 V amplifier limit and without it (limit raised to 1000 V).
    sweep = {"runs": 0, "caught": 0, "success": 0, "caught_settings": []}
    for limit in (9.95, 1000.0):
        for lam in (0.55, 0.6, 0.7, 0.8, 0.9):
            for gain in (31.0, 32.0, 33.0, 34.0, 35.0, 36.0):
                s = _swing_summary(
                    simulate(
                        "pendubot-fuzzy", task, ctrl={"lam": lam, "G": gain}, env={"torque_limit": (limit,)}
                    )
                )
                sweep["runs"] += 1
                sweep["caught"] += bool(s["caught"])
                sweep["success"] += bool(s["success"])
                if s["caught"]:
                    sweep["caught_settings"].append({"lam": lam, "G": gain, "limit": limit})
    result["printed_range_sweep"] = sweep
    return result


@figure("002-balance", "Seed 002 ch. 5: fuzzy PD-like balancing near the top (lambda 0.75)")
def fig_002_balance(out: Path) -> dict[str, Any]:
    require("pendubot-fuzzy")
    task = "pendubot-balance"
    traces = {"pendubot-fuzzy (balancing law)": simulate("pendubot-fuzzy", task)}
    if available("lqr"):
        traces["LQR (Q = I, R = 1)"] = simulate("lqr", task)
    fig, axes = _pendubot_panels(traces, "q1 (goal pi/2); start drawn with seed 0")
    result = {}
    for label, trace in traces.items():
        err = _wrapped_goal_error(trace)
        tail = slice(int(0.5 * len(trace.time)), None)
        result[label] = {
            "success": bool(trace.success),
            "diverged": bool(trace.diverged),
            "start": trace.state[0].round(4).tolist(),
            "max_abs_err_q1_last5s": float(np.max(np.abs(err[tail, 0]))),
            "max_abs_err_q2_last5s": float(np.max(np.abs(err[tail, 1]))),
            "peak_torque": float(np.max(np.abs(trace.torque))),
        }
    finish(fig, axes, out, "002-balance", FIGURES["002-balance"].title)
    # The task's whole start spread (+-0.05 rad, +-0.1 rad/s): 20 seeded starts.
    seeds = range(20)
    result["pendubot-fuzzy, 20 seeded starts: successes"] = sum(
        simulate("pendubot-fuzzy", task, seed=s).success for s in seeds
    )
    return result


@figure("002-track", "Seed 002 ch. 6: Takagi-Sugeno tracking of q1 = pi/2 + 0.3 sin(pi t)")
def fig_002_track(out: Path) -> dict[str, Any]:
    require("pendubot-ts")
    trace = simulate("pendubot-ts", "pendubot-track")
    fig, axes = _pendubot_panels({"pendubot-ts": trace}, "q1 vs its reference")
    err = trace.error
    half = slice(int(0.5 * len(trace.time)), None)
    finish(fig, axes, out, "002-track", FIGURES["002-track"].title)
    return {
        "success": bool(trace.success),
        "diverged": bool(trace.diverged),
        "rms_err_q1_last5s": rms(err[half, 0]),
        "max_abs_err_q1_last5s": float(np.max(np.abs(err[half, 0]))),
        "rms_err_q2_last5s": rms(err[half, 1]),
        "peak_torque": float(np.max(np.abs(trace.torque))),
    }


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def run_figures(
    names: list[str] | None = None, out: Path = DEFAULT_OUT, progress: bool = True
) -> dict[str, Any]:
    """Draw the figures ``names`` (all by default) into ``out``; the metrics per figure.

    A skipped figure's entry is ``{"skipped": reason}``.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = list(FIGURES) if not names else names
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise ValueError(f"unknown figure(s) {unknown}; choose from {list(FIGURES)}")
    results: dict[str, Any] = {}
    bar = tqdm(names, desc="figures", unit="fig", disable=not progress)
    for name in bar:
        bar.set_postfix_str(name)
        start = time.perf_counter()
        try:
            results[name] = FIGURES[name].function(out)
        except SkipFigure as reason:
            tqdm.write(f"SKIPPED {name}: {reason}")
            results[name] = {"skipped": str(reason)}
        results[name]["wall_s"] = round(time.perf_counter() - start, 2)
    return results


def _summary_line(name: str, metrics: dict[str, Any]) -> str:
    if "skipped" in metrics:
        return f"{name:12s} SKIPPED ({metrics['skipped']})"
    parts = []
    for key, value in metrics.items():
        if isinstance(value, dict):
            bits = []
            for k in (
                "final",
                "overshoot_pct",
                "sse",
                "late_p2p",
                "success",
                "diverged",
                "caught",
                "catch_time_s",
                "elbow_turns",
                "runs",
                "max_abs_err_q1_last5s",
            ):
                if k in value and value[k] is not None:
                    v = value[k]
                    bits.append(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}")
            parts.append(f"{key}: " + " ".join(bits))
        elif key not in ("wall_s", "ours_every_0.1s"):
            parts.append(f"{key}={value:.3g}" if isinstance(value, float) else f"{key}={value}")
    return f"{name:12s} ({metrics.get('wall_s', 0):.1f} s) " + " | ".join(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--only",
        action="append",
        default=None,
        metavar="NAME",
        help="figure name(s) to draw, comma-separated or repeated (see --list)",
    )
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default docs/figures)")
    parser.add_argument("--metrics", type=Path, default=None, help="also write the numbers as JSON here")
    parser.add_argument("--list", action="store_true", help="list the figure names and exit")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.list:
        for fig in FIGURES.values():
            print(f"{fig.name:12s} {fig.title}")
        return 0
    names = [n.strip() for chunk in (args.only or []) for n in chunk.split(",") if n.strip()] or None
    start = time.perf_counter()
    try:
        results = run_figures(names, args.out, progress=not args.no_progress)
    except ValueError as error:
        parser.error(str(error))
    total = time.perf_counter() - start
    print()
    for name, metrics in results.items():
        print(_summary_line(name, metrics))
    skipped = [n for n, m in results.items() if "skipped" in m]
    print(
        f"\n{len(results) - len(skipped)} figure(s) written to {args.out}, {len(skipped)} skipped, "
        f"{total:.1f} s wall"
    )
    if args.metrics:
        args.metrics.parent.mkdir(parents=True, exist_ok=True)
        args.metrics.write_text(
            json.dumps({"wall_s": round(total, 1), "figures": results}, indent=1, default=float)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
