"""Robust re-tuning of the shipped fuzzy sets: two robust studies per set, a choice on worlds no
study saw, and the chosen set shipped.

    python scripts/robust_retune.py                          # every set of tuned/robust_plan.yaml
    python scripts/robust_retune.py --only hpend-step/adaptive --jobs 1
    python scripts/robust_retune.py --ship                   # and copy the chosen sets into tuned/

Per set of the plan (``tuned/robust_plan.yaml``; an entry may name the ``params`` to search,
else the controller's default, their ``ranges`` (tune.py's ``--range``), the ``base`` set of
the others, ``world_ends`` (tune.py's ``--world-ends``: the share of worlds at the ends of the
suite's spans, in its studies and its validation alike), ``trials``, and a ``tag`` that names
its studies), the tuner runs two studies (``scripts/tune.py
--robust 48 --worlds suite``: every trial on the nominal plant and 48 worlds of the robustness
suite's kinds, six a category, engine aside, at levels drawn within the suite's spans; TPE with a
constant liar in batches of 25, 500 trials), one with ``--aggregate mean`` and one with ``cvar``
(the mean of the worst quarter of the worlds' costs). Both use the plan's ``failure_cost`` (what
a world whose episode fails the task's success test adds to its cost: a hundred times the paper
set's nominal cost, so that the number of failed worlds decides before speed) and its
``constraint`` (the nominal headline below the paper set's, or where the paper set fails, below
the classical baseline's), so the saved set of each study is the best robust cost among the sets
that beat that headline.

The choice uses neither the studies' worlds nor the leaderboard's suite. Every trial that meets
its study's constraint is first run on the leaderboard's five nominal seeds, where only those
that beat the paper set's nominal headline stay (a study's constraint reads its one nominal
seed; on pendubot-balance's random starts that bound is loose). Of those, each study's ten
cheapest and ten most robust on its own worlds (a cost that also weighs speed can rank the more
robust sets low) are scored on :data:`VALIDATION_WORLDS` worlds of another draw
(:data:`VALIDATION_SEED`), and the higher share of successes per category wins, then the better
headline. (Choosing by the studies' own worlds overfits them: on dr106-step adaptive and
pendubot-balance the studies' best sets were less robust than the paper set on other worlds,
0.70 against 0.72 and 0.48 against 0.63.) The leaderboard then scores the shipped set on its
suite, and :mod:`fuzzygym.leaderboard.pareto` on a third draw, so both checks are on worlds the
choice never saw (an entry with ``world_ends`` is the exception: its studies and its validation
meet the suite's extreme levels, so only the third draw is new to it). A second run of the same
command resumes the studies (nothing new to run) and chooses again, to the same result.
Progress: a bar over the sets; each line of the table as its set is done.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch, run_batch_ends
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation.metrics import NOMINAL_SEEDS, headline_metric
from fuzzygym.leaderboard.pareto import evaluate_sets
from fuzzygym.tuners.objective import counting, draw_suite_scenarios, periods_of, spend
from fuzzygym.tuners.report import (
    MAKING_COST_KEY,
    PERIODS_COLUMN,
    insert_after,
    merge_making_cost,
    same_parameters,
    study_entry,
)
from fuzzygym.tuners.storage import open_storage

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "tuned" / "robust_plan.yaml"
AGGREGATES = ("mean", "cvar")
ROBUST_WORLDS = 48
TRIALS = 500
BATCH = 25
VALIDATION_SEED = 7  # the choice's worlds: neither a study's (seed 0) nor the Pareto check's
VALIDATION_WORLDS = 256
CANDIDATES = 10  # the cheapest and the most robust trials of each study the choice validates


def study_command(entry: dict[str, Any], aggregate: str, storage: str, out: str) -> list[str]:
    """The tune.py arguments of one of a set's two studies."""
    return [
        "scripts/tune.py",
        "--task", entry["task"],
        "--controller", entry["controller"],
        "--robust", str(ROBUST_WORLDS),
        "--worlds", "suite",
        "--aggregate", aggregate,
        *(["--study-name", f"{entry['task']}/{entry['controller']}/{entry['tag']}-{aggregate}"]
          if "tag" in entry else []),
        "--failure-cost", f"{entry['failure_cost']:g}",
        "--constraint", entry["constraint"],
        "--batch", str(BATCH),
        "--trials", str(entry.get("trials", TRIALS)),
        *(["--params", ",".join(entry["params"])] if "params" in entry else []),
        *(arg for text in entry.get("ranges", []) for arg in ("--range", text)),
        *(["--base", entry["base"]] if "base" in entry else []),
        *(["--world-ends", f"{entry['world_ends']:g}"] if entry.get("world_ends") else []),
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


def validate(
    entry: dict[str, Any],
    candidates: dict[str, dict[str, float]],
    nominal: dict[str, dict[str, float]] | None = None,
) -> dict[str, dict[str, float]]:
    """Each candidate's nominal headline and success (:func:`nominal_scores`, or ``nominal``
    where the caller has them) and share of successes per category on the validation worlds, each
    world scored as the leaderboard's Pareto check scores it
    (:func:`fuzzygym.leaderboard.pareto.evaluate_sets`: a world that diverges fails that world
    alone)."""

    task = get_task(entry["task"])
    names = list(candidates)
    worlds = draw_suite_scenarios(task, VALIDATION_WORLDS, VALIDATION_SEED, entry.get("world_ends", 0.0))
    outcomes = evaluate_sets(entry["controller"], task, [candidates[n] for n in names], worlds, seed=0)
    for name, outcome in zip(names, outcomes):
        if outcome.note:  # run again episode by episode (its nominal episode diverged): count those
            spend(_periods_alone(entry["controller"], task, candidates[name], worlds))
    if nominal is None or any(name not in nominal for name in names):
        nominal = nominal_scores(entry, candidates)
    return {name: {**nominal[name], "robustness": o.robustness} for name, o in zip(names, outcomes)}


def _periods_alone(controller: str, task: Any, values: dict[str, float], worlds: list[Any]) -> int:
    """The control periods of one set's episodes on ``worlds`` at seed 0, as
    :func:`fuzzygym.leaderboard.pareto.evaluate_sets` runs them again one set alone (its
    ``_episode_by_episode``): the same episodes, their ends kept."""

    ends = run_batch_ends(
        make_batch(controller, task, [dict(values)] * len(worlds)),
        [0] * len(worlds),
        perturbations=[world.entry(task) for world in worlds],
    )
    return periods_of(ends)


def beats(headline: float, paper_headline: float) -> bool:
    """Whether a nominal headline (lower is better) beats the paper set's: any does where the
    paper set's is not finite (it fails), none that is not finite itself."""
    return not math.isfinite(paper_headline) or (math.isfinite(headline) and headline < paper_headline)


def choose(validation: dict[str, dict[str, float]], paper: dict[str, float] | None = None) -> str:
    """Among the candidates that beat the paper set's nominal headline (all where ``paper`` is
    not given or does not succeed), the higher validation robustness, then the better (lower)
    nominal headline."""

    def headline(value: dict[str, float]) -> float:
        return value["headline"] if math.isfinite(value["headline"]) else math.inf

    eligible = [
        name
        for name, value in validation.items()
        if paper is None or beats(value["headline"], paper["headline"])
    ]
    if not eligible:
        raise RuntimeError("no candidate beats the paper set's nominal headline")
    return min(eligible, key=lambda name: (-validation[name]["robustness"], headline(validation[name])))


def feasible_trials(summary: dict[str, Any], storage: str) -> dict[str, tuple[Any, dict[str, float]]]:
    """A study's finished trials that meet its constraint: name -> (trial, the full parameter
    set: the saved set's fixed values with the trial's searched ones)."""
    import optuna
    import yaml

    saved = yaml.safe_load(Path(summary["saved"]).read_text())["params"]
    study = optuna.load_study(study_name=summary["study"], storage=open_storage(storage))
    done = [
        t
        for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
        if all(v <= 0 for v in t.user_attrs.get("constraints", [0.0]))
    ]
    if not done:
        raise RuntimeError(f"no trial of {summary['study']} meets its constraint")
    return {f"trial {t.number}": (t, {**saved, **t.params}) for t in done}


def shortlist(trials: dict[str, tuple[Any, dict[str, float]]]) -> dict[str, tuple[Any, dict[str, float]]]:
    """Of one study's ``trials``, the :data:`CANDIDATES` cheapest and the :data:`CANDIDATES` most
    robust on the study's worlds, the cheaper first among equals (a cost that also weighs speed
    can rank the more robust sets low)."""
    names = list(trials)
    cost = {name: float(trials[name][0].value) for name in names}
    cheapest = sorted(names, key=cost.__getitem__)[:CANDIDATES]
    most_robust = sorted(names, key=lambda n: (-_study_robustness(trials[n][0]), cost[n]))[:CANDIDATES]
    return {name: trials[name] for name in dict.fromkeys([*cheapest, *most_robust])}


def _study_robustness(trial: Any) -> float:
    """The trial's share of successes per category on its study's worlds (0 where not recorded)."""
    value = trial.user_attrs.get("metrics", {}).get("robustness")
    return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else 0.0


def nominal_scores(entry: dict[str, Any], sets: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    """Each set's nominal ``headline`` as its leaderboard row has it (the mean over the board's
    nominal seeds, NaN where no episode is finite) and ``success`` (the share of those seeds it
    succeeds on), all sets in one batched rollout."""

    task = get_task(entry["task"])
    headline, n = headline_metric(task), len(NOMINAL_SEEDS)
    names = list(sets)
    batch = make_batch(entry["controller"], task, [sets[name] for name in names for _ in NOMINAL_SEEDS])
    traces = run_batch(batch, list(NOMINAL_SEEDS) * len(names))
    spend(periods_of(traces))
    nominal = metric_functions.compute_many(traces, task)
    out = {}
    for k, name in enumerate(names):
        mine = nominal[k * n : (k + 1) * n]
        finite = [m[headline] for m in mine if math.isfinite(m[headline])]
        out[name] = {
            "headline": sum(finite) / len(finite) if finite else math.nan,
            "success": sum(m["success"] for m in mine) / n,
        }
    return out


class NoChoice(RuntimeError):
    """No trial of a set's studies could be chosen; ``summaries`` are its studies' (what they
    cost), ``choice_cost`` what the attempt at a choice simulated."""

    def __init__(self, message: str, summaries: dict[str, Any], choice_cost: dict[str, Any]):
        super().__init__(message)
        self.summaries, self.choice_cost = summaries, choice_cost


def retune(entry: dict[str, Any], storage: str, out: str, jobs: int) -> dict[str, Any]:
    """Both studies of one set, the validation of their shortlists and the choice; what the
    choice cost (``choice_cost``: the control periods its nominal seeds and validation worlds
    simulated, this process's CPU-seconds, the sets it scored). :class:`NoChoice` when no trial
    can be chosen."""
    import time

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        summaries = dict(zip(AGGREGATES, pool.map(lambda a: run_study(entry, a, storage, out), AGGREGATES)))
    start = time.process_time()
    with counting() as spent:
        try:
            result = _choose_from(entry, summaries)
        except RuntimeError as error:
            cost = {"simulated_periods": spent.periods, "cpu_seconds": time.process_time() - start}
            raise NoChoice(str(error), summaries, {**cost, "sets": 0}) from None
    cost = {"simulated_periods": spent.periods, "cpu_seconds": time.process_time() - start}
    return {**result, "choice_cost": {**cost, "sets": len(result["validation"]) + 1}}


def _choose_from(entry: dict[str, Any], summaries: dict[str, Any]) -> dict[str, Any]:
    """:func:`retune`'s choice among its studies' trials (``summaries``: tune.py's)."""
    storage = summaries[AGGREGATES[0]]["storage"]
    feasible = {}
    for a in AGGREGATES:
        try:
            feasible[a] = feasible_trials(summaries[a], storage)
        except RuntimeError:
            continue  # the other study may have some
    if not feasible:
        raise RuntimeError("no trial of either study meets its constraint")
    # Only sets that beat the paper set's headline on the board's seeds can be chosen, so they
    # are sorted out before the shortlist (a study's constraint reads its one nominal seed).
    every = {f"{a} {n}": c[1] for a, trials in feasible.items() for n, c in trials.items()}
    nominal = nominal_scores(entry, {"paper": {}, **every})
    headlines = {name: value["headline"] for name, value in nominal.items()}
    paper_headline = headlines.pop("paper")
    candidates = {}
    for a, trials in feasible.items():
        beating = {name: c for name, c in trials.items() if beats(headlines[f"{a} {name}"], paper_headline)}
        candidates.update({f"{a} {name}": (a, t, params) for name, (t, params) in shortlist(beating).items()})
    if not candidates:
        raise RuntimeError("no trial of either study beats the paper set's nominal headline")
    validation = validate(entry, {"paper": {}, **{name: c[2] for name, c in candidates.items()}}, nominal)
    paper = validation.pop("paper")
    chosen = choose(validation, paper)
    return {
        "entry": entry,
        "summaries": summaries,
        "candidates": candidates,
        "validation": validation,
        "paper": paper,
        "chosen": chosen,
    }


def chosen_label(result: dict[str, Any]) -> str:
    """``"<aggregate>, trial <number>"``: the chosen trial, as ``robust_choice.chosen`` names it."""
    aggregate, trial, _ = result["candidates"][result["chosen"]]
    return f"{aggregate}, trial {trial.number}"


def choice_entry(result: dict[str, Any]) -> dict[str, Any]:
    """The choice's line of the set's ``making_cost`` (:func:`fuzzygym.tuners.report.merge_making_cost`):
    what its nominal seeds and its validation worlds simulated, and this process's CPU-seconds."""
    cost = result["choice_cost"]
    return {
        "chose": f"{result['entry']['task']}/{result['entry']['controller']}: {chosen_label(result)}",
        "validated_sets": int(cost["sets"]),
        "simulated_periods": int(cost["simulated_periods"]),
        "cpu_seconds": round(float(cost["cpu_seconds"]), 1),
    }


def with_cost(record: dict[str, Any], result: dict[str, Any], base: dict[str, Any] | None) -> dict[str, Any]:
    """``record`` with what made its set: the choice's periods and CPU-seconds in its
    ``robust_choice``, and ``making_cost`` holding both studies and the choice (and before them
    ``base``'s, the earlier stage whose choice this entry's studies start from, where it has
    one)."""

    cost = choice_entry(result)
    if "robust_choice" in record:
        record["robust_choice"].update(
            {k: cost[k] for k in ("validated_sets", "simulated_periods", "cpu_seconds")}
        )
    earlier = dict((base or {}).get(MAKING_COST_KEY) or {})
    record = merge_making_cost(
        {**record, MAKING_COST_KEY: earlier} if earlier else record,
        [study_entry(result["summaries"][a]) for a in AGGREGATES],
        [cost],
    )
    return record


def _base_record(entry: dict[str, Any]) -> dict[str, Any] | None:
    """The saved set an entry's studies start from (its ``base``), read; None without one."""
    import yaml

    if "base" not in entry:
        return None
    path = ROOT / entry["base"]
    if not path.is_file():
        raise RuntimeError(f"base {entry['base']!r} of {entry['task']}/{entry['controller']} is not a file")
    return yaml.safe_load(path.read_text())


def ship(result: dict[str, Any]) -> Path:
    """Write the chosen set (and its study's trials table) into tuned/, with its command, the
    choice and what made it (:func:`with_cost`)."""
    import yaml

    entry, chosen = result["entry"], result["chosen"]
    aggregate, trial, params = result["candidates"][chosen]
    summary = result["summaries"][aggregate]
    source = Path(summary["saved"])
    record = yaml.safe_load(source.read_text())
    record.pop("storage", None)
    record["source"] = f"trial {trial.number}"
    record["cost"] = [float(trial.value)]
    record["params"] = {k: float(v) for k, v in params.items()}
    record["command"] = summary["command"]
    record["robust_choice"] = {
        "chosen": chosen_label(result),
        "by": f"scripts/robust_retune.py: of each study's trials that beat the paper headline, the"
        f" {CANDIDATES} cheapest and {CANDIDATES} most robust, on {VALIDATION_WORLDS} worlds of seed"
        f" {VALIDATION_SEED}",
        "validation": {k: float(v) for k, v in result["validation"][chosen].items()},
        "paper_validation": {k: float(v) for k, v in result["paper"].items()},
    }
    record = with_cost(record, result, _base_record(entry))
    target = ROOT / "tuned" / entry["task"] / f"{entry['controller']}.yaml"
    target.write_text(yaml.safe_dump(record, sort_keys=False))
    shutil.copyfile(source.with_suffix(".trials.csv"), target.with_suffix(".trials.csv"))
    return target


def stage_target(entry: dict[str, Any], plan: list[dict[str, Any]]) -> Path:
    """Where an entry's choice is kept in tuned/: the set's file, or, for a first stage (an
    entry without a ``base`` whose set has a later entry starting from one), that base file."""
    if "base" not in entry:
        for other in plan:
            same = (other["task"], other["controller"]) == (entry["task"], entry["controller"])
            if same and other is not entry and "base" in other:
                return ROOT / other["base"]
    return ROOT / "tuned" / entry["task"] / f"{entry['controller']}.yaml"


def _unrecorded(summaries: dict[str, Any]) -> str | None:
    for summary in summaries.values():
        if summary.get("cost_unrecorded_trials"):
            return (
                f"study {summary['study']!r} on {summary['storage']} holds"
                f" {summary['cost_unrecorded_trials']} trials that recorded no cost: give a fresh --storage"
            )
    return None


RECORD_RTOL = 1e-4  # --record-cost: how far a re-run's trial costs may lie from the shipped ones


def reproduces(shipped: Path, rerun: Path, rtol: float = RECORD_RTOL) -> tuple[bool, str]:
    """Whether a re-run's trials table holds the shipped table's trials (its ``periods`` column
    aside, which an older table lacks): the same rows and columns, in every row the same state,
    successes and shares of successes exactly (``metric:success``, ``metric:robustness*``), and
    the values (``value_*``) within ``rtol`` relative; another CPU's last bits move the other
    metrics and the values a little (README, "Reproduced"). With a sentence saying how close."""
    import csv

    tables = []
    for path in (shipped, rerun):
        with path.open(newline="") as handle:
            rows = csv.DictReader(handle)
            tables.append([{k: v for k, v in row.items() if k != PERIODS_COLUMN} for row in rows])
    old, new = tables
    if len(old) != len(new) or (old and list(old[0]) != list(new[0])):
        return False, f"the re-run has {len(new)} rows, the shipped table {len(old)} (or other columns)"
    worst, differing = 0.0, 0
    for line, (a, b) in enumerate(zip(old, new), start=2):
        for column, cell in a.items():
            other = b[column]
            if cell == other:
                continue
            differing += 1
            where = f"line {line}, {column}: shipped {cell!r}, re-run {other!r}"
            if column in ("number", "state", "metric:success") or column.startswith("metric:robustness"):
                return False, where
            if column.startswith("value_"):
                x, y = float(cell or "nan"), float(other or "nan")
                difference = abs(x - y) / max(abs(x), abs(y), 1e-300)
                if not difference <= rtol:
                    return False, where
                worst = max(worst, difference)
    cells = sum(len(row) for row in old)
    return True, (
        f"the re-run repeats the shipped trials: {cells - differing} of {cells} cells to the bit, every"
        f" state and share of successes, the values within {worst:.1e} relative"
    )


class NotReproduced(RuntimeError):
    """A re-run whose trials or choice are not the shipped set's (its cost is still recorded)."""


def _add_periods(shipped: Path, rerun: Path) -> None:
    """The shipped trials table with the re-run's ``periods`` column put in after its values,
    every other cell as it was."""
    import csv

    with rerun.open(newline="") as handle:
        periods = [row[PERIODS_COLUMN] for row in csv.DictReader(handle)]
    with shipped.open(newline="") as handle:
        rows = list(csv.reader(handle))
    if PERIODS_COLUMN in rows[0]:
        k = rows[0].index(PERIODS_COLUMN)
        rows = [row[:k] + row[k + 1 :] for row in rows]
    k = max(i for i, name in enumerate(rows[0]) if name.startswith("value_")) + 1
    rows = [[*row[:k], cell, *row[k:]] for row, cell in zip(rows, [PERIODS_COLUMN, *periods])]
    with shipped.open("w", newline="") as handle:
        csv.writer(handle).writerows(rows)


def record_cost(result: dict[str, Any], plan: list[dict[str, Any]]) -> Path:
    """What made a shipped set, measured by re-running it, written into its file's
    ``making_cost``, nothing else changed. Where the re-run chose the shipped parameters (the
    same trial of the same study) and its trials table holds the shipped trials
    (:func:`reproduces`), the block says ``reproduced: true``, the file gets its saved study's own
    ``simulated_periods`` / ``cpu_seconds`` and the trials table its ``periods`` column; otherwise
    (a chaotic study on another CPU) the re-run's cost is recorded with ``reproduced: false`` and
    what differed, and :class:`NotReproduced` says so. ``RuntimeError`` when a study holds trials
    that recorded no cost."""
    import yaml

    entry = result["entry"]
    aggregate, _trial, params = result["candidates"][result["chosen"]]
    summary = result["summaries"][aggregate]
    problem = _unrecorded(result["summaries"])
    if problem:
        raise RuntimeError(problem)
    target = stage_target(entry, plan)
    record = yaml.safe_load(target.read_text())
    label = chosen_label(result)
    shipped = record.get("robust_choice", {}).get("chosen") or record.get("note", "")
    same, apart = same_parameters(params, record["params"])
    checks = []
    if not same or label not in shipped:
        which = "the shipped" if same else "other"
        checks.append(f"the re-run chose {label} ({which} parameters), the file says {shipped!r}")
    elif apart:
        checks.append(f"the re-run chose {label}, its parameters within {apart:.1e} relative of the shipped")
    table = target.with_suffix(".trials.csv")
    rerun = Path(summary["saved"]).with_suffix(".trials.csv")
    if table.is_file():
        matches, detail = reproduces(table, rerun)
        checks.append(detail if matches else f"the re-run's trials differ from the shipped ones ({detail})")
        same = same and matches
    reproduced = same and label in shipped
    if reproduced and table.is_file():
        _add_periods(table, rerun)
    if reproduced and record.get("study") == summary["study"]:  # the saved study's, as tune.py writes them
        keys = {
            "simulated_periods": summary["simulated_periods"],
            "cpu_seconds": round(summary["cpu_seconds"], 1),
        }
        record = insert_after(record, "trial_seconds", keys)
    base = _base_record(entry)
    record = with_cost(record, result, base)
    block = record[MAKING_COST_KEY]
    earlier = (base or {}).get(MAKING_COST_KEY) or {}
    block["reproduced"] = bool(reproduced and earlier.get("reproduced", True))
    block["check"] = "; ".join([*([earlier["check"]] if "check" in earlier else []), *checks])
    block["measured"] = measured_by()
    target.write_text(yaml.safe_dump(record, sort_keys=False))
    if not reproduced:
        where = target.relative_to(ROOT)
        raise NotReproduced(f"{where}: {'; '.join(checks)} (its cost recorded, as not reproduced)")
    return target


def measured_by() -> str:
    """How a recorded cost was measured: this command line and the commit it ran on."""
    commit = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=False
    ).stdout.strip()
    command = " ".join(_quoted(arg) for arg in ["python", "scripts/robust_retune.py", *sys.argv[1:]])
    return f"{command} (on {commit or 'an unknown commit'}; CPU-seconds: each process's own)"


def record_attempt(entry: dict[str, Any], failure: NoChoice) -> Path:
    """A set whose studies found nothing to choose (the shipped set stays): their cost and the
    attempt's choice's, added to the shipped file's ``making_cost`` (they were spent on it)."""
    import yaml

    problem = _unrecorded(failure.summaries)
    if problem:
        raise RuntimeError(problem)
    target = ROOT / "tuned" / entry["task"] / f"{entry['controller']}.yaml"
    record = yaml.safe_load(target.read_text())
    result = f"robust attempt, not shipped: {failure}"
    studies = [study_entry(failure.summaries[a], result=result) for a in AGGREGATES]
    cost = failure.choice_cost
    choice = {
        "chose": f"{entry['task']}/{entry['controller']}: nothing ({failure})",
        "validated_sets": 0,
        "simulated_periods": int(cost["simulated_periods"]),
        "cpu_seconds": round(float(cost["cpu_seconds"]), 1),
    }
    record = merge_making_cost(record, studies, [choice])
    record[MAKING_COST_KEY]["measured"] = measured_by()
    target.write_text(yaml.safe_dump(record, sort_keys=False))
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
    parser.add_argument(
        "--record-cost",
        action="store_true",
        help="re-run on a fresh --storage, check that each choice is the shipped set, and write only"
        " what made it (making_cost: periods, CPU-seconds) into tuned/",
    )
    args = parser.parse_args(argv)
    import yaml

    plan = yaml.safe_load(Path(args.plan).read_text())
    known = {f"{e['task']}/{e['controller']}" for e in plan}
    for name in args.only:
        if name not in known:
            parser.error(f"--only {name!r} is not in {args.plan}; choose from {sorted(known)}")
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs} must be at least 1")
    if args.ship and args.record_cost:
        parser.error(
            "--ship and --record-cost: give one (--record-cost checks the shipped sets, --ship replaces them)"
        )
    chosen = [e for e in plan if not args.only or f"{e['task']}/{e['controller']}" in args.only]
    head = f"{'paper: val. rob / headline':>27s} {'chosen: val. rob / headline':>28s}"
    print(f"{'task':18s} {'controller':15s} {head}  chosen")
    from tqdm import tqdm

    status = 0
    for entry in tqdm(chosen, desc="sets", unit="set"):
        try:
            result = retune(entry, args.storage, args.out, args.jobs)
        except NoChoice as error:  # no trial beat the paper set: the shipped set stays
            tqdm.write(f"{entry['task']:18s} {entry['controller']:15s} {error}; tuned/ unchanged")
            if args.record_cost:
                tqdm.write(
                    f"  its attempt's cost recorded in {record_attempt(entry, error).relative_to(ROOT)}"
                )
            continue
        paper, best = result["paper"], result["validation"][result["chosen"]]
        tqdm.write(
            f"{entry['task']:18s} {entry['controller']:15s}"
            f" {paper['robustness']:>14.3f} / {paper['headline']:<10.4g}"
            f" {best['robustness']:>15.3f} / {best['headline']:<10.4g}  {result['chosen']}"
        )
        if args.ship:
            tqdm.write(f"  shipped {ship(result).relative_to(ROOT)}")
        if args.record_cost:
            try:
                path = record_cost(result, plan)
            except NotReproduced as error:
                tqdm.write(f"  {error}")
                status = 1
                continue
            except RuntimeError as error:
                print(f"robust_retune.py: error: {error}", file=sys.stderr)
                return 1
            tqdm.write(f"  cost recorded in {path.relative_to(ROOT)}")
    return status
