"""Speed, measured side by side with a reference run in the same process.

The command: :mod:`fuzzygym.bench.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/bench.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.bench.cli import main

if __name__ == "__main__":
    sys.exit(main())
