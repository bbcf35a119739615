"""The tuner: real Optuna studies on real storages (SQLite, journal, PostgreSQL), real processes."""

import dataclasses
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


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
def test_journal_storage_and_resume(tmp_path):
    storage = f"journal:{tmp_path / 'study.log'}"
    config = TuneConfig(task="hpend-step", controller="fpd", trials=5, storage=storage, progress=False)
    tune(config)
    resumed = tune(dataclasses.replace(config, trials=8))
    assert len(resumed.trials) == 8  # ran only the 3 missing trials
    assert [t.number for t in resumed.trials] == list(range(8))


@pytest.mark.slow
def test_a_diverging_trial_is_recorded_with_its_reason_and_the_study_goes_on(tmp_path):
    task = get_task("vpend-step").replace(velocity_bound=(0.01,))  # any real motion "diverges"
    parameters = select(__import__("controllers").make("fpd", task).parameter_space(task), ["Tmax"])
    objective = Objective("fpd", task, parameters, {}, [Cost.parse("itae", task)])
    study = optuna.create_study(storage=f"sqlite:///{tmp_path / 'd.db'}")
    study.optimize(objective, n_trials=3)
    assert [t.state for t in study.trials] == [TrialState.PRUNED] * 3
    assert all("diverged at t =" in t.user_attrs["failure"] for t in study.trials)


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
@pytest.mark.parametrize("batch", ["1", "4"])
def test_kill_9_mid_study_loses_no_finished_trial_and_the_restart_finishes_the_budget(tmp_path, batch):
    """Also in batches: the killed worker's running batch is failed by the heartbeat (one thread
    beats the whole batch), and the restart runs the missing trials. The batched study gets
    more trials, so that the kill lands mid-study: 30 in batches of 4 took 0.57 s here, less
    than the poll once took to see 6 finished (it then found all 30 done)."""
    storage = tmp_path / "kill.db"
    url = f"sqlite:///{storage}"
    trials = {"1": 30, "4": 120}[batch]  # 2.8 s and 2.1 s here, run alone
    args = [
        "--task",
        "vpend-step",
        "--controller",
        "fpd",
        "--trials",
        str(trials),
        "--storage",
        str(storage),
        "--out",
        str(tmp_path / "out"),  # not the developer's runs/tuned, which the leaderboard reads
        "--no-plots",
        "--json",
        "--batch",
        batch,
    ]
    worker = subprocess.Popen(
        TUNE + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV, cwd=ROOT
    )
    name = "vpend-step/fpd/itae"
    deadline = time.time() + 120
    before = []
    while time.time() < deadline:
        time.sleep(0.1)
        try:
            _, before = finished(url, name)
        except (KeyError, Exception):  # the study does not exist yet
            continue
        if len(before) >= 6:
            break
    worker.send_signal(signal.SIGKILL)
    worker.wait()
    study, before = finished(url, name)
    assert 6 <= len(before) < trials
    survivors = {t.number: t.value for t in before}
    time.sleep(7)  # past the heartbeat grace period: the killed trial is now stale
    restart = run_cli(*args)
    assert restart.returncode == 0, restart.stderr
    study, after = finished(url, name)
    assert {t.number: t.value for t in after if t.number in survivors} == survivors
    assert len(after) == trials
    assert all(t.state != TrialState.RUNNING for t in study.trials)


def test_a_trial_killed_before_its_first_heartbeat_is_failed_and_the_resumed_study_finishes(tmp_path):
    """A process killed between creating its trial and its heartbeat thread's first beat leaves a
    running trial without a heartbeat, which Optuna's stale check never fails; it filled the
    budget of the restart, which then waited for it for ever (the kill -9 test hung so, once in
    a few runs). Such a trial that started longer ago than the grace period is now failed."""
    import datetime

    from fuzzygym.tuners.budget import Budget
    from fuzzygym.tuners.storage import GRACE_SECONDS
    from fuzzygym.tuners.study import _prepare

    config = TuneConfig(
        task="hpend-step", controller="fpd", trials=3, storage=str(tmp_path / "s.db"), progress=False
    )
    study = _prepare(config)[0]
    orphan = optuna.trial.create_trial(state=TrialState.RUNNING)
    orphan.datetime_start = datetime.datetime.now() - datetime.timedelta(seconds=GRACE_SECONDS + 5)
    young = optuna.trial.create_trial(state=TrialState.RUNNING)  # a live process, about to beat
    orphan_id, young_id = (study._storage.create_new_trial(study._study_id, t) for t in (orphan, young))
    assert Budget(study, 3, datetime.datetime.now()).counts() == (0, 1, 0)
    assert study._storage.get_trial(orphan_id).state == TrialState.FAIL
    assert study._storage.get_trial(young_id).state == TrialState.RUNNING
    study._storage.set_trial_state_values(young_id, TrialState.FAIL)  # (its process was killed too)

    orphan_id = study._storage.create_new_trial(study._study_id, orphan)
    resumed = tune(dataclasses.replace(config, timeout=60.0))  # before: 2 trials, then the timeout
    done = [t for t in resumed.trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)]
    assert len(done) == 3
    assert resumed._storage.get_trial(orphan_id).state == TrialState.FAIL


