"""What a finished study leaves behind: the best parameters where ``controllers.make`` loads
them, a table of its trials beside them, a comparison with the ``paper`` set, and plots."""

from __future__ import annotations

import csv
import math
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import optuna
import yaml
from optuna.trial import TrialState

from fuzzygym import controllers
from fuzzygym.controllers.adapter import EpisodeTrace
from fuzzygym.evaluation.metrics import wrapped_error
from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners.config import SETTINGS_KEY, TuneConfig
from fuzzygym.tuners.objective import NOMINAL, Cost, evaluate
from fuzzygym.tuners.storage import folder_problem
from fuzzygym.tuners.study import inside

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

TUNED_DIR = Path("runs/tuned")
MAIN_METRICS = (
    "itae",
    "ise",
    "overshoot",
    "settling_time",
    "steady_state_error",
    "effort",
    "success",
    "swingup_time",
)


def tuned_path(task: str, controller: str, root: Path = TUNED_DIR) -> Path:
    """Where the best parameters of ``controller`` on ``task`` are saved (and loaded from)."""
    return root / task / f"{controllers.registry.file_stem(controller)}.yaml"


def trials_path(task: str, controller: str, root: Path = TUNED_DIR) -> Path:
    """The study's trials table, written beside the saved set (:func:`write_trials_csv`)."""
    return root / task / f"{controllers.registry.file_stem(controller)}.trials.csv"


PERIODS_COLUMN = "periods"
PARAM_PREFIX = "param:"  # a searched parameter's column in the trials table


def write_trials_csv(study: optuna.Study, path: Path) -> Path:
    """One row per trial of ``study``: ``number,state,value_0[,value_1...]``, ``periods`` (the
    control periods the trial simulated, its user attribute: a pruned trial's up to where it
    stopped; empty for a trial that ran none, failed over the budget or aborted, or that predates
    the attribute), ``param:<name>`` for every searched parameter (sorted; the trial's value,
    exactly: what its set was), then ``metric:<name>`` for every name in any trial's
    ``user_attrs["metrics"]`` (sorted; an empty cell where a trial lacks it, and empty values for
    a trial that has none, pruned or failed). Robust studies record there the nominal metrics and
    ``robustness``/``robustness_<category>``. Every cell is a function of the study's settings
    (its CPU time is not in the table: a re-run compares cell by cell).
    """
    trials = sorted(study.get_trials(deepcopy=False), key=lambda t: t.number)
    n_values = len(study.directions)
    params = sorted({str(k) for t in trials for k in t.params})
    names = sorted({str(k) for t in trials for k in (t.user_attrs.get("metrics") or {})})
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(
            [
                "number",
                "state",
                *(f"value_{i}" for i in range(n_values)),
                PERIODS_COLUMN,
                *(f"{PARAM_PREFIX}{n}" for n in params),
                *(f"metric:{n}" for n in names),
            ]
        )
        for t in trials:
            values = list(t.values) if t.values is not None else []
            values = (values + [""] * n_values)[:n_values]
            metrics = t.user_attrs.get("metrics") or {}
            periods = t.user_attrs.get("periods", "")
            searched = [t.params.get(n, "") for n in params]
            writer.writerow(
                [t.number, t.state.name, *values, periods, *searched, *(metrics.get(n, "") for n in names)]
            )
    return path


def study_cost(trials: Sequence[optuna.trial.FrozenTrial]) -> dict[str, Any]:
    """What a study's trials cost, from their user attributes (:meth:`Objective.record_cost`):
    ``simulated_periods`` (int) and ``cpu_seconds`` (float) summed over the trials that recorded
    them, and ``unrecorded``, the finished (complete or pruned) trials that did not (run before
    the tuner recorded them: the sums then leave them out)."""
    periods, cpu, unrecorded = 0, 0.0, 0
    for t in trials:
        if "periods" in t.user_attrs:
            periods += int(t.user_attrs["periods"])
            cpu += float(t.user_attrs.get("cpu_seconds", 0.0))
        elif t.state in (TrialState.COMPLETE, TrialState.PRUNED):
            unrecorded += 1
    return {"simulated_periods": periods, "cpu_seconds": cpu, "unrecorded": unrecorded}


MAKING_COST_KEY = "making_cost"


