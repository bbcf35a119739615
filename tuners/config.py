"""What a tuning study is: :class:`TuneConfig` (every ``tune.py`` option, checked, and the
settings stored with a study, which a resume must repeat) and :class:`TuneOutput`."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fuzzygym import controllers
from fuzzygym.controllers.base import Parameter, load_parameter_file
from fuzzygym.envs import checks
from fuzzygym.envs.cli_args import comma_list, integer, option, seconds
from fuzzygym.envs.tasks import ENV_IDS, TaskSpec, get_task
from fuzzygym.tuners.objective import (
    NOMINAL,
    Constraint,
    Cost,
    TrialFailed,
    draw_scenarios,
    draw_suite_scenarios,
    evaluate,
)
from fuzzygym.tuners.space import select
from fuzzygym.tuners.storage import DEFAULT_STORAGE, is_memory

SAMPLERS = ("tpe", "cmaes", "random", "qmc", "gp")


# A new study's batch when its command gives none (TuneConfig.auto_batch): a robust 100-trial
# study in batches of 25 ran 3.1x faster than one trial at a time (README, docs/SPEED.md).
AUTO_BATCH = 25


SEED_LIMIT = 2**32  # numpy's and Optuna's samplers take seeds in [0, 2**32)


SETTINGS_KEY = "fuzzygym.settings"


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