@pytest.mark.slow
def test_a_study_stopped_and_resumed_equals_one_run_straight_through(tmp_path):
    """One trial at a time (``batch=1``): stopped after any trial. A batched study resumes equal
    when stopped between batches (tests/test_batched_studies.py)."""

    def config(name, trials):
        return TuneConfig(
            task="hpend-step",
            controller="fpd",
            trials=trials,
            batch=1,
            seed=5,
            storage=str(tmp_path / name),
            progress=False,
        )

    straight = tune(config("a.db", 12))
    tune(config("b.db", 6))
    resumed = tune(config("b.db", 12))  # a new sampler, as in a new process: seeded from the history
    assert [(t.params, t.value, t.state) for t in resumed.trials] == [
        (t.params, t.value, t.state) for t in straight.trials
    ]


@pytest.mark.slow
def test_the_settings_are_the_study_s_identity_and_a_resume_with_others_is_refused(tmp_path):
    base = tmp_path / "base.yaml"
    base.write_text("Tmax: 9.0\n")
    config = TuneConfig(
        task="vpend-step",
        controller="fpd",
        trials=2,
        ranges={"Tmax": (5.0, 10.0)},
        storage=str(tmp_path / "s.db"),
        progress=False,
    )
    study = tune(config)
    assert study.user_attrs["fuzzygym.settings"]["space"]["Tmax"][:2] == [5.0, 10.0]
    for change, fragment in (
        ({"ranges": {"Tmax": (8.0, 10.0)}}, "--range Tmax: the study searches 5:10, this command 8:10"),
        ({"base_params": str(base)}, "--base: the study's base set has Tmax = 7.64, this command's 9.0"),
        ({"sampler": "random"}, "--sampler"),
        ({"robust": 2, "study_name": study.study_name}, "--robust"),
        ({"objectives": ["itae", "effort"], "study_name": study.study_name}, "--objective/--objectives"),
    ):
        with pytest.raises(ValueError, match="choose another --study-name") as refused:
            tune(dataclasses.replace(config, trials=4, **change))
        assert fragment in str(refused.value)
    assert len(tune(dataclasses.replace(config, trials=3)).trials) == 3  # the same settings resume
    legacy = optuna.create_study(study_name="old", storage=f"sqlite:///{tmp_path / 's.db'}")
    legacy.optimize(lambda t: t.suggest_float("Tmax", 1, 2), n_trials=1)
    with pytest.raises(ValueError, match="no record of its settings"):
        tune(dataclasses.replace(config, study_name="old"))


@pytest.mark.slow
def test_the_paper_set_is_a_trial_only_inside_the_ranges_and_the_saved_set_never_loses_to_it(tmp_path):
    outside = TuneConfig(
        task="vpend-step",
        controller="fpd",
        trials=3,
        ranges={"Tmax": (12.0, 20.0)},
        storage=str(tmp_path / "o.db"),
        progress=False,
    )
    study = tune(outside)  # Tmax 7.64 is outside: not enqueued (Optuna would warn and run it)
    assert all(12.0 <= t.params["Tmax"] <= 20.0 for t in study.trials)
    summary = summarize(outside, study, tmp_path / "tuned", plots=False)
    assert summary["paper"]["inside_ranges"] is False and summary["best"]["source"].startswith("trial")
    assert 12.0 <= summary["best"]["params"]["Tmax"] <= 20.0
    # Inside the ranges, a study whose trials are all worse (here: its paper trial never ran)
    # saves the paper set rather than its best trial.
    inside = TuneConfig(
        task="vpend-step",
        controller="fpd",
        trials=1,
        search=["Tmax"],
        storage=":memory:",
        study_name="worse",
        progress=False,
    )
    from fuzzygym.tuners.study import _prepare

    study, objective, _, _ = _prepare(inside)
    study.enqueue_trial({"Tmax": 0.3})  # a poor gain
    study.optimize(objective, n_trials=1)
    summary = summarize(inside, study, tmp_path / "tuned2", plots=False)
    assert summary["paper"]["inside_ranges"] is True
    assert summary["best"]["cost"][0] == summary["paper"]["cost"][0] < study.best_value
    assert summary["best"]["params"]["Tmax"] == 7.64 and "paper set" in summary["best"]["source"]
    assert "paper set" in Path(summary["saved"]).read_text()


