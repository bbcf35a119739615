"""Leaderboard results in a local SQLite database (BENCHMARK.md, Leaderboard).

One row per evaluated episode: controller, parameter-set name and a hash of its values, task,
suite, robustness category and level, seed, every metric (the whole dict as JSON text, plus
indexed columns for the headline metric's value and success), the code version and a timestamp.

An evaluation is identified by ``(controller, params_name, params_hash, task, suite, category,
level, seed)`` (a UNIQUE constraint): adding it again replaces the row in place (``INSERT ... ON
CONFLICT DO UPDATE``), never duplicates it. The label is part of the identity: a tuned set whose
values equal the paper set's is another row (``tuned``) beside the ``paper`` row, not a
replacement of it. A store written before the label joined the key is rebuilt on opening.
Several processes may write at once: the database runs in WAL mode with a busy timeout, and
every write is one short ``BEGIN IMMEDIATE`` transaction (retried while another writer holds
the lock), so no row is lost. A file that is not SQLite, or a database holding anything but
this store (an Optuna study, say), is refused before anything is written into it.

    store = ResultStore("runs/leaderboard.db")      # or "sqlite:///runs/leaderboard.db"
    store.add(ResultRecord("energy-lqr", "realaigym-pendubot", metrics, seed=0))
    rows = store.query(task="realaigym-pendubot")   # list of dicts
    store.close()
"""

from __future__ import annotations

import datetime as _dt
import functools
import hashlib
import json
import math
import sqlite3
import subprocess
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

DEFAULT_PATH = Path("runs") / "leaderboard.db"
BUSY_TIMEOUT_S = 30.0
_RETRIES = 50  # on "database is locked" past the busy timeout (rare under WAL)

_SCHEMA = """
CREATE TABLE IF NOT EXISTS results (
    id INTEGER PRIMARY KEY,
    controller TEXT NOT NULL,
    params_name TEXT NOT NULL,
    params_hash TEXT NOT NULL,
    params TEXT NOT NULL,
    task TEXT NOT NULL,
    suite TEXT NOT NULL,
    category TEXT NOT NULL,
    level TEXT NOT NULL,
    seed INTEGER NOT NULL,
    headline_metric TEXT,
    headline_value REAL,
    success REAL,
    metrics TEXT NOT NULL,
    code_version TEXT NOT NULL,
    timestamp TEXT NOT NULL,
    UNIQUE (controller, params_name, params_hash, task, suite, category, level, seed)
);
CREATE INDEX IF NOT EXISTS results_task ON results (task, controller, suite);
CREATE INDEX IF NOT EXISTS results_headline ON results (task, headline_value);
CREATE INDEX IF NOT EXISTS results_success ON results (task, success);
"""

_KEY = ("controller", "params_name", "params_hash", "task", "suite", "category", "level", "seed")
_OLD_KEY = "UNIQUE (controller, params_hash, task, suite, category, level, seed)"
SQLITE_MAGIC = b"SQLite format 3\x00"
_COLUMNS = (
    "controller",
    "params_name",
    "params_hash",
    "params",
    "task",
    "suite",
    "category",
    "level",
    "seed",
    "headline_metric",
    "headline_value",
    "success",
    "metrics",
    "code_version",
    "timestamp",
)
_UPSERT = (
    f"INSERT INTO results ({', '.join(_COLUMNS)}) VALUES ({', '.join('?' * len(_COLUMNS))}) "
    f"ON CONFLICT ({', '.join(_KEY)}) DO UPDATE SET "
    + ", ".join(f"{c} = excluded.{c}" for c in _COLUMNS if c not in _KEY)
)


def _plain(value: Any) -> Any:
    """JSON-able form of numpy scalars/arrays, paths, tuples (for hashing and storage)."""
    if hasattr(value, "tolist"):  # numpy array or scalar
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, (set, frozenset)):
        return sorted(value)
    raise TypeError(f"{value!r} ({type(value).__name__}) is not JSON-serialisable")


def _dumps(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=_plain)


def params_hash(values: Mapping[str, Any]) -> str:
    """Stable hash of a parameter set: sha256 of its sorted compact JSON, first 16 hex digits.

    Numbers hash by value as JSON writes them (``1`` and ``1.0`` differ)."""
    return hashlib.sha256(_dumps(dict(values)).encode()).hexdigest()[:16]


def _level_text(level: Any) -> str:
    """Canonical text for the level column: numbers as floats (3 and 3.0 are one level)."""
    if level is None:
        return "null"
    if isinstance(level, bool):
        return json.dumps(level)
    if isinstance(level, (int, float)) or hasattr(level, "item"):
        number = float(level)
        if not math.isfinite(number):
            raise ValueError(f"level = {level!r} must be finite")
        return json.dumps(number)
    return _dumps(level)


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    """``git describe --always --dirty --tags`` of the checkout, else the package version."""
    root = Path(__file__).resolve().parent.parent
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
        if out:
            return out
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        from importlib.metadata import version

        return f"fuzzygym {version('fuzzygym')}"
    except Exception:  # not installed
        return "unknown"


