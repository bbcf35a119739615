"""Leaderboard rendering: Markdown, JSON, the rich table, the HTML page (escaping, no external
resources) and, when Chromium is installed, the page opened headless."""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import signal
import subprocess
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

from fuzzygym.evaluation.realaigym import PUBLISHED_SCORES
from fuzzygym.leaderboard import plots, report

EVIL = "<script>alert(1)</script>"
HEADER = {"command": "fuzzygym leaderboard --tasks all", "code_version": "abc1234", "date": "2026-12-13"}


def make_rows():
    return [
        {
            "controller": "fpd",
            "params": "paper",
            "task": "hpend-step",
            "headline_metric": "itae",
            "headline": 0.1234,
            "success": 1.0,
            "robustness": 0.75,
            "robustness_by_category": {"mass": 0.8, "noise": 0.7},
            "cost": "",
            "extra": {},
        },
        {
            "controller": EVIL,
            "params": "tuned",
            "task": "hpend-step",
            "headline_metric": "itae",
            "headline": 0.0567,
            "success": 0.9,
            "robustness": 0.5,
            "robustness_by_category": {"mass": 0.6, "noise": 0.4},
            "cost": "150 trials, 42 s",
            "extra": {},
        },
        {
            "controller": "lqr",
            "params": "my|params.json",
            "task": "vpend-step",
            "headline_metric": "itae",
            "headline": None,
            "success": 0.0,
            "robustness": None,
            "robustness_by_category": {},
            "cost": "",
            "extra": {},
        },
        {
            "controller": "pendubot-fuzzy",
            "params": "tuned",
            "task": "realaigym-pendubot",
            "headline_metric": "score_v1",
            "headline": 0.512,
            "success": 0.8,
            "robustness": 0.61,
            "robustness_by_category": {"mass": 0.7, "noise": 0.52},
            "cost": "80 trials, 300 s",
            "extra": {"score_v1": 0.512, "score_v2": 0.401},
        },
    ]


def a0_row():
    """A row of the RealAIGym v1 board's task: its section ranks the v1 board (the
    ``realaigym-pendubot`` row's section ranks the v2 board)."""
    return dict(make_rows()[3], task="realaigym-pendubot-a0", extra={"score_v1": 0.733})


def test_markdown_has_every_row_and_published_scores():
    rows = [*make_rows(), a0_row()]
    md = report.markdown(rows, HEADER)
    for task in ("hpend-step", "vpend-step", "realaigym-pendubot"):
        assert f"## {task}" in md
    assert "fpd" in md and "lqr" in md and "pendubot" in md
    assert "my\\|params.json" in md  # a pipe cannot break the table
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in md and EVIL not in md
    for version, board in PUBLISHED_SCORES.items():
        assert f"score {version}" in md
        for name, score in board.items():
            assert f"{score:.3f}" in md
            assert report.md_escape(name) in md
    assert "0.512" in md and "0.401" in md and "0.733" in md
    assert HEADER["code_version"] in md and HEADER["date"] in md
    # every table line of a section has the same number of cells
    for block in md.split("\n\n"):
        lines = [ln for ln in block.splitlines() if ln.startswith("|")]
        counts = {len(re.findall(r"(?<!\\)\|", ln)) for ln in lines}
        assert len(counts) <= 1, block


def test_json_rows_roundtrip_and_nan():
    rows = make_rows()
    rows[0]["headline"] = float("nan")
    rows[1]["headline"] = np.float64(0.25)
    data = json.loads(report.json_rows(rows))
    assert len(data) == len(rows)
    assert data[0]["headline"] is None and data[1]["headline"] == 0.25
    assert data[1]["controller"] == EVIL
    assert data[3]["extra"] == {"score_v1": 0.512, "score_v2": 0.401}


def cost_rows():
    """The hpend-step rows with a cost each: a robust set's measured one, a trained policy's
    estimate (a model trained before its cost was recorded), the paper set's none."""
    rows = make_rows()[:2]
    rows[1] = dict(rows[1], periods=12_223_497, cpu_seconds=191.4, cost="1,000 trials in 2 studies")
    trained = dict(rows[0], controller="ppo", params="trained", periods=1_800_000, cpu_seconds=64.9)
    return [*rows, dict(trained, cost_estimated=True, cost="900 k steps")]


