"""Render leaderboard rows: a terminal table (rich), Markdown, a static HTML page, JSON.

A row is a dict::

    {"controller": str, "params": str, "task": str, "headline_metric": str,
     "headline": float | None, "success": float, "robustness": float | None,
     "robustness_by_category": {category: float}, "cost": str, "extra": {str: float}}

and a header ``{"command": str, "code_version": str, "date": str}``.

The HTML page loads nothing from outside (no CDN, no fonts): its style and its small sorter
script are inline, the figures are ``<img>`` with paths relative to the page (or data URIs
with ``embed=True``). Everything that comes from a row or the header is escaped with
:func:`html.escape`; in Markdown, ``|``, backticks and angle brackets in names are escaped.
"""

from __future__ import annotations

import base64
import html as _html
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fuzzygym.leaderboard.realaigym import PUBLISHED_SCORES

Row = Mapping[str, Any]
REALAIGYM_TASK = "realaigym-pendubot"


# --- formatting ------------------------------------------------------------------------------


def _number(value: Any) -> float | None:
    """``value`` as a finite float, or ``None``."""
    if value is None or isinstance(value, bool):
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def fmt_value(value: Any, digits: int = 4) -> str:
    x = _number(value)
    if x is None:
        return "-" if value is None or isinstance(value, (int, float)) else str(value)
    return f"{x:.{digits}g}"


def fmt_fraction(value: Any) -> str:
    x = _number(value)
    return "-" if x is None else f"{x:.2f}"


def fmt_percent(value: Any) -> str:
    x = _number(value)
    return "-" if x is None else f"{100 * x:.0f}%"


def tasks_of(rows: Sequence[Row]) -> list[str]:
    """The rows' tasks in order of first appearance."""
    seen: list[str] = []
    for row in rows:
        task = str(row.get("task", ""))
        if task not in seen:
            seen.append(task)
    return seen


def _keys(rows: Sequence[Row], field: str) -> list[str]:
    keys: list[str] = []
    for row in rows:
        for key in row.get(field) or {}:
            if str(key) not in keys:
                keys.append(str(key))
    return keys


def higher_is_better(metric: Any) -> bool:
    """Scores (``score_v1``, ``score_v2``, ``success``, ...) rank descending, costs (errors,
    times, energies) ascending."""
    return str(metric).startswith("score") or str(metric) in ("success", "robustness", "reward", "return")


def _sorted(rows: Sequence[Row]) -> list[Row]:
    """Rows by task (first appearance), then best headline first (missing last)."""
    order = {t: i for i, t in enumerate(tasks_of(rows))}

    def key(row: Row):
        h = _number(row.get("headline"))
        if h is not None and higher_is_better(row.get("headline_metric")):
            h = -h
        return (order[str(row.get("task", ""))], h is None, h if h is not None else 0.0)

    return sorted(rows, key=key)


# --- terminal ----------------------------------------------------------------------------------


def table(rows: Sequence[Row], task: str | None = None, console: Any = None, title: str | None = None):
    """Print the rows (those of ``task`` when given) as a rich table; returns the
    :class:`rich.table.Table`. Cell text is passed as :class:`rich.text.Text`, so names with
    ``[`` markup are shown literally."""
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    selected = [r for r in rows if task is None or r.get("task") == task]
    extras = _keys(selected, "extra")
    out = Table(title=title or ("Leaderboard" + (f" - {task}" if task else "")), show_lines=False)
    columns = ["task", "controller", "params", "metric", "headline", "success", "robustness", "cost"]
    for name in columns + extras:
        justify = "right" if name in ("headline", "success", "robustness") or name in extras else "left"
        out.add_column(Text(name), justify=justify)
    for row in _sorted(selected):
        cells = [
            str(row.get("task", "")),
            str(row.get("controller", "")),
            str(row.get("params", "")),
            str(row.get("headline_metric", "")),
            fmt_value(row.get("headline")),
            fmt_percent(row.get("success")),
            fmt_fraction(row.get("robustness")),
            str(row.get("cost", "") or ""),
        ] + [fmt_value((row.get("extra") or {}).get(k)) for k in extras]
        out.add_row(*(Text(c) for c in cells))
    (console or Console()).print(out)
    return out


# --- Markdown ----------------------------------------------------------------------------------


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
        entries = [(float(score), str(name), "published") for name, score in board.items()]
        for row in task_rows:
            score = _number((row.get("extra") or {}).get(f"score_{version}"))
            if score is not None:
                entries.append((score, f"{row.get('controller', '')} ({row.get('params', '')})", "ours"))
        entries.sort(key=lambda e: -e[0])
        lines += ["", f"RealAIGym score {md_escape(version)} (higher is better), published and ours:", ""]
        lines += _md_table(
            ["rank", "controller", "score", "source"],
            [
                [str(i + 1), md_escape(name), f"{score:.3f}", src]
                for i, (score, name, src) in enumerate(entries)
            ],
        )
    return lines


