"""The trade-off a robust study explored: its trials' nominal headline against their robustness,
with the board's rows placed on the same axes, and every row checked on worlds no study saw.

A *robust study* here is one run with ``--robust N --worlds suite``: each trial scored on the
nominal plant and ``N`` worlds of the robustness suite's kinds at drawn levels
(:meth:`fuzzygym.tuners.config.TuneConfig.robust_worlds`), recording the nominal episode's
metrics and ``robustness`` (per category the share of successful episodes, their mean). The
shipped tuned set ``tuned/<task>/<controller>.yaml`` names the study in its ``command:`` (the
``scripts/tune.py`` command that made it, parsed here with the tuner's own options), and its
trials lie beside it in ``<controller>.trials.csv`` (``number,state,value_0[,...]`` then
``metric:<name>`` columns, as :func:`fuzzygym.tuners.report.write_trials_csv` writes them).

For each task with such a study, :func:`pareto_for_task` returns, per set of worlds (studies of
the same ``--robust`` and ``--seed`` share theirs), a :class:`ParetoData`: the studies' trials
(x: the task's headline metric of the nominal episode, y: ``metric:robustness``) and the rows
to mark on them, each evaluated with :func:`fuzzygym.tuners.objective.evaluate_many` (one
batched rollout per controller) on the study's worlds at the study's seed, as a trial of the
study would be, and on :data:`UNSEEN_WORLDS` worlds drawn from :data:`UNSEEN_SEED` (other draws
and levels of the same kinds: the check on perturbations the study never saw):

* ``paper`` and ``tuned``: the studied controller's printed set and its shipped tuned set;
* ``classical``: every other non-learned controller on the task that ships no tuned set (the
  board's classical baselines: they have no tunable set of their own);
* ``learned``: every learned policy with a trained model for the task.

A perturbed world whose episode diverges is a failed world there, as in the study; a set whose
nominal episode diverges (which ``evaluate_many`` reports as failed) is run again episode by
episode, where a diverged episode counts as a failure (robustness) and the diverged nominal
episode leaves the headline NaN. Nothing here raises for a
controller's behaviour; a trials table that cannot be read, or a study command that does not
parse, raises ``ValueError`` naming the file.
"""

from __future__ import annotations

import argparse
import csv
import math
import shlex
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fuzzygym.controllers.batch import make_batch
from fuzzygym.controllers.rollout import run_batch
from fuzzygym.envs.cli_args import add_options
from fuzzygym.envs.cli_args import values as option_values
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation.metrics import headline_metric, higher_is_better
from fuzzygym.leaderboard.protocol import LEARNED_LABELS, TUNED_ROOTS, is_learned, tuned_file
from fuzzygym.tuners.config import TuneConfig, TuneOutput
from fuzzygym.tuners.objective import Cost, draw_suite_scenarios, evaluate_many, robustness_share

if TYPE_CHECKING:
    from fuzzygym.envs.tasks import TaskSpec
    from fuzzygym.tuners.config import TuneConfig

# The unseen worlds: drawn from a seed no study uses (a study's seed is below 2**31; this one is
# fixed so that every row, every board, is checked on the same worlds), 8 of each drawn category.
UNSEEN_SEED = 1_000_003
UNSEEN_WORLDS = 64
KINDS = ("paper", "tuned", "classical", "learned")
STATES = ("COMPLETE", "PRUNED", "FAIL", "RUNNING", "WAITING")
ROBUSTNESS_COLUMN = "metric:robustness"


@dataclass(frozen=True)
class TrialPoint:
    """One trial of a study as its trials table has it: the nominal headline (NaN where empty:
    a pruned or failed trial, a swing-up not caught) and its robustness on the study's worlds."""

    number: int
    state: str
    headline: float
    robustness: float

    @property
    def plotted(self) -> bool:
        """A finished trial with both numbers (the others are left out of the plot)."""
        return self.state == "COMPLETE" and math.isfinite(self.headline) and math.isfinite(self.robustness)