@dataclass
class ResultRecord:
    """One evaluated episode.

    ``metrics``: every metric of the episode (floats; NaN allowed). ``headline``: the name of
    the task's headline metric in ``metrics`` (its value goes to an indexed column);
    ``success`` defaults to ``metrics["success"]``. ``params``: the parameter values the
    controller ran with (hashed into :attr:`params_hash`). ``code_version`` and ``timestamp``
    are filled in when the record is stored if left ``None``.
    """

    controller: str
    task: str
    metrics: Mapping[str, Any]
    params_name: str = "paper"
    params: Mapping[str, Any] = field(default_factory=dict)
    suite: str = "nominal"
    category: str = ""
    level: Any = None
    seed: int = 0
    headline: str | None = None
    success: float | None = None
    code_version: str | None = None
    timestamp: str | None = None

    @property
    def params_hash(self) -> str:
        return params_hash(self.params)

    def _row(self) -> tuple:
        for name in ("controller", "task", "params_name", "suite", "category"):
            if not isinstance(getattr(self, name), str):
                raise ValueError(f"{name} = {getattr(self, name)!r} must be a string")
        if not self.controller or not self.task:
            raise ValueError("controller and task must be non-empty")
        if not isinstance(self.metrics, Mapping):
            raise ValueError(f"metrics = {self.metrics!r} must be a mapping")
        metrics = {str(k): _plain(v) if hasattr(v, "tolist") else v for k, v in self.metrics.items()}
        headline_value = None
        if self.headline is not None:
            if self.headline not in metrics:
                raise ValueError(
                    f"headline metric {self.headline!r} is not among the metrics {sorted(metrics)}"
                )
            headline_value = _real(metrics[self.headline])
        success = self.success if self.success is not None else metrics.get("success")
        return (
            self.controller,
            self.params_name,
            self.params_hash,
            _dumps(dict(self.params)),
            self.task,
            self.suite,
            self.category,
            _level_text(self.level),
            int(self.seed),
            self.headline,
            headline_value,
            _real(success),
            _dumps(metrics),
            self.code_version or code_version(),
            self.timestamp or _dt.datetime.now(_dt.UTC).isoformat(timespec="microseconds"),
        )


def _real(value: Any) -> float | None:
    """A float for a REAL column (NaN stored as NULL, which SQLite does anyway)."""
    if value is None:
        return None
    number = float(value)
    return None if math.isnan(number) else number


def _resolve(path: str | Path | None) -> str:
    if path is None:
        path = DEFAULT_PATH
    text = str(path)
    if text.startswith("sqlite:"):
        if not text.startswith("sqlite:///"):
            raise ValueError(f"database URL {text!r}: use sqlite:///relative/path or sqlite:////abs")
        text = text[len("sqlite:///") :]
        if not text:
            raise ValueError(f"database URL {str(path)!r} names no file")
    elif "://" in text:
        raise ValueError(f"database {text!r}: only SQLite paths or sqlite:/// URLs are supported")
    return text


