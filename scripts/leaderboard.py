"""The leaderboard: evaluate controllers with one protocol, store the results, show them.

    python scripts/leaderboard.py show                         # the board shipped in docs/leaderboard.json
    python scripts/leaderboard.py evaluate --task dr106-step --controller fpid --params tuned --suite robust
    python scripts/leaderboard.py run-all --workers 2          # every controller on every task it supports
    python scripts/leaderboard.py show --task dr106-step --format md

Results go to the SQLite store runs/leaderboard.db (``--store``); re-running an identical
evaluation replaces its rows. ``show`` reads that store when it exists, else the board shipped
with the repository (docs/leaderboard.json, written by ``run-all``), and says which. ``run-all``
also writes docs/LEADERBOARD.md, docs/leaderboard.json and the HTML page beside them, with their
figures in docs/leaderboard/ (``--docs``). ``--params tuned`` loads runs/tuned/<task>/<controller>.yaml,
else the set shipped in tuned/.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parent.parent
SHIPPED_BOARD = ROOT / "docs" / "leaderboard.json"


def _evaluate_job(job: tuple[str, str, str, str]):
    from fuzzygym.leaderboard.protocol import evaluate

    controller, task, params, suite = job
    return job, evaluate(controller, task, params, suite)


def jobs_for_all(suite: str) -> list[tuple[str, str, str, str]]:
    from fuzzygym import baselines, controllers
    from fuzzygym.leaderboard.protocol import is_learned, tuned_file

    jobs = []
    for name in controllers.registry.names():  # the lazily registered learned ones too
        cls = controllers.get_controller(name)
        for task in cls.supported_tasks:
            if is_learned(name):  # a learned policy gets a row where a trained model exists
                if baselines.find_model(task, name) is not None:
                    jobs.append((name, task, "trained", suite))
                continue
            jobs.append((name, task, "paper", suite))
            if tuned_file(name, task) is not None:
                jobs.append((name, task, "tuned", suite))
    return jobs


def run_jobs(jobs, store, workers: int, progress: bool = True) -> None:
    from tqdm import tqdm

    bar = tqdm(total=len(jobs), desc="evaluations", disable=not progress)
    if workers == 1:
        results = map(_evaluate_job, jobs)
    else:
        import multiprocessing

        pool = multiprocessing.get_context("spawn").Pool(workers)
        results = pool.imap_unordered(_evaluate_job, jobs)
    for job, records in results:
        store.add_many(records)
        bar.set_postfix_str(f"{job[0]} on {job[1]} ({job[2]})")
        bar.update()
    bar.close()
    if workers != 1:
        pool.close()
        pool.join()


def figures_for(rows, folder: Path) -> dict[str, str]:
    """The plots of the page: per task the nominal responses and torques of every row (seed 0),
    its robustness per category; then the extra figures each task of the rows names
    (``TaskSpec.figures``: a controller's phase portrait or control surface)."""
    from fuzzygym import controllers
    from fuzzygym.envs.tasks import get_task
    from fuzzygym.leaderboard import plots
    from fuzzygym.leaderboard.protocol import resolve

    folder.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    tasks = sorted({row["task"] for row in rows})
    for task in tasks:
        spec = get_task(task)
        task_rows = [row for row in rows if row["task"] == task]
        traces = []
        for row in task_rows:
            if row["params"] not in ("paper", "tuned", "trained"):
                continue  # a row evaluated from a named file: the file may be gone
            _, values, _ = resolve(row["controller"], task, row["params"])
            ctrl = controllers.make(row["controller"], spec, values)
            traces.append((plots.row_label(row), controllers.run_episode(ctrl, seed=0)))
        figures[f"{task}: responses"] = plots.step_responses(traces, folder / f"{task}-responses.png", spec)
        figures[f"{task}: torques"] = plots.torque_traces(traces, folder / f"{task}-torques.png", spec)
        if any(row["robustness_by_category"] for row in task_rows):
            figures[f"{task}: robustness"] = plots.robustness_bars(
                task_rows, folder / f"{task}-robustness.png"
            )
    for task in tasks:
        for figure in get_task(task).figures:
            ctrl = controllers.make(figure.controller, task)
            path = folder / f"{figure.controller}-{figure.kind}.png"
            title = f"{task}: {figure.caption}"
            if figure.kind == "phase-portrait":
                trace = controllers.run_episode(ctrl, seed=0)
                figures[title] = plots.phase_portrait(trace, ctrl, path, task)
            elif figure.kind == "control-surface":
                figures[title] = plots.control_surface(ctrl.rules, path)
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


def write_docs(rows, folder: Path, command: str) -> list[Path]:
    """docs/LEADERBOARD.md, docs/leaderboard.json (the rows as data, which ``show`` reads when
    there is no local store) and docs/leaderboard.html with their figures; the Markdown adds the
    board note of each task of the rows (``TaskSpec.board_note``)."""
    from fuzzygym.envs.tasks import get_task
    from fuzzygym.leaderboard import report
    from fuzzygym.leaderboard.realaigym import PUBLISHED_SCORES
    from fuzzygym.leaderboard.store import code_version

    folder.mkdir(parents=True, exist_ok=True)
    header = {
        "command": command,
        "code_version": versions_of(rows) or code_version(),
        "date": time.strftime("%Y-%m-%d"),
    }
    figures = figures_for(rows, folder / "leaderboard")
    relative = {
        title: str(Path(path).resolve().relative_to(folder.resolve())) for title, path in figures.items()
    }
    text = report.markdown(rows, header, published=PUBLISHED_SCORES, figures=relative)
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
    (folder / "leaderboard.json").write_text(report.board_json(rows, header))
    report.html(rows, header, relative, folder / "leaderboard.html", published=PUBLISHED_SCORES)
    return [folder / "LEADERBOARD.md", folder / "leaderboard.json", folder / "leaderboard.html"]


def one_line(error: BaseException) -> str:
    """An error message on one line (a YAML parser's message spans several)."""
    lines = [line.strip() for line in str(error).splitlines()]
    return " ".join(line for line in lines if line and set(line) != {"^"})


def show(args, console=None) -> int:
    """Print the rows of the local store when it exists, else those of the shipped board, with
    a line saying where they come from (on stdout for the table, on stderr for md/json/html)."""
    from fuzzygym.leaderboard import protocol, report
    from fuzzygym.leaderboard.cli_config import DEFAULT_STORE
    from fuzzygym.leaderboard.store import ResultStore, _resolve

    if args.task is not None:
        from fuzzygym.envs.tasks import get_task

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
    from fuzzygym.envs.cli_args import add_options
    from fuzzygym.leaderboard.cli_config import SUBCOMMANDS, BoardOptions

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

    from fuzzygym.leaderboard import protocol, report
    from fuzzygym.leaderboard.cli_config import DEFAULT_STORE
    from fuzzygym.leaderboard.store import ResultStore

    try:
        if args.command == "show":
            return show(args)
        store = ResultStore(args.store or DEFAULT_STORE)
        if args.command == "evaluate":
            from fuzzygym import controllers
            from fuzzygym.envs.tasks import get_task

            task = get_task(args.task).name
            controllers.get_controller(args.controller)
            records = protocol.evaluate(args.controller, task, args.params, args.suite)
            store.add_many(records)
            report.table(protocol.rows(store.query(task=task, controller=args.controller)), task=task)
        else:
            if args.workers < 1:
                raise ValueError(f"--workers {args.workers} must be >= 1")
            run_jobs(jobs_for_all(args.suite), store, args.workers)
            rows = protocol.rows(store.query())
            report.table(rows)
            if args.docs:
                command = "python scripts/leaderboard.py run-all" + (
                    f" --suite {args.suite}" if args.suite != "robust" else ""
                )
                for path in write_docs(rows, Path(args.docs), command):
                    print(f"wrote {path}")
    except ValueError as error:
        print(f"leaderboard.py: error: {one_line(error)}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
