"""The leaderboard: metrics (here), and with its issue the evaluation protocol, store and reports."""

from fuzzygym.leaderboard import metrics

__all__ = ["metrics"]
