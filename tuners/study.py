"""A tuning study: its configuration, sampler and pruner, resume, and worker processes.

``tune(config)`` creates the study on its storage (or loads it: running the same command again
resumes), enqueues the ``paper`` parameter set as the first trial of a new study (so the tuned
result is never worse than the printed one), and runs trials until the study holds
``config.trials`` finished ones — in this process, or in ``config.workers`` processes sharing
the storage.
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from typing import Any

import optuna
from optuna.trial import TrialState

from fuzzygym import controllers
from fuzzygym.controllers.base import Parameter
from fuzzygym.envs.tasks import TaskSpec, get_task
from fuzzygym.tuners.objective import NOMINAL, Constraint, Cost, Objective, draw_scenarios
from fuzzygym.tuners.space import select
from fuzzygym.tuners.storage import DEFAULT_STORAGE, open_storage

SAMPLERS = ("tpe", "cmaes", "random", "gp")
FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)


@dataclass
class TuneConfig:
    """Everything that defines a study (see ``scripts/tune.py --help``)."""

    task: str = "pendubot-swingup"
    controller: str = "pendubot-fuzzy"
    base_params: str = "paper"
    search: list[str] = field(default_factory=list)
    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    trials: int = 100
    timeout: float | None = None
    storage: str = DEFAULT_STORAGE
    study_name: str | None = None
    seed: int = 0
    workers: int = 1
    sampler: str = "tpe"
    objective: str | None = None
    objectives: list[str] = field(default_factory=list)
    constraints: list[str] = field(default_factory=list)
    robust: int = 0
    aggregate: str = "mean"
    progress: bool = True

    def resolved_task(self) -> TaskSpec:
        return get_task(self.task)

    def cost_texts(self) -> list[str]:
        if self.objectives:
            return list(self.objectives)
        return [self.objective or self.resolved_task().tuning_metric]

    def name(self) -> str:
        if self.study_name:
            return self.study_name
        parts = [self.task, self.controller, ",".join(self.cost_texts())]
        if self.search:
            parts.append("+".join(self.search))
        if self.constraints:
            parts.append("s.t. " + ",".join(self.constraints))
        if self.robust:
            parts.append(f"robust{self.robust}-{self.aggregate}")
        return "/".join(parts)

    def parsed_constraints(self) -> list[Constraint]:
        task = self.resolved_task()
        return [Constraint.parse(text, task) for text in self.constraints]

    def validate(self) -> tuple[TaskSpec, list[Parameter], dict[str, Any], list[Cost]]:
        """Check everything before any trial runs; ``ValueError`` names the first problem."""
        task = self.resolved_task()
        base = controllers.make(self.controller, task, self.base_params)
        names = self.search or base.default_search(task)
        parameters = select(base.parameter_space(task), names, self.ranges)
        searched = {p.name for p in parameters}
        fixed = {k: v for k, v in base.params.items() if k not in searched}
        costs = [Cost.parse(text, task) for text in self.cost_texts()]
        constraints = self.parsed_constraints()
        if constraints and self.sampler not in ("tpe", "gp"):
            raise ValueError(f"constraints need the tpe or gp sampler, not {self.sampler!r}")
        if self.sampler not in SAMPLERS:
            raise ValueError(f"sampler {self.sampler!r}; choose one of {list(SAMPLERS)}")
        if len(costs) > 1 and self.sampler != "tpe":
            raise ValueError("multi-objective studies use NSGA-II; leave --sampler at its default")
        for name, value, low in (
            ("trials", self.trials, 1),
            ("workers", self.workers, 1),
            ("robust", self.robust, 0),
        ):
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise ValueError(f"{name} = {value!r} must be an integer >= {low}")
        if self.timeout is not None and not self.timeout > 0:
            raise ValueError(f"timeout = {self.timeout!r} must be > 0 seconds")
        if self.aggregate not in ("mean", "cvar"):
            raise ValueError(f"aggregate = {self.aggregate!r}; choose 'mean' or 'cvar'")
        return task, parameters, fixed, costs

    def to_json(self) -> str:
        return json.dumps(dataclasses.asdict(self))

    @classmethod
    def from_json(cls, text: str) -> TuneConfig:
        data = json.loads(text)
        data["ranges"] = {k: tuple(v) for k, v in data.get("ranges", {}).items()}
        return cls(**data)


def make_sampler(name: str, seed: int, n_objectives: int) -> optuna.samplers.BaseSampler:
    """Samplers read constraints from the trials themselves (``Trial.set_constraint``)."""
    if n_objectives > 1:
        return optuna.samplers.NSGAIISampler(seed=seed)
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed, n_startup_trials=10)
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    return optuna.samplers.GPSampler(seed=seed)


def open_study(config: TuneConfig, seed_offset: int = 0) -> optuna.Study:
    n_objectives = len(config.cost_texts())
    return optuna.create_study(
        study_name=config.name(),
        storage=open_storage(config.storage),
        sampler=make_sampler(config.sampler, config.seed + seed_offset, n_objectives),
        pruner=optuna.pruners.MedianPruner(n_startup_trials=5, n_warmup_steps=2),
        directions=["minimize"] * n_objectives,
        load_if_exists=True,
    )


def finished_trials(study: optuna.Study) -> int:
    return len(study.get_trials(deepcopy=False, states=FINISHED))


def run_trials(config: TuneConfig, seed_offset: int = 0, progress: bool | None = None) -> optuna.Study:
    """Run this process's share of the study until it holds ``config.trials`` finished trials."""
    task, parameters, fixed, costs = config.validate()
    study = open_study(config, seed_offset)
    remaining = config.trials - finished_trials(study)
    if remaining <= 0:
        return study
    scenarios = draw_scenarios(task, config.robust, config.seed) if config.robust else [NOMINAL]
    objective = Objective(
        config.controller,
        task,
        parameters,
        fixed,
        costs,
        scenarios,
        config.aggregate,
        config.seed,
        seed_offset,
        config.parsed_constraints(),
    )
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study.optimize(
        objective,
        n_trials=remaining,
        timeout=config.timeout,
        callbacks=[optuna.study.MaxTrialsCallback(config.trials, states=FINISHED)],
        show_progress_bar=config.progress if progress is None else progress,
        gc_after_trial=False,
    )
    return study


