"""The leaderboard: evaluate controllers with one protocol, store the results, show them.

    python scripts/leaderboard.py show                         # the board shipped in docs/leaderboard.json
    python scripts/leaderboard.py evaluate --task dr106-step --controller fpid --params tuned --suite robust
    python scripts/leaderboard.py run-all --workers 2          # every controller on every task it supports
    python scripts/leaderboard.py show --task dr106-step --format md

Results go to the SQLite store runs/leaderboard.db (``--store``); re-running an identical
evaluation replaces its rows. ``show`` reads that store when it exists, else the board shipped
with the repository (docs/leaderboard.json, written by ``run-all``), and says which. ``run-all``
also writes docs/LEADERBOARD.md, docs/leaderboard.json and the HTML page beside them, with their
figures in docs/leaderboard/ (``--docs``); a task whose tuned sets came from robust studies on
the suite's worlds (``tune.py --robust N --worlds suite``, with their ``<controller>.trials.csv``)
also gets the studies' Pareto plot, nominal headline against robustness, with the board's rows
marked and checked on worlds no study saw (:mod:`fuzzygym.leaderboard.pareto`). ``--params
tuned`` loads runs/tuned/<task>/<controller>.yaml, else the set shipped in tuned/.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from fuzzygym.envs.cli_args import add_options
from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation.realaigym import PUBLISHED_SCORES
from fuzzygym.leaderboard import protocol, report
from fuzzygym.leaderboard.cli_config import DEFAULT_STORE, SUBCOMMANDS, BoardOptions
from fuzzygym.leaderboard.pareto import figure_name, pareto_for_rows, with_figure
from fuzzygym.leaderboard.protocol import LEARNED_LABELS, TUNED_LABELS, resolve
from fuzzygym.leaderboard.schedule import jobs_for_all, run_jobs
from fuzzygym.leaderboard.store import ResultStore, _resolve, code_version

ROOT = Path(__file__).resolve().parents[2]
SHIPPED_BOARD = ROOT / "docs" / "leaderboard.json"


def figures_for(rows, folder: Path, traces: dict | None = None) -> dict[str, str]:
    """The plots of the page: per task the nominal responses and torques of every row (seed 0),
    its robustness per category; then the extra figures each task of the rows names
    (``TaskSpec.figures``: a controller's phase portrait or control surface). ``traces``: the
    seed-0 episodes already run (``run_jobs``'s), keyed ``(controller, task, params)``; the
    others are run here."""
    from fuzzygym import controllers
    from fuzzygym.leaderboard import plots, tradeoff

    run = dict(traces or {})

    def seed_0(name: str, task: str, params: str):
        """The row's nominal episode of seed 0: run-all's, else run now."""
        if (name, task, params) not in run:
            _, values, _ = resolve(name, task, params)
            run[name, task, params] = controllers.run_episode(controllers.make(name, task, values), seed=0)
        return run[name, task, params]

    folder.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    tasks = sorted({row["task"] for row in rows})
    for task in tasks:
        spec = get_task(task)
        task_rows = [row for row in rows if row["task"] == task]
        plotted = []
        for row in task_rows:
            if row["params"] not in ("paper", *TUNED_LABELS, *LEARNED_LABELS):
                continue  # a row evaluated from a named file: the file may be gone
            plotted.append((plots.row_label(row), seed_0(row["controller"], task, row["params"])))
        figures[f"{task}: responses"] = plots.step_responses(plotted, folder / f"{task}-responses.png", spec)
        figures[f"{task}: torques"] = plots.torque_traces(plotted, folder / f"{task}-torques.png", spec)
        if any(row["robustness_by_category"] for row in task_rows):
            figures[f"{task}: robustness"] = plots.robustness_bars(
                task_rows, folder / f"{task}-robustness.png"
            )
        if task == tradeoff.default_task():
            title = f"{task}: fast (v2) against robust (robustness_v2)"
            figures[title] = plots.tradeoff_plot(
                tradeoff.points(task_rows, tradeoff.load(tradeoff.record_path(task))),
                folder / f"{task}-tradeoff.png",
                title,
            )
    for task in tasks:
        for figure in get_task(task).figures:
            ctrl = controllers.make(figure.controller, task)
            path = folder / f"{figure.controller}-{figure.kind}.png"
            title = f"{task}: {figure.caption}"
            if figure.kind == "phase-portrait":
                trace = seed_0(figure.controller, task, "paper")
                figures[title] = plots.phase_portrait(trace, ctrl, path, task)
            elif figure.kind == "control-surface":
                figures[title] = plots.control_surface(ctrl.rules, path)  # type: ignore[attr-defined]  # a fuzzy controller's
            else:
                raise ValueError(f"task {task}: no leaderboard figure of kind {figure.kind!r}")
    return figures


def versions_of(rows) -> str:
    """The code versions the rows were measured with, comma-separated, in order."""
    versions: list[str] = []
    for row in rows:
        for version in str(row.get("code_version") or "").split(", "):
            if version and version not in versions:
                versions.append(version)
    return ", ".join(sorted(versions))


def pareto_plots(pareto: dict, folder: Path, docs: Path) -> dict:
    """Each task's Pareto plot (:func:`fuzzygym.leaderboard.plots.pareto_plot`) saved in
    ``folder`` as ``<task>-pareto.png`` (``-pareto-<k>.png`` for a task's further sets of
    worlds); returns ``pareto`` with each data's ``figure`` its path relative to ``docs``."""
    from fuzzygym.leaderboard import plots

    placed: dict[str, Any] = {}
    for task, items in pareto.items():
        placed[task] = []
        for k, data in enumerate(items):
            path = Path(plots.pareto_plot(data, folder / figure_name(data, k)))
            placed[task].append(with_figure(data, str(path.resolve().relative_to(docs.resolve()))))
    return placed


def write_docs(
    rows,
    folder: Path,
    command: str,
    traces: dict | None = None,
    pareto: dict | None = None,
    budget: dict | None = None,
) -> list[Path]:
    """docs/LEADERBOARD.md, docs/leaderboard.json (the rows as data, which ``show`` reads when
    there is no local store) and docs/leaderboard.html with their figures; the Markdown adds the
    board note of each task of the rows (``TaskSpec.board_note``). ``pareto`` (task -> its
    :class:`~fuzzygym.leaderboard.pareto.ParetoData`, :func:`pareto_data`): each such task's
    section also gets its robust studies' Pareto plot and the marked rows' table; ``budget`` (task
    -> :class:`~fuzzygym.leaderboard.budget.BudgetData`) its one-axis plot and table."""

    folder.mkdir(parents=True, exist_ok=True)
    header = {
        "command": command,
        "code_version": versions_of(rows) or code_version(),
        "date": time.strftime("%Y-%m-%d"),
    }
    figures = figures_for(rows, folder / "leaderboard", traces)
    relative = {
        title: str(Path(path).resolve().relative_to(folder.resolve())) for title, path in figures.items()
    }
    pareto = pareto_plots(pareto, folder / "leaderboard", folder) if pareto else {}
    if budget:
        from fuzzygym.leaderboard.budget import with_figures

        budget = with_figures(budget, folder / "leaderboard", folder)
    text = report.markdown(
        rows, header, published=PUBLISHED_SCORES, figures=relative, pareto=pareto, budget=budget
    )
    for task in sorted({row["task"] for row in rows}):
        note = get_task(task).board_note
        if note:
            text += f"\n{note}\n"
    text += (
        "\nThe rows as data: `leaderboard.json` (what `scripts/leaderboard.py show` prints when"
        " there is no local store). The HTML page beside this file, `leaderboard.html`, has a"
        " section per task with its figures beside its table, and sortable columns.\n"
    )
    (folder / "LEADERBOARD.md").write_text(text)
    (folder / "leaderboard.json").write_text(report.board_json(rows, header, pareto=pareto, budget=budget))
    report.html(
        rows,
        header,
        relative,
        folder / "leaderboard.html",
        published=PUBLISHED_SCORES,
        pareto=pareto,
        budget=budget,
    )
    return [folder / "LEADERBOARD.md", folder / "leaderboard.json", folder / "leaderboard.html"]


def pareto_data(rows, workers: int = 1, progress: bool = True) -> dict:
    """The robust studies' trade-off of every task of ``rows`` that has a robust study on the
    suite's worlds (:func:`fuzzygym.leaderboard.pareto.pareto_for_rows`, its evaluations shared
    among ``workers`` processes); ``{}`` when none has. With ``progress``, a line per task on
    stderr with the seconds its marked rows took, and the wall time of it all."""

    started = time.perf_counter()
    found = pareto_for_rows(rows, workers=workers)
    if progress and found:
        for task, items in found.items():
            for data in items:
                studied = ", ".join(s.controller for s in data.studies)
                print(
                    f"pareto: {task}: {studied} ({data.worlds} worlds, seed {data.seed}), {len(data.marks)}"
                    f" rows marked ({data.seconds:.1f} s of evaluation)",
                    file=sys.stderr,
                )
        print(f"pareto: {time.perf_counter() - started:.1f} s in all (wall)", file=sys.stderr)
    return found


def one_line(error: BaseException) -> str:
    """An error message on one line (a YAML parser's message spans several)."""
    lines = [line.strip() for line in str(error).splitlines()]
    return " ".join(line for line in lines if line and set(line) != {"^"})


def show(args, console=None) -> int:
    """Print the rows of the local store when it exists, else those of the shipped board, with
    a line saying where they come from (on stdout for the table, on stderr for md/json/html)."""

    if args.task is not None:
        args.task = get_task(args.task).name
    if args.format == "html" and Path(args.out).is_dir():
        raise ValueError(f"--out {args.out!r} is a directory; name the HTML file to write")
    store_arg = args.store or DEFAULT_STORE
    target = _resolve(store_arg)
    for_task = f" for task {args.task}" if args.task else ""
    if target == ":memory:" or Path(target).exists():
        with ResultStore(store_arg) as store:
            results = store.query(task=args.task)
        if not results:
            print(
                f"leaderboard.py: the local store {store_arg} holds no results{for_task}. Fill it with"
                " `python scripts/leaderboard.py evaluate --task TASK --controller NAME` or `run-all`;"
                f" without a local store, `show` prints the board shipped in {_shown(SHIPPED_BOARD)}.",
                file=sys.stderr,
            )
            return 0
        rows = protocol.rows(results)
        newest = max(str(r.get("timestamp") or "") for r in results)[:10]
        header = {"command": "show", "code_version": versions_of(rows), "date": newest}
        source = (
            f"Rows from the local store {store_arg} ({len(results)} episodes,"
            f" code version {header['code_version']})."
        )
    elif args.store is None:
        shipped, rows = report.load_board(SHIPPED_BOARD)
        rows = [r for r in rows if args.task is None or r.get("task") == args.task]
        header = {
            "command": shipped.get("command", ""),
            "code_version": shipped.get("code_version") or versions_of(rows),
            "date": shipped.get("date", ""),
        }
        source = (
            f"Rows from the board shipped in {_shown(SHIPPED_BOARD)} (code version {header['code_version']},"
            f" {header['date']}); there is no local store at {store_arg}: `evaluate` or `run-all` writes one."
        )
        if not rows:
            print(f"leaderboard.py: the shipped board has no rows{for_task}. {source}", file=sys.stderr)
            return 0
    else:
        raise ValueError(
            f"no leaderboard store at {store_arg!r}: fill it with `evaluate` or `run-all`, or leave out"
            " --store to see the shipped board"
        )
    header["source"] = source
    if args.format == "table":
        from rich.console import Console
        from rich.text import Text

        console = console or Console()
        console.print(Text(source))
        report.table(rows, task=args.task, console=console)
        return 0
    if args.format == "html":
        report.html(rows, header, {}, Path(args.out))
        print(source, file=sys.stderr)
        print(f"wrote {args.out}")
        return 0
    text = report.markdown(rows, header) if args.format == "md" else report.json_rows(rows)
    print(source, file=sys.stderr)
    print(text)
    return 0


def _shown(path: Path) -> str:
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def build_parser() -> argparse.ArgumentParser:
    """The options of :mod:`fuzzygym.leaderboard.cli_config`'s dataclasses (one per subcommand),
    whose fields hold their defaults and help."""

    parser = argparse.ArgumentParser(
        prog="leaderboard.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_options(parser, BoardOptions)
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (config, summary) in SUBCOMMANDS.items():
        add_options(sub.add_parser(name, help=summary), config)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)

    try:
        if args.command == "show":
            return show(args)
        store = ResultStore(args.store or DEFAULT_STORE)
        if args.command == "evaluate":
            from fuzzygym import controllers

            task = get_task(args.task).name
            controllers.get_controller(args.controller)
            records = protocol.evaluate(args.controller, task, args.params, args.suite)
            store.add_many(records)
            report.table(protocol.rows(store.query(task=task, controller=args.controller)), task=task)
        else:
            if args.workers < 1:
                raise ValueError(f"--workers {args.workers} must be >= 1")
            traces: dict = {}  # each row's seed-0 episode, for the figures
            run_jobs(jobs_for_all(args.suite), store, args.workers, traces=traces)
            rows = protocol.rows(store.query())
            report.table(rows)
            if args.docs:
                command = "python scripts/leaderboard.py run-all" + (
                    f" --suite {args.suite}" if args.suite != "robust" else ""
                )
                # In this process: spawned workers each pay the imports, torch and the plants'
                # kernels again, which cost more than they share out (measured: 36 s here
                # against 55 s with two workers, for three tasks' robust studies).
                pareto = pareto_data(rows)
                from fuzzygym.leaderboard.budget import budget_for_rows

                budget = budget_for_rows(rows)
                for path in write_docs(rows, Path(args.docs), command, traces, pareto, budget):
                    print(f"wrote {path}")
    except ValueError as error:
        print(f"leaderboard.py: error: {one_line(error)}", file=sys.stderr)
        return 2
    return 0
