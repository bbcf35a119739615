"""A tuning study: its configuration, sampler and pruner, resume, and worker processes.

``tune(config)`` creates the study on its storage (or loads it: running the same command again
resumes), enqueues the base (``paper``) parameter set as the first trial of a new study when it
lies inside the search ranges, and runs trials until the study holds exactly ``config.trials``
finished (complete or pruned) ones — in this process, or in ``config.workers`` processes
sharing the storage.

A study's settings are its identity: they are stored with it (user attribute
``fuzzygym.settings``) and a resume with other settings is refused, naming the setting. The
sampler is seeded once, as a plain Optuna study's, and its random state is saved in the study
after every trial and restored on resume, so that with one worker a study stopped at any point
and resumed gives the same finished trials as one run straight through.
"""

from __future__ import annotations

import bisect
import dataclasses
import datetime
import json
import logging
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import optuna
from optuna.trial import FrozenTrial, TrialState

from fuzzygym import controllers
from fuzzygym.controllers.base import Parameter, load_parameter_file
from fuzzygym.envs import checks
from fuzzygym.envs.cli_args import comma_list, integer, option, seconds
from fuzzygym.envs.tasks import ENV_IDS, TaskSpec, get_task
from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners import rdb_batch
from fuzzygym.tuners.batched import MirroredStudy, Outcome, Pending
from fuzzygym.tuners.objective import (
    BOARD_SCORES,
    NOMINAL,
    SET_SCORES,
    Constraint,
    Cost,
    Objective,
    TrialFailed,
    draw_scenarios,
    draw_suite_scenarios,
    evaluate,
    split_cpu,
)
from fuzzygym.tuners.pruner import LatestMedianPruner
from fuzzygym.tuners.space import select
from fuzzygym.tuners.storage import DEFAULT_STORAGE, has_heartbeat, is_memory, open_storage

SAMPLERS = ("tpe", "cmaes", "random", "qmc", "gp")
# A new study's batch when its command gives none (TuneConfig.auto_batch): a robust 100-trial
# study in batches of 25 ran 3.1x faster than one trial at a time (README, docs/SPEED.md).
AUTO_BATCH = 25
FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)
SEED_LIMIT = 2**32  # numpy's and Optuna's samplers take seeds in [0, 2**32)
SETTINGS_KEY = "fuzzygym.settings"
BASE_TRIAL_KEY = "set"  # user attribute of the enqueued base-set trial
# What a resume must repeat, and the option that sets it (for the refusal's message).
SETTING_FLAGS = {
    "task": "--task",
    "controller": "--controller",
    "base": "--base",
    "space": "--params/--range",
    "objectives": "--objective/--objectives",
    "constraints": "--constraint",
    "robust": "--robust",
    "aggregate": "--aggregate",
    "sampler": "--sampler",
    "seed": "--seed",
    "batch": "--batch",
    "worlds": "--worlds",
    "failure_cost": "--failure-cost",
    "world_ends": "--world-ends",
    "population": "--population",
}


def parse_ranges(items: list[str]) -> dict[str, tuple[float, float]]:
    """``--range NAME=LOW:HIGH`` options as ``{name: (low, high)}``; ``ValueError`` names the bad one."""
    ranges: dict[str, tuple[float, float]] = {}
    for item in items:
        try:
            name, bounds = item.split("=", 1)
            low, high = (float(v) for v in bounds.split(":", 1))
        except ValueError:
            raise ValueError(f"--range {item!r} must look like NAME=LOW:HIGH") from None
        name = name.strip()
        if not math.isfinite(low) or not math.isfinite(high):
            raise ValueError(f"--range {item!r}: the bounds must be finite numbers")
        if name in ranges:
            raise ValueError(f"--range {item!r}: {name} has a range already")
        ranges[name] = (low, high)
    return ranges


WHAT, COST, RUN = "what to tune", "what it costs", "how to run"  # tune.py's argument groups


