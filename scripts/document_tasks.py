"""Write docs/TASKS.md: every task's documentation, generated from the task registry.

The command: :mod:`fuzzygym.leaderboard.commands.document_tasks`, also a console entry point
(pyproject.toml). From a checkout: python scripts/document_tasks.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.leaderboard.commands.document_tasks import main

if __name__ == "__main__":
    sys.exit(main())
