"""The tuned parameter sets shipped with fuzzygym (package data: ``<task>/<controller>.yaml``).

Written by ``scripts/tune.py``; the leaderboard's ``--params tuned`` looks in the user's own
``runs/tuned/`` first and then here.
"""

from pathlib import Path

SHIPPED_TUNED_DIR = Path(__file__).resolve().parent
