"""Robust re-tuning of the shipped fuzzy sets: two robust studies per set, a choice on worlds no
study saw, and the chosen set shipped.

    python scripts/robust_retune.py                          # every set of tuned/robust_plan.yaml
    python scripts/robust_retune.py --only hpend-step/adaptive --jobs 1
    python scripts/robust_retune.py --ship                   # and copy the chosen sets into tuned/

Per set of the plan (``tuned/robust_plan.yaml``; an entry may name the ``params`` to search,
else the controller's default, and ``trials``), the tuner runs two studies (``scripts/tune.py
--robust 48 --worlds suite``: every trial on the nominal plant and 48 worlds of the robustness
suite's kinds, six a category, engine aside, at levels drawn within the suite's spans; TPE with a
constant liar in batches of 25, 500 trials), one with ``--aggregate mean`` and one with ``cvar``
(the mean of the worst quarter of the worlds' costs). Both use the plan's ``failure_cost`` (what
a world whose episode fails the task's success test adds to its cost: a hundred times the paper
set's nominal cost, so that the number of failed worlds decides before speed) and its
``constraint`` (the nominal headline below the paper set's, or where the paper set fails, below
the classical baseline's), so the saved set of each study is the best robust cost among the sets
that beat that headline.

The choice between the two uses neither the study's worlds nor the leaderboard's suite: 64
worlds of another draw (:data:`VALIDATION_SEED`), the higher share of successes per category,
then the better nominal headline. The leaderboard then scores the shipped set on its suite, and
:mod:`fuzzygym.leaderboard.pareto` on a third draw, so both checks are on worlds the choice
never saw. A second run of the same command resumes the studies (nothing new to run) and
chooses again, to the same result. Progress: a bar over the sets; each line of the table as its
set is done.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parent.parent
PLAN = ROOT / "tuned" / "robust_plan.yaml"
AGGREGATES = ("mean", "cvar")
ROBUST_WORLDS = 48
TRIALS = 500
BATCH = 25
VALIDATION_SEED = 7  # the choice's worlds: neither a study's (seed 0) nor the Pareto check's
VALIDATION_WORLDS = 64


def study_command(entry: dict[str, Any], aggregate: str, storage: str, out: str) -> list[str]:
    """The tune.py arguments of one of a set's two studies."""
    return [
        "scripts/tune.py",
        "--task", entry["task"],
        "--controller", entry["controller"],
        "--robust", str(ROBUST_WORLDS),
        "--worlds", "suite",
        "--aggregate", aggregate,
        "--failure-cost", f"{entry['failure_cost']:g}",
        "--constraint", entry["constraint"],
        "--batch", str(BATCH),
        "--trials", str(entry.get("trials", TRIALS)),
        *(["--params", ",".join(entry["params"])] if "params" in entry else []),
        "--storage", storage,
        "--out", f"{out}-{aggregate}",
        "--no-plots",
    ]  # fmt: skip


def run_study(entry: dict[str, Any], aggregate: str, storage: str, out: str) -> dict[str, Any]:
    """Run (or resume) one study; its summary (tune.py --json)."""
    argv = study_command(entry, aggregate, storage, out)
    result = subprocess.run(
        [sys.executable, *argv, "--json"], cwd=ROOT, capture_output=True, text=True, check=False
    )
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed: {result.stderr.strip()[-2000:]}")
    summary = json.loads(result.stdout)
    summary["command"] = "python " + " ".join(_quoted(arg) for arg in argv)
    return summary


def _quoted(arg: str) -> str:
    return f"'{arg}'" if any(c in arg for c in " <>*") else arg


