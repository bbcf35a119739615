"""Tune a controller's scaling factors on a task with Optuna.

The command: :mod:`fuzzygym.tuners.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/tune.py --help
"""

import sys

from fuzzygym.tuners.cli import main

if __name__ == "__main__":
    sys.exit(main())
