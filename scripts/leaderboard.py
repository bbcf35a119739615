"""The leaderboard: evaluate controllers with one protocol, store the results, show them.

    python scripts/leaderboard.py evaluate --task dr106-step --controller fpid --params tuned --suite robust
    python scripts/leaderboard.py run-all --workers 2          # every controller on every task it supports
    python scripts/leaderboard.py show --task dr106-step --format md

Results go to the SQLite store runs/leaderboard.db (``--store``); re-running an identical
evaluation replaces its rows. ``run-all`` also writes docs/LEADERBOARD.md and the HTML page
beside it (``--docs``). ``--params tuned`` loads runs/tuned/<task>/<controller>.yaml, else the
set shipped in tuned/.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")


def _evaluate_job(job: tuple[str, str, str, str]):
    from fuzzygym.leaderboard.protocol import evaluate

    controller, task, params, suite = job
    return job, evaluate(controller, task, params, suite)


def jobs_for_all(suite: str) -> list[tuple[str, str, str, str]]:
    from fuzzygym import baselines, controllers
    from fuzzygym.leaderboard.protocol import is_learned, tuned_file

    jobs = []
    for name, cls in sorted(controllers.CONTROLLERS.items()):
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
    its robustness per category; seed 000's phase portrait and control surface of the FPD."""
    from fuzzygym import controllers
    from fuzzygym.envs.tasks import get_task
    from fuzzygym.leaderboard import plots
    from fuzzygym.leaderboard.protocol import resolve

    folder.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    for task in sorted({row["task"] for row in rows}):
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
    fpd = controllers.make("fpd", "hpend-step")
    trace = controllers.run_episode(fpd, seed=0)
    figures["hpend-step: fpd phase portrait QE vs QCEA (seed 000 Fig. 4.8)"] = plots.phase_portrait(
        trace, fpd, folder / "fpd-phase-portrait.png", "hpend-step"
    )
    figures["fpd control surface QI(QE, QCEA) (seed 000 Fig. 4.6)"] = plots.control_surface(
        fpd.rules, folder / "fpd-control-surface.png"
    )
    return figures


def write_docs(rows, folder: Path, command: str) -> list[Path]:
    """docs/LEADERBOARD.md and docs/leaderboard.html with their figures."""
    from fuzzygym.leaderboard import report
    from fuzzygym.leaderboard.realaigym import PUBLISHED_SCORES
    from fuzzygym.leaderboard.store import code_version

    folder.mkdir(parents=True, exist_ok=True)
    header = {"command": command, "code_version": code_version(), "date": time.strftime("%Y-%m-%d")}
    figures = figures_for(rows, folder / "leaderboard")
    relative = {
        title: str(Path(path).resolve().relative_to(folder.resolve())) for title, path in figures.items()
    }
    text = report.markdown(rows, header, published=PUBLISHED_SCORES)
    text += (
        "\nOn `realaigym-pendubot` our scores are computed on the task's default plant, design C.1"
        " (the v2 board's); the published v1 board uses design A.0 (`params={'preset': 'A.0'}`),"
        " so our v1 number is the v1 formula on another plant, not a v1 board entry.\n"
    )
    text += "\n## Figures\n\nThe HTML page beside this file, `leaderboard.html`, has sortable columns.\n\n"
    text += "".join(f"![{title}]({path})\n\n" for title, path in relative.items())
    (folder / "LEADERBOARD.md").write_text(text)
    report.html(rows, header, relative, folder / "leaderboard.html", published=PUBLISHED_SCORES)
    return [folder / "LEADERBOARD.md", folder / "leaderboard.html"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="leaderboard.py", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--store", default="runs/leaderboard.db", help="SQLite file (default: %(default)s)")
    sub = parser.add_subparsers(dest="command", required=True)
    ev = sub.add_parser("evaluate", help="evaluate one controller on one task")
    ev.add_argument("--task", required=True)
    ev.add_argument("--controller", required=True)
    ev.add_argument(
        "--params",
        default="paper",
        help="paper, tuned or a YAML/JSON file; for ppo, sac, td3, a2c: trained or a model directory",
    )
    ev.add_argument("--suite", default="nominal", choices=("nominal", "robust"))
    ra = sub.add_parser("run-all", help="every controller on every task it supports, paper and tuned sets")
    ra.add_argument("--suite", default="robust", choices=("nominal", "robust"))
    ra.add_argument("--workers", type=int, default=2)
    ra.add_argument("--docs", default="docs", help="where LEADERBOARD.md and the HTML go ('' to skip)")
    sh = sub.add_parser("show", help="print the stored results")
    sh.add_argument("--task", default=None)
    sh.add_argument("--format", default="table", choices=("table", "md", "html", "json"))
    sh.add_argument("--out", default="runs/leaderboard.html", help="where --format html writes")
    args = parser.parse_args(argv)

    from fuzzygym.leaderboard import protocol, report
    from fuzzygym.leaderboard.store import ResultStore

    try:
        store = ResultStore(args.store)
        if args.command == "evaluate":
            from fuzzygym import controllers
            from fuzzygym.envs.tasks import get_task

            task = get_task(args.task).name
            controllers.get_controller(args.controller)
            records = protocol.evaluate(args.controller, task, args.params, args.suite)
            store.add_many(records)
            report.table(protocol.rows(store.query(task=task, controller=args.controller)), task=task)
        elif args.command == "run-all":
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
        else:
            if args.task is not None:
                from fuzzygym.envs.tasks import get_task

                args.task = get_task(args.task).name
            rows = protocol.rows(store.query(task=args.task))
            if args.format == "table":
                report.table(rows, task=args.task)
            elif args.format == "md":
                print(
                    report.markdown(
                        rows, {"command": "show", "code_version": "", "date": time.strftime("%Y-%m-%d")}
                    )
                )
            elif args.format == "json":
                print(report.json_rows(rows))
            else:
                report.html(
                    rows,
                    {"command": "show", "code_version": "", "date": time.strftime("%Y-%m-%d")},
                    {},
                    Path(args.out),
                )
                print(f"wrote {args.out}")
    except ValueError as error:
        print(f"leaderboard.py: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
