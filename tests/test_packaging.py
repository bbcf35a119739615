"""The distribution installs one namespace, ``fuzzygym.*``, and nothing bare."""

import subprocess
import sys

import pytest

# Every test here runs a command in a subprocess.
pytestmark = pytest.mark.slow


def _run_outside_checkout(code: str, tmp_path) -> subprocess.CompletedProcess:
    command = [sys.executable, "-c", code]
    return subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120)


def test_bare_top_level_modules_are_not_installed(tmp_path):
    for bare in (
        "envs",
        "controllers",
        "evaluation",
        "tuners",
        "baselines",
        "leaderboard",
        "models",
        "tuned",
    ):
        result = _run_outside_checkout(f"import {bare}", tmp_path)
        assert result.returncode != 0 and "ModuleNotFoundError" in result.stderr, bare


def test_the_namespace_imports_and_finds_its_package_data(tmp_path):
    code = (
        "import gymnasium as gym, fuzzygym.envs\n"
        "from fuzzygym.baselines.policy import find_model\n"
        "from fuzzygym.leaderboard.protocol import TUNED_ROOTS\n"
        "gym.make('fuzzygym/PendubotBalance-v1').reset(seed=0)\n"
        "assert find_model('pendubot-balance', 'ppo') is not None\n"
        "assert any(TUNED_ROOTS[-1].glob('*/*.yaml'))\n"
        "print('ok')\n"
    )
    result = _run_outside_checkout(code, tmp_path)
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr


def test_the_leaderboard_does_not_import_the_learned_baselines(tmp_path):
    # leaderboard -> baselines -> tuners -> leaderboard was an import cycle; torch and SB3 load
    # only when a learned row is evaluated.
    code = (
        "import sys\n"
        "import fuzzygym.leaderboard.protocol, fuzzygym.leaderboard.report\n"
        "loaded = sorted(m for m in sys.modules if m.startswith(('fuzzygym.baselines', 'torch')))\n"
        "print(loaded)\n"
    )
    result = _run_outside_checkout(code, tmp_path)
    assert result.returncode == 0 and result.stdout.strip() == "[]", result.stdout + result.stderr


def test_no_script_or_package_module_imports_the_tests():
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    folders = ("scripts", "envs", "controllers", "evaluation", "tuners", "baselines", "leaderboard", "bench")
    offenders = [
        str(path.relative_to(root))
        for folder in folders
        for path in (root / folder).rglob("*.py")
        if "from tests" in path.read_text() or "import tests" in path.read_text()
    ]
    assert offenders == []
