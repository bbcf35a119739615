"""run-all's scheduler: the board's rows (a job per controller, task and parameter label), grouped
per controller and task (one batched rollout each), and handed out longest first to whichever
worker process ends a group first, counting each worker's set-ups (numba's cache, torch)."""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from typing import Any, cast

from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym_robustness as rr
from fuzzygym.evaluation.robustness import suite as robustness_suite
from fuzzygym.leaderboard.protocol import (
    LEARNED_LABELS,
    NOMINAL_SEEDS,
    TUNED_LABELS,
    evaluate_group,
    evaluate_job_episodes,
    is_learned,
    run_all_worker,
    tuned_file,
)

Job = tuple[str, str, str, str]  # (controller, task, params, suite): one row of the board


Group = tuple[str, str, tuple[str, ...], str]  # a controller's rows on one task: one batch


def jobs_for_all(suite: str) -> list[tuple[str, str, str, str]]:
    from fuzzygym import baselines, controllers

    jobs = []
    for name in controllers.registry.names():  # the lazily registered learned ones too
        cls = controllers.get_controller(name)
        for task in cls.supported_tasks:
            if is_learned(name):  # a learned policy gets a row per trained model (nominal, robust)
                for label in LEARNED_LABELS:
                    if baselines.find_model(task, name, robust=label == "robust") is not None:
                        jobs.append((name, task, label, suite))
                continue
            jobs.append((name, task, "paper", suite))
            for label in TUNED_LABELS:
                if tuned_file(name, task, label) is not None:
                    jobs.append((name, task, label, suite))
    return jobs


def job_groups(jobs: list[Job]) -> list[Group]:
    """The jobs of one controller on one task as one group (in the order of their first job)."""
    groups: dict[tuple[str, str, str], list[str]] = {}
    for controller, task, params, suite in jobs:
        groups.setdefault((controller, task, suite), []).append(params)
    return [(controller, task, tuple(params), suite) for (controller, task, suite), params in groups.items()]


SETUP_COST = {"analytic": 0.3, "pymunk": 0.1, "torch": 1.5}


def _engine_copies(group: Group) -> int:

    _controller, task, params, suite = group
    if suite != "robust":
        return 0
    return sum(p.category == "engine" for p in robustness_suite(get_task(task))) * len(params)


# What the scheduler assumes, in seconds on this project's 2 shared cores (a least-squares fit,
# relative error, to each group's seconds in one process): a batch's control period (Python
# around the compiled step) per engine it runs on, an analytic copy's period, a pymunk copy's
# engine substep, a learned policy's decision; robustness_v2's (on a task that declares its
# board) copy period among the group's copies (several hundred more), and a learned decision there;
# and what a worker pays once: loading a plant's step kernels from numba's cache (analytic;
# pymunk) and importing torch with Stable-Baselines3. A cold cache (a fresh checkout before its
# first run) compiles a plant's kernels in each worker that meets it instead, about 4 s each.
STEP_COST, COPY_COST, PYMUNK_COST, DECISION_COST = 1.3e-4, 1.6e-6, 2.2e-6, 1.5e-4
V2_COPY_COST, V2_DECISION_COST = 1.0e-6, 9.0e-4  # refitted by hand to the three v2 groups' seconds


def group_cost(group: Group) -> float:
    """The estimated seconds of ``group``'s batch in a worker that has paid its set-up (its
    robustness_v2 too, where the task is scored on it)."""

    controller, task, params, suite = group
    spec = get_task(task)
    entries = robustness_suite(spec) if suite == "robust" else []
    moved = _engine_copies(group)
    copies = (len(NOMINAL_SEEDS) + len(entries)) * len(params) - moved
    engines = 1 + (moved > 0)
    steps = spec.horizon_steps
    cost = steps * (STEP_COST * engines + COPY_COST * copies)
    if moved:
        cost += moved * steps * spec.pymunk_substeps * PYMUNK_COST
    if is_learned(controller):
        cost += steps * DECISION_COST * engines
    if rr.applies(spec):
        v2_steps = rr.V2.horizon_steps
        cost += rr.episode_count(spec) * len(params) * v2_steps * V2_COPY_COST  # in the group's rollout
        if is_learned(controller):
            cost += v2_steps * V2_DECISION_COST
    return cost


