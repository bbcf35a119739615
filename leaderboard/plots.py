"""Leaderboard figures (matplotlib, Agg backend); every function saves a PNG and returns its path.

* :func:`step_responses` - joint positions of several labelled episodes on one task, with the
  reference, one panel per joint;
* :func:`torque_traces` - the applied torques of those episodes, one panel per actuated joint;
* :func:`phase_portrait` - the trajectory of an ``fpd`` episode in the (QE, QCEA) plane over the
  rule grid, as seed 000 Fig. 4.8 (QE, QCEA recomputed from the trace's error with the
  controller's ``Emax`` / ``CEAmax`` and the task's control period);
* :func:`control_surface` - QI(QE, QCEA) of the 49-rule Fuzzy-PD over [-6, 6]^2, as seed 000
  Fig. 4.6 (filled contour or 3-D surface);
* :func:`robustness_bars` - grouped bars of the leaderboard rows' robustness per category;
* :func:`pareto_plot` - a robust study's trials, nominal headline against robustness, with its
  front and the board's rows marked (:class:`~leaderboard.pareto.ParetoData`);
* :func:`budget_plot` - each approach's best-so-far nominal headline and validation robustness
  against the control periods it simulated (:class:`~leaderboard.budget.BudgetData`).
"""

from __future__ import annotations

import itertools
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

if os.environ.get("MPLBACKEND", "").lower() != "agg":
    matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.leaderboard.pareto import study_front

if TYPE_CHECKING:
    from fuzzygym.leaderboard.budget import BudgetData
    from fuzzygym.leaderboard.pareto import ParetoData
    from fuzzygym.leaderboard.tradeoff import TradeoffPoint

QMAX = 6.0
RULE_CENTRES = (-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0)

Labelled = Sequence[tuple[str, EpisodeTrace]]


def _task(task: TaskSpec | str | None) -> TaskSpec | None:
    return get_task(task) if isinstance(task, str) else task


def _save(fig, path: str | Path, dpi: int = 100) -> str:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, format="png")
    plt.close(fig)
    return str(path)


def _panels(n: int, title: str | None, height: float = 2.4):
    fig, axes = plt.subplots(n, 1, figsize=(7.0, 0.6 + height * n), sharex=True, squeeze=False)
    if title:
        fig.suptitle(title)
    return fig, axes[:, 0]


def step_responses(
    traces: Labelled,
    path: str | Path,
    task: TaskSpec | str | None = None,
    title: str | None = None,
    degrees: bool = True,
) -> str:
    """Joint position against time of each ``(label, trace)``, one panel per joint, with the
    reference of the first trace dashed. Angles in degrees unless ``degrees=False``."""
    if not traces:
        raise ValueError("step_responses needs at least one (label, trace)")
    spec = _task(task)
    n_dof = traces[0][1].reference.shape[1]
    scale = 180.0 / math.pi if degrees else 1.0
    unit = "deg" if degrees else "rad"
    fig, axes = _panels(n_dof, title or (f"Step responses - {spec.name}" if spec else "Step responses"))
    for j, ax in enumerate(axes):
        for label, trace in traces:
            ax.plot(trace.time, trace.state[:, j] * scale, label=label, lw=1.3)
        first = traces[0][1]
        ax.plot(first.time, first.reference[:, j] * scale, "k--", lw=1.0, label="reference")
        ax.set_ylabel(f"joint {j + 1} ({unit})")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    return _save(fig, path)


def torque_traces(
    traces: Labelled,
    path: str | Path,
    task: TaskSpec | str | None = None,
    title: str | None = None,
) -> str:
    """Applied torque (held over each control period, drawn as steps) of each ``(label, trace)``,
    one panel per actuated joint, with the task's torque limit dotted when ``task`` is given."""
    if not traces:
        raise ValueError("torque_traces needs at least one (label, trace)")
    spec = _task(task)
    n_act = traces[0][1].torque.shape[1] if traces[0][1].torque.ndim == 2 else 1
    unit = f" ({spec.plant_model.torque_unit})" if spec is not None else ""
    fig, axes = _panels(n_act, title or (f"Torques - {spec.name}" if spec else "Torques"))
    for j, ax in enumerate(axes):
        for label, trace in traces:
            torque = trace.torque.reshape(len(trace.torque), -1)
            if len(torque):
                ax.step(trace.time[: len(torque)], torque[:, j], where="post", label=label, lw=1.1)
        if spec is not None and j < len(spec.torque_limit):
            for sign in (-1.0, 1.0):
                ax.axhline(sign * spec.torque_limit[j], color="grey", ls=":", lw=0.8)
        ax.set_ylabel(f"torque {j + 1}{unit}")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    return _save(fig, path)


