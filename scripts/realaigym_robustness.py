"""RealAIGym's robustness board of one controller, beside the published board: robustness_v2

The command: :mod:`fuzzygym.leaderboard.commands.realaigym_robustness`, also a console entry point
(pyproject.toml). From a checkout: python scripts/realaigym_robustness.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.realaigym_robustness import main

if __name__ == "__main__":
    sys.exit(main())