@dataclass(frozen=True)
class Study:
    """A robust study on the suite's worlds behind a tuned set."""

    controller: str
    task: str
    tuned: Path  # the tuned set's YAML
    trials_csv: Path
    command: str
    config: TuneConfig
    trials: tuple[TrialPoint, ...]

    @property
    def robust(self) -> int:
        return int(self.config.robust)

    @property
    def seed(self) -> int:
        return int(self.config.seed)

    @property
    def ends(self) -> float:
        return float(self.config.world_ends)

    @property
    def aggregate(self) -> str:
        return str(self.config.aggregate)

    def plotted(self) -> list[TrialPoint]:
        return [t for t in self.trials if t.plotted]


@dataclass(frozen=True)
class Mark:
    """A board row placed on a study's axes: its nominal headline (the study's seed, as a trial's),
    its robustness on the study's worlds, on the unseen worlds, and on the board's suite (the
    row's ``robustness`` column, ``None`` where the board has no such row)."""

    controller: str
    params: str  # paper, tuned or trained
    kind: str  # one of KINDS
    headline: float
    robustness: float
    unseen: float
    suite: float | None = None
    robustness_by_category: dict[str, float] = field(default_factory=dict)
    unseen_by_category: dict[str, float] = field(default_factory=dict)
    note: str = ""  # where the nominal episode diverged: "2 of 17 episodes diverged"

    @property
    def label(self) -> str:
        return f"{self.controller} ({self.params})"


@dataclass(frozen=True)
class ParetoData:
    """One task's studies on one set of worlds, and the rows marked on them."""

    task: str
    metric: str  # the headline metric (x)
    higher_is_better: bool  # of the headline
    worlds: int  # the study's drawn worlds (besides the nominal one)
    seed: int  # the study's seed: its worlds and every episode's
    unseen_worlds: int
    unseen_seed: int
    studies: tuple[Study, ...]
    marks: tuple[Mark, ...]
    seconds: float = 0.0  # what evaluating the marks took
    figure: str | None = None  # the plot, where the board put it

    @property
    def x_label(self) -> str:
        better = "higher" if self.higher_is_better else "lower"
        return f"nominal {self.metric} ({better} is better)"

    @property
    def y_label(self) -> str:
        return f"robustness on the study's {self.worlds} worlds (share of successes per category)"


# --- reading a study ------------------------------------------------------------------------


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):
        raise ValueError(message)


SEPARATORS = ("&&", "||", ";", "|")


def _tune_argv(command: str) -> list[str] | None:
    """The tune.py arguments of a ``command:`` line (``python scripts/tune.py ...``, or ``make
    tune [ARGS="..."]``; of several commands chained with ``&&`` or ``;``, the last tune.py
    one: the study that made the set); ``None`` for a command that is not the tuner's."""
    try:
        tokens = shlex.split(command)
    except ValueError:
        return None
    segments: list[list[str]] = [[]]
    for token in tokens:
        if token in SEPARATORS:
            segments.append([])
        elif token.endswith(";") and token != ";":
            segments[-1].append(token[:-1])
            segments.append([])
        else:
            segments[-1].append(token)
    found = None
    for segment in segments:
        for i, token in enumerate(segment):
            if token.endswith("tune.py"):
                found = segment[i + 1 :]
                break
        else:
            if len(segment) >= 2 and Path(segment[0]).name == "make" and "tune" in segment[1:]:
                args = [t.split("=", 1)[1] for t in segment if t.startswith("ARGS=")]
                found = shlex.split(args[-1]) if args else []
    return found


def _on_suite(argv: Sequence[str]) -> bool:
    """Whether tune.py arguments ask for worlds of the suite's kinds (``--worlds suite``)."""
    pairs = zip(argv, [*argv[1:], ""])
    return any((a == "--worlds" and b == "suite") or a == "--worlds=suite" for a, b in pairs)


def study_config(
    command: str, source: str | Path = "the tuned set", suite_only: bool = False
) -> TuneConfig | None:
    """The :class:`~fuzzygym.tuners.config.TuneConfig` a tune.py ``command`` ran, parsed with
    the tuner's own options; ``None`` when the command is not the tuner's, or with
    ``suite_only`` when it does not ask for ``--worlds suite`` (a set from another study, whose
    options are then not checked). ``ValueError`` naming ``source`` when its options do not
    parse."""

    argv = _tune_argv(command)
    if argv is None or (suite_only and not _on_suite(argv)):
        return None
    parser = _Parser(prog="tune.py", add_help=False)
    add_options(parser, TuneConfig, TuneOutput)
    try:
        args = parser.parse_args(argv)
        return TuneConfig(**option_values(TuneConfig, args), progress=False)
    except ValueError as error:
        raise ValueError(f"{source}: its command {command!r} does not parse as tune.py's: {error}") from None


