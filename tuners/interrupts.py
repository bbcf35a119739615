"""Ctrl-C: the first lets the running trial (or batch) finish and starts no other, the second
aborts it; a worker process aborts on SIGTERM. Optuna's own "Trial N failed" lines are quieted:
the tuner's messages say more."""

from __future__ import annotations

import logging
import os
import re
import signal
import threading

from fuzzygym.tuners import optuna_internals as internals
from fuzzygym.tuners.budget import OverBudget

STOP = threading.Event()  # set by Ctrl-C: start no further trial


class Interrupted(KeyboardInterrupt):
    """The study stopped short of its budget on Ctrl-C; its finished trials are kept."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def handle_interrupts(note: str | None = None, worker: bool = False) -> None:
    """Ctrl-C (SIGINT) lets the running trial finish and starts no other; a second Ctrl-C
    aborts the running trial (recorded as failed). A worker process ignores the repeat (the
    terminal and the main process may both send it) and aborts on SIGTERM instead."""

    def on_interrupt(signum, frame):
        if STOP.is_set():
            if not worker:
                raise KeyboardInterrupt
            return
        STOP.set()
        if note:
            os.write(2, (note + "\n").encode())

    def on_terminate(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGINT, on_interrupt)
    if worker:
        signal.signal(signal.SIGTERM, on_terminate)


class _QuietFailures(logging.Filter):
    """Hide Optuna's 'Trial N failed' lines (with traceback) for trials that were not run:
    over the budget, or aborted by Ctrl-C."""

    def __init__(self):
        super().__init__()
        self.hidden: set[int] = set()

    def filter(self, record: logging.LogRecord) -> bool:
        match = re.match(r"Trial (\d+) failed", str(record.msg))
        if not match:
            return True
        number = int(match.group(1))
        if record.exc_info and isinstance(record.exc_info[1], (KeyboardInterrupt, OverBudget)):
            self.hidden.add(number)
        return number not in self.hidden


_quiet = _QuietFailures()


logging.getLogger(internals.OPTIMIZE_LOGGER).addFilter(_quiet)