def test_every_renderer_shows_the_cost_in_periods_and_cpu_seconds_with_the_note_beside(tmp_path):
    from rich.console import Console

    rows = cost_rows()
    md = report.markdown(rows, HEADER)
    assert "| periods | CPU s | cost note |" in md
    assert "| 12.22 M | 191 s | 1,000 trials in 2 studies |" in md
    assert "| ~1.80 M | ~65 s | 900 k steps |" in md  # an estimate is marked
    assert "| 0.70 | - | - |  |" in md  # the paper set cost nothing to make
    console = Console(record=True, width=200, color_system=None)
    report.table(rows, console=console)
    text = console.export_text()
    assert all(word in text for word in ("periods", "CPU s", "cost note", "12.22 M", "~1.80 M", "~65 s"))
    src = Path(report.html(rows, HEADER, None, tmp_path / "index.html")).read_text(encoding="utf-8")
    assert '<td class="num" data-value="12223497.0">12.22 M</td>' in src  # sorted by the number
    assert '<td class="num" data-value="64.9">~65 s</td>' in src and "<td>900 k steps</td>" in src
    data = json.loads(report.json_rows(rows))
    assert data[1]["periods"] == 12_223_497 and data[2]["cost_estimated"] is True


def test_the_cost_formats():
    from fuzzygym.leaderboard.render._common import fmt_cpu, fmt_periods

    assert [fmt_periods({"periods": n}) for n in (None, 950, 41_000, 12_223_497, 3_000_000_123)] == [
        "-",
        "950",
        "41.00 k",
        "12.22 M",
        "3.00 G",
    ]
    assert fmt_periods({"periods": 1_800_000, "cost_estimated": True}) == "~1.80 M"
    assert [fmt_cpu({"cpu_seconds": x}) for x in (None, 7.34, 191.4, 12_345.0)] == [
        "-",
        "7.3 s",
        "191 s",
        "12,345 s",
    ]
    assert fmt_cpu({"cpu_seconds": 3.0, "cost_estimated": True}) == "~3.0 s"


def test_rich_table_shows_markup_literally():
    from rich.console import Console

    console = Console(record=True, width=200, color_system=None)
    rows = [*make_rows(), dict(make_rows()[0], controller="[bold]x[/bold]")]
    report.table(rows, console=console)
    text = console.export_text()
    assert "[bold]x[/bold]" in text and EVIL in text
    console = Console(record=True, width=200, color_system=None)
    report.table(rows, task="vpend-step", console=console)
    text = console.export_text()
    assert "lqr" in text and "fpd" not in text


