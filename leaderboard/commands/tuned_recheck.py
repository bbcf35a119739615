"""Re-run the studies behind the shipped tuned sets and compare their trials, cell by cell.

    python scripts/tuned_recheck.py                              # every set with a trials table
    python scripts/tuned_recheck.py --only dr106-step/fpid --trials 50
    python scripts/tuned_recheck.py --rtol 1e-9 --json

A shipped set ``tuned/<task>/<controller>.yaml`` names the ``scripts/tune.py`` command of its
study, and ``<controller>.trials.csv`` beside it holds every trial of that study (its state,
cost and metrics, :func:`fuzzygym.tuners.report.write_trials_csv`). Per set, the command is
parsed with the tuner's own options (:func:`fuzzygym.leaderboard.pareto.study_config`), run
again on a fresh SQLite file in a temporary folder through today's tuner (``--trials N``: only
its first N trials, which a longer study shares: a batch's trials are asked one after another,
so a short last batch holds the same trials as the first ones of a whole one), and its table
compared with the shipped one: the same columns, and in every cell the same state, or a number
within ``--rtol`` of the shipped one (default 0: the same bits). A set without a trials table
(the RealAIGym sets, whose two chained studies write none, and a nominal-only set) is listed
and skipped.

Same seed, same study: on the machine that ran them (an AMD EPYC, AVX2) the studies repeat to
the bit, all 16 tables whole. Another CPU may give other last bits (an Intel AVX-512 machine's
vectorised float64 sin/cos), which closed loops amplify; ``--rtol`` is for that comparison.
Measured with every plant parameter nudged by one ulp (first 50 trials): dr106-step/fpid's cells
moved by at most 2.4e-7, relative; hpend-step/fpd's near-zero ``closest_approach`` by 0.35; and
the swing-up's worlds flipped between caught and not (1.0): a chaotic study's table repeats
only bit for bit.

``--record-cost`` re-runs instead the command(s) of each set without a trials table (the
RealAIGym sets' random search then CMA-ES; a nominal set's study) in a temporary folder and
writes what they cost into its file (:func:`record_chain`); the robust sets' costs come from
``scripts/robust_retune.py --record-cost``, which re-runs both studies of a set and its choice.
A re-run's simulated periods and CPU-seconds are in every result (``--json``): the periods are
in the compared tables too, trial by trial; CPU-seconds are a measurement, in no compared cell.

Exit status: 0 when every rechecked table matches, 1 when one differs (the first differing
cells are printed), 2 on a bad argument or a set whose file or command cannot be read.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from fuzzygym.leaderboard.pareto import study_config
from fuzzygym.tuned import SHIPPED_TUNED_DIR
from fuzzygym.tuners import tune
from fuzzygym.tuners.report import (
    MAKING_COST_KEY,
    insert_after,
    merge_making_cost,
    same_parameters,
    study_cost,
    study_entry,
    write_trials_csv,
)

ROOT = Path(__file__).resolve().parents[2]
SHOWN_DIFFERENCES = 5  # of a table that differs, the first cells printed


def shipped_sets(tuned: Path, only: list[str]) -> list[Path]:
    """The tuned sets' YAML files under ``tuned`` (``only``: ``task/controller`` names)."""
    paths = sorted(p for p in tuned.glob("*/*.yaml") if p.parent.name != "robust_bases")
    names = {f"{p.parent.name}/{p.stem}" for p in paths}
    unknown = [name for name in only if name not in names]
    if unknown:
        raise ValueError(f"--only {', '.join(unknown)}: no such shipped set; the sets are {sorted(names)}")
    return [p for p in paths if not only or f"{p.parent.name}/{p.stem}" in only]


def _cell_difference(shipped: str, rerun: str) -> float:
    """0 for equal cells, else the relative difference of two numbers (inf when either is not)."""
    if shipped == rerun:
        return 0.0
    try:
        a, b = float(shipped), float(rerun)
    except ValueError:
        return math.inf
    if math.isnan(a) and math.isnan(b):
        return 0.0
    return abs(a - b) / max(abs(a), abs(b)) if math.isfinite(a) and math.isfinite(b) else math.inf


def compare_tables(shipped: Path, rerun: Path, rows: int, rtol: float) -> dict[str, Any]:
    """The first ``rows`` rows of two trials tables compared cell by cell: how many cells differ
    at all, the largest relative difference, and the first cells beyond ``rtol``."""
    with shipped.open(newline="") as handle:
        old = list(csv.DictReader(handle))
    with rerun.open(newline="") as handle:
        new = list(csv.DictReader(handle))
    # A table has a metric's column when any of its trials has that metric, so the first rows of
    # a longer study may lack some: over both tables' columns, a missing cell is an empty one.
    columns = list(dict.fromkeys([*(old[0] if old else {}), *(new[0] if new else {})]))
    result: dict[str, Any] = {"rows": min(rows, len(old)), "cells": 0, "differing": 0, "worst": 0.0}
    beyond: list[str] = []
    if len(new) < result["rows"]:
        beyond.append(f"rows: the re-run has {len(new)}, the shipped table {len(old)}")
    for line, (a, b) in enumerate(zip(old[:rows], new), start=2):
        for column in columns:
            shipped_cell, rerun_cell = a.get(column, ""), b.get(column, "")
            difference = _cell_difference(shipped_cell, rerun_cell)
            result["cells"] += 1
            if difference > 0:
                result["differing"] += 1
                result["worst"] = max(result["worst"], difference)
            if difference > rtol and len(beyond) < SHOWN_DIFFERENCES:
                beyond.append(f"line {line}, {column}: shipped {shipped_cell!r}, re-run {rerun_cell!r}")
    result["beyond"] = beyond
    result["matches"] = not beyond
    return result


