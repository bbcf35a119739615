"""Fast against robust on RealAIGym's Pendubot: the v2 score against robustness_v2.

No published entry is best at both (History SAC leads v2, AR-EAPO robustness_v2). This module
puts every entry that is on both published boards, the board's own rows and a multi-objective
study's front on that plane (:func:`points`, drawn by
:func:`fuzzygym.leaderboard.plots.tradeoff_plot`), chooses a study's set on robustness_v2 draws
of a seed the study did not see (:func:`validate`, :func:`choose`) and measures what each
option of the controller adds by switching it off (:func:`ablation`).

The plane is that of the task scored on both boards (:func:`default_task`: the one that
declares the v2 board, design C.1). The shipped studies, their front, its validation, the
choice and its ablation are in ``tuned/<task>/tradeoff/record.yaml`` (:func:`record_path`;
written by ``scripts/realaigym_tradeoff.py``, the commands that made it in the file), the chosen
set beside it as ``tradeoff/<controller>.yaml`` (the board's ``tradeoff`` row).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from fuzzygym.controllers import get_controller
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.tasks import TASKS, TaskSpec, get_task
from fuzzygym.evaluation import realaigym, realaigym_robustness
from fuzzygym.tuners.config import SETTINGS_KEY
from fuzzygym.tuners.report import study_cost

TUNED_DIR = Path(__file__).resolve().parent.parent / "tuned"
# The seed of robustness_v2's random draws (velocity noise, torque noise, perturbations) a
# choice is validated on; the board uses seed 0, a study its own seed.
VALIDATION_SEED = 1
PROTOCOL = realaigym_robustness.V2  # the board's (a test runs a smaller one)


def default_task() -> str:
    """The task scored on both the v2 board and robustness_v2 (it declares the v2 board)."""
    return next(name for name, spec in TASKS.items() if realaigym_robustness.applies(spec))


def record_path(task: str | None = None) -> Path:
    """Where a task's shipped trade-off record is: ``tuned/<task>/tradeoff/record.yaml``."""
    return TUNED_DIR / (task or default_task()) / "tradeoff" / "record.yaml"


@dataclass(frozen=True)
class TradeoffPoint:
    """One controller on the plane: ``v2`` and ``robustness`` (robustness_v2, seed 0) scores;
    ``kind`` is ``"published"``, ``"ours"`` (a row of the board) or ``"front"`` (a study's
    non-dominated set); ``validation`` its robustness_v2 on :data:`VALIDATION_SEED`, if run."""

    label: str
    kind: str
    v2: float
    robustness: float
    validation: float | None = None


def published_points() -> list[TradeoffPoint]:
    """Every controller on both published boards (v2 and robustness_v2), matched by name."""
    v2 = realaigym.PUBLISHED_BOARDS["v2"].scores()
    robust = realaigym.PUBLISHED_BOARDS["robustness_v2"].scores()
    return [TradeoffPoint(name, "published", v2[name], robust[name]) for name in v2 if name in robust]


def row_points(rows: Sequence[Mapping[str, Any]], task: str | None = None) -> list[TradeoffPoint]:
    """The board's rows of ``task`` (:func:`default_task`) that carry both scores, labelled as
    the board labels them."""
    from fuzzygym.leaderboard.plots import row_label

    task = task or default_task()
    out = []
    for row in rows:
        extra = row.get("extra") or {}
        v2, robust = extra.get("score_v2"), extra.get(realaigym_robustness.METRIC)
        if row["task"] == task and v2 is not None and robust is not None:
            out.append(TradeoffPoint(row_label(row), "ours", float(v2), float(robust)))
    return out


def non_dominated(points: Sequence[TradeoffPoint]) -> list[TradeoffPoint]:
    """The points no other point beats on both scores (ties kept), in order of ``v2``."""
    kept = [
        p
        for p in points
        if not any(
            (q.v2 >= p.v2 and q.robustness >= p.robustness) and (q.v2 > p.v2 or q.robustness > p.robustness)
            for q in points
        )
    ]
    return sorted(kept, key=lambda p: p.v2)


def load(path: str | Path | None = None) -> dict[str, Any] | None:
    """A trade-off record (default: the shipped one, :func:`record_path`), or ``None`` where
    there is none."""
    path = record_path() if path is None else Path(path)
    if not path.is_file():
        return None
    data = yaml.safe_load(path.read_text())
    if not isinstance(data, dict) or "front" not in data:
        raise ValueError(f"{path}: not a trade-off record (no 'front')")
    return data


