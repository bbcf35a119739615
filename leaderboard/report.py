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
ARROW_UP, ARROW_DOWN = "\u2191", "\u2193"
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


def _direction(metric: Any) -> str:
    return "higher is better" if higher_is_better(metric) else "lower is better"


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
        task_rows = _sorted([r for r in selected if str(r.get("task", "")) == name])
        extras = _keys(task_rows, "extra")
        metrics = sorted({str(r.get("headline_metric", "")) for r in task_rows})
        caption = ", ".join(f"{m} ({_direction(m)})" for m in metrics)
        heading = f"{title} - {name}" if title else name
        out = Table(title=Text(f"{heading}: {caption}" if caption else heading), padding=(0, 1))
        names = [str(r.get(k, "")) for r in task_rows for k in ("controller", "params")]
        widest = max((len(n) for n in names), default=1)
        for column in ("controller", "params"):
            width = max([len(column)] + [len(str(r.get(column, ""))) for r in task_rows])
            out.add_column(Text(column), no_wrap=True, min_width=min(width, widest))
        for column in ["headline", "success", "robust.", *extras]:
            out.add_column(Text(column), justify="right", overflow="fold")
        out.add_column(Text("cost"), overflow="fold")
        for row in task_rows:
            cells = [
                str(row.get("controller", "")),
                str(row.get("params", "")),
                fmt_value(row.get("headline")),
                fmt_percent(row.get("success")),
                fmt_fraction(row.get("robustness")),
            ] + [fmt_value((row.get("extra") or {}).get(k)) for k in extras]
            cells.append(str(row.get("cost", "") or ""))
            out.add_row(*(Text(c) for c in cells))
        console.print(out)
        tables.append(out)
    return tables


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


def _ranking(task_rows: Sequence[Row], version: str, board: Mapping[str, float]) -> list[tuple]:
    """``(score, name, "published" | "ours")`` of one RealAIGym board and our rows, best first."""
    entries = [(float(score), str(name), "published") for name, score in board.items()]
    for row in task_rows:
        score = _number((row.get("extra") or {}).get(f"score_{version}"))
        if score is not None:
            entries.append((score, f"{row.get('controller', '')} ({row.get('params', '')})", "ours"))
    return sorted(entries, key=lambda e: -e[0])


def _published_section(task_rows: Sequence[Row], published: Mapping[str, Mapping[str, float]]) -> list[str]:
    """Per RealAIGym score version, the published scores and ours in one ranking."""
    lines: list[str] = []
    for version, board in published.items():
        entries = _ranking(task_rows, version, board)
        lines += ["", f"RealAIGym score {md_escape(version)} (higher is better), published and ours:", ""]
        lines += _md_table(
            ["rank", "controller", "score", "source"],
            [
                [str(i + 1), md_escape(name), f"{score:.3f}", src]
                for i, (score, name, src) in enumerate(entries)
            ],
        )
    return lines


def figures_by_task(figures: Mapping[str, str] | None, tasks: Sequence[str]) -> tuple[dict, dict]:
    """Split ``figures`` (title -> path) into ``{task: {title: path}}``, by the ``"<task>: "``
    prefix of each title, and the rest (figures of no task)."""
    per_task: dict[str, dict[str, str]] = {t: {} for t in tasks}
    rest: dict[str, str] = {}
    for fig_title, src in (figures or {}).items():
        task = next((t for t in tasks if str(fig_title).startswith(f"{t}:")), None)
        (per_task[task] if task is not None else rest)[str(fig_title)] = str(src)
    return per_task, rest


def _md_image(fig_title: str, src: str) -> str:
    alt = str(fig_title).replace("[", "(").replace("]", ")").replace("\n", " ")
    return f"![{alt}]({str(src).replace(' ', '%20').replace(')', '%29')})"


def markdown(
    rows: Sequence[Row],
    header: Mapping[str, Any] | None = None,
    published: Mapping[str, Mapping[str, float]] | None = None,
    figures: Mapping[str, str] | None = None,
) -> str:
    """The leaderboard as Markdown: the header, then one section per task. The
    ``realaigym-pendubot`` section also ranks the published RealAIGym scores (``published``,
    by default :data:`~leaderboard.realaigym.PUBLISHED_SCORES`) beside ours (``extra``'s
    ``score_v1`` / ``score_v2``). ``figures`` (title -> path) whose title starts with
    ``"<task>: "`` close that task's section; the others follow under "Figures"."""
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
        for fig_title, src in per_task[task].items():
            lines += ["", _md_image(fig_title, src)]
    if other_figures:
        lines += ["", "## Figures"]
        for fig_title, src in other_figures.items():
            lines += ["", _md_image(fig_title, src)]
    return "\n".join(lines) + "\n"