def merge_making_cost(
    record: dict[str, Any], studies: Sequence[dict[str, Any]] = (), choices: Sequence[dict[str, Any]] = ()
) -> dict[str, Any]:
    """``record`` (a saved set's fields) with its :data:`MAKING_COST_KEY` block holding
    ``studies`` (each ``{study, trials, simulated_periods, cpu_seconds, ...}``, replacing an entry
    of the same ``study``) and ``choices`` (each ``{chose, simulated_periods, cpu_seconds, ...}``,
    replacing one with the same ``chose``), and its sums again: ``search`` the studies', ``choice``
    the choices', ``simulated_periods`` and ``cpu_seconds`` both (what the set cost to make, in the
    unit every leaderboard row uses). The order of the other fields is kept."""
    block = dict(record.get(MAKING_COST_KEY) or {})
    merged: dict[str, list[dict[str, Any]]] = {}
    for key, name, new in (("studies", "study", studies), ("choices", "chose", choices)):
        entries = {str(e[name]): dict(e) for e in block.get(key) or []}
        entries.update({str(e[name]): dict(e) for e in new})
        merged[key] = list(entries.values())

    def total(entries: list[dict[str, Any]]) -> dict[str, Any]:
        return {
            "simulated_periods": int(sum(int(e["simulated_periods"]) for e in entries)),
            "cpu_seconds": round(sum(float(e["cpu_seconds"]) for e in entries), 1),
        }

    search, choice = total(merged["studies"]), total(merged["choices"])
    out = {
        **total(merged["studies"] + merged["choices"]),
        "search": search,
        "choice": choice,
        "studies": merged["studies"],
        "choices": merged["choices"],
    }
    out.update({k: v for k, v in block.items() if k not in out})  # e.g. how it was measured
    return {**record, MAKING_COST_KEY: out}


PARAMETER_RTOL = 1e-12  # a re-run's saved parameters against the shipped ones


def same_parameters(
    chosen: Mapping[str, Any], shipped: Mapping[str, Any], rtol: float = PARAMETER_RTOL
) -> tuple[bool, float]:
    """Whether a re-run saved (or chose) the shipped set: the same names, every value within
    ``rtol`` relative (a sampler's draws on another CPU may differ in their last bits: numpy's
    vectorised exp and log), and the largest relative difference (inf for other names)."""
    if set(chosen) != set(shipped):
        return False, math.inf
    apart = max(
        (abs(float(chosen[k]) - float(shipped[k])) / max(abs(float(shipped[k])), 1e-300) for k in chosen),
        default=0.0,
    )
    return apart <= rtol, apart


def insert_after(record: dict[str, Any], key: str, added: dict[str, Any]) -> dict[str, Any]:
    """``record`` with ``added`` placed right after ``key`` (at the end where it has none; a key
    of ``added`` it holds already moves there)."""
    out: dict[str, Any] = {}
    for k, v in record.items():
        if k not in added:
            out[k] = v
        if k == key:
            out.update(added)
    return {**out, **{k: v for k, v in added.items() if k not in out}}


def study_entry(summary: dict[str, Any], **extra: Any) -> dict[str, Any]:
    """A study's line of :data:`MAKING_COST_KEY` from its summary (:func:`summarize`'s)."""
    return {
        "study": summary["study"],
        "trials": int(sum(summary["trials"].values())),
        "simulated_periods": int(summary["simulated_periods"]),
        "cpu_seconds": round(float(summary["cpu_seconds"]), 1),
        **extra,
    }


def nsga2_budget(config: TuneConfig, study: optuna.Study) -> dict[str, Any] | None:
    """What a multi-objective study's budget buys: NSGA-II's ``population`` (the study's stored
    one, else ``config``'s), the ``generations`` its ``trials`` make (the first random; a
    ``remainder`` of trials starts one more), and the generations its trials ``reached`` (from
    Optuna's generation mark on each trial; failed trials count in none). ``None`` for a
    single-objective study."""
    if len(study.directions) < 2:
        return None
    settings = study.user_attrs.get(SETTINGS_KEY) or {}
    population = settings.get("population") or config.population_size()
    if not population:
        return None
    key = internals.nsga2_generation_key()
    marks = [t.system_attrs.get(key) for t in study.get_trials(deepcopy=False)]
    reached = max((m for m in marks if isinstance(m, int)), default=None)
    return {
        "population": int(population),
        "trials": config.trials,
        "generations": config.trials // population,
        "remainder": config.trials % population,
        "reached": None if reached is None else reached + 1,
    }


