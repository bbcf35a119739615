"""One evaluation protocol for every controller: the same seeded episodes on the nominal plant
and the same robustness suite, so every row of the leaderboard is measured alike.

``evaluate(controller, task, params, suite)`` runs a controller (the ``paper`` set, the
``tuned`` set or a file) and returns one :class:`~leaderboard.store.ResultRecord` per episode;
``rows(records)`` condenses records into the rows the reports show. Its episodes run as one
batched rollout; :func:`evaluate_episodes` is the same protocol one episode at a time (the
reference the batched one is tested against and timed against, ``scripts/bench.py leaderboard``).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import sys
import time
from collections import defaultdict
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from fuzzygym import controllers
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch, run_batch_traced
from fuzzygym.envs.batch_perturbations import from_chains, suite_chains
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation import realaigym
from fuzzygym.evaluation import realaigym_robustness as rr
from fuzzygym.evaluation.metrics import NOMINAL_SEEDS, headline_metric
from fuzzygym.leaderboard.store import ResultRecord
from fuzzygym.tuned import SHIPPED_TUNED_DIR

# A learned row's label: trained on the nominal plant, or on the robustness suite's worlds.
LEARNED_LABELS = ("trained", "robust")
# A tuned row's label -> its file under tuned/<task>/: the set a task's studies chose
# (``<controller>.yaml``) and, where a task ships one, the set a fast-against-robust trade-off
# study chose (``tradeoff/<controller>.yaml``, beside that study's record: fuzzygym.leaderboard.tradeoff).
TUNED_LABELS = {"tuned": "{controller}.yaml", "tradeoff": "tradeoff/{controller}.yaml"}
# Where tuned parameter sets are looked for, first match wins: the user's own tuning runs,
# then the sets shipped with the repository (produced by scripts/tune.py, see tuned/README.md).
TUNED_ROOTS = (Path("runs/tuned"), SHIPPED_TUNED_DIR)


def tuned_file(controller: str, task: str, label: str = "tuned") -> Path | None:
    """The file of the ``label`` set (:data:`TUNED_LABELS`) of ``controller`` on ``task``."""
    if label not in TUNED_LABELS:
        raise ValueError(f"label = {label!r}: choose from {list(TUNED_LABELS)}")
    for root in TUNED_ROOTS:
        path = root / task / TUNED_LABELS[label].format(controller=controllers.registry.file_stem(controller))
        if path.is_file():
            return path
    return None


def is_learned(controller: str) -> bool:
    return bool(getattr(controllers.get_controller(controller), "learned", False))


def resolve(controller: str, task: str, params: str) -> tuple[str, dict[str, Any], dict[str, Any]]:
    """``(name, values, provenance)`` of a parameter set: ``paper``, ``tuned`` or a file.

    A learned policy has no parameter set but a model: ``trained`` (the model found in
    runs/models/ or models/, see :func:`fuzzygym.baselines.find_model`), ``robust`` (the one
    trained on the robustness suite's worlds) or a model path.
    """
    if is_learned(controller):
        return _resolve_model(controller, task, params)
    if params == "paper":
        return "paper", {}, {}
    if params in TUNED_LABELS:
        path = tuned_file(controller, task, params)
        if path is None:
            raise ValueError(f"no {params} set for {controller} on {task}: run scripts/tune.py first")
    else:
        path = Path(params)
    values = controllers.load_parameter_file(path)
    import yaml

    provenance = yaml.safe_load(path.read_text()) if path.suffix in (".yaml", ".yml") else {}
    name = params if params in TUNED_LABELS else path.name
    return name, values, provenance if isinstance(provenance, dict) else {}


def _resolve_model(controller: str, task: str, params: str) -> tuple[str, dict[str, Any], dict[str, Any]]:
    # Imported here: torch and SB3 load only when a learned row is evaluated.
    from fuzzygym.baselines.policy import find_model, model_files

    if params in LEARNED_LABELS:
        path = find_model(task, controller, robust=params == "robust")
        if path is None:
            how = f"scripts/train_baseline.py --task {task} --algo {controller.removesuffix('-lqr')}" + (
                " --catch" if controller.endswith("-lqr") else ""
            )
            how += " --worlds suite" if params == "robust" else ""
            raise ValueError(f"no {params} {controller} model for {task}: run {how}")
    elif params == "paper" or params in TUNED_LABELS:
        raise ValueError(
            f"{controller} is a learned policy: use params 'trained', 'robust' or a model path,"
            f" not {params!r}"
        )
    else:
        path = Path(params)
    _, _, config = model_files(path)
    name = params if params in LEARNED_LABELS else path.name
    return name, {"model": str(path)}, config


def extra_scores(trace, task: TaskSpec) -> dict[str, float]:
    """The score of each peer board the task declares, and of no other: ``score_v1`` for
    ``realaigym-v1``, ``score_v2`` for ``realaigym-v2`` (each board is scored on its own plant,
    so a task declares only the board of its design)."""

    keys = [f"score_{realaigym.BOARDS[board]}" for board in task.peer_scores if board in realaigym.BOARDS]
    if not keys:
        return {}
    result = realaigym.scores(trace, task.plant_params())
    return {key: result[key] for key in keys}


def robustness_metrics(
    controller: str, spec: TaskSpec, values: Sequence[dict[str, Any]], protocol: Any = None
) -> list[dict[str, float]]:
    """Per parameter set (``values``, as :func:`resolve` gives them: a learned policy's
    ``{"model": path}``), the scores of the RealAIGym robustness board the task is scored on
    (:func:`~fuzzygym.evaluation.realaigym_robustness.board_for`: robustness_v2 on the v2
    board's design, the archived robustness_v1 on the v1 board's) as metrics (the board's
    metric and ``<prefix><category>``: ``realaigym_robustness.as_metrics``), seed 0, all sets'
    episodes batched (``realaigym_robustness.robustness_v2_results``); ``{}`` per set elsewhere.
    ``protocol``: ``None`` for the board's own; a smaller one (for tests) keeps its grids and
    takes the board's categories and success test."""
    board = rr.board_for(spec)
    if board is None:
        return [{} for _ in values]
    results = rr.robustness_v2_results(
        controller, spec, list(values), seed=rr.LEADERBOARD_SEED, protocol=board_protocol(board, protocol)
    )
    return [rr.as_metrics(result, board) for result in results]


def board_protocol(board: rr.RobustnessBoard, protocol: Any = None) -> rr.Protocol:
    """``board``'s protocol, or ``protocol``'s grids with the board's categories and success."""
    if protocol is None:
        return board.protocol
    own = board.protocol
    return dataclasses.replace(
        protocol,
        categories=own.categories,
        epsilon=own.epsilon,
        final_state_only=own.final_state_only,
        name=own.name,
    )


def _add_per_set(
    scored: list[dict[str, float]], episodes: Sequence[tuple[Any, int]], per_set: Sequence[dict[str, float]]
) -> None:
    """Add each set's own metrics (``per_set``) to the metrics of its first nominal episode
    (its first episode where it has no nominal one); set ``k``'s episodes are ``scored[k *
    len(episodes):]``, in ``episodes``' order."""
    if not episodes:
        return
    first = next((i for i, (perturbation, _) in enumerate(episodes) if perturbation is None), 0)
    for k, metrics in enumerate(per_set):
        if metrics:
            scored[k * len(episodes) + first] = scored[k * len(episodes) + first] | metrics


def evaluate(
    controller: str,
    task: str,
    params: str = "paper",
    suite: str = "nominal",
    seeds: Iterable[int] = NOMINAL_SEEDS,
    *,
    robustness_v2_protocol: Any = None,
) -> list[ResultRecord]:
    """Episodes of ``controller`` on ``task``: the nominal seeds, and with ``suite="robust"``
    every perturbation of the robustness suite (the controller keeps its parameters). On a
    task scored on RealAIGym's robustness_v2 (:func:`robustness_metrics`), its scores too.

    All of them are one batched rollout (:func:`fuzzygym.controllers.rollout.run_batch`: the
    nominal copies unperturbed, the suite's copies in their perturbed worlds), each episode the
    one :func:`evaluate_episodes` runs alone, to the bit (test), and scored by
    :func:`fuzzygym.evaluation.metrics.compute_many`. :func:`evaluate_sets` does the same for
    several parameter sets of one controller at once. ``robustness_v2_protocol``: the
    robustness_v2 protocol to run (``None``: the reference's,
    :data:`~fuzzygym.evaluation.realaigym_robustness.V2`; a smaller one for tests)."""
    return evaluate_sets(
        controller, task, [params], suite, seeds, robustness_v2_protocol=robustness_v2_protocol
    )


def evaluate_sets(
    controller: str,
    task: str,
    params: Sequence[str] = ("paper",),
    suite: str = "nominal",
    seeds: Iterable[int] = NOMINAL_SEEDS,
    traces: dict[str, Any] | None = None,
    *,
    robustness_v2_protocol: Any = None,
) -> list[ResultRecord]:
    """:func:`evaluate` of each parameter set in ``params`` (``paper``, ``tuned``, a file, or a
    learned policy's model), all of their episodes one batch; the records of ``params[0]`` first,
    each set's in :func:`evaluate`'s order. ``traces``: a dict to receive, per set, the trace of
    its nominal episode of seed 0 (where ``seeds`` has 0), the episode the leaderboard plots.
    On a task scored on robustness_v2, each set's scores of it (:func:`robustness_metrics`)
    are in the metrics of its first nominal record (its first record without nominal seeds)."""
    _check_suite(suite)
    if isinstance(params, str) or not params:
        raise ValueError(f"params = {params!r}: give a list of parameter set names")
    spec = get_task(task)
    resolved = [resolve(controller, spec.name, label) for label in params]
    sets = [values for _, values, _ in resolved]
    episodes = _episodes(spec, suite, seeds)
    entries = [perturbation for perturbation, _ in episodes] * len(resolved)
    copy_values = [values for values in sets for _ in episodes]
    copy_seeds = [seed for _ in resolved for _, seed in episodes]
    batch_singles, episode_traces, per_set = _rollout(
        controller, spec, sets, entries, copy_values, copy_seeds, robustness_v2_protocol
    )
    scored = _score(episode_traces, spec)
    _add_per_set(scored, episodes, per_set)
    plotted = episodes.index((None, 0)) if (None, 0) in episodes else None
    records = []
    for k, (name, _, provenance) in enumerate(resolved):
        first = k * len(episodes)  # this set's copies: first, first + 1, ...
        values = batch_singles[first].params
        records += _records(controller, spec, name, values, provenance, episodes, scored[first:])
        if traces is not None and plotted is not None:
            traces[params[k]] = episode_traces[first + plotted]
    return records


def _rollout(
    controller: str,
    spec: TaskSpec,
    sets: list[dict[str, Any]],
    entries: list[Any],
    copy_values: list[dict[str, Any]],
    copy_seeds: list[int],
    robustness_v2_protocol: Any,
) -> tuple[list[controllers.Controller], list[Any], list[dict[str, float]]]:
    """``(singles, traces, per_set)`` of :func:`evaluate_sets`: the single controllers and the
    traces of the copies (``entries``, ``copy_values``, ``copy_seeds`` per copy: the sets' suite
    episodes), and each set's robustness board metrics (:func:`robustness_metrics`; ``{}``
    where the task is not scored on it). Where it is, its copies run in the same rollout, after
    the suite's, on its task (:func:`~fuzzygym.evaluation.realaigym_robustness.sweep_task`,
    the task's own but for the model sweep's signs), keeping only how they end
    (:func:`~fuzzygym.controllers.rollout.run_batch_traced`): one loop over the steps instead of
    two, each copy as it runs in either batch alone (test)."""
    board = rr.board_for(spec)
    if board is None or not board.protocol.final_state_only:
        # robustness_v1 tests every state of its episodes: its own rollout keeps their traces
        batch = make_batch(controller, spec, copy_values)
        traces = run_batch(
            batch, copy_seeds, perturbations=None if all(e is None for e in entries) else entries
        )
        return batch.singles, traces, robustness_metrics(controller, spec, sets, robustness_v2_protocol)
    start = time.perf_counter()
    protocol = board_protocol(board, robustness_v2_protocol)
    copies = rr.prepare(controller, spec, sets, seed=rr.LEADERBOARD_SEED, protocol=protocol)
    chains, params, engines = suite_chains(entries)
    swept = copies.swept
    perturbations = from_chains(
        swept,
        chains + copies.chains(),
        params=params + copies.plant_params(),
        engines=engines + [None] * len(copies.episodes),
    )
    batch = make_batch(controller, spec, copy_values + copies.values)
    traces, ends = run_batch_traced(
        batch, copy_seeds + copies.seeds(), task=swept, perturbations=perturbations, traced=len(entries)
    )
    results = copies.results(ends, time.perf_counter() - start)
    return batch.singles, traces, [rr.as_metrics(result, board) for result in results]


def evaluate_episodes(
    controller: str,
    task: str,
    params: str = "paper",
    suite: str = "nominal",
    seeds: Iterable[int] = NOMINAL_SEEDS,
    *,
    robustness_v2_protocol: Any = None,
) -> list[ResultRecord]:
    """The reference :func:`evaluate` is measured against: the protocol as it was defined before
    the batched rollouts, one episode at a time. One controller runs every episode through
    :func:`fuzzygym.controllers.run_episode`: the nominal seeds each in a fresh environment of
    the task, each perturbation of the suite in ``perturbation.make_env(task)`` with seed 0; each
    trace is scored alone by :func:`fuzzygym.evaluation.metrics.compute`. Its records are
    :func:`evaluate`'s (test); ``scripts/bench.py leaderboard`` times the two. A set's
    robustness_v2 scores are the same call's as :func:`evaluate`'s (the protocol is its own
    batched rollouts)."""

    _check_suite(suite)
    spec = get_task(task)
    name, values, provenance = resolve(controller, spec.name, params)
    ctrl = controllers.make(controller, spec, values)
    episodes = _episodes(spec, suite, seeds)
    scored = []
    for perturbation, seed in episodes:
        env = FuzzyGymEnv(spec) if perturbation is None else perturbation.make_env(spec)
        trace = controllers.run_episode(ctrl, env, seed=seed)
        scored.append(metric_functions.compute(trace, spec) | extra_scores(trace, spec))
    _add_per_set(scored, episodes, robustness_metrics(controller, spec, [values], robustness_v2_protocol))
    return _records(controller, spec, name, ctrl.params, provenance, episodes, scored)


def _check_suite(suite: str) -> None:
    if suite not in ("nominal", "robust"):
        raise ValueError(f"suite = {suite!r}; choose 'nominal' or 'robust'")


def _episodes(spec: TaskSpec, suite: str, seeds: Iterable[int]) -> list[tuple[Any, int]]:
    """The protocol's episodes in record order: ``(None, seed)`` per nominal seed, then with
    ``suite="robust"`` ``(perturbation, 0)`` per entry of the robustness suite."""
    episodes: list[tuple[Any, int]] = [(None, int(seed)) for seed in seeds]
    if suite == "robust":
        from fuzzygym.evaluation.robustness import suite as robustness_suite

        episodes += [(perturbation, 0) for perturbation in robustness_suite(spec)]
    return episodes


def _score(traces: Sequence[Any], spec: TaskSpec) -> list[dict[str, float]]:
    """Every metric and peer score of each trace, in trace order (the metrics of all of them
    at once, :func:`fuzzygym.evaluation.metrics.compute_many`)."""
    values = metric_functions.compute_many(traces, spec)
    return [metrics | extra_scores(trace, spec) for trace, metrics in zip(traces, values)]


def _records(
    controller: str,
    spec: TaskSpec,
    name: str,
    values: dict[str, Any],
    provenance: dict[str, Any],
    episodes: Sequence[tuple[Any, int]],
    scored: Sequence[dict[str, float]],
) -> list[ResultRecord]:
    cost = _cost_of(provenance)
    headline = headline_metric(spec)
    return [
        ResultRecord(
            controller=controller,
            task=spec.name,
            metrics={**metrics, **cost},
            params_name=name,
            params=dict(values),
            suite="nominal" if perturbation is None else "robust",
            category="" if perturbation is None else perturbation.category,
            level=None if perturbation is None else perturbation.level,
            seed=seed,
            headline=headline,
        )
        for (perturbation, seed), metrics in zip(episodes, scored)
    ]


def _cost_of(provenance: dict[str, Any]) -> dict[str, float]:
    """What a set or a policy cost to make, from the file that made it, as record metrics: the
    one unit every row shares, ``simulated_periods`` (the control periods simulated: every
    episode of every world, a pruned one up to its stop) and ``cpu_seconds``, with
    ``cost_estimated`` 1.0 where they are estimated; and what the note column says
    (:func:`cost_note`): ``tuning_trials`` / ``tuning_studies`` / ``choice_sets``, or
    ``training_steps``.

    A tuned set: its ``making_cost`` (every study that made it and the choice:
    ``scripts/robust_retune.py``), else the study's own ``simulated_periods`` / ``cpu_seconds``
    (``scripts/tune.py``); a set saved before the tuner counted has neither, and no cost; a
    ``making_cost`` measured on a re-run that did not repeat the set's trials (``reproduced:
    false``) is an estimate. A
    learned policy: its ``config.yaml``'s ``simulated_periods`` / ``cpu_seconds``; one trained
    before they were recorded gets an estimate, ``timesteps x frame_skip`` periods (its
    evaluation episodes left out) and its ``wall_seconds`` for CPU-seconds; one started from such a
    policy (its ``warm_start``, whose cost its own includes) is an estimate too. A value that is
    not a finite number >= 0 raises ``ValueError`` naming the key."""
    cost: dict[str, float] = {}
    making = provenance.get("making_cost")
    if making is not None and not isinstance(making, dict):
        raise ValueError(f"making_cost = {making!r} must be a mapping (simulated_periods, cpu_seconds, ...)")
    source = making or provenance
    learned = "timesteps" in provenance
    for key in ("simulated_periods", "cpu_seconds"):
        if key in source:
            cost[key] = _cost_number(key, source[key])
    if learned:
        cost["training_steps"] = _cost_number("timesteps", provenance["timesteps"])
        if "simulated_periods" not in cost:
            hyper = provenance.get("hyperparams") or {}
            skip = _cost_number("frame_skip", hyper.get("frame_skip", 1) if isinstance(hyper, dict) else 1)
            cost["simulated_periods"] = cost["training_steps"] * skip
            cost["cost_estimated"] = 1.0
        if "cpu_seconds" not in cost and "wall_seconds" in provenance:
            cost["cpu_seconds"] = _cost_number("wall_seconds", provenance["wall_seconds"])
            cost["cost_estimated"] = 1.0
        warm = provenance.get("warm_start")
        if isinstance(warm, dict) and warm.get("estimated"):  # started from a model costed so
            cost["cost_estimated"] = 1.0
        return cost
    if making:
        if making.get("reproduced") is False:  # measured on a re-run that did not repeat the set's study
            cost["cost_estimated"] = 1.0
        studies = making.get("studies") or []
        cost["tuning_studies"] = float(len(studies))
        cost["tuning_trials"] = float(sum(_cost_number("trials", s.get("trials", 0)) for s in studies))
        sets = [c.get("validated_sets", 0) for c in making.get("choices") or []]
        cost["choice_sets"] = float(sum(_cost_number("validated_sets", n) for n in sets))
    elif "trials" in provenance:
        cost["tuning_trials"] = _cost_number("trials", provenance["trials"])
    return cost


def _cost_number(key: str, value: Any) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or value < 0
    ):
        raise ValueError(f"{key} = {value!r} in a set's or a model's cost must be a finite number >= 0")
    return float(value)


