"""The evaluation protocol and the leaderboard command."""

import dataclasses
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym_robustness as rr
from fuzzygym.evaluation.metrics import compute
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


@pytest.mark.slow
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
    assert name == "tuned" and "Tmax_1" in values and provenance["trials"] == 500  # its robust study's
    assert provenance["robust_choice"]["chosen"].startswith(("mean, trial", "cvar, trial"))
    with pytest.raises(ValueError, match="no tuned set for pd on vpend-gerber"):
        resolve("pd", "vpend-gerber", "tuned")  # classical baselines ship no tuned set


def _robust_set_provenance() -> dict:
    """A robust set's file as scripts/robust_retune.py --record-cost leaves it: its saved study's
    own cost, and what made it (two studies and the choice)."""
    study = {"trials": 500, "simulated_periods": 4_956_660, "cpu_seconds": 7.3}
    return {
        "trials": 500,
        "trial_seconds": 54.5,
        "simulated_periods": 4_956_660,
        "cpu_seconds": 7.3,
        "making_cost": {
            "simulated_periods": 12_223_497,
            "cpu_seconds": 20.3,
            "studies": [{"study": "mean", **study}, {"study": "cvar", **study}],
            "choices": [{"chose": "mean, trial 452", "validated_sets": 31, "simulated_periods": 2_313_478}],
            "reproduced": True,
        },
    }


def test_a_tuned_sets_cost_is_what_made_it_in_periods_and_cpu_seconds():
    from fuzzygym.leaderboard.protocol import _cost_of, cost_note

    robust = _cost_of(_robust_set_provenance())
    # every study and the choice, not the saved study alone
    assert robust["simulated_periods"] == 12_223_497 and robust["cpu_seconds"] == 20.3
    assert "cost_estimated" not in robust
    assert cost_note(robust) == "1,000 trials in 2 studies + a choice of 31 sets"
    plain = _cost_of({"trials": 60, "trial_seconds": 14.0, "simulated_periods": 60_000, "cpu_seconds": 1.5})
    assert plain == {"simulated_periods": 60_000.0, "cpu_seconds": 1.5, "tuning_trials": 60.0}
    assert cost_note(plain) == "60 trials"
    older = _cost_of({"trials": 60, "trial_seconds": 14.0})  # saved before the tuner counted
    assert "simulated_periods" not in older and "cpu_seconds" not in older and cost_note(older) == "60 trials"
    provenance = _robust_set_provenance()
    provenance["making_cost"]["reproduced"] = False  # a re-run's cost, not the shipped trials'
    assert _cost_of(provenance)["cost_estimated"] == 1.0


def test_a_trained_policys_cost_is_its_configs_or_an_estimate_from_its_steps():
    from fuzzygym.leaderboard.protocol import _cost_of, cost_note

    config = {"timesteps": 900_000, "hyperparams": {"frame_skip": 2}, "wall_seconds": 64.9}
    recorded = _cost_of({**config, "simulated_periods": 1_803_000, "cpu_seconds": 120.5})
    assert recorded == {"simulated_periods": 1_803_000.0, "cpu_seconds": 120.5, "training_steps": 900_000.0}
    estimated = _cost_of(config)  # trained before train.py recorded them
    assert estimated["simulated_periods"] == 1_800_000 and estimated["cpu_seconds"] == 64.9
    assert estimated["cost_estimated"] == 1.0 and cost_note(estimated) == "900 k steps"
    assert _cost_of({"timesteps": 1000})["simulated_periods"] == 1000  # frame_skip 1 by default
    warm = {**config, "simulated_periods": 5_000_000, "cpu_seconds": 300.0}  # started from a model
    assert "cost_estimated" not in _cost_of({**warm, "warm_start": {"simulated_periods": 1_800_000}})
    assert _cost_of({**warm, "warm_start": {"estimated": True}})["cost_estimated"] == 1.0


