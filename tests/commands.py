"""Each script's module: ``scripts/<name>.py`` runs ``main`` of ``COMMANDS[name]`` (pyproject.toml's
console entry points name the same functions)."""

COMMANDS = {
    "tune": "fuzzygym.tuners.cli",
    "train_baseline": "fuzzygym.baselines.cli",
    "bench": "fuzzygym.bench.cli",
    **{
        name: f"fuzzygym.leaderboard.commands.{name}"
        for name in (
            "leaderboard",
            "animate",
            "document_tasks",
            "realaigym_recheck",
            "realaigym_robustness",
            "realaigym_tradeoff",
            "reproduce",
            "robust_retune",
            "tuned_recheck",
        )
    },
}
