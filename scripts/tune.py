"""Tune a controller's scaling factors on a task with Optuna.

    python scripts/tune.py                                  # the default study (make tune)
    python scripts/tune.py --task dr106-step --controller fpid --trials 100
    python scripts/tune.py --task hpend-step --controller fpd --params Tmax
    python scripts/tune.py --task dr106-step --controller fpid --constraint overshoot<=5
    python scripts/tune.py --task dr106-step --controller fpid --objectives itae,effort
    python scripts/tune.py --storage postgresql://user@host/db --workers 4

The default study swings up the Pendubot with seed 002's fuzzy controller, whose printed
values do not catch it in this model, on the SQLite file runs/optuna.db. Running the same
command again resumes the study. The best parameters are saved to
runs/tuned/<task>/<controller>.yaml, where `controllers.make(..., params=<file>)` and the
leaderboard load them; plots go beside them.

Watch a study live with optuna-dashboard on the same storage, bound to this machine only:
    pip install optuna-dashboard && optuna-dashboard sqlite:///runs/optuna.db --host 127.0.0.1
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")


def parse_ranges(items: list[str]) -> dict[str, tuple[float, float]]:
    ranges = {}
    for item in items:
        try:
            name, bounds = item.split("=", 1)
            low, high = (float(v) for v in bounds.split(":", 1))
        except ValueError:
            raise ValueError(f"--range {item!r} must look like NAME=LOW:HIGH") from None
        ranges[name.strip()] = (low, high)
    return ranges


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tune.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    what = parser.add_argument_group("what to tune")
    what.add_argument("--task", default="pendubot-swingup", help="task name (default: %(default)s)")
    what.add_argument("--controller", default="pendubot-fuzzy", help="controller name (default: %(default)s)")
    what.add_argument(
        "--params", default="", help="comma-separated subset to search, e.g. Tmax,Emax (default: all)"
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
        "--objectives", default="", help="comma-separated metrics for a multi-objective (NSGA-II) study"
    )
    cost.add_argument(
        "--constraint",
        action="append",
        default=[],
        metavar="METRIC<=BOUND",
        help="a requirement the result must meet, e.g. overshoot<=5 (repeatable)",
    )
    cost.add_argument(
        "--robust", type=int, default=0, metavar="N", help="score every trial on N perturbed plants"
    )
    cost.add_argument(
        "--aggregate", default="mean", choices=("mean", "cvar"), help="how robust scores combine"
    )
    run = parser.add_argument_group("how to run")
    run.add_argument(
        "--trials", type=int, default=150, help="finished trials the study should hold (default: %(default)s)"
    )
    run.add_argument("--timeout", type=float, default=None, help="stop after this many seconds")
    run.add_argument("--sampler", default="tpe", choices=("tpe", "cmaes", "random", "gp"))
    run.add_argument("--seed", type=int, default=0, help="sampler and evaluation seed (default: %(default)s)")
    run.add_argument(
        "--storage",
        default="runs/optuna.db",
        help="SQLite file, sqlite:///..., journal:FILE or postgresql://... (default: %(default)s)",
    )
    run.add_argument(
        "--study-name", default=None, help="default: task/controller/objective[/params][/robust]"
    )
    run.add_argument(
        "--workers", type=int, default=1, help="processes sharing the storage (default: %(default)s)"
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
    args = build_parser().parse_args(argv)
    import warnings
    from pathlib import Path

    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)

    from fuzzygym.tuners.report import print_summary, summarize, to_jsonable
    from fuzzygym.tuners.study import TuneConfig, tune

    try:
        config = TuneConfig(
            task=args.task,
            controller=args.controller,
            base_params=args.base,
            search=[p.strip() for p in args.params.split(",") if p.strip()],
            ranges=parse_ranges(args.range),
            trials=args.trials,
            timeout=args.timeout,
            storage=args.storage,
            study_name=args.study_name,
            seed=args.seed,
            workers=args.workers,
            sampler=args.sampler,
            objective=args.objective,
            objectives=[o.strip() for o in args.objectives.split(",") if o.strip()],
            constraints=args.constraint,
            robust=args.robust,
            aggregate=args.aggregate,
            progress=not args.json,
        )
        config.validate()
        from fuzzygym.tuners.storage import open_storage

        open_storage(config.storage)
    except ValueError as error:
        print(f"tune.py: error: {error}", file=sys.stderr)
        return 2
    started = time.perf_counter()
    study = tune(config)
    summary = summarize(config, study, Path(args.out), plots=not args.no_plots)
    summary["wall_seconds"] = time.perf_counter() - started
    if args.json:
        print(json.dumps(to_jsonable(summary), indent=2))
    else:
        print_summary(summary)
        print(f"wall time {summary['wall_seconds']:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