@dataclass
class TuneConfig:
    """Everything that defines a study; its fields' defaults and help are ``scripts/tune.py``'s
    options (built by :func:`fuzzygym.envs.cli_args.add_options`)."""

    task: str = option("pendubot-swingup", "task name (default: %(default)s)", group=WHAT)
    controller: str = option("pendubot-fuzzy", "controller name (default: %(default)s)", group=WHAT)
    search: list[str] = option(
        [],
        "comma-separated subset to search, e.g. Tmax,Emax (default: all)",
        flag="--params",
        group=WHAT,
        cli_default=None,
        convert=comma_list("--params"),
    )
    base_params: str = option(
        "paper", "values of the parameters not searched: paper or a YAML/JSON file", flag="--base", group=WHAT
    )
    ranges: dict[str, tuple[float, float]] = option(
        {},
        "narrow a search range (repeatable)",
        flag="--range",
        action="append",
        metavar="NAME=LOW:HIGH",
        group=WHAT,
        cli_default=[],
        convert=parse_ranges,
    )
    objective: str | None = option(
        None,
        "metric or weighted sum, e.g. itae or itae+0.01*effort; on a RealAIGym task v1 or v2, that"
        " board's score, or robustness_v2, RealAIGym's robustness board (each cost 1 - score)"
        " (default: the task's)",
        group=COST,
    )
    objectives: list[str] = option(
        [],
        "comma-separated metrics for a multi-objective (NSGA-II) study",
        group=COST,
        cli_default=None,
        convert=comma_list("--objectives"),
    )
    constraints: list[str] = option(
        [],
        "a requirement the result must meet, e.g. overshoot<=5 (repeatable)",
        flag="--constraint",
        action="append",
        metavar="METRIC<=BOUND",
        group=COST,
    )
    robust: int = option(
        0, "score every trial on N perturbed plants", type=integer("robust", 0), metavar="N", group=COST
    )
    aggregate: str = option("mean", "how robust scores combine", choices=("mean", "cvar"), group=COST)
    worlds: str = option(
        "mixed",
        "the robust plants: mixed (every one a mismatch, a delay and noise at once) or suite (the"
        " nominal plant, then the robustness suite's categories in turn at drawn levels; a failed"
        " episode costs --failure-cost more) (default: %(default)s)",
        choices=("mixed", "suite"),
        group=COST,
    )
    failure_cost: float | None = option(
        None,
        "with --worlds suite, what an episode that fails the task's success test adds to its cost"
        " (default: the base set's nominal cost)",
        type=float,
        group=COST,
    )
    world_ends: float = option(
        0.0,
        "with --worlds suite, the chance that a world sits at an end of its category's span (the"
        " suite's extreme levels) rather than inside it (default: %(default)s)",
        type=float,
        metavar="SHARE",
        group=COST,
    )
    trials: int = option(
        150,
        "finished trials the study should hold (default: %(default)s)",
        type=integer("trials", 1),
        group=RUN,
    )
    timeout: float | None = option(None, "stop after this many seconds", type=seconds, group=RUN)
    sampler: str = option("tpe", "the Optuna sampler (default: %(default)s)", choices=SAMPLERS, group=RUN)
    seed: int = option(
        0,
        "sampler and evaluation seed (default: %(default)s)",
        type=integer("seed", 0, SEED_LIMIT),
        group=RUN,
    )
    storage: str = option(
        DEFAULT_STORAGE,
        "SQLite file, sqlite:///..., journal:FILE or postgresql://... (default: %(default)s)",
        group=RUN,
    )
    study_name: str | None = option(None, "default: task/controller/objective[/params][/robust]", group=RUN)
    workers: int = option(
        1, "processes sharing the storage (default: %(default)s)", type=integer("workers", 1), group=RUN
    )
    batch: int | None = option(
        None,
        "trials asked together and evaluated as one batched rollout (TPE with a constant liar,"
        " CMA-ES one generation per batch; default: a resumed study's own, else"
        f" {AUTO_BATCH}, NSGA-II's population, 1 for the gp sampler; 1 asks one trial at a time)",
        type=integer("batch", 1),
        group=RUN,
    )
    population: int | None = option(
        None,
        "NSGA-II's population per generation in a multi-objective study (default: trials // 5,"
        " 4 to 50, so that the budget buys at least five generations where it can)",
        type=integer("population", 2),
        group=RUN,
    )
    progress: bool = True  # a progress bar (tune.py: off with --json)

    def auto_batch(self) -> int:
        """The batch of a new study whose command gives none, whatever its budget (so that a
        study stopped between batches and resumed is the one run straight through): NSGA-II's
        population (a generation per batch), :data:`AUTO_BATCH` for TPE (with a constant liar),
        CMA-ES (a generation per batch), random and QMC, one trial at a time for gp."""
        population = self.population_size()
        if population is not None:
            return population
        return 1 if self.sampler == "gp" else AUTO_BATCH

    def population_size(self) -> int | None:
        """NSGA-II's population of this (multi-objective) study: ``population``, or the budget's
        fifth within 4 to 50 (Optuna's default is 50: a 40-trial study would never leave its
        first, random, generation); ``None`` for a single-objective study."""
        if len(self.cost_texts()) < 2:
            return None
        if self.population is not None:
            return self.population
        return min(50, max(4, self.trials // 5))

    def __post_init__(self) -> None:
        if isinstance(self.task, str) and self.task in ENV_IDS:  # a Gymnasium id names its task
            self.task = ENV_IDS[self.task]

    def resolved_task(self) -> TaskSpec:
        return get_task(self.task)

    def cost_texts(self) -> list[str]:
        if self.objectives:
            return list(self.objectives)
        if self.objective is not None:
            return [self.objective]
        return [self.resolved_task().tuning_metric]

    def name(self) -> str:
        if self.study_name:
            return self.study_name
        parts = [self.task, self.controller, ",".join(self.cost_texts())]
        if self.search:
            parts.append("+".join(self.search))
        if self.constraints:
            parts.append("s.t. " + ",".join(self.constraints))
        if self.robust:
            parts.append(
                f"robust{self.robust}-{self.aggregate}"
                + ("-suite" if self.worlds == "suite" else "")
                + (f"-ends{self.world_ends:g}" if self.world_ends else "")
            )
        return "/".join(parts)

    def robust_worlds(self, task: TaskSpec) -> list[Any]:
        """The scenarios every trial is scored on: the nominal plant alone, or ``robust``
        perturbed worlds (:func:`~fuzzygym.tuners.objective.draw_scenarios`, or with ``worlds =
        "suite"`` the nominal plant and the suite's kinds,
        :func:`~fuzzygym.tuners.objective.draw_suite_scenarios`), drawn from the study's seed."""
        if not self.robust:
            return [NOMINAL]
        if self.worlds == "suite":
            return list(draw_suite_scenarios(task, self.robust, self.seed, self.world_ends))
        return list(draw_scenarios(task, self.robust, self.seed))

    def resolved_failure_cost(self, task: TaskSpec, costs: Sequence[Cost]) -> float | None:
        """What a failed episode adds to its cost: ``None`` unless ``worlds == "suite"``;
        ``failure_cost`` if given, else the base set's nominal first cost (1 where that
        episode diverges or costs nothing)."""
        if self.worlds != "suite" or not self.robust:
            return None
        if self.failure_cost is not None:
            return float(self.failure_cost)
        try:
            value = evaluate(self.controller, task, self.base_set(task), list(costs)[:1], seed=self.seed)[0][
                0
            ]
        except TrialFailed:
            return 1.0
        return float(value) if math.isfinite(value) and value > 0 else 1.0

    def parsed_constraints(self) -> list[Constraint]:
        task = self.resolved_task()
        return [Constraint.parse(text, task) for text in self.constraints]

    def base_values(self) -> dict[str, Any]:
        """The values of ``base_params``: none for ``paper``, else the file's (checked to load)."""
        if self.base_params == "paper":
            return {}
        if not isinstance(self.base_params, str) or not self.base_params.strip():
            raise ValueError(f"base {self.base_params!r} is empty; give paper or a YAML/JSON file")
        # One-line errors for a missing, malformed or non-string-keyed file come from the loader.
        return load_parameter_file(Path(self.base_params))

    def base_set(self, task: TaskSpec | None = None) -> dict[str, float]:
        """Every parameter of the controller at its base value (paper, or the file's)."""
        task = task or self.resolved_task()
        return dict(controllers.make(self.controller, task, self.base_values()).params)

    def validate(self) -> tuple[TaskSpec, list[Parameter], dict[str, Any], list[Cost]]:
        """Check everything before anything is created; ``ValueError`` names the first problem."""
        task = self.resolved_task()
        base = controllers.make(self.controller, task, self.base_values())
        for name, values in (("search", self.search), ("objectives", self.objectives)):
            if not isinstance(values, (list, tuple)) or any(
                not isinstance(v, str) or not v.strip() for v in values
            ):
                raise ValueError(f"{name} = {values!r} has an empty entry")
        if len(set(self.search)) != len(self.search):
            raise ValueError(f"search = {self.search!r} names a parameter twice")
        if self.objectives and self.objective is not None:
            raise ValueError("give objective or objectives, not both")
        names = self.search or base.default_search(task)
        parameters = select(base.parameter_space(task), names, self.ranges)
        searched = {p.name for p in parameters}
        fixed = {k: v for k, v in base.params.items() if k not in searched}
        costs = [Cost.parse(text, task) for text in self.cost_texts()]
        self._validate_sampler(costs)
        self._validate_run()
        self._validate_worlds()
        if self.workers > 1 and is_memory(self.storage):
            raise ValueError(
                f"storage {self.storage!r} lives in one process: workers = {self.workers} needs a file"
                " (SQLite or journal:) or a server storage"
            )
        return task, parameters, fixed, costs

    def _validate_sampler(self, costs: Sequence[Cost]) -> None:
        constraints = self.parsed_constraints()
        if self.sampler not in SAMPLERS:
            raise ValueError(f"sampler {self.sampler!r}; choose one of {list(SAMPLERS)}")
        if constraints and self.sampler not in ("tpe", "gp"):
            raise ValueError(f"constraints need the tpe or gp sampler, not {self.sampler!r}")
        if len(costs) > 1 and self.sampler != "tpe":
            raise ValueError("multi-objective studies use NSGA-II; leave --sampler at its default")
        if self.population is not None:
            checks.integer("population", self.population, 2)
            if len(costs) < 2:
                raise ValueError(
                    f"population = {self.population!r} is NSGA-II's: it needs a multi-objective study"
                    " (--objectives)"
                )

    def _validate_run(self) -> None:
        if self.batch is not None:
            checks.integer("batch", self.batch, 1)
        for name, value, low in (
            ("trials", self.trials, 1),
            ("workers", self.workers, 1),
            ("robust", self.robust, 0),
        ):
            checks.integer(name, value, low)
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or not 0 <= self.seed < SEED_LIMIT:
            raise ValueError(f"seed = {self.seed!r} must be an integer in [0, 2**32)")
        if self.timeout is not None and not (
            isinstance(self.timeout, (int, float)) and math.isfinite(self.timeout) and self.timeout > 0
        ):
            raise ValueError(f"timeout = {self.timeout!r} must be a finite number of seconds > 0")

    def _validate_worlds(self) -> None:
        """The robust study's settings: its aggregate, worlds, failure cost and world ends."""
        if self.aggregate not in ("mean", "cvar"):
            raise ValueError(f"aggregate = {self.aggregate!r}; choose 'mean' or 'cvar'")
        if self.worlds != "mixed" and not self.robust:
            raise ValueError(f"worlds = {self.worlds!r} draws the robust plants: it needs robust >= 1")
        if self.worlds not in ("mixed", "suite"):
            raise ValueError(f"worlds = {self.worlds!r}; choose 'mixed' or 'suite'")
        if self.failure_cost is not None and (
            self.worlds != "suite"
            or not isinstance(self.failure_cost, (int, float))
            or not math.isfinite(self.failure_cost)
            or self.failure_cost < 0
        ):
            raise ValueError(
                f"failure_cost = {self.failure_cost!r} must be a finite number >= 0, with worlds = 'suite'"
            )
        if self.world_ends != 0.0 and (
            self.worlds != "suite"
            or isinstance(self.world_ends, bool)
            or not isinstance(self.world_ends, (int, float))
            or not 0.0 <= self.world_ends <= 1.0
        ):
            raise ValueError(
                f"world_ends = {self.world_ends!r} must be a share in [0, 1], with worlds = 'suite'"
            )
        if self.aggregate != "mean" and not self.robust:
            raise ValueError(f"aggregate = {self.aggregate!r} combines robust scores: it needs robust >= 1")

    def settings(self, task: TaskSpec, parameters: list[Parameter], base: Mapping[str, float]) -> dict:
        """What makes the study this study (stored with it, compared on resume)."""
        value = {
            "task": task.name,
            "controller": self.controller,
            "base": {k: float(v) for k, v in base.items()},
            "space": {p.name: [float(p.low), float(p.high), bool(p.log)] for p in parameters},
            "objectives": self.cost_texts(),
            "constraints": list(self.constraints),
            "robust": self.robust,
            "aggregate": self.aggregate,
            "sampler": self.sampler,
            "seed": self.seed,
        }
        if self.batch is not None and self.batch > 1:  # it shapes the trials; absent means 1
            value["batch"] = self.batch
        if self.worlds != "mixed":  # absent means mixed: older studies resume
            value["worlds"] = self.worlds
            value["failure_cost"] = self.failure_cost
        if self.world_ends:  # absent means 0: older studies resume
            value["world_ends"] = float(self.world_ends)
        if self.population_size() is not None:
            value["population"] = self.population_size()
        return json.loads(json.dumps(value))

    def to_json(self) -> str:
        return json.dumps(dataclasses.asdict(self))

    @classmethod
    def from_json(cls, text: str) -> TuneConfig:
        data = json.loads(text)
        data["ranges"] = {k: tuple(v) for k, v in data.get("ranges", {}).items()}
        return cls(**data)


@dataclass
class TuneOutput:
    """What ``scripts/tune.py`` does with the finished study (not part of the study's identity)."""

    out: str = option("runs/tuned", "where best parameters and plots go (default: %(default)s)", group=RUN)
    plots: bool = option(True, "skip the plots", flag="--no-plots", action="store_false", group=RUN)
    json: bool = option(
        False, "print a machine-readable summary on stdout (and nothing else)", action="store_true", group=RUN
    )


def describe_difference(key: str, stored: Any, wanted: Any) -> str:
    flag = SETTING_FLAGS[key]
    if key == "batch":  # absent: a study told one trial at a time
        return f"--batch: the study was asked {stored or 1} at a time, this command {wanted or 1}"
    if key == "base":
        name = sorted(k for k in set(stored) | set(wanted) if stored.get(k) != wanted.get(k))[0]
        return (
            f"--base: the study's base set has {name} = {stored.get(name)}, this command's {wanted.get(name)}"
        )
    if key == "space":
        if list(stored) != list(wanted):
            return f"--params: the study searches {list(stored)}, this command {list(wanted)}"
        name = next(k for k in stored if stored[k] != wanted[k])
        (low, high, _), (new_low, new_high, _) = stored[name], wanted[name]
        return f"--range {name}: the study searches {low:g}:{high:g}, this command {new_low:g}:{new_high:g}"
    return f"{flag}: the study has {stored!r}, this command {wanted!r}"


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


# --- Ctrl-C -------------------------------------------------------------------------------------

STOP = threading.Event()  # set by Ctrl-C: start no further trial


class Interrupted(KeyboardInterrupt):
    """The study stopped short of its budget on Ctrl-C; its finished trials are kept."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def handle_interrupts(note: str | None = None, worker: bool = False) -> None:
    """Ctrl-C (SIGINT) lets the running trial finish and starts no other; a second Ctrl-C
    aborts the running trial (recorded as failed). A worker process ignores the repeat (the
    terminal and the main process may both send it) and aborts on SIGTERM instead."""

    def on_interrupt(signum, frame):
        if STOP.is_set():
            if not worker:
                raise KeyboardInterrupt
            return
        STOP.set()
        if note:
            os.write(2, (note + "\n").encode())

    def on_terminate(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGINT, on_interrupt)
    if worker:
        signal.signal(signal.SIGTERM, on_terminate)


class OverBudget(Exception):
    """A trial started by one worker while the others' running trials already fill the budget."""


class _QuietFailures(logging.Filter):
    """Hide Optuna's 'Trial N failed' lines (with traceback) for trials that were not run:
    over the budget, or aborted by Ctrl-C."""

    def __init__(self):
        super().__init__()
        self.hidden: set[int] = set()

    def filter(self, record: logging.LogRecord) -> bool:
        match = re.match(r"Trial (\d+) failed", str(record.msg))
        if not match:
            return True
        number = int(match.group(1))
        if record.exc_info and isinstance(record.exc_info[1], (KeyboardInterrupt, OverBudget)):
            self.hidden.add(number)
        return number not in self.hidden


_quiet = _QuietFailures()
logging.getLogger(internals.OPTIMIZE_LOGGER).addFilter(_quiet)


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


def finished_trials(study: optuna.Study) -> int:
    if rdb_batch.supports(internals.storage_of(study)):  # counted without fetching every trial whole
        return sum(
            t.state in FINISHED
            for t in rdb_batch.trial_summaries(internals.storage_of(study), internals.study_id(study))
        )
    return len(study.get_trials(deepcopy=False, states=FINISHED))


def with_batch(config: TuneConfig) -> TuneConfig:
    """``config`` with its batch settled: the command's, else the stored study's (absent: 1),
    else :meth:`TuneConfig.auto_batch` for a new study."""
    if config.batch is not None:
        return config
    storage = open_storage(config.storage)
    try:
        study_id = storage.get_study_id_from_name(config.name())
    except KeyError:
        return dataclasses.replace(config, batch=config.auto_batch())
    stored = storage.get_study_user_attrs(study_id).get(SETTINGS_KEY) or {}
    return dataclasses.replace(config, batch=int(stored.get("batch", 1)))


def _prepare(config: TuneConfig, worker: int = 0) -> tuple[optuna.Study, Objective, list[Parameter], dict]:
    task, parameters, fixed, costs = config.validate()  # before the storage is opened (and created)
    config = with_batch(config)
    base = config.base_set(task)
    storage = open_storage(config.storage)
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
    config = with_batch(config)
    study, objective = prepared or _prepare(config, worker)[:2]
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


# The progress bar of several workers reads the study every PROGRESS_POLLS x 0.2 s: on a journal
# file a read replays the log, and on PostgreSQL a whole read of the study (every running trial
# of a batch) took a third of a core from the workers when it ran every 0.2 s (measured with two
# batched workers; RDB storages now count trials in one light query).
PROGRESS_POLLS = 5


class WorkerFailed(RuntimeError):
    """A worker process exited with an error."""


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


def tune(config: TuneConfig) -> optuna.Study:
    """Create or resume the study and run it to its trial budget (or timeout).

    Raises :class:`Interrupted` (a ``KeyboardInterrupt``) when Ctrl-C stops it short.
    """
    run_started = datetime.datetime.now()
    config.validate()  # before the storage is opened (and created)
    config = with_batch(config)
    study, objective, parameters, base = _prepare(config)
    enqueue_base_set(config, study, parameters, base)
    try:
        if config.workers == 1:
            run_trials(config, run_started=run_started, prepared=(study, objective))
        else:
            _run_workers(config, study, run_started)
        interrupted = STOP.is_set()
    except KeyboardInterrupt:
        interrupted = True
    finished = finished_trials(study)
    if interrupted and finished < config.trials:
        raise Interrupted(
            f"interrupted: study {study.study_name!r} on {config.storage} keeps its {finished} finished"
            f" trial(s) of {config.trials}; run the same command again to resume"
        )
    return study


# The workers' start gate: a folder where each worker, once ready for its first trial, leaves
# ``ready-<index>`` and then waits (at most GATE_SECONDS) for ``go``, which the main process leaves
# when every worker is ready or has exited. Workers then start their trials together: one that
# finished its imports first would otherwise run the first batches alone (a short study, all of
# it), and the others' first trials would start late (0.4 s, measured on PostgreSQL).
START_GATE_ENV = "FUZZYGYM_START_GATE"
GATE_SECONDS = 120.0


def wait_at_start_gate(worker: int) -> None:
    """In a worker process: say this worker is ready, then wait until all are (see
    ``START_GATE_ENV``), Ctrl-C or ``GATE_SECONDS``; at once without a gate."""
    gate = os.environ.get(START_GATE_ENV)
    if not gate:
        return
    (Path(gate) / f"ready-{worker}").touch()
    deadline = time.monotonic() + GATE_SECONDS
    while not (Path(gate) / "go").exists() and not STOP.is_set() and time.monotonic() < deadline:
        time.sleep(0.005)


def _open_gate_when_ready(gate: Path, processes: list[subprocess.Popen]) -> None:
    """Leave ``go`` in ``gate`` once every worker is ready or has exited (a failed start must not
    hold the others), or on Ctrl-C."""
    while not STOP.is_set():
        ready = [(gate / f"ready-{i}").exists() or p.poll() is not None for i, p in enumerate(processes)]
        if all(ready):
            break
        time.sleep(0.005)
    (gate / "go").touch()


def _run_workers(config: TuneConfig, study: optuna.Study, run_started: datetime.datetime) -> optuna.Study:
    """``config.workers`` processes on one storage; this one shows their progress."""
    worker_config = dataclasses.replace(config, workers=1, progress=False)
    gate = Path(tempfile.mkdtemp(prefix="fuzzygym-workers-"))
    env = {**os.environ, "OMP_NUM_THREADS": "1", START_GATE_ENV: str(gate)}
    command = [sys.executable, "-m", "fuzzygym.tuners.worker", worker_config.to_json()]
    processes = [
        subprocess.Popen([*command, str(i), run_started.isoformat(), str(config.workers)], env=env)
        for i in range(config.workers)
    ]
    from tqdm import tqdm

    stopping = False
    try:
        _open_gate_when_ready(gate, processes)
        with tqdm(total=config.trials, desc=f"{config.workers} workers", disable=not config.progress) as bar:
            polls = 0
            while any(p.poll() is None for p in processes):
                any_failed = any(p.returncode not in (None, 0) for p in processes)
                if (STOP.is_set() or any_failed) and not stopping:
                    stopping = True  # a failed worker's running trial may never end: stop them all
                    _signal_all(processes, signal.SIGINT)
                if polls % PROGRESS_POLLS == 0:  # each read re-reads every running trial
                    bar.n = min(config.trials, finished_trials(study))
                    bar.refresh()
                polls += 1
                time.sleep(0.2)
            bar.n = min(config.trials, finished_trials(study))
            bar.refresh()
    except KeyboardInterrupt:
        _signal_all(processes, signal.SIGTERM)
        for p in processes:
            p.wait()
        raise
    finally:
        shutil.rmtree(gate, ignore_errors=True)
    failed = [p.returncode for p in processes if p.returncode not in (0, 130)]
    if failed:
        raise WorkerFailed(
            f"{len(failed)} worker process(es) exited with {failed}; the study keeps its finished"
            " trials: run the same command again to resume"
        )
    return study


def _signal_all(processes: list[subprocess.Popen], signum: int) -> None:
    for p in processes:
        if p.poll() is None:
            p.send_signal(signum)


def worker_main(argv: list[str]) -> int:
    """The body of ``python -m fuzzygym.tuners.worker CONFIG_JSON INDEX RUN_STARTED WORKERS``."""
    config = TuneConfig.from_json(argv[0])
    run_started = datetime.datetime.fromisoformat(argv[2]) if len(argv) > 2 else None
    worker = int(argv[1])
    workers = int(argv[3]) if len(argv) > 3 else 1
    try:
        study, objective, _, base = _prepare(config, worker)
        objective.warm_up(base, batched=(config.batch or 1) > 1)
        wait_at_start_gate(worker)
        prepared = (study, objective)
        run_trials(config, worker=worker, run_started=run_started, prepared=prepared, workers=workers)
    except KeyboardInterrupt:
        return 130
    return 0