@pytest.mark.parametrize("bad", [-1, "many", float("nan"), True, None])
def test_a_cost_that_is_not_a_number_is_named(bad):
    from fuzzygym.leaderboard.protocol import _cost_of

    with pytest.raises(ValueError, match=r"^simulated_periods = .* must be a finite number >= 0$"):
        _cost_of({"making_cost": {"simulated_periods": bad, "cpu_seconds": 1.0}})
    with pytest.raises(ValueError, match=r"^cpu_seconds = "):
        _cost_of({"timesteps": 10, "cpu_seconds": bad})
    with pytest.raises(ValueError, match=r"^making_cost = \[1, 2\] must be a mapping"):
        _cost_of({"making_cost": [1, 2]})


def test_rows_carry_the_cost_in_periods_and_cpu_seconds_and_the_trials_as_a_note():
    from fuzzygym.leaderboard.protocol import _cost_of

    def record(controller, params_name, cost, seed=0):
        return {
            "controller": controller,
            "params_name": params_name,
            "task": "hpend-step",
            "suite": "nominal",
            "category": "",
            "level": None,
            "seed": seed,
            "metrics": {"itae": 0.1, "success": 1.0, **cost},
        }

    trained = _cost_of({"timesteps": 900_000, "hyperparams": {"frame_skip": 2}, "wall_seconds": 64.9})
    results = [
        record("fpd", "paper", {}),
        record("fpd", "tuned", _cost_of(_robust_set_provenance())),
        record("fpd", "tuned", _cost_of(_robust_set_provenance()), seed=1),
        record("ppo", "trained", trained),
    ]
    by_row = {(r["controller"], r["params"]): r for r in rows(results)}
    tuned, paper, ppo = by_row["fpd", "tuned"], by_row["fpd", "paper"], by_row["ppo", "trained"]
    assert tuned["periods"] == 12_223_497 and isinstance(tuned["periods"], int)
    assert tuned["cpu_seconds"] == 20.3 and tuned["cost_estimated"] is False
    assert tuned["cost"] == "1,000 trials in 2 studies + a choice of 31 sets"
    assert (ppo["periods"], ppo["cpu_seconds"], ppo["cost_estimated"]) == (1_800_000, 64.9, True)
    assert ppo["cost"] == "900 k steps"
    assert (paper["periods"], paper["cpu_seconds"], paper["cost_estimated"], paper["cost"]) == (
        None,
        None,
        False,
        "",
    )


# A reduced robustness_v2 protocol for the RealAIGym rows (51 episodes instead of 722): the same
# code on fewer levels, repetitions and perturbation draws.
SMALL_ROBUSTNESS_V2 = dataclasses.replace(rr.V2, n_var=3, repetitions=2, perturbation_repetitions=3)


def test_realaigym_rows_carry_the_peer_scores():
    """Each RealAIGym task carries its own board's score and not the other board's."""
    table = rows(
        as_dicts(
            evaluate(
                "energy-lqr",
                "realaigym-pendubot",
                "paper",
                seeds=(0,),
                robustness_v2_protocol=SMALL_ROBUSTNESS_V2,
            )
        )
    )
    assert 0 < table[0]["extra"]["score_v2"] <= 1 and "score_v1" not in table[0]["extra"]
    import numpy as np

    from fuzzygym.controllers.adapter import EpisodeTrace
    from fuzzygym.leaderboard.protocol import extra_scores

    steps = 5000  # the boards' 10 s, held upright from the start: a success on either board
    held = EpisodeTrace(
        time=np.arange(steps + 1) * 0.002,
        state=np.tile([math.pi, 0.0, 0.0, 0.0], (steps + 1, 1)),
        reference=np.tile([math.pi, 0.0], (steps + 1, 1)),
        torque=np.zeros((steps, 1)),
        reward=np.zeros(steps),
        success=True,
        diverged=False,
        left_region=False,
    )
    on_a0 = extra_scores(held, get_task("realaigym-pendubot-a0"))
    assert set(on_a0) == {"score_v1"} and on_a0["score_v1"] > 0.9
    assert set(extra_scores(held, get_task("realaigym-pendubot"))) == {"score_v2"}