def _number(text: str | None, path: Path, column: str, line: int) -> float:
    if text is None:
        raise ValueError(f"{path}: line {line} has no cell in column {column!r}")
    text = text.strip()
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{path}: column {column!r}, line {line}: {text!r} is not a number") from None


def read_trials(path: str | Path, metric: str) -> tuple[TrialPoint, ...]:
    """The trials of a study's table: per row its ``number``, ``state``, ``metric:<metric>``
    (the headline) and ``metric:robustness``. ``ValueError`` naming the file and the column when
    the file is missing, a column is missing, or a cell is not what its column holds."""
    path = Path(path)
    headline_column = f"metric:{metric}"
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"trials table {path} cannot be read ({error})") from None
    reader = csv.DictReader(text.splitlines())
    columns = list(reader.fieldnames or [])
    for column in ("number", "state", headline_column, ROBUSTNESS_COLUMN):
        if column not in columns:
            raise ValueError(
                f"{path}: no column {column!r} (it has {', '.join(columns) or 'none'}); a robust study's"
                " trials table has number, state, value_0... and metric:<name> columns"
            )
    trials = []
    for line, row in enumerate(reader, start=2):
        if None in row:
            raise ValueError(f"{path}: line {line} has more cells than the header's {len(columns)} columns")
        number = _number(row["number"], path, "number", line)
        if not (math.isfinite(number) and number == int(number) and number >= 0):
            raise ValueError(f"{path}: column 'number', line {line}: {row['number']!r} is not a trial number")
        state = (row["state"] or "").strip()
        if state not in STATES:
            raise ValueError(
                f"{path}: column 'state', line {line}: {state!r} is not a trial state ({', '.join(STATES)})"
            )
        trials.append(
            TrialPoint(
                int(number),
                state,
                _number(row[headline_column], path, headline_column, line),
                _number(row[ROBUSTNESS_COLUMN], path, ROBUSTNESS_COLUMN, line),
            )
        )
    return tuple(trials)


def trials_path(tuned: Path, controller: str) -> Path:
    """The trials table beside a tuned set's YAML."""
    return tuned.parent / f"{controller}.trials.csv"


def _roots(roots: Iterable[str | Path] | None) -> list[Path]:

    return [Path(r) for r in (TUNED_ROOTS if roots is None else roots)]


def _tuned_in(roots: Sequence[Path], controller: str, task: str) -> Path | None:
    for root in roots:
        path = root / task / f"{controller}.yaml"
        if path.is_file():
            return path
    return None


