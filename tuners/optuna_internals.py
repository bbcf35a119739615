"""The parts of Optuna that its public API does not reach, in one place.

Optuna's ``Study`` hides its storage and id (``_storage``, ``_study_id``), its ``Trial`` its id
(``_trial_id``), and it no longer offers study system attributes (``Study.set_system_attr``
went in Optuna 4): the storages' own methods (public, on ``BaseStorage``) need those. Every
other module reaches them through here, so that an Optuna release that moves them is one edit;
the versions tested are those ``pyproject.toml`` admits.
"""

from __future__ import annotations

from typing import Any

import optuna
from optuna.storages import BaseStorage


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