def test_a_realaigym_row_carries_the_robustness_v2_that_the_protocol_gives():
    """A row of the v2 board's task carries RealAIGym's robustness_v2 (overall and the six
    categories) as robustness_v2 computes it directly, seed 0, held by the first nominal record
    of its set; a task not on that design carries none."""
    records = evaluate(
        "energy-lqr", "realaigym-pendubot", "paper", seeds=(3, 0), robustness_v2_protocol=SMALL_ROBUSTNESS_V2
    )
    direct = rr.robustness_v2("energy-lqr", "realaigym-pendubot", {}, seed=0, protocol=SMALL_ROBUSTNESS_V2)
    assert direct.episodes == 51 and 0 < direct.score < 1
    carrying = [r for r in records if rr.METRIC in r.metrics]
    assert carrying == [records[0]] and records[0].seed == 3  # the first nominal record, only
    assert records[0].metrics[rr.METRIC] == direct.score
    assert {name: records[0].metrics[f"robustness_v2_{name}"] for name in rr.CATEGORIES} == direct.categories
    (row,) = rows(as_dicts(records))
    assert row["extra"]["score_robustness_v2"] == direct.score
    assert row["robustness_v2_by_category"] == direct.categories
    assert "score_v2" in row["extra"]
    other = rows(as_dicts(evaluate("energy-lqr", "pendubot-swingup", "paper", seeds=(0,))))[0]
    assert "score_robustness_v2" not in other["extra"] and other["robustness_v2_by_category"] == {}
    from fuzzygym.leaderboard.protocol import robustness_metrics

    # a task on no RealAIGym design: no run there (nor a controller needed)
    assert robustness_metrics("no-such-controller", get_task("pendubot-swingup"), [{}, {}]) == [{}, {}]


def test_an_a0_row_carries_the_archived_robustness_v1_and_not_robustness_v2():
    """The v1 board's task (design A.0) is scored on the archived robustness_v1: its five
    categories (no perturbations), an episode a success when any of its states passes
    (0.1, 0.1, 0.5, 0.5) of the goal, the overall 0.2 of each; the row keeps them as
    robustness_v1_by_category, and carries no robustness_v2."""
    from fuzzygym.leaderboard.protocol import board_protocol

    board = rr.board_for(get_task("realaigym-pendubot-a0"))
    assert board is not None and board.name == "robustness_v1" and board.metric == "score_robustness_v1"
    small = board_protocol(board, SMALL_ROBUSTNESS_V2)
    assert small.categories == rr.CATEGORIES[:5] and not small.final_state_only and small.n_var == 3
    records = evaluate(
        "energy-lqr", "realaigym-pendubot-a0", "paper", seeds=(0,), robustness_v2_protocol=SMALL_ROBUSTNESS_V2
    )
    direct = rr.robustness_v2("energy-lqr", "realaigym-pendubot-a0", {}, protocol=small)
    assert direct.episodes == rr.episode_count(get_task("realaigym-pendubot-a0"), small) == 30 + 6 + 6 + 3 + 3
    assert set(direct.categories) == set(rr.CATEGORIES[:5])
    assert direct.score == sum(0.2 * direct.categories[c] for c in rr.CATEGORIES[:5]) and direct.score > 0.5
    (row,) = rows(as_dicts(records))
    assert row["extra"]["score_robustness_v1"] == direct.score
    assert row["robustness_v1_by_category"] == direct.categories
    assert "score_robustness_v2" not in row["extra"] and row["robustness_v2_by_category"] == {}


