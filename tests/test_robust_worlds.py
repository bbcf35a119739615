"""Robust studies on the robustness suite's kinds of world (``--robust N --worlds suite``): the
drawn worlds, the failure cost, and the share of successes per category each trial records."""

from __future__ import annotations

import re

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation import robustness
from fuzzygym.tuners import TuneConfig, tune
from fuzzygym.tuners.objective import (
    NOMINAL_CATEGORY,
    Cost,
    SuiteScenario,
    aggregate,
    draw_suite_scenarios,
    evaluate,
    evaluate_many,
    robustness_share,
)

TASK = "dr106-step"


def test_drawn_worlds_take_the_categories_in_turn_within_the_suites_levels():
    task = get_task(TASK)
    worlds = robustness.drawn_suite(task, 24, seed=5)
    assert worlds == robustness.drawn_suite(task, 24, seed=5)
    assert worlds != robustness.drawn_suite(task, 24, seed=6)
    categories = robustness.DRAWN_CATEGORIES
    assert "engine" not in categories and len(categories) == len(robustness.CATEGORIES) - 1
    assert [w.category for w in worlds] == [categories[k % len(categories)] for k in range(24)]
    nominal = task.plant_params().as_dict()
    for world in worlds:
        kwargs = dict(world.wrappers[0][1]) if world.wrappers else {}
        if world.category == "mismatch":
            ((name, value),) = world.params.items()
            assert 0.75 <= value / nominal[name] <= 1.25
        elif world.category == "delay":
            assert 1 <= kwargs["steps"] <= 10
        elif world.category == "noise":
            assert 0.001 <= kwargs["std"] <= 0.05
        elif world.category == "encoder":
            assert 1250 <= kwargs["counts_per_rev"] <= 2500 and 2 <= kwargs["velocity_window"] <= 4
        elif world.category == "torque_noise":
            assert 0.05 <= kwargs["std"] <= 0.2
        elif world.category == "actuator":
            assert 0.1 <= kwargs["k"] <= 0.5
        elif world.category == "disturbance":
            assert 0.2 <= kwargs["magnitude"] <= 0.5
        else:
            assert world.category == "initial_state" and 0.05 <= kwargs["spread"] <= 0.2
    scenarios = draw_suite_scenarios(task, 24, 5)
    assert scenarios[0].category == NOMINAL_CATEGORY and [s.perturbation for s in scenarios[1:]] == worlds
    with pytest.raises(ValueError, match="n = 0 must be an integer >= 1"):
        robustness.drawn_suite(task, 0, seed=0)


def test_the_seeds_cases_are_drawn_among_the_mismatches():
    levels = {
        w.level
        for w in robustness.drawn_suite(get_task("vpend-step"), 400, seed=0)
        if w.category == "mismatch"
    }
    assert {"inertia=switch", "inertia=oscillate", "inertia=angle"} <= levels


def test_a_failed_world_costs_the_failure_cost_more_and_shares_are_counted_per_category():
    """Batched and one by one, each world's episode is the one its own environment gives; a
    failed episode's cost gets ``failure_cost`` added; the recorded robustness is the
    per-category share of successes over the perturbed worlds (the nominal one left out)."""
    task = get_task(TASK)
    scenarios = draw_suite_scenarios(task, 8, seed=0)
    cost = Cost.parse("itae", task)
    sets = [{}, {"Tmax_1": 200.0, "Tmax_2": 200.0}]
    failure = 3.0
    for values, result in zip(
        sets, evaluate_many("adaptive", task, sets, [cost], scenarios, failure_cost=failure)
    ):
        assert isinstance(result, tuple)
        singles = []
        for scenario in scenarios:
            trace = controllers.run_episode(
                controllers.make("adaptive", task, values), scenario.make_env(task)
            )
            singles.append(metric_functions.compute(trace, task))
        expected = [m["itae"] + (0.0 if m["success"] > 0 else failure) for m in singles]
        assert result[0][0] == pytest.approx(aggregate(expected, "mean"), rel=1e-12)
        shares = robustness_share(scenarios, [m["success"] for m in singles])
        for key, share in shares.items():
            assert result[1][key] == share
        per_category = [m["success"] > 0 for m in singles[1:]]  # one world a category
        assert shares["robustness"] == pytest.approx(np.mean(per_category))
        assert evaluate("adaptive", task, values, [cost], scenarios, failure_cost=failure)[0] == result[0]
    assert robustness_share([scenarios[0]], [1.0]) == {}  # the nominal world alone scores nothing


def test_a_suite_study_records_robustness_and_its_settings(tmp_path):
    config = TuneConfig(
        task=TASK,
        controller="adaptive",
        search=["lambda_", "gamma"],
        robust=8,
        worlds="suite",
        trials=6,
        batch=3,
        sampler="random",
        storage=str(tmp_path / "s.db"),
        progress=False,
    )
    study = tune(config)
    settings = study.user_attrs["fuzzygym.settings"]
    assert settings["worlds"] == "suite" and settings["failure_cost"] is None
    task = get_task(TASK)
    base_cost = evaluate("adaptive", task, config.base_set(task), [Cost.parse("itae", task)])[0][0]
    assert config.resolved_failure_cost(task, [Cost.parse("itae", task)]) == base_cost
    for trial in study.trials:
        if trial.value is not None:
            metrics = trial.user_attrs["metrics"]
            assert 0.0 <= metrics["robustness"] <= 1.0
            assert {k for k in metrics if k.startswith("robustness_")} == {
                f"robustness_{c}" for c in robustness.DRAWN_CATEGORIES
            }
    other = TuneConfig(**{**config.__dict__, "worlds": "mixed", "study_name": study.study_name})
    with pytest.raises(ValueError, match="other settings"):
        tune(other)


