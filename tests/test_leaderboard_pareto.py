"""The robust studies' trade-off on the board (leaderboard/pareto.py): a real 40-trial robust
study on the suite's worlds, its trials table read back, the board's rows evaluated on the
study's worlds and on unseen ones, the Pareto plot, and the Markdown / HTML / JSON sections."""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard import pareto, plots, report

ROOT = Path(__file__).resolve().parent.parent
TASK, CONTROLLER = "hpend-step", "fpd"  # 240 control periods: the quickest step task
COMMAND = (
    f"python scripts/tune.py --task {TASK} --controller {CONTROLLER} --robust 8 --worlds suite"
    " --batch 20 --trials 40 --seed 3"
)
UNSEEN = 16  # unseen worlds in these tests (the board's 64 cost four times as much)


@pytest.fixture(scope="module")
def tuned_root(tmp_path_factory) -> Path:
    """A folder laid out as tuned/: the set of a real robust study (40 trials, 8 worlds of the
    suite's kinds, seed 3), with the ``command:`` that ran it and its trials table beside it."""
    import optuna

    from fuzzygym.tuners.report import summarize, trials_path, write_trials_csv
    from fuzzygym.tuners.run import tune

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    base = tmp_path_factory.mktemp("pareto")
    config = pareto.study_config(COMMAND)
    assert config is not None
    config.storage = str(base / "study.db")
    config.validate()
    study = tune(config)
    root = base / "tuned"
    saved = Path(summarize(config, study, root, plots=False)["saved"])
    csv_path = trials_path(TASK, CONTROLLER, root)
    if not csv_path.is_file():  # the tuner writes it; written here where it does not
        write_trials_csv(study, csv_path)
    with saved.open("a") as handle:  # a shipped set names its command, on folded YAML lines
        handle.write("command: " + COMMAND.replace(" --batch", "\n  --batch") + "\n")
    return root


@pytest.fixture(scope="module")
def data(tuned_root) -> pareto.ParetoData:
    board = [{"task": TASK, "controller": "pd", "params": "paper", "robustness": 0.42}]
    (found,) = pareto.pareto_for_task(TASK, board, roots=[tuned_root], unseen_worlds=UNSEEN)
    return found


def test_the_study_is_found_from_its_command_and_trials_table(tuned_root, data):
    (study,) = pareto.find_studies(TASK, [tuned_root])
    assert (study.controller, study.robust, study.seed, study.aggregate) == (CONTROLLER, 8, 3, "mean")
    assert study.trials_csv == tuned_root / TASK / f"{CONTROLLER}.trials.csv"
    assert len(study.trials) == 40 and {t.number for t in study.trials} == set(range(40))
    plotted = study.plotted()
    assert plotted and all(t.state == "COMPLETE" for t in plotted)
    assert all(0.0 <= t.robustness <= 1.0 and math.isfinite(t.headline) for t in plotted)
    assert (data.worlds, data.seed, data.metric, data.higher_is_better) == (8, 3, "itae", False)
    kinds = {(m.controller, m.params): m.kind for m in data.marks}
    assert kinds[CONTROLLER, "paper"] == "paper" and kinds[CONTROLLER, "tuned"] == "tuned"
    assert kinds["pd", "paper"] == "classical" and kinds["ppo", "trained"] == "learned"
    # fuzzy controllers whose sets came from other studies are not marked
    assert ("adaptive", "paper") not in kinds and ("fpd-capture", "tuned") not in kinds
    assert {m.controller: m.suite for m in data.marks}["pd"] == 0.42  # the board row's
    assert {m.params: m.suite for m in data.marks if m.controller == CONTROLLER} == {
        "paper": None,
        "tuned": None,
    }


def test_the_marked_rows_are_what_evaluate_many_gives_on_the_studys_worlds(tuned_root, data):
    """The paper set's (and the tuned set's, and a classical row's) robustness and headline in
    the table are evaluate_many's on the study's worlds at the study's seed, as a trial's."""
    from fuzzygym import controllers
    from fuzzygym.tuners.objective import Cost, evaluate_many

    spec = get_task(TASK)
    (study,) = data.studies
    worlds = study.config.robust_worlds(spec)
    assert len(worlds) == 9 and worlds[0].category == "nominal"
    cost = [Cost.parse("itae", spec)]
    tuned = controllers.load_parameter_file(study.tuned)
    paper_result, tuned_result = evaluate_many(CONTROLLER, spec, [{}, tuned], cost, worlds, seed=study.seed)
    (pd_result,) = evaluate_many("pd", spec, [{}], cost, worlds, seed=study.seed)
    marks = {(m.controller, m.params): m for m in data.marks}
    for key, (_, metrics) in (
        ((CONTROLLER, "paper"), paper_result),
        ((CONTROLLER, "tuned"), tuned_result),
        (("pd", "paper"), pd_result),
    ):
        mark = marks[key]
        assert mark.robustness == metrics["robustness"]
        assert mark.headline == metrics["itae"]
        assert mark.robustness_by_category == {
            k.removeprefix("robustness_"): v for k, v in metrics.items() if k.startswith("robustness_")
        }
    # the paper set is the study's trial 0 (the base set is enqueued first): the same numbers
    first = next(t for t in study.trials if t.number == 0)
    assert (first.headline, first.robustness) == (
        marks[CONTROLLER, "paper"].headline,
        marks[CONTROLLER, "paper"].robustness,
    )