def test_realaigym_rows_of_several_sets_each_carry_their_own_robustness_v2(tmp_path, monkeypatch):
    """A group's sets (run-all's paper and tuned), their suite's episodes and their robustness_v2
    episodes are one rollout; each row carries its own set's scores, robustness_v2_scores' of
    them, and each suite episode's metrics are those of the suite's rollout alone."""
    from fuzzygym.leaderboard import protocol

    other = tmp_path / "weak.yaml"
    other.write_text("ke: 3.0\n")
    rollouts = []
    for name in ("run_batch", "run_batch_traced"):
        real = getattr(protocol, name)
        monkeypatch.setattr(
            protocol, name, lambda *a, _real=real, _name=name, **k: rollouts.append(_name) or _real(*a, **k)
        )
    sets = ["paper", str(other)]
    records = protocol.evaluate_sets(
        "energy-lqr",
        "realaigym-pendubot",
        sets,
        suite="robust",
        seeds=(0,),
        robustness_v2_protocol=SMALL_ROBUSTNESS_V2,
    )
    assert rollouts == ["run_batch_traced"]
    by_set = {row["params"]: row["extra"]["score_robustness_v2"] for row in rows(as_dicts(records))}
    want = rr.robustness_v2_scores(
        "energy-lqr", "realaigym-pendubot", [None, {"ke": 3.0}], protocol=SMALL_ROBUSTNESS_V2
    )
    assert by_set == {"paper": want[0], "weak.yaml": want[1]} and want[0] != want[1]

    monkeypatch.setattr(rr, "board_for", lambda task: None)  # the suite's rollout alone
    alone = protocol.evaluate_sets("energy-lqr", "realaigym-pendubot", sets, suite="robust", seeds=(0,))
    assert rollouts[1:] == ["run_batch"] and len(alone) == len(records) > 2 * 30
    for got, want_record in zip(records, alone, strict=True):
        extra = {
            k: v
            for k, v in got.metrics.items()
            if not k.startswith(("score_robustness_v2", rr.METRIC_PREFIX))
        }
        where = (got.params_name, got.category, got.level, got.seed)
        assert where == (want_record.params_name, want_record.category, want_record.level, want_record.seed)
        assert set(extra) == set(want_record.metrics), where
        for name, value in want_record.metrics.items():  # to the bit, NaN equal to NaN
            assert repr(extra[name]) == repr(value), (where, name)


@pytest.mark.slow
def test_a_learned_realaigym_row_carries_its_robustness_v2():
    """The learned row (sac-lqr, its model in models/) is scored by the same protocol: its
    policy acts on the protocol's perturbed observations with the task's own torque limit."""
    tiny = dataclasses.replace(SMALL_ROBUSTNESS_V2, n_var=1, repetitions=1, perturbation_repetitions=1)
    records = evaluate("sac-lqr", "realaigym-pendubot", "trained", seeds=(0,), robustness_v2_protocol=tiny)
    _, values, _ = resolve("sac-lqr", "realaigym-pendubot", "trained")
    direct = rr.robustness_v2("sac-lqr", "realaigym-pendubot", values, protocol=tiny)
    assert direct.episodes == 15
    (row,) = rows(as_dicts(records))
    assert row["extra"]["score_robustness_v2"] == direct.score and direct.score > 0
    assert row["robustness_v2_by_category"] == direct.categories


def run_cli(*args):
    return subprocess.run(CLI + list(args), capture_output=True, text=True, env=ENV, cwd=ROOT)


@pytest.mark.slow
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


@pytest.mark.slow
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
    from fuzzygym.evaluation.robustness import ENGINE_FRICTION, suite

    for task in ("hpend-step", "vpend-step", "vpend-gerber", "pendubot-swingup", "pendubot-balance"):
        moved = suite(task, categories=["engine"])
        assert [p.level for p in moved] == ["pymunk", "pymunk+friction/10", "pymunk+friction"]
        plain, light, rough = (p.make_env(task).unwrapped.task for p in moved)
        assert plain.engine == light.engine == rough.engine == "pymunk" and plain.coulomb_friction is None
        limit = get_task(task).torque_limit[0]  # joint 0 is actuated: its share of the limit
        assert rough.coulomb_friction[0] == pytest.approx(ENGINE_FRICTION[0] * limit)
        assert rough.viscous_friction[0] == pytest.approx(ENGINE_FRICTION[1] * limit)
        assert light.coulomb_friction == pytest.approx(tuple(0.1 * c for c in rough.coulomb_friction))
    assert suite("dr106-step", categories=["engine"]) == []  # no pymunk build of the 3-D arm


