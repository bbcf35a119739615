"""Re-check a tuned set in the RealAIGym reference's own simulation and scoring, re-implemented.

The command: :mod:`fuzzygym.leaderboard.commands.realaigym_recheck`, also a console entry point
(pyproject.toml). From a checkout: python scripts/realaigym_recheck.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.realaigym_recheck import main

if __name__ == "__main__":
    sys.exit(main())