class ResultStore:
    """The results database at ``path`` (default ``runs/leaderboard.db``; a path or a
    ``sqlite:///`` URL; ``":memory:"`` for a throw-away one). Missing folders are created.
    An unusable path (a folder, an unwritable place, a file that is not an SQLite database, a
    database that holds anything but a leaderboard store, an Optuna study say) raises
    ``ValueError`` naming it, before anything is written into the file."""

    def __init__(self, path: str | Path | None = None):
        target = _resolve(path)
        self.path = target
        if target != ":memory:":
            file = Path(target)
            if file.is_dir():
                raise ValueError(f"results database {target!r} is a directory")
            _check_sqlite_file(file, target)
            try:
                file.parent.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise ValueError(f"results database {target!r}: cannot create its folder ({exc})") from exc
        try:
            self._conn = sqlite3.connect(target, timeout=BUSY_TIMEOUT_S, isolation_level=None)
        except sqlite3.Error as exc:
            raise ValueError(f"results database {target!r} cannot be opened ({exc})") from exc
        try:
            self._conn.execute(f"PRAGMA busy_timeout = {int(BUSY_TIMEOUT_S * 1000)}")
            _check_tables(self._conn, target)  # before anything is written into the file
            if target != ":memory:":
                self._retry(lambda: self._conn.execute("PRAGMA journal_mode = WAL").fetchone())
            self._conn.execute("PRAGMA synchronous = NORMAL")
            self._write(_create)
        except ValueError:
            self._conn.close()
            raise
        except (sqlite3.Error, OSError) as exc:
            self._conn.close()
            raise ValueError(f"results database {target!r} is not a usable database ({exc})") from exc

    # --- writing -----------------------------------------------------------------------------

    def add(self, record: ResultRecord) -> None:
        """Store ``record``, replacing an identical evaluation's row."""
        row = record._row()
        self._write(lambda c: c.execute(_UPSERT, row))

    def add_many(self, records: Iterable[ResultRecord]) -> None:
        """Store several records in one transaction."""
        rows = [record._row() for record in records]
        if rows:
            self._write(lambda c: c.executemany(_UPSERT, rows))

    def _write(self, action) -> None:
        def transaction():
            self._conn.execute("BEGIN IMMEDIATE")
            try:
                action(self._conn)
                self._conn.execute("COMMIT")
            except BaseException:
                if self._conn.in_transaction:
                    self._conn.execute("ROLLBACK")
                raise

        self._retry(transaction)

    @staticmethod
    def _retry(action):
        for attempt in range(_RETRIES):
            try:
                return action()
            except sqlite3.OperationalError as exc:
                if ("locked" not in str(exc) and "busy" not in str(exc)) or attempt == _RETRIES - 1:
                    raise
                time.sleep(0.01 * (attempt + 1))
        return None

    # --- reading -----------------------------------------------------------------------------

    def query(
        self, task: str | None = None, controller: str | None = None, suite: str | None = None
    ) -> list[dict[str, Any]]:
        """Rows matching every given filter, oldest first, as dicts (``params`` and ``metrics``
        decoded; ``level`` as stored: a float, a string or ``None``)."""
        where, args = [], []
        for name, value in (("task", task), ("controller", controller), ("suite", suite)):
            if value is not None:
                where.append(f"{name} = ?")
                args.append(value)
        sql = f"SELECT id, {', '.join(_COLUMNS)} FROM results"
        if where:
            sql += " WHERE " + " AND ".join(where)
        sql += " ORDER BY id"
        rows = self._retry(lambda: self._conn.execute(sql, args).fetchall())
        result = []
        for row in rows:
            item = dict(zip(("id", *_COLUMNS), row))
            item["params"] = json.loads(item["params"])
            item["metrics"] = json.loads(item["metrics"])
            item["level"] = json.loads(item["level"])
            result.append(item)
        return result

    def count(self) -> int:
        return int(self._conn.execute("SELECT COUNT(*) FROM results").fetchone()[0])

    # --- lifetime ----------------------------------------------------------------------------

    def close(self) -> None:
        conn = self.__dict__.pop("_conn", None)  # a closed store holds no connection
        if conn is not None:
            conn.close()

    def __enter__(self) -> ResultStore:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"ResultStore({self.path!r})"


def _check_sqlite_file(file: Path, target: str) -> None:
    """Refuse an existing non-empty file that is not an SQLite database (read, never written)."""
    try:
        with file.open("rb") as handle:
            head = handle.read(len(SQLITE_MAGIC))
    except FileNotFoundError:
        return
    except OSError as exc:
        raise ValueError(f"results database {target!r} cannot be read ({exc})") from exc
    if head and head != SQLITE_MAGIC:
        raise ValueError(f"results database {target!r} is not an SQLite file; refusing to write into it")


def _check_tables(conn: sqlite3.Connection, target: str) -> None:
    """Refuse a database that holds anything but a leaderboard store (an Optuna study, say):
    its only table must be ``results`` with this module's columns, or it must be empty."""
    tables = {
        name
        for (name,) in conn.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"
        )
    }
    others = sorted(tables - {"results"})
    if others:
        raise ValueError(
            f"results database {target!r} holds other tables ({', '.join(others[:5])}"
            f"{', ...' if len(others) > 5 else ''}): it is not a leaderboard store; refusing to write into it"
        )
    if "results" in tables:
        columns = {row[1] for row in conn.execute("PRAGMA table_info(results)")}
        missing = sorted(set(("id", *_COLUMNS)) - columns)
        if missing:
            raise ValueError(
                f"results database {target!r} has a 'results' table without the columns"
                f" {', '.join(missing)}: it is not a leaderboard store; refusing to write into it"
            )


def _create(conn: sqlite3.Connection) -> None:
    row = conn.execute("SELECT sql FROM sqlite_master WHERE type = 'table' AND name = 'results'").fetchone()
    if row is not None and _OLD_KEY in " ".join(row[0].split()):
        # written before the label joined the key: rebuild the table under the new constraint
        conn.execute("ALTER TABLE results RENAME TO results_before_label_key")
        for index in ("results_task", "results_headline", "results_success"):
            conn.execute(f"DROP INDEX IF EXISTS {index}")
        _create_schema(conn)
        columns = ", ".join(("id", *_COLUMNS))
        conn.execute(f"INSERT INTO results ({columns}) SELECT {columns} FROM results_before_label_key")
        conn.execute("DROP TABLE results_before_label_key")
    else:
        _create_schema(conn)


def _create_schema(conn: sqlite3.Connection) -> None:
    for statement in _SCHEMA.split(";"):
        if statement.strip():
            conn.execute(statement)


__all__ = ["DEFAULT_PATH", "ResultRecord", "ResultStore", "code_version", "params_hash"]
