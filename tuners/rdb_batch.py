"""A batch of trials written to an Optuna RDB storage (SQLite, PostgreSQL) in one transaction.

Optuna's RDB storage writes a trial one parameter at a time: for each parameter it looks the
trial up, looks for an earlier use of the name in the study (to check the distributions agree)
and flushes. Measured here (``scripts/bench.py tune``, the per-trial floor), creating one
13-parameter trial costs 27 ms on SQLite, more than the trial's batched rollouts; ending it
costs another transaction per attribute, report and value. A batched study knows the whole
batch at once, so it reserves the batch's trials in one transaction (counted against the
study's budget there, so that workers never draw more than it between them), writes their
parameters and attributes in a second once they are drawn, and ends them in a third (with the
study attributes the sampler keeps), through Optuna's own table models and its own
``*_without_commit`` helpers, with the same locking as Optuna's ``create_new_trial`` (the study
row ``FOR UPDATE``, the numbers counted after the insert) and the same checks (a parameter's
distribution against the study's earlier one, a trial updatable only while it runs).

:func:`supports` says whether a storage can take this path; other storages (journal, memory)
and Optuna versions without these internals take Optuna's public per-trial calls, which give the
same stored study.
"""

from __future__ import annotations

import datetime
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import optuna
import sqlalchemy
from optuna import distributions
from optuna.trial import FrozenTrial, TrialState

# Optuna's internals; without them (another Optuna) batches take the public calls
from fuzzygym.tuners.optuna_internals import RDBStorage
from fuzzygym.tuners.optuna_internals import create_scoped_session as _create_scoped_session
from fuzzygym.tuners.optuna_internals import rdb_models as models

_HELPERS = (
    "_set_trial_attr_without_commit",
    "_set_trial_intermediate_value_without_commit",
    "_set_trial_value_without_commit",
    "check_trial_is_updatable",
)


def backend(storage: optuna.storages.BaseStorage) -> Any:
    """The RDB storage behind ``storage`` (a study wraps it in Optuna's cache), or None."""
    inner = getattr(storage, "_backend", storage)
    if RDBStorage is None or not isinstance(inner, RDBStorage):
        return None
    if not all(hasattr(inner, name) for name in _HELPERS):
        return None
    return inner


def _rdb(storage: optuna.storages.BaseStorage) -> Any:
    rdb = backend(storage)
    if rdb is None:
        raise TypeError(f"{type(storage).__name__} is not an RDB storage that takes batches")
    return rdb


def supports(storage: optuna.storages.BaseStorage) -> bool:
    """Whether ``storage`` takes a batch in one transaction."""
    return backend(storage) is not None


@dataclass(frozen=True)
class Room:
    """What a batch may start: trials count toward a budget of ``limit`` when they are finished
    (complete, pruned), waiting (enqueued), or running — every running trial where
    ``running_since`` is ``None`` (a storage with heartbeats fails dead workers' trials), else
    those started since then (local time, as ``FrozenTrial.datetime_start``)."""

    limit: int
    running_since: datetime.datetime | None = None


