"""The parts of Optuna that its public API does not reach, in one place.

Optuna's ``Study`` hides its storage and id (``_storage``, ``_study_id``), a trial its id
(``_trial_id``); study system attributes went from ``Study`` in Optuna 4 (the storages' own
methods, public on ``BaseStorage``, need the id); heartbeats, NSGA-II's generation key and the
RDB storage's table models and ``*_without_commit`` helpers (which :mod:`fuzzygym.tuners.rdb_batch`
uses to write a batch of trials in three transactions) are private modules. Every other module
reaches them through here, so that an Optuna release that moves one is one edit; ``pyproject.toml``
admits only the Optuna minors tested, and without the RDB internals (``RDB_INTERNALS`` false)
batched studies take Optuna's public per-trial calls, as they do on journal and in-memory
storages.
"""

from __future__ import annotations

from typing import Any, cast

import optuna
from optuna.storages import BaseStorage
from optuna.storages._heartbeat import BaseHeartbeat, is_heartbeat_enabled

try:
    from optuna.storages._rdb import models as rdb_models
    from optuna.storages._rdb.storage import RDBStorage
    from optuna.storages._rdb.storage import _create_scoped_session as create_scoped_session

    RDB_INTERNALS = True
except ImportError:  # pragma: no cover - depends on the installed Optuna
    rdb_models = None  # type: ignore[assignment]
    RDBStorage = None  # type: ignore[assignment,misc]
    create_scoped_session = None  # type: ignore[assignment]
    RDB_INTERNALS = False

# The logger whose "Trial N failed" lines a study run by the tuner filters (its own say more).
OPTIMIZE_LOGGER = "optuna.study._optimize"


def storage_of(study: optuna.Study) -> BaseStorage:
    """The storage ``study`` reads and writes."""
    return study._storage


def study_id(study: optuna.Study) -> int:
    """``study``'s id on its storage."""
    return study._study_id


def trial_id(trial: optuna.Trial | optuna.trial.FrozenTrial) -> int:
    """A trial's id on its storage (numbers count within a study; ids across the storage)."""
    return trial._trial_id


def study_system_attrs(study: optuna.Study) -> dict[str, Any]:
    """``study``'s system attributes: what the tuner keeps out of the user attributes that
    Optuna's dashboard shows."""
    return dict(study._storage.get_study_system_attrs(study._study_id))


def set_study_system_attr(study: optuna.Study, key: str, value: Any) -> None:
    study._storage.set_study_system_attr(study._study_id, key, value)


def heartbeat_enabled(storage: BaseStorage) -> bool:
    """Whether ``storage`` records heartbeats (an RDB storage with ``heartbeat_interval``)."""
    return isinstance(storage, BaseHeartbeat) and is_heartbeat_enabled(storage)


def heartbeat(storage: BaseStorage) -> BaseHeartbeat:
    """``storage`` as the heartbeat interface (after :func:`heartbeat_enabled`)."""
    return cast(BaseHeartbeat, storage)


def nsga2_generation_key() -> str:
    """The trial system attribute in which NSGA-II records a trial's generation."""
    return optuna.samplers.NSGAIISampler._get_generation_key()
