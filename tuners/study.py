"""A tuning study and its trial loop: the study opened on its storage (or resumed: the same
settings, refused naming the first that differs), the base set enqueued, and trials asked one at a
time or in batches (:func:`run_batch_of_trials`) until the budget holds.

A study's settings are its identity: they are stored with it (user attribute
``fuzzygym.settings``) and a resume with other settings is refused, naming the setting. The
sampler is seeded once, as a plain Optuna study's, and its random state is saved in the study
after every trial and restored on resume (:mod:`fuzzygym.tuners.sampling`), so that a study
stopped between batches and resumed gives the same finished trials as one run straight through.
The configuration is :mod:`fuzzygym.tuners.config`, the budget :mod:`fuzzygym.tuners.budget`,
Ctrl-C :mod:`fuzzygym.tuners.interrupts`, and running it, with worker processes,
:mod:`fuzzygym.tuners.run`.
"""

from __future__ import annotations

import dataclasses
import datetime
import math
import time
import warnings
from collections.abc import Mapping, Sequence

import optuna
from optuna.trial import TrialState

from fuzzygym.controllers.base import Parameter
from fuzzygym.tuners.batched import MirroredStudy, Outcome, Pending
from fuzzygym.tuners.budget import FINISHED, Budget, OverBudget, finished_trials
from fuzzygym.tuners.config import SETTINGS_KEY, TuneConfig, describe_difference
from fuzzygym.tuners.interrupts import STOP
from fuzzygym.tuners.objective import (
    BOARD_SCORES,
    SET_SCORES,
    Objective,
    split_cpu,
)
from fuzzygym.tuners.pruner import LatestMedianPruner
from fuzzygym.tuners.sampling import ResumableSampler
from fuzzygym.tuners.storage import open_storage

BASE_TRIAL_KEY = "set"  # user attribute of the enqueued base-set trial


# --- Ctrl-C -------------------------------------------------------------------------------------


# --- the study ----------------------------------------------------------------------------------


def open_study(
    config: TuneConfig,
    storage: optuna.storages.BaseStorage,
    settings: dict,
    worker: int = 0,
) -> optuna.Study:
    """Create the study, or load it if its stored settings are ``settings``; ``ValueError``
    names the first setting that differs."""
    name = config.name()
    n_objectives = len(config.cost_texts())
    try:
        study_id = storage.get_study_id_from_name(name)
    except KeyError:
        study_id = None
    where = f"study {name!r} on {config.storage}"
    if study_id is not None:
        stored = storage.get_study_user_attrs(study_id).get(SETTINGS_KEY)
        if stored is None:
            holds = len(storage.get_all_trials(study_id, deepcopy=False))
            if holds or len(storage.get_study_directions(study_id)) != n_objectives:
                raise ValueError(
                    f"{where} holds {holds} trial(s) but no record of its settings (made by an older"
                    " tune.py or another tool); choose another --study-name"
                )
        else:
            if config.population is None and "population" in stored and "population" in settings:
                settings = {**settings, "population": stored["population"]}  # a resume with more trials
            for key in [*settings, *(k for k in stored if k not in settings)]:
                if stored.get(key) != settings.get(key):
                    difference = describe_difference(key, stored.get(key), settings.get(key))
                    raise ValueError(
                        f"{where} was made with other settings ({difference});"
                        " repeat the study's settings to resume it, or choose another --study-name"
                    )
    study = optuna.create_study(
        study_name=name,
        storage=storage,
        sampler=ResumableSampler(
            config.sampler, config.seed, n_objectives, worker, config.batch or 1, settings.get("population")
        ),
        pruner=LatestMedianPruner(n_startup_trials=5, n_warmup_steps=2),
        directions=["minimize"] * n_objectives,
        load_if_exists=True,
    )
    if SETTINGS_KEY not in study.user_attrs:
        study.set_user_attr(SETTINGS_KEY, settings)
    if study.metric_names is None:  # what Optuna's plots and the dashboard call each value
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            study.set_metric_names(metric_names(config.cost_texts()))
    return study


def metric_names(costs: Sequence[str]) -> list[str]:
    """Each objective as its value is named: the metric or weighted sum as written, a board's
    score as the cost it is told as (``1 - v2``)."""
    boards = {*BOARD_SCORES, *SET_SCORES}
    return [f"1 - {text}" if text in boards else text for text in costs]