def _moved(task_rows: Sequence[Row]) -> tuple[list[Row], list[str]]:
    """The rows measured on another engine too, and those engines' levels (pymunk, ...)."""
    moved = [row for row in task_rows if row.get("engine")]
    return moved, sorted({level for row in moved for level in row["engine"] if level != "analytic"})


def _engine_section(task_rows: Sequence[Row]) -> list[str]:
    """What each row loses when the plant moves to the pymunk engine (seed 0 of each)."""
    moved, levels = _moved(task_rows)
    if not moved:
        return []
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


BOARD_FORMAT = "fuzzygym-leaderboard"


def board_json(rows: Sequence[Row], header: Mapping[str, Any]) -> str:
    """The committed board as data: ``{"format", "version", "header", "rows"}``, the rows as
    :func:`json_rows` writes them (``show`` reads it back with :func:`load_board`)."""
    data = {
        "format": BOARD_FORMAT,
        "version": 1,
        "header": _jsonable(dict(header)),
        "rows": _jsonable(list(rows)),
    }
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


# --- HTML --------------------------------------------------------------------------------------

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


def best_flags(values: Sequence[float | None], higher: bool) -> list[bool]:
    """Which of ``values`` equal the column's best (all ties marked); none when fewer than two
    values are numbers or every number is the same (nothing stands out)."""
    numbers = [v for v in values if v is not None]
    if len(numbers) < 2 or max(numbers) - min(numbers) <= 1e-12 * max(1.0, abs(max(numbers))):
        return [False] * len(values)
    target = max(numbers) if higher else min(numbers)
    tol = 1e-12 * max(1.0, abs(target))
    return [v is not None and abs(v - target) <= tol for v in values]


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
    columns: Sequence[tuple[str, str, Any, bool, bool, str]],
    classes: str,
    caption: str = "",
) -> list[str]:
    """A sortable table: text cells for controller and params, then ``columns`` of
    ``(header, tooltip, getter(row) -> (text, value), higher_is_better, shaded, kind)``;
    the best value of each numeric column is marked."""
    numeric = [c for c in columns if c[5] == "num"]
    flags = {
        c[0]: best_flags([c[2](row)[1] for row in task_rows], c[3]) for c in numeric if c[3] is not None
    }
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


def _main_table(task_rows: Sequence[Row]) -> list[str]:
    metrics = sorted({str(r.get("headline_metric", "")) for r in task_rows})
    metric = metrics[0] if len(metrics) == 1 else "headline"
    higher = higher_is_better(metric)
    extras = _keys(task_rows, "extra")

    columns = [
        (
            f"{metric} {ARROW_UP if higher else ARROW_DOWN}",
            f"headline metric, mean of the nominal seeds; {_direction(metric)}",
            lambda row: (fmt_value(row.get("headline")), _number(row.get("headline"))),
            higher if len(metrics) == 1 else None,
            False,
            "num",
        ),
        (
            "success",
            "share of the nominal seeds that succeed",
            lambda row: (fmt_percent(row.get("success")), _number(row.get("success"))),
            True,
            True,
            "num",
        ),
        (
            "robustness",
            "mean over the robustness categories of the share of perturbed episodes that succeed",
            lambda row: (fmt_fraction(row.get("robustness")), _number(row.get("robustness"))),
            True,
            True,
            "num",
        ),
    ]
    for key in extras:
        columns.append(
            (
                key,
                f"{key}, mean of the nominal seeds; {_direction(key)}",
                lambda row, k=key: (
                    fmt_value((row.get("extra") or {}).get(k)),
                    _number((row.get("extra") or {}).get(k)),
                ),
                higher_is_better(key),
                False,
                "num",
            )
        )
    cost = ("cost", "what the set cost to find", lambda row: (str(row.get("cost", "") or ""), None))
    columns.append((*cost, None, False, "text"))
    return _numeric_table(task_rows, columns, "leaderboard sortable board")


def _robustness_table(task_rows: Sequence[Row]) -> list[str]:
    categories = _keys(task_rows, "robustness_by_category")
    if not categories:
        return []
    columns = [
        (
            c,
            f"share of the {c} perturbations that succeed",
            lambda row, c=c: (
                fmt_fraction((row.get("robustness_by_category") or {}).get(c)),
                _number((row.get("robustness_by_category") or {}).get(c)),
            ),
            None,  # shaded, not starred: ties at 1.00 are the rule here, a star in each says nothing
            True,
            "num",
        )
        for c in categories
    ]
    return _numeric_table(task_rows, columns, "leaderboard sortable robustness")


