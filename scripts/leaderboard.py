"""The leaderboard: evaluate controllers with one protocol, store the results, show them.

The command: :mod:`fuzzygym.leaderboard.commands.leaderboard`, also a console entry point
(pyproject.toml). From a checkout: python scripts/leaderboard.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.leaderboard import main

if __name__ == "__main__":
    sys.exit(main())
