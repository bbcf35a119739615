"""The evaluation protocol and the leaderboard command."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from leaderboard.protocol import NOMINAL_SEEDS, evaluate, resolve, rows
from leaderboard.store import ResultStore

ROOT = Path(__file__).resolve().parent.parent
CLI = [sys.executable, str(ROOT / "scripts" / "leaderboard.py")]
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}


def as_dicts(records):
    return [dict(r.__dict__) for r in records]


def test_nominal_protocol_is_the_same_seeded_episodes_for_everyone():
    a = evaluate("fpd", "vpend-step", "paper")
    b = evaluate("pd", "vpend-step", "paper")
    assert [r.seed for r in a] == [r.seed for r in b] == list(NOMINAL_SEEDS)
    assert [r.metrics["itae"] for r in a] == [
        r.metrics["itae"] for r in evaluate("fpd", "vpend-step", "paper")
    ]


def test_robust_suite_rows_and_scores():
    records = evaluate("fpid", "vpend-step", "paper", "robust")
    table = rows(as_dicts(records))
    assert len(table) == 1
    row = table[0]
    assert row["headline_metric"] == "itae" and row["success"] == 1.0
    assert set(row["robustness_by_category"]) >= {"mismatch", "delay", "noise", "encoder"}
    assert row["robustness"] == pytest.approx(
        sum(row["robustness_by_category"].values()) / len(row["robustness_by_category"])
    )


def test_the_shipped_tuned_set_is_found_and_carries_its_cost():
    name, values, provenance = resolve("fpid", "dr106-step", "tuned")
    assert name == "tuned" and "Tmax_1" in values and provenance["trials"] == 300
    with pytest.raises(ValueError, match="no tuned set for pd on vpend-gerber"):
        resolve("pd", "vpend-gerber", "tuned")  # classical baselines ship no tuned set


def test_realaigym_rows_carry_the_peer_scores():
    table = rows(as_dicts(evaluate("energy-lqr", "realaigym-pendubot", "paper", seeds=(0,))))
    assert 0 < table[0]["extra"]["score_v1"] <= 1 and 0 < table[0]["extra"]["score_v2"] <= 1


def run_cli(*args):
    return subprocess.run(CLI + list(args), capture_output=True, text=True, env=ENV, cwd=ROOT)


def test_command_evaluate_then_show(tmp_path):
    store = str(tmp_path / "lb.db")
    evaluate_fpd = [
        "--store",
        store,
        "evaluate",
        "--task",
        "hpend-step",
        "--controller",
        "fpd",
        "--params",
        "tuned",
    ]
    done = run_cli(*evaluate_fpd)
    assert done.returncode == 0, done.stderr
    again = run_cli(*evaluate_fpd)
    assert again.returncode == 0
    assert ResultStore(store).count() == len(NOMINAL_SEEDS)  # re-running replaced, not duplicated
    shown = run_cli("--store", store, "show", "--format", "json")
    table = json.loads(shown.stdout)
    assert table[0]["controller"] == "fpd" and table[0]["params"] == "tuned" and "trials" in table[0]["cost"]


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["evaluate", "--task", "hpend-step", "--controller", "nope"], "unknown controller 'nope'"),
        (["evaluate", "--task", "nope", "--controller", "fpd"], "unknown task 'nope'"),
        (["evaluate", "--task", "vpend-gerber", "--controller", "pd", "--params", "tuned"], "no tuned set"),
    ],
)
def test_command_bad_input(args, fragment, tmp_path):
    result = run_cli("--store", str(tmp_path / "x.db"), *args)
    assert result.returncode == 2 and fragment in result.stderr and "Traceback" not in result.stderr
