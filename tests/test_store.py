"""The SQLite results store (leaderboard.store)."""

import math
import multiprocessing
import re
import sqlite3

import numpy as np
import pytest

from fuzzygym.leaderboard.store import ResultRecord, ResultStore, params_hash


def _record(**changes) -> ResultRecord:
    values = dict(
        controller="energy-lqr",
        task="realaigym-pendubot",
        metrics={"ise": 1.5, "success": 1.0, "swingup_time": 3.42, "rise_time": float("nan")},
        params_name="tuned",
        params={"kp": 6.14, "kv": 4.66},
        suite="robustness",
        category="delay",
        level=2,
        seed=7,
        headline="swingup_time",
    )
    values.update(changes)
    return ResultRecord(**values)


def test_round_trip(tmp_path):
    path = tmp_path / "sub" / "dir" / "board.db"  # missing folders are created
    with ResultStore(path) as store:
        store.add(_record(metrics={"ise": np.float64(1.5), "success": 1.0, "swingup_time": 3.42}))
        store.add_many([_record(seed=s, task="pendubot-swingup") for s in range(3)])
        rows = store.query(task="realaigym-pendubot")
    assert len(rows) == 1
    row = rows[0]
    assert row["controller"] == "energy-lqr" and row["params_name"] == "tuned"
    assert row["params"] == {"kp": 6.14, "kv": 4.66}
    assert row["params_hash"] == params_hash({"kv": 4.66, "kp": 6.14})  # order does not matter
    assert len(row["params_hash"]) == 16
    assert (row["suite"], row["category"], row["level"], row["seed"]) == ("robustness", "delay", 2.0, 7)
    assert row["metrics"] == {"ise": 1.5, "success": 1.0, "swingup_time": 3.42}
    assert row["headline_metric"] == "swingup_time" and row["headline_value"] == 3.42
    assert row["success"] == 1.0
    assert row["code_version"] and row["timestamp"]

    # reopened through a URL, filters combine
    with ResultStore(f"sqlite:///{path}") as store:
        assert len(store.query()) == 4
        assert len(store.query(task="pendubot-swingup", controller="energy-lqr", suite="robustness")) == 3
        assert store.query(controller="nobody") == []
        nan_row = store.query(task="pendubot-swingup")[0]
        assert math.isnan(nan_row["metrics"]["rise_time"])
        journal = store._conn.execute("PRAGMA journal_mode").fetchone()[0]
    assert journal == "wal"


def test_identical_evaluation_replaces(tmp_path):
    with ResultStore(tmp_path / "board.db") as store:
        store.add(_record())
        store.add(_record(params={"kp": 1.0}))  # another parameter set: a new row
        store.add(_record(level=2.0, metrics={"swingup_time": 2.0, "success": 0.0}))  # same level
        rows = store.query()
        assert store.count() == 2
    replaced = [r for r in rows if r["params"] == {"kp": 6.14, "kv": 4.66}]
    assert len(replaced) == 1
    assert replaced[0]["headline_value"] == 2.0 and replaced[0]["success"] == 0.0
    assert replaced[0]["metrics"] == {"swingup_time": 2.0, "success": 0.0}


def _writer(path: str, worker: int, n: int, barrier) -> None:
    store = ResultStore(path)
    barrier.wait(timeout=30)  # both processes write at the same time
    for i in range(n):
        metrics = {"ise": float(i), "success": 1.0}
        store.add(_record(controller=f"worker-{worker}", seed=i, metrics=metrics, headline="ise"))
    store.close()


@pytest.mark.slow
def test_two_processes_lose_no_row(tmp_path):
    path = str(tmp_path / "board.db")
    ResultStore(path).close()
    context = multiprocessing.get_context("spawn")
    barrier = context.Barrier(2)
    workers = [context.Process(target=_writer, args=(path, w, 100, barrier)) for w in range(2)]
    for p in workers:
        p.start()
    for p in workers:
        p.join(timeout=60)
        assert p.exitcode == 0
    with ResultStore(path) as store:
        rows = store.query()
    assert len(rows) == 200
    for w in range(2):
        assert sorted(r["seed"] for r in rows if r["controller"] == f"worker-{w}") == list(range(100))


def test_bad_path(tmp_path):
    with pytest.raises(ValueError, match=str(tmp_path)):
        ResultStore(tmp_path)  # a directory
    not_a_db = tmp_path / "notes.txt"
    not_a_db.write_bytes(b"this is not a database, just some text " * 100)
    with pytest.raises(ValueError, match=re.escape("notes.txt")):
        ResultStore(not_a_db)
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(ValueError, match=re.escape("file/board.db")):
        ResultStore(blocker / "board.db")  # its folder cannot be created
    with pytest.raises(ValueError, match="postgresql"):
        ResultStore("postgresql://localhost/db")
    with pytest.raises(ValueError, match="headline"):
        ResultStore(":memory:").add(_record(headline="missing"))


def test_memory_store_and_sqlite_error_not_leaked():
    store = ResultStore(":memory:")
    store.add(_record())
    assert store.count() == 1
    store.close()
    assert not isinstance(ValueError(), sqlite3.Error)