def test_rows_and_markdown_report_what_a_controller_loses_on_the_other_engine(tmp_path):
    from fuzzygym.evaluation.robustness import suite
    from fuzzygym.leaderboard.report import html, markdown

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
    assert set(engine) == {"analytic", "pymunk", "pymunk+friction/10", "pymunk+friction"}
    # Without friction the rigid-body build balances as well as the equations (ISE within 1 %);
    # the elbow's Coulomb friction holds the Pendubot off the top, out of the goal region, at
    # RealAIGym's identified level and at a tenth of it (tests/test_robustness_engine.py).
    assert engine["pymunk"]["headline"] == pytest.approx(engine["analytic"]["headline"], rel=0.01)
    assert engine["pymunk"]["success"] == 1.0 and engine["pymunk+friction"]["success"] == 0.0
    assert engine["pymunk+friction/10"]["success"] == 0.0
    assert row["robustness_by_category"]["engine"] == pytest.approx(1 / 3)
    text = markdown([row])
    assert "Moved to another engine" in text and "| lqr | paper |" in text and "yes / yes / no" in text
    html([row], {"command": "test"}, {}, tmp_path / "board.html")
    page = (tmp_path / "board.html").read_text()
    section = page[page.index('<section class="task" id="task-pendubot-balance"') :]
    assert "<h3>Moved to another engine</h3>" in section and "(fails)" in section


def test_a_file_equal_to_the_paper_set_is_a_row_beside_the_paper_row(tmp_path):
    import yaml

    paper = evaluate("fpd", "hpend-step", "paper", seeds=(0, 1))
    same = tmp_path / "same.yaml"
    same.write_text(yaml.safe_dump({"params": dict(paper[0].params)}))
    again = evaluate("fpd", "hpend-step", str(same), seeds=(0, 1))
    assert again[0].params_hash == paper[0].params_hash
    with ResultStore(tmp_path / "lb.db") as store:
        store.add_many(paper)
        store.add_many(again)
        table = {r["params"]: r for r in rows(store.query())}
    assert set(table) == {"paper", "same.yaml"}
    assert table["paper"]["success"] == table["same.yaml"]["success"] == 1.0
    assert table["paper"]["headline"] == table["same.yaml"]["headline"]


def test_a_label_whose_values_changed_shows_its_newest_values_only():
    def result(i, kp, itae):
        return {
            "id": i,
            "controller": "fpd",
            "params_name": "tuned",
            "params": {"kp": kp},
            "task": "hpend-step",
            "suite": "nominal",
            "category": "",
            "level": None,
            "seed": i % 2,
            "code_version": f"v{kp}",
            "metrics": {"itae": itae, "success": 1.0},
        }

    old = [result(1, 1.0, 9.0), result(2, 1.0, 9.0)]
    new = [result(3, 2.0, 1.0), result(4, 2.0, 1.0)]
    (row,) = rows(old + new)  # re-tuned: the old set's episodes are not averaged in
    assert row["headline"] == 1.0 and row["code_version"] == "v2.0"


def test_a_set_evaluated_again_after_another_is_the_one_shown(tmp_path):
    """Storing an episode again updates its row in place (it keeps its id): a tuned set evaluated,
    replaced by another, then shipped again and re-evaluated must be the row the board shows."""

    def records(kp: float, itae: float, when: str) -> list[ResultRecord]:
        return [
            ResultRecord(
                "fpd", "hpend-step", {"itae": itae, "success": 1.0}, params_name="tuned",
                params={"kp": kp}, seed=seed, headline="itae", timestamp=when,
            )
            for seed in (0, 1)
        ]  # fmt: skip

    with ResultStore(tmp_path / "lb.db") as store:
        store.add_many(records(1.0, 9.0, "2026-12-18T10:00:00+00:00"))
        store.add_many(records(2.0, 5.0, "2026-12-18T11:00:00+00:00"))
        store.add_many(records(1.0, 9.0, "2026-12-18T12:00:00+00:00"))  # the first set again
        stored = store.query()
        (row,) = rows(stored)
    first = [r for r in stored if r["params"] == {"kp": 1.0}]
    assert max(r["id"] for r in first) < min(r["id"] for r in stored if r["params"] == {"kp": 2.0})
    assert row["headline"] == 9.0


SHIPPED = ROOT / "docs" / "leaderboard.json"


