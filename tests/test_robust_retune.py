"""scripts/robust_retune.py: the plan, and the choice between a set's two robust studies on
validation worlds."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import metrics as metric_functions
from fuzzygym.leaderboard.robustness import drawn_suite
from fuzzygym.tuners.objective import robustness_share

ROOT = Path(__file__).resolve().parent.parent


def test_the_plan_names_every_shipped_fuzzy_set_but_the_board_tuned_ones():
    plan = yaml.safe_load((ROOT / "tuned" / "robust_plan.yaml").read_text())
    planned = {(e["task"], e["controller"]) for e in plan}
    shipped = {(p.parent.name, p.stem) for p in (ROOT / "tuned").glob("*/*.yaml")}
    assert planned == {s for s in shipped if not s[0].startswith("realaigym")}
    for entry in plan:
        assert entry["failure_cost"] > 0 and "<=" in entry["constraint"]


def test_validation_scores_each_world_as_its_own_episode(load_script):
    """The batched validation equals every validation world run alone through its own
    environment; its worlds are none of a study's."""
    script = load_script("robust_retune")
    task = get_task("hpend-step")
    result = script.validate({"task": "hpend-step", "controller": "fpd"}, {"paper": {}})
    worlds = drawn_suite(task, script.VALIDATION_WORLDS, script.VALIDATION_SEED)
    assert worlds != drawn_suite(task, script.VALIDATION_WORLDS, 0)  # a study's (seed 0)
    nominal = controllers.run_episode(controllers.make("fpd", task, {}))
    # the mean of the leaderboard's five nominal seeds (one start on this task)
    assert result["paper"]["headline"] == pytest.approx(
        metric_functions.compute(nominal, task)["itae"], rel=1e-12
    )
    assert result["paper"]["success"] == 1.0
    successes = []
    for world in worlds:
        trace = controllers.run_episode(controllers.make("fpd", task, {}), world.make_env(task))
        successes.append(0.0 if trace.diverged else metric_functions.compute(trace, task)["success"])
    assert result["paper"]["robustness"] == robustness_share(worlds, successes)["robustness"]


def test_the_choice_prefers_robustness_then_the_headline_among_sets_that_beat_the_paper(load_script):
    choose = load_script("robust_retune").choose
    paper = {"robustness": 0.9, "headline": 5.0}
    sets = {"a": {"robustness": 0.8, "headline": 4.0}, "b": {"robustness": 0.95, "headline": 6.0}}
    assert choose(sets, paper) == "a"  # b is more robust but slower than the paper set
    assert choose(sets, {"robustness": 0.0, "headline": math.nan}) == "b"  # a paper set that fails
    with pytest.raises(RuntimeError, match="no candidate beats the paper set's nominal headline"):
        choose(sets, {"robustness": 0.0, "headline": 1.0})
    assert (
        choose({"a": {"robustness": 0.5, "headline": 1.0}, "b": {"robustness": 0.6, "headline": 9.0}}) == "b"
    )
    assert (
        choose({"a": {"robustness": 0.5, "headline": 2.0}, "b": {"robustness": 0.5, "headline": 1.0}}) == "b"
    )
    assert (
        choose({"a": {"robustness": 0.5, "headline": math.nan}, "b": {"robustness": 0.5, "headline": 9.0}})
        == "b"
    )


def test_a_set_outside_the_plan_is_refused(capsys, load_script):
    with pytest.raises(SystemExit):
        load_script("robust_retune").main(["--only", "hpend-step/nope"])
    assert "--only 'hpend-step/nope' is not in" in capsys.readouterr().err


def test_the_candidates_are_a_studys_cheapest_and_its_most_robust_feasible_trials(tmp_path, load_script):
    """A cost that also weighs speed can rank the most robust sets low: they are validated too;
    a trial that breaks the study's constraint is never a candidate."""
    import optuna

    script = load_script("robust_retune")
    storage = f"sqlite:///{tmp_path / 'study.db'}"
    study = optuna.create_study(study_name="s", storage=storage)
    x = optuna.distributions.FloatDistribution(0.0, 100.0)
    for k in range(30):
        robust = 1.0 - k / 30  # the cheapest trials are the least robust
        study.add_trial(
            optuna.trial.create_trial(
                params={"G": float(k)},
                distributions={"G": x},
                value=float(30 - k),
                user_attrs={"metrics": {"robustness": robust}, "constraints": [1.0 if k == 29 else -1.0]},
            )
        )
    saved = tmp_path / "saved.yaml"
    saved.write_text(yaml.safe_dump({"params": {"G": 33.0, "lam": 0.7}}))
    found = script.shortlist(script.feasible_trials({"saved": str(saved), "study": "s"}, storage))
    numbers = sorted(trial.number for trial, _ in found.values())
    assert numbers == [*range(10), *range(19, 29)]  # 29 is the cheapest but infeasible
    assert found["trial 3"][1] == {"G": 3.0, "lam": 0.7}


def test_a_second_stage_keeps_its_base_and_ships_over_the_first():
    """A plan entry with a ``base`` (the swing-up's second stage) searches only its ``params``:
    the shipped set holds the base's values of every other parameter, and it comes after the
    stage whose choice the base is, so the second stage's set is the one shipped."""
    plan = yaml.safe_load((ROOT / "tuned" / "robust_plan.yaml").read_text())
    staged = [e for e in plan if "base" in e]
    assert staged
    for entry in staged:
        base = controllers.load_parameter_file(ROOT / entry["base"])
        shipped_path = ROOT / "tuned" / entry["task"] / f"{entry['controller']}.yaml"
        shipped = controllers.load_parameter_file(shipped_path)
        kept = set(base) - set(entry["params"])
        assert kept and all(shipped[name] == base[name] for name in kept)
        assert any(shipped[name] != base[name] for name in entry["params"])
        assert f"--base {entry['base']}" in " ".join(
            yaml.safe_load(shipped_path.read_text())["command"].split()
        )
        same_set = [
            k
            for k, e in enumerate(plan)
            if (e["task"], e["controller"]) == (entry["task"], entry["controller"])
        ]
        assert same_set[-1] == plan.index(entry)
