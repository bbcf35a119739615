"""Where a study lives: an SQLite file (the default), a journal file, or PostgreSQL.

``--storage`` takes ``runs/optuna.db`` (a path: SQLite), ``sqlite:///path.db``, ``:memory:``
(also spelled ``sqlite://``: one process only, gone when it ends), ``journal:path.log``
(Optuna's append-only journal file, safe for several processes on one machine), or
``postgresql://user@host:port/db`` (many workers on many machines). RDB storages run a
heartbeat, so the trial of a worker killed mid-trial is marked failed when the study resumes.

:func:`check_storage` refuses, without creating anything, what cannot be an Optuna storage: a
folder, a file that is neither empty nor an SQLite database (or journal), an SQLite database
that holds tables other than Optuna's or is corrupt, a journal file that is not one.
:func:`open_storage` checks the same, then opens (and where needed creates) the storage.
"""

from __future__ import annotations

import json
import sqlite3
import tempfile
import time
import warnings
from pathlib import Path

import optuna
from optuna.storages import JournalStorage, RDBStorage
from optuna.storages.journal import JournalFileBackend

from fuzzygym.tuners.optuna_internals import heartbeat_enabled, rdb_models

DEFAULT_STORAGE = "runs/optuna.db"
HEARTBEAT_SECONDS = 2
GRACE_SECONDS = 6  # a killed worker's trial is marked failed this long after its last beat
OPEN_ATTEMPTS = 4
SQLITE_HEADER = b"SQLite format 3\x00"
# SQLite URLs that name no file: SQLAlchemy gives every connection its own empty database, so
# the heartbeat thread finds no tables. They mean the same as ``:memory:``.
MEMORY_URLS = ("sqlite://", "sqlite:///:memory:")

MEMORY = ":memory:"
_memory: optuna.storages.InMemoryStorage | None = None


def storage_url(spec: str) -> str:
    """Normalise ``spec`` to a URL (a bare path means an SQLite file)."""
    if not isinstance(spec, str) or not spec.strip():
        raise ValueError(f"storage {spec!r} is empty")
    if spec == MEMORY or spec in MEMORY_URLS:
        return MEMORY
    if spec.startswith("journal:"):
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


def is_memory(spec: str) -> bool:
    return storage_url(spec) == MEMORY


def file_of(url: str) -> Path | None:
    """The file behind a journal or SQLite URL (None for servers and memory)."""
    if url.startswith("journal:"):
        return Path(url[len("journal:") :])
    if url.startswith("sqlite:///"):
        return Path(url[len("sqlite:///") :].split("?", 1)[0])
    return None


def _optuna_tables() -> set[str]:
    models = rdb_models

    return set(models.BaseModel.metadata.tables) | {"alembic_version"}


def folder_problem(folder: Path) -> str | None:
    """Why files cannot be written in ``folder`` (created where missing), or None; creates
    nothing that stays."""
    ancestor = folder if str(folder) else Path(".")
    while not ancestor.exists() and not ancestor.is_symlink() and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        return f"{str(ancestor)!r} is not a folder"
    try:
        with tempfile.TemporaryFile(dir=ancestor):
            pass
    except OSError as error:
        return f"cannot write in {str(ancestor)!r} ({error.strerror})"
    return None


def _check_folder(spec: str, path: Path) -> None:
    problem = folder_problem(path.parent)
    if problem:
        raise ValueError(f"cannot open storage {spec!r}: {problem}")


def _head(spec: str, path: Path, kind: str, read) -> bytes:
    """The first bytes of an existing storage file (``read(file)``), b"" if there is none."""
    if not path.exists():
        return b""
    if path.is_dir():
        raise ValueError(f"cannot open storage {spec!r}: {str(path)!r} is a folder, not {kind}")
    try:
        with open(path, "rb") as file:
            return read(file)
    except OSError as error:
        raise ValueError(f"cannot open storage {spec!r}: {error.strerror}") from None


