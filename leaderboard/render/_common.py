"""What the renderers share: a task's rows and their order, number formats, the best value of
a column, figures per task, the engine comparison and the peer benchmark's published boards
(its performance boards and its robustness_v2 board).

A row is a dict::

    {"controller": str, "params": str, "task": str, "headline_metric": str,
     "headline": float | None, "success": float, "robustness": float | None,
     "robustness_by_category": {category: float}, "periods": int | None,
     "cpu_seconds": float | None, "cost_estimated": bool, "cost": str, "extra": {str: float},
     "robustness_v2_by_category": {category: float}}  # the last: RealAIGym's robustness_v2, if run

``periods`` and ``cpu_seconds``: what the row's set or policy cost to make, in the unit every
row shares (simulated control periods, CPU-seconds; ``cost_estimated`` where they are an
estimate, shown with ``~``); ``cost``: the note beside them (``500 trials``, ``900 k steps``).

and a header ``{"command": str, "code_version": str, "date": str}``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym_robustness
from fuzzygym.evaluation import realaigym_robustness as rr
from fuzzygym.evaluation.metrics import higher_is_better
from fuzzygym.evaluation.realaigym import BOARDS, PUBLISHED_BOARDS

Row = Mapping[str, Any]
ARROW_UP, ARROW_DOWN = "\u2191", "\u2193"


# --- numbers -----------------------------------------------------------------------------------


def number(value: Any) -> float | None:
    """``value`` as a finite float, or ``None``."""
    if value is None or isinstance(value, bool):
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def fmt_value(value: Any, digits: int = 4) -> str:
    x = number(value)
    if x is None:
        return "-" if value is None or isinstance(value, (int, float)) else str(value)
    return f"{x:.{digits}g}"


def fmt_fraction(value: Any) -> str:
    x = number(value)
    return "-" if x is None else f"{x:.2f}"


def fmt_percent(value: Any) -> str:
    x = number(value)
    return "-" if x is None else f"{100 * x:.0f}%"


def fmt_periods(row: Row) -> str:
    """A row's simulated control periods, e.g. ``12.35 M`` (``~1.80 M`` when estimated); ``-``
    where unknown."""
    x = number(row.get("periods"))
    if x is None:
        return "-"
    mark = "~" if row.get("cost_estimated") else ""
    for scale, unit in ((1e9, " G"), (1e6, " M"), (1e3, " k")):
        if x >= scale:
            return f"{mark}{x / scale:.2f}{unit}"
    return f"{mark}{x:.0f}"


def fmt_cpu(row: Row) -> str:
    """A row's CPU-seconds, e.g. ``191 s`` (``~65 s`` when estimated); ``-`` where unknown."""
    x = number(row.get("cpu_seconds"))
    if x is None:
        return "-"
    mark = "~" if row.get("cost_estimated") else ""
    return mark + (f"{x:,.0f} s" if x >= 10 else f"{x:.1f} s")


COST_COLUMNS = (
    ("periods", "simulated control periods it cost to make: every episode of every world (~: estimated)"),
    ("CPU s", "CPU-seconds it cost to make (~: estimated)"),
    ("cost note", "what those bought: trials and studies, or training steps"),
)


def relative_change(base: Any, value: Any) -> str:
    """``value`` against ``base`` as a signed percentage (``+0.6 %``); empty when undefined."""
    try:
        base, value = float(base), float(value)
    except (TypeError, ValueError):
        return ""
    if not (math.isfinite(base) and math.isfinite(value)) or base == 0:
        return ""
    return f"{100.0 * (value - base) / abs(base):+.1f} %"


# --- rows --------------------------------------------------------------------------------------


def tasks_of(rows: Sequence[Row]) -> list[str]:
    """The rows' tasks in order of first appearance."""
    seen: list[str] = []
    for row in rows:
        task = str(row.get("task", ""))
        if task not in seen:
            seen.append(task)
    return seen


def keys_of(rows: Sequence[Row], field: str) -> list[str]:
    """The keys of the rows' ``field`` dicts (``extra``, ``robustness_by_category``), in order
    of first appearance."""
    keys: list[str] = []
    for row in rows:
        for key in row.get(field) or {}:
            if str(key) not in keys:
                keys.append(str(key))
    return keys


def direction(metric: Any) -> str:
    return "higher is better" if higher_is_better(metric) else "lower is better"


def metrics_of(task_rows: Sequence[Row]) -> list[str]:
    """The rows' headline metrics, sorted."""
    return sorted({str(r.get("headline_metric", "")) for r in task_rows})


def sorted_rows(rows: Sequence[Row]) -> list[Row]:
    """Rows by task (first appearance), then best headline first (missing last)."""
    order = {t: i for i, t in enumerate(tasks_of(rows))}

    def key(row: Row):
        h = number(row.get("headline"))
        if h is not None and higher_is_better(row.get("headline_metric")):
            h = -h
        return (order[str(row.get("task", ""))], h is None, h if h is not None else 0.0)

    return sorted(rows, key=key)


def rows_of_task(rows: Sequence[Row], task: str) -> list[Row]:
    """The rows of ``task``, best headline first."""
    return sorted_rows([r for r in rows if str(r.get("task", "")) == task])


def best_flags(values: Sequence[float | None], higher: bool) -> list[bool]:
    """Which of ``values`` equal the column's best (all ties marked); none when fewer than two
    values are numbers or every number is the same (nothing stands out)."""
    numbers = [v for v in values if v is not None]
    if len(numbers) < 2 or max(numbers) - min(numbers) <= 1e-12 * max(1.0, abs(max(numbers))):
        return [False] * len(values)
    target = max(numbers) if higher else min(numbers)
    tol = 1e-12 * max(1.0, abs(target))
    return [v is not None and abs(v - target) <= tol for v in values]


