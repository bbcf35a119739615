"""What each approach reached for what it spent: the best-so-far nominal headline and validation
robustness of a robust fuzzy study and of a learned training against simulated control periods,
on one axis (BENCHMARK.md, "A fair contest").

An approach's *incumbent* after ``p`` periods is what it would ship if stopped there:

* a robust study (``tuned/<task>/<controller>.yaml`` and its trials table, each trial's
  ``periods`` and ``param:`` columns): of its trials so far, the cheapest complete one that meets
  the study's constraints (its saved set, as the tuner picks it), at the periods of the trials so
  far (after those of a staged set's earlier stages);
* a training (``validation.yaml`` beside its model): of its checkpoints so far, the one
  :func:`fuzzygym.baselines.validation.choose` picks, at the training's periods when it was saved.

Every incumbent is scored by :func:`fuzzygym.baselines.validation.score`: its mean headline on
the board's nominal seeds and its share of successes per category on the validation worlds (the
choice's :data:`~fuzzygym.evaluation.robustness.VALIDATION_WORLDS` worlds of seed
:data:`~fuzzygym.evaluation.robustness.VALIDATION_SEED`, at the task's robust plan's world ends)
— the same worlds for both, which neither a study nor a training saw. A training's checkpoints
were scored so as it ran; a study's incumbents are scored here. :func:`periods_to_reach` reads
off the periods at which an approach's incumbent first reaches a robustness (the paper set's).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard.pareto import find_studies
from fuzzygym.leaderboard.protocol import LEARNED_LABELS, headline_metric, is_learned
from fuzzygym.tuners.report import PARAM_PREFIX


@dataclass(frozen=True)
class Point:
    """An incumbent: after ``periods`` control periods, its nominal ``headline`` and its
    ``robustness`` on the validation worlds."""

    periods: int
    headline: float
    robustness: float


@dataclass(frozen=True)
class Curve:
    """One approach's incumbents in order of periods; ``total`` what its shipped row cost in
    all (a set: both its studies and its choice; a policy: its training and validations)."""

    label: str
    kind: str  # "tuned" (a robust study) or "learned"
    points: tuple[Point, ...]
    total: int | None = None


@dataclass(frozen=True)
class BudgetData:
    """One task's curves, and the paper sets' validation scores (the robustness to reach)."""

    task: str
    metric: str
    higher_is_better: bool
    validation: str  # what the validation worlds are, in words
    curves: tuple[Curve, ...]
    paper: dict[str, Point] = field(default_factory=dict)  # per fuzzy controller
    figure: str | None = None


def incumbents(trials: Sequence[dict[str, str]], constraints: Sequence[Any]) -> list[tuple[int, int]]:
    """``(periods so far, trial index)`` each time a study's saved set would change: the cheapest
    complete trial (``value_0``) meeting every constraint (:class:`~fuzzygym.tuners.objective.Constraint`)
    among the trials so far, which count their ``periods``."""
    spent, best, best_value, changes = 0, None, math.inf, []
    for k, row in enumerate(trials):
        spent += int(float(row["periods"])) if row.get("periods") else 0
        if row["state"] != "COMPLETE" or not row.get("value_0"):
            continue
        metrics = {
            name.removeprefix("metric:"): float(value)
            for name, value in row.items()
            if name.startswith("metric:") and value not in ("", None)
        }
        if any(c.violation(metrics) > 0 for c in constraints):
            continue
        value = float(row["value_0"])
        if value < best_value:
            best, best_value = k, value
            changes.append((spent, best))
    return changes


def read_trials(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def study_curve(study: Any, worlds: Sequence[Any]) -> Curve | None:
    """The incumbents of a robust study (a :class:`~fuzzygym.leaderboard.pareto.Study`: the
    shipped set and its trials table), ``None`` where the table lacks each trial's periods or
    parameters (written before they were recorded)."""
    from fuzzygym.baselines import validation

    trials = read_trials(study.trials_csv)
    if not trials or "periods" not in trials[0] or not any(k.startswith(PARAM_PREFIX) for k in trials[0]):
        return None
    task = get_task(study.task)
    provenance = yaml.safe_load(study.tuned.read_text()) or {}
    base = dict(provenance.get("params") or {})
    before = _earlier_stages(provenance)
    points = []
    for spent, k in incumbents(trials, study.config.parsed_constraints()):
        found = validation.score(study.controller, task, {**base, **_params(trials[k])}, worlds)
        points.append(Point(before + spent, found.headline, found.robustness))
    cost = provenance.get("making_cost") or {}
    total = cost.get("simulated_periods") if isinstance(cost, dict) else None
    label = f"{study.controller}: robust study ({study.aggregate})"
    return Curve(label, "tuned", tuple(points), int(total) if total else None)


def _earlier_stages(provenance: dict[str, Any]) -> int:
    """The periods a staged set spent before the study behind it began: the earlier stages'
    studies and choices (``making_cost``; ``scripts/robust_retune.py`` runs a stage as two
    studies, the mean and the CVaR one, then a choice: the swing-up's pump before its catch)."""
    cost = provenance.get("making_cost") or {}
    studies = [s for s in cost.get("studies") or [] if isinstance(s, dict)]
    names = [s.get("study") for s in studies]
    if provenance.get("study") not in names:
        return 0
    stage = names.index(provenance["study"]) // 2
    earlier = studies[: 2 * stage] + list(cost.get("choices") or [])[:stage]
    return int(sum(int(s.get("simulated_periods", 0)) for s in earlier))


def _params(row: dict[str, str]) -> dict[str, float]:
    return {
        k.removeprefix(PARAM_PREFIX): float(v) for k, v in row.items() if k.startswith(PARAM_PREFIX) and v
    }


def training_curve(label: str, model_dir: Path) -> Curve | None:
    """The incumbents of the training behind a model directory (``None`` without its
    ``validation.yaml``)."""
    from fuzzygym.baselines import validation

    path = model_dir / "validation.yaml"
    if not path.is_file():
        return None
    scores = validation.read_scores(path)
    points, chosen = [], None
    for k in range(len(scores)):
        best = validation.choose(scores[: k + 1])
        if best is not chosen:
            chosen = best
            points.append(Point(scores[k].training_periods, best.headline, best.robustness))
    config = yaml.safe_load((model_dir / "config.yaml").read_text()) or {}
    total = config.get("simulated_periods")
    if total is not None:
        total += int((config.get("validation") or {}).get("periods", 0))
    return Curve(label, "learned", tuple(points), total)


def periods_to_reach(curve: Curve, robustness: float) -> int | None:
    """The periods at which ``curve``'s incumbent is first at least ``robustness`` (``None``: never)."""
    for point in curve.points:
        if point.robustness >= robustness - 1e-12:
            return point.periods
    return None


def budget_for_task(task_name: str, roots: Sequence[Path] | None = None) -> BudgetData | None:
    """The task's curves: every shipped robust set's study and every shipped (or newest) learned
    model with validations, and the paper sets' validation scores; ``None`` where it has none."""
    from fuzzygym import baselines, controllers
    from fuzzygym.baselines import validation

    task = get_task(task_name)
    studies = find_studies(task, roots)
    ends = max((study.ends for study in studies), default=0.0)
    worlds = validation.validation_worlds(task, ends)
    curves: list[Curve] = []
    paper: dict[str, Point] = {}
    for study in studies:
        curve = study_curve(study, worlds)
        if curve is not None:
            curves.append(curve)
            found = validation.score(study.controller, task, {}, worlds)
            paper[study.controller] = Point(0, found.headline, found.robustness)
    for name in controllers.registry.names():
        if not is_learned(name) or task.name not in controllers.get_controller(name).supported_tasks:
            continue
        for label in LEARNED_LABELS:
            model = baselines.find_model(task.name, name, robust=label == "robust")
            if model is not None:
                curve = training_curve(f"{name} ({label})", Path(model))
                if curve is not None:
                    curves.append(curve)
    if not curves:
        return None
    metric = headline_metric(task)
    return BudgetData(
        task.name,
        metric,
        False,
        f"{len(worlds)} worlds of seed {validation.VALIDATION_SEED} (ends {ends:g})",
        tuple(curves),
        paper,
    )


def budget_for_rows(rows: Sequence[dict[str, Any]]) -> dict[str, BudgetData]:
    """:func:`budget_for_task` of every task of the board's ``rows`` that has curves."""
    found = {}
    for task in sorted({str(row["task"]) for row in rows}):
        data = budget_for_task(task)
        if data is not None:
            found[task] = data
    return found


def with_figures(budget: dict[str, BudgetData], folder: Path, docs: Path) -> dict[str, BudgetData]:
    """Each task's :func:`fuzzygym.leaderboard.plots.budget_plot` saved in ``folder`` as
    ``<task>-budget.png``; ``budget`` with each data's ``figure`` its path relative to ``docs``."""
    from dataclasses import replace

    from fuzzygym.leaderboard import plots

    placed = {}
    for task, data in budget.items():
        path = Path(plots.budget_plot(data, folder / f"{task}-budget.png"))
        placed[task] = replace(data, figure=str(path.resolve().relative_to(docs.resolve())))
    return placed
