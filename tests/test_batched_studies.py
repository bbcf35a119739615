"""Studies asked in batches (``--batch K``): real Optuna samplers on real storages, the mirror of
:mod:`fuzzygym.tuners.batched` kept in step with the storage."""

import dataclasses
from collections import Counter

import optuna
import pytest
from optuna.storages import RDBStorage
from optuna.storages._cached_storage import _CachedStorage
from optuna.trial import TrialState

from fuzzygym.envs.tasks import get_task
from fuzzygym.tuners import TuneConfig, tune
from fuzzygym.tuners.budget import Budget, finished_trials
from fuzzygym.tuners.objective import CHECKPOINTS
from fuzzygym.tuners.optuna_internals import set_study_system_attr, study_system_attrs
from fuzzygym.tuners.sampling import make_sampler
from fuzzygym.tuners.storage import open_storage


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


def test_a_batched_study_resumed_on_postgresql_equals_one_run_straight_through(tmp_path, postgres_url):
    """The same on PostgreSQL, where a batch's ends and the sampler's state are one transaction."""

    def on_postgresql(name: str, **changes) -> TuneConfig:
        on_sqlite = config(tmp_path, "sqlite", **changes)
        return dataclasses.replace(on_sqlite, storage=postgres_url, study_name=name)

    straight = tune(on_postgresql("straight"))
    tune(on_postgresql("resumed", trials=8))
    resumed = tune(on_postgresql("resumed"))
    assert len(straight.get_trials()) == 12
    assert trials_of(resumed) == trials_of(straight)


def test_the_population_samplers_are_the_batched_ones():
    assert make_sampler("tpe", 0, 1, batch=4)._constant_liar
    assert not make_sampler("tpe", 0, 1)._constant_liar  # a sequential study is as before
    assert make_sampler("cmaes", 0, 1, batch=6)._popsize == 6
    assert isinstance(make_sampler("qmc", 0, 1), optuna.samplers.QMCSampler)


