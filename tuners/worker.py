"""One worker process of a study: ``python -m fuzzygym.tuners.worker CONFIG_JSON INDEX RUN_STARTED
WORKERS``.

Started by :func:`fuzzygym.tuners.run.tune` for ``--workers N``. Each worker seeds its sampler
from (seed, finished trials, INDEX), so that the workers explore different points. Ctrl-C
(SIGINT) lets its running trial finish; SIGTERM aborts it (recorded as failed); either way it
exits without a traceback.
"""

import os
import signal
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy and torch load their BLAS

_early: list[int] = []  # a Ctrl-C that came while the imports (about a second) were running


def main() -> None:
    # Imported here, after __main__ has caught SIGINT: the imports take about a second, and a
    # Ctrl-C during them must stop the worker cleanly, not with a traceback.
    from fuzzygym.tuners import interrupts, run

    interrupts.handle_interrupts(worker=True)
    if _early:
        interrupts.STOP.set()
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sys.exit(run.worker_main(sys.argv[1:]))


if __name__ == "__main__":
    signal.signal(signal.SIGINT, lambda signum, frame: _early.append(signum))
    try:
        main()
    except KeyboardInterrupt:
        sys.exit(130)
