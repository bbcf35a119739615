"""A multi-objective study's report: NSGA-II's population sized to the budget and said so, the
Pareto plot's axes named by the objectives with the paper and saved sets marked, and the trials
table beside the saved set. Real Optuna studies; the 40-trial study runs once for the module."""

import csv
import os
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import optuna
import pytest
import yaml
from optuna.trial import TrialState

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.tuners import TuneConfig, tune
from fuzzygym.tuners.config import SETTINGS_KEY
from fuzzygym.tuners.report import (
    nsga2_budget,
    nsga2_text,
    pareto_figure,
    print_summary,
    summarize,
    write_trials_csv,
)

ROOT = Path(__file__).resolve().parent.parent
GENERATION = optuna.samplers.NSGAIISampler._get_generation_key()


@pytest.fixture(scope="module")
def multi(tmp_path_factory):
    """``--objectives itae,effort --trials 40`` on dr106-step fpid, summarized with its plots."""
    folder = tmp_path_factory.mktemp("pareto")
    config = TuneConfig(
        task="dr106-step",
        controller="fpid",
        objectives=["itae", "effort"],
        trials=40,
        storage=str(folder / "s.db"),
        progress=False,
    )
    study = tune(config)
    summary = summarize(config, study, folder / "tuned", plots=True)
    yield config, study, summary
    plt.close("all")


def test_the_population_is_sized_to_the_budget_and_the_study_leaves_the_random_generation(multi):
    config, study, _summary = multi
    assert config.population_size() == 8  # 40 // 5
    assert study.user_attrs[SETTINGS_KEY]["population"] == 8
    assert study.sampler._inner.population_size == 8  # the NSGA-II inside the resumable sampler
    generations = [t.system_attrs.get(GENERATION) for t in study.trials]
    assert max(g for g in generations if g is not None) == 4  # generations 0..4: 5 of 8
    # bred, not random: 31 (32 if the enqueued paper set, which NSGA-II leaves unmarked, counted)
    assert sum(1 for g in generations if g is not None and g >= 1) >= 31
    # the enqueued paper set (every parameter fixed, never sampled) is marked too, so that it
    # can be a parent of the next generations
    assert generations[0] == 0 and None not in generations


def test_the_summary_says_what_the_budget_buys(multi, capsys):
    _, _, summary = multi
    assert summary["nsga2"] == {"population": 8, "trials": 40, "generations": 5, "remainder": 0, "reached": 5}
    print_summary(summary)
    out = " ".join(capsys.readouterr().out.split())
    assert "NSGA-II: population 8, 40 trials = 5 generations (the first random)" in out
    assert f"(its trials: {summary['trials_csv']})" in out  # rich wraps at spaces only here


def test_the_pareto_plot_names_its_axes_by_metric_and_marks_the_paper_and_saved_sets(multi):
    config, study, summary = multi
    assert any(p.endswith("pareto.png") and Path(p).is_file() for p in summary["plots"])
    marks = {"paper set": summary["paper"]["cost"], "saved set": summary["best"]["cost"]}
    figure = pareto_figure(study, config.cost_texts(), marks, "fpid on dr106-step")
    ax = figure.axes[0]
    assert ax.get_xlabel().split(" (")[0] == "itae" and ax.get_ylabel().split(" (")[0] == "effort"
    assert "Objective" not in ax.get_xlabel() + ax.get_ylabel()
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert {"trial", "Pareto front", "paper set", "saved set"} <= set(legend)
    star = next(c for c in ax.collections if c.get_label() == "paper set")
    assert list(star.get_offsets()[0]) == pytest.approx(summary["paper"]["cost"])
    trial_0 = study.trials[0]  # the enqueued paper set: the marked point is that trial's
    assert trial_0.user_attrs.get("set") == "paper"
    assert list(trial_0.values) == pytest.approx(summary["paper"]["cost"])
    plt.close(figure)


def test_an_axis_over_two_decades_is_logarithmic_and_an_unfinite_set_is_named_not_drawn():
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(directions=["minimize", "minimize"], sampler=optuna.samplers.RandomSampler(0))
    study.optimize(lambda t: (10 ** t.suggest_float("x", 0, 4), t.suggest_float("y", 1, 2)), n_trials=12)
    figure = pareto_figure(study, ["ise", "effort"], {"paper set": [float("nan"), 1.5]})
    ax = figure.axes[0]
    assert ax.get_xscale() == "log" and ax.get_xlabel() == "ise (log scale)"
    assert ax.get_yscale() == "linear" and ax.get_ylabel() == "effort"
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "paper set: no finite cost, not drawn" in legend
    assert not any(c.get_label().startswith("paper set") for c in ax.collections)
    plt.close(figure)


