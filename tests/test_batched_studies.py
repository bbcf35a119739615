"""Studies asked in batches (``--batch K``): real Optuna samplers on real storages, the mirror of
:mod:`fuzzygym.tuners.batched` kept in step with the storage."""

import dataclasses
from collections import Counter

import optuna
import pytest
from optuna.storages import RDBStorage
from optuna.storages._cached_storage import _CachedStorage
from optuna.trial import TrialState

from fuzzygym.tuners import TuneConfig, tune
from fuzzygym.tuners.objective import CHECKPOINTS
from fuzzygym.tuners.study import make_sampler


def config(tmp_path, storage: str, **changes) -> TuneConfig:
    values = dict(task="hpend-step", controller="fpd", trials=12, batch=4, seed=3, progress=False)
    spec = f"journal:{tmp_path / 'study.log'}" if storage == "journal" else str(tmp_path / "study.db")
    return TuneConfig(storage=spec, **{**values, **changes})


def trials_of(study: optuna.Study) -> list[tuple]:
    return [(t.state, t.params, t.value, t.intermediate_values) for t in study.get_trials()]


@pytest.mark.parametrize("storage", ["sqlite", "journal"])
@pytest.mark.parametrize("sampler", ["tpe", "cmaes", "qmc"])
def test_a_batched_study_stopped_between_batches_and_resumed_equals_one_run_straight_through(
    tmp_path, sampler, storage
):
    """The population samplers (TPE with a constant liar, CMA-ES one generation per batch, QMC
    counting its points in the study) take up where they stopped: their state lives in the
    study, not in the process."""
    straight = tune(config(tmp_path / "a", storage, sampler=sampler))
    tune(config(tmp_path / "b", storage, sampler=sampler, trials=8))
    resumed = tune(config(tmp_path / "b", storage, sampler=sampler))  # a new mirror and sampler
    assert len(straight.get_trials()) == 12
    assert trials_of(resumed) == trials_of(straight)
    again = tune(config(tmp_path / "c", storage, sampler=sampler))
    assert trials_of(again) == trials_of(straight)  # the same seed, the same study


def test_the_population_samplers_are_the_batched_ones():
    assert make_sampler("tpe", 0, 1, batch=4)._constant_liar
    assert not make_sampler("tpe", 0, 1)._constant_liar  # a sequential study is as before
    assert make_sampler("cmaes", 0, 1, batch=6)._popsize == 6
    assert isinstance(make_sampler("qmc", 0, 1), optuna.samplers.QMCSampler)


def test_a_batch_of_trials_is_written_in_one_transaction_and_ended_in_another(tmp_path, monkeypatch):
    """Per batch, the storage gets the new trials with their parameters and attributes in one
    write transaction and their ends in another; the sampler's state is saved once per batch.
    Counted on SQLite itself: transactions of this thread that wrote something (the heartbeat
    thread beats on its own clock)."""
    import threading

    from sqlalchemy import event
    from sqlalchemy.engine import Engine

    main = threading.get_ident()
    wrote: dict[int, bool] = {}
    writes = Counter()

    def statement(conn, cursor, sql, parameters, context, executemany):
        if threading.get_ident() == main and sql.lstrip().split(" ", 1)[0].upper() in (
            "INSERT",
            "UPDATE",
            "DELETE",
        ):
            wrote[id(conn)] = True

    def commit(conn):
        if wrote.pop(id(conn), False):
            writes["transactions"] += 1

    event.listen(Engine, "before_cursor_execute", statement)
    event.listen(Engine, "commit", commit)
    calls: Counter = Counter()
    # counted on Optuna's cache, the storage a study of an RDB URL talks to, and on the RDB
    # storage behind it (the enqueued trial's parameters go past the cache)
    for cls, method in (
        (_CachedStorage, "create_new_trial"),
        (RDBStorage, "set_trial_param"),
        (_CachedStorage, "set_trial_param"),
        (_CachedStorage, "set_trial_state_values"),
    ):
        original = getattr(cls, method)

        def counted(self, *args, _original=original, _name=method, **kwargs):
            calls[_name] += 1
            return _original(self, *args, **kwargs)

        monkeypatch.setattr(cls, method, counted)
    try:
        counts = []
        for trials in (12, 24):
            writes.clear()
            calls.clear()
            study = tune(config(tmp_path / str(trials), "sqlite", trials=trials, batch=4))
            counts.append(writes["transactions"])
            assert len(study.get_trials()) == trials
    finally:
        event.remove(Engine, "before_cursor_execute", statement)
        event.remove(Engine, "commit", commit)
    trials = study.get_trials()
    assert trials[0].user_attrs.get("set") == "paper"
    # Optuna's per-trial calls: only for the base set's enqueued trial, which Optuna creates
    assert calls["create_new_trial"] == 1
    assert calls["set_trial_param"] == len(trials[0].params)
    assert calls["set_trial_state_values"] == 1  # the enqueued trial taken to running
    # three more batches of four trials: a creation, an ending and the sampler's state each
    assert counts[1] - counts[0] <= 3 * 3, counts
    assert all(t.user_attrs["worker"] == 0 for t in trials)
    assert all("metrics" in t.user_attrs for t in trials if t.state == TrialState.COMPLETE)


