"""Robust re-tuning of the shipped fuzzy sets: two robust studies per set, a choice on worlds no

The command: :mod:`fuzzygym.leaderboard.commands.robust_retune`, also a console entry point
(pyproject.toml). From a checkout: python scripts/robust_retune.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.robust_retune import main

if __name__ == "__main__":
    sys.exit(main())
