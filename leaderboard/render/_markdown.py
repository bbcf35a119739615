"""The leaderboard as Markdown (docs/LEADERBOARD.md): a header, then one section per task.

In Markdown, ``|``, backticks, brackets and angle brackets in names are escaped.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from fuzzygym.evaluation.realaigym import PUBLISHED_SCORES
from fuzzygym.leaderboard.budget import periods_to_reach
from fuzzygym.leaderboard.pareto import describe
from fuzzygym.leaderboard.render._common import (
    COST_COLUMNS,
    Row,
    board_source,
    figures_by_task,
    fmt_cpu,
    fmt_fraction,
    fmt_percent,
    fmt_periods,
    fmt_value,
    higher_is_better,
    keys_of,
    metrics_of,
    moved,
    published_boards,
    ranking,
    relative_change,
    robustness_board,
    robustness_columns,
    robustness_ranking,
    robustness_source,
    robustness_success_text,
    rows_of_task,
    tasks_of,
)

if TYPE_CHECKING:
    from fuzzygym.leaderboard.budget import BudgetData
    from fuzzygym.leaderboard.pareto import ParetoData


def md_escape(value: Any) -> str:
    """Text safe inside a Markdown table cell: ``\\``, ``|``, backticks, ``*``, ``_`` and
    ``<`` / ``>`` escaped; newlines folded to spaces."""
    text = str(value).replace("\r", " ").replace("\n", " ")
    for ch in ("\\", "|", "`", "*", "_", "[", "]"):
        text = text.replace(ch, "\\" + ch)
    return text.replace("<", "&lt;").replace(">", "&gt;")


def _md_table(header: Sequence[str], body: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(cells) + " |" for cells in body]
    return lines


def _published_section(task_rows: Sequence[Row], published: Mapping[str, Mapping[str, float]]) -> list[str]:
    """Per RealAIGym score version, the published scores and ours in one ranking."""
    lines: list[str] = []
    for version, board in published.items():
        entries = ranking(task_rows, version, board)
        lines += ["", f"RealAIGym score {md_escape(version)} (higher is better), published and ours:", ""]
        source = board_source(version, board)
        if source:
            lines += [f"Published: {md_escape(source)}.", ""]
        lines += _md_table(
            ["rank", "controller", "score", "source"],
            [
                [str(i + 1), md_escape(name), f"{score:.3f}", src]
                for i, (score, name, src) in enumerate(entries)
            ],
        )
    return lines


def _robustness_section(task_rows: Sequence[Row], board: Any) -> list[str]:
    """A published robustness board and our rows that carry its score, in one ranking."""
    entries = robustness_ranking(task_rows, board)
    lines = [
        "",
        f"RealAIGym {board.name} (higher is better; {robustness_success_text(board)}), published and"
        " ours (our protocol run: seed 0):",
        "",
        f"Published: {md_escape(robustness_source(board))}.",
        "",
    ]
    head = ["rank", "controller", *(md_escape(c) for c in robustness_columns(board)), "overall", "source"]
    body = [
        [str(i + 1), md_escape(name)]
        + ["-" if p is None else f"{p:.1f}" for p in percent]
        + [f"{score:.3f}", src]
        for i, (score, name, percent, src) in enumerate(entries)
    ]
    return lines + _md_table(head, body)


def _md_image(fig_title: str, src: str) -> str:
    alt = str(fig_title).replace("[", "(").replace("]", ")").replace("\n", " ")
    return f"![{alt}]({str(src).replace(' ', '%20').replace(')', '%29')})"


def _engine_section(task_rows: Sequence[Row]) -> list[str]:
    """What each row loses when the plant moves to the pymunk engine (seed 0 of each)."""
    moved_rows, levels = moved(task_rows)
    if not moved_rows:
        return []
    head = ["controller", "params", "analytic"]
    for level in levels:
        head += [md_escape(level), "change"]
    head.append("success (" + " / ".join(["analytic", *levels]) + ")")
    body = []
    for row in moved_rows:
        engine = row["engine"]
        base = (engine.get("analytic") or {}).get("headline")
        cells = [md_escape(row.get("controller", "")), md_escape(row.get("params", "")), fmt_value(base)]
        for level in levels:
            value = (engine.get(level) or {}).get("headline")
            cells += [fmt_value(value), relative_change(base, value)]
        cells.append(
            " / ".join(
                "yes" if (engine.get(level) or {}).get("success") else "no" for level in ["analytic", *levels]
            )
        )
        body.append(cells)
    return [
        "",
        "Moved to another engine: the headline of seed 0 on the analytic plant and on its pymunk build"
        " (without and with joint friction), and the relative change.",
        "",
        *_md_table(head, body),
    ]


def pareto_cells(data: ParetoData) -> tuple[list[str], list[list[str]]]:
    """The head and body of a task's Pareto table (shared with the HTML page): per marked row
    its label, kind, nominal headline, robustness on the study's worlds, on the unseen worlds
    and on the suite (the board's column), and a note (episodes that diverged)."""
    head = [
        "row",
        "kind",
        f"nominal {data.metric} (seed {data.seed})",
        f"robustness, study's {data.worlds} worlds",
        f"robustness, {data.unseen_worlds} unseen worlds",
        "robustness, suite",
        "note",
    ]
    body = [
        [
            mark.label,
            mark.kind,
            fmt_value(mark.headline),
            fmt_fraction(mark.robustness),
            fmt_fraction(mark.unseen),
            fmt_fraction(mark.suite),
            mark.note,
        ]
        for mark in data.marks
    ]
    return head, body


def _pareto_section(sections: Sequence[ParetoData]) -> list[str]:
    """Per set of worlds a task's robust studies used: what the plot shows, the marked rows'
    table, the plot."""

    lines: list[str] = []
    for data in sections:
        lines += [
            "",
            f"### Nominal {md_escape(data.metric)} vs robustness: the robust studies' trials and the rows",
            "",
            md_escape(describe(data)),
            "",
        ]
        head, body = pareto_cells(data)
        lines += _md_table([md_escape(h) for h in head], [[md_escape(c) for c in row] for row in body])
        if data.figure:
            lines += ["", _md_image(f"{data.task}: nominal {data.metric} vs robustness", data.figure)]
    return lines


def budget_cells(data: BudgetData) -> tuple[list[str], list[list[str]]]:
    """The head and body of a task's one-axis table (shared with the HTML page): per approach
    its last incumbent's nominal headline and validation robustness, the periods it took to
    reach it and its shipped row's whole cost, and the periods it took to reach each paper
    set's validation robustness ("never" where it did not)."""

    papers = sorted(data.paper.items())
    head = [
        "approach",
        f"nominal {data.metric}",
        "validation robustness",
        "periods to it",
        "whole cost (periods)",
    ] + [f"periods to {controller} (paper)'s {point.robustness:.2f}" for controller, point in papers]
    body = []
    for curve in data.curves:
        if not curve.points:
            continue
        last = curve.points[-1]
        reached = [periods_to_reach(curve, point.robustness) for _, point in papers]
        body.append(
            [
                curve.label,
                fmt_value(last.headline),
                fmt_fraction(last.robustness),
                _periods(last.periods),
                _periods(curve.total),
            ]
            + [_periods(p) if p is not None else "never" for p in reached]
        )
    return head, body


def _periods(count: int | None) -> str:
    return fmt_periods({"periods": count})


def budget_description(data: BudgetData) -> str:
    return (
        "Each approach's incumbent (what it would ship if stopped there: a robust study's saved"
        " set so far, a training's chosen checkpoint so far) after the control periods it had"
        " simulated, scored on the board's nominal seeds and on the validation worlds"
        f" ({data.validation}), which neither a study nor a training saw; the paper sets on the"
        " same worlds for reference."
    )


def _budget_section(data: BudgetData | None) -> list[str]:
    if data is None:
        return []
    head, body = budget_cells(data)
    lines = [
        "",
        "### One axis: what tuning and training reached for the periods they simulated",
        "",
        md_escape(budget_description(data)),
        "",
    ]
    lines += _md_table([md_escape(h) for h in head], [[md_escape(c) for c in row] for row in body])
    if data.figure:
        lines += ["", _md_image(f"{data.task}: robustness against simulated periods", data.figure)]
    return lines


def markdown(
    rows: Sequence[Row],
    header: Mapping[str, Any] | None = None,
    published: Mapping[str, Mapping[str, float]] | None = None,
    figures: Mapping[str, str] | None = None,
    pareto: Mapping[str, Sequence[ParetoData]] | None = None,
    budget: Mapping[str, BudgetData] | None = None,
) -> str:
    """The leaderboard as Markdown: the header, then one section per task. The section of a
    task that declares a RealAIGym board among its ``peer_scores`` also ranks that board's
    published scores (``published``, by default :data:`~leaderboard.realaigym.PUBLISHED_SCORES`)
    beside ours (``extra``'s ``score_v1`` or ``score_v2``), and the section of a task scored on
    RealAIGym's robustness_v2 (it declares the v2 board) ranks that board's published entries
    and ours (``extra``'s ``score_robustness_v2``, ``robustness_v2_by_category``). ``figures``
    (title -> path) whose title starts with ``"<task>: "`` close that task's section; the others
    follow under "Figures". ``pareto`` (task -> :class:`~fuzzygym.leaderboard.pareto.ParetoData`
    of its robust studies, with ``figure`` the plot's path) adds to a task's section its robust
    studies' trade-off: the marked rows' table and the plot; a task without one has none.
    ``budget`` (task -> :class:`~fuzzygym.leaderboard.budget.BudgetData`) adds the one-axis
    comparison of tuning and training: its table and plot."""
    published = PUBLISHED_SCORES if published is None else published
    per_task, other_figures = figures_by_task(figures, tasks_of(rows))
    header = header or {}
    lines = ["# fuzzygym leaderboard", ""]
    for key in ("command", "code_version", "date"):
        if key in header:
            lines.append(f"- {key.replace('_', ' ')}: `{str(header[key]).replace('`', chr(39))}`")
    for key, value in header.items():
        if key not in ("command", "code_version", "date"):
            lines.append(f"- {md_escape(key)}: {md_escape(value)}")
    for task in tasks_of(rows):
        task_rows = rows_of_task(rows, task)
        categories = keys_of(task_rows, "robustness_by_category")
        extras = keys_of(task_rows, "extra")
        metrics = metrics_of(task_rows)
        lines += ["", f"## {md_escape(task)}", ""]
        if metrics:
            described = [
                f"{md_escape(m)} ({'higher' if higher_is_better(m) else 'lower'} is better)" for m in metrics
            ]
            lines += [f"Headline metric: {', '.join(described)}.", ""]
        head = ["controller", "params", "metric", "headline", "success", "robustness"]
        head += [f"rob. {md_escape(c)}" for c in categories] + [md_escape(e) for e in extras]
        head += [name for name, _ in COST_COLUMNS]
        body = []
        for row in task_rows:
            by_cat = row.get("robustness_by_category") or {}
            extra = row.get("extra") or {}
            body.append(
                [
                    md_escape(row.get("controller", "")),
                    md_escape(row.get("params", "")),
                    md_escape(row.get("headline_metric", "")),
                    fmt_value(row.get("headline")),
                    fmt_percent(row.get("success")),
                    fmt_fraction(row.get("robustness")),
                ]
                + [fmt_fraction(by_cat.get(c)) for c in categories]
                + [fmt_value(extra.get(e)) for e in extras]
                + [fmt_periods(row), fmt_cpu(row), md_escape(row.get("cost", "") or "")]
            )
        lines += _md_table(head, body)
        lines += _engine_section(task_rows)
        boards = published_boards(task, published)
        if boards:
            lines += _published_section(task_rows, boards)
        board = robustness_board(task)
        if board is not None:
            lines += _robustness_section(task_rows, board)
        for fig_title, src in per_task[task].items():
            lines += ["", _md_image(fig_title, src)]
        lines += _pareto_section((pareto or {}).get(task) or [])
        lines += _budget_section((budget or {}).get(task))
    if other_figures:
        lines += ["", "## Figures"]
        for fig_title, src in other_figures.items():
            lines += ["", _md_image(fig_title, src)]
    return "\n".join(lines) + "\n"
