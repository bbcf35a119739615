"""Train a Stable-Baselines3 policy on a task, or search its hyperparameters with Optuna.

The command: :mod:`fuzzygym.baselines.cli`, also a console entry point
(pyproject.toml). From a checkout: python scripts/train_baseline.py --help
"""

import sys

from fuzzygym.baselines.cli import main

if __name__ == "__main__":
    sys.exit(main())