def reserve_running_trials(
    storage: optuna.storages.BaseStorage,
    study_id: int,
    size: int,
    heartbeat: bool,
    room: Room | None = None,
) -> list[tuple[int, int]]:
    """Create up to ``size`` running trials without parameters yet, with a first heartbeat where
    ``heartbeat``, in one transaction; returns each one's ``(trial_id, number)`` in order.

    With ``room``, only as many as the budget still has room for beside the study's other
    trials, counted inside the transaction: two workers reserving at once (each its batch, then
    drawing its parameters) get at most the budget between them, never a trial to fail unrun.
    The trials are inserted before they are counted, as in Optuna's ``create_new_trial``: the
    insert takes the write lock on SQLite (which has no ``SELECT ... FOR UPDATE``), the study
    row's lock serialises PostgreSQL; what the count leaves no room for is deleted unwritten.
    :func:`fill_running_trials` then writes their parameters and attributes.
    """
    rdb = _rdb(storage)
    if size <= 0:
        return []
    with _create_scoped_session(rdb.scoped_session) as session:
        models.StudyModel.find_or_raise_by_id(study_id, session, for_update=True)
        now = datetime.datetime.now()
        trials = [
            models.TrialModel(study_id=study_id, number=None, state=TrialState.RUNNING, datetime_start=now)
            for _ in range(size)
        ]
        session.add_all(trials)
        session.flush()  # the ids, and the write lock, before anything is counted
        trials.sort(key=lambda t: t.trial_id)
        if room is not None:
            trial = models.TrialModel
            running = trial.state == TrialState.RUNNING
            if room.running_since is not None:
                running = running & (trial._datetime_start_utc >= _utc(room.running_since))
            counted = session.execute(
                sqlalchemy.select(sqlalchemy.func.count())
                .select_from(trial)
                .where(
                    trial.study_id == study_id,
                    trial.trial_id.notin_([t.trial_id for t in trials]),
                    trial.state.in_([TrialState.COMPLETE, TrialState.PRUNED, TrialState.WAITING]) | running,
                )
            ).scalar_one()
            keep = max(0, min(size, room.limit - counted))
            surplus = trials[keep:]
            for unwritten in surplus:  # one statement, not the ORM's delete with its cascades' reads
                session.expunge(unwritten)
            if surplus:
                session.execute(
                    sqlalchemy.delete(trial).where(trial.trial_id.in_([t.trial_id for t in surplus]))
                )
            trials = trials[:keep]
            if not trials:
                return []
        before = (
            session.query(models.TrialModel)
            .filter(models.TrialModel.study_id == study_id, models.TrialModel.trial_id < trials[0].trial_id)
            .count()
        )
        for rank, trial_model in enumerate(trials):
            trial_model.number = before + rank
        if heartbeat:
            _insert(session, models.TrialHeartbeatModel, [{"trial_id": t.trial_id} for t in trials])
        return [(t.trial_id, t.number) for t in trials]


def _utc(local: datetime.datetime) -> datetime.datetime:
    """A naive local time as the naive UTC the trials table stores (the inverse of :func:`_local`)."""
    return local.astimezone(datetime.UTC).replace(tzinfo=None)


def fill_running_trials(
    storage: optuna.storages.BaseStorage,
    trial_ids: Sequence[int],
    templates: Sequence[FrozenTrial],
    known: dict[str, distributions.BaseDistribution] | None = None,
) -> None:
    """Write each template's parameters, user and system attributes into the running trial of
    the same place in ``trial_ids`` (reserved by :func:`reserve_running_trials`), in one
    transaction.

    ``ValueError`` (Optuna's) if a parameter's distribution is incompatible with the study's
    earlier one, as ``set_trial_param`` raises; Optuna's ``UpdateFinishedTrialError`` if a trial no
    longer runs (another worker failed it as stale). Nothing is written then.

    ``known``: the study's earlier distribution of names already looked up (by an earlier call
    with the same dict), which this call takes instead of reading them again and fills in with
    the names it reads. The study's first distribution of a name never changes, and Optuna's
    compatibility (the same kind, ``log`` and choices) is an equivalence, so checking against
    the one looked up is checking against the study; the lookup reads every parameter row of
    the study, 12 ms a batch at 25 trials and 55 ms at 5,000 (measured on SQLite).
    """
    rdb = _rdb(storage)
    ids = list(trial_ids)
    if len(ids) != len(templates):
        raise ValueError(f"{len(templates)} templates for {len(ids)} reserved trials: one each")
    if not templates:
        return
    earlier = known if known is not None else {}
    names = sorted({name for template in templates for name in template.params} - set(earlier))
    with _create_scoped_session(rdb.scoped_session) as session:
        trial = models.TrialModel
        rows = session.execute(
            sqlalchemy.select(trial.trial_id, trial.study_id, trial.state)
            .where(trial.trial_id.in_(ids))
            .with_for_update()
        ).all()
        found = {trial_id: (study_id, state) for trial_id, study_id, state in rows}
        for trial_id in ids:
            if trial_id not in found:
                raise KeyError(f"no trial with id {trial_id}")  # as Optuna's find_or_raise_by_id
            rdb.check_trial_is_updatable(trial_id, found[trial_id][1])
        study_id = found[ids[0]][0]
        # The study's earlier distribution of each name: what Optuna checks per parameter.
        seen = dict(earlier)
        if names:
            recorded = (
                session.query(models.TrialParamModel.param_name, models.TrialParamModel.distribution_json)
                .join(models.TrialModel)
                .filter(models.TrialModel.study_id == study_id)
                .filter(models.TrialParamModel.param_name.in_(names))
                .distinct()
            )
            for name, distribution_json in recorded:
                seen.setdefault(name, distributions.json_to_distribution(distribution_json))
        for template in templates:
            for name, distribution in template.distributions.items():
                if name in seen:
                    distributions.check_distribution_compatibility(seen[name], distribution)
                else:
                    seen[name] = distribution
        params, user_attrs, system_attrs = [], [], []
        # per name, its last distribution and JSON: a batch's trials have the same ones (equal,
        # compared in a dict comparison; a distribution's hash and its JSON each took a third of
        # this call)
        texts: dict[str, tuple[distributions.BaseDistribution, str]] = {}
        for trial_id, template in zip(ids, templates):
            for name, value in template.params.items():
                distribution = template.distributions[name]
                if name not in texts or texts[name][0] != distribution:
                    texts[name] = (distribution, distributions.distribution_to_json(distribution))
                params.append(
                    {
                        "trial_id": trial_id,
                        "param_name": name,
                        "param_value": distribution.to_internal_repr(value),
                        "distribution_json": texts[name][1],
                    }
                )
            user_attrs += _attribute_rows(trial_id, template.user_attrs)
            system_attrs += _attribute_rows(trial_id, template.system_attrs)
        _insert(session, models.TrialParamModel, params)
        _insert(session, models.TrialUserAttributeModel, user_attrs)
        _insert(session, models.TrialSystemAttributeModel, system_attrs)
    if known is not None:  # written: the study now holds them
        known.update(seen)