def needs(group: Group) -> frozenset[str]:
    """What a worker sets up for ``group``: its plant's step kernels (one compilation serves
    every task on the plant), the pymunk build's where it has engine copies, torch where learned."""

    items = {_plant(group)}
    if _engine_copies(group):
        items.add(f"{get_task(group[1]).plant}/pymunk")
    if is_learned(group[0]):
        items.add("torch")
    return frozenset(items)


def setup_cost(items: Iterable[str]) -> float:
    return sum(SETUP_COST[item.rpartition("/")[2]] for item in items)


def next_group(
    remaining: list[Group],
    costs: dict[Group, float],
    mine: set[str],
    others: Sequence[tuple[set[str], float]],
) -> Group | None:
    """The group an idle worker takes now (``mine``: what it has set up; ``others``: per other
    worker, what it has set up and the estimated seconds left of the group it is running, 0 if
    idle), or ``None`` (the others end the rest sooner: the worker waits).

    The plan behind it is the longest-first rule with set-ups: the remaining groups, longest
    first, each to the worker that would end it first counting the set-up it lacks (a plant's
    step kernels, torch), the idle worker on ties; this worker takes the first group the plan
    gives it. A long group thus starts early on whichever worker is free, and a worker sets up
    another plant only where that ends the work sooner."""
    setups = [set(mine), *(set(setup) for setup, _ in others)]
    clocks = [0.0, *(left for _, left in others)]
    for group in sorted(remaining, key=lambda g: -costs[g]):
        ends = [clocks[w] + setup_cost(needs(group) - setups[w]) + costs[group] for w in range(len(setups))]
        worker = min(range(len(setups)), key=lambda w: (ends[w], w))
        if worker == 0:
            return group
        clocks[worker] = ends[worker]
        setups[worker] |= needs(group)
    return None


def _plant(group: Group) -> str:

    return f"{get_task(group[1]).plant}/analytic"


def run_jobs(
    jobs, store, workers: int, progress: bool = True, reference: bool = False, traces: dict | None = None
) -> dict[Group, tuple[int, float]]:
    """Evaluate ``jobs`` into ``store`` with ``workers`` processes; returns, per group, the
    worker that ran it and its seconds there. ``traces``: a dict to receive each row's nominal
    episode of seed 0, keyed ``(controller, task, params)`` (what :func:`figures_for` plots).

    Each controller's rows on a task are one batched evaluation (:func:`job_groups`,
    :func:`~fuzzygym.leaderboard.protocol.evaluate_sets`). The parent hands the groups out one
    at a time to the idle workers (:func:`next_group`: longest first, each where it ends first,
    a worker's set-ups counted, the others' running groups by their estimates less the seconds
    they have run), and offers the rest again whenever a worker is done. With
    ``reference=True``: run-all as it ran before the batches, for ``scripts/bench.py
    leaderboard`` to time against: one job at a time by the episode-by-episode protocol, in the
    jobs' order, through a spawn pool's ``imap_unordered``."""
    from tqdm import tqdm

    bar = tqdm(total=len(jobs), desc="evaluations", disable=not progress)
    seconds: dict[Group, tuple[int, float]] = {}
    if reference:
        _run_reference(jobs, store, workers, bar)
        bar.close()
        return seconds
    groups = job_groups(jobs)
    costs = {group: group_cost(group) for group in groups}

    def done(group, records, wall, plotted, worker=0) -> None:
        store.add_many(records)
        seconds[group] = (worker, wall)
        if traces is not None:
            traces.update({(group[0], group[1], label): trace for label, trace in plotted.items()})
        bar.set_postfix_str(f"{group[0]} on {group[1]} ({', '.join(group[2])})")
        bar.update(len(group[2]))

    if workers == 1:
        for group in sorted(groups, key=lambda g: -costs[g]):
            done(*evaluate_group(group))
        bar.close()
        return seconds
    pool = _Workers(min(workers, len(groups)), groups, costs)
    try:
        pool.run(done)
    finally:
        pool.close()
        bar.close()
    return seconds


