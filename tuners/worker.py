"""One worker process of a study: ``python -m fuzzygym.tuners.worker CONFIG_JSON INDEX``.

Started by :func:`fuzzygym.tuners.study.tune` for ``--workers N``; each worker seeds its sampler with
``seed + INDEX`` so that the workers explore different points.
"""

import os
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")

from fuzzygym.tuners.study import TuneConfig, run_trials  # noqa: E402


def main() -> None:
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    config = TuneConfig.from_json(sys.argv[1])
    run_trials(config, seed_offset=int(sys.argv[2]))


if __name__ == "__main__":
    main()