def test_episode_by_episode_agrees_with_evaluate_many_where_nothing_diverges(data):
    """The fall-back for a set that diverges somewhere gives evaluate_many's numbers elsewhere."""
    spec = get_task(TASK)
    worlds = data.studies[0].config.robust_worlds(spec)
    (batched,) = pareto.evaluate_sets(CONTROLLER, spec, [{}], worlds, data.seed)
    alone = pareto._episode_by_episode(CONTROLLER, spec, {}, worlds, data.seed)
    assert (alone.headline, alone.robustness, alone.by_category, alone.note) == (
        batched.headline,
        batched.robustness,
        batched.by_category,
        "",
    )


def test_diverged_episodes_count_as_failures_and_never_crash(data, monkeypatch):
    """A set whose episodes diverge (here the nominal one and the first world's, marked so after
    a real rollout) fails in evaluate_many; it is run episode by episode: no headline, those
    episodes failures, the others as they were."""
    import dataclasses

    from fuzzygym.controllers import rollout
    from fuzzygym.tuners import objective

    spec = get_task(TASK)
    worlds = data.studies[0].config.robust_worlds(spec)
    (clean,) = pareto.evaluate_sets(CONTROLLER, spec, [{}], worlds, data.seed)
    real = rollout.run_batch

    def diverging(*args, **kwargs):
        traces = real(*args, **kwargs)
        return [
            dataclasses.replace(t, diverged=True, success=False) if i < 2 else t for i, t in enumerate(traces)
        ]

    monkeypatch.setattr(objective, "run_batch", diverging)
    monkeypatch.setattr(rollout, "run_batch", diverging)
    monkeypatch.setattr(pareto, "run_batch", diverging)  # where the episode-by-episode path looks it up
    (outcome,) = pareto.evaluate_sets(CONTROLLER, spec, [{}], worlds, data.seed)
    assert math.isnan(outcome.headline) and outcome.note == "2 of 9 episodes diverged"
    first = worlds[1].category
    assert outcome.by_category[first] == 0.0  # its one world of that category (8 worlds, 8 kinds)
    others = {c: v for c, v in outcome.by_category.items() if c != first}
    assert others == {c: v for c, v in clean.by_category.items() if c != first}

    def world_diverging(*args, **kwargs):  # only a perturbed world: a failed world, as in the study
        traces = real(*args, **kwargs)
        return [
            dataclasses.replace(t, diverged=True, success=False) if i == 1 else t
            for i, t in enumerate(traces)
        ]

    monkeypatch.setattr(objective, "run_batch", world_diverging)
    monkeypatch.setattr(rollout, "run_batch", real)  # not run again episode by episode
    monkeypatch.setattr(pareto, "run_batch", real)
    (outcome,) = pareto.evaluate_sets(CONTROLLER, spec, [{}], worlds, data.seed)
    assert outcome.headline == clean.headline and outcome.note == "" and outcome.by_category[first] == 0.0
    assert {c: v for c, v in outcome.by_category.items() if c != first} == others


def test_units_shared_among_worker_processes_give_what_one_process_gives():
    units = [
        pareto._Unit(TASK, "pd", ((),), 4, 5, 5),
        pareto._Unit(TASK, CONTROLLER, ((), (("Tmax", 30.0),)), 4, 5, 5),
    ]
    alone = {u: outcomes for u, (outcomes, _) in pareto.run_units(units, 1).items()}
    shared = {u: outcomes for u, (outcomes, _) in pareto.run_units(units, 2).items()}
    assert alone == shared and len(alone[units[1]]) == 2


def test_unseen_worlds_are_other_draws_than_the_studys(data):
    spec = get_task(TASK)
    study = data.studies[0].config.robust_worlds(spec)
    unseen = pareto.unseen_scenarios(spec, UNSEEN)
    assert len(unseen) == UNSEEN + 1 and unseen[0].category == study[0].category == "nominal"
    seen = {(w.category, w.perturbation.level) for w in study[1:]}
    other = [(w.category, w.perturbation.level) for w in unseen[1:]]
    assert {c for c, _ in other} >= {c for c, _ in seen}  # the same kinds
    assert len([w for w in other if w not in seen]) >= UNSEEN - 3  # at other levels
    assert data.unseen_seed == pareto.UNSEEN_SEED != data.seed
    for mark in data.marks:
        assert 0.0 <= mark.unseen <= 1.0 and set(mark.unseen_by_category) == set(mark.robustness_by_category)