def beat(storage: optuna.storages.BaseStorage, trial_ids: Sequence[int]) -> None:
    """Record a heartbeat of every trial in ``trial_ids`` (each has its first beat from
    :func:`reserve_running_trials`) in one statement, at the server's time as Optuna's
    ``record_heartbeat`` does."""
    rdb = _rdb(storage)
    with _create_scoped_session(rdb.scoped_session, True) as session:
        session.query(models.TrialHeartbeatModel).filter(
            models.TrialHeartbeatModel.trial_id.in_(list(trial_ids))
        ).update({models.TrialHeartbeatModel.heartbeat: sqlalchemy.func.now()}, synchronize_session=False)


def fail_unbeaten_trials(storage: optuna.storages.BaseStorage, study_id: int) -> list[int]:
    """Mark failed the study's running trials that never beat and started more than the
    storage's grace period ago; their ids. Optuna's ``fail_stale_trials`` passes over a trial
    with no heartbeat at all, but a process killed between creating its trial and the first
    beat of ``Study.optimize``'s heartbeat thread leaves exactly that: it would count as running
    for ever, and a resumed study whose budget it fills would wait for it for ever. A live
    process beats within milliseconds of creating its trial (this module's batches with the
    creation itself)."""
    rdb = _rdb(storage)
    grace = rdb.grace_period if rdb.grace_period is not None else 2 * (rdb.heartbeat_interval or 0)
    trial, beat = models.TrialModel, models.TrialHeartbeatModel
    with _create_scoped_session(rdb.scoped_session) as session:
        rows = session.execute(
            sqlalchemy.select(trial.trial_id, trial._datetime_start_utc)
            .outerjoin(beat, beat.trial_id == trial.trial_id)
            .where(trial.study_id == study_id, trial.state == TrialState.RUNNING, beat.trial_id.is_(None))
        ).all()
    now = datetime.datetime.now(datetime.UTC).replace(tzinfo=None)  # as datetime_start is stored
    failed = []
    for trial_id, start in rows:
        if start is not None and (now - start).total_seconds() > grace:
            try:
                if storage.set_trial_state_values(trial_id, state=TrialState.FAIL):
                    failed.append(trial_id)
            except optuna.exceptions.UpdateFinishedTrialError:
                pass  # another process ended it first
    return failed


