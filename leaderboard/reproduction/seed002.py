"""Seed 002 — Ma: Pendubot fuzzy swing-up, balancing, Takagi-Sugeno tracking."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from fuzzygym.envs.angles import wrap_angle
from fuzzygym.evaluation import metrics
from fuzzygym.leaderboard.reproduction.common import (
    Episode,
    figure,
    finish,
    new_figure,
    simulate,
    time_axes,
)

AMPLIFIER_LIMIT = 9.95  # V, the Pendubot's torque limit


def _wrapped_angle(angle: np.ndarray, centre: float) -> np.ndarray:
    """``angle`` taken modulo 2 pi into ``[centre - pi, centre + pi)``, NaN at the jumps (so a
    turning link draws as a sawtooth without vertical lines)."""
    wrapped = wrap_angle(angle, centre)
    jumps = np.abs(np.diff(wrapped)) > np.pi
    wrapped[1:][jumps] = np.nan
    return wrapped


def _pendubot_panels(traces: dict[str, Episode], title_q1: str) -> tuple[Figure, np.ndarray]:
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


def _swing_summary(episode: Episode) -> dict[str, Any]:
    """Whether and when a swing-up was caught, and how close to the top it ended."""
    error = metrics.wrapped_error(episode, episode.task)
    # §7.2's catch window (the controller also asks |tau_bal| < 6 V, which is not read here).
    inside = (np.abs(error[:, 0]) < 0.1) & (np.abs(error[:, 1]) < 0.2)
    catch_time = episode.controller_state["catch_time"]
    final_error = metrics.steady_state_error(episode, episode.task)
    return {
        "success": bool(episode.success),
        "diverged": bool(episode.diverged),
        "caught": catch_time is not None,
        "catch_time_s": catch_time,
        "first_in_catch_window_s": float(episode.time[np.argmax(inside)]) if inside.any() else None,
        "elbow_turns": float((episode.state[-1, 1] - episode.state[0, 1]) / (2 * np.pi)),
        "final_abs_err_q1": float(final_error[0]),
        "final_abs_err_q2": float(final_error[1]),
        "peak_torque": float(metrics.peak_torque(episode).max()),
    }


@figure("002-swingup", "Seed 002 Figs. 8.18-8.20: fuzzy swing-up + catch + balance with the printed values")
def fig_swingup(out: Path) -> dict[str, Any]:
    task = "pendubot-swingup"
    traces = {
        "pendubot-fuzzy (paper set)": simulate("pendubot-fuzzy", task),
        "energy-lqr (classical baseline)": simulate("energy-lqr", task),
    }
    fig, axes = _pendubot_panels(traces, "q1 (goal pi/2), q2 (goal 0), both modulo 2 pi")
    axes[2, 0].axhline(AMPLIFIER_LIMIT, color="0.6", lw=0.6)
    axes[2, 0].axhline(-AMPLIFIER_LIMIT, color="0.6", lw=0.6)
    result: dict[str, Any] = {label: _swing_summary(trace) for label, trace in traces.items()}
    for row, (label, summary) in enumerate(result.items()):
        if summary["caught"]:
            for ax in axes[:, 0]:
                ax.axvline(summary["catch_time_s"], color=f"C{row}", lw=0.6, ls="--")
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
    finish(fig, axes, out, "002-swingup")
    # The printed ranges: lambda 0.55-0.9 (not printed exactly), G "about 31-36", with the
    # 9.95 V amplifier limit and without it (limit raised to 1000 V).
    sweep: dict[str, Any] = {"runs": 0, "caught": 0, "success": 0, "caught_settings": []}
    for limit in (AMPLIFIER_LIMIT, 1000.0):
        for lam in (0.55, 0.6, 0.7, 0.8, 0.9):
            for gain in (31.0, 32.0, 33.0, 34.0, 35.0, 36.0):
                episode = simulate(
                    "pendubot-fuzzy", task, ctrl={"lam": lam, "G": gain}, env={"torque_limit": (limit,)}
                )
                summary = _swing_summary(episode)
                sweep["runs"] += 1
                sweep["caught"] += summary["caught"]
                sweep["success"] += summary["success"]
                if summary["caught"]:
                    sweep["caught_settings"].append({"lam": lam, "G": gain, "limit": limit})
    result["printed_range_sweep"] = sweep
    return result


@figure("002-balance", "Seed 002 ch. 5: fuzzy PD-like balancing near the top (lambda 0.75)")
def fig_balance(out: Path) -> dict[str, Any]:
    task = "pendubot-balance"
    traces = {
        "pendubot-fuzzy (balancing law)": simulate("pendubot-fuzzy", task),
        "LQR (Q = I, R = 1)": simulate("lqr", task),
    }
    fig, axes = _pendubot_panels(traces, "q1 (goal pi/2); start drawn with seed 0")
    result: dict[str, Any] = {}
    for label, trace in traces.items():
        error = metrics.wrapped_error(trace, trace.task)
        last_half = slice(int(0.5 * len(trace.time)), None)
        result[label] = {
            "success": bool(trace.success),
            "diverged": bool(trace.diverged),
            "start": trace.state[0].round(4).tolist(),
            "max_abs_err_q1_last5s": float(np.max(np.abs(error[last_half, 0]))),
            "max_abs_err_q2_last5s": float(np.max(np.abs(error[last_half, 1]))),
            "peak_torque": float(metrics.peak_torque(trace).max()),
        }
    finish(fig, axes, out, "002-balance")
    # The task's whole start spread (+-0.05 rad, +-0.1 rad/s): 20 seeded starts.
    result["pendubot-fuzzy, 20 seeded starts: successes"] = sum(
        simulate("pendubot-fuzzy", task, seed=seed).success for seed in range(20)
    )
    return result


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


@figure("002-track", "Seed 002 ch. 6: Takagi-Sugeno tracking of q1 = pi/2 + 0.3 sin(pi t)")
def fig_track(out: Path) -> dict[str, Any]:
    trace = simulate("pendubot-ts", "pendubot-track")
    fig, axes = _pendubot_panels({"pendubot-ts": trace}, "q1 vs its reference")
    finish(fig, axes, out, "002-track")
    error = trace.error
    last_half = slice(int(0.5 * len(trace.time)), None)
    return {
        "success": bool(trace.success),
        "diverged": bool(trace.diverged),
        "rms_err_q1_last5s": rms(error[last_half, 0]),
        "max_abs_err_q1_last5s": float(np.max(np.abs(error[last_half, 0]))),
        "rms_err_q2_last5s": rms(error[last_half, 1]),
        "peak_torque": float(metrics.peak_torque(trace).max()),
    }