class _Workers:
    """run-all's worker processes and the plan that hands them groups (:func:`run_jobs`)."""

    def __init__(self, n: int, groups: list[Group], costs: dict[Group, float]):
        import multiprocessing

        context = multiprocessing.get_context("spawn")
        self.costs, self.remaining = costs, list(groups)
        self.pipes: list[Any] = []
        self.processes: list[Any] = []
        self.setups: list[set[str]] = []
        self.busy: dict[int, tuple[Group, float]] = {}  # worker -> its group and when it was sent
        for _ in range(n):
            parent, child = context.Pipe()
            process = context.Process(target=run_all_worker, args=(child,), daemon=True)
            process.start()
            child.close()
            self.pipes.append(parent)
            self.processes.append(process)
            self.setups.append(set())

    def hand_out(self, k: int, group: Group | None) -> bool:
        if group is None:
            return False
        self.remaining.remove(group)
        self.setups[k].update(needs(group))
        self.pipes[k].send(group)
        self.busy[k] = (group, time.perf_counter())
        return True

    def left(self, j: int) -> float:
        """The estimated seconds left of worker ``j``'s group (0 if it is idle)."""
        if j not in self.busy:
            return 0.0
        group, sent = self.busy[j]
        return max(0.0, self.costs[group] - (time.perf_counter() - sent))

    def offer(self) -> None:
        """Hand the idle workers what the plan gives them, until it gives them nothing."""
        handed = True
        while handed and self.remaining:
            handed = False
            for k in range(len(self.pipes)):
                if k in self.busy or not self.remaining:
                    continue
                others = [(self.setups[j], self.left(j)) for j in range(len(self.pipes)) if j != k]
                handed |= self.hand_out(k, next_group(self.remaining, self.costs, self.setups[k], others))
        if self.remaining and not self.busy:  # the plan always gives an idle worker a group; never hang
            self.hand_out(0, max(self.remaining, key=lambda g: self.costs[g]))

    def run(self, done) -> None:
        """Until every group is evaluated: offer, wait for a worker, ``done(...)`` its result."""
        from multiprocessing.connection import Connection, wait

        self.offer()
        while self.busy:
            for ready in wait([self.pipes[k] for k in self.busy]):
                connection = cast(Connection, ready)
                k = self.pipes.index(connection)
                try:
                    ok, result = cast(tuple[bool, Any], connection.recv())
                except (EOFError, OSError):
                    raise RuntimeError(f"a run-all worker died evaluating {self.busy[k][0]}") from None
                del self.busy[k]
                if not ok:
                    raise result
                group, records, wall, plotted = result
                done(group, records, wall, plotted, k)
            self.offer()

    def close(self) -> None:
        for connection in self.pipes:
            try:
                connection.send(None)
            except (BrokenPipeError, OSError):
                pass
        for process in self.processes:
            process.join(timeout=10)
            if process.is_alive():
                process.terminate()


def _run_reference(jobs, store, workers: int, bar) -> None:

    results: Iterable[tuple[Any, list[Any]]]
    if workers == 1:
        results = map(evaluate_job_episodes, jobs)
    else:
        import multiprocessing

        pool = multiprocessing.get_context("spawn").Pool(workers)
        results = pool.imap_unordered(evaluate_job_episodes, jobs)
    for job, records in results:
        store.add_many(records)
        bar.set_postfix_str(f"{job[0]} on {job[1]} ({job[2]})")
        bar.update()
    if workers != 1:
        pool.close()
        pool.join()
