"""Running a study: :func:`tune` in this process or in ``--workers`` processes sharing the
storage, which start their trials together at a gate (:func:`wait_at_start_gate`)."""

from __future__ import annotations

import dataclasses
import datetime
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import optuna

from fuzzygym.tuners.budget import finished_trials
from fuzzygym.tuners.config import TuneConfig
from fuzzygym.tuners.interrupts import STOP, Interrupted
from fuzzygym.tuners.study import _prepare, batch_of, enqueue_base_set, run_trials

# The progress bar of several workers reads the study every PROGRESS_POLLS x 0.2 s: on a journal
# file a read replays the log, and on PostgreSQL a whole read of the study (every running trial
# of a batch) took a third of a core from the workers when it ran every 0.2 s (measured with two
# batched workers; RDB storages now count trials in one light query).
PROGRESS_POLLS = 5


class WorkerFailed(RuntimeError):
    """A worker process exited with an error."""


def tune(config: TuneConfig) -> optuna.Study:
    """Create or resume the study and run it to its trial budget (or timeout).

    Raises :class:`Interrupted` (a ``KeyboardInterrupt``) when Ctrl-C stops it short.
    """
    run_started = datetime.datetime.now()
    study, objective, parameters, base = _prepare(config)
    config = batch_of(config, study)
    enqueue_base_set(config, study, parameters, base)
    try:
        if config.workers == 1:
            run_trials(config, run_started=run_started, prepared=(study, objective))
        else:
            _run_workers(config, study, run_started)
        interrupted = STOP.is_set()
    except KeyboardInterrupt:
        interrupted = True
    finished = finished_trials(study)
    if interrupted and finished < config.trials:
        raise Interrupted(
            f"interrupted: study {study.study_name!r} on {config.storage} keeps its {finished} finished"
            f" trial(s) of {config.trials}; run the same command again to resume"
        )
    return study


# The workers' start gate: a folder where each worker, once ready for its first trial, leaves
# ``ready-<index>`` and then waits (at most GATE_SECONDS) for ``go``, which the main process leaves
# when every worker is ready or has exited. Workers then start their trials together: one that
# finished its imports first would otherwise run the first batches alone (a short study, all of
# it), and the others' first trials would start late (0.4 s, measured on PostgreSQL).
START_GATE_ENV = "FUZZYGYM_START_GATE"


GATE_SECONDS = 120.0


def wait_at_start_gate(worker: int) -> None:
    """In a worker process: say this worker is ready, then wait until all are (see
    ``START_GATE_ENV``), Ctrl-C or ``GATE_SECONDS``; at once without a gate."""
    gate = os.environ.get(START_GATE_ENV)
    if not gate:
        return
    (Path(gate) / f"ready-{worker}").touch()
    deadline = time.monotonic() + GATE_SECONDS
    while not (Path(gate) / "go").exists() and not STOP.is_set() and time.monotonic() < deadline:
        time.sleep(0.005)


def _open_gate_when_ready(gate: Path, processes: list[subprocess.Popen]) -> None:
    """Leave ``go`` in ``gate`` once every worker is ready or has exited (a failed start must not
    hold the others), or on Ctrl-C."""
    while not STOP.is_set():
        ready = [(gate / f"ready-{i}").exists() or p.poll() is not None for i, p in enumerate(processes)]
        if all(ready):
            break
        time.sleep(0.005)
    (gate / "go").touch()


def _run_workers(config: TuneConfig, study: optuna.Study, run_started: datetime.datetime) -> optuna.Study:
    """``config.workers`` processes on one storage; this one shows their progress."""
    worker_config = dataclasses.replace(config, workers=1, progress=False)
    gate = Path(tempfile.mkdtemp(prefix="fuzzygym-workers-"))
    env = {**os.environ, "OMP_NUM_THREADS": "1", START_GATE_ENV: str(gate)}
    command = [sys.executable, "-m", "fuzzygym.tuners.worker", worker_config.to_json()]
    processes = [
        subprocess.Popen([*command, str(i), run_started.isoformat(), str(config.workers)], env=env)
        for i in range(config.workers)
    ]
    from tqdm import tqdm

    stopping = False
    try:
        _open_gate_when_ready(gate, processes)
        with tqdm(total=config.trials, desc=f"{config.workers} workers", disable=not config.progress) as bar:
            polls = 0
            while any(p.poll() is None for p in processes):
                any_failed = any(p.returncode not in (None, 0) for p in processes)
                if (STOP.is_set() or any_failed) and not stopping:
                    stopping = True  # a failed worker's running trial may never end: stop them all
                    _signal_all(processes, signal.SIGINT)
                if polls % PROGRESS_POLLS == 0:  # each read re-reads every running trial
                    bar.n = min(config.trials, finished_trials(study))
                    bar.refresh()
                polls += 1
                time.sleep(0.2)
            bar.n = min(config.trials, finished_trials(study))
            bar.refresh()
    except KeyboardInterrupt:
        _signal_all(processes, signal.SIGTERM)
        for p in processes:
            p.wait()
        raise
    finally:
        shutil.rmtree(gate, ignore_errors=True)
    failed = [p.returncode for p in processes if p.returncode not in (0, 130)]
    if failed:
        raise WorkerFailed(
            f"{len(failed)} worker process(es) exited with {failed}; the study keeps its finished"
            " trials: run the same command again to resume"
        )
    return study


def _signal_all(processes: list[subprocess.Popen], signum: int) -> None:
    for p in processes:
        if p.poll() is None:
            p.send_signal(signum)


def worker_main(argv: list[str]) -> int:
    """The body of ``python -m fuzzygym.tuners.worker CONFIG_JSON INDEX RUN_STARTED WORKERS``."""
    config = TuneConfig.from_json(argv[0])
    run_started = datetime.datetime.fromisoformat(argv[2]) if len(argv) > 2 else None
    worker = int(argv[1])
    workers = int(argv[3]) if len(argv) > 3 else 1
    try:
        study, objective, _, base = _prepare(config, worker)
        objective.warm_up(base, batched=(config.batch or 1) > 1)
        wait_at_start_gate(worker)
        prepared = (study, objective)
        run_trials(config, worker=worker, run_started=run_started, prepared=prepared, workers=workers)
    except KeyboardInterrupt:
        return 130
    return 0