def test_a_set_equal_to_the_paper_set_keeps_the_paper_row(tmp_path):
    """The label is part of the identity: a tuned set whose values equal the paper set's is
    stored beside the paper row, which keeps its nominal episodes (was: replaced, the paper row
    left with its robust episodes only, success 0 %)."""
    from fuzzygym.leaderboard.protocol import rows

    same = {"kp": 6.14, "kv": 4.66}
    nominal = dict(params=same, suite="nominal", category="", level=None)
    paper = [_record(params_name="paper", seed=s, **nominal) for s in range(3)]
    paper.append(_record(params_name="paper", params=same, suite="robust", category="delay", seed=0))
    tuned = [_record(params_name="tuned", seed=s, **nominal) for s in range(3)]
    with ResultStore(tmp_path / "board.db") as store:
        store.add_many(paper)
        store.add_many(tuned)
        assert store.count() == 7
        table = {r["params"]: r for r in rows(store.query())}
    assert set(table) == {"paper", "tuned"}
    assert table["paper"]["success"] == table["tuned"]["success"] == 1.0
    assert table["paper"]["robustness_by_category"] == {"delay": 1.0}


def test_a_rows_cost_comes_back_from_the_store_whole(tmp_path):
    """A row's cost (periods beyond 2**31, CPU-seconds, the estimate's mark, the note's counts)
    is stored with each episode's metrics and read back as the row's own fields; a set re-tuned
    at another cost shows the new one (its newer episodes), not a mix."""
    from fuzzygym.leaderboard.protocol import rows

    nominal = dict(suite="nominal", category="", level=None, headline="itae", task="hpend-step")
    cost = {"simulated_periods": 3_000_000_123.0, "cpu_seconds": 191.4, "tuning_trials": 1000.0}
    cost |= {"tuning_studies": 2.0, "choice_sets": 31.0}
    metrics = {"itae": 0.1, "success": 1.0}
    with ResultStore(tmp_path / "board.db") as store:
        store.add_many(_record(seed=s, metrics={**metrics, **cost}, **nominal) for s in range(3))
        (row,) = rows(store.query())
        assert row["periods"] == 3_000_000_123 and row["cpu_seconds"] == 191.4
        assert row["cost"] == "1,000 trials in 2 studies + a choice of 31 sets" and not row["cost_estimated"]
        newer = {**cost, "simulated_periods": 50.0, "cost_estimated": 1.0}
        retuned = {"kp": 1.0, "kv": 2.0}
        store.add_many(
            _record(seed=s, params=retuned, metrics={**metrics, **newer}, **nominal) for s in range(3)
        )
        (row,) = rows(store.query())
    assert row["periods"] == 50 and row["cost_estimated"] is True


OLD_SCHEMA = """
CREATE TABLE results (
    id INTEGER PRIMARY KEY, controller TEXT NOT NULL, params_name TEXT NOT NULL,
    params_hash TEXT NOT NULL, params TEXT NOT NULL, task TEXT NOT NULL, suite TEXT NOT NULL,
    category TEXT NOT NULL, level TEXT NOT NULL, seed INTEGER NOT NULL, headline_metric TEXT,
    headline_value REAL, success REAL, metrics TEXT NOT NULL, code_version TEXT NOT NULL,
    timestamp TEXT NOT NULL,
    UNIQUE (controller, params_hash, task, suite, category, level, seed)
);
CREATE INDEX results_task ON results (task, controller, suite);
"""


def test_a_store_written_under_the_old_key_is_rebuilt_with_its_rows(tmp_path):
    path = tmp_path / "old.db"
    conn = sqlite3.connect(path)
    conn.executescript(OLD_SCHEMA)
    conn.execute(
        "INSERT INTO results VALUES (1, 'fpd', 'paper', ?, '{}', 'hpend-step', 'nominal', '', 'null', 0,"
        " 'itae', 0.5, 1.0, '{\"itae\": 0.5, \"success\": 1.0}', 'v0', '2026-01-01')",
        (params_hash({}),),
    )
    conn.commit()
    conn.close()
    with ResultStore(path) as store:
        old = store.query()
        new_label = dict(params_name="tuned", params={}, suite="nominal", category="", level=None, seed=0)
        store.add(_record(controller="fpd", task="hpend-step", headline="success", **new_label))
        assert store.count() == 2  # same values, another label: a second row
        sql = store._conn.execute("SELECT sql FROM sqlite_master WHERE name = 'results'").fetchone()[0]
    assert [(r["controller"], r["params_name"], r["code_version"]) for r in old] == [("fpd", "paper", "v0")]
    assert "params_name, params_hash" in sql


def _fingerprint(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_a_foreign_database_is_refused_before_anything_is_written(tmp_path):
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study_db = tmp_path / "optuna" / "study.db"
    study_db.parent.mkdir()
    optuna.create_study(storage=f"sqlite:///{study_db}", study_name="s").optimize(
        lambda t: t.suggest_float("x", 0, 1), n_trials=2
    )
    before = _fingerprint(study_db.parent)
    with pytest.raises(ValueError, match=r"study\.db.*not a leaderboard store"):
        ResultStore(study_db)
    assert _fingerprint(study_db.parent) == before  # no results table, no -wal file, same bytes

    other = tmp_path / "other" / "results.db"  # a 'results' table of somebody else's
    other.parent.mkdir()
    conn = sqlite3.connect(other)
    conn.execute("CREATE TABLE results (name TEXT, score REAL)")
    conn.commit()
    conn.close()
    before = _fingerprint(other.parent)
    with pytest.raises(ValueError, match="without the columns"):
        ResultStore(other)
    assert _fingerprint(other.parent) == before

    text = tmp_path / "text" / "notes.db"
    text.parent.mkdir()
    text.write_text("SQLite? no: some notes\n")
    before = _fingerprint(text.parent)
    with pytest.raises(ValueError, match="not an SQLite file"):
        ResultStore(text)
    assert _fingerprint(text.parent) == before

    empty = tmp_path / "empty.db"  # an empty file is a new store
    empty.touch()
    with ResultStore(empty) as store:
        assert store.count() == 0