def markdown(
    rows: Sequence[Row],
    header: Mapping[str, Any] | None = None,
    published: Mapping[str, Mapping[str, float]] | None = None,
) -> str:
    """The leaderboard as Markdown: the header, then one section per task. The
    ``realaigym-pendubot`` section also ranks the published RealAIGym scores (``published``,
    by default :data:`~leaderboard.realaigym.PUBLISHED_SCORES`) beside ours (``extra``'s
    ``score_v1`` / ``score_v2``)."""
    published = PUBLISHED_SCORES if published is None else published
    header = header or {}
    lines = ["# fuzzygym leaderboard", ""]
    for key in ("command", "code_version", "date"):
        if key in header:
            lines.append(f"- {key.replace('_', ' ')}: `{str(header[key]).replace('`', chr(39))}`")
    for key, value in header.items():
        if key not in ("command", "code_version", "date"):
            lines.append(f"- {md_escape(key)}: {md_escape(value)}")
    for task in tasks_of(rows):
        task_rows = _sorted([r for r in rows if str(r.get("task", "")) == task])
        categories = _keys(task_rows, "robustness_by_category")
        extras = _keys(task_rows, "extra")
        metrics = sorted({str(r.get("headline_metric", "")) for r in task_rows})
        lines += ["", f"## {md_escape(task)}", ""]
        if metrics:
            described = [
                f"{md_escape(m)} ({'higher' if higher_is_better(m) else 'lower'} is better)" for m in metrics
            ]
            lines += [f"Headline metric: {', '.join(described)}.", ""]
        head = ["controller", "params", "metric", "headline", "success", "robustness"]
        head += [f"rob. {md_escape(c)}" for c in categories] + [md_escape(e) for e in extras] + ["cost"]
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
                + [md_escape(row.get("cost", "") or "")]
            )
        lines += _md_table(head, body)
        lines += _engine_section(task_rows)
        if task == REALAIGYM_TASK and published:
            lines += _published_section(task_rows, published)
    return "\n".join(lines) + "\n"


def _engine_section(task_rows: Sequence[Row]) -> list[str]:
    """What each row loses when the plant moves to the pymunk engine (seed 0 of each)."""
    moved = [row for row in task_rows if row.get("engine")]
    if not moved:
        return []
    levels = sorted({level for row in moved for level in row["engine"] if level != "analytic"})
    head = ["controller", "params", "analytic"]
    for level in levels:
        head += [md_escape(level), "change"]
    head.append("success (" + " / ".join(["analytic", *levels]) + ")")
    body = []
    for row in moved:
        engine = row["engine"]
        base = (engine.get("analytic") or {}).get("headline")
        cells = [md_escape(row.get("controller", "")), md_escape(row.get("params", "")), fmt_value(base)]
        for level in levels:
            value = (engine.get(level) or {}).get("headline")
            cells += [fmt_value(value), _relative_change(base, value)]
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
    ] + _md_table(head, body)


def _relative_change(base: Any, value: Any) -> str:
    try:
        base, value = float(base), float(value)
    except (TypeError, ValueError):
        return ""
    if not (math.isfinite(base) and math.isfinite(value)) or base == 0:
        return ""
    return f"{100.0 * (value - base) / abs(base):+.1f} %"


# --- JSON --------------------------------------------------------------------------------------