def front_points(record: Mapping[str, Any] | None) -> list[TradeoffPoint]:
    """A trade-off record's front as points (``kind="front"``)."""
    if not record:
        return []
    return [
        TradeoffPoint(
            f"trial {p['trial']}", "front", float(p["v2"]), float(p["robustness_v2"]), p.get("validation")
        )
        for p in record["front"]
    ]


def points(rows: Sequence[Mapping[str, Any]], record: Mapping[str, Any] | None = None) -> list[TradeoffPoint]:
    """Everything the figure shows: the published entries, the board's rows, the front."""
    return [*published_points(), *row_points(rows), *front_points(record)]


def validate(
    controller: str,
    sets: Sequence[Mapping[str, Any]],
    seed: int = VALIDATION_SEED,
    task: str | TaskSpec | None = None,
    cost: dict[str, Any] | None = None,
) -> list[float]:
    """robustness_v2 of each set on ``seed``'s draws (all sets' episodes in one batch); what
    they simulated is added to ``cost`` (``simulated_periods``, ``cpu_seconds``) where given."""
    import time

    start = time.process_time()
    results = realaigym_robustness.robustness_v2_results(
        controller, _spec(task), list(sets), seed=seed, protocol=PROTOCOL
    )
    if cost is not None:
        cost["simulated_periods"] = cost.get("simulated_periods", 0) + sum(r.periods for r in results)
        cost["cpu_seconds"] = cost.get("cpu_seconds", 0.0) + time.process_time() - start
    return [r.score for r in results]


def choose(front: Sequence[Mapping[str, Any]], min_v2: float) -> Mapping[str, Any]:
    """Of a front's entries (``v2``, ``validation``), the most robust on the validation draws
    among those with ``v2 >= min_v2`` (ties: the faster); ``ValueError`` when none has."""
    fast = [p for p in front if p["v2"] >= min_v2]
    if not fast:
        best = max(p["v2"] for p in front) if front else None
        raise ValueError(f"no front set has v2 >= {min_v2} (the best has {best})")
    return max(fast, key=lambda p: (p["validation"], p["v2"]))


def _spec(task: str | TaskSpec | None) -> TaskSpec:
    if isinstance(task, TaskSpec):
        return task
    return get_task(task or default_task())


def v2_scores(
    controller: str, sets: Sequence[Mapping[str, Any]], task: str | TaskSpec | None = None
) -> list[float]:
    """The v2 board's score of each set, from the board's nominal episode (seed 0)."""

    spec = _spec(task)
    traces = list(run_batch(make_batch(controller, spec, list(sets)), [0] * len(sets), task=spec))
    return [r["score_v2"] for r in realaigym.scores_many(traces, spec.plant_params())]


def ablation(controller: str, params: Mapping[str, Any], task: str | None = None) -> list[dict[str, Any]]:
    """The set as it is, then with each of the controller's ``options`` that it uses switched
    off (the option's parameters back at their defaults, the seed's behaviour): v2,
    robustness_v2 (seed 0) and on the validation seed, per variant."""

    cls = get_controller(controller)
    defaults = {p.name: p.default for p in cls.parameter_space(_spec(task))}
    variants = {"as shipped": dict(params)}
    for option, names in getattr(cls, "options", {}).items():
        off = {name: defaults[name] for name in names}
        if any(params.get(name, value) != value for name, value in off.items()):  # on in the set
            variants[f"without {option}"] = {**params, **off}
    sets = list(variants.values())
    v2 = v2_scores(controller, sets, task)
    robust = validate(controller, sets, seed=0, task=task)
    valid = validate(controller, sets, task=task)
    return [
        {"variant": name, "v2": a, "robustness_v2": b, "validation": c}
        for name, a, b, c in zip(variants, v2, robust, valid, strict=True)
    ]


