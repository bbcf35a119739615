"""The one-axis comparison of tuning and training (fuzzygym.leaderboard.budget): each approach's
incumbent after the periods it simulated, and the periods to reach a robustness."""

from __future__ import annotations

import math

import yaml

from fuzzygym.baselines.validation import Score, write_scores
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import budget, plots
from fuzzygym.leaderboard.render._markdown import budget_cells
from fuzzygym.tuners.objective import Constraint


def test_a_studys_incumbent_is_its_cheapest_complete_trial_within_its_constraints_so_far():
    task = get_task("dr106-step")
    constraint = Constraint.parse("itae<=2.0", task)
    rows = [
        {"state": "COMPLETE", "value_0": "5.0", "periods": "100", "metric:itae": "3.0"},  # breaks it
        {"state": "COMPLETE", "value_0": "9.0", "periods": "100", "metric:itae": "1.5"},
        {"state": "PRUNED", "value_0": "1.0", "periods": "40", "metric:itae": ""},
        {"state": "COMPLETE", "value_0": "8.0", "periods": "100", "metric:itae": "1.9"},
        {"state": "COMPLETE", "value_0": "8.5", "periods": "100", "metric:itae": "1.0"},  # dearer
        {"state": "FAIL", "value_0": "", "periods": "", "metric:itae": ""},
        {"state": "COMPLETE", "value_0": "2.0", "periods": "100", "metric:itae": "nan"},  # NaN breaks it
    ]
    assert budget.incumbents(rows, [constraint]) == [(200, 1), (340, 3)]
    assert budget.incumbents(rows, []) == [(100, 0), (540, 6)]


def test_a_trainings_incumbent_is_its_chosen_checkpoint_so_far(tmp_path):
    scores = [
        Score(1000, 50, 9.0, 0.0, 0.0, training_periods=4000),
        Score(2000, 50, 0.10, 1.0, 0.40, training_periods=8000),
        Score(3000, 50, 0.20, 0.8, 0.90, training_periods=12000),  # fails a nominal seed
        Score(4000, 50, 0.05, 1.0, 0.40, training_periods=16000),  # as robust, better headline
        Score(5000, 50, 0.30, 1.0, 0.60, training_periods=20000),
    ]
    write_scores(tmp_path / "validation.yaml", scores, {})
    (tmp_path / "config.yaml").write_text(
        yaml.safe_dump({"simulated_periods": 20000, "validation": {"periods": 250}})
    )
    curve = budget.training_curve("ppo (robust)", tmp_path)
    assert [p.periods for p in curve.points] == [4000, 8000, 16000, 20000]
    assert [p.robustness for p in curve.points] == [0.0, 0.40, 0.40, 0.60]
    assert curve.total == 20250
    assert budget.periods_to_reach(curve, 0.4) == 8000
    assert budget.periods_to_reach(curve, 0.6) == 20000
    assert budget.periods_to_reach(curve, 0.61) is None
    assert budget.training_curve("x", tmp_path / "none") is None


def test_the_table_and_the_plot_show_every_approach(tmp_path):
    points = (budget.Point(10, 0.5, 0.2), budget.Point(1000, 0.2, 0.7))
    data = budget.BudgetData(
        "dr106-step",
        "itae",
        False,
        "256 worlds of seed 7 (ends 0)",
        (
            budget.Curve("fpid: robust study (mean)", "tuned", points, 5000),
            budget.Curve("ppo (robust)", "learned", (budget.Point(100, math.nan, 0.1),), None),
        ),
        {"fpid": budget.Point(0, 4.4, 0.65)},
    )
    head, body = budget_cells(data)
    assert head[-1] == "periods to fpid (paper)'s 0.65"
    assert body[0] == ["fpid: robust study (mean)", "0.2", "0.70", "1.00 k", "5.00 k", "1.00 k"]
    assert body[1][-1] == "never" and body[1][4] == "-"
    path = plots.budget_plot(data, tmp_path / "budget.png")
    assert open(path, "rb").read()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_staged_sets_second_study_begins_after_its_first_stage():
    cost = {
        "studies": [
            {"study": "pump-mean", "simulated_periods": 100},
            {"study": "pump-cvar", "simulated_periods": 120},
            {"study": "catch-mean", "simulated_periods": 40},
            {"study": "catch-cvar", "simulated_periods": 45},
        ],
        "choices": [{"simulated_periods": 20}, {"simulated_periods": 21}],
    }
    assert budget._earlier_stages({"study": "catch-cvar", "making_cost": cost}) == 240
    assert budget._earlier_stages({"study": "pump-cvar", "making_cost": cost}) == 0
    assert budget._earlier_stages({"study": "other", "making_cost": cost}) == 0
    assert budget._earlier_stages({"study": "pump-mean"}) == 0