@pytest.mark.slow
def test_show_on_a_fresh_checkout_prints_the_shipped_board_and_creates_nothing(tmp_path):
    board = json.loads(SHIPPED.read_text())
    version = board["header"]["code_version"]
    assert version and all(r["code_version"] for r in board["rows"])
    done = subprocess.run(
        [*CLI, "show"], capture_output=True, text=True, env={**ENV, "COLUMNS": "80"}, cwd=tmp_path
    )
    assert done.returncode == 0, done.stderr
    said = " ".join(done.stdout.split())  # the source line, folded at 80 columns, comes first
    assert said.startswith(f"Rows from the board shipped in {SHIPPED} (code version {version},"), said[:300]
    assert "no local store at runs/leaderboard.db" in said[:400]
    assert "…" not in done.stdout  # at 80 columns no name is cut
    for row in board["rows"]:
        assert row["task"] in done.stdout and row["controller"] in done.stdout
    assert list(tmp_path.iterdir()) == []  # no runs/leaderboard.db


def test_show_md_fills_the_code_version_from_the_rows(tmp_path, monkeypatch, capsys, command_module):
    cli = command_module("leaderboard")
    monkeypatch.chdir(tmp_path)
    assert cli.main(["show", "--format", "md"]) == 0  # the shipped board
    out, err = capsys.readouterr()
    version = json.loads(SHIPPED.read_text())["header"]["code_version"]
    assert f"- code version: `{version}`" in out and "shipped" in err
    with ResultStore(tmp_path / "lb.db") as store:
        store.add(
            ResultRecord(
                "pd", "hpend-step", {"itae": 0.5, "success": 1.0}, headline="itae", code_version="abc1234"
            )
        )
    assert cli.main(["--store", "lb.db", "show", "--format", "md"]) == 0
    out, err = capsys.readouterr()
    assert "- code version: `abc1234`" in out and "| pd | paper |" in out
    assert err.startswith("Rows from the local store lb.db (1 episodes, code version abc1234)")
    assert cli.main(["--store", "lb.db", "show"]) == 0
    out, _ = capsys.readouterr()
    assert out.startswith("Rows from the local store lb.db") and "hpend-step" in out


def test_show_an_empty_or_missing_store(tmp_path, monkeypatch, capsys, command_module):
    cli = command_module("leaderboard")
    monkeypatch.chdir(tmp_path)
    ResultStore("empty.db").close()
    assert cli.main(["--store", "empty.db", "show"]) == 0
    out, err = capsys.readouterr()
    assert out == "" and "holds no results" in err and "evaluate" in err and "run-all" in err
    assert cli.main(["--store", "nowhere.db", "show"]) == 2
    _, err = capsys.readouterr()
    one_error_line(err, "no leaderboard store at 'nowhere.db'")
    assert not Path("nowhere.db").exists()


def test_show_refuses_an_optuna_database_and_writes_nothing_into_it(
    tmp_path, monkeypatch, capsys, command_module
):
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    monkeypatch.chdir(tmp_path)
    study = optuna.create_study(storage="sqlite:///study.db")
    study.optimize(lambda t: t.suggest_float("x", 0, 1), n_trials=1)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert command_module("leaderboard").main(["--store", "study.db", "show"]) == 2
    _, err = capsys.readouterr()
    assert "not a leaderboard store" in err and err.count("\n") == 1 and "Traceback" not in err
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def one_error_line(err: str, fragment: str) -> None:
    assert err.startswith("leaderboard.py: error: ") and err.count("\n") == 1, err
    assert fragment in err, err


def test_show_html_to_a_directory_or_an_unwritable_place_is_one_line(
    tmp_path, monkeypatch, capsys, command_module
):
    cli = command_module("leaderboard")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").mkdir()
    (tmp_path / "blocker").write_text("a file, not a folder")
    with ResultStore("lb.db") as store:
        store.add(ResultRecord("pd", "hpend-step", {"itae": 0.5, "success": 1.0}, headline="itae"))
    for out, fragment in (("out", "is a directory"), ("blocker/page.html", "blocker/page.html")):
        assert cli.main(["--store", "lb.db", "show", "--format", "html", "--out", out]) == 2
        one_error_line(capsys.readouterr().err, fragment)
    assert cli.main(["--store", "lb.db", "show", "--format", "html", "--out", "ok/page.html"]) == 0
    assert "pd" in Path("ok/page.html").read_text()