def test_a_study_on_the_unseen_seed_is_refused(tuned_root):
    with pytest.raises(ValueError, match="unseen"):
        pareto.pareto_for_task(TASK, roots=[tuned_root], unseen_seed=3, unseen_worlds=8)


def test_the_plot_names_its_axes_by_metric_and_marks_the_rows(data, tmp_path, monkeypatch):
    shown = {}
    save = plots._save

    def keep(fig, path, dpi=100):
        ax = fig.axes[0]
        shown["x"], shown["y"] = ax.get_xlabel(), ax.get_ylabel()
        shown["legend"] = [t.get_text() for t in ax.get_legend().get_texts()]
        shown["trials"] = len(ax.collections[0].get_offsets())
        return save(fig, path, dpi)

    monkeypatch.setattr(plots, "_save", keep)
    path = plots.pareto_plot(data, tmp_path / f"{TASK}-pareto.png")
    assert Path(path).is_file() and Path(path).stat().st_size > 10_000
    assert shown["x"].startswith("nominal itae (lower is better)")
    assert shown["y"] == "robustness on the study's 8 worlds (share of successes per category)"
    legend = shown["legend"]
    for entry in (
        "paper: fpd (paper)",
        "tuned: fpd (tuned)",
        "classical: pd (paper)",
        "learned: ppo (trained)",
    ):
        assert entry in legend
    assert any("front" in text for text in legend) and any("unseen" in text for text in legend)
    assert shown["trials"] == len(data.studies[0].plotted())  # failed and pruned trials left out


def test_the_front_keeps_only_non_dominated_points():
    points = [(1.0, 0.2), (2.0, 0.5), (1.5, 0.1), (3.0, 0.5), (4.0, 0.9), (math.nan, 1.0)]
    assert pareto.front(points) == [(1.0, 0.2), (2.0, 0.5), (4.0, 0.9)]
    assert pareto.front(points, higher_x=True) == [(4.0, 0.9)]


def board_rows():
    return [
        {
            "controller": CONTROLLER,
            "params": "paper",
            "task": TASK,
            "headline_metric": "itae",
            "headline": 0.1,
            "success": 1.0,
            "robustness": 0.5,
            "robustness_by_category": {},
            "cost": "",
            "extra": {},
        }
    ]


def test_the_renderers_show_the_plot_and_table_only_where_there_is_data(data, tmp_path):
    placed = {TASK: [pareto.with_figure(data, f"leaderboard/{TASK}-pareto.png")]}
    md = report.markdown(board_rows(), pareto=placed)
    section = md[md.index("### Nominal itae vs robustness") :]
    assert f"![{TASK}: nominal itae vs robustness](leaderboard/{TASK}-pareto.png)" in section
    assert "robustness, study's 8 worlds" in section and f"robustness, {UNSEEN} unseen worlds" in section
    for label in (r"fpd (paper)", r"fpd (tuned)", r"pd (paper)", r"ppo (trained)"):
        assert f"| {label} |" in section
    page = Path(report.html(board_rows(), {}, {}, tmp_path / "board.html", pareto=placed)).read_text()
    assert '<h3 class="pareto">' in page and f'src="leaderboard/{TASK}-pareto.png"' in page
    assert 'table class="leaderboard sortable pareto"' in page and "ppo" in page
    board = json.loads(report.board_json(board_rows(), {}, pareto=placed))
    (entry,) = board["pareto"][TASK]
    assert entry["figure"] == f"leaderboard/{TASK}-pareto.png" and len(entry["marks"]) == len(data.marks)
    # without data: nothing of it
    assert "vs robustness" not in report.markdown(board_rows())
    assert "vs robustness" not in report.markdown(board_rows(), pareto={})
    bare = Path(report.html(board_rows(), {}, {}, tmp_path / "bare.html")).read_text()
    assert '<h3 class="pareto">' not in bare and "sortable pareto" not in bare and "-pareto.png" not in bare
    assert "pareto" not in json.loads(report.board_json(board_rows(), {}))


