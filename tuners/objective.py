"""What a trial costs: metrics of closed-loop episodes, on the nominal plant or a robust set.

The cost is built from the metrics of :mod:`fuzzygym.evaluation.metrics`: one metric (``itae``), a
weighted sum (``itae+0.01*effort``), or ``swingup`` — the swing-up time when the episode ends
caught and held, otherwise the horizon plus how close it came (so failing costs more than any
success, and nearly catching less than never getting close). Each task names its default.

On a task scored on a RealAIGym board (its ``peer_scores``), ``v1`` (board ``realaigym-v1``,
task ``realaigym-pendubot-a0``) or ``v2`` (``realaigym-v2``, ``realaigym-pendubot``) is that
board's score as a cost: ``1 - score`` (:func:`fuzzygym.evaluation.realaigym.scores`
of the episode on the episode's own plant parameters; a failed swing-up scores 0 and so costs 1,
and an episode that ends before the horizon fails, as the reference's ``T[-1] < 0.99 t_final``
test fails it). The scores are computed for a whole batch at once
(:func:`~fuzzygym.evaluation.realaigym.scores_many`) and recorded with the trial's metrics as
``score_v1`` / ``score_v2``. A board score is known only at the end of an episode (it is no
sum that only grows), so a study on one is not pruned on partial costs; an episode that
diverges (the arm spun past the task's velocity bound) is a failed trial, as on every cost.

``robustness_v2`` (on a task that declares the v2 board) is RealAIGym's robustness board as a
cost: ``1 - score`` of the parameter set over that board's own 722 perturbed episodes
(:func:`fuzzygym.evaluation.realaigym_robustness.robustness_v2_scores`, at the study's seed),
not of the trial's episode; it is recorded as ``score_robustness_v2``. A few sets share one
batched run of the protocol (:data:`SETS_PER_ROBUSTNESS_RUN`: each set's traces take about 250
MB), and a term may be weighted beside the others (``v2+robustness_v2``).

What a trial simulates is counted in control periods (:class:`Spent`): every episode of every
world, an episode that ends early (it left its region) up to its end, a pruned or stopped one up
to where it stopped, and robustness_v2's episodes. :func:`evaluate` and :func:`evaluate_many`
add them to every :func:`counting` block open in the process; :meth:`Objective.evaluate_sets`
also gives them per parameter set, and a trial records them (user attributes ``periods`` and
``cpu_seconds``, see :meth:`Objective.record_cost`).
"""

from __future__ import annotations

import contextlib
import math
import re
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
import optuna

from fuzzygym import controllers
from fuzzygym.controllers.base import Parameter
from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.checks import integer
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.perturbations import InputDelay, ObservationNoise
from fuzzygym.envs.tasks import TaskSpec
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation import realaigym, realaigym_robustness
from fuzzygym.evaluation import robustness as suite_module
from fuzzygym.tuners.space import suggest

# Per-episode board scores as objectives: objective name -> (the board a task declares in its
# peer_scores, the key of leaderboard.realaigym.scores and of the trial's recorded metrics it
# reads); the cost is 1 - score.
BOARD_SCORES: dict[str, tuple[str, str]] = {
    "v1": ("realaigym-v1", "score_v1"),
    "v2": ("realaigym-v2", "score_v2"),
}
# Per-parameter-set board scores: RealAIGym's robustness board scores a set over its own suite of
# perturbed episodes, not the trial's episode. Objective name -> (the board a task declares, the
# recorded metric); the cost is 1 - score.
SET_SCORES: dict[str, tuple[str, str]] = {
    "robustness_v2": (realaigym_robustness.DECLARED_BY, realaigym_robustness.METRIC),
}
# Sets per batched run of robustness_v2: memory grows by about 250 MB a set (its 722 traces),
# time less than in proportion (10.3 s for one set, 17.6 s for two).
SETS_PER_ROBUSTNESS_RUN = 4
# The protocol robustness_v2 objectives run (the reference's; a test runs a smaller one).
ROBUSTNESS_V2_PROTOCOL = realaigym_robustness.V2
SPECIAL = ("swingup", *BOARD_SCORES, *SET_SCORES)
# Metrics that only grow as an episode goes on: their partial value is a lower bound of the
# final one, so a trial already worse than the median can be pruned early.
ACCUMULATING = ("iae", "ise", "itae", "effort")
# Intermediate reports per episode: each is a storage write plus the pruner's read of the other
# trials, which on SQLite costs about as much as a DR-106 rollout's fifth (scripts/bench.py tune).
CHECKPOINTS = 5