def write_figures(tmp_path: Path) -> dict[str, str]:
    """Two small PNGs next to the page: a robustness bar chart and a synthetic step response."""
    from fuzzygym.controllers.adapter import EpisodeTrace

    rob = plots.robustness_bars(make_rows(), tmp_path / "figs" / "robustness.png")
    t = np.linspace(0.0, 2.0, 41)
    pos = 1.0 - np.exp(-3.0 * t)
    trace = EpisodeTrace(
        time=t,
        state=np.stack([pos, np.gradient(pos, t)], axis=1),
        reference=np.ones((len(t), 1)),
        torque=np.exp(-3.0 * t[:-1])[:, None],
        reward=np.zeros(len(t) - 1),
        success=True,
        diverged=False,
        left_region=False,
    )
    step = plots.step_responses([(EVIL, trace)], tmp_path / "figs" / "step.png", title="step")
    for p in (rob, step):
        assert Path(p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return {"Robustness <per> category": "figs/robustness.png", "Step & response": "figs/step.png"}


def test_html_escapes_and_has_no_external_resources(tmp_path):
    figures = write_figures(tmp_path)
    rows = [*make_rows(), a0_row()]
    page = Path(report.html(rows, dict(HEADER, note="<b>x</b>"), figures, tmp_path / "index.html"))
    src = page.read_text(encoding="utf-8")
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in src
    assert "<script>alert" not in src and EVIL not in src
    assert "&lt;b&gt;x&lt;/b&gt;" in src
    assert 'alt="Robustness &lt;per&gt; category"' in src and 'alt="Step &amp; response"' in src
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", src)
    assert "http://" not in src and "https://" not in src
    assert src.count("<table") >= 3  # leaderboard + two RealAIGym boards, one per task
    for name in PUBLISHED_SCORES["v1"]:
        assert html.escape(name, quote=True) in src
    # only the page's own two inline scripts
    assert len(re.findall(r"<script\b", src)) == 2 and "src=" not in "".join(
        re.findall(r"<script[^>]*>", src)
    )


def test_html_embed_inlines_images(tmp_path):
    figures = write_figures(tmp_path)
    src = Path(report.html(make_rows()[:2], HEADER, figures, tmp_path / "e.html", embed=True)).read_text()
    assert src.count('src="data:image/png;base64,') == 2


def find_chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None


CHROMIUM = find_chromium()


def run_chromium(
    page: Path,
    profile: Path,
    timeout: float = 30.0,
    window: tuple[int, int] | None = None,
    screenshot: Path | None = None,
) -> tuple[int, str, str]:
    """``chromium --headless --dump-dom`` of ``page`` (or ``--screenshot`` to a PNG), at
    ``window`` size when given: ``(returncode, dom, stderr log)``. Runs in its own process
    group, killed as a whole if it hangs."""
    cmd = [
        CHROMIUM,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-extensions",
        f"--user-data-dir={profile}",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=5000",
        "--hide-scrollbars",
    ]
    if window is not None:
        cmd.append(f"--window-size={window[0]},{window[1]}")
    cmd += [f"--screenshot={screenshot}"] if screenshot is not None else ["--dump-dom"]
    cmd.append(page.resolve().as_uri())
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    try:
        dom, log = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        dom, log = proc.communicate()
        pytest.fail(f"chromium did not finish in {timeout} s:\n{log[-2000:]}")
    return proc.returncode, dom, log


def console_lines(log: str) -> list[str]:
    """Chromium's ``[...:LEVEL:CONSOLE...] "message"`` lines. This Chromium logs every console
    level (console.error and uncaught exceptions included) at INFO, so the level in the prefix
    cannot tell errors apart: the page prints nothing to the console, any such line is a fault."""
    return [ln for ln in log.splitlines() if "CONSOLE" in ln]


chromium_only = pytest.mark.skipif(
    CHROMIUM is None, reason="chromium not installed (apt-get install -y chromium)"
)


@pytest.mark.slow
@chromium_only
def test_html_in_headless_chromium(tmp_path):
    figures = write_figures(tmp_path)
    page = Path(report.html(make_rows(), HEADER, figures, tmp_path / "index.html"))
    rc, dom, log = run_chromium(page, tmp_path / "profile")
    assert rc == 0, log[-2000:]
    for task in ("hpend-step", "vpend-step", "realaigym-pendubot"):  # a section, a table each
        board = rf'<section class="task" id="task-{task}"[^>]*>.*?<table class="leaderboard sortable board"'
        assert re.search(board, dom, re.S), task
    assert "<th" in dom and "hpend-step" in dom and "150 trials, 42 s" in dom
    assert 'id="images-ok"' in dom, "not every <img> loaded:\n" + dom[-2000:]
    assert "all 2 images loaded" in dom
    assert 'id="no-alert"' in dom and 'id="dialogs"' not in dom, "a dialog was opened"
    assert 'id="no-errors"' in dom, "page recorded errors:\n" + dom[-2000:]
    # the script name is text in the DOM, not an element
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in dom
    assert "<script>alert" not in dom
    errors = [ln for ln in console_lines(log) if re.search(r":(ERROR|FATAL):", ln) or "Uncaught" in ln]
    assert not errors, errors
    assert not console_lines(log), console_lines(log)


@pytest.mark.slow
@chromium_only
def test_chromium_checks_catch_faults(tmp_path):
    """Negative control: an unescaped script, a missing image, console.error and an uncaught
    exception injected into a generated page must each trip the markers the test above reads."""
    figures = write_figures(tmp_path)
    page = Path(report.html(make_rows()[:2], HEADER, figures, tmp_path / "bad.html"))
    src = page.read_text(encoding="utf-8")
    injected = (
        '<img src="figs/missing.png" alt="missing">'
        "<script>alert(1)</script>"
        '<script>console.error("boom"); undefinedFunction();</script>'
    )
    assert src.count("<h2>Other figures</h2>") == 1
    anchor = "<h2>Other figures</h2>"
    page.write_text(src.replace(anchor, anchor + injected), encoding="utf-8")
    rc, dom, log = run_chromium(page, tmp_path / "profile")
    assert rc == 0, log[-2000:]
    assert 'id="images-ok"' not in dom
    assert 'id="no-alert"' not in dom and 'id="dialogs"' in dom
    assert 'id="no-errors"' not in dom and 'id="page-errors"' in dom
    assert "boom" in dom and "missing.png" in dom
    assert any("Uncaught" in ln for ln in console_lines(log))


def test_rich_table_at_80_columns_keeps_every_name_whole():
    from rich.console import Console

    rows = make_rows()
    rows[0] = dict(rows[0], controller="pendubot-fuzzy-capture", params="my-long-tuned-set.yaml")
    rows.append(dict(rows[3], controller="energy-lqr", params="trained", cost="1000000 steps, 892 s"))
    rows.append(dict(rows[2], task="pendubot-swingup", controller="fpd-capture"))
    console = Console(record=True, width=80, color_system=None)
    report.table(rows, console=console)
    text = console.export_text()
    lines = text.splitlines()
    assert max(len(line) for line in lines) <= 80
    assert "…" not in text  # nothing cut
    for row in rows:
        for name in (row["task"], row["controller"], row["params"]):
            if name != EVIL:  # the script name is long on purpose; it may fold, but shows whole
                assert any(name in line for line in lines), name
    assert "<script>" in text and "alert(1)" in text


def test_best_flags_mark_ties_and_skip_columns_where_nothing_stands_out():
    assert report.best_flags([2.0, 1.0, None, 1.0], higher=False) == [False, True, False, True]
    assert report.best_flags([2.0, 1.0, None], higher=True) == [True, False, False]
    assert report.best_flags([1.0, 1.0, 1.0], higher=True) == [False, False, False]
    assert report.best_flags([None, 3.0], higher=True) == [False, False]


def test_markdown_puts_each_figure_in_its_task_section():
    figures = {"hpend-step: responses": "lb/h.png", "vpend-step: torques": "lb/v.png", "misc": "m.png"}
    md = report.markdown(make_rows(), HEADER, figures=figures)
    hpend, vpend = md.index("## hpend-step"), md.index("## vpend-step")
    assert hpend < md.index("(lb/h.png)") < vpend < md.index("(lb/v.png)") < md.index("## realaigym-pendubot")
    assert md.index("## Figures") < md.index("(m.png)")


def _section(src: str, task: str) -> str:
    match = re.search(rf'<section class="task" id="task-{task}".*?</section>', src, re.S)
    assert match, task
    return match.group(0)


def test_html_gives_each_task_its_section_with_best_cells_and_shading(tmp_path):
    figures = dict(write_figures(tmp_path))
    figures |= {"hpend-step: responses": "figs/step.png", "hpend-step: robustness": "figs/robustness.png"}
    src = Path(report.html(make_rows(), HEADER, figures, tmp_path / "index.html")).read_text()
    hpend = _section(src, "hpend-step")
    assert 'alt="hpend-step: responses"' in hpend and 'alt="hpend-step: robustness"' in hpend
    assert 'alt="hpend-step' not in _section(src, "vpend-step")
    assert "score v2" in _section(src, "realaigym-pendubot") and "score v2" not in hpend
    assert "score v1" not in _section(src, "realaigym-pendubot")  # the v1 board is another task's
    best = re.findall(r'<td class="num best"[^>]*>([^<]*)</td>', hpend.split("Robustness by category")[0])
    assert sorted(best) == ["0.0567", "0.75", "100%"]  # lower itae, higher success and robustness
    shaded = re.findall(r'data-value="([^"]*)"[^>]*style="background-color: hsl\((\d+)', hpend)
    assert ("1.0", "120") in shaded and ("0.9", "108") in shaded  # success shaded on a red-green scale
    assert 'id="task-vpend-step"' in src and 'href="#task-vpend-step"' in src  # the task bar links it


MEASURE_JS = """
<script>
window.addEventListener("load", function () { setTimeout(function () {
  function box(el) { var r = el.getBoundingClientRect();
    return {left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width}; }
  function lines(el) { var range = document.createRange(); range.selectNodeContents(el);
    return range.getClientRects().length; }
  var out = {scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth,
             images: document.images.length, sections: [],
             brokenImages: Array.prototype.filter.call(document.images, function (im) {
               return !(im.complete && im.naturalWidth > 0); }).map(function (im) { return im.src; })};
  document.querySelectorAll("section.task").forEach(function (sec) {
    var table = sec.querySelector("table.board");
    // the table as it shows: a table wider than its box scrolls inside it (.scroll)
    var shown = table ? (table.closest(".scroll") || table) : null;
    out.sections.push({
      task: sec.getAttribute("data-task"),
      table: shown ? box(shown) : null,
      figures: Array.prototype.map.call(sec.querySelectorAll("figure"), function (f) {
        var b = box(f); b.caption = f.querySelector("figcaption").textContent; return b; }),
      h2Lines: lines(sec.querySelector("h2")),
      nameLines: Array.prototype.map.call(sec.querySelectorAll("table.board tbody tr"), function (tr) {
        return Math.max(lines(tr.cells[0]), lines(tr.cells[1])); }),
      best: Array.prototype.map.call(sec.querySelectorAll("table.board td.best"), function (td) {
        return [td.cellIndex, td.textContent]; }),
      success: Array.prototype.map.call(sec.querySelectorAll("table.board tbody tr"), function (tr) {
        return [tr.cells[3].textContent, getComputedStyle(tr.cells[3]).backgroundColor]; })
    });
  });
  parent.postMessage(JSON.stringify(out), "*");
}, 0); });
</script>
"""

# Chromium's --dump-dom lays a page out at 500 px at the narrowest, whatever --window-size says:
# the page is measured in an <iframe> of the exact width, which reports to this frame.
FRAME_HTML = """<!DOCTYPE html><html><head><meta charset="utf-8"></head>
<body style="margin:0"><iframe src="{src}" width="{width}" height="1200" style="border:0"></iframe>
<script>
window.addEventListener("message", function (ev) {{
  var pre = document.createElement("pre"); pre.id = "measure"; pre.textContent = ev.data;
  document.body.appendChild(pre);
}});
</script></body></html>
"""

COMMITTED_PAGE = Path(__file__).resolve().parent.parent / "docs" / "leaderboard.html"


def measured(page: Path, profile: Path, width: int) -> dict:
    """The page's geometry at ``width`` px as the browser laid it out: a copy of the page in the
    profile's folder, with a measuring script (the page itself carries none) and a ``<base>``
    pointing back at the page's folder, so that its figures load from where they are."""
    copy = profile.parent / f"measure-{width}.html"
    src = page.read_text(encoding="utf-8")
    src = src.replace("<head>", f'<head><base href="{page.resolve().parent.as_uri()}/">', 1)
    copy.write_text(src.replace("</body>", MEASURE_JS + "</body>"), encoding="utf-8")
    frame = profile.parent / f"frame-{width}.html"
    frame.write_text(FRAME_HTML.format(src=copy.name, width=width), encoding="utf-8")
    rc, dom, log = run_chromium(frame, profile, window=(max(width, 500) + 40, 1300))
    assert rc == 0, log[-2000:]
    match = re.search(r'<pre id="measure">(.*?)</pre>', dom, re.S)
    assert match, dom[-2000:]
    return json.loads(html.unescape(match.group(1)))


def check_layout(geometry: dict, width: int, tasks: list[str]) -> None:
    assert geometry["innerWidth"] == width
    assert geometry["images"] > 0 and geometry["brokenImages"] == [], geometry["brokenImages"]
    # the document never scrolls sideways: a wide table scrolls inside its own box
    assert geometry["scrollWidth"] <= geometry["innerWidth"], geometry["scrollWidth"]
    assert [s["task"] for s in geometry["sections"]] == tasks
    for section in geometry["sections"]:
        task, table = section["task"], section["table"]
        assert table is not None, task
        assert section["h2Lines"] == 1 and set(section["nameLines"]) == {1}, (task, section)  # no wrapping
        for fig in section["figures"]:
            assert fig["caption"].startswith(f"{task}:"), (task, fig["caption"])  # only its own figures
            assert 0 <= fig["left"] and fig["right"] <= width + 0.5, (task, fig)
        main = [f for f in section["figures"] if "robustness" not in f["caption"]]
        if main and width >= 1200:  # beside its table
            beside = main[0]["left"] >= table["right"] and main[0]["top"] < table["bottom"]
            assert beside, (task, main[0], table)
        if main and width < 600:  # under it, as wide as the screen allows
            assert main[0]["top"] >= table["bottom"] and main[0]["width"] > 0.8 * width, (task, main[0])


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


@pytest.mark.slow
@chromium_only
def test_html_layout_per_task_at_1400_px_and_phone_width(tmp_path):
    write_figures(tmp_path)
    figures = {
        "hpend-step: responses": "figs/step.png",
        "hpend-step: torques": "figs/step.png",
        "hpend-step: robustness": "figs/robustness.png",
        "realaigym-pendubot: responses": "figs/step.png",
    }
    rows = make_rows()
    for row in rows:  # as many robustness categories as the real suite: a wide category table
        wide = {f"category_{i}": 0.1 * i for i in range(10)}
        row["robustness_by_category"] = wide if row["robustness"] else {}
    page = Path(report.html(rows, HEADER, figures, tmp_path / "index.html"))
    tasks = ["hpend-step", "vpend-step", "realaigym-pendubot"]
    wide = measured(page, tmp_path / "profile", 1400)
    check_layout(wide, 1400, tasks)
    hpend = wide["sections"][0]
    assert sorted(map(tuple, hpend["best"])) == [(2, "0.0567"), (3, "100%"), (4, "0.75")]
    colours = dict(map(tuple, hpend["success"]))
    assert colours["100%"] != colours["90%"] and "rgba(0, 0, 0, 0)" not in colours.values()
    check_layout(measured(page, tmp_path / "profile", 390), 390, tasks)

    shots = Path(os.environ.get("FUZZYGYM_SCREENSHOTS", tmp_path))
    shots.mkdir(parents=True, exist_ok=True)
    for width in (1400, 390):
        shot = shots / f"leaderboard-{width}.png"
        rc, _, log = run_chromium(page, tmp_path / "profile", window=(width, 1600), screenshot=shot)
        assert rc == 0, log[-2000:]
        assert png_size(shot) == (width, 1600)
        from PIL import Image

        with Image.open(shot) as image:  # something was drawn: text, tables, shading, figures
            assert len(image.convert("RGB").getcolors(1 << 20) or []) > 50


@pytest.mark.slow
@chromium_only
def test_the_committed_page_lays_out_per_task_at_1400_px_and_phone_width(tmp_path):
    src = COMMITTED_PAGE.read_text(encoding="utf-8")
    tasks = re.findall(r'<section class="task" id="task-[^"]*" data-task="([^"]*)"', src)
    assert len(tasks) >= 5, "docs/leaderboard.html has no task sections: regenerate it with run-all"
    for width in (1400, 390):
        check_layout(measured(COMMITTED_PAGE, tmp_path / "profile", width), width, tasks)


RENDER_DIR = Path(__file__).resolve().parent.parent / "leaderboard" / "render"


def test_each_renderer_is_its_own_module_and_report_re_exports_them():
    from fuzzygym.leaderboard.render import _html, _json, _markdown, _table

    assert report.table is _table.table and report.markdown is _markdown.markdown
    assert report.html is _html.html and report.json_rows is _json.json_rows
    assert report.board_json is _json.board_json and report.load_board is _json.load_board


def test_no_renderer_knows_a_task_by_name():
    """Only the task registry knows a specific task: the renderers and the plots go by what a
    task declares (``peer_scores``), never by its name or Gymnasium id."""
    from fuzzygym.envs import TASKS

    names = set(TASKS) | {task.env_id for task in TASKS.values()}
    sources = sorted(RENDER_DIR.glob("*.py")) + [RENDER_DIR.parent / n for n in ("report.py", "plots.py")]
    assert len(sources) >= 7
    for source in sources:
        text = source.read_text(encoding="utf-8")
        found = sorted(name for name in names if name in text)
        assert not found, f"{source.name} names the task(s) {found}"


def test_the_published_boards_follow_the_tasks_peer_scores(monkeypatch, tmp_path):
    """A task that declares RealAIGym among its ``peer_scores`` gets the published boards,
    whatever its name; one that does not, or that the registry does not know, gets none."""
    from types import SimpleNamespace

    from fuzzygym.leaderboard.render import _common

    real = _common.get_task

    def get_task(name):
        return SimpleNamespace(peer_scores=("realaigym-v1",)) if name == "my-pendubot" else real(name)

    monkeypatch.setattr(_common, "get_task", get_task)
    ours = dict(make_rows()[3], task="my-pendubot")
    unknown = dict(make_rows()[3], task="not-a-task")
    no_peer = dict(make_rows()[3], task="pendubot-swingup")
    for row, shown in ((ours, True), (unknown, False), (no_peer, False)):
        md = report.markdown([row], HEADER)
        assert ("RealAIGym score v1" in md) is shown, row["task"]
        page = Path(report.html([row], HEADER, {}, tmp_path / "p.html")).read_text(encoding="utf-8")
        assert ("published scores beside ours" in page) is shown, row["task"]


# RealAIGym's robustness_v2 board (leaderboards/pendubot_simulation_robustness_leaderboard_v2.csv
# of real_ai_gym_leaderboard@81ea5bc): controller, the six categories in %, overall.
ROBUSTNESS_V2_FILE = {
    "AR-EAPO": ("87.6", "81.0", "100.0", "100.0", "81.0", "98.0", "0.913"),
    "evolsac": ("75.2", "57.1", "100.0", "100.0", "71.4", "68.0", "0.786"),
    "History SAC": ("68.1", "47.6", "100.0", "100.0", "100.0", "46.0", "0.770"),
    "TVLQR": ("62.9", "90.5", "100.0", "100.0", "42.9", "64.0", "0.767"),
    "iLQR MPC stabilization": ("31.9", "90.5", "100.0", "100.0", "38.1", "44.0", "0.674"),
    "mcpilco": ("24.8", "76.2", "61.9", "95.2", "28.6", "82.0", "0.614"),
    "iLQR Riccati Gains": ("5.2", "38.1", "9.5", "85.7", "14.3", "0.0", "0.255"),
}


def robustness_v2_row():
    """A row of the v2 board's task scored on robustness_v2 (0.8: second, after AR-EAPO)."""
    categories = {
        "model": 0.738,
        "measurement_noise": 0.5,
        "u_noise": 1.0,
        "u_responsiveness": 0.95,
        "delay": 0.612,
        "perturbation": 1.0,
    }
    return dict(
        make_rows()[3],
        extra={"score_v2": 0.401, "score_robustness_v2": 0.8},
        robustness_v2_by_category=categories,
    )


def test_the_v2_task_section_ranks_our_robustness_v2_among_the_published_board(tmp_path):
    rows = [robustness_v2_row(), dict(robustness_v2_row(), params="paper", extra={"score_v2": 0.3}), a0_row()]
    md = report.markdown(rows, HEADER)
    v2, a0 = md.split("## realaigym-pendubot-a0")
    assert "RealAIGym robustness_v2" in v2 and "robustness_v2" not in a0  # the v1 board's task: none
    assert (
        "Published: Pendubot simulation robustness leaderboard v2, design C.1 / model 1.0:"
        " leaderboards/pendubot\\_simulation\\_robustness\\_leaderboard\\_v2.csv of"
        " dfki-ric-underactuated-lab/real\\_ai\\_gym\\_leaderboard at 81ea5bc." in v2
    )
    columns = ["Model [%]", "Velocity Noise [%]", "Torque Noise [%]", "Torque Step Response [%]"]
    columns += ["Time delay [%]", "Perturbations [%]"]  # the board's own column titles
    head = ["rank", "controller", *map(report.md_escape, columns), "overall", "source"]
    assert "| " + " | ".join(head) + " |" in v2
    ranked = re.findall(
        r"^\| (\d+) \| ([^|]*?) \| ((?:[0-9.-]+ \| ){6})([0-9.]+) \| (published|ours) \|$", v2, re.M
    )
    table = [
        (int(rank), name, *cells.split(" | ")[:-1], overall, src)
        for rank, name, cells, overall, src in ranked
    ]
    assert [t[0] for t in table] == list(range(1, 9))  # 7 published entries and our one scored row
    published = {
        name.replace("\\", ""): tuple(numbers) for _, name, *numbers, src in table if src == "published"
    }
    assert published == ROBUSTNESS_V2_FILE
    # ours, 0.8, between AR-EAPO (0.913) and evolsac (0.786), its categories in %
    assert table[:3] == [
        (1, "AR-EAPO", *ROBUSTNESS_V2_FILE["AR-EAPO"], "published"),
        (2, "pendubot-fuzzy (tuned)", "73.8", "50.0", "100.0", "95.0", "61.2", "100.0", "0.800", "ours"),
        (3, "evolsac", *ROBUSTNESS_V2_FILE["evolsac"], "published"),
    ]
    assert "pendubot-fuzzy (paper)" not in "".join(t[1] for t in table)  # no score, no entry
    page = Path(report.html(rows, HEADER, {}, tmp_path / "p.html")).read_text(encoding="utf-8")
    section = _section(page, "realaigym-pendubot")
    assert "robustness_v2" in section and "robustness_v2" not in _section(page, "realaigym-pendubot-a0")
    assert "pendubot_simulation_robustness_leaderboard_v2.csv" in section
    robustness_rows = section.split("<caption>robustness_v2")[1].split("</table>")[0]
    cells = [
        re.findall(r"<td[^>]*>([^<]*)</td>", tr)
        for tr in re.findall(r"<tr[^>]*>(.*?)</tr>", robustness_rows.split("<tbody>")[1])
    ]
    assert len(cells) == 8 and cells[1] == [
        "2",
        "pendubot-fuzzy (tuned)",
        "73.8",
        "50.0",
        "100.0",
        "95.0",
        "61.2",
        "100.0",
        "0.800",
        "ours",
    ]
    assert sorted(c[1] for c in cells if c[-1] == "published") == sorted(
        html.escape(n) for n in ROBUSTNESS_V2_FILE
    )
    assert robustness_rows.count('<tr class="ours">') == 1  # our scored row, shaded as ours


TASKS_MD = Path(__file__).resolve().parent.parent / "docs" / "TASKS.md"
GYMNASIUM_SECTIONS = [
    "Description",
    "Action Space",
    "Observation Space",
    "Rewards",
    "Starting State",
    "Episode End",
    "Arguments",
    "Version History",
]


def _outside_code(text: str) -> list[str]:
    """The lines of ``text`` outside fenced code blocks, with inline code spans removed."""
    lines, fenced = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            lines.append(re.sub(r"`[^`]*`", "``", line))
    return lines


def test_tasks_md_reads_like_gymnasiums_environment_pages():
    """docs/TASKS.md (scripts/document_tasks.py): per task a header table, then Gymnasium's
    sections in order; its tables are Markdown tables, not indented code blocks, and values
    are text, not Python reprs."""
    from fuzzygym.envs import TASKS

    text = TASKS_MD.read_text(encoding="utf-8")
    lines = _outside_code(text)
    assert not [ln for ln in lines if ln.startswith(("    ", "\t"))], "an indented code block"
    for pattern in (r"\{'", r"'\}", r"\(\d[\d.e+-]*,\)", r"\[\d[\d.e+-]*(, \d[\d.e+-]*)*\]"):
        found = [ln for ln in lines if re.search(pattern, ln)]
        assert not found, (pattern, found[:3])
    for before, line in zip(["", *lines], lines):  # a table starts after a blank line
        if line.startswith("|") and not before.startswith("|"):
            assert before == "", (before, line)
    sections = re.split(r"^## `", text, flags=re.M)[1:]
    assert [s.split("`", 1)[0] for s in sections] == list(TASKS)
    for section in sections:
        name = section.split("`", 1)[0]
        for head in ("| Action Space | `Box(", "| Observation Space | `Box(", "| import | `gymnasium.make("):
            assert head in section, (name, head)
        assert re.findall(r"^### (.*)$", section, re.M) == GYMNASIUM_SECTIONS, name
        tables = [ln for ln in _outside_code(section) if ln.startswith("|")]
        assert all(ln.endswith("|") for ln in tables), name
