"""scripts/robust_retune.py: the plan, and the choice between a set's two robust studies on
validation worlds."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from fuzzygym import controllers
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import metrics as metric_functions
from fuzzygym.evaluation.robustness import drawn_suite
from fuzzygym.tuners.objective import robustness_share

ROOT = Path(__file__).resolve().parent.parent


def test_the_plan_names_every_shipped_fuzzy_set_but_the_board_tuned_ones():
    plan = yaml.safe_load((ROOT / "tuned" / "robust_plan.yaml").read_text())
    planned = {(e["task"], e["controller"]) for e in plan}
    shipped = {(p.parent.name, p.stem) for p in (ROOT / "tuned").glob("*/*.yaml")}
    assert planned == {s for s in shipped if not s[0].startswith("realaigym")}
    for entry in plan:
        assert entry["failure_cost"] > 0 and "<=" in entry["constraint"]


def test_validation_scores_each_world_as_its_own_episode(command_module):
    """The batched validation equals every validation world run alone through its own
    environment; its worlds are none of a study's."""
    script = command_module("robust_retune")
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


def test_the_choice_prefers_robustness_then_the_headline_among_sets_that_beat_the_paper(command_module):
    choose = command_module("robust_retune").choose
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


def test_a_set_outside_the_plan_is_refused(capsys, command_module):
    with pytest.raises(SystemExit):
        command_module("robust_retune").main(["--only", "hpend-step/nope"])
    assert "--only 'hpend-step/nope' is not in" in capsys.readouterr().err


def test_the_candidates_are_a_studys_cheapest_and_its_most_robust_feasible_trials(tmp_path, command_module):
    """A cost that also weighs speed can rank the most robust sets low: they are validated too;
    a trial that breaks the study's constraint is never a candidate."""
    import optuna

    script = command_module("robust_retune")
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


def _table(path: Path, rows: list[list[str]]) -> Path:
    import csv

    with path.open("w", newline="") as handle:
        csv.writer(handle).writerows(rows)
    return path


HEAD = ["number", "state", "value_0", "metric:itae", "metric:robustness"]


def test_a_rerun_on_another_cpu_reproduces_the_trials_when_only_last_bits_move(tmp_path, command_module):
    """--record-cost: a re-run holds the shipped trials when every state and share of successes
    is the same and the values lie within the tolerance; a metric's last bits may move."""
    script = command_module("robust_retune")
    shipped = _table(tmp_path / "s.csv", [HEAD, ["0", "COMPLETE", "80.78407892334221", "0.21662", "0.5"]])
    head = [*HEAD[:3], "periods", *HEAD[3:]]
    close = ["0", "COMPLETE", "80.78407892334216", "11117", "0.21663", "0.5"]
    ok, detail = script.reproduces(shipped, _table(tmp_path / "a.csv", [head, close]))
    assert ok and "3 of 5 cells to the bit" in detail
    for k, cell in ((1, "PRUNED"), (5, "0.4375"), (2, "80.8")):  # a state, a share, a value beyond 1e-4
        other = list(close)
        other[k] = cell
        ok, detail = script.reproduces(shipped, _table(tmp_path / f"b{k}.csv", [head, other]))
        assert not ok and detail.startswith("line 2, ") and f"re-run {cell!r}" in detail


def test_a_chosen_set_is_the_shipped_one_to_its_last_bits():
    """A sampler's draws on another CPU can differ in their last bits (measured: kp2
    23.179989505605583 against the shipped 23.17998950560559): still the shipped set; a value
    further off, or another parameter, is not."""
    from fuzzygym.tuners.report import same_parameters

    shipped = {"kp2": 23.17998950560559, "catch_q1": 0.0907037488665307}
    same, apart = same_parameters({"kp2": 23.179989505605583, "catch_q1": 0.0907037488665307}, shipped)
    assert same and 0 < apart < 1e-15
    assert same_parameters(dict(shipped), shipped) == (True, 0.0)
    assert not same_parameters({**shipped, "kp2": 23.18}, shipped)[0]
    assert not same_parameters({**shipped, "kd2": 1.0}, shipped)[0]


