"""The leaderboard: evaluate controllers with one protocol, store the results, show them.

The command: :mod:`fuzzygym.leaderboard.commands.leaderboard`, also a console entry point
(pyproject.toml). From a checkout: python scripts/leaderboard.py --help
"""

import sys

from fuzzygym.leaderboard.commands.leaderboard import main

if __name__ == "__main__":
    sys.exit(main())
