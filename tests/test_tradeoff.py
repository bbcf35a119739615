"""The fast-against-robust trade-off on realaigym-pendubot (fuzzygym.leaderboard.tradeoff)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym_robustness
from fuzzygym.leaderboard import plots, tradeoff
from fuzzygym.leaderboard.protocol import resolve, tuned_file
from fuzzygym.tuners import objective
from fuzzygym.tuners.config import TuneConfig
from fuzzygym.tuners.run import tune

ROOT = Path(__file__).resolve().parent.parent
C1 = "realaigym-pendubot"
SMALL_V2 = dataclasses.replace(realaigym_robustness.V2, n_var=3, repetitions=2, perturbation_repetitions=3)


def test_the_published_entries_on_both_boards_are_on_the_plane():
    points = {p.label: p for p in tradeoff.published_points()}
    assert len(points) == 7  # every v2 entry is on the robustness_v2 board too
    assert (points["AR-EAPO"].v2, points["AR-EAPO"].robustness) == (0.659, 0.913)
    assert (points["History SAC"].v2, points["History SAC"].robustness) == (0.682, 0.77)
    best = tradeoff.non_dominated(list(points.values()))
    assert [p.label for p in best] == ["AR-EAPO", "History SAC"]  # no entry is best at both


def test_non_dominated_keeps_ties_and_drops_what_another_point_beats_on_both():
    P = tradeoff.TradeoffPoint
    pts = [
        P("a", "front", 0.5, 0.5),
        P("b", "front", 0.6, 0.4),
        P("c", "front", 0.5, 0.5),
        P("d", "front", 0.4, 0.4),
    ]
    assert [p.label for p in tradeoff.non_dominated(pts)] == ["a", "c", "b"]


def test_the_choice_is_the_most_robust_on_validation_among_the_fast_enough():
    front = [
        {"trial": 1, "v2": 0.62, "validation": 0.5},
        {"trial": 2, "v2": 0.61, "validation": 0.7},
        {"trial": 3, "v2": 0.40, "validation": 0.9},
    ]
    assert tradeoff.choose(front, 0.60)["trial"] == 2
    assert tradeoff.choose(front, 0.0)["trial"] == 3
    with pytest.raises(ValueError, match=r"no front set has v2 >= 0.7 \(the best has 0.62\)"):
        tradeoff.choose(front, 0.7)


def test_a_real_study_gives_a_record_whose_numbers_are_rescored(tmp_path, monkeypatch):
    """A 4-trial v2,robustness_v2 study (NSGA-II, SQLite) on a small robustness protocol: the
    record's front is the trials no other beats on the study's scores; each front set's board
    and validation robustness is robustness_v2 of its whole set on seeds 0 and 1; the choice is
    the most robust on validation; the ablation's first row is the choice, and switching the
    release off is the set with both windows 0."""
    monkeypatch.setattr(objective, "ROBUSTNESS_V2_PROTOCOL", SMALL_V2)
    monkeypatch.setattr(tradeoff, "PROTOCOL", SMALL_V2)
    storage = f"sqlite:///{tmp_path / 'tradeoff.db'}"  # the file tune.py writes for its path
    config = TuneConfig(
        task=C1,
        controller="pendubot-fuzzy",
        objectives=["v2", "robustness_v2"],
        search=["release_q1", "handover"],
        ranges={"release_q1": (1.0, 3.0)},
        base_params=str(ROOT / "tuned" / C1 / "pendubot-fuzzy.yaml"),
        trials=4,
        batch=4,
        population=4,
        storage=str(tmp_path / "tradeoff.db"),
        study_name="tradeoff/test",
        progress=False,
    )
    tune(config)
    record = tradeoff.build_record(storage, ["tradeoff/test"], min_v2=0.0)
    sets, studies = tradeoff.study_points(storage, ["tradeoff/test"])
    assert studies[0]["trials"] == 4 and studies[0]["simulated_periods"] > 0
    cost = record["making_cost"]
    assert (
        cost["studies"] == studies and cost["search"]["simulated_periods"] == studies[0]["simulated_periods"]
    )
    # the choice ran each front set's small protocol on the validation draws: at most 51 x 5000 periods a set
    assert 0 < cost["choice"]["simulated_periods"] <= len(record["front"]) * 51 * 5000
    assert (
        cost["simulated_periods"] == cost["search"]["simulated_periods"] + cost["choice"]["simulated_periods"]
    )
    labels = {(p["study"], p["trial"]) for p in record["front"]}
    for s in sets:
        beaten = any(
            o["v2"] >= s["v2"]
            and o["study_robustness_v2"] >= s["study_robustness_v2"]
            and (o["v2"], o["study_robustness_v2"]) != (s["v2"], s["study_robustness_v2"])
            for o in sets
        )
        assert ((s["study"], s["trial"]) in labels) == (not beaten)
    spec = get_task(C1)
    params = [p["params"] for p in record["front"]]
    on0 = realaigym_robustness.robustness_v2_scores("pendubot-fuzzy", spec, params, 0, protocol=SMALL_V2)
    on1 = realaigym_robustness.robustness_v2_scores("pendubot-fuzzy", spec, params, 1, protocol=SMALL_V2)
    assert [p["robustness_v2"] for p in record["front"]] == on0
    assert [p["validation"] for p in record["front"]] == on1
    assert record["chosen"]["validation"] == max(on1)
    first, *others = record["ablation"]
    assert first["variant"] == "as shipped" and first["validation"] == record["chosen"]["validation"]
    without = next(r for r in others if r["variant"] == "without release")
    off = {**record["params"], "release_q1": 0.0, "release_q2": 0.0}
    assert (
        without["robustness_v2"]
        == realaigym_robustness.robustness_v2_scores("pendubot-fuzzy", spec, [off], 0, protocol=SMALL_V2)[0]
    )
    assert np.isclose(first["v2"], record["chosen"]["v2"], rtol=0, atol=1e-12)


def test_the_tradeoff_set_is_a_board_label_and_the_plane_is_drawn(tmp_path):
    with pytest.raises(ValueError, match=r"label = 'robustest': choose from \['tuned', 'tradeoff'\]"):
        tuned_file("pendubot-fuzzy", C1, "robustest")
    rows = [
        {
            "task": C1,
            "controller": "energy-lqr",
            "params": "paper",
            "extra": {"score_v2": 0.11, "score_robustness_v2": 0.74},
        },
        {"task": "pendubot-swingup", "controller": "energy-lqr", "params": "paper", "extra": {}},
    ]
    pts = tradeoff.points(rows, None)
    assert [p.label for p in pts if p.kind == "ours"] == ["energy-lqr (paper)"]
    path = plots.tradeoff_plot(pts, tmp_path / "plane.png")
    assert Path(path).stat().st_size > 10_000
    shipped = tuned_file("pendubot-fuzzy", C1, "tradeoff")
    if shipped is not None:  # the board's tradeoff row reads the record's choice
        name, values, _ = resolve("pendubot-fuzzy", C1, "tradeoff")
        record = yaml.safe_load(tradeoff.record_path().read_text())
        assert name == "tradeoff" and values == record["params"]