def figures_by_task(figures: Mapping[str, str] | None, tasks: Sequence[str]) -> tuple[dict, dict]:
    """Split ``figures`` (title -> path) into ``{task: {title: path}}``, by the ``"<task>: "``
    prefix of each title, and the rest (figures of no task)."""
    per_task: dict[str, dict[str, str]] = {t: {} for t in tasks}
    rest: dict[str, str] = {}
    for fig_title, src in (figures or {}).items():
        task = next((t for t in tasks if str(fig_title).startswith(f"{t}:")), None)
        (per_task[task] if task is not None else rest)[str(fig_title)] = str(src)
    return per_task, rest


def moved(task_rows: Sequence[Row]) -> tuple[list[Row], list[str]]:
    """The rows measured on another engine too, and those engines' levels (pymunk, ...)."""
    rows = [row for row in task_rows if row.get("engine")]
    return rows, sorted({level for row in rows for level in row["engine"] if level != "analytic"})


# --- the peer benchmark's published boards -----------------------------------------------------


def published_boards(
    task: str, published: Mapping[str, Mapping[str, float]] | None
) -> dict[str, Mapping[str, float]]:
    """The published boards ``task``'s section ranks its rows beside (score version -> board):
    those of the boards the task declares in its ``peer_scores`` (each board on its own design,
    as :func:`leaderboard.protocol.extra_scores` scores only those), in that order; none for a
    task the registry does not know."""
    if not published:
        return {}
    try:
        peers = get_task(task).peer_scores
    except ValueError:
        return {}
    versions = [BOARDS[peer] for peer in peers if peer in BOARDS]
    return {version: published[version] for version in versions if version in published}


def board_source(version: str, board: Mapping[str, float]) -> str | None:
    """Where published board ``version`` comes from, as one line of text (its title, design and
    file at its commit), when ``board`` is that board's scores as shipped; ``None`` otherwise
    (a board passed in from elsewhere has no known source)."""
    shipped = PUBLISHED_BOARDS.get(version)
    if shipped is None or dict(board) != shipped.scores():
        return None
    return (
        f"{shipped.title}, design {shipped.design}: {shipped.file} of {shipped.repo} at {shipped.commit[:7]}"
    )


def ranking(task_rows: Sequence[Row], version: str, board: Mapping[str, float]) -> list[tuple]:
    """``(score, name, "published" | "ours")`` of one published board and our rows, best first."""
    entries = [(float(score), str(name), "published") for name, score in board.items()]
    for row in task_rows:
        score = number((row.get("extra") or {}).get(f"score_{version}"))
        if score is not None:
            entries.append((score, f"{row.get('controller', '')} ({row.get('params', '')})", "ours"))
    return sorted(entries, key=lambda e: -e[0])


# --- RealAIGym's robustness_v2 board -----------------------------------------------------------


def robustness_board(task: str) -> Any:
    """The RealAIGym robustness board ``task``'s rows are scored on
    (:func:`leaderboard.realaigym_robustness.board_for`: robustness_v2 on the v2 board's design,
    the archived robustness_v1 on the v1 board's), a
    :class:`~fuzzygym.evaluation.realaigym_robustness.RobustnessBoard`; ``None`` otherwise, and
    for a task the registry does not know."""

    try:
        spec = get_task(task)
    except ValueError:
        return None
    return realaigym_robustness.board_for(spec)


def robustness_source(board: Any) -> str:
    """Where a robustness board comes from, as one line (as :func:`board_source`)."""
    p = board.published
    return f"{p.title}, design {p.design}: {p.file} of {p.repo} at {p.commit[:7]}"


def robustness_ranking(
    task_rows: Sequence[Row], board: Any
) -> list[tuple[float, str, tuple[float | None, ...], str]]:
    """``(overall, name, category percentages, "published" | "ours")`` of a robustness board's
    published entries and our rows that carry its score (``extra``'s ``board.metric``, the row's
    ``board.row_field`` as fractions), best first; a category a row lacks is ``None``."""

    entries: list[tuple[float, str, tuple[float | None, ...], str]] = [
        (
            float(entry["score"]),
            str(entry["controller"]),
            rr.published_percent(entry, board.categories),
            "published",
        )
        for entry in board.published.entries
    ]
    for row in task_rows:
        score = number((row.get("extra") or {}).get(board.metric))
        if score is None:
            continue
        by_category = row.get(board.row_field) or {}
        percent: list[float | None] = []
        for name in board.categories:
            value = number(by_category.get(name))
            percent.append(None if value is None else 100.0 * value)
        entries.append(
            (score, f"{row.get('controller', '')} ({row.get('params', '')})", tuple(percent), "ours")
        )
    return sorted(entries, key=lambda e: -e[0])


def robustness_columns(board: Any = None) -> list[str]:
    """A robustness board's category column titles, in its categories' order (robustness_v2's)."""

    categories = rr.CATEGORIES if board is None else board.categories
    return [rr.BOARD_COLUMNS[name] for name in categories]


def robustness_success_text(board: Any) -> str:
    """What a category of the board counts, in words."""
    where = "end within the goal" if board.protocol.final_state_only else "pass through the goal"
    return f"each category the % of its episodes or levels that {where}, the overall their mean"