def nsga2_text(budget: dict[str, Any]) -> str:
    """E.g. ``NSGA-II: population 8, 40 trials = 5 generations (the first random)``."""
    population, trials, generations = budget["population"], budget["trials"], budget["generations"]
    head = f"NSGA-II: population {population}, {trials} trials = "
    if generations == 0:
        text = head + "less than one generation: random sampling only"
    else:
        text = head + f"{generations} generation{'s' if generations > 1 else ''} (the first random"
        if generations == 1:
            text += ": random sampling only"
        text += ")"
        if budget["remainder"]:
            text += f" and {budget['remainder']} trial(s) of one more"
    reached = budget.get("reached")
    wanted = generations + (1 if budget["remainder"] else 0)
    if reached is not None and reached != max(1, wanted):
        text += f"; the trials reached {reached}"
    return text


def check_out(root: Path, task: str, controller: str) -> None:
    """``ValueError`` unless the tuned set and its plots can be written under ``root``
    (checked before the study runs; creates nothing)."""
    folder = tuned_path(task, controller, root).parent
    for target in (folder, folder / controller):
        if target.exists() and not target.is_dir():
            raise ValueError(f"--out {str(root)!r}: {str(target)!r} is a file, not a folder")
    saved = tuned_path(task, controller, root)
    if saved.is_dir():
        raise ValueError(f"--out {str(root)!r}: {str(saved)!r} is a folder")
    problem = folder_problem(folder)
    if problem:
        raise ValueError(f"--out {str(root)!r}: {problem}")


def study_evaluate(config: TuneConfig, task, params, costs):
    """The study's costs of ``params`` (its scenarios, aggregate and seed); the metrics its
    constraints read (the first scenario's, as in the trials); the nominal plant's metrics."""
    scenarios = config.robust_worlds(task)
    try:
        totals, values = evaluate(
            config.controller,
            task,
            params,
            costs,
            scenarios,
            config.aggregate,
            config.seed,
            failure_cost=config.resolved_failure_cost(task, costs),
        )
        shown = values
        if config.robust:
            shown = evaluate(config.controller, task, params, costs, [NOMINAL], seed=config.seed)[1]
        return totals, values, shown
    except Exception as failure:  # a failing paper set is a result, not a crash
        return [float("nan")] * len(costs), {"failure": str(failure)}, {"failure": str(failure)}


def _better(a: tuple[list[float], bool], b: tuple[list[float], bool]) -> bool:
    """Whether (costs, feasible) ``a`` beats ``b``: feasible first, then the first cost."""
    (cost_a, feasible_a), (cost_b, feasible_b) = a, b
    if not math.isfinite(cost_a[0]):
        return False
    if feasible_a != feasible_b:
        return feasible_a
    return not math.isfinite(cost_b[0]) or cost_a[0] < cost_b[0]


def busy_seconds(intervals: list[tuple[Any, Any]]) -> float:
    """The seconds during which at least one of the ``(start, end)`` datetimes' trials ran: a
    sequential study's summed trial durations, a batched (or parallel) study's trials counted
    once where they overlap (the trials of a batch run together)."""
    total, reach = 0.0, None
    for start, end in sorted(intervals):
        if reach is None or start > reach:
            total += (end - start).total_seconds()
            reach = end
        elif end > reach:
            total += (end - reach).total_seconds()
            reach = end
    return float(total)