@dataclass(frozen=True)
class TrialSummary:
    """A trial's number, state and, where it runs, its start (local time, as a ``FrozenTrial``
    gives it; ``None`` for a trial in any other state)."""

    number: int
    state: TrialState
    datetime_start: datetime.datetime | None


def trial_summaries(storage: optuna.storages.BaseStorage, study_id: int) -> list[TrialSummary]:
    """Every trial of the study, without its parameters and attributes: one light query where
    Optuna's read of the study would fetch whole trials (a batch of running ones each time)."""
    rdb = _rdb(storage)
    trial = models.TrialModel
    with _create_scoped_session(rdb.scoped_session) as session:
        rows = session.execute(
            sqlalchemy.select(trial.number, trial.state, trial._datetime_start_utc).where(
                trial.study_id == study_id
            )
        ).all()
    # A start is read only where a trial runs (the budget's question): converting every row's
    # took 80 % of the call, 31 ms at 5,000 trials.
    return [
        TrialSummary(number, state, _local(start) if state == TrialState.RUNNING else None)
        for number, state, start in rows
    ]


def trials_to_take_in(
    storage: optuna.storages.BaseStorage, study_id: int, known: set[int]
) -> tuple[list[FrozenTrial], list[int]]:
    """The study's ended trials (complete, pruned, failed) whose ids are not in ``known``, whole,
    and the ids of its waiting trials, in id order: what a mirror of the study lacks, without
    re-reading the trials it holds."""
    rdb = _rdb(storage)
    trial = models.TrialModel
    with _create_scoped_session(rdb.scoped_session) as session:
        rows = session.execute(
            sqlalchemy.select(trial.trial_id, trial.state)
            .where(trial.study_id == study_id)
            .order_by(trial.trial_id)
        ).all()
    ended = {TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL}
    new = [trial_id for trial_id, state in rows if state in ended and trial_id not in known]
    waiting = [trial_id for trial_id, state in rows if state == TrialState.WAITING]
    return read_trials(storage, new), waiting  # ended states are final: still ended now


_IDS_PER_QUERY = 900  # SQLite before 3.32 took at most 999 bound values a statement


def read_trials(storage: optuna.storages.BaseStorage, trial_ids: Sequence[int]) -> list[FrozenTrial]:
    """The trials of ``trial_ids``, whole, in id order: the ``FrozenTrial`` Optuna's storage builds
    of each, read with one plain query per table.

    Optuna's own read (``_get_trials``) cannot take an exact set of ids (it takes every later
    trial too: with two workers, the other's batch) and builds ORM objects on the way, about
    0.8 ms a trial on PostgreSQL; with two workers a mirror takes in a batch of the other's
    trials before each of its own (measured in ``scripts/bench.py tune``)."""
    rdb = _rdb(storage)
    ids = sorted(set(trial_ids))
    if len(ids) > _IDS_PER_QUERY:  # a resumed long study: within any database's limit on IN (...)
        return [
            t
            for start in range(0, len(ids), _IDS_PER_QUERY)
            for t in read_trials(storage, ids[start : start + _IDS_PER_QUERY])
        ]
    if not ids:
        return []
    trial = models.TrialModel
    parsed: dict[str, distributions.BaseDistribution] = {}  # a study has few distinct ones

    def distribution(text: str) -> distributions.BaseDistribution:
        if text not in parsed:
            parsed[text] = distributions.json_to_distribution(text)
        return parsed[text]

    def rows_of(session: Any, model: Any, *columns: Any) -> dict[int, list[Any]]:
        by_trial: dict[int, list[Any]] = {trial_id: [] for trial_id in ids}
        query = sqlalchemy.select(model.trial_id, *columns).where(model.trial_id.in_(ids))
        for row in session.execute(query):
            by_trial[row[0]].append(row[1:])
        return by_trial

    with _create_scoped_session(rdb.scoped_session) as session:
        heads = session.execute(
            sqlalchemy.select(
                trial.trial_id,
                trial.number,
                trial.state,
                trial._datetime_start_utc,
                trial._datetime_complete_utc,
            )
            .where(trial.trial_id.in_(ids))
            .order_by(trial.trial_id)
        ).all()
        param = models.TrialParamModel
        params = rows_of(
            session, param, param.param_id, param.param_name, param.param_value, param.distribution_json
        )
        value = models.TrialValueModel
        values = rows_of(session, value, value.objective, value.value, value.value_type)
        user = models.TrialUserAttributeModel
        user_attrs = rows_of(session, user, user.key, user.value_json)
        system = models.TrialSystemAttributeModel
        system_attrs = rows_of(session, system, system.key, system.value_json)
        report = models.TrialIntermediateValueModel
        reports = rows_of(
            session, report, report.step, report.intermediate_value, report.intermediate_value_type
        )
    trials = []
    for trial_id, number, state, start, complete in heads:
        objectives: list[float] | None = None
        if values[trial_id]:
            objectives = [0.0] * len(values[trial_id])
            for objective, stored, kind in values[trial_id]:
                objectives[objective] = models.TrialValueModel.stored_repr_to_value(stored, kind)
        ordered = sorted(params[trial_id])  # by param_id, as Optuna orders them
        trials.append(
            FrozenTrial(
                number=number,
                state=state,
                value=None,
                values=objectives,
                datetime_start=_local(start),
                datetime_complete=_local(complete),
                params={name: distribution(text).to_external_repr(v) for _, name, v, text in ordered},
                distributions={name: distribution(text) for _, name, _, text in ordered},
                user_attrs={key: json.loads(text) for key, text in user_attrs[trial_id]},
                system_attrs={key: json.loads(text) for key, text in system_attrs[trial_id]},
                intermediate_values={
                    step: models.TrialIntermediateValueModel.stored_repr_to_intermediate_value(v, kind)
                    for step, v, kind in reports[trial_id]
                },
                trial_id=trial_id,
            )
        )
    return trials