def tune(config: TuneConfig) -> optuna.Study:
    """Create or resume the study and run it to its trial budget (or timeout)."""
    _, parameters, fixed, _ = config.validate()
    study = open_study(config)
    if not study.trials:
        paper = controllers.make(config.controller, config.task, config.base_params).params
        study.enqueue_trial(
            {p.name: paper[p.name] for p in parameters}, user_attrs={"set": config.base_params}
        )
    if config.workers == 1:
        return run_trials(config)
    return _run_workers(config, study)


def _run_workers(config: TuneConfig, study: optuna.Study) -> optuna.Study:
    """``config.workers`` processes on one storage; this one shows their progress."""
    worker_config = dataclasses.replace(config, workers=1, progress=False)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    processes = [
        subprocess.Popen(
            [sys.executable, "-m", "fuzzygym.tuners.worker", worker_config.to_json(), str(i)],
            env=env,
        )
        for i in range(config.workers)
    ]
    from tqdm import tqdm

    with tqdm(total=config.trials, desc=f"{config.workers} workers", disable=not config.progress) as bar:
        while any(p.poll() is None for p in processes):
            bar.n = min(config.trials, finished_trials(study))
            bar.refresh()
            time.sleep(0.5)
        bar.n = min(config.trials, finished_trials(study))
        bar.refresh()
    failed = [p.returncode for p in processes if p.returncode != 0]
    if failed:
        raise RuntimeError(f"{len(failed)} worker process(es) exited with {failed}")
    return study
