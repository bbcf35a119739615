"""The choice among a training's checkpoints, made as the robust fuzzy sets' choice among trials
(``scripts/robust_retune.py``): on worlds neither the training nor any study saw.

Each checkpoint is scored by :func:`score`: its nominal headline and success on the leaderboard's
nominal seeds (the mean over them; a checkpoint must succeed on all of them to be chosen) and
its share of successes per category on :data:`VALIDATION_WORLDS` worlds of the suite's kinds
drawn from :data:`VALIDATION_SEED` (the fuzzy choice's worlds), each at seed 0. :func:`choose`
takes the most robust of the checkpoints that succeed on every nominal seed, then the better
headline; none succeeding, the best success, then robustness, then headline.

:class:`ValidationCallback` saves a checkpoint every ``every`` training steps as a model
directory of its own (``checkpoints/<steps>/``, loadable as any trained model), scores it and
appends the scores, with the training's simulated control periods so far, to
``validation.yaml``; the training then ships the chosen one.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch_traced
from fuzzygym.envs.tasks import TaskSpec
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation.metrics import NOMINAL_SEEDS, headline_metric
from fuzzygym.evaluation.robustness import VALIDATION_SEED, VALIDATION_WORLDS, drawn_suite, robustness_score


@dataclass
class Score:
    """One checkpoint's validation: ``headline`` (mean over the nominal seeds of its finite
    values, NaN if none), ``success`` (share of nominal seeds), ``robustness`` and
    ``categories`` on the validation worlds, ``periods`` (control periods simulated to score it)."""

    steps: int
    periods: int
    headline: float
    success: float
    robustness: float
    categories: dict[str, float] = field(default_factory=dict)
    training_periods: int = 0  # the training's simulated control periods when it was saved
    cpu_seconds: float = 0.0  # the training's CPU-seconds when it was saved (its validations aside)

    def key(self) -> tuple[float, float, float]:
        """Larger is better: :func:`choose`'s order."""
        headline = self.headline if math.isfinite(self.headline) else math.inf
        return (
            float(self.success >= 1.0),
            self.robustness if self.success >= 1.0 else self.success,
            -headline,
        )


def validation_worlds(task: TaskSpec, ends: float = 0.0, n: int = VALIDATION_WORLDS) -> list[Any]:
    """The worlds of the choice: ``drawn_suite(task, n, VALIDATION_SEED, ends)``."""
    return drawn_suite(task, n, VALIDATION_SEED, ends)


def score(controller: str, task: TaskSpec, params: dict[str, Any], worlds: Sequence[Any]) -> Score:
    """``controller`` with ``params`` (e.g. ``{"model": checkpoint_dir}``) on the nominal seeds and
    on ``worlds`` (at seed 0), in one batched rollout."""
    metric = headline_metric(task)
    seeds = [*NOMINAL_SEEDS, *([0] * len(worlds))]
    perturbations = [None] * len(NOMINAL_SEEDS) + list(worlds)
    batch = make_batch(controller, task, [params] * len(seeds))
    traces, ends = run_batch_traced(
        batch, seeds, task, perturbations=perturbations, traced=len(NOMINAL_SEEDS)
    )
    nominal = metric_functions.compute_many(traces, task, {metric, "success"})
    finite = [m[metric] for m in nominal if math.isfinite(m[metric])]
    robust = robustness_score([(w.category, e.success) for w, e in zip(worlds, ends)])
    periods = sum(len(t.torque) for t in traces) + sum(e.steps for e in ends)
    return Score(
        steps=0,
        periods=int(periods),
        headline=float(np.mean(finite)) if finite else math.nan,
        success=float(np.mean([m["success"] for m in nominal])),
        robustness=float(robust["overall"]),
        categories={k: float(v) for k, v in sorted(robust["categories"].items())},
    )


def choose(scores: Sequence[Score]) -> Score:
    """The chosen checkpoint (module docstring); the earlier among equals."""
    if not scores:
        raise ValueError("no checkpoint was validated")
    return max(scores, key=lambda s: (*s.key(), -s.steps))


def read_scores(path: str | Path) -> list[Score]:
    """The scores a :class:`ValidationCallback` wrote to ``validation.yaml``."""
    data = yaml.safe_load(Path(path).read_text()) or {}
    return [Score(**entry) for entry in data.get("checkpoints", [])]


def write_scores(path: Path, scores: Sequence[Score], settings: dict[str, Any]) -> None:
    path.write_text(yaml.safe_dump({**settings, "checkpoints": [asdict(s) for s in scores]}, sort_keys=False))


def make_callback(
    controller: str,
    task: TaskSpec,
    run_dir: Path,
    every: int,
    worlds: Sequence[Any],
    settings: dict[str, Any],
    save: Callable[[Path], None],
    periods: Callable[[], int],
    cpu: Callable[[], float],
):
    """An SB3 callback (:class:`ValidationCallback`): every ``every`` training steps (and at the
    end), ``save(directory)`` writes a checkpoint's model directory, which is scored as
    ``controller`` on ``task``. ``periods()`` and ``cpu()``: the training's control periods and
    CPU-seconds so far. ``settings``: what ``validation.yaml`` says of the validation."""
    from stable_baselines3.common.callbacks import BaseCallback

    class ValidationCallback(BaseCallback):
        def __init__(self) -> None:
            super().__init__(verbose=0)
            self.scores: list[Score] = []
            self.seconds = 0.0  # CPU-seconds spent validating (not training)
            self._next = every

        def _on_step(self) -> bool:
            if self.num_timesteps >= self._next:
                self._next += every
                self.validate()
            return True

        def _on_training_end(self) -> None:
            if not self.scores or self.scores[-1].steps != self.num_timesteps:
                self.validate()

        def validate(self) -> None:
            start = time.process_time()
            directory = run_dir / "checkpoints" / str(self.num_timesteps)
            directory.mkdir(parents=True, exist_ok=True)
            save(directory)
            found = score(controller, task, {"model": str(directory)}, worlds)
            found.steps = int(self.num_timesteps)
            found.training_periods = int(periods())
            found.cpu_seconds = round(cpu() - self.seconds, 2)
            self.scores.append(found)
            write_scores(run_dir / "validation.yaml", self.scores, settings)
            self.seconds += time.process_time() - start

    return ValidationCallback()