def summarize(
    config: TuneConfig, study: optuna.Study, root: Path = TUNED_DIR, plots: bool = True
) -> dict[str, Any]:
    """Compare the best trial with the base (paper) set, save the better, draw the plots.

    The saved set is never worse on the study's cost than the base set when that set lies in
    the search ranges (it is then a candidate even if its trial was lost); outside them it is
    reported but not saved.
    """
    task = config.resolved_task()
    costs = [Cost.parse(text, task) for text in config.cost_texts()]
    constraints = config.parsed_constraints()
    completed = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    states = [t.state for t in study.get_trials(deepcopy=False)]
    summary: dict[str, Any] = {
        "study": study.study_name,
        "storage": config.storage,
        "task": task.name,
        "controller": config.controller,
        "objectives": config.cost_texts(),
        "trials": {s.name.lower(): states.count(s) for s in TrialState},
    }
    intervals = [
        (t.datetime_start, t.datetime_complete)
        for t in study.get_trials(deepcopy=False)
        if t.datetime_complete and t.datetime_start and "over_budget" not in t.user_attrs
    ]
    summary["trial_seconds_total"] = busy_seconds(intervals)
    cost = study_cost(study.get_trials(deepcopy=False))
    summary["simulated_periods"], summary["cpu_seconds"] = cost["simulated_periods"], cost["cpu_seconds"]
    if cost["unrecorded"]:
        summary["cost_unrecorded_trials"] = cost["unrecorded"]
    budget = nsga2_budget(config, study)
    if budget is not None:
        summary["nsga2"] = budget
    if not completed:
        summary["best"] = None
        return summary
    _, parameters, _, _ = config.validate()
    paper = config.base_set(task)
    if len(costs) > 1:
        summary["pareto_front"] = [
            {"number": t.number, "values": t.values, "params": t.params} for t in study.best_trials
        ]
        best_trial = min(study.best_trials, key=lambda t: t.values[0])
    else:
        best_trial = best_single(study, completed)
    best = {**paper, **best_trial.params}
    paper_costs, paper_values, paper_metrics = study_evaluate(config, task, paper, costs)
    best_costs, best_values, best_metrics = study_evaluate(config, task, best, costs)

    def feasible(metrics):
        return "failure" not in metrics and all(c.violation(metrics) <= 0 for c in constraints)

    in_space = inside(parameters, paper)
    source = f"trial {best_trial.number}"
    if in_space and _better((paper_costs, feasible(paper_values)), (best_costs, feasible(best_values))):
        best, best_costs, best_values, best_metrics = dict(paper), paper_costs, paper_values, paper_metrics
        source = f"the {config.base_params} set (no trial beat it)"
    if constraints:
        summary["constraints"] = list(config.constraints)
        summary["feasible"] = feasible(best_values)
    summary["best"] = {
        "number": best_trial.number if source.startswith("trial") else None,
        "source": source,
        "params": best,
        "cost": best_costs,
        "metrics": _main(best_metrics),
    }
    summary["paper"] = {
        "set": config.base_params,
        "params": paper,
        "cost": paper_costs,
        "metrics": _main(paper_metrics),
        "inside_ranges": in_space,
    }
    path = tuned_path(task.name, config.controller, root)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        yaml.safe_dump(
            {
                "task": task.name,
                "controller": config.controller,
                "study": study.study_name,
                "storage": config.storage,
                "objectives": config.cost_texts(),
                "source": source,
                "cost": best_costs,
                "paper_cost": paper_costs,
                "trials": len(study.trials),
                "trial_seconds": round(summary["trial_seconds_total"], 1),
                "simulated_periods": summary["simulated_periods"],
                "cpu_seconds": round(summary["cpu_seconds"], 1),
                **({"cost_unrecorded_trials": cost["unrecorded"]} if cost["unrecorded"] else {}),
                "params": {k: float(v) for k, v in best.items()},
            },
            sort_keys=False,
        )
    )
    summary["saved"] = str(path)
    summary["trials_csv"] = str(write_trials_csv(study, trials_path(task.name, config.controller, root)))
    if plots:
        chosen = source if source.startswith("trial") else f"the {config.base_params} set"
        marks = {f"{config.base_params} set": paper_costs, f"saved set ({chosen})": best_costs}
        summary["plots"] = draw(config, study, best, paper, path.parent / config.controller, marks)
    return summary


def best_single(study: optuna.Study, completed: list) -> optuna.trial.FrozenTrial:
    """The lowest-cost trial among those meeting every constraint (all trials if none does)."""
    if not any("constraints" in t.user_attrs for t in completed):
        return min(completed, key=lambda t: t.value)
    feasible = [t for t in completed if all(v <= 0 for v in t.user_attrs.get("constraints", [1e9]))]
    return min(feasible or completed, key=lambda t: t.value)


def _main(values: dict[str, Any]) -> dict[str, Any]:
    return {k: values[k] for k in MAIN_METRICS if k in values} | (
        {"failure": values["failure"]} if "failure" in values else {}
    )


