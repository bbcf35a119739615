import os

# One thread per process: on a shared 2-core machine torch's default two threads made SB3 training
# about 60x slower when another process held a core. Set before numpy/torch load.
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import pytest

from fuzzygym import envs  # noqa: F401  registers the fuzzygym ids
from fuzzygym.tuners.local_postgres import local_postgres, postgres_bin


@pytest.fixture
def postgres_url():
    """A real PostgreSQL server on loopback in a temporary directory, for the test's duration."""
    if postgres_bin() is None:
        pytest.skip(
            "PostgreSQL server binaries (initdb, pg_ctl) are not installed: apt-get install -y postgresql"
        )
    with local_postgres() as url:
        yield url


@pytest.fixture
def command_module():
    """``command_module(name)``: the module whose ``main`` ``scripts/<name>.py`` runs (imported, never
    loaded by path: a script is a shim over the package)."""
    import importlib

    from tests.commands import COMMANDS

    return lambda name: importlib.import_module(COMMANDS[name])
