"""scripts/tune.py as a user meets it: real subprocesses on real storages; every refusal is one
line on stderr with exit code 2 and leaves nothing behind; Ctrl-C stops cleanly; the budget is
exact with several workers; a stopped and resumed study equals one run straight through."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import optuna
import pytest
from optuna.trial import TrialState

from fuzzygym.tuners import TuneConfig, tune

# Every test here runs a command in a subprocess.
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
TUNE = [sys.executable, str(ROOT / "scripts" / "tune.py")]
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}
FPD = ["--task", "vpend-step", "--controller", "fpd", "--no-plots", "--json"]
FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)


def run_cli(*args, timeout=300):
    return subprocess.run(
        TUNE + list(args), capture_output=True, text=True, timeout=timeout, env=ENV, cwd=ROOT
    )


def finished(url, name="vpend-step/fpd/itae"):
    study = optuna.load_study(study_name=name, storage=url)
    return study, [t for t in study.trials if t.state in FINISHED]


def assert_refused(result, fragment):
    assert result.returncode == 2, (result.returncode, result.stderr[-2000:])
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tune.py: error: "), result.stderr
    assert fragment in lines[0], lines[0]


# Each case: (arguments, fragment of the message); {d} is a folder of prepared files, and the
# storage {d}/new.db must not exist afterwards unless the case names another storage.
REFUSALS = {
    "seed -1": (["--seed", "-1"], "argument --seed: seed = -1 must be an integer in [0, 2**32)"),
    "seed 2**40": (["--seed", "1099511627776"], "argument --seed"),
    "seed 2**32": (["--seed", str(2**32)], "argument --seed"),
    "workers -1": (["--worker", "-1"], "argument --workers: workers = -1 must be an integer >= 1"),
    "trials -3": (["--trials", "-3"], "argument --trials"),
    "timeout nan": (["--timeout", "nan"], "argument --timeout"),
    "storage under a file": (["--storage", "/dev/null/x.db"], "'/dev/null' is not a folder"),
    "storage missing parent": (["--storage", "/proc/x/x.db"], "cannot write in '/proc'"),
    "journal without file": (["--storage", "journal:"], "names no file"),
    "journal a folder": (["--storage", "journal:{d}/folder"], "is a folder"),
    "journal garbage": (["--storage", "journal:{d}/garbage.log"], "is not an Optuna journal"),
    "sqlite other tables": (["--storage", "{d}/other.db"], "tables that are not Optuna's (inventory)"),
    "sqlite not sqlite": (["--storage", "{d}/text.db"], "is not an SQLite database"),
    "sqlite a folder": (["--storage", "{d}/folder"], "is a folder"),
    "sqlite corrupt": (["--storage", "{d}/corrupt.db"], "cannot open storage"),
    "memory with workers": (["--workers", "2", "--storage", ":memory:"], "lives in one process"),
    "sqlite:// with workers": (["--workers", "2", "--storage", "sqlite://"], "lives in one process"),
    "empty objective": (["--objective", ""], "objective '' is empty"),
    "empty objectives": (["--objectives", ",,"], "--objectives ',,' has an empty entry"),
    "empty params": (["--params", ""], "--params '' has an empty entry"),
    "both objective flags": (["--objective", "itae", "--objectives", "itae,effort"], "not both"),
    "range of an unsearched parameter": (
        ["--params", "Tmax", "--range", "Emax=10:20"],
        "range of Emax given, but Emax is not searched",
    ),
    "range twice": (["--range", "Tmax=1:2", "--range", "Tmax=3:4"], "Tmax has a range already"),
    "range not finite": (["--range", "Tmax=nan:5"], "finite"),
    "aggregate without robust": (["--aggregate", "cvar"], "needs robust"),
    "out under a file": (["--out", "/dev/null/x"], "--out '/dev/null/x'"),
    "out is a file": (["--out", "{d}/text.db"], "is not a folder"),
    "base with number keys": (["--base", "{d}/keys.yaml"], "key 1"),
    "base malformed": (["--base", "{d}/bad.yaml"], "line 2, column"),
}


@pytest.fixture(scope="module")
def refusals(tmp_path_factory):
    """All refusal cases run at once (each a real tune.py process), three at a time."""
    d = tmp_path_factory.mktemp("refusals")
    (d / "folder").mkdir()
    (d / "garbage.log").write_text("this is not a journal\n")
    (d / "text.db").write_text("hello\n")
    (d / "keys.yaml").write_text("1: 2.0\n")
    (d / "bad.yaml").write_text("Tmax: 1\n  Emax: 2\nCEAmax: [\n")
    with sqlite3.connect(d / "other.db") as connection:
        connection.execute("CREATE TABLE inventory (item TEXT)")
    # a real study whose pages past the header are overwritten
    optuna.create_study(study_name="x", storage=f"sqlite:///{d / 'corrupt.db'}").optimize(
        lambda t: t.suggest_float("x", 0, 1), n_trials=3
    )
    data = bytearray((d / "corrupt.db").read_bytes())
    data[100:] = bytes((i * 7919) % 251 for i in range(len(data) - 100))
    (d / "corrupt.db").write_bytes(bytes(data))

    def one(item):
        name, (args, _) = item
        args = [a.replace("{d}", str(d)) for a in args]
        if "--storage" not in args:
            args += ["--storage", str(d / "new.db")]
        if "--out" not in args:
            args += ["--out", str(d / "out")]
        return name, run_cli(*FPD, "--trials", "2", *args, timeout=120)

    with ThreadPoolExecutor(3) as pool:
        results = dict(pool.map(one, REFUSALS.items()))
    return d, results


@pytest.mark.parametrize("case", list(REFUSALS))
def test_a_refused_command_says_why_in_one_line_and_creates_nothing(case, refusals):
    d, results = refusals
    assert_refused(results[case], REFUSALS[case][1])
    assert not (d / "new.db").exists() and not (d / "out").exists()
    assert (d / "other.db").stat().st_size and (d / "text.db").read_text() == "hello\n"
    with sqlite3.connect(d / "other.db") as connection:  # no Optuna table was added
        tables = {r[0] for r in connection.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    assert tables == {"inventory"}


def test_a_resume_with_other_settings_is_refused_naming_the_setting(tmp_path):
    storage = str(tmp_path / "s.db")
    base = tmp_path / "base.yaml"
    base.write_text("Tmax: 9.0\n")
    common = [*FPD, "--storage", storage, "--out", str(tmp_path / "out")]
    first = run_cli(*common, "--trials", "2", "--range", "Tmax=5:10")
    assert first.returncode == 0, first.stderr
    cases = {
        "--range Tmax: the study searches 5:10, this command 5:12": ["--range", "Tmax=5:12"],
        "--base: the study's base set has Tmax = 7.64, this command's 9.0": [
            "--range",
            "Tmax=5:10",
            "--base",
            str(base),
        ],
        "--params: the study searches": ["--params", "Tmax", "--study-name", "vpend-step/fpd/itae"],
        "--objective/--objectives": [
            "--range",
            "Tmax=5:10",
            "--objectives",
            "itae,effort",
            "--study-name",
            "vpend-step/fpd/itae",
        ],
        "--seed: the study has 0, this command 3": ["--range", "Tmax=5:10", "--seed", "3"],
    }
    with ThreadPoolExecutor(3) as pool:
        results = dict(
            zip(cases, pool.map(lambda a: run_cli(*common, "--trials", "4", *a, timeout=120), cases.values()))
        )
    for fragment, result in results.items():
        assert_refused(result, fragment)
        assert "--study-name" in result.stderr
    _, done = finished(f"sqlite:///{storage}")
    assert len(done) == 2  # nothing ran


def test_ctrl_c_stops_cleanly_keeps_the_trials_and_the_resume_equals_a_straight_run(tmp_path):
    storage = tmp_path / "i.db"
    url = f"sqlite:///{storage}"
    # one trial at a time: Ctrl-C lets the running trial finish (a batched study: its batch)
    args = [*FPD, "--trials", "200", "--batch", "1", "--storage", str(storage)]
    args += ["--out", str(tmp_path / "out")]
    process = subprocess.Popen(
        TUNE + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT
    )
    deadline = time.time() + 120
    seen = []
    while time.time() < deadline and process.poll() is None:
        time.sleep(0.3)
        try:
            _, seen = finished(url)
        except Exception:  # the study does not exist yet
            continue
        if len(seen) >= 3:
            break
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err and out == ""
    assert "run the same command again to resume" in err and "of 200" in err
    study, kept = finished(url)
    assert len(kept) >= len(seen) >= 3
    assert all(t.state != TrialState.RUNNING for t in study.trials)
    budget = len(kept) + 3
    resumed = run_cli(*[a if a != "200" else str(budget) for a in args])
    assert resumed.returncode == 0, resumed.stderr
    _, after = finished(url)
    straight = tune(
        TuneConfig(
            task="vpend-step",
            controller="fpd",
            trials=budget,
            batch=1,
            storage=str(tmp_path / "s.db"),
            progress=False,
        )
    )
    expected = [(t.params, t.value) for t in straight.trials if t.state in FINISHED]
    assert [(t.params, t.value) for t in after] == expected


@pytest.mark.parametrize("batch", [1, 3])
def test_two_workers_finish_exactly_the_budget(tmp_path, batch):
    storage = tmp_path / "w.db"
    result = run_cli(
        *FPD,
        *("--trials", "10", "--workers", "2", "--batch", str(batch)),
        *("--storage", str(storage), "--out", str(tmp_path / "o")),
    )
    assert result.returncode == 0, result.stderr
    study, done = finished(f"sqlite:///{storage}")
    assert len(done) == 10
    assert {t.user_attrs.get("worker") for t in done} == {0, 1}
    assert all(t.state != TrialState.RUNNING for t in study.trials)
    if batch > 1:  # a batch is reserved within the budget before it is drawn: none fails unrun
        assert not [t.number for t in study.trials if t.user_attrs.get("over_budget")]
    assert (
        json.loads(result.stdout)["trials"]["complete"] + json.loads(result.stdout)["trials"]["pruned"] == 10
    )


def test_a_gymnasium_id_names_its_task_and_saves_where_tuned_loads(tmp_path):
    result = run_cli(
        "--task",
        "fuzzygym/HorizontalPendulumStep-v1",
        "--controller",
        "fpd",
        "--params",
        "Tmax",
        "--trials",
        "2",
        "--no-plots",
        "--json",
        "--storage",
        str(tmp_path / "g.db"),
        "--out",
        str(tmp_path / "out"),
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary["task"] == "hpend-step" and summary["study"].startswith("hpend-step/fpd/")
    assert Path(summary["saved"]) == tmp_path / "out" / "hpend-step" / "fpd.yaml"
    assert Path(summary["saved"]).is_file()


def test_sqlite_url_without_a_file_runs_like_memory(tmp_path):
    result = run_cli(
        *FPD, "--params", "Tmax", "--trials", "3", "--storage", "sqlite://", "--out", str(tmp_path / "o")
    )
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    summary = json.loads(result.stdout)
    assert summary["trials"]["complete"] + summary["trials"]["pruned"] == 3
