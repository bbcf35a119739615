"""Train a Stable-Baselines3 policy on a task, or search its hyperparameters with Optuna.

The command: :mod:`fuzzygym.baselines.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/train_baseline.py --help
"""

import os
import sys

# one thread (a shared machine: README); set before numpy and torch load their thread pools
os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.baselines.cli import main

if __name__ == "__main__":
    sys.exit(main())
