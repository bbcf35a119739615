"""RealAIGym's robustness board of one controller, beside the published board: robustness_v2

The command: :mod:`fuzzygym.leaderboard.commands.realaigym_robustness`, also a console entry point
(pyproject.toml). From a checkout: python scripts/realaigym_robustness.py --help
"""

import sys

from fuzzygym.leaderboard.commands.realaigym_robustness import main

if __name__ == "__main__":
    sys.exit(main())