def read_study(tuned: str | Path, controller: str, task: TaskSpec) -> Study | None:
    """The robust study on the suite's worlds behind the tuned set ``tuned`` (its YAML), or
    ``None`` when the set came from another study (nominal, mixed worlds, no ``command:``) or
    has no trials table beside it."""
    import yaml

    tuned = Path(tuned)
    try:
        data = yaml.safe_load(tuned.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        raise ValueError(f"tuned set {tuned} cannot be read ({error})") from None
    command = data.get("command") if isinstance(data, dict) else None
    if not isinstance(command, str) or not command.strip():
        return None
    config = study_config(" ".join(command.split()), tuned, suite_only=True)
    if config is None or not config.robust or config.worlds != "suite":
        return None
    if str(config.task) != task.name or config.controller != controller:
        raise ValueError(
            f"{tuned}: its command tunes {config.controller} on {config.task},"
            f" not {controller} on {task.name}"
        )
    csv_path = trials_path(tuned, controller)
    if not csv_path.is_file():
        return None
    trials = read_trials(csv_path, headline_metric(task))
    return Study(controller, task.name, tuned, csv_path, " ".join(command.split()), config, trials)


def find_studies(task: TaskSpec | str, roots: Iterable[str | Path] | None = None) -> list[Study]:
    """The robust studies on the suite's worlds behind the tuned sets of ``task`` (in the first
    of ``roots`` that has a controller's set: by default the leaderboard's, runs/tuned/ then the
    shipped tuned/), in the registry's order of controllers."""
    from fuzzygym import controllers

    spec = get_task(task) if isinstance(task, str) else task
    folders = _roots(roots)
    studies = []
    for name in controllers.registry.names():
        if spec.name not in controllers.get_controller(name).supported_tasks or is_learned(name):
            continue
        tuned = _tuned_in(folders, name, spec.name)
        if tuned is None:
            continue
        study = read_study(tuned, name, spec)
        if study is not None:
            studies.append(study)
    return studies


# --- evaluating the rows to mark -------------------------------------------------------------


@dataclass(frozen=True)
class _Outcome:
    headline: float
    robustness: float
    by_category: dict[str, float]
    note: str = ""


def _shares(metrics: Mapping[str, Any]) -> tuple[float, dict[str, float]]:
    by_category = {
        key.removeprefix("robustness_"): float(value)
        for key, value in metrics.items()
        if key.startswith("robustness_")
    }
    return float(metrics.get("robustness", math.nan)), by_category


def _finite(value: Any) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        return math.nan
    return x if math.isfinite(x) else math.nan


def evaluate_sets(
    controller: str,
    task: TaskSpec,
    sets: Sequence[Mapping[str, Any]],
    scenarios: Sequence[Any],
    seed: int,
) -> list[_Outcome]:
    """Each of ``sets`` of ``controller`` on ``scenarios`` (the nominal world first) at ``seed``:
    one :func:`~fuzzygym.tuners.objective.evaluate_many` call (the task's tuning cost, which
    reads what a trial reads; a failure cost, so that a perturbed world that diverges is a
    failed world, as in a study on the suite's worlds: the cost itself is not read); a set it
    reports failed (its nominal episode diverged) is run again episode by episode
    (:func:`_episode_by_episode`)."""

    metric = headline_metric(task)
    cost = Cost.parse(task.tuning_metric, task)
    results = evaluate_many(
        controller, task, list(sets), [cost], list(scenarios), seed=seed, failure_cost=0.0
    )
    outcomes = []
    for values, result in zip(sets, results):
        if isinstance(result, tuple):
            robustness, by_category = _shares(result[1])
            outcomes.append(_Outcome(_finite(result[1].get(metric)), robustness, by_category))
        else:
            outcomes.append(_episode_by_episode(controller, task, values, scenarios, seed))
    return outcomes


def _episode_by_episode(
    controller: str, task: TaskSpec, values: Mapping[str, Any], scenarios: Sequence[Any], seed: int
) -> _Outcome:
    """One set on ``scenarios``, each episode on its own (a diverged one stops only itself and
    counts as a failure; a diverged nominal episode leaves the headline NaN)."""

    metric = headline_metric(task)
    traces = run_batch(
        make_batch(controller, task, [dict(values)] * len(scenarios)),
        [seed] * len(scenarios),
        perturbations=[scenario.entry(task) for scenario in scenarios],
    )
    kept = [i for i, trace in enumerate(traces) if not trace.diverged]
    computed = dict(
        zip(kept, metric_functions.compute_many([traces[i] for i in kept], task, {"success", metric}))
    )
    successes = [float(computed[i]["success"]) if i in computed else 0.0 for i in range(len(traces))]
    robustness, by_category = _shares(robustness_share(scenarios, successes))
    headline = _finite(computed[0].get(metric)) if 0 in computed else math.nan
    diverged = len(traces) - len(kept)
    note = f"{diverged} of {len(traces)} episodes diverged" if diverged else ""
    return _Outcome(headline, robustness, by_category, note)


@dataclass(frozen=True)
class _Row:
    controller: str
    params: str
    kind: str
    values: dict[str, Any]


def rows_to_mark(task: TaskSpec, studies: Sequence[Study], learned: bool = True) -> list[_Row]:
    """The rows placed on ``studies``' axes, in the registry's order of controllers: each studied
    controller's paper and tuned sets; every non-learned controller on the task without a tuned
    set (:func:`fuzzygym.leaderboard.protocol.tuned_file`) or study (the classical baselines);
    with ``learned``, every learned policy with a trained model (``{"model": path}``)."""
    from fuzzygym import baselines, controllers

    studied = {study.controller: study for study in studies}
    rows = []
    for name in controllers.registry.names():
        if task.name not in controllers.get_controller(name).supported_tasks:
            continue
        if name in studied:
            tuned = controllers.load_parameter_file(studied[name].tuned)
            rows += [_Row(name, "paper", "paper", {}), _Row(name, "tuned", "tuned", dict(tuned))]
        elif is_learned(name) and learned:
            for label in LEARNED_LABELS:
                model = baselines.find_model(task.name, name, robust=label == "robust")
                if model is not None:
                    rows.append(_Row(name, label, "learned", {"model": str(model)}))
        elif tuned_file(name, task.name) is None:
            rows.append(_Row(name, "paper", "classical", {}))
    return rows


def _suite_robustness(board_rows: Sequence[Mapping[str, Any]], row: _Row) -> float | None:
    for board_row in board_rows:
        if board_row.get("controller") == row.controller and board_row.get("params") == row.params:
            value = board_row.get("robustness")
            return None if value is None else _finite(value)
    return None


@dataclass(frozen=True)
class _Unit:
    """One controller's rows on one draw of worlds: one :func:`evaluate_sets` call (picklable,
    for a worker process): ``worlds`` drawn from ``draw`` (``draw_suite_scenarios``, the
    study's worlds as :meth:`TuneConfig.robust_worlds` draws them), every episode of ``seed``."""

    task: str
    controller: str
    sets: tuple[tuple[tuple[str, Any], ...], ...]  # each set's values as sorted items
    worlds: int
    draw: int
    seed: int
    ends: float = 0.0  # the study's --world-ends

    def cost(self) -> float:
        """A guess of its seconds (control periods x (a batch's period + its copies)), for the
        longest first."""

        return get_task(self.task).horizon_steps * (1.0 + 0.01 * len(self.sets) * (self.worlds + 1))


def run_unit(unit: _Unit) -> tuple[list[_Outcome], float]:
    """The outcomes of ``unit``'s sets, and the seconds they took."""

    started = time.perf_counter()
    spec = get_task(unit.task)
    scenarios = draw_suite_scenarios(spec, unit.worlds, unit.draw, unit.ends)
    outcomes = evaluate_sets(unit.controller, spec, [dict(v) for v in unit.sets], scenarios, unit.seed)
    return outcomes, time.perf_counter() - started


def _units(
    task: str, rows: Sequence[_Row], worlds: int, draw: int, seed: int, ends: float = 0.0
) -> dict[_Unit, list[_Row]]:
    """The rows as units: one per controller."""
    by_controller: dict[str, list[_Row]] = {}
    for row in rows:
        by_controller.setdefault(row.controller, []).append(row)
    return {
        _Unit(
            task, controller, tuple(tuple(sorted(r.values.items())) for r in group), worlds, draw, seed, ends
        ): group
        for controller, group in by_controller.items()
    }


def run_units(units: Iterable[_Unit], workers: int = 1) -> dict[_Unit, tuple[list[_Outcome], float]]:
    """Every unit's outcomes: in this process, or with ``workers > 1`` in that many spawned
    processes (the longest first, one unit at a time to whichever is idle)."""
    order = sorted(set(units), key=lambda u: -u.cost())
    if workers <= 1 or len(order) <= 1:
        return {unit: run_unit(unit) for unit in order}
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(min(workers, len(order)), mp_context=context) as pool:
        return dict(zip(order, pool.map(run_unit, order)))


def unseen_scenarios(task: TaskSpec, n: int = UNSEEN_WORLDS, seed: int = UNSEEN_SEED) -> list[Any]:
    """The nominal world and ``n`` worlds of the suite's kinds drawn from ``seed``: other draws
    and levels than a study's (:func:`~fuzzygym.tuners.objective.draw_suite_scenarios`); the
    unseen check runs its episodes with the same seed."""

    return list(draw_suite_scenarios(task, n, seed))


@dataclass
class _Plan:
    """A task's studies on one draw of worlds, its rows, and their units (on the study's worlds,
    on the unseen ones)."""

    task: TaskSpec
    robust: int
    seed: int
    studies: list[Study]
    rows: list[_Row]
    seen: dict[_Unit, list[_Row]]
    unseen: dict[_Unit, list[_Row]]


def _plans(
    spec: TaskSpec, roots: Iterable[str | Path] | None, unseen_worlds: int, unseen_seed: int, learned: bool
) -> list[_Plan]:
    studies = find_studies(spec, roots)
    groups: dict[tuple[int, int, float], list[Study]] = {}
    for study in studies:
        if study.seed == unseen_seed:
            raise ValueError(
                f"{study.tuned}: its study's seed {study.seed} draws the worlds the unseen check uses;"
                f" check on another seed (unseen_seed) or re-tune with another --seed"
            )
        groups.setdefault((study.robust, study.seed, study.ends), []).append(study)
    plans = []
    for (robust, seed, ends), members in groups.items():
        rows = rows_to_mark(spec, members, learned)
        plans.append(
            _Plan(
                spec,
                robust,
                seed,
                members,
                rows,
                _units(spec.name, rows, robust, seed, seed, ends),
                _units(spec.name, rows, unseen_worlds, unseen_seed, unseen_seed),
            )
        )
    return plans


def _assemble(
    plan: _Plan,
    results: Mapping[_Unit, tuple[list[_Outcome], float]],
    board_rows: Sequence[Mapping[str, Any]],
    unseen_worlds: int,
    unseen_seed: int,
) -> ParetoData:

    def outcomes(units: Mapping[_Unit, list[_Row]]) -> dict[tuple[str, str], _Outcome]:
        out: dict[tuple[str, str], _Outcome] = {}
        for unit, group in units.items():
            out.update({(r.controller, r.params): o for r, o in zip(group, results[unit][0])})
        return out

    seen, unseen = outcomes(plan.seen), outcomes(plan.unseen)
    task_rows = [r for r in board_rows if r.get("task") == plan.task.name]
    marks = []
    for row in plan.rows:
        on_study, on_unseen = seen[row.controller, row.params], unseen[row.controller, row.params]
        note = "; ".join(
            f"{where}: {o.note}" for where, o in (("study", on_study), ("unseen", on_unseen)) if o.note
        )
        marks.append(
            Mark(
                row.controller,
                row.params,
                row.kind,
                on_study.headline,
                on_study.robustness,
                on_unseen.robustness,
                _suite_robustness(task_rows, row),
                on_study.by_category,
                on_unseen.by_category,
                note,
            )
        )
    metric = headline_metric(plan.task)
    return ParetoData(
        plan.task.name,
        metric,
        higher_is_better(metric),
        plan.robust,
        plan.seed,
        unseen_worlds,
        unseen_seed,
        tuple(plan.studies),
        tuple(marks),
        sum(results[u][1] for u in [*plan.seen, *plan.unseen]),
    )


def pareto_for_task(
    task: TaskSpec | str,
    board_rows: Sequence[Mapping[str, Any]] = (),
    roots: Iterable[str | Path] | None = None,
    unseen_worlds: int = UNSEEN_WORLDS,
    unseen_seed: int = UNSEEN_SEED,
    learned: bool = True,
    workers: int = 1,
) -> list[ParetoData]:
    """Per set of worlds the robust studies of ``task`` used (``--robust`` and ``--seed``; one
    in the usual case), their trials and the rows to mark (:func:`rows_to_mark`) evaluated on
    those worlds (at the study's seed) and on the unseen ones (at ``unseen_seed``); ``[]`` when
    the task has no robust study on the suite's worlds with a trials table. ``board_rows``: the
    leaderboard's rows, whose ``robustness`` (the suite's) each mark carries. ``workers``: the
    processes the evaluations share (:func:`run_units`). ``ValueError`` when a study's seed is
    ``unseen_seed``."""

    spec = get_task(task) if isinstance(task, str) else task
    return pareto_for_rows(
        [*board_rows, {"task": spec.name}], roots, learned, workers, unseen_worlds, unseen_seed
    ).get(spec.name, [])


def pareto_for_rows(
    rows: Sequence[Mapping[str, Any]],
    roots: Iterable[str | Path] | None = None,
    learned: bool = True,
    workers: int = 1,
    unseen_worlds: int = UNSEEN_WORLDS,
    unseen_seed: int = UNSEEN_SEED,
) -> dict[str, list[ParetoData]]:
    """:func:`pareto_for_task` of every task of the board's ``rows`` that has a robust study
    (the others are left out), every task's evaluations shared among ``workers`` processes."""

    tasks = [t for t in dict.fromkeys(str(r.get("task", "")) for r in rows) if t]
    plans = {task: _plans(get_task(task), roots, unseen_worlds, unseen_seed, learned) for task in tasks}
    units = [u for items in plans.values() for plan in items for u in (*plan.seen, *plan.unseen)]
    results = run_units(units, workers)
    return {
        task: [_assemble(plan, results, rows, unseen_worlds, unseen_seed) for plan in items]
        for task, items in plans.items()
        if items
    }


# --- the front, and the data as JSON ---------------------------------------------------------


def front(points: Iterable[tuple[float, float]], higher_x: bool = False) -> list[tuple[float, float]]:
    """The non-dominated ``(x, y)`` points (``y`` higher is better; ``x`` lower unless
    ``higher_x``), best ``x`` first; non-finite points are left out, duplicates kept once."""
    finite = sorted(
        {(float(x), float(y)) for x, y in points if math.isfinite(x) and math.isfinite(y)},
        key=lambda p: (-p[0] if higher_x else p[0], -p[1]),
    )
    kept: list[tuple[float, float]] = []
    for x, y in finite:
        if not kept or y > kept[-1][1]:
            kept.append((x, y))
    return kept


def study_front(data: ParetoData, study: Study) -> list[tuple[float, float]]:
    return front(((t.headline, t.robustness) for t in study.plotted()), data.higher_is_better)


def figure_name(data: ParetoData, index: int = 0) -> str:
    """``<task>-pareto.png``, and for a task's further sets of worlds ``<task>-pareto-<k>.png``."""
    return f"{data.task}-pareto.png" if index == 0 else f"{data.task}-pareto-{index + 1}.png"


def with_figure(data: ParetoData, figure: str) -> ParetoData:
    return replace(data, figure=figure)


def to_json(data: ParetoData) -> dict[str, Any]:
    """The data as plain values for leaderboard.json: the studies (their command, trials table,
    trial counts and front, not every trial) and the marks."""
    return {
        "task": data.task,
        "metric": data.metric,
        "worlds": data.worlds,
        "seed": data.seed,
        "unseen_worlds": data.unseen_worlds,
        "unseen_seed": data.unseen_seed,
        "figure": data.figure,
        "studies": [
            {
                "controller": s.controller,
                "command": s.command,
                "trials_csv": _shown(s.trials_csv),
                "trials": len(s.trials),
                "plotted": len(s.plotted()),
                "front": [list(p) for p in study_front(data, s)],
            }
            for s in data.studies
        ],
        "marks": [asdict(m) for m in data.marks],
    }


def _shown(path: Path) -> str:
    """``path`` relative to the working directory where it lies below it (the repository's
    tuned/ from run-all), else as it is."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def describe(data: ParetoData) -> str:
    """One sentence on what the data holds: the studies, their trials, the worlds."""
    studies = "; ".join(
        f"{s.controller}, {s.aggregate} over the worlds: {len(s.plotted())} of {len(s.trials)} trials"
        f" plotted, {len(study_front(data, s))} on its front"
        for s in data.studies
    )
    return (
        f"The robust studies' trials ({studies}), each scored on the nominal plant and {data.worlds} worlds"
        f" of the suite's kinds drawn from seed {data.seed}. Each marked row is evaluated as a trial of the"
        f" study is (nominal {data.metric} of seed {data.seed}; robustness on the study's worlds), and on"
        f" {data.unseen_worlds} unseen worlds (seed {data.unseen_seed}: other draws and levels the study"
        " never saw); suite: the board's robustness column."
    )


__all__ = [
    "KINDS",
    "UNSEEN_SEED",
    "UNSEEN_WORLDS",
    "Mark",
    "ParetoData",
    "Study",
    "TrialPoint",
    "describe",
    "evaluate_sets",
    "figure_name",
    "find_studies",
    "front",
    "pareto_for_rows",
    "pareto_for_task",
    "read_study",
    "read_trials",
    "rows_to_mark",
    "run_unit",
    "run_units",
    "study_config",
    "study_front",
    "to_json",
    "unseen_scenarios",
    "with_figure",
]
