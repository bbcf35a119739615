"""The trial budget of a study shared by any number of workers: finished, running and waiting
trials counted, a trial started over the budget failed unrun (:class:`OverBudget`)."""

from __future__ import annotations

import bisect
import datetime
import warnings
from collections.abc import Sequence

import optuna
from optuna.trial import FrozenTrial, TrialState

from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners import rdb_batch
from fuzzygym.tuners.storage import has_heartbeat

FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)


class OverBudget(Exception):
    """A trial started by one worker while the others' running trials already fill the budget."""


class Budget:
    """Exactly ``trials`` finished trials, however many workers share the study.

    A worker starts a trial only while finished plus running trials are short of the budget,
    and a trial that still finds ``trials`` trials ahead of it (finished, running or waiting,
    with lower numbers: two workers started at once) is recorded as failed without running.
    Running trials count when the storage marks dead workers' trials failed (heartbeat), or
    else when they started in this run (a journal file keeps a killed process's trial running).
    """

    def __init__(self, study: optuna.Study, trials: int, run_started: datetime.datetime):
        self.study, self.trials, self.run_started = study, trials, run_started
        self.heartbeat = has_heartbeat(internals.storage_of(study))

    def _trials(self) -> Sequence[FrozenTrial | rdb_batch.TrialSummary]:
        """Every trial's number, state and start; on an RDB storage without its parameters and
        attributes (a read of the whole study would fetch each new batch of running trials)."""
        if rdb_batch.supports(internals.storage_of(self.study)):
            return rdb_batch.trial_summaries(internals.storage_of(self.study), internals.study_id(self.study))
        return self.study.get_trials(deepcopy=False)

    def _running(self, trial: FrozenTrial | rdb_batch.TrialSummary) -> bool:
        if trial.state != TrialState.RUNNING:
            return False
        return self.heartbeat or (
            trial.datetime_start is not None and trial.datetime_start >= self.run_started
        )

    def counts(self) -> tuple[int, int, int]:
        """(finished, running, waiting) trials now: waiting ones are enqueued, not yet taken."""
        if self.heartbeat:
            with warnings.catch_warnings():  # "experimental since v2.9": Optuna's own optimize calls it
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                optuna.storages.fail_stale_trials(self.study)
            if rdb_batch.supports(internals.storage_of(self.study)):
                rdb_batch.fail_unbeaten_trials(
                    internals.storage_of(self.study), internals.study_id(self.study)
                )
        trials = self._trials()
        return (
            sum(t.state in FINISHED for t in trials),
            sum(self._running(t) for t in trials),
            sum(t.state == TrialState.WAITING for t in trials),
        )

    def over(self, numbers: list[int]) -> list[bool]:
        """Per trial number, whether that trial finds the budget filled by trials ahead of it."""
        counted = sorted(
            t.number
            for t in self._trials()
            if t.state in FINISHED or t.state == TrialState.WAITING or self._running(t)
        )
        return [bisect.bisect_left(counted, number) >= self.trials for number in numbers]

    def room(self) -> rdb_batch.Room:
        """The budget as a storage counts it when it reserves a batch's trials
        (:func:`~fuzzygym.tuners.rdb_batch.reserve_running_trials`)."""
        return rdb_batch.Room(self.trials, None if self.heartbeat else self.run_started)

    def check(self, trial: optuna.Trial) -> None:
        if self.over([trial.number])[0]:
            trial.set_user_attr("over_budget", True)
            raise OverBudget(f"trial {trial.number} would exceed the budget of {self.trials}")


def finished_trials(study: optuna.Study) -> int:
    if rdb_batch.supports(internals.storage_of(study)):  # counted without fetching every trial whole
        return sum(
            t.state in FINISHED
            for t in rdb_batch.trial_summaries(internals.storage_of(study), internals.study_id(study))
        )
    return len(study.get_trials(deepcopy=False, states=FINISHED))
