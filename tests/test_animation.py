"""The side-by-side animation: one captioned panel per controller, frames at the asked rate."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

from fuzzygym.leaderboard.animation import PANEL, episode_frames, save_gif, side_by_side

ROOT = Path(__file__).resolve().parent.parent


def test_panels_show_each_controller_and_differ_where_the_controllers_do(tmp_path):
    entries = [("pendubot-fuzzy", "tuned"), ("energy-lqr", "paper")]
    images = side_by_side(entries, "pendubot-swingup", seconds=0.4, fps=25)
    assert len(images) == 11  # t = 0, 0.04, ..., 0.4 s
    assert images[0].size == (2 * PANEL, PANEL + 24)
    last = np.asarray(images[-1].convert("RGB"))
    left, right = last[24:, :PANEL], last[24:, PANEL:]
    assert not np.array_equal(left, right)  # two controllers, two motions
    first = np.asarray(images[0].convert("RGB"))
    np.testing.assert_array_equal(first[24:, :PANEL], first[24:, PANEL:])  # the same start
    path = save_gif(images, tmp_path / "a.gif", fps=25)
    with Image.open(path) as gif:
        assert gif.n_frames == 11 and gif.info["duration"] == 40


def test_an_episode_that_ends_early_holds_its_last_frame():
    frames = episode_frames("lqr", "pendubot-balance", "paper", seconds=0.2, fps=50)
    assert len(frames) == 11 and frames[0].shape == (400, 400, 3)


def test_the_script_names_a_bad_controller_in_one_line(tmp_path):
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "animate.py"),
            "--task",
            "pendubot-swingup",
            "--controller",
            "nonsense:paper",
            "--out",
            str(tmp_path / "x.gif"),
        ],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2 and "unknown controller 'nonsense'" in result.stderr
    assert "Traceback" not in result.stderr
