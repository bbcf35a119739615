"""The study's sampler: Optuna's, chosen by name and batch (:func:`make_sampler`), whose random
state the study keeps so that a resumed study goes on where it stopped (:class:`ResumableSampler`)."""

from __future__ import annotations

import warnings
from typing import cast

import numpy as np
import optuna
from optuna.trial import FrozenTrial, TrialState

from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners.interrupts import STOP


def make_sampler(
    name: str, seed: int, n_objectives: int, batch: int = 1, population: int | None = None
) -> optuna.samplers.BaseSampler:
    """Samplers read constraints from the trials themselves (``Trial.set_constraint``).

    A study asked ``batch`` trials at a time (``batch > 1``) gets the population version: TPE
    with a constant liar (the running trials of the batch count as bad results, so it does not
    ask the same point ``batch`` times), CMA-ES with one generation per batch; random, QMC
    (scrambled Sobol) and NSGA-II draw populations as they are. ``population``: NSGA-II's per
    generation (Optuna's default, 50, where not given)."""
    if n_objectives > 1:
        return optuna.samplers.NSGAIISampler(seed=seed, population_size=population or 50)
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed, n_startup_trials=10, constant_liar=batch > 1)
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(
            seed=seed, warn_independent_sampling=False, popsize=batch if batch > 1 else None
        )
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "qmc":
        with warnings.catch_warnings():  # "experimental since v3.0": its interface may change
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            return optuna.samplers.QMCSampler(seed=seed, scramble=True, warn_independent_sampling=False)
    return optuna.samplers.GPSampler(seed=seed)


def _random_states(
    sampler: optuna.samplers.BaseSampler, prefix: str = ""
) -> dict[str, np.random.RandomState]:
    """The numpy random states a sampler draws from, by attribute path (``_rng``,
    ``_random_sampler._rng``, ...): Optuna's samplers keep them in ``LazyRandomState`` objects,
    theirs and their fallback samplers'."""
    states: dict[str, np.random.RandomState] = {}
    for name, value in vars(sampler).items():
        if hasattr(value, "rng") and isinstance(getattr(value, "rng", None), np.random.RandomState):
            states[prefix + name] = value.rng
        elif isinstance(value, optuna.samplers.BaseSampler):
            states.update(_random_states(value, f"{prefix}{name}."))
    return states


class ResumableSampler(optuna.samplers.BaseSampler):
    """``make_sampler``'s sampler, seeded once with ``seed + worker`` as a plain Optuna study is,
    whose random states are saved in the study (system attribute ``fuzzygym.sampler.<worker>``,
    plain numbers, out of the user attributes Optuna's dashboard lists) after every trial and
    restored when the study is opened again (from the user attribute of that name in a study
    saved before it moved).

    A sampler seeded once carries its random state through the study; a study resumed in a new
    process would start it from the seed again and drift from one run straight through. With the
    states restored, a resumed study continues exactly where the last trial left the sampler, so
    a study stopped at any point and resumed gives the same trials as one uninterrupted run — and
    an uninterrupted run is the study Optuna alone would run. A trial aborted by Ctrl-C (or failed
    unrun for being over the budget) does not save: the resumed study redraws it as the next one.
    """

    def __init__(
        self,
        name: str,
        seed: int,
        n_objectives: int,
        worker: int = 0,
        batch: int = 1,
        population: int | None = None,
    ):
        self._inner = make_sampler(name, seed + worker, n_objectives, batch, population)
        self._key = f"fuzzygym.sampler.{worker}"
        self._restored = False

    def _restore(self, study: optuna.Study) -> None:
        saved = internals.study_system_attrs(study).get(self._key, study.user_attrs.get(self._key))
        if saved is not None:
            for path, rng in _random_states(self._inner).items():
                if path in saved:
                    name, keys, position, has_gauss, gauss = saved[path]
                    rng.set_state((name, np.asarray(keys, dtype=np.uint32), position, has_gauss, gauss))
        self._restored = True

    def before_trial(self, study: optuna.Study, trial: FrozenTrial) -> None:
        if not self._restored:
            self._restore(study)
        self._inner.before_trial(study, trial)
        if isinstance(self._inner, optuna.samplers.NSGAIISampler):
            # An enqueued trial (the base set) has every parameter fixed, so NSGA-II never
            # samples it and never marks its generation; unmarked, it would never be a parent.
            self._inner.get_trial_generation(study, trial)

    def infer_relative_search_space(self, study, trial):
        return self._inner.infer_relative_search_space(study, trial)

    def sample_relative(self, study, trial, search_space):
        return self._inner.sample_relative(study, trial, search_space)

    def sample_independent(self, study, trial, param_name, param_distribution):
        return self._inner.sample_independent(study, trial, param_name, param_distribution)

    def after_trial(self, study, trial, state, values) -> None:
        self._inner.after_trial(study, trial, state, values)
        if state == TrialState.FAIL and (STOP.is_set() or trial.user_attrs.get("over_budget")):
            return
        saved = {}
        for path, rng in _random_states(self._inner).items():
            state = cast(tuple[str, np.ndarray, int, int, float], rng.get_state(legacy=True))
            name, keys, position, has_gauss, gauss = state
            saved[path] = [name, keys.tolist(), int(position), int(has_gauss), float(gauss)]
        internals.set_study_system_attr(study, self._key, saved)

    def reseed_rng(self) -> None:  # the random state is the study's, restored on resume
        pass
