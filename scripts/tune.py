"""Tune a controller's scaling factors on a task with Optuna.

The command: :mod:`fuzzygym.tuners.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/tune.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.tuners.cli import main

if __name__ == "__main__":
    sys.exit(main())