def _jsonable(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return value
    x = _number(value)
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


# --- HTML --------------------------------------------------------------------------------------

_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em; color: #222; }
table.leaderboard { border-collapse: collapse; margin: 1em 0; font-size: 14px; }
table.leaderboard th, table.leaderboard td { border: 1px solid #ccc; padding: 4px 8px; }
table.leaderboard th { background: #f0f0f0; cursor: pointer; user-select: none; }
table.leaderboard th[aria-sort="ascending"]::after { content: " \\25B2"; }
table.leaderboard th[aria-sort="descending"]::after { content: " \\25BC"; }
table.leaderboard td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.leaderboard tr:nth-child(even) td { background: #fafafa; }
figure { display: inline-block; margin: 1em; vertical-align: top; }
figure img { max-width: 640px; border: 1px solid #ddd; }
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


def _td(text: str, value: float | None = None, numeric: bool = False) -> str:
    if numeric:
        data = "" if value is None else repr(float(value))
        return f'<td class="num" data-value="{data}">{_e(text)}</td>'
    return f"<td>{_e(text)}</td>"


def _img_src(src: str, base: Path, embed: bool) -> str:
    if not embed:
        return src
    data = (base / src).read_bytes() if not Path(src).is_absolute() else Path(src).read_bytes()
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def html(
    rows: Sequence[Row],
    header: Mapping[str, Any] | None,
    figures: Mapping[str, str] | None,
    path: str | Path,
    published: Mapping[str, Mapping[str, float]] | None = None,
    embed: bool = False,
    title: str = "fuzzygym leaderboard",
) -> str:
    """Write the leaderboard as one static HTML page to ``path`` and return the path.

    ``figures`` maps a title to a PNG path relative to the page (``embed=True`` inlines them as
    data URIs instead). The table sorts on a header click (inline script, no external
    resources). The RealAIGym published scores (``published``, default
    :data:`~leaderboard.realaigym.PUBLISHED_SCORES`) are listed when a ``realaigym-pendubot``
    row is present. Every string that comes from the rows, the header or ``figures`` is escaped.
    """
    path = Path(path)
    header = header or {}
    figures = figures or {}
    published = PUBLISHED_SCORES if published is None else published
    categories = _keys(rows, "robustness_by_category")
    extras = _keys(rows, "extra")

    head_cells = ["task", "controller", "params", "metric", "headline", "success", "robustness"]
    head_cells += [f"rob. {c}" for c in categories] + extras + ["cost"]
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        f"<script>{_GUARD_JS}</script>",
        '<link rel="icon" href="data:,">',
        f"<title>{_e(title)}</title>",
        f"<style>{_STYLE}</style>",
        "</head>",
        "<body>",
        f"<h1>{_e(title)}</h1>",
        '<dl class="header">',
    ]
    for key, value in header.items():
        parts.append(f"<dt>{_e(str(key).replace('_', ' '))}</dt><dd><code>{_e(value)}</code></dd>")
    parts += ["</dl>", '<table class="leaderboard sortable" id="leaderboard">', "<thead><tr>"]
    parts += [f'<th scope="col">{_e(c)}</th>' for c in head_cells]
    parts += ["</tr></thead>", "<tbody>"]
    for row in _sorted(rows):
        by_cat = row.get("robustness_by_category") or {}
        extra = row.get("extra") or {}
        cells = [
            _td(str(row.get("task", ""))),
            _td(str(row.get("controller", ""))),
            _td(str(row.get("params", ""))),
            _td(str(row.get("headline_metric", ""))),
            _td(fmt_value(row.get("headline")), _number(row.get("headline")), True),
            _td(fmt_percent(row.get("success")), _number(row.get("success")), True),
            _td(fmt_fraction(row.get("robustness")), _number(row.get("robustness")), True),
        ]
        cells += [_td(fmt_fraction(by_cat.get(c)), _number(by_cat.get(c)), True) for c in categories]
        cells += [_td(fmt_value(extra.get(k)), _number(extra.get(k)), True) for k in extras]
        cells.append(_td(str(row.get("cost", "") or "")))
        parts.append("<tr>" + "".join(cells) + "</tr>")
    parts += ["</tbody>", "</table>"]

    if published and any(str(r.get("task")) == REALAIGYM_TASK for r in rows):
        parts.append("<h2>RealAIGym Pendubot: published scores beside ours</h2>")
        rg_rows = [r for r in rows if str(r.get("task")) == REALAIGYM_TASK]
        for version, board in published.items():
            entries = [(float(s), str(n), "published") for n, s in board.items()]
            for row in rg_rows:
                score = _number((row.get("extra") or {}).get(f"score_{version}"))
                if score is not None:
                    entries.append((score, f"{row.get('controller', '')} ({row.get('params', '')})", "ours"))
            entries.sort(key=lambda e: -e[0])
            parts.append(
                f'<table class="leaderboard sortable published"><caption>score {_e(version)}</caption>'
            )
            parts.append("<thead><tr><th>controller</th><th>score</th><th>source</th></tr></thead><tbody>")
            for score, name, src in entries:
                parts.append("<tr>" + _td(name) + _td(f"{score:.3f}", score, True) + _td(src) + "</tr>")
            parts.append("</tbody></table>")

    moved = [r for r in rows if r.get("engine")]
    if moved:
        parts.append("<h2>Moved to another engine</h2>")
        parts.append(
            "<p>The headline of seed 0 on the analytic plant and on its pymunk build, without and with"
            " joint friction, and the relative change.</p>"
        )
        levels = sorted({level for r in moved for level in r["engine"] if level != "analytic"})
        head = ["task", "controller", "params", "analytic"]
        for level in levels:
            head += [level, "change"]
        parts.append('<table class="leaderboard sortable engine"><thead><tr>')
        parts.append("".join(f"<th>{_e(h)}</th>" for h in head) + "</tr></thead><tbody>")
        for row in _sorted(moved):
            engine = row["engine"]
            base = (engine.get("analytic") or {}).get("headline")
            cells = [_td(str(row.get(k, ""))) for k in ("task", "controller", "params")]
            cells.append(_td(fmt_value(base), _number(base), True))
            for level in levels:
                value = (engine.get(level) or {}).get("headline")
                held = "" if (engine.get(level) or {}).get("success") else " (fails)"
                cells += [
                    _td(fmt_value(value) + held, _number(value), True),
                    _td(_relative_change(base, value)),
                ]
            parts.append("<tr>" + "".join(cells) + "</tr>")
        parts.append("</tbody></table>")

    if figures:
        parts.append("<h2>Figures</h2>")
        for fig_title, src in figures.items():
            parts.append(
                f'<figure><img src="{_e(_img_src(str(src), path.parent, embed))}" alt="{_e(fig_title)}">'
                f"<figcaption>{_e(fig_title)}</figcaption></figure>"
            )
    parts += [f"<script>{_SORT_JS}</script>", "</body>", "</html>"]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(parts) + "\n", encoding="utf-8")
    return str(path)


__all__ = ["html", "json_rows", "markdown", "md_escape", "table"]