def test_a_batched_study_stores_on_sqlite_what_optunas_own_calls_store_on_a_journal(tmp_path):
    """The one-transaction path (RDB storages) and Optuna's public per-trial calls (the journal)
    hold the same study: parameters, values, states, reports, attributes."""

    def stored(study: optuna.Study) -> list[tuple]:
        return [
            (
                t.number,
                t.state,
                t.params,
                t.distributions,
                t.values,
                t.intermediate_values,
                t.user_attrs,
                t.system_attrs,
            )
            for t in study.get_trials()
        ]

    on_sqlite = tune(config(tmp_path / "s", "sqlite", trials=12, batch=4))
    on_journal = tune(config(tmp_path / "j", "journal", trials=12, batch=4))
    assert stored(on_sqlite) == stored(on_journal)


def test_a_resume_with_another_batch_size_is_refused_naming_it(tmp_path):
    first = config(tmp_path, "sqlite", trials=4)
    tune(first)
    for batch in (8, 1):
        with pytest.raises(ValueError, match="--batch") as refused:
            tune(dataclasses.replace(first, trials=8, batch=batch))
        assert f"asked 4 at a time, this command {batch}" in str(refused.value)
    one_by_one = dataclasses.replace(first, batch=1, study_name="sequential")
    tune(one_by_one)
    with pytest.raises(ValueError, match="asked 1 at a time, this command 4"):
        tune(dataclasses.replace(one_by_one, trials=8, batch=4))


def test_a_batched_study_keeps_an_exact_budget_and_a_failed_trial_goes_on(tmp_path):
    """Random sets of fpid on dr106-step diverge now and then: each is recorded with its reason,
    and the study still ends with exactly its budget of finished trials."""
    study = tune(
        TuneConfig(
            task="dr106-step",
            controller="fpid",
            trials=10,
            batch=4,
            sampler="random",
            seed=1,
            storage=str(tmp_path / "s.db"),
            progress=False,
        )
    )
    states = Counter(t.state for t in study.get_trials())
    assert states[TrialState.COMPLETE] + states[TrialState.PRUNED] == 10
    assert states[TrialState.RUNNING] == states[TrialState.WAITING] == 0
    failed = [t for t in study.get_trials() if "failure" in t.user_attrs]
    assert all("diverged" in t.user_attrs["failure"] for t in failed)


@pytest.mark.parametrize("batch", [1, 6])
def test_a_study_prunes_on_partial_costs_sequential_or_in_batches(tmp_path, batch):
    """ITAE only grows, so at each checkpoint of a trial's episode (of a batch's episodes) a
    trial already worse than the median of the completed ones at that checkpoint stops there,
    pruned, with its partial cost as its value. (With Optuna's MedianPruner, which compares a
    trial's best = first report, none ever was.)"""
    study = tune(
        TuneConfig(
            task="vpend-step",
            controller="fpd",
            trials=24,
            batch=batch,
            sampler="random",
            seed=2,
            storage=str(tmp_path / "s.db"),
            progress=False,
        )
    )
    trials = study.get_trials()
    pruned = [t for t in trials if t.state == TrialState.PRUNED and "failure" not in t.user_attrs]
    assert pruned and all(t.number >= max(batch, 5) for t in pruned)  # 5 completed before any
    for t in pruned:
        assert t.value == t.intermediate_values[max(t.intermediate_values)]
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    # the pruner's reads are stored: one per checkpoint before the horizon, as run_episode's
    assert all(sorted(t.intermediate_values) == list(range(1, CHECKPOINTS)) for t in complete)


