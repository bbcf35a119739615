"""Seed 000 — Stanley 1992: FPD / FPID on the pendulums and the DR-106 (Figs. 4.5-5.6)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes

from fuzzygym.controllers import EpisodeTrace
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

HPEND = "hpend-step"

# Table 4.1 (the FPD unit step, rows every 0.1 s): the readable (QE, QCEA) pairs.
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

DELAY_HORIZON = 25.0  # the thesis plots Figs. 4.11-4.12 over 25 s


def quantised_phase(
    trace: EpisodeTrace, joint: int = 0, emax: float = 60.0, ceamax: float = 90.0
) -> tuple[np.ndarray, np.ndarray]:
    """``(QE, QCEA)`` along a trace with the FPD's quantisation (CONTROLLERS.md §A)."""
    e = trace.error[:, joint]
    dt = float(trace.time[1] - trace.time[0])
    cea = np.zeros_like(e)
    cea[1:] = np.arctan2(np.diff(e), dt)
    qe = np.clip(6.0 * np.degrees(e) / emax, -6.0, 6.0)
    qcea = np.clip(6.0 * np.degrees(cea) / ceamax, -6.0, 6.0)
    return qe, qcea


def phase_axes(ax: Axes, title: str = "") -> None:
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


def _classical_vs_fuzzy(
    out: Path, name: str, task: str, classical: str, classical_label: str, fuzzy: str, fuzzy_label: str
) -> dict[str, Any]:
    """A classical baseline (drawn dashed) beside a fuzzy controller on one step task: Figs. 4.5
    and 4.16."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    classical_trace = simulate(classical, task)
    fuzzy_trace = simulate(fuzzy, task)
    plot_response(ax, classical_trace, classical_label, ls="--")
    plot_response(ax, fuzzy_trace, fuzzy_label)
    plot_reference(ax, fuzzy_trace)
    time_axes(ax, "position (rad)")
    finish(fig, ax, out, name)
    return {classical: step_metrics(classical_trace), fuzzy: step_metrics(fuzzy_trace)}


@figure("000-fig4.5", "Seed 000 Fig. 4.5: PD vs FPD unit step of the horizontal pendulum (15 in-oz)")
def fig_4_5(out: Path) -> dict[str, Any]:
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
def fig_4_8(out: Path) -> dict[str, Any]:
    trace = simulate("fpd", HPEND)
    qe, qcea = quantised_phase(trace)
    # The trace is sampled every 0.05 s; Table 4.1's rows are 0.1 s apart.
    every_tenth_s = np.column_stack([qe[::2], qcea[::2]])[: len(TABLE_4_1)]
    fig, axes = new_figure(width=5.5, height=5.0)
    ax = axes[0, 0]
    ax.plot(qe, qcea, ".-", ms=3, lw=0.8, label="this model (every 0.05 s sample)")
    ax.plot(*every_tenth_s.T, "o", mfc="none", ms=7, label="this model, every 0.1 s (first 9)")
    ax.plot(TABLE_4_1[:, 0], TABLE_4_1[:, 1], "x", color="C3", ms=7, label="thesis Table 4.1 (0.1 s rows)")
    phase_axes(ax)
    finish(fig, ax, out, "000-fig4.8")
    rows = len(every_tenth_s)
    distance = np.sqrt(np.mean(np.sum((every_tenth_s - TABLE_4_1[:rows]) ** 2, axis=1)))
    return {
        "peak_qcea": float(np.max(qcea)),
        "table_4_1_rms_diff": float(distance),
        "ours_every_0.1s": np.round(every_tenth_s, 2).tolist(),
    }


@figure("000-fig4.9", "Seed 000 Fig. 4.9: FPD with Tmax = 2.5 / 15 / 80 in-oz: responses and phase portraits")
def fig_4_9(out: Path) -> dict[str, Any]:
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
    finish(fig, axes, out, "000-fig4.9")
    return result


@figure("000-fig4.10", "Seed 000 Fig. 4.10: PD and FPD (tuned for J = 1) as the end-point mass grows")
def fig_4_10(out: Path) -> dict[str, Any]:
    fig, axes = new_figure(1, 3, width=12.0, height=3.8)
    result: dict[str, Any] = {}
    for col, inertia in enumerate((1.0, 6.58, 12.58)):
        ax = axes[0, col]
        # The controllers keep their J = 1 tuning; only the plant changes.
        plant = {"J": inertia}
        pd = simulate("pd", HPEND, plant=plant)
        fpd = simulate("fpd", HPEND, plant=plant)
        plot_response(ax, pd, "PD", ls="--")
        plot_response(ax, fpd, "FPD")
        plot_reference(ax, fpd)
        result[f"J={inertia:g}/pd"] = step_metrics(pd)
        result[f"J={inertia:g}/fpd"] = step_metrics(fpd)
        time_axes(ax, "position (rad)", f"I = J = {inertia:g}" + (" (nominal)" if inertia == 1.0 else ""))
    finish(fig, axes, out, "000-fig4.10")
    return result


DELAY_WORDS = (
    "Without time delays",
    "One step behind",
    "Two steps behind",
    "Three steps behind",
    "Four steps behind",
    "Five steps behind",
)

THESIS_AXES = (-2.2, 4.2)  # the position axes of Figs. 4.11-4.12


def _delay_figure(out: Path, name: str, delays: tuple[int, ...]) -> dict[str, Any]:
    fig, axes = new_figure(len(delays), 1, width=7.0, height=2.6 * len(delays))
    result: dict[str, Any] = {}
    low, high = THESIS_AXES
    for row, delay in enumerate(delays):
        ax = axes[row, 0]
        env = {"horizon": DELAY_HORIZON}
        pd = simulate("pd", HPEND, env=env, delay=delay)
        fpd = simulate("fpd", HPEND, env=env, delay=delay)
        plot_response(ax, pd, "PD", ls="--")
        plot_response(ax, fpd, "FPD")
        plot_reference(ax, fpd)
        result[f"delay={delay}/pd"] = step_metrics(pd)
        result[f"delay={delay}/fpd"] = step_metrics(fpd)
        time_axes(ax, "position (rad)", f"{DELAY_WORDS[delay]} ({delay} x 0.05 s)")
        ax.set_ylim(low, high)
        # Keep the thesis's axes for comparison, and say in words what runs off them.
        for label, trace in (("PD", pd), ("FPD", fpd)):
            lowest, highest = trace.state[:, 0].min(), trace.state[:, 0].max()
            if highest > high or lowest < low:
                ax.text(
                    0.01,
                    0.96,
                    f"{label} leaves the thesis's axes: it swings {lowest:.1f} .. {highest:.1f} rad",
                    transform=ax.transAxes,
                    fontsize=7,
                    color="C3",
                    va="top",
                    bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85},
                )
    finish(fig, axes, out, name)
    return result


@figure("000-fig4.11", "Seed 000 Fig. 4.11: PD and FPD with input delays of 0, 1, 2 control periods")
def fig_4_11(out: Path) -> dict[str, Any]:
    return _delay_figure(out, "000-fig4.11", (0, 1, 2))


@figure("000-fig4.12", "Seed 000 Fig. 4.12: PD and FPD with input delays of 3, 4, 5 control periods")
def fig_4_12(out: Path) -> dict[str, Any]:
    return _delay_figure(out, "000-fig4.12", (3, 4, 5))


@figure("000-fig4.13", "Seed 000 Fig. 4.13: FPD on the vertical pendulum, coarse grid vs capture method")
def fig_4_13(out: Path) -> dict[str, Any]:
    fig, axes = new_figure()
    ax = axes[0, 0]
    coarse = simulate("fpd", "vpend-step")
    capture = simulate("fpd-capture", "vpend-step")
    plot_response(ax, coarse, "COARSE (fpd, Emax 60 deg)")
    plot_response(ax, capture, "capture (fpd-capture: 60 -> 30 -> 15 deg)", ls="--")
    plot_reference(ax, coarse)
    time_axes(ax, "position (rad)")
    ax.axhline(0.425, color="C3", lw=0.6, ls="-.", label="thesis: coarse settles at ~0.425")
    finish(fig, ax, out, "000-fig4.13")
    return {"coarse": step_metrics(coarse), "capture": step_metrics(capture)}


@figure("000-fig4.16", "Seed 000 Fig. 4.16: PID vs FPID unit step of the vertical pendulum")
def fig_4_16(out: Path) -> dict[str, Any]:
    return _classical_vs_fuzzy(
        out, "000-fig4.16", "vpend-step", "pid", "PID (natural control)", "fpid", "FPID (FPD + integral)"
    )


def _dr106_figure(out: Path, name: str, joint: int) -> dict[str, Any]:
    fig, axes = new_figure()
    ax = axes[0, 0]
    pid = simulate("pid", "dr106-step")
    fpid = simulate("fpid", "dr106-step")
    plot_response(ax, pid, "PID on robot (natural control)", joint=joint, ls="--")
    plot_response(ax, fpid, "FPID on robot", joint=joint)
    plot_reference(ax, fpid, joint)
    time_axes(ax, f"link {joint + 1} position (rad)")
    finish(fig, ax, out, name)
    return {"pid": step_metrics(pid, joint), "fpid": step_metrics(fpid, joint)}


@figure("000-fig5.4", "Seed 000 Fig. 5.4: DR-106 link 1 step, PID vs FPID")
def fig_5_4(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.4", 0)


@figure("000-fig5.5", "Seed 000 Fig. 5.5: DR-106 link 2 step, PID vs FPID")
def fig_5_5(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.5", 1)


@figure("000-fig5.6", "Seed 000 Fig. 5.6: DR-106 link 3 negative step, PID vs FPID")
def fig_5_6(out: Path) -> dict[str, Any]:
    return _dr106_figure(out, "000-fig5.6", 2)