def draw(
    config: TuneConfig,
    study: optuna.Study,
    best: dict,
    paper: dict,
    folder: Path,
    marks: dict[str, Sequence[float]] | None = None,
) -> list[str]:
    """Optimisation history and parameter importances (one objective) or the Pareto front
    (several, with ``marks``: label -> costs, see :func:`pareto_figure`), and the responses of
    best vs paper."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from optuna.visualization import matplotlib as optuna_plots

    folder.mkdir(parents=True, exist_ok=True)
    written = []
    single = len(config.cost_texts()) == 1
    if single:
        fig = _figure_of(optuna_plots.plot_optimization_history(study))
        fig.set_size_inches(8, 4.5)
        fig.tight_layout()
        fig.savefig(folder / "history.png", dpi=110)
        plt.close(fig)
        written.append(str(folder / "history.png"))
        if len(parameters_of(study)) > 1 and len(study.get_trials(states=(TrialState.COMPLETE,))) > 2:
            importances: Axes | None
            try:
                importances = optuna_plots.plot_param_importances(study)
            except Exception:  # importances need variety in the trials
                importances = None
            if importances is not None:
                fig = _figure_of(importances)
                fig.set_size_inches(8, 4.5)
                fig.tight_layout()
                fig.savefig(folder / "importances.png", dpi=110)
                plt.close(fig)
                written.append(str(folder / "importances.png"))
    else:
        fig = pareto_figure(
            study,
            config.cost_texts(),
            marks or {},
            f"{config.controller} on {config.resolved_task().name}",
        )
        fig.savefig(folder / "pareto.png", dpi=110)
        plt.close(fig)
        written.append(str(folder / "pareto.png"))
    task = config.resolved_task()
    traces = {}
    for label, params in (("paper", paper), ("tuned", best)):
        traces[label] = controllers.run_episode(controllers.make(config.controller, task, params))
    figure = response_figure(traces, task)
    figure.savefig(folder / "response.png", dpi=110)
    plt.close(figure)
    written.append(str(folder / "response.png"))
    return written


MARK_STYLES: tuple[dict[str, Any], ...] = (
    {"marker": "*", "s": 260, "color": "black", "zorder": 5},
    {"marker": "o", "s": 170, "facecolors": "none", "edgecolors": "tab:green", "linewidths": 2, "zorder": 6},
)


def pareto_figure(
    study: optuna.Study, names: Sequence[str], marks: dict[str, Sequence[float]], title: str = ""
) -> Figure:
    """The trials of a multi-objective ``study`` on axes named by its objectives (``names``),
    its Pareto front, and each of ``marks`` (label -> its costs: the base set first, a black
    star, then the saved set, a green ring; a set whose costs are not finite is named in the
    legend, not drawn). Two objectives on a plane (an axis whose values span more than two
    decades is logarithmic, and its label says so), three in 3-D; of more, the first two."""
    import matplotlib

    matplotlib.use("Agg")
    from optuna.visualization import matplotlib as optuna_plots

    names = list(names)
    shown = len(names) if len(names) <= 3 else 2
    targets = None if len(names) <= 3 else (lambda t: tuple(t.values[:2]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        ax = optuna_plots.plot_pareto_front(study, target_names=names[:shown], targets=targets)
    relabel = {"Trial": "trial", "Feasible Trial": "feasible trial", "Best Trial": "Pareto front"}
    relabel["Infeasible Trial"] = "infeasible trial"
    for collection in ax.collections:
        collection.set_label(relabel.get(str(collection.get_label()), collection.get_label()))
    for i, (label, costs) in enumerate(marks.items()):
        style = MARK_STYLES[min(i, len(MARK_STYLES) - 1)]
        point = [float(c) for c in list(costs)[:shown]]
        if len(point) < shown or not all(math.isfinite(c) for c in point):
            ax.plot([], [], " ", label=f"{label}: no finite cost, not drawn")
            continue
        ax.scatter(*([c] for c in point), label=label, **style)
    if shown == 2:
        groups = [np.asarray(c.get_offsets(), dtype=float).reshape(-1, 2) for c in ax.collections]
        points = np.concatenate([np.empty((0, 2)), *groups])
        for axis, name in enumerate(names[:2]):
            values = points[np.isfinite(points[:, axis]), axis]
            if values.size and values.min() > 0 and values.max() / values.min() > 100:
                (ax.set_xscale if axis == 0 else ax.set_yscale)("log")
                (ax.set_xlabel if axis == 0 else ax.set_ylabel)(f"{name} (log scale)")
    extra = f" (the first two of {len(names)} objectives)" if len(names) > 3 else ""
    ax.set_title(f"Pareto front{': ' + title if title else ''}{extra}")
    ax.legend(loc="best", fontsize=8)
    figure = _figure_of(ax)
    figure.set_size_inches(8, 5.5)
    figure.tight_layout()
    return figure


def _figure_of(ax: Axes) -> Figure:
    """The figure of an optuna plot's ``ax`` (optuna draws each plot on a figure of its own)."""
    from matplotlib.figure import Figure

    figure = ax.figure
    assert isinstance(figure, Figure)  # a top-level figure, never a SubFigure
    return figure


def parameters_of(study: optuna.Study) -> set[str]:
    return {name for t in study.get_trials(deepcopy=False) for name in t.params}