def _every_kind_of_trial(storage) -> optuna.Study:
    """A study on ``storage`` holding each state, value kind and attribute a trial can carry."""
    study = optuna.create_study(storage=storage, study_name="kinds")

    def suggest(trial):
        trial.suggest_float("x", -1, 1)
        trial.suggest_float("scale", 0.1, 10, log=True)
        trial.suggest_int("n", 1, 9)
        trial.suggest_categorical("rule", ["min", "prod"])

    for state, value in (
        (TrialState.COMPLETE, 0.25),
        (TrialState.COMPLETE, float("inf")),
        (TrialState.PRUNED, None),
        (TrialState.FAIL, None),
        (None, None),  # left running
    ):
        trial = study.ask()
        suggest(trial)
        trial.set_user_attr("metrics", {"ise": 0.5, "success": 1.0})
        trial.storage.set_trial_system_attr(trial._trial_id, "constraints", [0.0, -1.5])
        trial.report(3.5, 0)
        trial.report(float("-inf"), 4)
        if state is not None:
            study.tell(trial, value, state=state)
    study.enqueue_trial({"x": 0.5}, user_attrs={"set": "paper"})  # waiting
    return study


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_the_batched_path_reads_a_trial_as_optunas_storage_builds_it(tmp_path, backend, request):
    """``rdb_batch.read_trials`` (how a mirror takes in the trials other workers ended) gives the
    ``FrozenTrial`` of Optuna's own read, field for field, for every state and value kind."""
    from fuzzygym.tuners import rdb_batch

    url = request.getfixturevalue("postgres_url") if backend == "postgresql" else f"sqlite:///{tmp_path}/k.db"
    storage = RDBStorage(url)
    study = _every_kind_of_trial(storage)
    optunas = storage.get_all_trials(study._study_id)
    ids = [t._trial_id for t in optunas]
    assert len({t.state for t in optunas}) == 5
    assert rdb_batch.read_trials(storage, list(reversed(ids))) == optunas  # in id order
    assert rdb_batch.read_trials(storage, ids[1:3]) == optunas[1:3]  # exactly the ids asked
    assert rdb_batch.read_trials(storage, []) == []


def test_a_batched_second_worker_runs_while_the_base_set_waits_for_worker_0(tmp_path):
    """Worker 0 alone takes enqueued trials. A batched worker 1 does not wait for it (a worker
    that waited began its first trial up to 0.4 s after worker 0, measured with two workers on
    PostgreSQL); it leaves the waiting trial its place in the budget, so the study still ends
    at exactly ``trials``."""
    import threading
    import time

    from fuzzygym.tuners import study as study_module

    cfg = config(tmp_path, "sqlite", trials=9, batch=4)
    study, objective, parameters, base = study_module._prepare(cfg)
    study_module.enqueue_base_set(cfg, study, parameters, base)
    second = threading.Thread(target=study_module.run_trials, args=(cfg, 1), daemon=True)
    second.start()
    deadline = time.monotonic() + 300
    while study_module.finished_trials(study) < 8 and time.monotonic() < deadline and second.is_alive():
        time.sleep(0.1)
    before = study.get_trials()
    assert sum(t.state in (TrialState.COMPLETE, TrialState.PRUNED) for t in before) == 8
    assert [t.state for t in before if t.user_attrs.get("set") == "paper"] == [TrialState.WAITING]
    study_module.run_trials(cfg, 0)  # takes the base set: the ninth trial
    second.join(timeout=60)
    assert not second.is_alive()
    trials = study.get_trials()
    assert all(t.state in (TrialState.COMPLETE, TrialState.PRUNED) for t in trials)
    assert len(trials) == 9
    assert {t.user_attrs["worker"] for t in trials if t.user_attrs.get("set") != "paper"} == {1}
    assert [t.user_attrs["worker"] for t in trials if t.user_attrs.get("set") == "paper"] == [0]


def test_a_workers_warm_up_leaves_its_study_as_it_would_have_run(tmp_path):
    """A worker process evaluates its base set once before its first trial (numba's cache loads
    there, not inside a trial); nothing of it reaches the study or the trials' numbers."""
    from fuzzygym.tuners import study as study_module

    straight = tune(config(tmp_path / "a", "sqlite"))
    cfg = config(tmp_path / "b", "sqlite")
    study, objective, parameters, base = study_module._prepare(cfg)
    study_module.enqueue_base_set(cfg, study, parameters, base)
    for batched in (True, False):
        objective.warm_up(base, batched=batched)
    assert len(study.get_trials()) == 1  # the waiting base set alone
    warmed = study_module.run_trials(cfg, prepared=(study, objective))
    assert trials_of(warmed) == trials_of(straight)
