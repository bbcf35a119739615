"""Regenerate the seeds' experiments as PNG plots (docs/figures/), one function per figure.

The command: :mod:`fuzzygym.leaderboard.commands.reproduce`, also a console entry point
(pyproject.toml). From a checkout: python scripts/reproduce.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.reproduce import main

if __name__ == "__main__":
    sys.exit(main())
