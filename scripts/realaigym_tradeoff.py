"""The fast-against-robust trade-off on realaigym-pendubot: front, validation, choice, ablation.

The command: :mod:`fuzzygym.leaderboard.commands.realaigym_tradeoff`, also a console entry point
(pyproject.toml). From a checkout: python scripts/realaigym_tradeoff.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.realaigym_tradeoff import main

if __name__ == "__main__":
    sys.exit(main())