def inside(parameters: list[Parameter], values: Mapping[str, float]) -> bool:
    """Whether ``values`` lies in the search ranges (so a trial may propose it)."""
    return all(p.low <= values[p.name] <= p.high for p in parameters)


def with_batch(config: TuneConfig, storage: optuna.storages.BaseStorage) -> TuneConfig:
    """``config`` with its batch settled: the command's, else the stored study's on ``storage``
    (absent: 1), else :meth:`TuneConfig.auto_batch` for a new study."""
    if config.batch is not None:
        return config
    try:
        study_id = storage.get_study_id_from_name(config.name())
    except KeyError:
        return dataclasses.replace(config, batch=config.auto_batch())
    stored = storage.get_study_user_attrs(study_id).get(SETTINGS_KEY) or {}
    return dataclasses.replace(config, batch=int(stored.get("batch", 1)))


def batch_of(config: TuneConfig, study: optuna.Study) -> TuneConfig:
    """``config`` with the batch of ``study``, opened by :func:`_prepare`, which stored it."""
    if config.batch is not None:
        return config
    return dataclasses.replace(config, batch=int(study.user_attrs[SETTINGS_KEY].get("batch", 1)))


def _prepare(config: TuneConfig, worker: int = 0) -> tuple[optuna.Study, Objective, list[Parameter], dict]:
    task, parameters, fixed, costs = config.validate()  # before the storage is opened (and created)
    storage = open_storage(config.storage)
    config = with_batch(config, storage)
    base = config.base_set(task)
    study = open_study(config, storage, config.settings(task, parameters, base), worker)
    scenarios = config.robust_worlds(task)
    objective = Objective(
        config.controller,
        task,
        parameters,
        fixed,
        costs,
        scenarios,
        config.aggregate,
        config.seed,
        worker,
        config.parsed_constraints(),
        config.resolved_failure_cost(task, costs),
    )
    return study, objective, parameters, base


def run_trials(
    config: TuneConfig,
    worker: int = 0,
    progress: bool | None = None,
    run_started: datetime.datetime | None = None,
    prepared: tuple[optuna.Study, Objective] | None = None,
    workers: int = 1,
) -> optuna.Study:
    """Run this process's share of the study until it holds ``config.trials`` finished trials
    (or the timeout passes, or Ctrl-C stops it); ``workers``: the processes sharing the study,
    which split its last batches between them (:func:`batch_size`)."""
    study, objective = prepared or _prepare(config, worker)[:2]
    config = batch_of(config, study)
    budget = Budget(study, config.trials, run_started or datetime.datetime.now())
    objective.guard = budget.check
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    deadline = time.monotonic() + config.timeout if config.timeout else math.inf
    show = config.progress if progress is None else progress
    mirrored: MirroredStudy | None = None
    from tqdm import tqdm

    with tqdm(total=config.trials, desc=study.study_name, disable=not show) as bar:
        while not STOP.is_set() and time.monotonic() < deadline:
            finished, running, waiting = budget.counts()
            bar.n = min(finished, config.trials)
            bar.refresh()
            if finished >= config.trials:
                break
            # Worker 0 alone runs the enqueued trials: on SQLite (no SELECT ... FOR UPDATE) two
            # workers can both pop the same waiting trial, and the second to finish it dies on
            # "Cannot tell a COMPLETE trial" (seen with two workers on a loaded machine). Optuna's
            # ask would pop one, so a sequential worker waits while there are any; a batched
            # worker's mirror never takes them (MirroredStudy.sync), so it leaves them their
            # place in the budget and goes on.
            ahead = waiting if worker != 0 else 0
            if finished + running + ahead >= config.trials:
                time.sleep(0.2)  # the last trials are running elsewhere; one may still fail
                continue
            if ahead and (config.batch or 1) == 1:
                time.sleep(0.2)
                continue
            if (config.batch or 1) > 1:
                mirrored = mirrored or MirroredStudy(study, worker)
                size = batch_size(config.batch or 1, config.trials - finished - running - ahead, workers)
                run_batch_of_trials(mirrored, objective, budget, size)
            else:
                study.optimize(objective, n_trials=1, catch=(OverBudget,), gc_after_trial=False)
        bar.n = min(finished_trials(study), config.trials)
        bar.refresh()
    return study