def test_the_trials_table_has_one_row_per_trial_the_values_and_every_metric(multi):
    config, study, summary = multi
    path = Path(summary["trials_csv"])
    assert path == Path(summary["saved"]).with_name("fpid.trials.csv")
    with path.open(newline="") as handle:
        rows = list(csv.reader(handle))
    header, body = rows[0], rows[1:]
    names = sorted({k for t in study.trials for k in t.user_attrs.get("metrics", {})})
    assert "itae" in names and "effort" in names
    params = sorted(study.trials[0].params)
    assert len(params) == 13  # fpid on the DR-106: every searched parameter, its value exactly
    assert header == [
        "number",
        "state",
        "value_0",
        "value_1",
        "periods",
        *(f"param:{n}" for n in params),
        *(f"metric:{n}" for n in names),
    ]
    assert len(body) == len(study.trials) == 40
    assert [int(r[0]) for r in body] == list(range(40))
    horizon = get_task("dr106-step").horizon_steps
    for row, trial in zip(body, study.trials):
        assert row[1] == trial.state.name
        assert [float(v) for v in row[2:4]] == list(trial.values)
        cells = dict(zip(header, row))
        assert int(cells["periods"]) == trial.user_attrs["periods"]
        assert {n: float(cells[f"param:{n}"]) for n in params} == trial.params
        assert 0 < trial.user_attrs["periods"] <= horizon
        assert float(cells["metric:itae"]) == trial.user_attrs["metrics"]["itae"] == trial.values[0]
        for name in names:
            value = trial.user_attrs["metrics"].get(name)
            assert cells[f"metric:{name}"] == ("" if value is None else str(value))
    # the study's totals, in the summary and the saved set, beside its trials
    saved = yaml.safe_load(Path(summary["saved"]).read_text())
    total = sum(t.user_attrs["periods"] for t in study.trials)
    assert summary["simulated_periods"] == saved["simulated_periods"] == total
    cpu = sum(t.user_attrs["cpu_seconds"] for t in study.trials)
    assert summary["cpu_seconds"] == cpu > 0 and saved["cpu_seconds"] == round(cpu, 1)
    assert "cost_unrecorded_trials" not in saved
    # one nominal episode a trial (NSGA-II prunes none), to its horizon or to where it ended early
    # (it left the task's region): its trace's length
    for trial in (study.trials[0], next(t for t in study.trials if t.user_attrs["periods"] < horizon)):
        params = {**config.base_set(), **trial.params}
        trace = controllers.run_episode(controllers.make("fpid", "dr106-step", params), seed=config.seed)
        assert trial.user_attrs["periods"] == len(trace.time) - 1


def test_the_trials_table_leaves_empty_cells_for_what_a_trial_lacks(tmp_path):
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="minimize")
    for i, metrics in enumerate(({"itae": 1.5, "robustness": 0.75}, {"itae": 2.0, "robustness_delay": 0.5})):
        trial = study.ask()
        trial.set_user_attr("metrics", metrics)
        study.tell(trial, float(i))
    pruned = study.ask()
    pruned.set_user_attr("periods", 120)
    study.tell(pruned, state=TrialState.PRUNED)
    path = write_trials_csv(study, tmp_path / "t.csv")
    rows = list(csv.reader(path.open(newline="")))
    assert rows == [
        [
            "number",
            "state",
            "value_0",
            "periods",
            "metric:itae",
            "metric:robustness",
            "metric:robustness_delay",
        ],
        ["0", "COMPLETE", "0.0", "", "1.5", "0.75", ""],
        ["1", "COMPLETE", "1.0", "", "2.0", "", "0.5"],
        ["2", "PRUNED", "", "120", "", "", ""],
    ]


def test_the_budget_text_for_short_and_uneven_budgets():
    def text(population, trials, reached=None):
        return nsga2_text(
            {
                "population": population,
                "trials": trials,
                "generations": trials // population,
                "remainder": trials % population,
                "reached": reached,
            }
        )

    assert text(50, 40) == (
        "NSGA-II: population 50, 40 trials = less than one generation: random sampling only"
    )
    assert text(8, 12) == (
        "NSGA-II: population 8, 12 trials = 1 generation (the first random: random sampling only)"
        " and 4 trial(s) of one more"
    )
    assert text(8, 40, reached=4) == (
        "NSGA-II: population 8, 40 trials = 5 generations (the first random); the trials reached 4"
    )
    single = optuna.create_study()
    assert nsga2_budget(TuneConfig(task="dr106-step", controller="fpid"), single) is None


@pytest.mark.parametrize(
    "fields",
    [
        {"objectives": ["itae", "effort"], "population": 1},  # below 2
        {"population": 8},  # a single-objective study has no NSGA-II
    ],
)
def test_a_population_nsga2_cannot_use_is_refused_naming_it(fields):
    with pytest.raises(ValueError, match="population"):
        TuneConfig(task="dr106-step", controller="fpid", **fields).validate()


def test_the_command_refuses_population_1_in_one_line(tmp_path):
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "tune.py"),
            "--task",
            "dr106-step",
            "--controller",
            "fpid",
            "--objectives",
            "itae,effort",
            "--population",
            "1",
            "--storage",
            str(tmp_path / "s.db"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
        cwd=ROOT,
    )
    assert result.returncode == 2, result.stderr
    assert "population" in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "s.db").exists()


def test_trial_seconds_count_overlapping_trials_once():
    """A batch's trials run together: the study's trial seconds are the time some trial ran."""
    from datetime import datetime, timedelta

    from fuzzygym.tuners.report import busy_seconds

    t0 = datetime(2026, 12, 18)

    def at(a, b):
        return (t0 + timedelta(seconds=a), t0 + timedelta(seconds=b))

    assert busy_seconds([at(0, 2), at(3, 4)]) == 3.0  # one after the other: their sum
    assert busy_seconds([at(0, 2), at(0, 2), at(0, 2)]) == 2.0  # one batch of three
    assert busy_seconds([at(0, 5), at(1, 2), at(4, 7), at(9, 10)]) == 8.0  # nested, overlapping, apart
    assert busy_seconds([]) == 0.0
