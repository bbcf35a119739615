"""Regenerate the seeds' experiments as PNG plots (docs/figures/), one function per figure.

The command: :mod:`fuzzygym.leaderboard.commands.reproduce`, also a console entry point
(pyproject.toml). From a checkout: python scripts/reproduce.py --help
"""

import sys

from fuzzygym.leaderboard.commands.reproduce import main

if __name__ == "__main__":
    sys.exit(main())
