import os

# One thread per process on the shared 2-core machine (see DEVELOPERS.md): set before numpy/torch load.
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import envs  # noqa: E402,F401  registers the fuzzygym ids