def test_a_batch_of_trials_is_reserved_in_one_transaction_drawn_into_another_and_ended_in_a_third(
    tmp_path, monkeypatch
):
    """Per batch, the storage gets the new trials reserved (running, counted against the budget)
    in one write transaction, their parameters and attributes once drawn in a second, and their
    ends in a third, with the sampler's state (saved once per batch).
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
    # storage behind it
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
    # Optuna's per-trial calls: only for the base set's enqueued trial, which Optuna creates;
    # its parameters go with the batch's others
    assert calls["create_new_trial"] == 1
    assert calls["set_trial_param"] == 0
    assert calls["set_trial_state_values"] == 1  # the enqueued trial taken to running
    # three more batches of four trials: a reservation, the parameters, and an ending with the
    # sampler's state each
    assert counts[1] - counts[0] <= 3 * 3, counts
    assert all(t.user_attrs["worker"] == 0 for t in trials)
    assert all("metrics" in t.user_attrs for t in trials if t.state == TrialState.COMPLETE)


def test_a_batched_study_stores_on_sqlite_what_optunas_own_calls_store_on_a_journal(tmp_path):
    """The one-transaction path (RDB storages) and Optuna's public per-trial calls (the journal)
    hold the same study: parameters, values, states, reports, attributes."""

    def stored(study: optuna.Study) -> list[tuple]:
        # a trial's CPU-seconds are a measurement, not a function of the study: present on both
        assert all(t.user_attrs["cpu_seconds"] >= 0 for t in study.get_trials())
        return [
            (
                t.number,
                t.state,
                t.params,
                t.distributions,
                t.values,
                t.intermediate_values,
                {k: v for k, v in t.user_attrs.items() if k != "cpu_seconds"},
                t.system_attrs,
            )
            for t in study.get_trials()
        ]

    on_sqlite = tune(config(tmp_path / "s", "sqlite", trials=12, batch=4))
    on_journal = tune(config(tmp_path / "j", "journal", trials=12, batch=4))
    assert stored(on_sqlite) == stored(on_journal)
    # the study's attributes too: the sampler's state, written with a batch's ends on SQLite
    assert on_sqlite.user_attrs == on_journal.user_attrs
    system = [study_system_attrs(study) for study in (on_sqlite, on_journal)]
    assert "fuzzygym.sampler.0" in system[0] and system[0] == system[1]


def test_without_optunas_rdb_internals_a_batched_sqlite_study_takes_the_public_calls(tmp_path, monkeypatch):
    """An Optuna that moved its RDB internals (fuzzygym.tuners.optuna_internals finds none) still
    runs a batched SQLite study, through the storage's public per-trial calls, to the same trials."""
    from fuzzygym.tuners import rdb_batch

    with_internals = tune(config(tmp_path / "a", "sqlite"))
    monkeypatch.setattr(rdb_batch, "RDBStorage", None)
    assert not rdb_batch.supports(optuna.storages.RDBStorage(f"sqlite:///{tmp_path / 'probe.db'}"))
    public = tune(config(tmp_path / "b", "sqlite"))
    assert trials_of(public) == trials_of(with_internals)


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
    # what each trial cost: a pruned one's episode ran to the checkpoint where it stopped, a
    # complete one's to its horizon (or where it left the region, after the last checkpoint)
    horizon = get_task("vpend-step").horizon_steps
    every = horizon // CHECKPOINTS
    for t in pruned:
        assert t.user_attrs["periods"] == max(t.intermediate_values) * every
    assert complete and all((CHECKPOINTS - 1) * every < t.user_attrs["periods"] <= horizon for t in complete)
    assert any(t.user_attrs["periods"] == horizon for t in complete)
    if batch > 1:  # a batch's CPU time is shared in proportion to its trials' periods
        batches = [[t for t in trials if t.number // batch == k] for k in range(len(trials) // batch)]
        mixed = next(b for b in batches if len({t.user_attrs["periods"] for t in b}) > 1)  # a pruned one
        ratios = [t.user_attrs["cpu_seconds"] / t.user_attrs["periods"] for t in mixed]
        assert max(ratios) == pytest.approx(min(ratios), rel=1e-9) and min(ratios) > 0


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


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_a_reserved_batch_takes_only_the_room_left_in_the_budget(tmp_path, backend, request):
    """A batch's trials are reserved running, without parameters, counted against the budget in
    the reserving transaction: finished, waiting and running trials hold their places, a failed
    one does not; what fits is numbered after the others, and the drawn parameters are written
    into it afterwards."""
    import datetime

    from fuzzygym.tuners import rdb_batch

    url = request.getfixturevalue("postgres_url") if backend == "postgresql" else f"sqlite:///{tmp_path}/r.db"
    storage = RDBStorage(url)
    study = _every_kind_of_trial(storage)  # 6 trials: 2 complete, pruned, failed, running, waiting
    sid = study._study_id
    reserved = rdb_batch.reserve_running_trials(storage, sid, 5, False, rdb_batch.Room(8))
    assert [number for _, number in reserved] == [6, 7, 8]  # 5 count, the failed trial does not
    assert rdb_batch.reserve_running_trials(storage, sid, 5, False, rdb_batch.Room(8)) == []
    assert len(storage.get_all_trials(sid)) == 9  # what found no room left no trace
    # a running trial started before ``running_since`` holds no place (a killed run's, on a
    # storage without heartbeats); without a room, the size asked
    later = datetime.datetime.now() + datetime.timedelta(hours=1)
    assert len(rdb_batch.reserve_running_trials(storage, sid, 9, False, rdb_batch.Room(9, later))) == 5
    earlier = datetime.datetime.now() - datetime.timedelta(hours=1)  # now all 9 running ones hold one
    assert len(rdb_batch.reserve_running_trials(storage, sid, 9, False, rdb_batch.Room(15, earlier))) == 2
    assert len(rdb_batch.reserve_running_trials(storage, sid, 2, False)) == 2

    ids = [trial_id for trial_id, _ in reserved]
    assert all(
        storage.get_trial(i).state == TrialState.RUNNING and not storage.get_trial(i).params for i in ids
    )
    distribution = optuna.distributions.FloatDistribution(-1, 1)
    templates = [
        optuna.trial.create_trial(
            state=TrialState.RUNNING,
            params={"x": x},
            distributions={"x": distribution},
            user_attrs={"worker": 1},
            system_attrs={"fuzzygym.k": [x]},
        )
        for x in (0.25, -0.5, 0.75)
    ]
    known: dict = {}
    rdb_batch.fill_running_trials(storage, ids, templates, known)
    assert known == {"x": distribution}  # looked up once (the study's own), then taken from here
    for trial_id, template in zip(ids, templates):
        trial = storage.get_trial(trial_id)
        assert (trial.params, trial.distributions, trial.user_attrs) == (
            template.params,
            template.distributions,
            template.user_attrs,
        )
        assert trial.system_attrs == template.system_attrs
    as_int = optuna.trial.create_trial(
        state=TrialState.RUNNING,
        params={"x": 2},
        distributions={"x": optuna.distributions.IntDistribution(0, 5)},
    )
    for looked_up in (None, known):  # "x" was a float in [-1, 1] in this study, read or known
        with pytest.raises(ValueError, match="different distribution kind"):
            rdb_batch.fill_running_trials(storage, ids[:1], [as_int], looked_up)
    with pytest.raises(ValueError, match="2 templates for 3 reserved trials"):
        rdb_batch.fill_running_trials(storage, ids, templates[:2])
    storage.set_trial_state_values(ids[0], TrialState.FAIL)
    with pytest.raises(optuna.exceptions.UpdateFinishedTrialError):
        rdb_batch.fill_running_trials(storage, ids[:1], templates[:1])


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_workers_reserving_at_once_never_take_more_than_the_budget(tmp_path, backend, request):
    """Four threads, each with its own storage (connections), reserve a batch of 3 on one study at
    the same moment, three rounds, on a budget of 20: the first round fits (12), the second has
    room for 8 of its 12, the third for none; they take exactly the budget between them. (With the
    count taken before the insert, outside its lock, 4 threads reserving until none was left took
    29 trials of a budget of 20 here.)"""
    import threading

    from fuzzygym.tuners import rdb_batch

    url = request.getfixturevalue("postgres_url") if backend == "postgresql" else f"sqlite:///{tmp_path}/w.db"
    sid = optuna.create_study(storage=RDBStorage(url), study_name="race")._study_id
    rounds = threading.Barrier(4)
    taken: list[list[list[int]]] = [[] for _ in range(4)]  # per thread, per round, the numbers
    errors: list[BaseException] = []

    def worker(k: int) -> None:
        try:
            storage = RDBStorage(url)
            for _ in range(3):
                rounds.wait()
                got = rdb_batch.reserve_running_trials(storage, sid, 3, False, rdb_batch.Room(20))
                taken[k].append([number for _, number in got])
        except BaseException as error:  # pragma: no cover - reported below
            errors.append(error)
            rounds.abort()

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors, errors
    assert [len(numbers[0]) for numbers in taken] == [3, 3, 3, 3]
    # one after another: 3, 3, then the 2 left, then none
    assert sorted(len(numbers[1]) for numbers in taken) == [0, 2, 3, 3]
    assert all(numbers[2] == [] for numbers in taken)
    assert sorted(n for per_round in taken for numbers in per_round for n in numbers) == list(range(20))
    assert len(RDBStorage(url).get_all_trials(sid)) == 20


@pytest.mark.parametrize("backend", ["sqlite", "journal"])
def test_a_batch_stopped_while_it_is_drawn_leaves_no_trial_running(tmp_path, backend):
    """Ctrl-C while the sampler draws a batch: the batch's trials (reserved on SQLite before the
    draw) end failed in the mirror and on the storage, so none holds a place in the budget."""
    from fuzzygym.tuners.batched import MirroredStudy
    from fuzzygym.tuners.storage import open_storage

    path = tmp_path / ("s.db" if backend == "sqlite" else "j.log")
    storage = open_storage(str(path) if backend == "sqlite" else f"journal:{path}")
    study = optuna.create_study(storage=storage, study_name="stopped")
    mirrored = MirroredStudy(study)
    drawn = []

    def suggest(trial):
        if len(drawn) == 2:
            raise KeyboardInterrupt
        drawn.append(trial.suggest_float("x", 0, 1))
        return {"x": drawn[-1]}

    with pytest.raises(KeyboardInterrupt):
        mirrored.ask_many(suggest, 4)
    states = [t.state for t in study.get_trials()]
    assert TrialState.RUNNING not in states
    assert states == ([TrialState.FAIL] * 4 if backend == "sqlite" else [])  # the journal writes once drawn
    assert [t.state for t in mirrored.mirror.get_trials()] == [TrialState.FAIL] * 3


def test_a_draw_that_outlasts_the_grace_period_keeps_its_reserved_trials(tmp_path):
    """The reserved trials beat while the sampler draws them: another worker looking for stale
    trials (as each does before its batch) 3.5 s into the draw, past a grace period of 2 s, leaves
    them running, and their parameters are written."""
    import time
    import warnings

    from fuzzygym.tuners import rdb_batch
    from fuzzygym.tuners.batched import MirroredStudy

    url = f"sqlite:///{tmp_path}/g.db"
    with warnings.catch_warnings():  # heartbeats are "experimental" in Optuna
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        storage = RDBStorage(url, heartbeat_interval=1, grace_period=2)
    study = optuna.create_study(storage=storage, study_name="slow")
    mirrored = MirroredStudy(study)
    other = optuna.load_study(study_name="slow", storage=RDBStorage(url))

    def suggest(trial):
        time.sleep(1.75)
        if trial.number == 1:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                optuna.storages.fail_stale_trials(study)
            assert rdb_batch.fail_unbeaten_trials(other._storage, other._study_id) == []
        return {"x": trial.suggest_float("x", 0, 1)}

    batch = mirrored.ask_many(suggest, 2)
    trials = study.get_trials()
    assert [t.state for t in trials] == [TrialState.RUNNING] * 2
    assert [t.params for t in trials] == [pending.params for pending in batch]


def test_a_batched_second_worker_runs_while_the_base_set_waits_for_worker_0(tmp_path):
    """Worker 0 alone takes enqueued trials. A batched worker 1 does not wait for it (a worker
    that waited began its first trial up to 0.4 s after worker 0, measured with two workers on
    PostgreSQL); it leaves the waiting trial its place in the budget, so the study still ends
    at exactly ``trials``."""
    import threading
    import time

    from fuzzygym.tuners import study as study_module

    cfg = config(tmp_path, "sqlite", trials=9, batch=4)
    study, _objective, parameters, base = study_module._prepare(cfg)
    study_module.enqueue_base_set(cfg, study, parameters, base)
    second = threading.Thread(target=study_module.run_trials, args=(cfg, 1), daemon=True)
    second.start()
    deadline = time.monotonic() + 300
    while finished_trials(study) < 8 and time.monotonic() < deadline and second.is_alive():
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


@pytest.mark.parametrize("storage", ["sqlite", "journal"])
def test_a_worker_saves_its_own_samplers_state_and_leaves_the_others(tmp_path, storage):
    """Each worker saves its sampler's random state in the study after every batch (its own key).
    Its mirror holds the other workers' keys as they were when it was made; a worker that
    compared them with the storage wrote that old copy back over the state the other worker
    had saved since (a resumed study's worker then restarted its sampler from there)."""
    import datetime

    from fuzzygym.tuners import study as study_module
    from fuzzygym.tuners.batched import MirroredStudy

    cfg = config(tmp_path, storage, trials=8, batch=4)
    study, objective, _, _ = study_module._prepare(cfg)
    set_study_system_attr(study, "fuzzygym.sampler.1", "worker 1's state when worker 0 started")
    mirrored = MirroredStudy(study, 0)
    set_study_system_attr(study, "fuzzygym.sampler.1", "worker 1's state after its next batch")
    budget = Budget(study, cfg.trials, datetime.datetime.now())
    study_module.run_batch_of_trials(mirrored, objective, budget, 4)
    saved = open_storage(cfg.storage).get_study_system_attrs(study._study_id)
    assert saved["fuzzygym.sampler.1"] == "worker 1's state after its next batch"
    assert saved["fuzzygym.sampler.0"] == study_system_attrs(mirrored.mirror)["fuzzygym.sampler.0"]
    assert not any(key.startswith("fuzzygym.sampler") for key in study.user_attrs)  # the dashboard's view
