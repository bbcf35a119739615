"""The leaderboard as rich tables in the terminal, one per task."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from fuzzygym.leaderboard.render._common import (
    COST_COLUMNS,
    Row,
    direction,
    fmt_cpu,
    fmt_fraction,
    fmt_percent,
    fmt_periods,
    fmt_value,
    keys_of,
    metrics_of,
    rows_of_task,
    tasks_of,
)


def table(rows: Sequence[Row], task: str | None = None, console: Any = None, title: str | None = None):
    """Print the rows (those of ``task`` when given) as rich tables, one per task, and return
    them (a list of :class:`rich.table.Table`). The task and its headline metric are the
    table's title; names (controller, parameter set) never wrap or shrink, numbers fold
    rather than being cut, so an 80-column terminal shows every name whole. Cell text is
    passed as :class:`rich.text.Text`, so names with ``[`` markup are shown literally."""
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    console = console or Console()
    selected = [r for r in rows if task is None or r.get("task") == task]
    tables = []
    for name in tasks_of(selected):
        task_rows = rows_of_task(selected, name)
        extras = keys_of(task_rows, "extra")
        caption = ", ".join(f"{m} ({direction(m)})" for m in metrics_of(task_rows))
        heading = f"{title} - {name}" if title else name
        out = Table(title=Text(f"{heading}: {caption}" if caption else heading), padding=(0, 1))
        names = [str(r.get(k, "")) for r in task_rows for k in ("controller", "params")]
        widest = max((len(n) for n in names), default=1)
        for column in ("controller", "params"):
            width = max([len(column)] + [len(str(r.get(column, ""))) for r in task_rows])
            out.add_column(Text(column), no_wrap=True, min_width=min(width, widest))
        for column in ["headline", "success", "robust.", *extras]:
            out.add_column(Text(column), justify="right", overflow="fold")
        for column, _ in COST_COLUMNS[:2]:
            out.add_column(Text(column), justify="right", overflow="fold")
        out.add_column(Text(COST_COLUMNS[2][0]), overflow="fold")
        for row in task_rows:
            cells = [
                str(row.get("controller", "")),
                str(row.get("params", "")),
                fmt_value(row.get("headline")),
                fmt_percent(row.get("success")),
                fmt_fraction(row.get("robustness")),
            ] + [fmt_value((row.get("extra") or {}).get(k)) for k in extras]
            cells += [fmt_periods(row), fmt_cpu(row), str(row.get("cost", "") or "")]
            out.add_row(*(Text(c) for c in cells))
        console.print(out)
        tables.append(out)
    return tables
