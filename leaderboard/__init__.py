"""The leaderboard: the evaluation protocol of a row, the result store, reports and their plots,
and the studies behind the shipped sets (Pareto fronts, budgets, the RealAIGym trade-off)."""