def batch_size(batch: int, remaining: int, workers: int) -> int:
    """The trials of a worker's next batch when ``remaining`` trials of the budget are still to
    start and ``workers`` processes share the study: a whole batch while each worker has one
    left, then an equal share of what is left (at least ``batch / workers``, so the study ends in
    one round of shares rather than ever smaller batches). Without the shares, two workers near
    the end each asked a whole batch: one ran the last batch alone while the other's was failed
    over the budget (25 of 325 trials on PostgreSQL, about a tenth of the two workers' span);
    now that an RDB storage reserves a batch within the budget, the other would sit idle
    instead."""
    if remaining >= workers * batch:
        return batch
    share = max(math.ceil(remaining / workers), math.ceil(batch / workers))
    return min(batch, remaining, share)


def run_batch_of_trials(mirrored: MirroredStudy, objective: Objective, budget: Budget, size: int) -> None:
    """Ask ``size`` trials of the mirrored study (fewer where the storage finds less room in the
    budget: :meth:`MirroredStudy.ask_many`), evaluate their parameter sets as one batched
    rollout (:func:`fuzzygym.tuners.objective.evaluate_many`, which prunes a single-objective
    trial at the checkpoints of its episodes as the study's pruner decides) and tell each its
    outcome as ``study.optimize`` would have recorded it: over-budget and aborted trials failed,
    a failed single-objective trial pruned with its reason. Ctrl-C twice aborts the whole batch. Every
    trial of the batch beats while it runs, so a killed worker's batch is marked failed. Each
    evaluated trial records its control periods and its share of the batch's CPU time, from the
    draw to the results (:meth:`Objective.record_cost`, :func:`~fuzzygym.tuners.objective.split_cpu`;
    the write of the batch's ends comes after and is in none)."""
    start = time.process_time()
    mirrored.sync()
    asked = mirrored.ask_many(lambda trial: objective.begin(trial, guard=False), size, budget.room())
    batch: list[Pending] = []
    over_budget: list[Outcome] = []
    # an RDB storage reserved the batch within the budget; on the others, trials that another
    # worker's batch overtook while this one was drawn find it filled
    numbers = [pending.number for pending in asked]
    overs = [False] * len(asked) if mirrored.reserves_within_budget else budget.over(numbers)
    for pending, over in zip(asked, overs):
        if over:
            pending.trial.set_user_attr("over_budget", True)
            over_budget.append((pending, None, TrialState.FAIL))
        else:
            batch.append(pending)
    mirrored.tell_many(over_budget)
    if batch:

        def prune(i: int, value: float, step: int) -> bool:
            batch[i].trial.report(value, step)
            return batch[i].trial.should_prune()

        try:
            with mirrored.heartbeats([pending.storage_id for pending in batch]):
                results, periods = objective.evaluate_sets([pending.params for pending in batch], prune)
        except BaseException:
            mirrored.tell_many([(pending, None, TrialState.FAIL) for pending in batch])
            raise
        shares = split_cpu(time.process_time() - start, periods)
        outcomes: list[Outcome] = []
        for pending, result, spent, share in zip(batch, results, periods, shares):
            objective.record_cost(pending.trial, spent, share)
            try:
                if isinstance(result, optuna.TrialPruned):
                    raise result
                outcomes.append((pending, objective.finish(pending.trial, result), None))
            except optuna.TrialPruned:
                outcomes.append((pending, None, TrialState.PRUNED))
        mirrored.tell_many(outcomes, save_study_attributes=True)
    else:
        mirrored.save_study_attributes()


def enqueue_base_set(
    config: TuneConfig, study: optuna.Study, parameters: list[Parameter], base: Mapping[str, float]
) -> None:
    """The base set as the study's next trial (again, if an interrupted run lost it), so that the
    tuned result is never worse than it; outside the ranges it is not tried (summarize still
    compares)."""
    present = [
        t
        for t in study.get_trials(deepcopy=False, states=(*FINISHED, TrialState.WAITING))
        if BASE_TRIAL_KEY in t.user_attrs
    ]
    if not present and inside(parameters, base) and finished_trials(study) < config.trials:
        study.enqueue_trial(
            {p.name: base[p.name] for p in parameters}, user_attrs={BASE_TRIAL_KEY: config.base_params}
        )
