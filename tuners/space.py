"""A controller's declared parameters as an Optuna search space (define-by-run)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import optuna

from fuzzygym.controllers.base import Parameter


def select(
    space: Sequence[Parameter],
    names: Sequence[str] | None = None,
    ranges: Mapping[str, tuple[float, float]] | None = None,
) -> list[Parameter]:
    """The parameters to search: ``names`` (all by default), bounds narrowed by ``ranges``.

    Raises ``ValueError`` for an unknown name, a range of a parameter not searched, bounds that
    are not finite, ``low > high``, or a range outside the controller's declared bounds.
    """
    by_name = {p.name: p for p in space}
    chosen = list(names) if names else list(by_name)
    unknown = [n for n in chosen + list(ranges or {}) if n not in by_name]
    if unknown:
        raise ValueError(f"unknown parameter(s) {sorted(set(unknown))}; the controller has {list(by_name)}")
    unsearched = [n for n in ranges or {} if n not in chosen]
    if unsearched:
        raise ValueError(
            f"range of {unsearched[0]} given, but {unsearched[0]} is not searched (the search is {chosen})"
        )
    selected = []
    for name in chosen:
        p = by_name[name]
        if ranges and name in ranges:
            low, high = ranges[name]
            if not (math.isfinite(low) and math.isfinite(high)):
                raise ValueError(f"range of {name} [{low}, {high}] must be finite numbers")
            if low > high:
                raise ValueError(f"range of {name}: low {low} > high {high}")
            if low < p.low or high > p.high:
                raise ValueError(f"range of {name} [{low}, {high}] leaves its allowed [{p.low}, {p.high}]")
            if p.log and low <= 0:
                raise ValueError(f"range of {name}: a log-scale parameter needs low > 0, got {low}")
            p = Parameter(p.name, min(max(p.default, low), high), low, high, p.meaning, p.log)
        selected.append(p)
    return selected


def suggest(trial: optuna.Trial, parameters: Sequence[Parameter]) -> dict[str, float]:
    """One sample of every parameter, on a log scale where the parameter says so."""
    return {p.name: trial.suggest_float(p.name, p.low, p.high, log=p.log) for p in parameters}