def response_figure(traces: dict[str, EpisodeTrace], task):
    import matplotlib.pyplot as plt

    d = task.n_dof
    wrap = task.wrap or (False,) * d
    figure, axes = plt.subplots(d + 1, 1, figsize=(8, 2.2 * (d + 1)), sharex=True)
    for label, trace in traces.items():
        # wrapped joints are drawn as reference + error modulo 2 pi: a full turn is no error
        shown = np.where(wrap, trace.reference + wrapped_error(trace, task), trace.state[:, :d])
        for j in range(d):
            axes[j].plot(trace.time, shown[:, j], label=label)
        axes[d].plot(trace.time[1:], trace.torque[:, 0], label=label)
    joints = task.plant_model.joint_names
    reference = next(iter(traces.values()))
    for j in range(d):
        axes[j].plot(reference.time, reference.reference[:, j], "k--", lw=0.8, label="reference")
        axes[j].set_ylabel(f"{joints[j]} (rad{', mod 2 pi' if wrap[j] else ''})")
    axes[d].set_ylabel(f"torque ({task.plant_model.torque_unit})")
    axes[d].set_xlabel("time (s)")
    axes[0].legend(loc="best", fontsize=8)
    axes[0].set_title(f"{task.name}: paper vs tuned")
    figure.tight_layout()
    return figure


def format_number(value: Any) -> str:
    if isinstance(value, float):
        if math.isnan(value):
            return "-"
        return f"{value:.4g}"
    if isinstance(value, list):
        return ", ".join(format_number(v) for v in value)
    return str(value)


def print_summary(summary: dict[str, Any]) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console(width=110)
    counts = ", ".join(f"{n} {k}" for k, n in summary["trials"].items() if n)
    console.print(f"study [bold]{summary['study']}[/] on {summary['storage']}: {counts}")
    if "simulated_periods" in summary:
        unrecorded = summary.get("cost_unrecorded_trials")
        console.print(
            f"cost: {summary['simulated_periods']:,} simulated control periods,"
            f" {summary['cpu_seconds']:.1f} CPU-seconds"
            + (f" ({unrecorded} earlier trials did not record theirs)" if unrecorded else "")
        )
    if "nsga2" in summary:
        console.print(nsga2_text(summary["nsga2"]))
    if not summary.get("best"):
        console.print("no completed trial yet")
        return
    label = "paper" if summary["paper"].get("set", "paper") == "paper" else "base"
    table = Table(title=f"{summary['controller']} on {summary['task']}: {label} vs tuned")
    table.add_column("")
    table.add_column(label, justify="right")
    table.add_column("tuned", justify="right")
    table.add_row(
        f"cost ({', '.join(summary['objectives'])})",
        format_number(summary["paper"]["cost"]),
        format_number(summary["best"]["cost"]),
    )
    for key in MAIN_METRICS:
        if key in summary["best"]["metrics"]:
            table.add_row(
                key,
                format_number(summary["paper"]["metrics"].get(key, float("nan"))),
                format_number(summary["best"]["metrics"][key]),
            )
    if "failure" in summary["paper"]["metrics"]:
        table.add_row(f"{label} failure", summary["paper"]["metrics"]["failure"], "")
    console.print(table)
    if "constraints" in summary:
        met = "met" if summary["feasible"] else "NOT met by any trial"
        console.print(f"constraints {', '.join(summary['constraints'])}: {met}")
    params = Table(title="parameters")
    params.add_column("name")
    params.add_column(label, justify="right")
    params.add_column("tuned", justify="right")
    for name, value in summary["best"]["params"].items():
        params.add_row(
            name, format_number(float(summary["paper"]["params"][name])), format_number(float(value))
        )
    console.print(params)
    if "pareto_front" in summary:
        console.print(f"Pareto front: {len(summary['pareto_front'])} trials")
        for entry in summary["pareto_front"]:
            console.print(f"  #{entry['number']}: {format_number(list(entry['values']))}")
    if not summary["paper"].get("inside_ranges", True):
        console.print(
            f"the {label} set lies outside the search ranges: it was not tried, and the saved set"
            " may cost more than it"
        )
    console.print(f"saved: {summary['best'].get('source', 'the best trial')}")
    trials = f" (its trials: {summary['trials_csv']})" if "trials_csv" in summary else ""
    console.print(
        f"best parameters saved to {summary['saved']}{trials}; plots: {', '.join(summary.get('plots', []))}"
    )


def to_jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return None if not math.isfinite(float(value)) else float(value)
    if isinstance(value, np.integer):
        return int(value)
    return value
