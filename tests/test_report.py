"""Leaderboard rendering: Markdown, JSON, the rich table, the HTML page (escaping, no external
resources) and, when Chromium is installed, the page opened headless."""

from __future__ import annotations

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

from fuzzygym.leaderboard import plots, report  # noqa: E402
from fuzzygym.leaderboard.realaigym import PUBLISHED_SCORES  # noqa: E402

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


def test_markdown_has_every_row_and_published_scores():
    rows = make_rows()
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
    assert "0.512" in md and "0.401" in md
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


def test_rich_table_shows_markup_literally():
    from rich.console import Console

    console = Console(record=True, width=200, color_system=None)
    rows = make_rows() + [dict(make_rows()[0], controller="[bold]x[/bold]")]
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
    )
    step = plots.step_responses([(EVIL, trace)], tmp_path / "figs" / "step.png", title="step")
    for p in (rob, step):
        assert Path(p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return {"Robustness <per> category": "figs/robustness.png", "Step & response": "figs/step.png"}


def test_html_escapes_and_has_no_external_resources(tmp_path):
    figures = write_figures(tmp_path)
    page = Path(report.html(make_rows(), dict(HEADER, note="<b>x</b>"), figures, tmp_path / "index.html"))
    src = page.read_text(encoding="utf-8")
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in src
    assert "<script>alert" not in src and EVIL not in src
    assert "&lt;b&gt;x&lt;/b&gt;" in src
    assert 'alt="Robustness &lt;per&gt; category"' in src and 'alt="Step &amp; response"' in src
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", src)
    assert "http://" not in src and "https://" not in src
    assert src.count("<table") >= 3  # leaderboard + two RealAIGym boards
    for name in PUBLISHED_SCORES["v1"]:
        assert report._e(name) in src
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


def run_chromium(page: Path, profile: Path, timeout: float = 30.0) -> tuple[int, str, str]:
    """``chromium --headless --dump-dom`` of ``page``: ``(returncode, dom, stderr log)``. Runs
    in its own process group, killed as a whole if it hangs."""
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
        "--dump-dom",
        page.resolve().as_uri(),
    ]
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


@chromium_only
def test_html_in_headless_chromium(tmp_path):
    figures = write_figures(tmp_path)
    page = Path(report.html(make_rows(), HEADER, figures, tmp_path / "index.html"))
    rc, dom, log = run_chromium(page, tmp_path / "profile")
    assert rc == 0, log[-2000:]
    assert '<table class="leaderboard sortable" id="leaderboard">' in dom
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
    page.write_text(src.replace("<h2>Figures</h2>", "<h2>Figures</h2>" + injected), encoding="utf-8")
    rc, dom, log = run_chromium(page, tmp_path / "profile")
    assert rc == 0, log[-2000:]
    assert 'id="images-ok"' not in dom
    assert 'id="no-alert"' not in dom and 'id="dialogs"' in dom
    assert 'id="no-errors"' not in dom and 'id="page-errors"' in dom
    assert "boom" in dom and "missing.png" in dom
    assert any("Uncaught" in ln for ln in console_lines(log))