def recheck(path: Path, trials: int | None, rtol: float, folder: Path) -> dict[str, Any]:
    """Re-run the study of the shipped set ``path`` (its first ``trials`` trials, or all) in
    ``folder`` and compare its trials table with the shipped one."""
    import yaml

    name = f"{path.parent.name}/{path.stem}"
    table = path.with_name(f"{path.stem}.trials.csv")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        raise ValueError(f"tuned set {path} cannot be read ({error})") from None
    if not isinstance(data, dict):
        raise ValueError(f"tuned set {path} holds {type(data).__name__}, not a mapping of its fields")
    command = " ".join(str(data.get("command") or "").split())
    config = study_config(command, path) if command and table.is_file() else None
    if config is None:
        return {"set": name, "skipped": "no trials table" if command else "no command"}
    budget = min(trials or config.trials, config.trials)
    base = config.base_params
    if base != "paper" and not Path(base).is_absolute():  # the commands ran from the checkout's root
        base = str(ROOT / base)
    config = dataclasses.replace(
        config,
        trials=budget,
        base_params=base,
        storage=str(folder / f"{path.parent.name}-{path.stem}.db"),
        progress=False,
    )
    start = time.perf_counter()
    study = tune(config)
    seconds = time.perf_counter() - start
    rerun = write_trials_csv(study, folder / f"{path.parent.name}-{path.stem}.trials.csv")
    result = compare_tables(table, rerun, budget, rtol)
    shipped = data.get("trial_seconds")
    cost = study_cost(study.get_trials(deepcopy=False))
    return {
        "set": name,
        "trials": budget,
        "seconds": seconds,
        "shipped_trial_seconds": shipped,
        "simulated_periods": cost["simulated_periods"],
        "cpu_seconds": cost["cpu_seconds"],
        "shipped_simulated_periods": data.get("simulated_periods"),
        **result,
    }


def record_chain(path: Path, folder: Path) -> dict[str, Any]:
    """Re-run the ``scripts/tune.py`` command(s) of a shipped set without a trials table (the
    RealAIGym sets' random search then CMA-ES, chained with ``&&``; a nominal set's one study) in
    ``folder`` (the commands' relative ``runs/...`` storages, outputs and bases land there) and
    write what they cost into the set's file: ``simulated_periods`` / ``cpu_seconds`` of them
    all beside ``trials`` (which counts them all) where the last study saved the shipped
    parameters (within :data:`~fuzzygym.tuners.report.PARAMETER_RTOL`), and per study in
    ``making_cost`` (merged with what it holds: a robust attempt's studies), with ``reproduced``
    and ``check`` saying whether it did. No other line of the file changes (its comments, its
    wrapped command). ``ValueError`` for a set whose command is not tune.py's."""
    import shlex
    import subprocess

    import yaml

    text = path.read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    command = " ".join(str(data.get("command") or "").split())
    chain = [part.split() for part in command.split("&&")] if command else []
    if not chain or any(len(argv) < 2 or not argv[1].endswith("tune.py") for argv in chain):
        raise ValueError(f"tuned set {path}: its command {command!r} is not a chain of scripts/tune.py runs")
    summaries = []
    folder.mkdir(parents=True, exist_ok=True)
    for argv in chain:
        args = [sys.executable, str(ROOT / "scripts" / "tune.py"), *shlex.split(" ".join(argv[2:]))]
        done = subprocess.run([*args, "--json", "--no-plots"], cwd=folder, capture_output=True, text=True)
        if done.returncode != 0:
            raise ValueError(f"tuned set {path}: {' '.join(argv)} failed: {done.stderr.strip()[-500:]}")
        summaries.append(json.loads(done.stdout))
    reproduced, apart = same_parameters(summaries[-1]["best"]["params"], data["params"])
    studies = [study_entry(s) for s in summaries]
    block = merge_making_cost(data, studies)[MAKING_COST_KEY]
    block["reproduced"] = reproduced
    block["check"] = (
        f"the re-run saved the shipped parameters, within {apart:.1e} relative"
        if reproduced
        else f"the re-run saved other parameters (up to {apart:.2g} relative): its cost, not the shipped"
        " study's"
    )
    block["measured"] = f"python scripts/tuned_recheck.py --record-cost --only {path.parent.name}/{path.stem}"
    keys = {  # every study of the chain, as trials counts them
        "simulated_periods": sum(e["simulated_periods"] for e in studies),
        "cpu_seconds": round(sum(e["cpu_seconds"] for e in studies), 1),
    }
    record = {**(insert_after(data, "trial_seconds", keys) if reproduced else data), MAKING_COST_KEY: block}
    path.write_text(_with_cost_text(text, keys if reproduced else {}, block), encoding="utf-8")
    if yaml.safe_load(path.read_text(encoding="utf-8")) != record:  # the text edit kept every field
        raise ValueError(f"tuned set {path}: its cost could not be written beside its fields")
    return {"set": f"{path.parent.name}/{path.stem}", "reproduced": reproduced, **keys}


