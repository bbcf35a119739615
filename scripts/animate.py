"""Animate controllers side by side on one task, as a GIF from the environments' rgb_array frames.

The command: :mod:`fuzzygym.leaderboard.commands.animate`, also a console entry point
(pyproject.toml). From a checkout: python scripts/animate.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.animate import main

if __name__ == "__main__":
    sys.exit(main())