@pytest.mark.parametrize(
    "text, fragment",
    [("kp: [1, 2\n", "is not valid YAML/JSON"), ("1: 2.0\nkp: 3.0\n", "key 1")],
)
def test_evaluate_a_bad_parameter_file_is_one_line(
    text, fragment, tmp_path, monkeypatch, capsys, command_module
):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "set.yaml").write_text(text)
    argv = ["--store", "lb.db", "evaluate", "--task", "hpend-step", "--controller", "fpd"]
    argv += ["--params", "set.yaml"]
    assert command_module("leaderboard").main(argv) == 2
    one_error_line(capsys.readouterr().err, fragment)


def same_records(got, want):
    """Records equal field for field, their metrics to the bit (NaN where NaN)."""
    assert len(got) == len(want)
    for a, b in zip(got, want):
        where = (a.suite, a.category, a.level, a.seed)
        assert (a.controller, a.task, a.params_name, a.params, a.headline) == (
            b.controller,
            b.task,
            b.params_name,
            b.params,
            b.headline,
        ), where
        assert (a.suite, a.category, a.level, a.seed) == (b.suite, b.category, b.level, b.seed)
        assert a.metrics.keys() == b.metrics.keys(), where
        for key, value in b.metrics.items():
            got_value = a.metrics[key]
            assert got_value == value or (math.isnan(got_value) and math.isnan(value)), (*where, key)


@pytest.mark.parametrize(
    ("controller", "task", "params"),
    [
        ("fpd", "hpend-step", "paper"),
        ("pendubot-fuzzy", "pendubot-swingup", "paper"),
        ("energy-lqr", "realaigym-pendubot", "paper"),
    ],
)
def test_the_batched_protocol_scores_every_episode_as_the_episode_by_episode_one(controller, task, params):
    """The nominal seeds and the robustness suite (engines included) run as one batch; each
    record equals the one the reference path gives, each episode run alone through
    run_episode in its perturbed environment and scored alone (the RealAIGym scores too)."""
    from fuzzygym.evaluation.robustness import suite
    from fuzzygym.leaderboard.protocol import evaluate_episodes

    small = {"robustness_v2_protocol": SMALL_ROBUSTNESS_V2}  # on the RealAIGym v2 task
    records = evaluate(controller, task, params, "robust", **small)
    assert any(r.category == "engine" for r in records) or not suite(task, categories=["engine"])
    same_records(records, evaluate_episodes(controller, task, params, "robust", **small))


def test_several_parameter_sets_in_one_batch_are_each_sets_own_evaluation():
    from fuzzygym.leaderboard.protocol import evaluate_sets

    both = evaluate_sets("fpid", "vpend-gerber", ["paper", "tuned"], "robust")
    alone = evaluate("fpid", "vpend-gerber", "paper", "robust") + evaluate(
        "fpid", "vpend-gerber", "tuned", "robust"
    )
    same_records(both, alone)
    assert {r.params_name for r in both} == {"paper", "tuned"}
    with pytest.raises(ValueError, match="give a list of parameter set names"):
        evaluate_sets("fpid", "vpend-gerber", "paper")


def test_run_all_plans_longest_first_on_whichever_worker_ends_a_group_first():
    from fuzzygym.leaderboard import schedule

    groups = schedule.job_groups(schedule.jobs_for_all("robust"))
    assert len(groups) < len(schedule.jobs_for_all("robust"))  # paper and tuned sets share a batch
    assert ("fpd", "vpend-step", ("paper", "tuned"), "robust") in groups
    costs = {group: schedule.group_cost(group) for group in groups}
    # Two workers taking groups as they go idle, each clocked by the estimates (set-ups included).
    remaining, setups, clocks, taken = list(groups), [set(), set()], [0.0, 0.0], [[], []]
    while remaining:
        k = min((0, 1), key=lambda j: clocks[j])
        other = (setups[1 - k], max(0.0, clocks[1 - k] - clocks[k]))
        group = schedule.next_group(remaining, costs, setups[k], [other])
        if group is None:  # the other ends the rest sooner: this one waits for it
            clocks[k] = clocks[1 - k]
            continue
        remaining.remove(group)
        clocks[k] += costs[group] + schedule.setup_cost(schedule.needs(group) - setups[k])
        setups[k] |= schedule.needs(group)
        taken[k].append(group)
    assert sorted(taken[0] + taken[1]) == sorted(groups)
    for mine in taken:  # the longest first, on each worker
        assert [costs[g] for g in mine] == sorted((costs[g] for g in mine), reverse=True)
    # The longest groups (robustness_v2's, each about a fifth of the work) went to both workers,
    # not one after another to the one that had set up their plant: both end together.
    v2 = sorted(groups, key=lambda g: -costs[g])[:3]
    assert {g for g in v2 if g in taken[0]} and {g for g in v2 if g in taken[1]}
    assert abs(clocks[0] - clocks[1]) <= max(costs[g] for g in groups if g not in v2)
    assert max(clocks) <= 0.51 * (sum(costs.values()) + sum(schedule.setup_cost(setup) for setup in setups))