def cost_note(metrics: dict[str, Any]) -> str:
    """The note beside a row's cost: ``500 trials``, ``1,000 trials in 2 studies + a choice of 41
    sets``, ``900 k steps``; empty where nothing is known."""
    if "training_steps" in metrics:
        steps = float(metrics["training_steps"])
        return f"{steps / 1000:,.0f} k steps" if steps >= 1000 else f"{steps:.0f} steps"
    if "tuning_trials" not in metrics:
        return ""
    note = f"{float(metrics['tuning_trials']):,.0f} trials"
    studies = int(metrics.get("tuning_studies", 0) or 0)
    if studies > 1:
        note += f" in {studies} studies"
    sets = int(metrics.get("choice_sets", 0) or 0)
    if sets:
        note += f" + a choice of {sets} sets"
    return note


def _mean(values: list[float]) -> float | None:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(finite)) if finite else None


def _newest_episodes(group: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One result per episode (suite, category, level, seed) of a label: the newest. A label
    whose values changed (a re-tuned ``tuned`` set, an edited file) is stored under another
    values hash, so its old episodes stay in the store; they must not be averaged in with the
    new set's. Newest is by the time it was stored, then by row: an episode stored again is
    updated in place and keeps its row id, so a set evaluated before, then another, then the
    first again (a re-tuning undone) has the lower ids and the later time."""
    newest: dict[tuple, tuple[tuple[str, int, int], dict[str, Any]]] = {}
    for position, result in enumerate(group):
        key = (result["suite"], result["category"], json.dumps(result["level"]), result["seed"])
        order = (str(result.get("timestamp") or ""), result.get("id") or 0, position)
        if key not in newest or order > newest[key][0]:
            newest[key] = (order, result)
    kept = {id(result) for _, result in newest.values()}
    return [r for r in group if id(r) in kept]


def rows(results: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """Leaderboard rows (one per controller, parameter set and task) from stored results.

    Each row carries ``code_version``: the code version(s) its episodes were measured with."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for result in results:
        groups[(result["controller"], result["params_name"], result["task"])].append(result)
    table = []
    for (controller, params_name, task), group in sorted(groups.items()):
        group = _newest_episodes(group)
        versions = sorted({str(r["code_version"]) for r in group if r.get("code_version")})
        nominal = [r for r in group if r["suite"] == "nominal"]
        robust = [r for r in group if r["suite"] == "robust"]
        metric = headline_metric(get_task(task))
        by_category: dict[str, list[float]] = defaultdict(list)
        for r in robust:
            by_category[r["category"]].append(float(r["metrics"].get("success", 0.0)))
        categories = {c: float(np.mean(v)) for c, v in sorted(by_category.items())}
        metrics0 = (nominal or group)[0]["metrics"]
        periods = metrics0.get("simulated_periods")
        cpu = metrics0.get("cpu_seconds")
        engine = _engine_comparison(nominal, robust, metric)
        extra = {}
        for key in ("score_v1", "score_v2"):
            value = _mean([r["metrics"].get(key) for r in nominal])
            if value is not None:
                extra[key] = value
        by_board = {}
        for board in rr.BOARDS:
            found = _robustness(group, board)
            if found:
                extra[board.metric] = found.pop(board.metric)
            by_board[board.row_field] = found
        table.append(
            {
                "controller": controller,
                "params": params_name,
                "task": task,
                "headline_metric": metric,
                "headline": _mean([r["metrics"].get(metric) for r in nominal]),
                "success": float(np.mean([r["metrics"].get("success", 0.0) for r in nominal]))
                if nominal
                else 0.0,
                "robustness": float(np.mean(list(categories.values()))) if categories else None,
                "robustness_by_category": categories,
                "periods": None if periods is None else int(periods),
                "cpu_seconds": None if cpu is None else float(cpu),
                "cost_estimated": bool(metrics0.get("cost_estimated")),
                "cost": cost_note(metrics0),
                "extra": extra,
                "robustness_v2_by_category": by_board.pop("robustness_v2_by_category"),
                **{field: found for field, found in by_board.items() if found},
                "engine": engine,
                "code_version": ", ".join(versions),
            }
        )
    return table


def _robustness(group: list[dict[str, Any]], board: rr.RobustnessBoard) -> dict[str, float]:
    """A row's scores of a robustness board from its records (the one record of its set that
    carries them): ``{board.metric: overall, category: score, ...}``, or ``{}``."""
    carrying = [r["metrics"] for r in group if board.metric in r["metrics"]]
    if not carrying:
        return {}
    found = {board.metric: _mean([m[board.metric] for m in carrying])}
    for name in board.categories:
        found[name] = _mean([m.get(board.prefix + name) for m in carrying])
    return {key: value for key, value in found.items() if value is not None}


def _engine_comparison(nominal: list[dict], robust: list[dict], metric: str) -> dict[str, dict[str, Any]]:
    """The headline and success of seed 0 on the analytic plant and on each engine level of the
    robustness suite (those episodes run seed 0 too): how much a controller loses when moved."""
    moved = [r for r in robust if r["category"] == "engine"]
    if not moved:
        return {}
    comparison = {}
    for label, result in [("analytic", next((r for r in nominal if r["seed"] == 0), None))] + [
        (r["level"], r) for r in moved
    ]:
        if result is not None:
            value = result["metrics"].get(metric)
            comparison[str(label)] = {
                "headline": float(value) if value is not None else None,
                "success": float(result["metrics"].get("success", 0.0)),
            }
    return comparison


# run-all's workers (scripts/leaderboard.py): what a worker process runs, here so that a spawned
# process can import it whoever started it.


def evaluate_group(
    group: tuple[str, str, Sequence[str], str],
) -> tuple[Any, list[ResultRecord], float, dict[str, Any]]:
    """``(group, records, seconds, traces)``: the rows of one controller on one task, ``group =
    (controller, task, params, suite)``, by :func:`evaluate_sets`, the seconds it took, and per
    parameter set the trace of nominal seed 0 (the leaderboard's figures plot it)."""
    start = time.perf_counter()
    controller, task, params, suite = group
    traces: dict[str, Any] = {}
    records = evaluate_sets(controller, task, list(params), suite, traces=traces)
    return group, records, time.perf_counter() - start, traces


def evaluate_job_episodes(job: tuple[str, str, str, str]) -> tuple[Any, list[ResultRecord]]:
    """``(job, records)``: one row, ``job = (controller, task, params, suite)``, by the reference
    :func:`evaluate_episodes` (run-all as it ran before the batched rollouts)."""
    controller, task, params, suite = job
    return job, evaluate_episodes(controller, task, params, suite)


def run_all_worker(connection: Any) -> None:
    """A run-all worker: evaluates the groups the parent sends through ``connection`` until it
    sends ``None``; answers ``(True, evaluate_group(group))``, or ``(False, error)`` where the
    evaluation raised (the parent raises it again). Then it ends at once (``os._exit``): it has
    sent everything, and the interpreter's teardown with torch and numba loaded took about a
    second here, which the parent, joining it, waited for."""
    while (group := connection.recv()) is not None:
        try:
            reply: tuple[bool, Any] = (True, evaluate_group(group))
        except Exception as error:
            reply = (False, error)
        connection.send(reply)
    connection.close()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
