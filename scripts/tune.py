"""Tune a controller's scaling factors on a task with Optuna.

    python scripts/tune.py                                  # the default study (make tune)
    python scripts/tune.py --task dr106-step --controller fpid --trials 100
    python scripts/tune.py --task hpend-step --controller fpd --params Tmax
    python scripts/tune.py --task dr106-step --controller fpid --constraint overshoot<=5
    python scripts/tune.py --task dr106-step --controller fpid --objectives itae,effort
    python scripts/tune.py --storage postgresql://user@host/db --workers 4

The default study swings up the Pendubot with seed 002's fuzzy controller, whose printed
values do not catch it in this model, on the SQLite file runs/optuna.db. Running the same
command again resumes the study (with a larger --trials, runs the missing trials); a resume with
other settings is refused (use another --study-name). Ctrl-C stops after the running trial and
keeps the finished ones (a second Ctrl-C aborts the running trial). With one worker the same
command gives the same trials, stopped and resumed or not. The best parameters are saved to
runs/tuned/<task>/<controller>.yaml, where `controllers.make(..., params=<file>)` and the
leaderboard load them; plots go beside them.

Watch a study live with optuna-dashboard on the same storage, bound to this machine only:
    pip install optuna-dashboard && optuna-dashboard sqlite:///runs/optuna.db --host 127.0.0.1
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")


def parse_ranges(items: list[str]) -> dict[str, tuple[float, float]]:
    ranges: dict[str, tuple[float, float]] = {}
    for item in items:
        try:
            name, bounds = item.split("=", 1)
            low, high = (float(v) for v in bounds.split(":", 1))
        except ValueError:
            raise ValueError(f"--range {item!r} must look like NAME=LOW:HIGH") from None
        name = name.strip()
        if not math.isfinite(low) or not math.isfinite(high):
            raise ValueError(f"--range {item!r}: the bounds must be finite numbers")
        if name in ranges:
            raise ValueError(f"--range {item!r}: {name} has a range already")
        ranges[name] = (low, high)
    return ranges


def split_list(flag: str, text: str | None) -> list[str]:
    """A comma-separated option; given but with an empty entry (``''``, ``a,,b``) is an error."""
    if text is None:
        return []
    items = [item.strip() for item in text.split(",")]
    if not all(items):
        raise ValueError(f"{flag} {text!r} has an empty entry")
    return items


def integer(name: str, low: int, high: int | None = None):
    """An argparse type: an integer in [low, high); the message names the option and value."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r} is not an integer") from None
        if value < low or (high is not None and value >= high):
            bounds = f">= {low}" if high is None else f"in [{low}, {high if high < 2**31 else '2**32'})"
            raise argparse.ArgumentTypeError(f"{name} = {text} must be an integer {bounds}")
        return value

    return parse


def seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number of seconds > 0")
    return value


