"""The options of ``scripts/leaderboard.py`` and their defaults, one dataclass per subcommand
(and one for the options before it); the script builds its parser from the fields with
:func:`fuzzygym.envs.cli_args.add_options`."""

from __future__ import annotations

from dataclasses import dataclass

from fuzzygym.envs.cli_args import option

DEFAULT_STORE = "runs/leaderboard.db"
SUITES = ("nominal", "robust")
FORMATS = ("table", "md", "html", "json")


@dataclass
class BoardOptions:
    """The options every subcommand shares (given before it)."""

    store: str | None = option(
        None, f"SQLite file (default: {DEFAULT_STORE}; `show` without one prints the shipped board)"
    )


@dataclass
class EvaluateArgs:
    """``evaluate``: one controller on one task."""

    task: str = option(help="task name or Gymnasium id")
    controller: str = option(help="controller name")
    params: str = option(
        "paper", "paper, tuned or a YAML/JSON file; for ppo, sac, td3, a2c: trained or a model directory"
    )
    suite: str = option("nominal", "nominal or robust episodes (default: %(default)s)", choices=SUITES)


@dataclass
class RunAllArgs:
    """``run-all``: every controller on every task it supports, paper and tuned sets."""

    suite: str = option("robust", "nominal or robust episodes (default: %(default)s)", choices=SUITES)
    workers: int = option(2, "evaluation processes (default: %(default)s)", type=int)
    docs: str = option(
        "docs", "where LEADERBOARD.md, leaderboard.json, leaderboard.html and the figures go ('' to skip)"
    )


@dataclass
class ShowArgs:
    """``show``: the stored results, or the shipped board without a store."""

    task: str | None = option(None, "only this task's rows (default: every task)")
    format: str = option("table", "how to print them (default: %(default)s)", choices=FORMATS)
    out: str = option("runs/leaderboard.html", "where --format html writes")


# Each subcommand: its options and its line in ``leaderboard.py --help``.
SUBCOMMANDS: dict[str, tuple[type, str]] = {
    "evaluate": (EvaluateArgs, "evaluate one controller on one task"),
    "run-all": (RunAllArgs, "every controller on every task it supports, paper and tuned sets"),
    "show": (ShowArgs, "print the stored results (or the shipped board without a store)"),
}