def board_objectives(task: TaskSpec) -> list[str]:
    """The board-score objectives (:data:`BOARD_SCORES`, :data:`SET_SCORES`) of the boards
    ``task`` declares in its ``peer_scores``: ``["v1"]`` on ``realaigym-pendubot-a0``, ``["v2",
    "robustness_v2"]`` on ``realaigym-pendubot``."""
    boards = {**BOARD_SCORES, **SET_SCORES}
    return [name for name, (board, _) in boards.items() if board in task.peer_scores]


def known_metrics(task: TaskSpec) -> list[str]:
    """The keys :func:`fuzzygym.evaluation.metrics.compute` returns on ``task``: every metric,
    and per joint (``itae_1``) or per actuator (``effort_2``) where the task has more than one;
    then the special costs (``swingup``; ``v1`` or ``v2`` on a task scored on that RealAIGym
    board, and ``robustness_v2`` on the one scored on RealAIGym's robustness board)."""
    names = list(metric_functions.NAMES)
    for group, count in (
        (metric_functions.PER_JOINT, task.n_dof),
        (metric_functions.PER_ACTUATOR, task.plant_model.n_actuated),
    ):
        if count > 1:
            names += [f"{m}_{j + 1}" for m in group for j in range(count)]
    return [*names, "swingup", *board_objectives(task)]


@dataclass(frozen=True)
class Cost:
    """A weighted sum of metrics, parsed from text such as ``itae+0.01*effort``."""

    text: str
    terms: tuple[tuple[float, str], ...]

    @classmethod
    def parse(cls, text: str, task: TaskSpec) -> Cost:
        if not isinstance(text, str) or not text.strip():
            raise ValueError(f"objective {text!r} is empty")
        terms = []
        for part in text.replace(" ", "").split("+"):
            match = re.fullmatch(r"(?:([0-9.eE+-]+)\*)?([a-z_0-9]+)", part)
            if not match:
                raise ValueError(f"objective term {part!r} is not METRIC or WEIGHT*METRIC")
            weight = float(match.group(1)) if match.group(1) else 1.0
            name = match.group(2)
            declared = {**BOARD_SCORES, **SET_SCORES}
            if name in declared and name not in board_objectives(task):
                board = declared[name][0]
                raise ValueError(
                    f"objective {name!r} is the RealAIGym {board} board's score; task {task.name!r} is not"
                    f" scored on that board (its peer_scores: {list(task.peer_scores)})"
                )
            if name not in known_metrics(task):
                boards = board_objectives(task)
                hint = f", or the board score {boards[0]!r}" if boards else ""
                raise ValueError(
                    f"unknown metric {name!r}; choose from {known_metrics(task)[:14]}"
                    f" (or per joint, e.g. itae_1){hint}"
                )
            terms.append((weight, name))
        return cls(text, tuple(terms))

    @property
    def accumulating(self) -> bool:
        return all(name.rsplit("_", 1)[0] in ACCUMULATING or name in ACCUMULATING for _, name in self.terms)

    def __call__(self, values: Mapping[str, float], task: TaskSpec) -> float:
        total = 0.0
        for weight, name in self.terms:
            if name == "swingup":
                caught = values["success"] > 0 and math.isfinite(values["swingup_time"])
                value = values["swingup_time"] if caught else task.horizon + values["closest_approach"]
            elif name in BOARD_SCORES:
                value = 1.0 - values[BOARD_SCORES[name][1]]
            elif name in SET_SCORES:
                value = 1.0 - values[SET_SCORES[name][1]]
            else:
                value = values[name]
            total += weight * value
        return float(total)


@dataclass(frozen=True)
class Constraint:
    """``METRIC<=BOUND`` (or ``>=``): a requirement the tuned result must meet, handed to the
    sampler (Optuna's constrained TPE / NSGA-II) rather than folded into the cost."""

    text: str
    metric: str
    bound: float
    sign: float  # +1 for <=, -1 for >=

    @classmethod
    def parse(cls, text: str, task: TaskSpec) -> Constraint:
        match = re.fullmatch(r"([a-z_0-9]+)(<=|>=)([0-9.eE+-]+)", text.replace(" ", ""))
        if not match:
            raise ValueError(f"constraint {text!r} must look like METRIC<=NUMBER or METRIC>=NUMBER")
        name, op, bound = match.groups()
        if name not in known_metrics(task) or name in SPECIAL:
            raise ValueError(f"unknown metric {name!r} in constraint {text!r}")
        return cls(text, name, float(bound), 1.0 if op == "<=" else -1.0)

    def violation(self, values: Mapping[str, float]) -> float:
        """<= 0 when met (Optuna's convention); NaN metrics count as violated."""
        value = values.get(self.metric, float("nan"))
        return self.sign * (value - self.bound) if math.isfinite(value) else 1e9


