"""Where a study lives: an SQLite file (the default), a journal file, or PostgreSQL.

``--storage`` takes ``runs/optuna.db`` (a path: SQLite), ``sqlite:///path.db``, ``:memory:``,
``journal:path.log`` (Optuna's append-only journal file, safe for several processes on one
machine), or ``postgresql://user@host:port/db`` (many workers on many machines). RDB storages
run a heartbeat, so the trial of a worker killed mid-trial is marked failed when the study
resumes.
"""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import optuna
from optuna.storages import JournalStorage, RDBStorage
from optuna.storages.journal import JournalFileBackend

DEFAULT_STORAGE = "runs/optuna.db"
HEARTBEAT_SECONDS = 2
GRACE_SECONDS = 6  # a killed worker's trial is marked failed this long after its last beat
OPEN_ATTEMPTS = 4


MEMORY = ":memory:"
_memory: optuna.storages.InMemoryStorage | None = None


def storage_url(spec: str) -> str:
    """Normalise ``spec`` to a URL (a bare path means an SQLite file)."""
    if not isinstance(spec, str) or not spec.strip():
        raise ValueError(f"storage {spec!r} is empty")
    if spec == MEMORY or spec.startswith("journal:"):
        return spec
    if "://" in spec:
        scheme = spec.split("://", 1)[0]
        if not (scheme.startswith("sqlite") or scheme.startswith("postgresql") or scheme.startswith("mysql")):
            raise ValueError(
                f"storage {spec!r}: unsupported scheme {scheme!r}; use a file path, sqlite:///file.db, "
                "journal:file.log or postgresql://user@host/db"
            )
        return spec
    if spec.endswith((".log", ".jsonl")):
        return f"journal:{spec}"
    return f"sqlite:///{spec}"


def _write_ahead_log(path: Path) -> None:
    """Switch the SQLite file to write-ahead logging (the mode is stored in the file).

    Every trial writes several times (intermediate reports, attributes); with the default
    rollback journal each commit costs a full sync, which measured about half of a DR-106
    trial. A WAL commit is still durable when a worker process is killed, which is the failure
    this storage must survive.
    """
    import sqlite3

    try:
        with sqlite3.connect(path, timeout=30) as connection:
            connection.execute("PRAGMA journal_mode=WAL")
    except sqlite3.Error as error:
        raise ValueError(f"cannot open storage {str(path)!r}: {error}") from None


def open_storage(spec: str) -> optuna.storages.BaseStorage:
    """An Optuna storage for ``spec``; ``ValueError`` with one line if it cannot be opened."""
    global _memory
    url = storage_url(spec)
    if url == MEMORY:  # one per process, so that every open of the study sees the same trials
        _memory = _memory or optuna.storages.InMemoryStorage()
        return _memory
    if url.startswith("journal:"):
        path = Path(url[len("journal:") :])
        path.parent.mkdir(parents=True, exist_ok=True)
        return JournalStorage(JournalFileBackend(str(path)))
    if url.startswith("sqlite:///"):
        path = Path(url[len("sqlite:///") :])
        path.parent.mkdir(parents=True, exist_ok=True)
        _write_ahead_log(path)
    engine_kwargs = {"connect_args": {"connect_timeout": 5}} if url.startswith("postgresql") else None
    for attempt in range(1, OPEN_ATTEMPTS + 1):
        try:
            with warnings.catch_warnings():  # heartbeats are "experimental" in Optuna; we rely on them
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                return RDBStorage(
                    url,
                    engine_kwargs=engine_kwargs,
                    heartbeat_interval=HEARTBEAT_SECONDS,
                    grace_period=GRACE_SECONDS,
                )
        except Exception as error:  # noqa: BLE001 - SQLAlchemy raises many kinds; all mean "cannot open"
            # Workers started together on a fresh database race to create Optuna's tables; the
            # loser's CREATE fails on PostgreSQL's catalogue, and the next attempt finds them made.
            racing = "already exists" in str(error) or "duplicate key" in str(error)
            if not racing or attempt == OPEN_ATTEMPTS:
                first_line = (
                    str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
                )
                raise ValueError(f"cannot open storage {spec!r}: {first_line}") from None
            time.sleep(0.5 * attempt)