def test_storages_that_are_not_optuna_s_are_refused_and_left_as_they_were(tmp_path):
    import sqlite3

    from fuzzygym.tuners.storage import open_storage

    other = tmp_path / "other.db"
    with sqlite3.connect(other) as connection:
        connection.execute("CREATE TABLE inventory (item TEXT)")
    before = other.read_bytes()
    with pytest.raises(ValueError, match=r"tables that are not Optuna's \(inventory\)"):
        open_storage(str(other))
    assert other.read_bytes() == before
    (tmp_path / "garbage.log").write_text("{not json\n")
    with pytest.raises(ValueError, match="is not an Optuna journal"):
        open_storage(f"journal:{tmp_path / 'garbage.log'}")
    with pytest.raises(ValueError, match="names no file"):
        open_storage("journal:")
    with pytest.raises(ValueError, match=r"cannot write in '/proc'|cannot create folder"):
        open_storage("/proc/x/x.db")
    assert not (tmp_path / "x").exists()
    for url in ("sqlite://", "sqlite:///:memory:"):  # no file: the in-memory storage
        assert isinstance(open_storage(url), optuna.storages.InMemoryStorage)
    with pytest.raises(ValueError, match="lives in one process"):
        TuneConfig(task="hpend-step", controller="fpd", workers=2, storage="sqlite://").validate()


def test_silently_ignored_settings_are_refused():
    base = TuneConfig(task="hpend-step", controller="fpd")
    for change, fragment in (
        ({"search": ["Tmax"], "ranges": {"Emax": (10.0, 20.0)}}, "Emax is not searched"),
        ({"objective": ""}, "objective '' is empty"),
        ({"objectives": ["", ""]}, "has an empty entry"),
        ({"seed": -1}, "seed = -1 must be an integer in [0, 2**32)"),
        ({"seed": 2**32}, "seed = 4294967296"),
        ({"aggregate": "cvar"}, "needs robust"),
    ):
        with pytest.raises(ValueError) as refused:
            dataclasses.replace(base, **change).validate()
        assert fragment in str(refused.value)
    gym_id = TuneConfig(task="fuzzygym/HorizontalPendulumStep-v1", controller="fpd")
    assert gym_id.task == "hpend-step" and gym_id.name() == "hpend-step/fpd/itae"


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
        args = [*args, "--storage", str(tmp_path / "x.db")]
    result = run_cli(*args, timeout=60)
    assert result.returncode == 2
    assert fragment in result.stderr
    assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1


# ---------------------------------------------------------------------------------------------
# PostgreSQL: a real server started on loopback in a temporary directory (the postgres_url
# fixture of conftest.py).