@dataclass(frozen=True)
class Scenario:
    """One perturbed world: plant parameters scaled, input delay, measurement noise."""

    param_scale: Mapping[str, float] = field(default_factory=dict)
    delay: int = 0
    noise_std: float = 0.0

    def make_env(self, task: TaskSpec) -> gym.Env:
        env: gym.Env = FuzzyGymEnv(task, params=self.params(task))
        if self.delay:
            env = InputDelay(env, self.delay)
        if self.noise_std:
            env = ObservationNoise(env, self.noise_std)
        return env

    def params(self, task: TaskSpec) -> dict[str, float]:
        """The plant-parameter overrides of this world on ``task``."""
        nominal = task.plant_params().as_dict()
        return {name: nominal[name] * scale for name, scale in self.param_scale.items()}

    def entry(self, task: TaskSpec) -> _BatchEntry:
        """This world as one copy of a batched rollout (:func:`fuzzygym.controllers.rollout.run_batch`
        with ``perturbations=``): the episode of ``make_env(task)``, to the last bit."""
        wrappers: list[tuple[str, Mapping[str, Any]]] = []
        if self.delay:
            wrappers.append(("InputDelay", {"steps": self.delay}))
        if self.noise_std:
            wrappers.append(("ObservationNoise", {"std": self.noise_std}))
        return _BatchEntry(self.params(task), tuple(wrappers))


@dataclass(frozen=True)
class _BatchEntry:
    """What a batched rollout reads of a perturbed world (``SuiteEntry`` of
    :mod:`fuzzygym.envs.batch_perturbations`)."""

    params: Mapping[str, Any]
    wrappers: tuple[tuple[str, Mapping[str, Any]], ...]
    engine: Mapping[str, Any] = field(default_factory=dict)


NOMINAL = Scenario()


def draw_scenarios(task: TaskSpec, n: int, seed: int) -> list[Scenario]:
    """``n`` perturbed worlds, the same for every trial (common random numbers): each plant
    parameter x U(0.75, 1.25), an input delay of 0-3 control periods, Gaussian noise of 0-0.01
    rad on the measured state."""
    integer("robust", n, 1)
    rng = np.random.default_rng([seed, 2026])
    numeric = [
        name
        for name, value in task.plant_params().as_dict().items()
        if isinstance(value, float) and value > 0
    ]
    return [
        Scenario(
            param_scale={name: float(rng.uniform(0.75, 1.25)) for name in numeric},
            delay=int(rng.integers(0, 4)),
            noise_std=float(rng.uniform(0.0, 0.01)),
        )
        for _ in range(n)
    ]


NOMINAL_CATEGORY = "nominal"


@dataclass(frozen=True)
class SuiteScenario:
    """One world of the robustness suite's kind (a :class:`fuzzygym.evaluation.robustness.Perturbation`)
    as a robust study's scenario; category ``nominal`` is the unperturbed task."""

    perturbation: suite_module.Perturbation

    @property
    def category(self) -> str:
        return self.perturbation.category

    def make_env(self, task: TaskSpec) -> gym.Env:
        return self.perturbation.make_env(task)

    def params(self, task: TaskSpec) -> dict[str, Any]:
        return dict(self.perturbation.params)

    def entry(self, task: TaskSpec) -> suite_module.Perturbation:
        return self.perturbation


SUITE_NOMINAL = SuiteScenario(suite_module.Perturbation(NOMINAL_CATEGORY, "nominal"))


def draw_suite_scenarios(task: TaskSpec, n: int, seed: int, ends: float = 0.0) -> list[SuiteScenario]:
    """The nominal task, then the ``n`` worlds of the robustness suite's kinds that
    :func:`fuzzygym.evaluation.robustness.drawn_suite` draws from ``seed`` (the categories in
    turn, each at a level drawn within the span of the suite's levels, or with chance ``ends``
    at an end of it), the same for every trial (common random numbers). Another ``seed`` draws
    other worlds: the check on perturbations a study never saw."""
    integer("robust", n, 1)
    worlds = suite_module.drawn_suite(task, n, seed, ends)
    return [SUITE_NOMINAL, *(SuiteScenario(world) for world in worlds)]


def robustness_share(scenarios: Sequence[Any], successes: Sequence[float]) -> dict[str, float]:
    """The leaderboard's robustness score on a robust study's worlds: per category (the
    scenarios' ``category``; ``nominal`` left out) the share of successful episodes, ``robustness``
    their mean, as ``robustness`` and ``robustness_<category>``; ``{}`` for worlds without
    categories."""
    by_category: dict[str, list[float]] = {}
    for scenario, success in zip(scenarios, successes):
        category = getattr(scenario, "category", None)
        if category is None or category == NOMINAL_CATEGORY:
            continue
        by_category.setdefault(category, []).append(1.0 if success > 0 else 0.0)
    if not by_category:
        return {}
    shares = {f"robustness_{name}": float(np.mean(values)) for name, values in by_category.items()}
    return {"robustness": float(np.mean(list(shares.values()))), **shares}


