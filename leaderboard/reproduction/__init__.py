"""The seeds' experiments as PNG plots, one module per seed (``seed000``, ``seed001``,
``seed002``), one function per figure; ``scripts/reproduce.py`` is the command line.

Each function runs the closed loop through the project's own pieces (``gymnasium.make`` on a
task of ``envs/tasks.py``, a controller from ``controllers.make`` with its paper defaults,
``controllers.run_episode``), draws the seed's figure and returns the numbers read off the
traces (final value, overshoot, steady-state error, catch or not, ...). The step-response
numbers are :mod:`leaderboard.metrics`' definitions. docs/REPRODUCTION.md compares them with
the theses.

Everything is deterministic: every episode is reset with ``seed=0`` and the plants and
controllers are deterministic given their start.

Input delays (seed 000 Figs. 4.11-4.12, seed 001 Fig. 19) go through
:class:`~envs.perturbations.InputDelay`: the torque applied at step ``k`` is the one the
controller computed at step ``k - n``, zero before; the controller still sees every observation
on time.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

# Importing the seed modules registers their figures, in this order.
from fuzzygym.leaderboard.reproduction import seed000, seed001, seed002
from fuzzygym.leaderboard.reproduction.common import FIGURES, SeedFigure

SEED_MODULES = (seed000, seed001, seed002)


def run_figures(names: list[str] | None, out: Path, progress: bool = True) -> dict[str, dict[str, Any]]:
    """Draw the figures ``names`` (all if ``None`` or empty) into ``out``; the numbers of each,
    with its ``wall_s``."""
    names = list(names or FIGURES)
    unknown = [name for name in names if name not in FIGURES]
    if unknown:
        raise ValueError(f"unknown figure(s) {unknown}; choose from {list(FIGURES)}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results: dict[str, dict[str, Any]] = {}
    bar = tqdm(names, desc="figures", unit="fig", disable=not progress)
    for name in bar:
        bar.set_postfix_str(name)
        start = time.perf_counter()
        results[name] = FIGURES[name].function(out)
        results[name]["wall_s"] = round(time.perf_counter() - start, 2)
    return results


__all__ = ["FIGURES", "SEED_MODULES", "SeedFigure", "run_figures"]
