"""The fast-against-robust trade-off on realaigym-pendubot: front, validation, choice, ablation.

The command: :mod:`fuzzygym.leaderboard.commands.realaigym_tradeoff`, also a console entry point
(pyproject.toml). From a checkout: python scripts/realaigym_tradeoff.py --help
"""

import sys

from fuzzygym.leaderboard.commands.realaigym_tradeoff import main

if __name__ == "__main__":
    sys.exit(main())