def validate(entry: dict[str, Any], candidates: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    """Each candidate's nominal headline and share of successes per category on the validation
    worlds, every world its own episode (one that diverges fails that world alone)."""
    from fuzzygym.controllers.batch import make_batch
    from fuzzygym.controllers.rollout import run_batch
    from fuzzygym.envs.tasks import get_task
    from fuzzygym.leaderboard import metrics as metric_functions
    from fuzzygym.leaderboard.protocol import headline_metric
    from fuzzygym.leaderboard.robustness import drawn_suite
    from fuzzygym.tuners.objective import robustness_share

    task = get_task(entry["task"])
    worlds = drawn_suite(task, VALIDATION_WORLDS, VALIDATION_SEED)
    headline = headline_metric(task)
    names = list(candidates)
    per_set = [None, *worlds]  # the nominal world first
    batch = make_batch(entry["controller"], task, [candidates[n] for n in names for _ in per_set])
    traces = run_batch(batch, [0] * len(batch.singles), perturbations=per_set * len(names))
    values = metric_functions.compute_many(traces, task)
    out = {}
    for k, name in enumerate(names):
        mine = values[k * len(per_set) : (k + 1) * len(per_set)]
        successes = [
            0.0 if trace.diverged else m["success"] for trace, m in zip(traces[k * len(per_set) :], mine)
        ]
        share = robustness_share(worlds, successes[1:])
        out[name] = {"headline": float(mine[0][headline]), "robustness": share["robustness"]}
    return out


def choose(validation: dict[str, dict[str, float]]) -> str:
    """The higher validation robustness, then the better (lower) nominal headline."""

    def key(name: str) -> tuple[float, float]:
        value = validation[name]
        headline = value["headline"] if math.isfinite(value["headline"]) else math.inf
        return (-value["robustness"], headline)

    return min(validation, key=key)


def retune(entry: dict[str, Any], storage: str, out: str, jobs: int) -> dict[str, Any]:
    """Both studies of one set, the validation and the choice."""
    import yaml

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        summaries = dict(zip(AGGREGATES, pool.map(lambda a: run_study(entry, a, storage, out), AGGREGATES)))
    files = {a: Path(summaries[a]["saved"]) for a in AGGREGATES}
    candidates = {a: yaml.safe_load(files[a].read_text())["params"] for a in AGGREGATES}
    validation = validate(entry, candidates)
    chosen = choose(validation)
    return {
        "entry": entry,
        "summaries": summaries,
        "files": files,
        "validation": validation,
        "chosen": chosen,
    }


def ship(result: dict[str, Any]) -> Path:
    """Copy the chosen set (and its trials table) into tuned/, with its command and the choice."""
    import yaml

    entry, chosen = result["entry"], result["chosen"]
    source = result["files"][chosen]
    record = yaml.safe_load(source.read_text())
    record.pop("storage", None)
    record["command"] = result["summaries"][chosen]["command"]
    record["robust_choice"] = {
        "chosen": chosen,
        "by": f"scripts/robust_retune.py: {VALIDATION_WORLDS} worlds of seed {VALIDATION_SEED}",
        "validation": {a: {k: float(v) for k, v in result["validation"][a].items()} for a in AGGREGATES},
    }
    target = ROOT / "tuned" / entry["task"] / f"{entry['controller']}.yaml"
    target.write_text(yaml.safe_dump(record, sort_keys=False))
    shutil.copyfile(source.with_suffix(".trials.csv"), target.with_suffix(".trials.csv"))
    return target


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--plan", default=str(PLAN), help="the sets and their settings (default: %(default)s)"
    )
    parser.add_argument("--only", action="append", default=[], metavar="TASK/CONTROLLER", help="repeatable")
    parser.add_argument("--storage", default="runs/robust.db", help="the studies' storage")
    parser.add_argument(
        "--out", default="runs/robust", help="the studies' outputs go to OUT-mean/, OUT-cvar/"
    )
    parser.add_argument("--jobs", type=int, default=2, help="studies run at once (default: %(default)s)")
    parser.add_argument("--ship", action="store_true", help="copy the chosen sets into tuned/")
    args = parser.parse_args(argv)
    import yaml

    plan = yaml.safe_load(Path(args.plan).read_text())
    known = {f"{e['task']}/{e['controller']}" for e in plan}
    for name in args.only:
        if name not in known:
            parser.error(f"--only {name!r} is not in {args.plan}; choose from {sorted(known)}")
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs} must be at least 1")
    chosen = [e for e in plan if not args.only or f"{e['task']}/{e['controller']}" in args.only]
    columns = "".join(f" {a + ': val. rob / headline':>27s}" for a in AGGREGATES)
    print(f"{'task':18s} {'controller':15s}{columns}  chosen  study seconds")
    from tqdm import tqdm

    for entry in tqdm(chosen, desc="sets", unit="set"):
        result = retune(entry, args.storage, args.out, args.jobs)
        v = result["validation"]
        seconds = "+".join(f"{result['summaries'][a]['trial_seconds_total']:.0f}" for a in AGGREGATES)
        tqdm.write(
            f"{entry['task']:18s} {entry['controller']:15s}"
            + "".join(f" {v[a]['robustness']:>14.3f} / {v[a]['headline']:<10.4g}" for a in AGGREGATES)
            + f"  {result['chosen']:6s}  {seconds}"
        )
        if args.ship:
            tqdm.write(f"  shipped {ship(result).relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