def aggregate(costs: Sequence[float], how: str) -> float:
    """``mean``, or ``cvar`` (the mean of the worst 25 %)."""
    ordered = np.sort(np.asarray(costs, dtype=np.float64))
    if how == "mean":
        return float(ordered.mean())
    if how == "cvar":
        worst = max(1, math.ceil(0.25 * len(ordered)))
        return float(ordered[-worst:].mean())
    raise ValueError(f"aggregate = {how!r}; choose 'mean' or 'cvar'")


def periods_of(episodes: Sequence[Any]) -> int:
    """The control periods the episodes ran: per episode its trace's ``len(time) - 1`` (a stopped
    or pruned one's partial trace, one that left its region up to its end), or an
    :class:`~fuzzygym.controllers.rollout.EpisodeEnd`'s ``steps``."""
    total = 0
    for episode in episodes:
        steps = getattr(episode, "steps", None)
        total += int(steps) if steps is not None else len(episode.time) - 1
    return total


@dataclass
class Spent:
    """Control periods simulated inside a :func:`counting` block."""

    periods: int = 0


_COUNTING: list[Spent] = []  # the open counting blocks of this process


@contextlib.contextmanager
def counting() -> Iterator[Spent]:
    """A block whose :class:`Spent` gets the control periods of every episode that
    :func:`evaluate` and :func:`evaluate_many` simulate in it (this process, any thread), nested
    blocks each all of theirs: e.g. a choice's validation through
    :func:`fuzzygym.leaderboard.pareto.evaluate_sets`, whose episode-by-episode fall-back for a
    set whose nominal episode diverged runs outside these functions (its caller counts it)."""
    spent = Spent()
    _COUNTING.append(spent)
    try:
        yield spent
    finally:
        _COUNTING.remove(spent)


def spend(periods: int) -> None:
    """Add ``periods`` simulated elsewhere (a rollout outside :func:`evaluate` and
    :func:`evaluate_many`) to the open :func:`counting` blocks."""
    for spent in _COUNTING:
        spent.periods += periods


class TrialFailed(Exception):
    """A rollout that produced no usable cost (diverged or NaN), with the reason."""


def evaluate(
    controller: str,
    task: TaskSpec,
    params: Mapping[str, Any],
    costs: Sequence[Cost],
    scenarios: Sequence[Scenario] = (NOMINAL,),
    how: str = "mean",
    seed: int = 0,
    report: Callable[[float, int], None] | None = None,
    failure_cost: float | None = None,
) -> tuple[list[float], dict[str, float]]:
    """Costs (one per objective) of ``params``, and the metrics of the first scenario.

    ``failure_cost``: added to a scenario's costs where its episode fails the task's success
    test (a robust study on the suite's worlds, :func:`draw_suite_scenarios`); the metrics then
    also carry the share of successes per category (:func:`robustness_share`).

    ``report(value, step)`` receives intermediate values of the first cost: the partial cost
    at ``CHECKPOINTS`` points of a nominal episode (for costs that only accumulate, such as ITAE: a
    swing-up may still catch late), or the running aggregate after each scenario of a robust
    set. Raises :class:`TrialFailed` on divergence or a NaN cost. Its episodes' control periods
    go to the open :func:`counting` blocks (a pruned episode's up to its stop).
    """
    traces = _rollouts(controller, task, params, costs, scenarios, seed, report)
    metrics = _metrics([traces], task, costs, scenarios)[0]
    if not any(trace.diverged for trace in traces):
        metrics = _with_set_scores(metrics, set_scores(controller, task, [params], costs, seed)[0])
    return _score(
        traces, metrics, task, costs, how, report if len(scenarios) > 1 else None, scenarios, failure_cost
    )