def _engine_html(task_rows: Sequence[Row]) -> list[str]:
    moved, levels = _moved(task_rows)
    if not moved:
        return []
    head = ["controller", "params", "analytic", *(h for level in levels for h in (level, "change"))]
    parts = [
        "<h3>Moved to another engine</h3>",
        "<p>The headline of seed 0 on the analytic plant and on its pymunk build, without and with"
        " joint friction, and the relative change.</p>",
        '<div class="scroll"><table class="leaderboard sortable engine"><thead><tr>',
        "".join(f'<th scope="col">{_e(h)}</th>' for h in head) + "</tr></thead><tbody>",
    ]
    for row in moved:
        engine = row["engine"]
        base = (engine.get("analytic") or {}).get("headline")
        cells = [_td(str(row.get(k, ""))) for k in ("controller", "params")]
        cells.append(_td(fmt_value(base), _number(base), True))
        for level in levels:
            value = (engine.get(level) or {}).get("headline")
            held = "" if (engine.get(level) or {}).get("success") else " (fails)"
            cells += [_td(fmt_value(value) + held, _number(value), True), _td(_relative_change(base, value))]
        parts.append("<tr>" + "".join(cells) + "</tr>")
    parts.append("</tbody></table></div>")
    return parts


def _published_html(task_rows: Sequence[Row], published: Mapping[str, Mapping[str, float]]) -> list[str]:
    parts = [
        "<h3>RealAIGym Pendubot: published scores beside ours</h3>",
        "<p>Higher is better; our rows are shaded blue.</p>",
        '<div class="boards">',
    ]
    for version, board in published.items():
        entries = _ranking(task_rows, version, board)
        parts.append(
            '<div class="scroll"><table class="leaderboard sortable published">'
            f"<caption>score {_e(version)}</caption>"
        )
        parts.append(
            '<thead><tr><th scope="col">rank</th><th scope="col">controller</th><th scope="col">score</th>'
            '<th scope="col">source</th></tr></thead><tbody>'
        )
        for rank, (score, name, src) in enumerate(entries, 1):
            cls = ' class="ours"' if src == "ours" else ""
            parts.append(
                f"<tr{cls}>" + _td(str(rank), rank, True) + _td(name) + _td(f"{score:.3f}", score, True)
                + _td(src) + "</tr>"
            )
        parts.append("</tbody></table></div>")
    parts.append("</div>")
    return parts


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

    One section per task, reached from a bar of links at the top: its table (headline,
    success, robustness, peer scores, cost) with its figures beside it, its robustness by
    category beside the robustness figure, what it loses on another engine, and for
    ``realaigym-pendubot`` the RealAIGym published boards (``published``, default
    :data:`~leaderboard.realaigym.PUBLISHED_SCORES`) with our scores ranked among them. The
    best value of each column is marked (bold, a star, ``class="best"``); success and
    robustness cells are shaded from red (0) to green (1). Narrow screens get one column,
    wide tables scroll inside their box, not the page.

    ``figures`` maps a title to a PNG path relative to the page (``embed=True`` inlines them as
    data URIs instead); a title starting with ``"<task>: "`` goes to that task's section (one
    naming "robustness" beside the robustness table), the rest to "Other figures". Tables sort
    on a header click (inline script, no external resources). Every string that comes from
    the rows, the header or ``figures`` is escaped.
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
        task_rows = _sorted([r for r in rows if str(r.get("task", "")) == task])
        metrics = sorted({str(r.get("headline_metric", "")) for r in task_rows})
        figs = per_task[task]
        rob_figs = {t: s for t, s in figs.items() if "robustness" in t.lower()}
        main_figs = {t: s for t, s in figs.items() if t not in rob_figs}
        parts.append(f'<section class="task" id="{_anchor(task)}" data-task="{_e(task)}">')
        parts.append(f"<h2>{_e(task)}</h2>")
        described = ", ".join(f"{_e(m)} ({_direction(m)})" for m in metrics)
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
        parts += _engine_html(task_rows)
        if task == REALAIGYM_TASK and published:
            parts += _published_html(task_rows, published)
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


__all__ = ["board_json", "html", "json_rows", "load_board", "markdown", "md_escape", "table"]
