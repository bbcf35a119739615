"""Studies in batches: trials asked together, evaluated as one batched rollout, told together.

Optuna's own ask/tell on an RDB storage costs, per trial, one write per parameter, and every
time the sampler looks at the study it re-reads every running trial; with a batch of trials
running, the re-reads alone cost more than the rollouts (measured in ``scripts/bench.py tune``).
So a batched run keeps a *mirror* of the study in this process — an Optuna study on
:class:`~optuna.storages.InMemoryStorage` with the study's own sampler and pruner objects — where
the trials are asked, pruned and told through Optuna's ask/tell, and the study's storage
receives what Optuna needs of each trial:

1. the trial, reserved running before its parameters are drawn — on an RDB storage a batch of
   them in one write that counts them against the budget beside the other workers' trials — and
   then its parameters and attributes in one write (so other workers, the trial budget and
   optuna-dashboard see it run, and the heartbeat marks it failed if this process dies);
2. when it ends, the attributes set while it ran (metrics, constraints, the sampler's), its
   intermediate values where something reads them — all of a completed trial's (the pruner
   compares later trials with them), only the last of a pruned one's (TPE ranks pruned trials
   by it) — and its state and values;
3. once per batch, with the batch's ends (on an RDB storage in their transaction), the
   sampler's random state and the study attributes samplers keep (QMC's sample counter), so
   that a study stopped and resumed repeats the run straight through.

Before each batch the mirror takes in the trials that other workers (or earlier runs) finished,
so every sampler sees the whole study. Trials are told in the order they were asked; with one
worker a batched study is as repeatable as a sequential one: same seed and batch size, same
trials (test).
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import optuna
from optuna.storages import InMemoryStorage
from optuna.trial import FrozenTrial, TrialState

from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners import rdb_batch

FINISHED_OR_FAILED = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)


@dataclass
class Pending:
    """A trial of the batch: its mirror trial, its id on the study's storage, its number there
    and the parameter set it evaluates."""

    trial: optuna.Trial
    storage_id: int
    number: int
    params: dict[str, Any]
    written: FrozenTrial  # what the storage holds of it so far


# A trial's end as ``Study.tell`` takes it: the pending trial, its value(s), its state.
Outcome = tuple[Pending, float | Sequence[float] | None, TrialState | None]


class MirroredStudy:
    """``study`` (on its storage) with a mirror in this process that its sampler and pruner
    work on; :meth:`ask` and :meth:`tell` keep the two in step."""

    def __init__(self, study: optuna.Study, worker: int = 0):
        self.study, self.worker = study, worker
        self.storage, self.study_id = internals.storage_of(study), internals.study_id(study)
        self.mirror = optuna.create_study(
            storage=InMemoryStorage(),
            sampler=study.sampler,
            pruner=study.pruner,
            directions=study.directions,
        )
        # what the storage held of the study's attributes when read, and what this process wrote
        # since: the attributes to write are those the mirror changed from these, never another
        # worker's (its sampler state, saved while the copy here stays as it was read)
        self._study_user_attrs = dict(self.storage.get_study_user_attrs(self.study_id))
        for key, value in self._study_user_attrs.items():
            self.mirror.set_user_attr(key, value)
        self._study_system_attrs = dict(self.storage.get_study_system_attrs(self.study_id))
        for key, value in self._study_system_attrs.items():
            internals.set_study_system_attr(self.mirror, key, value)
        self._known: set[int] = set()  # storage ids of the trials the mirror holds
        self._distributions: dict[str, Any] = {}  # the study's, as rdb_batch looked them up
        self._waiting: list[int] = []  # storage ids of enqueued trials, as of the last sync
        self.sync()

    # --- reading the study -----------------------------------------------------------------

    def sync(self) -> None:
        """Take in the trials that ended on the storage and are not in the mirror yet, and note
        the enqueued ones (worker 0 alone takes those: see ``run_trials``)."""
        if rdb_batch.supports(self.storage):  # a light query, then only the trials it lacks
            ended, waiting = rdb_batch.trials_to_take_in(self.storage, self.study_id, self._known)
            self._waiting = waiting if self.worker == 0 else []
            for trial in ended:
                self._known.add(internals.trial_id(trial))
                self.mirror.add_trial(trial)
            return
        self._waiting = []
        for trial in self.storage.get_all_trials(self.study_id, deepcopy=False):
            if trial.state == TrialState.WAITING and self.worker == 0:
                self._waiting.append(internals.trial_id(trial))
            elif trial.state in FINISHED_OR_FAILED and internals.trial_id(trial) not in self._known:
                self._known.add(internals.trial_id(trial))
                self.mirror.add_trial(trial)

    def _take_waiting(self) -> FrozenTrial | None:
        """An enqueued trial of the storage, now running here (worker 0 alone takes them: see
        ``run_trials``); None if there is none. Looked for once per batch (:meth:`sync`)."""
        while self._waiting:
            trial_id = self._waiting.pop(0)
            if self.storage.set_trial_state_values(trial_id, state=TrialState.RUNNING):
                if internals.heartbeat_enabled(
                    self.storage
                ):  # from its first moment: never beaten, never stale
                    internals.heartbeat(self.storage).record_heartbeat(trial_id)
                return self.storage.get_trial(trial_id)
        return None

    @property
    def reserves_within_budget(self) -> bool:
        """Whether :meth:`ask_many` reserves a batch within the budget it is given (RDB storages:
        counted in the reserving transaction), so none of its trials can find the budget filled."""
        return rdb_batch.supports(self.storage)

    # --- a batch ---------------------------------------------------------------------------

    def ask(self, suggest: Callable[[optuna.Trial], dict[str, Any]]) -> Pending:
        """One trial: asked of the mirror (an enqueued trial of the study first), its parameters
        drawn by ``suggest(trial)``, then written to the storage as a running trial."""
        return self.ask_many(suggest, 1)[0]

    def ask_many(
        self,
        suggest: Callable[[optuna.Trial], dict[str, Any]],
        size: int,
        room: rdb_batch.Room | None = None,
    ) -> list[Pending]:
        """Up to ``size`` trials asked of the mirror one after another, their parameters drawn by
        ``suggest(trial)``, and written to the storage as running trials.

        On an RDB storage the new trials are first reserved, running and counted against
        ``room`` (the budget) in one transaction, then drawn, then their parameters and
        attributes written in another (:mod:`rdb_batch`): a worker's batch counts for the
        others from before its sampler draws it (as Optuna's own ``ask`` creates the trial
        first), so workers never draw more than the budget between them, and the batch may come
        back shorter than ``size``. Other storages create each trial with its parameters once
        drawn (Optuna's public calls; the caller fails any that find the budget filled)."""
        taken: list[FrozenTrial] = []
        while len(taken) < size and (waiting := self._take_waiting()) is not None:
            taken.append(waiting)
        beats = internals.heartbeat_enabled(self.storage)
        together = rdb_batch.supports(self.storage)
        reserved: list[tuple[int, int]] = []
        if together:
            reserved = rdb_batch.reserve_running_trials(
                self.storage, self.study_id, size - len(taken), beats, room
            )
            size = len(taken) + len(reserved)
        trials: list[optuna.Trial] = []
        drawn: list[tuple[dict[str, Any], FrozenTrial]] = []  # per trial, its parameter set
        held = [internals.trial_id(t) for t in taken] + [trial_id for trial_id, _ in reserved]
        try:
            with self.heartbeats(held):  # a long draw (a long study's TPE) outlasts the grace period
                for slot in range(size):
                    if slot < len(taken):
                        fixed = taken[slot].system_attrs.get("fixed_params", {})
                        self.mirror.enqueue_trial(fixed, user_attrs=taken[slot].user_attrs)
                    trials.append(self.mirror.ask())
                    params = suggest(trials[-1])
                    drawn.append((params, self._frozen(trials[-1])))
            # per trial, what the storage is to receive: an enqueued trial already holds the
            # attributes it was enqueued with, so it receives the ones its draw set or changed
            templates = [
                _running(
                    frozen,
                    _changed(waiting.user_attrs, frozen.user_attrs),
                    _changed(waiting.system_attrs, frozen.system_attrs),
                )
                for waiting, (_, frozen) in zip(taken, drawn)
            ] + [
                _running(frozen, frozen.user_attrs, frozen.system_attrs) for _, frozen in drawn[len(taken) :]
            ]
            if together:
                rdb_batch.fill_running_trials(self.storage, held, templates, self._distributions)
                created = reserved
            else:
                for waiting, template in zip(taken, templates):
                    self._write_drawn(internals.trial_id(waiting), template)
                created = list(self._create_one_by_one(templates[len(taken) :], beats))
        except BaseException:
            self._abandon(trials, held)
            raise
        batch = []
        for slot, (trial, (params, frozen)) in enumerate(zip(trials, drawn)):
            if slot < len(taken):
                waiting = taken[slot]
                storage_id, number = internals.trial_id(waiting), waiting.number
                written = _running(
                    frozen,
                    {**waiting.user_attrs, **frozen.user_attrs},
                    {**waiting.system_attrs, **frozen.system_attrs},
                )
            else:
                storage_id, number = created[slot - len(taken)]
                written = templates[slot]
            self._known.add(storage_id)
            batch.append(Pending(trial, storage_id, number, params, written))
        return batch

    def _abandon(self, trials: Sequence[optuna.Trial], storage_ids: Sequence[int]) -> None:
        """A batch stopped while it was drawn (Ctrl-C, a parameter the storage refused): its
        trials failed in the mirror and on the storage, none left running to hold the budget."""
        for trial in trials:
            with contextlib.suppress(Exception):
                self.mirror.tell(trial, state=TrialState.FAIL)
        for storage_id in storage_ids:
            with contextlib.suppress(Exception):
                self.storage.set_trial_state_values(storage_id, state=TrialState.FAIL)

    def _create_one_by_one(self, templates: Sequence[FrozenTrial], beats: bool) -> Iterator[tuple[int, int]]:
        for template in templates:
            storage_id = self.storage.create_new_trial(self.study_id, template_trial=template)
            if beats:
                internals.heartbeat(self.storage).record_heartbeat(storage_id)
            yield storage_id, self.storage.get_trial_number_from_id(storage_id)

    def tell(
        self,
        pending: Pending,
        values: float | Sequence[float] | None = None,
        state: TrialState | None = None,
    ) -> None:
        """End ``pending`` as ``Study.tell`` would (a pruned trial takes its last intermediate
        value), in the mirror, then on the storage."""
        self.tell_many([(pending, values, state)])

    def tell_many(self, outcomes: Sequence[Outcome], save_study_attributes: bool = False) -> None:
        """End each ``(pending, values, state)`` as :meth:`tell` does, in the mirror in order, then
        on the storage: on an RDB storage in one transaction. ``save_study_attributes``: then
        also :meth:`save_study_attributes` (the batch's last call), on an RDB storage in the
        same transaction."""
        endings = []
        for pending, values, state in outcomes:
            self.mirror.tell(pending.trial, values, state=state)
            ended = self._frozen(pending.trial)
            before = pending.written
            reports = ended.intermediate_values
            if ended.state == TrialState.PRUNED and reports:  # samplers rank it by its last report alone
                reports = {max(reports): reports[max(reports)]}
            endings.append(
                rdb_batch.Ending(
                    pending.storage_id,
                    ended.state,
                    ended.values,
                    _changed(before.user_attrs, ended.user_attrs),
                    _changed(before.system_attrs, ended.system_attrs),
                    _changed(before.intermediate_values, reports),
                )
            )
        if rdb_batch.supports(self.storage):
            study = None
            if save_study_attributes:
                study = rdb_batch.StudyAttributes(self.study_id, *self._changed_study_attributes())
            rdb_batch.end_trials(self.storage, endings, study)
            if study is not None:
                self._study_user_attrs.update(study.user_attrs)
                self._study_system_attrs.update(study.system_attrs)
            return
        for ending in endings:
            for key, value in ending.user_attrs.items():
                self.storage.set_trial_user_attr(ending.trial_id, key, value)
            for key, value in ending.system_attrs.items():
                self.storage.set_trial_system_attr(ending.trial_id, key, value)
            for step, value in ending.intermediate_values.items():
                self.storage.set_trial_intermediate_value(ending.trial_id, step, value)
            self.storage.set_trial_state_values(ending.trial_id, ending.state, ending.values)
        if save_study_attributes:
            self.save_study_attributes()

    def save_study_attributes(self) -> None:
        """The study attributes the sampler set in the mirror (its random state, QMC's counter),
        written where the mirror changed them; other workers' (each saves its own sampler's
        state) are left as they are on the storage."""
        user_attrs, system_attrs = self._changed_study_attributes()
        for key, value in user_attrs.items():
            self.storage.set_study_user_attr(self.study_id, key, value)
            self._study_user_attrs[key] = value
        for key, value in system_attrs.items():
            self.storage.set_study_system_attr(self.study_id, key, value)
            self._study_system_attrs[key] = value

    def _changed_study_attributes(self) -> tuple[dict[str, Any], dict[str, Any]]:
        """The mirror's study user and system attributes that differ from what this process read
        from the storage or wrote to it since."""
        mirrored = internals.study_system_attrs(self.mirror)
        return (
            _changed(self._study_user_attrs, self.mirror.user_attrs),
            _changed(self._study_system_attrs, mirrored),
        )

    def _frozen(self, trial: optuna.Trial) -> FrozenTrial:
        # Not copied: Optuna's in-memory storage replaces a trial on every change (copy on
        # write), so the object returned stays as it was.
        return internals.storage_of(self.mirror).get_trial(internals.trial_id(trial))

    def _write_drawn(self, storage_id: int, template: FrozenTrial) -> None:
        """``template``'s parameters and attributes into the running trial ``storage_id``, through
        the storage's public per-item calls."""
        for name, value in template.params.items():
            distribution = template.distributions[name]
            self.storage.set_trial_param(storage_id, name, distribution.to_internal_repr(value), distribution)
        for key, value in template.user_attrs.items():
            self.storage.set_trial_user_attr(storage_id, key, value)
        for key, value in template.system_attrs.items():
            self.storage.set_trial_system_attr(storage_id, key, value)

    @contextlib.contextmanager
    def heartbeats(self, trial_ids: Sequence[int]) -> Iterator[None]:
        """The trials of ``trial_ids`` (the storage's ids) beat while the block runs, on storages
        with heartbeats, as ``Study.optimize`` beats its trial: a killed worker's batch is then
        marked failed, and a live one's is not, however long its draw or its rollout takes. One
        thread beats them all (a thread per trial, as Optuna runs them, held 25 of PostgreSQL's
        pooled connections). Each trial beat once when it was created or taken."""
        if not internals.heartbeat_enabled(self.storage):
            yield
            return
        heartbeat = internals.heartbeat(self.storage)
        interval = heartbeat.get_heartbeat_interval() or 1
        ids = list(trial_ids)
        stop = threading.Event()

        together = rdb_batch.supports(self.storage)

        def beat() -> None:
            while not stop.wait(interval):
                if together:
                    rdb_batch.beat(self.storage, ids)
                    continue
                for trial_id in ids:
                    heartbeat.record_heartbeat(trial_id)

        thread = threading.Thread(target=beat, daemon=True)
        thread.start()
        try:
            yield
        finally:
            stop.set()
            thread.join()


def _running(frozen: FrozenTrial, user_attrs: dict, system_attrs: dict) -> FrozenTrial:
    """A running trial with ``frozen``'s parameters and the attributes given."""
    return optuna.trial.create_trial(
        state=TrialState.RUNNING,
        params=frozen.params,
        distributions=frozen.distributions,
        user_attrs=user_attrs,
        system_attrs=system_attrs,
    )


def _changed(before: dict, after: dict) -> dict:
    """The entries of ``after`` that ``before`` lacks or holds otherwise."""
    return {key: value for key, value in after.items() if key not in before or before[key] != value}