def test_a_task_without_a_robust_study_gets_no_pareto_section(tuned_root, tmp_path):
    root = tmp_path / "tuned"
    (root / TASK).mkdir(parents=True)
    text = (tuned_root / TASK / "fpd.yaml").read_text()
    nominal = (
        text[: text.index("command:")] + f"command: python scripts/tune.py --task {TASK} --controller fpd\n"
    )
    (root / TASK / "fpd.yaml").write_text(nominal)  # a nominal study's set
    shutil.copy(tuned_root / TASK / "fpd.trials.csv", root / TASK / "fpd.trials.csv")
    assert pareto.find_studies(TASK, [root]) == []
    assert pareto.pareto_for_rows(board_rows(), roots=[root]) == {}
    # robust, but on mixed worlds; or on the suite's with no trials table: none either
    (root / TASK / "fpd.yaml").write_text(text.replace("--worlds suite", "--worlds mixed"))
    assert pareto.find_studies(TASK, [root]) == []
    (root / TASK / "fpd.yaml").write_text(text)
    (root / TASK / "fpd.trials.csv").unlink()
    assert pareto.pareto_for_task(TASK, roots=[root]) == []
    assert "vs robustness" not in report.markdown(
        board_rows(), pareto=pareto.pareto_for_rows(board_rows(), [root])
    )


def test_the_commands_that_are_not_robust_suite_studies(tmp_path):
    assert pareto.study_config("make tune") is not None and not pareto.study_config("make tune").robust
    config = pareto.study_config('make tune ARGS="--task dr106-step --robust 4 --worlds suite"')
    assert config is not None and (config.task, config.robust, config.worlds) == ("dr106-step", 4, "suite")
    assert pareto.study_config("python scripts/train_baseline.py --task hpend-step") is None
    with pytest.raises(ValueError, match=r"tuned/x.yaml.*--bogus"):
        pareto.study_config("python scripts/tune.py --bogus 3", "tuned/x.yaml")
    # of chained studies, the last made the set; a command that is no suite study is not parsed
    chained = "python scripts/tune.py --trials 9 && python scripts/tune.py --robust 4 --worlds suite --seed 2"
    config = pareto.study_config(chained)
    assert config is not None and (config.robust, config.seed, config.trials) == (4, 2, 150)
    assert pareto.study_config("python scripts/tune.py --bogus 3 | tee log", suite_only=True) is None


def test_every_shipped_tuned_set_is_read_without_error():
    """The shipped sets' commands (chained studies, folded lines, make tune) never stop run-all."""
    from fuzzygym.envs.tasks import TASKS

    for task in TASKS:
        for study in pareto.find_studies(task, [ROOT / "tuned"]):
            assert study.config.worlds == "suite" and study.trials


def _rewrite(source: Path, target: Path, change) -> Path:
    with source.open(newline="") as handle:
        rows = list(csv.reader(handle))
    rows = change(rows)
    with target.open("w", newline="") as handle:
        csv.writer(handle).writerows(rows)
    return target


@pytest.mark.parametrize(
    "how, message",
    [
        ("drop", r"no column 'metric:robustness'"),
        ("garble", r"column 'metric:robustness', line 3: 'n/a\?' is not a number"),
        ("rename-itae", r"no column 'metric:itae'"),
        ("state", r"column 'state', line 2: 'DONE' is not a trial state"),
    ],
)
def test_a_garbled_trials_table_names_the_file_and_the_column(tuned_root, tmp_path, how, message):
    source = tuned_root / TASK / "fpd.trials.csv"

    def change(rows):
        head = rows[0]
        k = head.index("metric:robustness")
        if how == "drop":
            return [row[:k] + row[k + 1 :] for row in rows]
        if how == "garble":
            rows[2][k] = "n/a?"
        elif how == "rename-itae":
            head[head.index("metric:itae")] = "metric:itea"
        else:
            rows[1][head.index("state")] = "DONE"
        return rows

    target = _rewrite(source, tmp_path / "fpd.trials.csv", change)
    with pytest.raises(ValueError, match=message) as caught:
        pareto.read_trials(target, "itae")
    assert str(target) in str(caught.value)
    with pytest.raises(ValueError, match=r"cannot be read"):
        pareto.read_trials(tmp_path / "missing.trials.csv", "itae")


def test_run_all_puts_the_plot_and_table_in_the_docs(data, tmp_path, command_module):
    """scripts/leaderboard.py's write_docs: the plot saved as <task>-pareto.png beside the other
    figures, and named in LEADERBOARD.md, leaderboard.html and leaderboard.json."""
    written = command_module("leaderboard").write_docs(board_rows(), tmp_path, "test", None, {TASK: [data]})
    assert (tmp_path / "leaderboard" / f"{TASK}-pareto.png").is_file()
    md, page = written[0].read_text(), written[2].read_text()
    assert f"(leaderboard/{TASK}-pareto.png)" in md and f'src="leaderboard/{TASK}-pareto.png"' in page
    assert json.loads(written[1].read_text())["pareto"][TASK][0]["figure"] == f"leaderboard/{TASK}-pareto.png"
