"""Re-run the studies behind the shipped tuned sets and compare their trials, cell by cell.

The command: :mod:`fuzzygym.leaderboard.commands.tuned_recheck`, also a console entry point
(pyproject.toml). From a checkout: python scripts/tuned_recheck.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.tuned_recheck import main

if __name__ == "__main__":
    sys.exit(main())
