"""The tuner: robust, nominal and multi-worker studies, each beside its reference in the same run."""

from __future__ import annotations

import subprocess
import sys
import time

from rich.console import Console
from rich.table import Table

from fuzzygym import envs  # noqa: F401
from fuzzygym.bench.timing import method_clock
from fuzzygym.envs import get_task
from fuzzygym.tuners import TuneConfig, rdb_batch, tune
from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners.local_postgres import local_postgres, postgres_bin
from fuzzygym.tuners.objective import Objective, draw_scenarios
from fuzzygym.tuners.storage import open_storage


def bench_tune(trials: int, batch: int, quick: bool) -> None:
    """The tuner's targets, each new path timed beside its reference in this run (SQLite file
    storage unless the row says otherwise).

    1. The robust study ``--task dr106-step --controller fpid --robust 16 --trials 100``: its
       episodes (every trial's parameter set in every scenario) run one by one through
       ``run_episode``, against the study's wall time asked in batches; beside it the same study
       told one trial at a time.
    2. A nominal 300-trial ``dr106-step`` ``fpid`` study: trials/s asked in batches against one at
       a time (``study.optimize``), TPE (with a constant liar in batches) and CMA-ES; for TPE, the
       batched study's time in the sampler's own calls and in its rollouts, timed in place.
    3. Two PostgreSQL workers against one, on the batched nominal study: the median of five pairs.
    4. Per storage, what Optuna's own writes cost per trial (a trivial objective), the floor under
       any study on that storage.
    """
    import tempfile
    from pathlib import Path

    import optuna
    from optuna.trial import TrialState

    from fuzzygym import controllers

    optuna.logging.set_verbosity(optuna.logging.ERROR)
    folder = Path(tempfile.mkdtemp(prefix="fuzzygym-bench-"))
    task = get_task("dr106-step")
    robust_trials, nominal_trials = (20, 60) if quick else (100, trials)

    def study(label: str, storage: str | None = None, **settings) -> tuple[float, optuna.Study]:
        config = TuneConfig(
            task="dr106-step",
            controller="fpid",
            storage=storage or str(folder / f"{label}.db"),
            study_name=label,
            progress=False,
            **settings,
        )
        start = time.perf_counter()
        result = tune(config)
        return time.perf_counter() - start, result

    # numba's compilation and the imports an RDB storage makes (alembic), on neither side's clock
    study("warm-up", trials=2, batch=2)
    study("warm-up-robust", trials=2, batch=2, robust=16)
    table = Table(title="Tuning: the new path beside its reference in this run (OMP_NUM_THREADS=1)")
    for column in ("what", "reference", "new", "ratio", "target"):
        table.add_column(column, justify="left" if column in ("what", "target") else "right")

    # 1. the robust study
    new_wall, robust = study("robust", trials=robust_trials, robust=16, batch=batch)
    seq_wall, _ = study("robust-sequential", trials=robust_trials, robust=16, batch=1)
    default_wall, _ = study("robust-default", trials=robust_trials, robust=16)  # tune.py without --batch
    scenarios = draw_scenarios(task, 16, 0)
    fixed = controllers.make("fpid", task).params
    start = time.perf_counter()
    for trial in robust.get_trials():
        ctrl = controllers.make("fpid", task, {**fixed, **trial.params})
        for scenario in scenarios:
            controllers.run_episode(ctrl, scenario.make_env(task), seed=0)
    one_by_one = time.perf_counter() - start
    episodes = 16 * len(robust.get_trials())
    table.add_row(
        f"robust study, {robust_trials} trials x 16 scenarios: {episodes} episodes one by one vs"
        f" the study in batches of {batch}",
        f"{one_by_one:.1f} s",
        f"{new_wall:.1f} s",
        f"{one_by_one / new_wall:.1f}x",
        ">= 20x",
    )
    table.add_row(
        "  the same study as tune.py runs it by default (no --batch): the episodes one by one vs it",
        f"{one_by_one:.1f} s",
        f"{default_wall:.1f} s",
        f"{one_by_one / default_wall:.1f}x",
        ">= 20x",
    )
    table.add_row(
        "  the same study told one trial at a time (prunes after each scenario) vs in batches",
        f"{seq_wall:.1f} s",
        f"{new_wall:.1f} s",
        f"{seq_wall / new_wall:.1f}x",
        "",
    )

    # 2. the nominal study
    for sampler in ("tpe", "cmaes"):
        old, _ = study(f"nominal-{sampler}-1", trials=nominal_trials, sampler=sampler, batch=1)
        sampling_calls = ("sample_relative", "sample_independent")
        with (
            method_clock(optuna.samplers.TPESampler, sampling_calls) as sampling,
            method_clock(Objective, ("evaluate_sets",)) as rollouts,
        ):
            new, _ = study(f"nominal-{sampler}-{batch}", trials=nominal_trials, sampler=sampler, batch=batch)
        table.add_row(
            f"nominal {nominal_trials}-trial study, {sampler}: trials/s one at a time vs in batches"
            f" of {batch}",
            f"{nominal_trials / old:.1f}/s",
            f"{nominal_trials / new:.1f}/s",
            f"{old / new:.1f}x",
            ">= 10x",
        )
        if sampler == "tpe":
            table.add_row(
                f"  TPE's own sampling in the batched study: {sampling[0]:.2f} s of its {new:.2f} s;"
                " the reference's time over that alone (no evaluation or storage could pass it)",
                f"{old:.1f} s",
                f"{sampling[0]:.2f} s",
                f"{old / sampling[0]:.1f}x",
                "",
            )
            table.add_row(
                f"  the batched study less its rollouts ({rollouts[0]:.2f} s in evaluate_sets): the"
                " reference's time over that (what no faster rollout could pass)",
                f"{old:.1f} s",
                f"{new - rollouts[0]:.2f} s",
                f"{old / (new - rollouts[0]):.1f}x",
                "",
            )
    journal_old, _ = study("journal-1", f"journal:{folder / 'j1.log'}", trials=nominal_trials, batch=1)
    journal_new, _ = study("journal-b", f"journal:{folder / 'jb.log'}", trials=nominal_trials, batch=batch)
    table.add_row(
        f"  the same, tpe on Optuna's journal file: one at a time vs in batches of {batch}",
        f"{nominal_trials / journal_old:.1f}/s",
        f"{nominal_trials / journal_new:.1f}/s",
        f"{journal_old / journal_new:.1f}x",
        "",
    )

    # 3. PostgreSQL workers
    def span_rate(result: optuna.Study) -> float:
        """Finished trials per second from the first trial's start to the last one's end: the
        workers' process start (imports, numba's cache) is not the storage's doing."""
        done = [t for t in result.get_trials() if t.state in (TrialState.COMPLETE, TrialState.PRUNED)]
        first = min(t.datetime_start for t in result.get_trials() if t.datetime_start is not None)
        last = max(t.datetime_complete for t in done if t.datetime_complete is not None)
        return len(done) / (last - first).total_seconds()

    # What two processes can gain on this machine at all: two CPU-bound loops at once against
    # one alone (vCPUs shared with other tenants gave 1.07x to 3.2x here, so it is measured beside
    # each pair of studies, and the pairs are run five times: the median is the figure).
    spin = [sys.executable, "-c", "x = 0\nfor i in range(6_000_000): x += i * i % 7"]

    def ceiling() -> float:
        start = time.perf_counter()
        subprocess.run(spin, check=True)
        alone = time.perf_counter() - start
        start = time.perf_counter()
        pair = [subprocess.Popen(spin) for _ in range(2)]
        for process in pair:
            process.wait()
        return 2 * alone / (time.perf_counter() - start)

    rounds = 5
    ceilings, rates, walls = [], [], []
    if postgres_bin() is not None:
        with local_postgres() as url:
            for r in range(rounds):
                ceilings.append(ceiling())
                one_wall, one_study = study(f"pg-1-{r}", url, trials=nominal_trials, batch=batch)
                two_wall, two_study = study(f"pg-2-{r}", url, trials=nominal_trials, batch=batch, workers=2)
                rates.append((span_rate(one_study), span_rate(two_study)))
                walls.append((one_wall, two_wall))
        ratios = [two / one for one, two in rates]
        middle = sorted(range(rounds), key=lambda r: ratios[r])[rounds // 2]
        one, two = rates[middle]
        table.add_row(
            "PostgreSQL, batched nominal study: trials/s of 1 worker vs 2 (first start to last end;"
            f" the median of {rounds} pairs: {', '.join(f'{x:.2f}x' for x in ratios)})",
            f"{one:.1f}/s",
            f"{two:.1f}/s",
            f"{ratios[middle]:.2f}x",
            ">= 1.8x",
        )
        one_wall, two_wall = walls[middle]
        table.add_row(
            "  the same pair's tune() wall times (2 workers' process starts included)",
            f"{one_wall:.2f} s",
            f"{two_wall:.2f} s",
            f"{one_wall / two_wall:.2f}x",
            "",
        )
    else:
        table.add_row("PostgreSQL workers", "-", "-", "-", "server binaries not installed")
        ceilings = [ceiling() for _ in range(rounds)]
    table.add_row(
        "  this machine's ceiling: 2 CPU-bound loops at once vs 1, work done per second (beside"
        f" each pair: {', '.join(f'{x:.2f}x' for x in ceilings)})",
        "",
        "",
        f"{sorted(ceilings)[rounds // 2]:.2f}x",
        "",
    )
    Console(width=160).print(table)

    # 4. what a storage costs per trial, whatever the study does
    storage_floor(folder)


def storage_floor(folder) -> None:
    """Per storage, what Optuna's own writes cost per trial with a trivial objective: the floor
    under any study on that storage (:func:`bench_tune`'s fourth table)."""
    import optuna
    from optuna.trial import TrialState

    floor = Table(title="Optuna's own cost per trial (13 parameters, a trivial objective)")
    for column in (
        "storage",
        "study.optimize",
        "one write of a whole trial",
        "a batch of 25 reserved, written and ended together",
    ):
        floor.add_column(column, justify="left" if column == "storage" else "right")
    names = [f"x{i}" for i in range(13)]
    for label, spec in {
        "SQLite file": str(folder / "floor.db"),
        "journal file": f"journal:{folder / 'floor.log'}",
    }.items():
        storage = open_storage(spec)
        plain = optuna.create_study(storage=storage, study_name="plain")
        start = time.perf_counter()
        plain.optimize(lambda t: sum(t.suggest_float(n, 0, 1) for n in names), n_trials=30)
        per_trial = (time.perf_counter() - start) / 30
        whole = optuna.create_study(storage=storage, study_name="whole")
        distributions: dict[str, optuna.distributions.BaseDistribution] = {
            n: optuna.distributions.FloatDistribution(0, 1) for n in names
        }
        start = time.perf_counter()
        for _ in range(30):
            whole.add_trial(
                optuna.trial.create_trial(
                    params={n: 0.5 for n in names}, distributions=distributions, value=1.0
                )
            )
        one_write = (time.perf_counter() - start) / 30
        together = "- (journal: Optuna's calls)"
        if rdb_batch.supports(storage):
            batched = optuna.create_study(storage=storage, study_name="batched")
            template = optuna.trial.create_trial(
                state=TrialState.RUNNING, params={n: 0.5 for n in names}, distributions=distributions
            )
            start = time.perf_counter()
            for _ in range(4):
                ids = rdb_batch.reserve_running_trials(storage, internals.study_id(batched), 25, True)
                rdb_batch.fill_running_trials(storage, [i for i, _ in ids], [template] * 25)
                rdb_batch.end_trials(
                    storage,
                    [
                        rdb_batch.Ending(i, TrialState.COMPLETE, [1.0], {"metrics": {"itae": 1.0}})
                        for i, _ in ids
                    ],
                )
            together = f"{(time.perf_counter() - start) / 100 * 1000:.1f} ms"
        floor.add_row(label, f"{per_trial * 1000:.1f} ms", f"{one_write * 1000:.1f} ms", together)
    Console(width=160).print(floor)