def _local(utc: datetime.datetime | None) -> datetime.datetime | None:
    """Optuna's conversion of a stored naive-UTC time to naive local time."""
    if utc is None:
        return None
    return utc.replace(tzinfo=datetime.UTC).astimezone().replace(tzinfo=None)


@dataclass
class Ending:
    """What a running trial's end writes: attributes set or changed while it ran, intermediate
    values to store, its final state and values."""

    trial_id: int
    state: TrialState
    values: Sequence[float] | None = None
    user_attrs: dict[str, Any] = field(default_factory=dict)
    system_attrs: dict[str, Any] = field(default_factory=dict)
    intermediate_values: dict[int, float] = field(default_factory=dict)


@dataclass
class StudyAttributes:
    """Study attributes to set, by key (the sampler's random state, QMC's sample counter)."""

    study_id: int
    user_attrs: dict[str, Any] = field(default_factory=dict)
    system_attrs: dict[str, Any] = field(default_factory=dict)


def end_trials(
    storage: optuna.storages.BaseStorage,
    endings: Sequence[Ending],
    study: StudyAttributes | None = None,
) -> None:
    """Write every ending, and ``study``'s attributes where given, in one transaction; a trial
    that no longer runs (a stale one that another worker failed) raises Optuna's
    ``UpdateFinishedTrialError``, as ``Study.tell`` does, and nothing of the batch is written.
    With the attributes in the same transaction, a study killed at any point holds its sampler's
    state as of the trials it holds ended."""
    rdb = _rdb(storage)
    if not endings:
        if study is not None and (study.user_attrs or study.system_attrs):
            with _create_scoped_session(rdb.scoped_session) as session:
                _set_study_attributes(session, study)
        return
    ids = [ending.trial_id for ending in endings]
    with _create_scoped_session(rdb.scoped_session) as session:
        states = dict(
            session.execute(
                sqlalchemy.select(models.TrialModel.trial_id, models.TrialModel.state)
                .where(models.TrialModel.trial_id.in_(ids))
                .with_for_update()
            ).all()
        )
        for trial_id in ids:
            if trial_id not in states:
                raise KeyError(f"no trial with id {trial_id}")  # as Optuna's find_or_raise_by_id
            rdb.check_trial_is_updatable(trial_id, states[trial_id])
        for model, attribute in (
            (models.TrialUserAttributeModel, "user_attrs"),
            (models.TrialSystemAttributeModel, "system_attrs"),
        ):
            rows = [row for e in endings for row in _attribute_rows(e.trial_id, getattr(e, attribute))]
            _replace(session, model, model.key, [(row["trial_id"], row["key"]) for row in rows], rows)
        reports: list[dict[str, Any]] = []
        for ending in endings:
            for step, report in ending.intermediate_values.items():
                stored, report_type = models.TrialIntermediateValueModel.intermediate_value_to_stored_repr(
                    report
                )
                reports.append(
                    {
                        "trial_id": ending.trial_id,
                        "step": step,
                        "intermediate_value": stored,
                        "intermediate_value_type": report_type,
                    }
                )
        intermediate = models.TrialIntermediateValueModel
        _replace(
            session, intermediate, intermediate.step, [(r["trial_id"], r["step"]) for r in reports], reports
        )
        values: list[dict[str, Any]] = []
        for ending in endings:
            for objective, value in enumerate(ending.values or ()):
                stored, value_type = models.TrialValueModel.value_to_stored_repr(value)
                values.append(
                    {
                        "trial_id": ending.trial_id,
                        "objective": objective,
                        "value": stored,
                        "value_type": value_type,
                    }
                )
        value_model = models.TrialValueModel
        _replace(
            session,
            value_model,
            value_model.objective,
            [(r["trial_id"], r["objective"]) for r in values],
            values,
        )
        now = datetime.datetime.now(datetime.UTC).replace(tzinfo=None)  # stored as naive UTC
        session.execute(
            sqlalchemy.update(models.TrialModel),
            [{"trial_id": e.trial_id, "state": e.state, "_datetime_complete_utc": now} for e in endings],
        )
        if study is not None:
            _set_study_attributes(session, study)