def test_the_periods_column_goes_into_the_shipped_table_and_nothing_else_changes(tmp_path, command_module):
    script = command_module("robust_retune")
    rows = [HEAD, ["0", "COMPLETE", "1.5", "0.25", "0.5"], ["1", "PRUNED", "9.0", "", ""]]
    shipped = _table(tmp_path / "s.csv", rows)
    head = [*HEAD[:3], "periods", *HEAD[3:]]
    rerun = _table(
        tmp_path / "r.csv",
        [head, ["0", "COMPLETE", "1.5", "49000", "0.25", "0.5"], ["1", "PRUNED", "9.0", "5880", "", ""]],
    )
    script._add_periods(shipped, rerun)
    assert shipped.read_text() == rerun.read_text()
    script._add_periods(shipped, rerun)  # again: the column is replaced, not added twice
    assert shipped.read_text() == rerun.read_text()


def test_what_made_a_set_sums_its_studies_and_choices_and_a_stage_is_kept_in_its_base(command_module):
    from fuzzygym.tuners.report import merge_making_cost

    record = {"trials": 500, "params": {"x": 1.0}}
    studies = [
        {"study": "mean", "trials": 500, "simulated_periods": 10, "cpu_seconds": 1.3},
        {"study": "cvar", "trials": 500, "simulated_periods": 20, "cpu_seconds": 2.0},
    ]
    choice = {"chose": "mean, trial 3", "validated_sets": 21, "simulated_periods": 5, "cpu_seconds": 0.5}
    made = merge_making_cost(record, studies, [choice])
    assert list(made) == ["trials", "params", "making_cost"]
    block = made["making_cost"]
    assert (block["simulated_periods"], block["cpu_seconds"]) == (35, 3.8)
    assert block["search"] == {"simulated_periods": 30, "cpu_seconds": 3.3}
    assert block["choice"] == {"simulated_periods": 5, "cpu_seconds": 0.5}
    again = merge_making_cost(made, [dict(studies[0], simulated_periods=11)])  # measured again: replaced
    assert again["making_cost"]["simulated_periods"] == 36 and len(again["making_cost"]["studies"]) == 2
    script = command_module("robust_retune")
    plan = yaml.safe_load((ROOT / "tuned" / "robust_plan.yaml").read_text())
    first, second = [e for e in plan if e["task"] == "pendubot-swingup"]
    assert script.stage_target(first, plan) == ROOT / second["base"]
    assert script.stage_target(second, plan) == ROOT / "tuned" / "pendubot-swingup" / "pendubot-fuzzy.yaml"


def test_every_shipped_set_says_what_made_it_and_its_table_adds_up():
    """Each shipped set's making_cost: its studies and choices summed, measured on a re-run that
    repeated the shipped trials; the saved study's own periods, beside its trials, are its
    trials table's periods column summed (every trial's, in trial order: the best-so-far figure's
    x axis)."""
    import csv

    from fuzzygym.tuners.report import merge_making_cost

    tables = 0
    for path in sorted((ROOT / "tuned").glob("*/*.yaml")):
        data = yaml.safe_load(path.read_text())
        block = data["making_cost"]
        assert merge_making_cost(data)["making_cost"] == block, path  # the sums are the entries'
        assert block["reproduced"] is True and block["simulated_periods"] > 0 and block["cpu_seconds"] > 0
        assert sum(s["trials"] for s in block["studies"]) >= data["trials"], path
        table = path.with_suffix("").with_suffix(".trials.csv")
        if table.is_file():
            with table.open(newline="") as handle:
                periods = [int(row["periods"]) for row in csv.DictReader(handle)]
            assert len(periods) == data["trials"] and sum(periods) == data["simulated_periods"], path
            (study,) = [s for s in block["studies"] if s["study"] == data["study"]]
            assert study["simulated_periods"] == data["simulated_periods"]
            tables += 1
    assert tables == 16