class OneLineParser(argparse.ArgumentParser):
    """argparse's errors without the usage block: ``tune.py: error: ...`` and exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="tune.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    what = parser.add_argument_group("what to tune")
    what.add_argument("--task", default="pendubot-swingup", help="task name (default: %(default)s)")
    what.add_argument("--controller", default="pendubot-fuzzy", help="controller name (default: %(default)s)")
    what.add_argument(
        "--params", default=None, help="comma-separated subset to search, e.g. Tmax,Emax (default: all)"
    )
    what.add_argument(
        "--base", default="paper", help="values of the parameters not searched: paper or a YAML/JSON file"
    )
    what.add_argument(
        "--range",
        action="append",
        default=[],
        metavar="NAME=LOW:HIGH",
        help="narrow a search range (repeatable)",
    )
    cost = parser.add_argument_group("what it costs")
    cost.add_argument(
        "--objective",
        default=None,
        help="metric or weighted sum, e.g. itae or itae+0.01*effort (default: the task's)",
    )
    cost.add_argument(
        "--objectives", default=None, help="comma-separated metrics for a multi-objective (NSGA-II) study"
    )
    cost.add_argument(
        "--constraint",
        action="append",
        default=[],
        metavar="METRIC<=BOUND",
        help="a requirement the result must meet, e.g. overshoot<=5 (repeatable)",
    )
    cost.add_argument(
        "--robust",
        type=integer("robust", 0),
        default=0,
        metavar="N",
        help="score every trial on N perturbed plants",
    )
    cost.add_argument(
        "--aggregate", default="mean", choices=("mean", "cvar"), help="how robust scores combine"
    )
    run = parser.add_argument_group("how to run")
    run.add_argument(
        "--trials",
        type=integer("trials", 1),
        default=150,
        help="finished trials the study should hold (default: %(default)s)",
    )
    run.add_argument("--timeout", type=seconds, default=None, help="stop after this many seconds")
    run.add_argument("--sampler", default="tpe", choices=("tpe", "cmaes", "random", "gp"))
    run.add_argument(
        "--seed",
        type=integer("seed", 0, 2**32),
        default=0,
        help="sampler and evaluation seed (default: %(default)s)",
    )
    run.add_argument(
        "--storage",
        default="runs/optuna.db",
        help="SQLite file, sqlite:///..., journal:FILE or postgresql://... (default: %(default)s)",
    )
    run.add_argument(
        "--study-name", default=None, help="default: task/controller/objective[/params][/robust]"
    )
    run.add_argument(
        "--workers",
        type=integer("workers", 1),
        default=1,
        help="processes sharing the storage (default: %(default)s)",
    )
    run.add_argument(
        "--out", default="runs/tuned", help="where best parameters and plots go (default: %(default)s)"
    )
    run.add_argument("--no-plots", action="store_true", help="skip the plots")
    run.add_argument(
        "--json", action="store_true", help="print a machine-readable summary on stdout (and nothing else)"
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    from fuzzygym.tuners.study import handle_interrupts

    handle_interrupts(note="tune.py: stopping after the running trial (Ctrl-C again to abort it)")
    args = build_parser().parse_args(argv)
    import warnings
    from pathlib import Path

    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)

    from fuzzygym.tuners.report import check_out, print_summary, summarize, to_jsonable
    from fuzzygym.tuners.storage import check_storage
    from fuzzygym.tuners.study import Interrupted, TuneConfig, WorkerFailed, tune

    started = time.perf_counter()
    try:
        # Everything is checked before anything is created (no empty database is left behind).
        config = TuneConfig(
            task=args.task,
            controller=args.controller,
            base_params=args.base,
            search=split_list("--params", args.params),
            ranges=parse_ranges(args.range),
            trials=args.trials,
            timeout=args.timeout,
            storage=args.storage,
            study_name=args.study_name,
            seed=args.seed,
            workers=args.workers,
            sampler=args.sampler,
            objective=args.objective,
            objectives=split_list("--objectives", args.objectives),
            constraints=args.constraint,
            robust=args.robust,
            aggregate=args.aggregate,
            progress=not args.json,
        )
        if args.objective is not None and args.objectives is not None:
            raise ValueError("give --objective or --objectives, not both")
        config.validate()
        check_out(Path(args.out), config.task, config.controller)
        check_storage(config.storage)
        study = tune(config)
        summary = summarize(config, study, Path(args.out), plots=not args.no_plots)
    except ValueError as error:
        print(f"tune.py: error: {error}", file=sys.stderr)
        return 2
    except WorkerFailed as error:
        print(f"tune.py: error: {error}", file=sys.stderr)
        return 1
    except Interrupted as stop:
        print(f"tune.py: {stop.message}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:  # a second Ctrl-C while summarizing, or before the study opened
        print("tune.py: interrupted; run the same command again to resume", file=sys.stderr)
        return 130
    summary["wall_seconds"] = time.perf_counter() - started
    if args.json:
        print(json.dumps(to_jsonable(summary), indent=2))
    else:
        print_summary(summary)
        print(f"wall time {summary['wall_seconds']:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