def test_a_worker_sets_up_another_plant_only_where_that_ends_the_group_sooner():
    from fuzzygym.leaderboard import schedule

    long, short = (
        ("fpd", "vpend-step", ("paper", "tuned"), "robust"),
        ("pd", "vpend-step", ("paper",), "robust"),
    )
    plant = schedule.needs(long)
    assert schedule.needs(short) == plant and schedule.setup_cost(plant) > 0.2
    costs = {long: 10.0, short: 0.1}
    # the other worker has the plant and is nearly done: there the group starts sooner
    assert schedule.next_group([long], costs, set(), [(plant, 0.1)]) is None
    assert schedule.next_group([short], costs, set(), [(plant, 0.1)]) is None
    # ... but it will be busy with the long group: the short one ends sooner here
    assert schedule.next_group([long, short], costs, set(), [(plant, 0.1)]) == short
    # the other is busy for a while: the long group starts here now
    assert schedule.next_group([long, short], costs, set(), [(plant, 30.0)]) == long
    # nobody busy: the idle worker takes the longest
    assert schedule.next_group([long, short], costs, set(), [(set(), 0.0)]) == long
    assert schedule.next_group([short, long], costs, set(plant), [(set(), 0.0)]) == long


@pytest.mark.slow
def test_run_all_batched_and_episode_by_episode_store_the_same_rows(tmp_path):
    from fuzzygym.leaderboard import schedule

    jobs = [
        ("fpd", "hpend-step", "paper", "nominal"),
        ("fpd", "hpend-step", "tuned", "nominal"),
        ("pd", "vpend-step", "paper", "nominal"),
        ("lqr", "pendubot-balance", "paper", "nominal"),
    ]
    tables = []
    for reference in (True, False):
        with ResultStore(tmp_path / f"{reference}.db") as store:
            seconds = schedule.run_jobs(jobs, store, workers=2, progress=False, reference=reference)
            tables.append(rows(store.query()))
    assert json.dumps(tables[0], sort_keys=True) == json.dumps(tables[1], sort_keys=True)
    assert len(tables[1]) == 4 and len(seconds) == 3 and {w for w, _ in seconds.values()} == {0, 1}


@pytest.mark.parametrize(
    ("controller", "task", "params"), [("fpd", "hpend-step", "tuned"), ("ppo", "pendubot-balance", "trained")]
)
def test_the_seed_0_trace_run_all_hands_the_figures_is_the_episode_they_plotted(controller, task, params):
    """run-all's figures plot each row's nominal seed-0 episode from its batch instead of running
    it again: it is the episode figures_for ran, run_episode in gym.make's environment, to the bit."""
    from fuzzygym.leaderboard.protocol import evaluate_sets

    traces = {}
    evaluate_sets(controller, task, [params], "nominal", traces=traces)
    _, values, _ = resolve(controller, task, params)
    alone = controllers.run_episode(controllers.make(controller, task, values), seed=0)
    for field in ("time", "state", "reference", "torque", "reward"):
        assert (getattr(traces[params], field) == getattr(alone, field)).all(), field
    assert (traces[params].success, traces[params].left_region) == (alone.success, alone.left_region)