def _check_sqlite(spec: str, path: Path) -> None:
    header = _head(spec, path, "an SQLite file", lambda file: file.read(len(SQLITE_HEADER)))
    if not header:
        return  # an empty file: SQLite makes a new database in it
    if header != SQLITE_HEADER:
        raise ValueError(f"cannot open storage {spec!r}: {str(path)!r} is not an SQLite database")
    try:
        connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=30)
        try:
            tables = {
                row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type='table'")
            }
            problems = [row[0] for row in connection.execute("PRAGMA quick_check")]
        finally:
            connection.close()
    except sqlite3.Error as error:
        raise ValueError(f"cannot open storage {spec!r}: the SQLite file is unreadable ({error})") from None
    if problems != ["ok"]:
        raise ValueError(f"cannot open storage {spec!r}: the SQLite file is corrupt ({problems[0]})")
    foreign = sorted(t for t in tables - _optuna_tables() if not t.startswith("sqlite_"))
    if foreign:
        shown = ", ".join(foreign[:5]) + (", ..." if len(foreign) > 5 else "")
        raise ValueError(
            f"cannot open storage {spec!r}: the SQLite file holds tables that are not Optuna's ({shown});"
            " give a new file"
        )


def _check_journal(spec: str, path: Path) -> None:
    if not str(path) or str(path) == ".":
        raise ValueError(f"storage {spec!r} names no file; use journal:FILE")
    first = _head(spec, path, "a journal file", lambda file: file.readline(1 << 20))
    if not first:
        return
    try:
        record = json.loads(first)
    except ValueError:
        record = None
    if not isinstance(record, dict) or "op_code" not in record:
        raise ValueError(f"cannot open storage {spec!r}: {str(path)!r} is not an Optuna journal file")


def check_storage(spec: str) -> str:
    """The URL of ``spec`` if it can be an Optuna storage; ``ValueError`` (one line) if not.

    Creates nothing; a server storage is only checked when it is opened.
    """
    url = storage_url(spec)
    path = file_of(url)
    if path is None:
        return url
    if url.startswith("journal:"):
        _check_journal(spec, path)
    else:
        if not str(path) or str(path) == ".":
            raise ValueError(f"storage {spec!r} names no file; use sqlite:///FILE or :memory:")
        _check_sqlite(spec, path)
    _check_folder(spec, path)
    return url


def _make_folder(spec: str, path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ValueError(
            f"cannot open storage {spec!r}: cannot create folder {str(path.parent)!r} ({error.strerror})"
        ) from None


def _write_ahead_log(spec: str, path: Path) -> None:
    """Switch the SQLite file to write-ahead logging (the mode is stored in the file).

    Every trial writes several times (intermediate reports, attributes); with the default
    rollback journal each commit costs a full sync, which measured about half of a DR-106
    trial. A WAL commit is still durable when a worker process is killed, which is the failure
    this storage must survive.
    """
    try:
        with sqlite3.connect(path, timeout=30) as connection:
            connection.execute("PRAGMA journal_mode=WAL")
    except sqlite3.Error as error:
        raise ValueError(f"cannot open storage {spec!r}: {error}") from None


def _first_line(error: BaseException) -> str:
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__


def open_storage(spec: str) -> optuna.storages.BaseStorage:
    """An Optuna storage for ``spec``; ``ValueError`` with one line if it cannot be opened."""
    global _memory
    url = check_storage(spec)
    if url == MEMORY:  # one per process, so that every open of the study sees the same trials
        _memory = _memory or optuna.storages.InMemoryStorage()
        return _memory
    path = file_of(url)
    if path is not None:
        _make_folder(spec, path)
    if url.startswith("journal:"):
        try:
            return JournalStorage(JournalFileBackend(str(path)))
        except Exception as error:  # a replay that fails means "not a journal"
            raise ValueError(
                f"cannot open storage {spec!r}: {str(path)!r} is not a readable Optuna journal"
                f" ({_first_line(error)})"
            ) from None
    if path is not None:
        _write_ahead_log(spec, path)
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
        except Exception as error:  # SQLAlchemy raises many kinds; all mean "cannot open"
            # Workers started together on a fresh database race to create Optuna's tables; the
            # loser's CREATE fails on PostgreSQL's catalogue, and the next attempt finds them made.
            racing = "already exists" in str(error) or "duplicate key" in str(error)
            if not racing or attempt == OPEN_ATTEMPTS:
                raise ValueError(f"cannot open storage {spec!r}: {_first_line(error)}") from None
            time.sleep(0.5 * attempt)
    raise AssertionError("unreachable: the last attempt returns or raises")


def has_heartbeat(storage: optuna.storages.BaseStorage) -> bool:
    """Whether a dead worker's running trial is eventually marked failed (RDB storages, also
    behind the cache a study puts in front of them)."""
    return heartbeat_enabled(storage)


__all__ = [
    "DEFAULT_STORAGE",
    "MEMORY",
    "check_storage",
    "has_heartbeat",
    "is_memory",
    "open_storage",
    "storage_url",
]
