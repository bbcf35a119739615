"""The evaluation protocol and the leaderboard command."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard.metrics import compute
from fuzzygym.leaderboard.protocol import NOMINAL_SEEDS, evaluate, resolve, rows
from fuzzygym.leaderboard.store import ResultRecord, ResultStore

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


def test_the_engine_category_moves_each_pendulum_and_pendubot_task_to_pymunk():
    from fuzzygym.leaderboard.robustness import ENGINE_FRICTION, suite

    for task in ("hpend-step", "vpend-step", "vpend-gerber", "pendubot-swingup", "pendubot-balance"):
        moved = suite(task, categories=["engine"])
        assert [p.level for p in moved] == ["pymunk", "pymunk+friction"]
        plain, rough = (p.make_env(task).unwrapped.task for p in moved)
        assert plain.engine == rough.engine == "pymunk" and plain.coulomb_friction is None
        limit = get_task(task).torque_limit[0]
        assert rough.coulomb_friction[0] == pytest.approx(ENGINE_FRICTION[0] * limit)
        assert rough.viscous_friction[0] == pytest.approx(ENGINE_FRICTION[1] * limit)
    assert suite("dr106-step", categories=["engine"]) == []  # no pymunk build of the 3-D arm


def test_rows_and_markdown_report_what_a_controller_loses_on_the_other_engine(tmp_path):
    from fuzzygym.leaderboard.report import html, markdown
    from fuzzygym.leaderboard.robustness import suite

    ctrl = controllers.make("lqr", "pendubot-balance")
    records = evaluate("lqr", "pendubot-balance", "paper", seeds=(0,))
    for perturbation in suite("pendubot-balance", categories=["engine"]):
        trace = controllers.run_episode(ctrl, perturbation.make_env("pendubot-balance"), seed=0)
        metrics = compute(trace, get_task("pendubot-balance"))
        records.append(
            ResultRecord(
                "lqr",
                "pendubot-balance",
                metrics,
                suite="robust",
                category="engine",
                level=perturbation.level,
                seed=0,
                headline="ise",
            )
        )
    (row,) = rows(as_dicts(records))
    engine = row["engine"]
    assert set(engine) == {"analytic", "pymunk", "pymunk+friction"}
    # Without friction the rigid-body build balances as well as the equations (ISE within 1 %);
    # the elbow's Coulomb friction holds the Pendubot off the top, out of the goal region.
    assert engine["pymunk"]["headline"] == pytest.approx(engine["analytic"]["headline"], rel=0.01)
    assert engine["pymunk"]["success"] == 1.0 and engine["pymunk+friction"]["success"] == 0.0
    assert row["robustness_by_category"]["engine"] == 0.5
    text = markdown([row])
    assert "Moved to another engine" in text and "| lqr | paper |" in text and "yes / yes / no" in text
    html([row], {"command": "test"}, {}, tmp_path / "board.html")
    page = (tmp_path / "board.html").read_text()
    assert "<h2>Moved to another engine</h2>" in page and "(fails)" in page