def evaluate_many(
    controller: str,
    task: TaskSpec,
    params: Sequence[Mapping[str, Any]],
    costs: Sequence[Cost],
    scenarios: Sequence[Scenario] = (NOMINAL,),
    how: str = "mean",
    seed: int = 0,
    prune: Callable[[int, float, int], bool] | None = None,
    failure_cost: float | None = None,
    periods: list[int] | None = None,
) -> list[tuple[list[float], dict[str, float]] | TrialFailed | optuna.TrialPruned]:
    """:func:`evaluate` of every parameter set in ``params`` at once: one batched rollout of
    ``len(params) x len(scenarios)`` copies. Per set, its ``(costs, metrics)``, the
    :class:`TrialFailed` that ``evaluate`` would raise, or ``optuna.TrialPruned``.

    A set that diverges in one scenario stops in all (it has failed). With ``prune`` and a cost
    that only accumulates, at each of ``CHECKPOINTS`` points of the episode every set whose
    copies are all still running gets ``prune(i, value, k)``: ``value`` the aggregate of its
    scenarios' partial first costs, a lower bound of its final cost, as a sequential nominal
    trial reports it; when it returns True the set stops there, pruned.

    ``periods``: a list that receives, per set, the control periods its episodes ran
    (:func:`periods_of`: a pruned or failed set's up to where its copies stopped, and the
    robustness_v2 episodes a cost reads); their sum also goes to the open :func:`counting`
    blocks, given or not."""
    n = len(scenarios)
    copies = [values for values in params for _ in scenarios]
    worlds = [scenario.entry(task) for scenario in scenarios]
    entries = [world for _ in params for world in worlds]
    pruned: dict[int, optuna.TrialPruned] = {}
    hook = None
    if prune is not None and costs[0].accumulating:
        names = needed_metrics(costs[:1])

        def hook(partial: dict[int, Any], k: int) -> list[int]:
            complete = sorted(
                i for i in {copy // n for copy in partial} if all(i * n + j in partial for j in range(n))
            )
            values = iter(
                metric_functions.compute_many(
                    [partial[i * n + j] for i in complete for j in range(n)], task, names
                )
            )
            stop: list[int] = []
            for i in complete:
                value = aggregate([costs[0](next(values), task) for _ in range(n)], how)
                if prune(i, value, k):
                    pruned[i] = optuna.TrialPruned(f"pruned at step {k} with intermediate cost {value:.4g}")
                    stop.extend(range(i * n, (i + 1) * n))
            return stop

    traces = run_batch(
        make_batch(controller, task, copies),
        [seed] * len(copies),
        perturbations=entries,
        checkpoints=CHECKPOINTS if hook is not None else 0,
        on_checkpoint=hook,
        # a divergence fails the whole set (its other copies stop there), but on the suite's
        # worlds only the nominal one's does: a perturbed world that diverges is a failed world
        groups=[i for i in range(len(params)) for _ in range(n)] if failure_cost is None else None,
    )
    per_set = [traces[i * n : (i + 1) * n] for i in range(len(params))]

    def failed(traces_: Sequence[Any]) -> bool:
        return traces_[0].diverged or (failure_cost is None and any(t.diverged for t in traces_))

    scored = [i for i in range(len(params)) if i not in pruned and not failed(per_set[i])]
    metrics = dict(zip(scored, _metrics([per_set[i] for i in scored], task, costs, scenarios)))
    extra, extra_periods = _set_scores(controller, task, [params[i] for i in scored], costs, seed)
    metrics = {i: _with_set_scores(metrics[i], scores) for i, scores in zip(scored, extra)}
    ran = [periods_of(traces_) for traces_ in per_set]
    for i, more in zip(scored, extra_periods):
        ran[i] += more
    spend(sum(ran))
    if periods is not None:
        periods.extend(ran)
    results: list[tuple[list[float], dict[str, float]] | TrialFailed | optuna.TrialPruned] = []
    for i, traces_ in enumerate(per_set):
        diverged = [k for k, trace in enumerate(traces_) if trace.diverged]
        if i in pruned:
            results.append(pruned[i])
            continue
        if failed(traces_):  # the set's other scenarios were stopped where it diverged: not scored
            trace = traces_[diverged[0]]
            results.append(
                TrialFailed(f"simulation diverged at t = {trace.time[-1]:.3f} s (scenario {diverged[0]})")
            )
            continue
        try:
            results.append(_score(traces_, metrics[i], task, costs, how, None, scenarios, failure_cost))
        except TrialFailed as failure:
            results.append(failure)
    return results


def needed_metrics(costs: Sequence[Cost]) -> set[str]:
    """The metrics the costs read (``swingup`` reads success, swingup time and closest approach;
    a board score reads none of them: :func:`board_scores` or :func:`set_scores` gives it)."""
    names: set[str] = set()
    for cost in costs:
        for _, name in cost.terms:
            if name in BOARD_SCORES or name in SET_SCORES:
                continue
            names |= {"success", "swingup_time", "closest_approach"} if name in SPECIAL else {name}
    return names


def needed_boards(costs: Sequence[Cost]) -> list[str]:
    """The board scores (:data:`BOARD_SCORES` names) the costs read, in order of first use."""
    return list(dict.fromkeys(name for cost in costs for _, name in cost.terms if name in BOARD_SCORES))


def board_scores(
    traces: Sequence[Any], task: TaskSpec, scenarios: Sequence[Scenario], names: Sequence[str]
) -> list[dict[str, float]]:
    """Per episode, the board scores ``names`` as :data:`BOARD_SCORES` keys them (``score_v1``):
    :func:`fuzzygym.evaluation.realaigym.scores_many` on each episode's own plant (the task's
    with its scenario's parameter overrides; ``traces[i]`` ran in ``scenarios[i]``), 0 for an
    episode that ended before the horizon (it left the task's region: the reference counts only
    a full-length run as a success)."""
    if not names or not traces:
        return [{} for _ in traces]
    plants = [task.plant_params(scenario.params(task) or None) for scenario in scenarios]
    results = realaigym.scores_many(traces, plants)
    keys = [BOARD_SCORES[name][1] for name in names]
    return [
        {key: 0.0 if trace.left_region or trace.diverged else float(result[key]) for key in keys}
        for trace, result in zip(traces, results)
    ]


def set_scores(
    controller: str,
    task: TaskSpec,
    params: Sequence[Mapping[str, Any]],
    costs: Sequence[Cost],
    seed: int,
) -> list[dict[str, float]]:
    """Per parameter set, the per-set board scores (:data:`SET_SCORES`) the costs read, keyed as
    recorded (``score_robustness_v2``): robustness_v2 of each set on ``task`` at ``seed``,
    :data:`SETS_PER_ROBUSTNESS_RUN` sets to a batched run of the protocol."""
    scores, periods = _set_scores(controller, task, params, costs, seed)
    spend(sum(periods))
    return scores


def _set_scores(
    controller: str,
    task: TaskSpec,
    params: Sequence[Mapping[str, Any]],
    costs: Sequence[Cost],
    seed: int,
) -> tuple[list[dict[str, float]], list[int]]:
    """:func:`set_scores` and, per set, the control periods of the episodes they ran (0 for
    costs that read none); nothing spent (the caller counts)."""
    names = list(dict.fromkeys(n for cost in costs for _, n in cost.terms if n in SET_SCORES))
    out: list[dict[str, float]] = [{} for _ in params]
    periods = [0] * len(params)
    if "robustness_v2" in names:
        key = SET_SCORES["robustness_v2"][1]
        for start in range(0, len(params), SETS_PER_ROBUSTNESS_RUN):
            chunk = list(params[start : start + SETS_PER_ROBUSTNESS_RUN])
            # realaigym_robustness.robustness_v2_scores, its episodes' ends kept for their periods
            copies = realaigym_robustness.prepare(
                controller, task, chunk, seed=seed, protocol=ROBUSTNESS_V2_PROTOCOL
            )
            ends = realaigym_robustness.run_episode_ends(
                controller, copies.task, None, copies.episodes, per_episode=copies.values
            )
            per = len(copies.chosen)
            for k, result in enumerate(copies.results(ends, 0.0)):
                out[start + k][key] = float(result.score)
                periods[start + k] = periods_of(ends[k * per : (k + 1) * per])
    return out, periods


def _with_set_scores(metrics: list[dict], scores: Mapping[str, float]) -> list[dict]:
    """A set's per-scenario metrics with its per-set scores added to each scenario's."""
    return [{**values, **scores} for values in metrics]


def _metrics(
    per_set: Sequence[Sequence[Any]],
    task: TaskSpec,
    costs: Sequence[Cost],
    scenarios: Sequence[Scenario] = (NOMINAL,),
) -> list[list[dict]]:
    """The metrics of each set's episodes, computed for all at once
    (:func:`fuzzygym.evaluation.metrics.compute_many`): every metric of a set's first scenario
    (recorded with the trial), only what the costs read of the others; and the board scores
    the costs read (:func:`board_scores`; set ``k``'s episode ``j`` ran in ``scenarios[j]``)."""
    firsts = metric_functions.compute_many([traces[0] for traces in per_set], task)
    names = needed_metrics(costs) | ({"success"} if _categorised(scenarios) else set())
    others = iter(
        metric_functions.compute_many([trace for traces in per_set for trace in traces[1:]], task, names)
    )
    boards = iter(
        board_scores(
            [trace for traces in per_set for trace in traces],
            task,
            [scenarios[j] for traces in per_set for j in range(len(traces))],
            needed_boards(costs),
        )
    )
    return [
        [{**values, **next(boards)} for values in [first] + [next(others) for _ in traces[1:]]]
        for first, traces in zip(firsts, per_set)
    ]


def _categorised(scenarios: Sequence[Any]) -> bool:
    """Whether the worlds are the suite's kinds (they have categories: success is scored)."""
    return any(getattr(scenario, "category", None) is not None for scenario in scenarios)


def _divergence(trace, k: int) -> TrialFailed:
    return TrialFailed(f"simulation diverged at t = {trace.time[-1]:.3f} s (scenario {k})")


def _score(
    traces, values, task, costs, how, report, scenarios=(NOMINAL,), failure_cost=None
) -> tuple[list[float], dict[str, float]]:
    """The aggregated costs of one parameter set's episodes (one per scenario, in order, with
    their metrics ``values``) and the metrics of the first (with the shares of successes per
    category where the worlds have categories); ``report`` gets the running aggregate after each
    episode.

    With ``failure_cost``, a failed episode's costs get it added, and a perturbed world whose
    episode diverges has failed: its costs are the highest of the set's other worlds' plus
    ``failure_cost`` (no better than any failure). Otherwise, and always on the first world, a
    divergence fails the set (:class:`TrialFailed`)."""
    per_scenario: list[list[float] | None] = []
    for k, (trace, metrics) in enumerate(zip(traces, values)):
        if trace.diverged:
            if failure_cost is None or k == 0:
                raise _divergence(trace, k)
            per_scenario.append(None)
            continue
        scenario_costs = [cost(metrics, task) for cost in costs]
        if failure_cost is not None and not metrics["success"] > 0:
            scenario_costs = [c + failure_cost for c in scenario_costs]
        if not all(math.isfinite(c) for c in scenario_costs):
            raise TrialFailed(f"cost is not finite ({scenario_costs}) in scenario {k}")
        per_scenario.append(scenario_costs)
    ran = [c for c in per_scenario if c is not None]
    worst = [max(c[i] for c in ran) for i in range(len(costs))]
    filled = [c if c is not None else [w + failure_cost for w in worst] for c in per_scenario]
    if report is not None:
        for k in range(len(filled)):
            report(aggregate([c[0] for c in filled[: k + 1]], how), k)
    totals = [aggregate([c[i] for c in filled], how) for i in range(len(costs))]
    if _categorised(scenarios):
        successes = [0.0 if t.diverged else v["success"] for t, v in zip(traces, values)]
        return totals, {**values[0], **robustness_share(scenarios, successes)}
    return totals, values[0]


def _rollouts(controller, task, params, costs, scenarios, seed, report):
    """The episodes of ``params`` in each scenario, in order. One scenario is one episode, with
    intermediate costs reported at its checkpoints (a swing-up may still catch late, so a
    pruner reads the partial cost); several are one batched rollout, copy ``k`` the episode of
    scenario ``k`` to the last bit (the per-scenario aggregates are reported after it)."""
    if len(scenarios) > 1:
        batch = make_batch(controller, task, [params] * len(scenarios))
        entries = [scenario.entry(task) for scenario in scenarios]
        traces = run_batch(batch, [seed] * len(scenarios), perturbations=entries)
        spend(periods_of(traces))
        return traces
    hook = None
    ran = [0]  # the periods run at the last checkpoint: a pruned episode's, when report raises
    if report is not None and costs[0].accumulating:

        def hook(partial, step, _cost=costs[0]):
            ran[0] = periods_of([partial])
            report(_cost(metric_functions.compute(partial, task), task), step)

    ctrl = controllers.make(controller, task, params)
    try:
        trace = controllers.run_episode(
            ctrl, scenarios[0].make_env(task), seed=seed, on_checkpoint=hook, checkpoints=CHECKPOINTS
        )
    except optuna.TrialPruned:
        spend(ran[0])
        raise
    spend(periods_of([trace]))
    return [trace]


class Objective:
    """The function Optuna calls: sample the space, roll out, return the cost(s)."""

    def __init__(
        self,
        controller: str,
        task: TaskSpec,
        parameters: Sequence[Parameter],
        fixed: Mapping[str, Any],
        costs: Sequence[Cost],
        scenarios: Sequence[Scenario] = (NOMINAL,),
        how: str = "mean",
        seed: int = 0,
        worker: int = 0,
        constraints: Sequence[Constraint] = (),
        failure_cost: float | None = None,
    ):
        self.worker = worker
        self.failure_cost = failure_cost
        # Called first with each trial (the study's budget check); may raise to skip the trial.
        self.guard: Callable[[optuna.Trial], None] | None = None
        self.constraints = list(constraints)
        self.controller, self.task, self.parameters = controller, task, list(parameters)
        self.fixed, self.costs, self.scenarios, self.how, self.seed = (
            dict(fixed),
            list(costs),
            list(scenarios),
            how,
            seed,
        )

    def warm_up(self, params: Mapping[str, Any], batched: bool) -> None:
        """Evaluate ``params`` once, outside any trial, for what a process pays on its first
        evaluation (numba loading its compiled kernels from the cache, about 0.4 s): a worker
        started beside others then begins its trials as fast as they run theirs, and its first
        trials' durations are their own. The result is discarded."""
        params = {**self.fixed, **params}
        if batched:
            self.evaluate_sets([params])
            return
        with contextlib.suppress(TrialFailed):
            self._evaluate(params, None)

    def evaluate_sets(
        self,
        params: Sequence[Mapping[str, Any]],
        prune: Callable[[int, float, int], bool] | None = None,
    ) -> tuple[list[tuple[list[float], dict[str, float]] | TrialFailed | optuna.TrialPruned], list[int]]:
        """:func:`evaluate_many` of the parameter sets ``params`` in this objective's scenarios
        and costs (``prune`` only where the study has one objective, as a pruner allows): the
        results and each set's control periods."""
        single = len(self.costs) == 1
        periods: list[int] = []
        results = evaluate_many(
            self.controller,
            self.task,
            params,
            prune=prune if single else None,
            periods=periods,
            **self._how(),
        )
        return results, periods

    @staticmethod
    def record_cost(trial: optuna.Trial, periods: int, cpu_seconds: float) -> None:
        """What ``trial`` cost, as user attributes: ``periods``, the control periods its episodes
        simulated (:func:`periods_of`), and ``cpu_seconds``, this process's CPU time spent on it
        (:func:`time.process_time`: a sequential trial's from the objective's call to its
        result; a batch's from its draw to its results, split over its trials in proportion to
        their periods, see :func:`split_cpu`)."""
        trial.set_user_attr("periods", int(periods))
        trial.set_user_attr("cpu_seconds", float(cpu_seconds))

    def _how(self) -> dict[str, Any]:
        """What :func:`evaluate` and :func:`evaluate_many` take of this objective besides the
        controller, task and parameters."""
        return dict(
            costs=self.costs,
            scenarios=self.scenarios,
            how=self.how,
            seed=self.seed,
            failure_cost=self.failure_cost,
        )

    def _evaluate(
        self, params: Mapping[str, Any], report: Callable[[float, int], None] | None
    ) -> tuple[list[float], dict[str, float]]:
        """:func:`evaluate` of ``params`` in this objective's scenarios and costs."""
        return evaluate(self.controller, self.task, params, report=report, **self._how())

    def _constrain(self, trial: optuna.Trial, violations: list[float]) -> None:
        if not self.constraints:
            return
        trial.set_user_attr("constraints", violations)
        for constraint, value in zip(self.constraints, violations):
            trial.set_constraint(constraint.text, value)

    def begin(self, trial: optuna.Trial, guard: bool = True) -> dict[str, Any]:
        """The trial's parameter set (the budget's guard first, unless ``guard=False``; it may
        raise :class:`OverBudget`)."""
        if guard and self.guard is not None:
            self.guard(trial)
        params = {**self.fixed, **suggest(trial, self.parameters)}
        trial.set_user_attr("worker", self.worker)
        return params

    def finish(
        self, trial: optuna.Trial, result: tuple[list[float], dict[str, float]] | TrialFailed
    ) -> float | tuple[float, ...]:
        """Record ``result`` (from :func:`evaluate_many`) on ``trial``; the value(s) to tell, or
        :class:`optuna.TrialPruned` for a failed single-objective trial, as ``__call__`` does."""
        if isinstance(result, TrialFailed):
            trial.set_user_attr("failure", str(result))
            self._constrain(trial, [1e9] * len(self.constraints))
            if len(self.costs) == 1:
                raise optuna.TrialPruned(str(result))
            return tuple(float("nan") for _ in self.costs)
        totals, values = result
        trial.set_user_attr("metrics", {k: v for k, v in values.items() if math.isfinite(v)})
        self._constrain(trial, [c.violation(values) for c in self.constraints])
        return totals[0] if len(self.costs) == 1 else tuple(totals)

    def __call__(self, trial: optuna.Trial) -> float | tuple[float, ...]:
        start = time.process_time()
        params = self.begin(trial)
        single = len(self.costs) == 1

        def report(value: float, step: int) -> None:
            trial.report(value, step)
            if trial.should_prune():
                raise optuna.TrialPruned(f"pruned at step {step} with intermediate cost {value:.4g}")

        with counting() as spent:
            try:
                result: tuple[list[float], dict[str, float]] | TrialFailed = self._evaluate(
                    params, report if single else None
                )
            except TrialFailed as failure:
                result = failure  # multi-objective: NaN values, recorded as failed
            except optuna.TrialPruned:
                self.record_cost(trial, spent.periods, time.process_time() - start)
                raise
        self.record_cost(trial, spent.periods, time.process_time() - start)
        return self.finish(trial, result)


def split_cpu(cpu_seconds: float, periods: Sequence[int]) -> list[float]:
    """A batch's CPU time over its trials, in proportion to the control periods each simulated
    (equal shares where none simulated any): the rollouts, most of a batch's time, are stepped
    per copy and period, and the draw and the scoring are split the same way."""
    total = sum(periods)
    if not periods:
        return []
    if total <= 0:
        return [cpu_seconds / len(periods)] * len(periods)
    return [cpu_seconds * p / total for p in periods]
