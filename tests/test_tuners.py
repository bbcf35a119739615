"""The tuner: real Optuna studies on real storages (SQLite, journal, PostgreSQL), real processes."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import optuna
import pytest
from optuna.trial import TrialState

from fuzzygym.envs import get_task
from fuzzygym.tuners import TuneConfig, tune
from fuzzygym.tuners.objective import NOMINAL, Cost, Objective, Scenario, draw_scenarios
from fuzzygym.tuners.report import summarize
from fuzzygym.tuners.space import select

ROOT = Path(__file__).resolve().parent.parent
TUNE = [sys.executable, str(ROOT / "scripts" / "tune.py")]
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}


def run_cli(*args, timeout=300):
    return subprocess.run(
        TUNE + list(args), capture_output=True, text=True, timeout=timeout, env=ENV, cwd=ROOT
    )


def finished(storage_url, name):
    study = optuna.load_study(study_name=name, storage=storage_url)
    return study, [t for t in study.trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)]


def test_a_20_trial_study_beats_the_paper_set(tmp_path):
    config = TuneConfig(
        task="vpend-step", controller="fpd", trials=20, storage=str(tmp_path / "s.db"), progress=False
    )
    study = tune(config)
    summary = summarize(config, study, tmp_path / "tuned", plots=False)
    assert len(study.trials) == 20
    assert study.trials[0].params["Tmax"] == 7.64  # the paper set is trial 0
    assert summary["best"]["cost"][0] < 0.5 * summary["paper"]["cost"][0]
    saved = Path(summary["saved"])
    assert saved.is_file()
    from fuzzygym import controllers

    reloaded = controllers.make("fpd", "vpend-step", params=saved)
    assert reloaded.params == pytest.approx(summary["best"]["params"])


def test_same_seed_and_fresh_storage_give_the_same_study(tmp_path):
    values = []
    for name in ("a", "b"):
        config = TuneConfig(
            task="hpend-step",
            controller="fpd",
            trials=8,
            seed=3,
            storage=str(tmp_path / f"{name}.db"),
            progress=False,
        )
        study = tune(config)
        values.append([(t.params, t.value, t.state) for t in study.trials])
    assert values[0] == values[1]


def test_journal_storage_and_resume(tmp_path):
    storage = f"journal:{tmp_path / 'study.log'}"
    config = TuneConfig(task="hpend-step", controller="fpd", trials=5, storage=storage, progress=False)
    tune(config)
    resumed = tune(TuneConfig(**{**config.__dict__, "trials": 8}))
    assert len(resumed.trials) == 8  # ran only the 3 missing trials
    assert [t.number for t in resumed.trials] == list(range(8))


def test_a_diverging_trial_is_recorded_with_its_reason_and_the_study_goes_on(tmp_path):
    task = get_task("vpend-step").replace(velocity_bound=(0.01,))  # any real motion "diverges"
    parameters = select(__import__("controllers").make("fpd", task).parameter_space(task), ["Tmax"])
    objective = Objective("fpd", task, parameters, {}, [Cost.parse("itae", task)])
    study = optuna.create_study(storage=f"sqlite:///{tmp_path / 'd.db'}")
    study.optimize(objective, n_trials=3)
    assert [t.state for t in study.trials] == [TrialState.PRUNED] * 3
    assert all("diverged at t =" in t.user_attrs["failure"] for t in study.trials)


def test_constraints_are_met_by_the_reported_best(tmp_path):
    from fuzzygym.tuners.objective import Constraint

    task = get_task("hpend-step")
    limit = Constraint.parse("effort<=20", task)
    assert limit.violation({"effort": 25.0}) == 5.0 and limit.violation({"effort": 10.0}) == -10.0
    assert Constraint.parse("success>=1", task).violation({"success": 0.0}) == 1.0
    config = TuneConfig(
        task="hpend-step",
        controller="fpd",
        trials=12,
        constraints=["effort<=20"],
        storage=str(tmp_path / "c.db"),
        progress=False,
    )
    summary = summarize(config, tune(config), tmp_path / "tuned", plots=False)
    assert summary["feasible"] and summary["best"]["metrics"]["effort"] <= 20  # the paper set spends 23


def test_the_default_study_searches_the_swing_up_numbers_only():
    task, parameters, fixed, costs = TuneConfig().validate()
    assert task.name == "pendubot-swingup" and costs[0].text == "swingup"
    assert [p.name for p in parameters] == ["k1", "k2", "k3", "k4", "mu1", "mu2", "lam", "G"]
    assert fixed["kp2"] == 21.65  # balancing keeps its printed gains


def test_robust_scenarios_are_fixed_draws_of_mismatch_delay_and_noise():
    task = get_task("dr106-step")
    a, b = draw_scenarios(task, 4, seed=1), draw_scenarios(task, 4, seed=1)
    assert a == b and a != draw_scenarios(task, 4, seed=2)
    for scenario in a:
        assert all(0.75 <= s <= 1.25 for s in scenario.param_scale.values())
        assert 0 <= scenario.delay <= 3 and 0 <= scenario.noise_std <= 0.01
    env = Scenario(param_scale={"m33": 1.2}, delay=2, noise_std=0.0).make_env(task)
    assert env.unwrapped.sim.plant_params.m33 == pytest.approx(9.6)
    assert NOMINAL.make_env(task).unwrapped.sim.plant_params.m33 == 8.0


def test_robust_and_multi_objective_studies_from_the_command_line(tmp_path):
    robust = run_cli(
        "--task",
        "vpend-step",
        "--controller",
        "fpd",
        "--params",
        "Tmax",
        "--trials",
        "4",
        "--robust",
        "2",
        "--aggregate",
        "cvar",
        "--storage",
        str(tmp_path / "r.db"),
        "--out",
        str(tmp_path / "out"),  # not the developer's runs/tuned, which the leaderboard reads
        "--no-plots",
        "--json",
    )
    assert robust.returncode == 0, robust.stderr
    summary = json.loads(robust.stdout)
    assert summary["study"].endswith("robust2-cvar") and summary["best"]["cost"][0] > 0
    multi = run_cli(
        "--task",
        "hpend-step",
        "--controller",
        "fpd",
        "--objectives",
        "itae,effort",
        "--trials",
        "10",
        "--storage",
        str(tmp_path / "m.db"),
        "--out",
        str(tmp_path / "out"),
        "--json",
    )
    assert multi.returncode == 0, multi.stderr
    summary = json.loads(multi.stdout)
    assert summary["pareto_front"] and all(len(e["values"]) == 2 for e in summary["pareto_front"])
    assert any(p.endswith("pareto.png") for p in summary["plots"])


def test_kill_9_mid_study_loses_no_finished_trial_and_the_restart_finishes_the_budget(tmp_path):
    storage = tmp_path / "kill.db"
    url = f"sqlite:///{storage}"
    args = [
        "--task",
        "vpend-step",
        "--controller",
        "fpd",
        "--trials",
        "30",
        "--storage",
        str(storage),
        "--out",
        str(tmp_path / "out"),  # not the developer's runs/tuned, which the leaderboard reads
        "--no-plots",
        "--json",
    ]
    worker = subprocess.Popen(
        TUNE + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV, cwd=ROOT
    )
    name = "vpend-step/fpd/itae"
    deadline = time.time() + 120
    before = []
    while time.time() < deadline:
        time.sleep(0.5)
        try:
            _, before = finished(url, name)
        except (KeyError, Exception):  # the study does not exist yet
            continue
        if len(before) >= 6:
            break
    worker.send_signal(signal.SIGKILL)
    worker.wait()
    study, before = finished(url, name)
    assert 6 <= len(before) < 30
    survivors = {t.number: t.value for t in before}
    time.sleep(7)  # past the heartbeat grace period: the killed trial is now stale
    restart = run_cli(*args)
    assert restart.returncode == 0, restart.stderr
    study, after = finished(url, name)
    assert {t.number: t.value for t in after if t.number in survivors} == survivors
    assert len(after) == 30
    assert all(t.state != TrialState.RUNNING for t in study.trials)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--controller", "fuzzy-magic"], "unknown controller 'fuzzy-magic'"),
        (["--task", "moon-landing"], "unknown task 'moon-landing'"),
        (
            ["--task", "hpend-step", "--controller", "fpd", "--params", "Gain"],
            "unknown parameter(s) ['Gain']",
        ),
        (["--task", "hpend-step", "--controller", "fpd", "--range", "Tmax=80:5"], "low 80.0 > high 5.0"),
        (
            ["--task", "hpend-step", "--controller", "fpd", "--range", "Tmax=5"],
            "must look like NAME=LOW:HIGH",
        ),
        (["--task", "hpend-step", "--controller", "fpd", "--objective", "speed"], "unknown metric 'speed'"),
        (
            ["--task", "hpend-step", "--controller", "fpd", "--storage", "ftp://example/db"],
            "unsupported scheme 'ftp'",
        ),
        (
            [
                "--task",
                "hpend-step",
                "--controller",
                "fpd",
                "--storage",
                "postgresql://nobody@127.0.0.1:1/none",
            ],
            "cannot open storage 'postgresql://nobody@127.0.0.1:1/none'",
        ),
        (
            ["--task", "hpend-step", "--controller", "fpd", "--trials", "0"],
            "trials = 0 must be an integer >= 1",
        ),
    ],
)
def test_bad_input_is_one_line_and_exit_code_2(args, fragment, tmp_path):
    if "--storage" not in args:
        args = args + ["--storage", str(tmp_path / "x.db")]
    result = run_cli(*args, timeout=60)
    assert result.returncode == 2
    assert fragment in result.stderr
    assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1


# ---------------------------------------------------------------------------------------------
# PostgreSQL: a real server started on loopback in a temporary directory (the postgres_url
# fixture of conftest.py).


def test_two_workers_on_postgresql_share_one_study(postgres_url, tmp_path):
    result = run_cli(
        "--task",
        "hpend-step",
        "--controller",
        "fpd",
        "--trials",
        "16",
        "--workers",
        "2",
        "--storage",
        postgres_url,
        "--no-plots",
        "--json",
        "--out",
        str(tmp_path),
    )
    assert result.returncode == 0, result.stderr
    study = optuna.load_study(study_name="hpend-step/fpd/itae", storage=postgres_url)
    numbers = [t.number for t in study.trials]
    assert len(numbers) == len(set(numbers))
    done = [t for t in study.trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)]
    assert 16 <= len(done) <= 17  # each worker checks the budget after its trial: one may overrun
    workers = {t.user_attrs.get("worker") for t in study.trials} - {None}
    assert workers == {0, 1}
