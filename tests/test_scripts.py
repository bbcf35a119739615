"""Every command-line script starts: its imports resolve (scripts/leaderboard.py shares its
name with the leaderboard package, so a script that let its own folder shadow the package
would fail here) and its --help reads."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPTS = sorted((Path(__file__).resolve().parent.parent / "scripts").glob("*.py"))


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_script_help(script):
    result = subprocess.run(
        [sys.executable, str(script), "--help"],
        capture_output=True,
        text=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert "usage:" in result.stdout


def test_tune_imports_the_leaderboard_package_not_the_script():
    script = SCRIPTS[0].parent / "tune.py"  # validates its arguments through tuners -> leaderboard
    result = subprocess.run(
        [sys.executable, str(script), "--trials", "0"],
        capture_output=True,
        text=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
        timeout=120,
    )
    assert "cannot import name" not in result.stderr and result.returncode == 2, result.stderr
