"""How an episode is judged: the task metrics, the robustness suite's worlds, and RealAIGym's
scores and robustness boards. Below the tuners and the baselines, which optimise these, and the
leaderboard, which reports them."""