def quantised_inputs(
    error: np.ndarray, emax_deg: float | np.ndarray, ceamax_deg: float | np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """``(QE, QCEA)`` of an error history ``(T+1,)`` or ``(T+1, n)`` rad, as the FPD computes
    them: ``QE = clip(6 deg(e) / Emax)``, ``QCEA = clip(6 deg(atan2(e_k - e_{k-1}, dt)) /
    CEAmax)`` with ``CEA = 0`` on the first sample."""
    error = np.asarray(error, dtype=np.float64)
    qe = np.clip(QMAX * np.degrees(error) / emax_deg, -QMAX, QMAX)
    cea = np.zeros_like(error)
    cea[1:] = np.arctan2(np.diff(error, axis=0), dt)
    qcea = np.clip(QMAX * np.degrees(cea) / ceamax_deg, -QMAX, QMAX)
    return qe, qcea


def phase_portrait(
    trace: EpisodeTrace,
    controller: Any,
    path: str | Path,
    task: TaskSpec | str | None = None,
    joints: Sequence[int] | None = None,
    title: str | None = None,
) -> str:
    """The (QE, QCEA) trajectory of an ``fpd`` episode over the 7 x 7 rule grid (seed 000
    Fig. 4.8), one panel per joint. ``controller`` supplies ``emax`` and ``ceamax`` (deg, per
    joint; a :class:`~controllers.fpd.FuzzyPD` or anything with those attributes) and, unless
    ``task`` is given, the control period (``controller.task``)."""
    spec = _task(task) or getattr(controller, "task", None)
    if spec is None:
        raise ValueError("phase_portrait needs the task (for its control period)")
    emax = np.atleast_1d(np.asarray(controller.emax, dtype=np.float64))
    ceamax = np.atleast_1d(np.asarray(controller.ceamax, dtype=np.float64))
    error = trace.error
    joints = list(range(error.shape[1])) if joints is None else list(joints)
    fig, axes = plt.subplots(1, len(joints), figsize=(4.6 * len(joints), 4.6), squeeze=False)
    fig.suptitle(title or f"Phase portrait QE vs QCEA - {spec.name}")
    for ax, j in zip(axes[0], joints):
        qe, qcea = quantised_inputs(
            error[:, j], emax[min(j, len(emax) - 1)], ceamax[min(j, len(ceamax) - 1)], spec.control_period
        )
        for c in RULE_CENTRES:
            ax.axvline(c, color="grey", lw=0.5, alpha=0.5)
            ax.axhline(c, color="grey", lw=0.5, alpha=0.5)
        ax.plot(qe, qcea, "-", color="tab:blue", lw=1.0)
        ax.plot(qe, qcea, ".", color="tab:blue", ms=2.5)
        ax.plot(qe[0], qcea[0], "o", color="tab:green", label="start")
        ax.plot(qe[-1], qcea[-1], "s", color="tab:red", label="end")
        ax.set_xlim(-6.5, 6.5)
        ax.set_ylim(-6.5, 6.5)
        ax.set_aspect("equal")
        ax.set_xticks(RULE_CENTRES)
        ax.set_yticks(RULE_CENTRES)
        ax.set_xlabel("QE")
        ax.set_ylabel("QCEA")
        ax.set_title(f"joint {j + 1}")
        ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    return _save(fig, path)


def control_surface(
    rules: Any,
    path: str | Path,
    kind: str = "contour",
    n: int = 121,
    title: str | None = None,
) -> str:
    """QI(QE, QCEA) over [-6, 6]^2 (seed 000 Fig. 4.6). ``rules`` is a rule base with
    ``batch(QE, QCEA)`` (a :class:`~controllers.fuzzy.GridRuleBase`) or a controller with
    ``.rules``; ``kind`` is ``"contour"`` (filled contour) or ``"surface"`` (3-D)."""
    rules = getattr(rules, "rules", rules)
    grid = np.linspace(-QMAX, QMAX, n)
    qe, qcea = np.meshgrid(grid, grid, indexing="xy")
    qi = rules.batch(qe, qcea)
    title = title or "Control surface QI(QE, QCEA)"
    if kind == "surface":
        fig = plt.figure(figsize=(6.4, 5.2))
        ax = fig.add_subplot(111, projection="3d")
        ax.plot_surface(qe, qcea, qi, cmap="viridis", linewidth=0, antialiased=True)
        ax.set_zlabel("QI")
        ax.view_init(elev=28, azim=-135)
    elif kind == "contour":
        fig, ax = plt.subplots(figsize=(6.0, 5.0))
        lo, hi = float(np.nanmin(qi)), float(np.nanmax(qi))
        pad = 1e-6 * max(1.0, hi - lo)
        levels = np.linspace(lo - pad, hi + pad, 25) if hi > lo else np.array([lo - 1.0, lo + 1.0])
        filled = ax.contourf(qe, qcea, qi, levels=levels, cmap="viridis")
        ax.contour(qe, qcea, qi, levels=[0.0], colors="white", linewidths=0.8)
        fig.colorbar(filled, ax=ax, label="QI")
        ax.set_aspect("equal")
        ax.set_xticks(RULE_CENTRES)
        ax.set_yticks(RULE_CENTRES)
    else:
        raise ValueError(f"kind must be 'contour' or 'surface', not {kind!r}")
    ax.set_xlabel("QE")
    ax.set_ylabel("QCEA")
    ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def row_label(row: Mapping[str, Any]) -> str:
    return f"{row.get('controller', '?')} ({row.get('params', '?')})"


def robustness_bars(
    rows: Sequence[Mapping[str, Any]],
    path: str | Path,
    title: str | None = None,
) -> str:
    """Grouped bars: one group per robustness category, one bar per row (``controller
    (params)``, with the task when the rows span several), height the row's score in [0, 1]."""
    rows = [r for r in rows if r.get("robustness_by_category")]
    categories: list[str] = []
    for row in rows:
        for cat in row["robustness_by_category"]:
            if cat not in categories:
                categories.append(cat)
    several_tasks = len({r.get("task") for r in rows}) > 1
    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * max(1, len(categories)) + 3.0), 4.2))
    if not rows:
        ax.text(0.5, 0.5, "no robustness results", ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
    else:
        x = np.arange(len(categories))
        width = 0.8 / len(rows)
        for i, row in enumerate(rows):
            values = [row["robustness_by_category"].get(cat, np.nan) for cat in categories]
            values = [np.nan if v is None else float(v) for v in values]
            label = row_label(row) + (f" - {row.get('task')}" if several_tasks else "")
            ax.bar(x - 0.4 + width * (i + 0.5), values, width, label=label)
        ax.set_xticks(x)
        ax.set_xticklabels(categories, rotation=20, ha="right")
        ax.set_ylim(0.0, 1.05)
        ax.set_ylabel("robustness (fraction)")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(loc="best", fontsize=7)
    ax.set_title(title or "Robustness per category")
    fig.tight_layout()
    return _save(fig, path)


# The marked rows of a Pareto plot: a marker per kind; paper and tuned in their study's colour.
MARK_STYLES: dict[str, dict[str, Any]] = {
    "paper": {"marker": "*", "s": 230, "edgecolors": "black", "linewidths": 0.8},
    "tuned": {"marker": "D", "s": 90, "edgecolors": "black", "linewidths": 1.2},
    "classical": {"marker": "s", "s": 80, "edgecolors": "black", "linewidths": 0.8},
    "learned": {"marker": "^", "s": 100, "edgecolors": "black", "linewidths": 0.8},
}
STUDY_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink")
OTHER_COLOURS = ("dimgrey", "tab:red", "tab:olive", "tab:cyan", "black", "tab:gray")


def pareto_plot(data: ParetoData, path: str | Path, title: str | None = None) -> str:
    """The trials of ``data``'s studies (finished ones with both numbers; failed and pruned
    trials are left out), nominal headline (x) against robustness on the study's worlds (y), one
    colour per studied controller, each study's non-dominated front a step line; the marked rows
    (paper, tuned, classical, learned: a marker each) at their headline and robustness on the
    study's worlds, with a hollow twin at their robustness on the unseen worlds. The axes are
    named by metric; x is logarithmic where the headlines span more than two decades. A row
    without a finite headline is named in the legend, not drawn."""

    fig, ax = plt.subplots(figsize=(9.0, 5.6))
    colours = {s.controller: STUDY_COLOURS[i % len(STUDY_COLOURS)] for i, s in enumerate(data.studies)}
    xs: list[float] = []
    for study in data.studies:
        points = study.plotted()
        colour = colours[study.controller]
        left_out = len(study.trials) - len(points)
        label = f"{study.controller}: {len(points)} trials" + (
            f"\n({left_out} pruned, failed or without a {data.metric}: left out)" if left_out else ""
        )
        ax.scatter(
            [t.headline for t in points],
            [t.robustness for t in points],
            s=14,
            alpha=0.45,
            color=colour,
            label=label,
        )
        xs += [t.headline for t in points]
        edge = study_front(data, study)
        if edge:
            fx, fy = zip(*edge)
            ax.step(
                fx,
                fy,
                where="post",
                color=colour,
                lw=1.4,
                marker="o",
                ms=6,
                mfc="none",
                mec=colour,
                label=f"{study.controller}: non-dominated front ({len(edge)})",
            )
    others = itertools.cycle(OTHER_COLOURS)
    twins = False
    for mark in data.marks:
        style = dict(MARK_STYLES.get(mark.kind, MARK_STYLES["classical"]))
        studied = colours.get(mark.controller) if mark.kind in ("paper", "tuned") else None
        shade: str = studied or next(others)
        label = f"{mark.kind}: {mark.label}"
        if not math.isfinite(mark.headline):
            ax.scatter([], [], color=shade, label=f"{label}\n(no nominal {data.metric}: not drawn)", **style)
            continue
        mark_y = mark.robustness if math.isfinite(mark.robustness) else 0.0
        ax.scatter([mark.headline], [mark_y], color=shade, label=label, zorder=5, **style)
        xs.append(mark.headline)
        if math.isfinite(mark.unseen):
            twins = True
            ax.plot([mark.headline] * 2, [mark_y, mark.unseen], color=shade, lw=0.8, ls=":", zorder=4)
            hollow = {**style, "s": style["s"] * 0.6, "linewidths": 1.3}
            hollow.pop("edgecolors", None)
            ax.scatter(
                [mark.headline], [mark.unseen], facecolors="none", edgecolors=shade, zorder=5, **hollow
            )
    if twins:
        ax.scatter(
            [],
            [],
            facecolors="none",
            edgecolors="black",
            marker="o",
            s=50,
            label=f"hollow: the row on {data.unseen_worlds} unseen worlds",
        )
    positive = [x for x in xs if math.isfinite(x) and x > 0]
    x_label = data.x_label
    if positive and min(positive) > 0 and max(positive) / min(positive) > 100:
        ax.set_xscale("log")
        x_label += " (log scale)"
    ax.set_xlabel(x_label)
    ax.set_ylabel(data.y_label)
    ax.set_ylim(-0.04, 1.04)
    ax.grid(True, alpha=0.3)
    ax.set_title(title or f"{data.task}: nominal {data.metric} vs robustness")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=7.5, frameon=False)
    fig.tight_layout()
    return _save(fig, path)