def test_worlds_at_the_ends_of_the_spans_are_the_suites_extreme_levels():
    """world_ends = 1 puts every world at an end of its category's span (a mismatch world is one
    of the suite's own); 0 draws exactly the worlds drawn before it existed; 0.5 some of each."""
    task = get_task("pendubot-balance")
    inside = robustness.drawn_suite(task, 48, 0)
    assert robustness.drawn_suite(task, 48, 0, 0.0) == inside
    ends = robustness.drawn_suite(task, 48, 0, 1.0)
    suite_mismatch = robustness.suite(task, ["mismatch"])
    span_ends = {
        "delay": {"1T", "10T"},
        "noise": {"std=0.001", "std=0.05"},
        "encoder": {"1250cpr/2", "1250cpr/4", "2500cpr/2", "2500cpr/4"},
        "torque_noise": {"std=0.05", "std=0.2"},
        "actuator": {"k=0.1", "k=0.5"},
        "disturbance": {"0.2x0.1s/2s", "0.5x0.1s/2s"},
        "initial_state": {"±0.05", "±0.2"},
    }
    for k, world in enumerate(ends):
        assert world.category == robustness.DRAWN_CATEGORIES[k % 8]
        if world.category == "mismatch":
            assert world in suite_mismatch
        else:
            assert world.level in span_ends[world.category], world.name
    assert len({w.name for w in ends}) > 12  # drawn among the ends, not one of them
    half = robustness.drawn_suite(task, 48, 0, 0.5)
    at_end = [w in ends or w.level in span_ends.get(w.category, ()) or w in suite_mismatch for w in half]
    assert 12 <= sum(at_end) <= 40
    with pytest.raises(ValueError, match=re.escape("ends = -0.1 must be a share")):
        robustness.drawn_suite(task, 8, 0, -0.1)


def test_a_study_at_the_ends_names_them_and_scores_its_trials_on_them():
    config = TuneConfig(task=TASK, controller="adaptive", robust=8, worlds="suite", world_ends=0.5)
    task = get_task(TASK)
    assert config.name().endswith("robust8-mean-suite-ends0.5")
    assert config.robust_worlds(task)[1:] == [
        SuiteScenario(w) for w in robustness.drawn_suite(task, 8, config.seed, 0.5)
    ]
    _, parameters, base, _ = config.validate()
    assert config.settings(task, parameters, base)["world_ends"] == 0.5
    inside = TuneConfig(task=TASK, controller="adaptive", robust=8, worlds="suite")
    assert "world_ends" not in inside.settings(task, parameters, base)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"robust": 0}, "worlds = 'suite' draws the robust plants: it needs robust >= 1"),
        ({"failure_cost": -1.0}, "failure_cost = -1.0 must be a finite number >= 0"),
        ({"failure_cost": float("nan")}, "failure_cost = nan must be"),
        ({"world_ends": 1.5}, r"world_ends = 1.5 must be a share in \[0, 1\]"),
        ({"world_ends": 0.5, "worlds": "mixed"}, "world_ends = 0.5 must be .* with worlds = 'suite'"),
    ],
)
def test_bad_robust_settings_are_refused(change, message):
    settings = {"task": TASK, "controller": "adaptive", "robust": 4, "worlds": "suite", **change}
    with pytest.raises(ValueError, match=message):
        TuneConfig(**settings).validate()


def test_a_perturbed_world_that_diverges_is_a_failed_world_no_better_than_the_worst():
    """On the suite's worlds, a perturbed world whose episode diverges (the arm spun past the
    task's bound) costs the set's highest other cost plus the failure cost and counts as a
    failure; only the nominal world's divergence fails the trial. Batched or one by one alike."""
    task = get_task("pendubot-swingup")
    scenarios = draw_suite_scenarios(task, 16, seed=0)
    cost = Cost.parse("swingup", task)
    from fuzzygym.controllers.batch import make_batch
    from fuzzygym.controllers.rollout import run_batch

    batch = make_batch("pendubot-fuzzy", task, [{}] * len(scenarios))
    traces = run_batch(batch, [0] * len(scenarios), perturbations=[s.entry(task) for s in scenarios])
    diverged = [k for k, trace in enumerate(traces) if trace.diverged]
    assert diverged and 0 not in diverged  # measured: worlds 4, 5, 12, 13 (the paper set)
    values = metric_functions.compute_many(traces, task)
    ran = [
        cost(v, task) + (0.0 if v["success"] > 0 else 5.0) for k, v in enumerate(values) if k not in diverged
    ]
    expected = aggregate(ran + [max(ran) + 5.0] * len(diverged), "mean")
    (result,) = evaluate_many("pendubot-fuzzy", task, [{}], [cost], scenarios, failure_cost=5.0)
    assert isinstance(result, tuple) and result[0][0] == pytest.approx(expected, rel=1e-12)
    successes = [0.0 if k in diverged else v["success"] for k, v in enumerate(values)]
    assert result[1]["robustness"] == robustness_share(scenarios, successes)["robustness"]
    assert evaluate("pendubot-fuzzy", task, {}, [cost], scenarios, failure_cost=5.0)[0] == result[0]
    (mixed,) = evaluate_many("pendubot-fuzzy", task, [{}], [cost], scenarios)  # no failure cost
    assert str(mixed).startswith("simulation diverged at t = ")
