"""The trained policies shipped with fuzzygym (package data: ``<task>/<algo>/`` folders).

Written by ``scripts/train_baseline.py --publish``; ``fuzzygym.baselines.policy`` finds them
here when no run of the user's own is in ``runs/models/``.
"""

from pathlib import Path

SHIPPED_MODELS_DIR = Path(__file__).resolve().parent
