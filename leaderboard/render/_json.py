"""The rows as JSON, and the committed board (docs/leaderboard.json) written and read back.

NaN and infinities are written as ``null``, numpy scalars as numbers.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fuzzygym.leaderboard.render._common import Row, number


def _jsonable(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return value
    x = number(value)
    if x is not None:
        return x
    try:
        float(value)
        return None  # NaN / inf
    except (TypeError, ValueError):
        return str(value)


def json_rows(rows: Sequence[Row]) -> str:
    """The rows as a JSON array (NaN and infinities as ``null``, numpy scalars as numbers)."""
    return json.dumps([_jsonable(r) for r in rows], indent=2, allow_nan=False)


BOARD_FORMAT = "fuzzygym-leaderboard"


def board_json(
    rows: Sequence[Row],
    header: Mapping[str, Any],
    pareto: Mapping[str, Sequence[Any]] | None = None,
    budget: Mapping[str, Any] | None = None,
) -> str:
    """The committed board as data: ``{"format", "version", "header", "rows"}``, the rows as
    :func:`json_rows` writes them (``show`` reads it back with :func:`load_board`); with
    ``pareto`` (task -> :class:`~fuzzygym.leaderboard.pareto.ParetoData`), also ``"pareto"``:
    per task the robust studies' trade-off as :func:`fuzzygym.leaderboard.pareto.to_json` has it
    (their fronts and the marked rows); with ``budget`` (task ->
    :class:`~fuzzygym.leaderboard.budget.BudgetData`), ``"budget"``: each approach's incumbents."""
    data: dict[str, Any] = {
        "format": BOARD_FORMAT,
        "version": 1,
        "header": _jsonable(dict(header)),
        "rows": _jsonable(list(rows)),
    }
    if pareto:
        from fuzzygym.leaderboard.pareto import to_json

        data["pareto"] = _jsonable({task: [to_json(d) for d in items] for task, items in pareto.items()})
    if budget:
        data["budget"] = _jsonable({task: dataclasses.asdict(item) for task, item in budget.items()})
    return json.dumps(data, indent=1, allow_nan=False, sort_keys=False) + "\n"


def load_board(path: str | Path) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """``(header, rows)`` of a board written by :func:`board_json`; ``ValueError`` naming the
    file when it is missing or not such a board."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ValueError(f"no shipped leaderboard at {str(path)!r}") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"shipped leaderboard {str(path)!r} cannot be read ({exc})") from None
    if not (
        isinstance(data, dict)
        and data.get("format") == BOARD_FORMAT
        and isinstance(data.get("header"), dict)
        and isinstance(data.get("rows"), list)
        and all(isinstance(r, dict) and "task" in r and "controller" in r for r in data["rows"])
    ):
        raise ValueError(f"{str(path)!r} is not a {BOARD_FORMAT} board (format, header, rows)")
    return data["header"], data["rows"]
