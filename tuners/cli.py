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
    pip install -e ".[dashboard]" && optuna-dashboard sqlite:///runs/optuna.db --host 127.0.0.1
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from fuzzygym.envs.cli_args import OneLineParser, add_options, values
from fuzzygym.tuners.config import TuneConfig, TuneOutput
from fuzzygym.tuners.interrupts import Interrupted, handle_interrupts
from fuzzygym.tuners.report import check_out, print_summary, summarize, to_jsonable
from fuzzygym.tuners.run import WorkerFailed, tune
from fuzzygym.tuners.storage import check_storage


def build_parser() -> argparse.ArgumentParser:
    """The options of :class:`TuneConfig` and :class:`TuneOutput`, whose fields hold their
    defaults and help."""

    parser = OneLineParser(
        prog="tune.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_options(parser, TuneConfig, TuneOutput)
    return parser


def main(argv: list[str] | None = None) -> int:

    handle_interrupts(note="tune.py: stopping after the running trial (Ctrl-C again to abort it)")
    args = build_parser().parse_args(argv)
    import warnings
    from pathlib import Path

    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)

    started = time.perf_counter()
    try:
        # Everything is checked before anything is created (no empty database is left behind).
        config = TuneConfig(**values(TuneConfig, args), progress=not args.json)
        if config.objective is not None and config.objectives:
            raise ValueError("give --objective or --objectives, not both")
        config.validate()
        check_out(Path(args.out), config.task, config.controller)
        check_storage(config.storage)
        study = tune(config)
        summary = summarize(config, study, Path(args.out), plots=args.plots)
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
