"""The leaderboard: metrics (here), and with its issue the evaluation protocol, store and reports."""

from leaderboard import metrics

__all__ = ["metrics"]
