"""The leaderboard as one static HTML page, with its style and scripts.

The page loads nothing from outside (no CDN, no fonts): its style and its small sorter script
are inline, the figures are ``<img>`` with paths relative to the page (or data URIs with
``embed=True``). Everything that comes from a row or the header is escaped with
:func:`html.escape`.
"""

from __future__ import annotations

import base64
import dataclasses
import html as _html
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fuzzygym.evaluation.realaigym import PUBLISHED_SCORES
from fuzzygym.leaderboard.pareto import describe
from fuzzygym.leaderboard.render._common import (
    ARROW_DOWN,
    ARROW_UP,
    COST_COLUMNS,
    Row,
    best_flags,
    board_source,
    direction,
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
    number,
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
from fuzzygym.leaderboard.render._markdown import budget_cells, budget_description

if TYPE_CHECKING:
    from fuzzygym.leaderboard.budget import BudgetData
    from fuzzygym.leaderboard.pareto import ParetoData

# A column of :func:`_numeric_table`: ``(header, tooltip, getter(row) -> (text, value),
# higher_is_better (None: no best marked), shaded, kind)``.
Column = tuple[str, str, Callable[[Row], tuple[str, float | None]], bool | None, bool, str]

_STYLE = """
:root { color-scheme: light; }
* { box-sizing: border-box; }
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0; color: #222;
       line-height: 1.4; }
header.page, main { max-width: 1600px; margin: 0 auto; padding: 0 1.5rem; }
header.page h1 { margin: 1rem 0 0.3rem; }
dl.header { display: grid; grid-template-columns: max-content 1fr; gap: 0.1rem 0.8rem; margin: 0.4rem 0;
            font-size: 14px; }
dl.header dt { color: #555; } dl.header dd { margin: 0; overflow-wrap: anywhere; }
p.legend { font-size: 14px; color: #444; margin: 0.4rem 0; }
nav.toc { position: sticky; top: 0; z-index: 2; background: #fff; border-bottom: 1px solid #ddd;
          padding: 0.4rem 1.5rem; display: flex; flex-wrap: wrap; gap: 0.3rem 0.5rem; font-size: 14px; }
nav.toc a { text-decoration: none; border: 1px solid #c8d1dc; border-radius: 1rem; padding: 0.1rem 0.6rem;
            color: #0b4f8a; white-space: nowrap; }
nav.toc a:hover, nav.toc a:focus { background: #eef4fb; }
section.task { border-top: 3px solid #0b4f8a; margin: 1.5rem 0 2.5rem; padding-top: 0.3rem;
               scroll-margin-top: 3rem; }
section.task h2 { margin: 0.3rem 0; white-space: nowrap; overflow-wrap: normal; }
section.task h3 { margin: 1.2rem 0 0.3rem; font-size: 1.05rem; }
section.task p.metric { margin: 0.2rem 0 0.6rem; color: #444; }
.pair { display: grid; grid-template-columns: minmax(0, max-content) minmax(340px, 1fr); gap: 1rem 1.5rem;
        align-items: start; }
.pair.solo { grid-template-columns: minmax(0, max-content); }
.scroll { overflow-x: auto; max-width: 100%; }
.figs { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 0.8rem; }
figure { margin: 0; min-width: 0; }
figure img { width: 100%; max-width: 720px; height: auto; border: 1px solid #ddd; display: block; }
figcaption { font-size: 13px; color: #555; }
.figs.pareto { grid-template-columns: minmax(0, 860px); margin-top: 0.6rem; }
.figs.pareto img { max-width: 860px; }
.boards { display: flex; flex-wrap: wrap; gap: 1.5rem; align-items: flex-start; }
table.leaderboard { border-collapse: collapse; margin: 0.3rem 0; font-size: 14px; }
table.leaderboard caption { text-align: left; font-weight: 600; padding: 0.2rem 0; }
table.leaderboard th, table.leaderboard td { border: 1px solid #ccc; padding: 3px 7px; white-space: nowrap; }
table.leaderboard th { background: #f0f0f0; cursor: pointer; user-select: none; }
table.leaderboard th[aria-sort="ascending"]::after { content: " \\25B2"; }
table.leaderboard th[aria-sort="descending"]::after { content: " \\25BC"; }
table.leaderboard td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.leaderboard tr:nth-child(even) td { background: #fafafa; }
table.leaderboard td.best { font-weight: 700; outline: 2px solid #1a7f37; outline-offset: -2px; }
table.leaderboard td.best::before { content: "\\2605\\00a0"; color: #1a7f37; font-weight: 400; }
table.leaderboard tr.ours td { background: #e8f1fb; }
@media (max-width: 900px) {
  header.page, main { padding: 0 0.6rem; }
  nav.toc { padding: 0.3rem 0.6rem; position: static; }
  .pair, .pair.solo { grid-template-columns: minmax(0, 1fr); }
  .figs { grid-template-columns: minmax(0, 1fr); }
  table.leaderboard { font-size: 13px; }
}
#images-ok, #no-alert, #no-errors, #dialogs, #page-errors { display: none; }
"""

# Runs first in <head>: records any alert/confirm/prompt instead of showing it (a headless
# browser would block on it), and records console errors, uncaught errors and failed resource
# loads, so that the page itself can say whether it rendered cleanly (#images-ok, #no-alert,
# #no-errors markers, added once everything has loaded).
_GUARD_JS = """
(function () {
  window.__dialogCalls = [];
  window.__pageErrors = [];
  ["alert", "confirm", "prompt"].forEach(function (name) {
    window[name] = function (msg) { window.__dialogCalls.push([name, String(msg)]); };
  });
  var original = console.error;
  console.error = function () {
    window.__pageErrors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    return original.apply(console, arguments);
  };
  window.addEventListener("error", function (ev) {
    var t = ev.target;
    if (t && t !== window && (t.src || t.href)) {
      window.__pageErrors.push("failed to load " + (t.src || t.href));
    } else {
      window.__pageErrors.push("uncaught: " + (ev.message || String(ev.error)));
    }
  }, true);
})();
"""

_SORT_JS = """
(function () {
  function cellValue(td) {
    var v = td.getAttribute("data-value");
    if (v === null) { return td.textContent.trim().toLowerCase(); }
    return v === "" ? null : parseFloat(v);
  }
  function sortBy(table, col, th) {
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    var asc = th.getAttribute("aria-sort") !== "ascending";
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (c) { c.removeAttribute("aria-sort"); });
    th.setAttribute("aria-sort", asc ? "ascending" : "descending");
    rows.sort(function (a, b) {
      var x = cellValue(a.cells[col]), y = cellValue(b.cells[col]);
      if (x === null && y === null) { return 0; }
      if (x === null) { return 1; }
      if (y === null) { return -1; }
      var r = (typeof x === "number" && typeof y === "number") ? x - y : String(x).localeCompare(String(y));
      return asc ? r : -r;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  }
  Array.prototype.forEach.call(document.querySelectorAll("table.sortable"), function (table) {
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, col) {
      th.addEventListener("click", function () { sortBy(table, col, th); });
      th.setAttribute("title", "click to sort");
    });
  });
  function marker(id, text) {
    if (document.getElementById(id)) { return; }
    var d = document.createElement("div");
    d.id = id; d.textContent = text; document.body.appendChild(d);
  }
  function check(last) {
    var imgs = document.images, ok = true;
    for (var i = 0; i < imgs.length; i++) {
      if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) { ok = false; }
    }
    if (ok) { marker("images-ok", "all " + imgs.length + " images loaded"); }
    if (ok || last) {
      if (window.__dialogCalls.length === 0) { marker("no-alert", "no dialog was opened"); }
      else { marker("dialogs", JSON.stringify(window.__dialogCalls)); }
      if (ok && window.__pageErrors.length === 0) { marker("no-errors", "no console or load errors"); }
      else { marker("page-errors", window.__pageErrors.join("\\n")); }
    }
    return ok;
  }
  window.addEventListener("load", function () { check(false); });
  var tries = 0;
  (function poll() {
    tries += 1;
    if (!check(tries >= 50) && tries < 50) { setTimeout(poll, 100); }
  })();
})();
"""


def _e(value: Any) -> str:
    return _html.escape(str(value), quote=True)


def _shade(value: float | None) -> str:
    """A background from red (0) through yellow to green (1) for a fraction."""
    if value is None:
        return ""
    hue = 120.0 * min(1.0, max(0.0, value))
    return f"background-color: hsl({hue:.0f}, 62%, 86%)"


def _td(
    text: str,
    value: float | None = None,
    numeric: bool = False,
    best: bool = False,
    shade: bool = False,
) -> str:
    if numeric:
        data = "" if value is None else repr(float(value))
        classes = "num best" if best else "num"
        extra = ' title="best in this column"' if best else ""
        if shade and value is not None:
            extra += f' style="{_shade(value)}"'
        return f'<td class="{classes}" data-value="{data}"{extra}>{_e(text)}</td>'
    return f"<td>{_e(text)}</td>"


def _img_src(src: str, base: Path, embed: bool) -> str:
    if not embed:
        return src
    data = (base / src).read_bytes() if not Path(src).is_absolute() else Path(src).read_bytes()
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def _anchor(task: str) -> str:
    safe = "".join(ch if ch.isalnum() or ch in "-_" else "-" for ch in task)
    return f"task-{safe}"


def _figure_html(fig_title: str, src: str, base: Path, embed: bool) -> str:
    url = _img_src(str(src), base, embed)
    img = f'<img src="{_e(url)}" alt="{_e(fig_title)}">'
    if not embed:
        img = f'<a href="{_e(url)}">{img}</a>'
    return f"<figure>{img}<figcaption>{_e(fig_title)}</figcaption></figure>"


def _numeric_table(
    task_rows: Sequence[Row],
    columns: Sequence[Column],
    classes: str,
    caption: str = "",
) -> list[str]:
    """A sortable table: text cells for controller and params, then ``columns`` of
    ``(header, tooltip, getter(row) -> (text, value), higher_is_better, shaded, kind)``;
    the best value of each numeric column is marked."""
    numeric = [c for c in columns if c[5] == "num"]
    flags = {c[0]: best_flags([c[2](row)[1] for row in task_rows], c[3]) for c in numeric if c[3] is not None}
    parts = [f'<div class="scroll"><table class="{classes}">']
    if caption:
        parts.append(f"<caption>{_e(caption)}</caption>")
    parts.append("<thead><tr>")
    parts.append('<th scope="col">controller</th><th scope="col">params</th>')
    for head, tip, *_ in columns:
        tooltip = f' title="{_e(tip)}"' if tip else ""
        parts.append(f'<th scope="col"{tooltip}>{_e(head)}</th>')
    parts.append("</tr></thead><tbody>")
    for i, row in enumerate(task_rows):
        cells = [_td(str(row.get("controller", ""))), _td(str(row.get("params", "")))]
        for head, _tip, getter, _higher, shaded, kind in columns:
            text, value = getter(row)
            if kind == "num":
                best = flags.get(head, [False] * len(task_rows))[i]
                cells.append(_td(text, value, True, best=best, shade=shaded))
            else:
                cells.append(_td(text))
        parts.append("<tr>" + "".join(cells) + "</tr>")
    parts.append("</tbody></table></div>")
    return parts


def _nested_getter(
    field: str, key: str, fmt: Callable[[Any], str]
) -> Callable[[Row], tuple[str, float | None]]:
    """The getter of a column showing ``row[field][key]`` (missing where either is)."""

    def getter(row: Row) -> tuple[str, float | None]:
        value = (row.get(field) or {}).get(key)
        return fmt(value), number(value)

    return getter


def _main_table(task_rows: Sequence[Row]) -> list[str]:
    metrics = metrics_of(task_rows)
    metric = metrics[0] if len(metrics) == 1 else "headline"
    higher = higher_is_better(metric)
    extras = keys_of(task_rows, "extra")

    columns: list[Column] = [
        (
            f"{metric} {ARROW_UP if higher else ARROW_DOWN}",
            f"headline metric, mean of the nominal seeds; {direction(metric)}",
            lambda row: (fmt_value(row.get("headline")), number(row.get("headline"))),
            higher if len(metrics) == 1 else None,
            False,
            "num",
        ),
        (
            "success",
            "share of the nominal seeds that succeed",
            lambda row: (fmt_percent(row.get("success")), number(row.get("success"))),
            True,
            True,
            "num",
        ),
        (
            "robustness",
            "mean over the robustness categories of the share of perturbed episodes that succeed",
            lambda row: (fmt_fraction(row.get("robustness")), number(row.get("robustness"))),
            True,
            True,
            "num",
        ),
    ]
    for key in extras:
        columns.append(
            (
                key,
                f"{key}, mean of the nominal seeds; {direction(key)}",
                _nested_getter("extra", key, fmt_value),
                higher_is_better(key),
                False,
                "num",
            )
        )
    (periods, periods_help), (cpu, cpu_help), (note, note_help) = COST_COLUMNS
    columns.append(
        (
            periods,
            periods_help,
            lambda row: (fmt_periods(row), number(row.get("periods"))),
            None,
            False,
            "num",
        )
    )
    columns.append(
        (cpu, cpu_help, lambda row: (fmt_cpu(row), number(row.get("cpu_seconds"))), None, False, "num")
    )
    columns.append((note, note_help, lambda row: (str(row.get("cost", "") or ""), None), None, False, "text"))
    return _numeric_table(task_rows, columns, "leaderboard sortable board")


def _robustness_table(task_rows: Sequence[Row]) -> list[str]:
    categories = keys_of(task_rows, "robustness_by_category")
    if not categories:
        return []
    columns: list[Column] = [
        (
            c,
            f"share of the {c} perturbations that succeed",
            _nested_getter("robustness_by_category", c, fmt_fraction),
            None,  # shaded, not starred: ties at 1.00 are the rule here, a star in each says nothing
            True,
            "num",
        )
        for c in categories
    ]
    return _numeric_table(task_rows, columns, "leaderboard sortable robustness")


def _engine_html(task_rows: Sequence[Row]) -> list[str]:
    moved_rows, levels = moved(task_rows)
    if not moved_rows:
        return []
    head = ["controller", "params", "analytic", *(h for level in levels for h in (level, "change"))]
    parts = [
        "<h3>Moved to another engine</h3>",
        "<p>The headline of seed 0 on the analytic plant and on its pymunk build, without and with"
        " joint friction, and the relative change.</p>",
        '<div class="scroll"><table class="leaderboard sortable engine"><thead><tr>',
        "".join(f'<th scope="col">{_e(h)}</th>' for h in head) + "</tr></thead><tbody>",
    ]
    for row in moved_rows:
        engine = row["engine"]
        base = (engine.get("analytic") or {}).get("headline")
        cells = [_td(str(row.get(k, ""))) for k in ("controller", "params")]
        cells.append(_td(fmt_value(base), number(base), True))
        for level in levels:
            value = (engine.get(level) or {}).get("headline")
            held = "" if (engine.get(level) or {}).get("success") else " (fails)"
            cells += [_td(fmt_value(value) + held, number(value), True), _td(relative_change(base, value))]
        parts.append("<tr>" + "".join(cells) + "</tr>")
    parts.append("</tbody></table></div>")
    return parts


def _pareto_html(sections: Sequence[ParetoData], base: Path, embed: bool) -> list[str]:
    """Per set of worlds a task's robust studies used: what the plot shows, the marked rows'
    table (headline, robustness on the study's worlds, on unseen worlds, on the suite) beside the
    plot."""

    parts: list[str] = []
    for data in sections:
        rows = [dataclasses.asdict(m) for m in data.marks]

        def field(key: str, fmt: Callable[[Any], str]) -> Callable[[Row], tuple[str, float | None]]:
            return lambda row: (fmt(row.get(key)), number(row.get(key)))

        columns: list[Column] = [
            (
                "kind",
                "paper, tuned, classical or learned",
                lambda row: (str(row["kind"]), None),
                None,
                False,
                "text",
            ),
            (
                f"nominal {data.metric} {ARROW_UP if data.higher_is_better else ARROW_DOWN}",
                f"the nominal episode of seed {data.seed}, as a trial of the study; {direction(data.metric)}",
                field("headline", fmt_value),
                data.higher_is_better,
                False,
                "num",
            ),
            (
                f"study's {data.worlds} worlds",
                "robustness on the study's worlds: per category the share of successful episodes, their mean",
                field("robustness", fmt_fraction),
                True,
                True,
                "num",
            ),
            (
                f"{data.unseen_worlds} unseen worlds",
                f"robustness on worlds drawn from seed {data.unseen_seed}, which no study saw",
                field("unseen", fmt_fraction),
                True,
                True,
                "num",
            ),
            (
                "suite",
                "robustness on the board's suite (its robustness column, the suite's levels)",
                field("suite", fmt_fraction),
                True,
                True,
                "num",
            ),
            ("note", "", lambda row: (str(row.get("note") or ""), None), None, False, "text"),
        ]
        title = f"{data.task}: nominal {data.metric} vs robustness"
        parts.append(f'<h3 class="pareto">Nominal {_e(data.metric)} vs robustness: the robust studies</h3>')
        parts.append(f'<p class="pareto">{_e(describe(data))}</p>')
        parts.append(
            '<p class="legend">Robustness (the share of successes per category, their mean) of'
            " each row on the study's worlds, on unseen worlds and on the board's suite.</p>"
        )
        parts += _numeric_table(rows, columns, "leaderboard sortable pareto")
        if data.figure:  # below the table: the plot's legend needs the width
            parts += ['<div class="figs pareto">', _figure_html(title, data.figure, base, embed), "</div>"]
    return parts


def _budget_html(data: BudgetData | None, base: Path, embed: bool) -> list[str]:
    """The one-axis comparison of tuning and training: what it shows, its table, its plot."""
    if data is None:
        return []

    head, body = budget_cells(data)
    parts = [
        '<h3 class="pareto">One axis: what tuning and training reached for the periods they simulated</h3>',
        f'<p class="pareto">{_e(budget_description(data))}</p>',
        '<div class="scroll"><table class="leaderboard budget"><thead><tr>',
        "".join(f"<th>{_e(h)}</th>" for h in head),
        "</tr></thead><tbody>",
    ]
    parts += ["<tr>" + "".join(f"<td>{_e(cell)}</td>" for cell in row) + "</tr>" for row in body]
    parts.append("</tbody></table></div>")
    if data.figure:
        title = f"{data.task}: robustness against simulated periods"
        parts += ['<div class="figs pareto">', _figure_html(title, data.figure, base, embed), "</div>"]
    return parts


def _published_html(task_rows: Sequence[Row], published: Mapping[str, Mapping[str, float]]) -> list[str]:
    parts = [
        "<h3>RealAIGym Pendubot: published scores beside ours</h3>",
        "<p>Higher is better; our rows are shaded blue.</p>",
        '<div class="boards">',
    ]
    for version, board in published.items():
        entries = ranking(task_rows, version, board)
        source = board_source(version, board)
        parts.append(
            '<div class="scroll"><table class="leaderboard sortable published">'
            f"<caption>score {_e(version)}"
            + (f"<br><small>{_e(source)}</small>" if source else "")
            + "</caption>"
        )
        parts.append(
            '<thead><tr><th scope="col">rank</th><th scope="col">controller</th><th scope="col">score</th>'
            '<th scope="col">source</th></tr></thead><tbody>'
        )
        for rank, (score, name, src) in enumerate(entries, 1):
            cls = ' class="ours"' if src == "ours" else ""
            parts.append(
                f"<tr{cls}>"
                + _td(str(rank), rank, True)
                + _td(name)
                + _td(f"{score:.3f}", score, True)
                + _td(src)
                + "</tr>"
            )
        parts.append("</tbody></table></div>")
    parts.append("</div>")
    return parts


def _robustness_html(task_rows: Sequence[Row], board: Any) -> list[str]:
    """A published robustness board with our rows that carry its score ranked among it."""
    parts = [
        f"<h3>RealAIGym Pendubot {_e(board.name)}: the published board beside ours</h3>",
        f"<p>Higher is better; {_e(robustness_success_text(board))}; our protocol run has seed 0;"
        " our rows are shaded blue.</p>",
        '<div class="scroll"><table class="leaderboard sortable published">'
        f"<caption>{_e(board.name)}<br><small>{_e(robustness_source(board))}</small></caption>",
        '<thead><tr><th scope="col">rank</th><th scope="col">controller</th>'
        + "".join(f'<th scope="col">{_e(c)}</th>' for c in robustness_columns(board))
        + '<th scope="col">overall</th><th scope="col">source</th></tr></thead><tbody>',
    ]
    for rank, (score, name, percent, src) in enumerate(robustness_ranking(task_rows, board), 1):
        cls = ' class="ours"' if src == "ours" else ""
        parts.append(
            f"<tr{cls}>"
            + _td(str(rank), rank, True)
            + _td(name)
            + "".join(_td("-" if p is None else f"{p:.1f}", p, True) for p in percent)
            + _td(f"{score:.3f}", score, True)
            + _td(src)
            + "</tr>"
        )
    parts.append("</tbody></table></div>")
    return parts


def html(
    rows: Sequence[Row],
    header: Mapping[str, Any] | None,
    figures: Mapping[str, str] | None,
    path: str | Path,
    published: Mapping[str, Mapping[str, float]] | None = None,
    embed: bool = False,
    title: str = "fuzzygym leaderboard",
    pareto: Mapping[str, Sequence[ParetoData]] | None = None,
    budget: Mapping[str, BudgetData] | None = None,
) -> str:
    """Write the leaderboard as one static HTML page to ``path`` and return the path.

    One section per task, reached from a bar of links at the top: its table (headline,
    success, robustness, peer scores, cost) with its figures beside it, its robustness by
    category beside the robustness figure, what it loses on another engine, and for a task
    that declares a RealAIGym board among its ``peer_scores`` that published board (``published``,
    default :data:`~leaderboard.realaigym.PUBLISHED_SCORES`) with our scores ranked among it, and
    for a task scored on RealAIGym's robustness_v2 that board with our rows ranked among it. The
    best value of each column is marked (bold, a star, ``class="best"``); success and
    robustness cells are shaded from red (0) to green (1). Narrow screens get one column,
    wide tables scroll inside their box, not the page.

    ``figures`` maps a title to a PNG path relative to the page (``embed=True`` inlines them as
    data URIs instead); a title starting with ``"<task>: "`` goes to that task's section (one
    naming "robustness" beside the robustness table), the rest to "Other figures". Tables sort
    on a header click (inline script, no external resources). Every string that comes from
    the rows, the header or ``figures`` is escaped.

    ``pareto`` (task -> :class:`~fuzzygym.leaderboard.pareto.ParetoData` of its robust studies,
    ``figure`` the plot's path relative to the page) adds to that task's section the marked
    rows' table beside the Pareto plot; a task without one has none. ``budget`` (task ->
    :class:`~fuzzygym.leaderboard.budget.BudgetData`) adds the one-axis comparison of tuning and
    training, its table and plot.
    """
    path = Path(path)
    header = header or {}
    published = PUBLISHED_SCORES if published is None else published
    tasks = tasks_of(rows)
    per_task, other_figures = figures_by_task(figures, tasks)

    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<script>{_GUARD_JS}</script>",
        '<link rel="icon" href="data:,">',
        f"<title>{_e(title)}</title>",
        f"<style>{_STYLE}</style>",
        "</head>",
        "<body>",
        '<header class="page">',
        f"<h1>{_e(title)}</h1>",
        '<dl class="header">',
    ]
    for key, value in header.items():
        parts.append(f"<dt>{_e(str(key).replace('_', ' '))}</dt><dd><code>{_e(value)}</code></dd>")
    parts += [
        "</dl>",
        '<p class="legend">One section per task. <b>\u2605 Bold, outlined</b>: the best value of a column'
        " of the task's table (ties all marked). Success and robustness are shaded from red (0) to"
        " green (1). Click a column header to sort, a figure to open it.</p>",
        "</header>",
    ]
    if tasks:
        parts.append('<nav class="toc" aria-label="tasks">')
        parts += [f'<a href="#{_anchor(t)}">{_e(t)}</a>' for t in tasks]
        parts.append("</nav>")
    parts.append("<main>")
    for task in tasks:
        task_rows = rows_of_task(rows, task)
        metrics = metrics_of(task_rows)
        figs = per_task[task]
        rob_figs = {t: s for t, s in figs.items() if "robustness" in t.lower()}
        main_figs = {t: s for t, s in figs.items() if t not in rob_figs}
        parts.append(f'<section class="task" id="{_anchor(task)}" data-task="{_e(task)}">')
        parts.append(f"<h2>{_e(task)}</h2>")
        described = ", ".join(f"{_e(m)} ({direction(m)})" for m in metrics)
        parts.append(
            f'<p class="metric">{len(task_rows)} row{"s" if len(task_rows) != 1 else ""};'
            f" headline metric: {described}.</p>"
        )
        parts.append(f'<div class="pair{"" if main_figs else " solo"}">')
        parts += _main_table(task_rows)
        if main_figs:
            parts.append('<div class="figs">')
            parts += [_figure_html(t, s, path.parent, embed) for t, s in main_figs.items()]
            parts.append("</div>")
        parts.append("</div>")
        robustness = _robustness_table(task_rows)
        if robustness or rob_figs:
            parts.append("<h3>Robustness by category</h3>")
            parts.append(f'<div class="pair{"" if rob_figs else " solo"}">')
            parts += robustness or ["<p>No robustness suite was run.</p>"]
            if rob_figs:
                parts.append('<div class="figs">')
                parts += [_figure_html(t, s, path.parent, embed) for t, s in rob_figs.items()]
                parts.append("</div>")
            parts.append("</div>")
        parts += _pareto_html((pareto or {}).get(task) or [], path.parent, embed)
        parts += _budget_html((budget or {}).get(task), path.parent, embed)
        parts += _engine_html(task_rows)
        boards = published_boards(task, published)
        if boards:
            parts += _published_html(task_rows, boards)
        board = robustness_board(task)
        if board is not None:
            parts += _robustness_html(task_rows, board)
        parts.append("</section>")
    if other_figures:
        parts.append('<section class="other-figures" id="other-figures"><h2>Other figures</h2>')
        parts.append('<div class="figs">')
        parts += [_figure_html(t, s, path.parent, embed) for t, s in other_figures.items()]
        parts.append("</div></section>")
    parts += ["</main>", f"<script>{_SORT_JS}</script>", "</body>", "</html>"]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("\n".join(parts) + "\n", encoding="utf-8")
    except OSError as exc:
        where = f" ({exc.filename})" if exc.filename and str(exc.filename) != str(path) else ""
        reason = f"{exc.strerror or exc}{where}"
        raise ValueError(f"cannot write the HTML page to {str(path)!r}: {reason}") from exc
    return str(path)
