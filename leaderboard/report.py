"""Render leaderboard rows: a terminal table (rich), Markdown, a static HTML page, JSON.

Each renderer is a module of :mod:`fuzzygym.leaderboard.render` (``_table``, ``_markdown``,
``_html``, ``_json``, with what they share in ``_common``); this module is where callers import
them from. A row is a dict::

    {"controller": str, "params": str, "task": str, "headline_metric": str,
     "headline": float | None, "success": float, "robustness": float | None,
     "robustness_by_category": {category: float}, "periods": int | None,
     "cpu_seconds": float | None, "cost_estimated": bool, "cost": str, "extra": {str: float},
     "robustness_v2_by_category": {category: float}}  # the last: RealAIGym's robustness_v2, if run

``periods`` and ``cpu_seconds``: what the row's set or policy cost to make, in the unit every
row shares (simulated control periods, CPU-seconds; ``cost_estimated`` where they are an
estimate, shown with ``~``); ``cost``: the note beside them (``500 trials``, ``900 k steps``).

and a header ``{"command": str, "code_version": str, "date": str}``.

The HTML page loads nothing from outside (no CDN, no fonts): its style and its small sorter
script are inline, the figures are ``<img>`` with paths relative to the page (or data URIs
with ``embed=True``). Everything that comes from a row or the header is escaped with
:func:`html.escape`; in Markdown, ``|``, backticks and angle brackets in names are escaped.
"""

from __future__ import annotations

from fuzzygym.leaderboard.render._common import (
    ARROW_DOWN,
    ARROW_UP,
    Row,
    best_flags,
    figures_by_task,
    fmt_fraction,
    fmt_percent,
    fmt_value,
    higher_is_better,
    tasks_of,
)
from fuzzygym.leaderboard.render._html import html
from fuzzygym.leaderboard.render._json import BOARD_FORMAT, board_json, json_rows, load_board
from fuzzygym.leaderboard.render._markdown import markdown, md_escape
from fuzzygym.leaderboard.render._table import table

__all__ = [
    "ARROW_DOWN",
    "ARROW_UP",
    "BOARD_FORMAT",
    "Row",
    "best_flags",
    "board_json",
    "figures_by_task",
    "fmt_fraction",
    "fmt_percent",
    "fmt_value",
    "higher_is_better",
    "html",
    "json_rows",
    "load_board",
    "markdown",
    "md_escape",
    "table",
    "tasks_of",
]