def _with_cost_text(text: str, keys: dict[str, Any], block: dict[str, Any]) -> str:
    """A set file's ``text`` with ``keys`` (``simulated_periods``, ``cpu_seconds``) after its
    ``trial_seconds`` line and ``making_cost`` ``block`` as its last field, each replacing an
    earlier one; every other line as it was (its comments, its hand-wrapped command)."""
    import yaml

    lines = text.splitlines(keepends=True)
    if "making_cost:\n" in lines:  # written last, by this function
        lines = lines[: lines.index("making_cost:\n")]
    if keys:
        lines = [line for line in lines if not line.startswith(tuple(f"{k}:" for k in keys))]
        at = next(i for i, line in enumerate(lines) if line.startswith("trial_seconds:")) + 1
        lines[at:at] = [f"{k}: {v}\n" for k, v in keys.items()]
    return "".join(lines) + yaml.safe_dump({"making_cost": block}, sort_keys=False)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--only", action="append", default=[], metavar="TASK/CONTROLLER", help="repeatable")
    parser.add_argument("--trials", type=int, help="re-run only each study's first N trials")
    parser.add_argument("--rtol", type=float, default=0.0, help="relative tolerance per cell (default: 0)")
    parser.add_argument(
        "--tuned", type=Path, default=None, help="the folder of tuned sets (default: the shipped one)"
    )
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument(
        "--record-cost",
        action="store_true",
        help="for the sets without a trials table (the RealAIGym sets, a nominal set): re-run their"
        " command(s) and write what they cost (simulated periods, CPU-seconds) into the set's file",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    try:
        if args.trials is not None and args.trials < 1:
            raise ValueError(f"--trials {args.trials}: give at least 1")
        if not (math.isfinite(args.rtol) and args.rtol >= 0):
            raise ValueError(f"--rtol {args.rtol}: give a finite number >= 0")
        paths = shipped_sets(args.tuned or SHIPPED_TUNED_DIR, args.only)
    except ValueError as error:
        print(f"tuned_recheck.py: error: {error}", file=sys.stderr)
        return 2
    import optuna
    from rich.console import Console
    from rich.progress import track
    from rich.table import Table

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    results = []
    with tempfile.TemporaryDirectory(prefix="fuzzygym-recheck-") as folder:
        for path in track(paths, description="re-running studies", disable=args.json, transient=True):
            try:
                if args.record_cost:
                    if not path.with_name(f"{path.stem}.trials.csv").is_file():
                        results.append(record_chain(path, Path(folder) / path.parent.name))
                    continue
                results.append(recheck(path, args.trials, args.rtol, Path(folder)))
            except ValueError as error:  # a set that cannot be read, a command that does not parse
                print(f"tuned_recheck.py: error: {error}", file=sys.stderr)
                return 2
    if args.json or args.record_cost:
        print(json.dumps(results, indent=2))
    else:
        table = Table(title=f"Shipped studies re-run (cells compared with rtol {args.rtol:g})")
        columns = ("set", "trials", "cells differing", "worst rel. difference", "seconds", "shipped")
        for column in (*columns, "periods", "CPU s"):
            table.add_column(column, justify="left" if column == "set" else "right")
        for r in results:
            if "skipped" in r:
                table.add_row(r["set"], "-", f"skipped: {r['skipped']}", "", "", "", "", "")
                continue
            table.add_row(
                r["set"],
                str(r["trials"]),
                f"{r['differing']} of {r['cells']}",
                f"{r['worst']:.2g}",
                f"{r['seconds']:.1f} s",
                f"{r['shipped_trial_seconds']} s",
                f"{r['simulated_periods']:,}",
                f"{r['cpu_seconds']:.1f}",
            )
        Console(width=140).print(table)
        print(
            "seconds: the re-run's tune() wall time; shipped: the trial seconds its set records;"
            " periods, CPU s: what the re-run's trials simulated and spent (its trials table compares"
            " the periods of each trial with the shipped ones)"
        )
        for r in results:
            for line in r.get("beyond", []):
                print(f"{r['set']}: {line}")
    return 0 if all(r.get("matches", True) for r in results) else 1
