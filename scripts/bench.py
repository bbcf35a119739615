"""Speed, measured side by side with a reference run in the same process.

The command: :mod:`fuzzygym.bench.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/bench.py --help
"""

import sys

from fuzzygym.bench.cli import main

if __name__ == "__main__":
    sys.exit(main())