def budget_plot(data: BudgetData, path: str | Path, title: str | None = None) -> str:
    """Two panels over the control periods an approach simulated (log scale): its incumbent's
    nominal headline (top, log scale where the values span more than a decade) and its
    robustness on the validation worlds (bottom), a step line per approach (solid: a robust
    study, dashed: a training), its incumbents marked and, where known, its shipped row's whole
    cost a vertical tick; the paper sets' validation robustness as dotted horizontal lines."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9.0, 6.4), sharex=True)
    colours = itertools.cycle(STUDY_COLOURS + OTHER_COLOURS)
    headlines: list[float] = []
    for curve in data.curves:
        if not curve.points:
            continue
        colour = next(colours)
        style = "-" if curve.kind == "tuned" else "--"
        xs = [max(p.periods, 1) for p in curve.points]
        right = max([*xs, curve.total or 0])
        for ax, ys in (
            (top, [p.headline for p in curve.points]),
            (bottom, [p.robustness for p in curve.points]),
        ):
            ax.step([*xs, right], [*ys, ys[-1]], where="post", color=colour, ls=style, lw=1.4)
            ax.plot(xs, ys, ls="none", marker="o", ms=3.5, color=colour)
        if curve.total:
            bottom.plot([curve.total], [curve.points[-1].robustness], marker="|", ms=14, color=colour)
        bottom.plot([], [], color=colour, ls=style, marker="o", ms=3.5, label=curve.label)
        headlines += [p.headline for p in curve.points if math.isfinite(p.headline) and p.headline > 0]
    for k, (controller, point) in enumerate(sorted(data.paper.items())):
        shade = OTHER_COLOURS[k % len(OTHER_COLOURS)]
        bottom.axhline(
            point.robustness,
            color=shade,
            ls=":",
            lw=1.2,
            label=f"{controller} (paper): {point.robustness:.2f}",
        )
    if headlines and max(headlines) / min(headlines) > 10:
        top.set_yscale("log")
    top.set_ylabel(f"best-so-far nominal {data.metric}\n(lower is better)")
    bottom.set_ylabel(f"best-so-far robustness\non {data.validation}")
    bottom.set_ylim(-0.04, 1.04)
    bottom.set_xscale("log")
    bottom.set_xlabel("simulated control periods (every episode of every world; log scale)")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3, which="both")
    top.set_title(title or f"{data.task}: what each approach reached for the periods it simulated")
    bottom.legend(loc="center left", bbox_to_anchor=(1.01, 1.0), fontsize=7.5, frameon=False)
    fig.tight_layout()
    return _save(fig, path)


def tradeoff_plot(points: Sequence[TradeoffPoint], path: str | Path, title: str | None = None) -> str:
    """RealAIGym's two C.1 boards on one plane: v2 score (x) against robustness_v2 (y), higher
    is better on both. Published entries grey squares (labelled), the board's rows coloured
    dots, a study's front crosses (the front on the studies' own draws, re-scored on the board's)
    and its sets' validation robustness, where run, hollow circles above or below them."""
    fig, ax = plt.subplots(figsize=(8.0, 5.6))
    front = sorted((p for p in points if p.kind == "front"), key=lambda p: p.v2)
    if front:
        ax.plot(
            [p.v2 for p in front],
            [p.robustness for p in front],
            color=STUDY_COLOURS[0],
            marker="x",
            ls="none",
            ms=6,
            label="the trade-off studies' front, re-scored on the board's draws (seed 0)",
        )
        checked = [(p.v2, p.validation) for p in front if p.validation is not None]
        if checked:
            ax.plot(
                [v2 for v2, _ in checked],
                [validation for _, validation in checked],
                ls="none",
                marker="o",
                mfc="none",
                color=STUDY_COLOURS[0],
                ms=6,
                label="the same sets on seed 1's draws (validation)",
            )
    for p in points:
        if p.kind == "published":
            ax.plot(p.v2, p.robustness, marker="s", color="0.45", ms=6, ls="none")
            ax.annotate(
                p.label, (p.v2, p.robustness), xytext=(4, 3), textcoords="offset points", fontsize=7.5
            )
    ax.plot([], [], marker="s", color="0.45", ls="none", label="published entries")
    colours = itertools.cycle(("tab:red", "tab:green", "tab:orange", "tab:purple", "tab:cyan", "black"))
    for p in points:
        if p.kind == "ours":
            colour = next(colours)
            ax.plot(p.v2, p.robustness, marker="o", color=colour, ms=7, ls="none", label=p.label)
    ax.set_xlabel("v2 score (RealAIGym simulation board v2; higher is better)")
    ax.set_ylabel("robustness_v2 score (higher is better)")
    ax.set_xlim(-0.02, 0.75)
    ax.set_ylim(-0.02, 1.02)
    ax.grid(True, alpha=0.3)
    ax.set_title(title or "fast (v2) against robust (robustness_v2)")
    ax.legend(loc="lower left", fontsize=7.5, frameon=False)
    fig.tight_layout()
    return _save(fig, path)


__all__ = [
    "budget_plot",
    "control_surface",
    "pareto_plot",
    "phase_portrait",
    "quantised_inputs",
    "robustness_bars",
    "step_responses",
    "torque_traces",
    "tradeoff_plot",
]