def study_points(storage: str, names: Sequence[str]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """``(sets, studies)`` of multi-objective ``v2,robustness_v2`` studies in ``storage``: every
    complete trial as ``{study, trial, v2, study_robustness_v2, study_seed, params}`` (its
    robustness_v2 on the study's own seed's draws; ``params`` its whole set: the study's base with
    the trial's values), and per study its trials and what it simulated."""
    import optuna

    sets, studies = [], []
    for name in names:
        study = optuna.load_study(study_name=name, storage=storage)
        settings = study.user_attrs.get(SETTINGS_KEY) or {}
        objectives = settings.get("objectives")
        if objectives != ["v2", "robustness_v2"]:
            raise ValueError(
                f"study {name!r} has objectives {objectives!r}: a trade-off needs v2,robustness_v2"
            )
        trials = study.get_trials(deepcopy=False)
        cost = study_cost(trials)
        studies.append(
            {
                "study": name,
                "trials": len(trials),
                "simulated_periods": int(cost["simulated_periods"]),
                "cpu_seconds": round(float(cost["cpu_seconds"]), 1),
            }
        )
        for t in trials:
            if t.state == optuna.trial.TrialState.COMPLETE:
                params = {**settings.get("base", {}), **t.params}
                sets.append(
                    {
                        "study": name,
                        "trial": t.number,
                        "v2": 1.0 - t.values[0],
                        "study_robustness_v2": 1.0 - t.values[1],
                        "study_seed": settings.get("seed"),
                        "params": params,
                    }
                )
    return sets, studies


def build_record(
    storage: str, names: Sequence[str], min_v2: float, controller: str = "pendubot-fuzzy"
) -> dict[str, Any]:
    """The trade-off record: the studies' joint front (on the studies' own draws), each front
    set's robustness_v2 on the board's draws (seed 0) and on the validation seed's, the choice
    (:func:`choose`, on the validation seed) and its ablation (:func:`ablation`)."""
    sets, studies = study_points(storage, names)
    if not sets:
        raise ValueError(f"the studies {list(names)} have no complete trial")
    points = [
        TradeoffPoint(f"{s['study']}#{s['trial']}", "front", s["v2"], s["study_robustness_v2"]) for s in sets
    ]
    kept = set(non_dominated(points))
    front = sorted((s for s, p in zip(sets, points, strict=True) if p in kept), key=lambda s: s["v2"])
    candidates = [s["params"] for s in front]
    choice_cost: dict[str, Any] = {}
    board = validate(controller, candidates, seed=0)  # the board's draws: reported, not chosen on
    valid = validate(controller, candidates, cost=choice_cost)
    for entry, on_board, on_validation in zip(front, board, valid, strict=True):
        entry["robustness_v2"], entry["validation"] = on_board, on_validation
    chosen = choose(front, min_v2)
    search = {
        "simulated_periods": sum(s["simulated_periods"] for s in studies),
        "cpu_seconds": round(sum(s["cpu_seconds"] for s in studies), 1),
    }
    choice = {
        "simulated_periods": int(choice_cost["simulated_periods"]),
        "cpu_seconds": round(float(choice_cost["cpu_seconds"]), 1),
    }
    making_cost = {
        "simulated_periods": search["simulated_periods"] + choice["simulated_periods"],
        "cpu_seconds": round(search["cpu_seconds"] + choice["cpu_seconds"], 1),
        "search": search,
        "choice": choice,
        "studies": studies,
        "measured": "the studies' own trials as they ran (their recorded periods and CPU-seconds)",
    }
    return {
        "task": default_task(),
        "controller": controller,
        "objectives": ["v2", "robustness_v2"],
        "validation_seed": VALIDATION_SEED,
        "min_v2": min_v2,
        "making_cost": making_cost,
        "front": front,
        "chosen": {k: chosen[k] for k in ("study", "trial", "v2", "robustness_v2", "validation")},
        "params": chosen["params"],
        "ablation": ablation(controller, chosen["params"]),
    }


def write(record: Mapping[str, Any], path: str | Path | None = None) -> tuple[Path, Path]:
    """Write ``record`` (default :func:`record_path`) and, beside it, its chosen set as
    ``<controller>.yaml`` (what ``controllers.make`` and the board's ``tradeoff`` row load);
    ``(record file, set file)``."""
    out = record_path(record["task"]) if path is None else Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(dict(record), sort_keys=False, width=100))
    chosen = record["chosen"]
    chosen_set = {
        "task": record["task"],
        "controller": record["controller"],
        "source": f"{chosen['study']} trial {chosen['trial']}, chosen in {out.name}",
        **{key: chosen[key] for key in ("v2", "robustness_v2", "validation")},
        "params": record["params"],
        "making_cost": record["making_cost"],
        "commands": record.get("commands", []),
    }
    target = out.parent / f"{record['controller']}.yaml"
    target.write_text(yaml.safe_dump(chosen_set, sort_keys=False))
    return out, target