def _set_study_attributes(session: Any, study: StudyAttributes) -> None:
    """``study``'s attributes, each key's old row (if any) replaced, as Optuna's
    ``set_study_user_attr`` and ``set_study_system_attr`` set them one by one."""
    for model, attributes in (
        (models.StudyUserAttributeModel, study.user_attrs),
        (models.StudySystemAttributeModel, study.system_attrs),
    ):
        rows = [
            {"study_id": study.study_id, "key": key, "value_json": json.dumps(value)}
            for key, value in attributes.items()
        ]
        keys = [(study.study_id, key) for key in attributes]
        _replace(session, model, model.key, keys, rows, owner=model.study_id)


def _attribute_rows(trial_id: int, attributes: dict[str, Any]) -> list[dict[str, Any]]:
    return [
        {"trial_id": trial_id, "key": key, "value_json": json.dumps(value)}
        for key, value in attributes.items()
    ]


def _insert(session: Any, model: Any, rows: list[dict[str, Any]]) -> None:
    """The rows in one executemany into the model's table (nothing when there are none): a Core
    insert, the table's own column defaults, without the ORM's bulk-insert bookkeeping (a fifth
    of a batch's parameter write). Neither a hand-built multi-row ``VALUES`` list (compiled
    anew each time) nor SQLAlchemy's batching of them ("insertmanyvalues", asked for by
    ``RETURNING``) measured faster, on SQLite or PostgreSQL."""
    if rows:
        session.execute(sqlalchemy.insert(model.__table__), rows)


def _replace(
    session: Any,
    model: Any,
    column: Any,
    keys: list[tuple[int, Any]],
    rows: list[dict[str, Any]],
    owner: Any = None,
) -> None:
    """Set ``rows``, unique by ``(owner, column)`` (``owner``: the model's ``trial_id`` unless
    given): the old rows of those keys go first."""
    if not rows:
        return
    owner = model.trial_id if owner is None else owner
    session.execute(sqlalchemy.delete(model).where(sqlalchemy.tuple_(owner, column).in_(keys)))
    _insert(session, model, rows)


__all__ = [
    "Ending",
    "Room",
    "StudyAttributes",
    "TrialSummary",
    "backend",
    "beat",
    "end_trials",
    "fail_unbeaten_trials",
    "fill_running_trials",
    "read_trials",
    "reserve_running_trials",
    "supports",
    "trial_summaries",
    "trials_to_take_in",
]
