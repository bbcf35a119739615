"""A throwaway PostgreSQL server on loopback in a temporary directory.

For trying a study with several workers without a database server of your own, and for the
tests and ``scripts/bench.py tune``. It needs Debian's ``postgresql`` package (``initdb`` and
``pg_ctl``); nothing is installed or left behind::

    from fuzzygym.tuners.local_postgres import local_postgres

    with local_postgres() as url:  # postgresql://postgres@127.0.0.1:<port>/fuzzygym
        ...  # scripts/tune.py --storage <url> --workers 2
"""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path


def postgres_bin() -> Path | None:
    """The folder with ``initdb`` and ``pg_ctl`` (Debian puts them under /usr/lib/postgresql)."""
    root = Path("/usr/lib/postgresql")
    candidates = sorted(root.glob("*/bin"), reverse=True) if root.exists() else []
    for folder in [*candidates, *(Path(p) for p in os.environ.get("PATH", "").split(":") if p)]:
        if (folder / "initdb").exists() and (folder / "pg_ctl").exists():
            return folder
    return None


@contextlib.contextmanager
def local_postgres(database: str = "fuzzygym") -> Iterator[str]:
    """Start a server on 127.0.0.1 (a free port), yield its URL, stop and delete it after."""
    binaries = postgres_bin()
    if binaries is None:
        raise RuntimeError("PostgreSQL server binaries are not installed: apt-get install -y postgresql")
    workdir = Path(tempfile.mkdtemp(prefix="fuzzygym-pg-"))
    as_user: list[str] = []
    if os.geteuid() == 0:  # the server refuses to run as root
        shutil.chown(workdir, "postgres")
        as_user = ["runuser", "-u", "postgres", "--"]
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    data = workdir / "data"
    pg_ctl = [*as_user, str(binaries / "pg_ctl"), "-D", str(data)]
    try:
        subprocess.run(
            [*as_user, str(binaries / "initdb"), "-D", str(data), "-U", "postgres", "--auth=trust"],
            check=True,
            capture_output=True,
        )
        options = f"-c listen_addresses=127.0.0.1 -p {port} -k {workdir}"
        subprocess.run(
            [*pg_ctl, "-o", options, "-l", str(workdir / "log"), "-w", "start"],
            check=True,
            capture_output=True,
        )
        createdb = binaries / "createdb"
        subprocess.run(
            [
                *as_user,
                str(createdb) if createdb.exists() else "createdb",
                "-h",
                "127.0.0.1",
                "-p",
                str(port),
                "-U",
                "postgres",
                database,
            ],
            check=True,
            capture_output=True,
        )
        yield f"postgresql://postgres@127.0.0.1:{port}/{database}"
    finally:
        subprocess.run([*pg_ctl, "-m", "fast", "stop"], capture_output=True)
        shutil.rmtree(workdir, ignore_errors=True)
