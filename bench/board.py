"""The leaderboard's run-all evaluations, batched beside episode by episode."""

from __future__ import annotations

import os
import subprocess
import sys
import time

from rich.console import Console
from rich.table import Table

from fuzzygym import envs  # noqa: F401
from fuzzygym.leaderboard import schedule
from fuzzygym.leaderboard.protocol import rows
from fuzzygym.leaderboard.store import ResultStore

# Before the timed runs, per task a controller that is not learned evaluated by both paths (the
# batched one on its robust suite, the episode-by-episode one on a nominal episode, both with
# robustness_v2 on a small grid): both then find their kernels in numba's cache, as they do from
# a user's second run on. After an edit of a kernel's file (or in a fresh clone) the first run
# compiles them instead, in every worker that meets them (the batched run measured 23-27 s here
# right after such edits, 17.5 s warm).
WARM_KERNELS = """
import json, sys, dataclasses
from fuzzygym.leaderboard import protocol
from fuzzygym.evaluation import realaigym_robustness as rr
suite, jobs = sys.argv[1], json.loads(sys.argv[2])
small = dataclasses.replace(rr.V2, n_var=1, repetitions=1, perturbation_repetitions=1)
seen = set()
for controller, task, params, _ in jobs:
    if task in seen or protocol.is_learned(controller):
        continue
    seen.add(task)
    protocol.evaluate_sets(controller, task, [params], suite, (0,), robustness_v2_protocol=small)
    protocol.evaluate_episodes(controller, task, params, "nominal", (0,), robustness_v2_protocol=small)
"""


def bench_leaderboard(workers: int, suite: str) -> None:
    """``scripts/leaderboard.py run-all``'s evaluations timed both ways in the same run, the same
    jobs with the same number of worker processes, each into a temporary store (no figures, no
    docs): the episode-by-episode protocol as run-all ran it before the batches
    (``run_jobs(..., reference=True)``: one job at a time, every episode through ``run_episode``)
    and run-all now (a controller's rows on a task as one batched rollout, the groups handed
    out longest first to the worker that has compiled their plant). Then whether the two stores
    give the same rows, and where the batched run's time goes: each group's seconds in its worker,
    and the numba compilation a fresh process pays before its first step on each plant."""
    import json
    import tempfile
    from pathlib import Path

    jobs = schedule.jobs_for_all(suite)
    warm = time.perf_counter()
    subprocess.run([sys.executable, "-c", WARM_KERNELS, suite, json.dumps(jobs)], check=True)
    print(f"warm-up (both paths' compiled kernels into numba's cache): {time.perf_counter() - warm:.1f} s")
    runs = {"episode by episode (before)": True, "batched (run-all now)": False}
    timings: dict[str, float] = {}
    tables: dict[str, list[dict]] = {}
    group_seconds: dict = {}
    load = [os.getloadavg()[0]]
    with tempfile.TemporaryDirectory(prefix="fuzzygym-bench-leaderboard-") as folder:
        for label, reference in runs.items():
            with ResultStore(Path(folder) / f"{'reference' if reference else 'batched'}.db") as store:
                start = time.perf_counter()
                seconds = schedule.run_jobs(jobs, store, workers, progress=False, reference=reference)
                timings[label] = time.perf_counter() - start
                tables[label] = rows(store.query())
            group_seconds.update(seconds)  # the batched run's (the reference returns none)
            load.append(os.getloadavg()[0])
    before = timings["episode by episode (before)"]
    table = Table(
        title=(
            f"scripts/leaderboard.py run-all evaluations: {len(jobs)} jobs, --suite {suite},"
            f" {workers} worker(s), OMP_NUM_THREADS=1 (no figures or docs)"
        )
    )
    for column in ("protocol", "wall time", "jobs/s", "speed vs before", "target"):
        table.add_column(column, justify="left" if column == "protocol" else "right")
    for label, wall in timings.items():
        target = "reference" if runs[label] else ">= 5x"
        table.add_row(label, f"{wall:.1f} s", f"{len(jobs) / wall:.2f}", f"{before / wall:.2f}x", target)
    Console(width=130).print(table)
    print(
        "the machine's 1-minute load average before, between and after the runs: "
        + ", ".join(f"{value:.1f}" for value in load)
        + f" ({os.cpu_count()} CPUs; other processes share them)"
    )

    def key(row: dict) -> str:
        return json.dumps({k: v for k, v in row.items() if k != "code_version"}, sort_keys=True, default=str)

    old, new = ({key(row) for row in table_rows} for table_rows in tables.values())
    differing = sorted(
        {
            (r["controller"], r["params"], r["task"])
            for r in tables["batched (run-all now)"]
            if key(r) not in old
        }
    )
    print(
        f"rows: {len(new)} batched, {len(old)} episode by episode;"
        f" {'identical' if old == new else f'{len(differing)} differ: {differing}'}"
    )
    profile = Table(title="Batched run: each group's seconds in its worker (longest first)")
    for column in ("controller", "task", "params", "worker", "seconds", "estimate"):
        profile.add_column(column, justify="right" if column in ("worker", "seconds", "estimate") else "left")
    for group, (worker, wall) in sorted(group_seconds.items(), key=lambda item: -item[1][1]):
        estimate = schedule.group_cost(group)
        profile.add_row(
            group[0], group[1], ", ".join(group[2]), str(worker), f"{wall:.2f}", f"{estimate:.2f}"
        )
    for worker in sorted({worker for worker, _ in group_seconds.values()}):
        mine = [wall for w, wall in group_seconds.values() if w == worker]
        profile.add_row(f"worker {worker}", f"{len(mine)} groups", "", "", f"{sum(mine):.1f}", "")
    Console(width=130).print(profile)
    probe = (
        "import time, numpy as np\n"
        "from fuzzygym.envs.core import TaskSimulator\n"
        "from fuzzygym.envs.tasks import TASKS, configure\n"
        "from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS\n"
        "seen, total = set(), 0.0\n"
        "for task in TASKS.values():\n"
        "    for engine in ('analytic', 'pymunk'):\n"
        "        key = (task.plant, engine)\n"
        "        if key in seen or (engine == 'pymunk' and task.plant not in PYMUNK_BUILDS):\n"
        "            continue\n"
        "        seen.add(key)\n"
        "        t = configure(task, plant=engine) if engine == 'pymunk' else task\n"
        "        start = time.perf_counter()\n"
        "        sim = TaskSimulator(t, 1)\n"
        "        sim.set_state(np.arange(1), np.array([t.initial_state], dtype=float))\n"
        "        sim.step(np.zeros((1, t.plant_model.n_actuated)), np.ones(1, bool))\n"
        "        total += time.perf_counter() - start\n"
        "print(f'{total:.1f} {len(seen)}')\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    compiled, kernels = done.stdout.split()
    print(
        f"numba: a fresh process compiles {kernels} plant/engine step kernels in {float(compiled):.1f} s"
        " before their first steps; every worker of both runs pays it for each plant it meets."
    )