@pytest.mark.slow
@pytest.mark.parametrize("batch", ["1", "4"])
def test_two_workers_on_postgresql_share_one_study(postgres_url, tmp_path, batch):
    result = run_cli(
        "--batch",
        batch,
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
    assert len(done) == 16  # exact: a worker starts no trial the others' running ones would overrun
    workers = {t.user_attrs.get("worker") for t in study.trials} - {None}
    assert workers == {0, 1}
    if batch != "1":  # a batch is reserved within the budget before it is drawn: none fails unrun
        assert not [t.number for t in study.trials if t.user_attrs.get("over_budget")]


@pytest.mark.parametrize("sampler", ["tpe", "random", "cmaes"])
def test_the_resumable_sampler_proposes_what_optuna_alone_would_and_resumes_where_it_stopped(
    sampler, tmp_path
):
    from fuzzygym.tuners.sampling import ResumableSampler, make_sampler

    def objective(trial):
        return (trial.suggest_float("x", -5, 5) - 1) ** 2 + trial.suggest_float("y", 0.1, 10, log=True)

    def proposals(study):
        return [t.params for t in study.trials]

    plain = optuna.create_study(sampler=make_sampler(sampler, 3, 1))
    plain.optimize(objective, n_trials=24)
    ours = optuna.create_study(sampler=ResumableSampler(sampler, 3, 1))
    ours.optimize(objective, n_trials=24)
    assert proposals(ours) == proposals(plain)  # an uninterrupted study is Optuna's own

    storage = f"sqlite:///{tmp_path / 'resume.db'}"
    first = optuna.create_study(storage=storage, study_name="s", sampler=ResumableSampler(sampler, 3, 1))
    first.optimize(objective, n_trials=13)  # past TPE's 10 random start-up trials
    again = optuna.load_study(storage=storage, study_name="s", sampler=ResumableSampler(sampler, 3, 1))
    again.optimize(objective, n_trials=11)
    assert proposals(again) == proposals(plain)  # a new process continues the same sequence


def test_workers_near_the_end_split_what_is_left_instead_of_each_asking_a_whole_batch():
    """Two workers that both find 25 trials left each ask 13 (one trial over the budget, where a
    whole batch each put 25 over it); a lone worker asks exactly what is left, as before."""
    from fuzzygym.tuners.study import batch_size

    assert batch_size(25, 300, 2) == 25
    assert batch_size(25, 50, 2) == 25  # a whole batch each still fits
    assert batch_size(25, 49, 2) == 25
    assert batch_size(25, 40, 2) == 20
    assert batch_size(25, 25, 2) == 13
    assert batch_size(25, 12, 2) == 12  # no ever smaller batches: at least batch / workers
    assert batch_size(25, 10, 4) == 7
    assert [batch_size(25, left, 1) for left in (300, 25, 24, 1)] == [25, 25, 24, 1]


def test_only_worker_0_takes_the_enqueued_base_trial(tmp_path):
    """On SQLite two workers could both pop the same waiting trial (no row lock), and the second
    to finish it would crash on "Cannot tell a COMPLETE trial": another worker leaves it to 0."""
    from fuzzygym.tuners.study import _prepare, run_trials

    config = TuneConfig(
        task="hpend-step",
        controller="fpd",
        trials=3,
        batch=1,  # a worker asking one trial at a time (a batched one: tests/test_batched_studies.py)
        storage=str(tmp_path / "s.db"),
        progress=False,
        timeout=1.0,
    )
    study0, objective0, parameters, base = _prepare(config, worker=0)
    study0.enqueue_trial({p.name: base[p.name] for p in parameters})  # what tune() does: the paper set
    study, objective, *_ = _prepare(config, worker=1)
    assert [t.state for t in study.get_trials()] == [TrialState.WAITING]
    run_trials(config, worker=1, prepared=(study, objective))
    assert [t.state for t in study.get_trials()] == [TrialState.WAITING]  # untouched, nothing else ran
    run_trials(dataclasses.replace(config, timeout=None), worker=0, prepared=(study0, objective0))
    states = [t.state for t in study.get_trials()]
    assert states[0] == TrialState.COMPLETE and states.count(TrialState.COMPLETE) == 3


def test_workers_start_their_trials_together_and_a_failed_start_does_not_hold_the_others(
    tmp_path, monkeypatch
):
    """The start gate of ``--workers N``: the main process opens it once every worker is ready
    or has exited; a worker waits at it, and without a gate (a worker started by hand) at once."""
    from fuzzygym.tuners import run as run_module

    ready = f"import pathlib; pathlib.Path({str(tmp_path)!r}, 'ready-0').touch(); import time; time.sleep(30)"
    waiting = subprocess.Popen([sys.executable, "-c", ready])
    failed = subprocess.Popen([sys.executable, "-c", "raise SystemExit(3)"])  # never ready
    try:
        run_module._open_gate_when_ready(tmp_path, [waiting, failed])
        assert (tmp_path / "go").exists() and (tmp_path / "ready-0").exists()
        assert failed.returncode == 3 and waiting.poll() is None  # opened for the live worker
    finally:
        waiting.kill()
        waiting.wait()

    gate = tmp_path / "worker-side"
    gate.mkdir()
    monkeypatch.setenv(run_module.START_GATE_ENV, str(gate))
    monkeypatch.setattr(run_module, "GATE_SECONDS", 0.3)
    start = time.monotonic()
    run_module.wait_at_start_gate(1)  # no go: waits the whole GATE_SECONDS
    assert (gate / "ready-1").exists() and time.monotonic() - start >= 0.3
    (gate / "go").touch()
    start = time.monotonic()
    run_module.wait_at_start_gate(2)
    assert time.monotonic() - start < 0.25
    monkeypatch.delenv(run_module.START_GATE_ENV)
    run_module.wait_at_start_gate(3)
    assert not (gate / "ready-3").exists()


def test_a_robust_trial_is_one_batched_rollout_equal_to_its_scenarios_one_by_one():
    from fuzzygym import controllers
    from fuzzygym.evaluation import metrics
    from fuzzygym.tuners.objective import Cost, TrialFailed, aggregate, evaluate

    task = get_task("dr106-step")
    scenarios = draw_scenarios(task, 6, seed=3)[:5]  # the sixth diverges with these gains
    assert {s.delay for s in scenarios} != {0} and all(s.noise_std > 0 for s in scenarios)
    params = {"Tmax_2": 420.0, "Ki_3": 6.0}
    cost = Cost.parse("itae", task)
    reported = []
    totals, _ = evaluate(
        "fpid", task, params, [cost], scenarios, "cvar", seed=1, report=lambda v, k: reported.append(v)
    )
    one_by_one = []
    for scenario in scenarios:
        trace = controllers.run_episode(
            controllers.make("fpid", task, params), scenario.make_env(task), seed=1
        )
        one_by_one.append(cost(metrics.compute(trace, task), task))
    assert totals == [aggregate(one_by_one, "cvar")]  # exactly: copy k is scenario k's episode
    assert reported == [aggregate(one_by_one[: k + 1], "cvar") for k in range(5)]
    with pytest.raises(TrialFailed, match=r"diverged at t = 0\.090 s \(scenario 5\)"):  # as one by one
        evaluate("fpid", task, params, [cost], draw_scenarios(task, 6, seed=3), "cvar", seed=1)


def test_a_batched_study_asks_the_same_trials_and_scores_them_as_one_by_one(tmp_path):
    """With a sampler that ignores the history (random), a study told in batches of 4 holds the
    same parameter sets as one run trial by trial, and the same values where both completed
    (each may prune others: a batch's pruner sees fewer finished trials). Its budget is exact
    and it repeats."""

    def study_of(batch: int, name: str):
        config = TuneConfig(
            task="hpend-step",
            controller="fpd",
            trials=10,
            sampler="random",
            batch=batch,
            storage=str(tmp_path / f"{name}.db"),
            progress=False,
        )
        return tune(config).get_trials()

    one, batched, again = study_of(1, "one"), study_of(4, "batched"), study_of(4, "again")
    assert len(batched) == len(one) == 10
    assert [t.params for t in batched] == [t.params for t in one] == [t.params for t in again]
    assert [(t.state, t.value) for t in batched] == [(t.state, t.value) for t in again]
    complete = [(a.value, b.value) for a, b in zip(one, batched) if a.state == TrialState.COMPLETE]
    assert complete and all(a == b for a, b in complete)


@pytest.mark.parametrize(("task", "controller"), [("dr106-step", "fpid"), ("pendubot-swingup", "energy-lqr")])
def test_an_objective_names_only_metrics_an_episode_has(task, controller):
    """A cost or constraint on a key the metrics never give (``success_1``; ``effort_2`` with one
    actuator) is refused when parsed, not a KeyError after the first rollout."""
    from fuzzygym import controllers
    from fuzzygym.evaluation import metrics
    from fuzzygym.tuners.objective import Constraint, known_metrics

    spec = get_task(task)
    trace = controllers.run_episode(controllers.make(controller, spec))
    assert set(known_metrics(spec)) - {"swingup"} == set(metrics.compute(trace, spec))
    for bad in ("success_1", "effort_2" if spec.plant_model.n_actuated == 1 else "itae_9"):
        with pytest.raises(ValueError, match=f"unknown metric '{bad}'"):
            Cost.parse(bad, spec)
        with pytest.raises(ValueError, match=f"unknown metric '{bad}'"):
            Constraint.parse(f"{bad}<=1", spec)
